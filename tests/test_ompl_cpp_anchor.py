"""The C++ OMPL anchor (``benchmarks/ompl_cpp/``): its validity checker is rpnn's footprint
rule, its motions are checked at our spacing, its runs are seeded and its paths valid.

Needs the system OMPL (Debian's ``libompl-dev``), ``g++`` and ``pkg-config``; skipped
without them. The binary is built once into ``benchmarks/ompl_cpp/build/`` and reused.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks" / "ompl_cpp"))
import cpp_anchor  # noqa: E402

from reference.footprint_slow import path_is_free_slow  # noqa: E402
from rpnn.evaluation.car_sets import check_path, read_car_set  # noqa: E402
from rpnn.geometry.footprint import pose_is_free_exact  # noqa: E402
from rpnn.geometry.steering import steering_path  # noqa: E402
from rpnn.maps.grid import GridMap  # noqa: E402
from rpnn.maps.io import load_map  # noqa: E402
from rpnn.maps.poses import CarProblem, CarRobot, Footprint  # noqa: E402

_MISSING = cpp_anchor.missing_prerequisites()
pytestmark = pytest.mark.skipif(
    bool(_MISSING),
    reason=f"C++ OMPL anchor needs {', '.join(_MISSING)} (as root: {cpp_anchor.INSTALL_COMMAND})",
)
SET = ROOT / "benchmarks" / "problems" / "car-rs-128"


@pytest.fixture(scope="module")
def binary() -> Path:
    return cpp_anchor.build()


def _maps(rng) -> list[np.ndarray]:
    scattered = rng.random((30, 40)) < 0.25
    blocks = np.zeros((48, 64), dtype=bool)
    for _ in range(12):
        r, c = rng.integers(0, 44), rng.integers(0, 60)
        blocks[r : r + rng.integers(1, 6), c : c + rng.integers(1, 6)] = True
    row = read_car_set(SET)[0]
    return [scattered, blocks, load_map(SET / row.map).occupancy]


FOOTPRINTS = [
    Footprint.rectangle(2.5, 1.25, 0.75),  # the sets' car
    Footprint.rectangle(3.0, 1.5),
    Footprint.disc(1.3, 0.4),
    Footprint.disc(0.75),
]


def _near_contact(occ, fp, rng, n) -> np.ndarray:
    """Poses within ~1e-13 cells of touching: bisection between a free and a blocked pose."""
    h, w = occ.shape
    out = []
    while len(out) < n:
        a = np.array([rng.uniform(0, w), rng.uniform(0, h), rng.uniform(-np.pi, np.pi)])
        b = a + np.array([*rng.normal(0, 1.5, 2), rng.normal(0, 0.3)])
        fa, fb = (pose_is_free_exact(occ, fp, *p) for p in (a, b))
        if fa == fb:
            continue
        for _ in range(45):
            m = 0.5 * (a + b)
            if pose_is_free_exact(occ, fp, *m) == fa:
                a = m
            else:
                b = m
        out += [a, b]
    return np.array(out)


def _aligned(shape, rng, n) -> np.ndarray:
    """Axis-aligned poses on an eighth-cell lattice: edges exactly on the cell lines."""
    h, w = shape
    xs = rng.integers(0, 8 * w, n) / 8.0
    ys = rng.integers(0, 8 * h, n) / 8.0
    ts = rng.choice([0.0, 0.5 * np.pi, -0.5 * np.pi, -np.pi], n)
    return np.column_stack([xs, ys, ts])


def test_checker_is_the_footprint_rule(binary, tmp_path):
    rng = np.random.default_rng(20261221)
    total = disagree = free = 0
    for k, occ in enumerate(_maps(rng)):
        occ_file = cpp_anchor.write_occ(tmp_path / f"map{k}.occ", occ)
        h, w = occ.shape
        for fp in FOOTPRINTS:
            params = fp.kernel_params()
            poses = np.concatenate([
                np.column_stack([rng.uniform(-1, w + 1, 1000), rng.uniform(-1, h + 1, 1000),
                                 rng.uniform(-np.pi, np.pi, 1000)]),
                _near_contact(occ, params, rng, 60),
                _aligned(occ.shape, rng, 200),
            ])  # fmt: skip
            got, _ = cpp_anchor.check_poses(binary, occ_file, params, poses)
            want = np.array([pose_is_free_exact(occ, params, *p) for p in poses])
            bad = np.flatnonzero(got != want)
            assert bad.size == 0, f"map {k}, {fp}: C++ differs at {poses[bad[:5]].tolist()}"
            total += len(poses)
            disagree += bad.size
            free += int(want.sum())
    assert total >= 10_000 and disagree == 0
    assert 0.1 * total < free < 0.9 * total  # both verdicts well represented


@pytest.mark.parametrize("reverse", [False, True])
def test_motions_are_checked_at_our_spacing(binary, tmp_path, reverse):
    """OMPL's own motion validator asks about ``ceil(d / check_step)`` states per motion (our
    kernel's count), ``d`` the space's distance, which is our steering length."""
    robot = CarRobot(3.5, Footprint.rectangle(2.5, 1.25, 0.75), reverse=reverse)
    occ_file = cpp_anchor.write_occ(tmp_path / "empty.occ", np.zeros((300, 300), dtype=bool))
    rng = np.random.default_rng(5)
    pairs = np.column_stack(
        [
            rng.uniform(130, 170, (400, 2)),
            rng.uniform(-np.pi, np.pi, 400),
            rng.uniform(130, 170, (400, 2)),
            rng.uniform(-np.pi, np.pi, 400),
        ]
    )
    d, n = cpp_anchor.segment_counts(binary, occ_file, robot, pairs)
    ours = np.array([steering_path(robot.steering, p[:3], p[3:], 3.5).length for p in pairs])
    np.testing.assert_allclose(d, ours, rtol=1e-9)
    want = np.maximum(np.ceil(ours / robot.check_step), 1).astype(int)
    assert (n == want).all(), pairs[n != want][:3]


def _problem():
    occ = np.zeros((40, 60), dtype=bool)
    occ[14:40, 28:32] = True
    robot = CarRobot(3.0, Footprint.rectangle(2.5, 1.25, 0.75), reverse=True)
    return CarProblem(GridMap(occ), (8.0, 30.0, -1.2), (50.0, 30.0, 1.4), robot)


@pytest.mark.parametrize("planner", list(cpp_anchor.PLANNERS))
def test_runs_are_seeded_and_paths_valid(binary, tmp_path, planner):
    """Same seed, same run (one process each); another seed, another run; the path passes
    the plain reference checker and its cost is its length along our curves."""
    problem = _problem()
    occ_file = cpp_anchor.write_occ(tmp_path / "wall.occ", problem.map.occupancy)

    def run(seed):
        return cpp_anchor.plan(binary, occ_file, problem, planner, seed, time_limit=math.inf,
                               target=None, step=20.0, goal_radius=20.0, rewire=1.5,
                               max_iterations=250)  # fmt: skip

    a, b, c = run(11), run(11), run(12)
    keys = ("cost", "samples", "state_checks", "vertices", "poses")
    assert a["ompl_seed"] == 11 and c["ompl_seed"] == 12
    assert [a[k] for k in keys] == [b[k] for k in keys]
    assert [a[k] for k in keys] != [c[k] for k in keys]
    for rec in (a, c):
        assert rec["solved"], rec
        assert check_path(problem, rec["poses"], rec["cost"], path_is_free_slow) is None

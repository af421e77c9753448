"""OMPL's car planners (:mod:`rpnn.planning.ompl.car`): same problem, same result as ours.

The numpy state checker against the compiled exact one; OMPL's motion validator checks at
the robot's check step; every planner, both steerings, on a 64 x 64 wall with a gap: the
path starts and ends at the poses, is free, and costs the sum of its steering lengths;
seeding is deterministic; the sample budget, the time limit and the target cost stop a
run; a budget too small leaves it unsolved.
"""

from __future__ import annotations

import functools
import importlib.metadata
import math

import numpy as np
import pytest

pytest.importorskip("ompl", reason="the OMPL planners need the ompl bindings (rpnn[ompl])")

from rpnn.errors import ConfigError  # noqa: E402
from rpnn.geometry import steering as st  # noqa: E402
from rpnn.geometry.footprint import pose_is_free_exact  # noqa: E402
from rpnn.maps import GridMap, PlanningProblem  # noqa: E402
from rpnn.maps.poses import CarProblem, CarRobot, Footprint  # noqa: E402
from rpnn.planning import (  # noqa: E402
    KNearestRule,
    PlannerSpec,
    PlanResult,
    RadiusRule,
    RRTStarConfig,
    Termination,
)
from rpnn.planning.car import TREE_CHORDS  # noqa: E402
from rpnn.planning.ompl.callbacks import CallbackStats  # noqa: E402
from rpnn.planning.ompl.car import (  # noqa: E402
    OMPL_CAR_PLANNERS,
    FootprintChecker,
    OmplCarPlanner,
    car_space,
)

FOOTPRINTS = {
    "car": Footprint.rectangle(3.0, 1.5, 0.75),
    "centred": Footprint.rectangle(2.2, 1.1),
    "thin-behind": Footprint.rectangle(4.0, 0.6, -0.5),
    "disc": Footprint.disc(1.3),
    "disc-ahead": Footprint.disc(0.8, offset=1.0),
}
STEERINGS = ("dubins", "reeds-shepp")
ROBOT_FOOTPRINT = FOOTPRINTS["car"]
#: A radius-rule spec: the default k-nearest rule costs OMPL O(n log k) steering distances
#: per query in SE(2) (no metric tree), several seconds per thousand samples.
FAST = PlannerSpec(rrt=RRTStarConfig(neighbours=RadiusRule()))
BUDGET = Termination(epsilon=None, max_samples=600)


def _robot(steering: str) -> CarRobot:
    return CarRobot(4.0, ROBOT_FOOTPRINT, reverse=steering == "reeds-shepp")


@functools.cache
def wall_gap(steering: str) -> CarProblem:
    """A wall across the map with a 12-cell gap far from the straight line."""
    occ = np.zeros((64, 64), dtype=bool)
    occ[:, 30:32] = True
    occ[44:56, 30:32] = False
    return CarProblem(GridMap(occ), (10.0, 10.0, 0.0), (54.0, 10.0, 0.0), _robot(steering))


@functools.cache
def solved(name: str, steering: str, seed: int = 0) -> PlanResult:
    return OmplCarPlanner(name, FAST).solve(
        wall_gap(steering), np.random.default_rng(seed), termination=BUDGET
    )


def _curve_poses(problem: CarProblem, poses: np.ndarray, spacing) -> np.ndarray:
    """The poses along the curves joining ``poses``, ``ceil(d / spacing)`` per curve at
    even arc lengths after its start (the motion validator's own states when ``spacing``
    is the check step), with every waypoint."""
    cs = car_space(problem, CallbackStats())
    out = [poses[:1]]
    for p, q in zip(poses[:-1], poses[1:], strict=True):
        n = max(math.ceil(cs.curves.distance(p, q) / spacing), 1)
        out.append(cs.curves.along(p, q, np.arange(1, n + 1) / n))
    return np.concatenate(out)


def _all_free(occ, fp: Footprint, poses: np.ndarray) -> bool:
    params = fp.kernel_params()
    return all(pose_is_free_exact(occ, params, *p) for p in poses)


# ------------------------------------------------------------------ the state checker


@pytest.mark.parametrize("fp_name", list(FOOTPRINTS))
def test_numpy_checker_is_the_exact_rule(fp_name):
    fp = FOOTPRINTS[fp_name]
    rng = np.random.default_rng(list(FOOTPRINTS).index(fp_name))
    occ = rng.random((24, 32)) < 0.12
    free = FootprintChecker(occ, fp)
    params = fp.kernel_params()
    poses = np.column_stack([
        rng.uniform(-1.0, 33.0, 4000), rng.uniform(-1.0, 25.0, 4000),
        rng.uniform(-math.pi, math.pi, 4000),
    ])  # fmt: skip
    ours = np.array([free(*p) for p in poses])
    exact = np.array([pose_is_free_exact(occ, params, *p) for p in poses])
    np.testing.assert_array_equal(ours, exact)
    assert 0.05 < ours.mean() < 0.95  # both answers are well represented


def test_numpy_checker_counts_contact_as_collision():
    occ = np.zeros((10, 10), dtype=bool)
    occ[5, 6] = True  # the square [6, 7] x [5, 6]
    rect = Footprint.rectangle(2.0, 1.0)  # axis-aligned at theta = 0: exact arithmetic
    disc = Footprint.disc(1.0)
    cases = [
        (rect, (5.0, 5.5, 0.0)),  # front edge x = 6 touches the cell's left edge
        (rect, (4.999, 5.5, 0.0)),  # a gap
        (rect, (5.0, 4.5, 0.0)),  # corner (6, 5) touches the cell's corner
        (rect, (5.0, 4.4, 0.0)),  # corner below it: a gap
        (rect, (1.0, 5.0, 0.0)),  # back edge on the map's border x = 0
        (disc, (5.0, 5.5, 0.0)),  # touches at (6, 5.5)
        (disc, (6.5, 7.0, 0.0)),  # touches the cell's bottom edge y = 6
        (disc, (9.0, 5.0, 0.0)),  # touches the border x = 10
    ]
    for fp, pose in cases:
        want = pose_is_free_exact(occ, fp.kernel_params(), *pose)
        assert FootprintChecker(occ, fp)(*pose) == want, (fp, pose)
    assert [FootprintChecker(occ, fp)(*pose) for fp, pose in cases] == [
        False, True, False, True, False, False, False, False,
    ]  # fmt: skip


# ------------------------------------------------------------------ the motion validator


@pytest.mark.parametrize("steering", STEERINGS)
def test_motions_are_checked_at_the_check_step(steering, monkeypatch):
    problem = CarProblem(
        GridMap(np.zeros((48, 48), dtype=bool)), (10.0, 10.0, 0.0), (30, 30, 1.0),
        _robot(steering),
    )  # fmt: skip
    seen: list = []
    plain = FootprintChecker.__call__

    def recording(self, x, y, theta):
        seen.append((x, y, theta))
        return plain(self, x, y, theta)

    monkeypatch.setattr(FootprintChecker, "__call__", recording)
    stats = CallbackStats()
    cs = car_space(problem, stats)
    ds = problem.robot.check_step
    assert cs.longest <= ds and cs.longest == pytest.approx(ds, rel=1e-9)
    rng = np.random.default_rng(3)
    for _ in range(20):
        a = (*rng.uniform(8, 40, 2), rng.uniform(-math.pi, math.pi))
        b = (*rng.uniform(8, 40, 2), rng.uniform(-math.pi, math.pi))
        d = cs.curves.distance(a, b)
        seen.clear()
        assert cs.si.checkMotion(cs.curves.state(a), cs.curves.state(b))
        n = math.ceil(d / ds)
        assert len(seen) == n  # the end and n - 1 states between, not the start
        want = cs.curves.along(a, b, np.arange(1, n + 1) / n)  # arc length j d / n
        got = np.array(sorted(seen, key=lambda p: np.argmin(np.abs(want - p).sum(axis=1))))
        np.testing.assert_allclose(got, want, atol=1e-9)
        # consecutive checks are at most ds apart in arc length
        assert d / n <= ds
    assert stats.motions == 20


# ------------------------------------------------------------------ the planners


@pytest.mark.parametrize("steering", STEERINGS)
@pytest.mark.parametrize("name", OMPL_CAR_PLANNERS)
def test_finds_a_free_path_between_the_poses(name, steering):
    problem = wall_gap(steering)
    res = solved(name, steering)
    assert res.planner == name and res.solved and res.success
    poses, path = res.poses, res.path_xy
    assert poses.dtype == np.float64 and poses.ndim == 2 and poses.shape[1] == 3
    assert poses[0].tolist() == list(problem.start)
    assert poses[-1].tolist() == list(problem.goal)
    assert path[0].tolist() == list(problem.start_xy)
    assert path[-1].tolist() == list(problem.goal_xy)
    # path_xy samples the curves: chords no longer than 0.25 cells, never longer in all
    chords = np.hypot(*np.diff(path, axis=0).T)
    assert chords.max() <= 0.25 + 1e-9
    assert chords.sum() <= res.cost + 1e-9
    assert chords.sum() >= 0.99 * res.cost
    occ = problem.map.occupancy
    # free where OMPL checked it, at the check step (what OMPL guarantees) ...
    assert _all_free(occ, ROBOT_FOOTPRINT, _curve_poses(problem, poses, problem.robot.check_step))
    # ... and in between: no footprint point moves over half a cell between two checks, so
    # at any pose the footprint eroded by a quarter cell (and a margin) is free
    eroded = Footprint.rectangle(3.0 - 0.6, 1.5 - 0.6, 0.75)
    assert _all_free(occ, eroded, _curve_poses(problem, poses, 0.05))
    # the cost is the sum of OMPL's steering lengths, never below the optimum's
    cs = car_space(problem, CallbackStats())
    assert res.cost == pytest.approx(cs.curves.length(poses), rel=0, abs=1e-9)
    kind, r = st.STEERING_KINDS[steering], problem.robot.turning_radius
    ours = [st.distance(kind, *p, *q, r) for p, q in zip(poses[:-1], poses[1:], strict=True)]
    assert sum(ours) <= res.cost + 1e-9  # ours are the optima
    assert sum(ours) == pytest.approx(res.cost, rel=1e-6)
    assert res.cost >= st.distance(kind, *problem.start, *problem.goal, r) - 1e-9
    assert res.cost >= 44.0  # the straight line is blocked: a detour through the gap
    # counts and trace, as the point adapter's
    assert res.samples == BUDGET.max_samples
    assert 1 <= res.first_solution_samples <= res.samples
    assert 0 <= res.first_solution_time_s <= res.time_s
    assert len(res.trace_samples) == len(res.trace_cost) >= 1
    assert np.all(np.diff(res.trace_cost) < 0) and res.trace_cost[-1] == res.cost
    assert 0 <= res.extras["callback_time_s"] <= res.time_s
    assert res.extras["state_checks"] > res.extras["motion_checks"] >= 1
    assert res.extras["ompl_version"] == importlib.metadata.version("ompl")
    assert res.extras["steering"] == steering
    assert res.extras["longest_valid_segment"] <= problem.robot.check_step
    assert res.to_dict()["poses"] == poses.tolist()


@pytest.mark.parametrize("name", OMPL_CAR_PLANNERS)
def test_same_seed_same_result(name):
    problem = wall_gap("dubins")
    planner = OmplCarPlanner(name)  # the default spec: k-nearest
    term = Termination(epsilon=None, max_samples=200 if "bit" not in name else 400)
    runs = [planner.solve(problem, np.random.default_rng(s), termination=term) for s in (5, 6, 5)]
    a, other, b = runs
    np.testing.assert_array_equal(a.poses, b.poses)
    np.testing.assert_array_equal(a.path_xy, b.path_xy)
    assert (a.samples, a.vertices, a.cost) == (b.samples, b.vertices, b.cost)
    np.testing.assert_array_equal(a.trace_samples, b.trace_samples)
    np.testing.assert_array_equal(a.trace_cost, b.trace_cost)
    assert a.extras["ompl_seed"] == b.extras["ompl_seed"] != other.extras["ompl_seed"]
    assert (a.vertices, a.extras["state_checks"]) != (
        other.vertices, other.extras["state_checks"],
    )  # fmt: skip
    assert a.extras["ompl_k_nearest"] is ("bit" not in name)


@pytest.mark.parametrize("name", OMPL_CAR_PLANNERS)
def test_a_budget_too_small_leaves_it_unsolved(name):
    res = OmplCarPlanner(name, FAST).solve(
        wall_gap("dubins"), np.random.default_rng(0), c_star=60.0,
        termination=Termination(max_samples=3),
    )  # fmt: skip
    assert not res.success and not res.solved and res.cost == math.inf
    assert res.poses.shape == (0, 3) and res.path_xy.shape == (0, 2)
    assert res.target_cost == pytest.approx(1.03 * 60.0)
    assert res.first_solution_samples is None and len(res.trace_cost) == 0


@pytest.mark.parametrize("name", OMPL_CAR_PLANNERS)
def test_the_target_cost_stops_the_run(name):
    problem = wall_gap("reeds-shepp")
    c_ref = solved(name, "reeds-shepp").cost
    term = Termination(epsilon=0.5, max_samples=5000)
    res = OmplCarPlanner(name, FAST).solve(
        problem, np.random.default_rng(0), c_star=c_ref, termination=term
    )
    assert res.success and res.cost <= 1.5 * c_ref
    assert res.target_cost == pytest.approx(1.5 * c_ref)
    assert res.samples < term.max_samples
    assert np.all(res.trace_cost[:-1] > res.target_cost)  # it stops at the first one
    assert res.trace_samples[-1] == res.samples


def test_the_sample_budget_and_the_time_limit_stop_the_run():
    problem = wall_gap("dubins")
    rrt = OmplCarPlanner("ompl-car-rrt-star", FAST)
    res = rrt.solve(problem, np.random.default_rng(1), termination=Termination(max_samples=150))
    assert res.samples == 150
    bit = OmplCarPlanner("ompl-car-bit-star")
    res = bit.solve(problem, np.random.default_rng(1), termination=Termination(max_samples=250))
    assert res.samples == 200  # whole batches of 100
    term = Termination(max_samples=10**7, time_limit_s=0.05)
    res = rrt.solve(problem, np.random.default_rng(2), termination=term)
    assert 1 <= res.samples < term.max_samples


@pytest.mark.parametrize("name", OMPL_CAR_PLANNERS)
def test_record_tree(name):
    problem = wall_gap("dubins")
    planner = OmplCarPlanner(name, FAST)
    term = Termination(epsilon=None, max_samples=200)
    res = planner.solve(problem, np.random.default_rng(4), termination=term, record_tree=True)
    plain = planner.solve(problem, np.random.default_rng(4), termination=term)
    assert plain.tree is None
    np.testing.assert_array_equal(res.poses, plain.poses)
    tree = res.tree
    assert tree.ndim == 3 and tree.shape[1:] == (2, 2)
    assert len(tree) == (res.vertices - 1) * TREE_CHORDS
    # the chords of one edge join up, and each edge starts at a vertex of the tree
    edges = tree.reshape(-1, TREE_CHORDS, 2, 2)
    np.testing.assert_array_equal(edges[:, 1:, 0], edges[:, :-1, 1])
    starts = {tuple(p) for p in edges[:, 0, 0].tolist()} | {tuple(problem.start_xy)}
    ends = {tuple(p) for p in edges[:, -1, 1].tolist()}
    assert starts <= ends | {tuple(problem.start_xy)}
    if res.solved:
        assert {tuple(p) for p in res.poses[1:-1, :2].tolist()} <= ends


def test_neighbour_rule_follows_the_config():
    problem = wall_gap("dubins")
    term = Termination(epsilon=None, max_samples=50)
    for rule, k_nearest in ((KNearestRule(), True), (RadiusRule(), False)):
        spec = PlannerSpec(rrt=RRTStarConfig(neighbours=rule, rewire_factor=1.2))
        for name in OMPL_CAR_PLANNERS:
            res = OmplCarPlanner(name, spec).solve(
                problem, np.random.default_rng(0), termination=term
            )
            want = k_nearest and "bit" not in name
            assert res.extras["ompl_k_nearest"] is want
            if want:  # OMPL's k = ceil(f e (1 + 1/3) log n), our car planner's
                assert res.extras["ompl_rewire_factor"] == 1.2


def test_errors():
    with pytest.raises(ConfigError, match="unknown OMPL car planner"):
        OmplCarPlanner("ompl-rrt-star")
    point = PlanningProblem(GridMap(np.zeros((16, 16), dtype=bool)), (2.5, 2.5), (12.5, 12.5))
    with pytest.raises(ConfigError, match="CarProblem"):
        OmplCarPlanner("ompl-car-rrt-star").solve(point, np.random.default_rng(0))

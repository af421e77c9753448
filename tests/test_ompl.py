"""The OMPL adapters (:mod:`rpnn.planning.ompl`): same problem, same result type as ours.

Small fixed maps (a 64 x 64 wall with a gap, an empty map, a pinch point, one CEMP map),
each OMPL planner checked against the oracle's ``c*`` and our collision rule; the
region variant stays in its region; seeding is deterministic within one process; a
generous epsilon stops early; bad names and missing regions are refused.
"""

from __future__ import annotations

import functools
import math
import sys

import numpy as np
import pytest

pytest.importorskip("ompl", reason="the OMPL planners need the ompl bindings (rpnn[ompl])")

from rpnn import oracle  # noqa: E402
from rpnn.errors import ConfigError, InvalidProblemError  # noqa: E402
from rpnn.geometry import path_is_free, segment_is_free  # noqa: E402
from rpnn.geometry.cells import point_cells  # noqa: E402
from rpnn.maps import GridMap, PlanningProblem  # noqa: E402
from rpnn.maps.families import generate_map, sample_problem  # noqa: E402
from rpnn.planners import make_planner  # noqa: E402
from rpnn.planning import (  # noqa: E402
    KNearestRule,
    PlannerSpec,
    PlanResult,
    RadiusRule,
    RRTStarConfig,
    Termination,
    gamma_star,
)
from rpnn.planning.ompl import (  # noqa: E402
    OMPL_PLANNERS,
    OmplPlanner,
    ompl_rewire_factor,
    region_occupancy,
)
from rpnn.planning.ompl.bindings import bindings  # noqa: E402

TERM = Termination(max_samples=5000)
REGION_RADIUS = 6.0


def _wall_gap() -> PlanningProblem:
    occ = np.zeros((64, 64), dtype=bool)
    occ[:, 31:33] = True
    occ[44:47, 31:33] = False  # a 3-cell gap low down
    return PlanningProblem(GridMap(occ), (8.5, 8.5), (56.5, 10.5))


def _empty() -> PlanningProblem:
    return PlanningProblem(GridMap(np.zeros((32, 48), dtype=bool)), (4.5, 27.5), (43.5, 4.5))


def _pinch() -> PlanningProblem:
    """The straight line runs through a pinch point, which no valid path may cross."""
    occ = np.zeros((32, 32), dtype=bool)
    occ[15, 15] = occ[16, 16] = True  # pinch at the grid point (16, 16)
    occ[:14, 15] = True  # walls to each side make the detour long but possible
    occ[18:, 16] = True
    return PlanningProblem(GridMap(occ), (10.5, 21.5), (21.5, 10.5))


def _cemp() -> PlanningProblem:
    grid = generate_map("forest", (64, 64), np.random.default_rng(11))
    return sample_problem(grid, np.random.default_rng(12))


PROBLEMS = {"wall-gap": _wall_gap, "empty": _empty, "pinch": _pinch, "cemp-forest": _cemp}


@functools.cache
def case(name: str):
    problem = PROBLEMS[name]()
    best = oracle.shortest_path(problem)
    occ = problem.map.occupancy
    # wider than the default (3 % of 64 is 2 cells): with uniform samples in the whole box,
    # MPT's protocol needs thousands of samples to thread a 4-cell corridor
    region = oracle.region_mask(occ, best.path_xy, REGION_RADIUS)
    return problem, best.cost, region


def _planner(name: str, problem_name: str) -> OmplPlanner:
    _, _, region = case(problem_name)
    return OmplPlanner(name, PlannerSpec(region=region))


@functools.cache
def solved(name: str, problem_name: str, seed: int = 0, c_star: bool = True) -> PlanResult:
    problem, cost, _ = case(problem_name)
    return _planner(name, problem_name).solve(
        problem, np.random.default_rng(seed), c_star=cost if c_star else None, termination=TERM
    )


def _length(path: np.ndarray) -> float:
    return float(np.hypot(*np.diff(path, axis=0).T).sum())


def check_result(
    res: PlanResult, name: str, problem: PlanningProblem, c_star: float, min_samples: int = 1
) -> None:
    assert res.planner == name
    assert res.solved, f"{name} found no path"
    path = res.path_xy
    assert path.dtype == np.float64 and path.ndim == 2 and path.shape[1] == 2
    assert path[0].tolist() == problem.start.tolist()
    assert path[-1].tolist() == problem.goal.tolist()
    assert path_is_free(problem.map.occupancy, path)
    assert res.cost == pytest.approx(_length(path), rel=0, abs=1e-9)
    assert res.cost >= c_star - 1e-9
    assert min_samples <= res.samples <= TERM.max_samples
    assert 1 <= res.vertices <= res.samples + 2  # BIT*: start, goal and its samples
    assert res.first_solution_samples is not None
    assert min_samples <= res.first_solution_samples <= res.samples
    assert 0 <= res.first_solution_time_s <= res.time_s
    ts, tc = res.trace_samples, res.trace_cost
    assert len(ts) == len(tc) >= 1
    assert np.all(np.diff(tc) < 0) and np.all(np.diff(ts) >= 0)
    assert ts[0] == res.first_solution_samples
    assert tc[-1] == res.cost
    assert 0 <= res.extras["callback_time_s"] <= res.time_s
    assert res.extras["motion_checks"] >= 1


@pytest.mark.parametrize("problem_name", list(PROBLEMS))
@pytest.mark.parametrize("name", OMPL_PLANNERS)
def test_finds_a_valid_path(name, problem_name):
    problem, c_star, _ = case(problem_name)
    res = solved(name, problem_name, c_star=False)
    trivial = problem_name == "empty"  # the start sees the goal
    # BIT* tries the start-goal edge before it draws a sample, and then knows it is optimal
    bit_free = trivial and name == "ompl-bit-star"
    check_result(res, name, problem, c_star, min_samples=0 if bit_free else 1)
    assert math.isnan(res.target_cost) and res.success
    if trivial:
        assert res.cost <= 1.05 * c_star
    if bit_free:
        assert res.samples == 0 and res.path_xy.shape == (2, 2)


def test_pinch_point_is_never_crossed():
    problem, c_star, _ = case("pinch")
    s, g = problem.start, problem.goal
    assert not segment_is_free(problem.map.occupancy, s[0], s[1], g[0], g[1])
    assert c_star > float(np.hypot(*(g - s))) + 1e-3  # the pinch forces a detour
    for name in OMPL_PLANNERS:
        assert path_is_free(problem.map.occupancy, solved(name, "pinch", c_star=False).path_xy)


@pytest.mark.parametrize("name", OMPL_PLANNERS)
def test_generous_epsilon_stops_early(name):
    for problem_name in ("wall-gap", "cemp-forest"):
        problem, c_star, region = case(problem_name)
        term = Termination(epsilon=0.5, max_samples=5000)
        res = _planner(name, problem_name).solve(
            problem, np.random.default_rng(2), c_star=c_star, termination=term
        )
        assert res.success and res.cost <= 1.5 * c_star
        assert res.samples < term.max_samples
        assert res.target_cost == pytest.approx(1.5 * c_star)
        # it stops at the first sample that reaches the target
        assert np.all(res.trace_cost[:-1] > res.target_cost)
        assert res.trace_samples[-1] == res.samples


@pytest.mark.parametrize("name", OMPL_PLANNERS)
def test_same_seed_same_result(name):
    problem, c_star, _ = case("cemp-forest")
    planner = _planner(name, "cemp-forest")
    runs = []
    for seed in (5, 6, 5):  # another seed in between: OMPL's global seed is set every run
        runs.append(
            planner.solve(problem, np.random.default_rng(seed), c_star=c_star, termination=TERM)
        )
    a, other, b = runs
    np.testing.assert_array_equal(a.path_xy, b.path_xy)
    assert (a.samples, a.vertices, a.cost) == (b.samples, b.vertices, b.cost)
    np.testing.assert_array_equal(a.trace_samples, b.trace_samples)
    np.testing.assert_array_equal(a.trace_cost, b.trace_cost)
    assert a.extras["ompl_seed"] == b.extras["ompl_seed"] != other.extras["ompl_seed"]
    assert not np.array_equal(a.path_xy, other.path_xy) or a.samples != other.samples


def test_region_variant_stays_in_its_region():
    problem, c_star, region = case("wall-gap")
    res = OmplPlanner("ompl-region-rrt-star", PlannerSpec(region=region)).solve(
        problem, np.random.default_rng(3), c_star=c_star, termination=TERM, record_tree=True
    )
    check_result(res, "ompl-region-rrt-star", problem, c_star)
    stay = ~region_occupancy(problem, region)  # region + start/goal cells, free
    assert stay.sum() <= region.sum() + 8
    edges = res.tree
    assert edges is not None and len(edges) == res.vertices - 1
    points = np.concatenate([edges.reshape(-1, 2), res.path_xy])
    for x, y in points:
        assert any(stay[r, c] for r, c in point_cells(stay.shape, x, y)), (x, y)
    assert all(segment_is_free(~stay, *e[0], *e[1]) for e in edges)


@pytest.mark.parametrize("name", OMPL_PLANNERS)
def test_record_tree(name):
    problem, c_star, _ = case("cemp-forest")
    planner = _planner(name, "cemp-forest")
    term = Termination(max_samples=800)
    res = planner.solve(problem, np.random.default_rng(4), termination=term, record_tree=True)
    plain = planner.solve(problem, np.random.default_rng(4), termination=term)
    assert plain.tree is None
    np.testing.assert_array_equal(res.path_xy, plain.path_xy)
    edges = res.tree
    assert edges.ndim == 3 and edges.shape[1:] == (2, 2) and len(edges) == res.vertices - 1
    occ = problem.map.occupancy
    assert all(segment_is_free(occ, *e[0], *e[1]) for e in edges)
    if res.solved:
        nodes = {tuple(p) for p in edges.reshape(-1, 2).tolist()}
        assert all(tuple(v) in nodes for v in res.path_xy[:-1].tolist())


@pytest.mark.parametrize("name", OMPL_PLANNERS)
def test_without_c_star_uses_the_whole_budget(name):
    problem, _, _ = case("wall-gap")
    term = Termination(max_samples=600)
    res = _planner(name, "wall-gap").solve(problem, np.random.default_rng(7), termination=term)
    assert res.samples == term.max_samples
    assert res.success == res.solved


def test_time_limit_stops_the_run():
    problem, _, _ = case("wall-gap")
    term = Termination(max_samples=10**7, time_limit_s=0.05)
    res = OmplPlanner("ompl-rrt-star").solve(problem, np.random.default_rng(0), termination=term)
    assert 1 <= res.samples < term.max_samples


def test_bit_star_counts_samples_in_batches():
    problem, _, _ = case("cemp-forest")
    res = OmplPlanner("ompl-bit-star").solve(
        problem, np.random.default_rng(1), termination=Termination(max_samples=750)
    )
    assert res.samples == 700  # 7 whole batches of 100 fit a budget of 750
    assert res.trace_samples.size and np.all(res.trace_samples % 100 == 0)
    assert res.extras["state_checks"] >= 700  # every sample is validity-checked


def test_rewire_factor_gives_our_radius():
    h, w = 64, 96
    for free in (0.3, 0.75, 1.0):
        for factor in (1.0, 1.5):
            ours = factor * gamma_star(free * h * w)
            ompl = ompl_rewire_factor(factor, free) * math.sqrt(2 * 1.5 * h * w / math.pi)
            assert ompl == pytest.approx(ours, rel=1e-12)


def test_parameters_follow_the_spec():
    problem, c_star, _ = case("wall-gap")
    spec = PlannerSpec(rrt=RRTStarConfig(step=5.0, goal_radius=4.0))
    res = OmplPlanner("ompl-rrt-star", spec).solve(
        problem, np.random.default_rng(0), c_star=c_star, termination=TERM, record_tree=True
    )
    assert res.solved
    lengths = np.hypot(*(res.tree[:, 1] - res.tree[:, 0]).T)
    assert lengths.max() <= 5.0 + 1e-9  # range = step
    assert np.hypot(*(res.path_xy[-1] - res.path_xy[-2])) <= 4.0 + 1e-9  # goal radius


def test_neighbour_rule_follows_the_config():
    problem, c_star, _ = case("wall-gap")
    for rule, k_nearest in ((KNearestRule(), True), (RadiusRule(), False)):
        spec = PlannerSpec(rrt=RRTStarConfig(neighbours=rule))
        for name, want in (("ompl-rrt-star", k_nearest), ("ompl-bit-star", False)):
            res = OmplPlanner(name, spec).solve(
                problem, np.random.default_rng(0), c_star=c_star, termination=TERM
            )
            assert res.extras["ompl_k_nearest"] is want
            if want:  # OMPL's k_rrt = f e (1 + 1/d) is ours for the same factor
                assert res.extras["ompl_rewire_factor"] == spec.rrt.rewire_factor


def test_registry_builds_the_adapters():
    _, _, region = case("wall-gap")
    for name in OMPL_PLANNERS:
        planner = make_planner(name, PlannerSpec(region=region))
        assert isinstance(planner, OmplPlanner) and planner.name == name


def test_errors():
    with pytest.raises(ConfigError, match="unknown OMPL planner"):
        OmplPlanner("ompl-prm")
    with pytest.raises(ConfigError, match="needs a region"):
        OmplPlanner("ompl-region-rrt-star")
    with pytest.raises(ConfigError, match="needs a region"):
        make_planner("ompl-region-rrt-star")
    problem, _, _ = case("wall-gap")
    bad = OmplPlanner("ompl-region-rrt-star", PlannerSpec(region=np.ones((8, 8), dtype=bool)))
    with pytest.raises(InvalidProblemError, match="shape"):
        bad.solve(problem, np.random.default_rng(0))
    empty = OmplPlanner("ompl-region-rrt-star", PlannerSpec(region=np.zeros((64, 64), bool)))
    with pytest.raises(InvalidProblemError, match="no free cell"):
        empty.solve(problem, np.random.default_rng(0))


def test_missing_bindings_say_how_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "ompl", None)  # an import of it now fails
    bindings.cache_clear()
    try:
        with pytest.raises(ConfigError, match=r"pip install 'rpnn\[ompl\]'"):
            OmplPlanner("ompl-rrt-star")
    finally:
        bindings.cache_clear()


def test_ompl_log_level_is_restored():
    from ompl import util as ou

    before = ou.getLogLevel()
    solved("ompl-rrt-star", "empty", seed=9)
    assert ou.getLogLevel() == before

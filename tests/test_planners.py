"""Planners: the compiled RRT* kernel against a plain reference, the contract every planner
keeps, and a small statistical sanity check.

* Kernel vs reference: :func:`rpnn.planning._rrt_kernel.extend` and
  :func:`reference.rrt_star_slow.run_reference` (brute force, exact rational collision
  rule) get the same samples (each sampler's ``draw``, and adversarial sequences: samples
  at vertices, on walls, on the map border, at pinch points and corners, inside
  obstacles) and must build the same tree, goal set, best cost and sample counts. The
  k-d tree's queries (:mod:`rpnn.planning._kdtree`) are checked against brute force.
* Contract: every planner of :data:`rpnn.planners.PLANNERS` on the same fixed 64 x 64
  problems (a wall with a gap and one map per CEMP family), checked against the oracle's
  ``c*`` and both collision rules.
* Statistics (fixed seeds): the ground-truth region makes region-rrt-star reliable and
  lean on a narrow-gap map.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass, field

import numpy as np
import pytest

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference import rrt_star_slow, visgraph_slow
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference import rrt_star_slow, visgraph_slow

from rpnn import oracle
from rpnn.errors import ConfigError
from rpnn.geometry import path_is_free, segment_is_free
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.families import CEMP_FAMILIES, generate_map, sample_problem
from rpnn.planners import PLANNERS, make_planner
from rpnn.planning import (
    InformedSampler,
    KNearestRule,
    PlannerSpec,
    PlanResult,
    RadiusRule,
    RegionInformedSampler,
    RegionSampler,
    RRTStar,
    RRTStarConfig,
    Termination,
    UniformSampler,
    _kdtree,
    gamma_star,
)
from rpnn.planning import _rrt_kernel as kernel

#: The point robot's planners (the car's have their own suite, tests/test_car_planners.py).
POINT_PLANNERS = [n for n, e in PLANNERS.items() if e.space == "r2"]

# ============================================================ kernel vs plain reference


def _blocks_map() -> np.ndarray:
    rng = np.random.default_rng(3)
    occ = np.zeros((24, 32), dtype=bool)
    for _ in range(16):
        r, c = int(rng.integers(0, 24)), int(rng.integers(0, 32))
        h, w = (int(v) for v in rng.integers(1, 5, size=2))
        occ[r : r + h, c : c + w] = True
    return occ


def _wall_gap_map() -> np.ndarray:
    occ = np.zeros((24, 32), dtype=bool)
    occ[:, 15:17] = True
    occ[14:16, 15:17] = False  # a 2-cell gap
    occ[4:7, 22:25] = True
    return occ


def _pinch_map() -> np.ndarray:
    """A staircase of cells meeting only at pinch points, one cell of it missing."""
    occ = np.zeros((24, 32), dtype=bool)
    for r in range(24):
        if r != 12:
            occ[r, 6 + r] = True
    occ[3, 2] = occ[4, 3] = True  # loose pinch pairs
    occ[18, 25] = occ[19, 24] = True
    occ[8:10, 24:26] = True
    return occ


@dataclass(frozen=True, eq=False)
class SmallCase:
    problem: PlanningProblem
    rule: visgraph_slow.ExactRule
    region: np.ndarray


@functools.cache
def small_case(name: str) -> SmallCase:
    if name == "blocks":
        grid = GridMap(_blocks_map())
        problem = sample_problem(grid, np.random.default_rng(5), min_distance_fraction=0.6)
    elif name == "wall-gap":
        problem = PlanningProblem(GridMap(_wall_gap_map()), (4.5, 4.5), (27.5, 4.5))
    else:
        problem = PlanningProblem(GridMap(_pinch_map()), (2.5, 20.5), (29.5, 2.5))
    occ = problem.map.occupancy
    best = oracle.shortest_path(problem)
    region = oracle.region_mask(occ, best.path_xy, 2.0)
    return SmallCase(problem, visgraph_slow.ExactRule(occ), region)


SMALL_MAPS = ["blocks", "wall-gap", "pinch"]

#: (step, radius-rule factor over gamma*, k-nearest constant k_rrt, goal radius). With a few
#: hundred vertices on these maps the radius min(gamma sqrt(log n / n), step) falls below the
#: step for "default" and "short"; "wide" keeps r = step (many near vertices). The k-nearest
#: constants make k = ceil(k_rrt log n) cut the vertices within the step for "default" and
#: "short" late in a run; early on (and mostly for "wide") the step cuts them.
PARAMS = {
    "default": (4.0, 0.5, 1.5, 3.0),
    "short": (2.5, 0.15, 0.5, 2.0),
    "wide": (5.0, 40.0, 12.0, 4.0),
}
RULES = ["radius", "k-nearest"]


@dataclass(frozen=True)
class Neighbours:
    """A neighbour rule as the kernel takes it: name, kernel code and constant."""

    name: str
    coeff: float

    @property
    def code(self) -> int:
        return kernel.RULE_KNEAREST if self.name == "k-nearest" else kernel.RULE_RADIUS


def neighbours_for(occ: np.ndarray, params: str, rule: str) -> Neighbours:
    _, factor, k_const, _ = PARAMS[params]
    if rule == "k-nearest":
        return Neighbours(rule, k_const)
    return Neighbours(rule, factor * gamma_star(float((~occ).sum())))


def new_tree(problem: PlanningProblem, capacity: int, goal_radius: float, target=-np.inf):
    """A tree holding the root, set up as :meth:`RRTStar.solve` does."""
    tree = kernel.new_tree(capacity)
    start, goal = problem.start, problem.goal
    occ = problem.map.occupancy
    kernel.add_root(tree, occ, start[0], start[1], goal[0], goal[1], goal_radius, target)
    return tree


def run_kernel(problem, tree, samples, step, nb: Neighbours, goal_radius, target=-np.inf) -> int:
    goal = problem.goal
    return int(
        kernel.extend(
            tree,
            problem.map.occupancy,
            np.ascontiguousarray(samples, dtype=np.float64),
            goal[0],
            goal[1],
            step,
            nb.code,
            nb.coeff,
            goal_radius,
            target,
        )
    )


def run_ref(case: SmallCase, samples, step, nb: Neighbours, goal_radius, target=-np.inf) -> dict:
    problem = case.problem
    occ = problem.map.occupancy
    return rrt_star_slow.run_reference(
        occ, problem.start, problem.goal, samples, step, nb.coeff, goal_radius, target,
        case.rule, neighbours=nb.name,
    )  # fmt: skip


def sampler_for(source: str, case: SmallCase):
    return {
        "uniform": UniformSampler(),
        "goal-bias": UniformSampler(goal_bias=0.2),
        "region": RegionSampler(case.region, bias=0.7),
        "informed": InformedSampler(),
        "region-informed": RegionInformedSampler(case.region, bias=0.7),
    }[source]


def kernel_with_sampler(case, source, m, step, nb, goal_radius, seed, batch=32):
    """Draw in batches with the kernel's current best cost, as ``solve`` does."""
    problem = case.problem
    draw = sampler_for(source, case).bind(problem).draw
    rng = np.random.default_rng(seed)
    tree = new_tree(problem, m + 1, goal_radius)
    drawn = []
    while tree.samples < m:
        pts = draw(rng, min(batch, m - tree.samples), tree.best_cost)
        drawn.append(pts.copy())
        run_kernel(problem, tree, pts, step, nb, goal_radius)
    return tree, np.concatenate(drawn)


def adversarial_samples(case: SmallCase, step, nb, goal_radius, seed) -> np.ndarray:
    """Uniform samples, then points that hit special cases of the iteration.

    Exactly at existing vertices and within ``EPS`` of them (skipped), midpoints of vertex
    pairs (nearest ties), beyond a vertex on its parent's line (near-equal costs), pinch
    points and convex corners (exactly and a quarter cell off), on obstacle edges, on the
    map border, at cell centres inside obstacles, the start and the goal. Special points
    are dyadic, so the float kernel and the exact rule see the same points.
    """
    problem, rule = case.problem, case.rule
    occ = problem.map.occupancy
    h, w = occ.shape
    rng = np.random.default_rng(seed)
    free = np.argwhere(~occ)

    def uniform(k):
        cells = free[rng.integers(0, len(free), k)]
        return np.stack([cells[:, 1] + rng.random(k), cells[:, 0] + rng.random(k)], axis=1)

    base = uniform(120)
    pre = run_ref(case, base, step, nb, goal_radius)
    xy, parent = pre["xy"], pre["parent"]
    extra = [xy[::3], xy[1::7] + [5e-13, -2e-13]]  # at vertices, and within EPS of them
    child = np.arange(1, len(xy))
    extra.append(0.5 * (xy[child] + xy[parent[child]])[::2])  # edge midpoints
    # beyond a vertex on the line from its parent: near-equal costs through either
    extra.append((xy[child] + 0.5 * (xy[child] - xy[parent[child]]))[1::2])
    i, j = rng.integers(0, len(xy), (2, 40))
    extra.append(0.5 * (xy[i] + xy[j]))
    specials = np.array(rule.pinch_points + rule.convex_corners()[::3], dtype=np.float64)
    extra.append(specials)
    for off in ((0.25, 0.25), (-0.25, 0.25), (0.25, -0.25), (-0.25, -0.25)):
        extra.append(specials[:: max(1, len(specials) // 12)] + off)
    occ_rc = np.argwhere(occ)
    pick = occ_rc[rng.integers(0, len(occ_rc), 30)].astype(np.float64)
    frac = rng.choice([0.25, 0.5, 0.75], size=len(pick))
    r, c = pick[:, 0], pick[:, 1]
    extra += [  # on the four edges of obstacle cells, and their centres
        np.stack([c, r + frac], 1),
        np.stack([c + 1, r + frac], 1),
        np.stack([c + frac, r], 1),
        np.stack([c + frac, r + 1], 1),
        np.stack([c + 0.5, r + 0.5], 1)[:8],
    ]
    t = rng.integers(0, 4 * min(h, w), 12) / 4.0
    extra += [
        np.stack([np.zeros(12), t], 1),
        np.stack([np.full(12, float(w)), t], 1),
        np.stack([t, np.zeros(12)], 1),
        np.stack([t, np.full(12, float(h))], 1),
    ]
    extra.append(np.array([problem.start, problem.goal]))
    extra = np.concatenate(extra)
    extra = extra[rng.permutation(len(extra))]
    mixed = np.concatenate([extra, uniform(len(extra) // 3)])
    return np.concatenate([base, mixed[rng.permutation(len(mixed))]])


def assert_same_run(tree: kernel.Tree, ref: dict, goal: np.ndarray) -> None:
    n = tree.n_vertices
    assert n == len(ref["xy"])
    np.testing.assert_array_equal(tree.xy[:n], ref["xy"])  # same float operations
    np.testing.assert_array_equal(tree.parent[:n], ref["parent"])
    np.testing.assert_allclose(tree.cost[:n], ref["cost"], rtol=0, atol=1e-9)
    assert tree.samples == ref["consumed"]
    n_goal = int(tree.ints[kernel.N_GOAL])
    assert tree.goal_nodes[:n_goal].tolist() == ref["goal_nodes"]
    assert (tree.best_goal if tree.best_goal is not None else -1) == ref["best_node"]
    assert (tree.first_solution if tree.first_solution is not None else -1) == ref[
        "first_solution_sample"
    ]
    if math.isinf(ref["best_cost"]):
        assert math.isinf(tree.best_cost)
    else:
        assert tree.best_cost == pytest.approx(ref["best_cost"], abs=1e-9)
        ref_path = rrt_star_slow.path_to(ref, ref["best_node"], goal)
        np.testing.assert_array_equal(tree.path_to(tree.best_goal, goal), ref_path)
    trace_samples, trace_cost = tree.trace()
    assert trace_samples.tolist() == ref["trace_samples"]
    np.testing.assert_allclose(trace_cost, ref["trace_cost"], rtol=0, atol=1e-9)


KERNEL_CASES = [
    ("uniform", "default"),
    ("uniform", "wide"),
    ("goal-bias", "short"),
    ("region", "default"),
    ("informed", "wide"),
    ("region-informed", "short"),
    ("adversarial", "default"),
    ("adversarial", "wide"),
    ("adversarial", "short"),
]


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("map_name", SMALL_MAPS)
@pytest.mark.parametrize(("source", "params"), KERNEL_CASES)
def test_kernel_matches_reference(map_name, source, params, rule):
    case = small_case(map_name)
    problem = case.problem
    occ = problem.map.occupancy
    step, _, _, goal_radius = PARAMS[params]
    nb = neighbours_for(occ, params, rule)
    seed = 11 * SMALL_MAPS.index(map_name) + len(source)
    if source == "adversarial":
        samples = adversarial_samples(case, step, nb, goal_radius, seed)
        tree = new_tree(problem, len(samples) + 1, goal_radius)
        cuts = [0, 1, 8, 57, 120, 121, 200, len(samples)]  # uneven calls carry state over
        for a, b in zip(cuts[:-1], cuts[1:], strict=True):
            assert run_kernel(problem, tree, samples[a:b], step, nb, goal_radius) == b - a
    else:
        tree, samples = kernel_with_sampler(case, source, 300, step, nb, goal_radius, seed)
    ref = run_ref(case, samples, step, nb, goal_radius)
    assert_same_run(tree, ref, problem.goal)
    st = ref["stats"]
    if rule == "radius":
        n = len(ref["xy"]) + 1.0
        radius = nb.coeff * math.sqrt(math.log(n) / n)
        assert (radius >= step) == (params == "wide")  # both sides of min(., step) are covered
    else:  # both sides of "k nearest within step": k binds, the step binds
        assert st["step_bound"] > 0 and (params == "wide" or st["k_bound"] > 0)
    # the comparison means something only if every branch ran
    assert math.isfinite(ref["best_cost"]) and len(ref["trace_cost"]) >= 1
    assert st["steered"] > 0 and st["blocked"] > 0 and st["other_parent"] > 0
    assert st["rewired"] > 0
    if params == "default":  # samples joined through a near vertex, the nearest hidden
        assert st["hidden_nearest"] > 0
    if source == "adversarial":
        assert st["at_vertex"] > 0 and st["nearest_ties"] > 0


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("map_name", SMALL_MAPS)
def test_kernel_stops_at_target_like_reference(map_name, rule):
    case = small_case(map_name)
    problem = case.problem
    occ = problem.map.occupancy
    step, _, _, goal_radius = PARAMS["default"]
    nb = neighbours_for(occ, "default", rule)
    rng = np.random.default_rng(40 + SMALL_MAPS.index(map_name))
    samples = UniformSampler().bind(problem).draw(rng, 500, math.inf)
    full = run_ref(case, samples, step, nb, goal_radius)
    trace = full["trace_cost"]
    assert len(trace) >= 2, "the run must improve at least once after its first solution"
    k = len(trace) // 2
    target = 0.5 * (trace[k - 1] + trace[k])  # reached at the k-th improvement
    ref = run_ref(case, samples, step, nb, goal_radius, target)
    assert ref["consumed"] == full["trace_samples"][k] < len(samples)
    assert ref["best_cost"] <= target < ref["trace_cost"][-2]
    tree = new_tree(problem, len(samples) + 1, goal_radius, target)
    consumed = run_kernel(problem, tree, samples, step, nb, goal_radius, target)
    assert consumed == ref["consumed"]
    assert_same_run(tree, ref, problem.goal)
    # a target equal to a reached cost stops there ("<=")
    exact = run_ref(case, samples, step, nb, goal_radius, trace[k])
    assert exact["consumed"] == full["trace_samples"][k]
    tree = new_tree(problem, len(samples) + 1, goal_radius, trace[k])
    assert run_kernel(problem, tree, samples, step, nb, goal_radius, trace[k]) == exact["consumed"]
    assert_same_run(tree, exact, problem.goal)


def _indexed(points: np.ndarray) -> kernel.Tree:
    tree = kernel.new_tree(len(points))
    for x, y in points:
        kernel.add_vertex(tree, x, y, -1, 0.0)
    return tree


def _index_points(rng) -> np.ndarray:
    """A sparse field, a dense cluster (the piled-up samples of a wrong region) and a
    lattice (exact distance ties), shuffled as samples arrive."""
    sparse = rng.random((300, 2)) * [256.0, 192.0]
    cluster = 100.0 + rng.random((1500, 2)) * 3.0
    lattice = np.stack(np.meshgrid(np.arange(20.0, 40.0), np.arange(150.0, 170.0)), -1)
    pts = np.concatenate([sparse, cluster, lattice.reshape(-1, 2)])
    return pts[rng.permutation(len(pts))]


def test_spatial_index_queries_match_brute_force():
    """nearest, k-nearest within a cap and radius sets against brute force (ties by index)."""
    rng = np.random.default_rng(8)
    pts = _index_points(rng)
    tree = _indexed(pts)
    xy, kd, near, near_d2 = tree.xy, tree.index, tree.near, tree.near_d2
    assert kd.n_nodes[0] > 2 * len(pts) // _kdtree.LEAF_SIZE  # the index split
    queries = np.concatenate([
        rng.random((60, 2)) * [256.0, 192.0],
        100.0 + rng.random((60, 2)) * 3.0,  # inside the cluster
        np.array([[25.5, 155.5], [30.0, 160.5], [0.0, 0.0], [-50.0, 300.0]]),  # ties, outside
    ])  # fmt: skip
    index = np.arange(len(pts))
    for qx, qy in queries:
        d2 = (xy[:, 0] - qx) ** 2 + (xy[:, 1] - qy) ** 2
        by_key = np.lexsort((index, d2))  # (squared distance, index)
        assert _kdtree.nearest(xy, qx, qy, *kd) == by_key[0]
        for kmax, cap in ((1, 20.0), (7, 20.0), (61, 20.0), (61, 1.0), (400, 6.0)):
            k = _kdtree.k_nearest(xy, qx, qy, kmax, cap * cap, near, near_d2, *kd)
            want = [v for v in by_key[:kmax] if d2[v] <= cap * cap]
            assert sorted(near[:k].tolist()) == sorted(want)
        for r in (0.5, 4.0, 30.0):
            k = _kdtree.in_radius(xy, qx, qy, r * r, near, *kd)
            assert sorted(near[:k].tolist()) == np.flatnonzero(d2 <= r * r).tolist()


def test_near_set_is_bounded_under_any_density():
    """k-nearest keeps ceil(k_rrt log n) neighbours in a dense cluster; the radius rule holds
    every vertex of it (what made a wrong region slow)."""
    rng = np.random.default_rng(9)
    pts = _index_points(rng)
    tree = _indexed(pts)
    n = float(len(pts) + 1)
    k_rrt = KNearestRule().kernel_args(1.5, 256.0 * 192.0)[1]
    k_cluster = kernel.neighbours(tree, 101.5, 101.5, kernel.RULE_KNEAREST, k_rrt, 20.0, n)
    assert k_cluster == math.ceil(k_rrt * math.log(n))
    assert np.all(np.diff(tree.near[:k_cluster]) > 0)  # ascending vertex index
    gamma = RadiusRule().kernel_args(1.5, 256.0 * 192.0)[1]
    k_radius = kernel.neighbours(tree, 101.5, 101.5, kernel.RULE_RADIUS, gamma, 20.0, n)
    assert k_radius >= 1500 > 20 * k_cluster


@dataclass(frozen=True, eq=False)
class RecordingSampler:
    """Wraps a sampler and keeps every batch it draws."""

    inner: object
    log: list = field(default_factory=list)
    name: str = "recording"

    def bind(self, problem):
        bound, log = self.inner.bind(problem), self.log

        class Bound:
            def draw(self, rng, n, c_best):
                pts = bound.draw(rng, n, c_best)
                log.append(pts.copy())
                return pts

        return Bound()


@pytest.mark.parametrize("rule", [RadiusRule(), KNearestRule()])
@pytest.mark.parametrize("map_name", SMALL_MAPS)
@pytest.mark.parametrize("source", ["uniform", "informed", "region"])
def test_solve_matches_reference_on_its_samples(map_name, source, rule):
    """RRTStar.solve wires the kernel as the reference says (root, rule, target, stop)."""
    case = small_case(map_name)
    problem = case.problem
    occ = problem.map.occupancy
    cfg = RRTStarConfig(step=4.0, rewire_factor=1.1, goal_radius=3.0, batch=16, neighbours=rule)
    rec = RecordingSampler(sampler_for(source, case))
    term = Termination(epsilon=0.1, max_samples=400)
    c_star = oracle.shortest_path(problem).cost
    res = RRTStar(rec, cfg).solve(
        problem, np.random.default_rng(7), c_star=c_star, termination=term
    )
    samples = np.concatenate(rec.log)
    if isinstance(rule, RadiusRule):
        nb = Neighbours("radius", cfg.rewire_factor * gamma_star(float((~occ).sum())))
    else:  # OMPL's constant
        nb = Neighbours("k-nearest", cfg.rewire_factor * math.e * 1.5)
    ref = run_ref(case, samples, cfg.step, nb, cfg.goal_radius, term.target(c_star))
    assert res.samples == ref["consumed"]
    assert res.vertices == len(ref["xy"])
    assert res.first_solution_samples == (
        ref["first_solution_sample"] if ref["first_solution_sample"] > 0 else None
    )
    assert res.trace_samples.tolist() == ref["trace_samples"]
    if ref["best_node"] >= 0:
        ref_path = rrt_star_slow.path_to(ref, ref["best_node"], problem.goal)
        np.testing.assert_array_equal(res.path_xy, ref_path)
        assert res.success == (ref["best_cost"] <= term.target(c_star))
    else:
        assert not res.solved


# ==================================================================== planner contract

CLI_KEYS = {
    "success",
    "cost",
    "path",
    "samples",
    "vertices",
    "time_s",
    "first_solution_samples",
    "first_solution_time_s",
    "planner",
    "seed",
}


@dataclass(frozen=True, eq=False)
class Case:
    problem: PlanningProblem
    c_star: float
    region: np.ndarray
    rule: visgraph_slow.ExactRule


def _wall_gap_64() -> PlanningProblem:
    occ = np.zeros((64, 64), dtype=bool)
    occ[:, 31:33] = True
    occ[44:47, 31:33] = False  # a 3-cell gap low down
    return PlanningProblem(GridMap(occ), (8.5, 8.5), (56.5, 10.5))


PROBLEMS = ["wall-gap", *CEMP_FAMILIES]


@functools.cache
def case(name: str) -> Case:
    if name == "wall-gap":
        problem = _wall_gap_64()
    else:
        i = list(CEMP_FAMILIES).index(name)
        grid = generate_map(name, (64, 64), np.random.default_rng(1000 + i))
        problem = sample_problem(grid, np.random.default_rng(2000 + i))
    occ = problem.map.occupancy
    best = oracle.shortest_path(problem)
    region = oracle.region_mask(occ, best.path_xy, oracle.default_region_radius(occ.shape))
    return Case(problem, best.cost, region, visgraph_slow.ExactRule(occ))


def _skip_unavailable(name: str) -> None:
    if name.startswith("ompl"):
        pytest.importorskip("ompl", reason=f"{name} needs the OMPL Python bindings (ompl)")
        try:
            import rpnn.planning.ompl  # noqa: F401
        except Exception as exc:  # the adapter is being written alongside these tests
            pytest.skip(f"{name}: rpnn.planning.ompl is missing or fails to import ({exc!r})")


def planner(name: str, c: Case):
    _skip_unavailable(name)
    return make_planner(name, PlannerSpec(region=c.region))


DEFAULT_TERM = Termination()  # paper: 1.03 c*, 5 000 samples


@functools.cache
def solved(name: str, problem: str, seed: int = 0) -> PlanResult:
    c = case(problem)
    return planner(name, c).solve(
        c.problem, np.random.default_rng(seed), c_star=c.c_star, termination=DEFAULT_TERM, seed=seed
    )


def check_contract(res: PlanResult, name: str, c: Case, term: Termination, c_star) -> None:
    problem = c.problem
    assert isinstance(res, PlanResult)
    assert res.planner == name
    assert 1 <= res.samples <= term.max_samples
    assert 1 <= res.vertices <= res.samples + 1
    assert res.time_s >= 0
    target = term.target(c_star)
    path = res.path_xy
    if not res.solved:
        assert math.isinf(res.cost) and path.shape == (0, 2)
        assert not res.success
        assert res.first_solution_samples is None and len(res.trace_cost) == 0
        return
    assert path.ndim == 2 and path.shape[1] == 2 and len(path) >= 2 and path.dtype == np.float64
    assert path[0].tolist() == problem.start.tolist()
    assert path[-1].tolist() == problem.goal.tolist()
    assert path_is_free(problem.map.occupancy, path)
    assert c.rule.path_is_free(path)
    assert res.cost == pytest.approx(visgraph_slow.path_length(path), rel=0, abs=1e-9)
    assert res.cost >= c.c_star - 1e-9
    assert res.first_solution_samples is not None
    assert 1 <= res.first_solution_samples <= res.samples
    assert res.first_solution_time_s is not None and res.first_solution_time_s <= res.time_s
    ts, tc = res.trace_samples, res.trace_cost
    assert len(ts) == len(tc) >= 1
    assert np.all(np.diff(tc) <= 0) and np.all(np.diff(ts) >= 0)
    assert ts[0] == res.first_solution_samples and ts[-1] <= res.samples
    assert tc[-1] == pytest.approx(res.cost, rel=0, abs=1e-9)
    tt = res.trace_time_s  # planning time of each trace point
    assert len(tt) == len(ts) and np.all(np.diff(tt) >= 0)
    assert 0 <= tt[0] <= res.first_solution_time_s and tt[-1] <= res.time_s
    if math.isnan(target):
        assert res.success
    else:
        assert res.success == (res.cost <= target)
        assert res.target_cost == pytest.approx(target)
        if res.success:  # stops at the first sample that reaches the target
            assert np.all(tc[:-1] > target)
            assert res.samples == ts[-1]


@pytest.mark.parametrize("problem", PROBLEMS)
@pytest.mark.parametrize("name", POINT_PLANNERS)
def test_contract(name, problem):
    c = case(problem)
    res = solved(name, problem)
    check_contract(res, name, c, DEFAULT_TERM, c.c_star)
    assert res.seed == 0
    if not name.startswith("ompl"):
        # 5 000 samples solve every problem, except the maze for the planners without a
        # region: its start lies at the end of a 2-cell corridor, which takes them longer
        assert res.solved or (problem == "maze" and "region" not in name)


@pytest.mark.parametrize("name", POINT_PLANNERS)
def test_same_seed_same_result_other_seed_differs(name):
    differ = 0
    for problem in ("wall-gap", "narrow_gaps", "forest", "bugtrap"):
        c = case(problem)
        a = solved(name, problem, 0)
        b = planner(name, c).solve(
            c.problem, np.random.default_rng(0), c_star=c.c_star, termination=DEFAULT_TERM, seed=0
        )
        np.testing.assert_array_equal(a.path_xy, b.path_xy)
        assert (a.samples, a.vertices, a.cost) == (b.samples, b.vertices, b.cost)
        np.testing.assert_array_equal(a.trace_cost, b.trace_cost)
        other = solved(name, problem, 1)
        differ += a.samples != other.samples or not np.array_equal(a.path_xy, other.path_xy)
    assert differ >= 3


@pytest.mark.parametrize("name", POINT_PLANNERS)
def test_record_tree(name):
    c = case("forest")
    p = planner(name, c)
    term = Termination(max_samples=800)
    res = p.solve(
        c.problem, np.random.default_rng(3), c_star=c.c_star, termination=term, record_tree=True
    )
    plain = p.solve(c.problem, np.random.default_rng(3), c_star=c.c_star, termination=term)
    assert plain.tree is None
    np.testing.assert_array_equal(res.path_xy, plain.path_xy)  # recording changes nothing
    edges = res.tree
    assert edges.ndim == 3 and edges.shape[1:] == (2, 2) and edges.dtype == np.float64
    assert len(edges) == res.vertices - 1
    occ = c.problem.map.occupancy
    assert all(segment_is_free(occ, *e[0], *e[1]) for e in edges)
    nodes = {tuple(p) for p in edges.reshape(-1, 2).tolist()}
    assert all(tuple(v) in nodes for v in res.path_xy[:-1].tolist())


@pytest.mark.parametrize("name", POINT_PLANNERS)
def test_generous_epsilon_succeeds_early(name):
    for problem in ("wall-gap", "forest", "bugtrap"):
        c = case(problem)
        term = Termination(epsilon=0.5, max_samples=5000)
        res = planner(name, c).solve(
            c.problem, np.random.default_rng(2), c_star=c.c_star, termination=term
        )
        check_contract(res, name, c, term, c.c_star)
        assert res.success and res.cost <= 1.5 * c.c_star
        assert res.samples < term.max_samples


@pytest.mark.parametrize("name", POINT_PLANNERS)
def test_without_c_star_runs_the_whole_budget(name):
    c = case("spiral")
    term = Termination(max_samples=600)
    res = planner(name, c).solve(c.problem, np.random.default_rng(4), termination=term)
    check_contract(res, name, c, term, None)
    assert math.isnan(res.target_cost)
    assert res.samples == term.max_samples
    assert res.success == res.solved


@pytest.mark.parametrize("name", POINT_PLANNERS)
def test_to_dict_has_the_cli_keys(name):
    res = solved(name, "wall-gap")
    d = res.to_dict()
    assert CLI_KEYS <= set(d)
    json.dumps(d)  # JSON-ready
    assert d["planner"] == name and d["seed"] == 0 and d["samples"] == res.samples
    assert d["cost"] == res.cost and d["path"] == res.path_xy.tolist()
    assert d["success"] is res.success
    trace = res.to_dict(with_trace=True)["trace"]
    assert trace["cost"] == res.trace_cost.tolist()
    assert trace["samples"] == res.trace_samples.tolist()
    assert trace["time_s"] == res.trace_time_s.tolist()


@pytest.mark.parametrize("name", [n for n in POINT_PLANNERS if "region" in n])
def test_region_planner_without_region_is_a_config_error(name):
    _skip_unavailable(name)
    c = case("wall-gap")
    with pytest.raises(ConfigError, match="region"):
        make_planner(name, PlannerSpec()).solve(c.problem, np.random.default_rng(0))


def test_unknown_planner_lists_valid_names():
    with pytest.raises(ConfigError) as err:
        make_planner("rrt-starr")
    assert "rrt-starr" in str(err.value)
    assert all(name in str(err.value) for name in PLANNERS)


def test_unsolved_result_is_reported_as_such():
    c = case("maze")
    res = make_planner("rrt-star").solve(
        c.problem, np.random.default_rng(0), c_star=c.c_star, termination=Termination(max_samples=5)
    )
    check_contract(res, "rrt-star", c, Termination(max_samples=5), c.c_star)
    assert not res.solved and res.to_dict()["cost"] is None


# ============================================================ former defects (fixed)


def test_start_that_sees_the_goal_is_a_solution():
    occ = np.zeros((64, 64), dtype=bool)
    problem = PlanningProblem(GridMap(occ), (10.5, 10.5), (11.5, 10.5))  # c* = 1
    res = make_planner("rrt-star").solve(problem, np.random.default_rng(0), c_star=1.0)
    assert res.success and res.samples == 0
    np.testing.assert_array_equal(res.path_xy, [problem.start, problem.goal])


def test_goal_bias_path_has_no_repeated_vertex():
    c = case("wall-gap")
    res = RRTStar(UniformSampler(goal_bias=0.2)).solve(
        c.problem, np.random.default_rng(5), c_star=c.c_star
    )
    assert res.solved
    assert np.all(np.hypot(*np.diff(res.path_xy, axis=0).T) > 0)


# ========================================================================== statistics


def test_region_rrt_star_reliable_and_leaner_on_narrow_gaps():
    c = case("narrow_gaps")
    runs = {}
    for name in ("region-rrt-star", "rrt-star"):
        p = planner(name, c)
        runs[name] = [
            p.solve(
                c.problem, np.random.default_rng(seed), c_star=c.c_star, termination=DEFAULT_TERM
            )
            for seed in range(100, 120)
        ]
    region = runs["region-rrt-star"]
    assert sum(r.success for r in region) >= 19  # >= 95 % of 20 seeds within 5 000 samples
    assert np.median([r.vertices for r in region]) < np.median(
        [r.vertices for r in runs["rrt-star"]]
    )

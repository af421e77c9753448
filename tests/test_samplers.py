"""Samplers: free points inside the map, the right distributions, determinism, errors.

Freedom is checked with both :func:`rpnn.geometry.point_is_free` and the exact rational
rule of :mod:`reference.visgraph_slow`. Shares are checked against binomial bounds of five
standard deviations with fixed seeds, so the tests are deterministic and far from flaky.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import pytest

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference import visgraph_slow
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference import visgraph_slow

from rpnn import oracle
from rpnn.errors import ConfigError, InvalidProblemError, RpnnError
from rpnn.geometry import point_is_free
from rpnn.maps import GridMap, PlanningProblem
from rpnn.planning import (
    InformedSampler,
    RegionInformedSampler,
    RegionSampler,
    UniformSampler,
)
from rpnn.planning.guided_sampling import (
    AdaptiveShare,
    FixedShare,
    GuidedSampler,
    ProbabilitySampler,
)


@dataclass(frozen=True, eq=False)
class Case:
    problem: PlanningProblem
    rule: visgraph_slow.ExactRule
    region: np.ndarray
    c_star: float


def _prob_map(occ: np.ndarray, region: np.ndarray) -> np.ndarray:
    """Four probability levels: the region 0.9, a band 0.5, a block 0.2, the rest 0."""
    prob = np.zeros(occ.shape)
    prob[:, 30:] = 0.5
    prob[30:, :20] = 0.2
    prob[region] = 0.9
    return prob


@functools.cache
def case() -> Case:
    occ = np.zeros((40, 48), dtype=bool)
    occ[:30, 22:25] = True  # a wall with an opening at the bottom
    occ[5:9, 5:12] = True
    occ[30:34, 34:40] = True
    occ[15, 40] = occ[16, 41] = True  # a pinch point at (41, 16)
    problem = PlanningProblem(GridMap(occ), (4.5, 20.5), (44.5, 6.5))
    best = oracle.shortest_path(problem)
    region = oracle.region_mask(occ, best.path_xy, 2.0)
    return Case(problem, visgraph_slow.ExactRule(occ), region, best.cost)


def _ellipse_sum(pts: np.ndarray, problem: PlanningProblem) -> np.ndarray:
    return np.hypot(*(pts - problem.start).T) + np.hypot(*(pts - problem.goal).T)


def _in_region(pts: np.ndarray, region: np.ndarray) -> np.ndarray:
    return region[pts[:, 1].astype(int), pts[:, 0].astype(int)]


def _close_share(k: int, n: int, p: float, sigmas: float = 5.0) -> bool:
    """Whether ``k`` successes of ``n`` are within ``sigmas`` binomial sd of ``n p``."""
    return abs(k - n * p) <= sigmas * math.sqrt(n * p * (1 - p)) + 1


def _same_share(a: np.ndarray, b: np.ndarray, sigmas: float = 5.0) -> bool:
    """Two-sample test of equal proportions of ``True`` (bool arrays)."""
    pa, pb = a.mean(), b.mean()
    p = (a.sum() + b.sum()) / (len(a) + len(b))
    sd = math.sqrt(p * (1 - p) * (1 / len(a) + 1 / len(b)))
    return abs(pa - pb) <= sigmas * sd + 1e-12


SAMPLERS = {
    "uniform": lambda c: UniformSampler(),
    "goal-bias": lambda c: UniformSampler(goal_bias=0.3),
    "region": lambda c: RegionSampler(c.region),
    "region-all": lambda c: RegionSampler(c.region, bias=1.0),
    "region-none": lambda c: RegionSampler(c.region, bias=0.0),
    "informed": lambda c: InformedSampler(),
    "region-informed": lambda c: RegionInformedSampler(c.region),
    "region-informed-all": lambda c: RegionInformedSampler(c.region, bias=1.0),
    "probability": lambda c: ProbabilitySampler(_prob_map(c.problem.map.occupancy, c.region)),
    "guided": lambda c: GuidedSampler(
        ProbabilitySampler(_prob_map(c.problem.map.occupancy, c.region)),
        InformedSampler(),
        FixedShare(0.7),
    ),
}

#: c_best values: no solution yet, a tight one (ellipse smaller than free space, drawn from
#: the ellipse) and a loose one (ellipse larger than free space, drawn from free space).
C_BEST = {"inf": lambda c: math.inf, "tight": lambda c: 1.05 * c.c_star, "loose": lambda c: 120.0}


def test_c_best_values_cover_both_informed_branches():
    c = case()
    d = float(np.hypot(*(c.problem.goal - c.problem.start)))
    free_area = float((~c.problem.map.occupancy).sum())
    for name, smaller in (("tight", True), ("loose", False)):
        cb = C_BEST[name](c)
        area = math.pi * cb / 2 * math.sqrt(cb * cb - d * d) / 2
        assert (area <= free_area) is smaller


@pytest.mark.parametrize("c_best", list(C_BEST))
@pytest.mark.parametrize("name", list(SAMPLERS))
def test_points_are_free_inside_the_map_and_deterministic(name, c_best):
    c = case()
    occ = c.problem.map.occupancy
    h, w = occ.shape
    draw = SAMPLERS[name](c).bind(c.problem).draw
    cb = C_BEST[c_best](c)
    pts = draw(np.random.default_rng(1), 400, cb)
    assert pts.shape == (400, 2) and pts.dtype == np.float64
    assert np.all((pts[:, 0] > 0) & (pts[:, 0] < w) & (pts[:, 1] > 0) & (pts[:, 1] < h))
    assert all(point_is_free(occ, x, y) for x, y in pts)
    assert all(c.rule.point_is_free(x, y) for x, y in pts[:150])
    np.testing.assert_array_equal(pts, draw(np.random.default_rng(1), 400, cb))
    assert not np.array_equal(pts, draw(np.random.default_rng(2), 400, cb))
    for n in (0, 1):
        few = draw(np.random.default_rng(3), n, cb)
        assert few.shape == (n, 2) and few.dtype == np.float64


@pytest.mark.parametrize("name", ["uniform", "region", "informed", "region-informed"])
def test_binding_does_not_depend_on_anything_but_the_problem(name):
    c = case()
    a = SAMPLERS[name](c).bind(c.problem).draw(np.random.default_rng(5), 64, 1.2 * c.c_star)
    b = SAMPLERS[name](c).bind(c.problem).draw(np.random.default_rng(5), 64, 1.2 * c.c_star)
    np.testing.assert_array_equal(a, b)


# ----------------------------------------------------------------------------- uniform


def test_uniform_is_uniform_over_free_space():
    c = case()
    occ = c.problem.map.occupancy
    n = 40_000
    pts = UniformSampler().bind(c.problem).draw(np.random.default_rng(0), n, math.inf)
    free = ~occ
    cols = pts[:, 0].astype(int)
    for split in (10, 24, 30, 41):  # share left of a column = share of free cells there
        p = free[:, :split].sum() / free.sum()
        assert _close_share(int((cols < split).sum()), n, p)
    rows = pts[:, 1].astype(int)
    p = free[:20].sum() / free.sum()
    assert _close_share(int((rows < 20).sum()), n, p)
    frac = pts - np.floor(pts)  # uniform inside each cell
    assert np.all(np.abs(frac.mean(axis=0) - 0.5) < 5 / math.sqrt(12 * n))
    assert _close_share(int((frac[:, 0] < 0.25).sum()), n, 0.25)


def test_goal_bias_share_is_the_goal():
    c = case()
    n = 20_000
    pts = UniformSampler(goal_bias=0.3).bind(c.problem).draw(np.random.default_rng(0), n, 50.0)
    at_goal = np.all(pts == c.problem.goal, axis=1)
    assert _close_share(int(at_goal.sum()), n, 0.3)
    plain = UniformSampler(goal_bias=0.0).bind(c.problem).draw(np.random.default_rng(0), n, 50.0)
    assert not np.any(np.all(plain == c.problem.goal, axis=1))


# ------------------------------------------------------------------------------ region


@pytest.mark.parametrize("bias", [0.3, 0.9])
def test_region_share_is_bias_plus_uniform_hits(bias):
    c = case()
    n = 20_000
    pts = RegionSampler(c.region, bias).bind(c.problem).draw(np.random.default_rng(0), n, 1.0)
    free = ~c.problem.map.occupancy
    p = bias + (1 - bias) * (c.region & free).sum() / free.sum()  # uniform points hit it too
    assert _close_share(int(_in_region(pts, c.region).sum()), n, p)


def test_region_bias_one_is_all_in_region_and_uniform_there():
    c = case()
    n = 20_000
    pts = RegionSampler(c.region, 1.0).bind(c.problem).draw(np.random.default_rng(0), n, 1.0)
    assert _in_region(pts, c.region).all()
    cells = c.region & ~c.problem.map.occupancy
    for split in (12, 24, 36):
        p = cells[:, :split].sum() / cells.sum()
        assert _close_share(int((pts[:, 0] < split).sum()), n, p)


def test_region_bias_zero_is_the_uniform_sampler():
    c = case()
    a = RegionSampler(c.region, 0.0).bind(c.problem).draw(np.random.default_rng(4), 500, 1.0)
    b = UniformSampler().bind(c.problem).draw(np.random.default_rng(4), 500, 1.0)
    np.testing.assert_array_equal(a, b)


# ---------------------------------------------------------------------------- informed


@pytest.mark.parametrize("c_best", ["tight", "loose"])
def test_informed_points_in_the_ellipse_and_uniform_there(c_best):
    c = case()
    cb = C_BEST[c_best](c)
    n = 20_000
    pts = InformedSampler().bind(c.problem).draw(np.random.default_rng(0), n, cb)
    assert np.all(_ellipse_sum(pts, c.problem) <= cb + 1e-9)
    # Independent estimate of uniform(free ∩ ellipse): uniform free points, rejected.
    ref = UniformSampler().bind(c.problem).draw(np.random.default_rng(1), 20 * n, cb)
    ref = ref[_ellipse_sum(ref, c.problem) <= cb]
    assert len(ref) > n
    s, g = c.problem.start, c.problem.goal
    axis = (g - s) / np.hypot(*(g - s))
    centre = 0.5 * (s + g)

    def halves(p):
        along = (p - centre) @ axis
        across = (p - centre) @ np.array([-axis[1], axis[0]])
        return along < 0, across < 0, p[:, 0] < 24, np.abs(along) < 0.25 * cb / 2

    for a, b in zip(halves(pts), halves(ref), strict=True):
        assert _same_share(a, b)


def test_informed_without_a_solution_is_the_uniform_sampler():
    c = case()
    a = InformedSampler().bind(c.problem).draw(np.random.default_rng(4), 500, math.inf)
    b = UniformSampler().bind(c.problem).draw(np.random.default_rng(4), 500, math.inf)
    np.testing.assert_array_equal(a, b)


# --------------------------------------------------------------------- region-informed


@pytest.mark.parametrize("c_best", ["tight", "loose"])
def test_region_informed_region_points_are_in_the_ellipse(c_best):
    c = case()
    cb = C_BEST[c_best](c)
    n = 5_000
    draw = RegionInformedSampler(c.region, 1.0).bind(c.problem).draw
    pts = draw(np.random.default_rng(0), n, cb)
    assert _in_region(pts, c.region).all()
    assert np.all(_ellipse_sum(pts, c.problem) <= cb + 1e-9)
    # with a bias, the rest are informed samples: everything stays in the ellipse
    mixed = (
        RegionInformedSampler(c.region, 0.5).bind(c.problem).draw(np.random.default_rng(1), n, cb)
    )
    assert np.all(_ellipse_sum(mixed, c.problem) <= cb + 1e-9)
    free = ~c.problem.map.occupancy
    assert _in_region(mixed, c.region).mean() > 0.5 + 0.4 * (c.region & free).sum() / free.sum()


def test_region_informed_before_a_solution_is_the_region():
    c = case()
    pts = (
        RegionInformedSampler(c.region, 1.0)
        .bind(c.problem)
        .draw(np.random.default_rng(0), 2000, math.inf)
    )
    assert _in_region(pts, c.region).all()


@pytest.mark.parametrize("c_best", ["inf", "tight", "loose"])
def test_region_informed_bias_zero_is_the_informed_sampler(c_best):
    c = case()
    cb = C_BEST[c_best](c)
    a = RegionInformedSampler(c.region, 0.0).bind(c.problem).draw(np.random.default_rng(4), 300, cb)
    b = InformedSampler().bind(c.problem).draw(np.random.default_rng(4), 300, cb)
    np.testing.assert_array_equal(a, b)


# ------------------------------------------------------------------ probability map


@pytest.mark.parametrize("gamma", [1.0, 2.0, 4.0])
def test_probability_density_follows_the_map(gamma):
    """The share of points in each probability level is its weight p^gamma x free cells."""
    c = case()
    occ = c.problem.map.occupancy
    prob = _prob_map(occ, c.region)
    n = 40_000
    pts = (
        ProbabilitySampler(prob, gamma).bind(c.problem).draw(np.random.default_rng(6), n, math.inf)
    )
    weight = np.where(occ, 0.0, prob**gamma)
    cell_p = prob[pts[:, 1].astype(int), pts[:, 0].astype(int)]
    assert np.all(cell_p > 0) and not np.any(occ[pts[:, 1].astype(int), pts[:, 0].astype(int)])
    for level in (0.9, 0.5, 0.2):
        share = weight[prob == level].sum() / weight.sum()
        assert _close_share(int((cell_p == level).sum()), n, share)
    frac = pts - np.floor(pts)  # uniform inside each cell
    assert _close_share(int((frac[:, 1] < 0.5).sum()), n, 0.5)


def test_probability_map_of_a_mask_is_uniform_over_its_cells():
    c = case()
    n = 20_000
    a = ProbabilitySampler(c.region).bind(c.problem).draw(np.random.default_rng(0), n, math.inf)
    b = RegionSampler(c.region, 1.0).bind(c.problem).draw(np.random.default_rng(1), n, 1.0)
    for split in (12, 24, 36):
        assert _same_share(a[:, 0] < split, b[:, 0] < split)


def test_probability_once_solved_is_the_same_density_in_the_ellipse():
    c = case()
    occ = c.problem.map.occupancy
    prob = _prob_map(occ, c.region)
    cb = 1.05 * c.c_star
    n = 20_000
    bound = ProbabilitySampler(prob).bind(c.problem)
    pts = bound.draw(np.random.default_rng(2), n, cb)
    assert np.all(_ellipse_sum(pts, c.problem) <= cb)
    # inside the ellipse, the 0.9 and 0.5 levels keep their weight ratio (0.81 : 0.25)
    ref = ProbabilitySampler(prob).bind(c.problem).draw(np.random.default_rng(3), 8 * n, math.inf)
    ref = ref[_ellipse_sum(ref, c.problem) <= cb]
    lvl = prob[pts[:, 1].astype(int), pts[:, 0].astype(int)]
    lvl_ref = prob[ref[:, 1].astype(int), ref[:, 0].astype(int)]
    assert _same_share(lvl == 0.9, lvl_ref == 0.9)
    # a smaller ellipse later still draws inside it (the proposal cells shrink with it)
    tighter = 1.01 * c.c_star
    assert np.all(
        _ellipse_sum(bound.draw(np.random.default_rng(4), 2000, tighter), c.problem) <= tighter
    )


def test_probability_without_weight_is_the_informed_sampler():
    c = case()
    zero = np.zeros(c.problem.map.shape)
    for cb in (math.inf, 1.05 * c.c_star):
        a = ProbabilitySampler(zero).bind(c.problem).draw(np.random.default_rng(7), 300, cb)
        b = InformedSampler().bind(c.problem).draw(np.random.default_rng(7), 300, cb)
        np.testing.assert_array_equal(a, b)


def test_bad_probability_map():
    c = case()
    with pytest.raises(InvalidProblemError, match="shape"):
        ProbabilitySampler(np.ones((20, 24))).bind(c.problem)
    for bad in (1.5, -0.1, math.nan):
        with pytest.raises(InvalidProblemError, match=r"\[0, 1\]"):
            ProbabilitySampler(np.full(c.problem.map.shape, bad)).bind(c.problem)
    with pytest.raises(ConfigError, match="gamma"):
        ProbabilitySampler(c.region, gamma=0.0)


# ------------------------------------------------------------------- guide and base


def test_adaptive_share_known_answers():
    s = AdaptiveShare(high=0.8, low=0.1, patience=100, half_life=50, horizon=1000)
    assert s.share_at(0, 0) == s.share_at(100, 500) == 0.8  # within patience
    assert s.share_at(150, 500) == pytest.approx(0.4)  # one half-life on
    assert s.share_at(200, 500) == pytest.approx(0.2)
    assert s.share_at(10_000, 500) == 0.1  # the floor
    assert s.share_at(0, 4000) == pytest.approx(0.8 * 1000 / 4000)  # beyond the horizon
    assert s.share_at(10_000, 100_000) == pytest.approx(0.008)  # below the floor, -> 0


class _Tagged:
    """A bound sampler returning points tagged with its number (to see who drew)."""

    def __init__(self, tag):
        self.tag = tag

    def bind(self, problem):
        return self

    def draw(self, rng, n, c_best):
        return np.full((n, 2), float(self.tag))


def _sources(bound, costs, n=50):
    """Who drew each batch when the best cost before each draw is ``costs[i]``."""
    return [int(bound.draw(np.random.default_rng(i), n, c)[0, 0]) for i, c in enumerate(costs)]


def test_adaptive_share_falls_without_pay_and_rises_when_guidance_pays():
    sched = AdaptiveShare(high=0.9, low=0.0, patience=100, half_life=50, gain=0.01)
    c = case()
    # no solution for 1 000 samples: the share decays to ~0, base batches take over
    bound = GuidedSampler(_Tagged(1), _Tagged(0), sched).bind(c.problem)
    src = _sources(bound, [math.inf] * 20)
    assert bound.state.since_paid == 950 and bound.state.share() < 1e-3
    assert src[:2] == [1, 1] and sum(src[-6:]) == 0
    # a guided batch finds a solution: back to the top share
    bound = GuidedSampler(_Tagged(1), _Tagged(0), sched).bind(c.problem)
    _sources(bound, [math.inf] * 10)
    bound.state.since_paid, bound.last = 10_000, (True, 50, math.inf)
    bound.draw(np.random.default_rng(0), 50, 100.0)  # the last (guided) batch solved
    assert bound.state.since_paid == 0 and bound.state.share() == 0.9
    # a base batch's improvement, or a guided gain below 1 %, is no pay
    for guided, after in ((False, 50.0), (True, 99.5)):
        bound.state.since_paid, bound.last = 300, (guided, 50, 100.0)
        bound.draw(np.random.default_rng(0), 50, after)
        assert bound.state.since_paid == 350
    bound.state.since_paid, bound.last = 300, (True, 50, 100.0)
    bound.draw(np.random.default_rng(0), 50, 98.0)
    assert bound.state.since_paid == 0


def test_fixed_share_is_the_share_of_guided_batches():
    c = case()
    bound = GuidedSampler(_Tagged(1), _Tagged(0), FixedShare(0.3)).bind(c.problem)
    src = _sources(bound, [math.inf] * 2000, n=1)
    assert _close_share(sum(src), 2000, 0.3)


def test_bad_shares():
    with pytest.raises(ConfigError, match="share"):
        FixedShare(1.5)
    with pytest.raises(ConfigError, match="high"):
        AdaptiveShare(high=1.0)  # the base sampler must keep a share
    with pytest.raises(ConfigError, match="low"):
        AdaptiveShare(high=0.5, low=0.6)
    with pytest.raises(ConfigError, match="patience"):
        AdaptiveShare(patience=0)
    with pytest.raises(ConfigError, match="gain"):
        AdaptiveShare(gain=1.0)


# ------------------------------------------------------------------------------ errors


@pytest.mark.parametrize("bias", [-0.1, 1.5, math.nan])
@pytest.mark.parametrize("cls", [RegionSampler, RegionInformedSampler])
def test_bad_region_bias(cls, bias):
    with pytest.raises(ConfigError, match="bias"):
        cls(case().region, bias)


@pytest.mark.parametrize("goal_bias", [-0.1, 1.0, math.nan])
def test_bad_goal_bias(goal_bias):
    with pytest.raises(ConfigError, match="goal_bias"):
        UniformSampler(goal_bias=goal_bias)


@pytest.mark.parametrize("cls", [RegionSampler, RegionInformedSampler])
def test_region_mask_of_the_wrong_shape(cls):
    c = case()
    with pytest.raises(InvalidProblemError, match="shape"):
        cls(np.ones((20, 24), dtype=bool)).bind(c.problem)


@pytest.mark.parametrize("cls", [RegionSampler, RegionInformedSampler])
def test_empty_region(cls):
    c = case()
    occ = c.problem.map.occupancy
    for mask in (np.zeros_like(occ), occ.copy()):  # nothing, or only obstacle cells
        with pytest.raises(InvalidProblemError, match="no free cell") as err:
            cls(mask).bind(c.problem)
        assert isinstance(err.value, RpnnError)


def test_ellipse_cells_within_equals_the_plain_test_on_every_cell():
    """The bounding-box shortcut of the informed proposal keeps exactly the cells the full
    test keeps (so the probability sampler's draws do not change)."""
    from rpnn.planning.samplers import _Ellipse

    rng = np.random.default_rng(0)
    for _ in range(200):
        h, w = (int(v) for v in rng.integers(5, 120, 2))
        cells = np.argwhere(rng.random((h, w)) < 0.7)
        s, g = rng.random(2) * [w, h], rng.random(2) * [w, h]
        e = _Ellipse(s, g)
        c = float(np.hypot(*(g - s))) * (1 + rng.random() * 0.5) + rng.random() * 2
        want = e.contains(cells[:, ::-1] + 0.5, c)
        np.testing.assert_array_equal(e.cells_within(cells, c), want)

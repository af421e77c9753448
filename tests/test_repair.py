"""Connectivity repair: known answers and the compiled grid A* against a plain Dijkstra
(the connectivity rule is ``rpnn.metrics.connectivity``, the one ``rpnn evaluate`` scores).

* A region with a gap is joined across the gap (and only near it); a region that already
  joins start and goal is returned as it is; an empty region becomes a corridor.
* :func:`rpnn.planning._grid.cheapest_path` reaches the least cost of
  :func:`reference.grid_path_slow.cheapest_cost` on random maps and cost maps, along legal
  moves (never across a corner or a pinch point).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference import grid_path_slow
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference import grid_path_slow

from rpnn import oracle
from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.maps import GridMap, PlanningProblem
from rpnn.metrics import connectivity
from rpnn.planning._grid import cheapest_path
from rpnn.planning.repair import RegionRepair


def _corridor_problem():
    """A 40 x 64 map, a wall with an opening, and the true region of the optimal path."""
    occ = np.zeros((40, 64), dtype=bool)
    occ[:30, 30:33] = True
    problem = PlanningProblem(GridMap(occ), (5.5, 5.5), (58.5, 5.5))
    best = oracle.shortest_path(problem)
    return problem, oracle.region_mask(occ, best.path_xy, 3.0)


# ============================================================================ known answers


def test_a_gap_in_the_region_is_bridged_near_the_gap():
    problem, region = _corridor_problem()
    occ = problem.map.occupancy
    broken = region.copy()
    broken[:, 14:18] = False  # a 4-column gap on the way down
    prob = np.where(broken, 0.9, 0.05)
    assert not connectivity(broken, occ, problem.start, problem.goal)
    fixed = RegionRepair(radius=2.0).apply(prob, problem)
    assert not fixed.connected_before and fixed.added_cells > 0
    assert connectivity(fixed.mask, occ, problem.start, problem.goal)
    added = fixed.mask & ~broken
    assert added.sum() == fixed.added_cells
    cols = np.flatnonzero(added.any(axis=0))
    assert cols.min() >= 14 - 3 and cols.max() <= 17 + 3  # only near the gap
    np.testing.assert_array_equal(fixed.prob[broken], prob[broken])  # the region is kept
    np.testing.assert_array_equal(fixed.prob[~fixed.mask], prob[~fixed.mask])
    assert np.all(fixed.prob[added] == 1.0)  # joined at fill
    assert np.all(~occ[fixed.path_rc[:, 0], fixed.path_rc[:, 1]])


def test_a_connected_region_is_left_as_it_is():
    problem, region = _corridor_problem()
    prob = np.where(region, 0.8, 0.1).astype(np.float32)
    fixed = RegionRepair().apply(prob, problem)
    assert fixed.connected_before and fixed.added_cells == 0 and len(fixed.path_rc) == 0
    np.testing.assert_array_equal(fixed.prob, prob)
    np.testing.assert_array_equal(fixed.mask, region)


def test_an_empty_region_becomes_a_corridor_from_start_to_goal():
    problem, _ = _corridor_problem()
    occ = problem.map.occupancy
    fixed = RegionRepair(radius=1.5).apply(np.zeros(occ.shape), problem)
    assert not fixed.connected_before and fixed.added_cells == int(fixed.mask.sum())
    assert connectivity(fixed.mask, occ, problem.start, problem.goal)
    assert tuple(fixed.path_rc[0]) == (5, 5) and tuple(fixed.path_rc[-1]) == (5, 58)
    # the corridor passes the wall's end, below row 30, and stays narrow
    assert fixed.mask[30:, 30:33].any() and not fixed.mask[:29, 30:33].any()
    assert fixed.added_cells < 5 * len(fixed.path_rc)


def test_the_weight_trades_length_for_staying_in_the_region():
    """With lambda = 0 the repair takes the shortest cell path; a large lambda follows a
    region that goes the long way round."""
    occ = np.zeros((32, 48), dtype=bool)
    occ[8:24, 20:28] = True  # a block between start and goal
    problem = PlanningProblem(GridMap(occ), (4.5, 16.5), (44.5, 16.5))
    around_top = np.zeros(occ.shape, dtype=bool)
    around_top[0:6, 2:46] = True  # the long way, over the top, cut by a gap
    around_top[0:6, 23:25] = False
    prob = np.where(around_top, 1.0, 0.0)
    short = RegionRepair(weight=0.0, radius=1.0).apply(prob, problem)
    long = RegionRepair(weight=20.0, radius=1.0).apply(prob, problem)
    assert short.path_rc[:, 0].min() >= 6  # past the block's corner, not up to the top rows
    assert long.path_rc[:, 0].min() < 6  # through the top region
    assert short.added_cells > long.added_cells  # the long way needs only the gap filled


def test_the_repair_never_crosses_a_pinch_point():
    """Cells (3, 4) and (4, 5) meet only at a pinch point; the repair goes round by row 7."""
    occ = np.zeros((8, 10), dtype=bool)
    occ[:, 4:6] = True
    occ[3, 4] = occ[4, 5] = False
    occ[7, 4:6] = False
    problem = PlanningProblem(GridMap(occ), (1.5, 3.5), (8.5, 4.5))
    fixed = RegionRepair(radius=1.0).apply(np.zeros(occ.shape), problem)
    path = [tuple(map(int, c)) for c in fixed.path_rc]
    assert all(grid_path_slow.legal_move(~occ, a, b) for a, b in zip(path, path[1:]))
    assert (7, 4) in path and ((3, 4), (4, 5)) not in list(zip(path, path[1:]))
    assert connectivity(fixed.mask, occ, problem.start, problem.goal)
    corridor_only_pinch = np.zeros(occ.shape, dtype=bool)
    corridor_only_pinch[3, :5] = corridor_only_pinch[4, 5:] = True
    assert not connectivity(corridor_only_pinch, occ, problem.start, problem.goal)


def test_bad_input_says_how_to_fix_it():
    problem, region = _corridor_problem()
    with pytest.raises(InvalidProblemError, match="upsample"):
        RegionRepair().apply(region[:20], problem)
    with pytest.raises(ConfigError, match="weight"):
        RegionRepair(weight=-1.0)
    with pytest.raises(ConfigError, match="radius"):
        RegionRepair(radius=0.5)
    with pytest.raises(ConfigError, match="threshold"):
        RegionRepair(threshold=0.0)
    with pytest.raises(ConfigError, match="fill"):
        RegionRepair(fill=0.4)


# ===================================================================== A* vs plain Dijkstra


def _random_grid(rng, h, w, density):
    occ = rng.random((h, w)) < density
    cost = 1.0 + rng.random((h, w)) * rng.choice([0.0, 1.0, 8.0])
    return ~occ, cost


@pytest.mark.parametrize("seed", range(12))
def test_grid_astar_reaches_the_least_cost(seed):
    rng = np.random.default_rng(seed)
    h, w = int(rng.integers(6, 30)), int(rng.integers(6, 30))
    free, cost = _random_grid(rng, h, w, rng.uniform(0.0, 0.4))
    cells = np.argwhere(free)
    sources = cells[rng.choice(len(cells), size=int(rng.integers(1, 4)), replace=False)]
    targets = cells[rng.choice(len(cells), size=int(rng.integers(1, 4)), replace=False)]
    path, got = cheapest_path(free, cost, sources, targets)
    want = grid_path_slow.cheapest_cost(free, cost, sources, targets)
    if math.isinf(want):
        assert math.isinf(got) and path.shape == (0, 2)
        return
    assert got == pytest.approx(want, rel=1e-12, abs=1e-12)
    cells_on = [tuple(map(int, c)) for c in path]
    assert cells_on[0] in {tuple(s) for s in sources.tolist()}
    assert cells_on[-1] in {tuple(t) for t in targets.tolist()}
    assert all(grid_path_slow.legal_move(free, a, b) for a, b in zip(cells_on, cells_on[1:]))
    walked = sum(grid_path_slow.move_cost(cost, a, b) for a, b in zip(cells_on, cells_on[1:]))
    assert walked == pytest.approx(got, rel=1e-12, abs=1e-12)


def test_grid_astar_never_cuts_a_corner():
    free = np.ones((3, 3), dtype=bool)
    free[0, 1] = False  # the cell beside the diagonal (0, 0) -> (1, 1)
    path, cost = cheapest_path(free, np.ones((3, 3)), np.array([[0, 0]]), np.array([[1, 1]]))
    assert cost == pytest.approx(2.0) and [tuple(c) for c in path] == [(0, 0), (1, 0), (1, 1)]

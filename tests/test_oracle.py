import math

import numpy as np
import pytest

from rpnn.errors import ConfigError, UnreachableGoalError
from rpnn.geometry import path_is_free, path_length, segment_is_free
from rpnn.maps import GridMap, PlanningProblem
from rpnn.oracle import default_region_radius, region_mask, shortest_path
from rpnn.oracle.corners import convex_corners


def solve(occ, start, goal):
    return shortest_path(PlanningProblem(GridMap(np.asarray(occ, dtype=bool)), start, goal))


def test_empty_map_is_a_straight_line():
    res = solve(np.zeros((5, 9), dtype=bool), (0.5, 0.5), (8.5, 4.5))
    assert res.cost == pytest.approx(math.hypot(8, 4))
    assert res.path_xy.tolist() == [[0.5, 0.5], [8.5, 4.5]]


def test_around_a_single_block():
    occ = np.zeros((3, 3), dtype=bool)
    occ[1, 1] = True
    res = solve(occ, (0.5, 1.5), (2.5, 1.5))
    assert res.cost == pytest.approx(1 + math.sqrt(2))


def test_wall_with_gap_known_answer():
    occ = np.zeros((10, 10), dtype=bool)
    occ[:9, 5] = True  # wall in column 5, gap in the bottom row
    res = solve(occ, (2.5, 0.5), (7.5, 0.5))
    expected = math.hypot(2.5, 8.5) + 1 + math.hypot(1.5, 8.5)
    assert res.cost == pytest.approx(expected, abs=1e-12)
    assert res.path_xy[1:-1].tolist() == [[5.0, 9.0], [6.0, 9.0]]


def test_path_may_run_along_a_wall():
    occ = np.zeros((2, 6), dtype=bool)
    occ[0, 1:5] = True
    res = solve(occ, (0.5, 0.5), (5.5, 0.5))
    assert res.cost == pytest.approx(4 + 2 * math.sqrt(0.5))
    assert res.path_xy.tolist() == [[0.5, 0.5], [1.0, 1.0], [5.0, 1.0], [5.5, 0.5]]


def test_pinch_point_is_not_passable():
    occ = np.zeros((3, 3), dtype=bool)
    occ[0, 1] = occ[1, 0] = True  # pinch at (1, 1); cell (0, 0) is cut off
    with pytest.raises(UnreachableGoalError):
        solve(occ, (0.5, 0.5), (2.5, 2.5))
    occ2 = np.zeros((4, 4), dtype=bool)
    occ2[1, 1] = occ2[2, 2] = True  # pinch at (2, 2) on the diagonal; go around
    res = solve(occ2, (0.5, 3.5), (3.5, 0.5))
    assert res.cost > math.hypot(3, 3) + 1e-9
    assert path_is_free(occ2, res.path_xy)


def test_touching_one_corner_is_allowed_but_not_a_pinch():
    occ = np.zeros((4, 4), dtype=bool)
    occ[1, 1] = True
    assert segment_is_free(occ, 0.0 + 0.5, 1.5, 1.5, 0.5)  # through corner (1, 1)
    occ[0, 0] = True
    assert not segment_is_free(occ, 0.5, 1.5, 1.5, 0.5)  # now a pinch point


def test_zero_width_corridor_is_blocked():
    occ = np.zeros((3, 4), dtype=bool)
    occ[0, 1] = occ[0, 2] = True
    occ[1, 1] = occ[1, 2] = True
    # The grid line x = 2 between columns 1 and 2 has obstacles on both sides.
    assert not segment_is_free(occ, 2.0, 0.0 + 1e-3, 2.0, 2.0)
    assert segment_is_free(occ, 1.0, 2.0, 3.0, 2.0)  # along the bottom edge: fine


def test_convex_corners_and_signs():
    occ = np.zeros((3, 3), dtype=bool)
    occ[1, 1] = True
    corners, signs = convex_corners(occ)
    got = {tuple(c): s for c, s in zip(corners.tolist(), signs.tolist())}
    # Occupied cell is down-right of (1,1) and up-left of (2,2): sign +1; else -1.
    assert got == {(1.0, 1.0): 1, (2.0, 1.0): -1, (1.0, 2.0): -1, (2.0, 2.0): 1}


def test_result_is_valid_and_cost_is_path_length_on_random_maps():
    rng = np.random.default_rng(3)
    checked = 0
    while checked < 40:
        occ = rng.random((30, 40)) < 0.3
        free = np.argwhere(~occ)
        a, b = free[rng.choice(len(free), 2, replace=False)]
        p = PlanningProblem(GridMap(occ), (a[1] + 0.5, a[0] + 0.5), (b[1] + 0.5, b[0] + 0.5))
        if not p.is_reachable():
            continue
        res = shortest_path(p)
        assert path_is_free(occ, res.path_xy)
        assert res.cost == pytest.approx(path_length(res.path_xy))
        assert np.allclose(res.path_xy[0], p.start) and np.allclose(res.path_xy[-1], p.goal)
        assert res.cost >= math.dist(p.start, p.goal) - 1e-12
        checked += 1


def test_to_dict_has_cli_keys():
    d = solve(np.zeros((4, 4), dtype=bool), (0.5, 0.5), (3.5, 0.5)).to_dict()
    assert set(d) >= {"cost", "path", "time_s"} and d["path"] == [[0.5, 0.5], [3.5, 0.5]]


def _region_reference(occ, path, radius):
    h, w = occ.shape
    yy, xx = np.mgrid[0:h, 0:w] + 0.5
    best = np.full((h, w), np.inf)
    for (ax, ay), (bx, by) in zip(path[:-1], path[1:]):
        ex, ey = bx - ax, by - ay
        ll = ex * ex + ey * ey
        t = np.clip(((xx - ax) * ex + (yy - ay) * ey) / ll, 0, 1) if ll else 0 * xx
        best = np.minimum(best, np.hypot(ax + t * ex - xx, ay + t * ey - yy))
    return (best <= radius) & ~occ


def test_region_mask_matches_reference_and_covers_path():
    rng = np.random.default_rng(0)
    for _ in range(20):
        occ = rng.random((25, 33)) < 0.2
        path = rng.uniform(0, 25, size=(int(rng.integers(2, 6)), 2))
        radius = float(rng.uniform(0.75, 4))
        got = region_mask(occ, path, radius)
        np.testing.assert_array_equal(got, _region_reference(occ, path, radius))
        # every free cell whose interior the path crosses is in the region
        for (ax, ay), (bx, by) in zip(path[:-1], path[1:]):
            for t in np.linspace(0, 1, 200):
                x, y = ax + t * (bx - ax), ay + t * (by - ay)
                r, c = int(y), int(x)
                if 0 <= r < 25 and 0 <= c < 33 and not occ[r, c]:
                    assert got[r, c]


def test_region_radius_validation_and_default():
    with pytest.raises(ConfigError, match="sqrt"):
        region_mask(np.zeros((4, 4), bool), np.array([[0.5, 0.5], [3.5, 0.5]]), 0.5)
    assert default_region_radius((256, 256)) == pytest.approx(7.68)


def test_axis_aligned_segment_just_inside_an_obstacle_is_blocked():
    occ = np.zeros((8, 8), dtype=bool)
    occ[4, 4] = True
    assert segment_is_free(occ, 5.0, 2.5, 5.0, 6.5)  # along the cell's edge
    assert not segment_is_free(occ, 5.0 - 1e-8, 2.5, 5.0 - 1e-8, 6.5)  # 1e-8 inside it

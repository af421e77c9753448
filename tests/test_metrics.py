"""Known-answer tests for the region metrics used by ``rpnn evaluate``."""

import doctest
import math

import numpy as np
import pytest

from rpnn import metrics as M
from rpnn.geometry.collision import segment_is_free


def b(rows) -> np.ndarray:
    return np.array(rows, dtype=bool)


# --------------------------------------------------------------------------- overlap


def test_overlap_metrics_known_values():
    pred = b([[1, 1, 0], [0, 1, 0]])
    target = b([[1, 0, 0], [0, 1, 1]])  # |P| = 3, |T| = 3, |P & T| = 2, |P | T| = 4
    assert M.dice(pred, target) == pytest.approx(4 / 6)
    assert M.iou(pred, target) == pytest.approx(2 / 4)
    assert M.precision(pred, target) == pytest.approx(2 / 3)
    assert M.recall(pred, target) == pytest.approx(2 / 3)


def test_overlap_metrics_asymmetric():
    pred = b([[1, 1, 1, 1]])
    target = b([[0, 1, 1, 0]])
    assert M.dice(pred, target) == pytest.approx(4 / 6)
    assert M.iou(pred, target) == pytest.approx(0.5)
    assert M.precision(pred, target) == pytest.approx(0.5)
    assert M.recall(pred, target) == pytest.approx(1.0)


def test_identical_and_disjoint():
    m = b([[1, 0], [1, 1]])
    for f in (M.dice, M.iou, M.precision, M.recall):
        assert f(m, m) == 1.0
        assert f(m, ~m) == 0.0


def test_empty_mask_conventions():
    z = np.zeros((3, 3), bool)
    m = z.copy()
    m[1, 1] = True
    for f in (M.dice, M.iou, M.precision, M.recall):
        assert f(z, z) == 1.0, f.__name__  # both empty: perfect agreement
        assert f(z, m) == 0.0, f.__name__  # empty prediction, real target
        assert f(m, z) == 0.0, f.__name__  # prediction on an empty target


def test_shape_mismatch():
    with pytest.raises(ValueError, match="shapes differ"):
        M.dice(np.zeros((2, 2), bool), np.zeros((2, 3), bool))


# --------------------------------------------------------------------------- path coverage


def test_path_coverage_one_and_zero():
    m = np.zeros((4, 4), bool)
    m[1, :] = True
    path = [[0.2, 1.5], [3.9, 1.5]]
    assert M.path_coverage(m, path) == 1.0
    assert M.path_coverage(~m, path) == 0.0
    assert M.path_coverage(np.zeros((4, 4), bool), path) == 0.0


def test_path_coverage_half():
    m = b([[1, 0]])
    assert M.path_coverage(m, [[0.0, 0.5], [2.0, 0.5]]) == pytest.approx(0.5)
    # a diagonal through a 2 x 2 map: half its length is in cell (0, 0)
    m = b([[1, 0], [0, 0]])
    assert M.path_coverage(m, [[0.0, 0.0], [2.0, 2.0]]) == pytest.approx(0.5)
    m = b([[1, 0], [0, 1]])
    assert M.path_coverage(m, [[0.0, 0.0], [2.0, 2.0]]) == pytest.approx(1.0)


def test_path_coverage_multi_segment_weights_by_length():
    m = np.zeros((5, 5), bool)
    m[0, :] = True
    # 4 cells along row 0 (inside), then 3 cells down column 4 from y = 0.5 to 3.5:
    # inside for y in [0.5, 1], outside for y in [1, 3.5]
    path = [[0.5, 0.5], [4.5, 0.5], [4.5, 3.5]]
    assert M.path_coverage(m, path) == pytest.approx((4 + 0.5) / 7)


def test_path_coverage_along_cell_boundary():
    # vertical segment on the grid line x = 1 between column 0 (True) and column 1 (False)
    m = b([[1, 0], [1, 0]])
    assert M.path_coverage(m, [[1.0, 0.0], [1.0, 2.0]]) == 1.0
    # only the upper cell on the left is True: the lower half has False on both sides
    m = b([[1, 0], [0, 0]])
    assert M.path_coverage(m, [[1.0, 0.0], [1.0, 2.0]]) == pytest.approx(0.5)
    # horizontal segment on y = 1 between row 0 (False) and row 1 (True)
    m = b([[0, 0, 0], [1, 1, 0]])
    assert M.path_coverage(m, [[0.0, 1.0], [3.0, 1.0]]) == pytest.approx(2 / 3)
    # along the map's outer edge: only the inner cell counts
    m = b([[1], [0]])
    assert M.path_coverage(m, [[0.0, 0.0], [0.0, 2.0]]) == pytest.approx(0.5)


def test_path_coverage_through_grid_points():
    # the diagonal passes exactly through grid points; cells (0,0),(1,1),(2,2)
    m = np.eye(3, dtype=bool)
    assert M.path_coverage(m, [[0.0, 0.0], [3.0, 3.0]]) == pytest.approx(1.0)
    assert M.path_coverage(~m, [[0.0, 0.0], [3.0, 3.0]]) == pytest.approx(0.0)


def test_path_coverage_zero_length_path():
    m = b([[1, 0]])
    assert M.path_coverage(m, [[0.5, 0.5]]) == 1.0
    assert M.path_coverage(m, [[1.5, 0.5], [1.5, 0.5]]) == 0.0
    assert M.path_coverage(m, [[1.0, 0.5]]) == 1.0  # on the edge of a True cell
    with pytest.raises(ValueError):
        M.path_coverage(m, np.zeros((0, 2)))


def _sampled_coverage(mask, path, n=4000):
    inside = total = 0.0
    h, w = mask.shape
    for (x0, y0), (x1, y1) in zip(path[:-1], path[1:]):
        seg = math.hypot(x1 - x0, y1 - y0)
        t = (np.arange(n) + 0.5) / n
        r = np.floor(y0 + t * (y1 - y0)).astype(int)
        c = np.floor(x0 + t * (x1 - x0)).astype(int)
        ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
        hit = np.zeros(n, bool)
        hit[ok] = mask[r[ok], c[ok]]
        inside += seg * hit.mean()
        total += seg
    return inside / total


def test_path_coverage_matches_dense_sampling_on_random_cases():
    rng = np.random.default_rng(7)
    for _ in range(25):
        mask = rng.random((12, 15)) < 0.5
        path = rng.uniform([0, 0], [15, 12], size=(int(rng.integers(2, 6)), 2))
        exact = M.path_coverage(mask, path)
        assert exact == pytest.approx(_sampled_coverage(mask, path), abs=2e-3)


# --------------------------------------------------------------------------- connectivity


def corridor_map():
    occ = np.ones((5, 7), bool)
    occ[2, :] = False  # a horizontal corridor in row 2
    occ[1:4, 0] = False
    return occ


def test_connectivity_through_corridor():
    occ = corridor_map()
    pred = ~occ
    assert M.connectivity(pred, occ, (0.5, 1.5), (6.5, 2.5))
    # a predicted region that also marks obstacles is fine: only free cells count
    assert M.connectivity(np.ones_like(occ), occ, (0.5, 1.5), (6.5, 2.5))


def test_connectivity_blocked_by_gap():
    occ = corridor_map()
    pred = ~occ
    pred[2, 4] = False
    assert not M.connectivity(pred, occ, (0.5, 1.5), (6.5, 2.5))
    # closing the gap with an obstacle cell does not help
    occ2 = occ.copy()
    occ2[2, 4] = True
    assert not M.connectivity(np.ones_like(occ), occ2, (0.5, 1.5), (6.5, 2.5))


def test_connectivity_across_pinch_point_is_not_connected():
    occ = b([[0, 1], [1, 0]])
    pred = np.ones((2, 2), bool)
    assert not segment_is_free(occ, 0.5, 0.5, 1.5, 1.5)  # the collision rule agrees
    assert not M.connectivity(pred, occ, (0.5, 0.5), (1.5, 1.5))
    # a start sitting on the pinch point itself touches both free cells
    assert M.connectivity(pred, occ, (1.0, 1.0), (1.5, 1.5))
    assert M.connectivity(pred, occ, (1.0, 1.0), (0.5, 0.5))


def test_connectivity_diagonal_only_region_is_not_connected():
    occ = np.zeros((2, 2), bool)
    assert not M.connectivity(np.eye(2, dtype=bool), occ, (0.5, 0.5), (1.5, 1.5))
    assert M.connectivity(b([[1, 1], [0, 1]]), occ, (0.5, 0.5), (1.5, 1.5))


def test_connectivity_needs_start_and_goal_cells():
    occ = np.zeros((1, 3), bool)
    assert not M.connectivity(b([[0, 1, 1]]), occ, (0.5, 0.5), (2.5, 0.5))
    assert not M.connectivity(b([[1, 1, 0]]), occ, (0.5, 0.5), (2.5, 0.5))
    # a start on the edge x = 1 touches cells 0 and 1
    assert M.connectivity(b([[0, 1, 1]]), occ, (1.0, 0.5), (2.5, 0.5))
    # a goal on the map's right edge
    assert M.connectivity(b([[1, 1, 1]]), occ, (0.5, 0.5), (3.0, 1.0))


def test_connectivity_input_checks():
    occ = np.zeros((2, 2), bool)
    with pytest.raises(ValueError, match="outside the map"):
        M.connectivity(occ, occ, (-1.0, 0.5), (1.5, 1.5))
    with pytest.raises(ValueError, match="must be equal"):
        M.connectivity(np.zeros((2, 3), bool), occ, (0.5, 0.5), (1.5, 1.5))


# --------------------------------------------------------------------------- aggregation


def test_evaluate_sample_and_summarise():
    occ = corridor_map()
    target = ~occ
    path = np.array([[0.5, 1.5], [1.0, 2.0], [6.5, 2.5]])
    good = M.evaluate_sample(target, target, occ, path, (0.5, 1.5), (6.5, 2.5))
    assert good == {
        "dice": 1.0,
        "iou": 1.0,
        "precision": 1.0,
        "recall": 1.0,
        "path_coverage": 1.0,
        "connectivity": True,
    }
    empty = M.evaluate_sample(np.zeros_like(occ), target, occ, path, (0.5, 1.5), (6.5, 2.5))
    assert empty["dice"] == 0.0 and empty["path_coverage"] == 0.0
    assert empty["connectivity"] is False
    s = M.summarise([good, empty])
    assert s == {
        "dice_mean": 0.5,
        "dice_std": 0.5,
        "iou": 0.5,
        "precision": 0.5,
        "recall": 0.5,
        "path_coverage": 0.5,
        "connectivity": 0.5,
        "count": 2,
    }


def test_summarise_empty_and_partial():
    s = M.summarise([])
    assert s["count"] == 0 and math.isnan(s["dice_mean"]) and math.isnan(s["connectivity"])
    s = M.summarise([{"dice": 0.2}, {"dice": 0.4}, {"dice": 0.9}])
    assert s["dice_mean"] == pytest.approx(0.5)
    assert s["dice_std"] == pytest.approx(np.std([0.2, 0.4, 0.9]))
    assert math.isnan(s["iou"]) and s["count"] == 3


def test_docstring_examples():
    result = doctest.testmod(M)
    assert result.attempted > 0 and result.failed == 0

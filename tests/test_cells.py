"""rpnn.geometry.cells: the compiled component labelling against scipy.ndimage.label."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from rpnn.geometry.cells import cells_connect, label_components, point_cells


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("density", [0.2, 0.45, 0.6])
def test_labels_equal_scipy(seed, density):
    rng = np.random.default_rng(seed)
    h, w = rng.integers(1, 90, size=2)
    cells = rng.random((h, w)) < density
    labels, n = label_components(cells)
    ref, n_ref = ndimage.label(cells)  # default structure: the 4-neighbourhood
    assert labels.dtype == np.int32
    assert n == n_ref
    np.testing.assert_array_equal(labels, ref)


def test_labels_of_edge_cases():
    assert label_components(np.zeros((3, 4), bool))[1] == 0
    labels, n = label_components(np.ones((5, 5), bool))
    assert n == 1 and (labels == 1).all()
    # Diagonal neighbours are two components: a corner joins nothing.
    labels, n = label_components(np.array([[1, 0], [0, 1]], bool))
    assert n == 2 and labels.tolist() == [[1, 0], [0, 2]]
    with pytest.raises(ValueError, match="2-D"):
        label_components(np.ones(4, bool))


def test_a_spiral_is_one_component():
    # One long corridor: the flood fill's stack holds every cell of it at worst.
    cells = np.zeros((41, 41), bool)
    cells[::4, :] = True
    cells[:, ::40] = True
    labels, n = label_components(cells)
    assert n == 1 == ndimage.label(cells)[1]
    assert (labels[cells] == 1).all()


def test_cells_connect_uses_every_cell_holding_a_point():
    cells = np.array([[1, 0, 1], [1, 0, 1], [1, 1, 1]], bool)
    assert cells_connect(cells, (0.5, 0.5), (2.5, 0.5))
    # (1.0, 0.5) lies on the edge between cells (0, 0) and (0, 1): it touches the left arm.
    assert cells_connect(cells, (1.0, 0.5), (2.5, 0.5))
    assert not cells_connect(np.zeros((3, 3), bool), (0.5, 0.5), (2.5, 2.5))


def test_point_cells_on_lines_and_corners():
    assert point_cells((4, 4), 1.5, 2.5).tolist() == [[2, 1]]
    assert point_cells((4, 4), 1.0, 2.5).tolist() == [[2, 0], [2, 1]]
    assert point_cells((4, 4), 1.0, 1.0).tolist() == [[0, 0], [0, 1], [1, 0], [1, 1]]
    assert point_cells((4, 4), 0.0, 4.0).tolist() == [[3, 0]]
    assert point_cells((4, 4), 9.0, 9.0).shape == (0, 2)


def test_point_cells_share_the_collision_tolerance():
    from rpnn.geometry.collision import GRID_EPS

    near = 2.0 + GRID_EPS / 10  # within the tolerance: on the line
    assert point_cells((4, 4), 1.5, near).tolist() == [[1, 1], [2, 1]]
    off = 2.0 + GRID_EPS * 10  # beyond it: inside row 2 only
    assert point_cells((4, 4), 1.5, off).tolist() == [[2, 1]]

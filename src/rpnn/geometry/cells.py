"""Grid cells that hold a point, and the edge-connected components of a set of cells.

One home for the two primitives that the map checks, the region repair and the region
metrics share. Two cells are joined when they share an edge (4-connected), never across a
corner: a path may not cross a pinch point (docs/architecture.md, collision rule), and a
region joined only at a corner is not one corridor.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rpnn.geometry.collision import GRID_EPS

__all__ = ["cells_connect", "label_components", "point_cells"]


def point_cells(shape: tuple[int, int], x: float, y: float) -> np.ndarray:
    """The cells whose closed square holds ``(x, y)``: one, or up to four on grid lines.

    A coordinate within :data:`~rpnn.geometry.collision.GRID_EPS` of an integer lies on
    that grid line, as in the collision checks, so the point touches the cells on both
    sides of it.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)`` of the grid; cells outside it are left out.
    x, y : float
        The point in cell units.

    Returns
    -------
    ndarray of shape (k, 2), int64
        ``(row, col)`` of each cell, ``0 <= k <= 4``.

    Examples
    --------
    >>> point_cells((4, 4), 1.5, 2.0).tolist()
    [[1, 1], [2, 1]]
    >>> point_cells((4, 4), 1.5, 2.0 + 1e-9).tolist()  # on the line, within the tolerance
    [[1, 1], [2, 1]]
    """
    h, w = shape

    def spans(v: float, size: int) -> list[int]:
        out = sorted({math.floor(v - GRID_EPS), math.floor(v + GRID_EPS)})
        return [j for j in out if 0 <= j < size]

    return np.array([(r, c) for r in spans(y, h) for c in spans(x, w)], dtype=np.int64).reshape(
        -1, 2
    )


@njit(cache=True, nogil=True)
def _label4(cells):
    h, w = cells.shape
    labels = np.zeros((h, w), dtype=np.int32)
    stack = np.empty(h * w, dtype=np.int64)
    n = 0
    for r0 in range(h):
        for c0 in range(w):
            if not cells[r0, c0] or labels[r0, c0] != 0:
                continue
            n += 1
            labels[r0, c0] = n
            top = 0
            stack[0] = r0 * w + c0
            top = 1
            while top > 0:
                top -= 1
                r, c = divmod(stack[top], w)
                for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
                    rr, cc = r + dr, c + dc
                    if 0 <= rr < h and 0 <= cc < w and cells[rr, cc] and labels[rr, cc] == 0:
                        labels[rr, cc] = n
                        stack[top] = rr * w + cc
                        top += 1
    return labels, n


def label_components(cells) -> tuple[np.ndarray, int]:
    """Label the edge-connected (4-connected) components of a set of cells (compiled).

    The same labels as ``scipy.ndimage.label(cells)`` (its default structure is the
    4-neighbourhood): components numbered ``1..K`` in the raster order of their first cell,
    checked against it in ``tests/test_cells.py``. Compiled so that the map checks on the
    planning path do not import ``scipy.ndimage`` (about 0.4 s).

    Parameters
    ----------
    cells : array_like of shape (H, W), bool
        The cells to label (e.g. free space, or a region's free cells).

    Returns
    -------
    labels : ndarray of shape (H, W), int32
        0 outside ``cells``, ``1..K`` on each component.
    n : int
        ``K``, the number of components.
    """
    arr = np.ascontiguousarray(cells, dtype=np.bool_)
    if arr.ndim != 2:
        raise ValueError(f"cells must be a 2-D (H, W) array, got shape {arr.shape}")
    labels, n = _label4(arr)
    return labels, int(n)


def cells_connect(cells, a_xy, b_xy) -> bool:
    """Whether a cell of ``cells`` holding ``a_xy`` and one holding ``b_xy`` lie in one
    edge-connected component.

    Parameters
    ----------
    cells : array_like of shape (H, W), bool
    a_xy, b_xy : (x, y) float

    Returns
    -------
    bool
        ``False`` also when no cell of ``cells`` holds one of the points.

    Examples
    --------
    >>> import numpy as np
    >>> corridor = np.array([[1, 1, 1], [0, 0, 0], [0, 0, 0]], bool)
    >>> cells_connect(corridor, (0.5, 0.5), (2.5, 0.5))
    True
    >>> cells_connect(corridor, (0.5, 0.5), (2.5, 2.5))
    False
    """
    labels, _ = label_components(cells)

    def components(xy) -> set[int]:
        held = point_cells(labels.shape, float(xy[0]), float(xy[1]))
        return {int(labels[r, c]) for r, c in held} - {0}

    return bool(components(a_xy) & components(b_xy))

"""Exact collision checks for a point robot among occupied grid cells (numba-compiled).

The rule (docs/architecture.md, convention 2): obstacles are the occupied closed squares
plus everything outside the map. A segment is free when it is the limit of segments
strictly inside free space: it may run along a wall or touch a corner, but it may not
enter an occupied cell's interior, run along an edge that has obstacles on both sides, or
pass through a *pinch point* (a grid point where exactly two diagonally opposite cells are
occupied). A segment may *end* at a pinch point.

The check walks the segment's crossings with the grid lines in order: every open piece
between two consecutive crossings lies in one cell (or on one cell edge, for a segment
along a grid line) and is tested there; every crossing that is a grid point is tested for
a pinch. The cost is ``O(|dx| + |dy|)``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_T_EPS = 1e-10  # crossings closer than this (in segment parameter) are one crossing
#: A coordinate this close to an integer lies on that grid line (one tolerance for the
#: collision checks and for the cells that hold a point, :mod:`rpnn.geometry.cells`).
GRID_EPS = 1e-7


@njit(cache=True, inline="always")
def _occupied(occ, r, c):
    h, w = occ.shape
    if r < 0 or c < 0 or r >= h or c >= w:
        return True
    return occ[r, c]


@njit(cache=True)
def _near_int(v):
    return abs(v - np.floor(v + 0.5)) < GRID_EPS


@njit(cache=True)
def point_is_free(occ, x, y):
    """Whether ``(x, y)`` lies strictly inside free space.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
        Occupancy grid, ``True`` = obstacle.
    x, y : float
        Point in cell units.

    Returns
    -------
    bool
        ``False`` inside or on the boundary of an occupied cell or of the map.
    """
    on_x = _near_int(x)
    on_y = _near_int(y)
    cx = int(np.floor(x + 0.5)) if on_x else int(np.floor(x))
    cy = int(np.floor(y + 0.5)) if on_y else int(np.floor(y))
    if on_x and on_y:
        return not (
            _occupied(occ, cy - 1, cx - 1)
            or _occupied(occ, cy - 1, cx)
            or _occupied(occ, cy, cx - 1)
            or _occupied(occ, cy, cx)
        )
    if on_x:
        return not (_occupied(occ, cy, cx - 1) or _occupied(occ, cy, cx))
    if on_y:
        return not (_occupied(occ, cy - 1, cx) or _occupied(occ, cy, cx))
    return not _occupied(occ, cy, cx)


@njit(cache=True)
def _in_free_closure(occ, x, y):
    """Whether (x, y) touches at least one free cell (a degenerate segment may sit there)."""
    on_x = _near_int(x)
    on_y = _near_int(y)
    cx = int(np.floor(x + 0.5)) if on_x else int(np.floor(x))
    cy = int(np.floor(y + 0.5)) if on_y else int(np.floor(y))
    if on_x and on_y:
        return not (
            _occupied(occ, cy - 1, cx - 1)
            and _occupied(occ, cy - 1, cx)
            and _occupied(occ, cy, cx - 1)
            and _occupied(occ, cy, cx)
        )
    if on_x:
        return not (_occupied(occ, cy, cx - 1) and _occupied(occ, cy, cx))
    if on_y:
        return not (_occupied(occ, cy - 1, cx) and _occupied(occ, cy, cx))
    return not _occupied(occ, cy, cx)


@njit(cache=True)
def _piece_blocked(occ, mx, my, on_x, on_y):
    """Whether an open piece of segment with midpoint (mx, my) touches an obstacle interior."""
    if on_x:  # runs along the vertical grid line x = X: blocked if walls on both sides
        gx = int(np.floor(mx + 0.5))
        r = int(np.floor(my))
        return _occupied(occ, r, gx - 1) and _occupied(occ, r, gx)
    if on_y:
        gy = int(np.floor(my + 0.5))
        c = int(np.floor(mx))
        return _occupied(occ, gy - 1, c) and _occupied(occ, gy, c)
    return _occupied(occ, int(np.floor(my)), int(np.floor(mx)))


@njit(cache=True)
def _is_pinch(occ, gx, gy):
    a = _occupied(occ, gy - 1, gx - 1)
    b = _occupied(occ, gy - 1, gx)
    c = _occupied(occ, gy, gx - 1)
    d = _occupied(occ, gy, gx)
    return (a and d and not b and not c) or (b and c and not a and not d)


@njit(cache=True)
def segment_is_free(occ, x0, y0, x1, y1):
    """Whether the segment from ``(x0, y0)`` to ``(x1, y1)`` is collision-free.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
        Occupancy grid, ``True`` = obstacle.
    x0, y0, x1, y1 : float
        Endpoints in cell units. Endpoints may lie on obstacle boundaries (e.g. at a
        convex corner); what counts is the open segment between them.

    Returns
    -------
    bool
    """
    dx = x1 - x0
    dy = y1 - y0
    if dx == 0.0 and dy == 0.0:
        return _in_free_closure(occ, x0, y0)
    # Exactly on a grid line only: a tolerance here would let a segment slide just inside
    # an obstacle (tolerances elsewhere in this module only ever block more).
    on_x = dx == 0.0 and x0 == np.floor(x0)
    on_y = dy == 0.0 and y0 == np.floor(y0)
    # Next integer grid line crossed along x and along y, and the step direction.
    if dx > 0.0:
        kx = np.floor(x0) + 1.0
        sx = 1.0
    elif dx < 0.0:
        kx = np.ceil(x0) - 1.0
        sx = -1.0
    else:
        kx = 0.0
        sx = 0.0
    if dy > 0.0:
        ky = np.floor(y0) + 1.0
        sy = 1.0
    elif dy < 0.0:
        ky = np.ceil(y0) - 1.0
        sy = -1.0
    else:
        ky = 0.0
        sy = 0.0
    t_prev = 0.0
    while True:
        tx = (kx - x0) / dx if sx != 0.0 else 2.0
        ty = (ky - y0) / dy if sy != 0.0 else 2.0
        t = min(tx, ty)
        if t >= 1.0 - _T_EPS:
            t = 1.0
        if t - t_prev > _T_EPS:
            tm = 0.5 * (t_prev + t)
            if _piece_blocked(occ, x0 + tm * dx, y0 + tm * dy, on_x, on_y):
                return False
        if t >= 1.0:
            return True
        px = x0 + t * dx
        py = y0 + t * dy
        if _near_int(px) and _near_int(py):
            if _is_pinch(occ, int(np.floor(px + 0.5)), int(np.floor(py + 0.5))):
                return False
        if tx - t <= _T_EPS:
            kx += sx
        if ty - t <= _T_EPS:
            ky += sy
        t_prev = t


@njit(cache=True)
def path_is_free(occ, path_xy):
    """Whether every segment of a polyline is collision-free.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
    path_xy : ndarray of shape (N, 2), float64
        Vertices ``(x, y)``; ``N >= 1``.

    Returns
    -------
    bool
    """
    for i in range(path_xy.shape[0] - 1):
        if not segment_is_free(
            occ, path_xy[i, 0], path_xy[i, 1], path_xy[i + 1, 0], path_xy[i + 1, 1]
        ):
            return False
    return True

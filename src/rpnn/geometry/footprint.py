"""Exact collision checks of a robot's footprint at a pose (numba-compiled).

A pose is ``(x, y, theta)``: the reference point in cell units (the conventions of
:mod:`rpnn.geometry`) and the heading in radians from ``+x`` towards ``+y``. The
footprint is given to the kernels as the float64 array ``fp = [kind, front, back,
half_width]`` (:meth:`rpnn.maps.poses.Footprint.kernel_params`):

* ``kind == KIND_DISC``: the closed disc of radius ``half_width`` centred ``front`` cells
  ahead of the reference point (``back`` is unused);
* ``kind == KIND_RECTANGLE``: the closed rectangle spanning ``-back .. front`` along the
  heading and ``-half_width .. half_width`` across it.

The collision rule
------------------
A pose is **free** iff the closed footprint lies strictly inside the open map rectangle
``(0, W) x (0, H)`` and is disjoint from every occupied closed cell square
``[c, c + 1] x [r, r + 1]``. Touching an obstacle, at an edge or a corner, or touching the
map's border counts as collision: a conservative rule for a robot with a size (the point
robot's rule of :mod:`rpnn.geometry.collision`, which lets a path run along a wall, is for
points). The complement of the open map rectangle is the union of the closed squares of
the cells outside the map, so "outside the map is obstacle" is the same rule.

The test is exact up to floating-point rounding (no tolerance: poses within about
``1e-15`` cells of touching may go either way) and visits only the cells of the
footprint's bounding box: a rectangle is tested against each occupied cell there with the
separating-axis theorem (closed sets: a zero gap is contact), a disc by the distance from
its centre to the closest point of each occupied square.
"""

from __future__ import annotations

import math

from numba import njit

__all__ = [
    "KIND_DISC",
    "KIND_RECTANGLE",
    "pose_is_free_exact",
    "poses_are_free_exact",
    "straight_is_free_exact",
]

#: ``fp[0]`` of a disc footprint.
KIND_DISC = 0
#: ``fp[0]`` of a rectangle footprint.
KIND_RECTANGLE = 1

# The kernels allocate nothing, so they are compiled without numba's reference counting
# (``_nrt=False``): with it every call increfs and decrefs its array arguments (atomic
# operations, some 30 ns a call, a third of the exact test of a 4 x 2 rectangle), and
# numba's pruning pass leaves them in around these loops. Callers compiled with it are
# unaffected (the arrays are borrowed for the call).


@njit(cache=True, _nrt=False)
def _rectangle_is_free(occ, front, back, hw, x, y, c, s):
    h, w = occ.shape
    # The rectangle's bounding box: centre m ahead along the heading, half-length a.
    m = 0.5 * (front - back)
    a = 0.5 * (front + back)
    ac, as_ = abs(c), abs(s)
    bx, by = x + m * c, y + m * s
    ex = a * ac + hw * as_
    ey = a * as_ + hw * ac
    xmin, xmax, ymin, ymax = bx - ex, bx + ex, by - ey, by + ey
    if not (xmin > 0.0 and ymin > 0.0 and xmax < w and ymax < h):
        return False  # touches or leaves the open map rectangle
    # Cells whose closed square meets the box: c + 1 >= xmin and c <= xmax.
    c0 = max(int(math.ceil(xmin)) - 1, 0)
    c1 = min(int(math.floor(xmax)), w - 1)
    r0 = max(int(math.ceil(ymin)) - 1, 0)
    r1 = min(int(math.floor(ymax)), h - 1)
    e = 0.5 * (ac + as_)  # a unit square's half extent along the heading and across it
    for r in range(r0, r1 + 1):
        dy = r + 0.5 - y
        for col in range(c0, c1 + 1):
            if not occ[r, col]:
                continue
            dx = col + 0.5 - x
            du = dx * c + dy * s  # the square's centre in the body frame
            dv = dy * c - dx * s
            # The x and y axes overlap by the choice of cells; a strict gap along the
            # heading or across it separates the two closed sets.
            if du - e > front or du + e < -back or dv - e > hw or dv + e < -hw:
                continue
            return False
    return True


@njit(cache=True, _nrt=False)
def _disc_is_free(occ, ahead, radius, x, y, c, s):
    h, w = occ.shape
    cx, cy = x + ahead * c, y + ahead * s
    if not (cx - radius > 0.0 and cy - radius > 0.0 and cx + radius < w and cy + radius < h):
        return False
    c0 = max(int(math.ceil(cx - radius)) - 1, 0)
    c1 = min(int(math.floor(cx + radius)), w - 1)
    r0 = max(int(math.ceil(cy - radius)) - 1, 0)
    r1 = min(int(math.floor(cy + radius)), h - 1)
    r2 = radius * radius
    for r in range(r0, r1 + 1):
        py = min(max(cy, r), r + 1.0)
        dy2 = (cy - py) * (cy - py)
        if dy2 > r2:
            continue
        for col in range(c0, c1 + 1):
            if not occ[r, col]:
                continue
            px = min(max(cx, col), col + 1.0)
            if dy2 + (cx - px) * (cx - px) <= r2:
                return False
    return True


@njit(cache=True, _nrt=False)
def pose_is_free_exact(occ, fp, x, y, theta):
    """Whether the footprint at pose ``(x, y, theta)`` is free (the module's rule).

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
        Occupancy grid, ``True`` = obstacle.
    fp : ndarray of shape (4,), float64
        ``[kind, front, back, half_width]`` (:meth:`Footprint.kernel_params
        <rpnn.maps.poses.Footprint.kernel_params>`).
    x, y : float
        The reference point in cell units.
    theta : float
        The heading in radians from ``+x`` towards ``+y``.

    Returns
    -------
    bool
        ``False`` when the closed footprint touches an occupied cell or the map's border,
        leaves the map, or when a coordinate is not finite.
    """
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(theta)):
        return False
    c = math.cos(theta)
    s = math.sin(theta)
    if int(fp[0]) == KIND_DISC:
        return _disc_is_free(occ, fp[1], fp[3], x, y, c, s)
    return _rectangle_is_free(occ, fp[1], fp[2], fp[3], x, y, c, s)


@njit(cache=True, _nrt=False)
def poses_are_free_exact(occ, fp, poses):
    """Whether the footprint is free at every pose (:func:`pose_is_free_exact`).

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
    fp : ndarray of shape (4,), float64
    poses : ndarray of shape (N, 3), float64
        ``(x, y, theta)`` rows.

    Returns
    -------
    bool
        ``True`` for ``N == 0``.
    """
    for i in range(poses.shape[0]):
        if not pose_is_free_exact(occ, fp, poses[i, 0], poses[i, 1], poses[i, 2]):
            return False
    return True


@njit(cache=True, _nrt=False)
def straight_is_free_exact(occ, fp, x, y, theta, length, step):
    """Whether the footprint is free at a pose and along a straight drive from it.

    The drive keeps the heading and covers ``length`` cells of arc length (negative:
    backwards); it is checked at ``max(ceil(|length| / step), 1)`` evenly spaced poses, its
    end included. The car problem sets and the page's generated car problems ask this of
    a start (driving out) and a goal (driving in, ``length < 0``).

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
    fp : ndarray of shape (4,), float64
    x, y, theta : float
        The pose.
    length : float
        Signed length of the straight, cells.
    step : float
        Largest spacing of the checks (``Footprint.check_step``), > 0.

    Returns
    -------
    bool
    """
    if not pose_is_free_exact(occ, fp, x, y, theta):
        return False
    n = max(math.ceil(abs(length) / step), 1)
    c, s = math.cos(theta), math.sin(theta)
    for i in range(1, n + 1):
        d = length * i / n
        if not pose_is_free_exact(occ, fp, x + d * c, y + d * s, theta):
            return False
    return True

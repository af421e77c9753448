"""The eight symmetries of a grid (the dihedral group D4), on maps and on points.

A symmetry is an int ``k`` in ``0 .. 7`` (:data:`DIHEDRAL`) read as three bits, applied in
this order: ``k & 4`` transposes (``(H, W)`` becomes ``(W, H)``, a point ``(x, y)`` becomes
``(y, x)``), then ``k & 2`` flips the rows (``y -> H - y``), then ``k & 1`` flips the columns
(``x -> W - x``), with ``H, W`` the shape at that step. ``0`` is the identity; the eight
values give the four rotations and the four reflections. Cell ``(r, c)`` covers
``x in [c, c + 1)``, ``y in [r, r + 1)`` (:mod:`rpnn.geometry.coords`), so a cell centre
maps to the centre of the cell its array value moves to, and any-angle path lengths,
collision checks and the optimal cost are unchanged by a symmetry.

Examples
--------
>>> import numpy as np
>>> a = np.arange(6).reshape(2, 3)
>>> transform_grid(a, 4).shape
(3, 2)
>>> transform_points(np.array([[0.5, 0.5]]), (2, 3), 1).tolist()
[[2.5, 0.5]]
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "DIHEDRAL",
    "transform_grid",
    "transform_headings",
    "transform_points",
    "transformed_shape",
]

#: The eight symmetries of a grid, ``0`` the identity.
DIHEDRAL: tuple[int, ...] = tuple(range(8))


def _check(k: int) -> int:
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 0 <= k < 8:
        raise ValueError(f"a grid symmetry is an int in 0..7, got {k!r}")
    return int(k)


def transformed_shape(shape: tuple[int, int], k: int) -> tuple[int, int]:
    """``(H, W)`` after symmetry ``k``: swapped when ``k`` transposes."""
    h, w = int(shape[0]), int(shape[1])
    return (w, h) if _check(k) & 4 else (h, w)


def transform_grid(grid: np.ndarray, k: int) -> np.ndarray:
    """Apply symmetry ``k`` to a grid.

    Parameters
    ----------
    grid : ndarray of shape (H, W, ...)
        Any dtype; trailing axes are carried along.
    k : int
        ``0 .. 7`` (module docstring).

    Returns
    -------
    ndarray of shape (H, W, ...) or (W, H, ...)
        A contiguous copy.
    """
    k = _check(k)
    a = np.asarray(grid)
    if k & 4:
        a = np.swapaxes(a, 0, 1)
    if k & 2:
        a = a[::-1]
    if k & 1:
        a = a[:, ::-1]
    return np.ascontiguousarray(a)


def transform_points(xy: np.ndarray, shape: tuple[int, int], k: int) -> np.ndarray:
    """Apply symmetry ``k`` of an ``(H, W)`` map to points.

    Parameters
    ----------
    xy : array_like of shape (..., 2)
        Points ``(x, y)`` in cell units.
    shape : (int, int)
        ``(H, W)`` of the map *before* the symmetry.
    k : int
        ``0 .. 7``.

    Returns
    -------
    ndarray of shape (..., 2), float64
    """
    k = _check(k)
    p = np.array(xy, dtype=np.float64)
    h, w = int(shape[0]), int(shape[1])
    if k & 4:
        p = p[..., ::-1].copy()
        h, w = w, h
    if k & 2:
        p[..., 1] = h - p[..., 1]
    if k & 1:
        p[..., 0] = w - p[..., 0]
    return p


def transform_headings(theta, k: int) -> np.ndarray:
    """Apply symmetry ``k`` to headings (a car pose's ``theta``, radians from ``+x``
    towards ``+y``): the direction ``(cos, sin)`` moves as a vector does under
    :func:`transform_points` (a reflection turns a left curve into a right one, which a
    Dubins or Reeds–Shepp car drives as well).

    Parameters
    ----------
    theta : array_like of shape (...,)
    k : int
        ``0 .. 7``.

    Returns
    -------
    ndarray of shape (...,), float64
        In ``(-pi, pi]``.

    Examples
    --------
    >>> transform_headings([0.0, np.pi / 2], 4).round(4).tolist()  # transpose: x <-> y
    [1.5708, 0.0]
    """
    k = _check(k)
    t = np.asarray(theta, dtype=np.float64)
    dx, dy = np.cos(t), np.sin(t)
    if k & 4:
        dx, dy = dy, dx
    if k & 2:
        dy = -dy
    if k & 1:
        dx = -dx
    return np.arctan2(dy, dx)

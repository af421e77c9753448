"""A plain footprint-versus-cells collision test: what :mod:`rpnn.geometry.footprint` must
answer.

Written independently of the compiled kernel and of rpnn (pure Python and numpy, no
numba). The rule: a pose ``(x, y, theta)`` is free iff the closed footprint lies strictly
inside the open map rectangle ``(0, W) x (0, H)`` and is disjoint from every occupied closed
cell square ``[c, c + 1] x [r, r + 1]`` (touching counts as collision).

* A rectangle becomes its four corners (``fp = [kind, front, back, half_width]``, the
  rectangle spanning ``-back .. front`` along the heading). It is inside the open map iff
  every corner is (a convex polygon is the hull of its corners), and it meets a cell square
  iff no edge normal of either polygon separates their vertex projections by a strict gap
  (the separating-axis theorem for two closed convex polygons; the normals come from the
  polygons' edges, not from the heading).
* A disc is inside the open map iff its centre is farther than its radius from each side,
  and meets a square iff the square's closest point to its centre is within the radius.

Every occupied cell of the map whose square might be within reach is tested; the map's
border is tested apart from the cells. Slow: a few hundred poses a second.
"""

from __future__ import annotations

import math

import numpy as np

KIND_DISC = 0
KIND_RECTANGLE = 1


def rectangle_corners(fp, pose) -> list[tuple[float, float]]:
    """The rectangle's four ``(x, y)`` corners at ``pose``, counter-clockwise."""
    _, front, back, hw = (float(v) for v in fp)
    x, y, th = (float(v) for v in pose)
    c, s = math.cos(th), math.sin(th)
    local = [(front, -hw), (front, hw), (-back, hw), (-back, -hw)]
    return [(x + u * c - v * s, y + u * s + v * c) for u, v in local]


def _normals(poly):
    n = len(poly)
    out = []
    for i in range(n):
        (ax, ay), (bx, by) = poly[i], poly[(i + 1) % n]
        out.append((by - ay, ax - bx))  # perpendicular to the edge (length irrelevant)
    return out


def convex_polygons_meet(p, q) -> bool:
    """Whether two closed convex polygons (lists of ``(x, y)``) share a point."""
    for nx, ny in _normals(p) + _normals(q):
        if nx == 0.0 and ny == 0.0:
            continue
        pp = [px * nx + py * ny for px, py in p]
        qq = [qx * nx + qy * ny for qx, qy in q]
        if max(pp) < min(qq) or max(qq) < min(pp):
            return False
    return True


def disc_meets_square(cx, cy, radius, r, c) -> bool:
    """Whether the closed disc meets the closed square of cell ``(r, c)``."""
    px = min(max(cx, c), c + 1)
    py = min(max(cy, r), r + 1)
    return math.hypot(cx - px, cy - py) <= radius


def _params(fp) -> list[float]:
    """``[kind, front, back, half_width]`` of a ``Footprint`` or of those four numbers."""
    return [float(v) for v in (fp.kernel_params() if hasattr(fp, "kernel_params") else fp)]


def pose_is_free_slow(occ, fp, pose) -> bool:
    """Whether the footprint ``fp`` (a ``Footprint`` or its four kernel parameters) at
    ``pose`` ``(x, y, theta)`` is free (the rule above)."""
    fp = _params(fp)
    occ = np.asarray(getattr(occ, "occupancy", occ), dtype=bool)
    h, w = occ.shape
    x, y, th = (float(v) for v in pose)
    if not all(math.isfinite(v) for v in (x, y, th)):
        return False
    kind = int(fp[0])
    reach = (
        abs(float(fp[1])) + float(fp[3])
        if kind == KIND_DISC
        else math.hypot(max(float(fp[1]), float(fp[2])), float(fp[3]))
    )
    r_lo, r_hi = max(int(y - reach) - 2, 0), min(int(y + reach) + 2, h - 1)
    c_lo, c_hi = max(int(x - reach) - 2, 0), min(int(x + reach) + 2, w - 1)
    window = occ[r_lo : r_hi + 1, c_lo : c_hi + 1]
    cells = [(int(r) + r_lo, int(c) + c_lo) for r, c in np.argwhere(window)]
    if kind == KIND_DISC:
        rad = float(fp[3])
        cx, cy = x + float(fp[1]) * math.cos(th), y + float(fp[1]) * math.sin(th)
        if not (rad < cx < w - rad and rad < cy < h - rad):
            return False
        return not any(disc_meets_square(cx, cy, rad, r, c) for r, c in cells)
    poly = rectangle_corners(fp, pose)
    if not all(0.0 < px < w and 0.0 < py < h for px, py in poly):
        return False
    for r, c in cells:
        square = [(c, r), (c + 1, r), (c + 1, r + 1), (c, r + 1)]
        if convex_polygons_meet(poly, square):
            return False
    return True


def path_is_free_slow(occ, fp, poses) -> bool:
    """Whether the footprint is free at every pose of ``poses`` (array_like ``(N, 3)``).

    ``occ`` may be a ``GridMap`` or its occupancy, ``fp`` a ``Footprint`` or its parameters.
    """
    fp = _params(fp)
    return all(pose_is_free_slow(occ, fp, p) for p in np.asarray(poses, dtype=float).reshape(-1, 3))

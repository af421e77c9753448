"""A plain swept-cells rule: what :meth:`rpnn.maps.poses.CarRobot.swept_cells` must answer.

Written independently of the compiled kernel (pure Python, no numba, no separating axes).
The rule: cell ``(r, c)`` is swept iff the closed footprint at some given pose overlaps the
cell's open interior ``(c, c + 1) x (r, r + 1)``.

* A rectangle (``fp = [kind, front, back, half_width]``, spanning ``-back .. front`` along
  the heading): the cell square is clipped by the rectangle's four half-planes
  (Sutherland–Hodgman); the closed rectangle meets the open square iff the clipped polygon
  has a positive area (two convex polygons with interiors share an interior point iff their
  intersection has an area; touching along an edge or at a corner leaves none).
* A disc: the closed cell square's closest point to the centre lies closer than the radius.

Every cell of the map is tested at every pose: slow, for small maps and few poses.
"""

from __future__ import annotations

import math

import numpy as np

KIND_DISC = 0
_AREA_EPS = 1e-12  # clipping by a half-plane through an edge leaves a sliver of round-off


def _clip(poly, nx, ny, d):
    """The part of polygon ``poly`` (list of (x, y)) where ``nx x + ny y <= d``."""
    out = []
    for i in range(len(poly)):
        p, q = poly[i], poly[(i + 1) % len(poly)]
        fp, fq = nx * p[0] + ny * p[1] - d, nx * q[0] + ny * q[1] - d
        if fp <= 0:
            out.append(p)
        if (fp < 0 < fq) or (fq < 0 < fp):
            t = fp / (fp - fq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def _area(poly):
    return 0.5 * abs(
        sum(
            poly[i][0] * poly[(i + 1) % len(poly)][1] - poly[(i + 1) % len(poly)][0] * poly[i][1]
            for i in range(len(poly))
        )
    )


def cell_overlaps_slow(fp, pose, r: int, c: int) -> bool:
    """Whether the closed footprint ``fp`` at ``pose`` meets the open cell ``(r, c)``."""
    x, y, th = (float(v) for v in pose)
    kind, front, back, hw = (float(v) for v in fp)
    co, si = math.cos(th), math.sin(th)
    if int(kind) == KIND_DISC:
        cx, cy = x + front * co, y + front * si
        qx, qy = min(max(cx, c), c + 1), min(max(cy, r), r + 1)
        return math.hypot(cx - qx, cy - qy) < hw
    poly = [(c, r), (c + 1, r), (c + 1, r + 1), (c, r + 1)]
    ref_along, ref_across = x * co + y * si, -x * si + y * co
    for nx, ny, d in (
        (co, si, ref_along + front),
        (-co, -si, -(ref_along - back)),
        (-si, co, ref_across + hw),
        (si, -co, -(ref_across - hw)),
    ):
        poly = _clip(poly, nx, ny, d)
        if len(poly) < 3:
            return False
    return _area(poly) > _AREA_EPS


def swept_cells_slow(fp, poses, shape) -> np.ndarray:
    """(H, W) bool: the cells the footprint ``fp`` overlaps at some pose of ``poses`` (M, 3)."""
    h, w = shape
    out = np.zeros((h, w), dtype=bool)
    for pose in np.asarray(poses, dtype=float).reshape(-1, 3):
        for r in range(h):
            for c in range(w):
                if not out[r, c] and cell_overlaps_slow(fp, pose, r, c):
                    out[r, c] = True
    return out

"""Plain direction fields: what :mod:`rpnn.planning.car_region`'s must answer.

Written independently of the vectorised code (pure Python loops, no SciPy):

* the structure tensor of a probability map: central differences (one-sided at the
  border) of the map smoothed by a Gaussian of ``derivative_scale``, each product of them
  smoothed by a Gaussian of ``scale`` (both separable, truncated at ``int(4 sigma + 0.5)``
  cells, the border cells repeated, weights summing to one); the direction is
  perpendicular to the tensor's principal axis, in ``[-pi/2, pi/2)``, none where the
  tensor is flat or its coherence ``(l1 - l2) / (l1 + l2)`` is below the threshold;
* the nearest segment of a polyline to each cell centre (the first of those within ``tie``
  of the nearest), and that segment's direction.
"""

from __future__ import annotations

import math

import numpy as np


def _gradient(p):
    h, w = len(p), len(p[0])
    gx = [[0.0] * w for _ in range(h)]
    gy = [[0.0] * w for _ in range(h)]
    for r in range(h):
        for c in range(w):
            if c == 0:
                gx[r][c] = p[r][1] - p[r][0]
            elif c == w - 1:
                gx[r][c] = p[r][c] - p[r][c - 1]
            else:
                gx[r][c] = (p[r][c + 1] - p[r][c - 1]) / 2.0
            if r == 0:
                gy[r][c] = p[1][c] - p[0][c]
            elif r == h - 1:
                gy[r][c] = p[r][c] - p[r - 1][c]
            else:
                gy[r][c] = (p[r + 1][c] - p[r - 1][c]) / 2.0
    return gx, gy


def _gauss(a, scale):
    h, w = len(a), len(a[0])
    k = int(4.0 * scale + 0.5)
    weights = [math.exp(-0.5 * (i / scale) ** 2) for i in range(-k, k + 1)]
    total = sum(weights)
    weights = [x / total for x in weights]
    rows = [[0.0] * w for _ in range(h)]
    for r in range(h):
        for c in range(w):
            rows[r][c] = sum(
                wt * a[r][min(max(c + i, 0), w - 1)]
                for wt, i in zip(weights, range(-k, k + 1), strict=True)
            )
    out = [[0.0] * w for _ in range(h)]
    for r in range(h):
        for c in range(w):
            out[r][c] = sum(
                wt * rows[min(max(r + i, 0), h - 1)][c]
                for wt, i in zip(weights, range(-k, k + 1), strict=True)
            )
    return out


def structure_directions_slow(prob, scale: float, min_coherence: float,
                              derivative_scale: float) -> np.ndarray:  # fmt: skip
    p = [[float(v) for v in row] for row in np.asarray(prob, dtype=np.float64)]
    h, w = len(p), len(p[0])
    gx, gy = _gradient(_gauss(p, derivative_scale))
    prod = lambda f: [[f(r, c) for c in range(w)] for r in range(h)]  # noqa: E731
    jxx = _gauss(prod(lambda r, c: gx[r][c] * gx[r][c]), scale)
    jxy = _gauss(prod(lambda r, c: gx[r][c] * gy[r][c]), scale)
    jyy = _gauss(prod(lambda r, c: gy[r][c] * gy[r][c]), scale)
    out = np.full((h, w), np.nan)
    for r in range(h):
        for c in range(w):
            a, b, d = jxx[r][c], jxy[r][c], jyy[r][c]
            trace = a + d
            spread = math.sqrt((a - d) ** 2 + 4.0 * b * b)
            if not trace > 1e-12 or spread < min_coherence * trace:
                continue
            across = 0.5 * math.atan2(2.0 * b, a - d)  # the gradient's axis
            along = across + math.pi / 2.0
            while along >= math.pi / 2.0:
                along -= math.pi
            while along < -math.pi / 2.0:
                along += math.pi
            out[r, c] = along
    return out


def path_directions_slow(mask, path_xy, tie: float = 1e-9) -> np.ndarray:
    h, w = mask.shape
    out = np.full((h, w), np.nan)
    segs = []
    for (ax, ay), (bx, by) in zip(path_xy[:-1], path_xy[1:], strict=True):
        if (bx - ax) ** 2 + (by - ay) ** 2 > 0:
            segs.append((float(ax), float(ay), float(bx), float(by)))
    if not segs:
        return out
    for r in range(h):
        for c in range(w):
            if not mask[r, c]:
                continue
            px, py = c + 0.5, r + 0.5
            dists = []
            for ax, ay, bx, by in segs:
                ex, ey = bx - ax, by - ay
                t = min(max(((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey), 0.0), 1.0)
                dists.append((px - ax - t * ex) ** 2 + (py - ay - t * ey) ** 2)
            near = min(dists)
            i = next(i for i, d in enumerate(dists) if d <= near + tie)
            ax, ay, bx, by = segs[i]
            out[r, c] = math.atan2(by - ay, bx - ax)
    return out

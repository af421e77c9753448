"""Ground-truth promising regions: free cells near the optimal path."""

from __future__ import annotations

import numpy as np
from numba import njit

from rpnn.errors import ConfigError

#: Default region radius as a share of the map side (3 %, about 8 cells at 256).
DEFAULT_RADIUS_FRACTION = 0.03
_MIN_RADIUS = float(np.sqrt(0.5))


def default_region_radius(shape: tuple[int, int]) -> float:
    """The default label radius, ``0.03 * max(H, W)`` cells (never below ``sqrt(1/2)``)."""
    return max(DEFAULT_RADIUS_FRACTION * max(shape), _MIN_RADIUS)


@njit(cache=True)
def _mark_near_segments(occ, path_xy, radius, out):
    h, w = occ.shape
    r2 = radius * radius
    for i in range(path_xy.shape[0] - 1):
        ax, ay = path_xy[i, 0], path_xy[i, 1]
        bx, by = path_xy[i + 1, 0], path_xy[i + 1, 1]
        ex, ey = bx - ax, by - ay
        ll = ex * ex + ey * ey
        c0 = max(int(np.floor(min(ax, bx) - radius - 0.5)), 0)
        c1 = min(int(np.ceil(max(ax, bx) + radius + 0.5)), w - 1)
        r0 = max(int(np.floor(min(ay, by) - radius - 0.5)), 0)
        r1 = min(int(np.ceil(max(ay, by) + radius + 0.5)), h - 1)
        for r in range(r0, r1 + 1):
            py = r + 0.5
            for c in range(c0, c1 + 1):
                if out[r, c] or occ[r, c]:
                    continue
                px = c + 0.5
                t = 0.0
                if ll > 0.0:
                    t = ((px - ax) * ex + (py - ay) * ey) / ll
                    t = min(max(t, 0.0), 1.0)
                qx = ax + t * ex - px
                qy = ay + t * ey - py
                if qx * qx + qy * qy <= r2:
                    out[r, c] = True


def region_mask(occupancy: np.ndarray, path_xy: np.ndarray, radius: float) -> np.ndarray:
    """Free cells whose centre lies within ``radius`` of a polyline.

    With ``radius >= sqrt(1/2)`` every free cell whose interior the path crosses is
    included, so the region always covers the path.

    Parameters
    ----------
    occupancy : ndarray of shape (H, W), bool
    path_xy : ndarray of shape (N, 2), float64
        Polyline vertices ``(x, y)``, ``N >= 1``.
    radius : float
        Distance in cells, at least ``sqrt(1/2)``.

    Returns
    -------
    mask : ndarray of shape (H, W), bool
    """
    if not radius >= _MIN_RADIUS:
        raise ConfigError(
            f"region radius must be at least sqrt(1/2) = {_MIN_RADIUS:.3f} cells so the region "
            f"covers the path, got {radius}"
        )
    occ = np.ascontiguousarray(occupancy, dtype=np.bool_)
    path = np.ascontiguousarray(path_xy, dtype=np.float64).reshape(-1, 2)
    out = np.zeros(occ.shape, dtype=np.bool_)
    _mark_near_segments(occ, path, float(radius), out)
    return out

"""``parking``: parking lots, the car-like robot's home ground.

Rows of bays between aisles, inside an outer wall with one to three entrances. A bay is
an open slot between two thin dividers, backed by a wall (or by the facing row's bays);
a share of the bays holds a parked car (a filled block slightly smaller than the slot),
and islands with a few trees end some rows. At a 256-cell side a bay is about 7 cells
wide and 12 deep and an aisle 14-22 cells wide, so a car of about 5 x 2.5 cells with a
turning radius of 5-8 cells parks in it. :func:`bay_poses` lists where a car parks.
"""

from __future__ import annotations

import math

import numpy as np

from rpnn.maps.families._base import _family

__all__ = ["bay_poses", "parking"]


def _layout(h: int, w: int, rng: np.random.Generator):
    """Sizes in cells from the short side, and the rows' top edges."""
    s = min(h, w)
    u = s / 256.0
    bay_w = max(3, round(7 * u * rng.uniform(0.9, 1.15)))
    bay_d = max(5, round(12 * u * rng.uniform(0.9, 1.15)))
    aisle = max(5, round(s * rng.uniform(0.055, 0.085)))
    wall = max(1, round(2 * u))
    margin = wall + aisle  # the outer aisle runs along the outer wall
    # double rows (bays facing up above bays facing down), the spare height shared out
    # between the aisles so the lot fills the map
    n = max((h - 2 * margin + aisle) // (2 * bay_d + aisle), 1)
    spare = max(h - 2 * margin - n * 2 * bay_d - (n - 1) * aisle, 0)
    pitch = 2 * bay_d + aisle + spare / max(n, 1)
    rows = [round(margin + spare / (2 * n) + i * pitch) for i in range(n)]
    return bay_w, bay_d, aisle, wall, margin, rows


@_family(free_range=(0.4, 0.95))
def parking(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    occupied: tuple[float, float] = (0.2, 0.6),
    islands: float = 0.3,
) -> np.ndarray:
    """A parking lot of double rows of bays (see the module notes).

    Parameters
    ----------
    occupied : (float, float)
        Range of the share of bays with a parked car.
    islands : float
        Probability that a row ends in an island with trees.
    """
    occ = np.zeros((h, w), dtype=bool)
    bay_w, bay_d, aisle, wall, margin, rows = _layout(h, w, rng)
    occ[:wall] = occ[-wall:] = True
    occ[:, :wall] = occ[:, -wall:] = True
    for side in rng.choice(4, size=int(rng.integers(1, 4)), replace=False):
        _entrance(occ, int(side), aisle, wall, rng)
    share = rng.uniform(*occupied)
    x0 = margin
    n_bays = max((w - 2 * margin) // bay_w, 1)
    for top in rows:
        mid = top + bay_d  # the wall between the two halves of a double row
        occ[mid - wall // 2 - (wall % 2) : mid + wall // 2, x0 : x0 + n_bays * bay_w] = True
        reach = round(0.8 * bay_d)
        for k in range(n_bays + 1):  # dividers, four fifths of a bay deep, both halves
            x = x0 + k * bay_w
            occ[mid - reach : mid + reach, x : x + 1] = True
        for k in range(n_bays):
            for lo, hi in ((top, mid - wall), (mid + wall, top + 2 * bay_d)):
                if rng.random() < share:  # a parked car, a cell clear of the dividers
                    bx = x0 + k * bay_w
                    occ[lo + 1 : hi - 1, bx + 2 : bx + bay_w - 1] = True
        if rng.random() < islands:
            _island(occ, top, x0 + n_bays * bay_w, bay_d, aisle, rng)
    return occ


def _entrance(occ: np.ndarray, side: int, aisle: int, wall: int, rng) -> None:
    h, w = occ.shape
    if side in (0, 1):  # top or bottom
        c = int(rng.integers(aisle, max(w - 2 * aisle, aisle + 1)))
        rows = slice(0, wall) if side == 0 else slice(h - wall, h)
        occ[rows, c : c + aisle] = False
    else:
        r = int(rng.integers(aisle, max(h - 2 * aisle, aisle + 1)))
        cols = slice(0, wall) if side == 2 else slice(w - wall, w)
        occ[r : r + aisle, cols] = False


def _island(occ: np.ndarray, top: int, x_end: int, bay_d: int, aisle: int, rng) -> None:
    """Trees at a row's end (discs, kept clear of the aisle beyond)."""
    h, w = occ.shape
    yy, xx = np.mgrid[:h, :w]
    for _ in range(int(rng.integers(1, 4))):
        cx = x_end + rng.uniform(1, max(aisle / 3, 1.5))
        cy = top + rng.uniform(0.3, 1.7) * bay_d
        r = rng.uniform(0.8, 1.8) * max(bay_d / 8, 1)
        if cx + r < w - aisle:
            occ[(xx - cx) ** 2 + (yy - cy) ** 2 <= r * r] = True


def bay_poses(occupancy: np.ndarray, footprint_length: float) -> np.ndarray:
    """Where a car parks on a ``parking`` map: the free bays' centre lines.

    A bay is found as a free slot between two dividers; the pose is at the slot's middle,
    heading into it (nose first) or out of it. Maps of other families give few or none.

    Parameters
    ----------
    occupancy : ndarray of shape (H, W), bool
    footprint_length : float
        The car's length in cells (slots shorter than it are skipped).

    Returns
    -------
    ndarray of shape (N, 3), float64
        Poses ``(x, y, theta)`` (heading along the slot; both senses listed).
    """
    h, w = occupancy.shape
    out = []
    free = ~occupancy
    for r in range(1, h - 1):
        row = free[r]
        # a slot: a run of free cells whose cells above (or below) are wall at its end
        c = 1
        while c < w - 1:
            if not row[c]:
                c += 1
                continue
            start = c
            while c < w - 1 and row[c]:
                c += 1
            width = c - start
            if 2 <= width <= 12 and not row[start - 1] and not row[c]:
                depth = _free_depth(free, r, start, c)
                if depth >= footprint_length + 1:
                    out.append((0.5 * (start + c), r + 0.5))
    if not out:
        return np.zeros((0, 3))
    pts = np.array(out)
    # keep one pose per slot: the middle of each vertical run of candidate points
    keys = {}
    for x, y in pts:
        keys.setdefault(x, []).append(y)
    poses = []
    for x, ys in keys.items():
        ys = sorted(ys)
        runs, cur = [], [ys[0]]
        for y in ys[1:]:
            if y - cur[-1] <= 1.0:
                cur.append(y)
            else:
                runs.append(cur)
                cur = [y]
        runs.append(cur)
        for run in runs:
            if len(run) >= footprint_length:
                y = 0.5 * (run[0] + run[-1])
                poses += [(x, y, math.pi / 2), (x, y, -math.pi / 2)]
    return np.array(poses) if poses else np.zeros((0, 3))


def _free_depth(free: np.ndarray, r: int, c0: int, c1: int) -> int:
    """Free rows above and below row ``r`` over columns ``c0:c1``."""
    h = free.shape[0]
    up = r
    while up > 0 and free[up - 1, c0:c1].all():
        up -= 1
    down = r
    while down < h - 1 and free[down + 1, c0:c1].all():
        down += 1
    return down - up + 1

"""Private drawing helpers shared by the map families.

All work on an occupancy array ``occ`` of shape ``(H, W)``, bool, ``True`` = obstacle, in
``[row, col]`` order; randomness comes only from the ``rng`` argument.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from scipy import ndimage


def _cells(s: int, lo: float, hi: float, rng: np.random.Generator, minimum: int = 1) -> int:
    """A length of ``U(lo, hi) * s`` cells, rounded, at least ``minimum``."""
    return max(minimum, round(rng.uniform(lo, hi) * s))


def _fill(occ: np.ndarray, r0, c0, r1, c1, value: bool = True) -> None:
    """Set the rectangle rows ``[r0, r1)`` x cols ``[c0, c1)`` (clipped to the map)."""
    h, w = occ.shape
    r0, c0 = max(0, int(r0)), max(0, int(c0))
    r1, c1 = min(h, int(r1)), min(w, int(c1))
    if r1 > r0 and c1 > c0:
        occ[r0:r1, c0:c1] = value


def _random_blocks(
    occ: np.ndarray,
    rng: np.random.Generator,
    n: int,
    size_lo: int,
    size_hi: int,
    forbid: np.ndarray | None = None,
) -> None:
    """Paint ``n`` axis-aligned blocks with sides in ``[size_lo, size_hi]``.

    Blocks that would touch a ``True`` cell of ``forbid`` are dropped.
    """
    if n <= 0:
        return
    h, w = occ.shape
    bh = rng.integers(size_lo, size_hi + 1, n)
    bw = rng.integers(size_lo, size_hi + 1, n)
    r0 = rng.integers(0, np.maximum(1, h - bh + 1))
    c0 = rng.integers(0, np.maximum(1, w - bw + 1))
    for a, b, dh, dw in zip(r0.tolist(), c0.tolist(), bh.tolist(), bw.tolist(), strict=True):
        if forbid is not None and forbid[a : a + dh, b : b + dw].any():
            continue
        occ[a : a + dh, b : b + dw] = True


def _clutter(
    occ: np.ndarray,
    rng: np.random.Generator,
    obstacle_fraction: tuple[float, float],
    size_lo: int,
    size_hi: int,
    forbid: np.ndarray | None = None,
    oversample: float = 1.6,
) -> None:
    """Add random blocks until the obstacle share is about ``U(*obstacle_fraction)``.

    ``oversample`` compensates for blocks dropped by ``forbid`` and for overlaps.
    """
    target = rng.uniform(*obstacle_fraction)
    missing = max(0.0, target - np.count_nonzero(occ) / occ.size) * occ.size
    n = round(missing / ((size_lo + size_hi) / 2) ** 2 * oversample)
    _random_blocks(occ, rng, n, size_lo, size_hi, forbid=forbid)


def _gap_starts(length: int, widths: list[int], margin: int, rng: np.random.Generator):
    """Start positions of non-overlapping gaps, one per equal share of ``[0, length)``."""
    k = len(widths)
    share = length / k
    starts = []
    for i, g in enumerate(widths):
        lo = int(i * share) + margin
        hi = int((i + 1) * share) - g - margin
        starts.append(int(rng.integers(lo, hi + 1)) if hi > lo else max(0, lo))
    return starts


def _pick_cut(lo: int, hi: int, t: int, avoid, rng: np.random.Generator) -> int | None:
    """A wall position ``p`` in ``[lo, hi]`` with ``[p - 1, p + t + 1)`` clear of ``avoid``."""
    if hi < lo:
        return None
    p = np.arange(lo, hi + 1)
    ok = np.ones(p.size, dtype=bool)
    for a, b in avoid:
        ok &= (p + t + 1 <= a) | (p - 1 >= b)
    if not ok.any():
        return None
    return int(rng.choice(p[ok]))


def _carve(occ: np.ndarray, gaps: Iterable[tuple[int, int, int, int]]) -> None:
    """Clear each rectangle ``(r0, r1, c0, c1)`` of ``gaps`` (see :func:`_fill`)."""
    for r0, r1, c0, c1 in gaps:
        _fill(occ, r0, c0, r1, c1, False)


def _frame(h: int, w: int, t: int) -> np.ndarray:
    """An ``(h, w)`` bool rectangle whose border of thickness ``t`` is ``True``."""
    frame = np.ones((h, w), dtype=bool)
    frame[t:-t, t:-t] = False
    return frame


def _wall_rows(
    i: int,
    strip: float,
    h: int,
    s: int,
    wall_fraction: tuple[float, float],
    jitter: float,
    rng: np.random.Generator,
) -> tuple[int, int]:
    """First row and thickness of the ``i``-th of parallel walls ``strip`` rows apart.

    The thickness is ``U(*wall_fraction) * s`` cells (at least 1); the wall centre is
    ``(i + 1) * strip`` shifted by up to ``jitter * strip``, and the wall keeps one row
    clear of the top and bottom borders.
    """
    t = _cells(s, *wall_fraction, rng)
    centre = (i + 1) * strip + rng.uniform(-jitter, jitter) * strip
    return int(np.clip(round(centre - t / 2), 1, h - t - 1)), t


REFERENCE_SIDE = 256
"""Map side at which the feature sizes of the general families are quoted (in cells)."""


def _scaled(cells_at_256: float, s: int, minimum: int = 1) -> int:
    """``cells_at_256`` cells of a 256-cell side, scaled to a short side ``s``, rounded."""
    return max(minimum, round(cells_at_256 * s / REFERENCE_SIDE))


def _log_uniform(lo: float, hi: float, rng: np.random.Generator) -> float:
    """A draw from ``[lo, hi]`` uniform in ``log``: small and large scales equally often."""
    return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


def _round_blobs(h: int, w: int, n: int, radius: float, rng: np.random.Generator) -> np.ndarray:
    """An ``(h, w)`` bool grid of ``n`` discs of ``radius`` cells at random cells.

    One distance transform draws them all (fast for thousands of small discs).
    """
    centres = np.ones((h, w), dtype=bool)
    centres[rng.integers(0, h, n), rng.integers(0, w, n)] = False
    return ndimage.distance_transform_edt(centres) <= max(0.5, radius)


def _thick_segment(occ: np.ndarray, p0, p1, width: float, value: bool = False) -> None:
    """Set the cells whose centres lie within ``width / 2`` of the segment ``p0 -> p1``.

    ``p0`` and ``p1`` are ``(row, col)`` points; the band has round ends.
    """
    (r0, c0), (r1, c1) = p0, p1
    h, w = occ.shape
    rad = width / 2
    a0, a1 = max(0, int(min(r0, r1) - rad)), min(h, int(max(r0, r1) + rad) + 2)
    b0, b1 = max(0, int(min(c0, c1) - rad)), min(w, int(max(c0, c1) + rad) + 2)
    if a1 <= a0 or b1 <= b0:
        return
    yy = np.arange(a0, a1)[:, None] + 0.5
    xx = np.arange(b0, b1)[None, :] + 0.5
    dr, dc = r1 - r0, c1 - c0
    length2 = dr * dr + dc * dc
    u = np.clip(((yy - r0) * dr + (xx - c0) * dc) / length2, 0.0, 1.0) if length2 else 0.0
    d2 = (yy - (r0 + u * dr)) ** 2 + (xx - (c0 + u * dc)) ** 2
    occ[a0:a1, b0:b1][d2 <= rad * rad] = value


def _weighted_voronoi(h: int, w: int, sites: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """``(h, w)`` index of the site nearest each cell, distances divided by ``weight``.

    ``sites`` is ``(k, 2)`` ``(row, col)`` points and ``weight`` ``(k,)``; unequal weights
    curve the borders. Worked out on every second cell and blown up, so the borders step
    by two cells: callers draw them at least that wide.
    """
    yy = np.arange(0, h, 2, dtype=np.float32)[:, None] + 1.0
    xx = np.arange(0, w, 2, dtype=np.float32)[None, :] + 1.0
    site = sites.astype(np.float32)
    w2 = (weight.astype(np.float32) ** 2)[:, None, None]
    d2 = (yy[None] - site[:, 0, None, None]) ** 2 + (xx[None] - site[:, 1, None, None]) ** 2
    label = np.argmin(d2 / w2, axis=0)
    return np.repeat(np.repeat(label, 2, axis=0), 2, axis=1)[:h, :w]


def _label_borders(label: np.ndarray) -> np.ndarray:
    """``(H, W)`` bool: cells whose right or lower neighbour has another label."""
    border = np.zeros(label.shape, dtype=bool)
    border[:, :-1] |= label[:, 1:] != label[:, :-1]
    border[:-1, :] |= label[1:, :] != label[:-1, :]
    return border

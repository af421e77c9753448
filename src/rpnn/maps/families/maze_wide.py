"""The ``maze_wide`` family: mazes with corridors 1-16 and walls 1-4 cells wide (at 256)."""

from __future__ import annotations

import numpy as np

from rpnn.maps.families._base import _family
from rpnn.maps.families._draw import _log_uniform, _scaled
from rpnn.maps.families.maze import _maze_picture

__all__ = ["maze_wide"]


@_family(free_range=(0.15, 0.97))
def maze_wide(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    corridor: tuple[float, float] = (1.0, 16.0),
    wall: tuple[int, int] = (1, 4),
    braid: tuple[float, float] = (0.0, 0.3),
) -> np.ndarray:
    """A random spanning-tree maze with one corridor width and one wall thickness per map.

    Unlike ``maze`` (12-24 maze cells along the short side), the corridor width is drawn
    log-uniformly from ``corridor`` cells and the wall thickness uniformly from ``wall``
    cells, both quoted for a 256-cell short side and scaled with the map, so one map may
    be a dense labyrinth of 1-cell corridors and the next a few wide halls. Room left over
    by the lattice widens corridors (up to the largest width) and then the outer walls.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
    corridor : (float, float)
        Range of the corridor width in cells at a 256-cell short side.
    wall : (int, int)
        Range of the wall thickness in cells at a 256-cell short side.
    braid : (float, float)
        Range of the share of inner walls removed after the spanning tree (loops).

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    s = min(h, w)
    t = _scaled(int(rng.integers(wall[0], wall[1] + 1)), s)
    c_max = _scaled(corridor[1], s)
    c = min(_scaled(_log_uniform(*corridor, rng), s), c_max)
    # At least two maze cells along each side.
    c = max(1, min(c, (s - 3 * t) // 2))
    nr = max(2, (h - t) // (c + t))
    nc = max(2, (w - t) // (c + t))
    pic = _maze_picture(nr, nc, braid, rng)
    reps_r = _repeats(h, nr, c, t, max(c, c_max), rng)
    reps_c = _repeats(w, nc, c, t, max(c, c_max), rng)
    return np.repeat(np.repeat(pic, reps_r, axis=0), reps_c, axis=1)


def _repeats(
    length: int, n: int, c: int, t: int, c_max: int, rng: np.random.Generator
) -> np.ndarray:
    """Repeat counts: ``n + 1`` walls of ``t`` and ``n`` corridors of ``c`` to ``c_max``.

    The ``length - n c - (n + 1) t`` spare cells widen random corridors by one cell at a
    time up to ``c_max``; the rest thickens the two outer walls.
    """
    spare = length - n * c - (n + 1) * t
    corridors = np.full(n, c)
    widen = min(spare, n * (c_max - c))
    if widen > 0:
        # Spread the widening over random corridors, one cell per draw.
        extra = np.bincount(rng.choice(np.repeat(np.arange(n), c_max - c), widen, replace=False),
                            minlength=n)  # fmt: skip
        corridors += extra
    rest = spare - max(0, widen)
    reps = np.full(2 * n + 1, t)
    reps[1::2] = corridors
    reps[0] += rest // 2
    reps[-1] += rest - rest // 2
    return reps

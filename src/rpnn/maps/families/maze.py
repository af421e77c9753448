"""The ``maze`` family: a random perfect maze on a coarse lattice, lightly braided."""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import minimum_spanning_tree

from rpnn.maps.families._base import _family
from rpnn.maps.families._draw import _scaled

__all__ = ["maze"]

_MAX_WALL_AT_256 = 3
"""Thickest wall in cells at a 256-cell short side; scaled with larger maps."""


@_family
def maze(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    cells: tuple[int, int] = (12, 24),
    wall_ratio: tuple[float, float] = (0.15, 0.3),
    braid: tuple[float, float] = (0.0, 0.12),
) -> np.ndarray:
    """A random perfect maze on a coarse lattice, lightly braided.

    The passages form a uniform random spanning tree of the lattice (a minimum spanning
    tree with random weights); a share ``braid`` of the remaining inner walls is then
    removed to add loops.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
    cells : (int, int)
        Range of the number of maze cells along the short side (capped so that each
        lattice pitch is at least 3 cells).
    wall_ratio : (float, float)
        Range of wall thickness as a fraction of the lattice pitch, at least 1 cell and
        at most 3 cells at a 256-cell short side (``3 s / 256`` on larger maps).
    braid : (float, float)
        Range of the share of inner walls removed after the spanning tree.

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    s = min(h, w)
    n_short = int(rng.integers(cells[0], cells[1] + 1))
    n_short = max(2, min(n_short, (s - 1) // 3))
    pitch = s / n_short
    # The cap grows with the map: with a fixed 3-cell cap the walls thinned relative to
    # the pitch, the free fraction passed the 0.9 bound from about 512 cells on and sides
    # of 768 and more could not be drawn. It stays 3 up to a short side of 298, so maps
    # of 256 and smaller are unchanged.
    t_max = max(_MAX_WALL_AT_256, _scaled(_MAX_WALL_AT_256, s))
    t = int(np.clip(round(pitch * rng.uniform(*wall_ratio)), 1, t_max))
    nr = max(2, min(round(h / pitch), (h - 1) // 3))
    nc = max(2, min(round(w / pitch), (w - 1) // 3))
    pic = _maze_picture(nr, nc, braid, rng)
    reps_r = _lattice_repeats(h, nr, t, rng)
    reps_c = _lattice_repeats(w, nc, t, rng)
    return np.repeat(np.repeat(pic, reps_r, axis=0), reps_c, axis=1)


def _maze_picture(
    nr: int, nc: int, braid: tuple[float, float], rng: np.random.Generator
) -> np.ndarray:
    """A braided random spanning-tree maze on ``nr x nc`` cells as a small picture.

    Returns an ``(2 nr + 1, 2 nc + 1)`` bool array, ``True`` = wall: odd rows and
    columns are cells, even ones walls. The passages form a uniform random spanning tree
    (a minimum spanning tree with random weights); a share ``U(*braid)`` of the remaining
    inner walls is then removed to add loops.
    """
    # Uniform spanning tree over the nr x nc lattice: right edges then down edges.
    idx = np.arange(nr * nc).reshape(nr, nc)
    src = np.concatenate([idx[:, :-1].ravel(), idx[:-1, :].ravel()])
    dst = np.concatenate([idx[:, 1:].ravel(), idx[1:, :].ravel()])
    weight = rng.random(src.size) + 1e-3  # strictly positive: zeros would be dropped
    tree = minimum_spanning_tree(coo_matrix((weight, (src, dst)), shape=(nr * nc,) * 2))
    tree = tree.tocoo()
    a = np.minimum(tree.row, tree.col)
    b = np.maximum(tree.row, tree.col)
    is_open = np.zeros(src.size, dtype=bool)
    # Map (a, b) pairs back to edge indices: right edges have b == a + 1, down b == a + nc.
    n_right = nr * (nc - 1)
    right = b == a + 1
    ra, rc = np.divmod(a[right], nc)
    is_open[ra * (nc - 1) + rc] = True
    da = a[~right]
    is_open[n_right + da] = True
    closed = np.flatnonzero(~is_open)
    n_braid = round(rng.uniform(*braid) * closed.size)
    if n_braid:
        is_open[rng.choice(closed, n_braid, replace=False)] = True
    pic = np.ones((2 * nr + 1, 2 * nc + 1), dtype=bool)
    pic[1::2, 1::2] = False
    pic[1::2, 2:-1:2] = ~is_open[:n_right].reshape(nr, nc - 1)
    pic[2:-1:2, 1::2] = ~is_open[n_right:].reshape(nr - 1, nc)
    return pic


def _lattice_repeats(length: int, n: int, t: int, rng: np.random.Generator) -> np.ndarray:
    """Row (or column) repeat counts: ``n + 1`` walls of ``t`` and ``n`` corridors."""
    room = length - (n + 1) * t
    corridor = np.full(n, room // n)
    corridor[rng.choice(n, room - corridor.sum(), replace=False)] += 1
    reps = np.full(2 * n + 1, t)
    reps[1::2] = corridor
    return reps

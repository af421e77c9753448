"""The ``game`` family: open areas joined by narrow passes, scattered obstacles and blobs."""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import minimum_spanning_tree

from rpnn.maps.families._base import _family
from rpnn.maps.families._draw import (
    _label_borders,
    _log_uniform,
    _random_blocks,
    _round_blobs,
    _scaled,
    _thick_segment,
    _weighted_voronoi,
)

__all__ = ["game"]


@_family
def game(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    areas: tuple[int, int] = (3, 9),
    rock: tuple[float, float] = (3.0, 30.0),
    passes: tuple[float, float] = (2.0, 10.0),
    extra_passes: float = 0.35,
    clutter: tuple[float, float] = (0.0, 0.12),
    blob_share: float = 0.5,
) -> np.ndarray:
    """Open areas separated by rock, joined by narrow passes, with obstacles inside.

    The areas are the cells of a weighted Voronoi diagram of ``U(*areas)`` random sites
    (distance divided by a per-site weight, so the borders curve); rock ``rock`` cells
    thick (at a 256-cell short side, log-uniform) lines every border. Passes ``passes``
    cells wide are cut along the straight lines between the sites of neighbouring areas:
    one per edge of a random spanning tree of the neighbour graph (so every area is
    reachable), plus a share ``extra_passes`` of the other edges (loops, alternative
    routes). Each area then gets scattered obstacles (covering ``U(*clutter)``; rounded
    blobs with probability ``blob_share``, blocks otherwise) kept clear of the passes.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
    areas : (int, int)
        Range of the number of open areas.
    rock : (float, float)
        Range of the rock thickness between areas, in cells at a 256-cell short side
        (at least 2 cells).
    passes : (float, float)
        Range of pass widths, in cells at a 256-cell short side (at least 2 cells).
    extra_passes : float
        Share of the non-tree neighbour pairs that also get a pass.
    clutter : (float, float)
        Range of the share of the map covered by scattered obstacles.
    blob_share : float
        Probability that a scattered obstacle is a round blob rather than a block.

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    s = min(h, w)
    k = int(rng.integers(areas[0], areas[1] + 1))
    sites = rng.uniform((0, 0), (h, w), (k, 2))
    weight = rng.uniform(0.7, 1.4, k)
    label = _weighted_voronoi(h, w, sites, weight)
    thick = max(2, _scaled(_log_uniform(*rock, rng), s))
    occ = ndimage.distance_transform_edt(~_label_borders(label)) < thick / 2
    pairs = _neighbour_pairs(label)
    keep = pairs[_tree_and_extras(k, pairs, extra_passes, rng)]
    cut = np.zeros((h, w), dtype=bool)
    for a, b in keep.tolist():
        width = max(2.0, _log_uniform(*passes, rng) * s / 256)  # 1 would pinch diagonally
        _thick_segment(cut, sites[a], sites[b], width, True)
    occ &= ~cut
    forbid = ndimage.binary_dilation(cut, iterations=2) | occ
    _scatter(occ, rng, rng.uniform(*clutter), blob_share, s, forbid)
    return occ


def _neighbour_pairs(label: np.ndarray) -> np.ndarray:
    """``(m, 2)`` distinct pairs ``(a, b)``, ``a < b``, of labels that touch across an edge."""
    a = np.concatenate([label[:, 1:].ravel(), label[1:, :].ravel()])
    b = np.concatenate([label[:, :-1].ravel(), label[:-1, :].ravel()])
    differ = a != b
    pairs = np.stack([np.minimum(a, b)[differ], np.maximum(a, b)[differ]], axis=1)
    return np.unique(pairs, axis=0)


def _tree_and_extras(k: int, pairs: np.ndarray, extra: float, rng) -> np.ndarray:
    """Mask over ``pairs``: a random spanning tree plus a share ``extra`` of the rest."""
    if pairs.size == 0:
        return np.zeros(0, dtype=bool)
    weight = rng.random(len(pairs)) + 1e-3
    tree = minimum_spanning_tree(coo_matrix((weight, (pairs[:, 0], pairs[:, 1])), shape=(k, k)))
    tree = tree.tocoo()
    in_tree = {(min(a, b), max(a, b)) for a, b in zip(tree.row.tolist(), tree.col.tolist())}
    mask = np.array([(a, b) in in_tree for a, b in pairs.tolist()])
    return mask | (rng.random(len(pairs)) < extra)


def _scatter(occ, rng, share: float, blob_share: float, s: int, forbid: np.ndarray) -> None:
    """Scatter blobs and blocks (1-30 cells at 256) over about ``share`` of the map."""
    size = _scaled(_log_uniform(1.0, 30.0, rng), s)
    n = round(share * occ.size / max(1.0, size * size))
    n_blobs = int(rng.binomial(n, blob_share))
    blobs = _round_blobs(*occ.shape, n_blobs, size / 2, rng)
    # Blobs touching a pass (or the rock) are dropped as a whole, so none closes a pass.
    labels, _ = ndimage.label(blobs)
    bad = np.unique(labels[forbid & blobs])
    occ |= blobs & ~np.isin(labels, bad)
    _random_blocks(occ, rng, n - n_blobs, max(1, size // 2), max(1, size), forbid=forbid)

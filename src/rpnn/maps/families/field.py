"""The ``field`` family: random obstacle fields of square cells or round blobs."""

from __future__ import annotations

import numpy as np

from rpnn.maps.families._base import _family
from rpnn.maps.families._draw import _log_uniform, _round_blobs, _scaled

__all__ = ["field"]

_MODES = ("cells", "blobs")


@_family(free_range=(0.65, 0.95))
def field(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    mode: str | None = None,
    density: tuple[float, float] = (0.05, 0.35),
    scale: tuple[float, float] = (1.0, 30.0),
) -> np.ndarray:
    """Randomly scattered obstacles covering a share ``U(*density)`` of the map.

    ``cells``: each square of a lattice of side ``k`` cells is an obstacle with
    probability ``density`` (``k = 1`` is classic random-cell noise). ``blobs``: round
    obstacles of diameters ``0.7 k``, ``k`` and ``1.6 k`` at random places, as many as
    cover the target share in expectation. ``k`` is drawn log-uniformly from ``scale``
    (cells at a 256-cell short side). Pockets the obstacles enclose are filled, which
    adds a little to the share; the map is redrawn when the obstacle share leaves
    ``[0.05, 0.35]``.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
    mode : {"cells", "blobs"} or None
        ``None`` picks one at random.
    density : (float, float)
        Range of the target obstacle share.
    scale : (float, float)
        Range of the obstacle size in cells at a 256-cell short side.

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    if mode is None:
        mode = _MODES[int(rng.integers(0, 2))]
    if mode not in _MODES:
        raise ValueError(f"field mode must be one of {_MODES} or None, got {mode!r}")
    s = min(h, w)
    target = rng.uniform(*density)
    k = _scaled(_log_uniform(*scale, rng), s)
    if mode == "cells":
        coarse = rng.random((-(-h // k) + 1, -(-w // k) + 1)) < target
        big = np.repeat(np.repeat(coarse, k, axis=0), k, axis=1)
        dr, dc = (int(v) for v in rng.integers(0, k, 2))
        return np.ascontiguousarray(big[dr : dr + h, dc : dc + w])
    return _blobs(h, w, k, target, rng)


_BLOB_SIZES = np.array([0.7, 1.0, 1.6])
"""Blob diameters relative to ``k``: three sizes, one third of the blobs each."""


def _blobs(h: int, w: int, k: int, target: float, rng: np.random.Generator) -> np.ndarray:
    """Round blobs of diameters ``k * _BLOB_SIZES`` covering about ``target`` of the map.

    The count makes the expected covered share ``target`` (``n`` random discs of mean
    area ``a`` cover ``1 - exp(-n a / area)``); one distance transform per size draws
    all blobs of that size at once.
    """
    mean_area = float(np.mean(np.pi * (k * _BLOB_SIZES / 2) ** 2))
    n = max(1, round(-np.log(1 - target) * h * w / max(mean_area, 1.0)))
    occ = np.zeros((h, w), dtype=bool)
    for size, m in zip(_BLOB_SIZES, np.bincount(rng.integers(0, 3, n), minlength=3), strict=True):
        occ |= _round_blobs(h, w, int(m), k * size / 2, rng)
    return occ

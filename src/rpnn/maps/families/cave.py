"""The ``cave`` family: caves grown by a cellular automaton."""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from rpnn.maps.families._base import _family
from rpnn.maps.families._draw import _log_uniform, _scaled

__all__ = ["cave"]


@_family
def cave(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    fill: tuple[float, float] = (0.4, 0.5),
    scale: tuple[float, float] = (1.0, 12.0),
    steps: tuple[int, int] = (3, 6),
    smooth: int = 2,
) -> np.ndarray:
    """A cave: random rock smoothed by the 4-5 rule of a cellular automaton.

    Rock starts as random noise (share ``U(*fill)``) on a coarse lattice of pitch ``k``
    cells, ``k`` log-uniform in ``scale`` (cells at a 256-cell short side), with a rock
    border. Each step a lattice cell becomes rock when at least 5 of the 9 cells of its
    3 x 3 neighbourhood are rock. The lattice is then blown up to the map and smoothed by
    ``smooth`` more steps at full resolution (rounded walls, no staircase corners), so
    small ``k`` gives fine, twisty tunnels and large ``k`` big chambers.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
    fill : (float, float)
        Range of the initial rock share.
    scale : (float, float)
        Range of the lattice pitch in cells at a 256-cell short side.
    steps : (int, int)
        Range of automaton steps on the coarse lattice.
    smooth : int
        Automaton steps at full resolution.

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    s = min(h, w)
    k = _scaled(_log_uniform(*scale, rng), s)
    ch, cw = -(-h // k), -(-w // k)
    rock = rng.random((ch, cw)) < rng.uniform(*fill)
    rock[[0, -1], :] = True
    rock[:, [0, -1]] = True
    for _ in range(int(rng.integers(steps[0], steps[1] + 1))):
        rock = _step(rock)
    occ = np.repeat(np.repeat(rock, k, axis=0), k, axis=1)[:h, :w]
    for _ in range(smooth if k > 1 else 0):
        occ = _step(occ)
    return np.ascontiguousarray(occ)


def _step(rock: np.ndarray) -> np.ndarray:
    """One step of the 4-5 rule: rock where >= 5 of the 3 x 3 cells are rock (edge = rock)."""
    count = ndimage.uniform_filter(rock.astype(np.float32), size=3, mode="constant", cval=1.0)
    return count * 9 >= 4.5

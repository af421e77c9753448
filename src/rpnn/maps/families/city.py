"""The ``city`` family: street networks of rotated districts, avenues, dead ends, courtyards."""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from rpnn.maps.families._base import _family
from rpnn.maps.families._draw import (
    _label_borders,
    _log_uniform,
    _scaled,
    _weighted_voronoi,
)

__all__ = ["city"]

_MIN_STREET = 2  # a narrower street at an angle has diagonal-only (impassable) steps


@_family(free_range=(0.2, 0.85))
def city(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    districts: tuple[int, int] = (1, 4),
    block: tuple[float, float] = (8.0, 80.0),
    street: tuple[float, float] = (2.0, 20.0),
    avenues: tuple[int, int] = (0, 2),
    dead_ends: float = 0.12,
    courtyards: float = 0.15,
    axis_aligned: float = 0.4,
) -> np.ndarray:
    """A street map: districts with their own rotated street grids, joined by main roads.

    The map is split into ``U(*districts)`` districts (a weighted Voronoi diagram); each
    has a street grid at its own angle (axis-aligned with probability ``axis_aligned``)
    with blocks of varied length around a district scale drawn log-uniformly from
    ``block`` and streets whose widths vary around a district width from ``street``
    (all sizes in cells at a 256-cell short side; streets at least 2 cells). A share
    ``dead_ends`` of the street segments between crossings is partly built over, leaving
    a dead-end stub; a share ``courtyards`` of the large blocks holds an open courtyard
    entered through a narrow gap. Main roads run along the district borders and
    ``U(*avenues)`` diagonal avenues cross the map.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
    districts : (int, int)
        Range of the number of districts.
    block : (float, float)
        Range of the district block scale, cells at a 256-cell short side.
    street : (float, float)
        Range of street widths, cells at a 256-cell short side.
    avenues : (int, int)
        Range of the number of diagonal avenues.
    dead_ends : float
        Share of street segments turned into dead ends.
    courtyards : float
        Share of the blocks large enough that get a courtyard.
    axis_aligned : float
        Probability that a district's grid is axis-aligned.

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    s = min(h, w)
    widths = (max(_MIN_STREET, _scaled(street[0], s)), max(_MIN_STREET, _scaled(street[1], s)))
    k = int(rng.integers(districts[0], districts[1] + 1))
    sites = rng.uniform((0, 0), (h, w), (k, 2))
    label = _weighted_voronoi(h, w, sites, rng.uniform(0.7, 1.4, k))
    free = np.zeros((h, w), dtype=bool)
    for d in range(k):
        rows, cols = np.nonzero(label == d)
        angle = 0.0 if rng.random() < axis_aligned else rng.uniform(0, np.pi / 2)
        scale = _log_uniform(*block, rng) * s / 256
        free[rows, cols] = _district(rows + 0.5, cols + 0.5, angle, scale, widths,
                                     dead_ends, courtyards, rng)  # fmt: skip
    if k > 1:
        road = rng.uniform(*widths)
        free |= ndimage.distance_transform_edt(~_label_borders(label)) < road / 2
    for _ in range(int(rng.integers(avenues[0], avenues[1] + 1))):
        free |= _avenue(h, w, rng.uniform(sum(widths) / 2, widths[1]), rng)
    return ~free


def _avenue(h: int, w: int, width: float, rng: np.random.Generator) -> np.ndarray:
    """A straight band ``width`` cells wide through a random point at a diagonal angle."""
    phi = rng.uniform(np.pi / 8, 3 * np.pi / 8) + (np.pi / 2 if rng.random() < 0.5 else 0.0)
    r0, c0 = rng.uniform(0.25, 0.75) * h, rng.uniform(0.25, 0.75) * w
    yy = np.arange(h)[:, None] + 0.5 - r0
    xx = np.arange(w)[None, :] + 0.5 - c0
    return np.abs(xx * np.sin(phi) - yy * np.cos(phi)) < width / 2


def _district(y, x, angle, scale, widths, dead_ends, courtyards, rng) -> np.ndarray:
    """Free (street or courtyard) flags of the cells at ``(y, x)`` of one district grid."""
    extent = float(np.hypot(y.max(initial=0), x.max(initial=0))) + 1
    u = x * np.cos(angle) + y * np.sin(angle)
    v = -x * np.sin(angle) + y * np.cos(angle)
    ax_u = _axis(extent, scale, widths, rng)
    ax_v = _axis(extent, scale, widths, rng)
    iu, pu = _locate(u, ax_u)
    iv, pv = _locate(v, ax_v)
    in_u, in_v = pu < 0, pv < 0  # inside the street before block iu (iv)
    free = in_u | in_v
    # Dead ends: part of a segment of a u-street (between two v-crossings) built over,
    # the stub left open from one crossing; likewise for v-streets.
    for on, shape, p_along, length in (
        (in_u & ~in_v, (len(ax_u[0]), len(ax_v[0])), pv, ax_v[1][iv]),
        (in_v & ~in_u, (len(ax_u[0]), len(ax_v[0])), pu, ax_u[1][iu]),
    ):
        close = rng.random(shape) < dead_ends
        keep = rng.uniform(0.2, 0.6, shape)
        from_start = rng.random(shape) < 0.5
        c, kp, fs = close[iu, iv], keep[iu, iv] * length, from_start[iu, iv]
        built = c & np.where(fs, p_along > kp, p_along < length - kp)
        free &= ~(on & built)
    free |= _courtyards(iu, iv, pu, pv, ax_u[1], ax_v[1], scale, courtyards, rng)
    return free


def _axis(extent: float, scale: float, widths, rng: np.random.Generator):
    """Street starts, block lengths and street widths along one axis of a district.

    Returns ``(starts, blocks, streets)``: street ``i`` covers ``[starts[i], starts[i] +
    streets[i])`` and block ``i`` the ``blocks[i]`` cells after it; they cover
    ``[-extent, extent]``.
    """
    n = int(2 * extent / max(2.0, scale * 0.6 + widths[0])) + 2
    base = _log_uniform(*widths, rng)
    streets = np.clip(np.round(base * rng.uniform(0.6, 1.6, n)), widths[0], widths[1])
    blocks = np.maximum(3.0, np.round(scale * rng.uniform(0.6, 1.6, n)))
    starts = np.concatenate([[0.0], np.cumsum(streets + blocks)[:-1]])
    starts -= extent + rng.uniform(0, streets[0] + blocks[0])
    return starts, blocks, streets


def _locate(coord: np.ndarray, axis) -> tuple[np.ndarray, np.ndarray]:
    """Index ``i`` of the street-plus-block a coordinate falls in, and its block offset.

    The offset is negative inside street ``i`` and in ``[0, blocks[i])`` inside block ``i``.
    """
    starts, _, streets = axis
    i = np.clip(np.searchsorted(starts, coord, side="right") - 1, 0, len(starts) - 1)
    return i, coord - starts[i] - streets[i]


def _courtyards(iu, iv, pu, pv, len_u, len_v, scale, share, rng) -> np.ndarray:
    """Open courtyards inside blocks, each reached from the street through a gap."""
    shape = (len(len_u), len(len_v))
    depth = np.maximum(2.0, np.round(scale * rng.uniform(0.15, 0.3, shape)))
    gap = np.maximum(2.0, np.round(scale * rng.uniform(0.05, 0.15, shape)))
    big = (len_u[:, None] - 2 * depth >= 4) & (len_v[None, :] - 2 * depth >= 4)
    has = big & (rng.random(shape) < share)
    lu, lv = len_u[iu], len_v[iv]
    d, g, on = depth[iu, iv], gap[iu, iv], has[iu, iv] & (pu >= 0) & (pv >= 0)
    court = (pu >= d) & (pu < lu - d) & (pv >= d) & (pv < lv - d)
    entrance = (pu < d) & (np.abs(pv - lv / 2) < g / 2)
    return on & (court | entrance)

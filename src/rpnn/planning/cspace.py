"""Per-heading configuration-space maps of a footprint: the fast collision check of poses.

The exact test of :mod:`rpnn.geometry.footprint` visits every cell under the footprint.
Most poses are far from obstacles or deep inside them, so :func:`build_cspace` sorts every
(heading bin, cell of the reference point) pair ahead of time into

* ``FREE``: the footprint is free (the rule of :mod:`rpnn.geometry.footprint`) for
  **every** reference point in the cell's square and **every** heading in the bin;
* ``HIT``: it collides for every such pose;
* ``CHECK``: neither could be shown; :func:`pose_is_free` runs the exact test.

Heading bin ``k`` of ``bins`` holds ``theta mod 2 pi`` in ``[k, k + 1) * 2 pi / bins``.
The sorting is conservative with margins (a sweep of the heading slack ``1e-9`` rad, a
cell slack of ``1e-9`` and a distance margin of ``1e-7`` cells, far above rounding), so
:func:`pose_is_free` answers exactly as :func:`~rpnn.geometry.footprint.pose_is_free_exact`
for every pose, whatever ``bins``: the bin size changes the speed, never the answer.

How the bins are built
----------------------
Put the reference cell's centre at the origin and let ``F`` be the footprint at the bin's
centre heading ``theta_k``. Over the bin a footprint point at distance ``rho <= reach``
from the reference moves at most ``m = 2 reach sin(delta / 2)``, ``delta`` the bin's half
width (plus the slack; for a disc only its centre's offset counts for ``rho``: it turns
onto itself); the reference point moves within the unit square ``T`` around the origin.

* The **superset kernel** holds the cell offsets ``(dr, dc)`` for which
  ``dist(F, B) <= m + margin``, ``B`` the 2 x 2 square ``[dc - 1, dc + 1] x [dr - 1, dr + 1]``
  (the offset cell's square swept by ``-T``: a footprint translated within the cell meets
  the cell's square only if the untranslated one meets ``B``). It is the footprint dilated by
  the rotation sweep and by the reference point's freedom in its cell (the square ``T``,
  tighter than the disc of half the cell diagonal). No occupied cell under it: ``FREE``.
* The **subset kernel** holds the offsets for which the footprint eroded by ``m + margin``,
  ``E`` (contained in the footprint at every heading of the bin), meets the offset square
  translated by each of the four corners of ``-T`` (then, by convexity, by every point of
  ``-T``): that cell meets every footprint of the family. An occupied cell under it: ``HIT``.

Cells outside the map count as obstacles (the occupancy is padded with obstacles by the
kernels' radius ``K``, which covers the reach), as in the exact rule. Two builders give the
same maps: ``method="runs"`` (the default, a compiled loop over row prefix sums: each
kernel row is one run of columns) and ``method="fft"`` (``scipy.signal.oaconvolve`` of the
padded occupancy with each kernel, rounded at 0.5).

Cache
-----
:func:`build_cspace` keeps the last :data:`CACHE_SIZE` maps it built, keyed by the
occupancy's BLAKE2b digest and shape, the footprint's parameters and ``bins``: one map and
footprint build once per process, whichever array holds the map. :func:`clear_cspace_cache`
empties it. The cached :class:`CSpace`'s arrays are read-only.
"""

from __future__ import annotations

import hashlib
import math
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np
from numba import njit

from rpnn.errors import ConfigError
from rpnn.geometry.footprint import KIND_DISC, pose_is_free_exact

__all__ = [
    "CACHE_SIZE",
    "CHECK",
    "FREE",
    "HIT",
    "CSpace",
    "build_cspace",
    "clear_cspace_cache",
    "footprint_reach",
    "pose_is_free",
    "poses_are_free",
]

#: :attr:`CSpace.state` values.
FREE, HIT, CHECK = 0, 1, 2
#: How many built maps :func:`build_cspace` keeps.
CACHE_SIZE = 4
_ANGLE_SLACK = 1e-9  # radians added to a bin's half width (rounding of theta mod 2 pi)
_CELL_SLACK = 1e-9  # cells added to the reference point's square
_MARGIN = 1e-7  # cells: FREE is clear by this much, HIT overlaps by this much
_TWO_PI = 2.0 * math.pi
_INV_TWO_PI = 1.0 / _TWO_PI
_MAX_ABS_THETA = 1e4  # beyond it theta mod 2 pi may lose more than the slack: exact test


@dataclass(frozen=True, eq=False)
class CSpace:
    """The per-heading sorting of a map's poses for one footprint.

    Attributes
    ----------
    state : ndarray of shape (bins, H, W), int8
        ``FREE``, ``HIT`` or ``CHECK`` for heading bin ``k`` and reference cell ``(r, c)``.
    bins : int
        Heading bins over ``[0, 2 pi)``.
    fp : ndarray of shape (4,), float64
        The footprint (:meth:`~rpnn.maps.poses.Footprint.kernel_params`).
    occ : ndarray of shape (H, W), bool
        The occupancy it was built for (read-only), for :func:`pose_is_free`.
    """

    state: np.ndarray
    bins: int
    fp: np.ndarray
    occ: np.ndarray

    def shares(self) -> dict[str, float]:
        """The fraction of (bin, cell) pairs that are ``FREE``, ``HIT`` and ``CHECK``."""
        counts = np.bincount(self.state.reshape(-1), minlength=3) / max(self.state.size, 1)
        return {"free": float(counts[FREE]), "hit": float(counts[HIT]),
                "check": float(counts[CHECK])}  # fmt: skip

    def pose_is_free(self, x: float, y: float, theta: float) -> bool:
        """:func:`pose_is_free` on this map."""
        return bool(pose_is_free(self.occ, self.fp, self.state, x, y, theta))

    def poses_are_free(self, poses) -> bool:
        """:func:`poses_are_free` on this map; ``poses`` array_like ``(N, 3)``."""
        arr = np.ascontiguousarray(np.asarray(poses, dtype=np.float64).reshape(-1, 3))
        return bool(poses_are_free(self.occ, self.fp, self.state, arr))


def _as_fp(fp) -> np.ndarray:
    params = fp.kernel_params() if hasattr(fp, "kernel_params") else fp
    arr = np.array(params, dtype=np.float64).reshape(-1)
    if arr.shape != (4,) or not np.all(np.isfinite(arr)):
        raise ConfigError(
            f"a footprint is a Footprint or its kernel_params() [kind, front, back, "
            f"half_width], got {fp!r}"
        )
    return arr


def footprint_reach(fp) -> float:
    """Farthest distance from the reference point to the footprint ``fp`` (4 params)."""
    fp = _as_fp(fp)
    if int(fp[0]) == KIND_DISC:
        return abs(fp[1]) + fp[3]
    return math.hypot(max(abs(fp[1]), abs(fp[2])), fp[3])


# --- the kernels: geometry of one footprint against axis-aligned boxes -------------------


@njit(cache=True)
def _point_box_dist(px, py, x0, x1, y0, y1):
    dx = max(x0 - px, 0.0, px - x1)
    dy = max(y0 - py, 0.0, py - y1)
    return math.sqrt(dx * dx + dy * dy)


@njit(cache=True)
def _rect_meets_box(front, back, hw, c, s, x0, x1, y0, y1):
    """Closed rectangle (reference at the origin, heading (c, s)) vs closed box."""
    m, a = 0.5 * (front - back), 0.5 * (front + back)
    ex = a * abs(c) + hw * abs(s)
    ey = a * abs(s) + hw * abs(c)
    if m * c + ex < x0 or m * c - ex > x1 or m * s + ey < y0 or m * s - ey > y1:
        return False
    mx, my = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    hx, hy = 0.5 * (x1 - x0), 0.5 * (y1 - y0)
    du = mx * c + my * s
    dv = my * c - mx * s
    eu = hx * abs(c) + hy * abs(s)
    ev = hx * abs(s) + hy * abs(c)
    return not (du - eu > front or du + eu < -back or dv - ev > hw or dv + ev < -hw)


@njit(cache=True)
def _rect_box_dist(front, back, hw, c, s, x0, x1, y0, y1):
    """Euclidean distance between the closed rectangle and the closed box (0 if they meet)."""
    if _rect_meets_box(front, back, hw, c, s, x0, x1, y0, y1):
        return 0.0
    # Disjoint convex polygons: a closest pair has a vertex of one of them.
    best = np.inf
    for u, v in ((front, -hw), (front, hw), (-back, hw), (-back, -hw)):
        best = min(best, _point_box_dist(u * c - v * s, u * s + v * c, x0, x1, y0, y1))
    for bx, by in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        u = bx * c + by * s
        v = by * c - bx * s
        best = min(best, _point_box_dist(u, v, -back, front, -hw, hw))
    return best


@njit(cache=True)
def _swept_radius(fp):
    """Farthest distance from the reference of a point whose turning moves the footprint.

    A rectangle's farthest corner (the reach); a disc turns onto itself about its centre,
    so only its centre's offset counts.
    """
    if int(fp[0]) == KIND_DISC:
        return abs(fp[1])
    return math.hypot(max(abs(fp[1]), abs(fp[2])), fp[3])


@njit(cache=True)
def _bin_kernels(fp, bins, k, half):
    """The superset and subset kernels of heading bin ``k``: (2 half + 1)^2 bool each."""
    n = 2 * half + 1
    sup = np.zeros((n, n), np.bool_)
    sub = np.zeros((n, n), np.bool_)
    kind = int(fp[0])
    delta = min(math.pi / bins + _ANGLE_SLACK, math.pi)
    m = 2.0 * _swept_radius(fp) * math.sin(0.5 * delta) + _MARGIN
    th = (k + 0.5) * _TWO_PI / bins
    c, s = math.cos(th), math.sin(th)
    t = 0.5 + _CELL_SLACK
    for i in range(n):
        dr = i - half
        for j in range(n):
            dc = j - half
            x0, x1, y0, y1 = dc - 0.5 - t, dc + 0.5 + t, dr - 0.5 - t, dr + 0.5 + t
            if kind == KIND_DISC:
                d = _point_box_dist(fp[1] * c, fp[1] * s, x0, x1, y0, y1) - fp[3]
            else:
                d = _rect_box_dist(fp[1], fp[2], fp[3], c, s, x0, x1, y0, y1)
            if d > m:
                continue
            sup[i, j] = True
            # Subset: the eroded footprint meets the square shifted by each corner of -T.
            hit = True
            for tx in (-t, t):
                for ty in (-t, t):
                    bx0, bx1 = dc - 0.5 - tx, dc + 0.5 - tx
                    by0, by1 = dr - 0.5 - ty, dr + 0.5 - ty
                    if kind == KIND_DISC:
                        r = fp[3] - m
                        ok = r >= 0.0 and (
                            _point_box_dist(fp[1] * c, fp[1] * s, bx0, bx1, by0, by1) <= r
                        )
                    else:
                        f, b, w = fp[1] - m, fp[2] - m, fp[3] - m
                        ok = f + b >= 0.0 and w >= 0.0
                        ok = ok and _rect_meets_box(f, b, w, c, s, bx0, bx1, by0, by1)
                    hit = hit and ok
            sub[i, j] = hit
    return sup, sub


def _row_runs(kernel: np.ndarray, widen: bool) -> tuple[np.ndarray, np.ndarray]:
    """Each kernel row as one run of columns ``lo .. hi`` (``hi < lo``: empty).

    A convex footprint gives one run per row; should rounding ever split one, the
    superset's row is widened to its hull and the subset's cut to its first run, so both
    stay conservative (``kernel`` is changed in place to match).
    """
    n = kernel.shape[1]
    lo = np.full(kernel.shape[0], n, np.int64)
    hi = np.full(kernel.shape[0], -1, np.int64)
    for i, row in enumerate(kernel):
        cols = np.flatnonzero(row)
        if cols.size == 0:
            continue
        a, b = int(cols[0]), int(cols[-1])
        if b - a + 1 != cols.size:
            if not widen:
                gap = np.flatnonzero(np.diff(cols) > 1)[0]
                b = int(cols[gap])
            row[:] = False
            row[a : b + 1] = True
        lo[i], hi[i] = a, b
    return lo, hi


def _kernels(fp: np.ndarray, bins: int):
    # The superset kernel reaches at most reach + m + 1 (+ slack) from the origin.
    delta = min(math.pi / bins + _ANGLE_SLACK, math.pi)
    sweep = 2.0 * _swept_radius(fp) * math.sin(0.5 * delta)
    half = int(math.ceil(footprint_reach(fp) + sweep + _MARGIN + 1.0)) + 1
    sups, subs, runs = [], [], []
    for k in range(bins):
        sup, sub = _bin_kernels(fp, bins, k, half)
        runs.append((*_row_runs(sup, True), *_row_runs(sub, False)))
        sups.append(sup)
        subs.append(sub)
    runs = [np.stack([r[i] for r in runs]) for i in range(4)]
    return half, np.stack(sups), np.stack(subs), runs


# --- the builders ---------------------------------------------------------------------


@njit(cache=True)
def _fill_runs(occ_pad, half, sup_lo, sup_hi, sub_lo, sub_hi, state):
    bins, h, w = state.shape
    n = 2 * half + 1
    hp, wp = occ_pad.shape
    rows = np.zeros((hp, wp + 1), np.int32)  # rows[R, C]: obstacles in occ_pad[R, :C]
    for r in range(hp):
        acc = 0
        for c in range(wp):
            acc += occ_pad[r, c]
            rows[r, c + 1] = acc
    area = np.zeros((hp + 1, wp + 1), np.int32)  # summed-area table
    for r in range(hp):
        for c in range(wp + 1):
            area[r + 1, c] = area[r, c] + rows[r, c]
    for k in range(bins):
        for r in range(h):
            for c in range(w):
                if area[r + n, c + n] - area[r, c + n] - area[r + n, c] + area[r, c] == 0:
                    state[k, r, c] = 0  # FREE: nothing within the kernels' square
                    continue
                free = True
                for i in range(n):
                    a, b = sup_lo[k, i], sup_hi[k, i]
                    if a <= b and rows[r + i, c + b + 1] - rows[r + i, c + a] > 0:
                        free = False
                        break
                if free:
                    state[k, r, c] = 0
                    continue
                v = 2  # CHECK
                for i in range(n):
                    a, b = sub_lo[k, i], sub_hi[k, i]
                    if a <= b and rows[r + i, c + b + 1] - rows[r + i, c + a] > 0:
                        v = 1  # HIT
                        break
                state[k, r, c] = v


def _build(occ: np.ndarray, fp: np.ndarray, bins: int, method: str) -> np.ndarray:
    h, w = occ.shape
    half, sups, subs, (sup_lo, sup_hi, sub_lo, sub_hi) = _kernels(fp, bins)
    occ_pad = np.pad(occ, half, constant_values=True)
    state = np.empty((bins, h, w), np.int8)
    if method == "runs":
        _fill_runs(occ_pad.view(np.uint8), half, sup_lo, sup_hi, sub_lo, sub_hi, state)
        return state
    from scipy.signal import oaconvolve

    padded = occ_pad.astype(np.float64)
    for k in range(bins):
        free = oaconvolve(padded, sups[k, ::-1, ::-1].astype(np.float64), mode="valid") < 0.5
        if subs[k].any():
            hit = oaconvolve(padded, subs[k, ::-1, ::-1].astype(np.float64), mode="valid") > 0.5
        else:
            hit = np.zeros((h, w), bool)
        state[k] = np.where(free, FREE, np.where(hit, HIT, CHECK))
    return state


_CACHE: OrderedDict[tuple, CSpace] = OrderedDict()
_LOCK = threading.Lock()


def clear_cspace_cache() -> None:
    """Forget every map :func:`build_cspace` built."""
    with _LOCK:
        _CACHE.clear()


def build_cspace(occ, fp, bins: int = 64, *, method: str = "runs") -> CSpace:
    """Sort every (heading bin, reference cell) of a map into FREE, HIT or CHECK.

    Parameters
    ----------
    occ : array_like of shape (H, W), bool
        Occupancy, ``True`` = obstacle (a :class:`~rpnn.maps.grid.GridMap`'s
        ``occupancy``).
    fp : Footprint or array_like of shape (4,)
        The footprint (:class:`~rpnn.maps.poses.Footprint` or its ``kernel_params()``).
    bins : int
        Heading bins over ``[0, 2 pi)`` (>= 1). More bins: fewer ``CHECK`` pairs, more
        memory (``bins * H * W`` bytes) and build time; never a different answer.
    method : {"runs", "fft"}
        The builder (same result): compiled row runs, or FFT convolution.

    Returns
    -------
    CSpace
        Cached (module docstring): the same object for the same map, footprint and bins.

    Raises
    ------
    ConfigError
        For ``bins < 1``, an unknown method, a bad footprint or a map that is not 2-D.
    """
    if isinstance(bins, bool) or not isinstance(bins, (int, np.integer)) or bins < 1:
        raise ConfigError(f"bins must be an integer >= 1, got {bins!r}")
    if method not in ("runs", "fft"):
        raise ConfigError(f"unknown C-space builder {method!r}; give 'runs' or 'fft'")
    occ = np.asarray(getattr(occ, "occupancy", occ))
    if occ.ndim != 2 or occ.size == 0:
        raise ConfigError(f"the map must be a non-empty 2-D grid, got shape {occ.shape}")
    occ = np.ascontiguousarray(occ, dtype=bool)
    fp = _as_fp(fp)
    key = (hashlib.blake2b(occ.tobytes(), digest_size=16).digest(), occ.shape,
           tuple(fp.tolist()), int(bins))  # fmt: skip
    with _LOCK:
        hit = _CACHE.get(key)
        if hit is not None:
            _CACHE.move_to_end(key)
            return hit
    state = _build(occ, fp, int(bins), method)
    occ_ro = occ.copy()
    for arr in (state, fp, occ_ro):
        arr.setflags(write=False)
    cs = CSpace(state=state, bins=int(bins), fp=fp, occ=occ_ro)
    with _LOCK:
        _CACHE[key] = cs
        _CACHE.move_to_end(key)
        while len(_CACHE) > CACHE_SIZE:
            _CACHE.popitem(last=False)
    return cs


# --- the fast checks -----------------------------------------------------------------
# Compiled without reference counting, like the exact test (rpnn.geometry.footprint): it
# would cost a FREE or HIT answer about as much again as the lookup itself.


@njit(cache=True, _nrt=False)
def pose_is_free(occ, fp, state, x, y, theta):
    """Whether the footprint at ``(x, y, theta)`` is free, through the C-space map.

    Equal to :func:`~rpnn.geometry.footprint.pose_is_free_exact` for every pose: ``FREE``
    and ``HIT`` answer at once, ``CHECK`` (and a reference point outside the map, or
    ``|theta| >= 1e4``, or a coordinate that is not finite) runs the exact test.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
    fp : ndarray of shape (4,), float64
    state : ndarray of shape (bins, H, W), int8
        :attr:`CSpace.state` of this ``occ`` and ``fp``.
    x, y, theta : float

    Returns
    -------
    bool
    """
    h, w = occ.shape
    if not (0.0 <= x < w and 0.0 <= y < h and abs(theta) < _MAX_ABS_THETA):
        return pose_is_free_exact(occ, fp, x, y, theta)
    bins = state.shape[0]
    turns = theta * _INV_TWO_PI
    k = int((turns - math.floor(turns)) * bins)  # floor(theta mod 2 pi / bin width)
    if k >= bins:  # turns a hair below an integer rounds up
        k -= bins
    v = state[k, int(y), int(x)]
    if v == 0:
        return True
    if v == 1:
        return False
    return pose_is_free_exact(occ, fp, x, y, theta)


@njit(cache=True, _nrt=False)
def poses_are_free(occ, fp, state, poses):
    """Whether the footprint is free at every pose of ``poses`` (N, 3) (:func:`pose_is_free`)."""
    for i in range(poses.shape[0]):
        if not pose_is_free(occ, fp, state, poses[i, 0], poses[i, 1], poses[i, 2]):
            return False
    return True

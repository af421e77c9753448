"""The compiled search of Hybrid A* (:mod:`rpnn.planning.hybrid_astar`).

Hybrid A* (Dolgov, Thrun, Montemerlo & Diebel 2008; Nav2's Smac Hybrid-A*) searches
continuous poses ``(x, y, theta)`` but closes them per cell of a coarse grid over
``(row, col, heading bin)``: a node that reaches a closed grid cell is dropped, and a grid
cell keeps the cheapest node that reached it while open. Successors come from arc motion
primitives (left, straight, right at the turning radius, forwards and, for Reeds–Shepp,
backwards), each checked for the footprint with the C-space lookup of
:mod:`rpnn.planning.cspace` at the same arc-length spacing as every curve of the car
planners (:func:`rpnn.planning._car_kernel.motion_is_free`). The goal is reached only by
an *analytic expansion*: the Dubins / Reeds–Shepp curve from an expanded node to the goal
pose, checked the same way.

State of a search, kept between calls of :func:`search` so that Python can check the
clock between chunks of expansions (arrays are grown by the caller):

* ``nf`` (capacity, 5) float64: a node's ``x, y, theta``, its search cost ``g`` (arc
  length with the reverse and switch penalties) and its true arc length from the start;
* ``ni`` (capacity, 2) int64: its parent (``-1`` for the start) and direction (``+1``
  forwards, ``-1`` backwards, ``0`` the start);
* ``cell_g``, ``closed`` (bins H W,): the best ``g`` that reached a grid cell, and whether
  it was expanded;
* ``heap_f``, ``heap_i`` (capacity,): the open list, ordered by ``(f, node)`` (ties by
  node index, so the expansion order is a total order a plain reference repeats);
* ``ints`` (:data:`N_INTS`,) and ``flts`` (:data:`N_FLTS`,): the counters below;
* ``best_types``, ``best_lengths`` (MAX_SEGMENTS,): the best solution's analytic curve;
* ``trace_exp``, ``trace_cost`` (capacity,): the expansion count and cost of each better
  solution.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rpnn.geometry import steering as st
from rpnn.planning._car_kernel import motion_is_free
from rpnn.planning._grid import _pop as grid_pop
from rpnn.planning._grid import _push as grid_push
from rpnn.planning._grid import move_length as grid_move_length

__all__ = ["distance_field", "heading_bin", "init_search", "search"]

# ints
N_NODES, HEAP, EXPANSIONS, BEST_NODE, TRACE_LEN, ANALYTIC_TRIES = 0, 1, 2, 3, 4, 5
N_INTS = 6
# flts
BEST_COST = 0
N_FLTS = 1
# params (float64)
P_RADIUS, P_DS, P_WEIGHT, P_REVERSE, P_SWITCH, P_GOAL_RADIUS, P_MAX_ANALYTIC = 0, 1, 2, 3, 4, 5, 6
P_HOL_SCALE, P_OFFSET, P_TARGET = 7, 8, 9
N_PARAMS = 10
# options (int64)
O_KIND, O_BINS, O_INTERVAL, O_ANYTIME = 0, 1, 2, 3
N_OPTIONS = 4
# search() status
RUNNING, STOPPED, EXHAUSTED = 0, 1, 2

_EPS = 1e-9  # a g that is not smaller than this margin does not replace a cell's best
_INV_TWO_PI = 1.0 / (2.0 * math.pi)


@njit(cache=True, nogil=True)
def distance_field(keep, goal_r, goal_c):
    """The 8-connected grid distance from every kept cell to the goal cell (Dijkstra).

    Moves as in :mod:`rpnn.planning._grid`: to one of the 8 neighbours, a diagonal one only
    when both cells beside it are kept; lengths 1 and ``sqrt 2`` between cell centres.

    Parameters
    ----------
    keep : ndarray of shape (H, W), bool
    goal_r, goal_c : int
        The source cell (kept).

    Returns
    -------
    ndarray of shape (H, W), float64
        ``inf`` where the goal cell cannot be reached (or the cell is not kept).
    """
    h, w = keep.shape
    n = h * w
    dist = np.full(n, np.inf)
    done = np.zeros(n, dtype=np.bool_)
    heap_f = np.empty(8 * n + 1)
    heap_v = np.empty(8 * n + 1, dtype=np.int64)
    size = 0
    if keep[goal_r, goal_c]:
        dist[goal_r * w + goal_c] = 0.0
        size = grid_push(heap_f, heap_v, size, 0.0, goal_r * w + goal_c)
    while size > 0:
        _, u, size = grid_pop(heap_f, heap_v, size)
        if done[u]:
            continue
        done[u] = True
        ur = u // w
        uc = u % w
        for dr in range(-1, 2):
            for dc in range(-1, 2):
                length = grid_move_length(keep, ur, uc, dr, dc)
                if length == 0.0:
                    continue
                v = (ur + dr) * w + uc + dc
                nd = dist[u] + length
                if nd < dist[v]:
                    dist[v] = nd
                    size = grid_push(heap_f, heap_v, size, nd, v)
    return dist.reshape(h, w)


@njit(cache=True, inline="always")
def heading_bin(theta, bins):
    """``floor((theta mod 2 pi) / (2 pi / bins))``, the C-space lookup's bin rule."""
    turns = theta * _INV_TWO_PI
    k = int((turns - math.floor(turns)) * bins)
    return k - bins if k >= bins else k


@njit(cache=True, inline="always")
def _before(heap_f, heap_i, a, b):
    return heap_f[a] < heap_f[b] or (heap_f[a] == heap_f[b] and heap_i[a] < heap_i[b])


@njit(cache=True)
def _hpush(heap_f, heap_i, size, f, v):
    i = size
    heap_f[i] = f
    heap_i[i] = v
    while i > 0:
        p = (i - 1) // 2
        if not _before(heap_f, heap_i, i, p):
            break
        heap_f[i], heap_f[p] = heap_f[p], heap_f[i]
        heap_i[i], heap_i[p] = heap_i[p], heap_i[i]
        i = p
    return size + 1


@njit(cache=True)
def _hpop(heap_f, heap_i, size):
    v = heap_i[0]
    size -= 1
    heap_f[0] = heap_f[size]
    heap_i[0] = heap_i[size]
    i = 0
    while True:
        small = i
        for c in (2 * i + 1, 2 * i + 2):
            if c < size and _before(heap_f, heap_i, c, small):
                small = c
        if small == i:
            break
        heap_f[i], heap_f[small] = heap_f[small], heap_f[i]
        heap_i[i], heap_i[small] = heap_i[small], heap_i[i]
        i = small
    return v, size


@njit(cache=True)
def _heuristic(x, y, t, goal, field, params, kind):
    """``max(steering distance to the goal, holonomic field)``, and the steering distance.

    The field is read at the cell of the footprint's centre and scaled by
    ``1 / sqrt(1 + (offset / R)^2)``: the centre moves at most that much faster than the
    reference point.
    """
    radius = params[P_RADIUS]
    d = st.distance(kind, x, y, t, goal[0], goal[1], goal[2], radius)
    h, w = field.shape
    cx = x + params[P_OFFSET] * math.cos(t)
    cy = y + params[P_OFFSET] * math.sin(t)
    r = min(max(int(cy), 0), h - 1)
    c = min(max(int(cx), 0), w - 1)
    hol = field[r, c] * params[P_HOL_SCALE]
    return max(d, hol), d


@njit(cache=True, nogil=True)
def init_search(nf, ni, cell_g, heap_f, heap_i, ints, flts, start, goal, field, params, options,
                h, w):  # fmt: skip
    """Put the start pose in the open list as node 0; returns ``False`` when the holonomic
    field says the goal cannot be reached from it."""
    kind, bins = options[O_KIND], options[O_BINS]
    x, y, t = start[0], start[1], start[2]
    hh, _ = _heuristic(x, y, t, goal, field, params, kind)
    flts[BEST_COST] = np.inf
    ints[BEST_NODE] = -1
    if not np.isfinite(hh):
        return False
    nf[0, 0], nf[0, 1], nf[0, 2], nf[0, 3], nf[0, 4] = x, y, t, 0.0, 0.0
    ni[0, 0], ni[0, 1] = -1, 0
    ints[N_NODES] = 1
    cell_g[(heading_bin(t, bins) * h + int(y)) * w + int(x)] = 0.0
    ints[HEAP] = _hpush(heap_f, heap_i, 0, params[P_WEIGHT] * hh, 0)
    return True


@njit(cache=True, nogil=True)
def search(nf, ni, cell_g, closed, heap_f, heap_i, ints, flts, best_types, best_lengths,
           trace_exp, trace_cost, occ, fp, state, goal, field, prims, params, options,
           max_expansions):  # fmt: skip
    """Expand up to ``max_expansions`` nodes.

    Parameters
    ----------
    nf, ni, cell_g, closed, heap_f, heap_i, ints, flts : ndarray
    best_types, best_lengths, trace_exp, trace_cost : ndarray
        The search's state (module docstring); the node and heap arrays need room for
        ``max_expansions * len(prims)`` more nodes.
    occ : ndarray of shape (H, W), bool
    fp : ndarray of shape (4,), float64
    state : ndarray of shape (cspace bins, H, W), int8
        The C-space lookup (:func:`rpnn.planning.cspace.build_cspace`).
    goal : ndarray of shape (3,), float64
    field : ndarray of shape (H, W), float64
        :func:`distance_field` from the goal's footprint centre.
    prims : ndarray of shape (P, 2), float64
        Motion primitives: segment type (``steering.SEG_*``) and signed arc length.
    params : ndarray of shape (N_PARAMS,), float64
    options : ndarray of shape (N_OPTIONS,), int64

    Returns
    -------
    int
        :data:`STOPPED` (a solution and not anytime, or the best cost reached the target
        ``params[P_TARGET]``), :data:`EXHAUSTED` (the open list is empty) or
        :data:`RUNNING` (the chunk is spent).
    """
    kind, bins = options[O_KIND], options[O_BINS]
    interval, anytime = options[O_INTERVAL], options[O_ANYTIME]
    radius, ds, weight = params[P_RADIUS], params[P_DS], params[P_WEIGHT]
    h, w = occ.shape
    types = np.full(st.MAX_SEGMENTS, st.SEG_NONE, dtype=np.int64)
    lengths = np.zeros(st.MAX_SEGMENTS)
    ctypes = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    clengths = np.empty(st.MAX_SEGMENTS)
    done = 0
    while done < max_expansions:
        if ints[HEAP] == 0:
            return EXHAUSTED
        u, ints[HEAP] = _hpop(heap_f, heap_i, ints[HEAP])
        x, y, t, g, length = nf[u, 0], nf[u, 1], nf[u, 2], nf[u, 3], nf[u, 4]
        cell = (heading_bin(t, bins) * h + int(y)) * w + int(x)
        if closed[cell] or g > cell_g[cell] + _EPS:  # a cheaper node took the cell
            continue
        closed[cell] = True
        ints[EXPANSIONS] += 1
        done += 1
        d = st.distance(kind, x, y, t, goal[0], goal[1], goal[2], radius)
        if length + d >= flts[BEST_COST]:  # no completion through u can be better
            continue
        # the analytic expansion: at the start, every interval-th expansion, and near
        if d <= params[P_MAX_ANALYTIC] and (
            u == 0 or ints[EXPANSIONS] % interval == 0 or d <= params[P_GOAL_RADIUS]
        ):
            ints[ANALYTIC_TRIES] += 1
            st.shortest(kind, x, y, t, goal[0], goal[1], goal[2], radius, ctypes, clengths)
            if motion_is_free(occ, fp, state, x, y, t, ctypes, clengths, radius, ds):
                flts[BEST_COST] = length + d
                ints[BEST_NODE] = u
                best_types[:] = ctypes
                best_lengths[:] = clengths
                k = ints[TRACE_LEN]
                trace_exp[k] = ints[EXPANSIONS]
                trace_cost[k] = length + d
                ints[TRACE_LEN] = k + 1
                if anytime == 0 or flts[BEST_COST] <= params[P_TARGET]:
                    return STOPPED
        for p in range(prims.shape[0]):
            seg = int(prims[p, 0])
            v = prims[p, 1]
            direction = 1 if v > 0.0 else -1
            types[0] = seg
            lengths[0] = v
            a = abs(v)
            nx, ny, nt = st.pose_at(x, y, t, types, lengths, radius, a)
            if not (0.0 <= nx < w and 0.0 <= ny < h):
                continue
            ncell = (heading_bin(nt, bins) * h + int(ny)) * w + int(nx)
            if closed[ncell]:
                continue
            ng = g + a * (params[P_REVERSE] if direction < 0 else 1.0)
            if ni[u, 1] != 0 and direction != ni[u, 1]:
                ng += params[P_SWITCH]
            if ng >= cell_g[ncell] - _EPS:
                continue
            if not motion_is_free(occ, fp, state, x, y, t, types, lengths, radius, ds):
                continue
            hh, dn = _heuristic(nx, ny, nt, goal, field, params, kind)
            if not np.isfinite(hh) or length + a + dn >= flts[BEST_COST]:
                continue
            n = ints[N_NODES]
            nf[n, 0], nf[n, 1], nf[n, 2], nf[n, 3], nf[n, 4] = nx, ny, nt, ng, length + a
            ni[n, 0], ni[n, 1] = u, direction
            ints[N_NODES] = n + 1
            cell_g[ncell] = ng
            ints[HEAP] = _hpush(heap_f, heap_i, ints[HEAP], ng + weight * hh, n)
    return RUNNING

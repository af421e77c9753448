"""Compiled grid search for the connectivity repair: the cheapest 8-connected cell path.

Cells are nodes; a move goes to one of the 8 neighbours of a free cell, a diagonal move
only when both cells beside it are free too, so a path never cuts an obstacle's corner
or crosses a pinch point (docs/architecture.md, convention 2) and consecutive path cells,
with the free cell beside each diagonal move, are 4-connected. A move of length ``l``
(1 or sqrt 2) between cells of cost ``a`` and ``b`` costs ``l (a + b) / 2``. With every
cell cost at least 1, the octile distance to the nearest target cell is an admissible
and consistent A* heuristic, so the first target closed is reached at the least cost.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_SQRT2 = np.sqrt(2.0)


@njit(cache=True)
def _octile(r, c, targets):
    best = np.inf
    for i in range(targets.shape[0]):
        dr = abs(r - targets[i, 0])
        dc = abs(c - targets[i, 1])
        best = min(best, max(dr, dc) + (_SQRT2 - 1.0) * min(dr, dc))
    return best


@njit(cache=True)
def _push(heap_f, heap_v, size, f, v):
    i = size
    heap_f[i] = f
    heap_v[i] = v
    while i > 0:
        p = (i - 1) // 2
        if heap_f[p] <= heap_f[i]:
            break
        heap_f[i], heap_f[p] = heap_f[p], heap_f[i]
        heap_v[i], heap_v[p] = heap_v[p], heap_v[i]
        i = p
    return size + 1


@njit(cache=True)
def _pop(heap_f, heap_v, size):
    f, v = heap_f[0], heap_v[0]
    size -= 1
    heap_f[0] = heap_f[size]
    heap_v[0] = heap_v[size]
    i = 0
    while True:
        small = i
        for c in (2 * i + 1, 2 * i + 2):
            if c < size and heap_f[c] < heap_f[small]:
                small = c
        if small == i:
            break
        heap_f[i], heap_f[small] = heap_f[small], heap_f[i]
        heap_v[i], heap_v[small] = heap_v[small], heap_v[i]
        i = small
    return f, v, size


@njit(cache=True)
def move_length(free, ur, uc, dr, dc):
    """The length of the move from cell ``(ur, uc)`` by ``(dr, dc)`` (each -1, 0 or 1).

    1 or ``sqrt 2``; 0 where the move is not allowed: no move, off the map, onto a cell
    that is not free, or a diagonal past a cell beside it that is not free (the module's
    rule, shared by every 8-connected grid search).
    """
    h, w = free.shape
    vr = ur + dr
    vc = uc + dc
    if (dr == 0 and dc == 0) or vr < 0 or vc < 0 or vr >= h or vc >= w or not free[vr, vc]:
        return 0.0
    if dr != 0 and dc != 0:
        return _SQRT2 if free[ur, vc] and free[vr, uc] else 0.0
    return 1.0


@njit(cache=True, nogil=True)
def cheapest_path(free, cell_cost, sources, targets):
    """The cheapest cell path from any source cell to any target cell (A*).

    Parameters
    ----------
    free : ndarray of shape (H, W), bool
        Cells a path may use.
    cell_cost : ndarray of shape (H, W), float64
        Cost per unit length in each cell, every value >= 1.
    sources, targets : ndarray of shape (k, 2), int64
        Free cells ``(row, col)`` the path may start / end at (k >= 1).

    Returns
    -------
    path : ndarray of shape (N, 2), int64
        Cells ``(row, col)`` from a source to a target; ``(0, 2)`` when none is reachable.
    cost : float
        Its cost (``inf`` when unreachable).
    """
    h, w = free.shape
    n = h * w
    g = np.full(n, np.inf)
    came = np.full(n, -1, dtype=np.int64)
    closed = np.zeros(n, dtype=np.bool_)
    is_target = np.zeros(n, dtype=np.bool_)
    for i in range(targets.shape[0]):
        is_target[targets[i, 0] * w + targets[i, 1]] = True
    cap = 8 * n + sources.shape[0] + 1  # a closed cell relaxes each neighbour at most once
    heap_f = np.empty(cap)
    heap_v = np.empty(cap, dtype=np.int64)
    size = 0
    for i in range(sources.shape[0]):
        v = sources[i, 0] * w + sources[i, 1]
        if g[v] > 0.0:
            g[v] = 0.0
            size = _push(heap_f, heap_v, size, _octile(sources[i, 0], sources[i, 1], targets), v)
    while size > 0:
        _, u, size = _pop(heap_f, heap_v, size)
        if closed[u]:
            continue
        closed[u] = True
        if is_target[u]:
            k = 0
            v = u
            while v >= 0:
                k += 1
                v = came[v]
            path = np.empty((k, 2), dtype=np.int64)
            v = u
            for i in range(k - 1, -1, -1):
                path[i, 0] = v // w
                path[i, 1] = v % w
                v = came[v]
            return path, g[u]
        ur = u // w
        uc = u % w
        for dr in range(-1, 2):
            for dc in range(-1, 2):
                length = move_length(free, ur, uc, dr, dc)
                if length == 0.0:
                    continue
                vr = ur + dr
                vc = uc + dc
                v = vr * w + vc
                if closed[v]:
                    continue
                ng = g[u] + length * 0.5 * (cell_cost[ur, uc] + cell_cost[vr, vc])
                if ng < g[v]:
                    g[v] = ng
                    came[v] = u
                    size = _push(heap_f, heap_v, size, ng + _octile(vr, vc, targets), v)
    return np.zeros((0, 2), dtype=np.int64), np.inf

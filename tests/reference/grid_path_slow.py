"""A plain Dijkstra over grid cells: the cost that :func:`rpnn.planning._grid.cheapest_path`
must reach.

Written independently of the compiled A*: a dict of tentative costs, :mod:`heapq`, no
heuristic. The graph is the same: the cells of ``free``; moves to the 8 neighbours, a
diagonal move only when both cells beside it are free; a move of length ``l`` between
cells of cost ``a`` and ``b`` costs ``l (a + b) / 2``.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

MOVES = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if (dr, dc) != (0, 0)]


def legal_move(free: np.ndarray, a, b) -> bool:
    """Whether ``a -> b`` (cells ``(row, col)``) is a move of the graph."""
    (ar, ac), (br, bc) = a, b
    h, w = free.shape
    if max(abs(ar - br), abs(ac - bc)) != 1 or not (0 <= br < h and 0 <= bc < w):
        return False
    if not (free[ar, ac] and free[br, bc]):
        return False
    return ar == br or ac == bc or bool(free[ar, bc] and free[br, ac])


def move_cost(cost: np.ndarray, a, b) -> float:
    length = math.sqrt(2.0) if a[0] != b[0] and a[1] != b[1] else 1.0
    return length * 0.5 * (float(cost[a]) + float(cost[b]))


def cheapest_cost(free: np.ndarray, cost: np.ndarray, sources, targets) -> float:
    """The least cost from any source cell to any target cell (``inf`` if unreachable)."""
    targets = {tuple(map(int, t)) for t in targets}
    best = {tuple(map(int, s)): 0.0 for s in sources}
    heap = [(0.0, s) for s in best]
    heapq.heapify(heap)
    done = set()
    while heap:
        g, u = heapq.heappop(heap)
        if u in done:
            continue
        done.add(u)
        if u in targets:
            return g
        for dr, dc in MOVES:
            v = (u[0] + dr, u[1] + dc)
            if legal_move(free, u, v):
                ng = g + move_cost(cost, u, v)
                if ng < best.get(v, math.inf):
                    best[v] = ng
                    heapq.heappush(heap, (ng, v))
    return math.inf

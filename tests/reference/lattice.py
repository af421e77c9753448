"""Approximate any-angle lattice search with a conservative collision test (numba).

An independent cross-check of :mod:`rpnn.oracle` that does not use rpnn's collision code.
Every path it returns is valid under the real rule (docs/architecture.md, convention 2) —
it even stays strictly inside free space — so its length is an *upper bound* of the exact
optimum; with ``k = 2`` it is usually within about 1 % of it on 128 x 128 maps.

Method
------
1. Each cell is split into ``k x k`` sub-cells; a sub-cell is free iff its parent cell is.
   Nodes are the centres of free sub-cells.
2. Edges join a sub-cell to the sub-cells at offsets ``(di, dj)`` with
   ``max(|di|, |dj|) <= radius`` and ``gcd(|di|, |dj|) == 1`` (48 directions for
   ``radius = 4``), accepted only by the *conservative* test :func:`closed_segment_clear`:
   the closed segment may not touch the closed square of any occupied sub-cell (a
   supercover walk in which a touch at an edge or a corner counts for every cell there;
   sub-cells outside the map count as occupied). The union of the closed sub-squares of a
   cell is its closed square and sub-cells inherit their parent's state, so the walk is
   done on the parent cells — the same set of accepted segments, ``k`` times cheaper. A
   1e-9 margin makes the test stricter still, never looser.
3. The start joins the free sub-cell centres in its own cell and the 8 neighbouring cells,
   and so does the goal (same test). Dijkstra (an indexed binary heap on arrays) runs from
   the start to the goal; a visible straight start-goal segment is taken directly.
4. The polyline is shortened by greedy string pulling with the same test: from each kept
   vertex, jump to the farthest later vertex it sees.

Returns ``(cost, path_xy)``; ``(inf, None)`` when the goal is unreachable. Free space that
is connected under the real rule (cells sharing edges) is connected on the lattice, so
``inf`` means truly unreachable.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_EPS = 1e-9  # touch margin of the conservative test (cell units)


def neighbourhood(radius: int = 4) -> np.ndarray:
    """Primitive lattice offsets within a Chebyshev radius.

    Parameters
    ----------
    radius : int
        ``>= 1``.

    Returns
    -------
    offsets : ndarray of shape (M, 2), int64
        ``(di, dj)`` with ``max(|di|, |dj|) <= radius``, ``gcd(|di|, |dj|) == 1``;
        ``M = 8, 16, 32, 48`` for ``radius = 1, 2, 3, 4``.
    """
    if radius < 1:
        raise ValueError(f"radius must be >= 1, got {radius}")
    out = [
        (di, dj)
        for di in range(-radius, radius + 1)
        for dj in range(-radius, radius + 1)
        if (di, dj) != (0, 0) and math.gcd(abs(di), abs(dj)) == 1
    ]
    return np.array(out, dtype=np.int64)


@njit(cache=True)
def _blocked(occ, r, c):
    h, w = occ.shape
    if r < 0 or c < 0 or r >= h or c >= w:
        return True
    return occ[r, c]


@njit(cache=True)
def closed_segment_clear(occ, x0, y0, x1, y1):
    """Conservative test: the closed segment touches no occupied closed cell.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
        ``True`` = obstacle; cells outside the map count as obstacles.
    x0, y0, x1, y1 : float
        Endpoints in cell units.

    Returns
    -------
    bool
        ``True`` only if every cell whose closed square lies within ``1e-9`` of the closed
        segment is free. Such a segment lies strictly inside free space, so it is valid.
    """
    if x1 < x0:
        x0, y0, x1, y1 = x1, y1, x0, y0
    dx = x1 - x0
    dy = y1 - y0
    steep = dx < 1e-12
    c_lo = int(math.ceil(x0 - _EPS)) - 1
    c_hi = int(math.floor(x1 + _EPS))
    for c in range(c_lo, c_hi + 1):
        # The part of the segment with x in the closed strip [c, c + 1].
        if steep:
            ya = y0
            yb = y1
        else:
            lo = max(float(c), x0)
            hi = min(float(c + 1), x1)
            if hi < lo:  # the strip is only within the margin of an endpoint
                if lo > x1:
                    lo = x1
                hi = lo
            ya = y0 + (lo - x0) * (dy / dx)
            yb = y0 + (hi - x0) * (dy / dx)
        ymin = min(ya, yb) - _EPS
        ymax = max(ya, yb) + _EPS
        r_lo = int(math.ceil(ymin)) - 1
        r_hi = int(math.floor(ymax))
        for r in range(r_lo, r_hi + 1):
            if _blocked(occ, r, c):
                return False
    return True


@njit(cache=True)
def _heap_push_or_decrease(heap, pos, size, key, v):
    """Insert ``v`` (or move it up after its key dropped); returns the new size."""
    i = pos[v]
    if i < 0:
        i = size
        heap[i] = v
        pos[v] = i
        size += 1
    while i > 0:
        p = (i - 1) >> 1
        if key[heap[p]] <= key[v]:
            break
        heap[i] = heap[p]
        pos[heap[i]] = i
        i = p
    heap[i] = v
    pos[v] = i
    return size


@njit(cache=True)
def _heap_pop(heap, pos, size, key):
    """Remove the minimum; returns ``(node, new_size)``."""
    top = heap[0]
    pos[top] = -2
    size -= 1
    if size == 0:
        return top, size
    v = heap[size]
    i = 0
    while True:
        a = 2 * i + 1
        if a >= size:
            break
        b = a + 1
        if b < size and key[heap[b]] < key[heap[a]]:
            a = b
        if key[heap[a]] >= key[v]:
            break
        heap[i] = heap[a]
        pos[heap[i]] = i
        i = a
    heap[i] = v
    pos[v] = i
    return top, size


@njit(cache=True)
def _lattice_dijkstra(occ, k, offsets, sx, sy, gx, gy):
    """Dijkstra on the sub-cell lattice; returns ``(dist, parent)`` over ``N + 2`` nodes.

    Nodes ``0..N-1`` are sub-cells ``i * (W k) + j``, ``N`` is the start, ``N + 1`` the goal.
    """
    h, w = occ.shape
    hk = h * k
    wk = w * k
    n = hk * wk
    start = n
    goal = n + 1
    inv_k = 1.0 / k
    dist = np.full(n + 2, np.inf)
    parent = np.full(n + 2, -1, dtype=np.int64)
    pos = np.full(n + 2, -1, dtype=np.int64)  # -1 never queued, -2 done, else heap index
    heap = np.empty(n + 2, dtype=np.int64)
    lengths = np.sqrt((offsets[:, 0] ** 2 + offsets[:, 1] ** 2).astype(np.float64)) * inv_k

    # Links of the goal to the sub-cells of its own and the 8 neighbouring cells.
    goal_link = np.full(n, np.inf)
    gr = int(math.floor(gy))
    gc = int(math.floor(gx))
    for pr in range(gr - 1, gr + 2):
        for pc in range(gc - 1, gc + 2):
            if _blocked(occ, pr, pc):
                continue
            for a in range(k):
                for b in range(k):
                    i = pr * k + a
                    j = pc * k + b
                    cx = (j + 0.5) * inv_k
                    cy = (i + 0.5) * inv_k
                    if closed_segment_clear(occ, cx, cy, gx, gy):
                        goal_link[i * wk + j] = math.hypot(gx - cx, gy - cy)

    dist[start] = 0.0
    size = 0
    sr = int(math.floor(sy))
    sc = int(math.floor(sx))
    for pr in range(sr - 1, sr + 2):
        for pc in range(sc - 1, sc + 2):
            if _blocked(occ, pr, pc):
                continue
            for a in range(k):
                for b in range(k):
                    i = pr * k + a
                    j = pc * k + b
                    cx = (j + 0.5) * inv_k
                    cy = (i + 0.5) * inv_k
                    d = math.hypot(cx - sx, cy - sy)
                    v = i * wk + j
                    if d < dist[v] and closed_segment_clear(occ, sx, sy, cx, cy):
                        dist[v] = d
                        parent[v] = start
                        size = _heap_push_or_decrease(heap, pos, size, dist, v)
    pos[start] = -2

    while size > 0:
        u, size = _heap_pop(heap, pos, size, dist)
        if u == goal:
            break
        du = dist[u]
        if goal_link[u] < np.inf:
            nd = du + goal_link[u]
            if nd < dist[goal]:
                dist[goal] = nd
                parent[goal] = u
                size = _heap_push_or_decrease(heap, pos, size, dist, goal)
        ui = u // wk
        uj = u - ui * wk
        ux = (uj + 0.5) * inv_k
        uy = (ui + 0.5) * inv_k
        for m in range(offsets.shape[0]):
            vi = ui + offsets[m, 0]
            vj = uj + offsets[m, 1]
            if vi < 0 or vj < 0 or vi >= hk or vj >= wk:
                continue
            if occ[vi // k, vj // k]:
                continue
            v = vi * wk + vj
            if pos[v] == -2:
                continue
            nd = du + lengths[m]
            if nd >= dist[v]:
                continue
            if not closed_segment_clear(occ, ux, uy, (vj + 0.5) * inv_k, (vi + 0.5) * inv_k):
                continue
            dist[v] = nd
            parent[v] = u
            size = _heap_push_or_decrease(heap, pos, size, dist, v)
    return dist, parent


@njit(cache=True)
def _string_pull(occ, pts):
    """Greedy shortcutting: from each kept vertex jump to the farthest later visible one."""
    n = pts.shape[0]
    keep = np.empty(n, dtype=np.int64)
    m = 0
    keep[m] = 0
    m += 1
    i = 0
    while i < n - 1:
        j = n - 1
        while j > i + 1 and not closed_segment_clear(
            occ, pts[i, 0], pts[i, 1], pts[j, 0], pts[j, 1]
        ):
            j -= 1
        keep[m] = j
        m += 1
        i = j
    return pts[keep[:m]].copy()


def _polyline_length(path: np.ndarray) -> float:
    return float(sum(math.dist(path[i], path[i + 1]) for i in range(len(path) - 1)))


def shortest_path(occupancy, start_xy, goal_xy, k: int = 2, radius: int = 4):
    """Valid near-shortest path on a sub-cell lattice (upper bound of the exact optimum).

    Parameters
    ----------
    occupancy : array_like of shape (H, W), bool
        ``True`` = obstacle.
    start_xy, goal_xy : array_like of shape (2,), float
        Points ``(x, y)`` in cell units, strictly inside free space.
    k : int
        Sub-cells per cell side (2 or 3 are sensible; any ``>= 1`` works).
    radius : int
        Chebyshev radius of the neighbourhood in sub-cells (4 -> 48 directions).

    Returns
    -------
    cost : float
        Length of the returned path (cell units); ``inf`` when unreachable.
    path_xy : ndarray of shape (N, 2), float64, or None
        Vertices from start to goal, ``None`` when unreachable.
    """
    if k < 1:
        raise ValueError(f"k must be >= 1, got {k}")
    occ = np.ascontiguousarray(occupancy, dtype=np.bool_)
    sx, sy = float(start_xy[0]), float(start_xy[1])
    gx, gy = float(goal_xy[0]), float(goal_xy[1])
    if closed_segment_clear(occ, sx, sy, gx, gy):
        path = np.array([[sx, sy], [gx, gy]], dtype=np.float64)
        return _polyline_length(path), path
    dist, parent = _lattice_dijkstra(occ, int(k), neighbourhood(radius), sx, sy, gx, gy)
    n = occ.shape[0] * occ.shape[1] * k * k
    if not np.isfinite(dist[n + 1]):
        return math.inf, None
    wk = occ.shape[1] * k
    chain = [n + 1]
    while chain[-1] != n:
        chain.append(int(parent[chain[-1]]))
    pts = []
    for v in reversed(chain):
        if v == n:
            pts.append((sx, sy))
        elif v == n + 1:
            pts.append((gx, gy))
        else:
            i, j = divmod(v, wk)
            pts.append(((j + 0.5) / k, (i + 0.5) / k))
    path = _string_pull(occ, np.array(pts, dtype=np.float64))
    return _polyline_length(path), path


def solve(problem, k: int = 2, radius: int = 4):
    """:func:`shortest_path` for an object with ``.map.occupancy``, ``.start_xy``, ``.goal_xy``."""
    return shortest_path(problem.map.occupancy, problem.start_xy, problem.goal_xy, k, radius)

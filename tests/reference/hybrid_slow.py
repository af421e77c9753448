"""Plain reference of Hybrid A* (``rpnn.planning._hybrid_kernel`` and ``hybrid_astar``).

The same search, written the obvious way: the eroded free space by brute force over every
obstacle cell's centre (the map's outside counted as a ring of obstacle cells), the
holonomic field by Dijkstra with ``heapq``, the open list a ``heapq`` of ``(f, node)``,
closed cells and their best costs in dicts keyed by ``(bin, row, col)``, every pose of a
motion tested with the exact footprint check (no C-space lookup). Steering lengths and
curve poses come from :mod:`rpnn.geometry.steering` (checked on its own against OMPL and
``steering_slow``), so both sides see the same floating-point poses. On the same problem
it must expand the same nodes in the same order and return the same path.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from rpnn.geometry import steering as st
from rpnn.geometry.footprint import pose_is_free_exact


def eroded_free(occ: np.ndarray, radius: float) -> np.ndarray:
    """Cells whose centre lies more than ``radius + 1/2 - sqrt(1/2)`` from every obstacle
    cell's centre (outside the map: obstacle)."""
    h, w = occ.shape
    obstacles = [(r, c) for r in range(-1, h + 1) for c in range(-1, w + 1)
                 if not (0 <= r < h and 0 <= c < w) or occ[r, c]]  # fmt: skip
    thr = radius + 0.5 - math.sqrt(0.5) - 1e-9
    keep = np.zeros((h, w), dtype=bool)
    for r in range(h):
        for c in range(w):
            d = min(math.sqrt((r - orr) ** 2 + (c - oc) ** 2) for orr, oc in obstacles)
            keep[r, c] = d > thr
    return keep


def grid_field(keep: np.ndarray, source: tuple[int, int]) -> np.ndarray:
    """8-connected Dijkstra distances from ``source``; diagonals need both sides kept."""
    h, w = keep.shape
    dist = np.full((h, w), np.inf)
    if not keep[source]:
        return dist
    dist[source] = 0.0
    heap = [(0.0, source)]
    done = set()
    while heap:
        d, (r, c) = heapq.heappop(heap)
        if (r, c) in done:
            continue
        done.add((r, c))
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                vr, vc = r + dr, c + dc
                if (dr, dc) == (0, 0) or not (0 <= vr < h and 0 <= vc < w) or not keep[vr, vc]:
                    continue
                if dr and dc and not (keep[r, vc] and keep[vr, c]):
                    continue
                nd = dist[r, c] + (math.sqrt(2.0) if dr and dc else 1.0)
                if nd < dist[vr, vc]:
                    dist[vr, vc] = nd
                    heapq.heappush(heap, (nd, (vr, vc)))
    return dist


def _bin(theta: float, bins: int) -> int:
    turns = theta / (2.0 * math.pi)
    k = int((turns - math.floor(turns)) * bins)
    return k - bins if k >= bins else k


def _free(occ, fp, pose, types, lengths, radius, ds) -> bool:
    """Every pose after ``pose`` at arc lengths ``total * i / n`` is free."""
    total = sum(abs(v) for v in lengths)
    n = max(math.ceil(total / ds), 1)
    for i in range(1, n + 1):
        q = st.pose_at(*pose, types, lengths, radius, total * i / n)
        if not pose_is_free_exact(occ, fp, *q):
            return False
    return True


def hybrid_astar(occ, fp, start, goal, *, kind, radius, ds, bins, prims, weight, goal_radius,
                 max_analytic, interval, reverse_penalty, switch_penalty, offset, inscribed,
                 anytime=False, target=-math.inf, max_expansions=10**9):  # fmt: skip
    """Run the search; the expansions in order, the nodes and the best path.

    Returns
    -------
    dict
        ``expanded`` (list of node indices in expansion order), ``poses`` (V, 3) of every
        node, ``best_cost``, ``path`` (the poses from the start to the goal, or ``None``),
        ``trace`` (the cost of each better solution), ``exhausted``.
    """
    h, w = occ.shape
    keep = eroded_free(occ, inscribed)

    def centre_cell(p):
        cx, cy = p[0] + offset * math.cos(p[2]), p[1] + offset * math.sin(p[2])
        return min(max(int(cy), 0), h - 1), min(max(int(cx), 0), w - 1)

    field = grid_field(keep, centre_cell(goal))
    scale = 1.0 / math.sqrt(1.0 + (offset / radius) ** 2)

    def heuristic(p):
        d = st.distance(kind, *p, *goal, radius)
        return max(d, field[centre_cell(p)] * scale), d

    def cell(p):
        return (_bin(p[2], bins), int(p[1]), int(p[0]))

    poses = [tuple(float(v) for v in start)]
    g, length, parent, direction = [0.0], [0.0], [-1], [0]
    hh, _ = heuristic(poses[0])
    if not math.isfinite(hh):
        raise ValueError("unreachable")
    best_g = {cell(poses[0]): 0.0}
    closed = set()
    heap = [(weight * hh, 0)]
    expanded, trace = [], []
    best_cost, best_node, best_curve = math.inf, -1, None
    exhausted = False
    types = np.full(st.MAX_SEGMENTS, st.SEG_NONE, dtype=np.int64)
    while True:
        if len(expanded) >= max_expansions:
            break
        if not heap:
            exhausted = True
            break
        _, u = heapq.heappop(heap)
        cu = cell(poses[u])
        if cu in closed or g[u] > best_g[cu] + 1e-9:
            continue
        closed.add(cu)
        expanded.append(u)
        d = st.distance(kind, *poses[u], *goal, radius)
        if length[u] + d >= best_cost:
            continue
        if d <= max_analytic and (u == 0 or len(expanded) % interval == 0 or d <= goal_radius):
            ct = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
            cl = np.empty(st.MAX_SEGMENTS)
            st.shortest(kind, *poses[u], *goal, radius, ct, cl)
            if _free(occ, fp, poses[u], ct, cl, radius, ds):
                best_cost, best_node, best_curve = length[u] + d, u, (ct, cl)
                trace.append(best_cost)
                if not anytime or best_cost <= target:
                    break
        for seg, v in prims:
            types[0] = int(seg)
            lengths = np.zeros(st.MAX_SEGMENTS)
            lengths[0] = v
            q = st.pose_at(*poses[u], types, lengths, radius, abs(v))
            if not (0.0 <= q[0] < w and 0.0 <= q[1] < h):
                continue
            cq = cell(q)
            if cq in closed:
                continue
            sign = 1 if v > 0 else -1
            ng = g[u] + abs(v) * (reverse_penalty if sign < 0 else 1.0)
            if direction[u] != 0 and sign != direction[u]:
                ng += switch_penalty
            if ng >= best_g.get(cq, math.inf) - 1e-9:
                continue
            if not _free(occ, fp, poses[u], types, lengths, radius, ds):
                continue
            hq, dq = heuristic(q)
            if not math.isfinite(hq) or length[u] + abs(v) + dq >= best_cost:
                continue
            poses.append(q)
            g.append(ng)
            length.append(length[u] + abs(v))
            parent.append(u)
            direction.append(sign)
            best_g[cq] = ng
            heapq.heappush(heap, (ng + weight * hq, len(poses) - 1))
    path = None
    if best_node >= 0:
        order = [best_node]
        while parent[order[-1]] >= 0:
            order.append(parent[order[-1]])
        path = np.array([poses[i] for i in reversed(order)] + [tuple(goal)])
    return {"expanded": expanded, "poses": np.array(poses), "best_cost": best_cost,
            "path": path, "trace": trace, "exhausted": exhausted, "curve": best_curve}  # fmt: skip

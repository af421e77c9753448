"""The compiled RRT* tree: storage, spatial index and one ``extend`` step per sample.

All state lives in NumPy arrays (no Python object per vertex) so the loop over samples
runs in numba. A uniform grid of buckets of side ``step`` indexes the vertices; since the
rewire radius never exceeds ``step``, near neighbours are found in the 3 x 3 buckets
around a point, and the nearest by scanning rings of buckets outwards.

Scalar state lives in two small arrays (numba kernels cannot mutate Python attributes):
``ints`` indexed by :data:`N_VERTICES`, :data:`N_GOAL`, :data:`BEST_GOAL` (-1 none),
:data:`TRACE_LEN`, :data:`FIRST_SOLUTION` (sample index of the first solution, -1 none) and
:data:`SAMPLES` (samples drawn); ``flts`` indexed by :data:`BEST_COST` (inf none).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rpnn.geometry.collision import segment_is_free

# Indices into ``Tree.ints`` (numba compiles module-level ints as constants).
N_VERTICES = 0
N_GOAL = 1
BEST_GOAL = 2
TRACE_LEN = 3
FIRST_SOLUTION = 4
SAMPLES = 5
N_INTS = 6
# Index into ``Tree.flts``.
BEST_COST = 0
_EPS = 1e-12


class Tree:
    """Arrays of an RRT* tree with room for ``capacity`` vertices.

    Parameters
    ----------
    capacity : int
        Maximum vertices (samples + 1).
    shape : (int, int)
        Map ``(H, W)``; sets the bucket grid.
    step : float
        Steer length, also the bucket side.
    """

    def __init__(self, capacity: int, shape: tuple[int, int], step: float):
        h, w = shape
        self.xy = np.zeros((capacity, 2))
        self.parent = np.full(capacity, -1, dtype=np.int64)
        self.cost = np.zeros(capacity)
        self.first_child = np.full(capacity, -1, dtype=np.int64)
        self.next_sibling = np.full(capacity, -1, dtype=np.int64)
        self.bucket_next = np.full(capacity, -1, dtype=np.int64)
        self.bucket_head = np.full(
            (int(np.ceil(h / step)) + 1, int(np.ceil(w / step)) + 1), -1, dtype=np.int64
        )
        self.goal_nodes = np.zeros(capacity, dtype=np.int64)
        self.goal_dist = np.zeros(capacity)
        self.trace_samples = np.zeros(capacity, dtype=np.int64)
        self.trace_cost = np.zeros(capacity)
        self.near = np.zeros(capacity, dtype=np.int64)
        self.near_free = np.zeros(capacity, dtype=np.int8)
        self.stack = np.zeros(capacity, dtype=np.int64)
        self.ints = np.zeros(N_INTS, dtype=np.int64)
        self.ints[BEST_GOAL] = self.ints[FIRST_SOLUTION] = -1
        self.flts = np.array([np.inf])

    def arrays(self) -> tuple:
        return (
            self.xy,
            self.parent,
            self.cost,
            self.first_child,
            self.next_sibling,
            self.bucket_next,
            self.bucket_head,
            self.goal_nodes,
            self.goal_dist,
            self.trace_samples,
            self.trace_cost,
            self.near,
            self.near_free,
            self.stack,
            self.ints,
            self.flts,
        )

    @property
    def n_vertices(self) -> int:
        return int(self.ints[N_VERTICES])

    @property
    def samples(self) -> int:
        """Samples drawn so far."""
        return int(self.ints[SAMPLES])

    @property
    def best_cost(self) -> float:
        """Cost of the best solution (``inf`` before the first)."""
        return float(self.flts[BEST_COST])

    @property
    def best_goal(self) -> int | None:
        """The goal vertex of the best solution, ``None`` before the first."""
        g = int(self.ints[BEST_GOAL])
        return g if g >= 0 else None

    @property
    def first_solution(self) -> int | None:
        """Sample index at which the first solution appeared, ``None`` before it."""
        s = int(self.ints[FIRST_SOLUTION])
        return s if s >= 0 else None

    def trace(self) -> tuple[np.ndarray, np.ndarray]:
        """Best-cost trace: (samples (k,) int64, costs (k,) float64), copies."""
        k = int(self.ints[TRACE_LEN])
        return self.trace_samples[:k].copy(), self.trace_cost[:k].copy()

    def edges(self) -> np.ndarray:
        """Tree edges as ndarray of shape (E, 2, 2): ``[[parent_xy], [child_xy]]``."""
        n = self.n_vertices
        child = np.arange(1, n)
        return np.stack([self.xy[self.parent[child]], self.xy[child]], axis=1)

    def path_to(self, node: int, goal_xy: np.ndarray) -> np.ndarray:
        """Vertices from the root to ``node``, then the goal: ndarray (N, 2).

        The goal is not repeated when ``node`` sits on it (a goal-biased sample).
        """
        order = [node]
        while self.parent[order[-1]] >= 0:
            order.append(int(self.parent[order[-1]]))
        path = self.xy[order[::-1]]
        if np.array_equal(path[-1], goal_xy):
            return path.copy()
        return np.concatenate([path, goal_xy[None]])


@njit(cache=True)
def add_vertex(
    x,
    y,
    par,
    c,
    xy,
    parent,
    cost,
    first_child,
    next_sibling,
    bucket_next,
    bucket_head,
    ints,
    step,
):
    """Append a vertex and link it to its parent and bucket; returns its index."""
    v = ints[N_VERTICES]
    xy[v, 0] = x
    xy[v, 1] = y
    parent[v] = par
    cost[v] = c
    first_child[v] = -1
    if par >= 0:
        next_sibling[v] = first_child[par]
        first_child[par] = v
    by = int(y // step)
    bx = int(x // step)
    bucket_next[v] = bucket_head[by, bx]
    bucket_head[by, bx] = v
    ints[N_VERTICES] = v + 1
    return v


@njit(cache=True)
def _nearest(px, py, xy, bucket_next, bucket_head, step):
    nby, nbx = bucket_head.shape
    by = int(py // step)
    bx = int(px // step)
    best = -1
    best_d2 = np.inf
    ring = 0
    max_ring = max(nby, nbx)
    while ring <= max_ring:
        for iy in range(by - ring, by + ring + 1):
            if iy < 0 or iy >= nby:
                continue
            edge_row = iy == by - ring or iy == by + ring
            ix = bx - ring
            while ix <= bx + ring:
                if 0 <= ix < nbx:
                    v = bucket_head[iy, ix]
                    while v >= 0:
                        dx = xy[v, 0] - px
                        dy = xy[v, 1] - py
                        d2 = dx * dx + dy * dy
                        if d2 < best_d2:
                            best_d2 = d2
                            best = v
                        v = bucket_next[v]
                # interior rows of the ring only need its two end columns
                ix = ix + 1 if edge_row or ring == 0 else ix + 2 * ring
        if best >= 0 and best_d2 <= (ring * step) ** 2:
            return best
        ring += 1
    return best


@njit(cache=True)
def _collect_near(px, py, r, xy, bucket_next, bucket_head, step, near):
    nby, nbx = bucket_head.shape
    by = int(py // step)
    bx = int(px // step)
    r2 = r * r
    k = 0
    for iy in range(max(by - 1, 0), min(by + 2, nby)):
        for ix in range(max(bx - 1, 0), min(bx + 2, nbx)):
            v = bucket_head[iy, ix]
            while v >= 0:
                dx = xy[v, 0] - px
                dy = xy[v, 1] - py
                if dx * dx + dy * dy <= r2:
                    near[k] = v
                    k += 1
                v = bucket_next[v]
    return k


@njit(cache=True)
def _unlink_child(v, parent, first_child, next_sibling):
    p = parent[v]
    u = first_child[p]
    if u == v:
        first_child[p] = next_sibling[v]
        return
    while u >= 0:
        nxt = next_sibling[u]
        if nxt == v:
            next_sibling[u] = next_sibling[v]
            return
        u = nxt


@njit(cache=True)
def _shift_subtree(v, delta, cost, first_child, next_sibling, stack):
    """Add ``delta`` to the cost of every descendant of ``v`` (not ``v`` itself)."""
    top = 0
    u = first_child[v]
    while u >= 0:
        stack[top] = u
        top += 1
        u = next_sibling[u]
    while top > 0:
        top -= 1
        u = stack[top]
        cost[u] += delta
        w = first_child[u]
        while w >= 0:
            stack[top] = w
            top += 1
            w = next_sibling[w]


@njit(cache=True)
def _best_goal(goal_nodes, goal_dist, n_goal, cost):
    best = -1
    best_c = np.inf
    for i in range(n_goal):
        c = cost[goal_nodes[i]] + goal_dist[i]
        if c < best_c:
            best_c = c
            best = goal_nodes[i]
    return best, best_c


@njit(cache=True)
def _join_goal(occ, v, gx, gy, goal_radius, xy, goal_nodes, goal_dist, ints):
    """Add vertex ``v`` to the goal set if it lies within ``goal_radius`` and sees the goal."""
    dg = np.hypot(gx - xy[v, 0], gy - xy[v, 1])
    if dg > goal_radius or not segment_is_free(occ, xy[v, 0], xy[v, 1], gx, gy):
        return False
    goal_nodes[ints[N_GOAL]] = v
    goal_dist[ints[N_GOAL]] = dg
    ints[N_GOAL] += 1
    return True


@njit(cache=True)
def _update_best(cost, goal_nodes, goal_dist, trace_samples, trace_cost, ints, flts, target):
    """Refresh the best solution after a change; whether the target is reached."""
    if ints[N_GOAL] == 0:
        return False
    g, c = _best_goal(goal_nodes, goal_dist, ints[N_GOAL], cost)
    if c < flts[BEST_COST] - _EPS:
        flts[BEST_COST] = c
        ints[BEST_GOAL] = g
        if ints[FIRST_SOLUTION] < 0:
            ints[FIRST_SOLUTION] = ints[SAMPLES]
        trace_samples[ints[TRACE_LEN]] = ints[SAMPLES]
        trace_cost[ints[TRACE_LEN]] = c
        ints[TRACE_LEN] += 1
    return flts[BEST_COST] <= target


@njit(cache=True)
def add_root(
    occ, x, y, gx, gy, step, goal_radius, target,
    xy, parent, cost, first_child, next_sibling, bucket_next, bucket_head,
    goal_nodes, goal_dist, trace_samples, trace_cost, near, near_free, stack, ints, flts,
):  # fmt: skip
    """Insert the start as vertex 0; it is a solution at once if it sees the goal nearby.

    Returns whether the target is already reached.
    """
    add_vertex(
        x, y, -1, 0.0, xy, parent, cost, first_child, next_sibling, bucket_next,
        bucket_head, ints, step,
    )  # fmt: skip
    _join_goal(occ, 0, gx, gy, goal_radius, xy, goal_nodes, goal_dist, ints)
    return _update_best(cost, goal_nodes, goal_dist, trace_samples, trace_cost, ints, flts, target)


@njit(cache=True)
def extend(
    occ, samples, gx, gy, step, gamma, goal_radius, target,
    xy, parent, cost, first_child, next_sibling, bucket_next, bucket_head,
    goal_nodes, goal_dist, trace_samples, trace_cost, near, near_free, stack, ints, flts,
):  # fmt: skip
    """Run one RRT* iteration per sample until the target cost is reached.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
    samples : ndarray of shape (m, 2), float64
        Free points to process in order.
    gx, gy : float
        Goal.
    step, gamma, goal_radius : float
        Steer length, rewire constant (radius ``min(gamma sqrt(log n / n), step)``) and
        goal region radius.
    target : float
        Stop once the best cost is ``<= target`` (``-inf`` never stops early).
    xy ... flts
        The :class:`Tree` arrays.

    Returns
    -------
    int
        Samples consumed (``< m`` when the target was reached).
    """
    m = samples.shape[0]
    for i in range(m):
        ints[SAMPLES] += 1
        sx = samples[i, 0]
        sy = samples[i, 1]
        nn = _nearest(sx, sy, xy, bucket_next, bucket_head, step)
        dx = sx - xy[nn, 0]
        dy = sy - xy[nn, 1]
        d = np.hypot(dx, dy)
        if d <= _EPS:
            continue
        if d > step:
            sx = xy[nn, 0] + dx * (step / d)
            sy = xy[nn, 1] + dy * (step / d)
            d = step
        if not segment_is_free(occ, xy[nn, 0], xy[nn, 1], sx, sy):
            continue
        n = ints[N_VERTICES] + 1.0
        r = min(gamma * np.sqrt(np.log(n) / n), step)
        k = _collect_near(sx, sy, r, xy, bucket_next, bucket_head, step, near)
        # ChooseParent: cheapest collision-free near vertex (nearest is known free).
        best_p = nn
        best_c = cost[nn] + d
        for j in range(k):
            u = near[j]
            near_free[j] = -1  # unknown
            if u == nn:
                near_free[j] = 1
                continue
            c = cost[u] + np.hypot(sx - xy[u, 0], sy - xy[u, 1])
            if c < best_c - _EPS:
                if segment_is_free(occ, xy[u, 0], xy[u, 1], sx, sy):
                    near_free[j] = 1
                    best_c = c
                    best_p = u
                else:
                    near_free[j] = 0
        v = add_vertex(
            sx, sy, best_p, best_c, xy, parent, cost, first_child, next_sibling,
            bucket_next, bucket_head, ints, step,
        )  # fmt: skip
        # Rewire: route near vertices through v where that is shorter.
        changed = False
        for j in range(k):
            u = near[j]
            if u == best_p:
                continue
            c = best_c + np.hypot(sx - xy[u, 0], sy - xy[u, 1])
            if c < cost[u] - _EPS:
                free = near_free[j] == 1
                if near_free[j] == -1:
                    free = segment_is_free(occ, sx, sy, xy[u, 0], xy[u, 1])
                if free:
                    _unlink_child(u, parent, first_child, next_sibling)
                    parent[u] = v
                    next_sibling[u] = first_child[v]
                    first_child[v] = u
                    delta = c - cost[u]
                    cost[u] = c
                    _shift_subtree(u, delta, cost, first_child, next_sibling, stack)
                    changed = True
        if _join_goal(occ, v, gx, gy, goal_radius, xy, goal_nodes, goal_dist, ints):
            changed = True
        if changed and _update_best(
            cost, goal_nodes, goal_dist, trace_samples, trace_cost, ints, flts, target
        ):
            return i + 1
    return m

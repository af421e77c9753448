"""The compiled RRT* tree: storage, spatial index and one ``extend`` step per sample.

All state lives in NumPy arrays (no Python object per vertex) so the loop over samples
runs in numba. The vertices are indexed by a bucket k-d tree: a leaf holds up to
:data:`LEAF_SIZE` vertices in a linked list; a leaf that overflows splits at the median of
its vertices along their wider extent. The leaves stay small wherever the vertices are
dense, so a nearest, k-nearest or radius query visits ``O(log n)`` nodes plus the leaves it
overlaps, however much a sampler favours one area (a grid of fixed buckets fills up
there). Queries prune by the exact distance to a node's box.

Query results do not depend on the index: the nearest vertex is the one of smallest
``(squared distance, index)``, the k nearest are the ``k`` smallest such pairs, and a near
set is processed in increasing vertex index. The plain reference
(``tests/reference/rrt_star_slow.py``) finds the same sets by brute force.

Neighbour rules (:data:`RULE_RADIUS`, :data:`RULE_KNEAREST`; ``coeff`` is the rule's
constant, ``n`` the vertex count including the new vertex):

* radius: the vertices within ``r = min(coeff sqrt(log n / n), step)``;
* k-nearest: the ``k = ceil(coeff log n)`` nearest vertices within ``step``.

Scalar state lives in two small arrays (numba kernels cannot mutate Python attributes):
``ints`` indexed by :data:`N_VERTICES`, :data:`N_GOAL`, :data:`BEST_GOAL` (-1 none),
:data:`TRACE_LEN`, :data:`FIRST_SOLUTION` (sample index of the first solution, -1 none),
:data:`SAMPLES` (samples drawn) and :data:`N_NODES` (index nodes); ``flts`` indexed by
:data:`BEST_COST` (inf none).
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
N_NODES = 6
N_INTS = 7
# Index into ``Tree.flts``.
BEST_COST = 0
# Neighbour rules of :func:`extend`.
RULE_RADIUS = 0
RULE_KNEAREST = 1
#: Vertices per leaf of the spatial index before it splits.
LEAF_SIZE = 16
# Columns of ``Tree.nd_int``: first of the two children (-1: a leaf), split axis, head of
# the leaf's vertex list, vertices in the leaf.
_CHILD = 0
_AXIS = 1
_HEAD = 2
_COUNT = 3
_EPS = 1e-12


class Tree:
    """Arrays of an RRT* tree with room for ``capacity`` vertices.

    Parameters
    ----------
    capacity : int
        Maximum vertices (samples + 1).
    """

    def __init__(self, capacity: int):
        self.xy = np.zeros((capacity, 2))
        self.parent = np.full(capacity, -1, dtype=np.int64)
        self.cost = np.zeros(capacity)
        self.first_child = np.full(capacity, -1, dtype=np.int64)
        self.next_sibling = np.full(capacity, -1, dtype=np.int64)
        # the spatial index: every leaf holds a vertex, so 2 * capacity nodes always suffice
        nodes = 2 * capacity + 1
        self.nd_box = np.empty((nodes, 4))  # lo x, lo y, hi x, hi y
        self.nd_box[0] = (-np.inf, -np.inf, np.inf, np.inf)
        self.nd_int = np.zeros((nodes, 4), dtype=np.int64)
        self.nd_int[0] = (-1, 0, -1, 0)
        self.nd_split = np.zeros(nodes)
        self.pt_next = np.full(capacity, -1, dtype=np.int64)
        self.goal_nodes = np.zeros(capacity, dtype=np.int64)
        self.goal_dist = np.zeros(capacity)
        self.trace_samples = np.zeros(capacity, dtype=np.int64)
        self.trace_cost = np.zeros(capacity)
        self.near = np.zeros(capacity, dtype=np.int64)
        self.near_d2 = np.zeros(capacity)
        self.near_free = np.zeros(capacity, dtype=np.int8)
        self.stack = np.zeros(capacity, dtype=np.int64)
        # a depth-first query holds at most one pending sibling per level, plus one
        self.q_stack = np.zeros(nodes + 1, dtype=np.int64)
        self.q_bound = np.zeros(nodes + 1)
        self.ints = np.zeros(N_INTS, dtype=np.int64)
        self.ints[BEST_GOAL] = self.ints[FIRST_SOLUTION] = -1
        self.ints[N_NODES] = 1
        self.flts = np.array([np.inf])

    def arrays(self) -> tuple:
        return (
            self.xy,
            self.parent,
            self.cost,
            self.first_child,
            self.next_sibling,
            self.nd_box,
            self.nd_int,
            self.nd_split,
            self.pt_next,
            self.goal_nodes,
            self.goal_dist,
            self.trace_samples,
            self.trace_cost,
            self.near,
            self.near_d2,
            self.near_free,
            self.stack,
            self.q_stack,
            self.q_bound,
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


# ------------------------------------------------------------------------- spatial index


@njit(cache=True)
def _split_leaf(u, xy, nd_box, nd_int, nd_split, pt_next, ints):
    """Split leaf ``u`` at the median of its vertices along their wider extent."""
    m = nd_int[u, _COUNT]
    lo_x = lo_y = np.inf
    hi_x = hi_y = -np.inf
    v = nd_int[u, _HEAD]
    while v >= 0:
        lo_x = min(lo_x, xy[v, 0])
        hi_x = max(hi_x, xy[v, 0])
        lo_y = min(lo_y, xy[v, 1])
        hi_y = max(hi_y, xy[v, 1])
        v = pt_next[v]
    axis = 0 if hi_x - lo_x >= hi_y - lo_y else 1
    if max(hi_x - lo_x, hi_y - lo_y) <= 0.0:
        return  # coincident vertices (never produced by extend): keep one long leaf
    vals = np.empty(m)
    v = nd_int[u, _HEAD]
    i = 0
    while v >= 0:
        vals[i] = xy[v, axis]
        i += 1
        v = pt_next[v]
    vals.sort()
    cut = vals[m // 2]
    if cut == vals[0]:  # many equal to the smallest: cut just above them
        j = 0
        while vals[j] == vals[0]:
            j += 1
        cut = vals[j]
    c = ints[N_NODES]
    ints[N_NODES] = c + 2
    for k in range(2):
        nd_box[c + k] = nd_box[u]
        nd_int[c + k, _CHILD] = -1
        nd_int[c + k, _HEAD] = -1
        nd_int[c + k, _COUNT] = 0
    nd_box[c, 2 + axis] = cut  # left: below the cut
    nd_box[c + 1, axis] = cut
    v = nd_int[u, _HEAD]
    while v >= 0:
        nxt = pt_next[v]
        w = c if xy[v, axis] < cut else c + 1
        pt_next[v] = nd_int[w, _HEAD]
        nd_int[w, _HEAD] = v
        nd_int[w, _COUNT] += 1
        v = nxt
    nd_int[u, _CHILD] = c
    nd_int[u, _AXIS] = axis
    nd_int[u, _HEAD] = -1
    nd_split[u] = cut


@njit(cache=True)
def _index_insert(v, xy, nd_box, nd_int, nd_split, pt_next, ints):
    u = 0
    while nd_int[u, _CHILD] >= 0:
        c = nd_int[u, _CHILD]
        u = c if xy[v, nd_int[u, _AXIS]] < nd_split[u] else c + 1
    pt_next[v] = nd_int[u, _HEAD]
    nd_int[u, _HEAD] = v
    nd_int[u, _COUNT] += 1
    if nd_int[u, _COUNT] > LEAF_SIZE:
        _split_leaf(u, xy, nd_box, nd_int, nd_split, pt_next, ints)


@njit(cache=True)
def add_vertex(
    x, y, par, c, xy, parent, cost, first_child, next_sibling, nd_box, nd_int, nd_split,
    pt_next, ints,
):  # fmt: skip
    """Append a vertex, link it to its parent and to the spatial index; its index."""
    v = ints[N_VERTICES]
    xy[v, 0] = x
    xy[v, 1] = y
    parent[v] = par
    cost[v] = c
    first_child[v] = -1
    if par >= 0:
        next_sibling[v] = first_child[par]
        first_child[par] = v
    ints[N_VERTICES] = v + 1
    _index_insert(v, xy, nd_box, nd_int, nd_split, pt_next, ints)
    return v


@njit(cache=True, inline="always")
def _box_d2(nd_box, u, px, py):
    dx = max(nd_box[u, 0] - px, 0.0, px - nd_box[u, 2])
    dy = max(nd_box[u, 1] - py, 0.0, py - nd_box[u, 3])
    return dx * dx + dy * dy


@njit(cache=True, inline="always")
def _push_children(u, px, py, nd_box, nd_int, nd_split, q_stack, q_bound, top):
    """Push internal node ``u``'s children, the one holding ``(px, py)`` last (popped first)."""
    c = nd_int[u, _CHILD]
    q = px if nd_int[u, _AXIS] == 0 else py
    near_c, far_c = (c, c + 1) if q < nd_split[u] else (c + 1, c)
    q_stack[top] = far_c
    q_bound[top] = _box_d2(nd_box, far_c, px, py)
    q_stack[top + 1] = near_c
    q_bound[top + 1] = _box_d2(nd_box, near_c, px, py)
    return top + 2


@njit(cache=True)
def _nearest(px, py, xy, nd_box, nd_int, nd_split, pt_next, q_stack, q_bound):
    """The vertex of smallest (squared distance to ``(px, py)``, index)."""
    best = -1
    best_d2 = np.inf
    q_stack[0] = 0
    q_bound[0] = 0.0
    top = 1
    while top > 0:
        top -= 1
        u = q_stack[top]
        if q_bound[top] > best_d2:  # not >=: a tie may still have a smaller index
            continue
        if nd_int[u, _CHILD] >= 0:
            top = _push_children(u, px, py, nd_box, nd_int, nd_split, q_stack, q_bound, top)
            continue
        v = nd_int[u, _HEAD]
        while v >= 0:
            dx = xy[v, 0] - px
            dy = xy[v, 1] - py
            d2 = dx * dx + dy * dy
            if d2 < best_d2 or (d2 == best_d2 and v < best):
                best_d2 = d2
                best = v
            v = pt_next[v]
    return best


@njit(cache=True)
def _in_radius(px, py, r2, xy, nd_box, nd_int, nd_split, pt_next, near, q_stack, q_bound):
    """Every vertex within squared distance ``r2`` into ``near``; their count."""
    k = 0
    q_stack[0] = 0
    q_bound[0] = 0.0
    top = 1
    while top > 0:
        top -= 1
        u = q_stack[top]
        if q_bound[top] > r2:
            continue
        if nd_int[u, _CHILD] >= 0:
            top = _push_children(u, px, py, nd_box, nd_int, nd_split, q_stack, q_bound, top)
            continue
        v = nd_int[u, _HEAD]
        while v >= 0:
            dx = xy[v, 0] - px
            dy = xy[v, 1] - py
            if dx * dx + dy * dy <= r2:
                near[k] = v
                k += 1
            v = pt_next[v]
    return k


@njit(cache=True, inline="always")
def _after(d2a, va, d2b, vb):
    """Whether ``(d2a, va)`` comes after ``(d2b, vb)`` (lexicographic)."""
    return d2a > d2b or (d2a == d2b and va > vb)


@njit(cache=True)
def _heap_push(near, near_d2, k, v, d2):
    """Add ``(d2, v)`` to the max-heap of ``k`` entries (largest ``(d2, index)`` first)."""
    i = k
    near[i] = v
    near_d2[i] = d2
    while i > 0:
        p = (i - 1) // 2
        if not _after(near_d2[i], near[i], near_d2[p], near[p]):
            return
        near[i], near[p] = near[p], near[i]
        near_d2[i], near_d2[p] = near_d2[p], near_d2[i]
        i = p


@njit(cache=True)
def _heap_replace_top(near, near_d2, k, v, d2):
    """Replace the largest entry of the max-heap by ``(d2, v)`` and restore the heap."""
    near[0] = v
    near_d2[0] = d2
    i = 0
    while True:
        big = i
        for c in (2 * i + 1, 2 * i + 2):
            if c < k and _after(near_d2[c], near[c], near_d2[big], near[big]):
                big = c
        if big == i:
            return
        near[i], near[big] = near[big], near[i]
        near_d2[i], near_d2[big] = near_d2[big], near_d2[i]
        i = big


@njit(cache=True)
def _k_nearest(
    px, py, kmax, r2, xy, nd_box, nd_int, nd_split, pt_next, near, near_d2, q_stack, q_bound
):  # fmt: skip
    """The ``kmax`` vertices of smallest (squared distance, index) within ``r2`` into
    ``near`` (in heap order); their count."""
    k = 0
    q_stack[0] = 0
    q_bound[0] = 0.0
    top = 1
    while top > 0:
        top -= 1
        u = q_stack[top]
        if q_bound[top] > (near_d2[0] if k == kmax else r2):
            continue
        if nd_int[u, _CHILD] >= 0:
            top = _push_children(u, px, py, nd_box, nd_int, nd_split, q_stack, q_bound, top)
            continue
        v = nd_int[u, _HEAD]
        while v >= 0:
            dx = xy[v, 0] - px
            dy = xy[v, 1] - py
            d2 = dx * dx + dy * dy
            if d2 <= r2:
                if k < kmax:
                    _heap_push(near, near_d2, k, v, d2)
                    k += 1
                elif _after(near_d2[0], near[0], d2, v):
                    _heap_replace_top(near, near_d2, k, v, d2)
            v = pt_next[v]
    return k


@njit(cache=True)
def _sort_ints(a, k):
    """Sort ``a[:k]`` in place (insertion sort for short runs, the library sort beyond)."""
    if k > 96:
        a[:k].sort()
        return
    for i in range(1, k):
        x = a[i]
        j = i - 1
        while j >= 0 and a[j] > x:
            a[j + 1] = a[j]
            j -= 1
        a[j + 1] = x


@njit(cache=True)
def _neighbours(
    sx, sy, rule, coeff, step, n, xy, nd_box, nd_int, nd_split, pt_next, near, near_d2,
    q_stack, q_bound,
):  # fmt: skip
    """The near set of a new vertex at ``(sx, sy)`` under ``rule``, ascending by index."""
    if rule == RULE_KNEAREST:
        kmax = int(np.ceil(coeff * np.log(n)))
        k = _k_nearest(
            sx, sy, kmax, step * step, xy, nd_box, nd_int, nd_split, pt_next, near, near_d2,
            q_stack, q_bound,
        )  # fmt: skip
    else:
        r = min(coeff * np.sqrt(np.log(n) / n), step)
        k = _in_radius(sx, sy, r * r, xy, nd_box, nd_int, nd_split, pt_next, near, q_stack, q_bound)
    _sort_ints(near, k)
    return k


# ------------------------------------------------------------------------------- RRT*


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
    occ, x, y, gx, gy, goal_radius, target,
    xy, parent, cost, first_child, next_sibling, nd_box, nd_int, nd_split, pt_next,
    goal_nodes, goal_dist, trace_samples, trace_cost, near, near_d2, near_free, stack, q_stack,
    q_bound, ints, flts,
):  # fmt: skip
    """Insert the start as vertex 0; it is a solution at once if it sees the goal nearby.

    Returns whether the target is already reached.
    """
    add_vertex(
        x, y, -1, 0.0, xy, parent, cost, first_child, next_sibling, nd_box, nd_int, nd_split,
        pt_next, ints,
    )  # fmt: skip
    _join_goal(occ, 0, gx, gy, goal_radius, xy, goal_nodes, goal_dist, ints)
    return _update_best(cost, goal_nodes, goal_dist, trace_samples, trace_cost, ints, flts, target)


@njit(cache=True)
def extend(
    occ, samples, gx, gy, step, rule, coeff, goal_radius, target,
    xy, parent, cost, first_child, next_sibling, nd_box, nd_int, nd_split, pt_next,
    goal_nodes, goal_dist, trace_samples, trace_cost, near, near_d2, near_free, stack, q_stack,
    q_bound, ints, flts,
):  # fmt: skip
    """Run one RRT* iteration per sample until the target cost is reached.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
    samples : ndarray of shape (m, 2), float64
        Free points to process in order.
    gx, gy : float
        Goal.
    step : float
        Steer length, also the largest distance to a near vertex.
    rule : int
        :data:`RULE_RADIUS` (radius ``min(coeff sqrt(log n / n), step)``) or
        :data:`RULE_KNEAREST` (the ``ceil(coeff log n)`` nearest within ``step``).
    coeff : float
        The rule's constant (``gamma`` or ``k_rrt``).
    goal_radius : float
        Goal region radius.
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
        nn = _nearest(sx, sy, xy, nd_box, nd_int, nd_split, pt_next, q_stack, q_bound)
        dx = sx - xy[nn, 0]
        dy = sy - xy[nn, 1]
        d = np.hypot(dx, dy)
        if d <= _EPS:
            continue
        if d > step:
            sx = xy[nn, 0] + dx * (step / d)
            sy = xy[nn, 1] + dy * (step / d)
            d = step
        nn_free = segment_is_free(occ, xy[nn, 0], xy[nn, 1], sx, sy)
        n = ints[N_VERTICES] + 1.0
        k = _neighbours(
            sx, sy, rule, coeff, step, n, xy, nd_box, nd_int, nd_split, pt_next, near, near_d2,
            q_stack, q_bound,
        )  # fmt: skip
        # ChooseParent: the cheapest collision-free near vertex, starting from the nearest
        # when it sees the new point; when it does not, any near vertex that does (the
        # sample is dropped only when none does).
        best_p = nn if nn_free else -1
        best_c = cost[nn] + d if nn_free else np.inf
        for j in range(k):
            u = near[j]
            near_free[j] = -1  # unknown
            if u == nn:
                near_free[j] = 1 if nn_free else 0
                continue
            c = cost[u] + np.hypot(sx - xy[u, 0], sy - xy[u, 1])
            if c < best_c - _EPS:
                if segment_is_free(occ, xy[u, 0], xy[u, 1], sx, sy):
                    near_free[j] = 1
                    best_c = c
                    best_p = u
                else:
                    near_free[j] = 0
        if best_p < 0:
            continue
        v = add_vertex(
            sx, sy, best_p, best_c, xy, parent, cost, first_child, next_sibling, nd_box, nd_int,
            nd_split, pt_next, ints,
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

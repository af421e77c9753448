"""The compiled RRT* kernel: the tree's state in one :class:`Tree` and one ``extend`` step
per sample.

All state lives in NumPy arrays (no Python object per vertex) so the loop over samples
runs in numba (``@njit(cache=True)``; the entry points :func:`add_root` and :func:`extend`
also ``nogil=True``, so asynchronous guidance's network runs beside them). :class:`Tree`,
a :class:`typing.NamedTuple` of those arrays, is what the planner and the tests hold and
what the kernel's entry points (:func:`add_root`, :func:`extend`, :func:`add_vertex`,
:func:`neighbours`) take; its Python methods read a finished run. The vertices are
indexed by the bucket k-d tree of :mod:`rpnn.planning._kdtree`. A near set is processed in
increasing vertex index, so the tree does not depend on the index; the plain reference
(``tests/reference/rrt_star_slow.py``) builds the same tree by brute force.

Over 400 lines: the Tree's fields and the steps that fill them are read side by side,
and the per-sample helpers take the arrays they touch rather than the Tree (why: see
"tree structure" below), which spells the arrays out at each call.

Neighbour rules (:data:`RULE_RADIUS`, :data:`RULE_KNEAREST`; ``coeff`` is the rule's
constant, ``n`` the vertex count including the new vertex):

* radius: the vertices within ``r = min(coeff sqrt(log n / n), step)``;
* k-nearest: the ``k = ceil(coeff log n)`` nearest vertices within ``step``.

Scalar state lives in two small arrays (a numba kernel cannot assign a tuple's fields):
``Tree.ints`` indexed by :data:`N_VERTICES`, :data:`N_GOAL`, :data:`BEST_GOAL` (-1 none),
:data:`TRACE_LEN`, :data:`FIRST_SOLUTION` (sample index of the first solution, -1 none)
and :data:`SAMPLES` (samples drawn); ``Tree.flts`` indexed by :data:`BEST_COST` (inf
none).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from rpnn.geometry.collision import segment_is_free
from rpnn.planning import _kdtree
from rpnn.planning._kdtree import KdTree

__all__ = ["RULE_KNEAREST", "RULE_RADIUS", "Tree", "add_root", "add_vertex", "extend",
           "link_vertex", "neighbours", "new_tree", "reparent", "update_best"]  # fmt: skip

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
# Neighbour rules of :func:`extend`.
RULE_RADIUS = 0
RULE_KNEAREST = 1
_EPS = 1e-12


class Tree(NamedTuple):
    """The arrays of an RRT* tree with room for ``capacity`` vertices (samples + 1).

    Build one with :func:`new_tree`; the kernels fill it, the properties and methods read it.

    Attributes
    ----------
    xy : ndarray of shape (capacity, 2), float64
        Vertex positions.
    parent : ndarray of shape (capacity,), int64
        Parent vertex, -1 for the root.
    cost : ndarray of shape (capacity,), float64
        Cost-to-come.
    first_child, next_sibling : ndarray of shape (capacity,), int64
        The children of each vertex as a linked list (-1 ends it), for the rewire's cost
        updates.
    index : KdTree
        The spatial index over ``xy``.
    goal_nodes : ndarray of shape (capacity,), int64
        Vertices that reach the goal, in the order they joined (``ints[N_GOAL]`` of them).
    goal_dist : ndarray of shape (capacity,), float64
        Their distance to the goal.
    trace_samples : ndarray of shape (capacity,), int64
        Samples drawn at each improvement of the best cost (``ints[TRACE_LEN]`` of them).
    trace_cost : ndarray of shape (capacity,), float64
        The best cost after each improvement.
    near, near_d2, near_free, stack : ndarray of shape (capacity,)
        Scratch of one iteration: the near set (int64), squared distances (float64),
        whether each near vertex sees the new one (int8: 1 yes, 0 no, -1 not tested) and
        the subtree walk of a rewire (int64).
    ints : ndarray of shape (N_INTS,), int64
    flts : ndarray of shape (1,), float64
        Scalar state (see the module notes).
    """

    xy: np.ndarray
    parent: np.ndarray
    cost: np.ndarray
    first_child: np.ndarray
    next_sibling: np.ndarray
    index: KdTree
    goal_nodes: np.ndarray
    goal_dist: np.ndarray
    trace_samples: np.ndarray
    trace_cost: np.ndarray
    near: np.ndarray
    near_d2: np.ndarray
    near_free: np.ndarray
    stack: np.ndarray
    ints: np.ndarray
    flts: np.ndarray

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

    @property
    def trace_len(self) -> int:
        """Improvements of the best cost so far."""
        return int(self.ints[TRACE_LEN])

    def trace(self) -> tuple[np.ndarray, np.ndarray]:
        """Best-cost trace: (samples (k,) int64, costs (k,) float64), copies."""
        k = self.trace_len
        return self.trace_samples[:k].copy(), self.trace_cost[:k].copy()

    def edges(self) -> np.ndarray:
        """Tree edges as ndarray of shape (E, 2, 2): ``[[parent_xy], [child_xy]]``."""
        child = np.arange(1, self.n_vertices)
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


def new_tree(capacity: int) -> Tree:
    """An empty tree with room for ``capacity`` vertices (samples + 1)."""
    ints = np.zeros(N_INTS, dtype=np.int64)
    ints[BEST_GOAL] = ints[FIRST_SOLUTION] = -1
    return Tree(
        xy=np.zeros((capacity, 2)),
        parent=np.full(capacity, -1, dtype=np.int64),
        cost=np.zeros(capacity),
        first_child=np.full(capacity, -1, dtype=np.int64),
        next_sibling=np.full(capacity, -1, dtype=np.int64),
        index=_kdtree.new_kdtree(capacity),
        goal_nodes=np.zeros(capacity, dtype=np.int64),
        goal_dist=np.zeros(capacity),
        trace_samples=np.zeros(capacity, dtype=np.int64),
        trace_cost=np.zeros(capacity),
        near=np.zeros(capacity, dtype=np.int64),
        near_d2=np.zeros(capacity),
        near_free=np.zeros(capacity, dtype=np.int8),
        stack=np.zeros(capacity, dtype=np.int64),
        ints=ints,
        flts=np.array([np.inf]),
    )


# ------------------------------------------------------------------- tree structure
#
# The helpers below take the arrays they touch rather than the Tree: a compiled function
# that reads a field of a tuple argument takes and drops a reference to it (an atomic
# pair) on every call, and helpers that did so on every sample made a sample 11-20 %
# slower than the kernel of positional arrays this replaced. :func:`extend` unpacks the
# Tree (and its index, see :mod:`rpnn.planning._kdtree`) once per batch instead.


@njit(cache=True)
def add_vertex(t, x, y, par, c):
    """Append a vertex at ``(x, y)`` under ``par`` (-1: none) with cost ``c``; its index."""
    v = link_vertex(t.xy, t.parent, t.cost, t.first_child, t.next_sibling, t.ints, x, y, par, c)
    box, node, split, next_point, n_nodes, q_stack, q_bound = t.index
    _kdtree.insert(t.xy, v, box, node, split, next_point, n_nodes, q_stack, q_bound)
    return v


@njit(cache=True)
def link_vertex(xy, parent, cost, first_child, next_sibling, ints, x, y, par, c):
    """Append a vertex to the arrays and to its parent's children (not to the index)."""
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
    return v


@njit(cache=True)
def _unlink_child(parent, first_child, next_sibling, v):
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
def _shift_subtree(cost, first_child, next_sibling, stack, v, delta):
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
def reparent(parent, cost, first_child, next_sibling, stack, u, v, c):
    """Rewire: make ``v`` the parent of ``u`` at cost-to-come ``c`` (below ``u``'s), and
    move ``u``'s subtree's costs by the same amount (the RRT* kernels of both spaces)."""
    _unlink_child(parent, first_child, next_sibling, u)
    parent[u] = v
    next_sibling[u] = first_child[v]
    first_child[v] = u
    delta = c - cost[u]
    cost[u] = c
    _shift_subtree(cost, first_child, next_sibling, stack, u, delta)


# ------------------------------------------------------------------------ near sets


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
def neighbours(t, sx, sy, rule, coeff, step, n):
    """The near set of a new vertex at ``(sx, sy)`` into ``t.near``, ascending by index;
    its size. ``n`` is the vertex count including the new vertex (see :func:`extend`)."""
    box, node, split, next_point, n_nodes, q_stack, q_bound = t.index
    return _neighbours(
        t.xy, t.near, t.near_d2, sx, sy, rule, coeff, step, n,
        box, node, split, next_point, n_nodes, q_stack, q_bound,
    )  # fmt: skip


@njit(cache=True)
def _neighbours(
    xy, near, near_d2, sx, sy, rule, coeff, step, n,
    box, node, split, next_point, n_nodes, q_stack, q_bound,
):  # fmt: skip
    if rule == RULE_KNEAREST:
        kmax = int(np.ceil(coeff * np.log(n)))
        k = _kdtree.k_nearest(
            xy, sx, sy, kmax, step * step, near, near_d2,
            box, node, split, next_point, n_nodes, q_stack, q_bound,
        )  # fmt: skip
    else:
        r = min(coeff * np.sqrt(np.log(n) / n), step)
        k = _kdtree.in_radius(
            xy, sx, sy, r * r, near, box, node, split, next_point, n_nodes, q_stack, q_bound
        )
    _sort_ints(near, k)
    return k


# ------------------------------------------------------------------------- goal set


@njit(cache=True)
def _join_goal(occ, xy, goal_nodes, goal_dist, ints, v, gx, gy, goal_radius):
    """Add vertex ``v`` to the goal set if it lies within ``goal_radius`` and sees the goal."""
    dg = np.hypot(gx - xy[v, 0], gy - xy[v, 1])
    if dg > goal_radius or not segment_is_free(occ, xy[v, 0], xy[v, 1], gx, gy):
        return False
    goal_nodes[ints[N_GOAL]] = v
    goal_dist[ints[N_GOAL]] = dg
    ints[N_GOAL] += 1
    return True


@njit(cache=True)
def update_best(cost, goal_nodes, goal_dist, trace_samples, trace_cost, ints, flts, target):
    """Refresh the best solution after a change; whether the target is reached."""
    if ints[N_GOAL] == 0:
        return False
    best = -1
    best_c = np.inf
    for i in range(ints[N_GOAL]):  # ties go to the vertex that joined first
        c = cost[goal_nodes[i]] + goal_dist[i]
        if c < best_c:
            best_c = c
            best = goal_nodes[i]
    if best_c < flts[BEST_COST] - _EPS:
        flts[BEST_COST] = best_c
        ints[BEST_GOAL] = best
        if ints[FIRST_SOLUTION] < 0:
            ints[FIRST_SOLUTION] = ints[SAMPLES]
        trace_samples[ints[TRACE_LEN]] = ints[SAMPLES]
        trace_cost[ints[TRACE_LEN]] = best_c
        ints[TRACE_LEN] += 1
    return flts[BEST_COST] <= target


# ----------------------------------------------------------------------------- RRT*


@njit(cache=True, nogil=True)
def add_root(t, occ, x, y, gx, gy, goal_radius, target):
    """Insert the start ``(x, y)`` as vertex 0; it is a solution at once if it sees the
    goal ``(gx, gy)`` within ``goal_radius``.

    Returns whether the best cost is already ``<= target``.
    """
    add_vertex(t, x, y, -1, 0.0)
    _join_goal(occ, t.xy, t.goal_nodes, t.goal_dist, t.ints, 0, gx, gy, goal_radius)
    return update_best(
        t.cost, t.goal_nodes, t.goal_dist, t.trace_samples, t.trace_cost, t.ints, t.flts, target
    )


@njit(cache=True, nogil=True)
def extend(t, occ, samples, gx, gy, step, rule, coeff, goal_radius, target):
    """Run one RRT* iteration per sample until the target cost is reached.

    Parameters
    ----------
    t : Tree
        Holds the root (:func:`add_root`); grows in place.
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

    Returns
    -------
    int
        Samples consumed (``< m`` when the target was reached).
    """
    xy, parent, cost = t.xy, t.parent, t.cost
    box, node, split, next_point, n_nodes, q_stack, q_bound = t.index
    first_child, next_sibling, stack = t.first_child, t.next_sibling, t.stack
    goal_nodes, goal_dist, ints, flts = t.goal_nodes, t.goal_dist, t.ints, t.flts
    trace_samples, trace_cost = t.trace_samples, t.trace_cost
    near, near_d2, near_free = t.near, t.near_d2, t.near_free
    m = samples.shape[0]
    for i in range(m):
        ints[SAMPLES] += 1
        sx = samples[i, 0]
        sy = samples[i, 1]
        nn = _kdtree.nearest(xy, sx, sy, box, node, split, next_point, n_nodes, q_stack, q_bound)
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
            xy, near, near_d2, sx, sy, rule, coeff, step, n,
            box, node, split, next_point, n_nodes, q_stack, q_bound,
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
        v = link_vertex(xy, parent, cost, first_child, next_sibling, ints, sx, sy, best_p, best_c)
        _kdtree.insert(xy, v, box, node, split, next_point, n_nodes, q_stack, q_bound)
        # Rewire: route near vertices through v where that is shorter.
        changed = False
        for j in range(k):
            u = near[j]
            if u == best_p:
                continue
            c = best_c + np.hypot(sx - xy[u, 0], sy - xy[u, 1])
            if c < cost[u] - _EPS:
                free = near_free[j] == 1
                if near_free[j] == -1:  # ChooseParent did not need to test it
                    free = segment_is_free(occ, sx, sy, xy[u, 0], xy[u, 1])
                if free:
                    reparent(parent, cost, first_child, next_sibling, stack, u, v, c)
                    changed = True
        if _join_goal(occ, xy, goal_nodes, goal_dist, ints, v, gx, gy, goal_radius):
            changed = True
        if changed and update_best(
            cost, goal_nodes, goal_dist, trace_samples, trace_cost, ints, flts, target
        ):
            return i + 1
    return m

"""A bucket k-d tree over 2-D points that only grow: nearest, k-nearest and radius queries.

The index holds no points: every function takes the caller's point array ``xy`` of shape
``(capacity, 2)`` and indexes rows of it, so the RRT* kernel
(:mod:`rpnn.planning._rrt_kernel`) writes a vertex once and the index reads it in place.
The index's state is the arrays of one :class:`KdTree`, and the functions compile in
numba (``@njit(cache=True)``). Each takes ``xy``, its own arguments, then the KdTree's
arrays in field order: from Python ``nearest(xy, px, py, *index)``; a compiled caller
unpacks the KdTree once and passes the arrays. (A compiled function that reads the fields
of a tuple argument takes and drops a reference to each array on every call, atomic
operations that made a query 9 % slower; the RRT* kernel queries twice per sample.)

A leaf holds up to :data:`LEAF_SIZE` points in a linked list (``next_point``); a leaf that
overflows splits at the median of its points along their wider extent. The leaves stay
small wherever the points are dense, so a query visits ``O(log n)`` nodes plus the leaves
it overlaps, however much a sampler favours one area (a grid of fixed buckets fills up
there). Queries prune by the exact distance to a node's box.

Answers do not depend on the index: the nearest point is the one of smallest ``(squared
distance, index)``, the k nearest are the ``k`` smallest such pairs
(``tests/test_planners.py`` checks all three queries against brute force).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

__all__ = ["LEAF_SIZE", "KdTree", "in_radius", "insert", "k_nearest", "nearest", "new_kdtree"]

#: Points per leaf before it splits.
LEAF_SIZE = 16
# Columns of ``KdTree.node`` (numba compiles module-level ints as constants).
_CHILD = 0  # first of the two children, -1 for a leaf
_AXIS = 1  # split axis of an internal node
_HEAD = 2  # first point of a leaf's list, -1 when empty
_COUNT = 3  # points in a leaf


class KdTree(NamedTuple):
    """The arrays of a bucket k-d tree with room for ``capacity`` points.

    Node 0 is the root, whose box is the whole plane. Build one with :func:`new_kdtree`.

    Attributes
    ----------
    box : ndarray of shape (2 capacity + 1, 4), float64
        Each node's box: lo x, lo y, hi x, hi y.
    node : ndarray of shape (2 capacity + 1, 4), int64
        Each node's first child, split axis, list head and point count (see ``_CHILD`` ...).
    split : ndarray of shape (2 capacity + 1,), float64
        Split coordinate of an internal node: points below it go to the first child.
    next_point : ndarray of shape (capacity,), int64
        The next point in the same leaf, -1 at the end.
    n_nodes : ndarray of shape (1,), int64
        Nodes in use.
    q_stack, q_bound : ndarray of shape (2 capacity + 2,), int64 and float64
        A query's pending nodes and their squared distances to the query point.
    """

    box: np.ndarray
    node: np.ndarray
    split: np.ndarray
    next_point: np.ndarray
    n_nodes: np.ndarray
    q_stack: np.ndarray
    q_bound: np.ndarray


def new_kdtree(capacity: int) -> KdTree:
    """An empty index for up to ``capacity`` points."""
    # every leaf but the root holds a point, so 2 * capacity nodes always suffice
    nodes = 2 * capacity + 1
    box = np.empty((nodes, 4))
    box[0] = (-np.inf, -np.inf, np.inf, np.inf)
    node = np.zeros((nodes, 4), dtype=np.int64)
    node[0] = (-1, 0, -1, 0)
    return KdTree(
        box=box,
        node=node,
        split=np.zeros(nodes),
        next_point=np.full(capacity, -1, dtype=np.int64),
        n_nodes=np.ones(1, dtype=np.int64),
        # a depth-first query holds at most one pending sibling per level, plus one
        q_stack=np.zeros(nodes + 1, dtype=np.int64),
        q_bound=np.zeros(nodes + 1),
    )


@njit(cache=True)
def _split_leaf(xy, u, box, node, split, next_point, n_nodes):
    """Split leaf ``u`` at the median of its points along their wider extent."""
    m = node[u, _COUNT]
    lo_x = lo_y = np.inf
    hi_x = hi_y = -np.inf
    v = node[u, _HEAD]
    while v >= 0:
        lo_x = min(lo_x, xy[v, 0])
        hi_x = max(hi_x, xy[v, 0])
        lo_y = min(lo_y, xy[v, 1])
        hi_y = max(hi_y, xy[v, 1])
        v = next_point[v]
    axis = 0 if hi_x - lo_x >= hi_y - lo_y else 1
    if max(hi_x - lo_x, hi_y - lo_y) <= 0.0:
        return  # coincident points (RRT* never adds them): keep one long leaf
    vals = np.empty(m)
    v = node[u, _HEAD]
    i = 0
    while v >= 0:
        vals[i] = xy[v, axis]
        i += 1
        v = next_point[v]
    vals.sort()
    cut = vals[m // 2]
    if cut == vals[0]:  # many equal to the smallest: cut just above them
        j = 0
        while vals[j] == vals[0]:
            j += 1
        cut = vals[j]
    c = n_nodes[0]
    n_nodes[0] = c + 2
    for k in range(2):
        box[c + k] = box[u]
        node[c + k, _CHILD] = -1
        node[c + k, _HEAD] = -1
        node[c + k, _COUNT] = 0
    box[c, 2 + axis] = cut  # first child: below the cut
    box[c + 1, axis] = cut
    v = node[u, _HEAD]
    while v >= 0:
        after = next_point[v]
        w = c if xy[v, axis] < cut else c + 1
        next_point[v] = node[w, _HEAD]
        node[w, _HEAD] = v
        node[w, _COUNT] += 1
        v = after
    node[u, _CHILD] = c
    node[u, _AXIS] = axis
    node[u, _HEAD] = -1
    split[u] = cut


@njit(cache=True)
def insert(xy, v, box, node, split, next_point, n_nodes, q_stack, q_bound):
    """Index point ``v`` (row ``v`` of ``xy``, written before the call)."""
    u = 0
    while node[u, _CHILD] >= 0:
        c = node[u, _CHILD]
        u = c if xy[v, node[u, _AXIS]] < split[u] else c + 1
    next_point[v] = node[u, _HEAD]
    node[u, _HEAD] = v
    node[u, _COUNT] += 1
    if node[u, _COUNT] > LEAF_SIZE:
        _split_leaf(xy, u, box, node, split, next_point, n_nodes)


@njit(cache=True, inline="always")
def _box_d2(box, u, px, py):
    dx = max(box[u, 0] - px, 0.0, px - box[u, 2])
    dy = max(box[u, 1] - py, 0.0, py - box[u, 3])
    return dx * dx + dy * dy


@njit(cache=True, inline="always")
def _push_children(box, node, split, q_stack, q_bound, u, px, py, top):
    """Push internal node ``u``'s children, the one holding ``(px, py)`` last (popped first)."""
    c = node[u, _CHILD]
    q = px if node[u, _AXIS] == 0 else py
    near_c, far_c = (c, c + 1) if q < split[u] else (c + 1, c)
    q_stack[top] = far_c
    q_bound[top] = _box_d2(box, far_c, px, py)
    q_stack[top + 1] = near_c
    q_bound[top + 1] = _box_d2(box, near_c, px, py)
    return top + 2


@njit(cache=True)
def nearest(xy, px, py, box, node, split, next_point, n_nodes, q_stack, q_bound):
    """The point of smallest (squared distance to ``(px, py)``, index); -1 if none."""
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
        if node[u, _CHILD] >= 0:
            top = _push_children(box, node, split, q_stack, q_bound, u, px, py, top)
            continue
        v = node[u, _HEAD]
        while v >= 0:
            dx = xy[v, 0] - px
            dy = xy[v, 1] - py
            d2 = dx * dx + dy * dy
            if d2 < best_d2 or (d2 == best_d2 and v < best):
                best_d2 = d2
                best = v
            v = next_point[v]
    return best


@njit(cache=True)
def in_radius(xy, px, py, r2, near, box, node, split, next_point, n_nodes, q_stack, q_bound):
    """Every point within squared distance ``r2`` of ``(px, py)`` into ``near``; their count.

    ``near`` (int64, room for every point) receives them in no particular order.
    """
    k = 0
    q_stack[0] = 0
    q_bound[0] = 0.0
    top = 1
    while top > 0:
        top -= 1
        u = q_stack[top]
        if q_bound[top] > r2:
            continue
        if node[u, _CHILD] >= 0:
            top = _push_children(box, node, split, q_stack, q_bound, u, px, py, top)
            continue
        v = node[u, _HEAD]
        while v >= 0:
            dx = xy[v, 0] - px
            dy = xy[v, 1] - py
            if dx * dx + dy * dy <= r2:
                near[k] = v
                k += 1
            v = next_point[v]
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
def k_nearest(
    xy, px, py, kmax, r2, near, near_d2, box, node, split, next_point, n_nodes, q_stack, q_bound
):
    """The ``kmax`` points of smallest (squared distance, index) within ``r2``; their count.

    ``near`` (int64) and ``near_d2`` (float64), each with room for ``kmax``, receive them
    in heap order (the farthest first), with their squared distances.
    """
    k = 0
    q_stack[0] = 0
    q_bound[0] = 0.0
    top = 1
    while top > 0:
        top -= 1
        u = q_stack[top]
        if q_bound[top] > (near_d2[0] if k == kmax else r2):
            continue
        if node[u, _CHILD] >= 0:
            top = _push_children(box, node, split, q_stack, q_bound, u, px, py, top)
            continue
        v = node[u, _HEAD]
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
            v = next_point[v]
    return k

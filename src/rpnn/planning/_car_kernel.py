"""The compiled RRT* kernel in SE(2): car poses joined by Dubins or Reeds–Shepp curves.

The same algorithm as :mod:`rpnn.planning._rrt_kernel` (ChooseParent, Rewire, the goal
set, the trace) on the same :class:`~rpnn.planning._rrt_kernel.Tree` and bucket k-d tree,
with the heading of each vertex in one more array and three changes, each forced by the
state space:

* **Distances are steering lengths** (:func:`rpnn.geometry.steering.distance`), not
  Euclidean ones, and for Dubins they are not symmetric: ChooseParent ranks near vertices
  ``u`` by ``cost[u] + d(u -> new)``, Rewire by ``cost[new] + d(new -> u)``.
* **Neighbours are exact under the steering metric.** The k-d tree indexes positions, and
  the Euclidean distance is a lower bound of every steering length (so are the turn,
  ``R |dtheta|``, and the sideways offsets, :func:`_lower_bound`), so a subtree or a vertex
  whose bound exceeds the k-th smallest steering length found so far cannot be nearer.
  :func:`k_nearest` walks the tree best-first by those bounds; the answer does not depend
  on the index (ties go to the lower vertex index), which the plain reference
  (``tests/reference/car_rrt_slow.py``) checks by brute force.
* **A motion is a curve**, checked at arc-length spacing ``ds`` (the footprint's
  :meth:`~rpnn.maps.poses.Footprint.check_step`) with the per-heading C-space lookup of
  :mod:`rpnn.planning.cspace` (exact where a bin is ambiguous). ChooseParent tests the
  candidates in increasing cost and stops at the first free one (the cheapest free
  parent), since each test walks a curve.

Steering "by at most ``step``" cuts the curve from the nearest vertex to the sample at arc
length ``step``; every sub-path of a shortest path is a shortest path, so the new vertex's
parent edge is again a steering curve.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from rpnn.geometry import steering as st
from rpnn.planning import _kdtree
from rpnn.planning._grid import _pop as heap_pop
from rpnn.planning._grid import _push as heap_push

# the k-d tree's traversal pieces: the steering-metric query walks the same tree
from rpnn.planning._kdtree import (
    _CHILD,
    _HEAD,
    _after,
    _box_d2,
    _heap_push,
    _heap_replace_top,
)
from rpnn.planning._rrt_kernel import (
    N_GOAL,
    N_VERTICES,
    SAMPLES,
    link_vertex,
    reparent,
    update_best,
)
from rpnn.planning.cspace import pose_is_free

__all__ = ["add_root", "extend", "k_nearest", "motion_is_free", "near_set", "nearest"]

_EPS = 1e-12
_SLACK = 1e-12  # relative: a bound is never trusted to the last bit


@njit(cache=True)
def motion_is_free(occ, fp, state, x0, y0, t0, types, lengths, radius, ds):
    """Whether the footprint stays free along a steering curve (its start not tested).

    The curve is checked at ``ceil(total / ds)`` evenly spaced arc lengths after its start,
    its end included (:func:`rpnn.geometry.steering.interpolate`'s spacing).
    """
    total = 0.0
    for i in range(st.MAX_SEGMENTS):
        total += abs(lengths[i])
    n = max(int(np.ceil(total / ds)), 1)
    for i in range(1, n + 1):
        x, y, t = st.pose_at(x0, y0, t0, types, lengths, radius, total * i / n)
        if not pose_is_free(occ, fp, state, x, y, t):
            return False
    return True


@njit(cache=True, inline="always")
def _side_bound(offset, radius):
    """The shortest curve with curvature at most ``1 / radius`` (forwards, backwards or
    both) that ends ``offset`` sideways of its start's heading line: its heading turns at
    most ``t / radius`` by arc length ``t``, so by length ``s`` it is at most
    ``radius (1 - cos(s / radius))`` sideways while ``s <= pi radius / 2``, and gains at
    most ``1`` per unit of length after that."""
    if offset <= radius:
        return radius * np.arccos(1.0 - offset / radius)
    return 0.5 * np.pi * radius + (offset - radius)


@njit(cache=True, inline="always")
def _lower_bound(xy, theta, v, px, py, pt, radius):
    """A lower bound of every steering length from vertex ``v`` to ``(px, py, pt)``, for
    Dubins and Reeds–Shepp alike: the largest of the straight distance, the turn
    ``radius |dtheta|`` and the sideways offset of each end from the other's heading line
    (:func:`_side_bound`)."""
    dx = px - xy[v, 0]
    dy = py - xy[v, 1]
    lb = max(np.hypot(dx, dy), radius * abs((pt - theta[v] + np.pi) % (2.0 * np.pi) - np.pi))
    lb = max(lb, _side_bound(abs(np.cos(theta[v]) * dy - np.sin(theta[v]) * dx), radius))
    lb = max(lb, _side_bound(abs(np.cos(pt) * dy - np.sin(pt) * dx), radius))
    return lb * (1.0 - _SLACK) - _SLACK


@njit(cache=True)
def k_nearest(xy, theta, kind, radius, px, py, pt, kmax, max_d, near, near_d, hkey, hid,
              box, node, split, next_point, n_nodes, q_stack, q_bound):  # fmt: skip
    """The ``kmax`` vertices of smallest ``(d(v -> query), index)`` with ``d <= max_d``
    under the steering metric ``d``; their count.

    A best-first walk of the k-d tree: k-d nodes (keyed by the Euclidean distance to their
    box) and vertices (keyed by :func:`_lower_bound`) leave one min-heap in increasing key,
    and a vertex gets its steering length when it leaves; the walk ends once the smallest
    key exceeds the ``kmax``-th smallest length found (or ``max_d``), so only vertices
    whose lower bound is below the answer are ever steered to (and only the words shorter
    than the current threshold are solved: :func:`rpnn.geometry.steering.distance_within`).
    ``near`` (int64) and ``near_d`` (float64) receive them in heap order (the largest
    first); ``hkey``,
    ``hid`` (room for ``3 capacity + 2``) are the walk's heap, node ``u`` stored as
    ``-u - 1``.
    """
    k = 0
    n = heap_push(hkey, hid, 0, 0.0, -1)
    while n > 0:
        key, item, n = heap_pop(hkey, hid, n)
        lim = near_d[0] if k == kmax else max_d
        if key > lim:
            break
        if item >= 0:
            d = st.distance_within(kind, xy[item, 0], xy[item, 1], theta[item], px, py, pt,
                                   radius, lim)  # fmt: skip
            if d <= max_d:
                if k < kmax:
                    _heap_push(near, near_d, k, item, d)
                    k += 1
                elif _after(near_d[0], near[0], d, item):
                    _heap_replace_top(near, near_d, k, item, d)
            continue
        u = -item - 1
        c = node[u, _CHILD]
        if c >= 0:
            for w in (c, c + 1):
                bound = np.sqrt(_box_d2(box, w, px, py)) * (1.0 - _SLACK) - _SLACK
                if bound <= lim:
                    n = heap_push(hkey, hid, n, bound, -w - 1)
            continue
        v = node[u, _HEAD]
        while v >= 0:
            bound = _lower_bound(xy, theta, v, px, py, pt, radius)
            if bound <= lim:
                n = heap_push(hkey, hid, n, bound, v)
            v = next_point[v]
    return k


@njit(cache=True)
def nearest(xy, theta, kind, radius, sx, sy, st_, near, near_d, hkey, hid, box, node, split,
            next_point, n_nodes, q_stack, q_bound):  # fmt: skip
    """The vertex of smallest steering length ``d(v -> sample)`` (ties: lowest index) and
    that length."""
    k_nearest(xy, theta, kind, radius, sx, sy, st_, 1, np.inf, near, near_d, hkey, hid,
              box, node, split, next_point, n_nodes, q_stack, q_bound)  # fmt: skip
    return near[0], near_d[0]


@njit(cache=True)
def near_set(xy, theta, kind, radius, nx, ny, nt, kmax, max_d, near, near_d, hkey, hid,
             box, node, split, next_point, n_nodes, q_stack, q_bound):  # fmt: skip
    """:func:`k_nearest` to the new pose, ascending by vertex index (the order the near set
    is processed in, so the tree does not depend on the index); its size."""
    k = k_nearest(xy, theta, kind, radius, nx, ny, nt, kmax, max_d, near, near_d, hkey, hid,
                  box, node, split, next_point, n_nodes, q_stack, q_bound)  # fmt: skip
    order = np.argsort(near[:k])
    near[:k] = near[:k][order].copy()
    near_d[:k] = near_d[:k][order].copy()
    return k


@njit(cache=True)
def _join_goal(occ, fp, state, xy, theta, goal_nodes, goal_dist, ints, v, goal, kind, radius,
               goal_radius, ds, types, lengths):  # fmt: skip
    """Add ``v`` to the goal set if its steering curve to the goal pose is at most
    ``goal_radius`` long and free."""
    d = st.shortest(kind, xy[v, 0], xy[v, 1], theta[v], goal[0], goal[1], goal[2], radius,
                    types, lengths)  # fmt: skip
    if d > goal_radius:
        return False
    if not motion_is_free(occ, fp, state, xy[v, 0], xy[v, 1], theta[v], types, lengths,
                          radius, ds):  # fmt: skip
        return False
    goal_nodes[ints[N_GOAL]] = v
    goal_dist[ints[N_GOAL]] = d
    ints[N_GOAL] += 1
    return True


@njit(cache=True, nogil=True)
def add_root(t, theta, occ, fp, state, start, goal, kind, radius, goal_radius, ds, target):
    """Insert the start pose as vertex 0 (joined to the goal set when it reaches the goal).

    Returns whether the best cost is already ``<= target``.
    """
    v = link_vertex(t.xy, t.parent, t.cost, t.first_child, t.next_sibling, t.ints,
                    start[0], start[1], -1, 0.0)  # fmt: skip
    theta[v] = start[2]
    box, node, split, next_point, n_nodes, q_stack, q_bound = t.index
    _kdtree.insert(t.xy, v, box, node, split, next_point, n_nodes, q_stack, q_bound)
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    _join_goal(occ, fp, state, t.xy, theta, t.goal_nodes, t.goal_dist, t.ints, 0, goal, kind,
               radius, goal_radius, ds, types, lengths)  # fmt: skip
    return update_best(
        t.cost, t.goal_nodes, t.goal_dist, t.trace_samples, t.trace_cost, t.ints, t.flts, target
    )


@njit(cache=True, nogil=True)
def extend(t, theta, sd, hkey, hid, occ, fp, state, samples, goal, kind, radius, step, coeff,
           goal_radius, ds, target):  # fmt: skip
    """Run one RRT* iteration per sample pose until the target cost is reached.

    Parameters
    ----------
    t : Tree
        Holds the root (:func:`add_root`); grows in place.
    theta : ndarray of shape (capacity,), float64
        The vertices' headings.
    sd : ndarray of shape (capacity + 1,), float64
        Scratch: the steering lengths of a neighbour query.
    hkey, hid : ndarray of shape (3 capacity + 2,), float64 and int64
        Scratch: the heap of a neighbour query (:func:`k_nearest`).
    occ : ndarray of shape (H, W), bool
    fp : ndarray of shape (4,), float64
        :meth:`rpnn.maps.poses.Footprint.kernel_params`.
    state : ndarray of shape (bins, H, W), int8
        The C-space lookup of :func:`rpnn.planning.cspace.build_cspace`.
    samples : ndarray of shape (m, 3), float64
        Sample poses ``(x, y, theta)``, processed in order.
    goal : ndarray of shape (3,), float64
    kind : int
        :data:`rpnn.geometry.steering.DUBINS` or ``REEDS_SHEPP``.
    radius : float
        Turning radius.
    step : float
        Longest steering curve added at once, also the largest ``d(u -> new)`` of a near
        vertex.
    coeff : float
        ``k_rrt``: the near set holds the ``ceil(coeff log n)`` nearest.
    goal_radius : float
        Vertices whose free steering curve to the goal is at most this long reach it.
    ds : float
        Arc length between two collision checks of a curve.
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
    near, near_d = t.near, sd
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    m = samples.shape[0]
    for i in range(m):
        ints[SAMPLES] += 1
        sx, sy, stt = samples[i, 0], samples[i, 1], samples[i, 2]
        nn, d = nearest(xy, theta, kind, radius, sx, sy, stt, near, near_d, hkey, hid,
                        box, node, split, next_point, n_nodes, q_stack, q_bound)  # fmt: skip
        if d <= _EPS:
            continue
        if d > step:
            st.shortest(kind, xy[nn, 0], xy[nn, 1], theta[nn], sx, sy, stt, radius, types,
                        lengths)  # fmt: skip
            sx, sy, stt = st.pose_at(xy[nn, 0], xy[nn, 1], theta[nn], types, lengths, radius,
                                     step)  # fmt: skip
        if not pose_is_free(occ, fp, state, sx, sy, stt):
            continue
        n_all = ints[N_VERTICES] + 1.0
        kmax = int(np.ceil(coeff * np.log(n_all)))
        k = near_set(xy, theta, kind, radius, sx, sy, stt, kmax, step, near, near_d, hkey, hid,
                     box, node, split, next_point, n_nodes, q_stack, q_bound)  # fmt: skip
        best_p, best_c = _choose_parent(occ, fp, state, xy, theta, cost, near, near_d, k, nn,
                                        sx, sy, stt, kind, radius, ds, types, lengths)  # fmt: skip
        if best_p < 0:
            continue
        v = link_vertex(xy, parent, cost, first_child, next_sibling, ints, sx, sy, best_p,
                        best_c)  # fmt: skip
        theta[v] = stt
        _kdtree.insert(xy, v, box, node, split, next_point, n_nodes, q_stack, q_bound)
        changed = False
        for j in range(k):
            u = near[j]
            if u == best_p:
                continue
            c = best_c + st.distance(kind, sx, sy, stt, xy[u, 0], xy[u, 1], theta[u], radius)
            if c >= cost[u] - _EPS:
                continue
            st.shortest(kind, sx, sy, stt, xy[u, 0], xy[u, 1], theta[u], radius, types, lengths)
            if motion_is_free(occ, fp, state, sx, sy, stt, types, lengths, radius, ds):
                reparent(parent, cost, first_child, next_sibling, stack, u, v, c)
                changed = True
        if _join_goal(occ, fp, state, xy, theta, goal_nodes, goal_dist, ints, v, goal, kind,
                      radius, goal_radius, ds, types, lengths):  # fmt: skip
            changed = True
        if changed and update_best(
            cost, goal_nodes, goal_dist, trace_samples, trace_cost, ints, flts, target
        ):
            return i + 1
    return m


@njit(cache=True)
def _choose_parent(occ, fp, state, xy, theta, cost, near_idx, sd, k, nn, sx, sy, stt, kind,
                   radius, ds, types, lengths):  # fmt: skip
    """The cheapest near vertex (the nearest one included) whose curve to the new pose is
    free, and the new pose's cost through it; ``(-1, inf)`` when none is free."""
    n = k
    has_nn = False
    for j in range(k):
        if near_idx[j] == nn:
            has_nn = True
    if not has_nn:  # the nearest vertex lies beyond step (its curve was cut at step)
        near_idx[n] = nn
        sd[n] = st.distance(kind, xy[nn, 0], xy[nn, 1], theta[nn], sx, sy, stt, radius)
        n += 1
    via = np.empty(n)
    for j in range(n):
        via[j] = cost[near_idx[j]] + sd[j]
    idx = np.argsort(via, kind="mergesort")  # near_idx is ascending: ties keep index order
    for j in range(n):
        u = near_idx[idx[j]]
        st.shortest(kind, xy[u, 0], xy[u, 1], theta[u], sx, sy, stt, radius, types, lengths)
        if motion_is_free(occ, fp, state, xy[u, 0], xy[u, 1], theta[u], types, lengths,
                          radius, ds):  # fmt: skip
            return u, via[idx[j]]
    return -1, np.inf

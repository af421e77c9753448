"""Plain reference of the SE(2) RRT* kernel (``rpnn.planning._car_kernel``).

The same iteration, written the obvious way: brute-force nearest vertex and near set over
every vertex (no k-d tree, no Euclidean pruning), Python lists, costs of a rewired subtree
recomputed by walking it, every pose of a curve tested with the exact footprint check.
Given the same samples it must build the same tree as the kernel. Steering lengths and
curve poses come from :mod:`rpnn.geometry.steering` (checked on its own against OMPL and
``steering_slow``), so both sides see the same floating-point distances.
"""

from __future__ import annotations

import math

import numpy as np

from rpnn.geometry import steering as st
from rpnn.geometry.footprint import pose_is_free_exact

_EPS = 1e-12


def _curve(kind, a, b, radius):
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    total = st.shortest(kind, *a, *b, radius, types, lengths)
    return types, lengths, total


def motion_free(occ, fp, kind, a, b, radius, ds) -> bool:
    """Every pose after ``a`` at the kernel's arc lengths ``total * i / n`` is free."""
    types, lengths, total = _curve(kind, a, b, radius)
    n = max(math.ceil(total / ds), 1)
    for i in range(1, n + 1):
        q = st.pose_at(*a, types, lengths, radius, total * i / n)
        if not pose_is_free_exact(occ, fp, *q):
            return False
    return True


def car_rrt_star(occ, fp, start, goal, samples, *, kind, radius, step, coeff, goal_radius, ds):
    """Run the iterations on ``samples`` (m, 3); the tree as plain arrays.

    Returns
    -------
    dict
        ``poses`` (V, 3), ``parent`` (V,), ``cost`` (V,), ``best_cost``, ``best_goal``.
    """
    poses = [tuple(float(v) for v in start)]
    parent, cost = [-1], [0.0]
    goal_set: list[tuple[int, float]] = []
    best = [math.inf, -1]

    def dist(a, b):
        return st.distance(kind, *a, *b, radius)

    def join_goal(v):
        d = dist(poses[v], goal)
        if d <= goal_radius and motion_free(occ, fp, kind, poses[v], goal, radius, ds):
            goal_set.append((v, d))

    def refresh():
        c_best, g_best = math.inf, -1
        for g, d in goal_set:
            if cost[g] + d < c_best:
                c_best, g_best = cost[g] + d, g
        if c_best < best[0] - _EPS:
            best[:] = [c_best, g_best]

    def subtree(u):
        out, todo = [], [u]
        while todo:
            w = todo.pop()
            kids = [i for i, p in enumerate(parent) if p == w]
            out += kids
            todo += kids
        return out

    join_goal(0)
    refresh()
    for s in samples:
        s = tuple(float(v) for v in s)
        ds_all = [(dist(p, s), i) for i, p in enumerate(poses)]
        d, nn = min(ds_all)
        if d <= _EPS:
            continue
        new = s
        if d > step:
            types, lengths, _ = _curve(kind, poses[nn], s, radius)
            new = tuple(st.pose_at(*poses[nn], types, lengths, radius, step))
        if not pose_is_free_exact(occ, fp, *new):
            continue
        kmax = math.ceil(coeff * math.log(len(poses) + 1.0))
        cands = sorted((dist(p, new), i) for i, p in enumerate(poses) if dist(p, new) <= step)
        near = sorted(i for _, i in cands[:kmax])
        order = near + ([] if nn in near else [nn])
        via = [cost[u] + dist(poses[u], new) for u in order]
        best_p, best_c = -1, math.inf
        for j in sorted(range(len(order)), key=lambda j: via[j]):  # stable: ties keep order
            if motion_free(occ, fp, kind, poses[order[j]], new, radius, ds):
                best_p, best_c = order[j], via[j]
                break
        if best_p < 0:
            continue
        v = len(poses)
        poses.append(new)
        parent.append(best_p)
        cost.append(best_c)
        for u in near:
            if u == best_p:
                continue
            c = best_c + dist(new, poses[u])
            if c < cost[u] - _EPS and motion_free(occ, fp, kind, new, poses[u], radius, ds):
                delta = c - cost[u]
                parent[u] = v
                cost[u] = c
                for w in subtree(u):
                    cost[w] += delta
        join_goal(v)
        refresh()
    return {
        "poses": np.array(poses),
        "parent": np.array(parent),
        "cost": np.array(cost),
        "best_cost": best[0],
        "best_goal": best[1],
    }

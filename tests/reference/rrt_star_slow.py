"""A plain, slow RRT* that reproduces :func:`rpnn.planning._rrt_kernel.extend` sample for sample.

Written independently of the compiled kernel and of :mod:`rpnn.geometry`: vertices are
Python lists, nearest and near neighbours are found by brute force over every vertex, and
every collision test is the exact rational rule of :mod:`.visgraph_slow`. Given the same
parameters and the same sequence of samples it must build the same tree (same parents,
same costs up to rounding), the same goal set, the same best cost and stop after the same
number of samples. Use it on small maps and a few hundred samples.

One RRT* iteration, per sample ``q`` (every sample counts, whatever happens to it):

1. ``nearest``: the vertex closest to ``q``. If ``q`` is within ``EPS`` of it, skip.
2. ``steer``: move from ``nearest`` towards ``q`` by at most ``step``; call the result
   ``s`` and the length ``d`` (``d = step`` exactly when steering shortened the motion).
3. Is the segment ``nearest -> s`` free?
4. ``near``, with ``n = vertices + 1``: under the radius rule the vertices within
   ``r = min(coeff sqrt(log n / n), step)`` of ``s``; under the k-nearest rule the
   ``k = ceil(coeff log n)`` vertices of smallest (squared distance, index) among those
   within ``step`` (squared distances against ``r * r``, ``step * step``). Either set is
   processed in increasing vertex index.
5. ChooseParent: start from ``nearest`` at ``cost(nearest) + d`` if its segment is free,
   else from no parent at infinite cost; a near vertex ``u`` (other than ``nearest``)
   replaces the current choice when ``cost(u) + |u s|`` is lower by more than ``EPS`` and
   ``u -> s`` is free. Without a parent, skip.
6. Add ``s`` as a new vertex under that parent.
7. Rewire: every near vertex ``u`` other than the parent moves under ``s`` when
   ``cost(s) + |s u|`` is lower than its (current) cost by more than ``EPS`` and the
   segment is free; the cost change is added to every descendant of ``u``.
8. Goal set: ``s`` joins it when it is within ``goal_radius`` of the goal and sees it.
9. After a rewire or a new goal vertex, the best cost is ``min cost(v) + |v goal|`` over the
   goal set (first minimum in the order vertices joined it). It is recorded (and the best
   vertex changes) only when it improves on the previous best by more than ``EPS``. Once
   the best cost is ``<= target`` the run stops (checked only after such a change).

Ties. The kernel's answers do not depend on its spatial index: the nearest vertex is the
one of smallest (squared distance, index), so an exact tie goes to the oldest vertex, and
the k nearest are the ``k`` smallest such pairs. The reference finds the same by brute
force over every vertex.

Floating point operations (steer, ``hypot``, the radius) are written exactly as in the
kernel so that every comparison sees the same numbers.
"""

from __future__ import annotations

import math

import numpy as np

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference.visgraph_slow import ExactRule
except ImportError:  # pragma: no cover - imported as tests.reference
    from tests.reference.visgraph_slow import ExactRule

#: The kernel's tolerance for "strictly better" and for "sample at a vertex".
EPS = 1e-12


def _dist(ax: float, ay: float, bx: float, by: float) -> float:
    """``hypot`` as the kernel computes it (C ``hypot``; ``math.hypot`` may round differently)."""
    return float(np.hypot(ax - bx, ay - by))


def run_reference(
    occ,
    start,
    goal,
    samples,
    step: float,
    coeff: float,
    goal_radius: float,
    target: float,
    rule: ExactRule | None = None,
    *,
    neighbours: str = "radius",
) -> dict:
    """Run RRT* from ``start`` on ``samples`` in order.

    Parameters
    ----------
    occ : array_like of shape (H, W), bool
        ``True`` = obstacle.
    start, goal : array_like of shape (2,), float
        Root of the tree and goal point ``(x, y)``.
    samples : array_like of shape (m, 2), float
        Points to process in order.
    step, coeff, goal_radius : float
        Steer length, the neighbour rule's constant (``gamma`` or ``k_rrt``) and goal region
        radius.
    target : float
        Stop once the best cost is ``<= target`` (``-inf`` never stops early).
    rule : ExactRule, optional
        A prebuilt collision rule for ``occ``.
    neighbours : {"radius", "k-nearest"}
        The neighbour rule.

    Returns
    -------
    dict
        ``xy`` (ndarray (n, 2)), ``parent`` (ndarray (n,), int, root ``-1``), ``cost``
        (ndarray (n,)), ``best_cost`` (float, ``inf`` without a solution), ``best_node``
        (int, ``-1`` without one), ``consumed`` (samples processed), ``first_solution_sample``
        (1-based index of the sample that produced the first solution, ``-1`` none),
        ``goal_nodes`` (list, in joining order), ``trace_samples`` / ``trace_cost`` (lists:
        sample index and best cost at each improvement), ``stats`` (counts of samples at a
        vertex, steered, blocked (no near vertex sees them), added although the nearest
        vertex does not see them, of new vertices whose parent is not the nearest, of rewires,
        of exact ties for the nearest, and of k-nearest sets cut at ``k`` / at ``step``).
    """
    rule = rule if rule is not None else ExactRule(occ)
    samples = np.asarray(samples, dtype=np.float64)
    gx, gy = float(goal[0]), float(goal[1])

    xs = [float(start[0])]
    ys = [float(start[1])]
    parent = [-1]
    cost = [0.0]
    children: list[list[int]] = [[]]
    goal_nodes: list[int] = []
    goal_dist: list[float] = []
    best_cost = math.inf
    best_node = -1
    first_solution = -1
    trace_samples: list[int] = []
    trace_cost: list[float] = []
    # What happened, to show that a sample sequence exercises every branch.
    stats = dict.fromkeys(
        ("at_vertex", "steered", "blocked", "hidden_nearest", "other_parent", "rewired",
         "nearest_ties", "k_bound", "step_bound"), 0,
    )  # fmt: skip

    def d2(v: int, px: float, py: float) -> float:
        dx = xs[v] - px
        dy = ys[v] - py
        return dx * dx + dy * dy

    def nearest(px: float, py: float) -> int:
        keys = [(d2(v, px, py), v) for v in range(len(xs))]
        best = min(keys)
        if sum(k[0] == best[0] for k in keys) > 1:
            stats["nearest_ties"] += 1
        return best[1]

    def near(px: float, py: float, n: float) -> list[int]:
        if neighbours == "k-nearest":
            k = int(np.ceil(coeff * np.log(n)))
            r2 = step * step
            within = sorted((d2(v, px, py), v) for v in range(len(xs)) if d2(v, px, py) <= r2)
            stats["k_bound" if len(within) > k else "step_bound"] += 1
            return sorted(v for _, v in within[:k])
        r = min(coeff * math.sqrt(math.log(n) / n), step)
        r2 = r * r
        return [v for v in range(len(xs)) if d2(v, px, py) <= r2]

    def free(ax: float, ay: float, bx: float, by: float) -> bool:
        return rule.segment_is_free(ax, ay, bx, by)

    def descendants(u: int) -> list[int]:
        out = []
        todo = list(children[u])
        while todo:
            w = todo.pop()
            out.append(w)
            todo.extend(children[w])
        return out

    consumed = 0
    # The root joins the goal set like any other vertex (the kernel's ``add_root``).
    d0 = float(np.hypot(gx - xs[0], gy - ys[0]))
    if d0 <= goal_radius and free(xs[0], ys[0], gx, gy):
        goal_nodes.append(0)
        goal_dist.append(d0)
        best_cost, best_node, first_solution = d0, 0, 0
        trace_samples.append(0)
        trace_cost.append(d0)
        if best_cost <= target:
            samples = samples[:0]
    for i in range(len(samples)):
        consumed = i + 1
        qx, qy = float(samples[i, 0]), float(samples[i, 1])

        # 1-3: nearest, steer, motion check.
        nn = nearest(qx, qy)
        dx = qx - xs[nn]
        dy = qy - ys[nn]
        d = float(np.hypot(dx, dy))
        if d <= EPS:
            stats["at_vertex"] += 1
            continue
        sx, sy = qx, qy
        if d > step:
            sx = xs[nn] + dx * (step / d)
            sy = ys[nn] + dy * (step / d)
            d = step
            stats["steered"] += 1
        nn_free = free(xs[nn], ys[nn], sx, sy)

        # 4: near set.
        near_set = near(sx, sy, len(xs) + 1.0)

        # 5: ChooseParent.
        best_p, best_c = (nn, cost[nn] + d) if nn_free else (-1, math.inf)
        for u in near_set:
            if u == nn:
                continue
            c = cost[u] + _dist(sx, sy, xs[u], ys[u])
            if c < best_c - EPS and free(xs[u], ys[u], sx, sy):
                best_p, best_c = u, c
        if best_p < 0:
            stats["blocked"] += 1
            continue
        stats["other_parent"] += best_p != nn
        stats["hidden_nearest"] += not nn_free

        # 6: the new vertex.
        v = len(xs)
        xs.append(sx)
        ys.append(sy)
        parent.append(best_p)
        cost.append(best_c)
        children.append([])
        children[best_p].append(v)

        # 7: Rewire.
        changed = False
        for u in near_set:
            if u == best_p:
                continue
            c = best_c + _dist(sx, sy, xs[u], ys[u])
            if c < cost[u] - EPS and free(sx, sy, xs[u], ys[u]):
                children[parent[u]].remove(u)
                parent[u] = v
                children[v].append(u)
                delta = c - cost[u]
                cost[u] = c
                for w in descendants(u):
                    cost[w] += delta
                changed = True
                stats["rewired"] += 1

        # 8: goal set.
        dg = _dist(gx, gy, sx, sy)
        if dg <= goal_radius and free(sx, sy, gx, gy):
            goal_nodes.append(v)
            goal_dist.append(dg)
            changed = True

        # 9: best solution and stop.
        if changed and goal_nodes:
            g, c = -1, math.inf
            for node, dist in zip(goal_nodes, goal_dist, strict=True):
                if cost[node] + dist < c:
                    g, c = node, cost[node] + dist
            if c < best_cost - EPS:
                best_cost, best_node = c, g
                if first_solution < 0:
                    first_solution = i + 1
                trace_samples.append(i + 1)
                trace_cost.append(c)
            if best_cost <= target:
                break

    return {
        "xy": np.column_stack([xs, ys]),
        "parent": np.array(parent, dtype=np.int64),
        "cost": np.array(cost),
        "best_cost": best_cost,
        "best_node": best_node,
        "consumed": consumed,
        "first_solution_sample": first_solution,
        "goal_nodes": goal_nodes,
        "trace_samples": trace_samples,
        "trace_cost": trace_cost,
        "stats": stats,
    }


def path_to(result: dict, node: int, goal) -> np.ndarray:
    """Vertices from the root to ``node`` of a :func:`run_reference` tree, then ``goal``."""
    order = [node]
    while result["parent"][order[-1]] >= 0:
        order.append(int(result["parent"][order[-1]]))
    path = result["xy"][order[::-1]]
    goal = np.asarray(goal, dtype=np.float64)
    if np.array_equal(path[-1], goal):  # a vertex on the goal: do not repeat it
        return path
    return np.vstack([path, goal[None]])

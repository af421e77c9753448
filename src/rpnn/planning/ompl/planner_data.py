"""Reading paths and trees out of OMPL's objects into arrays."""

from __future__ import annotations

import numpy as np

from rpnn.planning.ompl.bindings import bindings

__all__ = ["best_goal_path", "bit_tree", "states_xy", "tree_edges"]


def states_xy(path) -> np.ndarray:
    """The states of an ``og.PathGeometric``: ndarray of shape (N, 2)."""
    n = path.getStateCount()
    out = np.empty((n, 2))
    for i in range(n):
        s = path.getState(i)
        out[i, 0], out[i, 1] = s[0], s[1]
    return out


def best_goal_path(planner, si, goal: np.ndarray) -> np.ndarray | None:
    """Root-to-goal-vertex path of RRT*'s best goal vertex, plus the exact goal.

    Parameters
    ----------
    planner : og.RRTstar or og.InformedRRTstar
    si : ob.SpaceInformation
    goal : ndarray of shape (2,), float64

    Returns
    -------
    ndarray of shape (N, 2), float64, or None
        ``None`` while the planner holds no goal vertex. The goal is not repeated when
        the goal vertex sits on it.
    """
    ob, _, _ = bindings()
    pd = ob.PlannerData(si)
    planner.getPlannerData(pd)
    if pd.numGoalVertices() == 0:
        return None
    i = pd.getGoalIndex(0)
    pts = []
    while True:
        s = pd.getVertex(i).getState()
        pts.append((s[0], s[1]))
        parents = pd.getIncomingEdges(i)
        if not parents:
            break
        i = parents[0]
    pts.reverse()
    path = np.asarray(pts, dtype=np.float64)
    if np.array_equal(path[-1], goal):
        return path
    return np.concatenate([path, goal[None]])


def bit_tree(parents: dict) -> tuple[np.ndarray, int]:
    """BIT*'s tree from its free motions: edges (E, 2, 2) and the vertex count ``E + 1``.

    BIT* checks a motion only when adding it would improve the target's cost-to-come
    (the heuristic edge cost is the true one for path length), so every free motion
    ``s1 -> s2`` becomes ``s2``'s parent edge; the last one recorded is the parent.
    Vertices BIT* prunes later are still counted.

    Parameters
    ----------
    parents : dict
        ``(x2, y2) -> (x1, y1)`` for every free motion, as the motion validator records
        them.
    """
    if not parents:
        return np.zeros((0, 2, 2)), 1
    child = np.asarray(list(parents.keys()), dtype=np.float64)
    parent = np.asarray(list(parents.values()), dtype=np.float64)
    return np.stack([parent, child], axis=1), len(parents) + 1


def tree_edges(pd) -> np.ndarray:
    """Tree edges ``[[x0, y0], [x1, y1]]`` of an ``ob.PlannerData``: ndarray (E, 2, 2)."""
    n = pd.numVertices()
    xy = np.empty((n, 2))
    for i in range(n):
        s = pd.getVertex(i).getState()
        xy[i, 0], xy[i, 1] = s[0], s[1]
    edges = [(i, j) for i in range(n) for j in pd.getEdges(i)]
    if not edges:
        return np.zeros((0, 2, 2))
    ij = np.asarray(edges, dtype=np.int64)
    return np.stack([xy[ij[:, 0]], xy[ij[:, 1]]], axis=1)

"""Reading paths and trees out of OMPL's objects into arrays."""

from __future__ import annotations

import numpy as np

from rpnn.planning.ompl.bindings import bindings

__all__ = ["best_goal_path", "bit_tree", "read_xy", "states_xy", "tree_edges"]


def read_xy(s) -> tuple[float, float]:
    """A ``RealVectorStateSpace(2)`` state as ``(x, y)`` (the default ``read`` below; the
    car adapter reads SE(2) states as ``(x, y, theta)``)."""
    return s[0], s[1]


def _rows(rows: list) -> np.ndarray:
    """Equal-length coordinate tuples as ndarray (N, D) (``(0, 2)`` when there are none)."""
    return np.asarray(rows, dtype=np.float64) if rows else np.zeros((0, 2))


def states_xy(path, read=read_xy) -> np.ndarray:
    """The states of an ``og.PathGeometric``: ndarray of shape (N, 2) (N, len(read(s)))."""
    return _rows([read(path.getState(i)) for i in range(path.getStateCount())])


def best_goal_path(planner, si, goal: np.ndarray, read=read_xy) -> np.ndarray | None:
    """Root-to-goal-vertex path of RRT*'s best goal vertex, plus the exact goal.

    Parameters
    ----------
    planner : og.RRTstar or og.InformedRRTstar
    si : ob.SpaceInformation
    goal : ndarray of shape (2,), float64
        (Of shape ``(len(read(s)),)`` with another ``read``.)
    read : callable
        A state to its coordinates (:func:`read_xy`).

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
        pts.append(read(s))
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


def tree_edges(pd, read=read_xy) -> np.ndarray:
    """Tree edges ``[[x0, y0], [x1, y1]]`` of an ``ob.PlannerData``: ndarray (E, 2, 2)
    (E, 2, len(read(s)) with another ``read``)."""
    n = pd.numVertices()
    xy = _rows([read(pd.getVertex(i).getState()) for i in range(n)])
    edges = [(i, j) for i in range(n) for j in pd.getEdges(i)]
    if not edges:
        return np.zeros((0, 2, xy.shape[1]))
    ij = np.asarray(edges, dtype=np.int64)
    return np.stack([xy[ij[:, 0]], xy[ij[:, 1]]], axis=1)

"""Exact optimal paths (the oracle) and the region labels built on them.

The oracle computes the Euclidean shortest path of a point robot among the occupied
cells under the collision rule of docs/architecture.md: A* over the reduced visibility
graph of convex obstacle corners, with a compiled exact segment test. Its cost ``c*`` is what the
planners' ``(1 + eps) c*`` termination rule and every optimality figure rest on.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from rpnn.errors import ConfigError, UnreachableGoalError
from rpnn.geometry import path_length
from rpnn.geometry.collision import segment_is_free
from rpnn.maps.grid import PlanningProblem
from rpnn.oracle.corners import convex_corners
from rpnn.oracle.region import DEFAULT_RADIUS_FRACTION, default_region_radius, region_mask
from rpnn.oracle.search import astar_visibility

__all__ = [
    "DEFAULT_RADIUS_FRACTION",
    "OracleResult",
    "default_region_radius",
    "resolve_c_star",
    "region_mask",
    "shortest_path",
]


@dataclass(frozen=True)
class OracleResult:
    """An exact shortest path.

    Attributes
    ----------
    cost : float
        Path length ``c*`` in cells.
    path_xy : ndarray of shape (N, 2), float64
        Vertices from start to goal; inner vertices are obstacle corners.
    time_s : float
        Wall-clock time of the search.
    expanded : int
        Graph nodes expanded by A*.
    """

    cost: float
    path_xy: np.ndarray
    time_s: float
    expanded: int

    def to_dict(self) -> dict:
        """JSON-ready form: ``cost``, ``path`` as ``[[x, y], ...]``, ``time_s``, ``expanded``."""
        return {
            "cost": float(self.cost),
            "path": self.path_xy.tolist(),
            "time_s": float(self.time_s),
            "expanded": int(self.expanded),
        }


def shortest_path(problem: PlanningProblem) -> OracleResult:
    """Exact Euclidean shortest path of ``problem``.

    Parameters
    ----------
    problem : PlanningProblem

    Returns
    -------
    OracleResult

    Raises
    ------
    UnreachableGoalError
        If start and goal lie in different free-space components.

    Examples
    --------
    >>> import numpy as np
    >>> from rpnn.maps import GridMap, PlanningProblem
    >>> occ = np.zeros((3, 3), dtype=bool); occ[1, 1] = True
    >>> res = shortest_path(PlanningProblem(GridMap(occ), (0.5, 1.5), (2.5, 1.5)))
    >>> round(res.cost, 6), res.path_xy.tolist()
    (2.414214, [[0.5, 1.5], [1.0, 1.0], [2.0, 1.0], [2.5, 1.5]])
    """
    t0 = time.perf_counter()
    problem.check_reachable()
    occ = problem.map.occupancy
    start, goal = problem.start, problem.goal
    if segment_is_free(occ, start[0], start[1], goal[0], goal[1]):
        path = np.stack([start, goal])
        return OracleResult(path_length(path), path, time.perf_counter() - t0, 0)
    corners, signs = convex_corners(occ)
    obst_dir = _obstacle_directions(occ, corners)
    nodes = np.concatenate([corners, start[None], goal[None]])
    cost, parent, expanded = astar_visibility(occ, nodes, signs, obst_dir)
    if not np.isfinite(cost):  # components said reachable: this would be a bug
        raise UnreachableGoalError(
            f"no path found from {problem.start_xy} to {problem.goal_xy} although they share "
            "a free-space component; please report this map"
        )
    path = _walk_back(nodes, parent, len(nodes) - 1)
    return OracleResult(path_length(path), path, time.perf_counter() - t0, int(expanded))


def _obstacle_directions(occ: np.ndarray, corners: np.ndarray) -> np.ndarray:
    xs = corners[:, 0].astype(np.int64)
    ys = corners[:, 1].astype(np.int64)
    qx = np.where(occ[ys - 1, xs - 1] | occ[ys, xs - 1], -1.0, 1.0)
    qy = np.where(occ[ys - 1, xs - 1] | occ[ys - 1, xs], -1.0, 1.0)
    return np.stack([qx, qy], axis=1)


def _walk_back(nodes: np.ndarray, parent: np.ndarray, goal: int) -> np.ndarray:
    order = [goal]
    while parent[order[-1]] >= 0:
        order.append(int(parent[order[-1]]))
    return nodes[order[::-1]].copy()


def resolve_c_star(c_star: float | str | None, problem: PlanningProblem) -> float | None:
    """The optimal cost a run terminates against.

    Parameters
    ----------
    c_star : "auto", float or None
        ``"auto"`` computes it exactly with :func:`shortest_path`; a number > 0 is used as
        given; ``None`` means no early stop (returned as ``None``).
    problem : PlanningProblem

    Returns
    -------
    float or None

    Raises
    ------
    ConfigError
        If ``c_star`` is another string or not a positive number.
    UnreachableGoalError
        ``"auto"`` on a problem whose goal cannot be reached.
    """
    if c_star is None:
        return None
    if isinstance(c_star, str):
        if c_star != "auto":
            raise ConfigError(f"c_star must be 'auto', None or a cost > 0, got {c_star!r}")
        problem.check_reachable()  # its message names the cause (walls or pinch points)
        return shortest_path(problem).cost
    try:
        value = float(c_star)
    except (TypeError, ValueError):
        value = float("nan")
    if not value > 0:
        raise ConfigError(f"c_star must be 'auto', None or a cost > 0, got {c_star!r}")
    return value

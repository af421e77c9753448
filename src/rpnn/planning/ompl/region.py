"""The grid ``ompl-region-rrt-star`` plans on: the map with everything outside the region
occupied."""

from __future__ import annotations

import numpy as np

from rpnn.errors import InvalidProblemError
from rpnn.geometry.cells import point_cells
from rpnn.maps.grid import PlanningProblem

__all__ = ["region_occupancy"]


def region_occupancy(problem: PlanningProblem, region: np.ndarray) -> np.ndarray:
    """The grid the region variant plans on: ``occupancy | ~region``.

    The cells touching the start and the goal are added to the region, so a region that
    misses them still gives a valid problem (that may then have no solution).

    Parameters
    ----------
    problem : PlanningProblem
    region : ndarray of shape (H, W), bool

    Returns
    -------
    ndarray of shape (H, W), bool

    Raises
    ------
    InvalidProblemError
        If the mask has another shape than the map or holds no free cell.
    """
    occ = problem.map.occupancy
    mask = np.asarray(region, dtype=bool)
    if mask.shape != occ.shape:
        raise InvalidProblemError(
            f"region mask has shape {mask.shape} but the map is {occ.shape}; "
            "upsample the prediction to the map resolution first"
        )
    if not (mask & ~occ).any():
        raise InvalidProblemError(
            "the region mask holds no free cell; use a uniform planner or a better region"
        )
    keep = mask.copy()
    for x, y in (problem.start_xy, problem.goal_xy):
        for r, c in point_cells(occ.shape, x, y):
            keep[r, c] = True
    return np.ascontiguousarray(occ | ~keep)

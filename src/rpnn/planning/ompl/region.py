"""The grid ``ompl-region-rrt-star`` plans on: the map with everything outside the region
occupied."""

from __future__ import annotations

import math

import numpy as np

from rpnn.errors import InvalidProblemError
from rpnn.maps.grid import PlanningProblem

__all__ = ["region_occupancy", "touching_cells"]


def touching_cells(x: float, y: float) -> tuple[list[int], list[int]]:
    """Rows and columns of the cells whose closed square holds ``(x, y)`` (to within 1e-7).

    Every pair of a row and a column is such a cell (up to four on grid lines); cells may
    lie outside the map.
    """
    eps = 1e-7
    cols = sorted({math.floor(x - eps), math.floor(x + eps)})
    rows = sorted({math.floor(y - eps), math.floor(y + eps)})
    return rows, cols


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
    h, w = occ.shape
    for x, y in (problem.start_xy, problem.goal_xy):
        rows, cols = touching_cells(x, y)
        for r in rows:
            for c in cols:
                if 0 <= r < h and 0 <= c < w:
                    keep[r, c] = True
    return np.ascontiguousarray(occ | ~keep)

"""Connectivity repair: join a region that does not connect start and goal.

A predicted region (probabilities ``p`` at map resolution; a cell is in the region when
``p >= threshold``) often breaks somewhere along the way, and a region sampler then
spends its samples on pieces the tree cannot link. :class:`RegionRepair` checks whether
the free region cells join a cell holding the start to a cell holding the goal
(:func:`rpnn.metrics.connectivity`, the rule ``rpnn evaluate`` scores: 4-connected, two
cells join across a free shared edge, never across a corner, so never through a pinch
point); if not, it finds the cheapest free cell path from start to goal through the cost
map ``1 + weight (1 - p)`` (compiled A*, :mod:`rpnn.planning._grid`), so the path runs
through the region wherever that is not much longer, and adds every free cell within
``radius`` of the path's pieces outside the region (the label radius of the oracle's
regions by default) with probability ``fill``. The repaired region connects start and
goal. A region that already connects them is left as it is.

No model, no torch: the robust neural planners (:mod:`rpnn.guided`) repair the predicted
probabilities with it before sampling.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.geometry.cells import point_cells
from rpnn.maps.grid import PlanningProblem
from rpnn.metrics import connectivity
from rpnn.oracle import default_region_radius, region_mask
from rpnn.planning._grid import cheapest_path
from rpnn.planning.samplers import REGION_THRESHOLD

__all__ = ["RegionRepair", "RepairedRegion"]


def _free_cells(occupancy: np.ndarray, xy) -> np.ndarray:
    cells = point_cells(occupancy.shape, float(xy[0]), float(xy[1]))
    return cells[~occupancy[cells[:, 0], cells[:, 1]]] if len(cells) else cells


@dataclass(frozen=True, eq=False)
class RepairedRegion:
    """What :meth:`RegionRepair.apply` returns.

    Attributes
    ----------
    prob : ndarray of shape (H, W), float64
        The probabilities, raised to ``fill`` on the added cells.
    mask : ndarray of shape (H, W), bool
        ``prob >= threshold``: the repaired region.
    connected_before : bool
        Whether the region joined start and goal before the repair.
    added_cells : int
        Free cells added to the region.
    path_rc : ndarray of shape (N, 2), int64
        The cheapest cell path the repair followed (``(0, 2)`` when nothing was repaired).
    """

    prob: np.ndarray
    mask: np.ndarray
    connected_before: bool
    added_cells: int
    path_rc: np.ndarray


@dataclass(frozen=True)
class RegionRepair:
    """Join a region that does not connect start and goal along the cheapest free path.

    Parameters
    ----------
    weight : float
        ``lambda`` of the cell cost ``1 + lambda (1 - p)`` (>= 0): the larger, the longer
        the detours the path takes to stay inside the region.
    radius : float or None
        Free cells within this distance (cells) of the path's pieces outside the region
        join it; ``None`` = the oracle's label radius (3 % of the longer side), at least
        ``sqrt(1/2)``.
    threshold : float
        Probability at or above which a cell is in the region (in ``(0, 1]``).
    fill : float
        Probability given to the cells the repair adds (in ``[threshold, 1]``): the cheapest
        path crosses them, and a sampler should favour them as much as the region.
    """

    weight: float = 1.0
    radius: float | None = None
    threshold: float = REGION_THRESHOLD
    fill: float = 1.0

    def __post_init__(self) -> None:
        if not self.weight >= 0:
            raise ConfigError(f"repair weight must be >= 0, got {self.weight}")
        if self.radius is not None and not self.radius >= math.sqrt(0.5):
            raise ConfigError(f"repair radius must be >= sqrt(1/2) cells, got {self.radius}")
        if not 0 < self.threshold <= 1:
            raise ConfigError(f"threshold must be in (0, 1], got {self.threshold}")
        if not self.threshold <= self.fill <= 1:
            raise ConfigError(f"fill must be in [threshold, 1], got {self.fill}")

    def apply(self, prob, problem: PlanningProblem) -> RepairedRegion:
        """Repair ``prob`` (ndarray (H, W), float in [0, 1] or bool) for ``problem``."""
        occ = problem.map.occupancy
        p = np.asarray(prob, dtype=np.float64)
        if p.shape != occ.shape:
            raise InvalidProblemError(
                f"region has shape {p.shape} but the map is {occ.shape}; "
                "upsample the prediction to the map resolution first"
            )
        mask = p >= self.threshold
        if connectivity(mask, occ, problem.start, problem.goal):
            return RepairedRegion(p, mask, True, 0, np.zeros((0, 2), dtype=np.int64))
        cost = 1.0 + self.weight * (1.0 - np.clip(p, 0.0, 1.0))
        path, _ = cheapest_path(
            ~occ, cost, _free_cells(occ, problem.start), _free_cells(occ, problem.goal)
        )
        if len(path) == 0:
            raise InvalidProblemError("the goal cannot be reached from the start")
        radius = self.radius if self.radius is not None else default_region_radius(occ.shape)
        corridor = self._corridor(occ, mask & ~occ, path, radius) & ~mask
        out = np.where(corridor, self.fill, p)
        return RepairedRegion(out, out >= self.threshold, False, int(corridor.sum()), path)

    @staticmethod
    def _corridor(occ, region, path, radius) -> np.ndarray:
        """Free cells within ``radius`` of the path's moves that leave the region (a move
        between two region cells stays inside when it is straight or when a cell beside
        the diagonal is in the region too)."""
        a, b = path[:-1], path[1:]
        inside = region[a[:, 0], a[:, 1]] & region[b[:, 0], b[:, 1]]
        diagonal = (a[:, 0] != b[:, 0]) & (a[:, 1] != b[:, 1])
        beside = region[a[:, 0], b[:, 1]] | region[b[:, 0], a[:, 1]]
        leaves = ~inside | (diagonal & ~beside)
        out = np.zeros(occ.shape, dtype=bool)
        if len(path) == 1:  # start and goal share a cell outside the region
            leaves = np.zeros(0, dtype=bool)
            out |= region_mask(occ, path[:, ::-1] + 0.5, radius)
        # one polyline per run of consecutive leaving moves
        edges = np.flatnonzero(np.diff(np.concatenate([[0], leaves.astype(np.int8), [0]])))
        centres = path[:, ::-1] + 0.5
        for first, stop in zip(edges[::2], edges[1::2], strict=True):
            out |= region_mask(occ, centres[first : stop + 1], radius)
        return out

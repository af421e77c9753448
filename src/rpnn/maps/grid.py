"""Occupancy grids and planning problems.

A :class:`GridMap` is an immutable bool occupancy grid of shape ``(H, W)`` (``True`` =
obstacle, ``[row, col]``, origin top-left). A :class:`PlanningProblem` adds a start and a
goal as continuous ``(x, y)`` points in cell units (see :mod:`rpnn.geometry`). A map read
from a ROS ``map_server`` YAML also knows where it lies in the world
(:attr:`GridMap.frame`, a :class:`~rpnn.maps.frame.MetricFrame`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rpnn.errors import InvalidMapError, InvalidProblemError, UnreachableGoalError
from rpnn.geometry.cells import label_components
from rpnn.geometry.collision import point_is_free
from rpnn.maps.frame import MetricFrame


@dataclass(frozen=True, eq=False)
class GridMap:
    """An immutable occupancy grid.

    Parameters
    ----------
    occupancy : array_like of shape (H, W), bool
        ``True`` where a cell is an obstacle. Copied and made read-only. Any ``H, W >= 2``.
    frame : MetricFrame, optional
        Metres per cell and the world pose of the lower-left corner (a ROS map's
        ``resolution`` and ``origin``); its ``height`` must be ``H``. ``None`` (the
        default): the map is in cells only. The frame takes no part in equality or
        hashing: two maps with the same cells are the same planning map wherever they lie.

    Examples
    --------
    >>> import numpy as np
    >>> m = GridMap(np.zeros((4, 6), dtype=bool))
    >>> m.shape, m.height, m.width
    ((4, 6), 4, 6)
    """

    occupancy: np.ndarray
    frame: MetricFrame | None = field(default=None, compare=False)
    _components: np.ndarray | None = field(default=None, init=False, repr=False, compare=False)
    _free_rc: np.ndarray | None = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        occ = np.asarray(self.occupancy)
        if occ.ndim != 2:
            raise InvalidMapError(
                f"an occupancy grid must be 2-D (H, W), got shape {occ.shape}; "
                "pass a single-channel bool array"
            )
        if occ.shape[0] < 2 or occ.shape[1] < 2:
            raise InvalidMapError(f"a map needs at least 2x2 cells, got shape {occ.shape}")
        if occ.dtype != np.bool_:
            if not np.issubdtype(occ.dtype, np.number):
                raise InvalidMapError(f"occupancy must be bool or numeric, got dtype {occ.dtype}")
            values = np.unique(occ)
            if not np.all(np.isin(values, (0, 1))):
                raise InvalidMapError(
                    "a numeric occupancy grid may hold only 0 (free) and 1 (obstacle); "
                    f"found values {values[:8].tolist()}; threshold it first (e.g. grid > 0.5)"
                )
        occ = np.ascontiguousarray(occ, dtype=np.bool_).copy()
        occ.setflags(write=False)
        object.__setattr__(self, "occupancy", occ)
        if self.frame is not None:
            if not isinstance(self.frame, MetricFrame):
                raise InvalidMapError(
                    f"frame must be a MetricFrame or None, got {type(self.frame).__name__}"
                )
            if self.frame.height != occ.shape[0]:
                raise InvalidMapError(
                    f"the frame's height {self.frame.height} is not the map's {occ.shape[0]} "
                    "rows; build it with MetricFrame(resolution, height=H, ...)"
                )

    @property
    def shape(self) -> tuple[int, int]:
        """``(H, W)``."""
        return self.occupancy.shape  # type: ignore[return-value]

    @property
    def height(self) -> int:
        return int(self.occupancy.shape[0])

    @property
    def width(self) -> int:
        return int(self.occupancy.shape[1])

    @property
    def free_fraction(self) -> float:
        """Share of cells that are free."""
        return float(1.0 - self.occupancy.mean())

    def components(self) -> np.ndarray:
        """Connected components of free space.

        Free space is connected through shared cell edges only: two diagonal free cells
        whose other two neighbours are occupied meet at a pinch point, which a path may
        not cross (docs/architecture.md, collision rule).

        Returns
        -------
        labels : ndarray of shape (H, W), int32
            0 on obstacles, ``1..K`` on the free cells of each component.
        """
        if self._components is None:
            labels, _ = label_components(~self.occupancy)
            labels.setflags(write=False)
            object.__setattr__(self, "_components", labels)
        return self._components  # type: ignore[return-value]

    def free_cells(self) -> np.ndarray:
        """The free cells, computed once per map (every sampler binds to them).

        Returns
        -------
        ndarray of shape (N, 2), int64
            ``(row, col)`` of each free cell in row-major order; read-only.
        """
        if self._free_rc is None:
            cells = np.argwhere(~self.occupancy)
            cells.setflags(write=False)
            object.__setattr__(self, "_free_rc", cells)
        return self._free_rc  # type: ignore[return-value]

    def is_free(self, xy) -> bool:
        """Whether the point ``(x, y)`` lies strictly inside free space."""
        x, y = _as_point(xy, "point")
        return bool(point_is_free(self.occupancy, x, y))

    def component_of(self, xy) -> int:
        """Component label of a free point (0 when it is not free)."""
        x, y = _as_point(xy, "point")
        if not point_is_free(self.occupancy, x, y):
            return 0
        # A free point on a grid line touches only free cells, all in one component.
        r = min(int(np.floor(y)), self.height - 1)
        c = min(int(np.floor(x)), self.width - 1)
        return int(self.components()[r, c])

    def __eq__(self, other: object) -> bool:
        return isinstance(other, GridMap) and np.array_equal(self.occupancy, other.occupancy)

    def __hash__(self) -> int:
        return hash((self.shape, self.occupancy.tobytes()))


def _as_point(xy, name: str) -> tuple[float, float]:
    arr = np.asarray(xy, dtype=np.float64)
    if arr.shape != (2,) or not np.all(np.isfinite(arr)):
        raise InvalidProblemError(f"{name} must be two finite numbers (x, y), got {xy!r}")
    return float(arr[0]), float(arr[1])


@dataclass(frozen=True, eq=False)
class PlanningProblem:
    """A map with a start and a goal.

    Parameters
    ----------
    map : GridMap
        The occupancy grid.
    start_xy, goal_xy : array_like of shape (2,), float
        Points ``(x, y)`` in cell units; each must lie strictly inside free space
        (not in or on an occupied cell, not on the map border), and they must differ.

    Raises
    ------
    InvalidProblemError
        If a point is outside the map, in an obstacle, or start equals goal.

    Notes
    -----
    Reachability is checked by :meth:`check_reachable` (cheap, by connected components),
    not on construction, so problems can be built before their map is finished.
    """

    map: GridMap
    start_xy: tuple[float, float]
    goal_xy: tuple[float, float]

    def __post_init__(self) -> None:
        if not isinstance(self.map, GridMap):
            object.__setattr__(self, "map", GridMap(self.map))
        start = _as_point(self.start_xy, "start")
        goal = _as_point(self.goal_xy, "goal")
        for name, (x, y) in (("start", start), ("goal", goal)):
            self._check_point(name, x, y)
        if start == goal:
            raise InvalidProblemError(f"start and goal are the same point {start}; pick two points")
        object.__setattr__(self, "start_xy", start)
        object.__setattr__(self, "goal_xy", goal)

    def _check_point(self, name: str, x: float, y: float) -> None:
        h, w = self.map.shape
        if not (0.0 < x < w and 0.0 < y < h):
            raise InvalidProblemError(
                f"{name} ({x:g}, {y:g}) is outside the map; x must be in (0, {w}) and "
                f"y in (0, {h}) (cell units, origin top-left)"
            )
        if not point_is_free(self.map.occupancy, x, y):
            r, c = int(np.floor(y)), int(np.floor(x))
            raise InvalidProblemError(
                f"{name} ({x:g}, {y:g}) is inside or on an obstacle (cell row {r}, col {c}); "
                "move it into free space, e.g. a cell centre (col + 0.5, row + 0.5)"
            )

    @property
    def start(self) -> np.ndarray:
        """Start as an ndarray of shape (2,), float64."""
        return np.array(self.start_xy, dtype=np.float64)

    @property
    def goal(self) -> np.ndarray:
        """Goal as an ndarray of shape (2,), float64."""
        return np.array(self.goal_xy, dtype=np.float64)

    def is_reachable(self) -> bool:
        """Whether start and goal lie in the same free-space component."""
        return self.map.component_of(self.start_xy) == self.map.component_of(self.goal_xy)

    def check_reachable(self) -> None:
        """Raise :class:`UnreachableGoalError` if no valid path joins start and goal."""
        if not self.is_reachable():
            raise UnreachableGoalError(
                f"the goal {self.goal_xy} cannot be reached from the start {self.start_xy}: "
                "they lie in different free-space regions (walls or pinch points separate them)"
            )

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, PlanningProblem)
            and self.map == other.map
            and self.start_xy == other.start_xy
            and self.goal_xy == other.goal_xy
        )

    def __hash__(self) -> int:
        return hash((self.map, self.start_xy, self.goal_xy))

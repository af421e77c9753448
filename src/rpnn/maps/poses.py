"""Car-like robots: poses, footprints, robot descriptions and SE(2) planning problems.

A pose is ``(x, y, theta)``: a point in cell units (the conventions of
:mod:`rpnn.geometry`) and a heading in radians measured from the ``+x`` axis towards the
``+y`` axis. Rows grow downwards, so on an image a growing ``theta`` turns clockwise; in
``(x, y)`` it is the usual counter-clockwise angle, the one OMPL's SE(2) spaces use, and a
*left* turn (``L`` in a Dubins word) makes ``theta`` grow.

A :class:`Footprint` is the robot's shape around its reference point (the rear axle's
centre for a car): a disc or an oriented rectangle. A :class:`CarRobot` adds the turning
radius and whether it may reverse (Reeds–Shepp) or not (Dubins). A :class:`CarProblem` is a
map, a start and a goal pose and a robot. Nothing here plans; collision of a footprint with
the grid is :mod:`rpnn.geometry.footprint`'s.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.geometry.footprint import KIND_DISC, KIND_RECTANGLE, pose_is_free_exact
from rpnn.maps.grid import GridMap

__all__ = ["STEERINGS", "CarProblem", "CarRobot", "Footprint", "PointRobot", "Robot", "as_pose"]

#: The steering functions of a car: forward only, or forward and reverse.
STEERINGS = ("dubins", "reeds-shepp")


def wrap_angle(theta: float) -> float:
    """``theta`` in ``[-pi, pi)``."""
    return float((theta + math.pi) % (2.0 * math.pi) - math.pi)


def as_pose(pose, name: str = "pose") -> tuple[float, float, float]:
    """Three finite numbers ``(x, y, theta)``, ``theta`` wrapped to ``[-pi, pi)``.

    Raises
    ------
    InvalidProblemError
        When ``pose`` is not three finite numbers.
    """
    arr = np.asarray(pose, dtype=np.float64).reshape(-1)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise InvalidProblemError(
            f"{name} must be three finite numbers (x, y, theta) with theta in radians, got {pose!r}"
        )
    return float(arr[0]), float(arr[1]), wrap_angle(float(arr[2]))


@dataclass(frozen=True)
class Footprint:
    """The shape a robot occupies around its reference point, in cell units.

    Build one with :meth:`disc` or :meth:`rectangle`.

    Parameters
    ----------
    kind : {"disc", "rectangle"}
    length : float
        Rectangle: extent along the heading. Disc: its diameter.
    width : float
        Rectangle: extent across the heading. Disc: its diameter.
    offset : float
        How far the shape's centre lies ahead of the reference point, along the heading
        (a car whose reference is its rear axle has ``offset > 0``).

    Examples
    --------
    >>> fp = Footprint.rectangle(4.0, 2.0, offset=1.0)
    >>> fp.reach, fp.inscribed_radius
    (3.1622776601683795, 1.0)
    >>> fp.polygon((0.0, 0.0, 0.0)).tolist()
    [[3.0, -1.0], [3.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]]
    """

    kind: str
    length: float
    width: float
    offset: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in ("disc", "rectangle"):
            raise ConfigError(f"a footprint is a 'disc' or a 'rectangle', got {self.kind!r}")
        for name in ("length", "width"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ConfigError(f"footprint {name} must be > 0 cells, got {v!r}")
        if self.kind == "disc" and self.length != self.width:
            raise ConfigError("a disc footprint has one diameter: length == width")
        if not math.isfinite(self.offset):
            raise ConfigError(f"footprint offset must be finite, got {self.offset!r}")

    @classmethod
    def disc(cls, radius: float, offset: float = 0.0) -> Footprint:
        """A disc of ``radius`` cells whose centre lies ``offset`` ahead of the reference."""
        if not (math.isfinite(radius) and radius > 0):
            raise ConfigError(f"a disc footprint needs a radius > 0 cells, got {radius!r}")
        return cls("disc", 2.0 * radius, 2.0 * radius, offset)

    @classmethod
    def rectangle(cls, length: float, width: float, offset: float = 0.0) -> Footprint:
        """A ``length`` x ``width`` rectangle (cells) whose centre lies ``offset`` ahead."""
        return cls("rectangle", float(length), float(width), float(offset))

    @classmethod
    def parse(cls, text: str) -> Footprint:
        """``"L,W"``, ``"L,W,OFFSET"`` (a rectangle) or ``"disc:R"`` (CLI syntax).

        Raises
        ------
        ConfigError
            When the text is neither.
        """
        t = text.strip().lower()
        try:
            if t.startswith("disc:"):
                parts = [float(v) for v in t[5:].split(",")]
                if len(parts) in (1, 2):
                    return cls.disc(*parts)
            else:
                parts = [float(v) for v in t.split(",")]
                if len(parts) in (2, 3):
                    return cls.rectangle(*parts)
        except ValueError:
            pass
        raise ConfigError(
            f"cannot read footprint {text!r}: give LENGTH,WIDTH[,OFFSET] for a rectangle "
            "or disc:RADIUS[,OFFSET] (cell units; OFFSET: centre ahead of the reference point)"
        )

    @property
    def radius(self) -> float:
        """A disc's radius (half the length for a rectangle)."""
        return 0.5 * self.length

    @property
    def reach(self) -> float:
        """Farthest distance from the reference point to a point of the footprint."""
        if self.kind == "disc":
            return abs(self.offset) + self.radius
        front = abs(self.offset) + 0.5 * self.length
        return math.hypot(front, 0.5 * self.width)

    @property
    def inscribed_radius(self) -> float:
        """Radius of the largest disc inside the footprint."""
        return self.radius if self.kind == "disc" else 0.5 * min(self.length, self.width)

    def check_step(self, turning_radius: float) -> float:
        """Arc length between two collision checks of a motion, in cells.

        Along a motion of arc length ``ds`` the reference point moves at most ``ds`` and
        the heading turns at most ``ds / R``, so a point at distance ``rho <=``
        :attr:`reach` moves at most ``ds (1 + rho / R)``: ``0.5 / (1 + reach / R)`` keeps
        every point of the footprint within half a cell between checks.
        """
        return 0.5 / (1.0 + self.reach / float(turning_radius))

    def kernel_params(self) -> np.ndarray:
        """The footprint for the compiled checks of :mod:`rpnn.geometry.footprint`.

        Returns
        -------
        ndarray of shape (4,), float64
            ``[kind, front, back, half_width]``: kind :data:`KIND_DISC` (then ``front`` is
            the centre's offset ahead, ``half_width`` the radius, ``back`` unused) or
            :data:`KIND_RECTANGLE` (the rectangle spans ``-back .. front`` along the
            heading and ``-half_width .. half_width`` across it).
        """
        if self.kind == "disc":
            return np.array([KIND_DISC, self.offset, 0.0, self.radius])
        half = 0.5 * self.length
        return np.array([KIND_RECTANGLE, self.offset + half, half - self.offset, 0.5 * self.width])

    def polygon(self, pose) -> np.ndarray:
        """The rectangle's corners at ``pose`` (a disc: a 32-gon around it, for drawing).

        Returns
        -------
        ndarray of shape (4, 2) or (32, 2), float64
            ``(x, y)`` corners, counter-clockwise in ``(x, y)``.
        """
        x, y, th = (float(v) for v in pose)
        c, s = math.cos(th), math.sin(th)
        if self.kind == "disc":
            a = np.linspace(0.0, 2.0 * math.pi, 32, endpoint=False)
            cx, cy = x + self.offset * c, y + self.offset * s
            return np.stack([cx + self.radius * np.cos(a), cy + self.radius * np.sin(a)], axis=1)
        _, front, back, hw = self.kernel_params()
        local = np.array([[front, -hw], [front, hw], [-back, hw], [-back, -hw]])
        rot = np.array([[c, -s], [s, c]])
        return local @ rot.T + np.array([x, y])

    def describe(self) -> dict:
        """JSON-ready values."""
        return {"kind": self.kind, "length": self.length, "width": self.width,
                "offset": self.offset}  # fmt: skip


@dataclass(frozen=True)
class PointRobot:
    """A point robot: the paper's problems (:class:`~rpnn.maps.grid.PlanningProblem`)."""

    kind: str = field(default="point", init=False)


@dataclass(frozen=True)
class CarRobot:
    """A car-like robot: a turning radius, a footprint, forward only or also in reverse.

    Parameters
    ----------
    turning_radius : float
        Smallest turning radius of the reference point, in cells (> 0).
    footprint : Footprint
    reverse : bool
        ``True``: Reeds–Shepp steering (forward and reverse); ``False``: Dubins.

    Examples
    --------
    >>> CarRobot(4.0, Footprint.rectangle(3.0, 1.5, 0.75), reverse=True).steering
    'reeds-shepp'
    """

    turning_radius: float
    footprint: Footprint = field(default_factory=lambda: Footprint.rectangle(3.0, 1.5, 0.75))
    reverse: bool = False
    kind: str = field(default="car", init=False)

    def __post_init__(self) -> None:
        r = self.turning_radius
        if not (isinstance(r, numbers.Real) and math.isfinite(r) and r > 0):
            raise ConfigError(f"the turning radius must be > 0 cells, got {r!r}")
        object.__setattr__(self, "turning_radius", float(r))
        if not isinstance(self.footprint, Footprint):
            raise ConfigError(
                "footprint must be a Footprint (Footprint.rectangle(L, W, offset) or "
                f"Footprint.disc(r)), got {self.footprint!r}"
            )

    @property
    def steering(self) -> str:
        """``"reeds-shepp"`` when it may reverse, else ``"dubins"``."""
        return STEERINGS[1] if self.reverse else STEERINGS[0]

    @property
    def check_step(self) -> float:
        """Arc length between collision checks (:meth:`Footprint.check_step`)."""
        return self.footprint.check_step(self.turning_radius)

    def curve_poses(self, poses, ds: float | None = None) -> np.ndarray:
        """The poses along the steering curves through ``poses``.

        Parameters
        ----------
        poses : array_like of shape (N, 3)
            Waypoints ``(x, y, theta)``, consecutive ones joined by this robot's shortest
            steering curve (a planner's ``PlanResult.poses``).
        ds : float, optional
            Largest arc length between two returned poses (default :attr:`check_step`,
            the spacing every collision check of the planners uses).

        Returns
        -------
        ndarray of shape (M, 3)
            Each curve's ends included, the first waypoint once.
        """
        from rpnn.geometry.steering import steering_path

        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        ds = self.check_step if ds is None else float(ds)
        parts = [poses[:1]]
        for a, b in zip(poses[:-1], poses[1:], strict=True):
            parts.append(steering_path(self.steering, a, b, self.turning_radius).poses(ds)[1:])
        return np.concatenate(parts)

    def footprints_along(self, poses, every: float = 4.0) -> list[np.ndarray]:
        """The footprint's outline about every ``every`` cells of arc length along a path.

        Parameters
        ----------
        poses : array_like of shape (N, 3)
            Waypoints, as in :meth:`curve_poses`.
        every : float
            Arc length between two drawn footprints, cells.

        Returns
        -------
        list of ndarray of shape (K, 2)
            Polygons (:meth:`Footprint.polygon`), the goal pose's last, for drawing.
        """
        return [self.footprint.polygon(q) for q in self.curve_poses(poses, every)]

    def swept_cells(self, poses, shape, ds: float | None = None) -> np.ndarray:
        """The cells the footprint sweeps along the steering curves through ``poses``.

        The rule: the path is sampled at the dense poses of :meth:`curve_poses` (at most
        ``ds`` of arc length apart), and cell ``(r, c)`` is swept iff the *closed*
        footprint at some dense pose overlaps the cell's *open* interior
        ``(c, c + 1) x (r, r + 1)``; a footprint that only touches a cell's edge or corner
        does not sweep it. A rectangle overlaps iff no edge normal of the rectangle or the
        cell separates them (touching counts as separated); a disc iff its centre is
        closer than its radius to the closed cell square. Cells outside the map are
        dropped. With the default ``ds`` no point of the footprint moves more than half
        a cell between two dense poses, so a cell the continuous sweep only grazes between
        them may be missed.

        Parameters
        ----------
        poses : array_like of shape (N, 3)
            Waypoints ``(x, y, theta)`` (a planner's ``PlanResult.poses``; one pose: the
            footprint there).
        shape : tuple of int
            The map's ``(H, W)``.
        ds : float, optional
            Largest arc length between two dense poses (default :attr:`check_step`).

        Returns
        -------
        ndarray of shape (H, W), bool
            ``True`` where swept.

        Raises
        ------
        InvalidProblemError
            When ``poses`` is not an ``(N, 3)`` array of finite numbers with ``N >= 1``.
        ConfigError
            When ``shape`` is not two positive integers or ``ds`` is not > 0.

        Examples
        --------
        >>> car = CarRobot(4.0, Footprint.rectangle(2.0, 1.0))
        >>> np.argwhere(car.swept_cells([(2.5, 1.5, 0.0)], (3, 5))).tolist()
        [[1, 1], [1, 2], [1, 3]]
        """
        arr = np.asarray(poses, dtype=np.float64)
        if arr.ndim != 2 or arr.shape[1] != 3 or len(arr) == 0 or not np.all(np.isfinite(arr)):
            raise InvalidProblemError(
                f"poses must be an (N, 3) array of finite (x, y, theta) with N >= 1, got shape "
                f"{arr.shape}"
            )
        try:
            h, w = (int(v) for v in shape)
        except (TypeError, ValueError):
            h = w = 0
        if h <= 0 or w <= 0:
            raise ConfigError(f"shape must be the map's (H, W), two integers > 0, got {shape!r}")
        if ds is not None and not (math.isfinite(ds) and ds > 0):
            raise ConfigError(f"ds must be > 0 cells of arc length, got {ds!r}")
        dense = self.curve_poses(arr, ds) if len(arr) > 1 else arr
        out = np.zeros((h, w), dtype=np.bool_)
        _sweep_kernel(np.ascontiguousarray(dense), self.footprint.kernel_params(), out)
        return out

    def describe(self) -> dict:
        """JSON-ready values."""
        return {"kind": "car", "turning_radius": self.turning_radius, "reverse": self.reverse,
                "steering": self.steering, "footprint": self.footprint.describe()}  # fmt: skip


@njit(cache=True, nogil=True)
def _sweep_kernel(poses: np.ndarray, fp: np.ndarray, out: np.ndarray) -> None:
    """Mark in ``out`` (H, W) every cell whose open interior the closed footprint
    ``fp`` (:meth:`Footprint.kernel_params`) overlaps at some pose of ``poses`` (M, 3)."""
    h, w = out.shape
    kind, front, back, hw = fp[0], fp[1], fp[2], fp[3]
    px = np.empty(4)
    py = np.empty(4)
    for k in range(poses.shape[0]):
        x, y, th = poses[k, 0], poses[k, 1], poses[k, 2]
        c, s = math.cos(th), math.sin(th)
        if kind == KIND_DISC:
            cx, cy, rad = x + front * c, y + front * s, hw
            x0, x1, y0, y1 = cx - rad, cx + rad, cy - rad, cy + rad
        else:
            # corners: front-right, front-left, back-left, back-right
            for i in range(4):
                a = front if i < 2 else -back
                b = -hw if (i == 0 or i == 3) else hw
                px[i] = x + a * c - b * s
                py[i] = y + a * s + b * c
            x0, x1 = px.min(), px.max()
            y0, y1 = py.min(), py.max()
        # cells whose open interior can meet the bounding box [x0, x1] x [y0, y1]
        c0 = max(int(math.floor(x0)), 0)
        c1 = min(int(math.ceil(x1)) - 1, w - 1)
        r0 = max(int(math.floor(y0)), 0)
        r1 = min(int(math.ceil(y1)) - 1, h - 1)
        for r in range(r0, r1 + 1):
            for cc in range(c0, c1 + 1):
                if out[r, cc]:
                    continue
                if kind == KIND_DISC:
                    dx = max(cc - cx, 0.0, cx - (cc + 1))
                    dy = max(r - cy, 0.0, cy - (r + 1))
                    hit = dx * dx + dy * dy < rad * rad
                else:
                    # the cell's axes: strict overlap of the projections
                    hit = x0 < cc + 1 and x1 > cc and y0 < r + 1 and y1 > r
                    if hit:
                        # the rectangle's axes: along (c, s) and across (-s, c)
                        for ax, ay, lo, hi in (
                            (c, s, x * c + y * s - back, x * c + y * s + front),
                            (-s, c, -x * s + y * c - hw, -x * s + y * c + hw),
                        ):
                            p00 = cc * ax + r * ay
                            p10 = (cc + 1) * ax + r * ay
                            p01 = cc * ax + (r + 1) * ay
                            p11 = (cc + 1) * ax + (r + 1) * ay
                            smin = min(min(p00, p10), min(p01, p11))
                            smax = max(max(p00, p10), max(p01, p11))
                            if not (smin < hi and smax > lo):
                                hit = False
                                break
                if hit:
                    out[r, cc] = True


#: What :func:`rpnn.plan` plans for.
Robot = PointRobot | CarRobot


@dataclass(frozen=True, eq=False)
class CarProblem:
    """A map, a start and a goal pose, and a car.

    Parameters
    ----------
    map : GridMap
    start, goal : array_like of shape (3,)
        Poses ``(x, y, theta)``: cell units and radians (``theta`` is wrapped to
        ``[-pi, pi)``).
    robot : CarRobot

    Raises
    ------
    InvalidProblemError
        When a pose is not three finite numbers, its footprint leaves the map or overlaps
        an obstacle, or start equals goal.
    ConfigError
        When the turning radius is larger than the map.

    Notes
    -----
    Whether the goal can be reached at all is checked by the planners' entry
    (:func:`rpnn.planning.car.check_car_problem`), not here, like
    :class:`~rpnn.maps.grid.PlanningProblem`.
    """

    map: GridMap
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    robot: CarRobot

    def __post_init__(self) -> None:
        if not isinstance(self.map, GridMap):
            object.__setattr__(self, "map", GridMap(self.map))
        if not isinstance(self.robot, CarRobot):
            raise ConfigError(f"a car problem needs a CarRobot, got {self.robot!r}")
        h, w = self.map.shape
        if self.robot.turning_radius > max(h, w):
            raise ConfigError(
                f"turning radius {self.robot.turning_radius:g} cells is larger than the map "
                f"({h}x{w} cells); give it in cells of this map"
            )
        start, goal = as_pose(self.start, "start"), as_pose(self.goal, "goal")
        fp = self.robot.footprint.kernel_params()
        for name, (x, y, th) in (("start", start), ("goal", goal)):
            if not (0.0 < x < w and 0.0 < y < h):
                raise InvalidProblemError(
                    f"{name} ({x:g}, {y:g}) is outside the map; x must be in (0, {w}) and "
                    f"y in (0, {h}) (cell units, origin top-left)"
                )
            if not pose_is_free_exact(self.map.occupancy, fp, x, y, th):
                raise InvalidProblemError(
                    f"the footprint at {name} ({x:g}, {y:g}, {th:.3f} rad) overlaps an "
                    "obstacle or leaves the map; move the pose or turn it"
                )
        if start == goal:
            raise InvalidProblemError(f"start and goal are the same pose {start}; pick two")
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "goal", goal)

    @property
    def start_xy(self) -> tuple[float, float]:
        return self.start[:2]

    @property
    def goal_xy(self) -> tuple[float, float]:
        return self.goal[:2]

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, CarProblem)
            and self.map == other.map
            and self.start == other.start
            and self.goal == other.goal
            and self.robot == other.robot
        )

    def __hash__(self) -> int:
        return hash((self.map, self.start, self.goal, self.robot))

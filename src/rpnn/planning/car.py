"""RRT* for car-like robots: the same planner family in SE(2).

:class:`CarRRTStar` plans a :class:`~rpnn.maps.poses.CarProblem` with the compiled kernel
of :mod:`rpnn.planning._car_kernel`: vertices are poses ``(x, y, theta)``, edges are
Dubins or Reeds–Shepp curves (:mod:`rpnn.geometry.steering`) checked along their length
against the robot's footprint (:mod:`rpnn.planning.cspace`). As for the point robot, the
variants differ only in their sampler: the position of a sample comes from any sampler of
:mod:`rpnn.planning.samplers` bound to the reference point's problem (uniform, the
informed ellipse, a region), its heading from a :class:`HeadingRule` (uniform); a region
guide may draw whole poses instead, with headings along the region
(:mod:`rpnn.planning.car_region`).

============================  ==============================================================
planner                       position sampler
============================  ==============================================================
``car-rrt-star``              uniform over free cells
``car-informed-rrt-star``     the Euclidean informed ellipse once solved: admissible, since a
                              steering curve is never shorter than the straight segment
``car-corridor-rrt-star``     the exact point-robot optimal path of the reference point (the
                              oracle, ~1 ms), widened by the footprint's reach and half the
                              turning radius (``corridor_width``), sampled as the robust
                              planners sample a region (:mod:`rpnn.planning.car_region`);
                              headings uniform or along the path (``heading``)
============================  ==============================================================

The corridor planner is the geometric guidance a learned region has to beat: the same
robust wrapper as ``car-rpnn-rrt-star`` (:mod:`rpnn.guided`), only the region's source
differs. Its informed share keeps RRT*'s completeness whatever the corridor
(docs/theory.md).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from rpnn.errors import ConfigError, InvalidProblemError, UnreachableGoalError
from rpnn.geometry import steering as st
from rpnn.maps.grid import PlanningProblem
from rpnn.maps.poses import CarProblem
from rpnn.planning import _car_kernel as kernel
from rpnn.planning._rrt_kernel import new_tree
from rpnn.planning.car_region import HeadingRule, car_region_sampler, path_directions
from rpnn.planning.cspace import build_cspace
from rpnn.planning.neighbours import KNearestRule
from rpnn.planning.repair import RegionRepair
from rpnn.planning.result import PlanResult
from rpnn.planning.rrt_star import RRTStarConfig, grow
from rpnn.planning.samplers import DEFAULT_BIAS, Sampler, UniformSampler
from rpnn.planning.termination import Termination

__all__ = [
    "DEFAULT_BINS",
    "CarRRTStar",
    "CorridorSampler",
    "HeadingRule",
    "check_car_problem",
    "projection",
    "require_car_problem",
]

#: Heading bins of the C-space lookup (validity does not depend on it, only speed).
DEFAULT_BINS = 64
#: Spacing of the densely sampled curve in ``PlanResult.path_xy`` (cells).
PATH_SPACING = 0.25
#: The corridor's default half-width over the footprint's reach plus half the turning
#: radius: 1.6, i.e. 6 cells for the car sets' car, the best of 2.5 / 3.8 / 6 cells in the
#: sweep on training problems (BENCHMARKS.md, "Car guidance: the sweep on training problems").
WIDTH_FACTOR = 1.6
#: Chords per tree edge in ``PlanResult.tree`` (curves drawn as polylines).
TREE_CHORDS = 6


@dataclass(frozen=True)
class CorridorSampler:
    """The point-robot optimal path of the reference point, widened, as a guide.

    The corridor is one more region source of the robust car guidance
    (:mod:`rpnn.planning.car_region`), the same code path as the learned region of
    ``car-rpnn-rrt-star``: the region (the free cells within ``width`` of the oracle's
    path) is repaired (a corridor is connected: the check is all it costs), then sampled
    by :func:`~rpnn.planning.car_region.car_region_sampler`: batches from the corridor
    (restricted to the informed ellipse once solved) with a share that starts at ``b_h``
    and falls while they stop paying, else informed samples. A forward-only car often
    cannot follow the point path's corners; with a fixed share of 0.9 the corridor
    planner solved 77 % of the Dubins set within 2 s against plain RRT*'s 97 %
    (BENCHMARKS.md, "Car-like robots").

    Parameters
    ----------
    bias : float
        The corridor's largest share ``b_h`` of the batches, in ``[0, 1)``.
    width : float or None
        Half-width in cells; ``None`` (or 0): :data:`WIDTH_FACTOR` times the footprint's
        reach plus half the turning
        radius (filled in by :meth:`for_robot`).
    heading : HeadingRule
        The corridor samples' headings: uniform, or along the path's nearest segment
        (``"region"``: either sense; ``"forward"``: the path's, from start to goal).
    repair : RegionRepair
    """

    bias: float = DEFAULT_BIAS
    width: float | None = None
    heading: HeadingRule = field(default_factory=HeadingRule)
    repair: RegionRepair = field(default_factory=RegionRepair)
    name: str = field(default="corridor", init=False)

    def __post_init__(self) -> None:
        if self.width is not None and not self.width >= 0:
            raise ConfigError(f"corridor width must be >= 0 cells (0: the rule), got {self.width}")

    def for_robot(self, robot) -> CorridorSampler:
        """This sampler with the width rule applied for ``robot`` (a given width kept)."""
        if self.width:
            return self
        width = WIDTH_FACTOR * (robot.footprint.reach + 0.5 * robot.turning_radius)
        return dataclasses.replace(self, width=width)

    def bind(self, problem: PlanningProblem):
        from rpnn.oracle import region_mask, shortest_path

        if not self.width:
            raise ConfigError("the corridor's width rule needs the robot: use for_robot(robot)")
        try:
            path = shortest_path(problem).path_xy
        except UnreachableGoalError:  # the reference point alone cannot: sample uniformly
            return UniformSampler().bind(problem)
        mask = region_mask(problem.map.occupancy, path, max(float(self.width), 0.75))
        prob = self.repair.apply(mask, problem).prob
        directions = path_directions(prob > 0, path) if self.heading.name != "uniform" else None
        return car_region_sampler(prob, self.bias, self.heading, directions).bind(problem)


def _inflated_components(occ: np.ndarray, radius: float) -> np.ndarray:
    """8-connected components of the cells a disc of ``radius`` might be centred in.

    A cell is kept when its centre lies more than ``radius + 1/2 - sqrt(1/2)`` from the
    nearest obstacle cell's centre (the map's outside counts as obstacle): every point of
    the cell with clearance ``> radius`` passes, so this over-approximates the disc's free
    space and its connectivity (a necessary condition, never a false "unreachable").
    """
    padded = np.pad(occ, 1, constant_values=True)
    dist = ndimage.distance_transform_edt(~padded)[1:-1, 1:-1]
    keep = dist > radius + 0.5 - math.sqrt(0.5) - 1e-9
    labels, _ = ndimage.label(keep, structure=np.ones((3, 3), dtype=bool))
    return labels


def require_car_problem(problem, planner: str) -> None:
    """Raise :class:`~rpnn.errors.ConfigError` unless ``problem`` is a :class:`CarProblem`
    (what every car planner says to a point problem)."""
    if not isinstance(problem, CarProblem):
        raise ConfigError(
            f"planner {planner!r} plans for a car: give a CarProblem "
            "(rpnn plan --robot car ...), not a point problem"
        )


def check_car_problem(problem: CarProblem) -> None:
    """Raise :class:`~rpnn.errors.UnreachableGoalError` when no path can exist.

    The footprint's inscribed disc travels with its centre; if the start's and the goal's
    centres lie in different components of the free space eroded by that disc, no motion
    of any car joins them. (Passing this test does not promise a path: a failed search
    is then "not found within the budget".)
    """
    fp = problem.robot.footprint
    labels = _inflated_components(problem.map.occupancy, fp.inscribed_radius)
    h, w = labels.shape

    def label(pose) -> int:
        x = pose[0] + fp.offset * math.cos(pose[2])
        y = pose[1] + fp.offset * math.sin(pose[2])
        return int(labels[min(int(y), h - 1), min(int(x), w - 1)])

    a, b = label(problem.start), label(problem.goal)
    if a == 0 or b == 0 or a != b:
        raise UnreachableGoalError(
            "start and goal are not connected in the free space eroded by the footprint's "
            f"inscribed disc (radius {fp.inscribed_radius:g} cells): no path exists for this "
            "robot; widen the passages or use a smaller footprint"
        )


def projection(problem: CarProblem) -> PlanningProblem:
    """The reference point's problem (what position samplers bind to, and a region is
    repaired on).

    Raises
    ------
    InvalidProblemError
        If the reference point is not free or start and goal positions coincide.
    """
    try:
        return PlanningProblem(problem.map, problem.start_xy, problem.goal_xy)
    except InvalidProblemError as err:
        raise InvalidProblemError(
            f"a car planner needs the reference point free and start and goal positions "
            f"that differ (turning on the spot is not supported yet): {err}"
        ) from None


@dataclass(frozen=True, eq=False)
class CarRRTStar:
    """RRT* over car poses with Dubins or Reeds–Shepp steering.

    Parameters
    ----------
    sampler : Sampler
        Where sample *positions* come from (bound to the reference point's problem).
    config : RRTStarConfig
        ``step``: longest curve added at once (arc length, cells); ``goal_radius``: the
        longest free curve to the goal pose that reaches it; ``rewire_factor``: the near
        set holds the ``ceil(f e (1 + 1/3) log n)`` nearest under the steering metric.
    heading : HeadingRule
        Draws the headings of samples whose sampler gives positions alone (``(n, 2)``):
        uniform, whatever its name. A sampler drawing poses ``(n, 3)`` (a region guide,
        :class:`~rpnn.planning.car_region.AlongRegion`) gives its own.
    name : str
    bins : int
        Heading bins of the C-space lookup.

    Examples
    --------
    >>> import numpy as np
    >>> from rpnn.maps import GridMap
    >>> from rpnn.maps.poses import CarProblem, CarRobot, Footprint
    >>> robot = CarRobot(3.0, Footprint.rectangle(2.0, 1.0, 0.5))
    >>> p = CarProblem(GridMap(np.zeros((32, 32), bool)), (5, 5, 0), (25, 25, 1.57), robot)
    >>> res = CarRRTStar().solve(p, np.random.default_rng(0))
    >>> res.solved, res.poses[0].tolist(), res.poses[-1].round(2).tolist()
    (True, [5.0, 5.0, 0.0], [25.0, 25.0, 1.57])
    """

    sampler: Sampler = field(default_factory=UniformSampler)
    config: RRTStarConfig = field(default_factory=RRTStarConfig)
    heading: HeadingRule = field(default_factory=HeadingRule)
    name: str = "car-rrt-star"
    bins: int = DEFAULT_BINS

    def solve(
        self,
        problem: CarProblem,
        rng: np.random.Generator,
        *,
        c_star: float | None = None,
        termination: Termination | None = None,
        record_tree: bool = False,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan from ``problem.start`` to ``problem.goal``.

        Parameters
        ----------
        problem : CarProblem
        rng : numpy.random.Generator
        c_star : float, optional
            The reference cost ``c_ref`` (no exact optimum exists for a car); with it the
            run stops at ``(1 + epsilon) c_ref``.
        termination : Termination, optional
        record_tree : bool
            Keep the tree's curves (as chords) in the result.
        seed : int, optional
            Recorded in the result.

        Returns
        -------
        PlanResult
            ``poses`` holds the waypoints, ``path_xy`` the curves sampled every
            :data:`PATH_SPACING` cells, ``cost`` their exact length;
            ``extras["cspace_build_s"]`` the time spent getting the C-space lookup (counted
            in ``time_s``: its build on a map and footprint's first run in a process, a
            cache lookup afterwards).
        """
        require_car_problem(problem, self.name)
        term = termination or Termination()
        cfg = self.config
        if not isinstance(cfg.neighbours, KNearestRule):
            raise ConfigError(
                f"planner {self.name!r} takes the k nearest under the steering metric; "
                "use KNearestRule() (the radius rule is for the point planners)"
            )
        robot = problem.robot
        kind = st.STEERING_KINDS[robot.steering]
        occ = problem.map.occupancy
        t0 = time.perf_counter()
        check_car_problem(problem)
        fp = robot.footprint.kernel_params()
        tc = time.perf_counter()
        cspace = build_cspace(occ, fp, self.bins)  # cached per map and footprint
        cspace_s = time.perf_counter() - tc
        sampler = self.sampler
        if isinstance(sampler, CorridorSampler):
            sampler = sampler.for_robot(robot)
        draw = sampler.bind(projection(problem)).draw
        coeff = cfg.rewire_factor * math.e * (1.0 + 1.0 / 3.0)
        tree = new_tree(term.max_samples + 1)
        theta = np.zeros(term.max_samples + 1)
        sd = np.zeros(term.max_samples + 2)
        hkey = np.zeros(3 * term.max_samples + 8)
        hid = np.zeros(3 * term.max_samples + 8, dtype=np.int64)
        start = np.array(problem.start)
        goal = np.array(problem.goal)
        target = term.target(c_star)
        stop_at = target if np.isfinite(target) else -np.inf
        r, ds = float(robot.turning_radius), float(robot.check_step)
        done = kernel.add_root(tree, theta, occ, fp, cspace.state, start, goal, kind, r,
                               cfg.goal_radius, ds, stop_at)  # fmt: skip

        def extend(n: int) -> None:
            pts = draw(rng, n, tree.best_cost)
            if pts.shape[1] == 2:  # positions: a region guide draws whole poses (car_region)
                pts = np.column_stack([pts, self.heading.draw(rng, n)])
            kernel.extend(tree, theta, sd, hkey, hid, occ, fp, cspace.state, pts, goal, kind, r,
                          cfg.step, coeff, cfg.goal_radius, ds, stop_at)  # fmt: skip

        first_time, trace_time = grow(tree, extend, done, stop_at, term, cfg.batch, t0)
        elapsed = time.perf_counter() - t0
        res = self._result(problem, tree, theta, kind, target, elapsed, first_time, seed)
        extras = {"steering": robot.steering, "turning_radius": r, "cspace_bins": self.bins,
                  "cspace_build_s": cspace_s}  # fmt: skip
        return dataclasses.replace(
            res,
            trace_time_s=trace_time,
            tree=_tree_chords(tree, theta, kind, r) if record_tree else None,
            extras=extras,
        )

    def _result(self, problem, tree, theta, kind, target, elapsed, first_time, seed):
        best = tree.best_goal
        r = float(problem.robot.turning_radius)
        if best is not None:
            order = [best]
            while tree.parent[order[-1]] >= 0:
                order.append(int(tree.parent[order[-1]]))
            order.reverse()
            poses = np.column_stack([tree.xy[order], theta[order]])
            poses = np.concatenate([poses, np.array(problem.goal)[None]])
            path, cost = curve_through(poses, kind, r)
        else:
            poses, path, cost = np.zeros((0, 3)), np.zeros((0, 2)), math.inf
        trace_samples, trace_cost = tree.trace()
        return PlanResult(
            planner=self.name,
            success=Termination.reached(cost, target),
            cost=cost,
            path_xy=path,
            samples=tree.samples,
            vertices=tree.n_vertices,
            time_s=elapsed,
            first_solution_samples=tree.first_solution,
            first_solution_time_s=first_time,
            target_cost=target,
            seed=seed,
            trace_samples=trace_samples,
            trace_cost=trace_cost,
            poses=poses,
        )


def curve_through(poses: np.ndarray, kind: int, radius: float, spacing: float = PATH_SPACING):
    """The steering curves joining consecutive poses, sampled, and their exact length.

    Parameters
    ----------
    poses : ndarray of shape (K, 3), float64
    kind : int
        :data:`rpnn.geometry.steering.DUBINS` or ``REEDS_SHEPP``.
    radius : float
    spacing : float
        Largest arc length between two returned points.

    Returns
    -------
    path_xy : ndarray of shape (N, 2), float64
        The curve's points from the first pose to the last (joints not repeated).
    length : float
        The sum of the steering lengths.
    """
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    pieces, total = [poses[:1, :2]], 0.0
    for a, b in zip(poses[:-1], poses[1:], strict=True):
        total += st.shortest(kind, *a, *b, radius, types, lengths)
        pieces.append(st.interpolate(*a, types, lengths, radius, spacing)[1:, :2])
    return np.concatenate(pieces), float(total)


def _tree_chords(tree, theta, kind: int, radius: float) -> np.ndarray:
    """Each tree edge's curve as :data:`TREE_CHORDS` chords: ndarray (E * chords, 2, 2)."""
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    out = []
    for v in range(1, tree.n_vertices):
        p = int(tree.parent[v])
        a = (tree.xy[p, 0], tree.xy[p, 1], theta[p])
        b = (tree.xy[v, 0], tree.xy[v, 1], theta[v])
        total = st.shortest(kind, *a, *b, radius, types, lengths)
        pts = np.array([st.pose_at(*a, types, lengths, radius, total * i / TREE_CHORDS)[:2]
                        for i in range(TREE_CHORDS + 1)])  # fmt: skip
        out.append(np.stack([pts[:-1], pts[1:]], axis=1))
    return np.concatenate(out) if out else np.zeros((0, 2, 2))

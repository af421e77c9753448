"""OMPL's RRT*, Informed RRT* and BIT* for car-like robots (optional extra ``rpnn[ompl]``).

:class:`OmplCarPlanner` runs OMPL's C++ planners on a :class:`~rpnn.maps.poses.CarProblem`
with the interface and the :class:`~rpnn.planning.PlanResult` of our
:class:`~rpnn.planning.car.CarRRTStar`: OMPL called from Python with a vectorised numpy
state validity checker, the baseline our compiled car planner is measured against. It is
the point adapter (:mod:`rpnn.planning.ompl.adapter`) in SE(2): the same settings, seeding,
termination, sample counting and goal conventions, reused from there, with these changes.

============================== ================================================================
name                           OMPL planner
============================== ================================================================
``ompl-car-rrt-star``          ``og.RRTstar``
``ompl-car-informed-rrt-star`` ``og.InformedRRTstar`` (informed sampling, tree pruning)
``ompl-car-bit-star``          ``og.BITstar`` (r-disc, 100 samples per batch)
============================== ================================================================

The space
    ``ob.DubinsStateSpace(R)`` (forward only) or ``ob.ReedsSheppStateSpace(R)`` (forward
    and reverse), ``R`` the robot's turning radius in cells, with bounds ``x in [0, W]``,
    ``y in [0, H]``; a state is ``(x, y, yaw)``, the pose convention of
    :mod:`rpnn.maps.poses`. The distance is the steering length (arc length of the
    shortest curve, cells; Dubins: from the first state to the second, not symmetric), so
    OMPL's ``range``, costs and goal radius are arc lengths like ours.
States
    :class:`FootprintChecker`, in numpy: the rule of :mod:`rpnn.geometry.footprint` (free
    iff the closed footprint lies strictly inside ``(0, W) x (0, H)`` and is disjoint from
    every occupied closed cell), one vectorised test per state over the occupied cells of
    the footprint's bounding box (rectangle: separating axes; disc: clamped distances).
    ``tests/test_ompl_car.py`` checks it against the compiled
    :func:`~rpnn.geometry.footprint.pose_is_free_exact`.
Motions
    OMPL's own ``DubinsMotionValidator`` / ``ReedsSheppMotionValidator`` (what
    ``SpaceInformation`` installs for these spaces), wrapped by a Python validator that
    only counts motions and, for BIT*, records them (see "How the counts are measured" in
    the adapter). What they do, verified on OMPL 2.0.1 (``ompl`` wheel) by counting the
    validity checker's calls and locating the states it was given: a motion ``s1 -> s2``
    of steering length ``d`` is cut into ``nd = validSegmentCount(s1, s2)`` pieces, and
    for both spaces that is ``StateSpace``'s ``ceil(d / L)`` (not ``CompoundStateSpace``'s
    maximum over the x-y and heading parts), ``L = getLongestValidSegmentLength() =
    fraction * getMaximumExtent()``, with ``getMaximumExtent()`` the compound SE(2) extent
    ``hypot(W, H) + 0.5 pi`` (not an arc length). The validator checks ``s2`` and the
    states at curve fractions ``j / nd`` (``j = 1 .. nd - 1``, arc length ``j d / nd``,
    the space's ``interpolate`` being uniform in arc length), never ``s1``. Setting the
    fraction to ``check_step / getMaximumExtent()`` (a hair less, so rounding cannot push
    ``L`` above it) therefore checks each motion at ``ceil(d / check_step)`` evenly spaced
    arc lengths after its start, its end included: exactly the rule of our car kernel
    (:func:`rpnn.planning._car_kernel.motion_is_free`) with ``ds =``
    :attr:`~rpnn.maps.poses.CarRobot.check_step`.
The same parameters
    As the point adapter (:func:`~rpnn.planning.ompl.adapter.make_ompl_planner`):
    ``range = spec.rrt.step`` (arc length), goal bias 0, the rewire factor.
    :class:`~rpnn.planning.KNearestRule`: OMPL's ``k = ceil(f e (1 + 1/d) log n)`` with
    ``d = 3``, the k of :class:`~rpnn.planning.car.CarRRTStar` (which, unlike OMPL, also
    caps the near set at ``step``). :class:`~rpnn.planning.RadiusRule` and BIT*: OMPL's
    radius with the factor :func:`~rpnn.planning.ompl.adapter.ompl_rewire_factor` in
    ``d = 3`` (OMPL's ``mu(X)`` is ``getSpaceMeasure() = W H pi``; ``mu(X_free)`` is the
    map's free fraction of it); our car planner has no radius rule to match.
The goal
    RRT* and Informed RRT*: a goal region of radius ``spec.rrt.goal_radius`` in steering
    length (from the state to the goal pose) that only counts a state whose steering curve
    to the exact goal pose is free (checked by the same OMPL motion validator); the curve
    to the goal is appended to the path OMPL returns and the result is the best complete
    path among OMPL's successive best solutions, as in the point adapter (the Informed
    RRT* caveat there holds here too). BIT*: the exact goal state; its path ends there.
Termination, counts, determinism
    The point adapter's :class:`~rpnn.planning.ompl.callbacks.TerminationTracker` (its
    complete path is read as poses and costed as steering lengths by
    :class:`_CarTracker`), the same sample counts, the same seeding from ``rng``.
Speed
    With the k-nearest rule OMPL's own time grows faster than linearly in the samples in
    SE(2) (measured with a trivial validity checker, 500 / 1 000 / 2 000 iterations:
    Dubins 0.8 / 3.8 / 17 s, Reeds–Shepp 1.5 / 3.4 / 9.4 s; the radius rule, 2 000: 1.1 /
    1.6 s): time spent in OMPL's C++, not in our callbacks (``extras["callback_time_s"]``
    says how much of ``time_s`` is ours).
The result
    ``poses``: OMPL's path states ``(K, 3)``, start to the exact goal pose; ``path_xy``:
    the curves between them sampled every :data:`~rpnn.planning.car.PATH_SPACING` cells of
    arc length or less (the space's ``interpolate``); ``cost``: the sum of the space's
    distances between consecutive poses. ``tree`` (``record_tree``): each tree edge's curve
    as :data:`~rpnn.planning.car.TREE_CHORDS` straight chords, shape ``(E * chords, 2,
    2)``, like our car planner's. ``extras["ompl_version"]``: the ``ompl`` package's version.
"""

from __future__ import annotations

import functools
import importlib.metadata
import math
import time
from dataclasses import dataclass, field

import numpy as np

from rpnn.errors import ConfigError
from rpnn.maps.poses import CarProblem, Footprint
from rpnn.planning.car import PATH_SPACING, TREE_CHORDS, check_car_problem, require_car_problem
from rpnn.planning.neighbours import KNearestRule
from rpnn.planning.ompl.adapter import (
    OmplKind,
    make_ompl_planner,
    ompl_budget,
    ompl_quiet,
    ompl_rewire_factor,
    ompl_seed,
    run_tracked,
    samples_per_batch,
)
from rpnn.planning.ompl.bindings import bindings
from rpnn.planning.ompl.callbacks import CallbackStats, TerminationTracker
from rpnn.planning.ompl.planner_data import best_goal_path, bit_tree, states_xy, tree_edges
from rpnn.planning.result import PlanResult
from rpnn.planning.spec import PlannerSpec
from rpnn.planning.termination import Termination

__all__ = [
    "OMPL_CAR_PLANNERS",
    "STEERING_SPACES",
    "CarSpace",
    "FootprintChecker",
    "OmplCarPlanner",
    "car_space",
    "read_pose",
]

#: OMPL's car planners by registry name.
OMPL_CAR_PLANNERS: dict[str, OmplKind] = {
    "ompl-car-rrt-star": OmplKind("RRTstar", sampler="uniform poses in the map's box"),
    "ompl-car-informed-rrt-star": OmplKind(
        "InformedRRTstar", sampler="uniform poses, then OMPL's informed set; tree pruning"
    ),
    "ompl-car-bit-star": OmplKind("BITstar", batched=True, sampler="batches of 100, informed"),
}
#: OMPL's state space and motion validator of each steering
#: (:data:`rpnn.maps.poses.STEERINGS`), classes of ``ompl.base``.
STEERING_SPACES = {
    "dubins": ("DubinsStateSpace", "DubinsMotionValidator"),
    "reeds-shepp": ("ReedsSheppStateSpace", "ReedsSheppMotionValidator"),
}


def read_pose(s) -> tuple[float, float, float]:
    """An SE(2) state as ``(x, y, theta)``."""
    return s.getX(), s.getY(), s.getYaw()


class FootprintChecker:
    """Whether a footprint is free at a pose: numpy, one vectorised test per pose.

    The rule of :mod:`rpnn.geometry.footprint`: free iff the closed footprint lies strictly
    inside ``(0, W) x (0, H)`` and is disjoint from every occupied closed cell square. The
    cells tested are the occupied ones whose square meets the footprint's bounding box
    (``np.nonzero`` of that window), all at once: a rectangle by the separating-axis test
    along its heading and across it (the box already overlaps every such cell along
    ``x`` and ``y``), a disc by the distance from its centre to each square's closest
    point. A zero gap is contact.

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
    footprint : Footprint

    Examples
    --------
    >>> occ = np.zeros((8, 8), dtype=bool); occ[4, 4] = True
    >>> free = FootprintChecker(occ, Footprint.rectangle(2.0, 1.0))
    >>> free(2.0, 2.0, 0.0), free(4.5, 4.5, 0.3), free(0.9, 2.0, 0.0)
    (True, False, False)
    """

    def __init__(self, occ: np.ndarray, footprint: Footprint):
        self.occ = np.ascontiguousarray(occ, dtype=np.bool_)
        self.h, self.w = self.occ.shape
        self.disc = footprint.kind == "disc"
        _, self.front, self.back, self.hw = (float(v) for v in footprint.kernel_params())

    def __call__(self, x: float, y: float, theta: float) -> bool:
        if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(theta)):
            return False
        c, s = math.cos(theta), math.sin(theta)
        if self.disc:
            return self._disc(x + self.front * c, y + self.front * s)
        # the bounding box: centre m ahead of the reference point, half extents ex, ey
        front, back, hw = self.front, self.back, self.hw
        m, a = 0.5 * (front - back), 0.5 * (front + back)
        ac, as_ = abs(c), abs(s)
        bx, by = x + m * c, y + m * s
        ex, ey = a * ac + hw * as_, a * as_ + hw * ac
        rows, cols, r0, c0 = self._occupied(bx - ex, bx + ex, by - ey, by + ey)
        if rows is None:
            return False
        if rows.size == 0:
            return True
        dx = cols + (c0 + 0.5 - x)  # the squares' centres relative to the reference point
        dy = rows + (r0 + 0.5 - y)
        du = dx * c + dy * s  # ... along the heading
        dv = dy * c - dx * s  # ... across it
        e = 0.5 * (ac + as_)  # a unit square's half extent along either body axis
        hit = (du - e <= front) & (du + e >= -back) & (dv - e <= hw) & (dv + e >= -hw)
        return not bool(hit.any())

    def _disc(self, cx: float, cy: float) -> bool:
        r = self.hw
        rows, cols, r0, c0 = self._occupied(cx - r, cx + r, cy - r, cy + r)
        if rows is None:
            return False
        if rows.size == 0:
            return True
        px = np.clip(cx - c0, cols, cols + 1.0) + c0  # each square's point closest to the centre
        py = np.clip(cy - r0, rows, rows + 1.0) + r0
        return not bool((((px - cx) ** 2 + (py - cy) ** 2) <= r * r).any())

    def _occupied(self, xmin: float, xmax: float, ymin: float, ymax: float):
        """The occupied cells whose closed square meets the box, as ``(rows, cols)``
        relative to the window's corner ``(r0, c0)``; ``rows`` is ``None`` when the box
        touches or leaves the open map rectangle."""
        if not (xmin > 0.0 and ymin > 0.0 and xmax < self.w and ymax < self.h):
            return None, None, 0, 0
        c0 = max(math.ceil(xmin) - 1, 0)
        c1 = min(math.floor(xmax), self.w - 1)
        r0 = max(math.ceil(ymin) - 1, 0)
        r1 = min(math.floor(ymax), self.h - 1)
        rows, cols = np.nonzero(self.occ[r0 : r1 + 1, c0 : c1 + 1])
        return rows, cols, r0, c0


class _Curves:
    """Steering curves of one OMPL space on pose arrays: lengths, points along them."""

    def __init__(self, space):
        self.space = space
        self._a, self._b, self._out = space.allocState(), space.allocState(), space.allocState()

    def state(self, pose, s=None):
        s = self.space.allocState() if s is None else s
        s.setX(float(pose[0]))
        s.setY(float(pose[1]))
        s.setYaw(float(pose[2]))
        return s

    def distance(self, p, q) -> float:
        return float(self.space.distance(self.state(p, self._a), self.state(q, self._b)))

    def length(self, poses: np.ndarray) -> float:
        """Sum of the steering lengths between consecutive poses."""
        return float(sum(self.distance(p, q) for p, q in zip(poses[:-1], poses[1:])))

    def along(self, p, q, fractions) -> np.ndarray:
        """The poses at ``fractions`` (of arc length) of the curve ``p -> q``: (N, 3)."""
        a, b, out = self.state(p, self._a), self.state(q, self._b), self._out
        rows = []
        for t in fractions:
            self.space.interpolate(a, b, float(t), out)
            rows.append(read_pose(out))
        return np.asarray(rows, dtype=np.float64).reshape(-1, 3)

    def dense(self, poses: np.ndarray, spacing: float) -> np.ndarray:
        """The curves through ``poses`` at arc-length spacing ``<= spacing``: (N, 3), the
        first and last pose exact, joints not repeated."""
        pieces = [poses[:1]]
        for p, q in zip(poses[:-1], poses[1:]):
            n = max(math.ceil(self.distance(p, q) / spacing), 1)
            pieces.append(self.along(p, q, np.arange(1, n) / n))
            pieces.append(q[None])
        return np.concatenate(pieces)

    def chords(self, edges: np.ndarray, n: int) -> np.ndarray:
        """Each edge ``[pose_a, pose_b]`` of (E, 2, 3) as ``n`` chords: (E * n, 2, 2)."""
        out = []
        t = np.arange(n + 1) / n
        for p, q in edges:
            pts = self.along(p, q, t)[:, :2]
            out.append(np.stack([pts[:-1], pts[1:]], axis=1))
        return np.concatenate(out) if out else np.zeros((0, 2, 2))


class _CarTracker(TerminationTracker):
    """The adapter's termination tracker with RRT*'s complete path read as poses and
    costed as steering lengths (the curve to the goal pose included)."""

    def __init__(self, *args, curves: _Curves, **kwargs):
        super().__init__(*args, **kwargs)
        self.curves = curves

    def goal_path(self):
        poses = best_goal_path(self.planner, self.si, self.goal, read=read_pose)
        return None if poses is None else (poses, self.curves.length(poses))


def _state_checker(free: FootprintChecker, stats: CallbackStats):
    def is_valid(s) -> bool:
        t = time.perf_counter()
        ok = free(s.getX(), s.getY(), s.getYaw())
        stats.states += 1
        stats.time_s += time.perf_counter() - t
        return ok

    return is_valid


@functools.cache
def _callback_classes():
    """``(CountingMotionValidator, CurveGoal)``, built when the bindings are there."""
    ob, _, _ = bindings()

    class CountingMotionValidator(ob.MotionValidator):
        """OMPL's own motion validator of the space (``inner``), counted; with
        ``parents`` (a dict) every free motion ``s1 -> s2`` is recorded as
        ``parents[pose2] = pose1`` (BIT*'s tree, as in the point adapter). Not timed:
        the state checks inside time themselves, the rest is OMPL's."""

        def __init__(self, si, inner, stats: CallbackStats, parents: dict | None):
            super().__init__(si)
            self._inner = inner
            self._stats = stats
            self._parents = parents

        def checkMotion(self, s1, s2):
            ok = self._inner.checkMotion(s1, s2)
            self._stats.motions += 1
            if ok and self._parents is not None:
                self._parents[read_pose(s2)] = read_pose(s1)
            return bool(ok)

    class CurveGoal(ob.GoalSampleableRegion):
        """The goal poses within steering length ``radius`` whose curve to the goal pose
        is free.

        ``distanceGoal`` is the steering length from the state to the goal, except that a
        state within ``radius`` whose curve is blocked is put just outside it (as the
        point adapter's ``VisibleGoal``). The only sample is the goal pose (the informed
        sampler's focus). Its own time excludes the curve check (whose state checks time
        themselves).
        """

        def __init__(self, si, space, inner, goal_state, radius: float, stats: CallbackStats):
            super().__init__(si)
            self.setThreshold(radius)
            self._space = space
            self._inner = inner
            self._goal = goal_state
            self._pose = read_pose(goal_state)
            self._r = float(radius)
            self._outside = float(radius) * (1.0 + 1e-9) + 1e-9
            self._stats = stats

        def distanceGoal(self, s):
            t = time.perf_counter()
            d = float(self._space.distance(s, self._goal))
            st = self._stats
            st.goal += 1
            st.time_s += time.perf_counter() - t
            if d <= self._r and not self._inner.checkMotion(s, self._goal):
                d = self._outside
            return d

        def sampleGoal(self, s):
            s.setX(self._pose[0])
            s.setY(self._pose[1])
            s.setYaw(self._pose[2])

        def maxSampleCount(self):
            return 1

    return CountingMotionValidator, CurveGoal


@dataclass(eq=False)
class CarSpace:
    """The OMPL space of a car problem with its validity checks (:func:`car_space`);
    holding it keeps alive every Python object OMPL calls back into.

    Attributes
    ----------
    space : ob.DubinsStateSpace or ob.ReedsSheppStateSpace
    si : ob.SpaceInformation
        Set up: the numpy state checker, the counting wrapper of OMPL's motion validator.
    inner : ob.DubinsMotionValidator or ob.ReedsSheppMotionValidator
        OMPL's motion validator (the goal region checks its curve with it).
    curves : _Curves
        Lengths and points of the space's curves on pose arrays.
    check_step : float
        The robot's :attr:`~rpnn.maps.poses.CarRobot.check_step`.
    longest : float
        OMPL's ``getLongestValidSegmentLength()`` (``<= check_step``).
    keep : tuple
        The bounds and the motion validator, which OMPL refers to.
    """

    space: object
    si: object
    inner: object
    curves: _Curves
    check_step: float
    longest: float
    keep: tuple


def car_space(problem: CarProblem, stats: CallbackStats, parents: dict | None = None) -> CarSpace:
    """The SE(2) space of ``problem`` (module notes, "The space", "States", "Motions").

    Parameters
    ----------
    problem : CarProblem
    stats : CallbackStats
        Where the state checker and the motion validator count (and time) themselves.
    parents : dict, optional
        Given: every free motion is recorded in it (BIT*).
    """
    ob, _, _ = bindings()
    robot = problem.robot
    occ = np.ascontiguousarray(problem.map.occupancy, dtype=np.bool_)
    h, w = occ.shape
    space_cls, validator_cls = STEERING_SPACES[robot.steering]
    space = getattr(ob, space_cls)(float(robot.turning_radius))
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, 0.0)
    bounds.setHigh(0, float(w))
    bounds.setLow(1, 0.0)
    bounds.setHigh(1, float(h))
    space.setBounds(bounds)
    ds = float(robot.check_step)
    # a fraction of the compound extent hypot(W, H) + pi / 2, a hair under ds after rounding
    space.setLongestValidSegmentFraction(ds / space.getMaximumExtent() * (1.0 - 1e-12))
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(_state_checker(FootprintChecker(occ, robot.footprint), stats))
    inner = getattr(ob, validator_cls)(si)  # OMPL's own; ours only counts around it
    mv_cls, _ = _callback_classes()
    motion_validator = mv_cls(si, inner, stats, parents)
    si.setMotionValidator(motion_validator)
    si.setup()
    longest = float(space.getLongestValidSegmentLength())
    if not longest <= ds:  # pragma: no cover - the fraction is set just below ds
        raise AssertionError(f"OMPL's longest valid segment {longest} > check step {ds}")
    return CarSpace(space=space, si=si, inner=inner, curves=_Curves(space), check_step=ds,
                    longest=longest, keep=(bounds, motion_validator))  # fmt: skip


@dataclass(frozen=True, eq=False)
class OmplCarPlanner:
    """One of OMPL's planners on a car problem, with our parameters, termination, result.

    Parameters
    ----------
    name : str
        One of :data:`OMPL_CAR_PLANNERS`.
    spec : PlannerSpec
        ``spec.rrt`` gives step (OMPL's range, arc length), rewire factor, neighbour rule
        and goal radius (steering length).

    Raises
    ------
    ConfigError
        Unknown name, or the ``ompl`` package is not installed.

    Examples
    --------
    >>> from rpnn.maps import GridMap
    >>> from rpnn.maps.poses import CarProblem, CarRobot, Footprint
    >>> robot = CarRobot(3.0, Footprint.rectangle(2.0, 1.0, 0.5))
    >>> p = CarProblem(GridMap(np.zeros((32, 32), bool)), (5, 5, 0), (25, 25, 1.57), robot)
    >>> res = OmplCarPlanner("ompl-car-bit-star").solve(p, np.random.default_rng(0))
    >>> res.solved, res.poses[0].tolist(), res.poses[-1].round(2).tolist()
    (True, [5.0, 5.0, 0.0], [25.0, 25.0, 1.57])
    """

    name: str
    spec: PlannerSpec = field(default_factory=PlannerSpec)

    def __post_init__(self) -> None:
        if self.name not in OMPL_CAR_PLANNERS:
            raise ConfigError(
                f"unknown OMPL car planner {self.name!r}; valid: {', '.join(OMPL_CAR_PLANNERS)}"
            )
        bindings()

    @property
    def kind(self) -> OmplKind:
        """This planner's row of :data:`OMPL_CAR_PLANNERS`."""
        return OMPL_CAR_PLANNERS[self.name]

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
        """Plan from ``problem.start`` to ``problem.goal`` with OMPL.

        Parameters
        ----------
        problem : CarProblem
        rng : numpy.random.Generator
            One integer is drawn from it to seed OMPL's generators.
        c_star : float, optional
            The problem's reference cost ``c_ref``; with it the run stops at
            ``termination.target(c_star)`` and ``success`` means reaching that cost.
        termination : Termination, optional
            Defaults to the paper's (epsilon 0.03, 5 000 samples).
        record_tree : bool
            Keep the tree's curves (as chords) in the result.
        seed : int, optional
            Recorded in the result.

        Returns
        -------
        PlanResult
            ``poses``, ``path_xy`` and ``cost`` as the module notes say; ``extras`` holds
            the callback time and counts of the point adapter, ``ompl_version``,
            ``steering``, ``turning_radius``, ``check_step`` and OMPL's
            ``longest_valid_segment``.

        Raises
        ------
        ConfigError
            When ``problem`` is not a :class:`~rpnn.maps.poses.CarProblem`.
        UnreachableGoalError
            When no path can exist (:func:`~rpnn.planning.car.check_car_problem`).
        """
        require_car_problem(problem, self.name)
        check_car_problem(problem)
        term = termination or Termination()
        seed_ompl = ompl_seed(rng)
        with ompl_quiet():
            return self._solve(problem, term, c_star, record_tree, seed, seed_ompl)

    # ------------------------------------------------------------------ internals

    def _solve(self, problem, term, c_star, record_tree, seed, seed_ompl) -> PlanResult:
        ob, _, ou = bindings()
        cfg, kind, robot = self.spec.rrt, self.kind, problem.robot
        batched = kind.batched
        occ = problem.map.occupancy
        target = term.target(c_star)
        stats = CallbackStats()
        ou.RNG.setSeed(seed_ompl)  # before any generator of this run exists

        parents: dict | None = {} if batched else None
        cs = car_space(problem, stats, parents)
        space, si, inner, curves, ds = cs.space, cs.si, cs.inner, cs.curves, cs.check_step
        _, goal_cls = _callback_classes()
        start, goal = np.array(problem.start), np.array(problem.goal)
        start_state, goal_state = curves.state(start), curves.state(goal)
        pdef = ob.ProblemDefinition(si)
        pdef.addStartState(start_state)
        if batched:
            goal_region = ob.GoalState(si)
            goal_region.setState(goal_state)
            goal_region.setThreshold(cfg.goal_radius)
        else:
            goal_region = goal_cls(si, space, inner, goal_state, cfg.goal_radius, stats)
        pdef.setGoal(goal_region)
        objective = ob.PathLengthOptimizationObjective(si)
        if np.isfinite(target):
            slack = 0.0 if batched else cfg.goal_radius  # RRT*: the curve to the goal is extra
            objective.setCostThreshold(ob.Cost(max(target - slack, 0.0)))
        pdef.setOptimizationObjective(objective)

        free_fraction = float((~occ).sum()) / occ.size
        k_nearest = isinstance(cfg.neighbours, KNearestRule) and not batched
        dim = int(si.getStateDimension())
        rewire = (
            cfg.rewire_factor
            if k_nearest
            else ompl_rewire_factor(cfg.rewire_factor, free_fraction, dim)
        )
        planner = make_ompl_planner(kind, si, cfg.step, rewire, term, k_nearest)
        planner.setProblemDefinition(pdef)
        planner.setup()

        tracker = _CarTracker(
            planner, si, goal, target, term, stats, bit=batched,
            budget=ompl_budget(kind, term), per_batch=samples_per_batch(term), curves=curves,
        )  # fmt: skip
        elapsed = run_tracked(planner, tracker)

        samples = tracker.samples()
        poses = tracker.best_path
        edges = None
        if batched:
            # No PlannerData for BIT* (the point adapter's reason): the tree is the motions.
            edges, vertices = bit_tree(parents)
            pd_vertices = None
            poses = None
            if pdef.hasExactSolution():
                poses = states_xy(pdef.getSolutionPath(), read=read_pose)
                if not np.allclose(poses[-1], goal, rtol=0.0, atol=1e-9):  # pragma: no cover
                    poses = None
                else:
                    poses[-1] = goal
        else:
            pd = ob.PlannerData(si)
            planner.getPlannerData(pd)
            if record_tree:
                edges = tree_edges(pd, read=read_pose)
            vertices = int(pd.numEdges()) + int(pd.numStartVertices())
            pd_vertices = int(pd.numVertices())
            del pd
        planner.clear()
        tree = None
        if record_tree:
            tree = curves.chords(edges.reshape(-1, 2, 3), TREE_CHORDS)
        if poses is None:
            poses, path, cost = np.zeros((0, 3)), np.zeros((0, 2)), math.inf
        else:
            path = curves.dense(poses, PATH_SPACING)[:, :2]
            cost = curves.length(poses)
        trace_samples, trace_cost, trace_time = tracker.trace_arrays(cost)
        extras = {
            "callback_time_s": stats.time_s,
            "state_checks": stats.states,
            "motion_checks": stats.motions,
            "goal_checks": stats.goal,
            "ompl_rewire_factor": rewire,
            "ompl_k_nearest": k_nearest,
            "ompl_seed": seed_ompl,
            "ompl_version": importlib.metadata.version("ompl"),
            "steering": robot.steering,
            "turning_radius": float(robot.turning_radius),
            "check_step": ds,
            "longest_valid_segment": cs.longest,
        }
        if pd_vertices is not None:
            extras["planner_data_vertices"] = pd_vertices
        return PlanResult(
            planner=self.name,
            success=Termination.reached(cost, target),
            cost=cost,
            path_xy=path,
            samples=samples,
            vertices=vertices,
            time_s=elapsed,
            first_solution_samples=tracker.first_samples,
            first_solution_time_s=tracker.first_time,
            target_cost=target,
            seed=seed,
            trace_samples=trace_samples,
            trace_cost=trace_cost,
            trace_time_s=trace_time,
            tree=tree,
            extras=extras,
            poses=poses,
        )

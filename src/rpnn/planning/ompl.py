"""OMPL's planners on our problems, side by side with ours (optional extra ``rpnn[ompl]``).

:class:`OmplPlanner` runs OMPL's C++ RRT*, Informed RRT* and BIT* (the ``ompl`` PyPI
bindings, 2.x) on exactly the problem our :class:`~rpnn.planning.RRTStar` solves, with the
same interface (``solve(problem, rng, *, c_star, termination, record_tree, seed)``) and the
same :class:`~rpnn.planning.PlanResult`, so benchmarks can put them in one table.

=========================  =================================================================
name                       OMPL planner
=========================  =================================================================
``ompl-rrt-star``          ``og.RRTstar``
``ompl-informed-rrt-star`` ``og.InformedRRTstar`` (informed sampling, tree pruning)
``ompl-bit-star``          ``og.BITstar`` (r-disc, 100 samples per batch)
``ompl-region-rrt-star``   ``og.RRTstar`` that may only use ``spec.region`` (MPT's protocol)
=========================  =================================================================

The same problem
    ``RealVectorStateSpace(2)`` with bounds ``x in [0, W]``, ``y in [0, H]`` (cell units).
    A state is valid when :func:`rpnn.geometry.point_is_free` says so. Motions are checked
    by a :class:`ompl.base.MotionValidator` subclass that calls our exact
    :func:`rpnn.geometry.segment_is_free` once per motion (the bindings allow subclassing
    it), so OMPL and our planner accept exactly the same edges; no discretisation
    (``DiscreteMotionValidator``) is involved. (RRT* checks only motions; the state
    checker sees the start, BIT* also every sample.)
The region variant
    ``ompl-region-rrt-star`` plans on ``occupancy | ~region`` (the cells holding the start
    and the goal are added to the region): a state is valid only in a free region cell
    and a motion only when it stays inside the region, tested exactly by the same segment
    test (MPT checks the same with discretised states).
The same parameters
    ``range`` = ``spec.rrt.step``; goal bias 0 (our uniform sampler has none); neighbours
    by ``spec.rrt.neighbours``. :class:`~rpnn.planning.KNearestRule`: OMPL's ``k_nearest``
    with the same rewire factor, so the same ``k = ceil(f e (1 + 1/d) log n)`` (OMPL does not
    cap the k nearest at ``range`` as ours does). :class:`~rpnn.planning.RadiusRule`
    (``use_k_nearest`` off): OMPL's rewire radius is
    ``min(range, f (2 (1 + 1/d) mu(X) / zeta_d)^(1/d) (log n / n)^(1/d))`` over the whole
    space ``mu(X) = W H``, ours ``min(step, f gamma* (log n / n)^(1/2))`` with Karaman &
    Frazzoli's ``gamma* = 2 (1 + 1/d)^(1/d) (mu(X_free) / zeta_d)^(1/d)``; OMPL is given the
    rewire factor ``f sqrt(2 mu(X_free) / mu(X))`` (:func:`ompl_rewire_factor`), which makes
    the two radii equal for every ``n`` (``mu(X_free)`` is the map's free area for every
    variant, the region one included, as for our planners). BIT* keeps the radius rule
    whatever the config, with the same factor (its radius has OMPL's form too), and has no
    ``range``.
The goal
    RRT*: a goal region of radius ``spec.rrt.goal_radius`` around the goal that, like ours,
    only counts a vertex when its segment to the exact goal is free; the path OMPL returns
    ends at that vertex and the final segment to the goal is appended. OMPL ranks goal
    vertices by cost-to-come alone (ours by cost-to-come plus the final segment), so the
    result is the best *complete* path (cost including the final segment) among the
    successive best solutions OMPL held during the run. BIT* samples the exact goal state
    as a vertex: its path ends at the goal. Caveat for Informed RRT*: OMPL's informed
    sampler takes the goal state as a focus but OMPL's best cost (which stops up to
    ``goal_radius`` short of the goal) as the ellipse's diameter, so its informed set can
    be smaller than the true one and can cut off the optimum; with a large goal radius it
    may converge worse than OMPL's plain RRT*.
Termination
    A :class:`ompl.base.PlannerTerminationCondition` built from one Python function, checked
    by OMPL before every iteration: stop after ``termination.max_samples`` samples, at the
    time limit, or as soon as the complete path reaches ``(1 + epsilon) c*``. The objective
    (``PathLengthOptimizationObjective``) also gets a cost threshold: ``(1 + epsilon) c*``
    for BIT*, whose cost is the complete path's, and ``(1 + epsilon) c* - goal_radius`` for
    RRT* (a cost-to-come that guarantees the target whatever the final segment).

How the counts are measured
    ``samples``: RRT* and Informed RRT*: OMPL's iterations (``numIterations()``), one sample
    each, drawn in the whole bounding box (ours draws in free space only, so at equal
    samples OMPL adds fewer vertices). BIT*: ``numBatches() * 100``, counting only batches
    whose search ran (the batch that would pass the budget is stopped before it is
    searched); a budget that is not a multiple of 100 is rounded down to one.
    ``vertices``: RRT*: tree vertices from :class:`ompl.base.PlannerData` (``numEdges() +
    1``). BIT*: ``getPlannerData`` is not called, because OMPL's BIT* keeps every sample it
    exports alive until the process exits (a static set in ``ImplicitGraph``), and with
    them our space and callbacks; BIT* adds exactly the motions it finds free, so the
    motion validator records them and ``vertices`` is one more than the number of distinct
    motion targets (vertices BIT* prunes later still count; the tree edges for
    ``record_tree`` come from the same record). ``first_solution_samples`` /
    ``first_solution_time_s`` and the trace: the termination function sees every change of
    the planner's ``bestCost()`` (the bindings expose neither progress properties nor an
    intermediate-solution callback); for RRT* it then reads the best goal vertex's path
    from ``PlannerData`` to add the final segment. ``time_s``: wall time of
    ``planner.solve`` (set-up excluded), Python callbacks included;
    ``extras["callback_time_s"]`` is the time spent inside our Python callbacks (state
    validity, motion validity, goal distance, termination and its trace bookkeeping), so
    ``time_s - callback_time_s`` approximates OMPL's own C++ time (the cost of crossing
    from C++ into Python is not inside either bracket and counts as C++ time).

Determinism
    OMPL draws every generator's seed from one process-wide seed generator. Each
    :meth:`OmplPlanner.solve` calls ``ompl.util.RNG.setSeed`` with a seed drawn from
    ``rng`` before it builds the space and the planner. OMPL logs an error when the seed
    is set after the first generator exists, but reseeds the generator anyway (OMPL
    1.6/2.0 ``RandomNumbers.cpp``), so every run builds its generators from that seed:
    the same ``rng`` state gives the same result, in any order and any number of runs in
    one process (tested). OMPL's console output is switched off while ``solve`` runs.
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass, field

import numpy as np

from rpnn.errors import ConfigError, InvalidProblemError
from rpnn.geometry import path_length, point_is_free, segment_is_free
from rpnn.maps.grid import PlanningProblem
from rpnn.planning.neighbours import KNearestRule
from rpnn.planning.result import PlanResult
from rpnn.planning.spec import PlannerSpec
from rpnn.planning.termination import Termination


@dataclass(frozen=True)
class OmplKind:
    """One OMPL planner as data: which class runs, how it is configured, what it samples.

    Parameters
    ----------
    ompl_class : str
        The class of ``ompl.geometric``: ``"RRTstar"``, ``"InformedRRTstar"`` or
        ``"BITstar"``.
    batched : bool
        Whether it samples in batches (BIT*): the budget counts batches, the goal is the
        exact goal state, the radius rule is used whatever the config, no ``range``.
    region : bool
        Whether it may only use ``spec.region`` (plans on ``occupancy | ~region``).
    sampler : str
        What it samples, for the registry.
    """

    ompl_class: str
    batched: bool = False
    region: bool = False
    sampler: str = "uniform"


#: The OMPL planners by registry name.
OMPL_PLANNERS: dict[str, OmplKind] = {
    "ompl-rrt-star": OmplKind("RRTstar"),
    "ompl-informed-rrt-star": OmplKind(
        "InformedRRTstar", sampler="uniform, then OMPL's informed set; tree pruning"
    ),
    "ompl-bit-star": OmplKind("BITstar", batched=True, sampler="batches of 100, informed"),
    "ompl-region-rrt-star": OmplKind(
        "RRTstar", region=True, sampler="uniform over the region's free cells only"
    ),
}
#: BIT* samples per batch (OMPL's default).
BIT_SAMPLES_PER_BATCH = 100


def ompl_rewire_factor(rewire_factor: float, free_fraction: float, dim: int = 2) -> float:
    """OMPL's rewire factor that gives the rewire radius of our ``rewire_factor``.

    OMPL's radius constant is ``f (2 (1 + 1/d) mu(X) / zeta_d)^(1/d)``, ours
    ``f 2 (1 + 1/d)^(1/d) (mu(X_free) / zeta_d)^(1/d)``; their ratio is
    ``(2^(d-1) mu(X_free) / mu(X))^(1/d)``.

    Parameters
    ----------
    rewire_factor : float
        Our factor (``RRTStarConfig.rewire_factor``).
    free_fraction : float
        ``mu(X_free) / mu(X)``, in ``(0, 1]``.
    dim : int

    Examples
    --------
    >>> round(ompl_rewire_factor(1.0, 0.5), 12)
    1.0
    """
    return float(rewire_factor * (2.0 ** (dim - 1) * free_fraction) ** (1.0 / dim))


@functools.cache
def _bindings():
    """OMPL's ``base``, ``geometric`` and ``util`` modules, imported on first use.

    Not at import time: the optional extra costs nothing to a run that plans without it,
    and a process that never builds an OMPL planner never loads its bindings.

    Raises
    ------
    ConfigError
        If the bindings are not installed (the message names the extra).
    """
    try:
        from ompl import base as ob
        from ompl import geometric as og
        from ompl import util as ou
    except ImportError:
        raise ConfigError(
            "the OMPL planners need the OMPL Python bindings (package 'ompl'); "
            "install the optional extra: pip install 'rpnn[ompl]'"
        ) from None
    return ob, og, ou


@dataclass
class _Stats:
    """Time spent in our Python callbacks and how often each ran."""

    time_s: float = 0.0
    states: int = 0
    motions: int = 0
    goal: int = 0
    terminations: int = 0


@functools.cache
def _classes():
    ob, _, _ = _bindings()
    """The OMPL subclasses (built once, when the bindings are there)."""

    class SegmentMotionValidator(ob.MotionValidator):
        """One exact :func:`segment_is_free` call per motion.

        With ``parents`` (a dict), every free motion ``s1 -> s2`` is also recorded as
        ``parents[s2] = s1``: BIT* adds exactly the edges it finds free (see
        :func:`_bit_tree`).
        """

        def __init__(self, si, occ: np.ndarray, stats: _Stats, parents: dict | None):
            super().__init__(si)
            self._occ = occ
            self._stats = stats
            self._parents = parents

        def checkMotion(self, s1, s2):
            t = time.perf_counter()
            x1, y1, x2, y2 = s1[0], s1[1], s2[0], s2[1]
            ok = segment_is_free(self._occ, x1, y1, x2, y2)
            if ok and self._parents is not None:
                self._parents[(x2, y2)] = (x1, y1)
            st = self._stats
            st.motions += 1
            st.time_s += time.perf_counter() - t
            return bool(ok)

    class VisibleGoal(ob.GoalSampleableRegion):
        """The goal disc of radius ``threshold``, counting only points that see the goal.

        ``distanceGoal`` is the Euclidean distance, except that a point inside the disc
        whose segment to the goal is blocked is put just outside it (OMPL's ``isSatisfied``
        is ``distanceGoal <= threshold``); the cost-to-go heuristic
        ``max(0, distanceGoal - threshold)`` stays a lower bound. The only sample is the
        goal state itself (the informed sampler's focus).
        """

        def __init__(self, si, occ: np.ndarray, goal_xy, radius: float, stats: _Stats):
            super().__init__(si)
            self.setThreshold(radius)
            self._occ = occ
            self._gx, self._gy = float(goal_xy[0]), float(goal_xy[1])
            self._r = float(radius)
            self._outside = float(radius) * (1.0 + 1e-9) + 1e-9
            self._stats = stats

        def distanceGoal(self, s):
            t = time.perf_counter()
            x, y = s[0], s[1]
            d = math.hypot(x - self._gx, y - self._gy)
            if d <= self._r and not segment_is_free(self._occ, x, y, self._gx, self._gy):
                d = self._outside
            st = self._stats
            st.goal += 1
            st.time_s += time.perf_counter() - t
            return d

        def sampleGoal(self, s):
            s[0] = self._gx
            s[1] = self._gy

        def maxSampleCount(self):
            return 1

    return SegmentMotionValidator, VisibleGoal


def _touching_cells(x: float, y: float) -> tuple[list[int], list[int]]:
    """Rows and columns of the cells whose closed square holds ``(x, y)``."""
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
        rows, cols = _touching_cells(x, y)
        for r in rows:
            for c in cols:
                if 0 <= r < h and 0 <= c < w:
                    keep[r, c] = True
    return np.ascontiguousarray(occ | ~keep)


@dataclass(frozen=True, eq=False)
class OmplPlanner:
    """One of OMPL's planners with our problem, parameters, termination and result.

    Parameters
    ----------
    name : str
        One of :data:`OMPL_PLANNERS`.
    spec : PlannerSpec
        ``spec.rrt`` gives step, rewire factor and goal radius; ``spec.region`` is required
        by ``ompl-region-rrt-star``.

    Raises
    ------
    ConfigError
        Unknown name, missing region, or the ``ompl`` package is not installed.

    Examples
    --------
    >>> import numpy as np
    >>> from rpnn.maps import GridMap, PlanningProblem
    >>> occ = np.zeros((64, 64), dtype=bool); occ[:56, 32] = True
    >>> problem = PlanningProblem(GridMap(occ), (10.5, 5.5), (50.5, 5.5))
    >>> res = OmplPlanner("ompl-rrt-star").solve(problem, np.random.default_rng(0))
    >>> res.solved, res.path_xy[0].tolist(), res.path_xy[-1].tolist()
    (True, [10.5, 5.5], [50.5, 5.5])
    """

    name: str
    spec: PlannerSpec = field(default_factory=PlannerSpec)

    def __post_init__(self) -> None:
        if self.name not in OMPL_PLANNERS:
            raise ConfigError(
                f"unknown OMPL planner {self.name!r}; valid: {', '.join(OMPL_PLANNERS)}"
            )
        if self.kind.region:
            self.spec.need_region(self.name)
        _bindings()

    @property
    def kind(self) -> OmplKind:
        """This planner's row of :data:`OMPL_PLANNERS`."""
        return OMPL_PLANNERS[self.name]

    @property
    def _is_bit(self) -> bool:
        return self.kind.batched

    def solve(
        self,
        problem: PlanningProblem,
        rng: np.random.Generator,
        *,
        c_star: float | None = None,
        termination: Termination | None = None,
        record_tree: bool = False,
        seed: int | None = None,
    ) -> PlanResult:
        """Plan from ``problem.start_xy`` to ``problem.goal_xy`` with OMPL.

        Parameters
        ----------
        problem : PlanningProblem
        rng : numpy.random.Generator
            One integer is drawn from it to seed OMPL's generators.
        c_star : float, optional
            Optimal cost; with it the run stops at ``(1 + epsilon) c*`` and ``success``
            means reaching that cost.
        termination : Termination, optional
            Defaults to the paper's (epsilon 0.03, 5 000 samples).
        record_tree : bool
            Keep the tree's edges in the result (for plots).
        seed : int, optional
            Recorded in the result.

        Returns
        -------
        PlanResult
            ``extras`` holds ``callback_time_s`` and call counts (see the module notes).
        """
        _, _, ou = _bindings()
        term = termination or Termination()
        ompl_seed = int(rng.integers(1, 2**31))
        log_level = ou.getLogLevel()
        ou.setLogLevel(ou.LOG_NONE)
        try:
            return self._solve(problem, term, c_star, record_tree, seed, ompl_seed)
        finally:
            ou.setLogLevel(log_level)

    # ------------------------------------------------------------------ internals

    def _solve(self, problem, term, c_star, record_tree, seed, ompl_seed) -> PlanResult:
        ob, _, ou = _bindings()
        cfg = self.spec.rrt
        occ = problem.map.occupancy
        if self.kind.region:
            occ = region_occupancy(problem, self.spec.region)
        occ = np.ascontiguousarray(occ, dtype=np.bool_)
        h, w = occ.shape
        start, goal = problem.start, problem.goal
        target = term.target(c_star)
        stats = _Stats()
        motion_validator_cls, goal_cls = _classes()

        ou.RNG.setSeed(ompl_seed)  # before any generator of this run exists
        space = ob.RealVectorStateSpace(2)
        bounds = ob.RealVectorBounds(2)
        bounds.setLow(0, 0.0)
        bounds.setHigh(0, float(w))
        bounds.setLow(1, 0.0)
        bounds.setHigh(1, float(h))
        space.setBounds(bounds)
        si = ob.SpaceInformation(space)

        def is_valid(s) -> bool:
            t = time.perf_counter()
            ok = point_is_free(occ, s[0], s[1])
            stats.states += 1
            stats.time_s += time.perf_counter() - t
            return bool(ok)

        si.setStateValidityChecker(is_valid)
        bit_parents: dict | None = {} if self._is_bit else None
        motion_validator = motion_validator_cls(si, occ, stats, bit_parents)
        si.setMotionValidator(motion_validator)
        si.setup()

        start_state = space.allocState()
        start_state[0], start_state[1] = float(start[0]), float(start[1])
        pdef = ob.ProblemDefinition(si)
        pdef.addStartState(start_state)
        if self._is_bit:
            goal_state = space.allocState()
            goal_state[0], goal_state[1] = float(goal[0]), float(goal[1])
            goal_region = ob.GoalState(si)
            goal_region.setState(goal_state)
            goal_region.setThreshold(cfg.goal_radius)
        else:
            goal_region = goal_cls(si, occ, goal, cfg.goal_radius, stats)
        pdef.setGoal(goal_region)
        objective = ob.PathLengthOptimizationObjective(si)
        if np.isfinite(target):
            slack = 0.0 if self._is_bit else cfg.goal_radius
            objective.setCostThreshold(ob.Cost(max(target - slack, 0.0)))
        pdef.setOptimizationObjective(objective)

        map_occ = problem.map.occupancy  # the map's free space, as our planners use
        free_fraction = float((~map_occ).sum()) / map_occ.size
        k_nearest = isinstance(cfg.neighbours, KNearestRule) and not self._is_bit
        # OMPL's k-nearest constant is ours for the same factor; its radius needs converting
        rewire = (
            cfg.rewire_factor if k_nearest else ompl_rewire_factor(cfg.rewire_factor, free_fraction)
        )
        planner = self._make_planner(si, cfg, rewire, term, k_nearest)
        planner.setProblemDefinition(pdef)
        planner.setup()

        tracker = _Tracker(
            planner, si, goal, target, term, stats, bit=self._is_bit, budget=self._budget(term)
        )
        t0 = time.perf_counter()
        tracker.t0 = t0
        ptc = ob.PlannerTerminationCondition(tracker)
        planner.solve(ptc)
        elapsed = time.perf_counter() - t0
        tracker.observe(elapsed)  # a change in the very last iteration (RRT* may break itself)

        samples = tracker.samples()
        path = tracker.best_path
        if self._is_bit:
            # No PlannerData for BIT*: OMPL's BIT* getPlannerData keeps every sample it
            # exports alive until the process exits (a static set in ImplicitGraph), and
            # with it our space and Python callbacks. Its tree is rebuilt from the motions.
            tree, vertices = _bit_tree(bit_parents)
            pd_vertices = None
            if pdef.hasExactSolution():
                path = _states_xy(pdef.getSolutionPath())
                if not np.array_equal(path[-1], goal):  # pragma: no cover - ends at the goal
                    path = None
        else:
            pd = ob.PlannerData(si)
            planner.getPlannerData(pd)
            tree = _tree_edges(pd) if record_tree else None
            vertices = int(pd.numEdges()) + int(pd.numStartVertices())
            pd_vertices = int(pd.numVertices())
            del pd
        planner.clear()
        if not record_tree:
            tree = None
        if path is None:
            path, cost = np.zeros((0, 2)), math.inf
        else:
            cost = path_length(path)
        trace_samples = np.asarray(tracker.trace_samples, dtype=np.int64)
        trace_cost = np.asarray(tracker.trace_cost, dtype=np.float64)
        trace_time = np.asarray(tracker.trace_time, dtype=np.float64)
        if len(trace_cost) and np.isfinite(cost) and abs(trace_cost[-1] - cost) <= 1e-9:
            trace_cost[-1] = cost  # OMPL's summed cost vs ours, to the last bit
        extras = {
            "callback_time_s": stats.time_s,
            "state_checks": stats.states,
            "motion_checks": stats.motions,
            "goal_checks": stats.goal,
            "ompl_rewire_factor": rewire,
            "ompl_k_nearest": k_nearest,
            "ompl_seed": ompl_seed,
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
        )

    def _budget(self, term: Termination) -> int:
        """Sample budget in the planner's unit (iterations, or BIT* batches)."""
        if self._is_bit:
            return max(term.max_samples // self._samples_per_batch(term), 1)
        return term.max_samples

    @staticmethod
    def _samples_per_batch(term: Termination) -> int:
        return min(BIT_SAMPLES_PER_BATCH, term.max_samples)

    def _make_planner(self, si, cfg, rewire: float, term: Termination, k_nearest: bool):
        _, og, _ = _bindings()
        cls = getattr(og, self.kind.ompl_class)
        if self._is_bit:
            planner = cls(si, self.kind.ompl_class)
            planner.setUseKNearest(False)
            planner.setRewireFactor(rewire)
            planner.setSamplesPerBatch(self._samples_per_batch(term))
            return planner
        planner = cls(si)
        planner.setRange(cfg.step)
        planner.setGoalBias(0.0)
        planner.setKNearest(k_nearest)
        planner.setRewireFactor(rewire)
        return planner


class _Tracker:
    """The termination function: counts samples, watches the best cost, keeps the trace.

    OMPL calls it before every iteration (RRT*: one sample; BIT*: one edge or a new batch).
    """

    def __init__(self, planner, si, goal, target, term, stats, *, bit: bool, budget: int):
        self.planner = planner
        self.si = si
        self.goal = np.asarray(goal, dtype=np.float64)
        self.stop_cost = target if np.isfinite(target) else -math.inf
        self.time_limit = term.time_limit_s
        self.stats = stats
        self.bit = bit
        self.budget = budget
        self.per_batch = min(BIT_SAMPLES_PER_BATCH, term.max_samples)
        self.t0 = 0.0
        self.last_ompl_cost = math.inf
        self.best_cost = math.inf
        self.best_path: np.ndarray | None = None
        self.first_samples: int | None = None
        self.first_time: float | None = None
        self.trace_samples: list[int] = []
        self.trace_cost: list[float] = []
        self.trace_time: list[float] = []
        self.reached = False

    def samples(self) -> int:
        if self.bit:
            return min(int(self.planner.numBatches()), self.budget) * self.per_batch
        return int(self.planner.numIterations())

    def __call__(self) -> bool:
        t = time.perf_counter()
        self.observe(t - self.t0)
        if self.bit:
            n = int(self.planner.numBatches())
            over = n > self.budget
        else:
            n = int(self.planner.numIterations())
            over = n >= self.budget
        # like ours, the time limit is looked at once at least one sample is in
        late = self.time_limit is not None and n > 0 and t - self.t0 > self.time_limit
        done = self.reached or over or late
        st = self.stats
        st.terminations += 1
        st.time_s += time.perf_counter() - t
        return done

    def observe(self, now: float) -> None:
        """Record a change of the planner's best cost."""
        c = float(self.planner.bestCost().value())
        if not math.isfinite(c) or c == self.last_ompl_cost:
            return
        self.last_ompl_cost = c
        if self.bit:
            full, path = c, None
        else:
            path = self._best_goal_path()
            if path is None:  # pragma: no cover - bestCost finite means a goal vertex exists
                return
            full = path_length(path)
        if not full < self.best_cost:
            return
        self.best_cost = full
        self.best_path = path
        n = self.samples()
        if self.first_samples is None:
            self.first_samples = n
            self.first_time = now
        self.trace_samples.append(n)
        self.trace_cost.append(full)
        self.trace_time.append(now)
        if full <= self.stop_cost:
            self.reached = True

    def _best_goal_path(self) -> np.ndarray | None:
        """Root-to-goal-vertex path of RRT*'s best goal vertex, plus the exact goal."""
        ob, _, _ = _bindings()
        pd = ob.PlannerData(self.si)
        self.planner.getPlannerData(pd)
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
        if np.array_equal(path[-1], self.goal):
            return path
        return np.concatenate([path, self.goal[None]])


def _states_xy(path) -> np.ndarray:
    n = path.getStateCount()
    out = np.empty((n, 2))
    for i in range(n):
        s = path.getState(i)
        out[i, 0], out[i, 1] = s[0], s[1]
    return out


def _bit_tree(parents: dict) -> tuple[np.ndarray, int]:
    """BIT*'s tree from its free motions: edges (E, 2, 2) and the vertex count ``E + 1``.

    BIT* checks a motion only when adding it would improve the target's cost-to-come
    (the heuristic edge cost is the true one for path length), so every free motion
    ``s1 -> s2`` becomes ``s2``'s parent edge; the last one recorded is the parent.
    Vertices BIT* prunes later are still counted.
    """
    if not parents:
        return np.zeros((0, 2, 2)), 1
    child = np.asarray(list(parents.keys()), dtype=np.float64)
    parent = np.asarray(list(parents.values()), dtype=np.float64)
    return np.stack([parent, child], axis=1), len(parents) + 1


def _tree_edges(pd) -> np.ndarray:
    """Tree edges ``[[x0, y0], [x1, y1]]`` of planner data: ndarray (E, 2, 2)."""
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

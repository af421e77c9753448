"""OMPL's planners on our problems, side by side with ours (optional extra ``rpnn[ompl]``).

:class:`OmplPlanner` runs OMPL's C++ RRT*, Informed RRT* and BIT* (the ``ompl`` PyPI
bindings, 2.x) on exactly the problem our :class:`~rpnn.planning.RRTStar` solves, with the
same interface (``solve(problem, rng, *, c_star, termination, record_tree, seed)``) and the
same :class:`~rpnn.planning.PlanResult`, so benchmarks can put them in one table. The
notes below hold for the whole package: the OMPL objects are built in
:mod:`~rpnn.planning.ompl.problem`, the callbacks OMPL calls live in
:mod:`~rpnn.planning.ompl.callbacks`, and paths and trees are read back by
:mod:`~rpnn.planning.ompl.planner_data`.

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

import contextlib
import math
import time
from dataclasses import dataclass, field

import numpy as np

from rpnn.errors import ConfigError
from rpnn.geometry import path_length
from rpnn.maps.grid import PlanningProblem
from rpnn.planning.neighbours import KNearestRule
from rpnn.planning.ompl.bindings import bindings
from rpnn.planning.ompl.callbacks import CallbackStats, TerminationTracker
from rpnn.planning.ompl.planner_data import bit_tree, states_xy, tree_edges
from rpnn.planning.ompl.problem import pose_problem
from rpnn.planning.ompl.region import region_occupancy
from rpnn.planning.result import PlanResult
from rpnn.planning.spec import PlannerSpec
from rpnn.planning.termination import Termination

__all__ = ["BIT_SAMPLES_PER_BATCH", "OMPL_PLANNERS", "OmplKind", "OmplPlanner",
           "make_ompl_planner", "ompl_budget", "ompl_quiet", "ompl_rewire_factor",
           "ompl_seed", "run_tracked", "samples_per_batch"]  # fmt: skip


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


def ompl_seed(rng: np.random.Generator) -> int:
    """The seed of OMPL's generators for one run, drawn from ``rng`` (module notes,
    "Determinism"); pass it to ``ompl.util.RNG.setSeed`` before the run's space exists."""
    return int(rng.integers(1, 2**31))


@contextlib.contextmanager
def ompl_quiet():
    """OMPL's console output off inside the block (restored after)."""
    _, _, ou = bindings()
    log_level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        yield
    finally:
        ou.setLogLevel(log_level)


def samples_per_batch(term: Termination) -> int:
    """BIT*'s samples per batch under ``term``."""
    return min(BIT_SAMPLES_PER_BATCH, term.max_samples)


def ompl_budget(kind: OmplKind, term: Termination) -> int:
    """Sample budget in the planner's unit (iterations, or BIT* batches)."""
    if kind.batched:
        return max(term.max_samples // samples_per_batch(term), 1)
    return term.max_samples


def make_ompl_planner(kind: OmplKind, si, step: float, rewire: float, term: Termination,
                      k_nearest: bool):  # fmt: skip
    """The OMPL planner of ``kind`` on ``si`` with our settings (module notes, "The same
    parameters"): range ``step``, goal bias 0, k-nearest or radius, the rewire factor;
    BIT*: radius rule, :func:`samples_per_batch`, no range."""
    _, og, _ = bindings()
    cls = getattr(og, kind.ompl_class)
    if kind.batched:
        planner = cls(si, kind.ompl_class)
        planner.setUseKNearest(False)
        planner.setRewireFactor(rewire)
        planner.setSamplesPerBatch(samples_per_batch(term))
        return planner
    planner = cls(si)
    planner.setRange(step)
    planner.setGoalBias(0.0)
    planner.setKNearest(k_nearest)
    planner.setRewireFactor(rewire)
    return planner


def run_tracked(planner, tracker: TerminationTracker) -> float:
    """``planner.solve`` stopped by ``tracker``; the wall time of the solve (seconds)."""
    ob, _, _ = bindings()
    t0 = time.perf_counter()
    tracker.t0 = t0
    ptc = ob.PlannerTerminationCondition(tracker)
    planner.solve(ptc)
    elapsed = time.perf_counter() - t0
    tracker.observe(elapsed)  # a change in the very last iteration (RRT* may break itself)
    return elapsed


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
        bindings()

    @property
    def kind(self) -> OmplKind:
        """This planner's row of :data:`OMPL_PLANNERS`."""
        return OMPL_PLANNERS[self.name]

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
        term = termination or Termination()
        seed_ompl = ompl_seed(rng)
        with ompl_quiet():
            return self._solve(problem, term, c_star, record_tree, seed, seed_ompl)

    # ------------------------------------------------------------------ internals

    def _solve(self, problem, term, c_star, record_tree, seed, ompl_seed) -> PlanResult:
        ob, _, ou = bindings()
        cfg = self.spec.rrt
        occ = problem.map.occupancy
        if self.kind.region:
            occ = region_occupancy(problem, self.spec.region)
        occ = np.ascontiguousarray(occ, dtype=np.bool_)
        start, goal = problem.start, problem.goal
        target = term.target(c_star)
        batched = self.kind.batched
        stats = CallbackStats()
        ou.RNG.setSeed(ompl_seed)  # before any generator of this run exists
        posed = pose_problem(occ, start, goal, cfg.goal_radius, target, stats, batched=batched)
        si, pdef = posed.si, posed.pdef

        map_occ = problem.map.occupancy  # the map's free space, as our planners use
        free_fraction = float((~map_occ).sum()) / map_occ.size
        k_nearest = isinstance(cfg.neighbours, KNearestRule) and not batched
        # OMPL's k-nearest constant is ours for the same factor; its radius needs converting
        rewire = (
            cfg.rewire_factor if k_nearest else ompl_rewire_factor(cfg.rewire_factor, free_fraction)
        )
        planner = make_ompl_planner(self.kind, si, cfg.step, rewire, term, k_nearest)
        planner.setProblemDefinition(pdef)
        planner.setup()

        tracker = TerminationTracker(
            planner, si, goal, target, term, stats, bit=batched,
            budget=ompl_budget(self.kind, term), per_batch=samples_per_batch(term),
        )  # fmt: skip
        elapsed = run_tracked(planner, tracker)

        samples = tracker.samples()
        path = tracker.best_path
        if batched:
            # No PlannerData for BIT*: OMPL's BIT* getPlannerData keeps every sample it
            # exports alive until the process exits (a static set in ImplicitGraph), and
            # with it our space and Python callbacks. Its tree is rebuilt from the motions.
            tree, vertices = bit_tree(posed.bit_parents)
            pd_vertices = None
            if pdef.hasExactSolution():
                path = states_xy(pdef.getSolutionPath())
                if not np.array_equal(path[-1], goal):  # pragma: no cover - ends at the goal
                    path = None
        else:
            pd = ob.PlannerData(si)
            planner.getPlannerData(pd)
            tree = tree_edges(pd) if record_tree else None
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
        trace_samples, trace_cost, trace_time = tracker.trace_arrays(cost)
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

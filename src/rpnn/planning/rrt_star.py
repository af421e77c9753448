"""RRT* (Karaman & Frazzoli 2011) with a pluggable sampler.

One planner class; RRT*, Informed RRT*, RPNN-RRT* and RPNN-Informed-RRT* differ only in
the :mod:`~rpnn.planning.samplers` object they are given. Each iteration draws a sample,
steers from its nearest vertex by at most ``step``, picks the cheapest collision-free
parent among its near vertices (ChooseParent) and reroutes those vertices through the new
one where that is shorter (Rewire). One departure from Karaman & Frazzoli's Algorithm 6:
when the motion from the nearest vertex is blocked, the steered point is still added if
another near vertex sees it (they drop the sample). Behind a corner or in a gap the
nearest vertex is often hidden while a near one is not, and the spiral and maze families
need those samples (BENCHMARKS.md, "Robust guidance"). Wherever the nearest vertex sees
the new point the iteration is the textbook one. The near vertices are
the ``ceil(k_rrt log n)`` nearest within ``step`` (:class:`KNearestRule`, the default) or
those within ``min(gamma (log n / n)^(1/2), step)`` (:class:`RadiusRule`); see
:mod:`rpnn.planning.neighbours`. A vertex within ``goal_radius`` of
the goal that sees the goal joins the goal set; a solution is such a vertex's path plus
the final segment to the exact goal, so a path's cost is never below ``c*``.

The loop over samples is compiled (:mod:`rpnn.planning._rrt_kernel`); samples are drawn in
small vectorised batches, so an informed sampler sees a new best cost within at most
``batch`` samples.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np

from rpnn.errors import ConfigError
from rpnn.geometry import path_length
from rpnn.maps.grid import PlanningProblem
from rpnn.planning import _rrt_kernel as kernel
from rpnn.planning.neighbours import KNearestRule, NeighbourRule, RadiusRule
from rpnn.planning.result import PlanResult
from rpnn.planning.samplers import Sampler, UniformSampler
from rpnn.planning.termination import Termination


@dataclass(frozen=True)
class RRTStarConfig:
    """RRT* parameters.

    The defaults were chosen by the sweep ``benchmarks/sweep_rrt_params.py`` (BENCHMARKS.md)
    over step 5-40, goal radius step/2 or step and rewire factor 1-3 on 70 CEMP test
    problems x 3 seeds: step 20 with goal radius 20 gave the ground-truth-region planner
    100 % success within 5 000 samples (uniform RRT* 71 %; shorter steps fail on the
    long CEMP paths, longer ones cost region runs success in the zigzag family).

    Parameters
    ----------
    step : float
        Maximum steer length in cells (OMPL's ``range``).
    rewire_factor : float
        ``gamma = rewire_factor * gamma*`` for the radius rule, ``k_rrt = rewire_factor *
        e (1 + 1/d)`` for the k-nearest rule (> 1 keeps asymptotic optimality).
    goal_radius : float
        Vertices this close to the goal (with a free segment to it) reach it.
    batch : int
        Samples drawn per vectorised batch.
    neighbours : KNearestRule or RadiusRule
        Which vertices are near a new one (:mod:`rpnn.planning.neighbours`).
    """

    step: float = 20.0
    rewire_factor: float = 1.5
    goal_radius: float = 20.0
    batch: int = 64
    neighbours: NeighbourRule = field(default_factory=KNearestRule)

    def __post_init__(self) -> None:
        for name in ("step", "rewire_factor", "goal_radius"):
            if not getattr(self, name) > 0:
                raise ConfigError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.batch < 1:
            raise ConfigError(f"batch must be at least 1, got {self.batch}")
        if not isinstance(self.neighbours, (KNearestRule, RadiusRule)):
            raise ConfigError(
                f"neighbours must be KNearestRule() or RadiusRule(), got {self.neighbours!r}"
            )


def grow(tree, extend, done: bool, stop_at: float, term: Termination, batch: int, t0: float):
    """Feed ``extend(n)`` batches of at most ``batch`` samples until the tree's best cost
    reaches ``stop_at``, the sample budget is spent or the time limit passes (the loop of
    every RRT* of this package, point or car).

    Returns
    -------
    first_time : float or None
        Seconds since ``t0`` when the first solution appeared.
    trace_time : ndarray of shape (T,), float64
        The time of each trace point: the end of its batch (the kernels keep no clock).
    """
    first_time = 0.0 if tree.first_solution is not None else None
    trace_time = [0.0] * tree.trace_len
    while not done and tree.samples < term.max_samples:
        extend(min(batch, term.max_samples - tree.samples))
        trace_time += [time.perf_counter() - t0] * (tree.trace_len - len(trace_time))
        if first_time is None and tree.first_solution is not None:
            first_time = time.perf_counter() - t0
        done = tree.best_cost <= stop_at
        if term.time_limit_s is not None and time.perf_counter() - t0 > term.time_limit_s:
            break
    return first_time, np.asarray(trace_time, dtype=np.float64)


@dataclass(frozen=True, eq=False)
class RRTStar:
    """RRT* with a sampler.

    Parameters
    ----------
    sampler : Sampler
        Where samples come from (see :mod:`rpnn.planning.samplers`).
    config : RRTStarConfig
    name : str
        Name reported in results.

    Examples
    --------
    >>> import numpy as np
    >>> from rpnn.maps import GridMap, PlanningProblem
    >>> occ = np.zeros((64, 64), dtype=bool); occ[:56, 32] = True
    >>> problem = PlanningProblem(GridMap(occ), (10.5, 5.5), (50.5, 5.5))
    >>> res = RRTStar(UniformSampler()).solve(problem, np.random.default_rng(0))
    >>> res.solved, res.path_xy[0].tolist(), res.path_xy[-1].tolist()
    (True, [10.5, 5.5], [50.5, 5.5])
    """

    sampler: Sampler = field(default_factory=UniformSampler)
    config: RRTStarConfig = field(default_factory=RRTStarConfig)
    name: str = "rrt-star"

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
        """Plan from ``problem.start_xy`` to ``problem.goal_xy``.

        Parameters
        ----------
        problem : PlanningProblem
        rng : numpy.random.Generator
            Source of every sample.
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
        """
        term = termination or Termination()
        cfg = self.config
        occ = problem.map.occupancy
        t0 = time.perf_counter()
        draw = self.sampler.bind(problem).draw
        rule, coeff = cfg.neighbours.kernel_args(cfg.rewire_factor, float((~occ).sum()))
        tree = kernel.new_tree(term.max_samples + 1)
        start, goal = problem.start, problem.goal
        target = term.target(c_star)
        stop_at = target if np.isfinite(target) else -np.inf
        done = kernel.add_root(
            tree, occ, start[0], start[1], goal[0], goal[1], cfg.goal_radius, stop_at
        )

        def extend(n: int) -> None:
            pts = draw(rng, n, tree.best_cost)
            kernel.extend(
                tree, occ, pts, goal[0], goal[1], cfg.step, rule, coeff, cfg.goal_radius, stop_at
            )

        first_time, trace_time = grow(tree, extend, done, stop_at, term, cfg.batch, t0)
        elapsed = time.perf_counter() - t0
        result = self._result(problem, tree, target, elapsed, first_time, record_tree, seed)
        return dataclasses.replace(result, trace_time_s=trace_time)

    def _result(self, problem, tree, target, elapsed, first_time, record_tree, seed):
        best = tree.best_goal
        if best is not None:
            path = tree.path_to(best, problem.goal)
            cost = path_length(path)
        else:
            path, cost = np.zeros((0, 2)), math.inf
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
            tree=tree.edges() if record_tree else None,
        )

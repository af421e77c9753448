"""The Python callbacks OMPL calls while it plans: state validity, motion validity, the goal
region and the termination condition, each timing itself into one :class:`CallbackStats`.

The classes that subclass OMPL's (:class:`ompl.base.MotionValidator`,
:class:`ompl.base.GoalSampleableRegion`) are built by :func:`callback_classes` on the
first OMPL planner, so importing this module does not load the bindings.
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass

import numpy as np

from rpnn.geometry import path_length, point_is_free, segment_is_free
from rpnn.planning.ompl.bindings import bindings
from rpnn.planning.ompl.planner_data import best_goal_path
from rpnn.planning.termination import Termination

__all__ = ["CallbackStats", "TerminationTracker", "callback_classes", "state_checker"]


@dataclass
class CallbackStats:
    """Time spent in our Python callbacks and how often each ran."""

    time_s: float = 0.0
    states: int = 0
    motions: int = 0
    goal: int = 0
    terminations: int = 0


def state_checker(occ: np.ndarray, stats: CallbackStats):
    """The state validity function: :func:`rpnn.geometry.point_is_free` on ``occ`` (H, W)."""

    def is_valid(s) -> bool:
        t = time.perf_counter()
        ok = point_is_free(occ, s[0], s[1])
        stats.states += 1
        stats.time_s += time.perf_counter() - t
        return bool(ok)

    return is_valid


@functools.cache
def callback_classes():
    """``(SegmentMotionValidator, VisibleGoal)``, the OMPL subclasses (built once, when the
    bindings are there)."""
    ob, _, _ = bindings()

    class SegmentMotionValidator(ob.MotionValidator):
        """One exact :func:`segment_is_free` call per motion.

        With ``parents`` (a dict), every free motion ``s1 -> s2`` is also recorded as
        ``parents[s2] = s1``: BIT* adds exactly the edges it finds free (see
        :func:`rpnn.planning.ompl.planner_data.bit_tree`).
        """

        def __init__(self, si, occ: np.ndarray, stats: CallbackStats, parents: dict | None):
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

        def __init__(self, si, occ: np.ndarray, goal_xy, radius: float, stats: CallbackStats):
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


class TerminationTracker:
    """The termination function: counts samples, watches the best cost, keeps the trace.

    OMPL calls it before every iteration (RRT*: one sample; BIT*: one edge or a new batch).

    Parameters
    ----------
    planner : og.RRTstar, og.InformedRRTstar or og.BITstar
    si : ob.SpaceInformation
    goal : array_like of shape (2,)
    target : float
        Stop once the complete path costs at most this (``inf``: never).
    term : Termination
        Gives the time limit.
    stats : CallbackStats
    bit : bool
        BIT*: samples are counted in batches, and its best cost is the complete path's.
    budget : int
        Iterations (RRT*) or batches (BIT*) to run.
    per_batch : int
        BIT* samples per batch.
    """

    def __init__(self, planner, si, goal, target: float, term: Termination,
                 stats: CallbackStats, *, bit: bool, budget: int, per_batch: int):  # fmt: skip
        self.planner = planner
        self.si = si
        self.goal = np.asarray(goal, dtype=np.float64)
        self.stop_cost = target if np.isfinite(target) else -math.inf
        self.time_limit = term.time_limit_s
        self.stats = stats
        self.bit = bit
        self.budget = budget
        self.per_batch = per_batch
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

    def goal_path(self) -> tuple[np.ndarray, float] | None:
        """RRT*'s complete best path (its best goal vertex's path, the final segment to
        the goal appended) and that path's cost; ``None`` while it holds no goal vertex.

        The one place that knows the state space: the car adapter
        (:mod:`rpnn.planning.ompl.car`) overrides it for poses and steering curves.
        """
        path = best_goal_path(self.planner, self.si, self.goal)
        return None if path is None else (path, path_length(path))

    def trace_arrays(self, cost: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The trace ``(samples, cost, time_s)`` as arrays; the last cost is set to the
        result's ``cost`` when the two agree to 1e-9 (OMPL's summed cost vs ours, to the
        last bit)."""
        samples = np.asarray(self.trace_samples, dtype=np.int64)
        costs = np.asarray(self.trace_cost, dtype=np.float64)
        times = np.asarray(self.trace_time, dtype=np.float64)
        if len(costs) and np.isfinite(cost) and abs(costs[-1] - cost) <= 1e-9:
            costs[-1] = cost
        return samples, costs, times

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
            found = self.goal_path()
            if found is None:  # pragma: no cover - bestCost finite means a goal vertex exists
                return
            path, full = found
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

"""Hybrid A* for car-like robots: the classical lattice-search baseline of the SE(2)
planners.

:class:`HybridAStar` is the search of Dolgov et al. (2008), as Nav2's Smac Hybrid-A*
planner runs it, on a :class:`~rpnn.maps.poses.CarProblem`:

* **nodes** are continuous poses ``(x, y, theta)``, closed per cell of the grid over
  ``(row, col, heading bin)`` (``bins`` headings over ``[0, 2 pi)``): the first node
  expanded in a grid cell closes it, and while it is open a cell keeps its cheapest node;
* **successors** are arc motion primitives of arc length ``primitive_length``: left,
  straight and right at the turning radius, forwards, and backwards too for a
  Reeds–Shepp car. Each is checked for the footprint every ``check_step`` of arc length
  with the C-space lookup of :mod:`rpnn.planning.cspace` (the checker of every car
  planner here, :func:`rpnn.planning._car_kernel.motion_is_free`);
* **the goal** is reached by an *analytic expansion*, the Dubins / Reeds–Shepp curve from
  an expanded node to the goal pose, checked the same way: at the start, every
  ``expansion_interval`` expansions, and at every expansion whose steering distance to the goal is
  at most ``goal_radius``; curves longer than ``max_analytic`` are not tried (Nav2's
  ``analytic_expansion_max_length``);
* **the heuristic** is ``max(steering distance to the goal without obstacles, holonomic
  distance with obstacles)``, weighted by ``weight`` in ``f = g + weight h``. The
  holonomic part is an 8-connected grid Dijkstra from the goal over the cells where the
  footprint's inscribed disc may be centred (the free space eroded by the disc, as
  :func:`rpnn.planning.car.check_car_problem` sorts it), read at the footprint's centre
  and divided by ``sqrt(1 + (offset / R)^2)``, since the centre moves at most that much
  faster than the reference point. It is not a strict lower bound (cell centres, the
  octile metric's up to 8 % excess), which the weight makes moot anyway.

The search cost ``g`` multiplies backward arc length by ``reverse_penalty`` and adds
``switch_penalty`` cells at each change of direction; the reported cost is always the
path's true arc length. Hybrid A* is not anytime: by default it returns at its first
solution. With ``anytime=True`` it keeps expanding and keeps the cheapest analytic
completion (pruning nodes whose length plus steering distance cannot beat it) until the
termination's target cost, budget or time limit, or until the open list is empty.

A result's ``samples`` are the expansions (what ``Termination.max_samples`` bounds),
``vertices`` the nodes generated; ``poses`` are the start, the expanded nodes of the
path and the goal, consecutive ones joined by their steering curve (a primitive arc
turns less than half a circle, so it *is* the shortest curve between its ends).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from rpnn.errors import ConfigError, UnreachableGoalError
from rpnn.geometry import steering as st
from rpnn.maps.poses import CarProblem
from rpnn.planning import _hybrid_kernel as kernel
from rpnn.planning.car import (
    DEFAULT_BINS,
    TREE_CHORDS,
    _inflated_components,
    check_car_problem,
    curve_through,
    require_car_problem,
)
from rpnn.planning.cspace import build_cspace
from rpnn.planning.result import PlanResult
from rpnn.planning.termination import Termination

__all__ = ["HybridAStar", "HybridAStarConfig", "motion_primitives"]

_FIRST_CAPACITY = 1 << 14  # nodes allocated at first; doubled as the search grows


@dataclass(frozen=True)
class HybridAStarConfig:
    """Settings of :class:`HybridAStar` (defaults from ``benchmarks/hybrid_sweep.py`` on
    the tuning sets, ``reports/bench/hybrid-sweep/``).

    Parameters
    ----------
    bins : int
        Heading bins of the closed-set grid over ``[0, 2 pi)`` (>= 4).
    primitive_length : float
        Arc length of a motion primitive, cells (> 0; less than half a turning circle).
    expansion_interval : int
        An analytic expansion is tried every ``expansion_interval`` expansions (>= 1).
    heuristic_weight : float
        Heuristic weight in ``f = g + weight h`` (> 0; 1: plain A*).
    goal_radius : float
        Cells: every expansion within this steering distance of the goal tries the
        analytic expansion.
    max_analytic : float
        Cells: longest analytic expansion tried (``inf``: any).
    reverse_penalty : float
        Factor on backward arc length in the search cost (>= 1; Reeds–Shepp only).
    switch_penalty : float
        Cells added to the search cost at each change of direction (>= 0).
    anytime : bool
        Keep searching for cheaper analytic completions after the first solution.
    batch : int
        Expansions per call of the compiled search (the clock is read between calls).
    cspace_bins : int
        Heading bins of the C-space lookup (speed only; shared with the car RRT*'s cache).
    """

    bins: int = 72
    primitive_length: float = 1.5
    expansion_interval: int = 1
    heuristic_weight: float = 1.5
    goal_radius: float = 20.0
    max_analytic: float = math.inf
    reverse_penalty: float = 1.5
    switch_penalty: float = 0.0
    anytime: bool = False
    batch: int = 64
    cspace_bins: int = DEFAULT_BINS

    def __post_init__(self) -> None:
        checks = (
            ("bins", self.bins >= 4 and float(self.bins).is_integer(), "an integer >= 4"),
            ("primitive_length", self.primitive_length > 0, "> 0 cells"),
            ("expansion_interval", self.expansion_interval >= 1
             and float(self.expansion_interval).is_integer(), "an integer >= 1"),
            ("heuristic_weight", self.heuristic_weight > 0, "> 0"),
            ("goal_radius", self.goal_radius >= 0, ">= 0 cells"),
            ("max_analytic", self.max_analytic > 0, "> 0 cells"),
            ("reverse_penalty", self.reverse_penalty >= 1, ">= 1"),
            ("switch_penalty", self.switch_penalty >= 0, ">= 0 cells"),
            ("batch", self.batch >= 1, ">= 1"),
            ("cspace_bins", self.cspace_bins >= 1, ">= 1"),
        )  # fmt: skip
        for name, ok, what in checks:
            if not ok:
                raise ConfigError(f"Hybrid A* {name} must be {what}, got {getattr(self, name)!r}")
        object.__setattr__(self, "bins", int(self.bins))
        object.__setattr__(self, "expansion_interval", int(self.expansion_interval))


def motion_primitives(length: float, reverse: bool) -> np.ndarray:
    """The arcs a node expands into: left, straight, right; forwards (then backwards).

    Returns
    -------
    ndarray of shape (3, 2) or (6, 2), float64
        Segment type (:data:`~rpnn.geometry.steering.SEG_LEFT`, ``SEG_STRAIGHT``,
        ``SEG_RIGHT``) and signed arc length (negative: backwards).
    """
    segs = (st.SEG_LEFT, st.SEG_STRAIGHT, st.SEG_RIGHT)
    signs = (1.0, -1.0) if reverse else (1.0,)
    return np.array([[seg, sign * length] for sign in signs for seg in segs], dtype=np.float64)


def holonomic_field(problem: CarProblem) -> tuple[np.ndarray, tuple[int, int]]:
    """The grid distance from the goal's footprint centre over the eroded free space.

    Returns
    -------
    field : ndarray of shape (H, W), float64
        :func:`rpnn.planning._hybrid_kernel.distance_field` over the cells where the
        footprint's inscribed disc may be centred (``inf`` elsewhere and where cut off).
    goal_cell : (int, int)
        ``(row, col)`` of the goal's footprint centre.
    """
    fp = problem.robot.footprint
    keep = _inflated_components(problem.map.occupancy, fp.inscribed_radius) > 0
    h, w = keep.shape
    gx, gy, gt = problem.goal
    cx, cy = gx + fp.offset * math.cos(gt), gy + fp.offset * math.sin(gt)
    cell = (min(max(int(cy), 0), h - 1), min(max(int(cx), 0), w - 1))
    return kernel.distance_field(keep, cell[0], cell[1]), cell


@dataclass
class _Search:
    """The arrays of one search (grown between calls of the kernel)."""

    nf: np.ndarray
    ni: np.ndarray
    heap_f: np.ndarray
    heap_i: np.ndarray
    trace_exp: np.ndarray
    trace_cost: np.ndarray
    cell_g: np.ndarray
    closed: np.ndarray
    ints: np.ndarray
    flts: np.ndarray
    best_types: np.ndarray
    best_lengths: np.ndarray
    status: int = kernel.RUNNING

    @classmethod
    def new(cls, capacity: int, cells: int) -> _Search:
        return cls(
            np.zeros((capacity, 5)), np.zeros((capacity, 2), np.int64), np.zeros(capacity),
            np.zeros(capacity, np.int64), np.zeros(capacity, np.int64), np.zeros(capacity),
            np.full(cells, np.inf), np.zeros(cells, np.bool_),
            np.zeros(kernel.N_INTS, np.int64), np.zeros(kernel.N_FLTS),
            np.full(st.MAX_SEGMENTS, st.SEG_NONE, np.int64), np.zeros(st.MAX_SEGMENTS),
        )  # fmt: skip

    @property
    def n_nodes(self) -> int:
        return int(self.ints[kernel.N_NODES])

    def ensure(self, needed: int) -> None:
        cap = len(self.heap_f)
        if needed <= cap:
            return
        while cap < needed:
            cap *= 2
        for name in ("nf", "ni", "heap_f", "heap_i", "trace_exp", "trace_cost"):
            old = getattr(self, name)
            new = np.zeros((cap, *old.shape[1:]), old.dtype)
            new[: len(old)] = old
            setattr(self, name, new)


@dataclass(frozen=True, eq=False)
class _Run:
    """A finished search: its state and clock."""

    state: _Search
    kind: int
    target: float
    elapsed_s: float
    first_time_s: float | None
    trace_time_s: np.ndarray
    cspace_s: float


@dataclass(frozen=True, eq=False)
class HybridAStar:
    """Hybrid A* over car poses (module docstring).

    Parameters
    ----------
    config : HybridAStarConfig
    name : str

    Examples
    --------
    >>> import numpy as np
    >>> from rpnn.maps import GridMap
    >>> from rpnn.maps.poses import CarProblem, CarRobot, Footprint
    >>> robot = CarRobot(3.0, Footprint.rectangle(2.0, 1.0, 0.5))
    >>> p = CarProblem(GridMap(np.zeros((32, 32), bool)), (5, 5, 0), (18, 10, 0.5), robot)
    >>> res = HybridAStar().solve(p)
    >>> res.solved, res.samples, len(res.poses)  # the direct curve is free
    (True, 1, 2)
    >>> occ = np.zeros((32, 32), bool); occ[:24, 16] = True  # a wall, open below
    >>> walled = CarProblem(GridMap(occ), (5, 5, 0), (27, 5, 0), robot)
    >>> res = HybridAStar().solve(walled)
    >>> res.solved, res.samples > 1, res.poses[-1].tolist(), bool(res.path_xy[:, 1].max() > 24)
    (True, True, [27.0, 5.0, 0.0], True)
    """

    config: HybridAStarConfig = HybridAStarConfig()
    name: str = "hybrid-a-star"

    def solve(
        self,
        problem: CarProblem,
        rng: np.random.Generator | None = None,
        *,
        c_star: float | None = None,
        termination: Termination | None = None,
        record_tree: bool = False,
        seed: int | None = None,
    ) -> PlanResult:
        """Search from ``problem.start`` to ``problem.goal``.

        Parameters
        ----------
        problem : CarProblem
        rng : numpy.random.Generator, optional
            Unused: the search is deterministic (the protocol's argument).
        c_star : float, optional
            The reference cost; with it an anytime search stops at ``(1 + epsilon) c_ref``
            (a first solution above it is returned, unsuccessful).
        termination : Termination, optional
            ``max_samples`` bounds the expansions.
        record_tree : bool
            Keep the generated primitives (as chords) in the result.
        seed : int, optional
            Recorded in the result.

        Returns
        -------
        PlanResult
            ``cost`` is the path's arc length; ``extras`` hold the steering, the heading
            bins, the analytic expansions tried, whether the open list ran empty
            (``exhausted``: no path at this resolution) and ``deterministic: True``.

        Raises
        ------
        UnreachableGoalError
            When the footprint's inscribed disc cannot travel from the start's centre to
            the goal's (:func:`~rpnn.planning.car.check_car_problem`, and the holonomic
            field's own 8-connected walk).
        ConfigError
            When a primitive would turn half a circle or more at this turning radius.
        """
        run = self.search(problem, c_star=c_star, termination=termination)
        cfg, robot, s, ints = self.config, problem.robot, run.state, run.state.ints
        kind, r, target = run.kind, float(robot.turning_radius), run.target
        n_trace = int(ints[kernel.TRACE_LEN])
        poses, path, cost = self._path(problem, s, ints, kind, r)
        extras = {
            "steering": robot.steering, "turning_radius": r, "bins": cfg.bins,
            "primitive_length": cfg.primitive_length, "cspace_bins": cfg.cspace_bins,
            "cspace_build_s": run.cspace_s, "analytic_tries": int(ints[kernel.ANALYTIC_TRIES]),
            "exhausted": bool(s.status == kernel.EXHAUSTED), "deterministic": True,
        }  # fmt: skip
        return PlanResult(
            planner=self.name,
            success=Termination.reached(cost, target),
            cost=cost,
            path_xy=path,
            samples=int(ints[kernel.EXPANSIONS]),
            vertices=int(ints[kernel.N_NODES]),
            time_s=run.elapsed_s,
            first_solution_samples=int(s.trace_exp[0]) if n_trace else None,
            first_solution_time_s=run.first_time_s,
            target_cost=target,
            seed=seed,
            trace_samples=s.trace_exp[:n_trace].copy(),
            trace_cost=s.trace_cost[:n_trace].copy(),
            trace_time_s=run.trace_time_s,
            tree=_tree_chords(s, ints, kind, r) if record_tree else None,
            extras=extras,
            poses=poses,
        )

    def search(self, problem: CarProblem, *, c_star: float | None = None,
               termination: Termination | None = None) -> _Run:  # fmt: skip
        """Run the search and return its whole state (:meth:`solve` without the result;
        the tests compare its nodes with the plain reference's)."""
        require_car_problem(problem, self.name)
        cfg = self.config
        term = termination or Termination()
        robot = problem.robot
        r = float(robot.turning_radius)
        if cfg.primitive_length >= math.pi * r:
            raise ConfigError(
                f"Hybrid A* primitive_length {cfg.primitive_length:g} cells turns half a "
                f"circle or more at turning radius {r:g}; give a length below {math.pi * r:.3g}"
            )
        kind = st.STEERING_KINDS[robot.steering]
        occ = problem.map.occupancy
        h, w = occ.shape
        t0 = time.perf_counter()
        check_car_problem(problem)
        fp = robot.footprint.kernel_params()
        tc = time.perf_counter()
        cspace = build_cspace(occ, fp, cfg.cspace_bins)
        cspace_s = time.perf_counter() - tc
        field, _ = holonomic_field(problem)
        prims = motion_primitives(cfg.primitive_length, robot.reverse)
        off = robot.footprint.offset
        target = term.target(c_star)
        params = np.zeros(kernel.N_PARAMS)
        params[kernel.P_RADIUS] = r
        params[kernel.P_DS] = robot.check_step
        params[kernel.P_WEIGHT] = cfg.heuristic_weight
        params[kernel.P_REVERSE] = cfg.reverse_penalty
        params[kernel.P_SWITCH] = cfg.switch_penalty
        params[kernel.P_GOAL_RADIUS] = cfg.goal_radius
        params[kernel.P_MAX_ANALYTIC] = cfg.max_analytic
        params[kernel.P_HOL_SCALE] = 1.0 / math.sqrt(1.0 + (off / r) ** 2)
        params[kernel.P_OFFSET] = off
        params[kernel.P_TARGET] = target if np.isfinite(target) else -np.inf
        options = np.array(
            [kind, cfg.bins, cfg.expansion_interval, int(cfg.anytime)], dtype=np.int64
        )
        s = _Search.new(min(_FIRST_CAPACITY, term.max_samples * len(prims) + 1), cfg.bins * h * w)
        ints, flts, cell_g, closed = s.ints, s.flts, s.cell_g, s.closed
        best_types, best_lengths = s.best_types, s.best_lengths
        start, goal = np.array(problem.start), np.array(problem.goal)
        if not kernel.init_search(s.nf, s.ni, cell_g, s.heap_f, s.heap_i, ints, flts, start,
                                  goal, field, params, options, h, w):  # fmt: skip
            raise UnreachableGoalError(
                "the footprint's centre cannot travel from the start to the goal through the "
                "free space eroded by its inscribed disc (radius "
                f"{robot.footprint.inscribed_radius:g} cells): no path exists for this robot; "
                "widen the passages or use a smaller footprint"
            )
        status = kernel.RUNNING
        trace_time: list[float] = []
        first_time = None
        while status == kernel.RUNNING and ints[kernel.EXPANSIONS] < term.max_samples:
            chunk = int(min(cfg.batch, term.max_samples - ints[kernel.EXPANSIONS]))
            s.ensure(int(ints[kernel.N_NODES]) + chunk * len(prims) + 1)
            status = kernel.search(
                s.nf, s.ni, cell_g, closed, s.heap_f, s.heap_i, ints, flts, best_types,
                best_lengths, s.trace_exp, s.trace_cost, occ, fp, cspace.state, goal, field,
                prims, params, options, chunk,
            )  # fmt: skip
            now = time.perf_counter() - t0
            trace_time += [now] * (int(ints[kernel.TRACE_LEN]) - len(trace_time))
            if first_time is None and ints[kernel.TRACE_LEN] > 0:
                first_time = now
            if term.time_limit_s is not None and now > term.time_limit_s:
                break
        s.status = int(status)
        return _Run(s, kind, target, time.perf_counter() - t0, first_time,
                    np.asarray(trace_time, dtype=np.float64), cspace_s)  # fmt: skip

    @staticmethod
    def _path(problem, s: _Search, ints, kind: int, radius: float):
        best = int(ints[kernel.BEST_NODE])
        if best < 0:
            return np.zeros((0, 3)), np.zeros((0, 2)), math.inf
        order = [best]
        while s.ni[order[-1], 0] >= 0:
            order.append(int(s.ni[order[-1], 0]))
        order.reverse()
        poses = np.concatenate([s.nf[order, :3], np.array(problem.goal)[None]])
        path, cost = curve_through(poses, kind, radius)
        return poses, path, cost


def _tree_chords(s: _Search, ints, kind: int, radius: float) -> np.ndarray:
    """Each generated primitive as :data:`~rpnn.planning.car.TREE_CHORDS` chords:
    ndarray (E * chords, 2, 2)."""
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    out = []
    for v in range(1, int(ints[kernel.N_NODES])):
        a = s.nf[int(s.ni[v, 0]), :3]
        b = s.nf[v, :3]
        total = st.shortest(kind, *a, *b, radius, types, lengths)
        pts = np.array([st.pose_at(*a, types, lengths, radius, total * i / TREE_CHORDS)[:2]
                        for i in range(TREE_CHORDS + 1)])  # fmt: skip
        out.append(np.stack([pts[:-1], pts[1:]], axis=1))
    return np.concatenate(out) if out else np.zeros((0, 2, 2))

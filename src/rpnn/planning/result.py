"""Typed planner results."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class PlanResult:
    """What every planner returns.

    Attributes
    ----------
    planner : str
        Registry name of the planner (e.g. ``"rrt-star"``, ``"ompl-rrt-star"``).
    success : bool
        Whether the cost reached the target ``(1 + epsilon) c*`` within the budget; when
        no ``c*`` was given, whether any solution was found.
    cost : float
        Length of ``path_xy`` (``inf`` without a solution).
    path_xy : ndarray of shape (N, 2), float64
        Best path from start to goal (``(0, 2)`` without a solution).
    samples : int
        Samples drawn.
    vertices : int
        Vertices in the tree (start included).
    time_s : float
        Planning wall-clock time (no set-up outside the planner); no model inference, except
        with ``guidance == "async"``, where the network runs during the planning.
    first_solution_samples : int or None
        Samples drawn when the first solution was found.
    first_solution_time_s : float or None
        Time of the first solution.
    target_cost : float
        ``(1 + epsilon) c*``, or ``nan`` when no ``c*`` was given.
    seed : int or None
        Seed the run was started from (CLI/config layer), if known.
    trace_samples, trace_cost : ndarray of shape (T,)
        Best cost after each improvement, and the sample count at which it happened.
    trace_time_s : ndarray of shape (T,) or (0,)
        Planning time of each trace point (seconds since the planner started; our RRT*
        stamps the points of one sample batch with the batch's end). Empty when the
        planner does not time its trace.
    tree : ndarray of shape (E, 2, 2), float64 or None
        Tree edges ``[[x0, y0], [x1, y1]]`` for plots, when requested.
    extras : dict
        Planner-specific figures (e.g. OMPL's callback time; a neural planner's
        ``region_cells``, ``model``, ``backend``, ``precision``, ``threads``). They join
        :meth:`to_dict`'s keys.
    region : ndarray of shape (H, W), bool or None
        The region mask a neural planner sampled from (for plots; not in :meth:`to_dict`).
    inference_time_s : float or None
        Region prediction by a model, from encoding the input to the probabilities at map
        resolution (0 when a neural planner was given its region); ``None`` for a planner
        that uses no model. Not part of ``time_s``.
    load_time_s : float or None
        The model's one-off load and compile (``None`` without a model).
    region_arrival_s : float or None
        Seconds after the run started at which the region reached the sampler (``None``
        when no region was predicted).
    region_arrival_samples : int or None
        Samples drawn before the region arrived (0 when planning waited for it; ``None``
        when the run ended before it arrived).
    guidance : {"sync", "async"} or None
        How a neural planner's region reached it: ``"sync"`` = planning waited for the
        network, ``"async"`` = planning started at once and the network ran beside it
        (``time_s`` is then the run's whole wall-clock time, inference inside it).
        ``None`` for a planner that uses no model.
    poses : ndarray of shape (K, 3), float64 or None
        A car planner's path as its waypoint poses ``(x, y, theta)`` (start, tree
        vertices, goal), joined by steering curves; ``path_xy`` is then those curves
        sampled densely, and ``cost`` their exact arc length. ``None`` for a point robot.
    """

    planner: str
    success: bool
    cost: float
    path_xy: np.ndarray
    samples: int
    vertices: int
    time_s: float
    first_solution_samples: int | None
    first_solution_time_s: float | None
    target_cost: float = float("nan")
    seed: int | None = None
    trace_samples: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    trace_cost: np.ndarray = field(default_factory=lambda: np.zeros(0))
    trace_time_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    tree: np.ndarray | None = None
    extras: dict = field(default_factory=dict)
    region: np.ndarray | None = None
    inference_time_s: float | None = None
    load_time_s: float | None = None
    region_arrival_s: float | None = None
    region_arrival_samples: int | None = None
    guidance: str | None = None
    poses: np.ndarray | None = None

    @property
    def start_offset_s(self) -> float:
        """Seconds from the call to the first sample: the inference when planning waited
        for it, 0 when they overlapped (``guidance == "async"``) or no model ran."""
        return 0.0 if self.guidance == "async" else (self.inference_time_s or 0.0)

    @property
    def total_time_s(self) -> float:
        """What a user waits for: the start offset plus the planning."""
        return self.start_offset_s + self.time_s

    @property
    def solved(self) -> bool:
        """Whether any path was found (``success`` also asks for the target cost)."""
        return bool(np.isfinite(self.cost))

    def to_dict(self, *, with_trace: bool = False) -> dict:
        """JSON-ready form (the keys of ``rpnn plan --json``)."""
        d = {
            "planner": self.planner,
            "success": bool(self.success),
            "cost": float(self.cost) if np.isfinite(self.cost) else None,
            "path": self.path_xy.tolist(),
            "samples": int(self.samples),
            "vertices": int(self.vertices),
            "time_s": float(self.time_s),
            "first_solution_samples": self.first_solution_samples,
            "first_solution_time_s": self.first_solution_time_s,
            "target_cost": float(self.target_cost) if np.isfinite(self.target_cost) else None,
            "seed": self.seed,
        }
        if self.inference_time_s is not None:  # a neural planner: all its fields, None too
            d["inference_time_s"] = float(self.inference_time_s)
            d["total_time_s"] = float(self.total_time_s)
            for name in ("load_time_s", "region_arrival_s", "region_arrival_samples", "guidance"):
                d[name] = getattr(self, name)
        if self.poses is not None:
            d["poses"] = self.poses.tolist()
        d.update({k: v for k, v in self.extras.items() if k not in d})
        if with_trace:
            d["trace"] = {
                "samples": self.trace_samples.tolist(),
                "cost": self.trace_cost.tolist(),
                "time_s": self.trace_time_s.tolist(),
            }
        return d

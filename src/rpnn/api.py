"""The one-call Python interface: :func:`plan` (``rpnn.plan``).

It does what ``rpnn plan`` does, from Python: build the planner from the registry, find
``c*`` with the exact oracle, run with the paper's termination, return a
:class:`~rpnn.planning.PlanResult`. For many runs build the planner once with
:func:`rpnn.planning.make_planner` (and share a loaded
:class:`~rpnn.inference.RegionPredictor` through ``PlannerSpec.predictor``).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rpnn.errors import ConfigError
from rpnn.maps.grid import PlanningProblem
from rpnn.planning.neural import NeuralPlanner
from rpnn.planning.registry import PlannerSpec, make_planner
from rpnn.planning.result import PlanResult
from rpnn.planning.rrt_star import RRTStarConfig
from rpnn.planning.samplers import DEFAULT_BIAS
from rpnn.planning.termination import Termination

if TYPE_CHECKING:
    from rpnn.inference import RegionPredictor

__all__ = ["plan"]


def plan(
    problem: PlanningProblem,
    planner: str = "rrt-star",
    *,
    c_star: float | str | None = "auto",
    epsilon: float = 0.03,
    max_samples: int = 5000,
    time_limit: float | None = None,
    seed: int = 0,
    bias: float = DEFAULT_BIAS,
    region: np.ndarray | None = None,
    checkpoint: str | Path | RegionPredictor | None = None,
    rrt: RRTStarConfig | None = None,
    record_tree: bool = False,
) -> PlanResult:
    """Plan a path for ``problem`` with a planner of :data:`rpnn.planning.PLANNERS`.

    Parameters
    ----------
    problem : PlanningProblem
        Map, start and goal.
    planner : str
        Registry name: ``"rrt-star"``, ``"informed-rrt-star"``, ``"rpnn-rrt-star"``
        (region predicted by the bundled RPNN), ``"region-rrt-star"`` (needs
        ``region``), ``"ompl-rrt-star"``, ...
    c_star : "auto", float or None
        Optimal cost: ``"auto"`` computes it exactly (:func:`rpnn.oracle.shortest_path`);
        ``None`` means no early stop (the whole budget runs; ``success`` = solved).
    epsilon : float
        Stop, and count as success, at ``cost <= (1 + epsilon) c*`` (paper: 0.03).
    max_samples : int
        Sample budget (paper: 5 000).
    time_limit : float, optional
        Wall-clock limit in seconds.
    seed : int
        Seed of the run's ``numpy.random.Generator``; same seed, same result.
    bias : float
        Region sampling probability ``b_h`` of the region and neural planners.
    region : ndarray of shape (H, W), bool, optional
        Region mask for the region planners; given to a neural planner it replaces the
        prediction.
    checkpoint : str, path or RegionPredictor, optional
        Weights of a neural planner: a ``.safetensors`` file, a run directory, or a loaded
        predictor; ``None`` = the planner's bundled checkpoint. Loaded predictors are
        cached per file in this process, so repeated calls do not reload.
    rrt : RRTStarConfig, optional
        Step, rewire factor, goal radius (defaults: :class:`~rpnn.planning.RRTStarConfig`).
    record_tree : bool
        Keep the tree's edges in ``result.tree`` (for plots).

    Returns
    -------
    PlanResult
        ``path_xy`` (ndarray of shape (N, 2), cell units), ``cost``, ``success``,
        ``samples``, ``time_s`` (planning only), ...; a neural planner adds ``region``
        (ndarray of shape (H, W), bool) and ``extras`` with ``inference_time_s``,
        ``total_time_s``, ``load_time_s``, ``region_cells``.

    Raises
    ------
    ConfigError
        Unknown planner, bad ``c_star``, ``epsilon`` or budget, region planner without a
        region.
    CheckpointError
        Missing or corrupt checkpoint, or no bundled one for the planner's model.
    UnreachableGoalError
        ``c_star="auto"`` on a problem whose goal cannot be reached.

    Examples
    --------
    >>> import numpy as np
    >>> import rpnn
    >>> occ = np.zeros((64, 64), dtype=bool); occ[:56, 32] = True  # a wall, open below
    >>> problem = rpnn.PlanningProblem(rpnn.GridMap(occ), (10.5, 5.5), (50.5, 5.5))
    >>> res = rpnn.plan(problem, "rpnn-rrt-star", seed=0)
    >>> res.success, res.path_xy[0].tolist(), res.path_xy[-1].tolist()
    (True, [10.5, 5.5], [50.5, 5.5])
    >>> bool(res.cost <= 1.03 * rpnn.oracle.shortest_path(problem).cost)
    True
    >>> res.region.shape, res.extras["region_cells"] > 0
    ((64, 64), True)
    >>> rpnn.plan(problem, "rrt-star", c_star=None, max_samples=300).samples
    300
    """
    spec = PlannerSpec(
        region=None if region is None else np.asarray(region, dtype=bool),
        bias=bias,
        rrt=rrt or RRTStarConfig(),
        checkpoint=None if _is_predictor(checkpoint) else checkpoint,
        predictor=checkpoint if _is_predictor(checkpoint) else None,
    )
    termination = Termination(epsilon, max_samples, time_limit)
    return _build(planner, spec).solve(
        problem,
        np.random.default_rng(seed),
        c_star=_c_star(c_star, problem),
        termination=termination,
        record_tree=record_tree,
        seed=seed,
    )


def _is_predictor(checkpoint) -> bool:
    return checkpoint is not None and not isinstance(checkpoint, (str, Path))


def _build(name: str, spec: PlannerSpec):
    """The planner; a neural one gets its predictor from the per-file cache."""
    planner = make_planner(name, spec)
    if (
        not isinstance(planner, NeuralPlanner)
        or spec.predictor is not None
        or spec.region is not None
    ):
        return planner
    from rpnn.inference import load_predictor

    predictor = load_predictor(spec.checkpoint, planner.model)
    return make_planner(name, replace(spec, predictor=predictor))


def _c_star(c_star, problem: PlanningProblem) -> float | None:
    if c_star is None:
        return None
    if isinstance(c_star, str):
        if c_star != "auto":
            raise ConfigError(f"c_star must be 'auto', None or a cost > 0, got {c_star!r}")
        from rpnn.oracle import shortest_path

        return shortest_path(problem).cost
    if not float(c_star) > 0:
        raise ConfigError(f"c_star must be 'auto', None or a cost > 0, got {c_star!r}")
    return float(c_star)

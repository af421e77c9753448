"""The one-call Python interface: :func:`plan` (``rpnn.plan``).

It does what ``rpnn plan`` does, from Python (the command calls it): build the planner
from the registry (:func:`rpnn.planners.make_planner`), find ``c*`` with the exact oracle,
run with the paper's termination, return a :class:`~rpnn.planning.PlanResult`. For many
runs build the planner once with :func:`rpnn.planners.make_planner` (neural planners share
loaded models through :func:`rpnn.inference.load_predictor`'s cache either way).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rpnn.guided import Guidance
from rpnn.maps.grid import PlanningProblem
from rpnn.oracle import resolve_c_star
from rpnn.planners import make_planner
from rpnn.planning import PlannerSpec, PlanResult, RRTStarConfig, Termination
from rpnn.planning.samplers import DEFAULT_BIAS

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
    backend: str = "auto",
    precision: str = "auto",
    threads: int | None = None,
) -> PlanResult:
    """Plan a path for ``problem`` with a planner of :data:`rpnn.planners.PLANNERS`.

    Parameters
    ----------
    problem : PlanningProblem
        Map, start and goal.
    planner : str
        Registry name: ``"rrt-star"``, ``"informed-rrt-star"``, ``"rpnn-rrt-star"``
        (region predicted by the bundled general RPNN, robust guidance), ``"rpnn-rrt-star-paper"``
        (the paper's hard mask and fixed ``b_h``), ``"region-rrt-star"`` (needs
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
        Region sampling probability ``b_h`` of the region and neural planners (the robust
        ``rpnn-rrt-star``'s largest share of guided samples).
    region : ndarray of shape (H, W), bool or float, optional
        Region for the region planners, a mask or probabilities in [0, 1] (thresholded at
        0.5 by the mask planners); given to a neural planner it replaces the prediction.
    checkpoint : str, path or RegionPredictor, optional
        Weights of a neural planner: a ``.safetensors`` file, a run directory, or a loaded
        predictor; ``None`` = the planner's bundled checkpoint. Loaded predictors are
        cached per file in this process, so repeated calls do not reload.
    rrt : RRTStarConfig, optional
        Step, rewire factor, goal radius (defaults: :class:`~rpnn.planning.RRTStarConfig`).
    record_tree : bool
        Keep the tree's edges in ``result.tree`` (for plots).
    backend : str
        Inference backend of a neural planner: ``"auto"`` (the fastest installed),
        ``"torch"``, ``"onnxruntime"`` or ``"openvino"`` (ignored for a loaded predictor).
    precision : str
        ``"auto"`` (float32 unless a reduced precision was verified for the model and
        this CPU runs it), ``"f32"`` or ``"bf16"``.
    threads : int, optional
        Inference threads (default: ``$RPNN_THREADS``, else the physical cores).

    Returns
    -------
    PlanResult
        ``path_xy`` (ndarray of shape (N, 2), cell units), ``cost``, ``success``,
        ``samples``, ``time_s`` (planning only), ...; a neural planner adds ``region``
        (ndarray of shape (H, W), bool) and ``extras`` with ``inference_time_s``,
        ``total_time_s``, ``load_time_s``, ``region_cells``, ``backend``, ``precision``.

    Raises
    ------
    ConfigError
        Unknown planner, bad ``c_star``, ``epsilon`` or budget, region planner without a
        region, a checkpoint for a planner that uses no model.
    CheckpointError
        Missing or corrupt checkpoint, or no bundled one for the planner's model.
    BackendError
        An explicit backend that is not installed (the message names the extra) or a
        precision this CPU or backend cannot run.
    UnreachableGoalError
        If the goal cannot be reached from the start.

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
    problem.check_reachable()
    spec = PlannerSpec(
        region=None if region is None else np.asarray(region),
        bias=bias,
        rrt=rrt or RRTStarConfig(),
    )
    if checkpoint is None or isinstance(checkpoint, (str, Path)):
        guidance = Guidance(checkpoint, backend=backend, precision=precision, threads=threads)
    else:
        guidance = Guidance(predictor=checkpoint)
    termination = Termination(epsilon, max_samples, time_limit)
    return make_planner(planner, spec, guidance).solve(
        problem,
        np.random.default_rng(seed),
        c_star=resolve_c_star(c_star, problem),
        termination=termination,
        record_tree=record_tree,
        seed=seed,
    )

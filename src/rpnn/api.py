"""The one-call Python interface: :func:`plan` (``rpnn.plan``).

It does what ``rpnn plan`` does, from Python (the command calls it): build the planner
from the registry (:func:`rpnn.planners.make_planner`), find ``c*`` with the exact oracle
when the termination has a target cost, run, return a :class:`~rpnn.planning.PlanResult`.

The short form covers the common case with five keywords (``seed``, ``max_samples``,
``epsilon``, ``time_limit``, ``checkpoint``). Everything else travels as the typed objects
the library already has, gathered in one :class:`PlanSettings`: a
:class:`~rpnn.planning.Termination`, a :class:`~rpnn.guided.Guidance` and the planner's
own settings (those its registry entry lists). For many runs build the planner once with
:func:`rpnn.planners.make_planner` (neural planners share loaded models through
:func:`rpnn.inference.load_predictor`'s cache either way).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np

from rpnn.errors import ConfigError
from rpnn.guided import Guidance
from rpnn.maps.grid import PlanningProblem
from rpnn.maps.poses import CarProblem
from rpnn.oracle import resolve_c_star
from rpnn.planners import (
    DEFAULT_CAR_PLANNER,
    DEFAULT_PLANNER,
    PLANNERS,
    make_planner,
    planner_entry,
)
from rpnn.planning import PlanResult, Termination
from rpnn.planning.car import check_car_problem

if TYPE_CHECKING:
    from rpnn.inference import RegionPredictor

__all__ = ["PlanSettings", "plan"]

_DEFAULT = Termination()


@dataclass(frozen=True)
class PlanSettings:
    """What a :func:`plan` call sets beyond its short form.

    Parameters
    ----------
    termination : Termination, optional
        When the run stops and what counts as success; replaces ``max_samples``,
        ``epsilon`` and ``time_limit`` (give one or the other). ``Termination(epsilon=None)``
        means no target cost: the whole budget runs and the oracle is not called.
    guidance : Guidance, optional
        Where a neural planner's model comes from and how it runs (checkpoint or loaded
        predictor, backend, precision, threads); replaces ``checkpoint``.
    planner : mapping
        The planner's own settings, as :func:`rpnn.planners.make_planner` takes them:
        ``region`` (ndarray (H, W), a mask or probabilities), and the entry's ``params``
        (``bias``, ``step``, ``goal_radius``, ``rewire_factor``), each checked against
        its range.
    c_star : "auto", float or None
        The optimal cost the target is relative to: ``"auto"`` computes it exactly
        (:func:`rpnn.oracle.shortest_path`) when the termination has a target, a number
        is used as given, ``None`` runs the whole budget (``success`` = solved). A car has
        no exact optimum: give its reference cost ``c_ref`` as a number; ``"auto"`` is
        then ``None``.
    record_tree : bool
        Keep the tree's edges in ``result.tree`` (for plots).

    Examples
    --------
    >>> PlanSettings(planner={"bias": 0.5}).planner["bias"]
    0.5
    """

    termination: Termination | None = None
    guidance: Guidance | None = None
    planner: Mapping[str, Any] = field(default_factory=dict)
    c_star: float | str | None = "auto"
    record_tree: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "planner", MappingProxyType(dict(self.planner)))


def plan(
    problem: PlanningProblem | CarProblem,
    planner: str | None = None,
    *,
    seed: int = 0,
    max_samples: int | None = None,
    epsilon: float | None = None,
    time_limit: float | None = None,
    checkpoint: str | Path | RegionPredictor | None = None,
    settings: PlanSettings | None = None,
) -> PlanResult:
    """Plan a path for ``problem`` with a planner of :data:`rpnn.planners.PLANNERS`.

    Parameters
    ----------
    problem : PlanningProblem or CarProblem
        Map, start and goal: points for a point robot, poses ``(x, y, theta)`` and a
        :class:`~rpnn.maps.poses.CarRobot` for a car.
    planner : str, optional
        Registry name: ``"rrt-star"`` (the default for a point robot),
        ``"informed-rrt-star"``, ``"rpnn-rrt-star"`` (region predicted by the bundled
        general RPNN, robust guidance), ``"rpnn-rrt-star-paper"`` (the paper's hard mask
        and fixed ``b_h``), ``"region-rrt-star"`` (needs a region in ``settings``),
        ``"ompl-rrt-star"``, ...; for a car ``"car-corridor-rrt-star"`` (its default:
        :data:`rpnn.planners.DEFAULT_CAR_PLANNER`), ``"car-rrt-star"``,
        ``"car-informed-rrt-star"``, ``"car-rpnn-rrt-star"`` (the learned region of the
        bundled ``rpnn-car``), ``"hybrid-a-star"``, ``"ompl-car-rrt-star"``, ...
        (the entries whose ``space`` is ``"se2"``).
    seed : int
        Seed of the run's ``numpy.random.Generator``; same seed, same result.
    max_samples : int, optional
        Sample budget (default 5 000, the paper's).
    epsilon : float, optional
        Stop, and count as success, at ``cost <= (1 + epsilon) c*`` (default 0.03, the
        paper's).
    time_limit : float, optional
        Wall-clock limit in seconds.
    checkpoint : str, path or RegionPredictor, optional
        A neural planner's weights, the one name the library uses for them (as in
        :func:`rpnn.predict_region` and :func:`rpnn.load_predictor`): a ``.safetensors``
        file, a run directory, a bundle's name or a loaded predictor; ``None`` = the
        planner's bundled model. Loaded predictors are cached per file in this process.
    settings : PlanSettings, optional
        Everything else, as typed objects: the termination, the guidance, the planner's
        own settings, ``c*`` and whether to keep the tree.

    Returns
    -------
    PlanResult
        ``path_xy`` (ndarray of shape (N, 2), cell units), ``cost``, ``success``,
        ``samples``, ``time_s`` (planning only), ...; a neural planner also sets
        ``inference_time_s``, ``total_time_s``, ``load_time_s``, the region's arrival,
        ``region`` (ndarray of shape (H, W), bool) and ``extras`` (``region_cells``,
        ``backend``, ``precision``, ...).

    Raises
    ------
    ConfigError
        Unknown planner, a setting it does not take or out of range, bad ``c_star``,
        ``epsilon`` or budget, both a short-form value and the typed object it stands for,
        a region planner without a region, a checkpoint for a planner that uses no model.
    CheckpointError
        Missing or corrupt checkpoint, or no bundled one for the planner's model.
    BackendError
        An explicit backend that is not installed (the message names the extra) or a
        precision this CPU or backend cannot run.
    UnreachableGoalError
        If the goal cannot be reached from the start (a car: not even by the footprint's
        inscribed disc, :func:`rpnn.planning.car.check_car_problem`).

    Examples
    --------
    >>> import numpy as np
    >>> import rpnn
    >>> occ = np.zeros((64, 64), dtype=bool); occ[:56, 32] = True  # a wall, open below
    >>> problem = rpnn.PlanningProblem(rpnn.GridMap(occ), (10.5, 5.5), (50.5, 5.5))
    >>> res = rpnn.plan(problem, "rpnn-rrt-star", seed=0)
    >>> res.success, res.path_xy[0].tolist(), res.path_xy[-1].tolist()
    (True, [10.5, 5.5], [50.5, 5.5])
    >>> bool(res.cost <= 1.03 * rpnn.shortest_path(problem).cost)
    True
    >>> res.region.shape, res.extras["region_cells"] > 0
    ((64, 64), True)
    >>> budget = PlanSettings(termination=rpnn.Termination(epsilon=None, max_samples=300))
    >>> rpnn.plan(problem, "rrt-star", settings=budget).samples  # no target: no oracle call
    300
    >>> slow = PlanSettings(planner={"step": 5.0}, c_star=120.0)
    >>> rpnn.plan(problem, "region-rrt-star", settings=slow)
    Traceback (most recent call last):
    ...
    rpnn.errors.ConfigError: planner 'region-rrt-star' needs a region: pass --region MASK.png
    """
    settings = settings or PlanSettings()
    termination = _termination(settings.termination, max_samples, epsilon, time_limit)
    guidance = _guidance(settings.guidance, checkpoint)
    car = isinstance(problem, CarProblem)
    planner = planner or (DEFAULT_CAR_PLANNER if car else DEFAULT_PLANNER)
    _check_space(planner, car)
    c_star = settings.c_star if termination.epsilon is not None else None
    if car:
        check_car_problem(problem)
        c_star = None if c_star == "auto" else resolve_c_star(c_star, None)
    else:
        problem.check_reachable()
        c_star = resolve_c_star(c_star, problem)
    built = make_planner(planner, guidance=guidance, **settings.planner)
    return built.solve(
        problem,
        np.random.default_rng(seed),
        c_star=c_star,
        termination=termination,
        record_tree=settings.record_tree,
        seed=seed,
    )


def _check_space(planner: str, car: bool) -> None:
    """A car planner for a car problem, a point planner for a point one."""
    space = planner_entry(planner).space
    if car and space != "se2":
        cars = ", ".join(n for n, e in PLANNERS.items() if e.space == "se2")
        raise ConfigError(f"planner {planner!r} plans for a point robot; for a car use {cars}")
    if not car and space == "se2":
        raise ConfigError(
            f"planner {planner!r} plans for a car: give a CarProblem (a map, two poses "
            "(x, y, theta) and a CarRobot; rpnn plan --robot car)"
        )


def _termination(typed: Termination | None, max_samples, epsilon, time_limit) -> Termination:
    short = {"max_samples": max_samples, "epsilon": epsilon, "time_limit": time_limit}
    given = [k for k, v in short.items() if v is not None]
    if typed is not None:
        if given:
            raise ConfigError(f"give {' and '.join(given)} or settings.termination, not both")
        return typed
    return Termination(
        _DEFAULT.epsilon if epsilon is None else epsilon,
        _DEFAULT.max_samples if max_samples is None else max_samples,
        time_limit,
    )


def _guidance(typed: Guidance | None, checkpoint) -> Guidance | None:
    if typed is not None and checkpoint is not None:
        raise ConfigError("give checkpoint or settings.guidance, not both")
    if typed is not None or checkpoint is None:
        return typed
    if isinstance(checkpoint, (str, Path)):
        return Guidance(checkpoint)
    return Guidance(predictor=checkpoint)

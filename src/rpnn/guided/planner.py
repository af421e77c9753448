"""RRT* guided by a predicted region: :class:`NeuralPlanner` and the table of them.

A :class:`NeuralPlanner` predicts the region probabilities of a problem with a trained
model (:meth:`rpnn.inference.RegionPredictor.probabilities`) and hands them to the compiled
:class:`~rpnn.planning.RRTStar` through a sampler. The planners of
:data:`NEURAL_PLANNERS`:

==========================  ========  ===============================  ===================
planner                     model     sampler (``b_h`` = spec.bias)     empty-region fallback
==========================  ========  ===============================  ===================
``rpnn-rrt-star``           ``rpnn``  robust: repair, then             ``InformedSampler``
                                      :func:`robust_sampler`
``rpnn-rrt-star-paper``     ``rpnn``  ``RegionSampler(p >= 0.5, b_h)``  ``UniformSampler``
``rpnn-informed-rrt-star``  ``rpnn``  ``RegionInformedSampler``         ``InformedSampler``
``unet-rrt-star``           ``unet``  ``RegionSampler``                 ``UniformSampler``
``need-rrt-star``           ``need``  ``RegionSampler``                 ``UniformSampler``
``mpt-rrt-star``            ``mpt``   ``RegionSampler``                 ``UniformSampler``
==========================  ========  ===============================  ===================

For a car (:class:`~rpnn.maps.poses.CarProblem`, rows with ``space == "se2"``; the model
``rpnn-car`` takes the ``"car"`` encoding):

==============================  ============  ===========================================
planner                         model         sampler
==============================  ============  ===========================================
``car-rpnn-rrt-star``           ``rpnn-car``  robust: repair on the reference point's
                                              problem, then
                                              :func:`~rpnn.planning.car_region.car_region_sampler`
``car-rpnn-informed-rrt-star``  ``rpnn-car``  the same until the first solution, then the
                                              informed ellipse alone
==============================  ============  ===========================================

A car row plans with :class:`~rpnn.planning.car.CarRRTStar` (positions from the same
sampler objects, bound to the reference point's problem,
:func:`~rpnn.planning.car.projection`; the region samples' headings by the ``heading``
setting, :class:`~rpnn.planning.car_region.HeadingRule`), a point row with
:class:`~rpnn.planning.RRTStar`; each refuses the other's problems. The corridor planner
``car-corridor-rrt-star`` (:mod:`rpnn.planning.car`) is the same robust wrapper with the
oracle's corridor as the region's source.

``rpnn-rrt-star``, the library's default neural planner, is the robust variant: when the
thresholded region does not join start and goal it is joined along the cheapest path
(:class:`rpnn.planning.repair.RegionRepair`), then each batch of samples comes either
from the probability map (``p^2``, informed once a solution exists) or from the informed
sampler, the map's share falling from ``b_h`` towards 0.2 while its batches do not find
or improve a solution (:class:`rpnn.planning.guided_sampling.AdaptiveShare`). A wrong region
costs it little and it keeps RRT*'s guarantees whatever the region
(docs/theory.md, "the floor"). ``rpnn-rrt-star-paper`` is the paper's planner
(§3.3: a hard mask, a fixed ``b_h``); ``rpnn reproduce`` runs it for the paper's tables,
and the baselines (UNet, NEED, MPT) are run the paper's way too.

Where the weights come from (:class:`Guidance`): a loaded ``predictor`` (shared by many
planners and runs) if given, else ``checkpoint``, else the library's bundle for the model
(:func:`rpnn.weights.default_checkpoint`: ``rpnn-general`` for RPNN), loaded through
:func:`rpnn.inference.load_predictor`, the process-wide cache, on the first prediction (so
torch loads only then). A ``spec.region``
(a mask or probabilities) given to a neural planner replaces the prediction (no model is
loaded, ``inference_time_s`` is 0): the same planner then runs on, e.g., the ground-truth
region.

Timing (docs/architecture.md): ``PlanResult.time_s`` is planning (repair included), and
the result's typed fields add ``inference_time_s`` (region prediction, from encoding the
input to the probabilities at map resolution), ``total_time_s`` (their sum),
``load_time_s`` (the one-off model load and compile, the same on every result of one
predictor once it has seen the map shape) and when the region reached the sampler
(``region_arrival_s``, ``region_arrival_samples``). ``extras`` holds ``region_cells``
(free cells in the region sampled from), ``model``, ``backend``, ``precision`` and
``threads`` (how the network ran, :mod:`rpnn.inference.backends`); a repairing planner
also ``region_connected`` (whether the region joined start and goal before the repair),
``repair_cells`` and ``repair_time_s``.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rpnn.errors import CheckpointError, ConfigError
from rpnn.maps.grid import PlanningProblem
from rpnn.maps.poses import CarProblem
from rpnn.planning import (
    InformedSampler,
    PlannerSpec,
    PlanResult,
    RegionInformedSampler,
    RegionSampler,
    RRTStar,
    Termination,
    UniformSampler,
)
from rpnn.planning.arrival import ArrivalLog, ArrivingSampler
from rpnn.planning.car import CarRRTStar, projection, require_car_problem
from rpnn.planning.car_region import ROBUST_GAMMA, HeadingRule, car_region_sampler
from rpnn.planning.entry import SPACES
from rpnn.planning.guided_sampling import AdaptiveShare, GuidedSampler, ProbabilitySampler
from rpnn.planning.registry import LEARNED_HEADING, heading_rule
from rpnn.planning.repair import RegionRepair
from rpnn.planning.samplers import Sampler, as_mask

if TYPE_CHECKING:
    from rpnn.inference import RegionPredictor

logger = logging.getLogger(__name__)

__all__ = [
    "GUIDANCE_MODES",
    "NEURAL_PLANNERS",
    "Guidance",
    "NeuralKind",
    "NeuralPlanner",
    "car_informed_sampler",
    "car_robust_sampler",
    "robust_sampler",
]

#: What :attr:`Guidance.mode` accepts.
GUIDANCE_MODES: tuple[str, ...] = ("auto", "sync", "async")


@dataclass(frozen=True, eq=False)
class Guidance:
    """Which trained model a neural planner predicts with.

    Parameters
    ----------
    checkpoint : str or path, optional
        A ``.safetensors`` file, run directory or bundle name; ``None`` = the library's
        bundle for the planner's model (:func:`rpnn.weights.default_checkpoint`).
    predictor : RegionPredictor, optional
        A loaded predictor, shared across many planners and runs so the model loads
        once; takes precedence over ``checkpoint`` (and the three fields below).
    backend, precision : str
        Inference backend and precision for a loaded checkpoint (``"auto"``: the fastest
        installed backend, reduced precision only where verified; see
        :func:`rpnn.inference.backends.open_runner`).
    threads : int, optional
        Inference threads (default: ``$RPNN_THREADS``, else the physical cores).
    mode : {"auto", "sync", "async"}
        When planning starts (:data:`GUIDANCE_MODES`): ``"sync"`` after the region is
        there; ``"async"`` at once with the planner's unguided sampler, the network running
        in a second thread, switching to the region when it arrives (the tree is kept);
        ``"auto"`` the planner's own default (:attr:`NeuralKind.mode`). Asynchronous
        guidance needs two cores: with one it runs synchronously.
    arrival_samples : int, optional
        Asynchronous only: switch to the region at the first sample batch at or after this
        many samples, waiting for it there (a run's ``region_arrival_samples``): the run is
        then deterministic for its seed, and replays a logged run bit for bit.
    """

    checkpoint: str | Path | None = None
    predictor: RegionPredictor | None = None
    backend: str = "auto"
    precision: str = "auto"
    threads: int | None = None
    mode: str = "auto"
    arrival_samples: int | None = None

    def __post_init__(self) -> None:
        if self.mode not in GUIDANCE_MODES:
            raise ConfigError(
                f"unknown guidance mode {self.mode!r}; valid: {', '.join(GUIDANCE_MODES)}"
            )
        if self.arrival_samples is not None and self.mode == "sync":
            raise ConfigError("arrival_samples is for asynchronous guidance: set mode='async'")


def robust_sampler(prob: np.ndarray, bias: float) -> Sampler:
    """The robust planner's sampler: batches from ``p^gamma`` (informed once solved) with an
    adaptive share starting at ``bias``, else informed samples."""
    return GuidedSampler(
        ProbabilitySampler(prob, ROBUST_GAMMA), InformedSampler(), AdaptiveShare(high=bias)
    )


def car_robust_sampler(prob: np.ndarray, bias: float, heading: HeadingRule) -> Sampler:
    """``car-rpnn-rrt-star``'s sampler: :func:`~rpnn.planning.car_region.car_region_sampler`
    (p^2, adaptive share from ``bias``, informed floor; headings by ``heading``)."""
    return car_region_sampler(prob, bias, heading)


def car_informed_sampler(prob: np.ndarray, bias: float, heading: HeadingRule) -> Sampler:
    """``car-rpnn-informed-rrt-star``'s: the robust sampler until the first solution, then
    the informed ellipse alone."""
    return car_region_sampler(prob, bias, heading, informed=True)


def _thresholded(region_sampler: Callable[[np.ndarray, float], Sampler]):
    """The paper's way: a hard mask ``p >= 0.5`` into a region sampler."""

    def build(prob: np.ndarray, bias: float) -> Sampler:
        return region_sampler(as_mask(prob), bias)

    return build


@dataclass(frozen=True)
class NeuralKind:
    """One row of :data:`NEURAL_PLANNERS`.

    Parameters
    ----------
    model : str
        Model name (``"rpnn"``, ``"unet"``, ``"need"``, ``"mpt"``): whose bundled
        checkpoint is used when the guidance names none.
    sampler : callable
        ``sampler(prob, bias) -> Sampler`` from the region's probabilities (ndarray (H, W),
        float in [0, 1], or a bool mask) and ``b_h``; a car row's
        ``sampler(prob, bias, heading)`` also takes the
        :class:`~rpnn.planning.car_region.HeadingRule` of its region samples.
    fallback : callable
        ``fallback() -> Sampler``, used when the region holds no free cell (the
        sampler's non-region share on its own, so the planner stays complete).
    repair : RegionRepair or None
        Joins a region that does not connect start and goal before sampling.
    samples : str
        What it samples, in a few words (the registry entry's ``sampler``).
    summary : str
        One line saying what it is.
    mode : {"sync", "async"}
        Its guidance mode under ``Guidance(mode="auto")``: ``"async"`` for the robust
        planner (on 2 cores it solves more within 5-10 ms and as many from 20 ms on;
        BENCHMARKS.md, "Guidance that pays at every budget"), ``"sync"`` for the paper's
        planners, as the paper runs them.
    space : {"r2", "se2"}
        What it plans for (:data:`rpnn.planning.entry.SPACES`): a point robot with
        :class:`~rpnn.planning.RRTStar`, or a car with
        :class:`~rpnn.planning.car.CarRRTStar` (its registry entry's ``space``).
    """

    model: str
    sampler: Callable[[np.ndarray, float], Sampler] = _thresholded(RegionSampler)
    fallback: Callable[[], Sampler] = UniformSampler
    repair: RegionRepair | None = None
    samples: str = "the predicted mask (p >= 0.5) with share b_h, else uniform"
    summary: str = ""
    mode: str = "sync"
    space: str = "r2"

    def __post_init__(self) -> None:
        if self.space not in SPACES:
            raise ConfigError(f"space must be one of {SPACES}, got {self.space!r}")


#: The neural planners by registry name.
NEURAL_PLANNERS: dict[str, NeuralKind] = {
    "rpnn-rrt-star": NeuralKind(
        "rpnn", robust_sampler, InformedSampler, RegionRepair(),
        samples="p^2 of the repaired region, adaptive share from b_h, else informed",
        summary="robust RPNN guidance: repair, probability sampling, adaptive share",
        mode="async",
    ),
    "rpnn-rrt-star-paper": NeuralKind(
        "rpnn", summary="the paper's RPNN-RRT*: hard mask, fixed b_h"
    ),
    "rpnn-informed-rrt-star": NeuralKind(
        "rpnn", _thresholded(RegionInformedSampler), InformedSampler,
        samples="the predicted mask with share b_h, else informed; the ellipse once solved",
        summary="Informed RRT* sampling RPNN's mask",
    ),
    "unet-rrt-star": NeuralKind("unet", summary="the paper's UNet baseline as guidance"),
    "need-rrt-star": NeuralKind("need", summary="NEED's region as guidance"),
    "mpt-rrt-star": NeuralKind("mpt", summary="MPT's patches as guidance"),
    "car-rpnn-rrt-star": NeuralKind(
        "rpnn-car", car_robust_sampler, InformedSampler, RegionRepair(),
        samples="p^2 of the repaired region, adaptive share from b_h, else informed; "
                "headings uniform or along the region",
        summary="robust learned guidance for a car: repair, probability sampling, adaptive "
                "share", mode="async", space="se2",
    ),
    "car-rpnn-informed-rrt-star": NeuralKind(
        "rpnn-car", car_informed_sampler, InformedSampler, RegionRepair(),
        samples="as car-rpnn-rrt-star until solved, then the informed ellipse alone",
        summary="learned guidance to find a car's first path, Informed RRT* to refine it",
        mode="async", space="se2",
    ),
}  # fmt: skip


@dataclass(frozen=True, eq=False)
class NeuralPlanner:
    """RRT* guided by a region predicted by a trained network.

    Parameters
    ----------
    name : str
        Registry name reported in results (a key of :data:`NEURAL_PLANNERS`).
    spec : PlannerSpec
        ``region`` (a mask or probabilities; replaces the prediction when given), ``bias``
        (``b_h``) and ``rrt``.
    guidance : Guidance
        Where the model comes from.

    Examples
    --------
    >>> import numpy as np
    >>> from rpnn.maps import GridMap, PlanningProblem
    >>> from rpnn.oracle import shortest_path
    >>> occ = np.zeros((64, 64), dtype=bool); occ[:56, 32] = True
    >>> problem = PlanningProblem(GridMap(occ), (10.5, 5.5), (50.5, 5.5))
    >>> planner = NeuralPlanner("rpnn-rrt-star")  # bundled weights, loaded on first use
    >>> c_star = shortest_path(problem).cost
    >>> res = planner.solve(problem, np.random.default_rng(0), c_star=c_star)
    >>> res.success, res.region.shape, res.extras["model"], res.guidance
    (True, (64, 64), 'rpnn', 'async')
    >>> res.total_time_s == res.time_s  # the network ran beside the planning
    True
    >>> waits = NeuralPlanner("rpnn-rrt-star", guidance=Guidance(mode="sync"))
    >>> res = waits.solve(problem, np.random.default_rng(0), c_star=c_star)
    >>> res.total_time_s == res.inference_time_s + res.time_s, res.region_arrival_samples
    (True, 0)
    """

    name: str
    spec: PlannerSpec = field(default_factory=PlannerSpec)
    guidance: Guidance = field(default_factory=Guidance)

    @property
    def kind(self) -> NeuralKind:
        return NEURAL_PLANNERS[self.name]

    @property
    def model(self) -> str:
        """Name of the model that predicts this planner's region."""
        return self.kind.model

    def load(self) -> RegionPredictor:
        """The region predictor (``guidance.predictor``, or loaded through the cache).

        Raises
        ------
        CheckpointError
            If the checkpoint is missing or corrupt, or the model has no bundled one.
        """
        if self.guidance.predictor is not None:
            return self.guidance.predictor
        from rpnn.inference import load_predictor  # torch loads on the first prediction

        g = self.guidance
        self._require_bundle()
        return load_predictor(g.checkpoint, self.model, backend=g.backend,
                              precision=g.precision, threads=g.threads)  # fmt: skip

    def _require_bundle(self) -> None:
        """Without a checkpoint, the model's bundle must ship (a clear message if not)."""
        from rpnn.weights import BUNDLED, DEFAULT_BUNDLE

        if self.guidance.checkpoint is not None:
            return
        if DEFAULT_BUNDLE.get(self.model, self.model) not in BUNDLED:
            raise CheckpointError(
                f"planner {self.name!r} predicts with model {self.model!r}, whose checkpoint "
                f"is not bundled (yet; bundled: {', '.join(BUNDLED)}); pass a trained one: "
                f"rpnn plan --checkpoint PATH, rpnn bench --checkpoint {self.model}=PATH "
                "(Python: checkpoint=PATH), or give the region itself (region=...)"
            )

    def predict(self, problem: PlanningProblem) -> tuple[np.ndarray, float]:
        """Predict the region of ``problem`` with the model (ignores ``spec.region``).

        Returns
        -------
        mask : ndarray of shape (H, W), bool
            At map resolution.
        seconds : float
            Inference wall-clock time (model load and compile excluded).
        """
        prob, seconds = self.predict_probabilities(problem)
        return as_mask(prob), seconds

    def predict_probabilities(self, problem: PlanningProblem) -> tuple[np.ndarray, float]:
        """The model's region probabilities for ``problem`` (ignores ``spec.region``).

        Returns
        -------
        prob : ndarray of shape (H, W), float32
            At map resolution.
        seconds : float
            Inference wall-clock time (model load excluded).
        """
        predictor = self.load()
        predictor.prepare(problem.map.shape)  # one-off per map shape: load time
        t0 = time.perf_counter()
        prob = predictor.probabilities([problem])[0]
        return prob, time.perf_counter() - t0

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
        """Predict the region (unless ``spec.region`` is given) and plan with RRT*: after
        the prediction, or (asynchronous guidance) beside it.

        Parameters are those of :meth:`rpnn.planning.RRTStar.solve`.

        Returns
        -------
        PlanResult
            ``time_s`` is planning (repair included; asynchronous: the run's wall clock,
            the network inside it); ``inference_time_s``, ``load_time_s``,
            ``region_arrival_s``, ``region_arrival_samples`` and ``guidance`` are set
            (``total_time_s`` is what the caller waited for); ``extras`` has
            ``region_cells``, ``model``, ``backend``, ``precision`` and ``threads``
            (``None`` for a given region), ``region_used`` (false when an asynchronous
            run ended before the region arrived) and the repair's figures; ``region`` is
            the mask sampled from (or that would have been).
        """
        self._check_space(problem)
        run = dict(c_star=c_star, termination=termination, record_tree=record_tree, seed=seed)
        if self.spec.region is not None:
            return self._solve_given(problem, rng, np.asarray(self.spec.region), run)
        if self._asynchronous():
            return self._solve_async(problem, rng, run)
        return self._solve_sync(problem, rng, run)

    @property
    def car(self) -> bool:
        """Whether it plans for a car (``space == "se2"``)."""
        return self.kind.space == "se2"

    def _check_space(self, problem) -> None:
        if self.car:
            require_car_problem(problem, self.name)
        elif isinstance(problem, CarProblem):
            cars = ", ".join(n for n, k in NEURAL_PLANNERS.items() if k.space == "se2")
            raise ConfigError(
                f"planner {self.name!r} plans for a point robot; for a car use {cars} "
                "(or give a PlanningProblem)"
            )

    def _reference(self, problem):
        """What samplers bind to and regions are repaired on: a car's reference point's
        problem, a point problem itself."""
        return projection(problem) if self.car else problem

    def _asynchronous(self) -> bool:
        """Whether this run overlaps planning and inference (two cores needed)."""
        mode = self.kind.mode if self.guidance.mode == "auto" else self.guidance.mode
        if mode != "async":
            return False
        from rpnn.inference.cpu import physical_cores

        if physical_cores() >= 2 or self.guidance.arrival_samples is not None:
            return True
        _log_once("one core: asynchronous guidance runs synchronously (planning waits)")
        return False

    def _solve_given(self, problem, rng, prob, run) -> PlanResult:
        guide = self._guide(problem, prob)
        res = self._rrt(guide.sampler).solve(problem, rng, **run)
        return guide.result(res, self, res.time_s + guide.repair_s, inference=0.0, load=0.0,
                            arrival=(0.0, 0), mode="sync", runtime=_NO_RUNTIME)  # fmt: skip

    def _solve_sync(self, problem, rng, run) -> PlanResult:
        prob, inference = self.predict_probabilities(problem)  # loads and prepares first
        predictor = self.load()
        guide = self._guide(problem, prob)
        res = self._rrt(guide.sampler).solve(problem, rng, **run)
        # planning starts once the region is there, so it arrives before any sample
        return guide.result(
            res, self, res.time_s + guide.repair_s, inference=inference,
            load=float(predictor.load_time_s), arrival=(inference, 0), mode="sync",
            runtime=_runtime(predictor),
        )  # fmt: skip

    def _async_source(self, map_shape) -> tuple:
        """``(worker, predictor)``: the process that predicts (:mod:`rpnn.guided.worker`;
        this process then loads no model), else the loaded predictor a thread runs (a
        predictor without a checkpoint file, such as a test double). Both prepared for
        ``map_shape`` (load time)."""
        from rpnn.guided.worker import worker, worker_for
        from rpnn.inference.backends import require
        from rpnn.inference.cpu import physical_cores, requested_threads
        from rpnn.weights import resolve_checkpoint

        g = self.guidance
        # the planner keeps a core: the network gets the others, unless told otherwise
        threads = requested_threads(g.threads) or max(1, physical_cores() - 1)
        if g.predictor is not None:
            source = worker_for(g.predictor, threads)
            if source is None:
                g.predictor.prepare(map_shape)
                return None, g.predictor
        else:
            require(g.backend, g.precision)  # this process's answer, before a child starts
            self._require_bundle()
            path = resolve_checkpoint(g.checkpoint, self.model)
            source = worker(path, g.backend, g.precision, threads)
        source.prepare(map_shape)
        return source, None

    def _solve_async(self, problem, rng, run) -> PlanResult:
        worker, predictor = self._async_source(problem.map.shape)
        done: dict = {}

        def prepare():  # in the guidance thread: network, repair, the bound sampler
            if worker is not None:  # network and repair in the worker process
                prob, figures = worker.probabilities(problem, self.kind.repair)
                done["inference"] = figures.pop("inference_time_s")
                guide = self._guide(problem, prob, repaired=figures)
            else:
                t0 = time.perf_counter()
                prob = predictor.probabilities([problem])[0]
                done["inference"] = time.perf_counter() - t0
                guide = self._guide(problem, prob)
            done["guide"] = guide
            return guide.sampler.bind(self._reference(problem))

        log = ArrivalLog()
        future = _guidance_thread().submit(prepare)
        before = self.kind.fallback()
        sampler = ArrivingSampler(before, future, log, self.guidance.arrival_samples)
        try:
            res = self._rrt(sampler).solve(problem, rng, **run)
        finally:
            # the runtime cannot be interrupted: wait for it (off the clock) so that the
            # next call does not share the network with this one
            exc = future.exception()
        if exc is not None:
            raise exc
        arrived = log.samples is not None
        source = worker or predictor
        return done["guide"].result(
            res, self, res.time_s, inference=done["inference"], load=float(source.load_time_s),
            arrival=(log.seconds, log.samples) if arrived else (None, None), mode="async",
            runtime=worker.runtime if worker else _runtime(predictor), used=arrived,
        )  # fmt: skip

    def _rrt(self, sampler: Sampler) -> RRTStar | CarRRTStar:
        if self.car:
            return CarRRTStar(sampler, self.spec.rrt, name=self.name)
        return RRTStar(sampler, self.spec.rrt, name=self.name)

    def _guide(self, problem: PlanningProblem, prob: np.ndarray,
               repaired: dict | None = None) -> _Guide:  # fmt: skip
        """The region after the row's repair and the sampler built from it.

        ``repaired``: the figures of a repair already applied to ``prob`` elsewhere
        (:class:`rpnn.guided.worker.PredictorWorker`), with its ``repair_time_s``.
        """
        if repaired is not None:
            extras = dict(repaired)
            repair_s = float(extras.pop("repair_time_s", 0.0))
        else:
            t0 = time.perf_counter()
            prob, extras = self._repair(problem, prob)
            repair_s = time.perf_counter() - t0
        sampler, cells = self._sampler(problem, prob)
        return _Guide(prob, sampler, cells, repair_s, extras)

    def _repair(self, problem: PlanningProblem, prob: np.ndarray) -> tuple[np.ndarray, dict]:
        """The probabilities after the row's repair, and the repair's figures (none without)."""
        repair = self.kind.repair
        if repair is None or prob.shape != problem.map.shape:
            return prob, {}  # a wrong shape: the sampler's bind says how to fix it
        fixed = repair.apply(prob, self._reference(problem))
        return fixed.prob, {
            "region_connected": fixed.connected_before,
            "repair_cells": fixed.added_cells,
        }

    def _sampler(self, problem: PlanningProblem, prob: np.ndarray) -> tuple[Sampler, int]:
        """The row's sampler and the region's free-cell count (fallback when 0)."""
        heading = (heading_rule(self.spec, LEARNED_HEADING),) if self.car else ()
        sampler = self.kind.sampler(prob, self.spec.bias, *heading)  # checks b_h
        if prob.shape != problem.map.shape:
            return sampler, 0  # its bind raises, saying how to fix the mask
        cells = int(np.count_nonzero(as_mask(prob) & ~problem.map.occupancy))
        if cells:
            return sampler, cells
        fallback = self.kind.fallback()
        logger.warning(
            "%s: the region holds no free cell; sampling with %s instead",
            self.name,
            type(fallback).__name__,
        )
        return fallback, 0


_NO_RUNTIME = {"backend": None, "precision": None, "threads": None}


def _runtime(predictor: RegionPredictor) -> dict:
    return {k: getattr(predictor, k) for k in ("backend", "precision", "threads")}


@dataclass(frozen=True, eq=False)
class _Guide:
    """A region ready to sample: probabilities after repair, its sampler and figures."""

    prob: np.ndarray
    sampler: Sampler
    cells: int
    repair_s: float
    repair_extras: dict

    def result(self, res: PlanResult, planner: NeuralPlanner, plan_time: float, *,
               inference: float, load: float, arrival: tuple, mode: str, runtime: dict,
               used: bool = True) -> PlanResult:  # fmt: skip
        """``res`` of the RRT* run with the neural planner's fields."""
        extras = {
            **res.extras,
            "region_cells": self.cells,
            "model": planner.model,
            **runtime,
            **({"repair_time_s": self.repair_s, **self.repair_extras} if self.repair_extras
               else {}),
        }  # fmt: skip
        return dataclasses.replace(
            res, time_s=plan_time, extras={**extras, "region_used": used},
            region=as_mask(self.prob),
            inference_time_s=inference, load_time_s=load, region_arrival_s=arrival[0],
            region_arrival_samples=arrival[1], guidance=mode,
        )  # fmt: skip


@cache
def _guidance_thread() -> ThreadPoolExecutor:
    """The one thread that runs asynchronous guidance (so the runtime stays on it, warm,
    and two runs never share a network at once)."""
    return ThreadPoolExecutor(max_workers=1, thread_name_prefix="rpnn-guidance")


@cache
def _log_once(message: str) -> None:
    logger.info(message)

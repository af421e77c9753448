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
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rpnn.maps.grid import PlanningProblem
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
from rpnn.planning.guided_sampling import AdaptiveShare, GuidedSampler, ProbabilitySampler
from rpnn.planning.repair import RegionRepair
from rpnn.planning.samplers import Sampler, as_mask

if TYPE_CHECKING:
    from rpnn.inference import RegionPredictor

logger = logging.getLogger(__name__)

__all__ = [
    "NEURAL_PLANNERS",
    "Guidance",
    "NeuralKind",
    "NeuralPlanner",
    "robust_sampler",
]

#: Sharpening exponent of the robust planner's probability map (density ``p^gamma``).
ROBUST_GAMMA = 2.0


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
    """

    checkpoint: str | Path | None = None
    predictor: RegionPredictor | None = None
    backend: str = "auto"
    precision: str = "auto"
    threads: int | None = None


def robust_sampler(prob: np.ndarray, bias: float) -> Sampler:
    """The robust planner's sampler: batches from ``p^gamma`` (informed once solved) with an
    adaptive share starting at ``bias``, else informed samples."""
    return GuidedSampler(
        ProbabilitySampler(prob, ROBUST_GAMMA), InformedSampler(), AdaptiveShare(high=bias)
    )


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
        float in [0, 1], or a bool mask) and ``b_h``.
    fallback : callable
        ``fallback() -> Sampler``, used when the region holds no free cell (the
        sampler's non-region share on its own, so the planner stays complete).
    repair : RegionRepair or None
        Joins a region that does not connect start and goal before sampling.
    samples : str
        What it samples, in a few words (the registry entry's ``sampler``).
    summary : str
        One line saying what it is.
    """

    model: str
    sampler: Callable[[np.ndarray, float], Sampler] = _thresholded(RegionSampler)
    fallback: Callable[[], Sampler] = UniformSampler
    repair: RegionRepair | None = None
    samples: str = "the predicted mask (p >= 0.5) with share b_h, else uniform"
    summary: str = ""


#: The neural planners by registry name.
NEURAL_PLANNERS: dict[str, NeuralKind] = {
    "rpnn-rrt-star": NeuralKind(
        "rpnn", robust_sampler, InformedSampler, RegionRepair(),
        samples="p^2 of the repaired region, adaptive share from b_h, else informed",
        summary="robust RPNN guidance: repair, probability sampling, adaptive share",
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
    >>> res.success, res.region.shape, res.extras["model"]
    (True, (64, 64), 'rpnn')
    >>> res.total_time_s == res.inference_time_s + res.time_s
    True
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
        return load_predictor(g.checkpoint, self.model, backend=g.backend,
                              precision=g.precision, threads=g.threads)  # fmt: skip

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
        """Predict the region (unless ``spec.region`` is given), then plan with RRT*.

        Parameters are those of :meth:`rpnn.planning.RRTStar.solve`.

        Returns
        -------
        PlanResult
            ``time_s`` is planning only (repair included); ``inference_time_s``,
            ``load_time_s``, ``region_arrival_s`` and ``region_arrival_samples`` are set
            (``total_time_s`` is their sum with ``time_s``); ``extras`` has
            ``region_cells``, ``model``, ``backend``, ``precision`` and ``threads``
            (``None`` for a given region), and the repair's figures; ``region`` is the
            mask sampled from.
        """
        runtime = {"backend": None, "precision": None, "threads": None}
        if self.spec.region is not None:
            prob, inference, load = np.asarray(self.spec.region), 0.0, 0.0
        else:
            prob, inference = self.predict_probabilities(problem)
            predictor = self.load()
            load = float(predictor.load_time_s)
            runtime = {k: getattr(predictor, k) for k in ("backend", "precision", "threads")}
        t0 = time.perf_counter()
        prob, repair_extras = self._repair(problem, prob)
        repair_time = time.perf_counter() - t0
        sampler, cells = self._sampler(problem, prob)
        rrt = RRTStar(sampler, self.spec.rrt, name=self.name)
        res = rrt.solve(
            problem, rng, c_star=c_star, termination=termination, record_tree=record_tree,
            seed=seed,
        )  # fmt: skip
        plan_time = res.time_s + repair_time
        extras = {
            **res.extras,
            "region_cells": cells,
            "model": self.model,
            **runtime,
            **({"repair_time_s": repair_time, **repair_extras} if repair_extras else {}),
        }
        return dataclasses.replace(
            res, time_s=plan_time, extras=extras, region=as_mask(prob),
            inference_time_s=inference, load_time_s=load,
            # Planning starts once the region is there, so it arrives before any sample.
            region_arrival_s=inference, region_arrival_samples=0,
        )  # fmt: skip

    def _repair(self, problem: PlanningProblem, prob: np.ndarray) -> tuple[np.ndarray, dict]:
        """The probabilities after the row's repair, and the repair's figures (none without)."""
        repair = self.kind.repair
        if repair is None or prob.shape != problem.map.shape:
            return prob, {}  # a wrong shape: the sampler's bind says how to fix it
        fixed = repair.apply(prob, problem)
        return fixed.prob, {
            "region_connected": fixed.connected_before,
            "repair_cells": fixed.added_cells,
        }

    def _sampler(self, problem: PlanningProblem, prob: np.ndarray) -> tuple[Sampler, int]:
        """The row's sampler and the region's free-cell count (fallback when 0)."""
        sampler = self.kind.sampler(prob, self.spec.bias)  # checks b_h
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

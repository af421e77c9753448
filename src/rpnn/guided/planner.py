"""RRT* guided by a predicted region: :class:`NeuralPlanner` and the table of them.

A :class:`NeuralPlanner` predicts the promising region of a problem with a trained model
(:class:`rpnn.inference.RegionPredictor`) and hands it to the compiled
:class:`~rpnn.planning.RRTStar` through a region sampler. The planners of
:data:`NEURAL_PLANNERS`:

==========================  ========  ===========================  =====================
planner                     model     sampler                      empty-region fallback
==========================  ========  ===========================  =====================
``rpnn-rrt-star``           ``rpnn``  ``RegionSampler``            ``UniformSampler``
``rpnn-informed-rrt-star``  ``rpnn``  ``RegionInformedSampler``    ``InformedSampler``
``unet-rrt-star``           ``unet``  ``RegionSampler``            ``UniformSampler``
``need-rrt-star``           ``need``  ``RegionSampler``            ``UniformSampler``
``mpt-rrt-star``            ``mpt``   ``RegionSampler``            ``UniformSampler``
==========================  ========  ===========================  =====================

Where the weights come from (:class:`Guidance`): a loaded ``predictor`` (shared by many
planners and runs) if given, else ``checkpoint``, else the model's bundled checkpoint
(:mod:`rpnn.weights`), loaded through :func:`rpnn.inference.load_predictor`, the
process-wide cache, on the first prediction (so torch loads only then). A ``spec.region``
given to a neural planner replaces the prediction (no model is loaded,
``inference_time_s`` is 0): the same planner then runs on, e.g., the ground-truth region.

Timing (docs/architecture.md): ``PlanResult.time_s`` is planning alone; ``extras`` adds
``inference_time_s`` (region prediction, from encoding the input to the thresholded mask
at map resolution), ``total_time_s`` (their sum), ``load_time_s`` (the one-off model
load and compile, the same on every result of one predictor once it has seen the map
shape), ``region_cells`` (free cells in the region), ``model``, and ``backend`` and
``precision`` (how the network ran, :mod:`rpnn.inference.backends`).
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Callable, Iterable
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
from rpnn.planning.samplers import Sampler

if TYPE_CHECKING:
    from rpnn.inference import RegionPredictor

logger = logging.getLogger(__name__)

__all__ = ["NEURAL_PLANNERS", "Guidance", "NeuralKind", "NeuralPlanner", "model_of"]


@dataclass(frozen=True, eq=False)
class Guidance:
    """Which trained model a neural planner predicts with.

    Parameters
    ----------
    checkpoint : str or path, optional
        A ``.safetensors`` file or run directory; ``None`` = the bundled checkpoint of
        the planner's model (:mod:`rpnn.weights`).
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


@dataclass(frozen=True)
class NeuralKind:
    """One row of :data:`NEURAL_PLANNERS`.

    Parameters
    ----------
    model : str
        Model name (``"rpnn"``, ``"unet"``, ``"need"``, ``"mpt"``): whose bundled
        checkpoint is used when the guidance names none.
    sampler : callable
        ``sampler(mask, bias) -> Sampler``: a region sampler class.
    fallback : callable
        ``fallback() -> Sampler``, used when the region holds no free cell (the
        sampler's non-region share on its own, so the planner stays complete).
    """

    model: str
    sampler: Callable[[np.ndarray, float], Sampler] = RegionSampler
    fallback: Callable[[], Sampler] = UniformSampler


#: The neural planners by registry name.
NEURAL_PLANNERS: dict[str, NeuralKind] = {
    "rpnn-rrt-star": NeuralKind("rpnn"),
    "rpnn-informed-rrt-star": NeuralKind("rpnn", RegionInformedSampler, InformedSampler),
    "unet-rrt-star": NeuralKind("unet"),
    "need-rrt-star": NeuralKind("need"),
    "mpt-rrt-star": NeuralKind("mpt"),
}


def model_of(planner: str) -> str | None:
    """The model a planner needs (``None`` for a planner of :mod:`rpnn.planning`)."""
    kind = NEURAL_PLANNERS.get(planner)
    return None if kind is None else kind.model


def needed_models(planners: Iterable[str]) -> list[str]:
    """Models the given planners need, in first-use order."""
    out: list[str] = []
    for p in planners:
        m = model_of(p)
        if m is not None and m not in out:
            out.append(m)
    return out


@dataclass(frozen=True, eq=False)
class NeuralPlanner:
    """RRT* that samples mostly inside a region predicted by a trained network.

    Parameters
    ----------
    name : str
        Registry name reported in results (a key of :data:`NEURAL_PLANNERS`).
    spec : PlannerSpec
        ``region`` (replaces the prediction when given), ``bias`` (``b_h``) and ``rrt``.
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
    >>> res.extras["total_time_s"] == res.extras["inference_time_s"] + res.time_s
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
        predictor = self.load()
        predictor.prepare(problem.map.shape)  # one-off per map shape: load time
        t0 = time.perf_counter()
        mask = predictor.predict(problem)
        return mask, time.perf_counter() - t0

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
            ``time_s`` is planning only; ``extras`` has ``inference_time_s``,
            ``total_time_s``, ``load_time_s``, ``region_cells``, ``model``, ``backend`` and
            ``precision`` (``None`` both for a given region); ``region`` is the mask
            sampled from.
        """
        runtime = {"backend": None, "precision": None}
        if self.spec.region is not None:
            region, inference, load = np.asarray(self.spec.region, dtype=bool), 0.0, 0.0
        else:
            region, inference = self.predict(problem)
            predictor = self.load()
            load = float(predictor.load_time_s)
            runtime = {"backend": predictor.backend, "precision": predictor.precision}
        sampler, cells = self._sampler(problem, region)
        rrt = RRTStar(sampler, self.spec.rrt, name=self.name)
        res = rrt.solve(
            problem, rng, c_star=c_star, termination=termination, record_tree=record_tree,
            seed=seed,
        )  # fmt: skip
        extras = {
            **res.extras,
            "inference_time_s": inference,
            "total_time_s": inference + res.time_s,
            "load_time_s": load,
            "region_cells": cells,
            "model": self.model,
            **runtime,
        }
        return dataclasses.replace(res, extras=extras, region=region)

    def _sampler(self, problem: PlanningProblem, region: np.ndarray) -> tuple[Sampler, int]:
        """The region sampler and the region's free-cell count (fallback when 0)."""
        sampler = self.kind.sampler(region, self.spec.bias)  # checks b_h
        if region.shape != problem.map.shape:
            return sampler, 0  # its bind raises, saying how to fix the mask
        cells = int(np.count_nonzero(region & ~problem.map.occupancy))
        if cells:
            return sampler, cells
        fallback = self.kind.fallback()
        logger.warning(
            "%s: the region holds no free cell; sampling with %s instead",
            self.name,
            type(fallback).__name__,
        )
        return fallback, 0

"""Planners by name: the names ``rpnn plan --planner`` accepts.

Each entry builds a planner from a :class:`PlannerSpec`; every planner has
``solve(problem, rng, *, c_star, termination, record_tree, seed) -> PlanResult``.
The neural planners (``rpnn-rrt-star``, ...; :mod:`rpnn.planning.neural`) load their
model, and torch, only when they first predict.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from rpnn.errors import ConfigError
from rpnn.planning.neural import NeuralPlanner
from rpnn.planning.rrt_star import RRTStar, RRTStarConfig
from rpnn.planning.samplers import (
    DEFAULT_BIAS,
    InformedSampler,
    RegionInformedSampler,
    RegionSampler,
    UniformSampler,
)

if TYPE_CHECKING:
    from rpnn.inference import RegionPredictor


@dataclass(frozen=True, eq=False)
class PlannerSpec:
    """What a planner is built from.

    Parameters
    ----------
    region : ndarray of shape (H, W), bool, optional
        Promising region (required by the region planners). A neural planner given one
        samples from it instead of predicting (``inference_time_s`` is then 0).
    bias : float
        Region sampling probability ``b_h``.
    rrt : RRTStarConfig
        Step, rewire factor and goal radius (shared with the OMPL adapters).
    checkpoint : str or path, optional
        Weights of a neural planner (``.safetensors`` file or run directory); ``None``
        = the bundled checkpoint of the planner's model (:mod:`rpnn.weights`).
    predictor : RegionPredictor, optional
        A loaded predictor for a neural planner, shared across many planners and runs
        so the model loads once; takes precedence over ``checkpoint``.
    """

    region: np.ndarray | None = None
    bias: float = DEFAULT_BIAS
    rrt: RRTStarConfig = field(default_factory=RRTStarConfig)
    checkpoint: str | Path | None = None
    predictor: RegionPredictor | None = None

    def need_region(self, planner: str) -> np.ndarray:
        if self.region is None:
            raise ConfigError(f"planner {planner!r} needs a region: pass --region MASK.png")
        return self.region


def _ours(name: str, make_sampler: Callable[[PlannerSpec, str], object]):
    def build(spec: PlannerSpec):
        return RRTStar(make_sampler(spec, name), spec.rrt, name=name)

    return build


def _ompl(name: str):
    def build(spec: PlannerSpec):
        from rpnn.planning.ompl import OmplPlanner

        return OmplPlanner(name, spec)

    return build


#: Neural planners (:mod:`rpnn.planning.neural`) and the model that predicts their region.
NEURAL_PLANNERS: dict[str, str] = {
    "rpnn-rrt-star": "rpnn",
    "rpnn-informed-rrt-star": "rpnn",
    "unet-rrt-star": "unet",
    "need-rrt-star": "need",
    "mpt-rrt-star": "mpt",
}


def _neural(name: str, sampler=RegionSampler, fallback=UniformSampler):
    def build(spec: PlannerSpec):
        return NeuralPlanner(name, NEURAL_PLANNERS[name], spec, sampler, fallback)

    return build


PLANNERS: dict[str, Callable[[PlannerSpec], object]] = {
    "rrt-star": _ours("rrt-star", lambda s, n: UniformSampler()),
    "informed-rrt-star": _ours("informed-rrt-star", lambda s, n: InformedSampler()),
    "region-rrt-star": _ours(
        "region-rrt-star", lambda s, n: RegionSampler(s.need_region(n), s.bias)
    ),
    "region-informed-rrt-star": _ours(
        "region-informed-rrt-star",
        lambda s, n: RegionInformedSampler(s.need_region(n), s.bias),
    ),
    "rpnn-rrt-star": _neural("rpnn-rrt-star"),
    "rpnn-informed-rrt-star": _neural(
        "rpnn-informed-rrt-star", RegionInformedSampler, InformedSampler
    ),
    "unet-rrt-star": _neural("unet-rrt-star"),
    "need-rrt-star": _neural("need-rrt-star"),
    "mpt-rrt-star": _neural("mpt-rrt-star"),
    "ompl-rrt-star": _ompl("ompl-rrt-star"),
    "ompl-informed-rrt-star": _ompl("ompl-informed-rrt-star"),
    "ompl-bit-star": _ompl("ompl-bit-star"),
    "ompl-region-rrt-star": _ompl("ompl-region-rrt-star"),
}


def make_planner(name: str, spec: PlannerSpec | None = None):
    """Build planner ``name``; unknown names raise ``ConfigError`` listing valid ones."""
    if name not in PLANNERS:
        raise ConfigError(f"unknown planner {name!r}; valid: {', '.join(PLANNERS)}")
    return PLANNERS[name](spec or PlannerSpec())

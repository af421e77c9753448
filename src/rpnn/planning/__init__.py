"""Sampling-based planners that take a region (or none): one compiled RRT* with pluggable
samplers, and OMPL's planners side by side. No model, no torch: the neural planners,
which predict their region first, live one layer up in :mod:`rpnn.guided`."""

from rpnn.planning.neighbours import KNearestRule, RadiusRule, gamma_star
from rpnn.planning.result import PlanResult
from rpnn.planning.rrt_star import RRTStar, RRTStarConfig
from rpnn.planning.samplers import (
    DEFAULT_BIAS,
    InformedSampler,
    RegionInformedSampler,
    RegionSampler,
    UniformSampler,
)
from rpnn.planning.spec import Planner, PlannerSpec
from rpnn.planning.termination import Termination

__all__ = [
    "DEFAULT_BIAS",
    "InformedSampler",
    "KNearestRule",
    "Planner",
    "PlannerSpec",
    "PlanResult",
    "RadiusRule",
    "RRTStar",
    "RRTStarConfig",
    "RegionInformedSampler",
    "RegionSampler",
    "Termination",
    "UniformSampler",
    "gamma_star",
]

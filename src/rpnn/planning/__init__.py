"""Sampling-based planners: one RRT* with pluggable samplers, and OMPL side by side."""

from rpnn.planning.neural import NeuralPlanner
from rpnn.planning.registry import NEURAL_PLANNERS, PLANNERS, PlannerSpec, make_planner
from rpnn.planning.result import PlanResult
from rpnn.planning.rrt_star import RRTStar, RRTStarConfig, gamma_star
from rpnn.planning.samplers import (
    DEFAULT_BIAS,
    InformedSampler,
    RegionInformedSampler,
    RegionSampler,
    UniformSampler,
)
from rpnn.planning.termination import Termination

__all__ = [
    "DEFAULT_BIAS",
    "InformedSampler",
    "NEURAL_PLANNERS",
    "NeuralPlanner",
    "PLANNERS",
    "PlannerSpec",
    "PlanResult",
    "RRTStar",
    "RRTStarConfig",
    "RegionInformedSampler",
    "RegionSampler",
    "Termination",
    "UniformSampler",
    "gamma_star",
    "make_planner",
]

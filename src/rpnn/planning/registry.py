"""The planners of this layer by name: RRT* with each sampler, and OMPL's planners.

Each entry builds a :class:`~rpnn.planning.spec.Planner` from a
:class:`~rpnn.planning.spec.PlannerSpec`. These planners take a region (or none) and
never a model; the neural planners, which predict their region first, are registered one
layer up (:mod:`rpnn.guided`), and :mod:`rpnn.planners` joins both tables into the one
that ``rpnn plan --planner`` accepts.
"""

from __future__ import annotations

from collections.abc import Callable

from rpnn.planning.ompl import OMPL_PLANNERS, OmplPlanner
from rpnn.planning.rrt_star import RRTStar
from rpnn.planning.samplers import (
    InformedSampler,
    RegionInformedSampler,
    RegionSampler,
    Sampler,
    UniformSampler,
)
from rpnn.planning.spec import Planner, PlannerSpec

__all__ = ["BASE_PLANNERS"]


def _ours(name: str, make_sampler: Callable[[PlannerSpec], Sampler]):
    def build(spec: PlannerSpec) -> Planner:
        return RRTStar(make_sampler(spec), spec.rrt, name=name)

    return build


def _ompl(name: str):
    def build(spec: PlannerSpec) -> Planner:
        return OmplPlanner(name, spec)  # says which extra to install if ompl is missing

    return build


#: Planners that need no model: ``name -> build(spec) -> Planner``.
BASE_PLANNERS: dict[str, Callable[[PlannerSpec], Planner]] = {
    "rrt-star": _ours("rrt-star", lambda s: UniformSampler()),
    "informed-rrt-star": _ours("informed-rrt-star", lambda s: InformedSampler()),
    "region-rrt-star": _ours(
        "region-rrt-star", lambda s: RegionSampler(s.need_region("region-rrt-star"), s.bias)
    ),
    "region-informed-rrt-star": _ours(
        "region-informed-rrt-star",
        lambda s: RegionInformedSampler(s.need_region("region-informed-rrt-star"), s.bias),
    ),
    **{name: _ompl(name) for name in OMPL_PLANNERS},
}

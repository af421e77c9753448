"""The planners of this layer as registry rows: RRT* with each sampler, and OMPL's planners.

Each row is a :class:`~rpnn.planning.entry.PlannerEntry` whose ``build(spec, guidance)``
makes a :class:`~rpnn.planning.spec.Planner` from a
:class:`~rpnn.planning.spec.PlannerSpec` (``guidance`` is for the neural planners and
ignored here). These planners take a region (or none) and never a model; the neural
planners, which predict their region first, are described one layer up
(:mod:`rpnn.guided`), and :mod:`rpnn.planners` joins both into the one registry that
``rpnn plan --planner`` accepts.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from rpnn.errors import ConfigError
from rpnn.planning.car import CarRRTStar, CorridorSampler
from rpnn.planning.car_region import HEADING_RULES, HeadingRule
from rpnn.planning.entry import BIAS, RRT_PARAMS, Param, PlannerEntry
from rpnn.planning.hybrid_astar import HybridAStar, HybridAStarConfig
from rpnn.planning.ompl import OMPL_CAR_PLANNERS, OMPL_PLANNERS, OmplCarPlanner, OmplPlanner
from rpnn.planning.rrt_star import RRTStar
from rpnn.planning.samplers import (
    InformedSampler,
    RegionInformedSampler,
    RegionSampler,
    Sampler,
    UniformSampler,
)
from rpnn.planning.spec import PlannerSpec

__all__ = [
    "BASE_PLANNERS",
    "CORRIDOR_WIDTH",
    "HEADING",
    "LEARNED_HEADING",
    "ChoiceParam",
    "heading_param",
    "heading_rule",
]


@dataclass(frozen=True)
class ChoiceParam(Param):
    """A setting that takes one of a few names, held as its index (a float, as every
    :class:`~rpnn.planning.entry.Param`, so a sweep can step through it).

    ``check`` takes a name of ``choices`` or its index; :meth:`choice` turns the index
    back into the name.
    """

    choices: tuple[str, ...] = ()

    def check(self, value: Any) -> float:
        if isinstance(value, str):
            if value in self.choices:
                return float(self.choices.index(value))
            raise ConfigError(
                f"{self.name} must be one of {', '.join(self.choices)}, got {value!r}"
            )
        v = super().check(value)
        if v != int(v):
            raise ConfigError(
                f"{self.name} must be one of {', '.join(self.choices)} (or its index "
                f"0..{len(self.choices) - 1}), got {value!r}"
            )
        return v

    def choice(self, value: float) -> str:
        """The name of index ``value``."""
        return self.choices[int(value)]

    def describe(self) -> dict:
        return {**super().describe(), "choices": list(self.choices)}


def heading_param(default: str) -> ChoiceParam:
    """The ``heading`` setting of a guided car planner (its region samples' headings,
    :class:`~rpnn.planning.car_region.HeadingRule`) with the row's own default."""
    return ChoiceParam(
        "heading", float(HEADING_RULES.index(default)), 0.0, float(len(HEADING_RULES) - 1),
        low_open=False, high_open=False,
        help="region samples' headings: uniform; region (the region's local direction, either "
        "sense); forward (a corridor path's own sense)",
        choices=HEADING_RULES,
    )  # fmt: skip


#: ``heading`` of ``car-corridor-rrt-star``: default ``forward`` and of the learned car rows:
#: default ``region``, chosen by the sweep on the car sets' training problems
#: (BENCHMARKS.md, "Car guidance: the sweep on training problems").
HEADING = heading_param("forward")
LEARNED_HEADING = heading_param("region")
#: The corridor's half-width (``car-corridor-rrt-star``).
CORRIDOR_WIDTH = Param(
    "corridor_width", 0.0, 0.0, low_open=False,
    help="corridor half-width in cells; 0: 1.6 x (the footprint's reach + half the turning "
    "radius)",
)  # fmt: skip


def heading_rule(spec: PlannerSpec, param: ChoiceParam = HEADING) -> HeadingRule:
    """The heading rule of ``spec.options["heading"]`` (``param``'s default when unset)."""
    return HeadingRule(param.choice(spec.options.get("heading", param.default)))


def _ours(name: str, needs: str, sampler: str, make_sampler: Callable[[PlannerSpec], Sampler],
          summary: str) -> PlannerEntry:  # fmt: skip
    def build(spec: PlannerSpec, guidance=None) -> RRTStar:
        return RRTStar(make_sampler(spec), spec.rrt, name=name)

    params = (*RRT_PARAMS, BIAS) if needs == "region" else RRT_PARAMS
    return PlannerEntry(name, needs, sampler, build, params, summary=summary)


def _car(name: str, sampler: str, make_sampler: Callable[[PlannerSpec], Sampler], summary: str,
         params=RRT_PARAMS) -> PlannerEntry:  # fmt: skip
    def build(spec: PlannerSpec, guidance=None) -> CarRRTStar:
        return CarRRTStar(make_sampler(spec), spec.rrt, name=name)

    return PlannerEntry(name, "nothing", sampler, build, params, summary=summary, space="se2")


def _ompl(name: str) -> PlannerEntry:
    kind = OMPL_PLANNERS[name]

    def build(spec: PlannerSpec, guidance=None) -> OmplPlanner:
        return OmplPlanner(name, spec)  # says which extra to install if ompl is missing

    return PlannerEntry(
        name, "region" if kind.region else "nothing", kind.sampler, build, RRT_PARAMS,
        extra="ompl", summary=f"OMPL's {kind.ompl_class} through the adapter",
    )  # fmt: skip


def _ompl_car(name: str) -> PlannerEntry:
    kind = OMPL_CAR_PLANNERS[name]

    def build(spec: PlannerSpec, guidance=None) -> OmplCarPlanner:
        return OmplCarPlanner(name, spec)

    return PlannerEntry(
        name, "nothing", kind.sampler, build, RRT_PARAMS, extra="ompl",
        summary=f"OMPL's {kind.ompl_class} in its Dubins / Reeds-Shepp space", space="se2",
    )  # fmt: skip


_HYBRID = HybridAStarConfig()
#: Hybrid A*'s settings (its own, in ``PlannerSpec.options``; the car RRT*'s ``step`` and
#: ``goal_radius`` keep their sense: the longest steering curve added at once, and the
#: distance within which the goal curve is tried at every step).
HYBRID_PARAMS = (
    Param(
        "step", 0.0, 0.0, low_open=False, help="longest analytic expansion in cells (0: any length)"
    ),
    Param(
        "goal_radius",
        _HYBRID.goal_radius,
        0.0,
        low_open=False,
        help="cells: every expansion this close (steering distance) tries the goal curve",
    ),
    Param(
        "bins",
        _HYBRID.bins,
        4,
        3600,
        low_open=False,
        high_open=False,
        help="heading bins of the closed-set grid",
    ),
    Param(
        "primitive_length",
        _HYBRID.primitive_length,
        0.0,
        help="arc length of a motion primitive in cells",
    ),
    Param(
        "expansion_interval",
        _HYBRID.expansion_interval,
        1,
        low_open=False,
        help="an analytic expansion every this many expansions",
    ),
    Param("heuristic_weight", _HYBRID.heuristic_weight, 0.0, help="w in f = g + w h"),
    Param(
        "reverse_penalty",
        _HYBRID.reverse_penalty,
        1.0,
        low_open=False,
        help="factor on reversing arc length in the search cost (not the reported one)",
    ),
    Param(
        "switch_penalty",
        _HYBRID.switch_penalty,
        0.0,
        low_open=False,
        help="cells added to the search cost per change of direction",
    ),
    Param(
        "anytime",
        float(_HYBRID.anytime),
        0.0,
        1.0,
        low_open=False,
        high_open=False,
        help="1: keep searching for cheaper goal curves until the termination",
    ),
)


def _hybrid(spec: PlannerSpec, guidance=None) -> HybridAStar:
    own = dict(spec.options)
    own["max_analytic"] = own.pop("step", 0.0) or math.inf
    own["anytime"] = bool(own.get("anytime", _HYBRID.anytime))
    return HybridAStar(HybridAStarConfig(**own))


#: Planners that need no model, by registry name.
BASE_PLANNERS: dict[str, PlannerEntry] = {
    e.name: e
    for e in (
        _ours("rrt-star", "nothing", "uniform", lambda s: UniformSampler(),
              "RRT* with uniform sampling (k-nearest rewiring)"),
        _ours("informed-rrt-star", "nothing", "uniform, then the informed ellipse",
              lambda s: InformedSampler(), "Informed RRT* (Gammell et al. 2014)"),
        _ours("region-rrt-star", "region", "the region with share b_h, else uniform",
              lambda s: RegionSampler(s.need_region("region-rrt-star"), s.bias),
              "RRT* sampling a given region mask, as the paper's planner"),
        _ours("region-informed-rrt-star", "region",
              "the region with share b_h, else informed; the ellipse once solved",
              lambda s: RegionInformedSampler(s.need_region("region-informed-rrt-star"), s.bias),
              "Informed RRT* sampling a given region mask"),
        *(_ompl(name) for name in OMPL_PLANNERS),
        _car("car-rrt-star", "uniform positions, uniform headings", lambda s: UniformSampler(),
             "RRT* for a car: Dubins or Reeds-Shepp curves, footprint checked along them"),
        _car("car-informed-rrt-star", "uniform, then the Euclidean informed ellipse",
             lambda s: InformedSampler(), "Informed RRT* for a car (the ellipse is admissible)"),
        _car("car-corridor-rrt-star",
             "the point robot's optimal path widened, as a region: p^2, adaptive share from "
             "b_h, else informed; headings uniform or along the path",
             lambda s: CorridorSampler(s.bias, s.options.get("corridor_width") or None,
                                       heading_rule(s)),
             "car RRT* guided by the exact point-robot path (the oracle): geometric guidance",
             (*RRT_PARAMS, BIAS, CORRIDOR_WIDTH, HEADING)),
        PlannerEntry(
            "hybrid-a-star", "nothing", "none: a deterministic search over (x, y, heading "
            "bin) with arc primitives and analytic Dubins / Reeds-Shepp expansions", _hybrid,
            HYBRID_PARAMS, summary="Hybrid A* (Dolgov et al. 2008; Nav2's Smac Hybrid-A*)",
            space="se2",
        ),
        *(_ompl_car(name) for name in OMPL_CAR_PLANNERS),
    )
}  # fmt: skip

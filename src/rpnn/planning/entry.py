"""How a planner describes itself: what it needs, what it samples, the settings it takes.

Every row of the planner registry (:data:`rpnn.planners.PLANNERS`) is a
:class:`PlannerEntry`, as OMPL's planners declare their parameters: callers ask the entry
whether a planner needs a region or a model, which model, which optional extra, and which
settings it accepts with their defaults and ranges, instead of testing its name. The
entry's ``build(spec, guidance)`` makes the planner; ``guidance`` (which model a neural
planner predicts with, :class:`rpnn.guided.Guidance`) is opaque here and ignored by the
planners of this layer.

Examples
--------
>>> STEP.check(20.0)
20.0
>>> STEP.check(-1.0)
Traceback (most recent call last):
...
rpnn.errors.ConfigError: step (steer length in cells) must be in (0, inf), got -1.0
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from rpnn.errors import ConfigError
from rpnn.planning.rrt_star import RRTStarConfig
from rpnn.planning.samplers import DEFAULT_BIAS
from rpnn.planning.spec import Planner, PlannerSpec

__all__ = [
    "BIAS",
    "GOAL_RADIUS",
    "NEEDS",
    "REWIRE_FACTOR",
    "RRT_PARAMS",
    "SPACES",
    "STEP",
    "Param",
    "PlannerEntry",
]

#: What a planner needs besides the problem: nothing, a region (mask or probabilities),
#: or a model that predicts the region.
NEEDS = ("nothing", "region", "model")
#: The state spaces a planner plans in: points ``(x, y)`` (a
#: :class:`~rpnn.maps.grid.PlanningProblem`) or car poses ``(x, y, theta)`` (a
#: :class:`~rpnn.maps.poses.CarProblem`).
SPACES = ("r2", "se2")


@dataclass(frozen=True)
class Param:
    """One setting a planner accepts, with its default and its open or closed range.

    Parameters
    ----------
    name : str
        The keyword of :func:`rpnn.planners.make_planner` (and of ``rpnn plan``'s flag,
        with ``-`` for ``_``).
    default : float
    low, high : float
        The range; ``low_open`` / ``high_open`` exclude the bound.
    help : str
        One line for the CLI, the page and the API.
    """

    name: str
    default: float
    low: float = -math.inf
    high: float = math.inf
    low_open: bool = True
    high_open: bool = True
    help: str = ""

    def check(self, value: Any) -> float:
        """``value`` as a float, or a :class:`~rpnn.errors.ConfigError` naming the range."""
        try:
            v = float(value)
        except (TypeError, ValueError):
            v = math.nan
        above = v > self.low if self.low_open else v >= self.low
        below = v < self.high if self.high_open else v <= self.high
        if not (above and below):
            lo = "(" if self.low_open else "["
            hi = ")" if self.high_open else "]"
            what = f" ({self.help})" if self.help else ""
            raise ConfigError(
                f"{self.name}{what} must be in {lo}{self.low:g}, {self.high:g}{hi}, got {value!r}"
            )
        return v

    def describe(self) -> dict:
        """The setting as JSON-ready values (``None`` for an infinite bound)."""
        finite = lambda x: None if math.isinf(x) else x  # noqa: E731
        return {
            "name": self.name,
            "default": self.default,
            "low": finite(self.low),
            "high": finite(self.high),
            "low_open": self.low_open,
            "high_open": self.high_open,
            "help": self.help,
        }


_RRT = RRTStarConfig()
STEP = Param("step", _RRT.step, 0.0, help="steer length in cells")
GOAL_RADIUS = Param("goal_radius", _RRT.goal_radius, 0.0, help="goal region radius in cells")
REWIRE_FACTOR = Param(
    "rewire_factor", _RRT.rewire_factor, 1.0, low_open=False,
    help="k_rrt (or gamma) over its asymptotic-optimality minimum; >= 1",
)  # fmt: skip
BIAS = Param(
    "bias", DEFAULT_BIAS, 0.0, 1.0, low_open=False, high_open=False,
    help="region sampling probability b_h",
)  # fmt: skip
#: The RRT* settings every planner of ours takes (and the OMPL adapters map to theirs).
RRT_PARAMS = (STEP, GOAL_RADIUS, REWIRE_FACTOR)


@dataclass(frozen=True)
class PlannerEntry:
    """One planner of the registry, as it describes itself.

    Parameters
    ----------
    name : str
        The registry name.
    needs : str
        One of :data:`NEEDS`: ``"region"`` planners refuse to build without
        ``PlannerSpec.region``; ``"model"`` planners predict their region with ``model``
        (a given region replaces the prediction).
    sampler : str
        What it samples, in a few words (the CLI, the page and the reports show it).
    build : callable
        ``build(spec, guidance) -> Planner``.
    params : tuple of Param
        The settings it accepts besides those of its model.
    model : str, optional
        The network architecture whose region it samples (``needs == "model"``).
    extra : str, optional
        The pip extra it needs (``"ompl"``), ``None`` when the default install runs it.
    summary : str
        One line saying what it is.
    space : str
        One of :data:`SPACES`: what it plans for, a point robot or a car.
    """

    name: str
    needs: str
    sampler: str
    build: Callable[[PlannerSpec, Any], Planner]
    params: tuple[Param, ...] = RRT_PARAMS
    model: str | None = None
    extra: str | None = None
    summary: str = ""
    space: str = "r2"

    def __post_init__(self) -> None:
        if self.needs not in NEEDS:
            raise ConfigError(f"planner {self.name!r}: needs must be one of {NEEDS}")
        if self.space not in SPACES:
            raise ConfigError(f"planner {self.name!r}: space must be one of {SPACES}")
        if (self.needs == "model") != (self.model is not None):
            raise ConfigError(f"planner {self.name!r}: a model is given exactly when needed")

    @property
    def needs_region(self) -> bool:
        """Whether it refuses to build without a region."""
        return self.needs == "region"

    @property
    def needs_model(self) -> bool:
        """Whether it predicts its region with a trained network."""
        return self.needs == "model"

    @property
    def samples_region(self) -> bool:
        """Whether it samples a region at all (given or predicted)."""
        return self.needs != "nothing"

    def takes(self, name: str) -> bool:
        """Whether ``name`` is one of its settings."""
        return any(p.name == name for p in self.params)

    def param(self, name: str) -> Param:
        """The setting ``name``, or a :class:`~rpnn.errors.ConfigError` listing them."""
        for p in self.params:
            if p.name == name:
                return p
        valid = ", ".join(p.name for p in self.params) or "none"
        raise ConfigError(f"planner {self.name!r} takes no setting {name!r}; valid: {valid}")

    def describe(self) -> dict:
        """The entry as JSON-ready values (``GET /api/planners``, ``rpnn plan --list``)."""
        return {
            "name": self.name,
            "needs": self.needs,
            "model": self.model,
            "sampler": self.sampler,
            "extra": self.extra,
            "summary": self.summary,
            "space": self.space,
            "params": [p.describe() for p in self.params],
        }

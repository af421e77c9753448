"""Request bodies of the JSON API (pydantic models: FastAPI validates them and documents
them in the OpenAPI schema, ``/openapi.json``, shown at ``/api``). Limits that depend on
the server's :class:`~rpnn.serve.config.ServeConfig` are checked by the handlers."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

from rpnn.planning.samplers import DEFAULT_BIAS

__all__ = ["GenerateIn", "MapIn", "OracleIn", "PlanIn", "PredictIn", "ProblemIn"]

_SIDE = Field(ge=2, le=1 << 16)
_Coord = Annotated[float, Field(allow_inf_nan=False)]
_Point = tuple[_Coord, _Coord]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class MapIn(_Strict):
    """An occupancy grid: ``bits`` = base64 of ``numpy.packbits`` of the ``(H, W)`` grid,
    row-major, 1 = obstacle."""

    height: int = _SIDE
    width: int = _SIDE
    bits: str


class ProblemIn(_Strict):
    """A map with a start and a goal ``(x, y)`` in cell units (origin top-left)."""

    map: MapIn
    start: _Point
    goal: _Point


class PlanIn(_Strict):
    """One run of one planner of :data:`rpnn.planners.PLANNERS`."""

    problem: ProblemIn
    planner: str = "rrt-star"
    seed: int = Field(default=0, ge=0, le=2**63 - 1)
    bias: float = Field(default=DEFAULT_BIAS, ge=0.0, le=1.0, description="b_h")
    max_samples: int = Field(default=5000, ge=1)
    epsilon: float = Field(default=0.03, ge=0.0, allow_inf_nan=False)
    time_limit: float | None = Field(default=None, gt=0.0, allow_inf_nan=False)
    c_star: float | None = Field(
        default=None, gt=0.0, allow_inf_nan=False,
        description="optimal cost if known (from /api/oracle); computed when absent",
    )  # fmt: skip
    tree: bool = Field(default=True, description="return the tree's edges")
    guidance: Literal["auto", "sync", "async"] = Field(
        default="auto",
        description="a neural planner's guidance mode: 'sync' plans once the region is "
        "predicted, 'async' plans at once and switches to the region when it arrives, "
        "'auto' the planner's own (rpnn-rrt-star: async)",
    )
    region: Literal["none", "optimal"] = Field(
        default="none",
        description="'optimal': give the planner the exact region label (free cells near the "
        "optimal path), which region planners need and which replaces a neural prediction",
    )


class PredictIn(_Strict):
    """The region a neural planner's model predicts."""

    problem: ProblemIn
    planner: str = "rpnn-rrt-star"


class OracleIn(_Strict):
    """The exact optimal path."""

    problem: ProblemIn


class GenerateIn(_Strict):
    """A map of a family of :data:`rpnn.maps.families.FAMILIES` with a sampled problem."""

    family: str
    height: int = Field(default=128, ge=2, le=1 << 16)
    width: int = Field(default=128, ge=2, le=1 << 16)
    seed: int = Field(default=0, ge=0, le=2**63 - 1)

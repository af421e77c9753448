"""Request bodies of the JSON API (pydantic models: FastAPI validates them and documents
them in the OpenAPI schema, ``/openapi.json``, shown at ``/api``). Limits that depend on
the server's :class:`~rpnn.serve.config.ServeConfig` are checked by the handlers."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

from rpnn.planning.samplers import DEFAULT_BIAS

__all__ = [
    "FootprintIn",
    "GenerateIn",
    "MapIn",
    "OracleIn",
    "PlanIn",
    "PredictIn",
    "ProblemIn",
    "RobotIn",
]

_SIDE = Field(ge=2, le=1 << 16)
_Coord = Annotated[float, Field(allow_inf_nan=False)]
_Point = tuple[_Coord, _Coord]
_Pose = tuple[_Coord, _Coord, _Coord]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class MapIn(_Strict):
    """An occupancy grid: ``bits`` = base64 of ``numpy.packbits`` of the ``(H, W)`` grid,
    row-major, 1 = obstacle."""

    height: int = _SIDE
    width: int = _SIDE
    bits: str


class FootprintIn(_Strict):
    """A car's footprint around its reference point (the rear axle), in cells: a
    rectangle (``length`` along the heading, ``width`` across it) or a disc (``radius``,
    or ``length == width`` = its diameter), whose centre lies ``offset`` ahead of the
    reference point (:class:`rpnn.maps.poses.Footprint`). Ranges are checked by the
    library (a 400 that says how to fix them)."""

    kind: Literal["rectangle", "disc"] = "rectangle"
    length: _Coord | None = None
    width: _Coord | None = None
    radius: _Coord | None = None
    offset: _Coord = 0.0


class RobotIn(_Strict):
    """What plans: ``"point"`` (the default) or ``"car"`` with a ``turning_radius`` (cells,
    > 0), ``reverse`` (``true``: Reeds–Shepp, forward and reverse; ``false``: Dubins) and
    a ``footprint``: an object, or the CLI's text (``"L,W[,OFFSET]"``, ``"disc:R[,OFFSET]"``;
    default ``"3,1.5,0.75"``, ``rpnn plan --footprint``)."""

    kind: Literal["point", "car"] = "point"
    turning_radius: _Coord | None = None
    reverse: bool = False
    footprint: FootprintIn | Annotated[str, Field(max_length=64)] | None = None


class ProblemIn(_Strict):
    """A map with a start and a goal in cell units (origin top-left): points ``(x, y)``
    for a point robot, poses ``(x, y, theta)`` for a car (``theta`` in radians from
    ``+x`` towards ``+y``, i.e. clockwise on the image)."""

    map: MapIn
    start: _Point | _Pose
    goal: _Point | _Pose
    robot: RobotIn | None = Field(default=None, description="absent: a point robot")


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
        description="optimal cost if known (from /api/oracle); computed when absent. A car "
        "has no exact optimum: give its reference cost c_ref, or none to run the budget",
    )  # fmt: skip
    tree: bool = Field(
        default=True,
        description="return the tree's edges (a car's as chords of its curves, see tree_chords)",
    )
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
    """A map of a family of :data:`rpnn.maps.families.FAMILIES` with a sampled problem
    (start and goal poses where this car fits, when ``robot`` is a car)."""

    family: str
    height: int = Field(default=128, ge=2, le=1 << 16)
    width: int = Field(default=128, ge=2, le=1 << 16)
    seed: int = Field(default=0, ge=0, le=2**63 - 1)
    robot: RobotIn | None = Field(default=None, description="absent: a point robot")

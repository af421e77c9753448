"""``rpnn plan``: run one planner on one problem."""

from __future__ import annotations

import argparse
import json

from rpnn.commands import summary
from rpnn.commands._args import (
    add_guidance_arg,
    add_inference_args,
    inference_kwargs,
    point_or_pose,
    positive_float,
    positive_int,
)
from rpnn.errors import ConfigError

#: ``--units``: the names of :data:`rpnn.maps.io.UNITS`.
UNITS = ("auto", "cells", "m")


def _c_star(text: str) -> str | float | None:
    if text == "none":
        return None
    if text == "auto":
        return text
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not value > 0:
        raise argparse.ArgumentTypeError(f"--c-star takes auto, none or a cost > 0, got {text!r}")
    return value


def add_parser(sub: argparse._SubParsersAction) -> None:
    from rpnn.planners import PLANNERS
    from rpnn.planning import DEFAULT_BIAS, RRTStarConfig

    defaults = RRTStarConfig()
    p = sub.add_parser(
        "plan",
        help=summary("plan"),
        description=(
            "Plan from start to goal. By default c* comes from the exact oracle and the run "
            "stops at (1 + epsilon) c* or after --max-samples samples (paper §4.3)."
        ),
    )
    p.add_argument(
        "--map", required=True,
        help="map file: .png (RGB or black/white), .map, .npy, or .yaml (a ROS map_server map "
        "in metres: resolution, origin); example:NAME for a shipped ROS map (example:parking)",
    )  # fmt: skip
    p.add_argument(
        "--units", choices=UNITS, default="auto",
        help="units of the poses, --turning-radius, --footprint, --spacing and a --c-star "
        "value: cells, or m (metres in the map's world frame, yaw counter-clockwise as in "
        "ROS); auto (default): m on a map with a metric frame (.yaml), else cells. --step "
        "and --goal-radius are always cells",
    )  # fmt: skip
    p.add_argument(
        "--start", type=point_or_pose,
        help="start X,Y; a car's X,Y,THETA (THETA in radians: in cells from +x towards +y, "
        "i.e. clockwise on the image; in metres the ROS yaw). A negative X needs "
        "--start=-X,Y,THETA",
    )  # fmt: skip
    p.add_argument("--goal", type=point_or_pose, help="goal X,Y, or X,Y,THETA for a car")
    p.add_argument("--scen", help="Moving AI .scen file (with --index)")
    p.add_argument("--index", type=int, help="scenario index in --scen")
    p.add_argument(
        "--planner",
        choices=list(PLANNERS),
        metavar="NAME",
        help=f"one of: {', '.join(PLANNERS)} (rrt-star; car-corridor-rrt-star for --robot car)",
    )
    car = p.add_argument_group("car-like robot (--robot car)")
    car.add_argument(
        "--robot", choices=("point", "car"), default="point",
        help="point (the paper's problems) or car: poses X,Y,THETA, Dubins or Reeds-Shepp "
        "curves, a footprint (point)",
    )  # fmt: skip
    car.add_argument(
        "--turning-radius", type=positive_float, help="turning radius (--units: cells or m)"
    )
    car.add_argument(
        "--reverse", action="store_true", help="the car may reverse (Reeds-Shepp; else Dubins)"
    )
    car.add_argument(
        "--footprint", default="3,1.5,0.75",
        help="LENGTH,WIDTH[,OFFSET] rectangle or disc:RADIUS[,OFFSET] (--units); OFFSET: the "
        "shape's centre ahead of the reference point (3,1.5,0.75 cells; give it in metres "
        "on a ROS map)",
    )  # fmt: skip
    car.add_argument(
        "--out", help="write the car's path to PATH.csv or PATH.json (schema rpnn-car-path: "
        "poses with arc length, direction and segment; rpnn.maps.io.car_path); in metres "
        "in the map's world frame with --units m, else cells",
    )  # fmt: skip
    car.add_argument(
        "--spacing", type=positive_float,
        help="largest arc length between two poses of --out (--units; default a quarter "
        "cell: 0.25 cells, or 0.25 x the resolution in metres)",
    )  # fmt: skip
    p.add_argument(
        "--region",
        help="region mask PNG (white = region), for region planners; a neural planner "
        "given one uses it instead of predicting",
    )
    p.add_argument(
        "--checkpoint",
        help="weights of a neural planner (.safetensors or run directory; default: the "
        "library's bundle of its model: rpnn-general for RPNN; rpnn for the CEMP-only one)",
    )
    p.add_argument(
        "--bias",
        type=float,
        help=f"region sampling probability b_h of the region and neural planners "
        f"({DEFAULT_BIAS}; rpnn-rrt-star's largest share)",
    )
    p.add_argument("--max-samples", type=positive_int, default=5000, help="sample budget (5000)")
    p.add_argument("--epsilon", type=float, default=0.03, help="stop at (1+eps) c* (0.03)")
    p.add_argument(
        "--c-star",
        type=_c_star,
        default="auto",
        help="optimal cost: auto (exact oracle), none (no early stop) or a value (--units)",
    )
    p.add_argument("--time-limit", type=float, help="stop after this many seconds")
    p.add_argument(
        "--step",
        type=float,
        help=f"steer length in cells (the planner's default: {defaults.step:g} for RRT*; "
        "Hybrid A*'s longest analytic expansion, no limit)",
    )
    p.add_argument(
        "--goal-radius",
        type=float,
        help=f"goal region radius in cells (the planner's default: {defaults.goal_radius:g})",
    )
    add_inference_args(p)
    # One run in a fresh process: starting the worker process of asynchronous guidance
    # costs about 2 s of wall clock to hide a few ms (BENCHMARKS.md, "Guidance that pays").
    add_guidance_arg(p, "sync", why=" (a single run; async starts a worker process, ~2 s)")
    p.add_argument("--seed", type=int, default=0, help="seed (0)")
    p.add_argument("--json", action="store_true", help="print the result as one JSON object")
    p.add_argument("--plot", help="write a PNG: map, region, tree, path")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.api import PlanSettings, plan
    from rpnn.guided import Guidance
    from rpnn.maps.examples import resolve_map
    from rpnn.maps.io import load_mask_png, load_problem
    from rpnn.oracle import resolve_c_star
    from rpnn.planners import DEFAULT_CAR_PLANNER, DEFAULT_PLANNER, planner_entry
    from rpnn.planning import Termination

    car = args.robot == "car"
    if args.out and not car:
        raise ConfigError("--out writes a car's path (--robot car); for a point robot use --json")
    args.map = resolve_map(args.map)
    args.planner = args.planner or (DEFAULT_CAR_PLANNER if car else DEFAULT_PLANNER)
    entry = planner_entry(args.planner)
    problem = _car_problem(args) if car else load_problem(
        args.map, start_xy=_point(args.start, "--start"), goal_xy=_point(args.goal, "--goal"),
        scen_path=args.scen, scen_index=args.index, units=args.units,
    )  # fmt: skip
    frame = problem.map.frame
    metres = _metres(args.units, frame, args.map)
    c_star_arg = args.c_star
    if metres and isinstance(c_star_arg, float):
        c_star_arg = frame.to_cells_length(c_star_arg)
    region = load_mask_png(args.region) if args.region else None
    # a car has no exact optimum: only a given reference cost sets a target
    c_star = (None if c_star_arg == "auto" else c_star_arg) if car else (
        resolve_c_star(c_star_arg, problem))  # fmt: skip
    # only what the user set: a planner's own defaults differ (Hybrid A*'s step)
    given = {"step": args.step, "goal_radius": args.goal_radius}
    own = {k: v for k, v in given.items() if v is not None}
    if args.bias is not None:
        own["bias"] = args.bias  # refused, with the valid settings, by a planner without one
    if region is not None:
        own["region"] = region
    guidance = None
    if entry.needs_model:
        guidance = Guidance(args.checkpoint, **inference_kwargs(args), mode=args.guidance)
    elif args.checkpoint is not None:
        guidance = Guidance(args.checkpoint)  # make_planner says which planners take one
    settings = PlanSettings(
        termination=Termination(args.epsilon, args.max_samples, args.time_limit),
        guidance=guidance, planner=own, c_star=c_star, record_tree=bool(args.plot),
    )  # fmt: skip
    result = plan(problem, args.planner, seed=args.seed, settings=settings)
    if args.plot:
        from rpnn.viz import save_problem_figure

        title = (
            f"{args.planner}: cost {_cost_text(result.cost, frame, 1)}, {result.vertices} vertices"
        )
        drawn = car and result.solved
        save_problem_figure(
            args.plot, problem, path_xy=result.path_xy if result.solved else None,
            region=result.region if result.region is not None else region, tree=result.tree,
            footprints=problem.robot.footprints_along(result.poses) if drawn else None,
            title=title, width_in=5.0,
        )  # fmt: skip
    if args.out:
        _write_path(args, problem, result, frame if metres else None)
    if args.json:
        print(json.dumps(_record(result, c_star, frame, metres)))
    else:
        _print_summary(result, c_star, frame)
    return 0


def _metres(units: str, frame, map_path) -> bool:
    """Whether the command's lengths and poses are metres (``--units``)."""
    if units == "m" and frame is None:
        raise ConfigError(
            f"--units m needs a map with a metric frame (a ROS map_server .yaml); {map_path} "
            "is in cells: give cells, or --units cells"
        )
    return units == "m" or (units == "auto" and frame is not None)


def _record(result, c_star: float | None, frame, metres: bool) -> dict:
    """``rpnn plan --json``: the result in cells, and in metres where the map has a frame."""
    record = result.to_dict()
    record["c_star"] = c_star
    record["units"] = "m" if metres else "cells"
    if frame is not None:

        def metres_of(v):
            return None if v is None else frame.to_world_length(v)

        record["frame"] = frame.describe()
        record["cost_m"] = metres_of(record["cost"])
        record["c_star_m"] = metres_of(c_star)
        if len(result.path_xy):
            record["path_world"] = frame.points_to_world(result.path_xy).tolist()
        if result.poses is not None:
            record["poses_world"] = frame.to_world(result.poses).tolist()
    return record


def _point(xy, flag: str):
    if xy is not None and len(xy) != 2:
        raise ConfigError(f"{flag} takes X,Y for a point robot; a pose X,Y,THETA needs --robot car")
    return xy


def _car_problem(args: argparse.Namespace):
    """The car problem of ``rpnn plan --robot car``: in cells, converted from metres when
    ``--units`` says so (the map's frame)."""
    from rpnn.errors import InvalidProblemError
    from rpnn.maps.io import load_map
    from rpnn.maps.poses import CarProblem, CarRobot, Footprint

    if args.scen is not None:
        raise ConfigError("--scen holds point problems; give a car's --start and --goal poses")
    gridmap = load_map(args.map)
    frame = gridmap.frame
    metres = _metres(args.units, frame, args.map)
    unit = "m" if metres else "cells"
    if args.turning_radius is None:
        raise ConfigError(f"--robot car needs --turning-radius R ({unit})")
    for flag, pose in (("--start", args.start), ("--goal", args.goal)):
        if pose is None or len(pose) != 3:
            raise ConfigError(f"--robot car needs {flag} X,Y,THETA (THETA in radians)")
    fp, radius, start, goal = (
        Footprint.parse(args.footprint), args.turning_radius, args.start, args.goal)  # fmt: skip
    if metres:
        k = 1.0 / frame.resolution
        fp = Footprint(fp.kind, fp.length * k, fp.width * k, fp.offset * k)
        radius = frame.to_cells_length(radius)
        start, goal = (tuple(frame.to_cells(p).tolist()) for p in (args.start, args.goal))
    robot = CarRobot(radius, fp, reverse=args.reverse)
    try:
        return CarProblem(gridmap, start, goal, robot)
    except (InvalidProblemError, ConfigError) as err:
        if not metres:
            raise
        h, w = gridmap.shape
        corners = frame.points_to_world([(0, 0), (w, 0), (0, h), (w, h)])
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        raise type(err)(
            f"{err} (in cells; given in metres: start {_pose_text(args.start)} = "
            f"{_pose_text(start)} cells, goal {_pose_text(args.goal)} = {_pose_text(goal)} "
            f"cells, turning radius {args.turning_radius:g} m = {radius:g} cells; the map "
            f"spans x {lo[0]:g}..{hi[0]:g} m, y {lo[1]:g}..{hi[1]:g} m)"
        ) from None


def _pose_text(pose) -> str:
    return "(" + ", ".join(f"{v:.4g}" for v in pose) + ")"


def _write_path(args: argparse.Namespace, problem, result, frame) -> None:
    """``--out``: the path in the map's world frame (metres) given a ``frame``, else cells."""
    from pathlib import Path

    from rpnn.fileio import atomic_write_text
    from rpnn.maps.io.car_path import car_path_samples, car_path_text

    fmt = Path(args.out).suffix.lower().lstrip(".")
    if fmt not in ("csv", "json"):
        raise ConfigError(f"--out takes a .csv or .json file, got {args.out!r}")
    if not result.solved:
        raise ConfigError(f"no path found within the budget: nothing written to {args.out}")
    spacing = args.spacing
    if spacing is None:  # a quarter cell, in the file's units
        spacing = 0.25 if frame is None else frame.to_world_length(0.25)
    samples = car_path_samples(result.poses, problem.robot, spacing, frame=frame)
    atomic_write_text(args.out, car_path_text(samples, fmt))


def _cost_text(cost: float, frame, digits: int = 3) -> str:
    """A cost in cells, and in metres where the map has a frame."""
    text = f"{cost:.{digits}f}"
    if frame is None or cost != cost or cost == float("inf"):
        return text
    return f"{text} cells ({frame.to_world_length(cost):.{digits}f} m)"


def _print_summary(result, c_star: float | None, frame=None) -> None:
    status = (
        "success" if result.success
        else "solved" if result.solved
        else "no path found within the budget"
    )  # fmt: skip
    ref = "c_ref" if result.poses is not None else "c*"
    ratio = f" = {result.cost / c_star:.4f} {ref}" if c_star and result.solved else ""
    print(
        f"{result.planner}: {status}, cost {_cost_text(result.cost, frame)}{ratio}, "
        f"{result.samples} samples, {result.vertices} vertices, {1e3 * result.time_s:.1f} ms"
    )
    if result.first_solution_samples is not None:
        print(
            f"first solution after {result.first_solution_samples} samples "
            f"({1e3 * (result.first_solution_time_s or 0):.1f} ms)"
        )
    if result.inference_time_s is not None:
        x = result.extras
        ran = f" ({x['backend']}, {x['precision']})" if x.get("backend") else ""
        inference = f"inference{ran} {1e3 * result.inference_time_s:.1f} ms"
        if result.guidance == "async":
            when = (
                "arrived after the run ended"
                if result.region_arrival_samples is None
                else f"arrived after {result.region_arrival_samples} samples "
                f"({1e3 * result.region_arrival_s:.1f} ms)"
            )
            timing = f"{inference} beside the planning: region {when}"
        else:
            timing = f"{inference} + planning {1e3 * result.time_s:.1f} ms"
        print(
            f"{x['model']} region: {x['region_cells']} cells; {timing}; "
            f"total {1e3 * result.total_time_s:.1f} ms "
            f"(model load {1e3 * result.load_time_s:.0f} ms)"
        )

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
    p.add_argument("--map", required=True, help="map file: .png (RGB or black/white), .map, .npy")
    p.add_argument(
        "--start", type=point_or_pose,
        help="start X,Y in cell units; a car's X,Y,THETA (THETA in radians, from +x to +y)",
    )  # fmt: skip
    p.add_argument("--goal", type=point_or_pose, help="goal X,Y, or X,Y,THETA for a car")
    p.add_argument("--scen", help="Moving AI .scen file (with --index)")
    p.add_argument("--index", type=int, help="scenario index in --scen")
    p.add_argument(
        "--planner",
        choices=list(PLANNERS),
        metavar="NAME",
        help=f"one of: {', '.join(PLANNERS)} (rrt-star; car-rrt-star for --robot car)",
    )
    car = p.add_argument_group("car-like robot (--robot car)")
    car.add_argument(
        "--robot", choices=("point", "car"), default="point",
        help="point (the paper's problems) or car: poses X,Y,THETA, Dubins or Reeds-Shepp "
        "curves, a footprint (point)",
    )  # fmt: skip
    car.add_argument("--turning-radius", type=positive_float, help="turning radius in cells")
    car.add_argument(
        "--reverse", action="store_true", help="the car may reverse (Reeds-Shepp; else Dubins)"
    )
    car.add_argument(
        "--footprint", default="3,1.5,0.75",
        help="LENGTH,WIDTH[,OFFSET] rectangle or disc:RADIUS[,OFFSET], cells; OFFSET: the "
        "shape's centre ahead of the reference point (3,1.5,0.75)",
    )  # fmt: skip
    car.add_argument(
        "--out", help="write the car's path to PATH.csv or PATH.json (schema rpnn-car-path: "
        "poses with arc length, direction and segment; rpnn.maps.io.car_path)",
    )  # fmt: skip
    car.add_argument(
        "--spacing", type=positive_float, default=0.25,
        help="arc length between two poses of --out, cells (0.25)",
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
        help="optimal cost: auto (exact oracle), none (no early stop) or a value",
    )
    p.add_argument("--time-limit", type=float, help="stop after this many seconds")
    p.add_argument(
        "--step",
        type=float,
        default=defaults.step,
        help=f"steer length in cells ({defaults.step:g})",
    )
    p.add_argument(
        "--goal-radius",
        type=float,
        default=defaults.goal_radius,
        help=f"goal region radius in cells ({defaults.goal_radius:g})",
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
    from rpnn.maps.io import load_mask_png, load_problem
    from rpnn.oracle import resolve_c_star
    from rpnn.planners import planner_entry
    from rpnn.planning import Termination

    car = args.robot == "car"
    if args.out and not car:
        raise ConfigError("--out writes a car's path (--robot car); for a point robot use --json")
    args.planner = args.planner or ("car-rrt-star" if car else "rrt-star")
    entry = planner_entry(args.planner)
    problem = _car_problem(args) if car else load_problem(
        args.map, start_xy=_point(args.start, "--start"), goal_xy=_point(args.goal, "--goal"),
        scen_path=args.scen, scen_index=args.index,
    )  # fmt: skip
    region = load_mask_png(args.region) if args.region else None
    # a car has no exact optimum: only a given reference cost sets a target
    c_star = (None if args.c_star == "auto" else args.c_star) if car else (
        resolve_c_star(args.c_star, problem))  # fmt: skip
    own = {"step": args.step, "goal_radius": args.goal_radius}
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

        title = f"{args.planner}: cost {result.cost:.1f}, {result.vertices} vertices"
        save_problem_figure(
            args.plot, problem, path_xy=result.path_xy if result.solved else None,
            region=result.region if result.region is not None else region, tree=result.tree,
            footprints=_footprints(problem, result) if car else None, title=title, width_in=5.0,
        )  # fmt: skip
    if args.out:
        _write_path(args, problem, result)
    if args.json:
        record = result.to_dict()
        record["c_star"] = c_star
        print(json.dumps(record))
    else:
        _print_summary(result, c_star)
    return 0


def _point(xy, flag: str):
    if xy is not None and len(xy) != 2:
        raise ConfigError(f"{flag} takes X,Y for a point robot; a pose X,Y,THETA needs --robot car")
    return xy


def _car_problem(args: argparse.Namespace):
    """The car problem of ``rpnn plan --robot car``."""
    from rpnn.maps.io import load_map
    from rpnn.maps.poses import CarProblem, CarRobot, Footprint

    if args.scen is not None:
        raise ConfigError("--scen holds point problems; give a car's --start and --goal poses")
    if args.turning_radius is None:
        raise ConfigError("--robot car needs --turning-radius R (cells)")
    for flag, pose in (("--start", args.start), ("--goal", args.goal)):
        if pose is None or len(pose) != 3:
            raise ConfigError(f"--robot car needs {flag} X,Y,THETA (THETA in radians)")
    robot = CarRobot(args.turning_radius, Footprint.parse(args.footprint), reverse=args.reverse)
    return CarProblem(load_map(args.map), args.start, args.goal, robot)


def _write_path(args: argparse.Namespace, problem, result) -> None:
    from pathlib import Path

    from rpnn.fileio import atomic_write_text
    from rpnn.maps.io.car_path import car_path_samples, car_path_text

    fmt = Path(args.out).suffix.lower().lstrip(".")
    if fmt not in ("csv", "json"):
        raise ConfigError(f"--out takes a .csv or .json file, got {args.out!r}")
    if not result.solved:
        raise ConfigError(f"no path found within the budget: nothing written to {args.out}")
    samples = car_path_samples(result.poses, problem.robot, args.spacing)
    atomic_write_text(args.out, car_path_text(samples, fmt))


def _footprints(problem, result, every: float = 4.0) -> list:
    """The footprint every ``every`` cells of arc length along a car's path."""
    if not result.solved:
        return []
    from rpnn.geometry import steering as st

    fp, r = problem.robot.footprint, problem.robot.turning_radius
    polys = []
    for a, b in zip(result.poses[:-1], result.poses[1:], strict=True):
        path = st.steering_path(problem.robot.steering, a, b, r)
        polys += [fp.polygon(q) for q in path.poses(every)[:-1]]
    return [*polys, fp.polygon(result.poses[-1])]


def _print_summary(result, c_star: float | None) -> None:
    status = (
        "success" if result.success
        else "solved" if result.solved
        else "no path found within the budget"
    )  # fmt: skip
    ref = "c_ref" if result.poses is not None else "c*"
    ratio = f" = {result.cost / c_star:.4f} {ref}" if c_star and result.solved else ""
    print(
        f"{result.planner}: {status}, cost {result.cost:.3f}{ratio}, "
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

"""``rpnn bench``: any planners on any maps, with records, report, OMPL log and Planner Arena DB."""

from __future__ import annotations

import argparse
import shlex

from rpnn.commands import summary
from rpnn.commands._args import (
    add_executor_args,
    add_guidance_arg,
    executor_spec,
    map_size,
    positive_float,
    positive_int,
)


def _checkpoint(text: str) -> tuple[str, str]:
    model, sep, path = text.partition("=")
    if not sep or not model or not path:
        raise argparse.ArgumentTypeError(
            f"--checkpoint takes MODEL=PATH (e.g. rpnn=runs/a), got {text!r}"
        )
    return model, path


def add_parser(sub: argparse._SubParsersAction) -> None:
    from rpnn.planning import DEFAULT_BIAS, RRTStarConfig

    rrt = RRTStarConfig()
    p = sub.add_parser(
        "bench",
        help=summary("bench"),
        description=(
            "Run every planner on every problem of the map sources with the same seeds and "
            "the exact c* of the oracle. A SOURCE is a Moving AI .map (its .scen beside it) "
            "or .scen file, a folder (of .scen files; of maps with a problems.csv: "
            "map,start_x,start_y,goal_x,goal_y; an rpnn dataset, see --split; or a car "
            "problem set with a car-problems.csv, whose c_ref stands for c*, benched with "
            "car planners only) or FAMILY:COUNT (generated CEMP maps of --size). Records "
            "are appended to "
            "OUT/records.jsonl run by run: rerun the same command to resume; add planners "
            "or seeds to extend a bench."
        ),
    )
    p.add_argument("--maps", nargs="+", metavar="SOURCE", help="map sources (see above)")
    p.add_argument("--planners", help="comma-separated planner names (rpnn plan --planner)")
    p.add_argument("--seeds", type=positive_int, default=1, help="runs per planner (1)")
    p.add_argument(
        "--budget-samples",
        type=positive_int,
        metavar="K",
        help="sample budget per run (5000; 1000000 under a time budget alone)",
    )
    p.add_argument(
        "--budget-time",
        type=positive_float,
        metavar="S",
        help="time budget per run in seconds (planning; sync inference comes on top)",
    )
    p.add_argument(
        "--epsilon",
        type=float,
        default=0.03,
        help="success at cost <= (1+E) c*; runs stop there unless --anytime (0.03)",
    )
    p.add_argument(
        "--anytime",
        action="store_true",
        help="run to the budget and record the best cost over time and samples",
    )
    p.add_argument(
        "--problems-per-map",
        type=positive_int,
        metavar="M",
        help="problems per map (scenario files: M evenly spaced; families: 1)",
    )
    p.add_argument("--max-maps", type=positive_int, metavar="N", help="first N maps per source")
    p.add_argument(
        "--size",
        type=map_size,
        default=(256, 256),
        help="map side N or HxW of FAMILY:COUNT sources (256)",
    )
    p.add_argument(
        "--split",
        default="test",
        choices=("train", "val", "test"),
        help="split of dataset sources (test)",
    )
    p.add_argument("--seed", type=int, default=0, help="master seed (0)")
    p.add_argument(
        "--bias",
        type=float,
        default=DEFAULT_BIAS,
        help=f"region sampling probability b_h ({DEFAULT_BIAS})",
    )
    p.add_argument("--step", type=float, default=rrt.step, help=f"steer length ({rrt.step:g})")
    p.add_argument(
        "--goal-radius",
        type=float,
        default=rrt.goal_radius,
        help=f"goal radius ({rrt.goal_radius:g})",
    )
    p.add_argument(
        "--checkpoint",
        type=_checkpoint,
        action="append",
        default=[],
        metavar="MODEL=PATH",
        help="weights of a model's neural planners (default: bundled); repeatable",
    )
    add_guidance_arg(p)
    p.add_argument("--out", default="reports/bench", help="output folder (reports/bench)")
    p.add_argument(
        "--ompl-log", metavar="DIR", help="write OMPL benchmark logs, one per problem, into DIR"
    )
    p.add_argument("--arena-db", metavar="FILE", help="write the Planner Arena SQLite database")
    add_executor_args(p)
    p.add_argument(
        "--report-only",
        action="store_true",
        help="redraw summary, report, figures and OMPL outputs from the records",
    )
    p.add_argument("--no-progress", action="store_true", help="hide the progress bars")
    p.set_defaults(func=run)


def _config(args: argparse.Namespace):
    from rpnn.errors import ConfigError
    from rpnn.evaluation.bench import BenchConfig
    from rpnn.planning import RRTStarConfig

    if not args.maps or not args.planners:
        raise ConfigError("give --maps SOURCE ... and --planners P1,P2 (or --report-only)")
    return BenchConfig(
        sources=tuple(args.maps),
        planners=tuple(p.strip() for p in args.planners.split(",") if p.strip()),
        seeds=args.seeds,
        max_samples=args.budget_samples,
        time_limit_s=args.budget_time,
        epsilon=args.epsilon,
        anytime=args.anytime,
        seed=args.seed,
        problems_per_map=args.problems_per_map,
        max_maps=args.max_maps,
        size=args.size,
        split=args.split,
        bias=args.bias,
        checkpoints=tuple(args.checkpoint),
        rrt=RRTStarConfig(step=args.step, goal_radius=args.goal_radius),
        guidance=args.guidance,
    )


def run(args: argparse.Namespace) -> int:
    from rpnn.errors import ConfigError
    from rpnn.evaluation.bench import run_bench

    if args.executor == "local" and args.workers is not None:
        raise ConfigError("--workers starts a local Dask cluster: use it with --executor dask")
    config = None if args.report_only else _config(args)
    result = run_bench(
        config,
        args.out,
        executor=executor_spec(args),
        progress=not args.no_progress,
        command=shlex.join(["rpnn", *args.argv]),
        ompl_log=args.ompl_log,
        arena_db=args.arena_db,
        report_only=args.report_only,
    )
    skipped = f", {result.skipped} problems skipped" if result.skipped else ""
    print(f"bench: {result.records} records in {result.out}{skipped}; report {result.report}")
    if result.ompl_logs:
        print(f"OMPL logs: {len(result.ompl_logs)} files in {args.ompl_log}")
    if result.arena_db is not None:
        print(f"Planner Arena database: {result.arena_db}")
    return 0

"""``rpnn generate``: make (or resume) a dataset (CEMP families by default)."""

from __future__ import annotations

import argparse

from rpnn.commands import summary
from rpnn.commands._args import add_executor_args, executor_spec, map_size, positive_int, shard_spec


def add_parser(sub: argparse._SubParsersAction) -> None:
    from rpnn.maps.families import CEMP_FAMILIES, FAMILY_MIXES

    p = sub.add_parser(
        "generate",
        help=summary("generate"),
        description=(
            "Generate a deterministic dataset (the CEMP families unless --families says "
            "otherwise). Same options -> byte-identical files, "
            "whatever --workers or --executor. Rerunning an interrupted command resumes it. "
            "With --executor dask the shards are tasks on a Dask cluster whose workers write "
            "them into --out (a folder every worker shares)."
        ),
    )
    p.add_argument("--out", required=True, help="dataset directory")
    p.add_argument("--count", type=positive_int, required=True, help="number of samples")
    p.add_argument("--size", type=map_size, default=(256, 256), help="map side N or HxW (256)")
    p.add_argument(
        "--families",
        default="cemp",
        metavar="MIX|F1,F2,...",
        help=(
            f"a family mix ({', '.join(FAMILY_MIXES)}) or comma-separated families and mixes, "
            f"e.g. 'general,maze' (default cemp: {','.join(CEMP_FAMILIES)})"
        ),
    )
    p.add_argument("--seed", type=int, default=0, help="master seed (0)")
    p.add_argument(
        "--workers", type=positive_int,
        help="worker processes (1), or with --executor dask the workers of a local cluster",
    )  # fmt: skip
    p.add_argument(
        "--shard",
        type=shard_spec,
        default=(0, 1),
        metavar="I/K",
        help="make only part I of K (merge the parts with `rpnn dataset merge`)",
    )
    p.add_argument("--shard-size", type=positive_int, default=500, help="samples per shard file")
    p.add_argument(
        "--region-radius", type=float,
        help="label radius in cells (3%% of side; a car's widening: 2 side / 128)",
    )  # fmt: skip
    p.add_argument(
        "--robot", choices=("point", "car"), default="point",
        help="car: an SE(2) dataset (poses, turning radius and steering per sample, swept "
        "labels by Hybrid A*; the car sets' footprint scaled to the side)",
    )  # fmt: skip
    p.add_argument(
        "--steering", choices=("both", "dubins", "reeds-shepp"), default="both",
        help="car only: which steerings the samples get, in turn (both)",
    )  # fmt: skip
    p.add_argument(
        "--min-distance", type=float,
        help="least start-goal distance as a share of the side (0.5; a car: 0.3)",
    )  # fmt: skip
    add_executor_args(p, workers=False)
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.data.generate import generate_dataset
    from rpnn.data.layout import CarSpec, GenerationConfig
    from rpnn.errors import ConfigError
    from rpnn.executors import open_executor
    from rpnn.maps.families import resolve_families

    car = None
    if args.robot != "car" and args.steering != "both":
        raise ConfigError("--steering is for car datasets: add --robot car")
    if args.robot == "car":
        steerings = ("dubins", "reeds-shepp") if args.steering == "both" else (args.steering,)
        car = CarSpec.scaled(max(args.size), steerings=steerings)
    distance = args.min_distance if args.min_distance is not None else (0.3 if car else 0.5)
    config = GenerationConfig(
        count=args.count,
        size=args.size,
        families=resolve_families(args.families),
        seed=args.seed,
        shard_size=args.shard_size,
        region_radius=args.region_radius,
        min_distance_fraction=distance,
        car=car,
    )
    with open_executor(executor_spec(args)) as executor:
        path = generate_dataset(
            args.out, config, workers=args.workers or 1, part=args.shard,
            progress=not args.no_progress,
            executor=executor if args.executor == "dask" else None,
        )  # fmt: skip
    if args.shard[1] == 1:
        print(f"dataset complete: {path}")
    else:
        print(f"part {args.shard[0]}/{args.shard[1]} complete: {path}")
        print(f"when every part is done: rpnn dataset merge --out {args.out} PART_DIRS...")
    return 0

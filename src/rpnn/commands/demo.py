"""``rpnn demo``: RPNN-RRT* against RRT* on a few unseen CEMP problems, as a report.

The comparison itself is :func:`rpnn.evaluation.demo.run_demo`.
"""

from __future__ import annotations

import argparse

from rpnn.commands import summary
from rpnn.commands._args import add_inference_args, inference_kwargs, positive_int


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "demo",
        help=summary("demo"),
    )
    p.add_argument("--out", default="demo", help="output directory (demo)")
    p.add_argument("--seed", type=int, default=2024, help="seed of the unseen problems (2024)")
    p.add_argument("--runs", type=positive_int, default=5, help="runs per planner and map (5)")
    p.add_argument(
        "--no-car", dest="car", action="store_false",
        help="skip the car-like robot's parking problem (sampling planners against Hybrid A*)",
    )  # fmt: skip
    p.add_argument(
        "--checkpoint", help="region model (default: the bundled general RPNN, rpnn-general)"
    )
    add_inference_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.evaluation.demo import run_demo

    result = run_demo(
        args.out, seed=args.seed, runs=args.runs, checkpoint=args.checkpoint,
        command=f"rpnn demo --out {args.out}", car=args.car, **inference_kwargs(args),
        on_family=lambda i, n, family: print(f"[{i}/{n}] {family} ...", flush=True),
    )  # fmt: skip
    for r in result.families:
        rrt, ours = (r.median(p, "total") for p in ("rrt-star", "rpnn-rrt-star"))
        print(f"{r.family:<12} RRT* {1e3 * rrt:7.1f} ms   RPNN-RRT* {1e3 * ours:7.1f} ms")
    if result.car is not None:
        best = result.car.best_cost
        for name in result.car.results:
            first, cost = (result.car.median(name, w) for w in ("first", "cost"))
            print(f"car {name:<22} first path {1e3 * first:7.1f} ms   {cost / best:.3f} c_best")
        for name in result.car.missing:
            print(f"car: not run, extra missing: {name}")
    print(f"report: {result.report.resolve()}")
    return 0

"""``rpnn reproduce``: the paper's tables and figures, resumable, with a report each."""

from __future__ import annotations

import argparse
import logging

from rpnn.commands import summary
from rpnn.commands._args import (
    add_executor_args,
    add_inference_args,
    executor_spec,
    inference_kwargs,
)
from rpnn.evaluation.config import EXPERIMENTS, SCALES

log = logging.getLogger(__name__)


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "reproduce",
        help=summary("reproduce"),
        description=(
            "Run one experiment of the paper (or `all`, in order) from the config "
            "rpnn/configs/reproduce/SCALE/EXPERIMENT.yaml shipped in the package, appending "
            "one record per run to "
            "OUT/records.jsonl, then write OUT/summary.json, OUT/report.md (with the paper's "
            "numbers beside ours) and the figures. Interrupted runs resume: rerun the same "
            "command. The dataset and trained models are reused when present. The planning "
            "runs (Table 4, Figs. 1 and 7) go through rpnn bench's runner, here or on a Dask "
            "cluster (--executor dask)."
        ),
    )
    p.add_argument("experiment", choices=[*EXPERIMENTS, "all"])
    p.add_argument("--scale", default="cpu", choices=SCALES, help="config set (default cpu)")
    p.add_argument(
        "--config",
        help="YAML file whose keys override the shipped SCALE/EXPERIMENT.yaml config",
    )
    p.add_argument("--out", help="output folder (default reports/EXPERIMENT-SCALE)")
    p.add_argument(
        "--report-only", action="store_true",
        help="rebuild summary, report and figures from the existing records",
    )  # fmt: skip
    add_inference_args(p)
    add_executor_args(p)
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=run)


def _command(args: argparse.Namespace, experiment: str) -> str:
    cmd = f"rpnn reproduce {experiment} --scale {args.scale}"
    if args.config:
        cmd += f" --config {args.config}"
    if args.out:
        cmd += f" --out {args.out}"
    for flag, value in inference_kwargs(args).items():
        if value not in (None, "auto"):
            cmd += f" --{flag} {value}"
    if args.executor != "local":
        cmd += f" --executor {args.executor}"
        cmd += f" --scheduler {args.scheduler}" if args.scheduler else ""
        cmd += f" --workers {args.workers}" if args.workers else ""
    return cmd + (" --report-only" if args.report_only else "")


def run(args: argparse.Namespace) -> int:
    from rpnn.errors import ConfigError
    from rpnn.evaluation.config import load_config
    from rpnn.evaluation.experiments import default_out, reproduce

    if args.experiment == "all" and (args.config or args.out):
        raise ConfigError("`rpnn reproduce all` uses the scale's configs: drop --config/--out")
    if args.executor == "local" and args.workers is not None:
        raise ConfigError("--workers starts a local Dask cluster: use it with --executor dask")
    executor = executor_spec(args)
    names = EXPERIMENTS if args.experiment == "all" else (args.experiment,)
    for name in names:
        cfg = load_config(name, scale=args.scale, path=args.config)
        out = args.out or default_out(name, cfg.scale)
        report = reproduce(
            cfg, out, command=_command(args, name), report_only=args.report_only,
            progress=not args.no_progress, executor=executor, **inference_kwargs(args),
        )  # fmt: skip
        print(f"{name}: {report}")
    return 0

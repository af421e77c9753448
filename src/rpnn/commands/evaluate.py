"""``rpnn evaluate``: region-prediction quality of a checkpoint on a dataset split."""

from __future__ import annotations

import argparse
import json

from rpnn.commands import summary
from rpnn.commands._args import (
    add_inference_args,
    checkpoint_help,
    inference_kwargs,
    positive_int,
)


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "evaluate",
        help=summary("evaluate"),
        description=(
            "Predict the region of every sample of a split at map resolution (the network's "
            "output upsampled, 0 on obstacles, thresholded at 0.5) and compare it with the "
            "ground truth on free space, beside the ceiling: the scores of a perfect "
            "prediction at the network's resolution."
        ),
    )
    p.add_argument("--data", required=True, help="dataset directory")
    p.add_argument(
        "--checkpoint", required=True,
        help=checkpoint_help(),
    )  # fmt: skip
    p.add_argument("--split", default="test", choices=["train", "val", "test"])
    p.add_argument("--batch", type=positive_int, default=16, help="samples per forward pass")
    p.add_argument("--limit", type=positive_int, help="evaluate only the first N samples")
    p.add_argument("--threshold", type=float, default=0.5)
    add_inference_args(p)
    p.add_argument("--by-family", action="store_true", help="also a summary per map family")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.evaluation.regions import evaluate_checkpoint

    result = evaluate_checkpoint(
        args.data, args.checkpoint, args.split, batch=args.batch, limit=args.limit,
        threshold=args.threshold, progress=not args.no_progress, by_family=args.by_family,
        **inference_kwargs(args),
    )  # fmt: skip
    if args.json:
        print(json.dumps(result.to_dict()))
        return 0
    summary = result.metrics
    print(
        f"{args.split}: {summary['count']} samples, model {result.model['name']} "
        f"at {result.resolution} px ({result.runtime['backend']}, {result.runtime['precision']})"
    )
    print(f"{'':<16}{'score':>9}{'ceiling':>10}")
    dice = f"{100 * summary['dice_mean']:.2f} %"
    print(f"{'Dice':<16}{dice:>9}{_ceiling(summary, 'dice')} (± {100 * summary['dice_std']:.2f})")
    for key in ("iou", "precision", "recall", "path_coverage", "connectivity"):
        print(f"{key:<16}{100 * summary[key]:>7.2f} %{_ceiling(summary, key)}")
    for family, fam in summary.get("by_family", {}).items():
        print(
            f"  {family:<14} n={fam['count']:<5} Dice {100 * fam['dice_mean']:.2f} % "
            f"(ceiling {100 * fam.get('ceiling_dice', float('nan')):.2f} %), coverage "
            f"{100 * fam['path_coverage']:.2f} %, connectivity {100 * fam['connectivity']:.2f} %"
        )
    return 0


def _ceiling(summary: dict, key: str) -> str:
    value = summary.get(f"ceiling_{key}")
    return f"{100 * value:>8.2f} %" if value is not None else ""

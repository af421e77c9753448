"""``rpnn evaluate``: region-prediction quality of a checkpoint on a dataset split."""

from __future__ import annotations

import argparse
import json

from rpnn.commands._args import add_inference_args, inference_kwargs, positive_int


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "evaluate",
        help="Dice, IoU, precision, recall, path coverage and connectivity of a checkpoint",
        description=(
            "Predict the region of every sample of a split at map resolution (the network's "
            "output upsampled, thresholded at 0.5) and compare it with the ground truth."
        ),
    )
    p.add_argument("--data", required=True, help="dataset directory")
    p.add_argument(
        "--checkpoint", required=True,
        help=".safetensors file, run directory or bundled model name (rpnn, unet, need, mpt)",
    )  # fmt: skip
    p.add_argument("--split", default="test", choices=["train", "val", "test"])
    p.add_argument("--batch", type=positive_int, default=16, help="samples per forward pass")
    p.add_argument("--limit", type=positive_int, help="evaluate only the first N samples")
    p.add_argument("--threshold", type=float, default=0.5)
    add_inference_args(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.evaluation.regions import evaluate_checkpoint

    result = evaluate_checkpoint(
        args.data, args.checkpoint, args.split, batch=args.batch, limit=args.limit,
        threshold=args.threshold, progress=not args.no_progress, **inference_kwargs(args),
    )  # fmt: skip
    if args.json:
        print(json.dumps(result.to_dict()))
        return 0
    summary = result.metrics
    print(
        f"{args.split}: {summary['count']} samples, model {result.model['name']} "
        f"at {result.resolution} px ({result.runtime['backend']}, {result.runtime['precision']})"
    )
    print(f"Dice            {100 * summary['dice_mean']:.2f} ± {100 * summary['dice_std']:.2f} %")
    for key in ("iou", "precision", "recall", "path_coverage", "connectivity"):
        print(f"{key:<16}{100 * summary[key]:.2f} %")
    return 0

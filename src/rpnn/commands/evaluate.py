"""``rpnn evaluate``: region-prediction quality of a checkpoint on a dataset split."""

from __future__ import annotations

import argparse
import json

from rpnn.commands._args import positive_int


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
    p.add_argument("--checkpoint", required=True, help=".safetensors file or run directory")
    p.add_argument("--split", default="test", choices=["train", "val", "test"])
    p.add_argument("--batch", type=positive_int, default=16, help="samples per forward pass")
    p.add_argument("--limit", type=positive_int, help="evaluate only the first N samples")
    p.add_argument("--threshold", type=float, default=0.5)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=run)


def evaluate_split(data, predictor, split="test", *, batch=16, limit=None, threshold=0.5,
                   progress=True) -> dict:  # fmt: skip
    """Metrics of ``predictor`` over a split (see :func:`rpnn.training.metrics.summarise`)."""
    from tqdm.auto import tqdm

    from rpnn.data.reader import CempDataset
    from rpnn.evaluation.regions import iter_region_metrics
    from rpnn.training.metrics import summarise

    ds = data if isinstance(data, CempDataset) else CempDataset(data)
    indices = ds.split_indices(split)[:limit]
    rows = []
    with tqdm(total=len(indices), unit="map", disable=not progress, desc="evaluate") as bar:
        for _, metrics in iter_region_metrics(ds, predictor, indices, batch=batch,
                                              threshold=threshold):  # fmt: skip
            rows.append(metrics)
            bar.update(1)
    return summarise(rows)


def run(args: argparse.Namespace) -> int:
    from rpnn.inference import RegionPredictor

    predictor = RegionPredictor.load(args.checkpoint)
    summary = evaluate_split(
        args.data, predictor, args.split, batch=args.batch, limit=args.limit,
        threshold=args.threshold, progress=not args.no_progress,
    )  # fmt: skip
    summary.update(
        {"split": args.split, "checkpoint": str(args.checkpoint), "model": predictor.info["model"]}
    )
    if args.json:
        print(json.dumps(summary))
        return 0
    print(
        f"{args.split}: {summary['count']} samples, model {predictor.info['model']['name']} "
        f"at {predictor.resolution} px"
    )
    print(f"Dice            {100 * summary['dice_mean']:.2f} ± {100 * summary['dice_std']:.2f} %")
    for key in ("iou", "precision", "recall", "path_coverage", "connectivity"):
        print(f"{key:<16}{100 * summary[key]:.2f} %")
    return 0

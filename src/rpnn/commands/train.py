"""``rpnn train``: train a region-prediction model (RPNN, UNet, NEED, MPT) on a dataset.

Run it as ``rpnn train ...`` or, data-parallel on several GPUs / nodes, under
``torchrun ... -m rpnn.cli train ...``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rpnn.commands import summary
from rpnn.commands._args import non_negative_int, positive_float, positive_int


def _add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", required=True, metavar="DIR", help="dataset directory")
    p.add_argument(
        "--model", required=True, metavar="NAME", help="rpnn, unet, need or mpt (see registry)"
    )
    p.add_argument("--out", required=True, metavar="RUN", help="run directory (checkpoints, logs)")
    p.add_argument(
        "--preset",
        default="cpu",
        metavar="NAME",
        help="training preset: cpu (2 cores, about an hour), general (every map family, "
        "augmented, resumable), paper (GPU), or a .yaml file "
        "(default cpu); the options below override it",
    )
    p.add_argument("--variant", help="model variant, e.g. a Table 1 row for rpnn")
    p.add_argument("--loss", help="loss preset (default: hybrid; mpt for --model mpt)")
    p.add_argument("--resolution", type=positive_int, help="model input side, multiple of 16")
    p.add_argument("--encoding", choices=("rgb", "channels"), help="input encoding")
    p.add_argument("--width", type=positive_int, help="base channel count (paper 64)")
    p.add_argument(
        "--label",
        choices=("soft", "max"),
        help="label at the model's resolution: soft = area share (default; the bundled RPNN "
        "and UNet), max = any region cell in the pixel (the bundled NEED and MPT, trained "
        "before issue #15)",
    )
    p.add_argument(
        "--mark-radius",
        type=positive_float,
        metavar="PX",
        help="start/goal disk radius in pixels of the model input (default: 1.5 %% of its "
        "longer side, about 1.9 px at 128 px); recorded in the run and used by inference",
    )
    p.add_argument(
        "--symmetries",
        action="store_true",
        default=None,
        help="augment: a random rotation/flip of each training map per epoch",
    )
    p.add_argument(
        "--fresh-pairs",
        type=float,
        metavar="P",
        help="augment: with probability P a fresh start/goal pair per training map and epoch "
        "(oracle recomputed)",
    )
    p.add_argument("--epochs", type=positive_int)
    p.add_argument("--batch", type=positive_int, help="batch size per process")
    p.add_argument("--lr", type=positive_float, help="Adam learning rate")
    p.add_argument("--workers", type=non_negative_int, help="data-loading worker processes")
    p.add_argument("--seed", type=int)
    p.add_argument("--device", choices=("auto", "cpu", "cuda"), help="default auto")
    p.add_argument(
        "--no-amp",
        action="store_true",
        help="float32 throughout (default: float16 on CUDA, bfloat16 on a CPU that has it)",
    )
    p.add_argument(
        "--no-channels-last", action="store_true", help="keep tensors in the contiguous layout"
    )
    p.add_argument("--resume", action="store_true", help="continue RUN from its last checkpoint")
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.set_defaults(func=run)


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "train",
        help=summary("train"),
        description=(
            "Train a region-prediction model on a dataset's train split (validation Dice "
            "on its val split every epoch). RUN gets best.safetensors, last.safetensors, "
            "last.state.*, config.json and log.csv. Under torchrun it trains data-parallel."
        ),
    )
    _add_arguments(p)


def build_config(args: argparse.Namespace):
    """The :class:`~rpnn.training.config.TrainConfig` of parsed ``args`` (preset + overrides)."""
    from rpnn.training.config import load_preset

    base = load_preset(args.preset)
    return base.override(
        model=args.model,
        width=args.width,
        variant=args.variant,
        loss=args.loss,
        resolution=args.resolution,
        encoding=args.encoding,
        label=args.label,
        mark_radius_px=args.mark_radius,
        symmetries=args.symmetries,
        fresh_pairs=args.fresh_pairs,
        epochs=args.epochs,
        batch_size=args.batch,
        lr=args.lr,
        num_workers=args.workers,
        seed=args.seed,
        device=args.device,
        amp=False if args.no_amp else None,
        channels_last=False if args.no_channels_last else None,
    )


def run(args: argparse.Namespace) -> int:
    from rpnn.errors import ConfigError
    from rpnn.models.registry import MODELS, VARIANTS
    from rpnn.training.loop import train
    from rpnn.training.losses import LOSS_PRESETS

    if args.model not in MODELS:
        raise ConfigError(f"unknown --model {args.model!r}; valid: {', '.join(MODELS)}")
    config = build_config(args)
    if config.model.variant not in VARIANTS[config.model.name]:
        raise ConfigError(
            f"unknown --variant {config.model.variant!r} for {config.model.name}; valid: "
            f"{', '.join(VARIANTS[config.model.name])}"
        )
    if config.loss not in LOSS_PRESETS:
        raise ConfigError(f"unknown --loss {config.loss!r}; valid: {', '.join(LOSS_PRESETS)}")
    if not Path(args.data).is_dir():
        from rpnn.errors import DatasetError

        raise DatasetError(f"--data {args.data} is not a directory (make one with rpnn generate)")
    try:
        result = train(
            args.data, config, args.out, resume=args.resume, progress=not args.no_progress
        )
    except KeyboardInterrupt:
        print(
            f"rpnn train: interrupted; continue with the same command plus --resume "
            f"(checkpoints in {args.out})",
            file=sys.stderr,
        )
        return 130
    if result["rank"] == 0:
        best = result["best_val_dice"]
        best_text = f"{best:.4f} (epoch {result['best_epoch']})" if best is not None else "-"
        print(
            f"trained {config.model.name} ({result['parameters']:,} parameters) for "
            f"{result['epoch']}/{result['epochs']} epochs in {result['time_s']:.0f} s on "
            f"{result['world_size']} x {result['device']}; best val Dice {best_text}"
        )
        print(f"wrote {args.out}/best.safetensors, last.safetensors, config.json, log.csv")
    return 0

"""Bundle a training run's best checkpoint into ``src/rpnn/weights/`` with its provenance.

    .venv/bin/python benchmarks/bundle_run.py --run reports/training/rpnn-general \
        --name rpnn-general --preset general \
        --evaluation reports/training/rpnn-general/evaluate-test.json \
        --extra-evaluation cemp_test_metrics=reports/training/rpnn-general/evaluate-cemp-test.json \
        --dataset-command "rpnn generate --out data/general --families all --count 20800 \
--seed 1 --workers 2" \
        --training-command "rpnn train --data data/general --model rpnn --preset general \
--out runs/rpnn-general" \
        --evaluation-command "rpnn evaluate --data data/general --checkpoint runs/rpnn-general \
--split test --by-family --json"

Copies ``<run>/best.safetensors`` to ``<name>-cpu.safetensors`` (atomically) and writes the
bundle's ``provenance.json`` entry: the file's SHA-256, the model, preset, label rule,
dataset hash, commands, training time, best epoch and validation Dice (read from the
run), the commit and machine it trained at (``--commit``, ``--trained-on``; ``"unknown"``
unless given), ``bundled`` (the date, commit and dirty flag of this bundling), and the test
metrics (``--evaluation``: the JSON of ``rpnn evaluate --json``;
``--extra-evaluation KEY=FILE`` adds another split's, e.g. the general model's CEMP test).
An entry's ``onnx`` and ``precision`` records are dropped when the file changes. Then add
the name to :data:`rpnn.weights.BUNDLED` (the registry is explicit) and run
``benchmarks/bundle_onnx.py --models NAME`` and
``benchmarks/verify_precision.py --models NAME --data DATA --write-provenance``.
"""

from __future__ import annotations

import argparse
import json
from datetime import datetime, timezone
from pathlib import Path

from rpnn.fileio import atomic_write_bytes, atomic_write_json, sha256_file
from rpnn.provenance import UNKNOWN, git_state

WEIGHTS = Path(__file__).resolve().parents[1] / "src" / "rpnn" / "weights"


def _metrics(file: str | Path) -> dict:
    """An ``rpnn evaluate --json`` record without its per-family breakdown."""
    metrics = json.loads(Path(file).read_text())
    metrics.pop("by_family", None)
    return metrics


def _key_file(text: str) -> tuple[str, str]:
    key, _, file = text.partition("=")
    if not key or not file:
        raise argparse.ArgumentTypeError(f"takes KEY=FILE, got {text!r}")
    return key, file


def entry(run: Path, out: Path, args: argparse.Namespace) -> dict:
    """The provenance entry of ``out`` (a copy of ``run``'s best checkpoint)."""
    config = json.loads((run / "config.json").read_text())
    train = config["train"]
    record = {
        "file": out.name,
        "sha256": sha256_file(out),
        "model": config["model"],
        "loss": config["loss"],
        "label": train["label"],
        "parameters": config["parameters"],
        "preset": args.preset,
        "resolution": config["resolution"],
        "map_shape": config["map_shape"],
        "dataset_command": args.dataset_command,
        "dataset_sha256": config["dataset_sha256"],
        "training_command": args.training_command,
        # Where and at which commit the run trained is known only if told: this machine
        # and HEAD are where it is bundled (``bundled``), not necessarily where it trained.
        "commit": args.commit or UNKNOWN,
        "trained_on": args.trained_on or UNKNOWN,
        "training_time_s": round(config["metrics"]["time_s"], 1),
        "epochs": config["best"]["epoch"],
        "epochs_planned": train["epochs"],
        "best_val_dice": config["best"]["val_dice"],
        "evaluation_command": args.evaluation_command,
        "test_metrics": _metrics(args.evaluation),
        "source": f"{run}/best.safetensors",
        "bundled": {
            "date": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            **git_state(),
        },
    }
    for key, file in args.extra_evaluation:
        record[key] = _metrics(file)
    if args.notes:
        record["notes"] = args.notes
    return record


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", required=True, help="training run directory")
    ap.add_argument("--name", required=True, help="bundle name (key of rpnn.weights.BUNDLED)")
    ap.add_argument("--evaluation", required=True, help="rpnn evaluate --json output file")
    ap.add_argument(
        "--extra-evaluation", action="append", default=[], metavar="KEY=FILE", type=_key_file,
        help="another split's rpnn evaluate --json, stored under KEY (e.g. "
        "cemp_test_metrics=evaluate-cemp-test.json); repeatable",
    )  # fmt: skip
    ap.add_argument("--preset", required=True)
    ap.add_argument("--dataset-command", required=True)
    ap.add_argument("--training-command", required=True)
    ap.add_argument("--evaluation-command", required=True)
    ap.add_argument("--commit", help="commit the run was trained at (default: unknown)")
    ap.add_argument("--trained-on", help="machine and dates, in words (default: unknown)")
    ap.add_argument("--notes")
    args = ap.parse_args()
    run = Path(args.run)
    out = WEIGHTS / f"{args.name}-cpu.safetensors"
    atomic_write_bytes(out, (run / "best.safetensors").read_bytes())
    path = WEIGHTS / "provenance.json"
    table = json.loads(path.read_text())
    record = entry(run, out, args)
    old = table.get(args.name, {})
    for key in ("onnx", "precision"):  # still valid only for the same file
        if key in old and old.get("sha256") == record["sha256"]:
            record[key] = old[key]
    table[args.name] = record
    atomic_write_json(path, table, indent=1, sort_keys=False)
    print(f"{args.name}: {out.name} ({out.stat().st_size / 1e6:.2f} MB), epoch "
          f"{record['epochs']}, test Dice "
          f"{100 * record['test_metrics']['dice_mean']:.2f} %")  # fmt: skip


if __name__ == "__main__":
    main()

"""Loss balance and marker size at ``cpu`` scale (issue #15, items 6 and 7).

    rpnn generate --out data/cemp500-s5 --count 500 --seed 5 --workers 1   # held out
    nice -n 15 env RPNN_THREADS=1 OMP_NUM_THREADS=1 .venv/bin/python \\
        benchmarks/ablation_loss_marker.py --data data/cemp2k --runs runs/ablation \\
        --full-data data/cemp500-s5 --full-split train --full-tag heldout

Trains RPNN with the ``cpu`` preset (width 16, 128 px, soft labels, batch 8, 6 epochs,
T_0 = 2) once per variant below, one run at a time through ``rpnn train``, then scores
each run's best checkpoint with ``rpnn evaluate --json`` on the subset's test split (and,
with ``--full-data``, the first ``--full-limit`` maps of a split of another dataset): Dice,
its ceiling, IoU, precision, recall, path coverage and connectivity, at map resolution on
free space. The second set must not share maps with the subset: datasets generated with
the same seed share their first maps (a 2 000-map and the 16 000-map CEMP of seed 0 do),
so the held-out set has its own seed. A finished run or evaluation is reused, so the
script resumes where it stopped. Results: ``benchmarks/results/ablation_loss_marker.json``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

from rpnn.fileio import atomic_write_json, sha256_file
from rpnn.models.checkpoint import BEST
from rpnn.provenance import stamp
from rpnn.training.resume import LAST_STATE

#: name -> (seed, extra ``rpnn train`` arguments). ``hybrid`` is the paper's form (Eq. 9).
VARIANTS: dict[str, tuple[int, list[str]]] = {
    "hybrid-s0": (0, ["--loss", "hybrid"]),
    "hybrid-s1": (1, ["--loss", "hybrid"]),
    "hybrid-sup-norm": (0, ["--loss", "hybrid-sup-norm"]),
    "hybrid-sup-half": (0, ["--loss", "hybrid-sup-half"]),
    "hybrid-alpha8": (0, ["--loss", "hybrid-alpha8"]),
    "hybrid-sup16": (0, ["--loss", "hybrid-sup16"]),
    "mark4": (0, ["--loss", "hybrid", "--mark-radius", "4"]),
}

KEYS = ("dice_mean", "dice_std", "ceiling_dice", "iou", "precision", "recall")
KEYS += ("path_coverage", "connectivity", "count", "inference")


def _rpnn(*args: str) -> list[str]:
    return [sys.executable, "-m", "rpnn.cli", *args]


def _finished(run: Path) -> dict | None:
    path = run / "config.json"
    if not path.is_file():
        return None
    rec = json.loads(path.read_text())
    return rec if rec.get("epoch") == rec.get("epochs") else None


def train(run: Path, data: Path, seed: int, extra: list[str], epochs: int | None) -> dict:
    """The run's ``config.json`` after training it (or as found, if finished)."""
    rec = _finished(run)
    if rec is not None:
        return rec
    cmd = _rpnn("train", "--data", str(data), "--model", "rpnn", "--out", str(run))
    cmd += ["--seed", str(seed), "--no-progress", *extra]
    if epochs is not None:
        cmd += ["--epochs", str(epochs)]
    if (run / LAST_STATE).is_file():
        cmd.append("--resume")
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True)
    print(f"trained {run.name} in {time.perf_counter() - t0:.0f} s", flush=True)
    return _finished(run)


def evaluate(run: Path, data: Path, tag: str, limit: int | None, split: str = "test") -> dict:
    """``rpnn evaluate --json`` of the run's best checkpoint, cached in the run."""
    path = run / f"ablation-{tag}.json"
    if path.is_file():
        return json.loads(path.read_text())
    cmd = _rpnn("evaluate", "--data", str(data), "--checkpoint", str(run), "--split", split)
    cmd += ["--json", "--no-progress", "--threads", "1"]
    if limit is not None:
        cmd += ["--limit", str(limit)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    result = json.loads(out.strip().splitlines()[-1])
    atomic_write_json(path, result)
    return result


def _row(name: str, run: Path, rec: dict, scores: dict) -> dict:
    train = rec["train"]
    row = {
        "variant": name,
        "checkpoint_sha256": sha256_file(run / BEST),
        "loss": train["loss"],
        "seed": train["seed"],
        "mark_radius_px": train.get("mark_radius_px"),
        "best_epoch": rec["best"]["epoch"],
        "best_val_dice": rec["best"]["val_dice"],
        "train_time_s": rec["metrics"].get("time_s"),
    }
    for tag, result in scores.items():
        row[tag] = {k: result[k] for k in KEYS if k in result}
    return row


def _table(rows: list[dict], tag: str) -> str:
    """A markdown table of the rows' scores on one test set, in percent."""
    cols = ("dice_mean", "dice_std", "ceiling_dice", "precision", "recall")
    cols += ("path_coverage", "connectivity")
    head = "| variant | best val Dice | Dice | ± | ceiling | precision | recall | coverage |"
    lines = [head + " connectivity |", "|---" * 9 + "|"]
    for r in rows:
        s = r.get(tag)
        if s is not None:
            cells = [100 * r["best_val_dice"], *(100 * s[k] for k in cols)]
            lines.append(f"| {r['variant']} | " + " | ".join(f"{v:.2f}" for v in cells) + " |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, required=True, help="subset to train and test on")
    ap.add_argument("--runs", type=Path, required=True, help="folder of the run directories")
    ap.add_argument("--variants", default=",".join(VARIANTS), help="comma-separated names")
    ap.add_argument("--epochs", type=int, help="override the cpu preset's 6 epochs")
    ap.add_argument("--full-data", type=Path, help="a second test set (read only)")
    ap.add_argument("--full-split", default="test", choices=("train", "val", "test"))
    ap.add_argument("--full-limit", type=int, default=400)
    ap.add_argument("--full-tag", default="full", help="its name in the results")
    ap.add_argument(
        "--out", type=Path, default=Path("benchmarks/results/ablation_loss_marker.json")
    )
    args = ap.parse_args()
    rows = []
    for name in args.variants.split(","):
        seed, extra = VARIANTS[name]
        run = args.runs / name
        rec = train(run, args.data, seed, extra, args.epochs)
        scores = {"subset": evaluate(run, args.data, "subset", None)}
        if args.full_data is not None:
            scores[args.full_tag] = evaluate(
                run, args.full_data, args.full_tag, args.full_limit, args.full_split
            )
        rows.append(_row(name, run, rec, scores))
        result = {
            "provenance": stamp(),
            "data": str(args.data),
            "full_data": None if args.full_data is None else str(args.full_data),
            "full_split": args.full_split,
            "full_limit": args.full_limit,
            "full_tag": args.full_tag,
            "rows": rows,
        }
        atomic_write_json(args.out, result)
        print(f"{name}: subset Dice {100 * scores['subset']['dice_mean']:.2f} %", flush=True)
    for tag in ("subset", args.full_tag):
        print(f"\n{tag}\n{_table(rows, tag)}")


if __name__ == "__main__":
    main()

"""Region quality of checkpoints per map family, and a grid of their predicted regions
(issue #12).

    python benchmarks/general_model.py table --data /work/data/general --data /work/data/cemp \
        --checkpoint rpnn --checkpoint reports/training/rpnn-general \
        --out benchmarks/results/general_model.json
    python benchmarks/general_model.py grid --data /work/data/general \
        --checkpoint reports/training/rpnn-general --per-family 3 \
        --out docs/images/general-regions.png

``table`` runs :func:`rpnn.evaluation.regions.evaluate_checkpoint` with ``by_family`` on
each dataset's test split for each checkpoint, writes the JSON (``provenance``: the
:func:`rpnn.provenance.stamp` of the run; ``results``: one entry per dataset and
checkpoint, with the weights file, its SHA-256 and the backend, precision and threads it
ran on) and prints a markdown table (Dice, path coverage, connectivity and the Dice
ceiling per family). ``grid`` draws the first ``--per-family`` test problems of every
family, each checkpoint's predicted region (p >= 0.5) over the map with the optimal path,
one column per checkpoint and problem.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np


def _label(checkpoint: str) -> str:
    return Path(checkpoint).name if "/" in checkpoint else f"bundled {checkpoint}"


def _weights_file(checkpoint: str) -> Path:
    """The ``.safetensors`` file a checkpoint argument names (a run directory's best)."""
    from rpnn.inference import resolve_checkpoint
    from rpnn.models.checkpoint import BEST

    path = resolve_checkpoint(checkpoint)
    return path / BEST if path.is_dir() else path


def table(args: argparse.Namespace) -> None:
    from rpnn.evaluation.regions import evaluate_checkpoint
    from rpnn.fileio import atomic_write_json, sha256_file
    from rpnn.provenance import stamp

    results = []
    for data in args.data:
        for ckpt in args.checkpoint:
            r = evaluate_checkpoint(data, ckpt, "test", limit=args.limit, by_family=True,
                                    progress=not args.no_progress)  # fmt: skip
            weights = _weights_file(ckpt)
            results.append({"data": data, "checkpoint": ckpt, "checkpoint_file": str(weights),
                            "checkpoint_sha256": sha256_file(weights), **r.to_dict()})  # fmt: skip
    if args.out:
        # Several checkpoints: each entry names its own (and its ``inference`` runtime).
        out = {"provenance": stamp(), "results": results}
        atomic_write_json(Path(args.out), out, indent=1, sort_keys=True)
    print("| data | family | model | n | Dice | ceiling | coverage | connectivity |")
    print("|---|---|---|---:|---:|---:|---:|---:|")
    for r in results:
        rows = [("**all**", r)] + sorted(r["by_family"].items())
        for family, m in rows:
            print(
                f"| {Path(r['data']).name} | {family} | {_label(r['checkpoint'])} | {m['count']} "
                f"| {100 * m['dice_mean']:.1f} % | {100 * m['ceiling_dice']:.1f} % "
                f"| {100 * m['path_coverage']:.1f} % | {100 * m['connectivity']:.1f} % |"
            )


def grid(args: argparse.Namespace) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rpnn.data.reader import CempDataset
    from rpnn.inference import load_predictor
    from rpnn.viz import render_problem

    ds = CempDataset(args.data[0])
    test = ds.split_indices("test")
    families = list(dict.fromkeys(ds[int(i)].family for i in test))
    picks = {f: [] for f in families}
    for i in test:
        s = ds[int(i)]
        if len(picks[s.family]) < args.per_family:
            picks[s.family].append(s)
    predictors = [load_predictor(c) for c in args.checkpoint]
    ncols = args.per_family * len(predictors)
    fig, axes = plt.subplots(len(families), ncols, figsize=(1.6 * ncols, 1.6 * len(families)))
    axes = np.atleast_2d(axes)
    for row, family in enumerate(families):
        for k, s in enumerate(picks[family]):
            for j, (ckpt, pred) in enumerate(zip(args.checkpoint, predictors)):
                ax = axes[row, k * len(predictors) + j]
                region = pred.predict(s.problem())
                render_problem(ax, s.problem(), region=region, path_xy=s.path_xy,
                               path_width=0.8, marker_size=3)  # fmt: skip
                if row == 0:
                    ax.set_title(_label(ckpt), fontsize=6)
                if k == 0 and j == 0:
                    ax.set_ylabel(family, fontsize=7)
    fig.tight_layout(pad=0.2)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=args.dpi)
    print(f"wrote {out}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("table", "grid"):
        p = sub.add_parser(name)
        p.add_argument("--data", action="append", required=True, help="dataset (repeatable)")
        p.add_argument("--checkpoint", action="append", required=True, help="(repeatable)")
        p.add_argument("--out")
    t = sub.choices["table"]
    t.add_argument("--limit", type=int, help="first N test samples of each dataset")
    t.add_argument("--no-progress", action="store_true")
    g = sub.choices["grid"]
    g.add_argument("--per-family", type=int, default=2)
    g.add_argument("--dpi", type=int, default=110)
    args = ap.parse_args()
    {"table": table, "grid": grid}[args.cmd](args)


if __name__ == "__main__":
    main()

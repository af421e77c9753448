"""Guidance that pays at every time budget (issue #24): success within 5-200 ms per set.

    python benchmarks/guidance_budget.py sets --out /work/data/budget
    python benchmarks/guidance_budget.py run --sets /work/data/budget --cemp /work/data/cemp \\
        --general /work/data/general --out reports/bench/budget-bf16 --label bf16
    RPNN_MAX_ISA=avx2 python benchmarks/guidance_budget.py run ... \\
        --out reports/bench/budget-avx2 --label "avx2 (emulated)"
    python benchmarks/guidance_budget.py table reports/bench/budget-bf16 reports/bench/budget-avx2

Sets (each its own ``rpnn bench`` folder under ``--out``, so every set has its report):

``cemp``
    The first ``--problems`` maps of the CEMP test split (one problem each).
``offdist``
    Maps the models never saw, from ``benchmarks/robust_guidance.py``'s frozen generator
    (``OFFDIST_KINDS``: rotated and transposed CEMP maps, rescaled ones, random fields,
    coarse mazes; long start/goal pairs), drawn with seed 7 here: the off-distribution
    work of issue #11 tuned on seed 2, so these were never looked at before this run.
    ``sets`` writes them as ``.npy`` maps with a ``problems.csv``.
``general``
    The first ``--problems`` maps of the general mix's test split (what ``rpnn-general``,
    the library's default model, was trained on: another split of it).
``large``
    512 x 512 maps of the seven CEMP families (``FAMILY:COUNT`` sources of ``rpnn bench``),
    ``--problems`` in all.

Planners: ``rrt-star``, ``informed-rrt-star``, ``rpnn-rrt-star`` (``--guidance auto``,
then again ``--guidance async``; each labelled with the mode its runs had),
``rpnn-rrt-star-paper``, ``ompl-bit-star`` and ``region-rrt-star`` (given the exact
region: the ceiling). The first runs of this issue (``reports/bench/budget-*-first``) had
an older informed proposal of the probability sampler. Every run stops at 1.03 c*
or at 200 ms of planning; what counts is the *total* time to 1.03 c* (``target_time_s``: inference
included), so "success within B" is the share of runs with ``target_time_s <= B``. A run
that stops at its target has the same trajectory up to it as one that goes on (same
seed), so this equals the anytime count at a fraction of its cost.

``table`` reads the benches' ``summary.json`` and prints the BENCHMARKS.md table (success
within each budget, median time to target with unsolved runs as infinite) and draws
``budget.png`` beside the first folder: success against budget, one panel per set, one
line per planner and CPU path.
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from robust_guidance import make_offdist  # noqa: E402  (the frozen generator)
from rpnn.fileio import atomic_write_text  # noqa: E402

SETS = ("cemp", "offdist", "general", "large")
PLANNERS = ("rrt-star", "informed-rrt-star", "rpnn-rrt-star", "rpnn-rrt-star-paper",
            "ompl-bit-star", "region-rrt-star")  # fmt: skip
BUDGETS_MS = (5, 10, 20, 50, 100, 200)
OFFDIST_SEED = 7
LARGE_FAMILIES = ("narrow_gaps", "maze", "forest", "rooms", "bugtrap", "spiral", "zigzag")


def make_sets(out: Path, problems: int) -> None:
    """Write the off-distribution set (seed 7) as maps and a problems.csv."""
    per_kind = -(-problems // 6)
    npz_dir = out / "offdist-npz"
    make_offdist(npz_dir, OFFDIST_SEED, per_kind)
    data = np.load(npz_dir / "offdist.npz")
    folder = out / "offdist"
    (folder / "maps").mkdir(parents=True, exist_ok=True)
    rows = ["map,start_x,start_y,goal_x,goal_y"]
    for i, (occ, s, g, kind) in enumerate(
        zip(data["occupancy"], data["start"], data["goal"], data["kind"])
    ):
        name = f"maps/{i:04d}-{kind}.npy"
        np.save(folder / name, occ)
        rows.append(",".join([name, *(repr(float(v)) for v in (*s, *g))]))
    atomic_write_text(folder / "problems.csv", "\n".join(rows) + "\n")
    print(f"{len(rows) - 1} off-distribution problems -> {folder}")


def _sources(args, name: str) -> list[str]:
    if name == "cemp":
        return [str(args.cemp), "--split", "test", "--max-maps", str(args.problems)]
    if name == "general":
        return [str(args.general), "--split", "test", "--max-maps", str(args.problems)]
    if name == "offdist":
        return [str(args.sets / "offdist")]
    per = -(-args.problems // len(LARGE_FAMILIES))
    return [*(f"{f}:{per}" for f in LARGE_FAMILIES), "--size", "512"]


def run(args) -> None:
    """One ``rpnn bench`` per set and guidance mode, into ``out/<set>[-sync]``."""
    rpnn = str(Path(sys.executable).with_name("rpnn"))
    for name in args.only or SETS:
        for mode, planners in (("auto", PLANNERS), ("async", ("rpnn-rrt-star",))):
            out = args.out / (name if mode == "auto" else f"{name}-async")
            cmd = [
                rpnn, "bench", "--maps", *_sources(args, name),
                "--planners", ",".join(planners), "--guidance", mode,
                "--budget-time", "0.2", "--budget-samples", "200000", "--epsilon", "0.03",
                "--seed", str(args.seed), "--out", str(out), "--no-progress",
            ]  # fmt: skip
            print("$", shlex.join(cmd[1:]), flush=True)
            subprocess.run(cmd, check=True)
    (args.out / "label.txt").write_text(args.label + "\n")


def _modes(bench: Path) -> dict:
    """``planner -> guidance mode`` its runs in ``bench`` had (neural planners only)."""
    modes = {}
    with open(bench / "records.jsonl") as f:
        for line in f:
            r = json.loads(line)
            if r.get("guidance") and r["planner"] not in modes:
                modes[r["planner"]] = r["guidance"]
    return modes


def _summaries(folder: Path) -> dict:
    """``set -> planner label -> summary``; ``rpnn-rrt-star`` is labelled with the guidance
    mode its runs had (``rpnn-rrt-star (sync)``, ``rpnn-rrt-star (async)``)."""
    out = {}
    for name in SETS:
        per = {}
        for sub in (name, f"{name}-async", f"{name}-sync"):
            path = folder / sub / "summary.json"
            if not path.is_file():
                continue
            modes = _modes(folder / sub)
            for p, stats in json.loads(path.read_text())["by_planner"].items():
                per[f"{p} ({modes[p]})" if p == "rpnn-rrt-star" else p] = stats
        if per:
            out[name] = per
    return out


def table(folders: list[Path]) -> None:
    """Print the BENCHMARKS.md tables and draw budget.png beside the first folder."""
    lines = []
    curves = {}
    for folder in folders:
        label = (folder / "label.txt").read_text().strip()
        for name, per in _summaries(folder).items():
            n = next(iter(per.values()))["n"]
            lines += [f"**{name}** ({n} problems, {label})", ""]
            head = ["planner", *(f"≤ {b} ms" for b in BUDGETS_MS), "median to 1.03 c* (ms)"]
            lines += ["| " + " | ".join(head) + " |", "|---" + "|---:" * (len(head) - 1) + "|"]
            for p, s in per.items():
                within = [s["within"].get(f"{b / 1e3:g}") for b in BUDGETS_MS]
                med = s["target_time_s"]["median"]
                cells = [f"{100 * w:.1f} %" if w is not None else "–" for w in within]
                cells.append("∞" if med is None else f"{1e3 * med:.1f}")
                lines.append(f"| `{p}` | " + " | ".join(cells) + " |")
                curves.setdefault(name, {})[(p, label)] = within
            lines.append("")
    print("\n".join(lines))
    _figure(curves, folders[0] / "budget.png")


def _figure(curves: dict, path: Path) -> None:
    from matplotlib.figure import Figure

    from rpnn.evaluation.figures import save_figure

    names = [n for n in SETS if n in curves]
    fig = Figure(figsize=(3.4 * len(names), 3.2), layout="constrained")
    axes = fig.subplots(1, len(names), squeeze=False)[0]
    labels = sorted({lab for c in curves.values() for _, lab in c})
    planners = list(dict.fromkeys(p for c in curves.values() for p, _ in c))
    for ax, name in zip(axes, names):
        for (p, lab), within in curves[name].items():
            ys = [np.nan if w is None else 100 * w for w in within]
            ax.plot(BUDGETS_MS, ys, marker="o", ms=3, color=f"C{planners.index(p)}",
                    ls="-" if lab == labels[0] else "--",
                    label=f"{p}" + ("" if len(labels) == 1 else f", {lab}"))  # fmt: skip
        ax.set_xscale("log")
        ax.set_xticks(BUDGETS_MS, [str(b) for b in BUDGETS_MS])
        ax.set_ylim(0, 101)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("time budget (ms, total)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("solved to 1.03 c* within budget (%)")
    axes[-1].legend(fontsize=6, loc="lower right")
    print(f"figure -> {save_figure(fig, path)}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("sets")
    s.add_argument("--out", type=Path, required=True)
    s.add_argument("--problems", type=int, default=200)
    r = sub.add_parser("run")
    r.add_argument("--sets", type=Path, required=True, help="the folder of `sets`")
    r.add_argument("--cemp", type=Path, required=True)
    r.add_argument("--general", type=Path, required=True)
    r.add_argument("--out", type=Path, required=True)
    r.add_argument("--label", required=True, help="the CPU path, e.g. bf16")
    r.add_argument("--problems", type=int, default=200)
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--only", nargs="+", choices=SETS)
    t = sub.add_parser("table")
    t.add_argument("folders", type=Path, nargs="+")
    args = ap.parse_args()
    if args.cmd == "sets":
        make_sets(args.out, args.problems)
    elif args.cmd == "run":
        run(args)
    else:
        table(args.folders)


if __name__ == "__main__":
    main()

"""``rpnn demo``: RPNN-RRT* against RRT* on a few unseen CEMP problems, as a report.

One problem per map family is generated from a seed the bundled model never saw; the
bundled RPNN predicts each promising region; RRT* and RPNN-RRT* plan with the paper's
stopping rule (1.03 c* or 5 000 samples) for a few seeds each. ``OUT/report.md`` gets a
results table and, per family, a figure in the style of the paper's Fig. 1 / Fig. 7
(map, predicted region, tree, path).
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path

from rpnn.commands._args import positive_int

PLANNERS = ("rrt-star", "rpnn-rrt-star")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "demo",
        help="RPNN-RRT* vs RRT* on unseen CEMP problems: report with table and figures",
    )
    p.add_argument("--out", default="demo", help="output directory (demo)")
    p.add_argument("--seed", type=int, default=2024, help="seed of the unseen problems (2024)")
    p.add_argument("--runs", type=positive_int, default=5, help="runs per planner and map (5)")
    p.add_argument("--checkpoint", help="region model (default: the bundled RPNN)")
    p.set_defaults(func=run)


@dataclass(frozen=True)
class _Row:
    family: str
    c_star: float
    results: dict  # planner -> list[PlanResult]


def run(args: argparse.Namespace) -> int:
    from rpnn.inference import RegionPredictor
    from rpnn.weights import bundled_checkpoint

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    checkpoint = args.checkpoint or bundled_checkpoint("rpnn")
    predictor = RegionPredictor.load(checkpoint)
    problems = _problems(args.seed)
    _plan_family(*problems[0], predictor, 1, args.seed)  # warm-up: JIT and first inference
    rows = []
    for i, (family, problem) in enumerate(problems):
        print(f"[{i + 1}/{len(problems)}] {family} ...", flush=True)
        rows.append(_plan_family(family, problem, predictor, args.runs, args.seed))
        _figure(out / f"{family}.png", problem, rows[-1])
    report = out / "report.md"
    report.write_text(_report(rows, args, predictor, checkpoint, time.perf_counter() - t0))
    for r in rows:
        rrt, ours = (_median(r.results[p], "total") for p in PLANNERS)
        print(f"{r.family:<12} RRT* {1e3 * rrt:7.1f} ms   RPNN-RRT* {1e3 * ours:7.1f} ms")
    print(f"report: {report.resolve()}")
    return 0


def _problems(seed: int) -> list:
    """One 256 x 256 problem per CEMP family, from ``seed``."""
    import numpy as np

    from rpnn.maps.families import FAMILIES, generate_map, sample_problem

    seqs = np.random.SeedSequence(seed).spawn(len(FAMILIES))
    out = []
    for family, seq in zip(FAMILIES, seqs):
        rng = np.random.default_rng(seq)
        out.append((family, sample_problem(generate_map(family, (256, 256), rng), rng)))
    return out


def _plan_family(family, problem, predictor, runs: int, seed: int) -> _Row:
    import numpy as np

    from rpnn.guided import Guidance
    from rpnn.oracle import shortest_path
    from rpnn.planners import is_neural, make_planner
    from rpnn.planning import PlannerSpec, Termination

    c_star = shortest_path(problem).cost
    results = {}
    for name in PLANNERS:
        guidance = Guidance(predictor=predictor) if is_neural(name) else None
        planner = make_planner(name, PlannerSpec(), guidance)
        results[name] = [
            planner.solve(
                problem,
                np.random.default_rng([seed, k]),
                c_star=c_star,
                termination=Termination(0.03, 5000),
                record_tree=(k == 0),
                seed=k,
            )
            for k in range(runs)
        ]
    return _Row(family, c_star, results)


def _total(result) -> float:
    return float(result.extras.get("total_time_s", result.time_s))


def _median(results, what: str) -> float:
    import numpy as np

    pick = {
        "total": _total,
        "vertices": lambda r: r.vertices,
        "inference": lambda r: r.extras.get("inference_time_s", 0.0),
    }[what]
    return float(np.median([pick(r) for r in results]))


def _success(results) -> float:
    return 100.0 * sum(r.success for r in results) / len(results)


def _figure(path: Path, problem, row: _Row) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rpnn.viz import render_problem

    fig, axes = plt.subplots(1, 2, figsize=(8.0, 4.2), constrained_layout=True)
    for ax, name, label in zip(axes, PLANNERS, ("RRT*", "RPNN-RRT*")):
        first = row.results[name][0]
        render_problem(
            ax,
            problem,
            path_xy=first.path_xy if first.solved else None,
            region=first.region,
            tree=first.tree,
        )
        ax.set_title(
            f"{label}: {first.vertices} vertices, {1e3 * _total(first):.0f} ms"
            + ("" if first.success else " (no 1.03 c*)"),
            fontsize=9,
        )
    fig.suptitle(f"{row.family}: c* = {row.c_star:.1f} cells", fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _report(rows, args, predictor, checkpoint, seconds: float) -> str:
    import numpy as np

    def ratio(what: str) -> float:
        return float(
            np.median(
                [
                    _median(r.results["rpnn-rrt-star"], what) / _median(r.results["rrt-star"], what)
                    for r in rows
                ]
            )
        )

    ours = [x for r in rows for x in r.results["rpnn-rrt-star"]]
    inference = float(np.median([x.extras.get("inference_time_s", 0.0) for x in ours]))
    planning = float(np.median([x.time_s for x in ours]))
    lines = [
        "# rpnn demo: RPNN-RRT* against RRT*",
        "",
        f"One unseen 256 × 256 CEMP problem per map family (seed {args.seed}), "
        f"{args.runs} runs per planner, stopping at 1.03 c* or 5 000 samples (paper §4.3). "
        f"Region model: `{Path(checkpoint).name}` "
        f"({predictor.info.get('model', {}).get('name', '?')}, "
        f"{predictor.info.get('resolution', '?')} px, loaded in "
        f"{1e3 * predictor.load_time_s:.0f} ms). RPNN-RRT* times include the network's "
        "inference. Medians over the runs.",
        "",
        "| family | c* | RRT* vertices | RRT* time (ms) | RRT* success | "
        "RPNN-RRT* vertices | inference (ms) | RPNN-RRT* total (ms) | RPNN-RRT* success |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        a, b = r.results["rrt-star"], r.results["rpnn-rrt-star"]
        lines.append(
            f"| {r.family} | {r.c_star:.1f} | {_median(a, 'vertices'):.0f} | "
            f"{1e3 * _median(a, 'total'):.1f} | {_success(a):.0f} % | "
            f"{_median(b, 'vertices'):.0f} | {1e3 * _median(b, 'inference'):.1f} | "
            f"{1e3 * _median(b, 'total'):.1f} | {_success(b):.0f} % |"
        )
    lines += [
        "",
        f"Per family, RPNN-RRT* / RRT* (median over families): vertices × {ratio('vertices'):.2f}, "
        f"total time × {ratio('total'):.2f} (the paper reports about × 0.1 for time). "
        f"RPNN-RRT*'s time splits into a median {1e3 * inference:.1f} ms of network inference "
        f"and {1e3 * planning:.1f} ms of planning"
        + (
            ": our compiled RRT* is fast enough that, on a CPU, inference is most of the time."
            if inference > planning
            else "."
        ),
        "",
        "Each figure: left RRT*, right RPNN-RRT* (deep red: predicted region; grey: tree; "
        "red: path) for the first run.",
        "",
    ]
    lines += [f"![{r.family}]({r.family}.png)" for r in rows]
    lines += ["", f"Made by `rpnn demo --out {args.out}` in {seconds:.0f} s.", ""]
    return "\n".join(lines)

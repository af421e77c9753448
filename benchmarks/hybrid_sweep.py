"""Tune Hybrid A* (issue #27 item 1) by a parameter sweep on TRAINING problem sets.

``run``
    Every configuration of a grid (heading bins x primitive length x analytic-expansion
    interval x heuristic weight x longest analytic expansion, and for a Reeds–Shepp set
    the reverse and switch penalties at the base point) on every problem of the tuning
    sets (``benchmarks/problems/car-{dubins,rs}-tune``, made by ``benchmarks/car_sets.py
    make --seed 1 --count 30``: other maps than the 100-problem test sets). Hybrid A*
    stops at its first solution; a run's record holds success, time, expansions and cost
    over ``c_ref``. Every returned path is re-validated
    (:func:`rpnn.evaluation.car_sets.check_path` with the compiled exact footprint test at
    every check step, not the C-space lookup the planner used; the plain Python checker is
    too slow for 10 000 runs, ``car_planners.py compare`` uses it on the test sets). The
    C-space lookup is built before the clock starts (as ``car_planners.py compare`` does).
    Resumable.
``report``
    ``sweep.csv`` (one row per configuration and set), ``summary.md`` (the rule, the
    chosen configuration, the best rows, each parameter's effect at the chosen point) and
    ``sweep.png`` (median time against median cost / c_ref, one dot per configuration).

The rule: among the configurations that solve the most tuning problems (both sets
together), the lowest mean of ``cost / c_ref`` over both sets whose mean time (over all
runs of both sets; the medians, a few ms, are within timing noise) is at most twice the
fastest such configuration's.

    /work/quiet_bench.sh .venv/bin/python benchmarks/hybrid_sweep.py run \\
        --sets benchmarks/problems/car-dubins-tune,benchmarks/problems/car-rs-tune \\
        --out reports/bench/hybrid-sweep
    .venv/bin/python benchmarks/hybrid_sweep.py report --out reports/bench/hybrid-sweep
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from rpnn.evaluation.car_sets import check_path, read_car_set
from rpnn.maps import PlanningProblem
from rpnn.maps.io import load_map
from rpnn.oracle import shortest_path
from rpnn.planners import make_planner
from rpnn.planning import Termination
from rpnn.planning.cspace import build_cspace
from rpnn.provenance import stamp

#: The grid (names are the registry's settings of hybrid-a-star).
GRID = {
    "bins": (36, 72),
    "primitive_length": (1.5, 2.5, 3.5),
    "expansion_interval": (1, 5, 20),
    "heuristic_weight": (1.0, 1.5, 2.5),
    "step": (20.0, 1e9),  # the longest analytic expansion; 1e9: any
}
#: Reeds–Shepp only, varied one at a time at the chosen point of the grid.
PENALTIES = {"reverse_penalty": (1.0, 1.5, 2.0, 3.0), "switch_penalty": (0.0, 2.0, 5.0)}
#: The settings neither swept nor varied, pinned (a configuration's key omits them).
PINNED = {"reverse_penalty": 1.0, "switch_penalty": 0.0, "goal_radius": 20.0, "anytime": 0}
MAX_EXPANSIONS = 1_000_000  # the time limit ends a run


def _key(cfg: dict) -> str:
    return json.dumps(cfg, sort_keys=True)


def _grid() -> list[dict]:
    names = list(GRID)
    return [dict(zip(names, vals, strict=True)) for vals in itertools.product(*GRID.values())]


def _records(path: Path) -> list[dict]:
    if not path.exists():
        return []
    out = []
    for line in path.read_text().splitlines():
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:  # a torn last line
            break
    return out


def _run_configs(sets, configs, log: Path, limit: float, done: set) -> None:
    term = Termination(epsilon=None, max_samples=MAX_EXPANSIONS, time_limit_s=limit)
    with log.open("a") as fh:
        for set_dir in sets:
            rows = read_car_set(set_dir)
            problems = [row.problem(load_map(Path(set_dir) / row.map)) for row in rows]
            point = [shortest_path(PlanningProblem(p.map, p.start_xy, p.goal_xy)).cost
                     for p in problems]  # fmt: skip
            steering = problems[0].robot.steering
            todo = [c for c in configs(steering) if (str(set_dir), _key(c)) not in done]
            t_set = time.perf_counter()
            checked: dict = {}
            for cfg in todo:
                planner = make_planner("hybrid-a-star", **{**PINNED, **cfg})
                for i, (row, problem) in enumerate(zip(rows, problems, strict=True)):
                    build_cspace(problem.map.occupancy, problem.robot.footprint.kernel_params())
                    res = planner.solve(problem, termination=term)
                    why = None
                    if res.solved:  # many configurations find the same path: check it once
                        key = (i, res.poses.tobytes(), res.cost)
                        if key not in checked:
                            checked[key] = check_path(problem, res.poses, res.cost,
                                                      point_optimum=point[i])  # fmt: skip
                        why = checked[key]
                    rec = {"set": str(set_dir), "steering": steering, "config": _key(cfg),
                           "problem": i, "family": row.family, "solved": bool(res.solved),
                           "time_s": res.time_s, "expansions": res.samples,
                           "cost_ratio": res.cost / row.c_ref if res.solved else None,
                           "exhausted": res.extras["exhausted"], "invalid": why}  # fmt: skip
                    fh.write(json.dumps(rec) + "\n")
                fh.flush()
                done.add((str(set_dir), _key(cfg)))
            print(f"{set_dir}: {len(todo)} configurations in {time.perf_counter() - t_set:.0f} s")


def run(args) -> None:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "records.jsonl"
    done = {(r["set"], r["config"]) for r in _records(log)}
    (out / "provenance.json").write_text(json.dumps({**stamp(), "sets": args.sets,
        "grid": GRID, "penalties": PENALTIES, "pinned": PINNED, "time_limit_s": args.time_limit,
        "command": " ".join(sys.argv)}, indent=2))  # fmt: skip
    _run_configs(args.sets, lambda steering: _grid(), log, args.time_limit, done)
    base = _choose(_table(_records(log)))[0]
    cfg = json.loads(base)

    def penalties(steering):
        if steering != "reeds-shepp":
            return []
        return [{**cfg, name: v} for name, vals in PENALTIES.items() for v in vals]

    _run_configs(args.sets, penalties, log, args.time_limit, done)
    report(args)


def _table(recs: list[dict]) -> dict:
    """``config -> set -> statistics``."""
    by: dict = {}
    for r in recs:
        by.setdefault(r["config"], {}).setdefault(r["set"], []).append(r)
    out: dict = {}
    for cfg, sets in by.items():
        for s, rs in sets.items():
            ratios = [r["cost_ratio"] for r in rs if r["cost_ratio"] is not None]
            out.setdefault(cfg, {})[s] = {
                "runs": len(rs),
                "solved": sum(r["solved"] for r in rs),
                "median_time_s": statistics.median(r["time_s"] for r in rs),
                "mean_time_s": statistics.fmean(r["time_s"] for r in rs),
                "p90_time_s": float(np.percentile([r["time_s"] for r in rs], 90)),
                "median_cost_ratio": statistics.median(ratios) if ratios else math.nan,
                "mean_cost_ratio": statistics.fmean(ratios) if ratios else math.nan,
                "p90_cost_ratio": float(np.percentile(ratios, 90)) if ratios else math.nan,
                "median_expansions": statistics.median(r["expansions"] for r in rs),
                "invalid": sum(r["invalid"] is not None for r in rs),
            }
    return out


def _choose(table: dict) -> list[str]:
    """The configurations covering every set, best first by the module's rule."""
    n_sets = max(len(v) for v in table.values())
    full = {c: v for c, v in table.items() if len(v) == n_sets}
    solved = {c: sum(s["solved"] for s in v.values()) for c, v in full.items()}
    top = max(solved.values())
    cands = [c for c in full if solved[c] == top]
    mean_t = {c: statistics.fmean(s["mean_time_s"] for s in full[c].values()) for c in cands}
    fastest = min(mean_t.values())
    ok = [c for c in cands if mean_t[c] <= 2.0 * fastest]
    cost = {c: statistics.fmean(s["mean_cost_ratio"] for s in full[c].values()) for c in ok}
    return sorted(ok, key=lambda c: (cost[c], mean_t[c]))


def report(args) -> None:
    out = Path(args.out)
    recs = _records(out / "records.jsonl")
    table = _table(recs)
    sets = sorted({r["set"] for r in recs})
    names = list(GRID) + list(PENALTIES)
    with (out / "sweep.csv").open("w", newline="") as fh:
        wr = csv.writer(fh)
        stat_names = list(next(iter(next(iter(table.values())).values())))
        wr.writerow(["set", *names, *stat_names])
        for cfg, by_set in table.items():
            c = json.loads(cfg)
            for s, st in by_set.items():
                wr.writerow([Path(s).name, *[c.get(n, "") for n in names],
                             *[st[k] for k in stat_names]])  # fmt: skip
    grid_table = {c: v for c, v in table.items() if not set(json.loads(c)) - set(GRID)}
    ranked = _choose(grid_table)
    best = json.loads(ranked[0])
    lines = ["# Hybrid A* parameter sweep (tuning sets)", "",
             "Sets: " + ", ".join(f"`{s}`" for s in sets) + " (TRAINING problems: "
             "`benchmarks/car_sets.py make --seed 1 --count 30`; the 100-problem test sets "
             "are not used). First solution, time limit "
             f"{json.loads((out / 'provenance.json').read_text())['time_limit_s']:g} s; "
             f"settings not swept: `{json.dumps(PINNED)}`.", "",
             "Rule: the most problems solved over both sets; among those, mean time at most "
             "twice the fastest's; then the lowest mean cost / c_ref (mean over the sets).", "",
             f"Chosen: `{json.dumps(best, sort_keys=True)}`", ""]  # fmt: skip
    header = (
        "| rank | config | "
        + " | ".join(
            f"{Path(s).name}: solved, median / mean / p90 ms, median expansions, median / mean / "
            "p90 cost ratio"
            for s in sets
        )
        + " |"
    )
    lines += [header, "|---:|---|" + "---|" * len(sets)]

    def cells(cfg):
        out_cells = []
        for s in sets:
            st = table[cfg].get(s)
            if st is None:
                out_cells.append("-")
                continue
            out_cells.append(
                f"{st['solved']}/{st['runs']}, {1e3 * st['median_time_s']:.0f} / "
                f"{1e3 * st['mean_time_s']:.0f} / {1e3 * st['p90_time_s']:.0f}, "
                f"{st['median_expansions']:.0f}, "
                f"{st['median_cost_ratio']:.3f} / {st['mean_cost_ratio']:.3f} / "
                f"{st['p90_cost_ratio']:.3f}"
            )
        return out_cells

    for k, cfg in enumerate(ranked[:10]):
        short = ", ".join(f"{n}={v:g}" for n, v in json.loads(cfg).items())
        lines.append(f"| {k + 1} | {short} | " + " | ".join(cells(cfg)) + " |")
    lines += ["", "Each parameter varied alone at the chosen point:", ""]
    lines += [header.replace("rank", "parameter"), "|---|---|" + "---|" * len(sets)]
    for name, vals in {**GRID, **PENALTIES}.items():
        for v in vals:
            cfg = _key({**best, name: v})
            if cfg not in table:
                continue
            mark = " (chosen)" if name in GRID and best[name] == v else ""
            lines.append(f"| {name} | {v:g}{mark} | " + " | ".join(cells(cfg)) + " |")
    pen = {c: v for c, v in table.items() if set(json.loads(c)) - set(GRID)}
    if pen:  # the same rule over the one-at-a-time penalty variations (one set)
        (s_pen,) = {s for v in pen.values() for s in v}
        base = {_key(best): table[_key(best)]} if s_pen in table[_key(best)] else {}
        cands = {c: {s_pen: v[s_pen]} for c, v in {**pen, **base}.items()}
        top = json.loads(_choose(cands)[0])
        extra = {k: v for k, v in top.items() if k not in GRID}
        chosen = json.dumps(extra) if extra else "none"
        lines += ["", f"Penalties ({Path(s_pen).name} only, the same rule over the rows "
                  f"above): `{chosen}` (each varied alone; not combined)."]  # fmt: skip
    inval = sum(r["invalid"] is not None for r in recs)
    prov = json.loads((out / "provenance.json").read_text())
    lines += ["", f"Runs: {len(recs)}; invalid paths (exact checker): {inval}.",
              f"CPU: {prov.get('cpu', {}).get('model', '?')}; commit {prov.get('commit', '?')}.",
              f"Command: `{prov['command']}`", ""]  # fmt: skip
    (out / "summary.md").write_text("\n".join(lines))
    print("\n".join(lines))
    _figure(grid_table, sets, best, out / "sweep.png")


def _figure(table: dict, sets: list[str], best: dict, path: Path) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.ticker import NullFormatter, ScalarFormatter

    fig = Figure(figsize=(4.5 * len(sets), 3.8), dpi=120)
    FigureCanvasAgg(fig)
    for k, s in enumerate(sets):
        ax = fig.add_subplot(1, len(sets), k + 1)
        pts = [(1e3 * v[s]["mean_time_s"], v[s]["mean_cost_ratio"], json.loads(c))
               for c, v in table.items() if s in v]  # fmt: skip
        colours = {w: f"C{i}" for i, w in enumerate(GRID["heuristic_weight"])}
        for t, c, cfg in pts:
            ax.scatter(t, c, s=10 + 8 * cfg["primitive_length"],
                       color=colours.get(cfg["heuristic_weight"], "k"),
                       marker="o" if cfg["bins"] == 72 else "^", alpha=0.6)  # fmt: skip
        bt = table[_key(best)][s]
        ax.scatter(1e3 * bt["mean_time_s"], bt["mean_cost_ratio"], s=120, facecolors="none",
                   edgecolors="k", linewidths=1.5)  # fmt: skip
        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xticks([3, 5, 10, 20, 50])
        ax.set_xlabel("mean time to the first solution (ms)")
        ax.set_ylabel("mean cost / c_ref")
        ax.set_title(Path(s).name, fontsize=9)
        for w, col in colours.items():
            ax.scatter([], [], color=col, label=f"weight {w:g}")
        ax.legend(fontsize=6, loc="upper right")
    fig.suptitle("Hybrid A* sweep: dot size = primitive length, triangle = 36 bins, "
                 "circled = chosen", fontsize=8)  # fmt: skip
    fig.tight_layout()
    fig.savefig(path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("run", "report"):
        p = sub.add_parser(name)
        p.add_argument("--out", required=True)
        if name == "run":
            p.add_argument("--sets", type=lambda s: s.split(","), required=True)
            p.add_argument("--time-limit", type=float, default=2.0)
    args = ap.parse_args()
    {"run": run, "report": report}[args.cmd](args)


if __name__ == "__main__":
    main()

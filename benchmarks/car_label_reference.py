"""Which cheap planner can label an SE(2) dataset (issue #28 item 1)?

A label is the region the footprint sweeps along a problem's reference path
(:meth:`rpnn.maps.poses.CarRobot.swept_cells`). The long ``c_ref`` runs of the car test
sets (OMPL's BIT* for 5 s and ``car-rrt-star`` with 25 000 samples) cost too much for
16 000 problems, so each candidate label reference runs on the sets that have ``c_ref``
(``benchmarks/problems/car-{dubins,rs}-{tune,128}``) and is compared with the ``c_ref``
path, whose waypoints each set stores (``c-ref.jsonl``, the ``poses`` of every kept
problem):

* success, wall and CPU time of the run (the C-space lookup built before the clock, like
  ``benchmarks/car_planners.py``, and its build time recorded apart);
* cost / ``c_ref``;
* the overlap of the candidate's swept cells with the ``c_ref`` path's: IoU, and the share of
  the ``c_ref`` region the candidate covers.

Every returned path is checked (:func:`rpnn.evaluation.car_sets.check_path`, compiled
footprint checker); an invalid path counts as a failure and is reported.

Candidates (:data:`CANDIDATES`): ``hybrid-a-star`` with its defaults (weight 1.5, first
path), ``hybrid-a-star`` with ``heuristic_weight=1.0``, and ``car-rrt-star`` with 20 000
samples (no target cost: a labeller does not know ``c_ref``); the last is slow, so it runs
only on the first ``--rrt-problems`` problems of each set.

Examples::

    python benchmarks/car_label_reference.py run --out reports/bench/car-label-reference
    python benchmarks/car_label_reference.py table --out reports/bench/car-label-reference
    python benchmarks/car_label_reference.py widen --out reports/bench/car-label-reference

``widen`` re-plans the valid runs (deterministic: same seeds, no clock in the stopping
rule of a run that finished) and reports the overlap after widening both regions by a disc
of ``k`` cells, the kind of label rule item 1 asks for.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from rpnn.evaluation.car_sets import LOG_FILE, check_path, read_car_set
from rpnn.evaluation.records import read_records
from rpnn.maps.io import load_map
from rpnn.planners import make_planner
from rpnn.planning import Termination
from rpnn.planning.cspace import build_cspace, clear_cspace_cache
from rpnn.provenance import stamp

SETS = ("benchmarks/problems/car-dubins-tune", "benchmarks/problems/car-rs-tune",
        "benchmarks/problems/car-dubins-128", "benchmarks/problems/car-rs-128")  # fmt: skip
#: label -> (registry name, settings, max samples, whether it runs on every problem)
CANDIDATES = {
    "hybrid-a-star": ("hybrid-a-star", {}, 10_000_000, True),
    "hybrid-a-star:w=1.0": ("hybrid-a-star", {"heuristic_weight": 1.0}, 10_000_000, True),
    "car-rrt-star:samples=20000": ("car-rrt-star", {}, 20_000, False),
}
DATASET_PROBLEMS = 16_000


def _cpu_text(cpu) -> str:
    # provenance.stamp's cpu dict; the first run wrote the model name alone
    return cpu if isinstance(cpu, str) else f"{cpu['model']} ({cpu['class']})"


def _done(path: Path) -> tuple[list[dict], set]:
    recs = read_records(path)  # a torn last line is dropped
    return recs, {(r["set"], r["problem"], r["candidate"]) for r in recs}


def _c_ref_paths(set_dir: Path) -> dict[str, dict]:
    """The kept problems' log lines of a set, by map file: the ``c_ref`` path's poses."""
    out = {}
    for line in (set_dir / LOG_FILE).read_text().splitlines():
        rec = json.loads(line)
        if rec.get("status") == "kept":
            out[rec["map"]] = rec
    return out


def _overlap(a: np.ndarray, ref: np.ndarray) -> tuple[float, float]:
    inter = int(np.count_nonzero(a & ref))
    union = int(np.count_nonzero(a | ref))
    return inter / union, inter / int(np.count_nonzero(ref))


def run(args) -> None:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "records.jsonl"
    _, done = _done(log)
    (out / "provenance.json").write_text(json.dumps({**stamp(),
        "sets": args.sets, "candidates": args.candidates, "time_limit_s": args.time_limit,
        "rrt_problems": args.rrt_problems, "command": " ".join(sys.argv)}, indent=2))  # fmt: skip
    jobs = []
    for k, set_dir in enumerate(args.sets):
        rows = read_car_set(set_dir)[: args.max_problems]
        for i in range(len(rows)):
            for c in args.candidates:
                if (CANDIDATES[c][3] or i < args.rrt_problems) and (set_dir, i, c) not in done:
                    jobs.append((k, set_dir, i, c))
    cache: dict = {}
    for k, set_dir, i, cand in tqdm(jobs, desc="label runs", unit="run"):
        if cache.get("key") != (set_dir, i):
            row = read_car_set(set_dir)[i]
            ref = _c_ref_paths(Path(set_dir))[row.map]
            problem = row.problem(load_map(Path(set_dir) / row.map))
            clear_cspace_cache()
            t0 = time.perf_counter()
            build_cspace(problem.map.occupancy, problem.robot.footprint.kernel_params())
            build = time.perf_counter() - t0
            shape = problem.map.shape
            ref_cells = problem.robot.swept_cells(ref["poses"], shape)
            cache = {"key": (set_dir, i), "row": row, "ref": ref, "problem": problem,
                     "build": build, "ref_cells": ref_cells}  # fmt: skip
        row, ref, problem = cache["row"], cache["ref"], cache["problem"]
        name, settings, samples, _ = CANDIDATES[cand]
        planner = make_planner(name, **settings)
        term = Termination(epsilon=None, max_samples=samples, time_limit_s=args.time_limit)
        seed = int(np.random.SeedSequence(args.seed, spawn_key=(k, i)).generate_state(1)[0])
        c0 = time.process_time()
        res = planner.solve(problem, np.random.default_rng(seed), c_star=None, termination=term,
                            seed=seed)  # fmt: skip
        cpu = time.process_time() - c0
        why = check_path(problem, res.poses, res.cost, point_optimum=ref["point_optimum"]) \
            if res.solved else "no path"  # fmt: skip
        ok = why is None
        rec = {"set": set_dir, "problem": i, "family": row.family, "candidate": cand,
               "c_ref": row.c_ref, "c_ref_source": row.c_ref_source, "seed": seed,
               "solved": bool(res.solved), "valid": ok, "invalid": None if not res.solved else why,
               "time_s": res.time_s, "cpu_s": cpu, "cspace_build_s": cache["build"],
               "samples": res.samples, "cost": res.cost if res.solved else None,
               "cost_ratio": res.cost / row.c_ref if ok else None}  # fmt: skip
        if ok:
            t0 = time.perf_counter()
            cells = problem.robot.swept_cells(res.poses, problem.map.shape)
            rec["swept_s"] = time.perf_counter() - t0
            rec["iou"], rec["ref_covered"] = _overlap(cells, cache["ref_cells"])
            rec["cells"], rec["ref_cells"] = int(cells.sum()), int(cache["ref_cells"].sum())
        with log.open("a") as fh:
            fh.write(json.dumps(rec) + "\n")
    table(args)


def _disc(k: int) -> np.ndarray:
    yy, xx = np.mgrid[-k : k + 1, -k : k + 1]
    return xx * xx + yy * yy <= k * k


def widen(args) -> None:
    """The overlap after widening both regions by a disc of ``k`` cells, for each ``k``.

    Not a timing run: it re-plans the stored runs with their seeds (Hybrid A* is
    deterministic, ``car-rrt-star`` stopped at its sample count is too) and checks the cost
    is the recorded one before measuring.
    """
    from scipy.ndimage import binary_dilation

    out = Path(args.out)
    recs, _ = _done(out / "records.jsonl")
    todo = [r for r in recs if r["valid"] and r["candidate"] in args.candidates]
    if args.rrt_problems is not None:
        todo = [
            r for r in todo if CANDIDATES[r["candidate"]][3] or r["problem"] < args.rrt_problems
        ]
    rows = {}
    res_out = []
    for r in tqdm(todo, desc="widen", unit="run"):
        key = (r["set"], r["problem"])
        if key not in rows:
            row = read_car_set(r["set"])[r["problem"]]
            ref = _c_ref_paths(Path(r["set"]))[row.map]
            problem = row.problem(load_map(Path(r["set"]) / row.map))
            rows = {key: (problem, problem.robot.swept_cells(ref["poses"], problem.map.shape))}
        problem, ref_cells = rows[key]
        name, settings, samples, _ = CANDIDATES[r["candidate"]]
        term = Termination(epsilon=None, max_samples=samples, time_limit_s=60.0)
        rng = np.random.default_rng(r["seed"])
        res = make_planner(name, **settings).solve(problem, rng, c_star=None, termination=term,
                                                   seed=r["seed"])  # fmt: skip
        same = bool(res.solved and abs(res.cost - r["cost"]) <= 1e-9 * r["cost"])
        cells = problem.robot.swept_cells(res.poses, problem.map.shape)
        rec = {"set": r["set"], "problem": r["problem"], "candidate": r["candidate"],
               "same_path": same}  # fmt: skip
        for k in args.widths:
            a = binary_dilation(cells, _disc(k)) if k else cells
            b = binary_dilation(ref_cells, _disc(k)) if k else ref_cells
            rec[f"iou_{k}"], rec[f"covered_{k}"] = _overlap(a, b)
        res_out.append(rec)
    (out / "widen.jsonl").write_text("".join(json.dumps(x) + "\n" for x in res_out))
    lines = ["| candidate | runs | same path as the timed run | "
             + " | ".join(f"IoU median / p10, widened {k}" for k in args.widths) + " |",
             "|---|---:|---:|" + "---:|" * len(args.widths)]  # fmt: skip
    for c in dict.fromkeys(x["candidate"] for x in res_out):
        xs = [x for x in res_out if x["candidate"] == c]
        cells = [f"{_pct([x[f'iou_{k}'] for x in xs], 50):.2f} / "
                 f"{_pct([x[f'iou_{k}'] for x in xs], 10):.2f}" for k in args.widths]  # fmt: skip
        lines.append(f"| {c} | {len(xs)} | {sum(x['same_path'] for x in xs)} | "
                     + " | ".join(cells) + " |")  # fmt: skip
    text = "\n".join(["Widened both regions by a disc of k cells (scipy binary_dilation):", "",
                       f"`.venv/bin/python {' '.join(sys.argv)}`", "", *lines, ""])  # fmt: skip
    (out / "widen.md").write_text(text)
    print(text)


def _pct(xs, q):
    return float(np.percentile(xs, q)) if xs else math.nan


def _fmt_ms(x):
    return f"{1e3 * x:.0f} ms" if x < 10 else f"{x:.1f} s"


def table(args) -> None:
    out = Path(args.out)
    recs, _ = _done(out / "records.jsonl")
    prov = json.loads((out / "provenance.json").read_text())
    sets = list(dict.fromkeys(r["set"] for r in recs))
    cands = list(dict.fromkeys(r["candidate"] for r in recs))
    head = ("| set | candidate | problems | success | time median | p90 | cost/c_ref median | "
            "p90 | max | IoU median | p10 | c_ref region covered median | p10 |")  # fmt: skip
    lines = [head, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]

    def row(label, rs):
        ok = [r for r in rs if r["valid"]]
        t = [r["time_s"] for r in rs]
        cr = [r["cost_ratio"] for r in ok]
        iou = [r["iou"] for r in ok]
        cov = [r["ref_covered"] for r in ok]
        return (f"| {label} | {rs[0]['candidate']} | {len(rs)} | "
                f"{len(ok)}/{len(rs)} | {_fmt_ms(_pct(t, 50))} | "
                f"{_fmt_ms(_pct(t, 90))} | "
                f"{_pct(cr, 50):.3f} | {_pct(cr, 90):.3f} | {max(cr) if cr else math.nan:.3f} | "
                f"{_pct(iou, 50):.2f} | {_pct(iou, 10):.2f} | {_pct(cov, 50):.2f} | "
                f"{_pct(cov, 10):.2f} |")  # fmt: skip

    for s in sets:
        for c in cands:
            rs = [r for r in recs if r["set"] == s and r["candidate"] == c]
            if rs:
                lines.append(row(Path(s).name, rs))
    # like for like: the problems every candidate ran on
    common = None
    for c in cands:
        keys = {(r["set"], r["problem"]) for r in recs if r["candidate"] == c}
        common = keys if common is None else common & keys
    lines += ["", f"On the {len(common)} problems every candidate ran on (all sets):", "",
              head, lines[1]]  # fmt: skip
    for c in cands:
        rs = [r for r in recs if r["candidate"] == c and (r["set"], r["problem"]) in common]
        lines.append(row("all", rs))
    # extrapolation: a labeller pays the planner's run, the C-space build and the sweep
    cost_lines = ["", "| candidate | problems | invalid paths | mean CPU per problem (run) | "
                  "+ C-space build + sweep | CPU hours for 16 000 | wall hours on 2 cores | "
                  "on 16 cores |", "|---|---:|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for c in cands:
        rs = [r for r in recs if r["candidate"] == c]
        run_cpu = float(np.mean([r["cpu_s"] for r in rs]))
        extra = float(np.mean([r["cspace_build_s"] + r.get("swept_s", 0.0) for r in rs]))
        hours = (run_cpu + extra) * DATASET_PROBLEMS / 3600
        bad = sum(r["invalid"] not in (None, "no path") for r in rs)
        cost_lines.append(f"| {c} | {len(rs)} | {bad} | {run_cpu:.3f} s | "
                          f"{run_cpu + extra:.3f} s | "
                          f"{hours:.2f} | {hours / 2:.2f} | {hours / 16:.3f} |")  # fmt: skip
    notes = ["", "Checks:", ""]
    for c in cands:
        rs = [r for r in recs if r["candidate"] == c]
        ok = [r for r in rs if r["valid"]]
        fails = [f"{Path(r['set']).name} #{r['problem']} ({r['family']})" for r in rs
                 if not r["valid"]]  # fmt: skip
        limit = [r for r in rs if r["time_s"] >= prov["time_limit_s"]]
        below = sum(r["cost_ratio"] < 1 - 1e-9 for r in ok)
        notes.append(f"- {c}: no valid path on {', '.join(fails) or 'none'}; "
                     f"{len(limit)} run(s) stopped by the {prov['time_limit_s']:g} s limit; "
                     f"cheaper than c_ref on {below}/{len(ok)}.")  # fmt: skip
    text = ["# Car label reference: cheap planners against the c_ref paths (issue #28 item 1)",
            "", f"Date: {prov['date']}, commit {prov['commit']}"
            f"{' (dirty tree)' if prov.get('dirty') else ''}, CPU: {_cpu_text(prov['cpu'])}, "
            f"Python {prov['python']}.", "", "Command:", "", "```",
            f"/work/quiet_bench.sh .venv/bin/python {prov['command']}", "```", "",
            "Time: the planner's wall clock (C-space lookup built before, apart). Cost / c_ref, "
            "IoU and coverage over valid paths only. Regions: "
            "`CarRobot.swept_cells` at the robot's check step, against the c_ref path's "
            "(its waypoints are stored in each set's c-ref.jsonl).", "",
            *lines, *notes, "",
            "Extrapolated labelling cost (mean over all runs, failures included at the time "
            "they took):", *cost_lines, ""]  # fmt: skip
    if (out / "widen.md").exists():  # written by ``widen``, after the timing run
        text += ["## Widened regions", "", (out / "widen.md").read_text()]
    (out / "summary.md").write_text("\n".join(text))
    print("\n".join(text))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("run", "table", "widen"):
        p = sub.add_parser(name)
        p.add_argument("--out", default="reports/bench/car-label-reference")
        if name == "run":
            p.add_argument("--sets", type=lambda s: s.split(","), default=list(SETS))
            p.add_argument("--candidates", type=lambda s: s.split(","), default=list(CANDIDATES))
            p.add_argument(
                "--time-limit",
                type=float,
                default=5.0,
                help="seconds per run (a safety net; RRT* stops at its samples)",
            )
            p.add_argument(
                "--rrt-problems",
                type=int,
                default=15,
                help="car-rrt-star runs on the first N problems of each set",
            )
            p.add_argument("--max-problems", type=int, default=None)
            p.add_argument("--seed", type=int, default=0)
        if name == "widen":
            p.add_argument("--candidates", type=lambda s: s.split(","), default=list(CANDIDATES))
            p.add_argument("--widths", type=lambda s: [int(v) for v in s.split(",")],
                           default=[0, 1, 2, 3])  # fmt: skip
            p.add_argument(
                "--rrt-problems",
                type=int,
                default=None,
                help="re-plan car-rrt-star only on the first N problems of each set",
            )
    args = ap.parse_args(argv)
    {"run": run, "table": table, "widen": widen}[args.cmd](args)


if __name__ == "__main__":
    main()

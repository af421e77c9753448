"""Sweep RRT*'s step, goal radius and rewire factor on CEMP; the defaults come from here.

    .venv/bin/python benchmarks/sweep_rrt_params.py --per-family 10 --seeds 3 --workers 2

For every configuration and CEMP family it runs ``rrt-star`` (uniform) and
``region-rrt-star`` with the ground-truth region on the same test problems and seeds,
with the paper's stopping rule (1.03 c* or 5 000 samples), through the library's
evaluation harness (``--workers`` above 1: a local Dask cluster, ``rpnn[dask]``), and
reports the success rate and the median time and samples to 1.03 c* (failures count as
the budget). Results:
``benchmarks/results/sweep_rrt_params.json``; the table goes to BENCHMARKS.md.
"""

from __future__ import annotations

import argparse
import itertools
import json
import tempfile
from pathlib import Path

import numpy as np

from _problems import cemp_problems
from rpnn.evaluation.bench.harness import JobList, PlanJob, RunSettings, run_jobs
from rpnn.evaluation.records import RecordStore
from rpnn.evaluation.runs import run_seed
from rpnn.executors import ExecutorSpec, open_executor
from rpnn.planning import Termination
from rpnn.provenance import stamp

PLANNERS = ("rrt-star", "region-rrt-star")


def _run(problems, grid, seeds: int, workers: int) -> list[dict]:
    """Every configuration of ``grid`` with both planners on every problem and seed, as
    one job list of the library's harness (seeds ``run_seed(0, "bench", problem, seed)``,
    the same for both planners; region planners given the dataset's region label)."""
    jobs = [
        PlanJob(
            {
                "planner": name,
                "family": s.family,
                "index": s.index,
                "seed_index": seed,
                "seed": run_seed(0, "bench", s.index, seed),
                "step": step,
                "goal_frac": gf,
                "rewire": rw,
            },
            k,
            {"step": step, "goal_radius": gf * step, "rewire_factor": rw},
        )
        for step, gf, rw in grid
        for k, s in enumerate(problems)
        for name in PLANNERS
        for seed in range(seeds)
    ]
    oracles = [{"c_star": s.cost, "path": s.path_xy, "region": s.region} for s in problems]
    job_list = JobList([s.problem() for s in problems], jobs, oracles)
    settings = RunSettings(Termination(), anytime_record=False)
    spec = ExecutorSpec("dask", workers=workers) if workers > 1 else ExecutorSpec()
    with tempfile.TemporaryDirectory() as tmp, open_executor(spec) as ex:
        keys = ("planner", "index", "seed", "step", "goal_frac", "rewire")
        store = RecordStore(Path(tmp) / "records.jsonl", keys)
        run_jobs(ex, job_list, store, settings, desc="runs")
        return store.records


def summarise(records: list[dict]) -> list[dict]:
    keys = sorted({(r["planner"], r["step"], r["goal_frac"], r["rewire"]) for r in records})
    rows = []
    for planner, step, gf, rw in keys:
        sel = [
            r for r in records
            if (r["planner"], r["step"], r["goal_frac"], r["rewire"]) == (planner, step, gf, rw)
        ]  # fmt: skip
        fam = {}
        for f in sorted({r["family"] for r in sel}):
            fs = [r for r in sel if r["family"] == f]
            fam[f] = float(np.mean([r["success"] for r in fs]))
        rows.append(
            {
                "planner": planner,
                "step": step,
                "goal_frac": gf,
                "rewire": rw,
                "runs": len(sel),
                "success": float(np.mean([r["success"] for r in sel])),
                "median_time_ms": float(1e3 * np.median([r["plan_time_s"] for r in sel])),
                "median_samples": float(np.median([r["samples"] for r in sel])),
                "median_vertices": float(np.median([r["vertices"] for r in sel])),
                "success_by_family": fam,
            }
        )
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-family", type=int, default=10)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--steps", default="5,10,15,20,30,40")
    ap.add_argument("--goal-fracs", default="0.5,1.0")
    ap.add_argument("--rewire", default="1.0,1.5,3.0")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default="benchmarks/results/sweep_rrt_params.json")
    args = ap.parse_args()
    problems = cemp_problems(args.per_family)
    grid = list(
        itertools.product(
            [float(s) for s in args.steps.split(",")],
            [float(g) for g in args.goal_fracs.split(",")],
            [float(r) for r in args.rewire.split(",")],
        )
    )
    rows = summarise(_run(problems, grid, args.seeds, args.workers))
    meta = {
        "problems": len(problems),
        "seeds": args.seeds,
        "termination": "1.03 c* or 5000 samples",
    }
    out = {"provenance": stamp(), "meta": meta, "rows": rows}
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print("| planner | step | goal r / step | rewire | success | median ms | median samples |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for r in sorted(rows, key=lambda r: (r["planner"], -r["success"], r["median_time_ms"])):
        print(
            f"| {r['planner']} | {r['step']:g} | {r['goal_frac']:g} | {r['rewire']:g} "
            f"| {100 * r['success']:.1f}% | {r['median_time_ms']:.1f} | {r['median_samples']:.0f} |"
        )


if __name__ == "__main__":
    main()

"""Sweep RRT*'s step, goal radius and rewire factor on CEMP; the defaults come from here.

    .venv/bin/python benchmarks/sweep_rrt_params.py --per-family 10 --seeds 3 --workers 2

For every configuration and CEMP family it runs ``rrt-star`` (uniform) and
``region-rrt-star`` with the ground-truth region on the same test problems and seeds,
with the paper's stopping rule (1.03 c* or 5 000 samples), and reports the success rate
and the median time and samples to 1.03 c* (failures count as the budget). Results:
``benchmarks/results/sweep_rrt_params.json``; the table goes to BENCHMARKS.md.
"""

from __future__ import annotations

import argparse
import itertools
import json
import multiprocessing as mp
from pathlib import Path

import numpy as np
from tqdm import tqdm

from _problems import cemp_problems
from rpnn.planners import make_planner
from rpnn.planning import PlannerSpec, RRTStarConfig, Termination
from rpnn.provenance import stamp

PLANNERS = ("rrt-star", "region-rrt-star")


def _run(job):
    sample, step, goal_frac, rewire, seeds = job
    problem = sample.problem()
    cfg = RRTStarConfig(step=step, goal_radius=goal_frac * step, rewire_factor=rewire)
    out = []
    for name in PLANNERS:
        planner = make_planner(name, PlannerSpec(region=sample.region, rrt=cfg))
        for seed in seeds:
            rng = np.random.default_rng([seed, sample.index])
            r = planner.solve(problem, rng, c_star=sample.cost, termination=Termination())
            out.append(
                {
                    "planner": name,
                    "family": sample.family,
                    "index": sample.index,
                    "seed": seed,
                    "step": step,
                    "goal_frac": goal_frac,
                    "rewire": rewire,
                    "success": r.success,
                    "samples": r.samples,
                    "vertices": r.vertices,
                    "time_s": r.time_s,
                }
            )
    return out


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
                "median_time_ms": float(1e3 * np.median([r["time_s"] for r in sel])),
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
    seeds = list(range(args.seeds))
    jobs = [(s, st, gf, rw, seeds) for st, gf, rw in grid for s in problems]
    records = []
    with mp.get_context("spawn").Pool(args.workers) as pool:
        for out in tqdm(pool.imap_unordered(_run, jobs, chunksize=4), total=len(jobs)):
            records += out
    rows = summarise(records)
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

"""Sweep the region sampling probability ``b_h`` with the ground-truth region.

    .venv/bin/python benchmarks/sweep_bias.py --per-family 10 --seeds 5 --workers 2

Runs ``region-rrt-star`` and ``region-informed-rrt-star`` (default step, goal radius and
rewire factor) on CEMP test problems with the paper's stopping rule and reports success,
median time and median vertices per ``b_h``. With a perfect region a larger ``b_h`` is
better; a predicted region can miss part of the path, which is what the uniform share
``1 - b_h`` is for. Results: ``benchmarks/results/sweep_bias.json``.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
from pathlib import Path

import numpy as np
from tqdm import tqdm

from _problems import cemp_problems
from rpnn.planners import make_planner
from rpnn.planning import PlannerSpec, Termination
from rpnn.provenance import stamp

PLANNERS = ("region-rrt-star", "region-informed-rrt-star")


def _run(job):
    sample, bias, seeds = job
    out = []
    for name in PLANNERS:
        planner = make_planner(name, PlannerSpec(region=sample.region, bias=bias))
        for seed in seeds:
            r = planner.solve(
                sample.problem(),
                np.random.default_rng([seed, sample.index]),
                c_star=sample.cost,
                termination=Termination(),
            )
            out.append((name, bias, sample.family, r.success, r.time_s, r.vertices))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--per-family", type=int, default=10)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--biases", default="0.5,0.7,0.8,0.9,0.95,1.0")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default="benchmarks/results/sweep_bias.json")
    args = ap.parse_args()
    problems = cemp_problems(args.per_family)
    biases = [float(b) for b in args.biases.split(",")]
    jobs = [(s, b, list(range(args.seeds))) for b in biases for s in problems]
    recs = []
    with mp.get_context("spawn").Pool(args.workers) as pool:
        for out in tqdm(pool.imap_unordered(_run, jobs, chunksize=4), total=len(jobs)):
            recs += out
    rows = []
    for name in PLANNERS:
        for b in biases:
            sel = [r for r in recs if r[0] == name and r[1] == b]
            rows.append(
                {
                    "planner": name,
                    "bias": b,
                    "runs": len(sel),
                    "success": float(np.mean([r[3] for r in sel])),
                    "median_time_ms": float(1e3 * np.median([r[4] for r in sel])),
                    "median_vertices": float(np.median([r[5] for r in sel])),
                }
            )
    Path(args.out).write_text(json.dumps({"provenance": stamp(), "rows": rows}, indent=1) + "\n")
    print("| planner | b_h | runs | success | median ms | median vertices |")
    print("|---|---:|---:|---:|---:|---:|")
    for r in rows:
        print(
            f"| {r['planner']} | {r['bias']:g} | {r['runs']} | {100 * r['success']:.1f}% "
            f"| {r['median_time_ms']:.2f} | {r['median_vertices']:.0f} |"
        )


if __name__ == "__main__":
    main()

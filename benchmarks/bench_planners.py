"""Ours vs OMPL: time to 1.03 c* and samples per second on the same problems and seeds.

    .venv/bin/python benchmarks/bench_planners.py --problems 50 --seeds 10

Every planner runs on the same CEMP test problems (256 x 256, spread over the families)
and seeds with the same step, goal radius, rewire factor and stopping rule (1.03 c* or
5 000 samples), in one process, interleaved problem by problem so machine noise hits all
planners alike. Reported per planner: success rate, median time over all runs (a failed
run counts its full time), median time over the runs every planner solved, samples per
second, and the ratio ours / OMPL. OMPL's time includes its Python validity callbacks
(reported apart as ``callback share``). Results: ``benchmarks/results/bench_planners.json``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from tqdm import tqdm

from _problems import cemp_problems
from rpnn.planners import make_planner
from rpnn.planning import PlannerSpec, Termination
from rpnn.provenance import stamp

PAIRS = (("rrt-star", "ompl-rrt-star"), ("informed-rrt-star", "ompl-informed-rrt-star"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", type=int, default=50)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--max-samples", type=int, default=5000)
    ap.add_argument("--extra", default="ompl-bit-star", help="more planners, comma-separated")
    ap.add_argument("--out", default="benchmarks/results/bench_planners.json")
    args = ap.parse_args()
    per_family = -(-args.problems // 7)
    problems = cemp_problems(per_family)[: args.problems]
    names = [n for pair in PAIRS for n in pair] + [n for n in args.extra.split(",") if n]
    term = Termination(max_samples=args.max_samples)
    # Warm-up: compile / load caches outside the measurement.
    for n in names:
        s = problems[0]
        make_planner(n, PlannerSpec(region=s.region)).solve(
            s.problem(), np.random.default_rng(0), c_star=s.cost
        )
    records = []
    for s in tqdm(problems, desc="problems"):
        problem = s.problem()
        # Region planners get the ground-truth region (an upper bound on what a network gives).
        planners = {n: make_planner(n, PlannerSpec(region=s.region)) for n in names}
        for seed in range(args.seeds):
            for name, planner in planners.items():
                r = planner.solve(
                    problem, np.random.default_rng([seed, s.index]), c_star=s.cost,
                    termination=term, seed=seed,
                )  # fmt: skip
                records.append(
                    {
                        "planner": name,
                        "index": s.index,
                        "family": s.family,
                        "seed": seed,
                        "success": r.success,
                        "time_s": r.time_s,
                        "samples": r.samples,
                        "vertices": r.vertices,
                        "cost_ratio": r.cost / s.cost,
                        "callback_time_s": r.extras.get("callback_time_s", 0.0),
                    }
                )
    summary = _summary(records, names)
    meta = {
        "problems": len(problems),
        "seeds": args.seeds,
        "max_samples": args.max_samples,
    }
    Path(args.out).write_text(
        json.dumps({"provenance": stamp(), "meta": meta, "summary": summary, "records": records})
        + "\n"
    )
    _print(summary)


def _summary(records: list[dict], names: list[str]) -> dict:
    by = {n: [r for r in records if r["planner"] == n] for n in names}
    runs = {(r["index"], r["seed"]) for r in records}
    all_ok = {k for k in runs if all(r["success"] for r in records if (r["index"], r["seed"]) == k)}
    out = {}
    for n, rs in by.items():
        common = [r for r in rs if (r["index"], r["seed"]) in all_ok]
        out[n] = {
            "runs": len(rs),
            "success": float(np.mean([r["success"] for r in rs])),
            "median_time_ms": float(1e3 * np.median([r["time_s"] for r in rs])),
            "median_time_common_ms": (
                float(1e3 * np.median([r["time_s"] for r in common])) if common else None
            ),
            "common_runs": len(common),
            "samples_per_s": float(sum(r["samples"] for r in rs) / sum(r["time_s"] for r in rs)),
            "callback_share": float(
                sum(r["callback_time_s"] for r in rs) / sum(r["time_s"] for r in rs)
            ),
            "median_vertices": float(np.median([r["vertices"] for r in rs])),
        }
    for ours, theirs in PAIRS:
        if ours in out and theirs in out:
            a, b = out[ours], out[theirs]
            out[ours]["ratio_vs_" + theirs] = {
                "median_time": a["median_time_ms"] / b["median_time_ms"],
                "median_time_common": (
                    a["median_time_common_ms"] / b["median_time_common_ms"]
                    if a["median_time_common_ms"] and b["median_time_common_ms"]
                    else None
                ),
                "samples_per_s": a["samples_per_s"] / b["samples_per_s"],
            }
    return out


def _print(summary: dict) -> None:
    print(
        "| planner | success | median ms (all) | median ms (all solved) "
        "| samples/s | callback share |"
    )
    print("|---|---:|---:|---:|---:|---:|")
    for n, r in summary.items():
        common = f"{r['median_time_common_ms']:.1f}" if r["median_time_common_ms"] else "-"
        print(
            f"| {n} | {100 * r['success']:.1f}% | {r['median_time_ms']:.1f} | {common} "
            f"| {r['samples_per_s']:.0f} | {100 * r['callback_share']:.0f}% |"
        )
    for n, r in summary.items():
        for k, v in r.items():
            if k.startswith("ratio_vs_"):
                vals = ", ".join(f"{m} {x:.3f}" for m, x in v.items() if x is not None)
                print(f"{n} / {k[9:]}: {vals}")


if __name__ == "__main__":
    main()

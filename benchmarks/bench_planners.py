"""Ours vs OMPL: time to 1.03 c* and samples per second on the same problems and seeds.

    .venv/bin/python benchmarks/bench_planners.py --problems 50 --seeds 10

Every planner runs on the same CEMP test problems (256 x 256, spread over the families)
and seeds with the same step, goal radius, rewire factor and stopping rule (1.03 c* or
5 000 samples), in one process, interleaved problem by problem and seed by seed so machine
noise hits all planners alike. The runs go through the library's evaluation harness
(:mod:`rpnn.evaluation.bench.harness`: the job list below, seeds ``run_seed(0, "bench",
problem, seed)``, one record per run, region planners given the dataset's region label).
Reported per planner: success rate, median time over all runs (a failed
run counts its full time), median time over the runs every planner solved, samples per
second, and the ratio ours / OMPL. OMPL's time includes its Python validity callbacks
(reported apart as ``callback share``). Results: ``benchmarks/results/bench_planners.json``.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np

from _problems import cemp_problems
from rpnn.evaluation.bench.harness import JobList, PlanJob, RunSettings, run_jobs
from rpnn.evaluation.records import RecordStore
from rpnn.evaluation.runs import run_seed
from rpnn.executors import LocalExecutor
from rpnn.planning import Termination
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
    records = _run(problems, names, args.seeds, Termination(max_samples=args.max_samples))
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


def _run(problems, names, seeds: int, term: Termination) -> list[dict]:
    """Every planner on every problem and seed, interleaved; warm-up runs first (compile /
    load caches outside the measurement)."""
    jobs = [
        PlanJob(
            {
                "planner": name,
                "index": s.index,
                "family": s.family,
                "seed_index": seed,
                "seed": run_seed(0, "bench", s.index, seed),
            },
            k,
        )
        for k, s in enumerate(problems)
        for seed in range(seeds)
        for name in names
    ]
    oracles = [{"c_star": s.cost, "path": s.path_xy, "region": s.region} for s in problems]
    warm = [PlanJob({"planner": n, "seed": 0}, 0) for n in names]
    job_list = JobList([s.problem() for s in problems], jobs, oracles, warm)
    settings = RunSettings(term, anytime_record=False, extras=("callback_time_s",))
    with tempfile.TemporaryDirectory() as tmp:
        store = RecordStore(Path(tmp) / "records.jsonl", ("planner", "index", "seed"))
        run_jobs(LocalExecutor(), job_list, store, settings, desc="runs")
        return [{**r, "callback_time_s": r["callback_time_s"] or 0.0} for r in store.records]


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
            "median_time_ms": float(1e3 * np.median([r["plan_time_s"] for r in rs])),
            "median_time_common_ms": (
                float(1e3 * np.median([r["plan_time_s"] for r in common])) if common else None
            ),
            "common_runs": len(common),
            "samples_per_s": float(
                sum(r["samples"] for r in rs) / sum(r["plan_time_s"] for r in rs)
            ),
            "callback_share": float(
                sum(r["callback_time_s"] for r in rs) / sum(r["plan_time_s"] for r in rs)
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

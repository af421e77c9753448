"""Throughput of ``rpnn serve``'s ``POST /api/plan`` on 127.0.0.1, serial vs concurrent.

    .venv/bin/python benchmarks/bench_serve.py --requests 64 --concurrency 1,16

One server (uvicorn, in this process) with the default limits; every request plans one
problem of a 128 x 128 map (one per family, sampled from seed 0) with ``--planners`` to
1.03 c* or ``--max-samples`` samples, c* given, no tree. Each concurrency level runs
``--requests`` requests, the levels interleaved over ``--rounds`` rounds after a warm-up
(numba compile, model load), so machine noise hits them alike. Reported per level:
requests per second, median and 95th-percentile latency, and that every answer was a 200
for its request (plain RRT* may end its budget without a path: counted). Results:
``benchmarks/results/bench_serve.json``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from rpnn.fileio import atomic_write_json
from rpnn.maps.families import FAMILIES, generate_map, sample_problem
from rpnn.oracle import shortest_path
from rpnn.planners import make_planner, planner_entry
from rpnn.provenance import stamp
from rpnn.serve import ServeConfig, background_server
from rpnn.serve.codec import encode_map
from rpnn.serve.load import post_all


def bodies(planners: list[str], n: int, max_samples: int, side: int) -> list[dict]:
    problems = []
    for family in FAMILIES:
        rng = np.random.default_rng(0)
        gridmap = generate_map(family, (side, side), rng)
        p = sample_problem(gridmap, rng)
        problems.append({
            "map": encode_map(gridmap), "start": list(p.start_xy), "goal": list(p.goal_xy),
            "c_star": shortest_path(p).cost,
        })  # fmt: skip
    out = []
    for i in range(n):
        p = dict(problems[i % len(problems)])
        c_star = p.pop("c_star")
        out.append({"problem": p, "planner": planners[i % len(planners)], "seed": i,
                    "max_samples": max_samples, "c_star": c_star, "tree": False})  # fmt: skip
    return out


def _predictor(planners: list[str]):
    """The model the server's neural planners ran (the process-wide cache: the server runs
    in this process), or ``None`` when no planner predicts."""
    neural = [n for n in planners if planner_entry(n).needs_model]
    return make_planner(neural[0]).load() if neural else None


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--requests", type=int, default=64)
    ap.add_argument("--concurrency", default="1,16", help="levels, comma-separated")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--planners", default="rrt-star,rpnn-rrt-star")
    ap.add_argument("--max-samples", type=int, default=5000)
    ap.add_argument("--side", type=int, default=128)
    ap.add_argument("--workers", type=int, default=ServeConfig().workers)
    ap.add_argument("--out", default="benchmarks/results/bench_serve.json")
    args = ap.parse_args()
    levels = [int(c) for c in args.concurrency.split(",")]
    work = bodies(args.planners.split(","), args.requests, args.max_samples, args.side)
    times: dict[int, list[float]] = {c: [] for c in levels}
    latencies: dict[int, list[float]] = {c: [] for c in levels}
    solved = dict.fromkeys(levels, 0)
    with background_server(ServeConfig(port=0, workers=args.workers)) as url:
        post_all(url, "/api/plan", work[: 2 * len(FAMILIES)], concurrency=2)  # warm-up
        for _ in range(args.rounds):
            for c in levels:
                t0 = time.perf_counter()
                replies = post_all(url, "/api/plan", work, concurrency=c)
                times[c].append(time.perf_counter() - t0)
                bad = [(r, b) for r, b in zip(replies, work)
                       if r.status != 200 or r.body["seed"] != b["seed"]]  # fmt: skip
                assert not bad, bad[0][0]
                solved[c] += sum(r.body["cost"] is not None for r in replies)
                latencies[c] += [r.seconds for r in replies]
    rows = []
    for c in levels:
        rows.append({
            "concurrency": c,
            "requests_per_s": args.requests * len(times[c]) / sum(times[c]),
            "latency_median_s": float(np.median(latencies[c])),
            "latency_p95_s": float(np.percentile(latencies[c], 95)),
            "requests": args.requests * len(times[c]),
            "solved": solved[c],
        })  # fmt: skip
        r = rows[-1]
        print(f"concurrency {c:3d}: {r['requests_per_s']:.1f} requests/s, latency median "
              f"{1e3 * r['latency_median_s']:.0f} ms, p95 {1e3 * r['latency_p95_s']:.0f} ms "
              f"({r['requests']} requests, all 200, {r['solved']} with a path)")  # fmt: skip
    result = {
        "provenance": stamp(_predictor(args.planners.split(","))),
        "args": vars(args),
        "rows": rows,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    atomic_write_json(args.out, result)


if __name__ == "__main__":
    main()

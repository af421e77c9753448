"""How the oracle, the planners and inference scale with the map side (256 ... 2048 cells).

    flock /work/notes/bench.lock .venv/bin/python benchmarks/scaling.py

Maps of every side come in two kinds: *generated* (a CEMP family map drawn at that size:
the families keep their structure at any size, with finer detail) and *upscaled* (the
256 x 256 map of the same family and seed, each cell blown up to an ``s/256`` square block,
start and goal scaled with it, so the problem is the same shape at a finer grid). On each
problem this measures, interleaved problem by problem:

* the oracle (exact ``c*``): wall time and peak memory;
* each planner to ``1.03 c*`` with no sample cap in practice (``--max-samples``, default
  4 000 000) and a time cap (``--time-cap``, default 10 s): time, samples, success and
  peak memory (planning only; ``rpnn-rrt-star`` also times its region prediction);
* inference of the bundled RPNN (``RegionPredictor.predict``: encode, network at 128 px,
  upsample to the map, threshold): time and peak memory, model load excluded.

Peak memory is the rise of the process's peak resident set (Linux ``VmHWM``, reset through
``/proc/self/clear_refs`` before each measurement) over its resident set just before: what
the step allocated and touched, its arrays included. Each series is fitted on a log-log
scale, ``value = a * side^b``, by least squares over the per-side medians; for a planner
only solved runs count (runs that hit the time cap are reported as the success rate, and
bias the fit of slow planners at large sides downwards). Results:
``benchmarks/results/scaling.json`` and the plot ``docs/images/scaling.png``.
"""

from __future__ import annotations

import argparse
import ctypes
import gc
import json
import os
import time
from pathlib import Path

import numpy as np

from rpnn.errors import InvalidMapError
from rpnn.maps.families import CEMP_FAMILIES, generate_map, sample_problem
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.oracle import shortest_path
from rpnn.planners import make_planner
from rpnn.planning import Termination
from rpnn.provenance import stamp

PLANNERS = ("rrt-star", "informed-rrt-star", "rpnn-rrt-star")


def _status() -> dict[str, int]:
    out = {}
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith(("VmHWM:", "VmRSS:")):
                key, value = line.split(":")
                out[key] = int(value.split()[0]) * 1024
    return out


def measured(fn):
    """``(result, seconds, peak bytes above the resident set before)`` of ``fn()``."""
    gc.collect()
    ctypes.CDLL("libc.so.6").malloc_trim(0)  # freed heap back to the OS: new use shows
    with open("/proc/self/clear_refs", "w") as fh:
        fh.write("5")  # reset the peak resident set to the current one
    before = _status()["VmRSS"]
    t0 = time.perf_counter()
    result = fn()
    seconds = time.perf_counter() - t0
    return result, seconds, max(_status()["VmHWM"] - before, 0)


def problems(families, sides, seed):
    """``(kind, side, family, problem)`` for every kind, side and family."""
    base = {}
    for k, fam in enumerate(families):
        rng = np.random.default_rng([seed, k])
        grid = generate_map(fam, (256, 256), rng)
        base[fam] = (grid, sample_problem(grid, rng))
    for side in sides:
        for k, fam in enumerate(families):
            rng = np.random.default_rng([seed, k, side])
            try:
                grid = generate_map(fam, (side, side), rng)
                yield "generated", side, fam, sample_problem(grid, rng)
            except InvalidMapError as err:  # a family that does not scale to this side
                yield "generated", side, fam, str(err)
            grid, p = base[fam]
            f = side // 256
            big = GridMap(np.kron(grid.occupancy, np.ones((f, f), dtype=bool)))
            start = tuple(f * np.asarray(p.start_xy))
            goal = tuple(f * np.asarray(p.goal_xy))
            yield "upscaled", side, fam, PlanningProblem(big, start, goal)


def fit(sides, values) -> dict | None:
    """``value = a * side^b`` through the per-side medians (log-log least squares)."""
    pts = [(s, np.median(v)) for s, v in zip(sides, values) if len(v)]
    if len(pts) < 2:
        return None
    x, y = np.log([p[0] for p in pts]), np.log([max(p[1], 1e-12) for p in pts])
    b, a = np.polyfit(x, y, 1)
    return {"exponent": float(b), "a": float(np.exp(a)), "sides": [int(p[0]) for p in pts]}


def series(records, sides) -> dict:
    out = {}
    keys = sorted({(r["what"], r["kind"]) for r in records})
    for what, kind in keys:
        rs = [r for r in records if r["what"] == what and r["kind"] == kind]
        for metric in ("time_s", "peak_bytes"):
            per = [
                [r[metric] for r in rs if r["side"] == s and r.get("success", True)] for s in sides
            ]
            out[f"{what}/{kind}/{metric}"] = {
                "median": [float(np.median(v)) if v else None for v in per],
                "success": [
                    float(np.mean([r.get("success", True) for r in rs if r["side"] == s]))
                    for s in sides
                ],
                "fit": fit(sides, per),
            }
    return out


def plot(summary, sides, path: Path) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 4.2), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 2)
    whats = ["oracle", "inference", *PLANNERS]
    for ax, metric, ylabel in zip(axes, ("time_s", "peak_bytes"), ("time (s)", "peak memory (MB)")):
        for i, what in enumerate(whats):
            for kind, style in (("generated", "-"), ("upscaled", "--")):
                s = summary.get(f"{what}/{kind}/{metric}")
                if s is None:
                    continue
                scale = 1e-6 if metric == "peak_bytes" else 1.0
                y = [None if v is None else max(v * scale, 1e-6) for v in s["median"]]
                b = s["fit"]["exponent"] if s["fit"] else float("nan")
                ax.plot(
                    sides,
                    [np.nan if v is None else v for v in y],
                    style,
                    marker="o",
                    color=f"C{i}",
                    ms=3,
                    label=f"{what} {kind} (b = {b:.2f})",
                )
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(sides, [str(s) for s in sides])
        ax.set_xlabel("map side (cells)")
        ax.set_ylabel(ylabel)
        ax.grid(which="both", alpha=0.3)
    axes[0].legend(fontsize=6.5, ncol=2)
    axes[0].set_title("median time; fitted exponent b of value ~ side^b", fontsize=9)
    axes[1].set_title("median peak memory above the resident set", fontsize=9)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def measure_problem(problem, head, planners, predictor, term, seed) -> list[dict]:
    """The oracle, inference and planner records of one problem."""
    oracle, secs, peak = measured(lambda: shortest_path(problem))
    out = [
        {
            **head,
            "what": "oracle",
            "time_s": secs,
            "peak_bytes": peak,
            "c_star": oracle.cost,
            "expanded": oracle.expanded,
        }
    ]
    _, secs, peak = measured(lambda: predictor.predict(problem))
    out.append({**head, "what": "inference", "time_s": secs, "peak_bytes": peak})
    for name, planner in planners.items():
        res, secs, peak = measured(
            lambda p=planner: p.solve(
                problem, np.random.default_rng(seed), c_star=oracle.cost, termination=term
            )
        )
        out.append(
            {
                **head,
                "what": name,
                "peak_bytes": peak,
                "success": bool(res.success),
                "time_s": float(res.total_time_s),
                "plan_time_s": res.time_s,
                "samples": res.samples,
                "vertices": res.vertices,
            }
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sides", default="256,512,1024,2048")
    ap.add_argument("--families", default=",".join(CEMP_FAMILIES))
    ap.add_argument("--time-cap", type=float, default=10.0, help="seconds per planner run")
    ap.add_argument("--max-samples", type=int, default=4_000_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="benchmarks/results/scaling.json")
    ap.add_argument("--plot", default="docs/images/scaling.png")
    args = ap.parse_args()
    sides = [int(s) for s in args.sides.split(",")]
    families = args.families.split(",")
    term = Termination(max_samples=args.max_samples, time_limit_s=args.time_cap)
    planners = {n: make_planner(n) for n in PLANNERS}
    predictor = planners["rpnn-rrt-star"].load()
    warm = next(problems(families[:1], [256], args.seed))[3]  # compile, load the model
    c = shortest_path(warm).cost
    for p in planners.values():
        p.solve(warm, np.random.default_rng(0), c_star=c, termination=Termination(max_samples=500))
    records = []
    load_start = os.getloadavg()
    t_start = time.perf_counter()
    skipped = []
    for kind, side, fam, problem in problems(families, sides, args.seed):
        if isinstance(problem, str):
            skipped.append({"kind": kind, "side": side, "family": fam, "error": problem})
            print(f"{kind:9s} {side:5d} {fam:8s} skipped: {problem}", flush=True)
            continue
        records += measure_problem(
            problem,
            {"kind": kind, "side": side, "family": fam},
            planners,
            predictor,
            term,
            args.seed,
        )
        line = " ".join(
            f"{r['what']} {r['time_s']:.3f}s" + ("" if r.get("success", 1) else "(cap)")
            for r in records[-5:]
        )
        print(f"{kind:9s} {side:5d} {fam:8s} {line}", flush=True)
    summary = series(records, sides)
    out = {
        "provenance": stamp(predictor),
        "command": "benchmarks/scaling.py "
        + " ".join(f"--{k.replace('_', '-')} {v}" for k, v in vars(args).items()),
        "wall_s": time.perf_counter() - t_start,
        "load_average_at_start": load_start,
        "load_average_at_end": os.getloadavg(),
        "sides": sides,
        "families": families,
        "records": records,
        "skipped": skipped,
        "summary": summary,
    }
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    plot(summary, sides, Path(args.plot))
    for key, s in summary.items():
        f = s["fit"]
        print(
            f"{key:40s} medians {s['median']} success {s['success']} "
            f"exponent {f['exponent'] if f else None}"
        )


if __name__ == "__main__":
    main()

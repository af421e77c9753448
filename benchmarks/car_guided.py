"""Guided car planners side by side (issue #28 item 5): the corridor planner's robust wrapper
against its previous sampler, and the heading rules.

``compare``
    Every problem of an SE(2) set (``benchmarks/car_sets.py``; ``c_ref`` known) with each
    labelled planner, one after the other on the same problem (interleaved, so a busy
    machine slows them alike), the same seed for all: time to ``(1 + epsilon) c_ref``
    (runs stop there or at the time limit), the first solution's time, the cost. Every
    returned path is re-validated with the plain footprint checker
    (:func:`rpnn.evaluation.car_sets.check_path`); the C-space lookup is built before the
    clock starts, as in ``benchmarks/car_planners.py compare``.
``table``
    Success within each budget (the target cost reached, and a first solution), median
    time to the target (unsolved runs count as infinite), from ``records.jsonl``.

Labels: a registry name with settings, ``NAME:key=value,key=value`` (e.g.
``car-corridor-rrt-star:heading=region``), or ``corridor-previous``: the corridor sampler
as it was before the robust wrapper (commit 70e0cfb's parent): the widened corridor as a
hard mask (``RegionSampler(mask, 1.0)``, never restricted to the informed set) under
``GuidedSampler(..., InformedSampler(), AdaptiveShare(b_h))``, uniform headings.

Example::

    python benchmarks/car_guided.py compare --set benchmarks/problems/car-dubins-128 \\
        --out reports/bench/car-guided/dubins --time-limit 1 \\
        --planners "corridor-previous;car-corridor-rrt-star;car-corridor-rrt-star:heading=region"
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
import car_planners as cp  # noqa: E402  (records, labels)
from reference.footprint_slow import path_is_free_slow  # noqa: E402
from rpnn.evaluation.car_sets import check_path, read_car_set  # noqa: E402
from rpnn.maps.io import load_map  # noqa: E402
from rpnn.planners import make_planner  # noqa: E402
from rpnn.planning import InformedSampler, RegionSampler, Termination  # noqa: E402
from rpnn.planning.car import CarRRTStar  # noqa: E402
from rpnn.planning.cspace import build_cspace, clear_cspace_cache  # noqa: E402
from rpnn.planning.guided_sampling import AdaptiveShare, GuidedSampler  # noqa: E402
from rpnn.planning.samplers import DEFAULT_BIAS, UniformSampler  # noqa: E402
from rpnn.provenance import stamp  # noqa: E402

BUDGETS_MS = (20, 50, 100, 200, 500, 1000)
MAX_SAMPLES = 1_000_000  # the time limit ends the runs


@dataclass(frozen=True)
class PreviousCorridor:
    """``car-corridor-rrt-star``'s sampler before the robust wrapper (kept here to compare)."""

    width: float
    bias: float = DEFAULT_BIAS
    name: str = field(default="corridor-previous", init=False)

    def bind(self, problem):
        from rpnn.errors import UnreachableGoalError
        from rpnn.oracle import region_mask, shortest_path

        try:
            path = shortest_path(problem).path_xy
        except UnreachableGoalError:
            return UniformSampler().bind(problem)
        mask = region_mask(problem.map.occupancy, path, max(float(self.width), 0.75))
        guide = RegionSampler(mask, 1.0)
        return GuidedSampler(guide, InformedSampler(), AdaptiveShare(high=self.bias)).bind(problem)


def _planner(label: str, problem):
    if label == "corridor-previous":
        robot = problem.robot
        width = robot.footprint.reach + 0.5 * robot.turning_radius
        return CarRRTStar(PreviousCorridor(width), name=label)
    name, settings = cp.parse_label(label)
    return make_planner(name, **settings)


def _done(path: Path) -> tuple[list[dict], set]:
    return cp._done(path, key=lambda r: (r["problem"], r["planner"]))


def compare(args) -> None:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = read_car_set(args.set)[: args.max_problems]
    log = out / "records.jsonl"
    _, done = _done(log)
    (out / "provenance.json").write_text(json.dumps({**stamp(), "set": str(args.set),
        "planners": args.planners, "epsilon": args.epsilon, "time_limit_s": args.time_limit,
        "command": " ".join(sys.argv)}, indent=2))  # fmt: skip
    term = Termination(epsilon=args.epsilon, max_samples=MAX_SAMPLES,
                       time_limit_s=args.time_limit)  # fmt: skip
    warm = rows[0].problem(load_map(Path(args.set) / rows[0].map))
    for label in args.planners:  # compiled code loaded, caches warm: off the records
        _planner(label, warm).solve(warm, np.random.default_rng(0),
                                    termination=Termination(None, 200))  # fmt: skip
    with log.open("a") as fh:
        for i, row in enumerate(rows):
            problem = row.problem(load_map(Path(args.set) / row.map))
            seed = int(np.random.SeedSequence(args.seed, spawn_key=(i,)).generate_state(1)[0])
            for label in args.planners:
                if (i, label) in done:
                    continue
                clear_cspace_cache()
                t0 = time.perf_counter()
                build_cspace(problem.map.occupancy, problem.robot.footprint.kernel_params())
                build = time.perf_counter() - t0
                planner = _planner(label, problem)
                res = planner.solve(problem, np.random.default_rng(seed), c_star=row.c_ref,
                                    termination=term, seed=seed)  # fmt: skip
                why = (
                    check_path(problem, res.poses, res.cost, path_is_free_slow)
                    if res.solved
                    else None
                )
                rec = {
                    "problem": i, "planner": label, "family": row.family, "c_ref": row.c_ref,
                    "success": bool(res.success), "solved": bool(res.solved),
                    "time_to_target_s": res.time_s if res.success else None,
                    "first_solution_s": res.first_solution_time_s,
                    "time_s": res.time_s,
                    "cost_ratio": res.cost / row.c_ref if res.solved else None,
                    "samples": res.samples, "invalid": why, "cspace_build_s": build,
                }  # fmt: skip
                fh.write(json.dumps(rec) + "\n")
                fh.flush()
        print(f"{len(rows)} problems done", file=sys.stderr)
    table(args)


def _median_inf(xs) -> float:
    xs = sorted(math.inf if x is None else x for x in xs)
    return xs[len(xs) // 2] if len(xs) % 2 else 0.5 * (xs[len(xs) // 2 - 1] + xs[len(xs) // 2])


def _ms(x: float) -> str:
    return "inf" if math.isinf(x) else f"{1e3 * x:.0f} ms"


def table(args) -> None:
    out = Path(args.out)
    recs, _ = _done(out / "records.jsonl")
    labels = list(dict.fromkeys(r["planner"] for r in recs))
    head = " | ".join(f"{b} ms" for b in BUDGETS_MS)
    lines = [
        f"reached (1 + eps) c_ref within (first solution within, in brackets); {len(recs)} runs",
        "",
        f"| planner | runs | {head} | median time to target | median first solution | "
        "median cost / c_ref | invalid |",
        "|---|---:|" + "---:|" * len(BUDGETS_MS) + "---:|---:|---:|---:|",
    ]
    for label in labels:
        rs = [r for r in recs if r["planner"] == label]
        n = len(rs)
        cells = []
        for b in BUDGETS_MS:
            hit = sum(r["time_to_target_s"] is not None and r["time_to_target_s"] <= b / 1e3
                      for r in rs)  # fmt: skip
            first = sum(r["first_solution_s"] is not None and r["first_solution_s"] <= b / 1e3
                        for r in rs)  # fmt: skip
            cells.append(f"{100 * hit / n:.0f} % ({100 * first / n:.0f} %)")
        costs = [r["cost_ratio"] for r in rs if r["cost_ratio"] is not None]
        lines.append(
            f"| {label} | {n} | {' | '.join(cells)} | "
            f"{_ms(_median_inf(r['time_to_target_s'] for r in rs))} | "
            f"{_ms(_median_inf(r['first_solution_s'] for r in rs))} | "
            f"{float(np.median(costs)) if costs else math.nan:.3f} | "
            f"{sum(r['invalid'] is not None for r in rs)} |"
        )
    text = "\n".join(lines) + "\n"
    (out / "table.md").write_text(text)
    print(text)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for cmd in ("compare", "table"):
        p = sub.add_parser(cmd)
        p.add_argument("--out", required=True)
        if cmd == "compare":
            p.add_argument("--set", required=True)
            p.add_argument("--planners", type=lambda s: s.split(";"), required=True,
                           help="labels separated by ';'")  # fmt: skip
            p.add_argument("--time-limit", type=float, default=1.0)
            p.add_argument("--epsilon", type=float, default=0.05)
            p.add_argument("--seed", type=int, default=0)
            p.add_argument("--max-problems", type=int)
    args = ap.parse_args()
    {"compare": compare, "table": table}[args.cmd](args)


if __name__ == "__main__":
    main()

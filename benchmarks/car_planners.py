"""Car planners side by side (issue #26): ours against OMPL's in the same SE(2) spaces.

``compare``
    Every problem of an SE(2) set (``benchmarks/car_sets.py``; ``c_ref`` known) with each
    planner and seed: the time to reach ``(1 + epsilon) c_ref`` (an unsolved run counts at
    the time limit), success within the limit, the cost over ``c_ref``. Every returned
    path is re-validated (:func:`rpnn.evaluation.car_sets.check_path` with the plain
    footprint checker of ``tests/reference/footprint_slow.py``: its ends, its length along
    the curves equal to the cost, both hard lower bounds, the footprint free along it);
    a violation is counted and reported, never dropped. All planners get the same
    ``PlannerSpec`` (range ``step``, goal radius, rewire factor, k-nearest), seeds and
    limits; ``ompl-car-rrt-star@radius`` is OMPL's RRT* with its radius rule instead, its
    faster mode in these spaces. ``hybrid-a-star`` (a deterministic search) stops at its
    first solution; the table then adds its success, time and cost / c_ref distribution
    beside the sampling planners' time to ``(1 + epsilon) c_ref`` and the cost they hold at
    Hybrid A*'s time on the same problem (from their best-cost traces, which the records
    keep).
    The C-space lookup of our planners is built per map before the clock starts (it is
    a map's one-off preparation, like OMPL's space set-up) and its build time reported
    apart.
``scaling``
    Generated problems (no ``c_ref``) at several map sides and turning radii: time to the
    first solution, and the cost each planner holds at the time limit.
``table``
    Redraw the markdown tables from ``records.jsonl``.
``figure``
    One problem of a set: each planner's tree, path and footprints after the same time.
``cdf``
    Compared sets: the share of problems solved by each time and a search's cost / c_ref.

Examples::

    python benchmarks/car_planners.py compare --set benchmarks/problems/car-dubins-128 \\
        --out reports/bench/car-dubins-128 --time-limit 2
    python benchmarks/car_planners.py scaling --out reports/bench/car-scaling
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from reference.footprint_slow import path_is_free_slow  # noqa: E402
from rpnn.evaluation.car_sets import CarSetConfig, check_path, draw_candidate, read_car_set  # noqa: E402
from rpnn.maps.io import load_map  # noqa: E402
from rpnn.planners import make_planner  # noqa: E402
from rpnn.planning import PlannerSpec, RadiusRule, RRTStarConfig, Termination  # noqa: E402
from rpnn.planning.cspace import build_cspace, clear_cspace_cache  # noqa: E402
from rpnn.provenance import stamp  # noqa: E402

PLANNERS = ("car-rrt-star", "car-informed-rrt-star", "car-corridor-rrt-star", "hybrid-a-star",
            "ompl-car-rrt-star", "ompl-car-rrt-star@radius", "ompl-car-bit-star")  # fmt: skip
ANCHOR = "ompl-car-rrt-star"
MAX_SAMPLES = 1_000_000  # the time limit ends the runs


def _done(
    path: Path, key=lambda r: (r["problem"], r["planner"], r["seed"])
) -> tuple[list[dict], set]:
    """The records of ``path`` (a torn last line dropped) and the ``key`` of each."""
    if not path.exists():
        return [], set()
    recs = []
    for line in path.read_text().splitlines():
        try:
            recs.append(json.loads(line))
        except json.JSONDecodeError:  # a torn last line
            break
    return recs, {key(r) for r in recs}


def parse_label(label: str) -> tuple[str, dict]:
    """``NAME[:key=value,...]`` -> ``(NAME, settings)``; numbers become floats."""
    name, _, opts = label.partition(":")
    settings = {}
    for kv in filter(None, opts.split(",")):
        key, _, value = kv.partition("=")
        try:
            settings[key] = float(value)
        except ValueError:
            settings[key] = value
    return name, settings


def _append(path: Path, rec: dict) -> None:
    with path.open("a") as fh:
        fh.write(json.dumps(rec) + "\n")
        fh.flush()


def _planner(label: str):
    """A registry planner; ``NAME@radius``: OMPL's with the radius rule (its faster mode)."""
    name, _, mode = label.partition("@")
    if mode == "radius":
        return make_planner(name, PlannerSpec(rrt=RRTStarConfig(neighbours=RadiusRule())))
    return make_planner(name)


def _run(name, problem, seed, term, c_ref):
    planner = _planner(name)
    return planner.solve(problem, np.random.default_rng(seed), c_star=c_ref, termination=term,
                         seed=seed)  # fmt: skip


def _record(res, car_problem, reference, limit, **head) -> dict:
    why = None
    if res.solved:
        why = check_path(car_problem, res.poses, res.cost, path_is_free_slow)
    first = res.first_solution_time_s
    return {
        **head,
        "success": bool(res.success),
        "solved": bool(res.solved),
        "time_to_target_s": res.time_s if res.success else limit,
        "time_s": res.time_s,
        "first_solution_s": first if first is not None else None,
        "cost": res.cost if res.solved else None,
        "cost_ratio": res.cost / reference if (res.solved and reference) else None,
        "samples": res.samples,
        "vertices": res.vertices,
        "invalid": why,
        "search": bool(res.extras.get("deterministic", False)),  # first solution, no seed
        "trace_time_s": [float(t) for t in res.trace_time_s],
        "trace_cost": [float(c) for c in res.trace_cost],
    }


def compare(args) -> None:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = read_car_set(args.set)[: args.max_problems]
    log = out / "records.jsonl"
    _, done = _done(log)
    (out / "provenance.json").write_text(json.dumps({**stamp(), "set": str(args.set),
        "planners": args.planners, "epsilon": args.epsilon, "time_limit_s": args.time_limit,
        "seeds": args.seeds, "command": " ".join(sys.argv)}, indent=2))  # fmt: skip
    term = Termination(epsilon=args.epsilon, max_samples=MAX_SAMPLES,
                       time_limit_s=args.time_limit)  # fmt: skip
    todo = [(i, p, s) for i in range(len(rows)) for s in range(args.seeds) for p in args.planners]
    todo = [t for t in todo if t not in done]
    bar = tqdm(todo, desc="car runs", unit="run")
    for i, name, s in bar:
        row = rows[i]
        problem = row.problem(load_map(Path(args.set) / row.map))
        clear_cspace_cache()
        t0 = time.perf_counter()
        build_cspace(problem.map.occupancy, problem.robot.footprint.kernel_params())
        build = time.perf_counter() - t0
        seed = int(np.random.SeedSequence(args.seed, spawn_key=(i, s)).generate_state(1)[0])
        res = _run(name, problem, seed, term, row.c_ref)
        rec = _record(res, problem, row.c_ref, args.time_limit, problem=i, planner=name,
                      seed=s, family=row.family, c_ref=row.c_ref, cspace_build_s=build)  # fmt: skip
        _append(log, rec)
    table(args)


def scaling(args) -> None:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "records.jsonl"
    _, done = _done(log)
    term = Termination(epsilon=None, max_samples=MAX_SAMPLES, time_limit_s=args.time_limit)
    cases = [(side, args.radii[0]) for side in args.sides]  # one car on every side
    cases += [(256, r) for r in args.radii[1:]]
    jobs = [(side, r, k, p) for side, r in cases for k in range(args.problems)
            for p in args.planners]  # fmt: skip
    bar = tqdm([j for j in jobs if (f"{j[0]}/{j[1]:g}/{j[2]}", j[3], 0) not in done],
               desc="scaling runs", unit="run")  # fmt: skip
    for side, r, k, name in bar:
        cfg = CarSetConfig(side=side, steering=args.steering, turning_radius=r,
                           footprint="5,2.5,1.5", seed=args.seed)  # fmt: skip
        cand = draw_candidate(cfg, k)
        if cand.problem is None:
            continue
        problem = cand.problem
        clear_cspace_cache()
        t0 = time.perf_counter()
        build_cspace(problem.map.occupancy, problem.robot.footprint.kernel_params())
        build = time.perf_counter() - t0
        res = _run(name, problem, k, term, None)
        rec = _record(res, problem, None, args.time_limit, problem=f"{side}/{r:g}/{k}",
                      planner=name, seed=0, family=cand.family, side=side, radius=r,
                      cspace_build_s=build)  # fmt: skip
        _append(log, rec)
    table(args)


def _median(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else math.nan


def _geo(xs):
    xs = [x for x in xs if x is not None and x > 0]
    return math.exp(sum(map(math.log, xs)) / len(xs)) if xs else math.nan


def _trivial(set_dir) -> set:
    """Problems whose direct steering curve is free (``c_ref`` is then the distance)."""
    from rpnn.geometry.steering import steering_path

    out = set()
    for i, row in enumerate(read_car_set(set_dir)):
        robot = row.robot()
        direct = steering_path(robot.steering, row.start, row.goal, robot.turning_radius).length
        if row.c_ref <= direct * (1 + 1e-9):
            out.add(i)
    return out


def _compare_rows(recs: list[dict], planners: list[str]) -> list[str]:
    by = {(r["problem"], r["seed"], r["planner"]): r for r in recs}
    lines = ["| planner | runs | success | median time to 1.05 c_ref | ratio to "
             f"{ANCHOR} (geo. mean) | median cost / c_ref | invalid paths |",
             "|---|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for p in planners:
        rs = [r for r in recs if r["planner"] == p]
        if not rs:
            continue
        anchor = [by.get((r["problem"], r["seed"], ANCHOR)) for r in rs]
        ratios = [r["time_to_target_s"] / a["time_to_target_s"]
                  for r, a in zip(rs, anchor, strict=True) if a is not None]  # fmt: skip
        lines.append(
            f"| {p} | {len(rs)} | {100 * sum(r['success'] for r in rs) / len(rs):.0f} % | "
            f"{1e3 * _median([r['time_to_target_s'] for r in rs]):.0f} ms | "
            f"{_geo(ratios):.3f} | {_median([r['cost_ratio'] for r in rs]):.3f} | "
            f"{sum(r['invalid'] is not None for r in rs)} |"
        )
    return lines


def _cost_at(rec: dict, t: float) -> float | None:
    """The best cost a run held ``t`` seconds in (its trace), ``None`` before its first."""
    best = None
    for tt, c in zip(rec.get("trace_time_s", []), rec.get("trace_cost", []), strict=True):
        if tt <= t:
            best = c
    return best


def _pct(xs, q):
    return float(np.percentile(xs, q)) if xs else math.nan


def _search_rows(recs: list[dict], planners: list[str], eps: float) -> list[str]:
    """Each search (Hybrid A*: first solution) beside the sampling planners."""
    searches = [p for p in planners if any(r["planner"] == p and r.get("search") for r in recs)]
    lines = []
    for h in searches:
        hs = {(r["problem"], r["seed"]): r for r in recs if r["planner"] == h}
        ratios = [r["cost_ratio"] for r in hs.values() if r["cost_ratio"] is not None]
        lines += [
            f"{h} (first solution) against the sampling planners on the same problems:", "",
            "| planner | runs | solved | within (1 + eps) c_ref | median time | p90 time | "
            "cost / c_ref: median | p10 | p25 | p75 | p90 | max |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
            f"| {h} | {len(hs)} | {100 * len(ratios) / len(hs):.0f} % | "
            f"{100 * sum(x <= 1 + eps + 1e-12 for x in ratios) / len(hs):.0f} % | "
            f"{1e3 * _median([r['time_s'] for r in hs.values()]):.0f} ms | "
            f"{1e3 * _pct([r['time_s'] for r in hs.values()], 90):.0f} ms | "
            f"{_median(ratios):.3f} | {_pct(ratios, 10):.3f} | {_pct(ratios, 25):.3f} | "
            f"{_pct(ratios, 75):.3f} | {_pct(ratios, 90):.3f} | "
            f"{max(ratios) if ratios else math.nan:.3f} |",
            "",
            f"| sampling planner | median time to (1 + eps) c_ref | solved by {h}'s time | "
            f"median cost / c_ref at {h}'s time (solved ones) | {h} cheaper or equal then |",
            "|---|---:|---:|---:|---:|",
        ]  # fmt: skip
        for p in planners:
            if p in searches:
                continue
            rs = [r for r in recs if r["planner"] == p and (r["problem"], r["seed"]) in hs]
            if not rs:
                continue
            at = []
            cheaper = 0
            for r in rs:
                hr = hs[(r["problem"], r["seed"])]
                c = _cost_at(r, hr["time_s"])
                at.append(None if c is None else c / r["c_ref"])
                hc = hr["cost"]
                cheaper += hc is not None and (c is None or hc <= c + 1e-9)
            solved_at = [x for x in at if x is not None]
            lines.append(
                f"| {p} | {1e3 * _median([r['time_to_target_s'] for r in rs]):.0f} ms | "
                f"{100 * len(solved_at) / len(rs):.0f} % | {_median(solved_at):.3f} | "
                f"{100 * cheaper / len(rs):.0f} % |"
            )
        lines.append("")
    return lines


def table(args) -> None:
    out = Path(args.out)
    recs, _ = _done(out / "records.jsonl")
    if not recs:
        print("no records yet")
        return
    planners = list(dict.fromkeys(r["planner"] for r in recs))
    scaling_run = "side" in recs[0]
    lines = []
    if not scaling_run:
        trivial = _trivial(args.set) if getattr(args, "set", None) else set()
        rest = f"without the {len(trivial)} whose direct curve is free"
        for subset, title in ((lambda r: True, "all problems"),
                              (lambda r: r["problem"] not in trivial, rest)):  # fmt: skip
            if title.startswith("without") and not trivial:
                continue
            lines += [f"{title}:", ""]
            lines += _compare_rows([r for r in recs if subset(r)], planners)
            lines.append("")
            eps = getattr(args, "epsilon", None)
            if eps is None:
                prov = out / "provenance.json"
                eps = json.loads(prov.read_text())["epsilon"] if prov.exists() else 0.05
            lines += _search_rows([r for r in recs if subset(r)], planners, eps)
        lines.append(f"C-space build (once per map, not in the times): median "
                     f"{1e3 * _median([r['cspace_build_s'] for r in recs]):.1f} ms")  # fmt: skip
    else:
        lines += ["| side | radius | planner | problems | solved | median first solution | "
                  "median cost at the limit | C-space build |",
                  "|---:|---:|---|---:|---:|---:|---:|---:|"]  # fmt: skip
        keys = sorted({(r["side"], r["radius"]) for r in recs})
        for side, rad in keys:
            for p in planners:
                rs = [r for r in recs if (r["side"], r["radius"], r["planner"]) == (side, rad, p)]
                if not rs:
                    continue
                lines.append(
                    f"| {side} | {rad:g} | {p} | {len(rs)} | {sum(r['solved'] for r in rs)} | "
                    f"{1e3 * _median([r['first_solution_s'] for r in rs]):.0f} ms | "
                    f"{_median([r['cost'] for r in rs]):.1f} | "
                    f"{1e3 * _median([r['cspace_build_s'] for r in rs]):.0f} ms |"
                )
    text = "\n".join(lines) + "\n"
    (out / "table.md").write_text(text)
    print(text)


def figure(args) -> None:
    """One problem of a set, each planner's tree, path and footprints after the same time."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from rpnn.geometry.steering import steering_path
    from rpnn.viz import render_problem

    row = read_car_set(args.set)[args.index]
    problem = row.problem(load_map(Path(args.set) / row.map))
    robot = problem.robot
    term = Termination(epsilon=None, max_samples=MAX_SAMPLES, time_limit_s=args.time_limit)
    fig = Figure(figsize=(4.2 * len(args.planners), 4.5), dpi=120)
    FigureCanvasAgg(fig)
    build_cspace(problem.map.occupancy, robot.footprint.kernel_params())
    for k, name in enumerate(args.planners):
        res = _planner(name).solve(problem, np.random.default_rng(args.seed), termination=term,
                                   record_tree=True)  # fmt: skip
        polys = []
        if res.solved:
            for a, b in zip(res.poses[:-1], res.poses[1:], strict=True):
                curve = steering_path(robot.steering, a, b, robot.turning_radius)
                polys += [robot.footprint.polygon(q) for q in curve.poses(3.0)[:-1]]
            polys.append(robot.footprint.polygon(res.poses[-1]))
        ax = fig.add_subplot(1, len(args.planners), k + 1)
        render_problem(ax, problem, path_xy=res.path_xy if res.solved else None,
                       tree=res.tree, footprints=polys, path_width=1.2, marker_size=5)  # fmt: skip
        cost = f"cost {res.cost / row.c_ref:.3f} c_ref" if res.solved else "no path"
        ax.set_title(f"{name}\n{args.time_limit:g} s: {res.vertices} vertices, {cost}",
                     fontsize=8)  # fmt: skip
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.9, wspace=0.04)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(args.out)


def cdf(args) -> None:
    """Each compared set: the share of problems solved by time t (a search: its first
    solution; a sampling planner: (1 + eps) c_ref), and a search's cost / c_ref."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    outs = [Path(o) for o in args.runs]
    fig = Figure(figsize=(8.5, 3.3 * len(outs)), dpi=120)
    FigureCanvasAgg(fig)
    for k, out in enumerate(outs):
        recs, _ = _done(out / "records.jsonl")
        planners = list(dict.fromkeys(r["planner"] for r in recs))
        ax_t = fig.add_subplot(len(outs), 2, 2 * k + 1)
        ax_c = fig.add_subplot(len(outs), 2, 2 * k + 2)
        for j, p in enumerate(planners):
            rs = [r for r in recs if r["planner"] == p]
            search = rs[0].get("search", False)
            ts = sorted(r["time_s"] if search and r["solved"] else r["time_to_target_s"]
                        for r in rs if (r["solved"] if search else r["success"]))  # fmt: skip
            ys = np.arange(1, len(ts) + 1) / len(rs)
            label = f"{p} (first solution)" if search else f"{p} (to 1.05 c_ref)"
            ax_t.step([1e-3 * 0] + [1e3 * t for t in ts], [0, *ys], where="post", label=label,
                      color=f"C{j}")  # fmt: skip
            if search:
                cs = sorted(r["cost_ratio"] for r in rs if r["cost_ratio"] is not None)
                ax_c.step(cs, np.arange(1, len(cs) + 1) / len(rs), where="post", color=f"C{j}",
                          label=p)  # fmt: skip
        ax_t.set_xscale("symlog", linthresh=1.0)
        ax_t.set_xlabel("time (ms)")
        ax_t.set_ylabel("share of problems")
        ax_t.set_title(out.name, fontsize=9)
        ax_t.legend(fontsize=6, loc="lower right")
        ax_c.axvline(1.05, color="0.6", lw=0.8, ls="--")
        ax_c.set_xlabel("cost / c_ref of the first solution")
        ax_c.set_ylabel("share of problems")
        ax_c.set_title(f"{out.name}: Hybrid A*'s cost", fontsize=9)
        ax_c.legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    fig.savefig(args.out)
    print(args.out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("cdf")
    c.add_argument("--out", required=True, help="the PNG")
    c.add_argument("runs", nargs="+", help="compare output folders")
    for name in ("compare", "scaling", "table", "figure"):
        p = sub.add_parser(name)
        p.add_argument("--out", required=True)
        if name == "figure":
            p.add_argument("--set", required=True)
            p.add_argument("--index", type=int, default=0)
        if name == "table":
            p.add_argument("--set", help="the compared set (to split off its trivial problems)")
        p.add_argument("--planners", type=lambda s: s.split(","), default=list(PLANNERS))
        p.add_argument("--time-limit", type=float, default=2.0)
        p.add_argument("--seed", type=int, default=0)
        if name == "compare":
            p.add_argument("--set", required=True)
            p.add_argument("--epsilon", type=float, default=0.05)
            p.add_argument("--seeds", type=int, default=1)
            p.add_argument("--max-problems", type=int)
        if name == "scaling":
            p.add_argument("--sides", type=lambda s: [int(v) for v in s.split(",")],
                           default=[256, 512, 1024])  # fmt: skip
            p.add_argument("--radii", type=lambda s: [float(v) for v in s.split(",")],
                           default=[7.0, 3.5, 14.0])  # fmt: skip
            p.add_argument("--problems", type=int, default=4)
            p.add_argument("--steering", default="reeds-shepp")
    args = ap.parse_args()
    run = {"compare": compare, "scaling": scaling, "table": table, "figure": figure, "cdf": cdf}
    run[args.cmd](args)


if __name__ == "__main__":
    main()

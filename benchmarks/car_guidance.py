"""Learned region guidance for cars against geometric guidance and Hybrid A* (issue #28).

``run``
    Every problem of the SE(2) test sets (``benchmarks/problems/car-{dubins,rs}-128``,
    ``c_ref`` known), every planner, ``--seeds`` seeds: each run stops at
    ``(1 + epsilon) c_ref`` or at ``--time-limit`` seconds. What counts is the time the
    caller waits for (``total_time_s``: planning, plus the network for synchronous guidance;
    asynchronous guidance plans while the network runs, so it is the run's wall clock). The
    records are :mod:`car_planners`'s (each path re-validated by the plain footprint
    checker, an invalid one counted) with ``wait_s`` and the neural fields added. The C-space
    lookup is built per map before the clock, as for every car planner there.
``regions``
    Region quality on the same sets, against each problem's ``c_ref`` path (the poses
    ``c-ref.jsonl`` stores) under the dataset's label rule (:func:`rpnn.data.car.car_region`,
    widened by 2 cells): the learned region (the model's ``p >= 0.5``) and the corridor
    (the oracle's point path widened as ``car-corridor-rrt-star`` does) side by side: Dice,
    IoU, recall, the share of the ``c_ref`` route covered and connectivity, per family group.
``table``
    From the records alone: per set and family group (the dataset's families: parking,
    city, floorplan, rooms; the held-out families: cave, forest), success within each
    budget (:data:`BUDGETS`), the median time to target with unsolved runs counted as
    infinite, its ratio to the best uniform sampler (``car-rrt-star``,
    ``car-informed-rrt-star``), and the median cost / ``c_ref`` each planner holds at each
    budget (runs that stopped at their target keep their last cost; ``-`` where under half
    hold a path). ``budget.png``: success against budget, one panel per set and group.

The car model comes from ``--checkpoint`` (a run directory or ``.safetensors``; default:
the bundled ``rpnn-car``). Examples::

    python benchmarks/car_guidance.py run --out reports/bench/car-guidance \\
        --checkpoint runs/rpnn-car --time-limit 1
    python benchmarks/car_guidance.py table --out reports/bench/car-guidance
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

sys.path.insert(0, str(Path(__file__).resolve().parent))
import car_planners as cp  # noqa: E402  (records, validation, resume)
from rpnn.evaluation.car_sets import read_car_set  # noqa: E402
from rpnn.fileio import atomic_write_text  # noqa: E402
from rpnn.maps.io import load_map  # noqa: E402
from rpnn.planners import make_planner, planner_entry  # noqa: E402
from rpnn.planning import Termination  # noqa: E402
from rpnn.planning.cspace import build_cspace, clear_cspace_cache  # noqa: E402
from rpnn.provenance import stamp  # noqa: E402
from rpnn.weights import resolve_checkpoint  # noqa: E402

SETS = ("benchmarks/problems/car-dubins-128", "benchmarks/problems/car-rs-128")
PLANNERS = ("car-rrt-star", "car-informed-rrt-star", "car-corridor-rrt-star",
            "car-rpnn-rrt-star", "car-rpnn-rrt-star:heading=uniform",
            "car-rpnn-informed-rrt-star", "hybrid-a-star", "ompl-car-bit-star")  # fmt: skip
UNIFORM = ("car-rrt-star", "car-informed-rrt-star")
#: Budgets of the table, seconds.
BUDGETS = (0.02, 0.05, 0.1, 0.2, 0.5, 1.0)
#: The families the car dataset trains on; the sets' other families are held out.
TRAINED = ("parking", "city", "floorplan", "rooms")
MAX_SAMPLES = 1_000_000


def _make(label: str, args):
    """A registry planner from ``NAME[:key=value,...]`` (e.g. ``...:heading=region``)."""
    name, settings = cp.parse_label(label)
    if planner_entry(name).model is not None and args.checkpoint:
        settings["checkpoint"] = args.checkpoint
    return make_planner(name, **settings)


def run(args) -> None:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "records.jsonl"
    _, done = cp._done(log)
    ckpt = resolve_checkpoint(args.checkpoint, "rpnn-car") if args.checkpoint else None
    if ckpt is not None and ckpt.is_dir():
        ckpt = ckpt / "best.safetensors"
    atomic_write_text(out / "provenance.json", json.dumps({
        **stamp(checkpoint=ckpt), "sets": args.sets, "planners": args.planners,
        "epsilon": args.epsilon, "time_limit_s": args.time_limit, "seeds": args.seeds,
        "checkpoint": args.checkpoint, "command": " ".join(sys.argv)}, indent=2))  # fmt: skip
    term = Termination(epsilon=args.epsilon, max_samples=MAX_SAMPLES,
                       time_limit_s=args.time_limit)  # fmt: skip
    planners = {name: _make(name, args) for name in args.planners}
    todo = []
    for set_dir in args.sets:
        rows = read_car_set(set_dir)[: args.max_problems]
        for i in range(len(rows)):
            for s in range(args.seeds):
                todo += [(set_dir, rows, i, p, s) for p in args.planners
                         if (f"{Path(set_dir).name}/{i}", p, s) not in done]  # fmt: skip
    for set_dir, rows, i, name, s in tqdm(todo, desc="car guidance runs", unit="run"):
        row = rows[i]
        problem = row.problem(load_map(Path(set_dir) / row.map))
        clear_cspace_cache()
        t0 = time.perf_counter()
        build_cspace(problem.map.occupancy, problem.robot.footprint.kernel_params())
        build = time.perf_counter() - t0
        seed = int(np.random.SeedSequence(args.seed, spawn_key=(i, s)).generate_state(1)[0])
        res = planners[name].solve(problem, np.random.default_rng(seed), c_star=row.c_ref,
                                   termination=term, seed=seed)  # fmt: skip
        rec = cp._record(res, problem, row.c_ref, args.time_limit,
                         problem=f"{Path(set_dir).name}/{i}", planner=name, seed=s,
                         set=Path(set_dir).name, family=row.family, c_ref=row.c_ref,
                         cspace_build_s=build)  # fmt: skip
        wait = float(res.total_time_s)
        rec.update(
            wait_s=wait, offset_s=float(res.start_offset_s),
            inference_time_s=res.inference_time_s, guidance=res.guidance,
            region_arrival_s=res.region_arrival_s,
            region_arrival_samples=res.region_arrival_samples,
            time_to_target_s=wait if res.success else math.inf,
        )  # fmt: skip
        cp._append(log, rec)
    table(args)


def _target_times(rs) -> list[float]:
    return [r["time_to_target_s"] if r["success"] and r["invalid"] is None else math.inf
            for r in rs]  # fmt: skip


def _median_inf(xs) -> float:
    return float(np.median(xs)) if xs else math.nan


def _cost_at(r, t: float):
    """Cost / c_ref held ``t`` s after the caller asked (traces shifted by the offset)."""
    if r["invalid"] is not None:
        return None
    best = None
    shift = r.get("offset_s", 0.0)
    for tt, c in zip(r["trace_time_s"], r["trace_cost"], strict=True):
        if tt + shift <= t:
            best = c
    return None if best is None else best / r["c_ref"]


def _fmt_ms(x: float) -> str:
    return "∞" if math.isinf(x) else f"{1e3 * x:.0f} ms"


def _group_rows(rs_all, planners) -> list[str]:
    lines = ["| planner | runs | " + " | ".join(f"≤ {1e3 * b:g} ms" for b in BUDGETS)
             + " | median time to target | ratio to best uniform |",
             "|---|---:|" + "---:|" * (len(BUDGETS) + 2)]  # fmt: skip
    med = {p: _median_inf(_target_times([r for r in rs_all if r["planner"] == p]))
           for p in planners}  # fmt: skip
    best_uniform = min((med[p] for p in UNIFORM if p in med), default=math.nan)
    for p in planners:
        rs = [r for r in rs_all if r["planner"] == p]
        if not rs:
            continue
        tt = _target_times(rs)
        share = [100 * sum(t <= b for t in tt) / len(tt) for b in BUDGETS]
        ratio = med[p] / best_uniform if math.isfinite(best_uniform) else math.nan
        lines.append(f"| {p} | {len(rs)} | " + " | ".join(f"{x:.0f} %" for x in share)
                     + f" | {_fmt_ms(med[p])} | {ratio:.2f} |")  # fmt: skip
    lines += ["", "Median cost / c_ref held at each budget (runs stop at their target; "
              "`-` where under half the runs hold a path):", "",
              "| planner | " + " | ".join(f"{1e3 * b:g} ms" for b in BUDGETS) + " |",
              "|---|" + "---:|" * len(BUDGETS)]  # fmt: skip
    for p in planners:
        rs = [r for r in rs_all if r["planner"] == p]
        if not rs:
            continue
        cells = []
        for b in BUDGETS:
            at = [_cost_at(r, b) for r in rs]
            held = sorted(x for x in at if x is not None)
            cells.append(f"{np.median([x if x is not None else math.inf for x in at]):.3f}"
                         if len(held) * 2 > len(rs) else "-")  # fmt: skip
        lines.append(f"| {p} | " + " | ".join(cells) + " |")
    return lines


def _groups():
    return (("dataset families (" + ", ".join(TRAINED) + ")", lambda r: r["family"] in TRAINED),
            ("held-out families (cave, forest)", lambda r: r["family"] not in TRAINED),
            ("all", lambda r: True))  # fmt: skip


def table(args) -> None:
    out = Path(args.out)
    recs, _ = cp._done(out / "records.jsonl")
    if not recs:
        print("no records yet")
        return
    planners = list(dict.fromkeys(r["planner"] for r in recs))
    lines = []
    for set_name in dict.fromkeys(r["set"] for r in recs):
        for title, keep in _groups():
            rs = [r for r in recs if r["set"] == set_name and keep(r)]
            n = len({r["problem"] for r in rs})
            lines += [f"### {set_name}: {title}, {n} problems", ""]
            lines += _group_rows(rs, planners) + [""]
    bad = sum(r["invalid"] is not None for r in recs)
    lines.append(f"Invalid paths: {bad} of {sum(r['solved'] for r in recs)} returned.")
    arrivals = [
        r["region_arrival_samples"]
        for r in recs
        if r.get("guidance") == "async" and r["region_arrival_samples"] is not None
    ]
    if arrivals:
        lines.append(
            f"Asynchronous guidance: the region arrived after {np.median(arrivals):.0f} samples "
            f"(median; p90 {np.percentile(arrivals, 90):.0f}, zero in "
            f"{sum(a == 0 for a in arrivals)} of {len(arrivals)} runs)."
        )
    text = "\n".join(lines) + "\n"
    atomic_write_text(out / "table.md", text)
    print(text)
    _figure(recs, planners, out / "budget.png")


def _figure(recs, planners, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sets = list(dict.fromkeys(r["set"] for r in recs))
    groups = _groups()[:2]
    fig, axes = plt.subplots(len(sets), len(groups), figsize=(5.2 * len(groups), 3.6 * len(sets)),
                             squeeze=False, sharey=True)  # fmt: skip
    grid = np.geomspace(0.005, max(BUDGETS), 80)
    for i, s in enumerate(sets):
        for j, (title, keep) in enumerate(groups):
            ax = axes[i][j]
            for p in planners:
                tt = _target_times([r for r in recs if r["set"] == s and keep(r)
                                    and r["planner"] == p])  # fmt: skip
                if tt:
                    ax.plot(grid * 1e3, [100 * np.mean([t <= b for t in tt]) for b in grid],
                            label=p, lw=1.6)  # fmt: skip
            ax.set_xscale("log")
            ax.set_title(f"{s}: {title.split(' (')[0]}", fontsize=9)
            ax.set_xlabel("budget (ms, what the caller waits)")
            ax.grid(alpha=0.3)
        axes[i][0].set_ylabel("solved to 1.05 c_ref (%)")
    axes[0][-1].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def regions(args) -> None:
    import car_label_reference as clr
    from rpnn.data.car import car_region
    from rpnn.inference import load_predictor
    from rpnn.maps.grid import PlanningProblem
    from rpnn.metrics import evaluate_sample, summarise
    from rpnn.oracle import region_mask, shortest_path
    from rpnn.planning.car import CorridorSampler

    predictor = load_predictor(args.checkpoint, "rpnn", backend="torch", precision="f32")
    per = {}
    for set_dir in map(Path, args.sets):
        refs = clr._c_ref_paths(set_dir)
        for row in tqdm(read_car_set(set_dir), desc=f"regions {set_dir.name}", unit="map"):
            problem = row.problem(load_map(set_dir / row.map))
            occ, robot = problem.map.occupancy, problem.robot
            poses = np.asarray(refs[row.map]["poses"], dtype=np.float64)
            label = car_region(robot, poses, occ, 2.0 * max(occ.shape) / 128)
            route = robot.curve_poses(poses, 0.25)[:, :2]
            learned = predictor.probabilities([problem])[0] >= 0.5
            point = PlanningProblem(problem.map, problem.start_xy, problem.goal_xy)
            width = CorridorSampler().for_robot(robot).width  # the planner's own rule
            corridor = region_mask(occ, shortest_path(point).path_xy, width)
            group = "dataset families" if row.family in TRAINED else "held-out families"
            for name, mask in (("learned", learned), ("corridor", corridor)):
                m = evaluate_sample(mask, label, occ, route, problem.start_xy, problem.goal_xy)
                per.setdefault((set_dir.name, group, name), []).append(m)
    lines = ["| set | families | region | maps | Dice | IoU | recall | c_ref route covered | "
             "connected |", "|---|---|---|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for (set_name, group, name), ms in sorted(per.items()):
        sm = summarise(ms)
        lines.append(
            f"| {set_name} | {group} | {name} | {sm['count']} | {sm['dice_mean']:.3f} | "
            f"{sm['iou']:.3f} | {sm['recall']:.3f} | {sm['path_coverage']:.3f} | "
            f"{sm['connectivity']:.2f} |"
        )
    text = "\n".join(lines) + "\n"
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "regions.md", text)
    print(text)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("run", "regions", "table"):
        p = sub.add_parser(name)
        p.add_argument("--out", default="reports/bench/car-guidance")
        if name == "regions":
            p.add_argument("--sets", nargs="+", default=list(SETS))
            p.add_argument("--checkpoint", required=True, help="car model")
        if name == "run":
            p.add_argument("--sets", nargs="+", default=list(SETS))
            p.add_argument("--planners", type=lambda s: s.split(","), default=list(PLANNERS))
            p.add_argument("--checkpoint", help="car model (run dir or .safetensors)")
            p.add_argument("--time-limit", type=float, default=1.0)
            p.add_argument("--epsilon", type=float, default=0.05)
            p.add_argument("--seeds", type=int, default=1)
            p.add_argument("--seed", type=int, default=0)
            p.add_argument("--max-problems", type=int)
    args = ap.parse_args(argv)
    {"run": run, "regions": regions, "table": table}[args.cmd](args)


if __name__ == "__main__":
    main()

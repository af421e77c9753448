"""Robust guidance (issue #11): the robust ``rpnn-rrt-star`` against the paper's planner
and uniform RRT*, in distribution, off distribution and with a deliberately wrong region.

    python benchmarks/robust_guidance.py make-offdist --out /work/data/offdist-s2 --seed 2
    python benchmarks/robust_guidance.py connectivity --data /work/data/cemp
    python benchmarks/robust_guidance.py plan --set cemp --data /work/data/cemp --problems 350
    python benchmarks/robust_guidance.py plan --set offdist --data /work/data/offdist-s2
    python benchmarks/robust_guidance.py plan --set wrong --data /work/data/cemp --problems 350
    python benchmarks/robust_guidance.py per-sample --data /work/data/cemp --problems 12

Sets
    ``cemp``: the first ``--problems`` problems of a CEMP split (the bundled models' test
    split by default), each family in turn. ``offdist``: maps the models never saw, made by
    ``make-offdist`` from what rpnn generates (no third-party maps): CEMP family maps
    rotated by 90 degrees or transposed, generated at 128 x 128 and upscaled x2 or at
    512 x 512 and downscaled x2 (a cell is occupied when any of its four is), random
    fields of rectangles and discs (no CEMP family), and mazes generated at 64 x 64 and
    upscaled x4; long start/goal pairs (at least 0.6 of the side apart). ``wrong``: CEMP
    problems with the ground-truth region mirrored left-right given to the neural
    planners as their region (a confident region that is wrong). ``detour``: CEMP
    problems given the region of the shortest path through a waypoint far from the
    optimal path (a confident region that joins start and goal the wrong way: no repair
    helps, only the adaptive share).
Measures
    success (cost <= 1.03 c* within 5 000 samples), median total time (inference + repair +
    planning), median vertices; every planner on the same problem and seed in turn.
    ``per-sample``: planning time per sample over a full 50 000-sample run (no early stop)
    with the wrong region. ``connectivity``: the share of predicted regions (bundled RPNN)
    that join start and goal, before and after the repair.

Results go to ``benchmarks/results/robust_guidance_<command>[_<set>].json`` (``--tag``
appends to the name); run timing commands under ``flock /work/notes/bench.lock``
(BENCHMARKS.md). ``plan`` and ``per-sample`` also run against an older checkout
(``PYTHONPATH=<old>/src``) for before/after figures.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy import ndimage
from tqdm import tqdm

from rpnn.data import CempDataset
from rpnn.evaluation.bench.harness import JobList, PlanJob, RunSettings, run_jobs
from rpnn.evaluation.records import RecordStore
from rpnn.executors import LocalExecutor
from rpnn.fileio import atomic_write_json
from rpnn.guided import Guidance
from rpnn.inference import load_predictor
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.families import CEMP_FAMILIES, generate_map, sample_problem
from rpnn.oracle import default_region_radius, region_mask, shortest_path
from rpnn.planners import make_planner, planner_entry
from rpnn.planning import PlannerSpec, Termination
from rpnn.provenance import stamp

RESULTS = Path("benchmarks/results")
PLANNERS = ("rrt-star", "informed-rrt-star", "rpnn-rrt-star-paper", "rpnn-rrt-star")
OFFDIST_KINDS = ("rot90", "transpose", "up128", "down512", "random-field", "maze-x4")


# --------------------------------------------------------------------- off-distribution


def _random_field(shape, rng) -> np.ndarray:
    """Rectangles and discs at a random density (15-35 %), any size from 2 to 30 cells."""
    h, w = shape
    occ = np.zeros(shape, dtype=bool)
    target = rng.uniform(0.15, 0.35)
    rr, cc = np.mgrid[:h, :w]
    while occ.mean() < target:
        size = int(rng.integers(2, 31))
        r, c = int(rng.integers(0, h)), int(rng.integers(0, w))
        if rng.random() < 0.5:
            occ[r : r + size, c : c + int(rng.integers(2, 31))] = True
        else:
            occ |= (rr - r) ** 2 + (cc - c) ** 2 <= (size / 2) ** 2
    return occ


def _offdist_map(kind: str, rng) -> np.ndarray:
    family = CEMP_FAMILIES[int(rng.integers(0, len(CEMP_FAMILIES)))]
    if kind == "rot90":
        return np.rot90(generate_map(family, (256, 256), rng).occupancy).copy()
    if kind == "transpose":
        return generate_map(family, (256, 256), rng).occupancy.T.copy()
    if kind == "up128":
        return np.kron(generate_map(family, (128, 128), rng).occupancy, np.ones((2, 2), bool))
    if kind == "down512":
        big = generate_map(family, (512, 512), rng).occupancy
        return big.reshape(256, 2, 256, 2).any(axis=(1, 3))
    if kind == "random-field":
        return _random_field((256, 256), rng)
    if kind == "maze-x4":
        return np.kron(generate_map("maze", (64, 64), rng).occupancy, np.ones((4, 4), bool))
    raise ValueError(kind)


def make_offdist(out: Path, seed: int, per_kind: int) -> None:
    """``per_kind`` problems of every kind into ``out/offdist.npz`` (with c* and region)."""
    rng = np.random.default_rng(seed)
    occ, start, goal, cost, region, kinds = [], [], [], [], [], []
    for kind in OFFDIST_KINDS:
        made = 0
        while made < per_kind:
            grid = GridMap(_offdist_map(kind, rng))
            try:
                p = sample_problem(grid, rng, min_distance_fraction=0.6, max_tries=400)
            except Exception:  # too fragmented for a long pair: draw another map
                continue
            best = shortest_path(p)
            occ.append(p.map.occupancy)
            start.append(p.start)
            goal.append(p.goal)
            cost.append(best.cost)
            region.append(
                region_mask(p.map.occupancy, best.path_xy, default_region_radius((256, 256)))
            )
            kinds.append(kind)
            made += 1
    out.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(
        out / "offdist.npz", occupancy=np.stack(occ), start=np.stack(start), goal=np.stack(goal),
        cost=np.array(cost), region=np.stack(region), kind=np.array(kinds), seed=seed,
    )  # fmt: skip
    print(f"{len(kinds)} problems -> {out / 'offdist.npz'}")


def detour_region(problem: PlanningProblem, region: np.ndarray, rng) -> np.ndarray:
    """The label region of the shortest path through a far waypoint (>= 1.2 c*), or, when
    no waypoint gives one, the region mirrored."""
    occ = problem.map.occupancy
    labels = problem.map.components()
    same = labels == labels[int(problem.start[1]), int(problem.start[0])]
    cells = np.argwhere(same & (ndimage.distance_transform_edt(~region) > 30))
    c_star = shortest_path(problem).cost
    for r, c in cells[rng.permutation(len(cells))[:20]]:
        w = (c + 0.5, r + 0.5)
        a = shortest_path(PlanningProblem(problem.map, tuple(problem.start), w))
        b = shortest_path(PlanningProblem(problem.map, w, tuple(problem.goal)))
        if a.cost + b.cost >= 1.2 * c_star:
            path = np.concatenate([a.path_xy, b.path_xy[1:]])
            return region_mask(occ, path, default_region_radius(occ.shape))
    return region[:, ::-1].copy()


# ------------------------------------------------------------------------------ problems


def _cemp(
    data: Path, split: str, count: int
) -> list[tuple[str, PlanningProblem, float, np.ndarray]]:
    """The first ``count`` problems of ``split``, families interleaved."""
    ds = CempDataset(data)
    by_family: dict[str, list[int]] = {}
    for i in ds.split_indices(split):
        by_family.setdefault(ds[int(i)].family, []).append(int(i))
    order = [i for group in zip(*by_family.values(), strict=False) for i in group][:count]
    out = []
    for i in order:
        s = ds[i]
        out.append((s.family, s.problem(), float(s.cost), s.region))
    return out


def _offdist(data: Path) -> list[tuple[str, PlanningProblem, float, np.ndarray]]:
    z = np.load(data / "offdist.npz")
    return [
        (str(k), PlanningProblem(GridMap(o), tuple(s), tuple(g)), float(c), r)
        for o, s, g, c, r, k in zip(
            z["occupancy"], z["start"], z["goal"], z["cost"], z["region"], z["kind"], strict=True
        )
    ]


# ------------------------------------------------------------------------------- planning


#: The region model of the neural planners (``--checkpoint``; ``None`` = the library default).
CHECKPOINT: str | None = None


def _predictor():
    """The region model of every command (loaded once: the process-wide cache), stamped
    into each result's ``provenance`` (the ``wrong`` and ``detour`` sets and
    ``per-sample`` give the neural planners a region instead: it does not run there)."""
    return load_predictor(CHECKPOINT, "rpnn")


def _planners(names, region=None) -> dict:
    guidance = Guidance(predictor=_predictor())
    spec = PlannerSpec(region=region)
    return {n: make_planner(n, spec, guidance if _neural(n) else None) for n in names}


def _neural(name: str) -> bool:
    return planner_entry(name).needs_model


def _given(which: str, problem, region, index: int):
    """The region given to the neural planners of set ``which`` (``None``: predicted)."""
    if which == "wrong":  # the true region mirrored
        return region[:, ::-1].copy()
    if which == "detour":
        return detour_region(problem, region, np.random.default_rng(index))
    return None


def plan(problems, names, seeds: int, term: Termination, which: str) -> list[dict]:
    """Every planner on every problem and seed in turn, through the library's evaluation
    harness (run ``seed`` draws from ``default_rng(seed)``; the neural planners of the
    ``wrong`` and ``detour`` sets are given their region as a per-run setting)."""
    given = which in ("wrong", "detour")
    jobs, warm = [], []
    for index, (kind, problem, _, region) in enumerate(problems):
        region_of = {"region": _given(which, problem, region, index)} if given else {}
        own = {n: region_of if _neural(n) else {} for n in names}
        if index == 0:  # compile and start torch outside the measurements
            warm = [PlanJob({"planner": n, "seed": 0}, 0, own[n]) for n in names]
        jobs += [
            PlanJob({"kind": kind, "index": index, "seed": seed, "planner": n}, index, own[n])
            for seed in range(seeds)
            for n in names
        ]
    oracles = [{"c_star": c_star, "path": None, "region": region}
               for _, _, c_star, region in problems]  # fmt: skip
    job_list = JobList([p for _, p, _, _ in problems], jobs, oracles, warm)
    models = (("rpnn", CHECKPOINT),) if CHECKPOINT else ()
    settings = RunSettings(term, checkpoints=models, anytime_record=False,
                           extras=("region_connected",))  # fmt: skip
    _predictor()  # the model every neural planner predicts with, loaded once
    with tempfile.TemporaryDirectory() as tmp:
        store = RecordStore(Path(tmp) / "records.jsonl", ("kind", "index", "seed", "planner"))
        run_jobs(LocalExecutor(), job_list, store, settings, desc="runs")
        return store.records


def summarise(records: list[dict], names) -> list[dict]:
    rows = []
    for kind in [None, *sorted({r["kind"] for r in records})]:
        for name in names:
            sel = [r for r in records if r["planner"] == name and kind in (None, r["kind"])]
            if not sel:
                continue
            rows.append({
                "kind": kind or "all", "planner": name, "runs": len(sel),
                "success": float(np.mean([r["success"] for r in sel])),
                "median_total_ms": 1e3 * float(np.median([r["total_time_s"] for r in sel])),
                "median_plan_ms": 1e3 * float(np.median([r["plan_time_s"] for r in sel])),
                "median_vertices": float(np.median([r["vertices"] for r in sel])),
            })  # fmt: skip
    return rows


def _print_table(rows) -> None:
    print("| set | planner | runs | success | median total ms | median plan ms | median vertices |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for r in rows:
        print(
            f"| {r['kind']} | {r['planner']} | {r['runs']} | {100 * r['success']:.1f} % "
            f"| {r['median_total_ms']:.1f} | {r['median_plan_ms']:.1f} | "
            f"{r['median_vertices']:.0f} |"
        )


def per_sample(problems, names, samples: int) -> list[dict]:
    """Planning time per sample over a whole ``samples`` budget, wrong region."""
    term = Termination(max_samples=samples)
    out = []
    for kind, problem, _, region in tqdm(problems, unit="problem"):
        wrong = region[:, ::-1].copy()
        planners = {**_planners([n for n in names if not _neural(n)]),
                    **_planners([n for n in names if _neural(n)], wrong)}  # fmt: skip
        for name in names:
            planners[name].solve(
                problem, np.random.default_rng(0), termination=Termination(max_samples=200)
            )
            t0 = time.perf_counter()
            res = planners[name].solve(problem, np.random.default_rng(0), termination=term)
            wall = time.perf_counter() - t0
            out.append({"kind": kind, "planner": name, "samples": res.samples,
                        "plan_time_s": res.time_s, "wall_s": wall,
                        "us_per_sample": 1e6 * res.time_s / res.samples})  # fmt: skip
    return out


def connectivity(data: Path, split: str, limit: int | None) -> dict:
    """Share of predicted regions (threshold 0.5) joining start and goal, before/after."""
    from rpnn.metrics import connectivity
    from rpnn.planning.repair import RegionRepair

    ds = CempDataset(data)
    predictor = _predictor()
    repair = RegionRepair()
    idx = [int(i) for i in ds.split_indices(split)][:limit]
    before, after, seconds = [], [], []
    for i in tqdm(idx, unit="map"):
        s = ds[i]
        p = s.problem()
        prob = predictor.probabilities([p])[0]
        t0 = time.perf_counter()
        fixed = repair.apply(prob, p)
        seconds.append(time.perf_counter() - t0)
        before.append(fixed.connected_before)
        after.append(connectivity(fixed.mask, s.occupancy, p.start, p.goal))
    repaired = [t for t, ok in zip(seconds, before, strict=True) if not ok]
    return {
        "split": split, "maps": len(idx), "connected_before": float(np.mean(before)),
        "connected_after": float(np.mean(after)),
        "median_repair_ms": 1e3 * float(np.median(seconds)),
        "median_repair_ms_when_repaired": 1e3 * float(np.median(repaired or [0.0])),
    }  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    mk = sub.add_parser("make-offdist")
    mk.add_argument("--out", type=Path, required=True)
    mk.add_argument("--seed", type=int, default=2)
    mk.add_argument("--per-kind", type=int, default=16)
    for name in ("plan", "per-sample", "connectivity"):
        p = sub.add_parser(name)
        p.add_argument("--data", type=Path, required=True)
        p.add_argument("--split", default="test")
        p.add_argument("--problems", type=int, default=None)
        p.add_argument("--planners", default=",".join(PLANNERS))
        p.add_argument("--tag", default="", help="suffix of the result file name")
        p.add_argument("--checkpoint", help="region model (default: the library's)")
        if name == "plan":
            p.add_argument("--set", choices=("cemp", "offdist", "wrong", "detour"), required=True)
            p.add_argument("--seeds", type=int, default=3)
            p.add_argument("--max-samples", type=int, default=5000)
        if name == "per-sample":
            p.add_argument("--max-samples", type=int, default=50000)
    args = ap.parse_args()
    global CHECKPOINT
    CHECKPOINT = getattr(args, "checkpoint", None)
    RESULTS.mkdir(parents=True, exist_ok=True)
    if args.command == "make-offdist":
        make_offdist(args.out, args.seed, args.per_kind)
        return
    if args.command == "connectivity":
        out = {"provenance": stamp(_predictor()),
               **connectivity(args.data, args.split, args.problems)}  # fmt: skip
        atomic_write_json(RESULTS / "robust_guidance_connectivity.json", out, indent=1)
        print(json.dumps(out, indent=1))
        return
    names = args.planners.split(",")
    if args.command == "per-sample":
        problems = _cemp(args.data, args.split, args.problems or 12)
        recs = per_sample(problems, names, args.max_samples)
        rows = [{"planner": n, "runs": len([r for r in recs if r["planner"] == n]),
                 "median_us_per_sample": float(np.median(
                     [r["us_per_sample"] for r in recs if r["planner"] == n]))}
                for n in names]  # fmt: skip
        out = {"provenance": stamp(_predictor()), "max_samples": args.max_samples,
               "rows": rows, "records": recs}  # fmt: skip
        atomic_write_json(RESULTS / f"robust_guidance_per_sample{args.tag}.json", out, indent=None)
        for r in rows:
            print(f"| {r['planner']} | {r['runs']} | {r['median_us_per_sample']:.1f} |")
        return
    if args.set == "offdist":
        problems = _offdist(args.data)[: args.problems]
    else:
        problems = _cemp(args.data, args.split, args.problems or 350)
    term = Termination(max_samples=args.max_samples)
    recs = plan(problems, names, args.seeds, term, args.set)
    rows = summarise(recs, names)
    out = {"provenance": stamp(_predictor()), "set": args.set, "data": str(args.data),
           "split": args.split, "checkpoint": CHECKPOINT,
           "problems": len(problems), "seeds": args.seeds, "rows": rows,
           "records": recs}  # fmt: skip
    atomic_write_json(RESULTS / f"robust_guidance_plan_{args.set}{args.tag}.json", out, indent=None)
    _print_table(rows)


if __name__ == "__main__":
    main()

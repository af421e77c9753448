"""The fair OMPL anchor (issue #27 item 6): OMPL's C++ RRT* and BIT* beside our car planners.

OMPL's own C++ planners (Debian's ``libompl-dev``; ``benchmarks/ompl_cpp/car_anchor.cpp``)
in its ``DubinsStateSpace`` / ``ReedsSheppStateSpace`` with a compiled grid validity
checker that is our footprint rule bit for bit, motions checked by OMPL's own validators at
our spacing (``tests/test_ompl_cpp_anchor.py``), the Python rows' parameters (range, goal
radius and goal region, goal bias 0, rewire factor, k-nearest for RRT*, the r-disc rule and
100 samples per batch for BIT*) and termination (the run stops at ``1.05 c_ref``, the
objective's cost threshold, or at the time limit). No Python runs while OMPL plans.

``build [--install]``
    Compile the binary (``benchmarks/ompl_cpp/build/``). Without ``libompl-dev``, ``g++``
    or ``pkg-config`` it prints the apt-get command and exits 2; ``--install`` runs it (root).
``compare``
    One interleaved run on an SE(2) set: per problem and seed, OMPL C++ RRT*, OMPL C++
    BIT*, then part 1's OMPL-from-Python rows (``ompl-car-rrt-star``, ``ompl-car-bit-star``:
    the wheel, a numpy checker called back) and ``car-rrt-star``, ``car-informed-rrt-star``,
    ``car-corridor-rrt-star``, all through ``benchmarks/car_planners.py``'s own run and
    record functions (the C-space lookup built before the clock, every path re-validated
    by the plain checker: the C++ paths too). Seeds: ``car_planners.py compare``'s, and
    OMPL's seed drawn from them as the Python OMPL rows draw it. Writes ``records.jsonl``,
    ``records.csv``, ``table.md`` and ``summary.md``.
``checks``
    Time per collision check of the C++ checker, our exact kernel and our C-space lookup,
    on the same random poses over a set's maps (``checks.json``).
``table``
    Redraw ``table.md`` and ``summary.md`` from the records.
``figure``
    The share of problems at ``1.05 c_ref`` against time, per planner, one panel per run.

Examples::

    python benchmarks/ompl_cpp_anchor.py build
    /work/quiet_bench.sh .venv/bin/python benchmarks/ompl_cpp_anchor.py compare \\
        --set benchmarks/problems/car-dubins-128 --out reports/bench/car-ompl-cpp-dubins-128
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numba import njit

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "ompl_cpp"))
sys.path.insert(0, str(HERE))
import cpp_anchor  # noqa: E402

import car_planners as cp  # noqa: E402
from rpnn.evaluation.car_sets import read_car_set  # noqa: E402
from rpnn.geometry.footprint import pose_is_free_exact  # noqa: E402
from rpnn.maps.io import load_map  # noqa: E402
from rpnn.planning import PlannerSpec, Termination  # noqa: E402
from rpnn.planning.cspace import build_cspace, clear_cspace_cache  # noqa: E402
from rpnn.planning.cspace import pose_is_free as cspace_pose_is_free  # noqa: E402
from rpnn.planning.ompl.adapter import ompl_rewire_factor, ompl_seed, samples_per_batch  # noqa: E402
from rpnn.provenance import stamp  # noqa: E402

ANCHOR = "ompl-cpp-rrt-star"
OURS = ("car-rrt-star", "car-informed-rrt-star", "car-corridor-rrt-star")
#: Part 1's rows: OMPL from Python (the wheel), a numpy validity checker called back.
PYTHON_OMPL = ("ompl-car-rrt-star", "ompl-car-bit-star")
PLANNERS = (*cpp_anchor.PLANNERS, *PYTHON_OMPL, *OURS)


@dataclass(frozen=True)
class CppResult:
    """A C++ run as ``car_planners._record`` reads a result (the fields it uses; ``extras``
    empty: the binary's own fields are added to the record beside)."""

    solved: bool
    success: bool
    cost: float
    poses: np.ndarray
    time_s: float
    first_solution_time_s: float | None
    samples: int
    vertices: int
    trace_time_s: tuple[float, ...] = ()
    trace_cost: tuple[float, ...] = ()
    extras: dict = field(default_factory=dict)


def _require_binary(install: bool = False) -> Path:
    missing = cpp_anchor.missing_prerequisites()
    if missing and install:
        if os.geteuid() != 0:
            sys.exit(f"--install needs root; run as root: {cpp_anchor.INSTALL_COMMAND}")
        subprocess.run(["sh", "-c", cpp_anchor.INSTALL_COMMAND], check=True)
        missing = cpp_anchor.missing_prerequisites()
    if missing:
        how = f"install with (as root): {cpp_anchor.INSTALL_COMMAND}  (or rerun with --install)"
        print(f"missing: {', '.join(missing)}; {how}", file=sys.stderr)
        sys.exit(2)
    return cpp_anchor.build()


def _cpp_run(binary, occ_file, problem, name, seed, term, c_ref, rewire_k, rewire_bit):
    """One C++ run, seeded as the Python OMPL rows are (one integer from the run's rng)."""
    cfg = PlannerSpec().rrt
    target = term.target(c_ref)
    rec = cpp_anchor.plan(
        binary, occ_file, problem, name, ompl_seed(np.random.default_rng(seed)),
        time_limit=term.time_limit_s, target=target, step=cfg.step,
        goal_radius=cfg.goal_radius, rewire=rewire_bit if "bit" in name else rewire_k,
        batch=samples_per_batch(term), max_iterations=term.max_samples,
    )  # fmt: skip
    res = CppResult(
        solved=rec["solved"],
        success=Termination.reached(rec["cost"], target),
        cost=rec["cost"],
        poses=np.asarray(rec["poses"], dtype=np.float64).reshape(-1, 3),
        time_s=rec["time_s"],
        first_solution_time_s=rec["first_solution_s"],
        samples=rec["samples"],
        vertices=rec["vertices"],
        trace_time_s=tuple(t for t, _ in rec["trace"]),
        trace_cost=tuple(c for _, c in rec["trace"]),
    )
    keys = ("crashed", "crash_message", "state_checks", "motion_checks", "distance_calls",
            "ompl_seed", "ompl_version", "nn_structure", "first_solution_samples",
            "longest_valid_segment", "rewire_factor")  # fmt: skip
    extra = {k: rec.get(k) for k in keys}
    return res, extra


def compare(args) -> None:
    binary = _require_binary()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = read_car_set(args.set)[: args.max_problems]
    log = out / "records.jsonl"
    _, done = cp._done(log)
    (out / "provenance.json").write_text(json.dumps({
        **stamp(), "set": str(args.set), "planners": args.planners, "epsilon": args.epsilon,
        "time_limit_s": args.time_limit, "seeds": args.seeds, "seed": args.seed,
        "ompl_cpp_version": cpp_anchor.ompl_version(), "ompl_python_version": _wheel_version(),
        "command": " ".join(sys.argv), "quiet_bench": _under_quiet_bench()}, indent=2))  # fmt: skip
    term = Termination(epsilon=args.epsilon, max_samples=cp.MAX_SAMPLES,
                       time_limit_s=args.time_limit)  # fmt: skip
    todo = [(i, s, p) for i in range(len(rows)) for s in range(args.seeds) for p in args.planners]
    todo = [t for t in todo if (t[0], t[2], t[1]) not in done]
    rewire_k = PlannerSpec().rrt.rewire_factor  # OMPL's k-nearest RRT*: the same k as ours
    with tempfile.TemporaryDirectory() as tmp:
        occ_files: dict[int, Path] = {}
        for n, (i, s, name) in enumerate(todo):
            row = rows[i]
            problem = row.problem(load_map(Path(args.set) / row.map))
            occ = problem.map.occupancy
            seed = int(np.random.SeedSequence(args.seed, spawn_key=(i, s)).generate_state(1)[0])
            head = dict(problem=i, planner=name, seed=s, family=row.family, c_ref=row.c_ref)
            if name in cpp_anchor.PLANNERS:
                if i not in occ_files:
                    occ_files[i] = cpp_anchor.write_occ(Path(tmp) / f"{i:04d}.occ", occ)
                free = float((~occ).sum()) / occ.size
                rewire_bit = ompl_rewire_factor(rewire_k, free, 3)
                res, extra = _cpp_run(binary, occ_files[i], problem, name, seed, term,
                                      row.c_ref, rewire_k, rewire_bit)  # fmt: skip
                rec = {**cp._record(res, problem, row.c_ref, args.time_limit, **head), **extra}
            else:
                # as car_planners.compare: the C-space lookup is built before the clock
                clear_cspace_cache()
                t0 = time.perf_counter()
                build_cspace(occ, problem.robot.footprint.kernel_params())
                build = time.perf_counter() - t0
                res = cp._run(name, problem, seed, term, row.c_ref)
                rec = cp._record(res, problem, row.c_ref, args.time_limit, **head,
                                 cspace_build_s=build)  # fmt: skip
            cp._append(log, rec)
            bad = f" INVALID {rec['invalid']}" if rec["invalid"] else ""
            print(f"[{n + 1}/{len(todo)}] problem {i} seed {s} {name}: "
                  f"{'ok' if rec['success'] else '--'} {rec['time_to_target_s']:.3f} s{bad}",
                  flush=True)  # fmt: skip
    table(args)


def _under_quiet_bench() -> bool:
    """Whether an ancestor process is ``/work/quiet_bench.sh`` (training paused, timing lock)."""
    pid = os.getppid()
    while pid > 1:
        try:
            proc = Path(f"/proc/{pid}")
            if b"quiet_bench" in (proc / "cmdline").read_bytes():
                return True
            pid = int((proc / "stat").read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            return False
    return False


def _wheel_version() -> str | None:
    import importlib.metadata

    try:
        return importlib.metadata.version("ompl")
    except importlib.metadata.PackageNotFoundError:
        return None


# ------------------------------------------------------------------ collision check timing


@njit(cache=True, nogil=True)
def _time_exact(occ, fp, poses, repeat):
    n = 0
    for _ in range(repeat):
        for i in range(poses.shape[0]):
            n += pose_is_free_exact(occ, fp, poses[i, 0], poses[i, 1], poses[i, 2])
    return n


@njit(cache=True, nogil=True)
def _time_cspace(occ, fp, state, poses, repeat):
    n = 0
    for _ in range(repeat):
        for i in range(poses.shape[0]):
            n += cspace_pose_is_free(occ, fp, state, poses[i, 0], poses[i, 1], poses[i, 2])
    return n


def checks(args) -> dict:
    """ns per check of the three checkers on the same poses; every verdict compared."""
    binary = _require_binary()
    rows = read_car_set(args.set)[: args.maps]
    rng = np.random.default_rng(args.seed)
    totals = {"cpp_exact": 0.0, "numba_exact": 0.0, "numba_cspace": 0.0}
    count = free = disagree = 0
    with tempfile.TemporaryDirectory() as tmp:
        for i, row in enumerate(rows):
            problem = row.problem(load_map(Path(args.set) / row.map))
            occ = problem.map.occupancy
            fp = problem.robot.footprint.kernel_params()
            h, w = occ.shape
            poses = np.column_stack([rng.uniform(0, w, args.poses), rng.uniform(0, h, args.poses),
                                     rng.uniform(-np.pi, np.pi, args.poses)])  # fmt: skip
            occ_file = cpp_anchor.write_occ(Path(tmp) / f"{i}.occ", occ)
            got, ns_cpp = cpp_anchor.check_poses(binary, occ_file, fp, poses, repeat=args.repeat)
            state = build_cspace(occ, fp).state
            want = np.array([pose_is_free_exact(occ, fp, *p) for p in poses])
            disagree += int((got != want).sum())
            _time_exact(occ, fp, poses[:10], 1)  # compiled before the clock
            _time_cspace(occ, fp, state, poses[:10], 1)
            t0 = time.perf_counter()
            _time_exact(occ, fp, poses, args.repeat)
            t1 = time.perf_counter()
            _time_cspace(occ, fp, state, poses, args.repeat)
            t2 = time.perf_counter()
            n = len(poses) * args.repeat
            totals["cpp_exact"] += ns_cpp * n
            totals["numba_exact"] += (t1 - t0) * 1e9
            totals["numba_cspace"] += (t2 - t1) * 1e9
            count += n
            free += int(want.sum())
    result = {k: v / count for k, v in totals.items()}
    result.update(poses=count // args.repeat, repeat=args.repeat, maps=len(rows),
                  free_share=free / (count // args.repeat), disagreements=disagree,
                  set=str(args.set), cpu=stamp()["cpu"])  # fmt: skip
    if args.out:
        Path(args.out).mkdir(parents=True, exist_ok=True)
        (Path(args.out) / "checks.json").write_text(json.dumps(result, indent=2))
    print(json.dumps(result, indent=2))
    return result


# ------------------------------------------------------------------ tables and figures


def _rows(recs: list[dict], planners: list[str]) -> list[str]:
    by = {(r["problem"], r["seed"], r["planner"]): r for r in recs}
    lines = [
        "| planner | runs | success | median time to 1.05 c_ref | ratio of medians to "
        f"{ANCHOR} | geo. mean of per-run ratios | median first solution | median cost / "
        "c_ref | samples/s | invalid paths |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    anchor_median = cp._median([r["time_to_target_s"] for r in recs if r["planner"] == ANCHOR])
    for p in planners:
        rs = [r for r in recs if r["planner"] == p]
        if not rs:
            continue
        anchor = [by.get((r["problem"], r["seed"], ANCHOR)) for r in rs]
        ratios = [r["time_to_target_s"] / a["time_to_target_s"]
                  for r, a in zip(rs, anchor, strict=True) if a is not None]  # fmt: skip
        med = cp._median([r["time_to_target_s"] for r in rs])
        first = cp._median([r["first_solution_s"] for r in rs])
        lines.append(
            f"| {p} | {len(rs)} | {100 * sum(r['success'] for r in rs) / len(rs):.0f} % | "
            f"{1e3 * med:.0f} ms | {med / anchor_median:.3f} | {cp._geo(ratios):.3f} | "
            f"{1e3 * first:.0f} ms | {cp._median([r['cost_ratio'] for r in rs]):.3f} | "
            f"{cp._median([r['samples'] / r['time_s'] for r in rs if r['time_s']]):.0f} | "
            f"{sum(r['invalid'] is not None for r in rs)} |"
        )
    return lines


def _python_rows(recs: list[dict], run: Path) -> list[str]:
    """Part 1's OMPL-from-Python rows (another run: same problems and seeds, another time)
    beside this run's C++ rows, paired by problem and seed."""
    py, _ = cp._done(run / "records.jsonl")
    date = json.loads((run / "provenance.json").read_text()).get("date")
    by = {(r["problem"], r["seed"], r["planner"]): r for r in py}
    lines = [
        f"Beside part 1's OMPL from Python (wheel 2.0.1, numpy checker; `{run}`, run {date}, "
        "not side by side: same problems and seeds):",
        "",
        "| this run | part 1's run | pairs | success here / there | median time here / there "
        "| geo. mean of per-pair ratios |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for here, there in (("ompl-cpp-rrt-star", "ompl-car-rrt-star"),
                        ("ompl-cpp-bit-star", "ompl-car-bit-star"),
                        ("car-rrt-star", "car-rrt-star")):  # fmt: skip
        pairs = [(r, by[(r["problem"], r["seed"], there)]) for r in recs
                 if r["planner"] == here and (r["problem"], r["seed"], there) in by]  # fmt: skip
        if not pairs:
            continue
        a = [r["time_to_target_s"] for r, _ in pairs]
        b = [q["time_to_target_s"] for _, q in pairs]
        sa = 100 * sum(r["success"] for r, _ in pairs) / len(pairs)
        sb = 100 * sum(q["success"] for _, q in pairs) / len(pairs)
        ratio = cp._geo([x / y for x, y in zip(a, b, strict=True)])
        ma, mb = 1e3 * cp._median(a), 1e3 * cp._median(b)
        lines.append(f"| {here} | {there} | {len(pairs)} | {sa:.0f} % / {sb:.0f} % | "
                     f"{ma:.0f} / {mb:.0f} ms | {ratio:.3f} |")  # fmt: skip
    return lines


SETUP = [
    "The anchor (`benchmarks/ompl_cpp/car_anchor.cpp`, one process per run):",
    "",
    "- OMPL's own `og::RRTstar` and `og::BITstar` in `ob::DubinsStateSpace(R)` / "
    "`ob::ReedsSheppStateSpace(R)`, bounds `[0, W] x [0, H]`, OMPL's own "
    "`DubinsMotionValidator` / `ReedsSheppMotionValidator`.",
    "- The validity checker is rpnn's footprint rule compiled in C++ (bit-exact with "
    "`geometry.footprint` on 15 840 poses, near-contact ones included: "
    "`tests/test_ompl_cpp_anchor.py`).",
    "- Motions are checked at `ceil(d / check_step)` states, as our kernel does. OMPL "
    "1.5.2's SE(2) `validSegmentCount` is the maximum of a chord count and a heading count "
    "(456 states against 117 on a 35-cell U-turn), so the space counts by arc length "
    "instead (`StateSpace::validSegmentCount`); the 2.0.1 wheel already does.",
    "- Parameters as the Python rows: range 20 and goal radius 20 (arc length), goal bias 0. "
    "RRT*: k-nearest with rewire factor 1.5, and a goal region that needs a free curve to "
    "the goal pose. BIT*: r-disc with `ompl_rewire_factor(1.5, free share, 3)`, 100 samples "
    "per batch, and the exact goal state.",
    "- The objective's cost threshold is 1.05 c_ref (RRT*: minus the goal radius, since the "
    "curve to the goal is extra); a tracker stops at the target, or at the limit once one "
    "iteration is in.",
    "- `ompl::RNG::setSeed` takes effect only before OMPL's first generator exists (1.5.2 "
    "says 'Random number generation already started' otherwise), so each run is a fresh "
    "process seeded first thing, with the seed the Python rows draw.",
]


def _lscpu() -> tuple[str, str]:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    except OSError:
        return "unknown", "unknown"
    fields = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
    return fields.get("Model name", "unknown").strip(), fields.get("Flags", "").strip()


def table(args) -> None:
    out = Path(args.out)
    recs, _ = cp._done(out / "records.jsonl")
    if not recs:
        print("no records yet")
        return
    prov = json.loads((out / "provenance.json").read_text())
    limit = prov["time_limit_s"]
    planners = [p for p in PLANNERS if any(r["planner"] == p for r in recs)]
    trivial = cp._trivial(prov["set"]) & {r["problem"] for r in recs}
    lines = ["All problems:", "", *_rows(recs, planners), ""]
    if trivial:
        rest = [r for r in recs if r["problem"] not in trivial]
        lines += [f"Without the {len(trivial)} problems whose direct curve is free:", "",
                  *_rows(rest, planners), ""]  # fmt: skip
    cpp = [r for r in recs if r["planner"] in cpp_anchor.PLANNERS]
    for p in cpp_anchor.PLANNERS:
        rs = [r for r in cpp if r["planner"] == p]
        if rs:
            per_s = [r["samples"] / r["time_s"] for r in rs if r["time_s"] > 0]
            lines.append(
                f"- {p}: median {cp._median(per_s):.0f} samples/s, "
                f"{cp._median([r['distance_calls'] / max(r['samples'], 1) for r in rs]):.0f} "
                "steering distances and "
                f"{cp._median([r['state_checks'] / max(r['samples'], 1) for r in rs]):.0f} "
                f"state checks per sample (medians); nearest neighbours: {rs[0]['nn_structure']}"
            )
    crashed = [r for r in cpp if r.get("crashed")]
    if crashed:
        kinds = {p: sum(r["planner"] == p for r in crashed) for p in cpp_anchor.PLANNERS}
        probs = {r["problem"] for r in crashed}
        lines += ["", "Runs ended by an assertion inside Debian's libompl (1.5.2 built with "
                  f"its assertions on): {', '.join(f'{p} {n}' for p, n in kinds.items())} "
                  f"(`{crashed[0]['crash_message'].split('Assertion')[0].strip()}` ...). Each "
                  "counts as not reaching the target (its best path so far is kept). Without "
                  f"the {len(probs)} problems where one happened:", "",
                  *_rows([r for r in recs if r["problem"] not in probs], planners),
                  ]  # fmt: skip
    if getattr(args, "python_run", None):
        lines += ["", *_python_rows(recs, Path(args.python_run))]
    lines.append("")
    text = "\n".join(lines) + "\n"
    (out / "table.md").write_text(text)
    with (out / "records.csv").open("w", newline="") as fh:
        keys = list(dict.fromkeys(k for r in recs for k in r))
        writer = csv.DictWriter(fh, fieldnames=keys, lineterminator="\n")
        writer.writeheader()
        writer.writerows(recs)
    model, flags = _lscpu()
    checks_file = out / "checks.json"
    check_lines = []
    if checks_file.exists():
        c = json.loads(checks_file.read_text())
        check_lines = [
            "## Time per collision check",
            "",
            f"{c['poses']} uniform random poses (free share {100 * c['free_share']:.0f} %) on "
            f"the first {c['maps']} maps of the set, {c['repeat']} passes, "
            f"{c['disagreements']} disagreements between the C++ and the numba exact checks:",
            "",
            "| checker | ns per check |",
            "|---|---:|",
            f"| C++ exact (OMPL anchor's validity checker) | {c['cpp_exact']:.1f} |",
            f"| numba exact (`geometry.footprint.pose_is_free_exact`) | {c['numba_exact']:.1f} |",
            f"| numba C-space lookup (`planning.cspace.pose_is_free`, our planners) | "
            f"{c['numba_cspace']:.1f} |",
            "",
            "Uniform random poses read the lookup's table (64 headings x H x W bytes) at "
            "random; along a curve its reads are local.",
            "",
        ]  # fmt: skip
    anchor_runs = [r for r in recs if r["planner"] == ANCHOR]
    censored = ""
    if anchor_runs and 2 * sum(r["success"] for r in anchor_runs) < len(anchor_runs):
        censored = (f" {ANCHOR} reaches the target in fewer than half its runs, so its "
                    f"median is the {limit:g} s limit and every ratio to it is an upper "
                    "bound of the uncensored one.")  # fmt: skip
    summary = [
        f"# OMPL C++ anchor on `{prov['set']}`",
        "",
        f"Date: {prov['date']}. Commit {prov.get('commit')} (dirty: {prov.get('dirty')}).",
        f"OMPL C++ (the ompl-cpp-* rows): {prov['ompl_cpp_version']}, Debian libompl-dev; "
        f"OMPL from Python (the ompl-car-* rows, part 1's): the {prov['ompl_python_version']} "
        "wheel.",
        f"CPU: {model}, {os.cpu_count()} cores; flags: {flags}",
        "",
        f"Command: `{prov['command']}`"
        + (
            " (through `/work/quiet_bench.sh`: the timing lock, training paused)"
            if prov.get("quiet_bench")
            else ""
        ),
        "",
        f"Each run stops at (1 + {prov['epsilon']}) c_ref or {limit:g} s; an unsolved run "
        f"counts {limit:g} s. {prov['seeds']} seed(s) per problem, the planners interleaved "
        "per problem; every path re-validated by the plain checker. Ratios are to "
        f"{ANCHOR} (< 1: faster).{censored}",
        "",
        *SETUP,
        "",
        *lines,
        *check_lines,
        "Figure: `reports/bench/car-ompl-cpp-time-to-target.png` (`ompl_cpp_anchor.py figure "
        "--runs reports/bench/car-ompl-cpp-dubins-128 reports/bench/car-ompl-cpp-rs-128 --out "
        "reports/bench/car-ompl-cpp-time-to-target.png`).",
    ]
    (out / "summary.md").write_text("\n".join(summary) + "\n")
    print(text)


def figure(args) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.0 * len(args.runs), 3.8), dpi=120)
    FigureCanvasAgg(fig)
    for k, run in enumerate(args.runs):
        recs, _ = cp._done(Path(run) / "records.jsonl")
        prov = json.loads((Path(run) / "provenance.json").read_text())
        limit = prov["time_limit_s"]
        ax = fig.add_subplot(1, len(args.runs), k + 1)
        for p in PLANNERS:
            rs = [r for r in recs if r["planner"] == p]
            if not rs:
                continue
            t = np.sort([r["time_to_target_s"] for r in rs if r["success"]])
            share = np.arange(1, len(t) + 1) / len(rs)
            style = "--" if p in cpp_anchor.PLANNERS else "-"
            ax.step(np.concatenate([[1e-4], t, [limit]]),
                    np.concatenate([[0], share, share[-1:] if len(t) else [0]]),
                    style, where="post", label=p)  # fmt: skip
        ax.set_xscale("log")
        ax.set_xlim(1e-4, limit)
        ax.set_ylim(0, 1)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("share of runs at 1.05 c_ref")
        runs = len({(r["problem"], r["seed"]) for r in recs})
        ax.set_title(f"{Path(prov['set']).name}: {runs} runs each, {limit:g} s limit", fontsize=9)
        ax.grid(alpha=0.3)
        if k == 0:
            ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(args.out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("build")
    b.add_argument("--install", action="store_true", help="run apt-get when missing (root)")
    c = sub.add_parser("compare")
    c.add_argument("--set", required=True)
    c.add_argument("--out", required=True)
    c.add_argument("--planners", type=lambda s: s.split(","), default=list(PLANNERS))
    c.add_argument("--time-limit", type=float, default=2.0)
    c.add_argument("--epsilon", type=float, default=0.05)
    c.add_argument("--seeds", type=int, default=1)
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--max-problems", type=int)
    k = sub.add_parser("checks")
    k.add_argument("--set", required=True)
    k.add_argument("--out")
    k.add_argument("--maps", type=int, default=10)
    k.add_argument("--poses", type=int, default=20_000)
    k.add_argument("--repeat", type=int, default=5)
    k.add_argument("--seed", type=int, default=0)
    t = sub.add_parser("table")
    t.add_argument("--out", required=True)
    t.add_argument("--python-run", help="part 1's car_planners.py compare folder, to quote beside")
    f = sub.add_parser("figure")
    f.add_argument("--runs", nargs="+", required=True)
    f.add_argument("--out", required=True)
    args = ap.parse_args()
    if args.cmd == "build":
        print(_require_binary(install=args.install))
        return
    {"compare": compare, "checks": checks, "table": table, "figure": figure}[args.cmd](args)


if __name__ == "__main__":
    main()

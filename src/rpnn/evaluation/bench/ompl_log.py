"""A bench as OMPL benchmark logs (the Planner Arena database is :mod:`.arena`).

The log format is OMPL's (``doc/markdown/benchmark.md``, "The benchmark logfile format"):
a preamble (library version, experiment name and properties, host, date, setup, CPU,
seed, limits, run count, total time, enums, planner count), then per planner its name,
common properties (its settings), typed run properties and one line per run, and typed
progress properties with one line per run. OMPL's ``ompl_benchmark_statistics.py``
reads such files into the SQLite database that Planner Arena (plannerarena.org) loads;
:func:`rpnn.evaluation.bench.arena.write_arena_db` writes that database directly from the
same :class:`Experiment` objects.

The mapping
    An OMPL experiment is one problem solved by several planners several times, so each
    bench problem is one experiment (one log file). Its name is the problem's map group:
    Planner Arena lists experiments by name as its "motion planning problems" and treats
    the experiment properties (``problem_index``, ``map_width``, ``map_height``,
    ``c_star``, ``epsilon``, ``max_samples``) as problem parameters it can aggregate over
    or show separately. A car problem's start and goal are SE(2) states ``(x, y, yaw)``
    (the setup says so, with the robot and where ``c* = c_ref`` came from) and it adds
    the properties ``turning_radius`` and ``reverse`` (0: Dubins, 1: Reeds–Shepp).
Run properties
    ``time`` is the *total* time (a neural planner's inference plus planning), which is
    what Planner Arena compares; ``planning time`` and ``inference time`` are apart.
    ``solved`` means a path was found, ``success`` that it reached ``(1 + epsilon) c*``;
    ``status`` uses OMPL's ``PlannerStatus`` values (exact solution, or timeout when the
    budget ran out without a path); ``solution length`` is the cost, ``graph states`` the
    tree's vertices and ``iterations`` the samples; the anytime fields (first solution
    time, iterations and length; ``time to 1 pct`` ... the first total time within 1 %,
    3 %, 10 % of ``c*``) are blank where never reached.
Progress properties
    ``best cost`` and ``best cost ratio`` (``/ c*``) sampled at ``PROGRESS_POINTS``
    regular times over the experiment's time budget (or its longest run) and at the end of
    each run, as OMPL samples its planners' progress at regular intervals; blank before the
    first solution. Planner Arena's progress plot cuts its time axis at whole seconds, so
    runs shorter than a second show there only with ``--budget-time`` of a second or more.
"""

from __future__ import annotations

import math
import re
import socket
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rpnn.evaluation.bench.anytime import best_cost_at
from rpnn.evaluation.bench.summary import order_records
from rpnn.fileio import atomic_write_text

__all__ = [
    "PROGRESS_POINTS",
    "Experiment",
    "PlannerBlock",
    "experiments",
    "log_text",
    "write_ompl_logs",
]

#: Regular progress samples per experiment.
PROGRESS_POINTS = 50
#: OMPL's ``PlannerStatus`` values, in its order (an enum shared by name in the database).
STATUS = (
    "Unknown status",
    "Invalid start",
    "Invalid goal",
    "Unrecognized goal type",
    "Timeout",
    "Approximate solution",
    "Exact solution",
    "Crash",
    "Abort",
    "Infeasible",
)
_TIMEOUT, _EXACT = STATUS.index("Timeout"), STATUS.index("Exact solution")


@dataclass(frozen=True)
class PlannerBlock:
    """One planner's part of an experiment; values are the log's strings."""

    name: str
    settings: tuple[str, ...]
    properties: tuple[tuple[str, str], ...]
    runs: tuple[tuple[str, ...], ...]
    progress_properties: tuple[tuple[str, str], ...]
    progress: tuple[tuple[tuple[str, ...], ...], ...]


@dataclass(frozen=True)
class Experiment:
    """One OMPL experiment (one problem)."""

    name: str
    properties: tuple[tuple[str, str, str], ...]
    version: tuple[str, str]
    hostname: str
    date: str
    setup: tuple[str, ...]
    cpuinfo: tuple[str, ...]
    seed: str
    time_limit: float
    memory_limit: float
    runs_per_planner: int
    total_time: float
    enums: tuple[tuple[str, tuple[str, ...]], ...]
    planners: tuple[PlannerBlock, ...]


# ------------------------------------------------------------------------ values


def _num(v) -> str:
    """A log value: ``""`` for missing, ``inf``/``nan`` as such, bools as 0/1."""
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    v = float(v)
    return repr(v) if math.isfinite(v) else ("nan" if math.isnan(v) else "inf")


def _pct(ratio: float) -> str:
    return f"{round((ratio - 1) * 100):d}"


def _run_properties(state: dict) -> list[tuple[str, str, Callable[[dict], object]]]:
    props = [
        ("time", "REAL", lambda r: r["total_time_s"]),
        ("planning time", "REAL", lambda r: r["plan_time_s"]),
        ("inference time", "REAL", lambda r: r["inference_time_s"]),
        ("solved", "BOOLEAN", lambda r: r["cost"] is not None),
        ("approximate solution", "BOOLEAN", lambda r: False),
        ("status", "ENUM", lambda r: _EXACT if r["cost"] is not None else _TIMEOUT),
        ("solution length", "REAL", lambda r: math.inf if r["cost"] is None else r["cost"]),
        ("success", "BOOLEAN", lambda r: r["success"]),
        ("cost ratio", "REAL", lambda r: r["cost_ratio"]),
        ("graph states", "INTEGER", lambda r: r["vertices"]),
        ("iterations", "INTEGER", lambda r: r["samples"]),
        ("first solution time", "REAL", lambda r: r["first_solution_time_s"]),
        ("first solution iterations", "INTEGER", lambda r: r["first_solution_samples"]),
        ("first solution length", "REAL", lambda r: r["first_solution_cost"]),
    ]
    for ratio in state["ratios"]:
        k = f"{ratio:g}"
        props.append((f"time to {_pct(ratio)} pct", "REAL", lambda r, k=k: r["time_to"][k]))
    props.append(("run index", "INTEGER", lambda r: r["run"]))
    return props


def _progress(records: Sequence[dict], budget: float | None) -> list[tuple[tuple[str, ...], ...]]:
    longest = max((r["total_time_s"] for r in records), default=0.0)
    span = budget if budget is not None else longest
    grid = span * np.arange(1, PROGRESS_POINTS + 1) / PROGRESS_POINTS if span > 0 else []
    out = []
    for r in records:
        trace = r.get("trace") or {}
        if trace.get("time_s") is None:
            out.append(())
            continue
        end = r["total_time_s"]
        at = sorted({float(t) for t in grid if t < end} | {float(end)})
        costs = best_cost_at(trace["time_s"], trace["cost"], at)
        out.append(tuple((_num(t), _num(c), _num(c / r["c_star"])) for t, c in zip(at, costs)))
    return out


# -------------------------------------------------------------------- experiments


def _settings(planner: str, state: dict) -> tuple[str, ...]:
    from rpnn.planners import planner_entry

    claim = state["claim"]
    rrt = claim["rrt"]
    lines = [f"{k} = {_num(v) if not isinstance(v, dict) else v}" for k, v in rrt.items()]
    if planner_entry(planner).samples_region:
        lines.append(f"bias = {_num(claim['bias'])}")
    lines += [
        f"max_samples = {claim['sample_budget']}",
        f"epsilon = {_num(claim['epsilon'])}",
        f"anytime = {_num(claim['anytime'])}",
    ]
    return tuple(lines)


def _experiment(
    i: int, problem: dict, records: list[dict], state: dict, prov: dict, version: str
) -> Experiment:
    claim = state["claim"]
    h, w = problem["shape"]
    budget = claim.get("time_limit_s")
    stop = (
        "runs to its budget (anytime)"
        if claim["anytime"]
        else f"stops at cost <= {1 + claim['epsilon']:g} c*"
    )
    robot = problem.get("robot")
    if robot is None:
        ends = f"start {tuple(problem['start'])}, goal {tuple(problem['goal'])} (x, y in cells)"
        reference = (f"c* = {problem['c_star']!r} (exact, rpnn.oracle)",)
    else:  # a car: SE(2) states (x, y, yaw), OMPL's Dubins / Reeds-Shepp spaces
        fp = robot["footprint"]
        ends = (
            f"start {tuple(problem['start'])}, goal {tuple(problem['goal'])} "
            "(SE(2) states x, y in cells, yaw in radians)"
        )
        reference = (
            f"robot: {robot['steering']} steering, turning radius {robot['turning_radius']!r} "
            f"cells, {fp['kind']} footprint {fp['length']!r} x {fp['width']!r} cells, "
            f"offset {fp['offset']!r}",
            f"c* = c_ref = {problem['c_star']!r} (reference cost, from "
            f"{problem.get('c_ref_source')})",
        )
    setup = (
        f"rpnn bench problem {problem['id']} from {problem['source']}",
        f"map {problem['map']} ({w} x {h} cells), map group {problem['group']}",
        ends,
        *reference,
        f"each planner {stop} or after {claim['sample_budget']} samples"
        + (f" or {budget:g} s" if budget is not None else ""),
    )
    m = prov.get("machine", {})
    cpu = (
        f"{m.get('processor')}, {m.get('cpu_count')} CPUs",
        f"{m.get('platform')}",
        f"Python {m.get('python')}, torch {m.get('torch')}",
    )
    planners = []
    props = _run_properties(state)
    for name in state["planners"]:
        recs = [r for r in records if r["planner"] == name]
        if not recs:
            continue
        planners.append(
            PlannerBlock(
                name=name,
                settings=_settings(name, state),
                properties=tuple((n, t) for n, t, _ in props),
                runs=tuple(tuple(_num(get(r)) for _, _, get in props) for r in recs),
                progress_properties=(
                    ("time", "REAL"),
                    ("best cost", "REAL"),
                    ("best cost ratio", "REAL"),
                ),
                progress=tuple(_progress(recs, budget)),
            )
        )
    return Experiment(
        name=re.sub(r"\s+", "_", problem["group"]) or "problem",
        properties=(
            ("problem_index", "INTEGER", str(i)),
            ("map_width", "INTEGER", str(w)),
            ("map_height", "INTEGER", str(h)),
            ("c_star", "REAL", _num(problem["c_star"])),
            ("epsilon", "REAL", _num(claim["epsilon"])),
            ("max_samples", "INTEGER", str(claim["sample_budget"])),
            *(
                ()
                if robot is None
                else (
                    ("turning_radius", "REAL", _num(robot["turning_radius"])),
                    ("reverse", "INTEGER", _num(bool(robot["reverse"]))),
                )
            ),
        ),
        version=("rpnn", version),
        hostname=socket.gethostname() or "localhost",
        date=prov.get("date", "unknown"),
        setup=setup,
        cpuinfo=cpu,
        seed=str(claim["seed"]),
        time_limit=float(budget) if budget is not None else 0.0,
        memory_limit=0.0,
        runs_per_planner=max((len(p.runs) for p in planners), default=0),
        total_time=float(sum(r["total_time_s"] for r in records)),
        enums=(("status", STATUS),),
        planners=tuple(planners),
    )


def experiments(state: dict, records: Sequence[dict], prov: dict) -> list[Experiment]:
    """One :class:`Experiment` per problem of the bench that has records, in bench order.

    Parameters
    ----------
    state : dict
        ``bench.json``.
    records : sequence of dict
    prov : dict
        The provenance (date, machine).
    """
    from rpnn.version import __version__

    records = order_records(records, state)
    out = []
    for i, problem in enumerate(state["problems"]):
        recs = [r for r in records if r["problem"] == problem["id"]]
        if recs:
            out.append(_experiment(i, problem, recs, state, prov, __version__))
    return out


# --------------------------------------------------------------------------- the log


def _block(lines: Sequence[str]) -> list[str]:
    return ["<<<|", *lines, "|>>>"]


def log_text(e: Experiment) -> str:
    """The OMPL benchmark log of one experiment."""
    out = [
        f"{e.version[0]} version {e.version[1]}",
        f"Experiment {e.name}",
        f"{len(e.properties)} experiment properties",
    ]
    out += [f"{n} {t} = {v}" for n, t, v in e.properties]
    out += [f"Running on {e.hostname}", f"Starting at {e.date}"]
    out += _block(e.setup) + _block(e.cpuinfo)
    out += [
        f"{e.seed} is the random seed",
        f"{e.time_limit!r} seconds per run",
        f"{e.memory_limit!r} MB per run",
        f"{e.runs_per_planner} runs per planner",
        f"{e.total_time!r} seconds spent to collect the data",
        f"{len(e.enums)} enum type",
    ]
    out += ["|".join([name, *values]) for name, values in e.enums]
    out.append(f"{len(e.planners)} planners")
    for p in e.planners:
        out += [p.name, f"{len(p.settings)} common properties", *p.settings]
        out.append(f"{len(p.properties)} properties for each run")
        out += [f"{n} {t}" for n, t in p.properties]
        out.append(f"{len(p.runs)} runs")
        out += ["".join(f"{v}; " for v in run) for run in p.runs]
        out.append(f"{len(p.progress_properties)} progress properties for each run")
        out += [f"{n} {t}" for n, t in p.progress_properties]
        out.append(f"{len(p.progress)} runs")
        out += [
            ";".join("".join(f"{v}," for v in point) for point in run) + (";" if run else "")
            for run in p.progress
        ]
        out.append(".")
    return "\n".join(out) + "\n"


def _file_name(i: int, problem_id: str) -> str:
    slug = re.sub(r"[^A-Za-z0-9_.-]+", "_", problem_id).strip("_")[:80]
    return f"{i:05d}-{slug}.log"


def write_ompl_logs(
    folder: str | Path, state: dict, records: Sequence[dict], prov: dict
) -> list[Path]:
    """One OMPL log per problem in ``folder`` (``NNNNN-<problem>.log``, in bench order)."""
    folder = Path(folder)
    paths = []
    ids = {p["id"]: i for i, p in enumerate(state["problems"])}
    for e, pid in zip(experiments(state, records, prov), _ids_with_records(state, records)):
        paths.append(atomic_write_text(folder / _file_name(ids[pid], pid), log_text(e)))
    return paths


def _ids_with_records(state: dict, records: Sequence[dict]) -> list[str]:
    have = {r["problem"] for r in records}
    return [p["id"] for p in state["problems"] if p["id"] in have]

"""Running a bench: problems, exact ``c*``, every run as a task, records appended as they come.

Flow of :func:`run_bench`: check the planners and resolve the sources (a bad planner,
family, file or scheduler stops here, before anything is written); open the executor;
compute ``c*`` of every problem with the oracle (as tasks; an rpnn dataset's stored
oracle cost is reused); write ``bench.json`` (settings, problems, ``c*``, skipped
problems); then run every ``(problem, planner, run)`` not yet in ``records.jsonl`` and
append each record as its task returns. An interrupted bench resumes where it stopped
(the same command, or more planners or seeds); ``bench.json`` refuses another bench in
the same folder. ``summary.json``, ``report.md``, the figures and the optional OMPL logs
and Planner Arena database are drawn from the records alone (``report_only``).

Seeds: run ``r`` of problem ``i`` (in source order) is seeded by
``run_seed(seed, "bench", i, r)`` (:mod:`rpnn.evaluation.runs`), the same for every
planner and every executor. Region planners of :mod:`rpnn.planning` (``region-rrt-star``,
``region-informed-rrt-star``, ``ompl-region-rrt-star``) sample the ground-truth region:
the free cells within ``0.03 max(H, W)`` of the oracle's path.

Record (``records.jsonl``, key ``problem, planner, run``)
    ``problem, group, planner, run, seed``, the fields of
    :func:`rpnn.evaluation.runs.plan_record` (``success, cost, c_star, cost_ratio,
    vertices, samples, plan_time_s, inference_time_s, total_time_s,
    first_solution_samples, region_cells``) and those of
    :func:`rpnn.evaluation.bench.anytime.anytime_fields` (``first_solution_time_s``,
    ``first_solution_cost``, ``time_to``, ``samples_to``, ``cost_at``, ``trace``), every
    time a total time (inference included).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np

from rpnn.errors import ConfigError
from rpnn.evaluation.bench.config import BUDGETS_S, RATIOS, BenchConfig
from rpnn.evaluation.bench.harness import (
    JobList,
    PlanJob,
    RunSettings,
    oracle_task,
    oracles_of,
    run_jobs,
    run_task,
)
from rpnn.evaluation.bench.report import PROVENANCE, BenchResult, write_outputs
from rpnn.evaluation.bench.sources import BenchProblem, Resolved, resolve_sources
from rpnn.evaluation.records import RecordStore, read_records
from rpnn.evaluation.report import provenance, write_json
from rpnn.evaluation.runs import run_seed
from rpnn.executors import Executor, ExecutorSpec, open_executor
from rpnn.planning import PlannerSpec

log = logging.getLogger(__name__)

__all__ = [
    "BENCH_FILE",
    "KEY_FIELDS",
    "RECORDS",
    "BenchResult",
    "RunSettings",
    "bench_jobs",
    "oracle_task",
    "read_state",
    "run_bench",
    "run_settings",
    "run_task",
]

BENCH_FILE = "bench.json"
RECORDS = "records.jsonl"
KEY_FIELDS = ("problem", "planner", "run")
_FORMAT = 1
_IDENTITY = ("id", "group", "source", "map", "shape", "start", "goal", "map_sha256")
#: What a car problem's identity adds (:meth:`BenchProblem.meta`).
_CAR_IDENTITY = ("robot", "c_ref_source")


def run_settings(config: BenchConfig) -> RunSettings:
    """The :class:`~rpnn.evaluation.bench.harness.RunSettings` of a bench."""
    return RunSettings(
        termination=config.termination(),
        anytime=config.anytime,
        bias=config.bias,
        rrt=config.rrt,
        checkpoints=config.checkpoints,
        guidance=config.guidance,
        anytime_record=True,
        checkpoint_unit=config.checkpoint_unit,
        checkpoint_values=tuple(config.checkpoint_values()),
    )


# ------------------------------------------------------------------------ the state


def read_state(out: Path) -> dict | None:
    """``bench.json`` of ``out``, ``None`` when there is none."""
    path = Path(out) / BENCH_FILE
    return json.loads(path.read_text()) if path.is_file() else None


def _check_planners(config: BenchConfig) -> None:
    """Build every planner once (a missing optional extra or checkpoint fails here)."""
    from rpnn.planners import make_planner, planner_entry

    dummy = np.ones((2, 2), dtype=bool)
    ckpts = dict(config.checkpoints)
    for name in config.planners:
        entry = planner_entry(name)
        make_planner(name, PlannerSpec(region=dummy if entry.needs_region else None))
        if entry.needs_model:
            from rpnn.inference import resolve_checkpoint

            resolve_checkpoint(ckpts.get(entry.model), entry.model)


def _provenance(command: str, config: BenchConfig) -> dict:
    """The bench's provenance, with the file, SHA-256 and training description of each
    model its neural planners load (the runtime each run used is in its record)."""
    from rpnn.evaluation.resources import checkpoint_provenance
    from rpnn.planners import needed_models

    prov = provenance(command, config.to_dict())
    models = sorted(needed_models(config.planners))
    if models:
        from rpnn.inference import resolve_checkpoint
        from rpnn.models.checkpoint import BEST, read_info

        ckpts = dict(config.checkpoints)
        prov["checkpoints"] = {}
        for m in models:
            path = resolve_checkpoint(ckpts.get(m), m)
            path = path / BEST if path.is_dir() else path
            prov["checkpoints"][m] = checkpoint_provenance(path, read_info(path))
    return prov


def _check_claim(state: dict, config: BenchConfig, resolved: Resolved, out: Path) -> None:
    if state.get("format") != _FORMAT:
        raise ConfigError(f"{out / BENCH_FILE} is not an rpnn bench (format {_FORMAT})")
    claim = config.claim()
    diff = sorted(
        k for k in claim.keys() | state["claim"].keys() if claim.get(k) != state["claim"].get(k)
    )
    if diff:
        raise ConfigError(
            f"{out} holds a bench with other settings ({', '.join(diff)} differ); use another "
            "--out, or the same settings to resume it"
        )
    now = [p.meta() for p in resolved.problems]
    then = [
        {k: p[k] for k in _IDENTITY + _CAR_IDENTITY if k in p or k in _IDENTITY}
        for p in state["problems"]
    ]
    if now != then:
        first = next((a["id"] for a, b in zip(now, then) if a != b), None) or "their number"
        raise ConfigError(
            f"the sources now give other problems than the bench in {out} (first difference: "
            f"{first}); use another --out"
        )


def _known(p: BenchProblem) -> dict | None:
    """A problem's oracle fields where its source knows them: an rpnn dataset's oracle
    cost and path, a car problem's reference cost ``c_ref`` (no path: none is optimal)."""
    if p.c_star is None or (p.path_xy is None and not p.is_car):
        return None
    path = None if p.path_xy is None else np.asarray(p.path_xy).tolist()
    return {"c_star": float(p.c_star), "path": path, "oracle_time_s": None,
            "oracle_expanded": None}  # fmt: skip


def _oracles(ex: Executor, problems: list[BenchProblem], handles: list, progress: bool):
    """The oracle fields of every problem, known ones reused."""
    known = [_known(p) for p in problems]
    jobs = JobList([p.problem for p in problems], (), known)
    found = oracles_of(ex, jobs, range(len(problems)), dict(enumerate(handles)), progress)
    return [found[i] for i in range(len(problems))]


def _new_state(config: BenchConfig, resolved: Resolved, oracles: list[dict]) -> dict:
    return {
        "format": _FORMAT,
        "claim": config.claim(),
        "planners": [],
        "seeds": 0,
        "checkpoints": {"unit": config.checkpoint_unit, "values": config.checkpoint_values()},
        "ratios": list(RATIOS),
        "budgets_s": list(BUDGETS_S),
        "problems": [{**p.meta(), **o} for p, o in zip(resolved.problems, oracles)],
        "skipped": resolved.skipped,
    }


def _grow(state: dict, config: BenchConfig) -> dict:
    """Planners and seeds of this run joined to those of earlier runs."""
    planners = list(state["planners"]) + [p for p in config.planners if p not in state["planners"]]
    return {**state, "planners": planners, "seeds": max(state["seeds"], config.seeds)}


# --------------------------------------------------------------------------- collect


def bench_jobs(config: BenchConfig, state: dict) -> JobList:
    """The bench's job list: every ``(problem, planner, run)`` in record order, seeded by
    ``run_seed(seed, "bench", problem index, run)``; the oracles are ``bench.json``'s."""
    problems = state["problems"]
    jobs = [
        PlanJob(
            {
                "problem": meta["id"],
                "group": meta["group"],
                "planner": planner,
                "run": r,
                "seed": run_seed(config.seed, "bench", i, r),
            },
            i,
        )
        for i, meta in enumerate(problems)
        for planner in config.planners
        for r in range(config.seeds)
    ]
    oracles = [{k: meta[k] for k in ("c_star", "path")} for meta in problems]
    return JobList([None] * len(problems), jobs, oracles)


def _collect(ex: Executor, config: BenchConfig, state: dict, handles, out: Path,
             progress: bool) -> None:  # fmt: skip
    store = RecordStore(out / RECORDS, KEY_FIELDS)
    run_jobs(ex, bench_jobs(config, state), store, run_settings(config), progress=progress,
             desc="bench", handles=dict(enumerate(handles)))  # fmt: skip


def run_bench(
    config: BenchConfig | None,
    out: str | Path,
    *,
    executor: ExecutorSpec | None = None,
    command: str = "",
    progress: bool = True,
    ompl_log: str | Path | None = None,
    arena_db: str | Path | None = None,
    report_only: bool = False,
) -> BenchResult:
    """Run (or resume) a bench and write its records, summary, report and figures.

    Parameters
    ----------
    config : BenchConfig or None
        ``None`` only with ``report_only``.
    out : path
        Output folder.
    executor : ExecutorSpec, optional
        Where the oracle and the runs execute (default: this process).
    command : str
        The command line, for the report.
    progress : bool
    ompl_log : path, optional
        A folder for OMPL benchmark logs, one per problem
        (:mod:`rpnn.evaluation.bench.ompl_log`).
    arena_db : path, optional
        The Planner Arena SQLite database to write.
    report_only : bool
        Redraw everything from ``records.jsonl`` and ``bench.json``; run nothing.

    Returns
    -------
    BenchResult

    Raises
    ------
    ConfigError
        Bad planners, sources, settings or scheduler, or a folder holding another bench.
    """
    out = Path(out)
    if report_only:
        state = read_state(out)
        if state is None:
            raise ConfigError(f"--report-only: {out / BENCH_FILE} does not exist; run the bench")
    else:
        _check_planners(config)
        resolved = resolve_sources(config)
        state = read_state(out)
        if state is not None:
            _check_claim(state, config, resolved, out)
        with open_executor(executor or ExecutorSpec()) as ex:
            handles = [ex.put(p.problem) for p in resolved.problems]
            if state is None:
                state = _new_state(
                    config, resolved, _oracles(ex, resolved.problems, handles, progress)
                )
            state = _grow(state, config)
            out.mkdir(parents=True, exist_ok=True)
            write_json(out / BENCH_FILE, state)
            write_json(out / PROVENANCE, _provenance(command, config))
            _collect(ex, config, state, handles, out, progress)
    records = read_records(out / RECORDS)
    return write_outputs(out, state, records, ompl_log=ompl_log, arena_db=arena_db)

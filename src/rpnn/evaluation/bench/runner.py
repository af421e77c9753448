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
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from rpnn.errors import ConfigError
from rpnn.evaluation.bench.anytime import anytime_fields
from rpnn.evaluation.bench.config import RATIOS, BenchConfig
from rpnn.evaluation.bench.report import PROVENANCE, BenchResult, write_outputs
from rpnn.evaluation.bench.sources import BenchProblem, Resolved, resolve_sources
from rpnn.evaluation.records import RecordStore, read_records
from rpnn.evaluation.report import provenance, write_json
from rpnn.evaluation.runs import plan_record, run_seed
from rpnn.executors import Executor, ExecutorSpec, open_executor
from rpnn.planning import PlannerSpec, RRTStarConfig, Termination

log = logging.getLogger(__name__)

__all__ = [
    "BENCH_FILE",
    "KEY_FIELDS",
    "RECORDS",
    "BenchResult",
    "RunSettings",
    "oracle_task",
    "read_state",
    "run_bench",
    "run_task",
]

BENCH_FILE = "bench.json"
RECORDS = "records.jsonl"
KEY_FIELDS = ("problem", "planner", "run")
_FORMAT = 1
_IDENTITY = ("id", "group", "source", "map", "shape", "start", "goal", "map_sha256")


@dataclass(frozen=True)
class RunSettings:
    """What every run task needs besides its problem (small, sent with each task)."""

    termination: Termination
    anytime: bool
    bias: float
    rrt: RRTStarConfig
    checkpoints: tuple[tuple[str, str], ...]
    checkpoint_unit: str
    checkpoint_values: tuple[float, ...]

    @classmethod
    def of(cls, config: BenchConfig) -> RunSettings:
        return cls(
            termination=config.termination(),
            anytime=config.anytime,
            bias=config.bias,
            rrt=config.rrt,
            checkpoints=config.checkpoints,
            checkpoint_unit=config.checkpoint_unit,
            checkpoint_values=tuple(config.checkpoint_values()),
        )


# ----------------------------------------------------------------------- the tasks


def oracle_task(problem) -> dict:
    """``c*``, the optimal path and the oracle's time for one problem."""
    from rpnn.oracle import shortest_path

    res = shortest_path(problem)
    return {
        "c_star": float(res.cost),
        "path": res.path_xy.tolist(),
        "oracle_time_s": float(res.time_s),
        "oracle_expanded": int(res.expanded),
    }


def _build_planner(name: str, problem, oracle: dict, settings: RunSettings):
    from rpnn.planners import make_planner, planner_entry

    entry = planner_entry(name)
    region = None
    if entry.needs_region:  # the exact region of the optimal path: the ceiling
        from rpnn.oracle import default_region_radius, region_mask

        occ = problem.map.occupancy
        path = np.asarray(oracle["path"], dtype=np.float64)
        region = region_mask(occ, path, default_region_radius(occ.shape))
    spec = PlannerSpec(region=region, bias=settings.bias, rrt=settings.rrt)
    if not entry.needs_model:
        return make_planner(name, spec)
    return make_planner(name, spec, checkpoint=dict(settings.checkpoints).get(entry.model))


def run_task(problem, oracle: dict, head: dict, settings: RunSettings) -> dict:
    """One run: the record of planner ``head["planner"]`` with seed ``head["seed"]``.

    Parameters
    ----------
    problem : PlanningProblem
    oracle : dict
        :func:`oracle_task`'s result for the problem.
    head : dict
        ``problem, group, planner, run, seed``: the record's first fields.
    settings : RunSettings

    Returns
    -------
    dict
        The record (module notes).
    """
    planner = _build_planner(head["planner"], problem, oracle, settings)
    c_star = oracle["c_star"]
    rec, res = plan_record(
        planner,
        problem,
        c_star,
        head["seed"],
        settings.termination,
        stop_at_target=not settings.anytime,
    )
    extra = anytime_fields(
        res,
        c_star,
        rec["inference_time_s"],
        settings.checkpoint_values,
        settings.checkpoint_unit,
        RATIOS,
    )
    return {**head, **rec, **extra}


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
    then = [{k: p[k] for k in _IDENTITY} for p in state["problems"]]
    if now != then:
        first = next((a["id"] for a, b in zip(now, then) if a != b), None) or "their number"
        raise ConfigError(
            f"the sources now give other problems than the bench in {out} (first difference: "
            f"{first}); use another --out"
        )


def _oracles(ex: Executor, problems: list[BenchProblem], handles: list, progress: bool):
    """The oracle fields of every problem, known ones reused."""
    out: list[dict | None] = [None] * len(problems)
    todo = []
    for i, p in enumerate(problems):
        if p.c_star is not None and p.path_xy is not None:
            out[i] = {
                "c_star": float(p.c_star),
                "path": np.asarray(p.path_xy).tolist(),
                "oracle_time_s": None,
                "oracle_expanded": None,
            }
        else:
            todo.append(i)
    with tqdm(total=len(todo), desc="oracle", unit="problem", disable=not progress) as bar:
        for k, res in ex.imap(oracle_task, [(handles[i],) for i in todo]):
            out[todo[k]] = res
            bar.update()
    return out


def _new_state(config: BenchConfig, resolved: Resolved, oracles: list[dict]) -> dict:
    return {
        "format": _FORMAT,
        "claim": config.claim(),
        "planners": [],
        "seeds": 0,
        "checkpoints": {"unit": config.checkpoint_unit, "values": config.checkpoint_values()},
        "ratios": list(RATIOS),
        "problems": [{**p.meta(), **o} for p, o in zip(resolved.problems, oracles)],
        "skipped": resolved.skipped,
    }


def _grow(state: dict, config: BenchConfig) -> dict:
    """Planners and seeds of this run joined to those of earlier runs."""
    planners = list(state["planners"]) + [p for p in config.planners if p not in state["planners"]]
    return {**state, "planners": planners, "seeds": max(state["seeds"], config.seeds)}


# --------------------------------------------------------------------------- collect


def _collect(
    ex: Executor, config: BenchConfig, state: dict, problems, handles, out: Path, progress: bool
) -> None:
    store = RecordStore(out / RECORDS, KEY_FIELDS)
    settings = RunSettings.of(config)
    tasks, total = [], 0
    for i, (p, meta) in enumerate(zip(problems, state["problems"])):
        oracle = {k: meta[k] for k in ("c_star", "path")}
        for planner in config.planners:
            for r in range(config.seeds):
                total += 1
                head = {
                    "problem": p.id,
                    "group": p.group,
                    "planner": planner,
                    "run": r,
                    "seed": run_seed(config.seed, "bench", i, r),
                }
                if not store.done(head):
                    tasks.append((handles[i], oracle, head, settings))
    with tqdm(
        total=total, initial=total - len(tasks), desc="bench", unit="run", disable=not progress
    ) as bar:
        for _, rec in ex.imap(run_task, tasks):
            if not store.done(rec):  # a task Dask reran after a worker died: once only
                store.append(rec)
            bar.update()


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
            _collect(ex, config, state, resolved.problems, handles, out, progress)
    records = read_records(out / RECORDS)
    return write_outputs(out, state, records, ompl_log=ompl_log, arena_db=arena_db)

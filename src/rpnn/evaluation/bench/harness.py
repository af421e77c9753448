"""The one evaluation harness: a job list of planning runs, run as tasks, records appended.

``rpnn bench`` and the experiments of ``rpnn reproduce`` that plan (Table 4, Figs. 1 and 7)
are configurations of this harness; they differ only in their job list and renderer.

* A :class:`JobList` is the problem source and the runs on it: ``problems`` (the
  :class:`~rpnn.maps.PlanningProblem` of each index, with the oracle's ``c*`` and path
  where the source knows them) and ``jobs``, one :class:`PlanJob` per run in record order:
  the record's first fields (``head``: the experiment's identity of the run, with
  ``planner`` and ``seed``) and the index of its problem. ``warmup`` jobs run first and are
  not recorded (numba compilation, model start-up).
* :func:`run_jobs` skips the jobs whose key the :class:`~rpnn.evaluation.records.RecordStore`
  holds (resume), computes the missing ``c*`` with the oracle as tasks, then runs every job
  as a task (:func:`run_task`) on an executor (:mod:`rpnn.executors`: here, in order, or on
  Dask) and appends each record in the client as its task returns.
* :class:`RunSettings` is what every task needs besides its problem and head: the stop
  rule (or anytime), the planners' ``b_h`` and RRT* parameters, the models' checkpoints and
  how their networks run, which fields a record carries.

Seeds are chosen by the job list, always with :func:`rpnn.evaluation.runs.run_seed`, so a
run's seed is the same for every planner and every executor. A planner is built in the
task from the registry (:func:`rpnn.planners.make_planner`): a region planner is given the
exact region of the oracle's path, a neural planner its model's checkpoint, loaded once per
process (:func:`rpnn.inference.load_predictor`'s cache). ``b_h`` is the head's ``bias``
when it has one that is not ``None`` (a ``b_h`` sweep), else the settings'.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from tqdm.auto import tqdm

from rpnn.evaluation.bench.anytime import anytime_fields
from rpnn.evaluation.bench.config import RATIOS
from rpnn.evaluation.records import RecordStore
from rpnn.evaluation.runs import plan_record
from rpnn.executors import Executor
from rpnn.planning import DEFAULT_BIAS, PlannerSpec, RRTStarConfig, Termination

__all__ = [
    "JobList",
    "LazyProblems",
    "PlanJob",
    "RunSettings",
    "oracle_task",
    "oracles_of",
    "run_jobs",
    "run_task",
]


@dataclass(frozen=True)
class PlanJob:
    """One planning run: the record's first fields and the problem it runs on.

    Parameters
    ----------
    head : dict
        The record's first fields, in order; ``planner`` (a registry name) and ``seed``
        are required, ``bias`` (optional) is the ``b_h`` of this run.
    problem : int
        Index of its problem in :attr:`JobList.problems`.
    settings : dict
        Planner settings of this run only, passed to :func:`rpnn.planners.make_planner`
        (``step``, ``goal_radius``, ``rewire_factor``, ``bias``, ``region``: a sweep, a
        region given instead of the prediction); they are not recorded unless the head
        says them.
    """

    head: dict
    problem: int
    settings: dict = field(default_factory=dict)


class LazyProblems(Sequence):
    """Problems by position, each read (``load(key)``) only when asked for: a job list
    over a dataset reads only the problems its remaining jobs need.

    Examples
    --------
    >>> ps = LazyProblems([7, 3], lambda key: f"problem {key}")
    >>> len(ps), ps[1]
    (2, 'problem 3')
    """

    def __init__(self, keys: Sequence, load: Callable):
        self.keys, self.load = list(keys), load

    def __len__(self) -> int:
        return len(self.keys)

    def __getitem__(self, k):
        return self.load(self.keys[k])


@dataclass(frozen=True)
class JobList:
    """A problem source and the runs on it.

    Parameters
    ----------
    problems : sequence of PlanningProblem
    jobs : sequence of PlanJob
        In record order.
    oracles : sequence of (dict or None), optional
        Per problem, ``{"c_star": float, "path": list of [x, y]}`` where known (and
        ``"region"``, the region label the region planners then sample); the others
        are computed (:func:`oracle_task`) for the problems a job still needs.
    warmup : sequence of PlanJob
        Unrecorded runs done first when any job is left.
    """

    problems: Sequence
    jobs: Sequence[PlanJob]
    oracles: Sequence[dict | None] | None = None
    warmup: Sequence[PlanJob] = ()


@dataclass(frozen=True)
class RunSettings:
    """What every run task needs besides its problem (small, sent with each task).

    Parameters
    ----------
    termination : Termination
    anytime : bool
        Run to the budget without being told ``c*`` (success still means the target).
    bias : float
        ``b_h`` of the runs whose head gives none.
    rrt : RRTStarConfig
    checkpoints : tuple of (str, str)
        ``(model, checkpoint)``: where each neural planner's model comes from (a model
        not named: its bundled weights).
    backend, precision, threads
        How the models' networks run (:class:`rpnn.guided.Guidance`).
    guidance : {"sync", "async", "auto"}
        The neural planners' guidance mode (:attr:`rpnn.guided.Guidance.mode`): ``"sync"``
        by default, so a seed gives the same record bit for bit (``rpnn reproduce``).
    anytime_record : bool
        Add the anytime fields (:func:`rpnn.evaluation.bench.anytime.anytime_fields`).
    checkpoint_unit, checkpoint_values
        Where the anytime fields read the best cost.
    record_tree : bool
        Keep the tree: the task's record then holds ``"_arrays"`` (``region``, ``tree``,
        ``path_xy``), for the caller's ``finish`` to store.
    extras : tuple of str
        Fields of :attr:`PlanResult.extras <rpnn.planning.PlanResult.extras>` copied into
        the record (``None`` where a planner has none), e.g. ``callback_time_s``.
    """

    termination: Termination
    anytime: bool = False
    bias: float = DEFAULT_BIAS
    rrt: RRTStarConfig = field(default_factory=RRTStarConfig)
    checkpoints: tuple[tuple[str, str], ...] = ()
    backend: str = "auto"
    precision: str = "auto"
    threads: int | None = None
    guidance: str = "sync"
    anytime_record: bool = True
    checkpoint_unit: str = "samples"
    checkpoint_values: tuple[float, ...] = ()
    record_tree: bool = False
    extras: tuple[str, ...] = ()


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


def _build_planner(head: dict, problem, oracle: dict, settings: RunSettings, job: dict):
    from rpnn.planners import make_planner, planner_entry

    name = head["planner"]
    entry = planner_entry(name)
    region = None
    if entry.needs_region and "region" not in job:  # the exact region label: the ceiling
        region = oracle.get("region")
        if region is None:
            from rpnn.oracle import default_region_radius, region_mask

            occ = problem.map.occupancy
            path = np.asarray(oracle["path"], dtype=np.float64)
            region = region_mask(occ, path, default_region_radius(occ.shape))
    bias = settings.bias if head.get("bias") is None else float(head["bias"])
    spec = PlannerSpec(region=region, bias=bias, rrt=settings.rrt)
    if not entry.needs_model:
        return make_planner(name, spec, **job)
    return make_planner(
        name, spec, checkpoint=dict(settings.checkpoints).get(entry.model),
        backend=settings.backend, precision=settings.precision, threads=settings.threads,
        mode=settings.guidance, **job,
    )  # fmt: skip


def run_task(problem, oracle: dict, head: dict, settings: RunSettings,
             job: dict | None = None) -> dict:  # fmt: skip
    """One run: the record of planner ``head["planner"]`` with seed ``head["seed"]``.

    Parameters
    ----------
    problem : PlanningProblem
    oracle : dict
        ``c_star`` and ``path`` of the problem (:func:`oracle_task`).
    head : dict
        The record's first fields (:class:`PlanJob`).
    settings : RunSettings
    job : dict, optional
        The run's own planner settings (:attr:`PlanJob.settings`).

    Returns
    -------
    dict
        ``head``, the fields of :func:`rpnn.evaluation.runs.plan_record`, then the
        ``extras`` asked for, (with ``anytime_record``) the anytime fields and (with
        ``record_tree``) ``"_arrays"``.
    """
    planner = _build_planner(head, problem, oracle, settings, job or {})
    c_star = oracle["c_star"]
    rec, res = plan_record(
        planner, problem, c_star, head["seed"], settings.termination,
        record_tree=settings.record_tree, stop_at_target=not settings.anytime,
    )  # fmt: skip
    out = {**head, **rec, **{k: res.extras.get(k) for k in settings.extras}}
    if settings.anytime_record:
        out.update(anytime_fields(res, c_star, res.start_offset_s,
                                  settings.checkpoint_values, settings.checkpoint_unit,
                                  RATIOS, settings.termination.target(c_star)))  # fmt: skip
    if settings.record_tree:
        out["_arrays"] = {"region": res.region, "tree": res.tree, "path_xy": res.path_xy}
    return out


# ------------------------------------------------------------------------ the loop


def oracles_of(ex: Executor, jobs: JobList, needed, handles: dict, progress: bool) -> dict:
    """``index -> {"c_star", "path", ...}`` for the ``needed`` problems, known ones reused."""
    known = jobs.oracles or [None] * len(jobs.problems)
    out = {i: known[i] for i in needed if known[i] is not None}
    todo = [i for i in needed if i not in out]
    with tqdm(total=len(todo), desc="oracle", unit="problem",
              disable=not (progress and todo)) as bar:  # fmt: skip
        for k, res in ex.imap(oracle_task, [(handles[i],) for i in todo]):
            out[todo[k]] = res
            bar.update()
    return out


def _task(job: PlanJob, handles: dict, oracles: dict, settings: RunSettings) -> tuple:
    args = (handles[job.problem], oracles[job.problem], job.head, settings)
    return (*args, job.settings) if job.settings else args


def run_jobs(
    ex: Executor,
    jobs: JobList,
    store: RecordStore,
    settings: RunSettings,
    *,
    progress: bool = True,
    desc: str = "runs",
    handles: dict | None = None,
    finish: Callable[[dict], dict] | None = None,
) -> int:
    """Run every job of ``jobs`` that ``store`` has no record of; append each record.

    Parameters
    ----------
    ex : Executor
    jobs : JobList
    store : RecordStore
        Its key fields must be fields of every head.
    settings : RunSettings
    progress : bool
    desc : str
        The progress bar's label.
    handles : dict, optional
        ``index -> ex.put(problem)`` already made (default: put the needed ones).
    finish : callable, optional
        ``finish(record) -> record`` in the client before the record is appended (e.g. to
        store a tree's arrays beside it).

    Returns
    -------
    int
        The number of records appended.
    """
    todo = [j for j in jobs.jobs if not store.done(j.head)]
    if not todo:
        return 0
    warm = list(jobs.warmup)
    needed = sorted({j.problem for j in todo} | {j.problem for j in warm})
    handles = dict(handles or {})
    for i in needed:
        if i not in handles:
            handles[i] = ex.put(jobs.problems[i])
    oracles = oracles_of(ex, jobs, needed, handles, progress)
    plain = dataclasses.replace(settings, record_tree=False)
    for _ in ex.imap(run_task, [_task(j, handles, oracles, plain) for j in warm]):
        pass  # outside every measurement
    tasks = [_task(j, handles, oracles, settings) for j in todo]
    total, appended = len(jobs.jobs), 0
    with tqdm(total=total, initial=total - len(todo), desc=desc, unit="run",
              disable=not progress) as bar:  # fmt: skip
        for _, rec in ex.imap(run_task, tasks):
            if not store.done(rec):  # a task Dask reran after a worker died: once only
                store.append(finish(rec) if finish else rec)
                appended += 1
            bar.update()
    return appended

"""What every experiment shares: its context, model loading, resource records, and the
harness (:mod:`rpnn.evaluation.bench.harness`) that the experiments which plan run on."""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass, field
from pathlib import Path

from rpnn.evaluation.config import ExperimentConfig, PlanningConfig
from rpnn.evaluation.records import RecordStore
from rpnn.evaluation.report import write_json
from rpnn.evaluation.resources import (
    ModelUnavailable,
    checkpoint_provenance,
    resolve_checkpoint,
)
from rpnn.executors import ExecutorSpec

log = logging.getLogger(__name__)

__all__ = [
    "Context",
    "load_predictors",
    "plan_models",
    "plan_settings",
    "read_json",
    "resolve_models",
    "run_planning",
]

RESOURCES = "resources.json"


@dataclass
class Context:
    """One experiment invocation.

    Attributes
    ----------
    config : ExperimentConfig
    out : Path
        Output folder (``records.jsonl``, ``summary.json``, ``report.md``, figures).
    command : str
        The command line that made it (for the report).
    progress : bool
        Show progress bars.
    backend, precision : str
        Inference backend and precision of the models (``"auto"``: see
        :func:`rpnn.inference.backends.open_runner`).
    threads : int or None
        Inference threads (``None``: ``$RPNN_THREADS``, else the physical cores).
    executor : ExecutorSpec
        Where the planning runs execute (default: this process, in order).
    """

    config: ExperimentConfig
    out: Path
    command: str
    progress: bool = True
    backend: str = "auto"
    precision: str = "auto"
    threads: int | None = None
    executor: ExecutorSpec = field(default_factory=ExecutorSpec)

    def load_predictor(self, path: Path, model: str = "rpnn"):
        """The :class:`~rpnn.inference.RegionPredictor` of a checkpoint on this context's
        backend (through :func:`rpnn.inference.load_predictor`'s cache, which the planning
        tasks of this process share)."""
        from rpnn.inference import load_predictor

        return load_predictor(path, model, backend=self.backend, precision=self.precision,
                              threads=self.threads)  # fmt: skip

    @property
    def records_path(self) -> Path:
        return self.out / "records.jsonl"

    def store(self, key_fields) -> RecordStore:
        return RecordStore(self.records_path, key_fields)

    def save_resources(self, resources: dict) -> None:
        """Merge ``resources`` (checkpoints, scenarios, skipped methods) into ``resources.json``."""
        old = read_json(self.out / RESOURCES) or {}
        old.update(resources)
        write_json(self.out / RESOURCES, old)

    def resources(self) -> dict:
        return read_json(self.out / RESOURCES) or {}


def read_json(path: Path) -> dict | None:
    """A JSON file's content, ``None`` if it does not exist."""
    return json.loads(path.read_text()) if path.is_file() else None


def resolve_models(ctx: Context, models, dataset=None) -> tuple[dict, dict]:
    """The checkpoint file of each model, trained when its source says ``train``.

    Parameters
    ----------
    ctx : Context
    models : iterable of str
        Model names; their sources are ``ctx.config.models`` (default ``bundled``).
    dataset : CempDataset, optional
        Needed when a model is to be trained.

    Returns
    -------
    paths : dict
        ``model -> Path``.
    missing : dict
        ``model -> reason`` for models without a checkpoint (their methods are skipped).
    """
    paths, missing = {}, {}
    for m in models:
        src = ctx.config.models.get(m)
        source = src.checkpoint if src is not None else "bundled"
        loss = src.loss if src is not None else None
        try:
            paths[m] = resolve_checkpoint(ctx.config, m, source, loss=loss, dataset=dataset,
                                          progress=ctx.progress)  # fmt: skip
        except ModelUnavailable as exc:
            log.warning("skipping the %s methods: %s", m, exc)
            missing[m] = str(exc)
    return paths, missing


def load_predictors(ctx: Context, models, dataset=None) -> tuple[dict, dict, dict]:
    """Load each model once.

    Returns
    -------
    predictors : dict
        ``model -> RegionPredictor``.
    provenance : dict
        ``model -> checkpoint_provenance`` (with the backend and precision it runs on).
    missing : dict
        ``model -> reason`` for models without a checkpoint (:func:`resolve_models`).
    """
    paths, missing = resolve_models(ctx, models, dataset)
    predictors, prov = {}, {}
    for m, path in paths.items():
        predictors[m] = ctx.load_predictor(path, m)
        prov[m] = checkpoint_provenance(path, predictors[m].info, predictors[m].runtime())
    return predictors, prov, missing


def plan_models(ctx: Context, planners, dataset, models=()) -> tuple[list, dict, dict, dict]:
    """The models of a planning experiment, resolved and loaded once here.

    Returns
    -------
    available : list of str
        The planners that can run (a neural planner whose model has no checkpoint cannot).
    checkpoints : dict
        ``model -> checkpoint path`` for the run tasks (:class:`RunSettings`).
    provenance, missing : dict
        As :func:`load_predictors`.
    """
    from rpnn.planners import needed_models, planner_entry

    wanted = list(dict.fromkeys([*needed_models(planners), *models]))
    paths, missing = resolve_models(ctx, wanted, dataset)
    prov = {}
    for m, path in paths.items():  # loaded for its provenance; the tasks here reuse it
        pred = ctx.load_predictor(path, m)
        prov[m] = checkpoint_provenance(path, pred.info, pred.runtime())
    available = [p for p in planners if planner_entry(p).model in (None, *paths)]
    return available, {m: str(p) for m, p in paths.items()}, prov, missing


def plan_settings(cfg: PlanningConfig, ctx: Context, checkpoints: dict, *,
                  record_tree: bool = False):  # fmt: skip
    """The run settings of a planning experiment: its stop rule (told ``c*``), ``b_h``
    (default :data:`rpnn.planning.DEFAULT_BIAS`), the models on the context's backend,
    the plain record of :func:`rpnn.evaluation.runs.plan_record`."""
    from rpnn.evaluation.bench.harness import RunSettings
    from rpnn.planning import DEFAULT_BIAS

    return RunSettings(
        termination=cfg.termination(),
        bias=DEFAULT_BIAS if cfg.bias is None else float(cfg.bias),
        checkpoints=tuple(checkpoints.items()),
        backend=ctx.backend, precision=ctx.precision, threads=ctx.threads,
        anytime_record=False, record_tree=record_tree,
    )  # fmt: skip


def run_planning(ctx: Context, jobs, key_fields, settings, *, finish=None) -> int:
    """Run the jobs missing from ``records.jsonl`` on the context's executor
    (:func:`rpnn.evaluation.bench.harness.run_jobs`); returns the records appended."""
    from rpnn.evaluation.bench.harness import run_jobs
    from rpnn.executors import open_executor

    store = ctx.store(key_fields)
    if all(store.done(j.head) for j in jobs.jobs):
        return 0
    with open_executor(ctx.executor) as ex:
        return run_jobs(ex, jobs, store, settings, progress=ctx.progress,
                        desc=ctx.config.experiment, finish=finish)  # fmt: skip

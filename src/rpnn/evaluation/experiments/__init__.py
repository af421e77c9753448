"""One module per experiment, and :func:`reproduce` that runs one.

Each experiment module has ``Config`` (its config class, a subclass of
:class:`~rpnn.evaluation.config.ExperimentConfig` whose fields are the keys its YAML file
accepts), ``KEY_FIELDS`` (what identifies a record's unit of work),
``collect(ctx)`` (appends the missing records, skipping finished keys),
``summarise(records) -> dict`` (a pure function of the records) and
``write_report(ctx, records, summary, provenance)`` (``summary.json``, ``report.md``,
figures). ``--report-only`` runs only the last two. A module drawn from another
experiment's records defines ``records_path(ctx)``.
"""

from __future__ import annotations

import importlib
from pathlib import Path

from rpnn.errors import ConfigError
from rpnn.evaluation.config import ExperimentConfig
from rpnn.evaluation.experiments._common import Context, read_json
from rpnn.evaluation.records import read_records
from rpnn.evaluation.report import provenance, write_json
from rpnn.executors import ExecutorSpec

__all__ = ["Context", "default_out", "module", "reproduce"]

PROVENANCE = "provenance.json"


def module(experiment: str):
    """The module implementing ``experiment``."""
    return importlib.import_module(f"rpnn.evaluation.experiments.{experiment}")


def default_out(experiment: str, scale: str) -> Path:
    """``reports/<experiment>-<scale>``."""
    return Path("reports") / f"{experiment}-{scale}"


def reproduce(config: ExperimentConfig, out: str | Path, *, command: str,
              report_only: bool = False, progress: bool = True, backend: str = "auto",
              precision: str = "auto", threads: int | None = None,
              executor: ExecutorSpec | None = None) -> Path:  # fmt: skip
    """Run (or resume) one experiment and write its summary, report and figures.

    Parameters
    ----------
    config : ExperimentConfig
    out : path
        Output folder.
    command : str
        The command line, recorded in the report.
    report_only : bool
        Rebuild ``summary.json``, ``report.md`` and the figures from ``records.jsonl``
        without running anything.
    progress : bool
    backend, precision, threads
        How the models' networks run (:func:`rpnn.inference.backends.open_runner`); the
        choice is recorded with each checkpoint in ``resources.json`` and the report.
    executor : ExecutorSpec, optional
        Where the planning runs execute (:mod:`rpnn.executors`; default this process).
        On a Dask cluster the dataset and the checkpoints must lie where every worker
        reads them.

    Returns
    -------
    Path
        ``report.md``.
    """
    mod = module(config.experiment)
    ctx = Context(config=config, out=Path(out), command=command, progress=progress,
                  backend=backend, precision=precision, threads=threads,
                  executor=executor or ExecutorSpec())  # fmt: skip
    # An experiment drawn from another's records (fig8 from table4) names their file.
    source = getattr(mod, "records_path", lambda c: c.records_path)
    if report_only:
        if not source(ctx).exists():
            raise ConfigError(
                f"--report-only: {source(ctx)} does not exist; run the experiment first"
            )
        prov = read_json(ctx.out / PROVENANCE) or provenance(command, config.to_dict())
    else:
        ctx.out.mkdir(parents=True, exist_ok=True)
        prov = provenance(command, config.to_dict())
        write_json(ctx.out / PROVENANCE, prov)
        mod.collect(ctx)
    records = read_records(source(ctx))
    summary = mod.summarise(records)
    mod.write_report(ctx, records, summary, prov)
    return ctx.out / "report.md"

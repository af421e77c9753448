"""What every experiment shares: its context, model loading, resource records."""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass
from pathlib import Path

from rpnn.evaluation.config import ExperimentConfig
from rpnn.evaluation.records import RecordStore
from rpnn.evaluation.report import write_json
from rpnn.evaluation.resources import (
    ModelUnavailable,
    checkpoint_provenance,
    resolve_checkpoint,
)

log = logging.getLogger(__name__)

__all__ = ["Context", "load_predictors", "read_json", "termination"]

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
    """

    config: ExperimentConfig
    out: Path
    command: str
    progress: bool = True
    backend: str = "auto"
    precision: str = "auto"
    threads: int | None = None

    def load_predictor(self, path: Path):
        """The :class:`~rpnn.inference.RegionPredictor` of a checkpoint on this context's
        backend."""
        from rpnn.inference import RegionPredictor

        return RegionPredictor.load(path, backend=self.backend, precision=self.precision,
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


def load_predictors(ctx: Context, models, dataset=None) -> tuple[dict, dict, dict]:
    """Load each model once.

    Parameters
    ----------
    ctx : Context
    models : iterable of str
        Model names; their sources are ``ctx.config.models`` (default ``bundled``).
    dataset : CempDataset, optional
        Needed when a model is to be trained.

    Returns
    -------
    predictors : dict
        ``model -> RegionPredictor``.
    provenance : dict
        ``model -> checkpoint_provenance`` (with the backend and precision it runs on).
    missing : dict
        ``model -> reason`` for models without a checkpoint (their methods are skipped).
    """
    predictors, prov, missing = {}, {}, {}
    for m in models:
        src = ctx.config.models.get(m)
        source = src.checkpoint if src is not None else "bundled"
        loss = src.loss if src is not None else None
        try:
            path = resolve_checkpoint(ctx.config, m, source, loss=loss, dataset=dataset,
                                      progress=ctx.progress)  # fmt: skip
        except ModelUnavailable as exc:
            log.warning("skipping the %s methods: %s", m, exc)
            missing[m] = str(exc)
            continue
        predictors[m] = ctx.load_predictor(path)
        prov[m] = checkpoint_provenance(path, predictors[m].info, predictors[m].runtime())
    return predictors, prov, missing


def termination(cfg: ExperimentConfig):
    """The configured stop rule (paper: 1.03 c* or 5 000 samples)."""
    from rpnn.planning import Termination

    return Termination(epsilon=cfg.epsilon, max_samples=cfg.max_samples)

"""The run directory: what a training run writes, and when it may start or resume there.

A training run directory ``RUN/`` holds

=========================  ================================================================
``best.safetensors``       weights of the epoch with the best validation Dice
``last.safetensors``       weights after the latest finished epoch
``last.state.safetensors`` everything ``--resume`` needs, in one file (so it is always
                           consistent): the weights again, Adam's moment tensors, the RNG
                           states and, in the file's metadata, the optimiser's parameter
                           groups, the scheduler and gradient-scaler state, the epoch,
                           the best score and the history (JSON)
``last.state.json``        a readable copy of that JSON
``config.json``            the run: model config, loss, resolution, encoding, the dataset's
                           ``dataset_sha256``, rpnn version, epoch and metrics
``log.csv``                one row per ``log_every`` iterations and one per epoch
``tb/``                    TensorBoard event files (when ``tensorboard`` is installed)
=========================  ================================================================

The weights files are :mod:`rpnn.models.checkpoint` files (self-describing: each carries
the ``config.json`` record of its epoch), the resume point is
:mod:`rpnn.training.resume`, the logs :mod:`rpnn.training.logs`. Every file but the log
is written atomically.
"""

from __future__ import annotations

import json
from pathlib import Path

import torch

from rpnn.errors import CheckpointError, ConfigError, DatasetError, RpnnError
from rpnn.fileio import atomic_write_json
from rpnn.models.checkpoint import BEST, CONFIG, LAST, read_info, save_weights
from rpnn.training.config import RESUMABLE_FIELDS, TrainConfig
from rpnn.training.resume import LAST_STATE, LAST_STATE_JSON, save_training_state

__all__ = [
    "BEST",
    "CONFIG",
    "LAST",
    "LAST_STATE",
    "LAST_STATE_JSON",
    "LOG_FILE",
    "RUN_FORMAT",
    "TB_DIR",
    "check_run",
    "last_is_stale",
    "read_run",
    "run_record",
    "save_best",
    "save_epoch",
    "save_last",
    "start_fresh",
]

LOG_FILE = "log.csv"
TB_DIR = "tb"
#: ``"format"`` of ``config.json``.
RUN_FORMAT = "rpnn-run"


def read_run(out: Path) -> tuple[dict | None, TrainConfig | None]:
    """``out``'s ``config.json`` and the training config in it; ``(None, None)`` if absent.

    Raises
    ------
    CheckpointError
        A ``config.json`` that is not an rpnn run description.
    """
    path = out / CONFIG
    if not path.is_file():
        return None, None
    try:
        rec = json.loads(path.read_text())
        # Runs from before the label field trained on max-pooled labels.
        return rec, TrainConfig.from_dict({"label": "max", **rec["train"]})
    except (json.JSONDecodeError, KeyError, TypeError, RpnnError) as exc:
        raise CheckpointError(
            f"{path} is not a readable rpnn run description ({exc}); choose another --out"
        ) from None


def check_run(out: Path, config: TrainConfig, data_sha: str, resume: bool) -> bool:
    """Decide whether to start fresh or resume in ``out``; raise when neither is safe.

    Returns ``True`` to resume.

    Raises
    ------
    CheckpointError
        ``resume`` without a run or without its resume point.
    ConfigError
        ``out`` holds a run with another config, or (without ``resume``) this run.
    DatasetError
        ``resume`` of a run trained on another dataset.
    """
    rec, old = read_run(out)
    has_last = (out / LAST_STATE).is_file()
    if resume:
        if rec is None:
            raise CheckpointError(
                f"--resume: {out} holds no training run ({CONFIG} is missing); "
                "start it without --resume"
            )
        if not has_last:
            raise CheckpointError(
                f"--resume: {out} has no last checkpoint ({LAST_STATE}); "
                "the run stopped before its first epoch ended: start it again without --resume"
            )
        diffs = config.differences(old, ignore=RESUMABLE_FIELDS)
        if diffs:
            raise ConfigError(
                f"--resume: {out} was trained with a different config (differs in: "
                f"{', '.join(diffs)}); resume with the run's options (see {out / CONFIG}) "
                "or choose another --out"
            )
        old_sha = rec.get("dataset_sha256")
        if old_sha != data_sha:
            raise DatasetError(
                f"--resume: {out} was trained on another dataset (sha256 {str(old_sha)[:12]}…, "
                f"this one {data_sha[:12]}…); give the same --data or choose another --out"
            )
        return True
    if rec is not None:
        diffs = config.differences(old)
        if rec.get("dataset_sha256") != data_sha:
            diffs.append("dataset")
        if diffs:
            raise ConfigError(
                f"{out} already holds a training run with a different config (differs in: "
                f"{', '.join(diffs)}); choose another --out, or resume it with --resume and "
                "its own options"
            )
        if has_last:
            raise ConfigError(
                f"{out} already holds this run (epoch {rec.get('epoch', 0)} of "
                f"{rec.get('epochs', '?')} done); add --resume to continue it, or choose "
                "another --out"
            )
    return False


def _rpnn_version() -> str:
    from rpnn.version import __version__

    return __version__


def run_record(
    config, *, data_dir, cemp, shape, dist, n_params, epoch, metrics, best, mode
) -> dict:
    """The run description after epoch ``epoch``: ``config.json`` and the weights metadata.

    Parameters
    ----------
    config : TrainConfig
    data_dir : path
    cemp : rpnn.data.reader.CempDataset
        The training data (its manifest and map shape are recorded).
    shape : (int, int)
        Model input shape ``(H, W)``.
    dist : rpnn.training.distributed.DistInfo
    n_params : int
    epoch : int
        Epochs done.
    metrics : dict
        The epoch's history entry without ``epoch`` and ``iter``.
    best : dict
        ``{"epoch", "val_dice"}`` of the best epoch so far.
    mode : rpnn.training.precision.Mode
        The run's precision and memory format (recorded, checked on resume).
    """
    counts = cemp.manifest["counts"]["per_split"]
    return {
        "format": RUN_FORMAT,
        "format_version": 1,
        "rpnn_version": _rpnn_version(),
        "torch_version": torch.__version__,
        "model": config.model.to_dict(),
        "loss": config.loss,
        "resolution": config.resolution,
        "encoding": config.encoding,
        "input_shape": list(shape),
        "map_shape": list(cemp.shape),
        "dataset_sha256": cemp.manifest["dataset_sha256"],
        "data": {"dir": str(data_dir), "counts": counts},
        "parameters": n_params,
        "world_size": dist.world_size,
        "device": dist.device.type,
        **mode.record(),
        "epoch": epoch,
        "epochs": config.epochs,
        "metrics": metrics,
        "best": best,
        "train": config.to_dict(),
    }


def _write_record(out: Path, rec: dict) -> None:
    atomic_write_json(out / CONFIG, rec, indent=1, sort_keys=False)


def start_fresh(out: Path, rec: dict) -> None:
    """Create ``out``, remove the checkpoints of an earlier start, write ``config.json``."""
    out.mkdir(parents=True, exist_ok=True)
    for name in (BEST, LAST, LAST_STATE, LAST_STATE_JSON):
        (out / name).unlink(missing_ok=True)
    _write_record(out, rec)


def last_is_stale(out: Path, epoch: int, iteration: int) -> bool:
    """Whether ``last.safetensors`` is missing, unreadable or not of ``(epoch, iteration)``.

    After an interruption between the resume point and the copies written after it,
    ``last.safetensors`` and ``config.json`` may be one epoch behind the resume point.
    """
    try:
        info = read_info(out / LAST)
    except CheckpointError:
        return True
    return (info.get("epoch"), info.get("iter")) != (epoch, iteration)


def save_best(out: Path, model: torch.nn.Module, rec: dict) -> None:
    """``best.safetensors``: ``model``'s weights with ``rec`` as their description."""
    save_weights(out / BEST, model, {**rec, "checkpoint": "best"})


def save_last(out: Path, model: torch.nn.Module, rec: dict) -> None:
    """``last.safetensors`` and ``config.json`` of the epoch ``rec`` describes."""
    save_weights(out / LAST, model, {**rec, "checkpoint": "last"})
    _write_record(out, rec)


def save_epoch(
    out: Path, model: torch.nn.Module, rec: dict, *, is_best: bool, resume_point: dict | None
) -> None:
    """The files of the epoch that ``rec`` (:func:`run_record`) describes.

    The order keeps the run resumable whenever an interruption hits: ``best.safetensors``,
    then the resume point (one self-contained file), then the copies for users
    (``last.safetensors``, ``config.json``), which a resume brings up to date if they were
    left one epoch behind (:func:`last_is_stale`).

    Parameters
    ----------
    out : Path
    model : nn.Module
    rec : dict
    is_best : bool
        Also write ``best.safetensors``.
    resume_point : dict or None
        The keyword arguments of :func:`rpnn.training.resume.save_training_state` but
        ``model`` (``optimizer``, ``scheduler``, ``scaler``, ``extra``); ``None`` writes
        the copies only.
    """
    if is_best:
        save_best(out, model, rec)
    if resume_point is not None:
        save_training_state(out, model=model, **resume_point)
    save_last(out, model, rec)

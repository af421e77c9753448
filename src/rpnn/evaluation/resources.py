"""The dataset and checkpoints an experiment needs: reused when present, else made.

* :func:`ensure_dataset` generates the configured dataset only when its directory has
  no ``manifest.json``; an existing manifest made with other parameters is an error.
* :func:`resolve_checkpoint` turns a :class:`~rpnn.evaluation.config.ModelSource` into a
  file: the bundled weights, a given path, or a run trained by :func:`ensure_trained`
  (reused when its ``config.json`` says it finished, resumed when it stopped early).
* :func:`finished_run` reads a run that something else trains (the training queue of
  issue #25) and never trains: a run that is not finished, or was trained with another
  config, raises :class:`RunNotFinished`.
* :func:`checkpoint_provenance` says where a checkpoint came from (path, SHA-256, model,
  training config) for the reports.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

from rpnn.errors import CheckpointError, ConfigError
from rpnn.evaluation.config import DatasetConfig, ExperimentConfig
from rpnn.fileio import sha256_file

log = logging.getLogger(__name__)

__all__ = [
    "ModelUnavailable",
    "RunNotFinished",
    "checkpoint_provenance",
    "ensure_dataset",
    "ensure_trained",
    "finished_run",
    "resolve_checkpoint",
    "train_config",
]


class ModelUnavailable(CheckpointError):
    """A configured model has no checkpoint yet (e.g. no bundled weights for it)."""


class RunNotFinished(ModelUnavailable):
    """A run the experiment reads but may not train is missing, unfinished or off-recipe.

    Attributes
    ----------
    state : str
        Its state in a few words (``"not trained yet"``, ``"still training (2/6 epochs)"``,
        ...), for a report's list of missing runs.
    """

    def __init__(self, message: str, state: str = "") -> None:
        super().__init__(message)
        self.state = state or message


def _param_diffs(have: dict, want: dict) -> list[str]:
    keys = sorted(set(have) | set(want))
    return [f"{k}: {have.get(k)!r} != {want.get(k)!r}" for k in keys if have.get(k) != want.get(k)]


def ensure_dataset(cfg: DatasetConfig, *, progress: bool = True):
    """Open the configured dataset, generating it first if it has no manifest.

    Parameters
    ----------
    cfg : DatasetConfig
    progress : bool

    Returns
    -------
    rpnn.data.CempDataset

    Raises
    ------
    ConfigError
        If ``cfg.dir`` holds a finished dataset whose generation parameters differ from
        the config (the message lists the differences).
    """
    from rpnn.data import CempDataset, generate_dataset
    from rpnn.data.layout import MANIFEST_FILE

    root = Path(cfg.dir)
    gen = cfg.generation()
    manifest = root / MANIFEST_FILE
    if manifest.exists():
        have = json.loads(manifest.read_text()).get("params", {})
        diffs = _param_diffs(have, gen.params())
        if diffs:
            raise ConfigError(
                f"{root} holds a dataset made with other generation parameters than the "
                f"config's dataset section ({'; '.join(diffs)}): point dataset.dir elsewhere "
                "or make the config match the dataset"
            )
    else:
        log.info("generating the dataset: %s", cfg.command())
        generate_dataset(root, gen, workers=cfg.workers, progress=progress)
    return CempDataset(root)


def train_config(cfg: ExperimentConfig, model: str, *, variant=None, loss=None, seed=None):
    """The :class:`~rpnn.training.TrainConfig` an experiment trains ``model`` with.

    ``seed`` (a training seed, e.g. one of Tables 1-3's ``seeds``) replaces the preset's
    last, after ``train_overrides``; ``None`` keeps it.
    """
    from rpnn.training import load_preset

    base = load_preset(cfg.train_preset).override(model=model, variant=variant, loss=loss)
    base = base.override(**dict(cfg.train_overrides)) if cfg.train_overrides else base
    return base if seed is None else base.override(seed=int(seed))


def finished_run(out_dir, config, *, how_to_train: str, dataset_sha256: str | None = None) -> Path:
    """The best checkpoint of the finished run in ``out_dir``, which must be ``config``'s.

    Reads only: a run that another process trains (the training queue) is used once its
    ``config.json`` says every epoch is done, and is never trained or resumed here.

    Parameters
    ----------
    out_dir : path
        The run directory.
    config : TrainConfig
        The training config the run must have been made with.
    how_to_train : str
        The command that trains the run, quoted in the error message.
    dataset_sha256 : str, optional
        The dataset the run must have been trained on (its manifest's digest).

    Returns
    -------
    Path
        ``out_dir/best.safetensors``.

    Raises
    ------
    RunNotFinished
        No run there yet, a run still training, or one made with another config or
        dataset (the message names the differing fields).
    """
    from rpnn.training.rundir import read_run

    out = Path(out_dir)
    rec, have = read_run(out)
    if rec is None:
        raise RunNotFinished(
            f"{out} is not trained yet; train it with `{how_to_train}`", "not trained yet"
        )
    diffs = have.differences(config)
    if diffs:
        state = f"trained with another config ({', '.join(diffs)})"
        raise RunNotFinished(
            f"{out} was {state} than this row's: point the row's run elsewhere or make the "
            "config match the run", state
        )  # fmt: skip
    if dataset_sha256 and rec.get("dataset_sha256") not in (None, dataset_sha256):
        state = f"trained on another dataset (sha256 {rec['dataset_sha256'][:12]}…)"
        raise RunNotFinished(
            f"{out} was {state}, not the config's ({dataset_sha256[:12]}…): point "
            "dataset.dir at its dataset", state
        )  # fmt: skip
    done, total = int(rec.get("epoch", 0)), int(rec.get("epochs", config.epochs))
    best = out / "best.safetensors"
    if done < total or not best.is_file():
        state = f"still training ({done}/{total} epochs)"
        raise RunNotFinished(f"{out} is {state}; `{how_to_train}` finishes it", state)
    return best


def ensure_trained(data_dir, config, out_dir, *, progress: bool = True) -> Path:
    """Train ``config`` into ``out_dir`` unless a finished run with it is there.

    A finished run (``config.json`` with ``epoch == epochs`` and the same training
    config) is reused; a run that stopped after an epoch is resumed (``rpnn train
    --resume``); otherwise training starts fresh.

    Returns
    -------
    Path
        The run directory (its ``best.safetensors`` is the checkpoint).
    """
    from rpnn.training import train
    from rpnn.training.config import TrainConfig
    from rpnn.training.rundir import CONFIG, LAST_STATE

    out = Path(out_dir)
    rec_path = out / CONFIG
    if rec_path.is_file():
        rec = json.loads(rec_path.read_text())
        same = not TrainConfig.from_dict(rec["train"]).differences(config)
        if same and rec.get("epoch") == rec.get("epochs") == config.epochs:
            log.info("reusing the finished run %s", out)
            return out
        resume = same and (out / LAST_STATE).is_file()
    else:
        resume = False
    log.info("%s %s", "resuming" if resume else "training", out)
    train(data_dir, config, out, resume=resume, progress=progress)
    return out


def resolve_checkpoint(
    cfg: ExperimentConfig, model: str, source: str, *, run_name=None, variant=None, loss=None,
    seed=None, dataset=None, progress: bool = True,
) -> Path:  # fmt: skip
    """The checkpoint file of ``model`` described by ``source``.

    Parameters
    ----------
    cfg : ExperimentConfig
    model : str
        Model name (``rpnn``, ``unet``, ``need``, ``mpt``).
    source : str
        ``"bundled"``, ``"train"`` or a path (file or run directory).
    run_name : str, optional
        Run directory name under ``cfg.runs_root`` (default: ``model``).
    variant, loss : str, optional
        Training overrides for ``"train"``.
    seed : int, optional
        Training seed for ``"train"`` (default: the preset's).
    dataset : CempDataset, optional
        Training data for ``"train"``.

    Raises
    ------
    ModelUnavailable
        ``"bundled"`` for a model without bundled weights, or a missing path.
    """
    if source == "bundled":
        from rpnn import weights

        if model not in getattr(weights, "BUNDLED", {}):
            raise ModelUnavailable(f"no bundled {model} checkpoint yet")
        return Path(weights.bundled_checkpoint(model))
    if source == "train":
        if dataset is None:
            raise ConfigError("checkpoint: train needs the dataset")
        tc = train_config(cfg, model, variant=variant, loss=loss, seed=seed)
        run = ensure_trained(
            dataset.root, tc, cfg.runs_root / (run_name or model), progress=progress
        )
        return run / "best.safetensors"
    path = Path(source)
    if path.is_dir():
        path = path / "best.safetensors"
    if not path.is_file():
        raise ModelUnavailable(f"{model} checkpoint {source} does not exist")
    return path


def _display_path(path: Path) -> str:
    """``path`` relative to the working directory or the installed package, when inside."""
    import rpnn

    path = Path(path).resolve()
    for base, prefix in ((Path.cwd(), ""), (Path(rpnn.__file__).parent, "rpnn/")):
        if path.is_relative_to(base):
            return prefix + str(path.relative_to(base))
    return str(path)


def checkpoint_provenance(path: Path, info: dict | None = None,
                          runtime: dict | None = None) -> dict:  # fmt: skip
    """``path``, ``sha256``, model and training description of a checkpoint, and the
    ``runtime`` (``backend``, ``precision``, ``threads``) it runs with, when given."""
    d = {"path": _display_path(path), "sha256": sha256_file(path)}
    if info:
        for k in ("model", "loss", "resolution", "epoch", "dataset_sha256", "train"):
            if k in info:
                d[k] = info[k]
    if runtime:
        d.update(runtime)
    return d

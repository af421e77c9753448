"""The resume point of a training run: ``last.state.safetensors`` and its JSON copy.

One file holds everything ``--resume`` needs, so it is always consistent: the model
weights (keys ``model.*``), Adam's per-parameter tensors (``optimizer.<id>.<name>``), the
RNG states (``rng.torch``, ``rng.cuda.<i>``) and, in the file's metadata (key
``"rpnn_state"``), the optimiser's parameter groups, the scheduler and gradient-scaler
state and the loop state (epoch, iteration, best score, history) as JSON.
``last.state.json`` is a readable copy of that JSON. Both are written atomically
(:mod:`rpnn.fileio`), without pickle. The weights for inference are
:mod:`rpnn.models.checkpoint`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import torch

from rpnn.errors import CheckpointError
from rpnn.fileio import atomic_write_json
from rpnn.models.checkpoint import (
    FORMAT,
    FORMAT_VERSION,
    load_tensors,
    read_metadata,
    save_tensors,
    unwrap,
)

__all__ = [
    "LAST_STATE",
    "LAST_STATE_JSON",
    "STATE_KEY",
    "LoopState",
    "load_training_state",
    "read_training_state",
    "save_training_state",
]

LAST_STATE = "last.state.safetensors"
LAST_STATE_JSON = "last.state.json"

#: Metadata key of the JSON state inside ``last.state.safetensors``.
STATE_KEY = "rpnn_state"


@dataclass
class LoopState:
    """Where a run stands: the loop state saved after every epoch, restored on resume.

    Attributes
    ----------
    epoch : int
        Epochs done.
    iter : int
        Optimisation steps done (over all epochs).
    elapsed_s : float
        Training time so far (wall clock, summed over the run's sittings).
    best : dict
        ``{"epoch", "val_dice"}`` of the best validation so far (``None`` before one).
    history : list of dict
        One entry per epoch done (see :func:`rpnn.training.loop.train`).
    """

    epoch: int = 0
    iter: int = 0
    elapsed_s: float = 0.0
    best: dict = field(default_factory=lambda: {"epoch": None, "val_dice": None})
    history: list[dict] = field(default_factory=list)

    def to_json(self, **more) -> dict:
        """The ``extra`` of :func:`save_training_state`: these fields, then ``more``."""
        return {
            "epoch": self.epoch,
            "iter": self.iter,
            "elapsed_s": self.elapsed_s,
            "best": self.best,
            "history": self.history,
            **more,
        }

    @classmethod
    def from_json(cls, state: dict) -> LoopState:
        """The loop state in what :func:`load_training_state` returns."""
        return cls(
            int(state["epoch"]),
            int(state["iter"]),
            float(state["elapsed_s"]),
            dict(state["best"]),
            list(state["history"]),
        )


def _optimizer_parts(optimizer: torch.optim.Optimizer) -> tuple[dict, dict]:
    """The optimiser state split into tensors (for safetensors) and JSON."""
    sd = optimizer.state_dict()
    tensors: dict[str, torch.Tensor] = {}
    scalars: dict[str, dict] = {}
    for pid, entry in sd["state"].items():
        for name, value in entry.items():
            if torch.is_tensor(value):
                tensors[f"optimizer.{pid}.{name}"] = value
            else:
                scalars.setdefault(str(pid), {})[name] = value
    return tensors, {"param_groups": sd["param_groups"], "scalars": scalars}


def save_training_state(
    run_dir: str | Path,
    *,
    optimizer: torch.optim.Optimizer,
    scheduler,
    scaler=None,
    model: torch.nn.Module | None = None,
    extra: dict,
) -> None:
    """Write ``last.state.safetensors`` and its ``last.state.json`` copy, atomically.

    Parameters
    ----------
    run_dir : path
    model : nn.Module, optional
        Its ``state_dict`` is stored too (keys ``model.*``), so that the one file holds
        a consistent resume point even if an interruption hits between two file writes.
    optimizer : torch.optim.Optimizer
        Its per-parameter tensors go to the safetensors file, its parameter groups to JSON.
    scheduler : torch.optim.lr_scheduler.LRScheduler
        ``state_dict()`` must be JSON-ready (true of ``CosineAnnealingWarmRestarts``).
    scaler : torch.amp.GradScaler, optional
    extra : dict
        JSON-ready loop state (epoch, iteration, best score, history, ...).
    """
    run_dir = Path(run_dir)
    tensors, opt_json = _optimizer_parts(optimizer)
    if model is not None:
        tensors.update({f"model.{k}": v for k, v in unwrap(model).state_dict().items()})
    tensors["rng.torch"] = torch.get_rng_state()
    n_cuda = 0
    if torch.cuda.is_available() and torch.cuda.is_initialized():
        for i, s in enumerate(torch.cuda.get_rng_state_all()):
            tensors[f"rng.cuda.{i}"] = s
            n_cuda += 1
    state = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "optimizer": opt_json,
        "scheduler": scheduler.state_dict(),
        "scaler": scaler.state_dict() if scaler is not None else {},
        "rng_cuda_devices": n_cuda,
        **extra,
    }
    blob = json.dumps(state)
    save_tensors(run_dir / LAST_STATE, tensors, {"format": FORMAT, STATE_KEY: blob})
    atomic_write_json(run_dir / LAST_STATE_JSON, state, indent=1, sort_keys=False)


def read_training_state(run_dir: str | Path) -> dict:
    """The JSON part of ``last.state.safetensors`` (from the file's metadata).

    Raises
    ------
    CheckpointError
        A missing or corrupt file, or one without training state.
    """
    path = Path(run_dir) / LAST_STATE
    meta = read_metadata(path)
    if STATE_KEY not in meta:
        raise CheckpointError(f"{path} holds no rpnn training state; it cannot be resumed")
    return json.loads(meta[STATE_KEY])


def _load_model_weights(model: torch.nn.Module, tensors: dict, path: Path) -> None:
    """The ``model.*`` tensors into ``model``, ``strict=True``."""
    weights = {k[6:]: v for k, v in tensors.items() if k.startswith("model.")}
    if not weights:
        raise CheckpointError(f"{path} holds no model weights")
    try:
        unwrap(model).load_state_dict(weights, strict=True)
    except RuntimeError as exc:
        detail = "; ".join(ln.strip() for ln in str(exc).splitlines() if ln.strip())[:400]
        raise CheckpointError(f"{path} does not fit this model ({detail})") from None


def _load_optimizer(optimizer: torch.optim.Optimizer, opt: dict, tensors: dict, path) -> None:
    """The stored optimiser state (tensors + JSON part ``opt``) into ``optimizer``."""
    device = next(
        (p.device for g in optimizer.param_groups for p in g["params"]), torch.device("cpu")
    )
    per_param: dict[int, dict] = {}
    for key, value in tensors.items():
        if key.startswith("optimizer."):
            _, pid, name = key.split(".", 2)
            # Adam keeps "step" on the CPU unless capturable/fused; everything else follows
            # the parameters.
            per_param.setdefault(int(pid), {})[name] = value if name == "step" else value.to(device)
    for pid, entry in opt["scalars"].items():
        per_param.setdefault(int(pid), {}).update(entry)
    groups = opt["param_groups"]
    for g_new, g_old in zip(groups, optimizer.param_groups, strict=False):
        for k, v in g_new.items():
            if isinstance(g_old.get(k), tuple) and isinstance(v, list):
                g_new[k] = tuple(v)
    try:
        optimizer.load_state_dict({"state": per_param, "param_groups": groups})
    except (ValueError, KeyError, RuntimeError) as exc:
        raise CheckpointError(
            f"{path} does not fit this optimiser ({exc}); the run was made with another model"
        ) from None


def load_training_state(
    run_dir: str | Path,
    *,
    optimizer: torch.optim.Optimizer,
    scheduler,
    scaler=None,
    model: torch.nn.Module | None = None,
    restore_rng: bool = True,
) -> dict:
    """Restore what :func:`save_training_state` wrote; returns the whole JSON state.

    ``model`` (optional) gets the stored weights (``strict=True``); load them before
    building a :class:`~torch.nn.parallel.DistributedDataParallel` wrapper.

    Raises
    ------
    CheckpointError
        Missing/corrupt files, weights that do not fit ``model``, or an optimiser state
        that does not fit ``optimizer``.
    """
    path = Path(run_dir) / LAST_STATE
    state = read_training_state(run_dir)
    tensors = load_tensors(path)
    if model is not None:
        _load_model_weights(model, tensors, path)
    _load_optimizer(optimizer, state["optimizer"], tensors, path)
    scheduler.load_state_dict(state["scheduler"])
    if scaler is not None and state.get("scaler"):
        scaler.load_state_dict(state["scaler"])
    if restore_rng:
        torch.set_rng_state(tensors["rng.torch"])
        n = int(state.get("rng_cuda_devices", 0))
        if n and torch.cuda.is_available() and torch.cuda.device_count() >= n:
            torch.cuda.set_rng_state_all([tensors[f"rng.cuda.{i}"] for i in range(n)])
    return state

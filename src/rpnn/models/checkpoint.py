"""Model weights without pickle: ``safetensors`` tensors with a self-describing header.

A weights file holds a model's ``state_dict`` and, in its safetensors metadata (key
``"rpnn"``), the run description as JSON: the model config, loss, resolution, encoding,
dataset hash, epoch and metrics. A lone ``.safetensors`` file is therefore enough to
rebuild the network: :func:`load_model` reads the description, builds the model it names
with :func:`~rpnn.models.build_model` and loads the weights with ``strict=True``. A
training run directory holds two such files, ``best.safetensors`` and
``last.safetensors``, and the run's ``config.json`` (the same description), which
:func:`read_info` falls back to for a weights file without metadata.

This is what inference needs; the state to resume training (optimiser, scheduler, RNG)
is :mod:`rpnn.training.resume`. This module imports only torch, safetensors and the
model and I/O layers of rpnn. Every file is written atomically (:mod:`rpnn.fileio`).

Examples
--------
>>> model, info = load_model("runs/rpnn-cpu")  # doctest: +SKIP
>>> info["model"]["name"], info["resolution"], info["metrics"]["val_dice"]  # doctest: +SKIP
('rpnn', 128, 0.87)
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file

from rpnn.errors import CheckpointError, RpnnError
from rpnn.fileio import atomic_output
from rpnn.models.base import ModelConfig
from rpnn.models.registry import build_model

__all__ = [
    "BEST",
    "CONFIG",
    "FORMAT",
    "FORMAT_VERSION",
    "INFO_KEY",
    "LAST",
    "CheckpointError",
    "load_model",
    "load_tensors",
    "load_weights",
    "read_info",
    "read_metadata",
    "save_tensors",
    "save_weights",
    "unwrap",
]

#: Weights of a run directory: the best validation Dice, and the latest epoch.
BEST = "best.safetensors"
LAST = "last.safetensors"
#: The run description beside the weights in a run directory.
CONFIG = "config.json"

#: Metadata key of the run description inside a weights file.
INFO_KEY = "rpnn"
#: ``"format"`` / ``"format_version"`` metadata of every rpnn safetensors file.
FORMAT = "rpnn-checkpoint"
FORMAT_VERSION = 1


# ---------------------------------------------------------------------- safetensors files


def unwrap(model: torch.nn.Module) -> torch.nn.Module:
    """The model inside a :class:`~torch.nn.parallel.DistributedDataParallel` wrapper."""
    from torch.nn.parallel import DistributedDataParallel

    return model.module if isinstance(model, DistributedDataParallel) else model


def save_tensors(
    path: str | Path, tensors: Mapping[str, torch.Tensor], metadata: Mapping[str, str]
) -> None:
    """Write ``tensors`` (moved to the CPU) and string ``metadata`` to ``path`` atomically.

    Tensors that share storage (tied weights, views) are copied: safetensors refuses
    shared storage.
    """
    out: dict[str, torch.Tensor] = {}
    seen: set[int] = set()
    for k, v in tensors.items():
        t = v.detach().to("cpu").contiguous()
        if t.numel() and t.data_ptr() in seen:
            t = t.clone()
        if t.numel():
            seen.add(t.data_ptr())
        out[k] = t
    with atomic_output(path) as tmp:
        save_file(out, str(tmp), metadata=dict(metadata))


def read_metadata(path: str | Path) -> dict[str, str]:
    """The string metadata of a safetensors file.

    Raises
    ------
    CheckpointError
        The file is missing, or not a readable safetensors file.
    """
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"checkpoint {path} does not exist")
    try:
        with safe_open(str(path), framework="pt") as fh:
            return dict(fh.metadata() or {})
    except Exception as exc:  # safetensors raises its own error types for bad headers
        raise CheckpointError(
            f"{path} is not a readable safetensors file ({exc}); it may be truncated or "
            "corrupt: use another checkpoint (best/last) or retrain"
        ) from None


def load_tensors(path: str | Path, device: str | torch.device = "cpu") -> dict[str, torch.Tensor]:
    """Every tensor of a safetensors file, on ``device``.

    Raises
    ------
    CheckpointError
        The file is not a readable safetensors file.
    """
    try:
        return load_file(str(path), device=str(device))
    except Exception as exc:
        raise CheckpointError(
            f"{path} is not a readable safetensors file ({exc}); it may be truncated or corrupt"
        ) from None


# ---------------------------------------------------------------------- weights


def save_weights(path: str | Path, model: torch.nn.Module, info: dict) -> None:
    """Write a model's ``state_dict`` with ``info`` (JSON) in the metadata, atomically.

    Parameters
    ----------
    path : path
        Target ``.safetensors`` file.
    model : nn.Module
        The network (a :class:`~torch.nn.parallel.DistributedDataParallel` wrapper is
        unwrapped).
    info : dict
        JSON-ready description; must contain ``"model"`` (a
        :meth:`ModelConfig.to_dict <rpnn.models.base.ModelConfig.to_dict>`).
    """
    if "model" not in info:
        raise ValueError("info must contain the model config under 'model'")
    meta = {"format": FORMAT, "format_version": str(FORMAT_VERSION), INFO_KEY: json.dumps(info)}
    save_tensors(path, unwrap(model).state_dict(), meta)


def read_info(path: str | Path) -> dict:
    """The run description stored in a weights file (or its run's ``config.json``).

    Raises
    ------
    CheckpointError
        Missing or corrupt file, or no description in it nor a ``config.json`` beside it.
    """
    path = Path(path)
    meta = read_metadata(path)
    if INFO_KEY in meta:
        try:
            return json.loads(meta[INFO_KEY])
        except json.JSONDecodeError as exc:
            raise CheckpointError(f"{path}: its rpnn metadata is not valid JSON ({exc})") from None
    config = path.parent / CONFIG
    if config.is_file():
        try:
            return json.loads(config.read_text())
        except json.JSONDecodeError as exc:
            raise CheckpointError(f"{config} is not valid JSON ({exc})") from None
    raise CheckpointError(
        f"{path} is a safetensors file but not an rpnn checkpoint (no model description in "
        f"its metadata and no {CONFIG} beside it)"
    )


def load_weights(model: torch.nn.Module, path: str | Path) -> None:
    """Load a weights file into ``model`` with ``strict=True``.

    Raises
    ------
    CheckpointError
        Missing/corrupt file, or weights that do not fit the model (names or shapes).
    """
    path = Path(path)
    read_metadata(path)
    target = unwrap(model)
    device = next(iter(target.parameters()), torch.empty(0)).device
    state = load_tensors(path, device)
    try:
        target.load_state_dict(state, strict=True)
    except RuntimeError as exc:
        lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
        detail = "; ".join(lines[:3])[:400]
        raise CheckpointError(
            f"{path} does not fit this model ({detail}); was it trained with another model, "
            "width or variant?"
        ) from None


def _weights_file(path_or_run_dir: str | Path, which: str) -> Path:
    """The weights file itself, or ``RUN/<which>.safetensors`` of a run directory."""
    p = Path(path_or_run_dir)
    if p.is_dir():
        f = p / f"{which}.safetensors"
        if not f.is_file():
            have = sorted(x.name for x in p.glob("*.safetensors") if ".state." not in x.name)
            hint = f"it has {', '.join(have)}" if have else "it holds no checkpoint yet"
            raise CheckpointError(f"{p} has no {f.name} ({hint}); `rpnn train --out` writes one")
        return f
    if not p.exists():
        from rpnn.weights import BUNDLED

        raise CheckpointError(
            f"checkpoint {p} does not exist (give a .safetensors file, a run directory or a "
            f"bundled model: {', '.join(BUNDLED)})"
        )
    return p


def load_model(
    path_or_run_dir: str | Path, *, which: str = "best", device: str | torch.device = "cpu"
) -> tuple[torch.nn.Module, dict]:
    """Rebuild a trained model from a checkpoint, without pickle.

    Parameters
    ----------
    path_or_run_dir : path
        A weights ``.safetensors`` file or a run directory.
    which : {"best", "last"}
        Which checkpoint of a run directory.
    device : str or torch.device
        Where the model goes.

    Returns
    -------
    model : nn.Module
        In eval mode, on ``device``.
    info : dict
        The run description: ``model``, ``loss``, ``resolution``, ``encoding``,
        ``dataset_sha256``, ``rpnn_version``, ``epoch``, ``metrics``, ``train``, ...

    Raises
    ------
    CheckpointError
        Missing or corrupt file, not an rpnn checkpoint, unknown model, or weights that
        do not fit the described model.
    """
    path = _weights_file(path_or_run_dir, which)
    info = read_info(path)
    try:
        config = ModelConfig.from_dict(info["model"])
    except (KeyError, TypeError, ValueError, RpnnError) as exc:
        raise CheckpointError(
            f"{path}: bad model description {info.get('model')!r} ({exc})"
        ) from None
    try:
        model = build_model(config)
    except (ValueError, KeyError, RpnnError) as exc:
        raise CheckpointError(
            f"{path} needs model {config.name!r}, which cannot be built: {exc}"
        ) from None
    model.to(device)
    load_weights(model, path)
    model.eval()
    return model, info

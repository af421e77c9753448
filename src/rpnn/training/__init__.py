"""Training region-prediction models: losses, the loop, run directories, presets.

* :mod:`rpnn.training.losses` -- purity-weighted BCE, Dice, purity, deep supervision,
  the hybrid loss and the named presets of the paper's Table 2 (a package: terms,
  config, presets, total).
* The region metrics (Dice, IoU, precision, recall, path coverage, connectivity) are
  :mod:`rpnn.metrics`, one layer down, shared with the evaluation.
* :mod:`rpnn.training.config` -- :class:`TrainConfig` and the YAML presets
  (``configs/train/cpu.yaml``, ``paper.yaml``).
* :mod:`rpnn.training.loop` -- :func:`train` (Adam + cosine warm restarts, validation
  Dice, resume, CUDA + AMP, ``torchrun`` DDP, see :mod:`rpnn.training.distributed`),
  its epoch and step loop in one function.
* :mod:`rpnn.training.prepare` -- the loop's set-up: datasets, model, optimiser,
  loaders, the per-epoch seeds.
* :mod:`rpnn.training.rundir` -- what a run directory holds (best/last weights, resume
  point, ``config.json``, logs) and when a run may start or resume in it.
* :mod:`rpnn.training.resume` -- the resume point (optimiser, scheduler, RNG states,
  the loop state).
* :mod:`rpnn.training.logs` -- ``log.csv`` and TensorBoard.

The weights themselves (save, load, :func:`load_model`) are
:mod:`rpnn.models.checkpoint`; ``load_model``, ``read_info`` and ``CheckpointError``
are re-exported here. The names below load their module on first use, so importing one
submodule (e.g. the losses) does not load the loop, the data loaders or DDP.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from rpnn.errors import CheckpointError
    from rpnn.models.checkpoint import load_model, read_info
    from rpnn.training.config import TrainConfig, list_presets, load_preset
    from rpnn.training.loop import TrainingError, train

#: Public name -> the module that defines it.
_EXPORTS = {
    "CheckpointError": "rpnn.errors",
    "TrainConfig": "rpnn.training.config",
    "TrainingError": "rpnn.training.loop",
    "list_presets": "rpnn.training.config",
    "load_model": "rpnn.models.checkpoint",
    "load_preset": "rpnn.training.config",
    "read_info": "rpnn.models.checkpoint",
    "train": "rpnn.training.loop",
}

__all__ = [
    "CheckpointError",
    "TrainConfig",
    "TrainingError",
    "list_presets",
    "load_model",
    "load_preset",
    "read_info",
    "train",
]


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'rpnn.training' has no attribute {name!r}")
    value = getattr(importlib.import_module(_EXPORTS[name]), name)
    globals()[name] = value  # later look-ups skip this function
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})

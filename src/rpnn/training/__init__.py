"""Training region-prediction models: losses, metrics, the loop, run directories, presets.

* :mod:`rpnn.training.losses` -- purity-weighted BCE, Dice, purity, deep supervision,
  the hybrid loss and the named presets of the paper's Table 2.
* :mod:`rpnn.training.metrics` -- Dice, IoU, precision, recall, path coverage,
  connectivity on boolean masks.
* :mod:`rpnn.training.config` -- :class:`TrainConfig` and the YAML presets
  (``configs/train/cpu.yaml``, ``paper.yaml``).
* :mod:`rpnn.training.loop` -- :func:`train` (Adam + cosine warm restarts, validation
  Dice, resume, CUDA + AMP, ``torchrun`` DDP, see :mod:`rpnn.training.distributed`).
* :mod:`rpnn.training.rundir` -- what a run directory holds (best/last weights, resume
  point, ``config.json``, logs) and when a run may start or resume in it.
* :mod:`rpnn.training.resume` -- the resume point (optimiser, scheduler, RNG states).
* :mod:`rpnn.training.logs` -- ``log.csv`` and TensorBoard.

The weights themselves (save, load, :func:`load_model`) are
:mod:`rpnn.models.checkpoint`; ``load_model``, ``read_info`` and ``CheckpointError``
are re-exported here."""

from rpnn.errors import CheckpointError
from rpnn.models.checkpoint import load_model, read_info
from rpnn.training.config import TrainConfig, list_presets, load_preset
from rpnn.training.loop import TrainingError, train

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

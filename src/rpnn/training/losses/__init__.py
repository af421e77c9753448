"""The hybrid loss of RPNN (paper §3.2, Eq. 4-9), its Table 2 ablations and MPT's loss.

* :mod:`~rpnn.training.losses.terms` -- the terms (purity, weighted BCE, Dice, purity
  loss, deep supervision, MPT's patch loss) and the decisions the paper leaves open.
* :mod:`~rpnn.training.losses.config` -- :class:`LossConfig`, the weights of the terms.
* :mod:`~rpnn.training.losses.presets` -- :data:`LOSS_PRESETS`, one per row of Table 2,
  the loss-balance ablations and ``mpt``; :func:`loss_preset`.
* :mod:`~rpnn.training.losses.total` -- :func:`total_loss`, the configured sum.

Every name is importable from here, as it was when this package was one module.

Examples
--------
>>> import torch
>>> from rpnn.training.losses import total_loss
>>> target = torch.zeros(1, 1, 8, 8)
>>> loss, terms = total_loss(torch.full((1, 1, 8, 8), -20.0), target, "bce+dice")
>>> sorted(terms), terms["total"] < 1e-6  # a confident, correct "no region"
(['bce', 'dice', 'total'], True)
"""

from __future__ import annotations

from rpnn.training.losses.config import SIDE_TERMS, LossConfig
from rpnn.training.losses.presets import LOSS_PRESETS, loss_preset
from rpnn.training.losses.terms import (
    LABEL_POOLING,
    POOLINGS,
    PURITY_KERNEL,
    bce,
    deep_supervision_loss,
    deep_supervision_weights,
    dice_loss,
    downsample_label,
    patch_labels,
    patch_loss,
    purity,
    purity_loss,
    purity_weights,
    weighted_bce,
)
from rpnn.training.losses.total import total_loss

__all__ = [
    "LABEL_POOLING",
    "LOSS_PRESETS",
    "POOLINGS",
    "PURITY_KERNEL",
    "SIDE_TERMS",
    "LossConfig",
    "bce",
    "deep_supervision_loss",
    "deep_supervision_weights",
    "dice_loss",
    "downsample_label",
    "loss_preset",
    "patch_labels",
    "patch_loss",
    "purity",
    "purity_loss",
    "purity_weights",
    "total_loss",
    "weighted_bce",
]

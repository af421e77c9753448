"""The configured loss: :func:`total_loss` (the hybrid loss of Eq. 9 by default).

It sums the terms of :mod:`rpnn.training.losses.terms` with the weights of a
:class:`~rpnn.training.losses.config.LossConfig`, in float32 with autocast off, sharing
the work the terms have in common (one sigmoid and one purity convolution per level).
How the paper's open points are settled (per-level loss of deep supervision, ``Π^l``,
reductions) is written in :mod:`rpnn.training.losses.terms`.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import Tensor

from rpnn.errors import ConfigError
from rpnn.models.base import SegOutput
from rpnn.training.losses.config import LossConfig
from rpnn.training.losses.presets import LOSS_PRESETS, loss_preset
from rpnn.training.losses.terms import (
    _KP_SUM,
    _check_pair,
    bce,
    deep_supervision_loss,
    dice_loss,
    patch_loss,
    purity,
    weighted_bce,
)

__all__ = ["total_loss"]


def _pixel_terms(
    logits: Tensor, target: Tensor, terms: Sequence[str], config: LossConfig
) -> dict[str, Tensor]:
    """The pixel terms of one level, sharing work: one sigmoid, and one purity
    convolution of label and prediction stacked on the batch axis serves both the wBCE
    weights (detached) and the purity loss (Eq. 5, 7)."""
    prob = torch.sigmoid(logits)
    diff = None
    if "wbce" in terms or "purity" in terms:
        psi_target, psi_prob = purity(torch.cat([target, prob])).split(target.shape[0])
        diff = psi_target - psi_prob
    out: dict[str, Tensor] = {}
    for t in terms:
        if t == "wbce":
            w = diff.detach().abs() + config.sigma_smoothing
            out[t] = weighted_bce(logits, target, w)
        elif t == "bce":
            out[t] = bce(logits, target)
        elif t == "dice":
            out[t] = dice_loss(prob, target, config.dice_eps)
        elif t == "purity":
            out[t] = diff.abs().mean() / _KP_SUM
        else:  # pragma: no cover - guarded by LossConfig
            raise ConfigError(f"unknown loss term {t!r}")
    return out


def _check_side_sizes(side: Sequence[Tensor], min_size: int) -> None:
    if not any(min(s.shape[-2:]) >= min_size for s in side):
        sizes = ", ".join("x".join(map(str, s.shape[-2:])) for s in side)
        raise ConfigError(
            f"the loss supervises side outputs of at least {min_size} px but this model's "
            f"are {sizes}: train at a larger resolution or with another loss preset"
        )


def total_loss(
    output: SegOutput | Tensor,
    target: Tensor,
    config: LossConfig | str = LOSS_PRESETS["hybrid"],
    pooling: str = "max",
) -> tuple[Tensor, dict[str, float]]:
    """The configured loss and the value of each term.

    Parameters
    ----------
    output : SegOutput (or a logits Tensor of shape (B, 1, H, W))
        The model's prediction; ``side`` is used for deep supervision, ``patch_logits``
        for the patch loss.
    target : Tensor of shape (B, 1, H, W), float (or bool) in {0, 1}
        Region label at the model's resolution.
    config : LossConfig or str
        Term weights, or a :data:`LOSS_PRESETS` name.
    pooling : {"max", "mean"}
        How deep supervision pools the label to each side output
        (:func:`~rpnn.training.losses.terms.downsample_label`;
        :data:`~rpnn.training.losses.terms.LABEL_POOLING` gives the one matching a label
        rule).

    Returns
    -------
    loss : Tensor, scalar
        ``Σ weight_k · term_k`` over the enabled terms (float32, differentiable).
    terms : dict of str to float
        The *unweighted* value of each computed term (``wbce``, ``bce``, ``dice``,
        ``purity``, ``sup``, ``patch``) and ``total`` (the weighted sum), for logging.
        ``sup`` is absent for a model without side outputs.

    Raises
    ------
    ConfigError
        If the patch loss is enabled and the output has no ``patch_logits``, or no side
        output reaches ``side_min_size``.
    """
    config = loss_preset(config)
    if isinstance(output, Tensor):
        output = SegOutput(output)
    logits = output.logits
    _check_pair(logits, target, "logits", "target")
    weights = config.weights()
    with torch.autocast(device_type=logits.device.type, enabled=False):
        logits = logits.float()
        target = target.to(device=logits.device, dtype=torch.float32)
        pixel = [t for t in ("wbce", "bce", "dice", "purity") if t in weights]
        values = _pixel_terms(logits, target, pixel, config)
        if "sup" in weights and output.side:
            _check_side_sizes(output.side, config.side_min_size)

            def level(s: Tensor, t: Tensor) -> Tensor:
                return sum(_pixel_terms(s, t, config.side_terms, config).values())

            values["sup"] = deep_supervision_loss(
                [s.float() for s in output.side],
                target,
                level,
                pooling,
                normalise=config.sup_normalise,
                min_size=config.side_min_size,
            )
        if "patch" in weights:
            if output.patch_logits is None:
                raise ConfigError(
                    "the patch loss needs a model with patch logits (MPT); "
                    "use another loss preset for this model"
                )
            values["patch"] = patch_loss(output.patch_logits.float(), target)
        loss = None
        for name, value in values.items():
            term = weights[name] * value
            loss = term if loss is None else loss + term
    log = {name: float(v.detach()) for name, v in values.items()}
    log["total"] = float(loss.detach())
    return loss, log

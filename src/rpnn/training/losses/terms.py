"""The terms of RPNN's hybrid loss (paper §3.2, Eq. 4-8) and what the paper leaves open.

All tensors are batches of single-channel maps of shape ``(B, 1, H, W)``; ``target`` is
the region label in ``{0, 1}`` (float), ``logits`` are pre-sigmoid scores and ``prob``
is ``sigmoid(logits)``.

Terms
-----
purity ``Ψ``
    :func:`purity`: convolution with the kernel ``k_p = [[1,1,1],[1,0,1],[1,1,1]]``, the
    number (or, for a probability map, the expected number) of positive pixels among the
    eight neighbours, in ``[0, 8]``.
purity weights (Eq. 5)
    :func:`purity_weights`: ``w = |Ψ(P) - Ψ(P̂)| + σ_smoothing``.
weighted BCE (Eq. 4)
    :func:`weighted_bce`: pixel-wise BCE weighted by ``w``, computed from logits.
Dice (Eq. 6)
    :func:`dice_loss`: soft Dice loss per sample, averaged over the batch.
purity loss (Eq. 7)
    :func:`purity_loss`: ``|Ψ(P) - Ψ(P̂)|`` averaged over pixels and divided by 8.
deep supervision (Eq. 8)
    :func:`deep_supervision_loss`: ``Σ_l β_l L(Π^l(P), P̂_l)``, ``β_l = 2^{-(l-1)}``.
MPT's patch loss
    :func:`patch_loss`: BCE of patch logits against :func:`patch_labels`.
hybrid (Eq. 9)
    :func:`rpnn.training.losses.total.total_loss`: ``L_wBCE + L_Dice + α L_p + L_sup``,
    or any weighted combination given by a
    :class:`~rpnn.training.losses.config.LossConfig`;
    :data:`~rpnn.training.losses.presets.LOSS_PRESETS` has one per row of the paper's
    Table 2, MPT's patch loss and the loss-balance ablations of issue #15
    (``hybrid-sup-norm``, ``hybrid-sup-half``, ``hybrid-alpha8``, ``hybrid-sup16``).

Decisions the paper leaves open
-------------------------------
* **Border of the purity convolution**: zero padding, i.e. everything outside the map
  counts as "not region". The region never extends past the map, and both ``Ψ(P)`` and
  ``Ψ(P̂)`` are padded the same way, so the padding adds no difference of its own.
* **Weights are detached** from the autograd graph (``detach=True``): like a class or
  focal weight, ``w`` says *where* to look, and is not itself optimised; letting the
  gradient flow through ``w`` would reward the network for *raising* the weight of
  pixels it gets wrong. The gradient of ``|Ψ - Ψ̂|`` reaches the network through the
  purity loss instead.
* **Reductions** are means, not the paper's sums: wBCE is averaged over all ``B·H·W``
  pixels (the paper's per-map sum is this mean times ``H·W``) and the purity loss is
  averaged over pixels and divided by ``8 = sum(k_p)``, so it lies in ``[0, 1]``. Every
  term is then of order 1 and independent of the resolution, and the weights of Eq. 9
  keep the same meaning at 64, 128 and 256 px.
* ``σ_smoothing = 1`` (the paper gives no value): a pixel whose neighbourhood is
  predicted perfectly keeps plain BCE's weight 1, the hardest pixels weigh up to 9.
* ``α = 1`` (the paper gives no value): with the normalisation above the purity loss is
  at most the mean absolute error ``mean |P - P̂|`` (triangle inequality), i.e. of the
  size of the other terms. ``α = 8`` (preset ``hybrid-alpha8``) scored about 2 Dice
  points lower at ``cpu`` scale (BENCHMARKS.md).
* **Dice smoothing** ``eps = 1`` in numerator and denominator (soft Dice); identical
  masks give exactly 0 and two empty masks give 0, not ``0/0``.
* **Π^l** follows the run's label rule (:data:`rpnn.maps.encoding.LABEL_RULES`): for
  soft labels ``adaptive_avg_pool2d`` (the share of the block in the region, which for
  the label pyramid equals area-resampling the map-resolution region), for max-pooled
  labels ``adaptive_max_pool2d`` ("any region pixel in the block"); nearest-neighbour
  would drop one-pixel-wide parts of the region. ``pooling`` of
  :func:`~rpnn.training.losses.total.total_loss`.
* **Per-level loss of deep supervision**: the same pixel losses as the row it belongs
  to, without the purity loss: ``wBCE + Dice`` for the ``wbce`` rows (the default),
  ``BCE + Dice`` for the ``bce`` rows. The levels are summed with ``β_l`` as in Eq. 8
  (``Σ β_l = 1.875``), not renormalised, with weight 1 in Eq. 9, every side output
  included (at 128 px input the coarsest is 8 x 8). Models without side outputs simply
  have no ``sup`` term. The alternatives (β renormalised, ``L_sup`` weighted 0.5, side
  outputs of at least 16 px only, α = 8) are
  :class:`~rpnn.training.losses.config.LossConfig` fields and presets.
  In their ablation (BENCHMARKS.md, "Loss balance and marker size") none beat the
  paper's form by more than the seed noise.
* **Table 2 and deep supervision**: every Table 2 row is trained on RPNN, which has the
  deep-supervision module, and Eq. 9 includes ``L_sup``; so every preset keeps it on
  and the rows differ only in the terms the table names.
* Losses are computed in float32 with autocast disabled (safe under mixed precision).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import torch
from torch import Tensor
from torch.nn import functional as F

__all__ = [
    "LABEL_POOLING",
    "POOLINGS",
    "PURITY_KERNEL",
    "bce",
    "deep_supervision_loss",
    "deep_supervision_weights",
    "dice_loss",
    "downsample_label",
    "patch_labels",
    "patch_loss",
    "purity",
    "purity_loss",
    "purity_weights",
    "weighted_bce",
]

PURITY_KERNEL = ((1.0, 1.0, 1.0), (1.0, 0.0, 1.0), (1.0, 1.0, 1.0))
"""The paper's purity kernel ``k_p`` (3 x 3, zero centre)."""

_KP_SUM = 8.0


def _check_map(t: Tensor, name: str) -> None:
    if t.dim() != 4 or t.shape[1] != 1:
        raise ValueError(f"{name} must have shape (B, 1, H, W), got {tuple(t.shape)}")


def _check_pair(a: Tensor, b: Tensor, na: str, nb: str) -> None:
    _check_map(a, na)
    if a.shape != b.shape:
        raise ValueError(
            f"{na} and {nb} must have the same shape, got {tuple(a.shape)} and {tuple(b.shape)}"
        )


# --------------------------------------------------------------------------- pure terms


def purity(p: Tensor) -> Tensor:
    """Purity matrix ``Ψ(P)``: the (expected) count of positive eight-neighbours.

    Parameters
    ----------
    p : Tensor of shape (B, 1, H, W), float
        A label in ``{0, 1}`` or a probability map in ``[0, 1]``.

    Returns
    -------
    Tensor of shape (B, 1, H, W)
        ``conv2d(p, k_p)`` with zero padding (outside the map counts as 0), values in
        ``[0, 8]``.

    Examples
    --------
    >>> import torch
    >>> purity(torch.ones(1, 1, 3, 3))[0, 0].tolist()
    [[3.0, 5.0, 3.0], [5.0, 8.0, 5.0], [3.0, 5.0, 3.0]]
    """
    _check_map(p, "p")
    k = torch.tensor(PURITY_KERNEL, dtype=p.dtype, device=p.device).view(1, 1, 3, 3)
    return F.conv2d(p, k, padding=1)


def purity_weights(
    target: Tensor, prob: Tensor, sigma_smoothing: float = 1.0, detach: bool = True
) -> Tensor:
    """Pixel weights of the weighted BCE (Eq. 5): ``|Ψ(P) - Ψ(P̂)| + σ_smoothing``.

    Parameters
    ----------
    target : Tensor of shape (B, 1, H, W), float in {0, 1}
    prob : Tensor of shape (B, 1, H, W), float in [0, 1]
    sigma_smoothing : float
        Constant added so that no weight is 0 (default 1: plain BCE's weight where the
        neighbourhood is predicted perfectly).
    detach : bool
        Cut the weights from the autograd graph (default; see the module notes).

    Returns
    -------
    Tensor of shape (B, 1, H, W), values in ``[σ, 8 + σ]``
    """
    _check_pair(target, prob, "target", "prob")
    if detach:
        prob = prob.detach()
    return (purity(target) - purity(prob)).abs() + sigma_smoothing


def weighted_bce(logits: Tensor, target: Tensor, weights: Tensor | None = None) -> Tensor:
    """Purity-weighted binary cross entropy (Eq. 4), from logits, mean over pixels.

    ``mean_{b,i,j} -w_ij [P_ij log σ(z_ij) + (1 - P_ij) log(1 - σ(z_ij))]``, computed
    with the log-sum-exp form of :func:`torch.nn.functional.binary_cross_entropy_with_logits`
    (stable for any logit). The paper's per-map sum equals this mean times ``H·W``.

    Parameters
    ----------
    logits : Tensor of shape (B, 1, H, W)
    target : Tensor of shape (B, 1, H, W), float in {0, 1}
    weights : Tensor of shape (B, 1, H, W) or None
        Pixel weights (e.g. :func:`purity_weights`); ``None`` gives plain BCE.

    Returns
    -------
    Tensor, scalar
    """
    _check_pair(logits, target, "logits", "target")
    if weights is not None and weights.shape != logits.shape:
        raise ValueError(
            f"weights must have shape {tuple(logits.shape)}, got {tuple(weights.shape)}"
        )
    return F.binary_cross_entropy_with_logits(logits, target, weight=weights, reduction="mean")


def bce(logits: Tensor, target: Tensor) -> Tensor:
    """Plain binary cross entropy from logits, mean over pixels (Table 2's ``L_BCE``)."""
    return weighted_bce(logits, target, None)


def dice_loss(prob: Tensor, target: Tensor, eps: float = 1.0) -> Tensor:
    """Soft Dice loss (Eq. 6), per sample, averaged over the batch.

    ``1 - (2 Σ P P̂ + eps) / (Σ P + Σ P̂ + eps)`` with sums over one sample's pixels.

    Parameters
    ----------
    prob : Tensor of shape (B, 1, H, W), float in [0, 1]
    target : Tensor of shape (B, 1, H, W), float in {0, 1}
    eps : float
        Smoothing (default 1): two empty masks give 0 instead of ``0 / 0``.

    Returns
    -------
    Tensor, scalar in ``[0, 1)``
    """
    _check_pair(prob, target, "prob", "target")
    inter = (prob * target).sum(dim=(1, 2, 3))
    denom = prob.sum(dim=(1, 2, 3)) + target.sum(dim=(1, 2, 3))
    return (1.0 - (2.0 * inter + eps) / (denom + eps)).mean()


def purity_loss(prob: Tensor, target: Tensor) -> Tensor:
    """Purity loss (Eq. 7): ``mean |Ψ(P) - Ψ(P̂)| / 8``, in ``[0, 1]``.

    The paper's per-map sum, divided by ``8 H W`` (see the module notes); the gradient
    flows through ``Ψ(P̂)``.

    Parameters
    ----------
    prob : Tensor of shape (B, 1, H, W), float in [0, 1]
    target : Tensor of shape (B, 1, H, W), float in {0, 1}

    Returns
    -------
    Tensor, scalar
    """
    _check_pair(prob, target, "prob", "target")
    return (purity(target) - purity(prob)).abs().mean() / _KP_SUM


#: ``Π^l`` of each pooling rule: the label's share of the block, or its maximum.
POOLINGS = {"mean": F.adaptive_avg_pool2d, "max": F.adaptive_max_pool2d}
#: The pooling that matches each label rule of :data:`rpnn.maps.encoding.LABEL_RULES`.
LABEL_POOLING = {"soft": "mean", "max": "max"}


def downsample_label(target: Tensor, size: Sequence[int], pooling: str = "max") -> Tensor:
    """``Π^l``: the label at a side output's size.

    Parameters
    ----------
    target : Tensor of shape (B, 1, H, W), float in [0, 1]
    size : (h, w)
    pooling : {"max", "mean"}
        "Any region pixel in the block" (max-pooled labels) or the block's mean (soft
        labels): :data:`POOLINGS`.

    Returns
    -------
    Tensor of shape (B, 1, h, w)
    """
    _check_map(target, "target")
    h, w = int(size[0]), int(size[1])
    if (h, w) == tuple(target.shape[-2:]):
        return target
    return POOLINGS[pooling](target, (h, w))


def deep_supervision_weights(n: int, normalise: bool = False) -> list[float]:
    """``β_l = 2^{-(l-1)}`` for ``l = 1 ... n`` (Eq. 8): ``[1, 0.5, 0.25, 0.125]`` for 4.

    With ``normalise`` the weights are divided by their sum (``[8, 4, 2, 1] / 15`` for 4).
    """
    betas = [2.0 ** (-(level - 1)) for level in range(1, n + 1)]
    if normalise:
        total = sum(betas)
        betas = [b / total for b in betas]
    return betas


def deep_supervision_loss(
    side_logits: Sequence[Tensor],
    target: Tensor,
    base_loss: Callable[[Tensor, Tensor], Tensor],
    pooling: str = "max",
    normalise: bool = False,
    min_size: int = 0,
) -> Tensor:
    """Deep supervision (Eq. 8): ``Σ_l β_l · base_loss(P̂_l, Π^l(P))``.

    Parameters
    ----------
    side_logits : sequence of Tensor of shape (B, 1, H_l, W_l)
        Side-output logits in the order ``l = 1, 2, ...`` (finest first; RPNN has
        ``H_l = H / 2^l``, but any sizes work).
    target : Tensor of shape (B, 1, H, W), float in {0, 1}
    base_loss : callable ``(logits, target) -> scalar Tensor``
        The per-level loss (e.g. wBCE + Dice at that level).
    pooling : {"max", "mean"}
        ``Π^l`` (:func:`downsample_label`).
    normalise : bool
        Divide the ``β_l`` of the levels used by their sum (:func:`deep_supervision_weights`).
    min_size : int
        Use only the side outputs whose shorter side has at least this many pixels; each
        keeps the ``β_l`` of its level ``l`` (before ``normalise``). 0 = all of them.

    Returns
    -------
    Tensor, scalar

    Raises
    ------
    ValueError
        No side output, or none of at least ``min_size`` pixels.
    """
    _check_map(target, "target")
    if len(side_logits) == 0:
        raise ValueError("deep supervision needs at least one side output")
    levels = [
        (beta, s)
        for beta, s in zip(deep_supervision_weights(len(side_logits)), side_logits)
        if min(s.shape[-2:]) >= min_size
    ]
    if not levels:
        raise ValueError(
            f"no side output has both sides >= {min_size} px (sizes "
            f"{[tuple(s.shape[-2:]) for s in side_logits]}); train at a larger resolution "
            "or with a loss preset without a side-output size limit"
        )
    if normalise:
        scale = 1.0 / sum(beta for beta, _ in levels)
        levels = [(beta * scale, s) for beta, s in levels]
    total = None
    label = target
    for beta, s in levels:
        _check_map(s, "side output")
        if s.shape[0] != target.shape[0]:
            raise ValueError(
                f"side output batch {s.shape[0]} differs from the target's {target.shape[0]}"
            )
        label = _next_level(label, target, s.shape[-2:], pooling)
        term = beta * base_loss(s, label)
        total = term if total is None else total + term
    return total


def _next_level(previous: Tensor, target: Tensor, size: Sequence[int], pooling: str) -> Tensor:
    """``Π^l(target)`` at ``size``, from the previous (finer) level when ``size`` halves
    it exactly (the max of block maxima, or the mean of equal blocks' means, is that of
    the whole block, so the pyramid equals pooling the full label, at a fraction of the
    cost)."""
    h, w = int(size[0]), int(size[1])
    ph, pw = previous.shape[-2:]
    if (ph, pw) == (2 * h, 2 * w):
        return F.max_pool2d(previous, 2) if pooling == "max" else F.avg_pool2d(previous, 2)
    return downsample_label(target, (h, w), pooling)


def patch_labels(target: Tensor, size: Sequence[int]) -> Tensor:
    """MPT's patch labels: 1 where any pixel of the patch is region (adaptive max pool)."""
    return downsample_label(target, size)


def patch_loss(patch_logits: Tensor, target: Tensor) -> Tensor:
    """MPT's loss: BCE of the patch logits against :func:`patch_labels`, mean over patches.

    Parameters
    ----------
    patch_logits : Tensor of shape (B, 1, H / p, W / p)
    target : Tensor of shape (B, 1, H, W), float in {0, 1}

    Returns
    -------
    Tensor, scalar
    """
    _check_map(patch_logits, "patch_logits")
    return bce(patch_logits, patch_labels(target, patch_logits.shape[-2:]))

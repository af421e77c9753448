"""MPT: Motion Planning Transformers (Johnson et al. 2021), reimplemented for region prediction.

MPT ("Motion Planning Transformers: A Motion Planning Framework for Mobile Robots") cuts the
map into patches, embeds each patch with a small CNN, runs a transformer encoder over the
patch tokens (with positional encoding, so that any map size works) and classifies every
patch as *on the path* or not; the planner then samples only inside the union of the
patches predicted on the path. This module follows that structure, learned from the paper
and its official code (not copied), inside this project's model interface.

Architecture (``w = config.width``, ``p = patch_size``, ``d = d_model``; input
``(B, 3, H, W)``, ``H`` and ``W`` divisible by ``p``)::

    patch embedding  log2(p) x [3x3 conv stride 2, BN, ReLU]   min(d, w 2^i) ch  -> H/p x W/p
                     3x3 conv stride 1                        d ch (one token per patch)
    tokens           flatten row-major, + 2-D sinusoidal positional encoding, dropout,
                     LayerNorm
    encoder          depth x post-norm transformer layer (multi-head self-attention,
                     ReLU feed-forward of width mlp_ratio * d)
    classifier       linear d -> 1 logit per patch                -> patch_logits
    output           patch logits repeated over their p x p pixels  -> logits (B, 1, H, W)

*Patch embedding, receptive field.* MPT's embedding is a receptive-field-based CNN: its
tokens sit on a stride-20 grid but each sees a 32 x 32 pixel window, so neighbouring
patches overlap and a token knows the obstacles just outside its own cell. We keep that
idea with a stride of exactly ``p`` (so patch logits tile the map without gaps or
overlaps) and a receptive field of ``4p - 1`` pixels (31 for ``p = 8``, close to MPT's
32): each token sees its own ``p x p`` patch plus ``1.5 p`` of context on every side.

*Positional encoding.* A fixed 2-D sinusoidal encoding computed on the fly for the token
grid: the first half of the channels encodes the patch row, the second half the patch
column, each with the sin/cos frequencies of Vaswani et al. It needs no table of maximum
size and works for any ``H/p x W/p`` grid, square or not.

*Output.* ``SegOutput(logits, patch_logits)``: ``patch_logits`` of shape
``(B, 1, H/p, W/p)`` and ``logits`` of shape ``(B, 1, H, W)`` = the patch logits
up-sampled by nearest neighbour, i.e. constant on every patch; ``sigmoid(logits) > 0.5``
is exactly the union of the patches predicted on the path, as in MPT.

*Training (as its paper does, on patch labels).* The target of a patch is 1 when the patch
contains any part of the ground-truth region and 0 otherwise::

    patch_label = adaptive_max_pool2d(label, (H / p, W / p))   # = max_pool2d(label, p)

(:func:`rpnn.training.losses.patch_labels`). The loss is binary cross-entropy between
``output.patch_logits`` and these labels (:func:`rpnn.training.losses.patch_loss`, the
``mpt`` loss preset; MPT uses a two-class cross-entropy per patch, which is the same loss
with one logit). Dice and the other metrics are computed on ``logits`` at full
resolution like for every model, so MPT pays for the pixels its coarse patches add.

Options (``config.options``; defaults scale with ``w``):

============== =========================== ===============================================
``patch_size`` 8                           token stride and patch side, a power of 2
``d_model``    ``4 w``                     token width (MPT: 512)
``depth``      6                           transformer layers
``heads``      largest ``h <= d / 32``     attention heads (head width about 32);
               dividing ``d`` (at least 1) ``d_model`` must be divisible by it
``mlp_ratio``  2                           feed-forward width / ``d_model``
``dropout``    0.1                         dropout after the encoding and in every layer
============== =========================== ===============================================

Parameter counts (``in_channels = 3``, default options): width 16: 261 649; width 32:
1 036 321; width 64: 4 124 737; the official MPT uses d_model = 512.

Deviations from the original:

1. Non-overlapping tiling (stride = ``p``, receptive field ``4p - 1``) instead of MPT's
   stride-20 / 32-pixel patches; stride-2 convolutions with BatchNorm instead of its
   5x5 convolution + max-pooling stack without normalisation.
2. 2-D sinusoidal positional encoding computed for the actual grid, instead of MPT's 1-D
   sinusoid table indexed through a fixed square hash grid, which during training is
   read at a random offset (a trick for generalising to larger maps; our training and test
   maps have one size).
3. One logit per patch with BCE instead of two-class softmax cross-entropy (equivalent).
4. Input is this project's 3-channel RGB encoding of map, start and goal, not MPT's
   2-channel map + start/goal-patch input; sizes (``d_model = 4 w`` instead of 512 and
   the other defaults above) are scaled with the width multiplier.
5. The labels are this project's dilated exact-optimal-path region (max-pooled to patches),
   not patches crossed by RRT*/planner paths.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from rpnn.errors import ConfigError
from rpnn.models.base import ModelConfig, SegOutput
from rpnn.models.need import check_input

__all__ = ["MPT", "OPTIONS", "sinusoidal_position_encoding_2d"]

#: Options MPT understands (``config.options`` keys); see the module docstring.
OPTIONS = ("patch_size", "d_model", "depth", "heads", "mlp_ratio", "dropout")

#: Channels per attention head the default head count aims at.
HEAD_WIDTH = 32


def sinusoidal_position_encoding_2d(
    rows: int,
    cols: int,
    dim: int,
    *,
    device: torch.device | None = None,
    dtype: torch.dtype = torch.float32,
) -> torch.Tensor:
    """Fixed 2-D sinusoidal encoding of a ``rows x cols`` token grid, row-major.

    Channels ``[0, dim/2)`` encode the row index and ``[dim/2, dim)`` the column index,
    each as interleaved ``sin(i * f_k), cos(i * f_k)`` with ``f_k = 10000^(-2k / (dim/2))``.

    Parameters
    ----------
    rows, cols : int
        Grid size (``H / p``, ``W / p``).
    dim : int
        Encoding width, divisible by 4.
    device, dtype
        Of the result.

    Returns
    -------
    Tensor of shape (rows * cols, dim)
        Row ``r * cols + c`` encodes token ``(r, c)``.
    """
    if dim % 4:
        raise ValueError(f"the 2-D sinusoidal encoding needs dim divisible by 4, got {dim}")
    half = dim // 2
    freq = torch.exp(
        torch.arange(0, half, 2, device=device, dtype=torch.float64) * (-math.log(10000.0) / half)
    )

    def encode(n: int) -> torch.Tensor:
        ang = torch.arange(n, device=device, dtype=torch.float64)[:, None] * freq[None, :]
        return torch.stack([ang.sin(), ang.cos()], dim=-1).reshape(n, half)

    pe_r = encode(rows)[:, None, :].expand(rows, cols, half)
    pe_c = encode(cols)[None, :, :].expand(rows, cols, half)
    return torch.cat([pe_r, pe_c], dim=-1).reshape(rows * cols, dim).to(dtype)


def _default_heads(d_model: int) -> int:
    h = max(1, d_model // HEAD_WIDTH)
    while d_model % h:
        h -= 1
    return h


class _PatchEmbedding(nn.Sequential):
    """Strided CNN: one ``d_model`` token per ``p x p`` patch, receptive field ``4p - 1``."""

    def __init__(self, in_channels: int, width: int, d_model: int, patch_size: int) -> None:
        layers: list[nn.Module] = []
        cin = in_channels
        for i in range(int(math.log2(patch_size))):
            cout = min(d_model, width * 2**i)
            layers += [
                nn.Conv2d(cin, cout, 3, stride=2, padding=1, bias=False),
                nn.BatchNorm2d(cout),
                nn.ReLU(inplace=True),
            ]
            cin = cout
        layers.append(nn.Conv2d(cin, d_model, 3, padding=1))
        super().__init__(*layers)


class MPT(nn.Module):
    """Patch-token transformer region predictor (Motion Planning Transformers, reimplemented).

    Parameters
    ----------
    config : ModelConfig
        ``width`` scales the patch CNN and the default ``d_model = 4 * width``; options
        as in the module docstring (``patch_size``, ``d_model``, ``depth``, ``heads``,
        ``mlp_ratio``, ``dropout``).

    Attributes
    ----------
    patch_size : int
        Patch side ``p``; inputs need ``H, W`` divisible by it.

    Raises
    ------
    ConfigError
        For an unknown option or variant, a patch size that is not a power of 2, or
        sizes that do not fit together (``heads`` not dividing ``d_model``, ...).

    Examples
    --------
    >>> model = MPT(ModelConfig(name="mpt", width=4, options=(("depth", 1),))).eval()
    >>> out = model(torch.zeros(2, 3, 32, 48))
    >>> out.logits.shape, out.patch_logits.shape
    (torch.Size([2, 1, 32, 48]), torch.Size([2, 1, 4, 6]))
    """

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        unknown = sorted(set(dict(config.options)) - set(OPTIONS))
        if unknown:
            raise ConfigError(
                f"unknown MPT option(s) {unknown}; valid options are {', '.join(OPTIONS)}"
            )
        if config.variant != "default":
            raise ConfigError(f"MPT has only the 'default' variant, got {config.variant!r}")
        p = _int_option(config, "patch_size", 8)
        if p < 2 or p & (p - 1):
            raise ConfigError(f"MPT patch_size must be a power of 2 (2, 4, 8, 16, ...), got {p}")
        d_model = _int_option(config, "d_model", 4 * config.width)
        if d_model < 4 or d_model % 4:
            raise ConfigError(
                f"MPT d_model must be a positive multiple of 4 (2-D positional encoding), "
                f"got {d_model}"
            )
        depth = _int_option(config, "depth", 6)
        heads = _int_option(config, "heads", _default_heads(d_model))
        if depth < 1 or heads < 1 or d_model % heads:
            raise ConfigError(
                f"MPT needs depth >= 1 and heads dividing d_model; got depth={depth}, "
                f"heads={heads}, d_model={d_model}"
            )
        mlp_ratio = float(config.option("mlp_ratio", 2))
        dropout = float(config.option("dropout", 0.1))
        if mlp_ratio <= 0 or not 0.0 <= dropout < 1.0:
            raise ConfigError(
                f"MPT needs mlp_ratio > 0 and 0 <= dropout < 1; got mlp_ratio={mlp_ratio}, "
                f"dropout={dropout}"
            )
        self.config = config
        self.patch_size = p
        self.d_model = d_model
        self.embed = _PatchEmbedding(config.in_channels, config.width, d_model, p)
        self.dropout = nn.Dropout(dropout)
        self.norm = nn.LayerNorm(d_model)
        layer = nn.TransformerEncoderLayer(
            d_model,
            heads,
            dim_feedforward=max(1, round(mlp_ratio * d_model)),
            dropout=dropout,
            activation="relu",
            batch_first=True,
            norm_first=False,
        )
        self.encoder = nn.TransformerEncoder(layer, depth, enable_nested_tensor=False)
        self.classifier = nn.Linear(d_model, 1)

    def forward(self, x: torch.Tensor) -> SegOutput:
        """Predict patch logits and their full-resolution up-sampling.

        Parameters
        ----------
        x : Tensor of shape (B, C, H, W), float in [0, 1]
            ``C = config.in_channels``; ``H, W`` divisible by ``patch_size``.

        Returns
        -------
        SegOutput
            ``logits`` of shape ``(B, 1, H, W)`` (constant on each patch) and
            ``patch_logits`` of shape ``(B, 1, H / p, W / p)``.

        Raises
        ------
        ValueError
            If the shape, channel count or dtype is wrong, or ``H, W`` are not multiples
            of the patch size.
        """
        check_input(x, self.config.in_channels, self.patch_size, "MPT")
        b, _, h, w = x.shape
        tokens = self.embed(x)  # (B, d, h', w')
        rows, cols = tokens.shape[2], tokens.shape[3]
        tokens = tokens.flatten(2).transpose(1, 2)  # (B, h' w', d), row-major
        pos = sinusoidal_position_encoding_2d(
            rows, cols, self.d_model, device=tokens.device, dtype=tokens.dtype
        )
        tokens = self.norm(self.dropout(tokens + pos))
        tokens = self.encoder(tokens)
        patch_logits = self.classifier(tokens).transpose(1, 2).reshape(b, 1, rows, cols)
        logits = F.interpolate(patch_logits, size=(h, w), mode="nearest")
        return SegOutput(logits=logits, patch_logits=patch_logits)


def _int_option(config: ModelConfig, key: str, default: int) -> int:
    value = config.option(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or int(value) != value:
        raise ConfigError(f"MPT option {key} must be an integer, got {value!r}")
    return int(value)

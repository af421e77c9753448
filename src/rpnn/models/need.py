"""NEED: the neural-network-driven region predictor of Wang et al. (2021), reimplemented.

NEED ("Robot path planning via neural-network-driven prediction", Wang et al. 2021; the
``NEED-RRT*`` baseline of the RPNN paper, Table 3 and Fig. 6-8) predicts, from a map with a
start and a goal, the promising region that an RRT* then samples. **No official code of
NEED exists.** This module is a reimplementation from the published descriptions: the RPNN
paper (§2.2) places NEED among the "UNet-like auto-encoder-decoder architectures" with skip
connections between encoder and decoder outputs, trained as a per-pixel segmentation of the
region; we did not have the NEED paper's layer tables, so the layer counts and widths below
are our choice, kept as close to that family as we could.

Architecture (``w = config.width``; shapes for an input of ``(B, 3, H, W)``)::

    stem      Conv-BN-ReLU x 2                                 w    @ H
    enc 1..4  stride-2 Conv-BN-ReLU, residual block            2w, 4w, 8w, 8w  @ H/2 ... H/16
    dec 4..1  2x2 transposed conv (x2 up), concat skip,        8w, 4w, 2w, w   @ H/8 ... H
              Conv-BN-ReLU x 2
    head      1x1 conv -> 1 logit                              1    @ H

A *residual block* is ``Conv3x3-BN-ReLU-Conv3x3-BN`` plus the identity, then ReLU. The
network needs ``H`` and ``W`` divisible by 16 (four halvings). It returns
``SegOutput(logits)`` with ``logits`` of shape ``(B, 1, H, W)``; ``sigmoid(logits)`` is the
region probability. There are no side outputs (NEED has no deep supervision).

Parameter counts (``in_channels = 3``): width 16: 1 628 401; width 32: 6 505 953;
width 64: 26 008 513.

Deviations from the original (all deliberate or forced by the missing code):

1. Layer counts, widths, the residual encoder blocks, stride-2 convolutions for
   down-sampling and transposed convolutions for up-sampling are our reading of
   "UNet-like encoder-decoder", not NEED's published table; the width multiplier
   ``config.width`` (paper scale 64) is ours.
2. Input is this project's RGB encoding (white free, black obstacle, red start disk, blue
   goal disk; see :mod:`rpnn.maps.encoding`) at any ``H, W`` divisible by 16, not NEED's own input
   format and fixed map size.
3. Labels are the dilated *exact* optimal-path region of this project (see
   :func:`rpnn.oracle.region_mask`), not NEED's labels from (sub)optimal planner paths;
   it is trained with the same loss as the other models of a comparison, not NEED's own
   training recipe.
4. The output is a logit map (no sigmoid inside the model) and BatchNorm follows every
   convolution (convolutions before BatchNorm carry no bias).

The blocks are defined privately here (:mod:`rpnn.models.blocks` was being written at the
same time), so that NEED does not change when RPNN's blocks do.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn

from rpnn.errors import ConfigError
from rpnn.models.base import ModelConfig, SegOutput

__all__ = ["NEED", "check_input"]

#: Channel multipliers of the stem and the four encoder stages (H, H/2, ..., H/16).
STAGE_MULTIPLIERS = (1, 2, 4, 8, 8)
#: ``H`` and ``W`` must be multiples of this (four halvings).
MULTIPLE = 2 ** (len(STAGE_MULTIPLIERS) - 1)


def check_input(x: torch.Tensor, in_channels: int, multiple: int, model: str) -> None:
    """Raise ``ValueError`` unless ``x`` is a ``(B, in_channels, H, W)`` float batch.

    Parameters
    ----------
    x : Tensor
        The batch to check.
    in_channels : int
        Expected channel count.
    multiple : int
        ``H`` and ``W`` must be positive multiples of it.
    model : str
        Model name for the message.
    """
    if x.ndim != 4:
        raise ValueError(
            f"{model} expects a batch of shape (B, {in_channels}, H, W), got shape "
            f"{tuple(x.shape)}; add a batch dimension with x[None]"
        )
    if x.shape[1] != in_channels:
        raise ValueError(
            f"{model} was built for {in_channels} input channels, got {x.shape[1]} "
            f"(shape {tuple(x.shape)})"
        )
    if not torch.is_floating_point(x):
        raise ValueError(f"{model} expects a floating-point input in [0, 1], got {x.dtype}")
    h, w = int(x.shape[2]), int(x.shape[3])
    if h < multiple or w < multiple or h % multiple or w % multiple:
        raise ValueError(
            f"{model} needs H and W divisible by {multiple} (e.g. {multiple * 4}, "
            f"{multiple * 8}, {multiple * 16}); got {h}x{w}. Resize the input, e.g. with "
            f"a dataset resolution that is a multiple of {multiple}"
        )


def _conv_bn_relu(cin: int, cout: int, stride: int = 1) -> nn.Sequential:
    return nn.Sequential(
        nn.Conv2d(cin, cout, 3, stride=stride, padding=1, bias=False),
        nn.BatchNorm2d(cout),
        nn.ReLU(inplace=True),
    )


class _ResidualBlock(nn.Module):
    """``Conv3x3-BN-ReLU-Conv3x3-BN`` + identity, then ReLU; channels unchanged."""

    def __init__(self, channels: int) -> None:
        super().__init__()
        self.body = nn.Sequential(
            nn.Conv2d(channels, channels, 3, padding=1, bias=False),
            nn.BatchNorm2d(channels),
            nn.ReLU(inplace=True),
            nn.Conv2d(channels, channels, 3, padding=1, bias=False),
            nn.BatchNorm2d(channels),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.relu(x + self.body(x))


class _Down(nn.Sequential):
    """Halve the resolution with a stride-2 conv, then a residual block."""

    def __init__(self, cin: int, cout: int) -> None:
        super().__init__(_conv_bn_relu(cin, cout, stride=2), _ResidualBlock(cout))


class _Up(nn.Module):
    """Double the resolution (2x2 transposed conv), concatenate the skip, two convs."""

    def __init__(self, cin: int, cskip: int, cout: int) -> None:
        super().__init__()
        self.up = nn.ConvTranspose2d(cin, cout, 2, stride=2)
        self.fuse = nn.Sequential(_conv_bn_relu(cout + cskip, cout), _conv_bn_relu(cout, cout))

    def forward(self, x: torch.Tensor, skip: torch.Tensor) -> torch.Tensor:
        return self.fuse(torch.cat([self.up(x), skip], dim=1))


class NEED(nn.Module):
    """UNet-like encoder-decoder region predictor (NEED, Wang et al. 2021, reimplemented).

    Parameters
    ----------
    config : ModelConfig
        ``width`` is the stem's channel count (stages use 1, 2, 4, 8, 8 times it);
        ``in_channels`` the input channels. NEED takes no ``options`` and only the
        ``default`` variant.

    Raises
    ------
    ConfigError
        For options or a variant NEED does not have.

    Examples
    --------
    >>> model = NEED(ModelConfig(name="need", width=4)).eval()
    >>> model(torch.zeros(2, 3, 32, 48)).logits.shape
    torch.Size([2, 1, 32, 48])
    """

    def __init__(self, config: ModelConfig) -> None:
        super().__init__()
        if config.options:
            raise ConfigError(
                f"NEED takes no model options, got {dict(config.options)}; remove them"
            )
        if config.variant != "default":
            raise ConfigError(f"NEED has only the 'default' variant, got {config.variant!r}")
        self.config = config
        chans = [config.width * m for m in STAGE_MULTIPLIERS]
        self.stem = nn.Sequential(
            _conv_bn_relu(config.in_channels, chans[0]), _conv_bn_relu(chans[0], chans[0])
        )
        self.down = nn.ModuleList(_Down(chans[i], chans[i + 1]) for i in range(len(chans) - 1))
        self.up = nn.ModuleList(
            _Up(chans[i + 1], chans[i], chans[i]) for i in reversed(range(len(chans) - 1))
        )
        self.head = nn.Conv2d(chans[0], 1, 1)

    def forward(self, x: torch.Tensor) -> SegOutput:
        """Predict region logits.

        Parameters
        ----------
        x : Tensor of shape (B, C, H, W), float in [0, 1]
            ``C = config.in_channels``; ``H, W`` divisible by 16.

        Returns
        -------
        SegOutput
            ``logits`` of shape ``(B, 1, H, W)``; no side outputs, no patch logits.

        Raises
        ------
        ValueError
            If the shape, channel count or dtype is wrong, or ``H, W`` are not multiples
            of 16.
        """
        check_input(x, self.config.in_channels, MULTIPLE, "NEED")
        feats = [self.stem(x)]
        for down in self.down:
            feats.append(down(feats[-1]))
        y = feats.pop()
        for up in self.up:
            y = up(y, feats.pop())
        return SegOutput(logits=self.head(y))

"""RPNN, the region prediction neural network of the paper (§3.1, Fig. 2), and its ablations.

One encoder-decoder skeleton, :class:`EncoderDecoder`, is wired from a :class:`Recipe`
(a block factory per stage); every row of the paper's Table 1 is a recipe in
:data:`RECIPES`, selected by ``ModelConfig.variant``:

=================  ===============================================  =====================
variant            Table 1 row (blocks)                             paper Dice (%)
=================  ===============================================  =====================
``unet``           1: UNet baseline, max pooling, Conv              76.14
``conv-down``      2: Conv-down, Conv                               77.87
``conv-down-se5``  3: Conv-down, SE5, Conv                          87.76
``res-conv``       4: Conv-down, SE5, Res Conv                      88.14
``se-res-conv``    5: Conv-down, SE5, SE-Res Conv                   88.24
``default``        RPNN: row 5 + multi-scale deep supervision       88.90 (Tables 2–3)
=================  ===============================================  =====================

"SE5" is the extra SE block in each of the five decoder layers (the paper: "5 SE blocks
are added to the model"). Table 1's rows 1-4 are trained with BCE + Dice and no
side-output loss, so they have no side outputs here; ``default`` adds the side outputs
``P̂_1 … P̂_4`` that the deep supervision loss (Eq. 8) needs. The reproduce configs train
Table 1's row 5 as ``default`` with BCE + Dice, the same model as Table 2's row 1 (both
88.24 %; docs/architecture.md); ``se-res-conv`` is row 5's blocks without side outputs.

Architecture (width ``w``, paper ``w = 64``; stage channels ``c = w × (1, 2, 4, 8)``)::

    input (B, 3, H, W)
    encoder layer e_k, k = 1..4:  s_k = block(x) at H/2^(k-1) with c_k channels  (skip)
                                  x   = down(s_k)                                  (H/2^k)
        -> (H/2, 64) - (H/4, 128) - (H/8, 256) - (H/16, 512)         [paper's encoder]
    decoder layer d_1 (bottleneck, H/16):  block(512 -> 512), SE, up
    decoder layer d_2 (H/8):   [x, s_4] block(512+512 -> 256), SE, up
    decoder layer d_3 (H/4):   [x, s_3] block(256+256 -> 128), SE, up
    decoder layer d_4 (H/2):   [x, s_2] block(128+128 -> 64),  SE, up
    decoder layer d_5 (H):     [x, s_1] block(64+64 -> 64),    SE      (no up)
    final 1x1 conv 64 -> 1: logits (B, 1, H, W)
        -> (H/16, 512) - (H/8, 512) - (H/4, 256) - (H/2, 128) - (H, 64) - (H, 1)  [decoder]
    side output P_l = 1x1 conv of d_(5-l) before its up, at H/2^l, l = 1..4

Decisions where the paper is ambiguous
--------------------------------------
* **Skips and the 5th decoder layer.** The skip ``s_k`` is the encoder block's output
  *before* its Conv-down (as in UNet), so skips sit at ``H, H/2, H/4, H/8``. With the
  paper's numbering (``n = 9`` layers, decoder layer ``i`` fed ``y_{n+1-i}``) the first
  decoder layer (``i = 5``, ``d_1`` above) gets no skip: it is the bottleneck at ``H/16``;
  paper layers 6–9 (``d_2 … d_5``) take the skips of encoder layers 4–1. The last decoder
  layer ``d_5`` runs at full resolution without an Up and is followed by the final 1×1
  conv, which gives exactly the paper's decoder shape list (its last two entries are
  ``(H, 64)`` and ``(H, 1)``).
* **Side outputs.** ``P̂_l`` is a 1×1 conv on the output ``x̂`` of decoder layer
  ``d_(5-l)`` before its up-sampling, i.e. the four "SE-Res Conv + SE + Up" modules that
  have an Up, at ``H/2^l`` (Fig. 4 and the stated shape ``(H·2^-l, W·2^-l, 1)``).
  ``SegOutput.side`` is ordered ``(P̂_1, P̂_2, P̂_3, P̂_4)``, i.e. ``H/2 … H/16``.
* **Logits.** Every head returns logits; the sigmoid of the paper lives in the loss.
* **Up-sampling ``U``.** Parameter-free ×2 bilinear (``align_corners=False``) after the
  channel reduction, in every variant, so Table 1's rows differ only in the checked blocks.
  (``unet/upconv`` in :mod:`rpnn.models.unet` uses a learned 2×2 up-convolution instead.)
* **Conv-down.** Conv3×3, stride 2, padding 1, then BN and leaky ReLU (channels kept);
  max pooling is 2×2, stride 2.
* **Conv without residual ("Conv" column).** ``y = σ(F(x))``: the Conv block plus the same
  final leaky ReLU as Res Conv, so Conv → Res Conv → SE-Res Conv only add ``W_s x`` and
  then ``R``.
* **Shortcut ``W_s``.** A bias-free 1×1 conv when the channel count changes, the identity
  when it does not (only the bottleneck layer ``d_1``), as in He et al. (2016).
* **SE.** Reduction ratio 16 (Hu et al. 2018), bottleneck at least 4 units (no effect at
  width 64); fully connected layers with biases. The encoder uses SE only inside the
  SE-Res Conv blocks; the decoder's "full-layer channel attention" is the extra SE in all
  five decoder layers (SE5).
* **Leaky ReLU** slope 0.01; 3×3 convs are bias-free (BatchNorm follows each).
* **Input.** ``(B, in_channels, H, W)`` in ``[0, 1]`` without normalisation (BatchNorm
  follows the first conv); ``H, W`` must be divisible by 16.

Parameter counts (measured with :func:`rpnn.models.registry.count_parameters`,
``in_channels = 3``)

=================  ==========  ==========  ==========  ==========
variant            width 8     width 16    width 32    width 64
=================  ==========  ==========  ==========  ==========
``default``           271,285   1,078,073   4,301,389  17,186,945
``unet``              210,305     838,785   3,350,273  13,391,361
``conv-down``         259,505   1,035,105   4,134,593  16,526,721
``conv-down-se5``     260,677   1,038,457   4,146,405  16,571,841
``res-conv``          268,893   1,071,273   4,277,573  17,096,321
``se-res-conv``       271,161   1,077,829   4,300,905  17,185,981
=================  ==========  ==========  ==========  ==========

Examples
--------
>>> import torch
>>> from rpnn.models.base import ModelConfig
>>> model = RPNN(ModelConfig("rpnn", width=8)).eval()
>>> out = model(torch.rand(1, 3, 64, 32))
>>> out.logits.shape
torch.Size([1, 1, 64, 32])
>>> [tuple(p.shape[2:]) for p in out.side]
[(32, 16), (16, 8), (8, 4), (4, 2)]
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import torch
from torch import nn

from rpnn.errors import ConfigError
from rpnn.models.base import ModelConfig, SegOutput
from rpnn.models.blocks import (
    SE,
    Conv,
    ConvDown,
    DecoderLayer,
    EncoderLayer,
    MaxPoolDown,
    ResConv,
    SEResConv,
    Upsample,
    head,
)

#: ``(c_in, c_out) -> Module`` at constant resolution.
BlockFactory = Callable[[int, int], nn.Module]
#: ``(channels) -> Module``: a down, up, attention or head block.
ChannelFactory = Callable[[int], nn.Module]

#: Every input side must be divisible by this (four halvings).
DIVISOR = 16
#: Stage channel multipliers of the base width.
MULTIPLIERS = (1, 2, 4, 8)


def _no_attention(channels: int) -> nn.Module:
    return nn.Identity()


@dataclass(frozen=True)
class Recipe:
    """Which block goes where in :class:`EncoderDecoder`.

    Parameters
    ----------
    encoder_block, decoder_block : callable ``(c_in, c_out) -> Module``
        Feature block of the encoder and decoder layers (:class:`~rpnn.models.blocks.Conv`,
        :class:`~rpnn.models.blocks.ResConv`, :class:`~rpnn.models.blocks.SEResConv`).
    down : callable ``(c) -> Module``
        Encoder down step (:class:`~rpnn.models.blocks.MaxPoolDown`,
        :class:`~rpnn.models.blocks.ConvDown`).
    attention : callable ``(c) -> Module``
        Extra attention after each decoder block (:class:`~rpnn.models.blocks.SE` for
        "SE5", identity otherwise).
    up : callable ``(c) -> Module``
        Decoder up step (:class:`~rpnn.models.blocks.Upsample`,
        :class:`~rpnn.models.blocks.UpConv`).
    side_head : callable ``(c) -> Module`` or None
        Side-output head on decoder layers 1–4 (deep supervision); ``None`` for none.
    """

    encoder_block: BlockFactory
    decoder_block: BlockFactory
    down: ChannelFactory
    attention: ChannelFactory = _no_attention
    up: ChannelFactory = Upsample
    side_head: ChannelFactory | None = None


def _uniform(block: BlockFactory, down: ChannelFactory, attention: ChannelFactory) -> Recipe:
    return Recipe(encoder_block=block, decoder_block=block, down=down, attention=attention)


#: Table 1's rows and the full RPNN, by variant name (see the module docstring).
RECIPES: dict[str, Recipe] = {
    "default": Recipe(
        encoder_block=SEResConv,
        decoder_block=SEResConv,
        down=ConvDown,
        attention=SE,
        side_head=head,
    ),
    "unet": _uniform(Conv, MaxPoolDown, _no_attention),
    "conv-down": _uniform(Conv, ConvDown, _no_attention),
    "conv-down-se5": _uniform(Conv, ConvDown, SE),
    "res-conv": _uniform(ResConv, ConvDown, SE),
    "se-res-conv": _uniform(SEResConv, ConvDown, SE),
}

#: Table 1's rows in the paper's order (each trained with BCE + Dice in the paper).
TABLE1_VARIANTS: tuple[str, ...] = (
    "unet",
    "conv-down",
    "conv-down-se5",
    "res-conv",
    "se-res-conv",
)


def pick_recipe(config: ModelConfig, recipes: Mapping[str, Recipe]) -> Recipe:
    """The recipe named by ``config.variant``.

    Raises
    ------
    ConfigError
        For an unknown variant (the message lists the valid ones) or any ``options``
        (these models take none).
    """
    if config.variant not in recipes:
        raise ConfigError(
            f"unknown {config.name} variant {config.variant!r}; valid: {', '.join(recipes)}"
        )
    if config.options:
        raise ConfigError(
            f"model {config.name!r} takes no options, got {dict(config.options)}; "
            "choose the architecture with the variant"
        )
    return recipes[config.variant]


class EncoderDecoder(nn.Module):
    """The RPNN / UNet skeleton: four encoder layers, five decoder layers, 1×1 heads.

    Parameters
    ----------
    recipe : Recipe
        Block choices.
    width : int
        Base width ``w``; stages have ``w × (1, 2, 4, 8)`` channels.
    in_channels : int
        Input channels ``C``.

    Notes
    -----
    ``forward(x)`` takes ``x`` of shape ``(B, C, H, W)`` with ``H, W`` divisible by 16 and
    returns a :class:`~rpnn.models.base.SegOutput` with ``logits`` ``(B, 1, H, W)`` and, when
    the recipe has a side head, ``side = (P̂_1, …, P̂_4)`` with ``P̂_l`` of shape
    ``(B, 1, H/2^l, W/2^l)``; otherwise ``side = ()``.
    """

    def __init__(self, recipe: Recipe, width: int, in_channels: int = 3) -> None:
        super().__init__()
        if width < 1 or in_channels < 1:
            raise ConfigError(f"width and in_channels must be >= 1, got {width}, {in_channels}")
        self.in_channels = in_channels
        c = [width * m for m in MULTIPLIERS]
        enc_in = [in_channels, *c[:-1]]
        self.encoder = nn.ModuleList(
            EncoderLayer(recipe.encoder_block(ci, co), recipe.down(co)) for ci, co in zip(enc_in, c)
        )
        # (input channels, skip channels, output channels, upsample?) per decoder layer.
        dec = [
            (c[3], 0, c[3], True),
            (c[3], c[3], c[2], True),
            (c[2], c[2], c[1], True),
            (c[1], c[1], c[0], True),
            (c[0], c[0], c[0], False),
        ]
        self.decoder = nn.ModuleList(
            DecoderLayer(
                recipe.decoder_block(ci + cs, co),
                recipe.attention(co),
                recipe.up(co) if up else nn.Identity(),
            )
            for ci, cs, co, up in dec
        )
        self.head = head(c[0])
        # side_heads[l - 1] reads decoder layer 5 - l (index 4 - l): channels c[l - 1].
        self.side_heads = (
            nn.ModuleList(recipe.side_head(ch) for ch in c)
            if recipe.side_head is not None
            else None
        )

    def check_input(self, x: torch.Tensor) -> None:
        """Raise :class:`~rpnn.errors.ConfigError` unless ``x`` is ``(B, C, 16 i, 16 j)``."""
        if x.ndim != 4 or x.shape[1] != self.in_channels:
            raise ConfigError(
                f"model input must have shape (B, {self.in_channels}, H, W), got {tuple(x.shape)}"
            )
        h, w = x.shape[-2:]
        if h % DIVISOR or w % DIVISOR:
            raise ConfigError(
                f"model input height and width must be divisible by {DIVISOR}, got {h}x{w}; "
                "resize or pad the map (e.g. choose a resolution that is a multiple of 16)"
            )

    def forward(self, x: torch.Tensor) -> SegOutput:
        self.check_input(x)
        skips = []
        for layer in self.encoder:
            skip, x = layer(x)
            skips.append(skip)
        feats = []
        for layer, skip in zip(self.decoder, [None, *reversed(skips)]):
            feat, x = layer(x, skip)
            feats.append(feat)
        logits = self.head(x)
        if self.side_heads is None:
            return SegOutput(logits)
        side = tuple(h(feats[3 - i]) for i, h in enumerate(self.side_heads))
        return SegOutput(logits, side)


class RPNN(EncoderDecoder):
    """RPNN (paper §3.1) or one of its Table 1 ablations, chosen by ``config.variant``.

    Parameters
    ----------
    config : ModelConfig
        ``variant`` in :data:`RECIPES` (``default`` is the full RPNN), ``width`` (paper
        64), ``in_channels`` (3). No ``options``.

    Raises
    ------
    ConfigError
        For an unknown variant or any options.
    """

    def __init__(self, config: ModelConfig) -> None:
        super().__init__(pick_recipe(config, RECIPES), config.width, config.in_channels)
        self.config = config

"""Model contract suite over every registry entry and variant, plus block known answers."""

from __future__ import annotations

import doctest
import importlib
import re

import pytest
import torch
from torch import nn

from rpnn.errors import ConfigError
from rpnn.models import MODELS, ModelConfig, SegOutput, build_model
from rpnn.models import rpnn as rpnn_module
from rpnn.models import unet as unet_module
from rpnn.models.blocks import (
    SE,
    Conv,
    ConvBlock,
    ConvDown,
    MaxPoolDown,
    ResConv,
    SEResConv,
    UpConv,
    Upsample,
)
from rpnn.models.registry import VARIANTS, count_parameters

CASES = [(name, variant) for name in MODELS for variant in VARIANTS[name]]
IDS = [f"{name}/{variant}" for name, variant in CASES]
SIZES = [(64, 64), (32, 96)]
WIDTH = 8


def _gen(seed: int = 0) -> torch.Generator:
    return torch.Generator().manual_seed(seed)


def _build(name: str, variant: str = "default", width: int = WIDTH) -> nn.Module:
    torch.manual_seed(0)
    return build_model(ModelConfig(name, width=width, variant=variant))


def _outputs(out: SegOutput) -> list[torch.Tensor]:
    tensors = [out.logits, *out.side]
    if out.patch_logits is not None:
        tensors.append(out.patch_logits)
    return tensors


def _check_shapes(out: SegOutput, b: int, h: int, w: int) -> None:
    assert isinstance(out, SegOutput)
    assert out.logits.shape == (b, 1, h, w)
    for level, side in enumerate(out.side, start=1):
        assert side.shape == (b, 1, h >> level, w >> level), f"side output P_{level}"
    if out.patch_logits is not None:
        pb, pc, ph, pw = out.patch_logits.shape
        assert (pb, pc) == (b, 1)
        assert h % ph == 0 and w % pw == 0 and h // ph == w // pw, "square patches"
    for t in _outputs(out):
        assert t.dtype == torch.float32
        assert torch.isfinite(t).all()


@pytest.mark.parametrize(("h", "w"), SIZES, ids=[f"{h}x{w}" for h, w in SIZES])
@pytest.mark.parametrize(("name", "variant"), CASES, ids=IDS)
def test_shape_contract(name, variant, h, w):
    model = _build(name, variant)
    out = model(torch.rand(2, 3, h, w, generator=_gen()))
    _check_shapes(out, 2, h, w)


@pytest.mark.parametrize(("name", "variant"), CASES, ids=IDS)
def test_gradients_reach_every_parameter(name, variant):
    model = _build(name, variant).train()
    x = torch.rand(2, 3, 32, 64, generator=_gen(1))
    out = model(x)
    loss = sum(((t - torch.rand(t.shape, generator=_gen(2))) ** 2).mean() for t in _outputs(out))
    loss.backward()
    missing = [n for n, p in model.named_parameters() if p.requires_grad and p.grad is None]
    assert not missing, f"parameters without gradient: {missing}"
    for n, p in model.named_parameters():
        assert torch.isfinite(p.grad).all(), n


@pytest.mark.parametrize(("name", "variant"), CASES, ids=IDS)
def test_eval_deterministic_and_batch_independent(name, variant):
    model = _build(name, variant).eval()
    x = torch.rand(3, 3, 32, 32, generator=_gen(3))
    with torch.no_grad():
        first, again = model(x), model(x)
        for a, b in zip(_outputs(first), _outputs(again)):
            assert torch.equal(a, b)
        for i in range(3):
            alone = model(x[i : i + 1])
            for a, b in zip(_outputs(first), _outputs(alone)):
                torch.testing.assert_close(a[i : i + 1], b, rtol=1e-4, atol=1e-5)


def test_side_outputs_only_with_deep_supervision():
    x = torch.rand(1, 3, 32, 32, generator=_gen())
    for name, variants in (("rpnn", VARIANTS["rpnn"]), ("unet", VARIANTS["unet"])):
        for variant in variants:
            out = _build(name, variant).eval()(x)
            expected = 4 if (name, variant) == ("rpnn", "default") else 0
            assert len(out.side) == expected, f"{name}/{variant}"
            assert out.patch_logits is None


def test_table1_rows_are_variants():
    assert rpnn_module.TABLE1_VARIANTS == (
        "unet",
        "conv-down",
        "conv-down-se5",
        "res-conv",
        "se-res-conv",
    )
    assert set(rpnn_module.TABLE1_VARIANTS) | {"default"} == set(VARIANTS["rpnn"])
    assert VARIANTS["rpnn"][0] == "default" and VARIANTS["unet"][0] == "default"


# variant -> (feature block, down block, decoder attention, has side heads)
STRUCTURE = {
    "unet": (Conv, MaxPoolDown, nn.Identity, False),
    "conv-down": (Conv, ConvDown, nn.Identity, False),
    "conv-down-se5": (Conv, ConvDown, SE, False),
    "res-conv": (ResConv, ConvDown, SE, False),
    "se-res-conv": (SEResConv, ConvDown, SE, False),
    "default": (SEResConv, ConvDown, SE, True),
}


@pytest.mark.parametrize("variant", list(STRUCTURE))
def test_variant_structure(variant):
    block, down, attention, side = STRUCTURE[variant]
    model = _build("rpnn", variant)
    assert len(model.encoder) == 4 and len(model.decoder) == 5
    for layer in model.encoder:
        assert type(layer.block) is block and type(layer.down) is down
    for i, layer in enumerate(model.decoder):
        assert type(layer.block) is block and type(layer.attention) is attention
        assert type(layer.up) is (nn.Identity if i == 4 else Upsample)
    assert (model.side_heads is not None) == side


def test_paper_channel_layout_at_width_64():
    model = build_model(ModelConfig("rpnn", width=64))
    enc = [
        (lay.block.f.body[0].in_channels, lay.block.f.body[0].out_channels) for lay in model.encoder
    ]
    assert enc == [(3, 64), (64, 128), (128, 256), (256, 512)]
    dec = [
        (lay.block.f.body[0].in_channels, lay.block.f.body[0].out_channels) for lay in model.decoder
    ]
    assert dec == [(512, 512), (1024, 256), (512, 128), (256, 64), (128, 64)]
    assert model.head.in_channels == 64 and model.head.out_channels == 1
    assert [h.in_channels for h in model.side_heads] == [64, 128, 256, 512]  # P_1 ... P_4


def test_unet_is_table1_row1():
    a = _build("unet", "default")
    b = _build("rpnn", "unet")  # same seed in _build -> same initial weights
    sa, sb = a.state_dict(), b.state_dict()
    assert sa.keys() == sb.keys()
    assert all(torch.equal(sa[k], sb[k]) for k in sa)
    up = _build("unet", "upconv")
    assert all(type(lay.up) is UpConv for lay in list(up.decoder)[:4])


def _docstring_counts(module) -> dict[str, list[int]]:
    rows = re.findall(r"^``([\w-]+)``((?:\s+[\d,]+){4})\s*$", module.__doc__, flags=re.M)
    return {v: [int(n.replace(",", "")) for n in nums.split()] for v, nums in rows}


@pytest.mark.parametrize(("name", "module"), [("rpnn", rpnn_module), ("unet", unet_module)])
def test_parameter_counts_match_docstring(name, module):
    table = _docstring_counts(module)
    assert set(table) == set(VARIANTS[name])
    for variant, counts in table.items():
        for width, expected in zip((8, 16, 32, 64), counts):
            model = build_model(ModelConfig(name, width=width, variant=variant))
            assert count_parameters(model) == expected, f"{name}/{variant} width {width}"
    assert table["default"][3] == (17_186_945 if name == "rpnn" else 13_391_361)


def test_count_parameters_trainable_only():
    model = _build("rpnn", "unet")
    total = count_parameters(model)
    model.head.weight.requires_grad_(False)
    assert count_parameters(model, trainable_only=True) == total - model.head.weight.numel()


def test_unknown_name_lists_valid_names():
    with pytest.raises(ConfigError, match=r"unknown model 'nope'.*rpnn, unet, need, mpt"):
        build_model(ModelConfig("nope"))


@pytest.mark.parametrize("name", ["rpnn", "unet", "need", "mpt"])
def test_unknown_variant_lists_valid_variants(name):
    with pytest.raises(ConfigError, match=r"unknown \w+ variant 'nope'; valid: default"):
        build_model(ModelConfig(name, variant="nope"))


def test_direct_construction_validates_variant_and_options():
    with pytest.raises(ConfigError, match="valid: default, unet, conv-down"):
        rpnn_module.RPNN(ModelConfig("rpnn", variant="unet-ish"))
    with pytest.raises(ConfigError, match="takes no options"):
        build_model(ModelConfig("rpnn", options=(("patch_size", 16),)))


@pytest.mark.parametrize("shape", [(1, 3, 40, 64), (1, 3, 64, 24), (1, 1, 64, 64), (3, 64, 64)])
def test_bad_input_shape_raises(shape):
    model = _build("rpnn", "default").eval()
    with pytest.raises(ConfigError):
        model(torch.zeros(shape))


def test_in_channels_and_width_scale():
    model = build_model(ModelConfig("rpnn", width=4, in_channels=5)).eval()
    out = model(torch.rand(1, 5, 16, 32, generator=_gen()))
    _check_shapes(out, 1, 16, 32)
    assert len(out.side) == 4 and out.side[3].shape == (1, 1, 1, 2)


# ---- blocks: known answers -------------------------------------------------------------


def _zero_last_bn(block: nn.Module) -> None:
    """Make the Conv block ``F`` output exactly zero (last BN scale and shift = 0)."""
    bn = block.f.body[-1]
    nn.init.zeros_(bn.weight)
    nn.init.zeros_(bn.bias)


def test_conv_block_layout():
    body = ConvBlock(3, 8).body
    kinds = [type(m).__name__ for m in body]
    assert kinds == ["Conv2d", "BatchNorm2d", "LeakyReLU", "Conv2d", "BatchNorm2d"]
    assert body[0].kernel_size == (3, 3) and body[0].padding == (1, 1)


@pytest.mark.parametrize("cls", [ResConv, SEResConv])
def test_residual_blocks_reduce_to_shortcut(cls):
    torch.manual_seed(0)
    x = torch.randn(2, 4, 8, 8, generator=_gen())
    proj = cls(4, 6).eval()
    _zero_last_bn(proj)
    expected = nn.functional.leaky_relu(proj.shortcut(x), 0.01)
    torch.testing.assert_close(proj(x), expected)
    assert isinstance(proj.shortcut, nn.Conv2d) and proj.shortcut.kernel_size == (1, 1)
    same = cls(4, 4).eval()
    _zero_last_bn(same)
    assert isinstance(same.shortcut, nn.Identity)
    torch.testing.assert_close(same(x), nn.functional.leaky_relu(x, 0.01))


def test_se_res_conv_recalibrates_residual_before_the_shortcut():
    torch.manual_seed(0)
    block = SEResConv(4, 4).eval()
    # SE output weight exactly 0.5 for every channel: last FC zero weights, zero bias.
    nn.init.zeros_(block.se.fc[2].weight)
    nn.init.zeros_(block.se.fc[2].bias)
    x = torch.randn(2, 4, 8, 8, generator=_gen())
    expected = nn.functional.leaky_relu(0.5 * block.f(x) + x, 0.01)
    torch.testing.assert_close(block(x), expected)


def test_se_scales_channels():
    torch.manual_seed(0)
    se = SE(32, reduction=16)
    assert se.fc[0].out_features == 4  # max(32 // 16, 4)
    assert SE(128).fc[0].out_features == 8  # 128 // 16
    x = torch.rand(2, 32, 5, 7, generator=_gen()) + 0.1
    ratio = se(x) / x
    weights = ratio[:, :, :1, :1]
    torch.testing.assert_close(ratio, weights.expand_as(ratio))  # one scale per channel
    assert ((weights > 0) & (weights < 1)).all()


def test_down_and_up_blocks():
    x = torch.rand(2, 6, 16, 24, generator=_gen())
    assert ConvDown(6)(x).shape == (2, 6, 8, 12)
    assert ConvDown(6).body[0].stride == (2, 2)
    torch.testing.assert_close(MaxPoolDown(6)(x), nn.functional.max_pool2d(x, 2))
    assert Upsample(6)(x).shape == (2, 6, 32, 48)
    const = torch.full((1, 2, 4, 4), 3.0)
    torch.testing.assert_close(Upsample()(const), torch.full((1, 2, 8, 8), 3.0))
    assert UpConv(6)(x).shape == (2, 6, 32, 48)


@pytest.mark.parametrize(
    "module", ["rpnn.models.blocks", "rpnn.models.rpnn", "rpnn.models.unet", "rpnn.models.registry"]
)
def test_docstring_examples(module):
    result = doctest.testmod(importlib.import_module(module), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0

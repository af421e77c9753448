"""Baseline region models NEED and MPT: shapes, gradients, determinism, MPT patch logic."""

from __future__ import annotations

import doctest
import importlib

import pytest
import torch

from rpnn.errors import ConfigError
from rpnn.models.base import ModelConfig, SegOutput
from rpnn.models.mpt import MPT, sinusoidal_position_encoding_2d
from rpnn.models.need import NEED

WIDTH = 8
SIZES = ((64, 64), (32, 96), (128, 128))
# Small MPT for speed; the default depth is exercised in test_default_configs_build.
MPT_FAST = (("depth", 2),)


def make(name: str, width: int = WIDTH, options=()) -> torch.nn.Module:
    torch.manual_seed(0)
    if name == "need":
        return NEED(ModelConfig(name="need", width=width, options=options))
    return MPT(ModelConfig(name="mpt", width=width, options=options or MPT_FAST))


def batch(b: int, h: int, w: int, seed: int = 0) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    return torch.rand(b, 3, h, w, generator=g)


@pytest.mark.parametrize("name", ["need", "mpt"])
@pytest.mark.parametrize("size", SIZES)
def test_output_shapes_and_finite(name, size):
    h, w = size
    model = make(name).eval()
    with torch.no_grad():
        out = model(batch(2, h, w))
    assert isinstance(out, SegOutput)
    assert out.logits.shape == (2, 1, h, w)
    assert torch.isfinite(out.logits).all()
    assert out.side == ()
    if name == "need":
        assert out.patch_logits is None
    else:
        assert out.patch_logits.shape == (2, 1, h // 8, w // 8)
        assert torch.isfinite(out.patch_logits).all()


@pytest.mark.parametrize("name", ["need", "mpt"])
def test_gradients_reach_every_parameter(name):
    model = make(name).train()
    x = batch(2, 32, 64)
    out = model(x)
    g = torch.Generator().manual_seed(1)
    weights = torch.randn(out.logits.shape, generator=g)
    (out.logits * weights).sum().backward()
    for pname, p in model.named_parameters():
        assert p.grad is not None, pname
        assert torch.isfinite(p.grad).all(), pname
        assert p.grad.abs().sum() > 0, pname


@pytest.mark.parametrize("name", ["need", "mpt"])
def test_eval_is_deterministic(name):
    model = make(name)
    model.train()
    model(batch(2, 32, 32, seed=3))  # move BN running stats away from their init
    model.eval()
    x = batch(2, 64, 32, seed=4)
    with torch.no_grad():
        a = model(x)
        b = model(x)
    assert torch.equal(a.logits, b.logits)
    # Same construction seed -> same weights -> same output.
    other = make(name).eval()
    other.load_state_dict(model.state_dict())
    with torch.no_grad():
        assert torch.equal(other(x).logits, a.logits)


@pytest.mark.parametrize("name", ["need", "mpt"])
def test_batch_items_are_independent_in_eval(name):
    model = make(name).eval()
    x = batch(3, 32, 48, seed=5)
    with torch.no_grad():
        full = model(x).logits
        one = model(x[1:2]).logits
    torch.testing.assert_close(full[1:2], one, rtol=1e-4, atol=1e-5)


@pytest.mark.parametrize("patch_size", [4, 8, 16])
def test_mpt_logits_are_constant_on_patches(patch_size):
    model = make("mpt", options=(("depth", 1), ("patch_size", patch_size))).eval()
    h, w = 32, 64
    with torch.no_grad():
        out = model(batch(2, h, w, seed=6))
    p = patch_size
    assert model.patch_size == p
    assert out.patch_logits.shape == (2, 1, h // p, w // p)
    expanded = out.patch_logits.repeat_interleave(p, dim=2).repeat_interleave(p, dim=3)
    assert torch.equal(out.logits, expanded)
    # The predicted region is the union of the patches predicted on the path.
    region = torch.sigmoid(out.logits) > 0.5
    patches = (out.patch_logits > 0).repeat_interleave(p, dim=2).repeat_interleave(p, dim=3)
    assert torch.equal(region, patches)


def test_mpt_patch_logits_depend_on_position():
    """The positional encoding breaks translation symmetry: a blank map is not uniform."""
    model = make("mpt").eval()
    with torch.no_grad():
        out = model(torch.ones(1, 3, 64, 64))
    assert out.patch_logits.std() > 0


def test_mpt_embedding_receptive_field_is_4p_minus_1():
    """A pixel change moves only the tokens whose 4p - 1 window contains it."""
    model = make("mpt", options=(("depth", 1),)).eval()
    x = torch.zeros(1, 3, 64, 64)
    y = x.clone()
    y[0, :, 30, 30] = 1.0  # patch (3, 3) of the 8x8 token grid (p = 8)
    with torch.no_grad():
        changed = (model.embed(x) - model.embed(y)).abs().sum(dim=1)[0] > 0
    # Windows of width 31 centred on token centres 8 i + 3.5 reach pixel 30 for i in 2..5.
    rows = changed.any(dim=1).nonzero().flatten().tolist()
    cols = changed.any(dim=0).nonzero().flatten().tolist()
    assert rows == cols == [2, 3, 4, 5]


def test_sinusoidal_encoding_known_values():
    pe = sinusoidal_position_encoding_2d(2, 3, 8)
    assert pe.shape == (6, 8)
    # Token (0, 0): sin 0 = 0, cos 0 = 1 in both halves.
    assert pe[0].tolist() == [0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0]
    # Token (1, 2) = row 5: row half encodes 1, column half encodes 2; f = 1, 1/100.
    f = torch.tensor([1.0, 0.01], dtype=torch.float64)
    row = torch.stack([(1 * f).sin(), (1 * f).cos()], dim=-1).flatten()
    col = torch.stack([(2 * f).sin(), (2 * f).cos()], dim=-1).flatten()
    torch.testing.assert_close(pe[5], torch.cat([row, col]).float())
    with pytest.raises(ValueError, match="divisible by 4"):
        sinusoidal_position_encoding_2d(2, 2, 6)


@pytest.mark.parametrize(
    ("name", "size", "multiple"),
    [("need", (64, 40), 16), ("need", (8, 8), 16), ("mpt", (64, 60), 8), ("mpt", (4, 8), 8)],
)
def test_wrong_input_size_is_a_clear_error(name, size, multiple):
    model = make(name).eval()
    with pytest.raises(ValueError, match=f"divisible by {multiple}"):
        model(batch(1, *size))


@pytest.mark.parametrize("name", ["need", "mpt"])
def test_wrong_channels_rank_and_dtype(name):
    model = make(name).eval()
    with pytest.raises(ValueError, match="input channels"):
        model(torch.zeros(1, 1, 32, 32))
    with pytest.raises(ValueError, match="batch"):
        model(torch.zeros(3, 32, 32))
    with pytest.raises(ValueError, match="floating-point"):
        model(torch.zeros(1, 3, 32, 32, dtype=torch.uint8))


def test_mpt_patch_size_changes_the_multiple():
    model = make("mpt", options=(("depth", 1), ("patch_size", 4))).eval()
    with torch.no_grad():
        assert model(batch(1, 12, 20)).logits.shape == (1, 1, 12, 20)
    with pytest.raises(ValueError, match="divisible by 4"):
        model(batch(1, 12, 18))


@pytest.mark.parametrize(
    "options",
    [
        (("patch_size", 6),),
        (("patch_size", 1),),
        (("unknown", 1),),
        (("d_model", 30),),
        (("heads", 3),),  # does not divide d_model = 32
        (("depth", 0),),
        (("dropout", 1.0),),
        (("depth", "two"),),
    ],
)
def test_mpt_bad_options(options):
    with pytest.raises(ConfigError):
        MPT(ModelConfig(name="mpt", width=WIDTH, options=options))


def test_need_bad_config():
    with pytest.raises(ConfigError):
        NEED(ModelConfig(name="need", width=WIDTH, options=(("patch_size", 8),)))
    with pytest.raises(ConfigError):
        NEED(ModelConfig(name="need", width=WIDTH, variant="other"))


def test_mpt_options_are_used():
    model = MPT(
        ModelConfig(
            name="mpt",
            width=8,
            options=(("d_model", 48), ("depth", 3), ("heads", 6), ("mlp_ratio", 3)),
        )
    )
    assert model.d_model == 48
    assert len(model.encoder.layers) == 3
    layer = model.encoder.layers[0]
    assert layer.self_attn.num_heads == 6
    assert layer.linear1.out_features == 144


@pytest.mark.parametrize("width", [1, 3, 8, 28])
def test_default_configs_build(width):
    """Defaults fit together for any width (d_model = 4 w, heads divide it)."""
    mpt = MPT(ModelConfig(name="mpt", width=width))
    assert mpt.d_model == 4 * width
    assert len(mpt.encoder.layers) == 6
    assert mpt.d_model % mpt.encoder.layers[0].self_attn.num_heads == 0
    NEED(ModelConfig(name="need", width=width))


def test_need_width_scales_parameters():
    counts = [sum(p.numel() for p in make("need", width=w).parameters()) for w in (4, 8)]
    assert 3.5 < counts[1] / counts[0] < 4.1  # ~ quadratic in the width


@pytest.mark.parametrize("module", ["rpnn.models.need", "rpnn.models.mpt"])
def test_docstring_examples(module):
    result = doctest.testmod(importlib.import_module(module))
    assert result.attempted > 0 and result.failed == 0

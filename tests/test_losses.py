"""Known-answer tests for the hybrid loss (paper Eq. 4-9) and its Table 2 presets."""

import doctest
import math

import pytest
import torch
from torch.nn import functional as F

from rpnn.errors import ConfigError
from rpnn.models.base import SegOutput
from rpnn.training import losses as L


def t4(rows) -> torch.Tensor:
    """A (1, 1, H, W) float tensor from a nested list."""
    return torch.tensor(rows, dtype=torch.float32)[None, None]


def centre_dot(n: int = 3) -> torch.Tensor:
    x = torch.zeros(1, 1, n, n)
    x[0, 0, n // 2, n // 2] = 1.0
    return x


def rpnn_output(b=2, h=32, w=32, seed=0, requires_grad=True) -> SegOutput:
    g = torch.Generator().manual_seed(seed)
    logits = torch.randn(b, 1, h, w, generator=g).requires_grad_(requires_grad)
    side = tuple(
        torch.randn(b, 1, h >> lv, w >> lv, generator=g).requires_grad_(requires_grad)
        for lv in range(1, 5)
    )
    return SegOutput(logits, side)


def region_target(b=2, h=32, w=32) -> torch.Tensor:
    t = torch.zeros(b, 1, h, w)
    t[:, :, h // 4 : h // 2, 2 : w - 3] = 1.0
    t[1:, :, 3:9, 5:7] = 1.0
    return t


# --------------------------------------------------------------------------- purity


def test_purity_of_3x3_block():
    got = L.purity(torch.ones(1, 1, 3, 3))
    assert got[0, 0].tolist() == [[3, 5, 3], [5, 8, 5], [3, 5, 3]]


def test_purity_of_single_pixel_excludes_centre():
    got = L.purity(centre_dot())
    assert got[0, 0].tolist() == [[1, 1, 1], [1, 0, 1], [1, 1, 1]]


def test_purity_interior_of_large_block_is_8_and_linear():
    x = torch.zeros(1, 1, 7, 7)
    x[..., 1:6, 1:6] = 1.0
    p = L.purity(x)
    assert torch.all(p[..., 2:5, 2:5] == 8)
    assert p[0, 0, 0, 0] == 1 and p[0, 0, 1, 1] == 3 and p[0, 0, 1, 3] == 5
    assert torch.allclose(L.purity(0.25 * x), 0.25 * p)


def test_purity_rejects_multichannel():
    with pytest.raises(ValueError, match=r"\(B, 1, H, W\)"):
        L.purity(torch.zeros(1, 2, 3, 3))


def test_purity_weights_known_values_and_detached():
    target = centre_dot()
    prob = torch.zeros(1, 1, 3, 3, requires_grad=True)
    w = L.purity_weights(target, prob, sigma_smoothing=0.1)
    expected = torch.full((3, 3), 1.1)
    expected[1, 1] = 0.1
    assert torch.allclose(w[0, 0], expected)
    assert not w.requires_grad
    assert L.purity_weights(target, prob, 0.1, detach=False).requires_grad


def test_purity_weights_equal_sigma_for_perfect_prediction():
    target = region_target()
    w = L.purity_weights(target, target.clone(), sigma_smoothing=0.7)
    assert torch.allclose(w, torch.full_like(w, 0.7))


# --------------------------------------------------------------------------- BCE


def test_weighted_bce_matches_manual_formula():
    logits = t4([[2.0, -1.0], [0.5, -3.0]])
    target = t4([[1.0, 0.0], [0.0, 1.0]])
    weights = t4([[1.0, 2.0], [0.5, 4.0]])
    p = torch.sigmoid(logits)
    manual = -(weights * (target * p.log() + (1 - target) * (1 - p).log())).sum() / 4
    assert torch.allclose(L.weighted_bce(logits, target, weights), manual, atol=1e-6)
    # the paper's sum is the mean times H * W
    s = L.weighted_bce(logits, target, weights) * 4
    assert torch.allclose(s, manual * 4, atol=1e-5)


def test_weighted_bce_with_purity_weights_known_value():
    target = centre_dot()
    logits = torch.zeros(1, 1, 3, 3)  # prob 0.5 everywhere -> Psi_hat = 4 inside
    prob = torch.sigmoid(logits)
    w = L.purity_weights(target, prob, 1.0)
    # every pixel has bce = log 2; weights: |psi - psi_hat| + 1
    psi = L.purity(target)
    psi_hat = L.purity(prob)
    expected = ((psi - psi_hat).abs() + 1.0).mean() * math.log(2)
    assert torch.allclose(L.weighted_bce(logits, target, w), expected, atol=1e-6)
    assert w[0, 0, 0, 0].item() == pytest.approx(abs(1 - 1.5) + 1)  # corner: 3 nbrs x 0.5
    assert w[0, 0, 1, 1].item() == pytest.approx(abs(0 - 4) + 1)  # centre: 8 nbrs x 0.5


def test_plain_bce_is_unit_weights_and_stable():
    logits = t4([[100.0, -100.0], [50.0, -80.0]])
    target = t4([[0.0, 1.0], [1.0, 0.0]])
    value = L.bce(logits, target)
    assert torch.isfinite(value)
    assert value.item() == pytest.approx((100 + 100 + 0 + 0) / 4, rel=1e-5)
    ones = torch.ones_like(logits)
    assert torch.equal(L.weighted_bce(logits, target, ones), value)


def test_weighted_bce_shape_checks():
    with pytest.raises(ValueError, match="same shape"):
        L.weighted_bce(torch.zeros(1, 1, 2, 2), torch.zeros(1, 1, 3, 3))
    with pytest.raises(ValueError, match="weights"):
        L.weighted_bce(torch.zeros(1, 1, 2, 2), torch.zeros(1, 1, 2, 2), torch.ones(1, 1, 3, 3))


# --------------------------------------------------------------------------- Dice


def test_dice_identical_is_zero():
    t = region_target()
    assert L.dice_loss(t, t).item() == pytest.approx(0.0, abs=1e-7)
    assert L.dice_loss(t, t, eps=1e-6).item() == pytest.approx(0.0, abs=1e-7)


def test_dice_complementary_is_one_minus_smoothing():
    t = region_target(b=1)
    n = t.numel()
    got = L.dice_loss(1 - t, t, eps=1.0).item()
    assert got == pytest.approx(1 - 1 / (n + 1), abs=1e-6)
    assert L.dice_loss(1 - t, t, eps=1e-6).item() == pytest.approx(1.0, abs=1e-6)


def test_dice_half_overlap():
    p = t4([[1.0, 1.0, 0.0, 0.0]])
    t = t4([[0.0, 1.0, 1.0, 0.0]])
    assert L.dice_loss(p, t, eps=1.0).item() == pytest.approx(1 - 3 / 5)
    assert L.dice_loss(p, t, eps=1e-8).item() == pytest.approx(0.5)


def test_dice_soft_and_per_sample_mean():
    t = torch.cat([t4([[1.0, 1.0, 0.0, 0.0]]), t4([[1.0, 0.0, 0.0, 0.0]])])
    p = torch.cat([t4([[0.5, 0.5, 0.0, 0.0]]), t4([[0.0, 0.0, 0.0, 1.0]])])
    d0 = 1 - (2 * 1.0 + 1) / (1.0 + 2 + 1)
    d1 = 1 - (0 + 1) / (1 + 1 + 1)
    assert L.dice_loss(p, t).item() == pytest.approx((d0 + d1) / 2)


def test_dice_two_empty_masks_is_zero():
    z = torch.zeros(1, 1, 4, 4)
    assert L.dice_loss(z, z).item() == 0.0


# --------------------------------------------------------------------------- purity loss


def test_purity_loss_zero_for_perfect_prediction():
    t = region_target()
    assert L.purity_loss(t.clone(), t).item() == 0.0


def test_purity_loss_known_value_and_range():
    # a missed single pixel: 8 neighbours off by 1 -> mean |diff| = 8/9, / 8 = 1/9
    t = centre_dot()
    assert L.purity_loss(torch.zeros_like(t), t).item() == pytest.approx(1 / 9)
    # the worst case is below 1 and the bound by the mean absolute error holds
    t = region_target()
    p = 1 - t
    assert 0 < L.purity_loss(p, t).item() <= (p - t).abs().mean().item() + 1e-6


# --------------------------------------------------------------------------- deep supervision


def test_deep_supervision_weights():
    assert L.deep_supervision_weights(4) == [1.0, 0.5, 0.25, 0.125]


def test_deep_supervision_betas_and_label_shapes():
    target = region_target(b=2, h=32, w=32)
    out = rpnn_output(b=2, h=32, w=32, requires_grad=False)
    seen = []

    def base(s, t):
        seen.append((tuple(s.shape), tuple(t.shape), t))
        return torch.tensor(1.0)

    total = L.deep_supervision_loss(out.side, target, base)
    assert total.item() == pytest.approx(1 + 0.5 + 0.25 + 0.125)
    assert [a for a, _, _ in seen] == [b for _, b, _ in seen]
    assert [b for _, b, _ in seen] == [(2, 1, 32 >> lv, 32 >> lv) for lv in range(1, 5)]
    for _, _, t in seen:  # labels stay binary
        assert set(t.unique().tolist()) <= {0.0, 1.0}


def test_deep_supervision_per_level_values_are_weighted_by_beta():
    target = region_target(b=1, h=16, w=16)
    sides = [torch.zeros(1, 1, 16 >> lv, 16 >> lv) for lv in range(1, 4)]
    values = {8: 3.0, 4: 5.0, 2: 7.0}

    def base(s, t):
        return torch.tensor(values[s.shape[-1]])

    got = L.deep_supervision_loss(sides, target, base).item()
    assert got == pytest.approx(3.0 + 0.5 * 5.0 + 0.25 * 7.0)


def test_deep_supervision_weights_normalised():
    assert L.deep_supervision_weights(4, normalise=True) == pytest.approx(
        [8 / 15, 4 / 15, 2 / 15, 1 / 15]
    )


def _level_values(sizes_values):
    def base(s, t):
        return torch.tensor(sizes_values[s.shape[-1]])

    return base


def test_deep_supervision_normalise_and_min_size_known_values():
    target = region_target(b=1, h=128, w=128)
    sides = [torch.zeros(1, 1, 128 >> lv, 128 >> lv) for lv in range(1, 5)]  # 64 ... 8
    base = _level_values({64: 3.0, 32: 5.0, 16: 7.0, 8: 11.0})
    plain = 3.0 + 0.5 * 5.0 + 0.25 * 7.0 + 0.125 * 11.0
    assert L.deep_supervision_loss(sides, target, base).item() == pytest.approx(plain)
    got = L.deep_supervision_loss(sides, target, base, normalise=True).item()
    assert got == pytest.approx(plain / 1.875)
    # 16 px and up: the 8 x 8 level is dropped, the others keep their beta
    got = L.deep_supervision_loss(sides, target, base, min_size=16).item()
    assert got == pytest.approx(3.0 + 0.5 * 5.0 + 0.25 * 7.0)
    got = L.deep_supervision_loss(sides, target, base, normalise=True, min_size=16).item()
    assert got == pytest.approx((3.0 + 0.5 * 5.0 + 0.25 * 7.0) / 1.75)
    with pytest.raises(ValueError, match="larger resolution"):
        L.deep_supervision_loss(sides, target, base, min_size=65)


def test_loss_balance_presets_against_hybrid():
    out, target = rpnn_output(), region_target()  # 32 px input: sides 16, 8, 4, 2
    _, ref = L.total_loss(out, target, "hybrid")
    pixel = ref["wbce"] + ref["dice"]
    cases = {
        "hybrid-sup-half": (ref["sup"], pixel + ref["purity"] + 0.5 * ref["sup"]),
        "hybrid-alpha8": (ref["sup"], pixel + 8 * ref["purity"] + ref["sup"]),
        "hybrid-sup-norm": (ref["sup"] / 1.875, None),
    }
    for name, (sup, total) in cases.items():
        _, terms = L.total_loss(out, target, name)
        assert terms["sup"] == pytest.approx(sup, rel=1e-5), name
        assert terms["purity"] == pytest.approx(ref["purity"], rel=1e-5), name
        want = pixel + ref["purity"] + sup if total is None else total
        assert terms["total"] == pytest.approx(want, rel=1e-5), name
    # 16 px and up keeps only the 16 x 16 side output of a 32-px input, with beta 1
    _, terms = L.total_loss(out, target, "hybrid-sup16")
    side, label = out.side[0].detach(), F.adaptive_max_pool2d(target, (16, 16))
    prob = torch.sigmoid(side)
    want = L.weighted_bce(side, label, L.purity_weights(label, prob)) + L.dice_loss(prob, label)
    assert terms["sup"] == pytest.approx(want.item(), rel=1e-5)


def test_side_min_size_above_every_side_output_is_a_config_error():
    with pytest.raises(ConfigError, match="larger resolution"):
        L.total_loss(rpnn_output(), region_target(), L.LossConfig(side_min_size=32))
    with pytest.raises(ConfigError, match="side_min_size"):
        L.LossConfig(side_min_size=-1)
    with pytest.raises(ConfigError, match="sup_weight"):
        L.LossConfig(sup_weight=-0.5)


def test_downsample_label_is_any_pooling():
    t = torch.zeros(1, 1, 16, 16)
    t[0, 0, 5, 6] = 1.0
    d = L.downsample_label(t, (8, 8))
    assert d.sum().item() == 1 and d[0, 0, 2, 3].item() == 1
    assert L.downsample_label(t, (2, 2))[0, 0].tolist() == [[1, 0], [0, 0]]
    assert L.downsample_label(t, (1, 1)).item() == 1
    assert L.downsample_label(t, (16, 16)) is t


def test_deep_supervision_needs_a_side_output():
    with pytest.raises(ValueError, match="side output"):
        L.deep_supervision_loss([], region_target(), L.bce)


# --------------------------------------------------------------------------- presets

TABLE2 = {
    "bce+dice": {"bce", "dice", "sup"},
    "bce+dice+purity": {"bce", "dice", "purity", "sup"},
    "wbce+dice": {"wbce", "dice", "sup"},
    "wbce+dice+purity": {"wbce", "dice", "purity", "sup"},
}


ABLATIONS = {"hybrid-sup-norm", "hybrid-sup-half", "hybrid-alpha8", "hybrid-sup16"}


def test_presets_cover_table2_and_extras():
    assert set(TABLE2) | {"hybrid", "mpt"} | ABLATIONS == set(L.LOSS_PRESETS)
    assert L.LOSS_PRESETS["hybrid"] == L.LOSS_PRESETS["wbce+dice+purity"] == L.LossConfig()


@pytest.mark.parametrize("name", sorted(TABLE2))
def test_each_table2_preset_enables_exactly_its_terms(name):
    cfg = L.loss_preset(name)
    assert set(cfg.enabled_terms()) == TABLE2[name]
    _, terms = L.total_loss(rpnn_output(), region_target(), cfg)
    assert set(terms) == TABLE2[name] | {"total"}
    # the per-level loss follows the row's BCE choice and leaves out purity
    bce_kind = "wbce" if "wbce" in TABLE2[name] else "bce"
    assert cfg.side_terms == (bce_kind, "dice")


def test_mpt_preset_is_patch_only():
    assert L.loss_preset("mpt").enabled_terms() == ("patch",)


def test_unknown_preset_lists_valid_ones():
    with pytest.raises(ConfigError) as e:
        L.loss_preset("focal")
    for name in L.LOSS_PRESETS:
        assert name in str(e.value)


# --------------------------------------------------------------------------- total loss


@pytest.mark.parametrize("name", sorted(TABLE2) + ["hybrid"])
def test_total_loss_is_the_weighted_sum_of_its_terms(name):
    cfg = L.loss_preset(name)
    out, target = rpnn_output(), region_target()
    loss, terms = L.total_loss(out, target, cfg)
    w = cfg.weights()
    expected = sum(w[k] * v for k, v in terms.items() if k != "total")
    assert loss.item() == pytest.approx(expected, rel=1e-6)
    assert terms["total"] == pytest.approx(loss.item())


def test_total_loss_terms_match_the_pure_functions():
    cfg = L.LossConfig(wbce=2.0, bce=0.5, dice=3.0, alpha=0.25, sigma_smoothing=0.5)
    out, target = rpnn_output(), region_target()
    loss, terms = L.total_loss(out, target, cfg)
    prob = torch.sigmoid(out.logits)
    wbce = L.weighted_bce(out.logits, target, L.purity_weights(target, prob, 0.5))
    bce = L.bce(out.logits, target)
    dice = L.dice_loss(prob, target)
    pur = L.purity_loss(prob, target)

    def level(s, t):
        ps = torch.sigmoid(s)
        return L.weighted_bce(s, t, L.purity_weights(t, ps, 0.5)) + L.dice_loss(ps, t)

    sup = L.deep_supervision_loss(out.side, target, level)
    for k, v in {"wbce": wbce, "bce": bce, "dice": dice, "purity": pur, "sup": sup}.items():
        assert terms[k] == pytest.approx(v.item(), rel=1e-6), k
    manual = 2 * wbce + 0.5 * bce + 3 * dice + 0.25 * pur + sup
    assert torch.allclose(loss, manual, rtol=1e-6)


def test_total_loss_gradients_match_the_pure_functions():
    """The fused loss (one purity convolution per level, a label pyramid) has the
    gradient of the plain sum of the pure terms."""
    cfg = L.LossConfig(alpha=1.0)
    base, target = rpnn_output(), region_target()

    def fresh():
        return SegOutput(
            base.logits.detach().clone().requires_grad_(),
            tuple(s.detach().clone().requires_grad_() for s in base.side),
        )

    fused = fresh()
    L.total_loss(fused, target, cfg)[0].backward()
    plain = fresh()
    prob = torch.sigmoid(plain.logits)

    def level(s, t):
        ps = torch.sigmoid(s)
        return L.weighted_bce(s, t, L.purity_weights(t, ps)) + L.dice_loss(ps, t)

    manual = (
        L.weighted_bce(plain.logits, target, L.purity_weights(target, prob))
        + L.dice_loss(prob, target)
        + L.purity_loss(prob, target)
        + sum(
            b * level(s, F.adaptive_max_pool2d(target, s.shape[-2:]))
            for b, s in zip(L.deep_supervision_weights(len(plain.side)), plain.side)
        )
    )
    manual.backward()
    for a, b in zip((fused.logits, *fused.side), (plain.logits, *plain.side)):
        assert torch.allclose(a.grad, b.grad, rtol=1e-5, atol=1e-9)


def test_deep_supervision_label_pyramid_equals_pooling_the_full_label():
    target = torch.rand(2, 1, 128, 96, generator=torch.Generator().manual_seed(1)) > 0.8
    target = target.float()
    sizes = [(64, 48), (32, 24), (16, 12), (5, 3), (2, 1)]  # halvings, then odd sizes
    seen = []

    def record(s, t):
        seen.append(t)
        return s.sum()

    L.deep_supervision_loss([torch.zeros(2, 1, *hw) for hw in sizes], target, record)
    for t, hw in zip(seen, sizes, strict=True):
        assert torch.equal(t, F.adaptive_max_pool2d(target, hw)), hw


def test_total_loss_without_side_outputs_has_no_sup_term():
    out = rpnn_output()
    loss, terms = L.total_loss(out.logits, region_target(), "hybrid")
    assert "sup" not in terms
    assert terms["total"] == pytest.approx(terms["wbce"] + terms["dice"] + terms["purity"])


def test_total_loss_deep_supervision_off():
    cfg = L.LossConfig(deep_supervision=False)
    _, terms = L.total_loss(rpnn_output(), region_target(), cfg)
    assert set(terms) == {"wbce", "dice", "purity", "total"}


def test_perfect_prediction_has_small_loss():
    target = region_target()
    logits = (target * 2 - 1) * 30.0
    side = tuple(L.downsample_label(target, (32 >> lv, 32 >> lv)) * 60 - 30 for lv in range(1, 5))
    loss, terms = L.total_loss(SegOutput(logits, side), target, "hybrid")
    assert terms["purity"] == pytest.approx(0.0, abs=1e-6)
    assert terms["dice"] == pytest.approx(0.0, abs=1e-6)
    assert loss.item() < 1e-5


@pytest.mark.parametrize("name", sorted(TABLE2) + ["hybrid"])
def test_gradients_are_finite_and_nonzero(name):
    out, target = rpnn_output(), region_target()
    loss, _ = L.total_loss(out, target, name)
    loss.backward()
    for t in (out.logits, *out.side):
        assert t.grad is not None
        assert torch.isfinite(t.grad).all()
        assert t.grad.abs().sum() > 0


def test_gradients_finite_for_saturated_logits():
    target = region_target()
    logits = ((1 - target) * 2 - 1).mul(200.0).requires_grad_(True)  # confidently wrong
    loss, _ = L.total_loss(logits, target, "hybrid")
    loss.backward()
    assert torch.isfinite(loss) and torch.isfinite(logits.grad).all()


def test_total_loss_is_float32_under_autocast():
    out, target = rpnn_output(requires_grad=False), region_target()
    with torch.autocast("cpu", dtype=torch.bfloat16):
        loss, _ = L.total_loss(SegOutput(out.logits.bfloat16(), out.side), target, "hybrid")
    assert loss.dtype == torch.float32


def test_total_loss_accepts_bool_target():
    out, target = rpnn_output(requires_grad=False), region_target()
    a, _ = L.total_loss(out, target, "hybrid")
    b, _ = L.total_loss(out, target.bool(), "hybrid")
    assert torch.equal(a, b)


def test_total_loss_shape_mismatch():
    with pytest.raises(ValueError, match="same shape"):
        L.total_loss(torch.zeros(1, 1, 8, 8), torch.zeros(1, 1, 16, 16), "hybrid")


# --------------------------------------------------------------------------- MPT


def test_patch_labels_and_patch_loss_known_value():
    target = torch.zeros(1, 1, 8, 8)
    target[0, 0, 1, 2] = 1.0  # in the top-left 4 x 4 patch
    assert L.patch_labels(target, (2, 2))[0, 0].tolist() == [[1, 0], [0, 0]]
    patch_logits = t4([[0.0, 1.0], [-2.0, 3.0]])
    p = torch.sigmoid(patch_logits)
    y = t4([[1.0, 0.0], [0.0, 0.0]])
    manual = -(y * p.log() + (1 - y) * (1 - p).log()).mean()
    assert torch.allclose(L.patch_loss(patch_logits, target), manual, atol=1e-6)


def test_patch_labels_known_answers():
    """A patch is region when any of its pixels is; soft labels keep their maximum."""
    y = torch.zeros(2, 1, 8, 12)
    y[0, 0, 5, 2] = 1.0  # patch (1, 0)
    y[1, 0, 3, 11] = 1.0  # patch (0, 2)
    y[1, 0, 4, 4] = 1.0  # patch (1, 1)
    out = L.patch_labels(y, (2, 3))
    assert out.shape == (2, 1, 2, 3)
    assert out[0, 0].tolist() == [[0, 0, 0], [1, 0, 0]]
    assert out[1, 0].tolist() == [[0, 0, 1], [0, 1, 0]]
    soft = torch.zeros(1, 1, 4, 4)
    soft[0, 0, 0, 1], soft[0, 0, 1, 0], soft[0, 0, 3, 3] = 0.25, 0.75, 1.0
    assert L.patch_labels(soft, (2, 2))[0, 0].tolist() == [[0.75, 0.0], [0.0, 1.0]]
    assert torch.equal(L.patch_labels(y, (8, 12)), y)  # one-pixel patches
    assert L.patch_labels(y[:1, :, :, :8], (1, 1)).flatten().tolist() == [1.0]
    with pytest.raises(ValueError, match=r"\(B, 1, H, W\)"):
        L.patch_labels(torch.zeros(1, 2, 16, 16), (2, 2))


def test_mpt_total_loss_uses_patch_logits_only():
    target = region_target()
    patch_logits = torch.randn(2, 1, 2, 2, requires_grad=True)
    logits = torch.randn(2, 1, 32, 32, requires_grad=True)
    loss, terms = L.total_loss(SegOutput(logits, (), patch_logits), target, "mpt")
    assert set(terms) == {"patch", "total"}
    assert loss.item() == pytest.approx(L.patch_loss(patch_logits, target).item())
    loss.backward()
    assert torch.isfinite(patch_logits.grad).all() and patch_logits.grad.abs().sum() > 0
    assert logits.grad is None


def test_patch_loss_needs_patch_logits():
    with pytest.raises(ConfigError, match="patch logits"):
        L.total_loss(torch.zeros(1, 1, 8, 8), torch.zeros(1, 1, 8, 8), "mpt")


# --------------------------------------------------------------------------- config, modules


def test_loss_config_round_trip_and_validation():
    cfg = L.LossConfig(alpha=0.3, side_terms=["bce", "dice"], sigma_smoothing=0.2)
    assert cfg.side_terms == ("bce", "dice")
    assert L.LossConfig.from_dict(cfg.to_dict()) == cfg
    for name, cfg in L.LOSS_PRESETS.items():
        assert L.LossConfig.from_dict(cfg.to_dict()) == cfg, name
    with pytest.raises(ConfigError, match="unknown loss option"):
        L.LossConfig.from_dict({"gamma": 2})
    with pytest.raises(ConfigError, match=">= 0"):
        L.LossConfig(alpha=-1)
    with pytest.raises(ConfigError, match="deep-supervision term"):
        L.LossConfig(side_terms=("focal",))
    with pytest.raises(ConfigError, match="no term"):
        L.LossConfig(wbce=0, dice=0, alpha=0, deep_supervision=False)


def test_docstring_examples():
    for module in (L, L.terms, L.config, L.presets, L.total):
        result = doctest.testmod(module)
        assert result.failed == 0, module.__name__
    assert doctest.testmod(L).attempted > 0 and doctest.testmod(L.terms).attempted > 0


def test_package_exports_every_name_of_its_modules():
    """The package re-exports what callers imported when the losses were one module."""
    for module in (L.terms, L.config, L.presets, L.total):
        for name in module.__all__:
            assert getattr(L, name) is getattr(module, name), name
    assert set(L.__all__) == {n for m in (L.terms, L.config, L.presets, L.total) for n in m.__all__}

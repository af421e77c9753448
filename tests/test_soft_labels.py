"""Issue #15's label protocol: soft labels and their pyramid, free-space predictions,
the ceiling of a perfect prediction, and runs from before the label field."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from rpnn.errors import ConfigError
from rpnn.inference import RegionPredictor
from rpnn.maps.encoding import label_at
from rpnn.training.config import TrainConfig
from rpnn.training.losses import LABEL_POOLING, deep_supervision_loss, downsample_label
from rpnn.training.rundir import CONFIG, read_run


def _region(shape=(64, 64), seed=0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    m = np.zeros(shape, dtype=bool)
    for _ in range(5):
        r, c = rng.integers(0, shape[0] - 9), rng.integers(0, shape[1] - 9)
        m[r : r + rng.integers(1, 9), c : c + rng.integers(1, 9)] = True
    return m


@pytest.mark.parametrize("rule", ["soft", "max"])
def test_the_label_pyramid_pools_by_the_label_rule(rule):
    region = _region()
    label = torch.from_numpy(label_at(region, (32, 32), rule))[None, None]
    seen = []

    def record(logits, target):
        seen.append(target)
        return (logits - target).abs().mean()

    sides = [torch.zeros(1, 1, s, s) for s in (16, 8, 4)]
    deep_supervision_loss(sides, label, record, LABEL_POOLING[rule])
    for side, target in zip(sides, seen):
        expected = label_at(region, side.shape[-2:], rule)
        np.testing.assert_allclose(target[0, 0].numpy(), expected, atol=1e-6)
    # Off the halving chain, the pooling is computed from the full label.
    odd = downsample_label(label, (5, 7), LABEL_POOLING[rule])[0, 0].numpy()
    assert odd.shape == (5, 7) and 0 <= odd.min() and odd.max() <= 1


def test_runs_without_a_label_field_read_as_max_pooled(tmp_path):
    rec = {"format": "rpnn-run", "train": TrainConfig().to_dict()}
    del rec["train"]["label"]
    (tmp_path / CONFIG).write_text(json.dumps(rec))
    assert read_run(tmp_path)[1].label == "max"
    assert TrainConfig().label == "soft"


def test_unknown_label_rule_is_refused():
    with pytest.raises(ConfigError, match="valid: soft, max"):
        TrainConfig(label="nearest")


def test_predictions_are_zero_on_obstacles_and_the_ceiling_follows_the_rule(tiny_run, tiny_data):
    from rpnn.data.reader import CempDataset
    from rpnn.metrics import dice

    run, _ = tiny_run
    predictor = RegionPredictor.load(run, backend="torch")
    ds = CempDataset(tiny_data)
    scores = {"soft": [], "max": []}
    for i in range(min(len(ds), 8)):
        s = ds[i]
        prob = predictor.probabilities([s.problem()])[0]
        assert not prob[s.occupancy].any()
        for rule in scores:
            predictor.info = {**predictor.info, "train": {**predictor.info["train"], "label": rule}}
            perfect = predictor.perfect_probabilities(s.occupancy, s.region)
            assert not perfect[s.occupancy].any()
            scores[rule].append(dice(perfect >= 0.5, s.region))
    # A soft label survives the trip down and up again better than a fattened one.
    assert np.mean(scores["soft"]) > np.mean(scores["max"])
    assert np.mean(scores["soft"]) > 0.9


def test_a_patch_models_ceiling_is_per_patch():
    from rpnn.models import ModelConfig, build_model

    mpt = build_model(ModelConfig("mpt", width=8)).eval()
    with torch.no_grad():
        out = mpt(torch.zeros(1, 3, 64, 64))
    stride = out.logits.shape[-1] // out.patch_logits.shape[-1]
    info = {"model": {"name": "mpt", "options": {}}, "train": {"label": "max"}}
    patch = RegionPredictor(runner=None, resolution=64, info=info)
    assert patch.output_stride == stride
    pixel = RegionPredictor(runner=None, resolution=64, info={**info, "model": {"name": "rpnn"}})
    assert pixel.output_stride == 1
    occupancy = np.zeros((128, 128), dtype=bool)
    region = np.zeros((128, 128), dtype=bool)
    region[60:64, :] = True  # a thin band: patches must fatten it
    coarse = patch.perfect_probabilities(occupancy, region) >= 0.5
    fine = pixel.perfect_probabilities(occupancy, region) >= 0.5
    assert coarse.sum() > fine.sum() and (coarse | ~fine).all()

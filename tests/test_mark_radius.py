"""The start/goal marker radius of the model input (issue #15, item 7): today's rule by
default, a run's ``mark_radius_px`` recorded in its config and used again by inference."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from conftest import TINY_TRAIN
from rpnn.cli import main
from rpnn.data import CempDataset
from rpnn.data.torch_dataset import RegionDataset
from rpnn.errors import ConfigError
from rpnn.inference import RegionPredictor
from rpnn.maps.encoding import (
    channel_encoding,
    default_mark_radius,
    encode_input,
    resolve_mark_radius,
    rgb_encoding,
)
from rpnn.training.config import TrainConfig
from rpnn.training.rundir import CONFIG, read_run


def _red_pixels(img: np.ndarray) -> int:
    return int(((img[0] == 1) & (img[1] == 0) & (img[2] == 0)).sum())


def test_default_radius_is_todays_rule_pixel_for_pixel():
    occ = np.zeros((256, 256), dtype=bool)
    occ[40:60, 120:200] = True
    start, goal = (101.0, 101.0), (201.3, 33.7)
    for shape in ((128, 128), (256, 256), (64, 64), (96, 128)):
        for fn in (rgb_encoding, channel_encoding):
            today = fn(occ, start, goal, shape)
            explicit = fn(occ, start, goal, shape, default_mark_radius(shape))
            np.testing.assert_array_equal(today, explicit)
        np.testing.assert_array_equal(
            encode_input(occ, start, goal, shape),
            encode_input(occ, start, goal, shape, "rgb", None),
        )
    # 1.92 px at 128 px: the start (pixel centre 50.5, 50.5) covers its 3 x 3 block.
    assert _red_pixels(rgb_encoding(occ, start, goal, (128, 128))) == 9


def test_a_larger_radius_draws_the_larger_disk():
    occ = np.zeros((256, 256), dtype=bool)
    img = encode_input(occ, (101.0, 101.0), (201.0, 201.0), (128, 128), "rgb", 4.0)
    assert _red_pixels(img) == 49  # pixel centres within 4 of a pixel centre (Gauss)
    chans = encode_input(occ, (101.0, 101.0), (201.0, 201.0), (128, 128), "channels", 4.0)
    assert chans[1].sum() == 49 and chans[2].sum() == 49


@pytest.mark.parametrize("bad", [0, -1.0, float("nan"), float("inf"), True])
def test_a_bad_radius_is_refused(bad):
    with pytest.raises(ValueError, match="positive number of pixels"):
        resolve_mark_radius((128, 128), bad)
    with pytest.raises(ConfigError, match="mark_radius_px"):
        TrainConfig(mark_radius_px=bad)


def test_train_config_field_default_and_legacy_runs(tmp_path):
    assert TrainConfig().mark_radius_px is None
    cfg = TrainConfig(mark_radius_px=4)
    assert cfg.mark_radius_px == 4.0 and TrainConfig.from_dict(cfg.to_dict()) == cfg
    assert cfg.differences(TrainConfig()) == ["mark_radius_px"]
    rec = {"format": "rpnn-run", "train": TrainConfig().to_dict()}
    del rec["train"]["mark_radius_px"]
    (tmp_path / CONFIG).write_text(json.dumps(rec))
    assert read_run(tmp_path)[1].mark_radius_px is None


@pytest.fixture(scope="module")
def marked_run(tiny_data, tmp_path_factory):
    """A one-epoch tiny run trained through the CLI with ``--mark-radius 3``."""
    root = tmp_path_factory.mktemp("marked")
    preset = root / "tiny.yaml"
    preset.write_text(yaml.safe_dump(TINY_TRAIN.override(epochs=1).to_dict()))
    out = root / "run"
    argv = ["train", "--data", str(tiny_data), "--model", "rpnn", "--out", str(out)]
    assert main([*argv, "--preset", str(preset), "--mark-radius", "3", "--no-progress"]) == 0
    return out


def test_a_run_encodes_and_predicts_with_its_radius(marked_run, tiny_data):
    rec = json.loads((marked_run / CONFIG).read_text())
    assert rec["train"]["mark_radius_px"] == 3.0
    ds = RegionDataset(tiny_data, "train", resolution=32, mark_radius=3.0)
    s = ds.sample(0)
    np.testing.assert_array_equal(
        ds[0]["input"].numpy(), encode_input(s.occupancy, s.start_xy, s.goal_xy, ds.shape, "rgb", 3)
    )
    predictor = RegionPredictor.load(marked_run, backend="torch")
    assert predictor.mark_radius == 3.0
    seen = []
    run = predictor.runner.run
    predictor.runner.run = lambda x: seen.append(x.copy()) or run(x)
    problem = CempDataset(tiny_data)[0].problem()
    predictor.probabilities([problem])
    want = encode_input(problem.map.occupancy, problem.start, problem.goal, (32, 32), "rgb", 3)
    np.testing.assert_array_equal(seen[0][0], want)
    default = encode_input(problem.map.occupancy, problem.start, problem.goal, (32, 32))
    assert not np.array_equal(want, default)


def test_a_run_without_the_field_predicts_with_the_default_radius(tiny_run):
    predictor = RegionPredictor.load(tiny_run[0], backend="torch")
    assert predictor.mark_radius is None

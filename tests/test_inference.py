"""Prediction and evaluation with a (tiny) trained checkpoint: API and CLI."""

import json

import numpy as np
import pytest

from rpnn.cli import main
from rpnn.data import CempDataset
from rpnn.evaluation.regions import evaluate_split
from rpnn.inference import RegionPredictor, predict_region
from rpnn.maps.io import load_mask_png, save_map_png
from rpnn.metrics import dice


@pytest.fixture(scope="module")
def run(tiny_data, tiny_run):
    """The shared tiny dataset and the run trained on it (tests/conftest.py)."""
    return tiny_data, tiny_run[0]


def test_predictor_upsamples_to_map_and_thresholds(run):
    data, out = run
    predictor = RegionPredictor.load(out)
    assert predictor.resolution == 32 and predictor.load_time_s > 0
    s = CempDataset(data)[0]
    prob = predictor.probabilities([s.problem()])
    assert prob.shape == (1, 64, 64) and prob.dtype == np.float32
    assert 0 <= prob.min() and prob.max() <= 1
    mask = predict_region(s.problem(), predictor)
    np.testing.assert_array_equal(mask, prob[0] >= 0.5)
    np.testing.assert_array_equal(predict_region(s.problem(), out / "best.safetensors"), mask)


def test_evaluate_split_matches_per_sample_metrics(run):
    data, out = run
    predictor = RegionPredictor.load(out)
    summary = evaluate_split(data, predictor, "test", batch=2, progress=False)
    ds = CempDataset(data)
    idx = ds.split_indices("test")
    assert summary["count"] == len(idx)
    dices = [dice(predictor.predict(ds[int(i)].problem()), ds[int(i)].region) for i in idx]
    assert summary["dice_mean"] == pytest.approx(np.mean(dices))
    assert summary["dice_std"] == pytest.approx(np.std(dices))
    for key in ("iou", "precision", "recall", "path_coverage", "connectivity"):
        assert 0.0 <= summary[key] <= 1.0
    assert 0.9 < summary["ceiling_recall"] <= 1.0 and 0.9 < summary["ceiling_dice"] < 1.0


def test_evaluate_split_by_family_splits_the_rows(run):
    data, out = run
    predictor = RegionPredictor.load(out)
    summary = evaluate_split(data, predictor, "test", batch=2, progress=False, by_family=True)
    ds = CempDataset(data)
    families = [ds[int(i)].family for i in ds.split_indices("test")]
    fams = summary["by_family"]
    assert set(fams) == set(families)
    assert sum(f["count"] for f in fams.values()) == summary["count"]
    weighted = sum(f["dice_mean"] * f["count"] for f in fams.values()) / summary["count"]
    assert weighted == pytest.approx(summary["dice_mean"])


def test_evaluate_and_predict_cli(run, tmp_path, capsys):
    data, out = run
    assert main(["evaluate", "--data", str(data), "--checkpoint", str(out), "--json",
                 "--no-progress"]) == 0  # fmt: skip
    rec = json.loads(capsys.readouterr().out)
    keys = {"dice_mean", "dice_std", "iou", "precision", "recall", "path_coverage",
            "connectivity", "count", "inference"}  # fmt: skip
    assert keys <= set(rec) and rec["inference"]["backend"] in ("openvino", "onnxruntime", "torch")
    assert main(["evaluate", "--data", str(data), "--checkpoint", str(out), "--no-progress"]) == 0
    assert "Dice" in capsys.readouterr().out
    s = CempDataset(data)[1]
    save_map_png(s.problem().map, tmp_path / "map.png")
    start, goal = ",".join(map(str, s.start_xy)), ",".join(map(str, s.goal_xy))
    args = ["predict", "--map", str(tmp_path / "map.png"), "--start", start, "--goal", goal,
            "--checkpoint", str(out), "--out", str(tmp_path / "r.png"),
            "--overlay", str(tmp_path / "o.png"), "--json"]  # fmt: skip
    assert main(args) == 0
    rec = json.loads(capsys.readouterr().out)
    mask = load_mask_png(tmp_path / "r.png")
    assert mask.shape == (64, 64) and rec["region_cells"] == int(mask.sum())
    assert (tmp_path / "o.png").stat().st_size > 1000


def test_missing_checkpoint_is_one_line_exit_2(tmp_path, capsys):
    assert main(["evaluate", "--data", str(tmp_path), "--checkpoint", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert "does not exist" in err and err.count("\n") == 1

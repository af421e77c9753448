"""The car model's path (issue #28): a car dataset's items, symmetries of poses, the
training config's channel check, a tiny car training run and its predictor on a
CarProblem."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from conftest import TINY_TRAIN
from rpnn.data import CempDataset
from rpnn.data.augment import symmetric
from rpnn.data.torch_dataset import RegionDataset
from rpnn.errors import ConfigError
from rpnn.maps.encoding import CAR_CHANNELS, car_encoding
from rpnn.maps.transforms import DIHEDRAL, transform_grid, transform_headings, transform_points
from rpnn.models import ModelConfig
from rpnn.training.config import TrainConfig, load_preset

CAR_TRAIN = dataclasses.replace(
    TINY_TRAIN, model=ModelConfig("rpnn", width=6, in_channels=CAR_CHANNELS), encoding="car",
    epochs=1, symmetries=True,
)  # fmt: skip


def test_items_are_car_encodings(car_data):
    ds = RegionDataset(car_data, "train", resolution=32, encoding="car")
    item = ds[0]
    s = ds.sample(0)
    assert item["input"].shape == (CAR_CHANNELS, 32, 32)
    want = car_encoding(s.occupancy, s.start_pose, s.goal_pose, (32, 32),
                        turning_radius=s.turning_radius, reverse=s.reverse)  # fmt: skip
    np.testing.assert_array_equal(item["input"].numpy(), want)
    assert float(item["input"][8, 0, 0]) == float(s.reverse)


def test_encoding_must_fit_the_dataset(car_data, tiny_data):
    with pytest.raises(ConfigError, match="car dataset"):
        RegionDataset(car_data, "train", encoding="rgb")
    with pytest.raises(ConfigError, match="point-robot dataset"):
        RegionDataset(tiny_data, "train", encoding="car")


def test_train_config_checks_channels():
    with pytest.raises(ConfigError, match="in_channels: 9"):
        TrainConfig(encoding="car")
    with pytest.raises(ConfigError, match="unknown encoding"):
        TrainConfig(encoding="hsv")
    assert load_preset("car-cpu").model.in_channels == CAR_CHANNELS


def test_headings_turn_with_the_curves(car_data):
    """Under each symmetry the label path's waypoints move with the map and every steering
    curve between them keeps its length (a reflection swaps left and right turns)."""
    from rpnn.geometry.steering import steering_path

    s = CempDataset(car_data)[3]
    robot = s.problem().robot

    def lengths(poses):
        return [steering_path(robot.steering, a, b, robot.turning_radius).length
                for a, b in zip(poses[:-1], poses[1:])]  # fmt: skip

    for k in DIHEDRAL:
        t = symmetric(s, k)
        assert t.start_theta == pytest.approx(float(transform_headings(s.start_theta, k)))
        want = transform_points(s.path_xy, s.occupancy.shape, k)
        np.testing.assert_allclose(t.path_xy, want, atol=1e-9)
        np.testing.assert_allclose(lengths(t.path_poses), lengths(s.path_poses), atol=1e-9)
        assert t.problem().robot == robot
        np.testing.assert_array_equal(t.region, transform_grid(s.region, k))


def test_fresh_pairs_refused_for_cars(car_data):
    from rpnn.data.augment import Augmentation

    s = CempDataset(car_data)[0]
    with pytest.raises(ConfigError, match="fresh_pairs"):
        Augmentation(fresh_pairs=0.5).apply(s, np.random.default_rng(0), 2.0)


def test_car_run_predicts_car_problems(car_data, tmp_path):
    from rpnn.evaluation.regions import evaluate_split
    from rpnn.inference import load_predictor
    from rpnn.training import train

    out = tmp_path / "car-run"
    result = train(car_data, CAR_TRAIN, out, progress=False)
    assert len(result["history"]) == 1
    predictor = load_predictor(out / "best.safetensors", "rpnn", backend="torch")
    assert predictor.encoding == "car"
    assert predictor.input_shape((64, 64)) == (1, CAR_CHANNELS, 32, 32)
    s = CempDataset(car_data)[0]
    prob = predictor.probabilities([s.problem()])
    assert prob.shape == (1, 64, 64)
    assert np.all(prob[0][s.occupancy] == 0)
    summary = evaluate_split(car_data, predictor, "train", progress=False)
    assert summary["count"] == 8 and 0 <= summary["dice_mean"] <= 1
    with pytest.raises(ValueError, match="car problems"):
        predictor.probabilities([_point(s)])


def _point(s):
    from rpnn.maps.grid import GridMap, PlanningProblem

    return PlanningProblem(GridMap(s.occupancy), s.start_xy, s.goal_xy)

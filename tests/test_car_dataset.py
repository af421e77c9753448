"""The SE(2) car dataset (issue #28): ``rpnn generate --robot car`` (rpnn.data.car), its
shards and manifest, the reader's car fields, and the label rule (the footprint's swept
cells along Hybrid A*'s path, widened by ``region_radius``, cut to free cells)."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest
from scipy import ndimage

from rpnn.cli import main
from rpnn.data import CempDataset, GenerationConfig, generate_dataset, make_sample
from rpnn.data.car import car_robot
from rpnn.data.layout import CarSpec, load_generation_config, shard_name
from rpnn.data.merge import merge_parts
from rpnn.data.shards import CAR_ARRAYS, FORMAT_VERSION, read_shard
from rpnn.errors import ConfigError
from rpnn.geometry.footprint import pose_is_free_exact
from rpnn.geometry.steering import steering_path
from rpnn.maps.poses import CarProblem

FAMILIES = ("parking", "city", "floorplan", "rooms")
#: What the CLI call of the fixture asks for: 8 maps of 64 x 64 in shards of 3, both
#: steerings (samples 0-3 Dubins, 4-7 Reeds-Shepp), the car sets' robot scaled to 64.
CONFIG = GenerationConfig(
    count=8, size=(64, 64), families=FAMILIES, seed=5, shard_size=3,
    min_distance_fraction=0.3, car=CarSpec.scaled(64),
)  # fmt: skip


@pytest.fixture(scope="module")
def car_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("car") / "d"
    argv = [
        "generate", "--out", str(out), "--count", "8", "--size", "64", "--robot", "car",
        "--families", ",".join(FAMILIES), "--seed", "5", "--shard-size", "3",
        "--no-progress",
    ]  # fmt: skip
    assert main(argv) == 0
    return out


@pytest.fixture(scope="module")
def samples(car_dir):
    ds = CempDataset(car_dir, verify=True)
    return [ds[i] for i in range(len(ds))]


def _files(root):
    return {
        f: (root / f).read_bytes()
        for f in ("manifest.json", *(shard_name(j) for j in range(CONFIG.n_shards)))
    }


# ------------------------------------------------------------------ config and files


def test_the_cli_config_is_the_recorded_one_with_the_car(car_dir):
    assert load_generation_config(car_dir) == CONFIG  # CarSpec read back from JSON
    params = json.loads((car_dir / "manifest.json").read_text())["params"]
    assert params["car"] == CONFIG.car.params()
    assert params["car"]["footprint"] == "1.25,0.625,0.375"  # the sets' car at half size
    assert params["car"]["steerings"] == ["dubins", "reeds-shepp"]
    assert params["car"]["radius_range"] == [r / 2 for r in CarSpec().radius_range]
    assert params["region_radius"] == 1.0 and params["min_distance_fraction"] == 0.3
    assert CempDataset(car_dir).car == params["car"]


def test_car_shards_store_poses_radii_and_steering(car_dir):
    a = read_shard(car_dir / shard_name(2))
    n = len(CONFIG.shard_range(2))
    assert set(CAR_ARRAYS) <= set(a) and n == 2
    assert a["starts"].shape == a["goals"].shape == (n, 3) and a["paths"].shape[1] == 3
    assert a["radii"].dtype == np.float64 and a["reverse"].dtype == bool
    assert a["reverse"].tolist() == [True, True]  # samples 6, 7: Reeds-Shepp


def test_same_bytes_from_parts_and_after_a_lost_shard(car_dir, tmp_path):
    shared = tmp_path / "parts"
    for i in range(2):
        generate_dataset(shared, CONFIG, part=(i, 2), progress=False)
    merge_parts(shared, [])
    assert _files(shared) == _files(car_dir)
    (shared / shard_name(1)).unlink()
    (shared / "manifest.json").unlink()
    generate_dataset(shared, CONFIG, progress=False)
    assert _files(shared) == _files(car_dir)


def test_a_point_dataset_keeps_its_parameters_and_hash():
    point = GenerationConfig(count=24, size=(64, 64), shard_size=8, seed=3)
    params = point.params()
    assert "car" not in params
    assert set(params) == {
        "count", "size", "families", "seed", "shard_size", "region_radius",
        "min_distance_fraction", "split",
    }  # fmt: skip
    blob = json.dumps({"v": FORMAT_VERSION, **params}, sort_keys=True)
    assert point.params_hash() == hashlib.sha256(blob.encode()).hexdigest()[:16]
    # the hash of this config (the tests' TINY_DATA) before issue #28 (layout.py of 6caed1c):
    # datasets made then must still resume and read
    assert point.params_hash() == "7b3cc2444dbbfda0"
    car = GenerationConfig(count=24, size=(64, 64), shard_size=8, seed=3, car=CarSpec())
    assert car.params_hash() != point.params_hash()


def test_car_spec_refuses_bad_settings():
    cases = [
        ({"radius_range": (0.0, 1.0)}, "0 < low <= high"),
        ({"radius_range": (3.0, 2.0)}, "0 < low <= high"),
        ({"radius_range": (1.0, 2.0, 3.0)}, "radius_range must be \\(low, high\\)"),
        ({"steerings": ("tank",)}, "unknown steerings \\['tank'\\]; valid: dubins"),
        ({"steerings": ()}, "unknown steerings"),
        ({"footprint": "wide"}, "LENGTH,WIDTH"),
        ({"clearance": -0.1}, "non-negative"),
        ({"straight": -1.0}, "non-negative"),
        ({"label_weight": 0.5}, "label_weight must be >= 1"),
        ({"label_weight": float("nan")}, "label_weight must be >= 1"),
    ]
    for kw, message in cases:
        with pytest.raises(ConfigError, match=message):
            CarSpec(**kw)
    assert CarSpec.scaled(128) == CarSpec()  # the defaults are the 128-cell values
    big = CarSpec.scaled(256)
    assert (big.footprint, big.clearance) == ("5,2.5,1.5", 1.0)
    assert big.radius_range == tuple(2 * r for r in CarSpec().radius_range)
    assert GenerationConfig(count=1, size=(96, 64), car=big).region_radius == 1.5


# ------------------------------------------------------------------ samples


def test_reader_car_fields(samples):
    spec = CONFIG.car
    for i, s in enumerate(samples):
        assert s.is_car and s.family == FAMILIES[i % 4]
        steering = spec.steerings[(i // len(FAMILIES)) % len(spec.steerings)]
        assert s.reverse is (steering == "reeds-shepp")
        assert spec.radius_range[0] <= s.turning_radius <= spec.radius_range[1]
        assert s.footprint == spec.footprint
        assert s.start_pose.shape == s.goal_pose.shape == (3,)
        assert -np.pi <= s.start_theta < np.pi and -np.pi <= s.goal_theta < np.pi
        poses = s.path_poses
        assert poses.shape == (len(s.path_xy), 3) and len(poses) >= 2
        np.testing.assert_array_equal(poses[0], s.start_pose)
        np.testing.assert_array_equal(poses[-1], s.goal_pose)
    assert len({s.turning_radius for s in samples}) == len(samples)  # drawn per sample


def test_sample_problem_is_a_car_problem_with_free_end_poses(samples):
    for s in samples:
        p = s.problem()
        assert isinstance(p, CarProblem)
        steering = "reeds-shepp" if s.reverse else "dubins"
        assert p.robot == car_robot(CONFIG.car, s.turning_radius, steering)
        fp = p.robot.footprint.kernel_params()
        for pose in (s.start_pose, s.goal_pose):
            assert pose_is_free_exact(s.occupancy, fp, *pose)
        np.testing.assert_array_equal(p.map.occupancy, s.occupancy)
        assert (p.start, p.goal) == (tuple(s.start_pose), tuple(s.goal_pose))


def test_parking_goals_are_bays_at_the_reference(samples):
    from rpnn.maps.families.parking import bay_poses

    for s in samples:
        if s.family == "parking":
            bays = bay_poses(s.occupancy, s.problem().robot.footprint.length)
            assert any(np.allclose(b, s.goal_pose) for b in bays)


def test_the_label_is_the_widened_swept_region_of_the_label_path(samples):
    from rpnn.evaluation.car_sets import check_path

    for s in samples:
        robot = s.problem().robot
        occ = s.occupancy
        swept = robot.swept_cells(s.path_poses, occ.shape)
        assert swept.any() and not (swept & occ).any()  # the label path is collision-free
        assert not (s.region & occ).any()
        assert (s.region | ~swept).all()  # every swept cell is labelled
        # within region_radius of a swept cell (cell centres), every free such cell
        near = ndimage.distance_transform_edt(~swept) <= CONFIG.region_radius + 1e-9
        np.testing.assert_array_equal(s.region, near & ~occ)
        assert s.region.sum() > swept.sum()  # widening by 1 cell at 64 adds cells
        length = sum(
            steering_path(robot.steering, a, b, robot.turning_radius).length
            for a, b in zip(s.path_poses[:-1], s.path_poses[1:])
        )
        assert s.cost == pytest.approx(length, rel=1e-12)
        assert check_path(s.problem(), s.path_poses, s.cost) is None


def test_a_stored_seed_regenerates_its_car_sample(samples):
    again = make_sample(6, CONFIG)
    s = samples[6]
    assert again["seed"] == s.seed and again["cost"] == s.cost
    assert again["radius"] == s.turning_radius and again["reverse"] == s.reverse
    np.testing.assert_array_equal(again["region"], s.region)
    np.testing.assert_array_equal(again["path_xy"], s.path_poses)


def test_cli_steering_and_min_distance(tmp_path):
    out = tmp_path / "rs"
    argv = [
        "generate", "--out", str(out), "--count", "2", "--size", "64", "--robot", "car",
        "--families", "city", "--steering", "reeds-shepp", "--min-distance", "0.4",
        "--no-progress",
    ]  # fmt: skip
    assert main(argv) == 0
    config = load_generation_config(out)
    assert config.car.steerings == ("reeds-shepp",) and config.min_distance_fraction == 0.4
    ds = CempDataset(out)
    for s in (ds[0], ds[1]):
        assert s.reverse
        gap = np.hypot(*(s.start_xy - s.goal_xy))
        assert gap >= 0.4 * 64


def test_a_family_without_car_problems_is_one_error(tmp_path, monkeypatch, capsys):
    import rpnn.data.car as car_mod

    monkeypatch.setattr(car_mod, "MAP_ATTEMPTS", 2)  # each map fails at once: no pose pair
    argv = [
        "generate", "--out", str(tmp_path / "far"), "--count", "1", "--size", "64",
        "--robot", "car", "--families", "city", "--min-distance", "0.999", "--no-progress",
    ]  # fmt: skip
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "family 'city' gave no car problem with a label path in 2 maps" in err
    assert "lower min_distance_fraction" in err and err.count("\n") == 1
    argv[argv.index("0.999")] = "1.5"  # not a share of the side: refused before any map
    assert main(argv) == 2
    assert "min_distance_fraction is a share of the map side" in capsys.readouterr().err


def test_dataset_export_keeps_a_car_samples_poses_and_robot(tmp_path):
    d = tmp_path / "d"
    argv = ["generate", "--out", str(d), "--count", "1", "--size", "64", "--robot", "car",
            "--families", "city", "--no-progress"]  # fmt: skip
    assert main(argv) == 0
    assert main(["dataset", "export", str(d), "--index", "0", "--out", str(tmp_path / "e")]) == 0
    problem = json.loads((tmp_path / "e" / "problem.json").read_text())
    s = CempDataset(d)[0]
    assert problem["start"] == s.start_pose.tolist() and problem["goal"] == s.goal_pose.tolist()
    assert np.array(problem["path"]).shape == s.path_poses.shape
    assert problem["robot"] == {"turning_radius": s.turning_radius, "reverse": s.reverse,
                                "footprint": s.footprint}  # fmt: skip

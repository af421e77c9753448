"""The model-input contract (rpnn.maps.encoding): shapes, resampling, marks, encodings
(the point encodings and the car encoding of issue #28)."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest
import torch
from torch.nn import functional as F

import rpnn.maps.encoding as enc
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.encoding import (
    CAR_CHANNELS,
    CAR_ENCODINGS,
    ENCODING_CHANNELS,
    ENCODINGS,
    GOAL_RGB,
    NET_MULTIPLE,
    RADIUS_UNIT_PX,
    START_RGB,
    area_resample,
    car_encoding,
    channel_encoding,
    default_mark_radius,
    disk_mask,
    encode_input,
    encode_problem,
    net_input_shape,
    resample_label,
    rgb_encoding,
    target_shape,
)
from rpnn.maps.io import render_problem_rgb
from rpnn.maps.poses import CarProblem, CarRobot, Footprint


def _reference_resample(values: np.ndarray, out_shape) -> np.ndarray:
    """Slow reference: dense overlap matrices."""

    def overlap(n_in, n_out):
        scale = n_in / n_out
        lo = np.arange(n_out) * scale
        cells = np.arange(n_in)
        a = np.minimum(lo[:, None] + scale, cells + 1.0) - np.maximum(lo[:, None], cells)
        return np.clip(a, 0.0, None) / scale

    v = np.asarray(values, dtype=np.float64)
    return overlap(v.shape[0], out_shape[0]) @ v @ overlap(v.shape[1], out_shape[1]).T


def _problem(shape=(64, 64)) -> PlanningProblem:
    occ = np.zeros(shape, dtype=bool)
    h, w = shape
    occ[h // 4 : 3 * h // 4, w // 2 - 2 : w // 2 + 2] = True
    return PlanningProblem(GridMap(occ), (5.5, 10.5), (w - 5.5, h - 10.5))


def _coloured(img: np.ndarray, rgb) -> np.ndarray:
    return np.all(img == np.array(rgb, np.float32)[:, None, None], axis=0)


# ------------------------------------------------------------------ module hygiene


def test_encoding_imports_only_numpy_errors_and_geometry():
    tree = ast.parse(Path(enc.__file__).read_text())
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    allowed_rpnn = ("rpnn.errors", "rpnn.geometry")
    for name in imported:
        if name.startswith("rpnn"):
            assert name.startswith(allowed_rpnn), name
        else:
            assert name in {"__future__", "collections.abc", "math", "numpy"}, name


# ------------------------------------------------------------------ shapes


def test_target_shape_rules():
    assert target_shape((64, 64)) == (64, 64)
    assert target_shape((64, 64), 16) == (16, 16)
    assert target_shape((64, 128), 32) == (16, 32)
    assert target_shape((100, 30), 10) == (10, 3)
    assert target_shape((64, 64), (8, 16)) == (8, 16)
    assert target_shape((64, 64), np.int64(32)) == (32, 32)
    for bad in (0, -4, 2.5, True, (0, 4), (4,), (4, 4, 4), (4.5, 4)):
        with pytest.raises(ValueError, match="resolution"):
            target_shape((64, 64), bad)


@pytest.mark.parametrize(
    ("shape", "resolution", "expected"),
    [((256, 256), 128, (128, 128)), ((40, 72), 128, (64, 128)), ((256, 20), 128, (128, 16))],
)
def test_net_input_shape_rounds_to_the_net_multiple(shape, resolution, expected):
    got = net_input_shape(shape, resolution)
    assert got == expected and got[0] % NET_MULTIPLE == 0 and got[1] % NET_MULTIPLE == 0


# ------------------------------------------------------------------ area resampling


@pytest.mark.parametrize(
    "out_shape", [(32, 32), (64, 64), (100, 100), (128, 128), (300, 300), (50, 70), (77, 333)]
)
def test_area_resample_matches_reference(out_shape):
    v = np.random.default_rng(0).random((128, 128)) < 0.3
    out = area_resample(v, out_shape)
    assert out.shape == out_shape and out.dtype == np.float32
    np.testing.assert_allclose(out, _reference_resample(v, out_shape), atol=1e-5)
    assert abs(out.mean() - v.mean()) < 1e-5  # area averaging preserves the mean


@pytest.mark.parametrize("factor", [(2, 2), (3, 1), (4, 4), (8, 8), (4, 16), (12, 12)])
def test_area_resample_integer_blocks_are_exact_counts(factor):
    """Every bool block-mean path gives the block's count times 1 / (fy fx), exactly."""
    fy, fx = factor
    v = np.random.default_rng(1).random((48 * fy, 24 * fx)) < 0.4
    counts = v.reshape(48, fy, 24, fx).sum(axis=(1, 3))
    expected = counts.astype(np.uint8) * np.float32(1.0 / (fy * fx))
    np.testing.assert_array_equal(area_resample(v, (48, 24)), expected)


def test_area_resample_checkerboard_is_grey():
    checker = (np.add.outer(np.arange(64), np.arange(64)) % 2).astype(bool)
    np.testing.assert_allclose(area_resample(checker, (32, 32)), 0.5)


# ------------------------------------------------------------------ label resampling

_LABEL_SHAPES = [
    ((64, 64), (32, 32)),
    ((64, 64), (128, 128)),
    ((64, 64), (48, 48)),
    ((64, 64), (96, 20)),
    ((37, 53), (16, 16)),
    ((37, 53), (75, 128)),
    ((45, 77), (11, 131)),
    ((131, 67), (128, 66)),
    ((5, 9), (1, 1)),
    ((7, 3), (7, 8)),
    ((1, 13), (4, 5)),
]


@pytest.mark.parametrize(("shape", "out"), _LABEL_SHAPES)
def test_resample_label_equals_torch_adaptive_max_pool(shape, out):
    rng = np.random.default_rng(sum(shape) + sum(out))
    for density in (0.02, 0.3, 0.9):
        mask = rng.random(shape) < density
        ref = F.adaptive_max_pool2d(torch.from_numpy(mask.astype(np.float32))[None, None], out)
        got = resample_label(mask, out)
        assert got.dtype == np.float32 and got.shape == out
        np.testing.assert_array_equal(got, ref[0, 0].numpy())
    values = rng.random(shape).astype(np.float32)  # the max, not just "any"
    ref = F.adaptive_max_pool2d(torch.from_numpy(values)[None, None], out)[0, 0].numpy()
    np.testing.assert_array_equal(resample_label(values, out), ref)


def test_resample_label_keeps_the_map_resolution_label():
    m = np.random.default_rng(3).random((9, 6)) < 0.5
    np.testing.assert_array_equal(resample_label(m, (9, 6)), m.astype(np.float32))
    with pytest.raises(ValueError, match="2-D"):
        resample_label(np.zeros((2, 2, 2), dtype=bool), (1, 1))


# ------------------------------------------------------------------ marks


def test_default_mark_radius_is_one_rule():
    assert default_mark_radius((256, 256)) == pytest.approx(3.84)
    assert default_mark_radius((100, 200)) == pytest.approx(3.0)
    assert default_mark_radius((5, 7)) == 1.0
    assert default_mark_radius((128, 64)) == pytest.approx(enc.MARK_RADIUS_FRACTION * 128)


def test_disk_mask_is_the_pixels_within_the_radius():
    rng = np.random.default_rng(7)
    rr, cc = np.mgrid[:23, :31]
    for _ in range(300):
        cx, cy = rng.uniform(0, 31), rng.uniform(0, 23)
        radius = rng.uniform(0.75, 6)  # > sqrt(1/2): the point's own pixel is inside
        expected = (cc + 0.5 - cx) ** 2 + (rr + 0.5 - cy) ** 2 <= radius * radius
        np.testing.assert_array_equal(disk_mask((23, 31), (cx, cy), radius), expected)


def test_disk_mask_never_vanishes_inside_the_image():
    for cx, cy in ((3.0, 4.0), (0.01, 9.99), (7.99, 0.2)):
        mask = disk_mask((10, 8), (cx, cy), 0.1)
        assert mask.sum() == 1 and mask[int(cy), int(cx)]
    assert not disk_mask((10, 8), (30.0, 30.0), 2.0).any()  # far outside: nothing


def test_problem_png_marks_are_the_model_input_disks():
    """The RGB problem PNG and the rgb encoding draw the same disks (free map, map size)."""
    occ = np.zeros((256, 200), dtype=bool)
    p = PlanningProblem(GridMap(occ), (40.5, 30.5), (170.5, 220.5))
    png = render_problem_rgb(p)
    x = rgb_encoding(occ, p.start_xy, p.goal_xy)
    np.testing.assert_array_equal(np.all(png == (255, 0, 0), axis=-1), _coloured(x, START_RGB))
    np.testing.assert_array_equal(np.all(png == (0, 0, 255), axis=-1), _coloured(x, GOAL_RGB))


# ------------------------------------------------------------------ encodings


def test_rgb_encoding_colours_at_map_size():
    p = _problem()
    img = rgb_encoding(p.map.occupancy, p.start_xy, p.goal_xy)
    assert img.shape == (3, 64, 64) and img.dtype == np.float32
    assert img.min() >= 0.0 and img.max() <= 1.0
    np.testing.assert_array_equal(img[:, 32, 32], [0, 0, 0])  # obstacle: black
    np.testing.assert_array_equal(img[:, 2, 60], [1, 1, 1])  # free: white
    np.testing.assert_array_equal(img[:, 10, 5], START_RGB)  # start cell (row 10, col 5)
    np.testing.assert_array_equal(img[:, 53, 58], GOAL_RGB)
    red, blue = _coloured(img, START_RGB), _coloured(img, GOAL_RGB)
    # radius 1.5 % of 64 < 1 -> 1 px: the disk covers the cell and its 4 neighbours at most
    assert 1 <= red.sum() <= 5 and 1 <= blue.sum() <= 5


def test_rgb_encoding_disk_radius_scales_with_size():
    occ = np.zeros((256, 256), dtype=bool)
    img = rgb_encoding(occ, (128.5, 128.5), (20.5, 20.5))
    red = (img[0] == 1) & (img[1] == 0)
    radius = 0.015 * 256
    assert red.sum() == pytest.approx(np.pi * radius**2, rel=0.25)
    ys, xs = np.nonzero(red)
    assert xs.mean() == pytest.approx(128, abs=0.6) and ys.mean() == pytest.approx(128, abs=0.6)


@pytest.mark.parametrize("size", [32, 100, 128, 512])
def test_rgb_encoding_resizes_square_maps(size):
    p = _problem((256, 256))
    img = rgb_encoding(p.map.occupancy, p.start_xy, p.goal_xy, size=size)
    assert img.shape == (3, size, size) and img.dtype == np.float32
    assert 0.0 <= img.min() and img.max() <= 1.0
    grey = img[1]  # green is untouched by the disks
    reference = 1.0 - _reference_resample(p.map.occupancy, (size, size))
    disks = (img[0] != img[1]) | (img[2] != img[1])
    np.testing.assert_allclose(grey[~disks], reference[~disks], atol=1e-5)
    s = size / 256
    r, c = int(p.start_xy[1] * s), int(p.start_xy[0] * s)
    np.testing.assert_array_equal(img[:, r, c], START_RGB)
    r, c = int(p.goal_xy[1] * s), int(p.goal_xy[0] * s)
    np.testing.assert_array_equal(img[:, r, c], GOAL_RGB)


def test_rgb_encoding_grey_values_when_downsampling():
    occ = np.zeros((64, 64), dtype=bool)
    occ[:, 33] = True  # a 1-cell wall becomes a half-grey column at half resolution
    img = rgb_encoding(occ, (5.5, 5.5), (60.5, 60.5), size=32)
    np.testing.assert_allclose(img[:, 20, 16], 0.5)


def test_rgb_encoding_non_square_keeps_the_scale():
    p = _problem((200, 300))
    img = rgb_encoding(p.map.occupancy, p.start_xy, p.goal_xy, size=150)
    assert img.shape == (3, 100, 150)
    img2 = rgb_encoding(p.map.occupancy, p.start_xy, p.goal_xy, size=(40, 60))
    assert img2.shape == (3, 40, 60)
    assert rgb_encoding(p.map.occupancy, p.start_xy, p.goal_xy).shape == (3, 200, 300)


@pytest.mark.parametrize("fn", [rgb_encoding, channel_encoding])
def test_encodings_reject_bad_input(fn):
    with pytest.raises(ValueError, match="2-D"):
        fn(np.zeros((2, 3, 4), dtype=bool), (1, 1), (2, 2))
    with pytest.raises(ValueError, match="resolution"):
        fn(np.zeros((8, 8), dtype=bool), (1, 1), (2, 2), size=0)


@pytest.mark.parametrize("shape", [(64, 64), (32, 32), (48, 20), (128, 128)])
def test_channel_disks_are_the_rgb_disks(shape):
    p = _problem((64, 64))
    occ = p.map.occupancy
    x = encode_input(occ, p.start_xy, p.goal_xy, shape, "rgb")
    c = encode_input(occ, p.start_xy, p.goal_xy, shape, "channels")
    np.testing.assert_array_equal(c[1] == 1, _coloured(x, START_RGB))
    np.testing.assert_array_equal(c[2] == 1, _coloured(x, GOAL_RGB))
    np.testing.assert_array_equal(c[0], area_resample(occ, shape))


def test_encode_input_dispatches_and_checks_the_name():
    p = _problem()
    for name, fn in ENCODINGS.items():
        if name in CAR_ENCODINGS:  # they take poses and a robot: the car section below
            continue
        np.testing.assert_array_equal(
            encode_input(p.map.occupancy, p.start_xy, p.goal_xy, (32, 32), name),
            fn(p.map.occupancy, p.start_xy, p.goal_xy, (32, 32)),
        )
    with pytest.raises(ValueError, match="valid: rgb, channels, car"):
        encode_input(p.map.occupancy, p.start_xy, p.goal_xy, (32, 32), "onehot")


# ------------------------------------------------------------------ the car encoding


def _car_problem(shape=(48, 96), reverse=True) -> CarProblem:
    occ = np.zeros(shape, dtype=bool)
    h, w = shape
    occ[h // 4 : 3 * h // 4, w // 2 - 2 : w // 2 + 2] = True
    robot = CarRobot(3.5, Footprint.rectangle(2.5, 1.25, 0.75), reverse=reverse)
    return CarProblem(GridMap(occ), (10.5, 12.25, 0.7), (w - 12.5, h - 10.0, -2.2), robot)


@pytest.mark.parametrize(
    ("map_shape", "size", "out_shape"),
    [((48, 96), 64, (32, 64)), ((64, 64), 32, (32, 32)), ((40, 40), 100, (100, 100))],
)
def test_car_encoding_channel_layout(map_shape, size, out_shape):
    p = _car_problem(map_shape)
    occ, (sx, sy, st), (gx, gy, gt) = p.map.occupancy, p.start, p.goal
    x = car_encoding(occ, p.start, p.goal, size, turning_radius=3.5, reverse=True)
    assert x.shape == (CAR_CHANNELS, *out_shape) and x.dtype == np.float32
    assert ENCODING_CHANNELS["car"] == CAR_CHANNELS == 9
    point = channel_encoding(occ, (sx, sy), (gx, gy), out_shape)
    np.testing.assert_array_equal(x[:3], point)  # obstacles and disks as "channels"
    start, goal = point[1] == 1, point[2] == 1
    for k, (disk, theta) in enumerate(((start, st), (goal, gt))):
        cos, sin = x[3 + 2 * k], x[4 + 2 * k]
        assert disk.any()
        np.testing.assert_allclose(cos[disk], np.cos(theta), atol=1e-7)
        np.testing.assert_allclose(sin[disk], np.sin(theta), atol=1e-7)
        assert not cos[~disk].any() and not sin[~disk].any()  # headings inside the disk only
    # the radius in pixels of the encoded image (not in map cells), over RADIUS_UNIT_PX
    px = 3.5 * max(out_shape) / max(map_shape)
    np.testing.assert_allclose(x[7], np.float32(px / RADIUS_UNIT_PX))
    assert np.all(x[8] == 1.0)
    dubins = car_encoding(occ, p.start, p.goal, size, turning_radius=3.5, reverse=False)
    assert np.all(dubins[8] == 0.0)
    np.testing.assert_array_equal(dubins[:8], x[:8])


def test_car_encoding_radius_plane_scales_with_the_resolution_not_the_map():
    occ = np.zeros((64, 64), dtype=bool)
    pose_a, pose_b = (10.5, 10.5, 0.0), (50.5, 50.5, 1.0)
    planes = [
        car_encoding(occ, pose_a, pose_b, size, turning_radius=r, reverse=False)[7, 0, 0]
        for size, r in ((64, 4.0), (32, 4.0), (128, 4.0), (64, 8.0))
    ]
    # 4 cells at 64 px are 4 px; at 32 px 2 px, at 128 px 8 px; 8 cells at 64 px are 8 px
    assert planes == pytest.approx([0.5, 0.25, 1.0, 1.0])


def test_car_encoding_mark_radius_is_in_pixels_of_the_encoded_image():
    p = _car_problem((64, 64))
    occ = p.map.occupancy
    x = car_encoding(occ, p.start, p.goal, 32, 3.0, turning_radius=2.0, reverse=True)
    disk = disk_mask((32, 32), (p.start[0] / 2, p.start[1] / 2), 3.0)
    np.testing.assert_array_equal(x[1] == 1, disk)
    np.testing.assert_array_equal(x[3] != 0, disk & (np.cos(p.start[2]) != 0))


def test_car_encoding_rejects_bad_poses_and_radii():
    occ = np.zeros((32, 32), dtype=bool)
    good = (5.5, 5.5, 0.0)
    for bad in ((5.5, 5.5), (5.5, 5.5, 0.0, 1.0), (5.5, np.nan, 0.0), (5.5, 5.5, np.inf)):
        with pytest.raises(ValueError, match="start pose must be three finite numbers"):
            car_encoding(occ, bad, good, turning_radius=2.0, reverse=False)
        with pytest.raises(ValueError, match="goal pose must be three finite numbers"):
            car_encoding(occ, good, bad, turning_radius=2.0, reverse=False)
    for radius in (0.0, -1.0, np.nan, np.inf):
        with pytest.raises(ValueError, match="turning radius must be a positive number"):
            car_encoding(occ, good, (20.5, 20.5, 1.0), turning_radius=radius, reverse=True)
    with pytest.raises(ValueError, match="2-D"):
        car_encoding(np.zeros((2, 3, 4), bool), good, good, turning_radius=1.0, reverse=True)


def test_encode_input_checks_the_robot_against_the_encoding():
    p = _car_problem((64, 64))
    occ, start, goal = p.map.occupancy, p.start, p.goal
    for robot in ({}, {"turning_radius": 3.0}, {"reverse": True}):
        with pytest.raises(ValueError, match="is for car problems: give turning_radius"):
            encode_input(occ, start, goal, (32, 32), "car", **robot)
    for name in ("rgb", "channels"):
        for robot in ({"turning_radius": 3.0, "reverse": True}, {"reverse": False}):
            with pytest.raises(ValueError, match="is for point problems; a car problem"):
                encode_input(occ, start[:2], goal[:2], (32, 32), name, **robot)
    np.testing.assert_array_equal(
        encode_input(occ, start, goal, (32, 32), "car", 2.5, turning_radius=3.0, reverse=1),
        car_encoding(occ, start, goal, (32, 32), 2.5, turning_radius=3.0, reverse=True),
    )
    assert set(CAR_ENCODINGS) <= set(ENCODINGS) and set(ENCODING_CHANNELS) == set(ENCODINGS)


@pytest.mark.parametrize("encoding", ["rgb", "channels"])
def test_encode_problem_of_a_point_problem_is_encode_input(encoding):
    p = _problem((48, 80))
    for shape, mark in (((32, 48), None), ((64, 96), 2.5)):
        np.testing.assert_array_equal(
            encode_problem(p, shape, encoding, mark),
            encode_input(p.map.occupancy, p.start_xy, p.goal_xy, shape, encoding, mark),
        )
    with pytest.raises(ValueError, match="is for car problems"):
        encode_problem(p, (32, 48), "car")


@pytest.mark.parametrize("reverse", [True, False])
def test_encode_problem_of_a_car_problem_is_the_car_encoding(reverse):
    p = _car_problem((48, 96), reverse=reverse)
    x = encode_problem(p, (32, 64), "car", 1.5)
    expected = car_encoding(
        p.map.occupancy, p.start, p.goal, (32, 64), 1.5, turning_radius=3.5, reverse=reverse
    )
    np.testing.assert_array_equal(x, expected)
    assert x[8, 0, 0] == float(reverse)
    with pytest.raises(ValueError, match="is for point problems"):
        encode_problem(p, (32, 64), "channels")  # a point model cannot take a car

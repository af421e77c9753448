"""The metric frame (``rpnn.maps.frame.MetricFrame``): hand-computed poses, the flips of
``y`` and of headings, round trips, and the frame on ``GridMap``."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rpnn.errors import ConfigError, InvalidMapError
from rpnn.maps.frame import MetricFrame
from rpnn.maps.grid import GridMap


def test_hand_computed_without_yaw():
    f = MetricFrame(0.5, height=10, origin_x=1.0, origin_y=2.0)
    # the origin is the image's lower-left corner: cell-space (0, H)
    np.testing.assert_allclose(f.points_to_cells((1.0, 2.0)), [0.0, 10.0])
    # 3 cells right, 4 cells up from the lower-left corner: column 3, 6 rows from the top
    np.testing.assert_allclose(f.points_to_cells((2.5, 4.0)), [3.0, 6.0])
    np.testing.assert_allclose(f.points_to_world((3.0, 6.0)), [2.5, 4.0])
    # the top-left corner of the image is the world's (origin_x, origin_y + H * res)
    np.testing.assert_allclose(f.points_to_world((0.0, 0.0)), [1.0, 7.0])
    # facing world north (yaw pi/2) is facing up the image: theta -pi/2 (towards -y)
    np.testing.assert_allclose(f.to_cells((2.5, 4.0, math.pi / 2)), [3.0, 6.0, -math.pi / 2])
    np.testing.assert_allclose(f.to_cells((2.5, 4.0, 0.3)), [3.0, 6.0, -0.3])
    np.testing.assert_allclose(f.to_world((3.0, 6.0, 0.3)), [2.5, 4.0, -0.3])
    assert f.to_cells_length(2.0) == 4.0 and f.to_world_length(4.0) == 2.0
    assert f.origin == (1.0, 2.0, 0.0)


def test_hand_computed_with_yaw():
    # rotated a quarter turn: the image's +x (columns) runs along the world's +y, and its
    # "up" (-y in cells) along the world's -x
    f = MetricFrame(1.0, height=4, origin_x=10.0, origin_y=20.0, origin_yaw=math.pi / 2)
    np.testing.assert_allclose(f.points_to_world((1.0, 4.0)), [10.0, 21.0], atol=1e-12)
    np.testing.assert_allclose(f.points_to_world((0.0, 3.0)), [9.0, 20.0], atol=1e-12)
    np.testing.assert_allclose(f.points_to_cells((9.0, 21.0)), [1.0, 3.0], atol=1e-12)
    # heading along the columns (theta 0) is world yaw pi/2; up the image (theta -pi/2)
    # is world -x (yaw pi, wrapped to -pi)
    np.testing.assert_allclose(f.to_world((1.0, 3.0, 0.0)), [9.0, 21.0, math.pi / 2], atol=1e-12)
    np.testing.assert_allclose(f.to_world((1.0, 3.0, -math.pi / 2))[2], -math.pi, atol=1e-12)


def test_round_trips_and_shapes():
    rng = np.random.default_rng(0)
    f = MetricFrame(0.05, height=128, origin_x=-3.2, origin_y=1.7, origin_yaw=0.4)
    cells = np.column_stack([rng.uniform(0, 128, (50, 2)), rng.uniform(-math.pi, math.pi, 50)])
    world = f.to_world(cells)
    assert world.shape == (50, 3)
    np.testing.assert_allclose(f.to_cells(world), cells, atol=1e-9)
    np.testing.assert_allclose(f.to_world(f.to_cells(world)), world, atol=1e-9)
    batch = cells.reshape(5, 10, 3)
    np.testing.assert_allclose(f.to_world(batch), world.reshape(5, 10, 3))
    assert np.all((world[:, 2] >= -math.pi) & (world[:, 2] < math.pi))
    # distances scale by the resolution, whatever the yaw (a rotation and a mirror)
    d_cells = np.linalg.norm(cells[1:, :2] - cells[:-1, :2], axis=1)
    d_world = np.linalg.norm(world[1:, :2] - world[:-1, :2], axis=1)
    np.testing.assert_allclose(d_world, 0.05 * d_cells)


def test_a_left_turn_in_cells_is_a_right_turn_in_the_world():
    f = MetricFrame(0.1, height=50, origin_yaw=0.7)
    # driving forward along +x with theta growing: the car curves towards +y in cells
    theta = np.linspace(0.0, 1.0, 11)
    cells = np.column_stack([10 + np.sin(theta), 20 + 1 - np.cos(theta), theta])
    world = f.to_world(cells)
    assert np.all(np.diff(world[:, 2]) < 0)  # yaw shrinks: clockwise, a right turn
    # and the turn's centre lies on the car's right (negative cross product) in the world
    heading = np.array([math.cos(world[0, 2]), math.sin(world[0, 2])])
    centre = f.points_to_world((10.0, 21.0))
    to_centre = centre - world[0, :2]
    assert heading[0] * to_centre[1] - heading[1] * to_centre[0] < 0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"resolution": 0.0, "height": 4}, "resolution"),
        ({"resolution": float("nan"), "height": 4}, "resolution"),
        ({"resolution": 0.1, "height": 0}, "height"),
        ({"resolution": 0.1, "height": True}, "height"),
        ({"resolution": 0.1, "height": 4, "origin_x": float("inf")}, "origin_x"),
    ],
)
def test_bad_frames(kwargs, message):
    with pytest.raises(ConfigError, match=message):
        MetricFrame(**kwargs)
    with pytest.raises(ConfigError, match="shape"):
        MetricFrame(0.1, 4).to_cells((1.0, 2.0))


def test_gridmap_carries_a_frame():
    occ = np.zeros((6, 8), dtype=bool)
    f = MetricFrame(0.05, height=6, origin_x=1.0)
    m = GridMap(occ, frame=f)
    assert m.frame is f and GridMap(occ).frame is None
    # the frame is where the map lies, not what it is: equality and hash ignore it
    assert m == GridMap(occ) and hash(m) == hash(GridMap(occ))
    with pytest.raises(InvalidMapError, match="height"):
        GridMap(occ, frame=MetricFrame(0.05, height=8))
    with pytest.raises(InvalidMapError, match="MetricFrame"):
        GridMap(occ, frame=(0.05, 1.0, 0.0))

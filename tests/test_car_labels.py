"""The label's geometric core: the cells a car's footprint sweeps along a path."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reference.swept_slow import swept_cells_slow  # noqa: E402
from rpnn.errors import ConfigError, InvalidProblemError  # noqa: E402
from rpnn.maps.poses import CarRobot, Footprint  # noqa: E402


def _block(shape, rows, cols):
    out = np.zeros(shape, dtype=bool)
    out[rows[0] : rows[1] + 1, cols[0] : cols[1] + 1] = True
    return out


def test_straight_drive_of_an_axis_aligned_rectangle_sweeps_its_rectangle():
    # 2 x 1 centred on the reference point, driven from x = 10.5 to 20.5 on y = 10.5: the
    # union spans x in [9.5, 21.5], y in [10, 11]; rows 9 and 11 are only touched
    car = CarRobot(3.0, Footprint.rectangle(2.0, 1.0), reverse=False)
    got = car.swept_cells([(10.5, 10.5, 0.0), (20.5, 10.5, 0.0)], (32, 32))
    assert np.array_equal(got, _block((32, 32), (10, 10), (9, 21)))


def test_a_disc_sweeps_the_cells_within_its_radius_not_those_it_touches():
    # centred on a grid corner: radius 1 touches the four next cells only at a point
    d1 = CarRobot(3.0, Footprint.disc(1.0)).swept_cells([(10.0, 10.0, 0.4)], (20, 20))
    assert np.array_equal(d1, _block((20, 20), (9, 10), (9, 10)))
    # radius 1.5 reaches the diagonal cells (corner at sqrt 2 < 1.5), not the next ring
    d15 = CarRobot(3.0, Footprint.disc(1.5)).swept_cells([(10.0, 10.0, 0.4)], (20, 20))
    assert np.array_equal(d15, _block((20, 20), (8, 11), (8, 11)))
    # an offset disc follows the heading
    off = CarRobot(3.0, Footprint.disc(1.0, offset=2.0)).swept_cells([(8.0, 10.0, 0.0)], (20, 20))
    assert np.array_equal(off, d1)


def test_rotated_poses_turn_the_swept_cells():
    car = CarRobot(3.0, Footprint.rectangle(4.0, 1.5))
    # heading +y: x in [9.75, 11.25], y in [8.5, 12.5]
    up = car.swept_cells([(10.5, 10.5, math.pi / 2)], (20, 20))
    assert np.array_equal(up, _block((20, 20), (8, 12), (9, 11)))
    flat = car.swept_cells([(10.5, 10.5, 0.0)], (20, 20))
    assert np.array_equal(flat, _block((20, 20), (9, 11), (8, 12)))
    # a 2 x 2 square at 45 degrees on a grid corner: the diamond |dx| + |dy| <= sqrt 2
    # meets the 4 x 4 block around the corner but its four corner cells
    diamond = CarRobot(3.0, Footprint.rectangle(2.0, 2.0)).swept_cells(
        [(10.0, 10.0, math.pi / 4)], (20, 20)
    )
    want = _block((20, 20), (8, 11), (8, 11))
    want[[8, 8, 11, 11], [8, 11, 8, 11]] = False
    assert np.array_equal(diamond, want)


@pytest.mark.parametrize("reverse", [False, True])
def test_sweep_holds_every_cell_of_the_reference_points_path(reverse):
    # the reference point lies inside the footprint (back = 0.5 > 0), so the footprint
    # overlaps the open interior of every cell the point passes through
    rng = np.random.default_rng(3)
    car = CarRobot(3.5, Footprint.rectangle(2.5, 1.25, 0.75), reverse=reverse)
    for _ in range(5):
        poses = np.c_[rng.uniform(8, 56, 4), rng.uniform(8, 56, 4), rng.uniform(-3, 3, 4)]
        swept = car.swept_cells(poses, (64, 64))
        dense = car.curve_poses(poses)
        inside = (dense[:, 0] > 0) & (dense[:, 0] < 64) & (dense[:, 1] > 0) & (dense[:, 1] < 64)
        rc = np.floor(dense[inside][:, [1, 0]]).astype(int)
        assert swept[rc[:, 0], rc[:, 1]].all()
        # and nothing farther from the path than the footprint's reach
        far = np.argwhere(swept) + 0.5
        gap = np.min(np.hypot(far[:, None, 1] - dense[None, :, 0],
                              far[:, None, 0] - dense[None, :, 1]), axis=1)  # fmt: skip
        assert gap.max() <= car.footprint.reach + math.sqrt(0.5)


@pytest.mark.parametrize("kind", ["rectangle", "disc"])
def test_compiled_sweep_matches_the_plain_reference(kind):
    rng = np.random.default_rng(11 if kind == "disc" else 12)
    for _ in range(40):
        if kind == "disc":
            fp = Footprint.disc(rng.uniform(0.3, 2.0), rng.uniform(-1.0, 1.0))
        else:
            fp = Footprint.rectangle(rng.uniform(0.4, 4.0), rng.uniform(0.3, 2.0),
                                     rng.uniform(-1.0, 1.0))  # fmt: skip
        car = CarRobot(3.0, fp, reverse=bool(rng.integers(2)))
        # some poses on grid lines and at right angles, where touching decides
        poses = np.c_[rng.integers(0, 13, 3) * rng.choice([1.0, 0.5], 3) + 0.0,
                      rng.uniform(0, 10, 3), rng.choice([0.0, math.pi / 2, 1.1], 3)]  # fmt: skip
        got = car.swept_cells(poses, (10, 12), ds=1.5)
        want = swept_cells_slow(fp.kernel_params(), car.curve_poses(poses, 1.5), (10, 12))
        assert np.array_equal(got, want)


def test_cells_outside_the_map_are_dropped():
    car = CarRobot(3.0, Footprint.rectangle(4.0, 2.0))
    got = car.swept_cells([(0.5, 0.5, 0.0)], (5, 5))
    assert np.array_equal(got, _block((5, 5), (0, 1), (0, 2)))


@pytest.mark.parametrize(
    ("poses", "shape", "ds", "error"),
    [
        (np.zeros((0, 3)), (8, 8), None, InvalidProblemError),
        ([(1.0, 2.0)], (8, 8), None, InvalidProblemError),
        ([(1.0, math.nan, 0.0)], (8, 8), None, InvalidProblemError),
        ([(1.0, 1.0, 0.0)], (0, 8), None, ConfigError),
        ([(1.0, 1.0, 0.0)], "8x8", None, ConfigError),
        ([(1.0, 1.0, 0.0), (5.0, 5.0, 0.0)], (8, 8), 0.0, ConfigError),
    ],
)
def test_bad_input_raises(poses, shape, ds, error):
    with pytest.raises(error):
        CarRobot(3.0).swept_cells(poses, shape, ds)

"""Grid symmetries and training augmentation: a transformed sample is the sample of the
transformed problem (oracle recomputed), fresh pairs carry their own exact labels."""

from __future__ import annotations

import numpy as np
import pytest

from rpnn.data.augment import Augmentation, item_rng, symmetric
from rpnn.data.reader import CempDataset
from rpnn.data.torch_dataset import RegionDataset
from rpnn.errors import ConfigError
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.transforms import DIHEDRAL, transform_grid, transform_points, transformed_shape
from rpnn.oracle import region_mask, shortest_path


def test_the_eight_symmetries_are_distinct_and_move_cells_with_their_centres():
    rng = np.random.default_rng(0)
    grid = rng.random((5, 7))
    images = [transform_grid(grid, k) for k in DIHEDRAL]
    assert len({im.tobytes() + bytes(im.shape) for im in images}) == 8
    for k, im in zip(DIHEDRAL, images):
        assert im.shape == transformed_shape(grid.shape, k)
        for r, c in ((0, 0), (4, 6), (2, 3), (1, 5)):
            x, y = transform_points(np.array([c + 0.5, r + 0.5]), grid.shape, k)
            assert im[int(y), int(x)] == grid[r, c]


def test_symmetries_keep_lengths():
    pts = np.array([[0.3, 0.2], [4.1, 2.7], [6.5, 4.9]])
    length = np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()
    for k in DIHEDRAL:
        q = transform_points(pts, (5, 7), k)
        assert np.linalg.norm(np.diff(q, axis=0), axis=1).sum() == pytest.approx(length)


@pytest.mark.parametrize("bad", [-1, 8, 2.0, True])
def test_bad_symmetry_is_refused(bad):
    with pytest.raises(ValueError, match="int in 0..7"):
        transform_grid(np.zeros((2, 2)), bad)


def _oracle_sample(s, radius):
    result = shortest_path(PlanningProblem(GridMap(s.occupancy), s.start_xy, s.goal_xy))
    return result.cost, region_mask(s.occupancy, result.path_xy, radius)


def test_transformed_label_is_the_label_of_the_transformed_problem(tiny_data):
    ds = CempDataset(tiny_data)
    radius = ds.manifest["params"]["region_radius"]
    for i in range(min(len(ds), 6)):
        s = ds[i]
        for k in DIHEDRAL:
            t = symmetric(s, k)
            cost, region = _oracle_sample(t, radius)
            assert cost == pytest.approx(s.cost, abs=1e-9)
            np.testing.assert_array_equal(region, t.region)


def test_fresh_pairs_carry_their_exact_path_and_label(tiny_data):
    ds = CempDataset(tiny_data)
    radius = ds.manifest["params"]["region_radius"]
    aug = Augmentation(symmetries=False, fresh_pairs=1.0)
    moved = 0
    for i in range(min(len(ds), 6)):
        s = ds[i]
        t = aug.apply(s, item_rng(0, 0, s.index), radius)
        moved += not np.array_equal(t.start_xy, s.start_xy)
        cost, region = _oracle_sample(t, radius)
        assert cost == pytest.approx(t.cost, abs=1e-9)
        np.testing.assert_array_equal(region, t.region)
        np.testing.assert_array_equal(t.occupancy, s.occupancy)
    assert moved >= 5


def test_augmented_items_are_reproducible_and_change_with_the_epoch(tiny_data):
    aug = Augmentation(symmetries=True)
    a = RegionDataset(tiny_data, split=None, resolution=32, augment=aug, seed=3)
    b = RegionDataset(tiny_data, split=None, resolution=32, augment=aug, seed=3)
    plain = RegionDataset(tiny_data, split=None, resolution=32)
    same_epoch = [np.array_equal(a[i]["input"], b[i]["input"]) for i in range(len(a))]
    assert all(same_epoch)
    changed = sum(not np.array_equal(a[i]["input"], plain[i]["input"]) for i in range(len(a)))
    assert changed >= len(a) // 2  # 7 of 8 symmetries change a map
    first = [a[i]["input"].numpy().copy() for i in range(len(a))]
    a.set_epoch(1)
    assert any(not np.array_equal(first[i], a[i]["input"]) for i in range(len(a)))


def test_inactive_augmentation_is_none(tiny_data):
    ds = RegionDataset(tiny_data, augment=Augmentation(symmetries=False))
    assert ds.augment is None


def test_bad_fresh_pair_share_is_refused():
    with pytest.raises(ConfigError, match=r"fresh_pairs must be in \[0, 1\]"):
        Augmentation(fresh_pairs=1.5)

"""RegionDataset: shapes, encodings, label resampling that keeps covering the optimal path."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
import torch
from torch.utils.data import DataLoader

from rpnn.data import CempDataset, GenerationConfig, generate_dataset
from rpnn.data.reader import SPLITS
from rpnn.data.torch_dataset import RegionDataset
from rpnn.errors import DatasetError
from rpnn.maps.encoding import (
    CAR_ENCODINGS,
    ENCODINGS,
    GOAL_RGB,
    START_RGB,
    resample_label,
    rgb_encoding,
)

COUNT = 10
SIZE = 64
RESOLUTIONS = (64, 32, 16, 128)
ODD_RESOLUTIONS = (48, 96, 20)  # non-integer factors, down and up


@pytest.fixture(scope="session")
def root(tmp_path_factory):
    out = tmp_path_factory.mktemp("cemp64")
    config = GenerationConfig(count=COUNT, size=(SIZE, SIZE), shard_size=4, seed=1)
    generate_dataset(out, config, progress=False)
    return out


@pytest.fixture(scope="session")
def wide_root(tmp_path_factory):
    out = tmp_path_factory.mktemp("cemp32x64")
    config = GenerationConfig(count=3, size=(32, 64), shard_size=2, seed=2)
    generate_dataset(out, config, progress=False)
    return out


@pytest.fixture(scope="session")
def cemp(root):
    return CempDataset(root)


# ------------------------------------------------------------------ reference helpers


def _path_points(path_xy: np.ndarray, step: float = 0.05) -> np.ndarray:
    """Points ``(x, y)`` every ``step`` cells (or closer) along a polyline, vertices included."""
    pts = [path_xy[:1]]
    for a, b in zip(path_xy[:-1], path_xy[1:], strict=True):
        n = max(2, int(np.ceil(np.hypot(*(b - a)) / step)) + 1)
        t = np.linspace(0.0, 1.0, n)[1:, None]
        pts.append(a + t * (b - a))
    return np.concatenate(pts)


def _pixels_holding(v: float, n: int, eps: float = 1e-9) -> set[int]:
    """Pixels along one axis whose closed interval ``[k, k+1]`` holds scaled coordinate ``v``."""
    return {min(max(int(np.floor(v + d)), 0), n - 1) for d in (-eps, eps)}


def _overlap_reference(region: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Slow reference: pixel is 1 iff a region cell overlaps its area with positive area."""
    h, w = region.shape
    ho, wo = shape
    out = np.zeros(shape, dtype=np.float32)
    for i in range(ho):
        y0, y1 = i * h / ho, (i + 1) * h / ho
        rows = [r for r in range(h) if r < y1 and r + 1 > y0]
        for j in range(wo):
            x0, x1 = j * w / wo, (j + 1) * w / wo
            cols = [c for c in range(w) if c < x1 and c + 1 > x0]
            out[i, j] = region[np.ix_(rows, cols)].any()
    return out


def _area_reference(region: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Slow reference: the share of each pixel's area that region cells cover."""
    h, w = region.shape
    ho, wo = shape
    out = np.zeros(shape, dtype=np.float64)
    for i in range(ho):
        y0, y1 = i * h / ho, (i + 1) * h / ho
        for j in range(wo):
            x0, x1 = j * w / wo, (j + 1) * w / wo
            for r in range(int(np.floor(y0)), min(h, int(np.ceil(y1)))):
                dy = min(y1, r + 1) - max(y0, r)
                for c in range(int(np.floor(x0)), min(w, int(np.ceil(x1)))):
                    if region[r, c]:
                        out[i, j] += dy * (min(x1, c + 1) - max(x0, c))
    return out / ((h / ho) * (w / wo))


def _pixel_of(xy: np.ndarray, map_shape, shape) -> tuple[int, int]:
    (h, w), (ho, wo) = map_shape, shape
    return int(np.floor(xy[1] * ho / h)), int(np.floor(xy[0] * wo / w))


# ------------------------------------------------------------------ lengths and shapes


def test_split_lengths_sum_to_count(root):
    parts = [RegionDataset(root, split=s) for s in SPLITS]
    assert sum(len(p) for p in parts) == COUNT
    indices = np.concatenate([p.indices for p in parts])
    assert sorted(indices.tolist()) == list(range(COUNT))
    assert len(RegionDataset(root, split=None)) == COUNT


def test_unknown_split_raises(root):
    with pytest.raises(DatasetError, match="valid: train, val, test"):
        RegionDataset(root, split="training")


@pytest.mark.parametrize("encoding", sorted(set(ENCODINGS) - set(CAR_ENCODINGS)))
@pytest.mark.parametrize("resolution", RESOLUTIONS)
def test_item_shapes_dtypes_and_ranges(cemp, encoding, resolution):
    ds = RegionDataset(cemp, split=None, resolution=resolution, encoding=encoding)
    assert ds.shape == (resolution, resolution)
    for i in range(len(ds)):
        item = ds[i]
        assert set(item) == {"input", "label", "index"}
        x, y = item["input"], item["label"]
        assert x.shape == (3, resolution, resolution) and x.dtype == torch.float32
        assert y.shape == (1, resolution, resolution) and y.dtype == torch.float32
        assert item["index"] == int(ds.indices[i])
        assert float(x.min()) >= 0.0 and float(x.max()) <= 1.0
        assert float(y.min()) >= 0.0 and float(y.max()) <= 1.0  # soft: area shares
        assert 0.0 < float(y.mean()) < 1.0


def test_default_resolution_is_map_size(root):
    ds = RegionDataset(root)
    assert ds.shape == (SIZE, SIZE) == ds.map_shape
    assert ds[0]["input"].shape == (3, SIZE, SIZE)


def test_non_square_maps_scale_proportionally(wide_root):
    ds = RegionDataset(wide_root, split=None, resolution=32)
    assert ds.map_shape == (32, 64) and ds.shape == (16, 32)
    item = ds[0]
    assert item["input"].shape == (3, 16, 32) and item["label"].shape == (1, 16, 32)
    s = ds.sample(0)
    assert item["input"].shape[1:] == rgb_encoding(s.occupancy, s.start_xy, s.goal_xy, 32).shape[1:]
    ds = RegionDataset(wide_root, split=None, resolution=(40, 24), encoding="channels")
    assert ds[1]["input"].shape == (3, 40, 24) and ds[1]["label"].shape == (1, 40, 24)


def test_unknown_encoding_lists_valid_ones(root):
    with pytest.raises(ValueError, match="valid: rgb, channels"):
        RegionDataset(root, encoding="grey")


# ------------------------------------------------------------------ encodings


@pytest.mark.parametrize("resolution", RESOLUTIONS + ODD_RESOLUTIONS)
def test_rgb_colours_at_start_and_goal(cemp, resolution):
    ds = RegionDataset(cemp, split=None, resolution=resolution, encoding="rgb")
    for i in range(len(ds)):
        s, x = ds.sample(i), ds[i]["input"].numpy()
        rs, cs = _pixel_of(s.start_xy, ds.map_shape, ds.shape)
        rg, cg = _pixel_of(s.goal_xy, ds.map_shape, ds.shape)
        assert x[:, rs, cs].tolist() == list(START_RGB)
        assert x[:, rg, cg].tolist() == list(GOAL_RGB)
        np.testing.assert_array_equal(
            x, rgb_encoding(s.occupancy, s.start_xy, s.goal_xy, size=ds.shape)
        )


def test_rgb_at_map_resolution_is_black_and_white(cemp):
    ds = RegionDataset(cemp, split=None)
    for i in range(len(ds)):
        s, x = ds.sample(i), ds[i]["input"].numpy()
        grey = (x[0] == x[1]) & (x[1] == x[2])  # not a disk pixel
        np.testing.assert_array_equal(x[1][grey], np.where(s.occupancy, 0.0, 1.0)[grey])


@pytest.mark.parametrize("resolution", RESOLUTIONS + ODD_RESOLUTIONS)
def test_channels_encoding(cemp, resolution):
    rgb = RegionDataset(cemp, split=None, resolution=resolution, encoding="rgb")
    ch = RegionDataset(cemp, split=None, resolution=resolution, encoding="channels")
    for i in range(len(ch)):
        s, x, c = ch.sample(i), rgb[i]["input"].numpy(), ch[i]["input"].numpy()
        occ, start, goal = c
        rs, cs = _pixel_of(s.start_xy, ch.map_shape, ch.shape)
        rg, cg = _pixel_of(s.goal_xy, ch.map_shape, ch.shape)
        assert start[rs, cs] == 1 and goal[rs, cs] == 0
        assert goal[rg, cg] == 1 and start[rg, cg] == 0
        assert set(np.unique(start)) == {0.0, 1.0} and set(np.unique(goal)) == {0.0, 1.0}
        # The same disks as the rgb image (they are far apart: no overlap).
        red = np.all(x == np.array(START_RGB, np.float32)[:, None, None], axis=0)
        blue = np.all(x == np.array(GOAL_RGB, np.float32)[:, None, None], axis=0)
        np.testing.assert_array_equal(start == 1, red & ~(goal == 1))
        np.testing.assert_array_equal(goal == 1, blue)
        # Area-averaged obstacles: 1 - rgb away from the disks; block means when pooling.
        off = (start == 0) & (goal == 0)
        np.testing.assert_allclose(occ[off], 1.0 - x[1][off], atol=1e-6)
        if SIZE % resolution == 0:
            k = SIZE // resolution
            means = s.occupancy.reshape(resolution, k, resolution, k).mean(axis=(1, 3))
            np.testing.assert_allclose(occ, means, atol=1e-6)
        assert 0.0 <= occ.min() and occ.max() <= 1.0


# ------------------------------------------------------------------ labels


def test_label_at_map_resolution_is_the_region(cemp):
    ds = RegionDataset(cemp, split=None)
    for i in range(len(ds)):
        np.testing.assert_array_equal(ds[i]["label"][0].numpy(), ds.sample(i).region)


@pytest.mark.parametrize("resolution", RESOLUTIONS + ODD_RESOLUTIONS)
def test_label_resampling_rule(cemp, resolution):
    ds = RegionDataset(cemp, split=None, resolution=resolution, label="max")
    for i in range(len(ds)):
        region, label = ds.sample(i).region, ds[i]["label"][0].numpy()
        np.testing.assert_array_equal(label, _overlap_reference(region, ds.shape))
        if resolution < SIZE and SIZE % resolution == 0:  # max-pooling over k x k blocks
            k = SIZE // resolution
            blocks = region.reshape(resolution, k, resolution, k).any(axis=(1, 3))
            np.testing.assert_array_equal(label, blocks)
        if resolution > SIZE and resolution % SIZE == 0:  # nearest neighbour
            k = resolution // SIZE
            np.testing.assert_array_equal(label, region.repeat(k, 0).repeat(k, 1))


@pytest.mark.parametrize("resolution", RESOLUTIONS + ODD_RESOLUTIONS)
def test_soft_label_is_the_area_share_with_the_max_rules_support(cemp, resolution):
    soft = RegionDataset(cemp, split=None, resolution=resolution)
    hard = RegionDataset(cemp, split=None, resolution=resolution, label="max")
    assert soft.label == "soft"
    for i in range(len(soft)):
        region, label = soft.sample(i).region, soft[i]["label"][0].numpy()
        np.testing.assert_allclose(label, _area_reference(region, soft.shape), atol=1e-6)
        np.testing.assert_array_equal(label > 0, hard[i]["label"][0].numpy() > 0)
        if resolution < SIZE and SIZE % resolution == 0:
            k = SIZE // resolution
            means = region.reshape(resolution, k, resolution, k).mean(axis=(1, 3))
            np.testing.assert_allclose(label, means, atol=1e-6)


@pytest.mark.parametrize("resolution", RESOLUTIONS + ODD_RESOLUTIONS)
def test_label_covers_the_optimal_path(cemp, resolution):
    """THE KEY PROPERTY: every pixel the optimal path passes through is in the label.

    A path point ``(x, y)`` is scaled to ``(x W'/W, y H'/H)`` and lands in the pixel
    ``floor`` of that. The optimal path may run exactly along an obstacle edge (it is
    allowed to touch walls), and there ``floor`` picks the obstacle side; so a point on
    a pixel edge counts as covered when either pixel sharing that edge is in the label.
    Points off the pixel edges (almost all of them) must be covered by their floor pixel.
    """
    ds = RegionDataset(cemp, split=None, resolution=resolution)
    ho, wo = ds.shape
    (h, w) = ds.map_shape
    strict = 0
    for i in range(len(ds)):
        s, label = ds.sample(i), ds[i]["label"][0].numpy().astype(bool)
        pts = _path_points(s.path_xy) * np.array([wo / w, ho / h])
        for sx, sy in pts:
            rows, cols = _pixels_holding(sy, ho), _pixels_holding(sx, wo)
            assert any(label[r, c] for r in rows for c in cols), (s.index, sx, sy)
            if len(rows) == 1 and len(cols) == 1:
                strict += 1
                assert label[int(np.floor(sy)), int(np.floor(sx))], (s.index, sx, sy)
    assert strict > 1000  # most points lie strictly inside a pixel


@pytest.mark.parametrize("resolution", (64, 32, 16))
def test_label_covers_path_in_non_square_maps(wide_root, resolution):
    ds = RegionDataset(wide_root, split=None, resolution=resolution)
    ho, wo = ds.shape
    h, w = ds.map_shape
    for i in range(len(ds)):
        s, label = ds.sample(i), ds[i]["label"][0].numpy().astype(bool)
        np.testing.assert_array_equal(label, _overlap_reference(s.region, ds.shape))
        for sx, sy in _path_points(s.path_xy) * np.array([wo / w, ho / h]):
            rows, cols = _pixels_holding(sy, ho), _pixels_holding(sx, wo)
            assert any(label[r, c] for r in rows for c in cols)


def test_resample_label_function():
    m = np.zeros((6, 6), dtype=bool)
    m[0, 5] = True
    out = resample_label(m, (4, 4))
    assert out.dtype == np.float32 and out.shape == (4, 4)
    np.testing.assert_array_equal(out, _overlap_reference(m, (4, 4)))
    np.testing.assert_array_equal(resample_label(m, (6, 6)), m.astype(np.float32))
    np.testing.assert_array_equal(resample_label(m, (9, 4)), _overlap_reference(m, (9, 4)))


# ------------------------------------------------------------------ plumbing


def test_dataloader_batches(root):
    ds = RegionDataset(root, split=None, resolution=32)
    batch = next(iter(DataLoader(ds, batch_size=4, num_workers=0, shuffle=False)))
    assert batch["input"].shape == (4, 3, 32, 32) and batch["input"].dtype == torch.float32
    assert batch["label"].shape == (4, 1, 32, 32) and batch["label"].dtype == torch.float32
    assert batch["index"].dtype == torch.int64 and batch["index"].tolist() == [0, 1, 2, 3]
    n = sum(len(b["index"]) for b in DataLoader(ds, batch_size=4, num_workers=0))
    assert n == COUNT


def test_in_memory_open_dataset_and_pickle_agree(root, cemp):
    a = RegionDataset(root, split=None, resolution=16)
    b = RegionDataset(root, split=None, resolution=16, in_memory=True)
    c = RegionDataset(cemp, split=None, resolution=16)
    d = pickle.loads(pickle.dumps(a))
    for i in (0, 5, -1):
        ref = a[i]
        for other in (b, c, d):
            got = other[i]
            assert got["index"] == ref["index"]
            assert torch.equal(got["input"], ref["input"])
            assert torch.equal(got["label"], ref["label"])
    assert a[-1]["index"] == COUNT - 1
    with pytest.raises(IndexError):
        a[COUNT]


def test_transform_is_applied(root):
    def flip(item):
        return {**item, "input": item["input"].flip(-1), "label": item["label"].flip(-1)}

    plain = RegionDataset(root, split=None, resolution=32)
    flipped = RegionDataset(root, split=None, resolution=32, transform=flip)
    assert torch.equal(flipped[2]["input"], plain[2]["input"].flip(-1))
    assert torch.equal(flipped[2]["label"], plain[2]["label"].flip(-1))

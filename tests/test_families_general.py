"""The general map families (city, floorplan, cave, game, field, maze_wide) and the mixes."""

from __future__ import annotations

import hashlib
import json

import numpy as np
import pytest
from scipy import ndimage

from rpnn.cli import main
from rpnn.data.layout import GenerationConfig
from rpnn.errors import ConfigError
from rpnn.geometry import segment_is_free
from rpnn.maps.families import (
    CEMP_FAMILIES,
    FAMILIES,
    FAMILY_MIXES,
    GENERAL_FAMILIES,
    generate_map,
    resolve_families,
    sample_problem,
)

PAPER = (256, 256)
FREE_RANGE = {
    "city": (0.2, 0.85),
    "floorplan": (0.5, 0.97),
    "cave": (0.35, 0.9),
    "game": (0.35, 0.9),
    "field": (0.65, 0.95),
    "maze_wide": (0.15, 0.97),
}


def _maps(name, n, shape=PAPER, seed=0, **params):
    rng = np.random.default_rng(seed)
    return [FAMILIES[name](shape, rng, **params) for _ in range(n)]


def _runs(grid: np.ndarray) -> np.ndarray:
    """Lengths of the runs of True along the rows of ``grid`` that touch no map edge."""
    padded = np.pad(grid, ((0, 0), (1, 1))).astype(np.int8)
    d = np.diff(padded, axis=1)
    starts, ends = np.nonzero(d == 1), np.nonzero(d == -1)
    inner = (starts[1] > 0) & (ends[1] < grid.shape[1])
    return (ends[1] - starts[1])[inner]


def _ridge_widths(occ: np.ndarray) -> np.ndarray:
    """Twice the distance to the nearest obstacle at the ridge cells of free space."""
    edt = ndimage.distance_transform_edt(~occ)
    ridge = ~occ & (edt == ndimage.maximum_filter(edt, size=3))
    return 2 * edt[ridge]


# --- registry and mixes -------------------------------------------------------------------


def test_mixes_name_the_registered_families():
    assert FAMILY_MIXES["cemp"] == CEMP_FAMILIES
    assert FAMILY_MIXES["general"] == GENERAL_FAMILIES
    assert FAMILY_MIXES["all"] == CEMP_FAMILIES + GENERAL_FAMILIES
    # "all" is the general model's training mix (kept as it was trained); parking lots are
    # for cars alone, in the "car" mix with five of the others
    assert set(FAMILY_MIXES["all"]) | {"parking"} == set(FAMILIES)
    assert "parking" in FAMILY_MIXES["car"] and set(FAMILY_MIXES["car"]) <= set(FAMILIES)
    assert set(GENERAL_FAMILIES) == set(FREE_RANGE)


def test_default_families_are_the_cemp_seven_in_the_old_order():
    old = ("narrow_gaps", "maze", "forest", "rooms", "bugtrap", "spiral", "zigzag")
    assert CEMP_FAMILIES == old
    assert tuple(FAMILIES)[:7] == old  # bench FAMILY:COUNT seeds use this index
    assert GenerationConfig(count=1).families == old


def test_cemp_maps_are_unchanged():
    # Hash taken on main before the general families were added: a CEMP dataset
    # (`rpnn generate`, default families) must stay byte-identical.
    h = hashlib.sha256()
    for k, name in enumerate(CEMP_FAMILIES):
        for shape in [(64, 96), PAPER]:
            rng = np.random.default_rng([12, k])
            grid = generate_map(name, shape, rng)
            problem = sample_problem(grid, rng)
            h.update(np.packbits(grid.occupancy).tobytes())
            h.update(np.asarray([*problem.start, *problem.goal], dtype=np.float64).tobytes())
    assert h.hexdigest() == "d6bdf496629f3496810b59a1f0e698040f7a4ab9edb4dbc7530b45a883006dcc"


def test_resolve_families_accepts_mixes_and_lists():
    assert resolve_families("cemp") == CEMP_FAMILIES
    assert resolve_families("all") == CEMP_FAMILIES + GENERAL_FAMILIES
    assert resolve_families(" general, maze ") == (*GENERAL_FAMILIES, "maze")
    assert resolve_families("field,city,field") == ("field", "city")
    with pytest.raises(ConfigError, match="unknown map families \\['nope'\\].*mix"):
        resolve_families("city,nope")
    with pytest.raises(ConfigError, match="no map family"):
        resolve_families(" , ")


# --- the contract of every family ---------------------------------------------------------


@pytest.mark.parametrize("name", GENERAL_FAMILIES)
def test_deterministic_for_a_seed_and_varied_across_seeds(name):
    a = FAMILIES[name]((96, 80), np.random.default_rng(7))
    b = FAMILIES[name]((96, 80), np.random.default_rng(7))
    c = FAMILIES[name]((96, 80), np.random.default_rng(8))
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


@pytest.mark.parametrize("name", GENERAL_FAMILIES)
@pytest.mark.parametrize("shape", [(32, 32), (40, 97), (128, 128), (300, 200)], ids=str)
def test_any_shape_one_free_component_free_fraction_in_bounds(name, shape):
    lo, hi = FREE_RANGE[name]
    for occ in _maps(name, 3, shape):
        assert occ.shape == shape and occ.dtype == np.bool_
        assert ndimage.label(~occ)[1] == 1, "free space must be one 4-connected component"
        assert lo <= 1.0 - occ.mean() <= hi


@pytest.mark.slow
@pytest.mark.parametrize("name", GENERAL_FAMILIES)
def test_large_and_non_square_maps_and_their_problems(name):
    lo, hi = FREE_RANGE[name]
    for k, shape in enumerate([(1024, 1024), (2048, 2048), (1024, 384), (200, 700)]):
        rng = np.random.default_rng([21, k])
        grid = generate_map(name, shape, rng)
        occ = grid.occupancy
        assert occ.shape == shape
        assert ndimage.label(~occ)[1] == 1, f"{shape}: free space must be one component"
        assert lo <= 1.0 - occ.mean() <= hi, shape
        p = sample_problem(grid, rng)
        assert p.is_reachable() and np.hypot(*(p.goal - p.start)) >= 0.5 * max(shape)


@pytest.mark.parametrize("name", GENERAL_FAMILIES)
def test_sample_problem_rules_hold_at_paper_size(name):
    rng = np.random.default_rng(3)
    maps = [FAMILIES[name](PAPER, rng) for _ in range(8)]
    assert ndimage.label(~maps[0])[1] == 1
    assert len({m.tobytes() for m in maps}) == 8
    for occ in maps:
        p = sample_problem(occ, rng)
        (x0, y0), (x1, y1) = p.start, p.goal
        assert not occ[int(y0), int(x0)] and not occ[int(y1), int(x1)]
        assert np.hypot(x1 - x0, y1 - y0) >= 0.5 * 256
        assert not segment_is_free(occ, x0, y0, x1, y1)


@pytest.mark.parametrize(
    ("name", "params"),
    [
        ("field", {"mode": "cells", "density": (0.05, 0.05), "scale": (1.0, 1.0)}),
        ("field", {"mode": "blobs", "density": (0.05, 0.05), "scale": (30.0, 30.0)}),
        ("maze_wide", {"corridor": (16.0, 16.0), "wall": (1, 1)}),
        ("maze_wide", {"corridor": (1.0, 1.0), "wall": (4, 4)}),
    ],
    ids=["sparse-cells", "sparse-blobs", "wide-maze", "narrow-maze"],
)
def test_sample_problem_on_the_extremes(name, params):
    rng = np.random.default_rng(5)
    for occ in [FAMILIES[name](PAPER, rng, **params) for _ in range(4)]:
        p = sample_problem(occ, rng)
        assert not segment_is_free(occ, *p.start, *p.goal)


@pytest.mark.parametrize("name", GENERAL_FAMILIES)
def test_feature_scale_varies_within_a_family(name):
    medians = [float(np.median(_ridge_widths(occ))) for occ in _maps(name, 12, seed=11)]
    assert max(medians) >= 2.5 * min(medians), medians


# --- feature sizes measured on generated maps (at 256 x 256) ------------------------------


def test_field_density_and_both_modes():
    densities = []
    for mode in ("cells", "blobs"):
        for occ in _maps("field", 15, seed=2, mode=mode):
            densities.append(occ.mean())
            assert 0.05 <= occ.mean() <= 0.35
    assert min(densities) < 0.1 and max(densities) > 0.3
    with pytest.raises(ValueError, match="field mode"):
        FAMILIES["field"](PAPER, np.random.default_rng(0), mode="stripes")


def test_maze_wide_corridor_and_wall_widths():
    corridors, walls = set(), set()
    for occ in _maps("maze_wide", 30, seed=4):
        for grid in (occ, occ.T):
            corridors.add(int(np.bincount(_runs(~grid)).argmax()))
            walls.add(int(np.bincount(_runs(grid)).argmax()))
    assert corridors <= set(range(1, 17)) and walls <= set(range(1, 5))
    assert min(corridors) <= 2 and max(corridors) >= 12 and walls == {1, 2, 3, 4}
    for c, t in [(16, 4), (1, 1), (16, 1), (1, 4)]:
        (occ,) = _maps("maze_wide", 1, corridor=(c, c), wall=(t, t))
        assert np.bincount(_runs(~occ)).argmax() == c
        assert np.bincount(_runs(occ)).argmax() == t


def test_city_street_widths_2_to_20():
    # One district, no avenues or courtyards: free space is streets and crossings only.
    widths = []
    for occ in _maps("city", 12, seed=6, districts=(1, 1), avenues=(0, 0), courtyards=0.0):
        free = ~occ
        wide_enough = ndimage.binary_opening(free, np.ones((2, 2), bool)) & free
        assert wide_enough.sum() >= 0.99 * free.sum()  # streets >= 2 cells (rasterised)
        # The widest spot is a crossing of two streets of <= 20: a disc of radius
        # <= sqrt(2) * (20 / 2 + 1.5) cells (cell centres, rotation). Outside the map
        # counts as obstacle.
        edt = ndimage.distance_transform_edt(np.pad(free, 1))
        assert edt.max() <= np.sqrt(2) * 11.5
        widths.append(np.median(_ridge_widths(occ)))
    assert min(widths) <= 5 and max(widths) >= 10


def test_city_has_courtyards_reached_through_a_gap():
    (plain,) = _maps("city", 1, seed=8, districts=(1, 1), avenues=(0, 0), courtyards=0.0)
    (yards,) = _maps("city", 1, seed=8, districts=(1, 1), avenues=(0, 0), courtyards=1.0)
    extra = ~yards & plain
    assert extra.any() and ndimage.label(~yards)[1] == 1


def test_floorplan_doors_1_to_3_and_walls_1_to_3():
    door_widths = set()
    for occ in _maps("floorplan", 10, seed=9):
        free = ~occ
        # Rooms and corridors are >= 4 cells wide, doors <= 3: an opening by a 4 x 4
        # square keeps exactly the rooms, which are rectangles if no door is wider.
        rooms = ndimage.binary_opening(free, np.ones((4, 4), bool))
        labels, n = ndimage.label(rooms)
        assert n >= 2
        for k, box in enumerate(ndimage.find_objects(labels), start=1):
            assert (labels[box] == k).all(), "a room that is not a rectangle: door > 3 wide"
        doors, n_doors = ndimage.label(free & ~rooms)
        assert n_doors >= n - 1  # a tree of rooms needs n - 1 doors
        for box in ndimage.find_objects(doors):
            sides = sorted(s.stop - s.start for s in box)
            assert 1 <= sides[0] <= 3 and sides[1] <= 3  # door width and wall thickness
            door_widths.add(sides[0])
    assert door_widths == {1, 2, 3}


def test_generate_cli_takes_a_mix_or_a_list(tmp_path):
    out = tmp_path / "d"
    args = ["generate", "--out", str(out), "--count", "7", "--size", "64", "--no-progress"]
    assert main([*args, "--families", "general,maze"]) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["families"] == [*GENERAL_FAMILIES, "maze"]
    assert main(["generate", "--out", str(tmp_path / "e"), "--count", "1", "--families", "x"]) == 2


def test_parking_lots_have_free_bays_a_car_fits():
    from rpnn.geometry.footprint import pose_is_free_exact
    from rpnn.maps.families.parking import bay_poses
    from rpnn.maps.poses import Footprint

    a = FAMILIES["parking"]((256, 256), np.random.default_rng(4))
    b = FAMILIES["parking"]((256, 256), np.random.default_rng(4))
    assert np.array_equal(a, b) and 0.4 <= 1 - a.mean() <= 0.95
    assert ndimage.label(~a)[1] == 1
    car = Footprint.rectangle(5.0, 2.5, 1.5).kernel_params()
    bays = bay_poses(a, 5.0)
    free = [p for p in bays if pose_is_free_exact(a, car, *p)]
    assert len(bays) >= 20 and len(free) >= 0.5 * len(bays)

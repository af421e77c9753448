"""Map families (CEMP-like environments with narrow passages) and problem sampling."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from rpnn.errors import InvalidMapError
from rpnn.geometry import segment_is_free
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.families import (
    CEMP_FAMILIES,
    FAMILIES,
    MIN_SIDE,
    ProblemSamplerConfig,
    connect_free_space,
    generate_map,
    sample_problem,
)

REQUIRED = ("narrow_gaps", "maze", "forest", "rooms", "bugtrap")
SHAPES = [(32, 32), (64, 64), (128, 128), (256, 256), (300, 200), (40, 97)]
NAMES = sorted(CEMP_FAMILIES)


def _maps(name, shape, n, seed=0):
    rng = np.random.default_rng(seed)
    return [FAMILIES[name](shape, rng) for _ in range(n)]


def _runs(line: np.ndarray) -> list[int]:
    """Lengths of the runs of True in a 1-D bool array."""
    padded = np.concatenate([[False], line, [False]])
    d = np.diff(padded.astype(np.int8))
    return (np.flatnonzero(d == -1) - np.flatnonzero(d == 1)).tolist()


def test_registry_has_the_required_families():
    assert set(REQUIRED) <= set(FAMILIES)
    assert all(callable(f) for f in FAMILIES.values())


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("shape", SHAPES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_shape_connectivity_and_free_fraction(name, shape):
    for occ in _maps(name, shape, 4):
        assert occ.shape == shape and occ.dtype == np.bool_
        _, n = ndimage.label(~occ)  # 4-connectivity, as the collision rule
        assert n == 1, "free space must be one 4-connected component"
        assert 0.35 <= 1.0 - occ.mean() <= 0.9


@pytest.mark.parametrize("name", NAMES)
def test_deterministic_for_a_seed_and_varied_across_seeds(name):
    a = FAMILIES[name]((96, 80), np.random.default_rng(7))
    b = FAMILIES[name]((96, 80), np.random.default_rng(7))
    c = FAMILIES[name]((96, 80), np.random.default_rng(8))
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    assert generate_map(name, (96, 80), np.random.default_rng(7)) == GridMap(a)


@pytest.mark.parametrize("name", NAMES)
def test_many_seeds_stay_valid_at_paper_size(name):
    rng = np.random.default_rng(123)
    maps = [FAMILIES[name]((256, 256), rng) for _ in range(20)]
    assert len({m.tobytes() for m in maps}) == 20
    for occ in maps:
        assert ndimage.label(~occ)[1] == 1


def _wall_lines(occ: np.ndarray) -> list[np.ndarray]:
    """Rows and columns that are at least 88 % obstacle: the long walls."""
    rows = [occ[r] for r in range(occ.shape[0]) if occ[r].mean() >= 0.88]
    cols = [occ[:, c] for c in range(occ.shape[1]) if occ[:, c].mean() >= 0.88]
    return rows + cols


@pytest.mark.parametrize("name", ["narrow_gaps", "zigzag"])
@pytest.mark.parametrize("shape", [(64, 64), (256, 256), (300, 200)], ids=str)
def test_walls_have_only_narrow_gaps(name, shape):
    side = min(shape)
    limit = max(2, 0.06 * side)
    for occ in _maps(name, shape, 8, seed=3):
        lines = _wall_lines(occ)
        assert lines, "expected walls crossing the map"
        gaps = [g for line in lines for g in _runs(~line)]
        assert gaps, "every wall must have a gap"
        assert max(gaps) <= limit, f"gap of {max(gaps)} cells is not narrow (limit {limit:.1f})"


def test_narrow_gaps_paths_must_use_a_gap():
    # A straight line across each wall is blocked except through a gap: crossing the
    # walls' lines somewhere is possible (one component), so the gaps are the passages.
    for occ in _maps("narrow_gaps", (128, 128), 6, seed=5):
        lines = _wall_lines(occ)
        free_in_walls = sum(int((~line).sum()) for line in lines)
        assert 0 < free_in_walls < 0.1 * len(lines) * 128


@pytest.mark.parametrize("shape", [(64, 64), (256, 256), (300, 200)], ids=str)
def test_maze_corridors_are_a_few_cells_wide(shape):
    side = min(shape)
    for occ in _maps("maze", shape, 6, seed=11):
        clearance = ndimage.distance_transform_edt(~occ)
        assert clearance.max() <= 0.06 * side + 2
        # walls 1-3 cells thick: no 4x4 square is all obstacle
        assert not ndimage.binary_erosion(occ, np.ones((4, 4)), border_value=0).any()


@pytest.mark.parametrize("shape", [(768, 768), (1024, 1024), (1024, 384)], ids=str)
def test_maze_keeps_its_look_on_large_maps(shape):
    # Walls grow with the map (3 cells at 256, 3 s / 256 beyond): with a fixed 3-cell cap
    # they thinned until the free fraction left its bounds and sides >= 768 failed.
    side = min(shape)
    t_max = round(3 * side / 256)
    (occ,) = _maps("maze", shape, 1, seed=11)
    assert ndimage.label(~occ)[1] == 1
    assert 0.7 <= 1.0 - occ.mean() <= 0.9  # as at 256 (0.70-0.85 over 40 seeds)
    assert ndimage.distance_transform_edt(~occ).max() <= 0.06 * side + 2
    assert ndimage.binary_erosion(occ, np.ones((4, 4)), border_value=0).any()
    square = np.ones((t_max + 1, t_max + 1))
    assert not ndimage.binary_erosion(occ, square, border_value=0).any()


LARGE = [(1024, 1024), (2048, 2048), (1024, 384), (200, 700)]


@pytest.mark.slow
@pytest.mark.parametrize("name", NAMES)
def test_large_and_non_square_maps_and_their_problems(name):
    for k, shape in enumerate(LARGE):
        rng = np.random.default_rng([21, k])
        grid = generate_map(name, shape, rng)
        occ = grid.occupancy
        assert occ.shape == shape
        assert ndimage.label(~occ)[1] == 1, f"{shape}: free space must be one component"
        assert 0.35 <= 1.0 - occ.mean() <= 0.9, shape
        p = sample_problem(grid, rng)
        assert p.is_reachable() and np.hypot(*(p.goal - p.start)) >= 0.5 * max(shape)


def test_rooms_and_spiral_have_narrow_openings():
    # Removing the cells of narrow openings (free cells within 2.6 % of the side of
    # obstacles on opposite sides) must split the free space: passages are narrow.
    for name in ("rooms", "spiral"):
        for occ in _maps(name, (256, 256), 4, seed=2):
            clearance = ndimage.distance_transform_edt(~occ)
            wide = clearance > 0.026 * 256
            _, n = ndimage.label(wide)
            assert n >= 2, f"{name}: no narrow passage separates the free space"


def test_connect_free_space_fills_pockets_and_pinches():
    occ = np.zeros((8, 8), dtype=bool)
    occ[:, 4] = True  # wall: left part (4 cols) and right part (3 cols)
    occ[0:2, 6:8] = True
    occ[0, 6] = False  # pocket of one free cell: (0, 6) touches (0, 5) -> still connected
    out, share = connect_free_space(occ)
    assert share == pytest.approx(32 / 53)
    assert np.array_equal(out[:, :4], np.zeros((8, 4), dtype=bool))
    assert out[:, 4:].all()
    # Diagonal-only contact is a pinch point: the two free cells are separate.
    pinch = np.array([[False, True], [True, False]])
    grid = np.ones((4, 4), dtype=bool)
    grid[1:3, 1:3] = pinch
    out, share = connect_free_space(grid)
    assert share == 0.5 and (~out).sum() == 1
    assert connect_free_space(np.ones((4, 4), dtype=bool))[1] == 0.0


def test_unknown_family_lists_valid_names():
    with pytest.raises(ValueError, match="narrow_gaps") as info:
        generate_map("nope", (64, 64), np.random.default_rng(0))
    assert all(name in str(info.value) for name in FAMILIES)


@pytest.mark.parametrize("shape", [(16, 64), (64, MIN_SIDE - 1), (10,)])
def test_too_small_or_bad_shape(shape):
    with pytest.raises(InvalidMapError):
        FAMILIES["maze"](shape, np.random.default_rng(0))


@pytest.mark.parametrize("name", sorted(FAMILIES))
def test_too_small_a_map_names_the_smallest_side(name):
    with pytest.raises(InvalidMapError, match=f"H, W >= {MIN_SIDE}, got shape \\(256, 31\\)"):
        FAMILIES[name]((256, MIN_SIDE - 1), np.random.default_rng(0))


def test_unknown_parameter_is_an_error():
    with pytest.raises(TypeError):
        FAMILIES["forest"]((64, 64), np.random.default_rng(0), wrong=1)


def test_parameters_are_honoured():
    rng = np.random.default_rng(0)
    occ = FAMILIES["narrow_gaps"]((128, 128), rng, n_walls=(1, 1), obstacle_fraction=(0.12, 0.13))
    assert 1 - occ.mean() == pytest.approx(0.875, abs=0.06)


# ---------------------------------------------------------------------------------------
# problem sampling


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("shape", [(64, 64), (256, 256), (200, 300)], ids=str)
def test_sample_problem_properties(name, shape):
    rng = np.random.default_rng(42)
    for _ in range(3):
        grid = generate_map(name, shape, rng)
        p = sample_problem(grid, rng)
        assert isinstance(p, PlanningProblem) and p.map is grid
        for x, y in (p.start_xy, p.goal_xy):
            assert x % 1 == 0.5 and y % 1 == 0.5
            assert not grid.occupancy[int(y), int(x)]
        assert p.is_reachable()
        assert np.hypot(*(p.goal - p.start)) >= 0.5 * max(shape)
        assert not segment_is_free(grid.occupancy, *p.start_xy, *p.goal_xy)


def test_sample_problem_is_deterministic_and_configurable():
    grid = generate_map("rooms", (128, 128), np.random.default_rng(0))
    a = sample_problem(grid, np.random.default_rng(5), min_distance_fraction=0.7)
    b = ProblemSamplerConfig(min_distance_fraction=0.7).sample(grid, np.random.default_rng(5))
    assert a == b
    assert np.hypot(*(a.goal - a.start)) >= 0.7 * 128


def test_sample_problem_same_component_on_a_split_map():
    occ = np.zeros((64, 64), dtype=bool)
    occ[:, 30:34] = True  # two halves, no passage
    occ[10:50, 10:14] = True  # blocks straight lines inside the left half
    occ[10:50, 50:54] = True
    rng = np.random.default_rng(1)
    for _ in range(10):
        p = sample_problem(occ, rng, min_distance_fraction=0.3)
        assert p.is_reachable()
        assert (p.start_xy[0] < 30) == (p.goal_xy[0] < 30)


def test_sample_problem_gives_up_with_a_clear_error():
    empty = GridMap(np.zeros((64, 64), dtype=bool))  # every straight line is free
    with pytest.raises(InvalidMapError, match="straight line"):
        sample_problem(empty, np.random.default_rng(0), max_tries=50)
    grid = generate_map("maze", (64, 64), np.random.default_rng(0))
    with pytest.raises(InvalidMapError, match="min_distance_fraction"):
        sample_problem(grid, np.random.default_rng(0), min_distance_fraction=1.5)
    full = np.ones((40, 40), dtype=bool)
    full[5, 5] = False
    with pytest.raises(InvalidMapError):
        sample_problem(full, np.random.default_rng(0))


def test_sample_problem_clearance_keeps_start_off_walls():
    grid = generate_map("forest", (128, 128), np.random.default_rng(3))
    occ = np.pad(grid.occupancy, 1, constant_values=True)
    rng = np.random.default_rng(0)
    for _ in range(10):
        p = sample_problem(grid, rng, clearance=1)
        for x, y in (p.start_xy, p.goal_xy):
            r, c = int(y) + 1, int(x) + 1
            assert not occ[r - 1 : r + 2, c - 1 : c + 2].any()

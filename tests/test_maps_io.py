"""Tests for rpnn.maps.io: map and problem file formats."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from rpnn.errors import ConfigError, InvalidProblemError, MapFormatError, RpnnError
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps import io as mio
from rpnn.maps.io import MovingAIScenario


def _random_map(shape=(5, 7), seed=0, density=0.3) -> GridMap:
    rng = np.random.default_rng(seed)
    return GridMap(rng.random(shape) < density)


def _open_map(shape=(12, 20)) -> np.ndarray:
    occ = np.zeros(shape, dtype=bool)
    occ[3:9, 9] = True  # a wall
    return occ


def _write_rgb(path, rgb) -> None:
    Image.fromarray(np.asarray(rgb, dtype=np.uint8), mode="RGB").save(path)


def _marks(path):
    rgb = np.asarray(Image.open(path).convert("RGB"))
    red = np.all(rgb == (255, 0, 0), axis=-1)
    blue = np.all(rgb == (0, 0, 255), axis=-1)
    return rgb, red, blue


# ----------------------------------------------------------------- black/white PNG


@pytest.mark.parametrize("shape", [(5, 7), (7, 5), (2, 2), (16, 16)])
def test_map_png_round_trip(tmp_path, shape):
    gm = _random_map(shape, seed=sum(shape))
    path = tmp_path / "m.png"
    mio.save_map_png(gm, path)
    with Image.open(path) as img:
        assert img.format == "PNG"
        assert img.mode in ("1", "L")
        assert img.size == (shape[1], shape[0])  # Pillow: (width, height)
        pixels = np.asarray(img.convert("L"))
    assert np.array_equal(pixels == 0, gm.occupancy)  # black = obstacle
    assert mio.load_map_png(path) == gm
    assert mio.load_map(path) == gm


def test_save_map_png_accepts_array(tmp_path):
    occ = _random_map((4, 6)).occupancy
    mio.save_map_png(occ, tmp_path / "a.png")
    assert np.array_equal(mio.load_map_png(tmp_path / "a.png").occupancy, occ)


def test_greyscale_threshold(tmp_path):
    grey = np.array([[0, 100, 127, 128, 200, 255]] * 2, dtype=np.uint8)
    path = tmp_path / "g.png"
    Image.fromarray(grey, mode="L").save(path)
    assert mio.load_map_png(path).occupancy[0].tolist() == [1, 1, 1, 0, 0, 0]
    assert mio.load_map_png(path, threshold=0.8).occupancy[0].tolist() == [1, 1, 1, 1, 1, 0]
    assert mio.load_map_png(path, threshold=0.1).occupancy[0].tolist() == [1, 0, 0, 0, 0, 0]
    with pytest.raises(ConfigError, match="threshold"):
        mio.load_map_png(path, threshold=0.0)


def test_16bit_greyscale(tmp_path):
    grey = np.array([[0, 30000, 40000], [65535, 0, 65535]], dtype=np.uint16)
    path = tmp_path / "g16.png"
    Image.fromarray(grey).save(path)
    assert mio.load_map_png(path).occupancy.tolist() == [[1, 1, 0], [0, 1, 0]]


def test_rgba_transparent_is_free(tmp_path):
    rgba = np.zeros((3, 4, 4), dtype=np.uint8)  # black everywhere
    rgba[..., 3] = 255
    rgba[0, :, 3] = 0  # first row fully transparent
    rgba[1, 0] = (255, 255, 255, 255)
    path = tmp_path / "t.png"
    Image.fromarray(rgba, mode="RGBA").save(path)
    occ = mio.load_map_png(path).occupancy
    assert not occ[0].any()
    assert occ[1].tolist() == [0, 1, 1, 1]
    assert occ[2].all()


def test_colour_png_luminance(tmp_path):
    rgb = np.array(
        [[[255, 255, 255], [0, 0, 0], [40, 40, 40], [200, 200, 200]], [[0, 90, 0]] * 4],
        dtype=np.uint8,
    )
    path = tmp_path / "c.png"
    _write_rgb(path, rgb)
    assert mio.load_map_png(path).occupancy.tolist() == [[0, 1, 1, 0], [1, 1, 1, 1]]


def test_map_png_reads_problem_marks_as_free(tmp_path):
    gm = GridMap(_open_map())
    problem = PlanningProblem(gm, (3.5, 5.5), (15.5, 6.5))
    path = tmp_path / "p.png"
    mio.save_problem_png(problem, path, radius=2.5)
    _, red, blue = _marks(path)
    assert red.sum() > 1 and blue.sum() > 1
    assert mio.load_map_png(path) == gm


# ---------------------------------------------------------------------- mask PNG


def test_mask_round_trip(tmp_path):
    mask = np.random.default_rng(3).random((5, 7)) < 0.4
    path = tmp_path / "mask.png"
    mio.save_mask_png(mask, path)
    with Image.open(path) as img:
        assert np.array_equal(np.asarray(img.convert("L")) == 255, mask)  # white = region
    loaded = mio.load_mask_png(path)
    assert loaded.dtype == np.bool_ and loaded.shape == (5, 7)
    assert np.array_equal(loaded, mask)
    mio.save_mask_png(mask.astype(np.uint8), path)
    assert np.array_equal(mio.load_mask_png(path), mask)


def test_mask_transparent_is_outside(tmp_path):
    rgba = np.full((2, 3, 4), 255, dtype=np.uint8)
    rgba[0, 1, 3] = 0
    path = tmp_path / "mask.png"
    Image.fromarray(rgba, mode="RGBA").save(path)
    assert mio.load_mask_png(path).tolist() == [[1, 0, 1], [1, 1, 1]]


def test_mask_rejects_bad_arrays(tmp_path):
    with pytest.raises(RpnnError, match="2-D"):
        mio.save_mask_png(np.zeros((2, 2, 2), bool), tmp_path / "x.png")
    with pytest.raises(RpnnError, match="0 and 1"):
        mio.save_mask_png(np.full((2, 2), 0.5), tmp_path / "x.png")


# ------------------------------------------------------------------- problem PNG


def test_front_door_names_and_their_homes():
    """rpnn.maps.io keeps every public name; each PNG concern lives in its own module."""
    homes = {
        "rpnn.maps.io.png": ("load_map_png", "save_map_png", "load_mask_png", "save_mask_png"),
        "rpnn.maps.io.problem_png": (
            "render_problem_rgb",
            "parse_problem_rgb",
            "save_problem_png",
            "load_problem_png",
        ),
        "rpnn.maps.encoding": ("MARK_RADIUS_FRACTION", "default_mark_radius"),
    }
    for module, names in homes.items():
        for name in names:
            assert name in mio.__all__
            obj = getattr(mio, name)
            assert getattr(obj, "__module__", module) == module, name
    assert all(hasattr(mio, name) for name in mio.__all__)


def test_default_mark_radius():
    assert mio.default_mark_radius((256, 256)) == pytest.approx(3.84)
    assert mio.default_mark_radius((100, 200)) == pytest.approx(3.0)
    assert mio.default_mark_radius((5, 7)) == 1.0


def test_render_colours_and_disk():
    occ = np.zeros((40, 40), dtype=bool)
    problem = PlanningProblem(GridMap(occ), (10.5, 10.5), (30.5, 30.5))
    rgb = mio.render_problem_rgb(problem, radius=3)
    assert rgb.shape == (40, 40, 3) and rgb.dtype == np.uint8
    red = np.all(rgb == (255, 0, 0), axis=-1)
    blue = np.all(rgb == (0, 0, 255), axis=-1)
    rr, cc = np.mgrid[:40, :40]
    expected = (cc + 0.5 - 10.5) ** 2 + (rr + 0.5 - 10.5) ** 2 <= 9
    assert np.array_equal(red, expected)  # 29 cells
    assert blue.sum() == expected.sum()
    white = np.all(rgb == 255, axis=-1)
    assert np.array_equal(white, ~red & ~blue)


@pytest.mark.parametrize(
    ("start", "goal"),
    [
        ((0.5, 0.5), (6.5, 4.5)),  # corners: disks clipped by the border
        ((3.5, 1.5), (3.5, 3.5)),  # next to the obstacle, disks overlap
        ((2.0, 0.5), (5.0, 4.0)),  # on a grid line and at a grid point
    ],
)
def test_problem_png_round_trip_non_square(tmp_path, start, goal):
    occ = np.zeros((5, 7), dtype=bool)
    occ[2, 3] = True
    occ[0, 5] = True
    problem = PlanningProblem(GridMap(occ), start, goal)
    path = tmp_path / "p.png"
    mio.save_problem_png(problem, path)
    with Image.open(path) as img:
        assert img.mode == "RGB" and img.size == (7, 5)
    assert mio.load_problem_png(path) == problem
    assert mio.load_problem(path) == problem


def test_problem_png_round_trip_clipped_by_walls(tmp_path):
    occ = _open_map((30, 50))
    occ[10:20, 12] = True
    occ[14, 5:12] = True
    problem = PlanningProblem(GridMap(occ), (11.5, 14.5 + 1), (10.5, 8.5))
    path = tmp_path / "p.png"
    mio.save_problem_png(problem, path, radius=4)
    got = mio.load_problem_png(path)
    assert got == problem
    _, red, blue = _marks(path)
    assert not (red & occ).any() and not (blue & occ).any()  # drawn over free space only


def test_problem_png_round_trip_off_centre_points(tmp_path):
    occ = _open_map((30, 40))
    problem = PlanningProblem(GridMap(occ), (4.2, 5.7), (30.9, 22.3))
    path = tmp_path / "p.png"
    mio.save_problem_png(problem, path, radius=3)
    got = mio.load_problem_png(path)
    assert got.map == problem.map
    assert np.allclose(got.start, problem.start, atol=0.75)
    assert np.allclose(got.goal, problem.goal, atol=0.75)


def test_problem_png_same_cell_is_refused(tmp_path):
    problem = PlanningProblem(GridMap(np.zeros((4, 4), bool)), (1.2, 1.2), (1.8, 1.8))
    with pytest.raises(InvalidProblemError, match="same cell"):
        mio.save_problem_png(problem, tmp_path / "p.png")


def test_problem_png_bad_radius(tmp_path):
    problem = PlanningProblem(GridMap(np.zeros((4, 4), bool)), (0.5, 0.5), (3.5, 3.5))
    with pytest.raises(ConfigError, match="radius"):
        mio.save_problem_png(problem, tmp_path / "p.png", radius=0)


def test_red_and_blue_pixels_are_free(tmp_path):
    rgb = np.zeros((6, 8, 3), dtype=np.uint8)  # all black: obstacles
    rgb[1:4, 1:4] = (255, 0, 0)  # a red block drawn over obstacles
    rgb[3:5, 5:7] = (0, 0, 255)
    path = tmp_path / "p.png"
    _write_rgb(path, rgb)
    problem = mio.load_problem_png(path)
    expected = np.ones((6, 8), dtype=bool)
    expected[1:4, 1:4] = False
    expected[3:5, 5:7] = False
    assert np.array_equal(problem.map.occupancy, expected)
    assert problem.start_xy == (2.5, 2.5)
    assert problem.goal_xy == (6.0, 4.0)


def test_centroid_in_obstacle_is_snapped(tmp_path):
    rgb = np.full((7, 9, 3), 255, dtype=np.uint8)
    rgb[1:4, 1:4] = (255, 0, 0)  # a red ring around a black cell
    rgb[2, 2] = 0
    rgb[5, 7] = (0, 0, 255)
    path = tmp_path / "p.png"
    _write_rgb(path, rgb)
    problem = mio.load_problem_png(path)
    assert problem.map.occupancy[2, 2]
    assert problem.start_xy in {(2.5, 1.5), (1.5, 2.5), (3.5, 2.5), (2.5, 3.5)}
    assert problem.goal_xy == (7.5, 5.5)


def test_centroid_in_other_free_region_is_snapped(tmp_path):
    # A red ring around a walled box: the ring's centroid is the centre of the box's
    # free interior, a region the ring does not touch; it is snapped onto the ring.
    rgb = np.full((9, 9, 3), 255, dtype=np.uint8)
    rgb[0:7, 0:7] = (255, 0, 0)
    rgb[1:6, 1:6] = 0
    rgb[2:5, 2:5] = 255
    rgb[8, 8] = (0, 0, 255)
    path = tmp_path / "p.png"
    _write_rgb(path, rgb)
    problem = mio.load_problem_png(path)
    assert problem.map.is_free((3.5, 3.5))  # the centroid is free, but walled off
    assert problem.start_xy in {(3.5, 0.5), (0.5, 3.5), (6.5, 3.5), (3.5, 6.5)}
    assert problem.is_reachable()


def test_problem_png_tolerates_noise_and_antialiasing(tmp_path):
    occ = _open_map((32, 32))
    problem = PlanningProblem(GridMap(occ), (4.5, 5.5), (25.5, 20.5))
    rgb = mio.render_problem_rgb(problem, radius=3).astype(np.float64)
    red = np.all(rgb == (255, 0, 0), axis=-1)
    ring = np.zeros_like(red)  # a pink anti-aliasing ring around the red disk
    ring[1:-1, 1:-1] = red[:-2, 1:-1] | red[2:, 1:-1] | red[1:-1, :-2] | red[1:-1, 2:]
    ring &= ~red & ~occ
    rgb[ring] = (255, 160, 160)
    rng = np.random.default_rng(7)
    rgb = np.clip(rgb + rng.normal(0, 12, rgb.shape), 0, 255)
    rgb[1, 28] = (150, 140, 136)  # a slightly tinted light grey: free, not a mark
    rgb[30, 1] = (230, 20, 20)  # a stray red speck: ignored (not the largest blob)
    path = tmp_path / "noisy.png"
    _write_rgb(path, np.round(rgb))
    got = mio.load_problem_png(path)
    assert np.array_equal(got.map.occupancy, occ)
    assert np.allclose(got.start, problem.start, atol=0.2)
    assert np.allclose(got.goal, problem.goal, atol=0.2)


def test_grey_pixels(tmp_path):
    rgb = np.full((4, 6, 3), 255, dtype=np.uint8)
    rgb[0, 0] = 100  # dark grey: obstacle
    rgb[0, 1] = 160  # light grey: free
    rgb[0, 2] = (128, 124, 122)  # nearest to red, but hardly coloured: dark grey, obstacle
    rgb[2, 1] = (255, 0, 0)
    rgb[2, 4] = (0, 0, 255)
    path = tmp_path / "p.png"
    _write_rgb(path, rgb)
    problem = mio.load_problem_png(path)
    assert problem.map.occupancy[0].tolist() == [1, 0, 1, 0, 0, 0]
    assert problem.map.occupancy.sum() == 2
    assert problem.start_xy == (1.5, 2.5)


@pytest.mark.parametrize(("colour", "missing"), [((255, 0, 0), "blue"), ((0, 0, 255), "red")])
def test_problem_png_missing_mark(tmp_path, colour, missing):
    rgb = np.full((4, 4, 3), 255, dtype=np.uint8)
    rgb[1, 1] = colour
    path = tmp_path / "p.png"
    _write_rgb(path, rgb)
    with pytest.raises(MapFormatError, match=f"no {missing}.*--start X,Y --goal X,Y") as exc:
        mio.load_problem_png(path)
    assert str(path) in str(exc.value)


def test_problem_png_no_marks_on_black_white_map(tmp_path):
    path = tmp_path / "bw.png"
    mio.save_map_png(_random_map(), path)
    with pytest.raises(MapFormatError, match="no red start and no blue goal"):
        mio.load_problem_png(path)


def test_parse_problem_rgb_rgba():
    rgba = np.full((3, 5, 4), 255, dtype=np.uint8)
    rgba[1, 0, :3] = (255, 0, 0)
    rgba[1, 4, :3] = (0, 0, 255)
    rgba[0, 2] = (0, 0, 0, 0)  # transparent black: free
    rgba[2, 2] = (0, 0, 0, 255)
    problem = mio.parse_problem_rgb(rgba)
    assert problem.start_xy == (0.5, 1.5) and problem.goal_xy == (4.5, 1.5)
    assert problem.map.occupancy.sum() == 1 and problem.map.occupancy[2, 2]


# --------------------------------------------------------------------- Moving AI


MAP_TEXT = """type octile
height 3
width 5
map
.G@S.
TOW..
.....
"""


def test_movingai_map_parse(tmp_path):
    path = tmp_path / "m.map"
    path.write_text(MAP_TEXT)
    gm = mio.load_movingai_map(path)
    assert gm.shape == (3, 5)
    assert gm.occupancy.astype(int).tolist() == [[0, 0, 1, 0, 0], [1, 1, 1, 0, 0], [0] * 5]


def test_movingai_map_crlf(tmp_path):
    path = tmp_path / "m.map"
    path.write_bytes(MAP_TEXT.replace("\n", "\r\n").encode())
    assert mio.load_movingai_map(path).shape == (3, 5)


@pytest.mark.parametrize("shape", [(5, 7), (7, 5), (2, 2)])
def test_movingai_map_round_trip(tmp_path, shape):
    gm = _random_map(shape, seed=1)
    path = tmp_path / "m.map"
    mio.save_movingai_map(gm, path)
    text = path.read_text()
    assert text.startswith(f"type octile\nheight {shape[0]}\nwidth {shape[1]}\nmap\n")
    assert mio.load_movingai_map(path) == gm
    assert mio.load_map(path) == gm


@pytest.mark.parametrize(
    ("text", "match"),
    [
        (MAP_TEXT.replace("TOW..", "TOX.."), r"line 6, column 3 \(map row 1, col 2\).*'X'"),
        (MAP_TEXT.replace("TOW..", "TOW."), "line 6.*4 characters.*width 5"),
        (MAP_TEXT.replace(".....\n", ""), "height 3 but only 2 rows"),
        (MAP_TEXT + "@@@@@\n", "line 8: unexpected content"),
        (MAP_TEXT.replace("height 3\n", ""), "no 'height'"),
        (MAP_TEXT.replace("height 3", "height three"), "height must be a positive integer"),
        (MAP_TEXT.replace("octile", "hex"), "unsupported map type 'hex'"),
        (MAP_TEXT.replace("map\n", ""), "line 4: expected a header line"),
        ("type octile\nheight 2\nwidth 2\n", "no 'map' line"),
        ("\x89PNG garbage", "line 1: expected a header line"),
    ],
)
def test_movingai_map_errors(tmp_path, text, match):
    path = tmp_path / "bad.map"
    path.write_bytes(text.encode("latin-1"))
    with pytest.raises(MapFormatError, match=match) as exc:
        mio.load_movingai_map(path)
    assert str(path) in str(exc.value)


def test_movingai_map_too_small(tmp_path):
    path = tmp_path / "tiny.map"
    path.write_text("type octile\nheight 1\nwidth 3\nmap\n...\n")
    with pytest.raises(MapFormatError, match="at least 2x2"):
        mio.load_movingai_map(path)


SCEN_TEXT = (
    "version 1\n0\tm.map\t5\t3\t0\t0\t4\t2\t4.82842712\n1\tm.map\t5\t3\t4\t0\t0\t2\t4.82842712\n"
)


def test_movingai_scen_parse_and_problem(tmp_path):
    path = tmp_path / "m.map.scen"
    path.write_text(SCEN_TEXT)
    scens = mio.load_movingai_scen(path)
    assert len(scens) == 2
    s = scens[0]
    assert s == MovingAIScenario(0, "m.map", 5, 3, (0.5, 0.5), (4.5, 2.5), 4.82842712)
    with pytest.raises(AttributeError):
        s.bucket = 3  # frozen
    gm = GridMap(np.zeros((3, 5), bool))
    problem = s.problem(gm)
    assert problem.start_xy == (0.5, 0.5) and problem.goal_xy == (4.5, 2.5)
    assert scens[1].problem(gm).start_xy == (4.5, 0.5)


def test_movingai_scen_size_mismatch():
    s = MovingAIScenario(0, "m.map", 5, 3, (0.5, 0.5), (4.5, 2.5), 4.8)
    with pytest.raises(MapFormatError, match="width 5, height 3.*width 3, height 5"):
        s.problem(GridMap(np.zeros((5, 3), bool)))


def test_movingai_scen_round_trip(tmp_path):
    scens = [
        MovingAIScenario(0, "maps/a.map", 7, 5, (0.5, 0.5), (6.5, 4.5), 7.65685425),
        MovingAIScenario(3, "maps/a.map", 7, 5, (2.5, 3.5), (1.5, 0.5), 1.0 / 3.0),
    ]
    path = tmp_path / "a.map.scen"
    mio.save_movingai_scen(scens, path)
    lines = path.read_text().splitlines()
    assert lines[0] == "version 1"
    assert lines[1].split("\t")[:8] == ["0", "maps/a.map", "7", "5", "0", "0", "6", "4"]
    assert mio.load_movingai_scen(path) == scens


def test_movingai_scen_space_separated_and_blank_lines(tmp_path):
    path = tmp_path / "s.scen"
    path.write_text("version 1.0\n\n2 m.map 5 3 1 1 3 1 2\n\n")
    (s,) = mio.load_movingai_scen(path)
    assert (s.bucket, s.start_xy, s.goal_xy, s.optimal_length) == (2, (1.5, 1.5), (3.5, 1.5), 2.0)


def test_movingai_scen_header_only(tmp_path):
    path = tmp_path / "s.scen"
    path.write_text("version 1\n")
    assert mio.load_movingai_scen(path) == []


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("", "empty file"),
        ("0\tm.map\t5\t3\t0\t0\t4\t2\t4.8\n", "line 1: expected the header 'version 1'"),
        ("version 2\n", "expected the header 'version 1'"),
        ("version 1\n0\tm.map\t5\t3\t0\t0\t4\t2\n", "line 2: expected 9 .*got 8"),
        ("version 1\n0\tm.map\t5\t3\tx\t0\t4\t2\t4.8\n", "line 2: start x must be an integer"),
        ("version 1\n0\tm.map\t5\t3\t0\t0\t4\t2\tfar\n", "line 2: optimal length"),
        ("version 1\n0\tm.map\t5\t3\t0\t0\t5\t2\t4.8\n", r"goal cell \(x=5, y=2\) is outside"),
    ],
)
def test_movingai_scen_errors(tmp_path, text, match):
    path = tmp_path / "bad.scen"
    path.write_text(text)
    with pytest.raises(MapFormatError, match=match):
        mio.load_movingai_scen(path)


# -------------------------------------------------------------------------- .npy


@pytest.mark.parametrize("dtype", [bool, np.uint8, np.int64, np.float32])
def test_npy_load_dtypes(tmp_path, dtype):
    gm = _random_map((5, 7))
    path = tmp_path / "m.npy"
    np.save(path, gm.occupancy.astype(dtype))
    assert mio.load_npy(path) == gm
    assert mio.load_map(path) == gm


def test_npy_round_trip(tmp_path):
    gm = _random_map((7, 5), seed=4)
    path = tmp_path / "m.npy"
    mio.save_npy(gm, path)
    arr = np.load(path)
    assert arr.dtype == np.bool_ and arr.shape == (7, 5)
    assert mio.load_npy(path) == gm
    odd = tmp_path / "m.grid"  # no suffix appended
    mio.save_npy(gm, odd)
    assert odd.exists() and mio.load_npy(odd) == gm


@pytest.mark.parametrize(
    ("array", "match"),
    [
        (np.zeros((3, 4, 2), bool), r"2-D \(H, W\), got shape \(3, 4, 2\)"),
        (np.zeros(5, bool), "2-D"),
        (np.array([[0, 255], [0, 0]], np.uint8), r"only 0 \(free\) and 1.*255"),
        (np.array([[0.0, 0.5], [1.0, 0.0]]), "0.5"),
        (np.array([["a", "b"], ["c", "d"]]), "dtype <U1"),
        (np.zeros((1, 4), bool), "at least 2x2"),
    ],
)
def test_npy_errors(tmp_path, array, match):
    path = tmp_path / "bad.npy"
    np.save(path, array)
    with pytest.raises(MapFormatError, match=match):
        mio.load_npy(path)


def test_npy_pickled_and_corrupt(tmp_path):
    path = tmp_path / "obj.npy"
    np.save(path, np.array([[None, 1], [0, 1]], dtype=object), allow_pickle=True)
    with pytest.raises(MapFormatError, match="cannot read"):
        mio.load_npy(path)
    junk = tmp_path / "junk.npy"
    junk.write_bytes(b"not an array")
    with pytest.raises(MapFormatError, match="cannot read"):
        mio.load_npy(junk)
    npz = tmp_path / "a.npy"
    with open(npz, "wb") as fh:
        np.savez(fh, a=np.zeros((2, 2), bool))
    with pytest.raises(MapFormatError, match="npz"):
        mio.load_npy(npz)


# ------------------------------------------------------------------ front doors


def test_load_map_unknown_suffix(tmp_path):
    path = tmp_path / "m.txt"
    path.write_text("x")
    with pytest.raises(MapFormatError, match=r"unsupported suffix '\.txt'.*\.png.*\.map.*\.npy"):
        mio.load_map(path)
    path = tmp_path / "noext"
    path.write_text("x")
    with pytest.raises(MapFormatError, match="unsupported suffix '\\(none\\)'"):
        mio.load_map(path)
    with pytest.raises(MapFormatError, match="unsupported suffix"):
        mio.save_map(_random_map(), tmp_path / "m.jpg")


def test_load_map_uppercase_suffix(tmp_path):
    gm = _random_map()
    path = tmp_path / "M.PNG"
    mio.save_map_png(gm, path)
    assert mio.load_map(path) == gm


@pytest.mark.parametrize("suffix", [".png", ".map", ".npy"])
def test_save_map_dispatch(tmp_path, suffix):
    gm = _random_map((5, 7), seed=9)
    path = tmp_path / f"m{suffix}"
    mio.save_map(gm, path)
    assert mio.load_map(path) == gm


@pytest.mark.parametrize(
    "loader",
    [
        mio.load_map,
        mio.load_map_png,
        mio.load_mask_png,
        mio.load_problem_png,
        mio.load_movingai_map,
        mio.load_movingai_scen,
        mio.load_npy,
        mio.load_problem,
    ],
)
def test_missing_file(tmp_path, loader):
    path = tmp_path / "nope.png"
    with pytest.raises(MapFormatError, match="no such file: .*nope.png"):
        loader(path)


def test_directory_is_not_a_file(tmp_path):
    with pytest.raises(MapFormatError, match="not a file"):
        mio.load_map(tmp_path)


@pytest.mark.parametrize(
    "content",
    [
        b"\x89PNG\r\n\x1a\n" + b"\x00garbage" * 8,
        b"hello, I am text",
        b"",
    ],
)
def test_corrupt_png(tmp_path, content):
    path = tmp_path / "bad.png"
    path.write_bytes(content)
    for loader in (mio.load_map, mio.load_problem_png, mio.load_mask_png, mio.load_problem):
        with pytest.raises(MapFormatError, match="cannot read image .*bad.png"):
            loader(path)


def test_truncated_png(tmp_path):
    good = tmp_path / "good.png"
    rgb = np.random.default_rng(0).integers(0, 256, (64, 64, 3), dtype=np.uint8)
    _write_rgb(good, rgb)
    data = good.read_bytes()
    bad = tmp_path / "bad.png"
    bad.write_bytes(data[: len(data) // 2])
    with pytest.raises(MapFormatError, match="cannot read image"):
        mio.load_map_png(bad)


def test_write_errors(tmp_path):
    target = tmp_path / "missing_dir" / "m"
    gm = _random_map()
    for saver, suffix in (
        (mio.save_map_png, ".png"),
        (mio.save_movingai_map, ".map"),
        (mio.save_npy, ".npy"),
    ):
        with pytest.raises(MapFormatError, match="cannot write"):
            saver(gm, target.with_suffix(suffix))


# ---------------------------------------------------------------- load_problem


@pytest.fixture
def map_files(tmp_path):
    occ = np.zeros((5, 7), dtype=bool)
    occ[:, 3] = True  # a full wall: start and goal below are unreachable
    gm = GridMap(occ)
    files = {"gm": gm}
    for suffix in (".png", ".map", ".npy"):
        files[suffix] = tmp_path / f"m{suffix}"
        mio.save_map(gm, files[suffix])
    return files


@pytest.mark.parametrize("suffix", [".png", ".map", ".npy"])
def test_load_problem_explicit_points(map_files, suffix):
    problem = mio.load_problem(map_files[suffix], start_xy=(0.5, 0.5), goal_xy=[6.5, 4.5])
    assert problem.map == map_files["gm"]
    assert problem.start_xy == (0.5, 0.5) and problem.goal_xy == (6.5, 4.5)
    assert not problem.is_reachable()  # load_problem does not check reachability


def test_load_problem_explicit_points_override_marks(tmp_path):
    gm = GridMap(_open_map())
    path = tmp_path / "p.png"
    mio.save_problem_png(PlanningProblem(gm, (3.5, 5.5), (15.5, 6.5)), path)
    problem = mio.load_problem(path, start_xy=(1.5, 1.5), goal_xy=(18.5, 10.5))
    assert problem.map == gm
    assert problem.start_xy == (1.5, 1.5) and problem.goal_xy == (18.5, 10.5)


def test_load_problem_from_marks(tmp_path):
    gm = GridMap(_open_map())
    expected = PlanningProblem(gm, (3.5, 5.5), (15.5, 6.5))
    path = tmp_path / "p.png"
    mio.save_problem_png(expected, path)
    assert mio.load_problem(path) == expected


def test_load_problem_bad_point_names_file(map_files):
    with pytest.raises(InvalidProblemError, match=r"m\.map: start .*obstacle"):
        mio.load_problem(map_files[".map"], start_xy=(3.5, 1.5), goal_xy=(6.5, 4.5))
    with pytest.raises(InvalidProblemError, match=r"m\.npy: goal .*outside the map"):
        mio.load_problem(map_files[".npy"], start_xy=(0.5, 0.5), goal_xy=(7.5, 4.5))


@pytest.mark.parametrize("suffix", [".png", ".map", ".npy"])
def test_load_problem_needs_points(map_files, suffix):
    with pytest.raises(InvalidProblemError, match="--start X,Y --goal X,Y"):
        mio.load_problem(map_files[suffix])


def test_load_problem_option_combinations(map_files, tmp_path):
    scen = tmp_path / "m.map.scen"
    scen.write_text("version 1\n0\tm.map\t7\t5\t0\t0\t6\t4\t7.6\n")
    path = map_files[".map"]
    with pytest.raises(ConfigError, match="both --start X,Y and --goal X,Y"):
        mio.load_problem(path, start_xy=(0.5, 0.5))
    with pytest.raises(ConfigError, match="both --start X,Y and --goal X,Y"):
        mio.load_problem(path, goal_xy=(0.5, 0.5))
    with pytest.raises(ConfigError, match="not both"):
        mio.load_problem(path, (0.5, 0.5), (6.5, 4.5), scen_path=scen, scen_index=0)
    with pytest.raises(ConfigError, match="needs --scen"):
        mio.load_problem(path, scen_index=0)
    with pytest.raises(ConfigError, match="holds 1 scenarios; choose one with --index"):
        mio.load_problem(path, scen_path=scen)


def test_load_problem_scen(map_files, tmp_path):
    scens = [
        MovingAIScenario(0, "m.map", 7, 5, (0.5, 0.5), (2.5, 4.5), 4.8),
        MovingAIScenario(1, "m.map", 7, 5, (4.5, 0.5), (6.5, 3.5), 3.8),
        MovingAIScenario(1, "m.map", 7, 5, (3.5, 0.5), (6.5, 3.5), 3.8),  # on the wall
    ]
    scen = tmp_path / "m.map.scen"
    mio.save_movingai_scen(scens, scen)
    for suffix in (".map", ".png", ".npy"):
        problem = mio.load_problem(map_files[suffix], scen_path=scen, scen_index=1)
        assert problem.start_xy == (4.5, 0.5) and problem.goal_xy == (6.5, 3.5)
        assert problem.map == map_files["gm"]
    assert mio.load_problem(map_files[".map"], scen_path=scen, scen_index=np.int64(0)).goal_xy == (
        2.5,
        4.5,
    )
    with pytest.raises(ConfigError, match="--index 3 is out of range.*holds 3 scenarios"):
        mio.load_problem(map_files[".map"], scen_path=scen, scen_index=3)
    with pytest.raises(ConfigError, match="out of range"):
        mio.load_problem(map_files[".map"], scen_path=scen, scen_index=-1)
    with pytest.raises(InvalidProblemError, match="m.map.scen scenario 2 .*obstacle"):
        mio.load_problem(map_files[".map"], scen_path=scen, scen_index=2)


def test_load_problem_scen_size_mismatch(tmp_path):
    mio.save_map(GridMap(np.zeros((7, 5), bool)), tmp_path / "m.map")
    scen = tmp_path / "m.map.scen"
    mio.save_movingai_scen([MovingAIScenario(0, "m.map", 7, 5, (0.5, 0.5), (2.5, 3.5), 4)], scen)
    with pytest.raises(MapFormatError, match="scenario 0 .*width 7, height 5.*width 5, height 7"):
        mio.load_problem(tmp_path / "m.map", scen_path=scen, scen_index=0)


def test_load_problem_empty_scen(map_files, tmp_path):
    scen = tmp_path / "e.scen"
    scen.write_text("version 1\n")
    with pytest.raises(ConfigError, match="holds no scenarios"):
        mio.load_problem(map_files[".map"], scen_path=scen, scen_index=0)

"""ROS ``map_server`` maps (``rpnn.maps.io.ros``) and PGM (``rpnn.maps.io.pgm``): the
occupancy rule of every mode, negate, thresholds, 8/16-bit and plain PGM, PNG, the frame,
round trips, bad files, and the shipped example."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from rpnn.errors import ConfigError, MapFormatError
from rpnn.maps.frame import MetricFrame
from rpnn.maps.grid import GridMap
from rpnn.maps.io import load_map, save_map
from rpnn.maps.io.pgm import read_pgm, write_pgm
from rpnn.maps.io.ros import load_ros_map, read_ros_yaml, ros_occupancy, save_ros_map

YAML = {
    "image": "m.pgm", "resolution": 0.05, "origin": "[-1.0, 2.5, 0.0]", "negate": 0,
    "occupied_thresh": 0.65, "free_thresh": 0.25,
}  # fmt: skip


def _yaml(folder, name="m.yaml", drop=(), **keys):
    doc = {**YAML, **keys}
    text = "".join(f"{k}: {v}\n" for k, v in doc.items() if k not in drop)
    (folder / name).write_text(text)
    return folder / name


def _ros_map(folder, pixels, maxval=255, plain=False, **keys):
    write_pgm(folder / "m.pgm", np.asarray(pixels), maxval, plain=plain)
    return _yaml(folder, **keys)


def _values(path):
    from rpnn.maps.io.ros import read_ros_image

    info = read_ros_yaml(path)
    return ros_occupancy(*read_ros_image(info.image), info)


# 8-bit: p = (255 - v) / 255 against 0.65 and 0.25
ROW = [0, 89, 90, 191, 192, 255]  # p = 1, .651, .647, .251, .247, 0


def test_trinary_thresholds(tmp_path):
    path = _ros_map(tmp_path, [ROW, ROW])
    assert _values(path)[0].tolist() == [100, 100, -1, -1, 0, 0]
    m = load_ros_map(path)
    # unknown cells are obstacles unless asked otherwise
    assert m.occupancy[0].tolist() == [True, True, True, True, False, False]
    assert load_ros_map(path, unknown="free").occupancy[0].tolist() == [
        True, True, False, False, False, False]  # fmt: skip
    with pytest.raises(ConfigError, match="unknown"):
        load_ros_map(path, unknown="maybe")


def test_thresholds_are_strict(tmp_path):
    # maxval 4 makes p exact: 1, .75, .5, .25, 0; p == a threshold is neither side of it
    path = _ros_map(tmp_path, [[0, 1, 2, 3, 4]] * 2, maxval=4, occupied_thresh=0.5)
    assert _values(path)[0].tolist() == [100, 100, -1, -1, 0]
    path = _ros_map(tmp_path, [[0, 1, 2, 3, 4]] * 2, maxval=4, occupied_thresh=0.75,
                    free_thresh=0.75)  # fmt: skip
    assert _values(path)[0].tolist() == [100, -1, 0, 0, 0]


def test_negate(tmp_path):
    # p = v / 255 (0, .349, .353, .749, .753, 1): white is occupied
    path = _ros_map(tmp_path, [ROW, ROW], negate=1)
    assert _values(path)[0].tolist() == [0, -1, -1, 100, 100, 100]
    assert load_ros_map(path).occupancy[0].tolist() == [False] + [True] * 5


def test_scale_mode(tmp_path):
    # p = .651 (occupied), .5, .3, .2 (free); the last pixel is half transparent
    grey = np.array([89, 128, 178, 204, 204], dtype=np.uint8)
    alpha = np.array([255, 255, 255, 255, 128], dtype=np.uint8)
    rgba = np.stack([grey, grey, grey, alpha], axis=-1)[None].repeat(2, axis=0)
    Image.fromarray(rgba, "RGBA").save(tmp_path / "m.png")
    path = _yaml(tmp_path, image="m.png", mode="scale")
    p = (255 - grey[1:3]) / 255
    partial = np.rint(100 * (p - 0.25) / 0.4).astype(int).tolist()
    assert _values(path)[0].tolist() == [100, *partial, 0, -1]
    assert 0 < partial[1] < partial[0] < 100
    # partly occupied cells are obstacles, whatever is done with unknown ones
    assert load_ros_map(path, unknown="free").occupancy[0].tolist() == [
        True, True, True, False, False]  # fmt: skip


def test_trinary_averages_alpha_in(tmp_path):
    white = np.full((2, 2, 4), 255, dtype=np.uint8)
    white[0, 0, 3] = 0  # (3 * 255 + 0) / 4 = 191.25: p = 0.25, not below free_thresh
    Image.fromarray(white, "RGBA").save(tmp_path / "m.png")
    assert _values(_yaml(tmp_path, image="m.png")).tolist() == [[-1, 0], [0, 0]]


def test_raw_mode(tmp_path):
    path = _ros_map(tmp_path, [[0, 50, 100, 101, 255]] * 2, mode="raw", negate=1)
    # the pixel is the occupancy (0..100), above 100 unknown; negate does not apply
    assert _values(path)[0].tolist() == [0, 50, 100, -1, -1]
    assert load_ros_map(path, unknown="free").occupancy[0].tolist() == [
        False, True, True, False, False]  # fmt: skip


def test_colour_is_the_mean_of_the_channels(tmp_path):
    rgb = np.array([[[255, 0, 0], [255, 255, 0], [255, 255, 255]]] * 2, dtype=np.uint8)
    Image.fromarray(rgb, "RGB").save(tmp_path / "m.png")
    # means 85, 170, 255: p = .667 (occupied), .333 (unknown), 0 (free)
    assert _values(_yaml(tmp_path, image="m.png"))[0].tolist() == [100, -1, 0]


@pytest.mark.parametrize("maxval", [255, 1000, 65535])
@pytest.mark.parametrize("plain", [False, True])
def test_pgm_depths_and_plain(tmp_path, maxval, plain):
    row = (np.array(ROW) * maxval / 255).round().astype(int)
    path = _ros_map(tmp_path, [row, row[::-1]], maxval=maxval, plain=plain)
    assert _values(path).tolist() == [[100, 100, -1, -1, 0, 0], [0, 0, -1, -1, 100, 100]]


def test_sixteen_bit_png(tmp_path):
    grey = np.array([[0, 30000, 65535], [65535, 65535, 0]], dtype=np.uint16)
    Image.fromarray(grey).save(tmp_path / "m.png")
    assert _values(_yaml(tmp_path, image="m.png")).tolist() == [[100, -1, 0], [0, 0, 100]]


def test_pgm_reader_agrees_with_pillow(tmp_path):
    rng = np.random.default_rng(3)
    for maxval, plain in ((255, False), (65535, False), (255, True)):
        values = rng.integers(0, maxval + 1, size=(7, 9))
        write_pgm(tmp_path / "a.pgm", values, maxval, plain=plain, comment="rpnn test")
        got, got_max = read_pgm(tmp_path / "a.pgm")
        assert got_max == maxval and got.tolist() == values.tolist()
        with Image.open(tmp_path / "a.pgm") as img:
            assert np.asarray(img).astype(int).tolist() == values.tolist()


def test_pgm_comments_and_errors(tmp_path):
    f = tmp_path / "c.pgm"
    f.write_bytes(b"P5\n# made by hand\n3 # width\n2\n255\n" + bytes([0, 1, 2, 3, 4, 5]))
    assert read_pgm(f)[0].tolist() == [[0, 1, 2], [3, 4, 5]]
    f.write_bytes(b"P2 3 2 # plain\n7\n0 1 2 # a row\n3 4 5\n")
    assert read_pgm(f)[0].tolist() == [[0, 1, 2], [3, 4, 5]]
    for data, message in [
        (b"P6\n3 2\n255\n" + bytes(18), "P5 or P2"),
        (b"P5\n3 2\n255\n" + bytes(5), "truncated"),
        (b"P5\n3\n", "header"),
        (b"P2\n2 1\n7\n3 9\n", "exceeds maxval"),
        (b"P5\n2 1\n70000\n" + bytes(4), "maxval"),
    ]:
        f.write_bytes(data)
        with pytest.raises(MapFormatError, match=message):
            read_pgm(f)
    with pytest.raises(MapFormatError, match="0..255"):
        write_pgm(f, [[0, 256]])


def test_frame_and_orientation(tmp_path):
    pixels = np.full((4, 6), 254)
    pixels[0, 0] = 0  # the image's top-left pixel
    path = _ros_map(tmp_path, pixels, origin="[-1.0, 2.5, 0.1]")
    m = load_map(path)
    assert m.shape == (4, 6) and m.occupancy[0, 0] and m.occupancy.sum() == 1
    assert m.frame == MetricFrame(0.05, 4, -1.0, 2.5, 0.1)
    # the image's bottom-left corner is the origin; its top-left lies H cells "up"
    np.testing.assert_allclose(m.frame.points_to_world((0.0, 4.0)), [-1.0, 2.5])


def test_image_path_is_relative_to_the_yaml(tmp_path, monkeypatch):
    (tmp_path / "maps" / "img").mkdir(parents=True)
    write_pgm(tmp_path / "maps" / "img" / "a.pgm", np.full((3, 3), 254))
    path = _yaml(tmp_path / "maps", image="img/a.pgm")
    monkeypatch.chdir(tmp_path)
    assert load_ros_map("maps/m.yaml").shape == (3, 3)
    _yaml(tmp_path / "maps", name="abs.yaml", image=str(tmp_path / "maps" / "img" / "a.pgm"))
    assert load_ros_map(tmp_path / "maps" / "abs.yaml").shape == (3, 3)
    assert read_ros_yaml(path).image == tmp_path / "maps" / "img" / "a.pgm"


@pytest.mark.parametrize("image", ["m.pgm", "m.png"])
def test_round_trip(tmp_path, image):
    rng = np.random.default_rng(1)
    occ = rng.random((20, 30)) < 0.3
    frame = MetricFrame(0.1, 20, origin_x=-2.25, origin_y=0.1, origin_yaw=-0.3)
    written = save_ros_map(GridMap(occ, frame=frame), tmp_path / "out.yaml", image=image)
    assert written == tmp_path / image
    m = load_map(tmp_path / "out.yaml")
    assert np.array_equal(m.occupancy, occ) and m.frame == frame
    info = read_ros_yaml(tmp_path / "out.yaml")
    assert (info.mode, info.negate, info.occupied_thresh, info.free_thresh) == (
        "trinary", False, 0.65, 0.25)  # fmt: skip


def test_save_map_dispatch_and_frame_needed(tmp_path):
    occ = np.zeros((5, 5), dtype=bool)
    occ[2, 2] = True
    save_map(GridMap(occ, frame=MetricFrame(0.05, 5)), tmp_path / "a.yaml")
    assert (tmp_path / "a.pgm").is_file() and load_map(tmp_path / "a.yaml") == GridMap(occ)
    with pytest.raises(ConfigError, match="resolution"):
        save_map(GridMap(occ), tmp_path / "b.yaml")
    with pytest.raises(ConfigError, match="height"):
        save_ros_map(occ, tmp_path / "b.yaml", frame=MetricFrame(0.05, 6))
    with pytest.raises(ConfigError, match="file name"):
        save_ros_map(occ, tmp_path / "b.yaml", frame=MetricFrame(0.05, 5), image="x/b.pgm")
    with pytest.raises(MapFormatError, match=r"\.yaml"):
        load_map(tmp_path / "a.pgm")


@pytest.mark.parametrize(
    ("keys", "drop", "message"),
    [
        ({}, ("resolution",), "missing key 'resolution'"),
        ({}, ("origin",), "missing key 'origin'"),
        ({}, ("negate",), "missing key 'negate'"),
        ({}, ("image",), "missing key 'image'"),
        ({}, ("occupied_thresh",), "missing key 'occupied_thresh'"),
        ({}, ("free_thresh",), "missing key 'free_thresh'"),
        ({"resolution": -0.05}, (), "'resolution' must be > 0"),
        ({"resolution": "fine"}, (), "'resolution' must be a number"),
        ({"origin": "[1.0, 2.0]"}, (), "'origin' must be three numbers"),
        ({"negate": "maybe"}, (), "'negate' must be 0 or 1"),
        ({"occupied_thresh": 1.5}, (), "'occupied_thresh' must lie in"),
        ({"free_thresh": 0.9}, (), "'free_thresh' .* must not exceed"),
        ({"mode": "fancy"}, (), "'mode' must be one of"),
        ({"image": "none.pgm"}, (), "image 'none.pgm' is not at"),
        ({"image": '""'}, (), "'image' must name"),
    ],
)
def test_bad_yaml_names_the_key(tmp_path, keys, drop, message):
    write_pgm(tmp_path / "m.pgm", np.full((3, 3), 254))
    path = _yaml(tmp_path, drop=drop, **keys)
    with pytest.raises(MapFormatError, match=message):
        load_map(path)


def test_not_a_ros_yaml(tmp_path):
    f = tmp_path / "x.yaml"
    f.write_text("- just\n- a list\n")
    with pytest.raises(MapFormatError, match="expected a mapping"):
        load_map(f)
    f.write_text("image: [unclosed\n")
    with pytest.raises(MapFormatError, match="not valid YAML"):
        load_map(f)
    (tmp_path / "m.pgm").write_bytes(b"not an image")
    with pytest.raises(MapFormatError, match="P5 or P2"):
        load_map(_yaml(tmp_path))


def test_the_shipped_example(tmp_path):
    from rpnn.maps.examples import EXAMPLES, example_path, resolve_map, ros_example, write_example
    from rpnn.maps.poses import CarProblem, CarRobot, Footprint

    m = load_map(ros_example())
    ex = EXAMPLES["parking"]
    assert m.shape == (256, 256) and m.frame == MetricFrame(0.05, 256, -0.5, -4.0, 0.0)
    assert resolve_map("example:parking") == str(example_path("parking"))
    assert resolve_map("maps/a.yaml") == "maps/a.yaml"
    with pytest.raises(ConfigError, match="parking"):
        example_path("nope")
    # its car problem is valid in cells
    f = m.frame
    fp = Footprint.parse(ex.footprint)
    sides = (f.to_cells_length(v) for v in (fp.length, fp.width, fp.offset))
    robot = CarRobot(f.to_cells_length(ex.turning_radius), Footprint(fp.kind, *sides), True)
    CarProblem(m, f.to_cells(ex.start), f.to_cells(ex.goal), robot)
    # the shipped files are what the recipe makes (regenerate with write_example)
    again = write_example("parking", tmp_path)
    assert again.read_text() == ros_example().read_text()
    assert (tmp_path / "parking.pgm").read_bytes() == (
        ros_example().parent / "parking.pgm"
    ).read_bytes()

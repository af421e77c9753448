"""The car path file (``rpnn.maps.io.car_path``, schema ``rpnn-car-path`` v1): samples
along the curves, both formats round-trip, units, errors, and ``rpnn plan --out``."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from rpnn.errors import ConfigError, MapFormatError
from rpnn.geometry import steering as st
from rpnn.maps.frame import MetricFrame
from rpnn.maps.io.car_path import COLUMNS, car_path_samples, car_path_text, read_car_path
from rpnn.maps.poses import CarRobot, Footprint

ROBOT = CarRobot(2.0, Footprint.rectangle(2.0, 1.0, 0.5), reverse=True)
WAYPOINTS = np.array([[5.0, 5.0, 0.0], [12.0, 9.0, 1.2], [10.0, 2.0, -2.5], [20.0, 4.0, 0.3]])


def test_samples_follow_the_curves():
    p = car_path_samples(WAYPOINTS, ROBOT, spacing=0.2)
    length = sum(st.steering_path("reeds-shepp", a, b, 2.0).length
                 for a, b in zip(WAYPOINTS[:-1], WAYPOINTS[1:], strict=True))  # fmt: skip
    assert p.meta["length"] == pytest.approx(length, rel=1e-12)
    np.testing.assert_allclose([p.x[0], p.y[0], p.theta[0]], WAYPOINTS[0])
    np.testing.assert_allclose([p.x[-1], p.y[-1]], WAYPOINTS[-1, :2], atol=1e-9)
    assert p.s[0] == 0 and p.s[-1] == pytest.approx(length) and np.all(np.diff(p.s) > 0)
    assert np.all(np.diff(p.s) <= 0.2 + 1e-9)
    step = np.hypot(np.diff(p.x), np.diff(p.y))
    assert np.all(step <= np.diff(p.s) + 1e-9)  # a chord is never longer than its arc
    assert set(p.segment) <= {"L", "S", "R"} and set(p.direction) <= {-1, 1}
    assert (p.direction == -1).any()  # this Reeds-Shepp path reverses somewhere
    assert p.curve.tolist() == sorted(p.curve.tolist()) and p.curve[-1] == 2
    # a forward pose moves along its heading, a reverse one against it
    for i in range(len(p.s) - 1):
        if p.curve[i] == p.curve[i + 1] and p.segment[i] == "S":
            along = math.cos(p.theta[i]) * (p.x[i + 1] - p.x[i]) + math.sin(p.theta[i]) * (
                p.y[i + 1] - p.y[i])  # fmt: skip
            assert np.sign(along) in (0, p.direction[i])


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_round_trip(tmp_path, fmt):
    p = car_path_samples(WAYPOINTS, ROBOT, spacing=0.3, resolution=0.05)
    f = tmp_path / f"path.{fmt}"
    f.write_text(car_path_text(p, fmt))
    q = read_car_path(f)
    for c in COLUMNS:
        np.testing.assert_array_equal(getattr(q, c), getattr(p, c))
    assert q.meta["units"] == "m" and q.meta["turning_radius"] == pytest.approx(0.1)
    assert q.meta["footprint"] == ROBOT.footprint.describe()
    assert q.meta["steering"] == "reeds-shepp"
    assert p.s[-1] == pytest.approx(0.05 * car_path_samples(WAYPOINTS, ROBOT).meta["length"])


def test_bad_input(tmp_path):
    with pytest.raises(ConfigError, match="two waypoints"):
        car_path_samples(WAYPOINTS[:1], ROBOT)
    with pytest.raises(ConfigError, match="resolution"):
        car_path_samples(WAYPOINTS, ROBOT, resolution=0.0)
    with pytest.raises(ConfigError, match="csv or json"):
        car_path_text(car_path_samples(WAYPOINTS, ROBOT), "xml")
    bad = tmp_path / "x.csv"
    bad.write_text("s,x\n1,2\n")
    with pytest.raises(MapFormatError, match="rpnn-car-path"):
        read_car_path(bad)


def test_cli_writes_the_path(tmp_path, capsys):
    from rpnn.cli import main

    occ = np.zeros((48, 48), dtype=bool)
    occ[20:28, 10:38] = True
    np.save(tmp_path / "m.npy", occ)
    out = tmp_path / "path.csv"
    args = ["plan", "--map", str(tmp_path / "m.npy"), "--robot", "car", "--turning-radius", "3",
            "--reverse", "--footprint", "2,1,0.5", "--start", "6,6,0.5", "--goal", "40,40,-2",
            "--max-samples", "1500", "--out", str(out), "--spacing", "0.5", "--json"]  # fmt: skip
    assert main(args) == 0
    d = json.loads(capsys.readouterr().out)
    p = read_car_path(out)
    assert p.meta["length"] == pytest.approx(d["cost"], rel=1e-9)
    np.testing.assert_allclose([p.x[-1], p.y[-1]], [40, 40], atol=1e-9)
    assert main(["plan", "--map", str(tmp_path / "m.npy"), "--start", "6,6", "--goal", "40,40",
                 "--out", str(out)]) == 2  # fmt: skip


FRAME = MetricFrame(0.05, height=48, origin_x=-1.5, origin_y=2.0, origin_yaw=0.25)


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_world_frame_round_trip(tmp_path, fmt):
    cells = car_path_samples(WAYPOINTS, ROBOT, spacing=0.3 / 0.05)
    p = car_path_samples(WAYPOINTS, ROBOT, spacing=0.3, frame=FRAME)
    # the same samples, through the frame: metres, y up, yaw = origin_yaw - theta
    np.testing.assert_allclose(p.poses, FRAME.to_world(cells.poses), atol=1e-12)
    np.testing.assert_allclose(p.s, 0.05 * cells.s)
    mirrored = {"L": "R", "S": "S", "R": "L"}
    assert p.segment.tolist() == [mirrored[c] for c in cells.segment]
    assert p.direction.tolist() == cells.direction.tolist()
    f = tmp_path / f"path.{fmt}"
    f.write_text(car_path_text(p, fmt))
    q = read_car_path(f)
    for c in COLUMNS:
        np.testing.assert_array_equal(getattr(q, c), getattr(p, c))
    assert q.meta["frame"] == "world" and q.meta["units"] == "m"
    assert q.meta["resolution"] == 0.05 and q.meta["origin"] == [-1.5, 2.0, 0.25]
    assert q.meta["footprint"] == {"kind": "rectangle", "length": 0.1, "width": 0.05,
                                   "offset": 0.025}  # fmt: skip
    assert q.meta["turning_radius"] == pytest.approx(0.1)
    assert q.meta["version"] == 2
    # back in cells, the file is the planner's path
    np.testing.assert_allclose(FRAME.to_cells(q.poses), cells.poses, atol=1e-9)
    np.testing.assert_allclose(q.poses[-1], FRAME.to_world(WAYPOINTS[-1]), atol=1e-9)
    with pytest.raises(ConfigError, match="not both"):
        car_path_samples(WAYPOINTS, ROBOT, resolution=0.05, frame=FRAME)


@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_cells_round_trip_and_v1_files(tmp_path, fmt):
    p = car_path_samples(WAYPOINTS, ROBOT, spacing=0.5)
    text = car_path_text(p, fmt)
    f = tmp_path / f"path.{fmt}"
    f.write_text(text)
    q = read_car_path(f)
    assert q.meta["frame"] == "cells" and q.meta["units"] == "cells"
    assert q.meta["resolution"] is None and q.meta["origin"] is None
    np.testing.assert_array_equal(q.poses, p.poses)
    # a v1 file (no frame, resolution, origin) reads as a cells file
    if fmt == "csv":
        v1 = "\n".join(ln for ln in text.splitlines()
                       if not ln.startswith(("# frame", "# resolution", "# origin")))  # fmt: skip
        v1 = v1.replace("rpnn-car-path v2", "rpnn-car-path v1")
    else:
        doc = json.loads(text)
        for key in ("frame", "resolution", "origin"):
            del doc[key]
        v1 = json.dumps({**doc, "version": 1})
    f.write_text(v1)
    old = read_car_path(f)
    assert old.meta["frame"] == "cells" and old.meta["version"] == 1
    np.testing.assert_array_equal(old.poses, p.poses)
    f.write_text(v1.replace("path v1", "path v9").replace('"version": 1', '"version": 9'))
    with pytest.raises(MapFormatError, match="version"):
        read_car_path(f)

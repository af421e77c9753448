"""``rpnn plan`` on a ROS map (YAML + PGM): poses, radius and footprint in metres, results
in cells and metres, ``--out`` in the map's world frame; ``--units`` and its errors."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from rpnn.cli import main
from rpnn.geometry.footprint import pose_is_free_exact
from rpnn.maps.frame import MetricFrame
from rpnn.maps.grid import GridMap
from rpnn.maps.io.car_path import read_car_path
from rpnn.maps.io.ros import save_ros_map
from rpnn.maps.poses import Footprint

RES = 0.1
FRAME = MetricFrame(RES, height=48, origin_x=1.0, origin_y=-2.0)
# in metres: the map spans x 1.0..5.8, y -2.0..2.8
START, GOAL = "1.6,2.2,0", "5.0,-1.4,-2"
CAR = ["--robot", "car", "--turning-radius", "0.3", "--reverse", "--footprint", "0.2,0.1,0.05",
       "--max-samples", "1500"]  # fmt: skip


@pytest.fixture
def ros_map(tmp_path):
    occ = np.zeros((48, 48), dtype=bool)
    occ[20:28, 10:38] = True
    save_ros_map(GridMap(occ, frame=FRAME), tmp_path / "map.yaml")
    return tmp_path / "map.yaml"


def _plan(map_path, *extra):
    return main(["plan", "--map", str(map_path), *extra])


def test_car_in_metres_writes_a_world_csv(ros_map, tmp_path, capsys):
    out = tmp_path / "path.csv"
    args = [*CAR, "--start", START, "--goal", GOAL, "--out", str(out), "--json"]
    assert _plan(ros_map, *args) == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["success"] and rec["units"] == "m"
    assert rec["cost_m"] == pytest.approx(RES * rec["cost"])
    assert rec["frame"] == {"resolution": RES, "origin": [1.0, -2.0, 0.0], "height": 48}
    start, goal = (tuple(map(float, t.split(","))) for t in (START, GOAL))
    np.testing.assert_allclose(rec["poses_world"][0], start, atol=1e-9)
    np.testing.assert_allclose(rec["poses_world"][-1], goal, atol=1e-9)
    # the planner worked in cells: the start is the metres through the frame
    np.testing.assert_allclose(rec["poses"][0], FRAME.to_cells(start), atol=1e-9)

    p = read_car_path(out)
    assert p.meta["frame"] == "world" and p.meta["units"] == "m"
    assert p.meta["origin"] == [1.0, -2.0, 0.0] and p.meta["resolution"] == RES
    assert p.meta["turning_radius"] == pytest.approx(0.3)
    assert p.meta["length"] == pytest.approx(rec["cost_m"], rel=1e-9)
    np.testing.assert_allclose(p.poses[0], start, atol=1e-9)
    np.testing.assert_allclose(p.poses[-1], goal, atol=1e-9)
    assert np.all(np.diff(p.s) <= 0.25 * RES + 1e-12)  # the default spacing: a quarter cell
    # every pose, back in cells, keeps the car's footprint clear of the obstacle
    fp = Footprint.rectangle(2.0, 1.0, 0.5).kernel_params()
    occ = np.zeros((48, 48), dtype=bool)
    occ[20:28, 10:38] = True
    for x, y, th in FRAME.to_cells(p.poses):
        assert pose_is_free_exact(occ, fp, x, y, th)


def test_text_summary_reports_both(ros_map, capsys):
    assert _plan(ros_map, *CAR, "--start", START, "--goal", GOAL) == 0
    out = capsys.readouterr().out
    assert " cells (" in out and " m)" in out


def test_units_cells_on_a_ros_map(ros_map, tmp_path, capsys):
    out = tmp_path / "path.json"
    args = ["--robot", "car", "--turning-radius", "3", "--footprint", "2,1,0.5",
            "--start", "6,6,0", "--goal", "40,40,-2", "--max-samples", "1500",
            "--units", "cells", "--out", str(out), "--spacing", "0.5", "--json"]  # fmt: skip
    assert _plan(ros_map, *args) == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["units"] == "cells" and rec["cost_m"] == pytest.approx(RES * rec["cost"])
    p = read_car_path(out)
    assert p.meta["frame"] == "cells" and p.meta["units"] == "cells"
    np.testing.assert_allclose(p.poses[-1], [40, 40, -2], atol=1e-9)


def test_point_robot_in_metres(ros_map, capsys):
    assert _plan(ros_map, "--start", "1.55,2.25", "--goal", "5.25,-1.45", "--json") == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["success"] and rec["units"] == "m"
    np.testing.assert_allclose(rec["path"][0], [5.5, 5.5])  # (1.55 - 1.0) / 0.1, 48 - 42.5
    np.testing.assert_allclose(rec["path_world"][-1], [5.25, -1.45], atol=1e-9)
    assert rec["c_star_m"] == pytest.approx(RES * rec["c_star"])


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--start", "0.5,2.2,0", "--goal", GOAL], "given in metres"),  # x below the map
        (["--start", START, "--goal", GOAL, "--turning-radius", "9"], "9 m = 90 cells"),
        (["--start", START, "--goal", GOAL, "--units", "m", "--map", "NPY"], "--units m needs"),
    ],
)
def test_metric_errors_one_line_exit_2(ros_map, tmp_path, capsys, extra, message):
    np.save(tmp_path / "m.npy", np.zeros((48, 48), dtype=bool))
    extra = [str(tmp_path / "m.npy") if e == "NPY" else e for e in extra]
    assert _plan(ros_map, *CAR, *extra) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_the_readme_command_on_the_shipped_example(tmp_path, capsys):
    from rpnn.maps.examples import EXAMPLES

    out = tmp_path / "path.csv"
    ex = EXAMPLES["parking"]
    assert main(["plan", "--map", "example:parking", *ex.plan_args(), "--out", str(out)]) == 0
    assert "success" in capsys.readouterr().out
    p = read_car_path(out)
    np.testing.assert_allclose(p.poses[0], ex.start, atol=1e-9)
    np.testing.assert_allclose(p.poses[-1, :2], ex.goal[:2], atol=1e-9)
    assert math.isclose(p.poses[-1, 2], ex.goal[2], abs_tol=1e-9)

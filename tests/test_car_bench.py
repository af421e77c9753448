"""rpnn bench on an SE(2) problem set (a folder with car-problems.csv): c* is each problem's
c_ref, records and report as for points, OMPL logs with SE(2) states, resume, and one clear
line when point and car planners or problems are mixed."""

from __future__ import annotations

import contextlib
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

from rpnn.cli import main
from rpnn.errors import ConfigError
from rpnn.evaluation.bench import BenchConfig, resolve_sources, run_bench
from rpnn.evaluation.car_sets import CarSetRow, footprint_text, write_car_csv
from rpnn.maps import GridMap
from rpnn.maps.io import save_map
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.planners import make_planner
from rpnn.planning import Termination

try:
    import ompl  # noqa: F401

    HAVE_OMPL = True
except ImportError:  # pragma: no cover - the extra is a test dependency
    HAVE_OMPL = False

PLANNERS = ("car-rrt-star", "ompl-car-rrt-star") if HAVE_OMPL else ("car-rrt-star",)
EPSILON = 0.05
FOOTPRINT = Footprint.rectangle(2.0, 1.0, 0.5)
#: (start, goal, reverse) of the three problems on one 64 x 64 map.
POSES = [
    ((6.0, 8.0, 0.0), (56.0, 54.0, math.pi / 2), False),
    ((8.0, 56.0, -math.pi / 2), (54.0, 10.0, 0.0), False),
    ((20.0, 32.0, math.pi / 2), (44.0, 32.0, -math.pi / 2), True),
]


def _map() -> GridMap:
    occ = np.zeros((64, 64), dtype=bool)
    occ[16:48, 30:34] = True
    occ[:8, 44:46] = True
    return GridMap(occ)


@pytest.fixture(scope="module")
def car_set(tmp_path_factory) -> Path:
    """Three car problems, their c_ref from a seeded car-rrt-star run (not the bench's)."""
    folder = tmp_path_factory.mktemp("car-set")
    grid = _map()
    save_map(grid, folder / "room.png")
    rows = []
    for k, (start, goal, reverse) in enumerate(POSES):
        problem = CarProblem(grid, start, goal, CarRobot(3.0, FOOTPRINT, reverse))
        res = make_planner("car-rrt-star").solve(
            problem, np.random.default_rng(100 + k),
            termination=Termination(epsilon=None, max_samples=3000),
        )  # fmt: skip
        assert math.isfinite(res.cost)
        rows.append(
            CarSetRow(
                "room.png",
                problem.start,
                problem.goal,
                3.0,
                reverse,
                footprint_text(FOOTPRINT),
                res.cost,
                "car-rrt-star:samples=3000",
                "room",
            )  # fmt: skip
        )
    write_car_csv(folder, rows)
    return folder


def _config(car_set, **kw) -> BenchConfig:
    base = dict(sources=(str(car_set),), planners=PLANNERS, max_samples=300, epsilon=EPSILON)
    return BenchConfig(**{**base, **kw})


def _records(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "records.jsonl").read_text().splitlines()]


@pytest.fixture(scope="module")
def bench_out(car_set, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("bench") / "out"
    run_bench(_config(car_set), out, progress=False, ompl_log=out / "ompl")
    return out


def test_the_set_is_a_bench_source_with_c_ref_as_c_star(car_set):
    resolved = resolve_sources(_config(car_set))
    assert [p.id for p in resolved.problems] == ["room.png#0", "room.png#1", "room.png#2"]
    p = resolved.problems[2]
    assert isinstance(p.problem, CarProblem) and p.problem.robot.steering == "reeds-shepp"
    assert p.group == "room" and p.c_ref_source == "car-rrt-star:samples=3000"
    meta = p.meta()
    assert len(meta["start"]) == 3 and meta["robot"]["turning_radius"] == 3.0


def test_every_planner_runs_every_problem_against_c_ref(bench_out, car_set):
    import csv

    with (car_set / "car-problems.csv").open() as fh:
        c_ref = [float(r["c_ref"]) for r in csv.DictReader(fh)]
    recs = _records(bench_out)
    assert len(recs) == 3 * len(PLANNERS)
    for r in recs:
        i = int(r["problem"].split("#")[1])
        assert r["c_star"] == c_ref[i]
        assert r["samples"] <= 300
        if r["cost"] is None:
            assert not r["success"]
            continue
        assert r["cost_ratio"] == pytest.approx(r["cost"] / c_ref[i], rel=1e-12)
        assert r["success"] == (r["cost"] <= (1 + EPSILON) * c_ref[i])
        assert r["trace"]["time_s"] is not None  # the anytime curves read it
    state = json.loads((bench_out / "bench.json").read_text())
    assert [p["c_star"] for p in state["problems"]] == c_ref
    assert all(p["path"] is None and len(p["goal"]) == 3 for p in state["problems"])
    report = (bench_out / "report.md").read_text()
    assert "c* is each problem's reference cost c_ref" in report
    assert "Oracle time" not in report
    assert (bench_out / "figures" / "anytime.png").is_file()


def test_ompl_logs_hold_se2_states(bench_out):
    logs = sorted((bench_out / "ompl").glob("*.log"))
    assert len(logs) == 3
    text = logs[2].read_text()
    assert "start (20.0, 32.0, 1.5707963267948966)" in text and "SE(2) states" in text
    assert "turning_radius REAL = 3.0" in text and "reverse INTEGER = 1" in text
    assert "reeds-shepp steering" in text and "c* = c_ref = " in text
    if HAVE_OMPL:
        from ompl.tools import readBenchmarkLog

        db = bench_out / "ompl.db"
        with contextlib.redirect_stdout(io.StringIO()):
            readBenchmarkLog(str(db), [str(p) for p in logs], False)
        assert db.is_file()


def test_a_car_bench_resumes_and_grows(car_set, tmp_path):
    out = tmp_path / "out"
    config = _config(car_set, planners=("car-rrt-star",))
    run_bench(config, out, progress=False)
    first = (out / "records.jsonl").read_text()
    assert len(first.splitlines()) == 3
    run_bench(config, out, progress=False)  # nothing left to run
    assert (out / "records.jsonl").read_text() == first
    run_bench(_config(car_set, planners=("car-rrt-star",), seeds=2), out, progress=False)
    again = (out / "records.jsonl").read_text()
    assert again.startswith(first) and len(again.splitlines()) == 6


def _bench(*args) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main(["bench", *args, "--no-progress"])
    return code, err.getvalue()


@pytest.fixture()
def point_set(tmp_path) -> Path:
    folder = tmp_path / "points"
    folder.mkdir()
    save_map(_map(), folder / "hall.png")
    (folder / "problems.csv").write_text("map,start_x,start_y,goal_x,goal_y\nhall.png,5,5,60,60\n")
    return folder


@pytest.mark.parametrize(
    "maps, planners, message",
    [
        ("{car}", "rrt-star,car-rrt-star",
         "--planners mixes point-robot planners (rrt-star) and car planners (car-rrt-star); "
         "a bench plans for one robot"),
        ("{car}", "rrt-star",
         "planners rrt-star plan for a point-robot, but {car} holds car problems"),
        ("{points}", "car-rrt-star",
         "planners car-rrt-star plan for a car, but {points} holds point-robot problems"),
        ("{car} {points}", "car-rrt-star",
         "--maps mixes car problems ({car}) and point-robot problems ({points})"),
    ],
)  # fmt: skip
def test_mixing_point_and_car_is_one_line_and_writes_nothing(
    car_set, point_set, tmp_path, maps, planners, message
):
    fill = {"car": car_set, "points": point_set}
    out = tmp_path / "out"
    code, err = _bench("--maps", *maps.format(**fill).split(), "--planners", planners,
                       "--out", str(out))  # fmt: skip
    assert code == 2 and err.count("\n") == 1 and message.format(**fill) in err, err
    assert not out.exists()


def test_the_mixing_check_asks_the_registry_not_the_name():
    with pytest.raises(ConfigError, match="mixes point-robot planners"):
        BenchConfig(sources=("x",), planners=("ompl-rrt-star", "ompl-car-bit-star"))

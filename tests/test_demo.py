"""`rpnn demo` end to end: the report compares RPNN-RRT* with RRT* and links its figures."""

from __future__ import annotations

import re

import pytest

from rpnn.cli import main
from rpnn.maps.families import CEMP_FAMILIES


@pytest.mark.slow
def test_demo_writes_report_with_both_planners(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "--out", str(out), "--runs", "1"]) == 0
    report = (out / "report.md").read_text()
    assert "RPNN-RRT*" in report and "RRT*" in report
    point, car = report.split("## A car-like robot")
    assert "`hybrid-a-star`" in car and "](car.png)" in car and (out / "car.png").is_file()
    rows = [line for line in point.splitlines() if line.startswith("| ") and "---" not in line]
    assert [r.split("|")[1].strip() for r in rows[1:]] == list(CEMP_FAMILIES)
    for family in CEMP_FAMILIES:
        assert (out / f"{family}.png").stat().st_size > 10_000
        assert f"]({family}.png)" in report
    # every success cell is a percentage
    assert all(re.fullmatch(r"\d+ %", r.split("|")[5].strip()) for r in rows[1:])
    assert str((out / "report.md").resolve()) in capsys.readouterr().out


def test_demo_bad_checkpoint_is_one_line(tmp_path, capsys):
    missing = tmp_path / "nope.safetensors"
    assert main(["demo", "--out", str(tmp_path / "d"), "--checkpoint", str(missing)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nope.safetensors" in err[0]


@pytest.mark.slow
def test_car_demo_compares_every_car_planner(tmp_path):
    from rpnn.evaluation.demo_car import CAR_PLANNERS, car_report_lines, run_car_demo
    from rpnn.geometry.footprint import pose_is_free_exact

    demo = run_car_demo(tmp_path, seed=7, runs=1, budget_s=0.3)
    assert set(CAR_PLANNERS) <= set(demo.results)
    occ, fp = demo.problem.map.occupancy, demo.problem.robot.footprint.kernel_params()
    for name, (run,) in demo.results.items():
        assert run.solved, name
        # every drawn pose of every path is free under the exact footprint test
        dense = demo.problem.robot.curve_poses(run.poses)
        assert all(pose_is_free_exact(occ, fp, *q) for q in dense), name
    assert demo.best_cost == min(r.cost for (r,) in demo.results.values())
    text = "\n".join(car_report_lines(demo))
    for name in demo.results:
        assert f"`{name}`" in text
    assert "](car.png)" in text and demo.figure.stat().st_size > 10_000


def test_car_demo_problem_is_deterministic():
    from rpnn.evaluation.demo_car import car_problem

    a, b = car_problem(3), car_problem(3)
    assert a.start == b.start and a.goal == b.goal
    assert (a.map.occupancy == b.map.occupancy).all() and a.robot.reverse


def test_car_demo_names_a_missing_extra(monkeypatch):
    import importlib.util

    from rpnn.evaluation import demo_car

    real = importlib.util.find_spec
    monkeypatch.setattr(
        demo_car.importlib.util, "find_spec", lambda name: None if name == "ompl" else real(name)
    )
    run, missing = demo_car.car_demo_planners()
    assert run == demo_car.CAR_PLANNERS
    assert missing == ("ompl-car-rrt-star (pip install 'rpnn[ompl]')",)

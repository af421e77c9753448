"""SE(2) problem sets (rpnn.evaluation.car_sets): the file round trip, generator
determinism (and the same candidates for both steerings), the path check, a tiny set made,
resumed and refused with other settings."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from rpnn.errors import ConfigError, MapFormatError
from rpnn.evaluation.car_sets import (
    CAR_PROBLEMS_CSV,
    COLUMNS,
    LOG_FILE,
    SET_FILE,
    CarSetConfig,
    CarSetRow,
    RefSource,
    check_path,
    draw_candidate,
    footprint_text,
    make_car_set,
    read_car_set,
    write_car_csv,
)
from rpnn.maps import GridMap
from rpnn.maps.io import load_map
from rpnn.maps.poses import CarProblem, CarRobot, Footprint

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference.footprint_slow import path_is_free_slow
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference.footprint_slow import path_is_free_slow

#: A cheap set: 64-cell maps, car-rrt-star alone with a small budget.
TINY = dict(side=64, families=("forest", "cave"), sources=(RefSource("car-rrt-star", 1500),))


def _row(**kw) -> CarSetRow:
    base = dict(
        map="maps/a.png", start=(3.25, 4.5, 0.1), goal=(40.0, 41.125, -math.pi),
        turning_radius=3.0, reverse=True, footprint="2.5,1.25,0.75", c_ref=61.0123456789,
        c_ref_source="car-rrt-star:samples=10", family="forest",
    )  # fmt: skip
    return CarSetRow(**{**base, **kw})


def test_rows_round_trip_exactly(tmp_path):
    rows = [_row(), _row(map="b.npy", reverse=False, footprint="disc:1.5,0.25", c_ref=1 / 3)]
    path = write_car_csv(tmp_path, rows)
    assert path.name == CAR_PROBLEMS_CSV
    assert path.read_text().splitlines()[0] == ",".join(COLUMNS)
    assert read_car_set(tmp_path) == rows  # floats written as repr: bit for bit
    assert read_car_set(path)[1].robot() == CarRobot(3.0, Footprint.disc(1.5, 0.25), False)


@pytest.mark.parametrize(
    "fp", [Footprint.rectangle(2.5, 1.25, 0.75), Footprint.rectangle(0.1, 3, -1 / 3),
           Footprint.disc(1.0), Footprint.disc(0.7, 0.2)],
)  # fmt: skip
def test_footprint_text_parses_back(fp):
    assert Footprint.parse(footprint_text(fp)) == fp


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda t: t.replace(",c_ref,", ",cref,"), "missing column(s) c_ref"),
        (lambda t: t.replace("0.1,", "north,", 1), "row 2"),
        (lambda t: t.replace(",1,", ",2,", 1), "reverse must be 0 or 1"),
        (lambda t: t.replace('"2.5,1.25,0.75"', "big"), "cannot read footprint"),
    ],
)
def test_a_malformed_file_is_one_error_naming_the_row(tmp_path, edit, message):
    path = write_car_csv(tmp_path, [_row()])
    path.write_text(edit(path.read_text()))
    with pytest.raises(MapFormatError) as err:
        read_car_set(tmp_path)
    assert message in str(err.value)


def test_candidates_are_deterministic_and_shared_by_both_steerings():
    dubins = CarSetConfig(seed=3, **TINY)
    rs = CarSetConfig(seed=3, steering="reeds-shepp", **TINY)
    for i in range(4):
        a, b, c = draw_candidate(dubins, i), draw_candidate(dubins, i), draw_candidate(rs, i)
        assert a.family == TINY["families"][i % 2]
        assert (a.reason, b.reason, c.reason) == (a.reason,) * 3
        if a.problem is not None:
            assert a.problem == b.problem
            assert (a.problem.map, a.problem.start, a.problem.goal) == (
                c.problem.map, c.problem.start, c.problem.goal)  # fmt: skip
            assert c.problem.robot.reverse and not a.problem.robot.reverse
    other = draw_candidate(CarSetConfig(seed=4, **TINY), 0)
    first = draw_candidate(dubins, 0)
    assert other.problem is None or first.problem is None or other.problem != first.problem


def test_default_robot_scales_with_the_side():
    small, big = CarSetConfig().robot(), CarSetConfig(side=256).robot()
    assert small.footprint == Footprint.rectangle(2.5, 1.25, 0.75) and small.turning_radius == 3.5
    assert big.footprint == Footprint.rectangle(5.0, 2.5, 1.5) and big.turning_radius == 7.0


def test_the_path_check_catches_collisions_wrong_costs_and_wrong_ends():
    occ = np.zeros((32, 32), dtype=bool)
    occ[10:22, 15:17] = True
    robot = CarRobot(2.0, Footprint.rectangle(2.0, 1.0, 0.5))
    problem = CarProblem(GridMap(occ), (5.0, 16.0, 0.0), (27.0, 16.0, 0.0), robot)
    straight = np.array([problem.start, problem.goal])
    assert "below the point-robot optimum" in check_path(problem, straight, 22.0)
    assert check_path(problem, straight, 22.0, path_is_free_slow, point_optimum=0.0) == (
        "the footprint collides along the path"
    )
    around = np.array([problem.start, (16.0, 26.0, 0.0), problem.goal])
    from rpnn.geometry.steering import steering_path

    length = sum(steering_path("dubins", a, b, 2.0).length for a, b in zip(around, around[1:]))
    assert check_path(problem, around, length, path_is_free_slow) is None
    assert check_path(problem, around, length) is None  # the compiled checker agrees
    assert "differs from the cost" in check_path(problem, around, length + 1e-6)
    assert "does not end at the goal" in check_path(problem, around[:2], length)


def test_a_tiny_set_is_made_resumed_and_read_back(tmp_path):
    config = CarSetConfig(seed=1, **TINY)
    folder = tmp_path / "set"
    stats = make_car_set(folder, config, 2, path_is_free=path_is_free_slow, progress=False)
    assert stats["kept"] == 2 and stats["candidates"] == stats["kept"] + stats["discarded"]
    manifest = json.loads((folder / SET_FILE).read_text())
    assert manifest["settings"]["side"] == 64 and manifest["statistics"] == stats
    assert manifest["robot"]["steering"] == "dubins"
    rows = read_car_set(folder)
    log = [json.loads(line) for line in (folder / LOG_FILE).read_text().splitlines()]
    kept = [r for r in log if r["status"] == "kept"]
    assert len(rows) == 2 and [r.map for r in rows] == [k["map"] for k in kept]
    for row, rec in zip(rows, kept):
        problem = row.problem(load_map(folder / row.map))
        assert problem == draw_candidate(config, rec["index"]).problem
        assert row.c_ref == rec["c_ref"] >= rec["point_optimum"]
        assert row.c_ref_source == "car-rrt-star:samples=1500"
        assert check_path(problem, rec["poses"], row.c_ref, path_is_free_slow) is None
    lines = (folder / LOG_FILE).read_text()
    stats = make_car_set(folder, config, 3, progress=False)  # resumed: one more kept
    assert stats["kept"] == 3 and (folder / LOG_FILE).read_text().startswith(lines)
    assert read_car_set(folder)[:2] == rows
    with pytest.raises(ConfigError, match="other settings \\(seed differ\\)"):
        make_car_set(folder, CarSetConfig(seed=2, **TINY), 3, progress=False)


def test_bad_settings_are_refused():
    with pytest.raises(ConfigError, match="does not plan for a car"):
        CarSetConfig(sources=(RefSource("rrt-star", 10),))
    with pytest.raises(ConfigError, match="unknown map families"):
        CarSetConfig(families=("moon",))
    with pytest.raises(ConfigError, match="steering"):
        CarSetConfig(steering="tank")


def test_draw_car_poses_is_the_candidate_rule():
    """The dataset's pose rule (planning.car_poses) is the sets': same stream, same draw."""
    from rpnn.maps.families import generate_map
    from rpnn.planning.car_poses import draw_car_poses

    config = CarSetConfig(seed=3, **TINY)
    for i in range(4):
        rng = np.random.default_rng(np.random.SeedSequence(config.seed, spawn_key=(i, 0)))
        family = config.families[i % 2]
        grid = generate_map(family, (64, 64), rng)
        problem, reason = draw_car_poses(
            grid, family, config.robot(), rng, clearance=config.margin(),
            straight=config.straight_run(), min_distance=config.min_separation * 64,
        )  # fmt: skip
        c = draw_candidate(config, i)
        assert (c.problem, c.reason) == (problem, reason)


@pytest.mark.parametrize("name", ["car-dubins-128", "car-rs-128"])
def test_candidates_still_draw_the_committed_sets(name):
    """The committed sets were drawn before the rule moved to planning.car_poses: each
    family's first kept problem (its map file, poses and robot) is drawn again exactly."""
    from pathlib import Path

    folder = Path(__file__).resolve().parents[1] / "benchmarks" / "problems" / name
    settings = json.loads((folder / SET_FILE).read_text())["settings"]
    settings.pop("sources")  # the reference runs do not touch the draw
    config = CarSetConfig(**{**settings, "families": tuple(settings["families"])})
    firsts = {}
    for row in read_car_set(folder):
        firsts.setdefault(row.family, row)
    assert set(firsts) == set(config.families)
    for row in firsts.values():
        index = int(Path(row.map).name.split("-")[0])  # maps/NNNN-family.png
        c = draw_candidate(config, index)
        assert c.reason is None and c.family == row.family
        assert c.problem == row.problem(load_map(folder / row.map))  # floats bit for bit


def test_drawn_poses_cover_a_non_square_map():
    from rpnn.planning.car_poses import draw_car_poses

    grid = GridMap(np.zeros((24, 96), dtype=bool))
    robot = CarRobot(2.0, Footprint.rectangle(2.0, 1.0, 0.5))
    xs = []
    for seed in range(6):
        problem, reason = draw_car_poses(
            grid, "city", robot, np.random.default_rng(seed), clearance=0.5, straight=2.0,
            min_distance=30.0,
        )  # fmt: skip
        assert reason is None
        for x, y, _ in (problem.start, problem.goal):
            assert 0 < x < 96 and 0 < y < 24
            xs.append(x)
        assert math.dist(problem.start[:2], problem.goal[:2]) >= 30.0
    assert max(xs) > 48  # x is drawn across the width, not the height

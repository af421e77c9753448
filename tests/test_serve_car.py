"""``rpnn serve`` for a car-like robot (issue #27, item 4): the plan endpoint on a car
problem against :func:`rpnn.plan`, the car path's poses under the exact and the plain
footprint checks, the tree, the planner list's spaces, the generated car poses, the
page's car example, and the 400 answers (with the library's words) to bad car input."""

from __future__ import annotations

import base64
import math
import re

import numpy as np
import pytest
from fastapi.testclient import TestClient

import rpnn
from reference.footprint_slow import path_is_free_slow
from rpnn.api import PlanSettings
from rpnn.geometry.footprint import pose_is_free_exact, poses_are_free_exact
from rpnn.maps import GridMap
from rpnn.maps.families.parking import bay_poses
from rpnn.maps.io.car_path import car_path_samples
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.planners import PLANNERS
from rpnn.planning.car import TREE_CHORDS
from rpnn.serve import STATIC, ServeConfig, asgi_app
from rpnn.serve import handlers as serve_handlers
from rpnn.serve.codec import decode_map, encode_map

SMALL = ServeConfig(max_side=128, max_samples=6000, max_body_bytes=512 * 1024)
CAR = {"kind": "car", "turning_radius": 3.0, "reverse": False,
       "footprint": {"kind": "rectangle", "length": 2.0, "width": 1.0, "offset": 0.5}}  # fmt: skip
ROBOT = CarRobot(3.0, Footprint.rectangle(2.0, 1.0, 0.5))


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(asgi_app(SMALL), raise_server_exceptions=False)


def wall_map(side: int = 48) -> GridMap:
    occ = np.zeros((side, side), dtype=bool)
    occ[: side * 3 // 4, side // 2] = True  # a wall, open at the bottom
    return GridMap(occ)


def car_body(gridmap=None, start=(8.0, 5.0, 0.0), goal=(40.0, 5.0, math.pi), robot=CAR) -> dict:
    gridmap = wall_map() if gridmap is None else gridmap
    return {"map": encode_map(gridmap), "start": list(start), "goal": list(goal), "robot": robot}


def error_of(response, status: int, kind: str) -> str:
    assert response.status_code == status, response.text
    body = response.json()
    assert body["error"] == kind, body
    assert "Traceback" not in response.text
    return body["detail"]


def test_every_planner_is_listed_with_its_space(client):
    planners = client.get("/api/planners").json()
    assert [p["name"] for p in planners] == list(PLANNERS)
    for p in planners:
        entry = PLANNERS[p["name"]]
        assert p["space"] == entry.space
        assert (p["neural"], p["needs_region"]) == (entry.needs_model, entry.needs_region)
    spaces = {p["name"]: p["space"] for p in planners}
    assert spaces["rrt-star"] == "r2" and spaces["car-rrt-star"] == "se2"


@pytest.mark.parametrize("reverse", [False, True])
def test_car_plan_is_rpnn_plan_and_its_poses_are_free(client, reverse):
    body = car_body(robot={**CAR, "reverse": reverse})
    request = {"problem": body, "planner": "car-rrt-star", "seed": 4, "max_samples": 1500}
    got = client.post("/api/plan", json=request).json()
    robot = CarRobot(3.0, ROBOT.footprint, reverse=reverse)
    problem = CarProblem(wall_map(), body["start"], body["goal"], robot)
    direct = rpnn.plan(
        problem, "car-rrt-star", seed=4,
        settings=PlanSettings(termination=rpnn.Termination(0.03, 1500), c_star=None),
    )  # fmt: skip
    assert direct.solved and got["cost"] == direct.cost and got["samples"] == direct.samples
    assert got["poses"] == direct.poses.tolist() and got["path"] == direct.path_xy.tolist()
    assert got["c_star"] is None and got["cost_ratio"] is None and got["time_s"] > 0
    assert got["robot"] == robot.describe()

    # The drawn poses lie on the path's curves, end at both poses, and are free under the
    # compiled exact test and the plain reference.
    car = got["car_path"]
    poses = np.array(car["poses"])
    assert poses.shape[1] == 3 and len(poses) == len(car["direction"]) == len(car["s"])
    np.testing.assert_allclose(poses[0], problem.start, atol=1e-9)
    np.testing.assert_allclose(poses[-1, :2], problem.goal[:2], atol=1e-6)
    assert car["length"] == pytest.approx(direct.cost)
    assert np.all(np.diff(car["s"]) <= car["spacing"] + 1e-9) and car["spacing"] >= 0.5
    fp = robot.footprint.kernel_params()
    occ = problem.map.occupancy
    assert poses_are_free_exact(occ, fp, poses) and path_is_free_slow(occ, fp, poses)
    assert set(car["direction"]) <= {1, -1} and (reverse or set(car["direction"]) == {1})
    dense = car_path_samples(got["poses"], robot, robot.check_step)  # the planners' step
    assert poses_are_free_exact(occ, fp, np.column_stack([dense.x, dense.y, dense.theta]))

    # The tree: each edge's curve as chords, joining the vertices.
    assert got["tree_chords"] == TREE_CHORDS
    tree = np.array(got["tree"])
    assert tree.shape == ((got["vertices"] - 1) * TREE_CHORDS, 2, 2)
    edges = tree.reshape(-1, TREE_CHORDS, 2, 2)
    np.testing.assert_allclose(edges[:, 1:, 0], edges[:, :-1, 1], atol=2e-3)  # chords join
    assert np.isclose(edges[:, 0, 0], problem.start[:2], atol=1e-3).all(axis=1).any()  # the root


def test_a_large_car_tree_is_sent_as_fewer_chords(client, monkeypatch):
    request = {"problem": car_body(), "planner": "car-rrt-star", "seed": 1, "max_samples": 600}
    full = client.post("/api/plan", json=request).json()
    edges = full["vertices"] - 1
    whole = np.array(full["tree"]).reshape(edges, TREE_CHORDS, 2, 2)
    for limit, chords in ((edges * 3, 3), (edges * 2, 2), (edges, 1), (1, 1)):
        monkeypatch.setattr(serve_handlers, "_TREE_SEGMENTS", limit)
        got = client.post("/api/plan", json=request).json()
        assert got["tree_chords"] == chords and got["cost"] == full["cost"]
        tree = np.array(got["tree"]).reshape(edges, chords, 2, 2)
        np.testing.assert_array_equal(tree[:, 0, 0], whole[:, 0, 0])  # parent ...
        np.testing.assert_array_equal(tree[:, -1, 1], whole[:, -1, 1])  # ... to child
        np.testing.assert_array_equal(tree[:, :, 0], whole[:, :: TREE_CHORDS // chords, 0])


def test_footprint_forms_and_the_default_car(client):
    base = {"planner": "car-rrt-star", "seed": 2, "max_samples": 400, "tree": False}
    runs = []
    for fp in (CAR["footprint"], "2,1,0.5", ROBOT.footprint.describe()):
        body = car_body(robot={**CAR, "footprint": fp})
        runs.append(client.post("/api/plan", json={**base, "problem": body}).json())
    assert runs[0]["cost"] == runs[1]["cost"] == runs[2]["cost"] and runs[0]["tree"] is None
    disc = {"kind": "disc", "radius": 0.75, "offset": 0.25}
    for fp in (disc, "disc:0.75,0.25", {"kind": "disc", "length": 1.5, "offset": 0.25}):
        body = car_body(robot={**CAR, "footprint": fp})
        got = client.post("/api/plan", json={**base, "problem": body}).json()
        assert got["robot"]["footprint"] == Footprint.disc(0.75, 0.25).describe()
    body = car_body(robot={"kind": "car", "turning_radius": 3.0})  # the library's own car
    got = client.post("/api/plan", json={**base, "problem": body}).json()
    assert got["robot"] == CarRobot(3.0).describe()


def test_point_answers_keep_their_form(client):
    occ = wall_map().occupancy
    problem = {"map": encode_map(GridMap(occ)), "start": [8.5, 5.5], "goal": [40.5, 5.5]}
    old = client.post("/api/plan", json={"problem": problem, "max_samples": 300}).json()
    new = client.post(
        "/api/plan", json={"problem": {**problem, "robot": {"kind": "point"}}, "max_samples": 300}
    ).json()
    clock = {k: old[k] for k in ("time_s", "first_solution_time_s")}
    assert old == {**new, **clock}
    assert old["robot"] == {"kind": "point"} and old["car_path"] is None
    assert old["tree_chords"] == 1 and len(old["tree"]) == old["vertices"] - 1
    assert "poses" not in old and old["c_star"] > 0


def test_bad_car_input_is_a_400_with_the_librarys_words(client):
    good = {"problem": car_body(), "planner": "car-rrt-star", "max_samples": 100}

    def post(problem=None, path="/api/plan", **changes):
        body = {**good, "problem": {**good["problem"], **(problem or {})}, **changes}
        if path != "/api/plan":
            body = body["problem"] if path == "/api/problem.png" else {"problem": body["problem"]}
        return client.post(path, json=body)

    in_wall = post({"start": [24.0, 10.0, math.pi / 2]})
    assert "overlaps an obstacle" in error_of(in_wall, 400, "InvalidProblemError")
    for radius in (0, -2.0):
        bad = post({"robot": {**CAR, "turning_radius": radius}})
        assert "turning radius must be > 0" in error_of(bad, 400, "ConfigError")
    assert "needs a turning_radius" in error_of(
        post({"robot": {"kind": "car"}}), 400, "ConfigError"
    )
    for fp in ("3;1", {"kind": "rectangle", "length": -1.0, "width": 1.0}):
        error_of(post({"robot": {**CAR, "footprint": fp}}), 400, "ConfigError")
    error_of(post({"robot": {**CAR, "footprint": {"kind": "disc"}}}), 400, "ConfigError")
    error_of(post({"robot": {**CAR, "turning_radius": 500.0}}), 400, "ConfigError")

    occ = np.array(wall_map().occupancy)
    occ[:, 24] = True  # the wall closes the map
    closed = post({"map": encode_map(GridMap(occ))})
    assert "not connected" in error_of(closed, 400, "UnreachableGoalError")

    assert "plans for a point robot" in error_of(post(planner="rrt-star"), 400, "ConfigError")
    point = {"map": good["problem"]["map"], "start": [8.5, 5.5], "goal": [40.5, 5.5]}
    detail = error_of(client.post("/api/plan", json={**good, "problem": point}), 400, "ConfigError")
    assert "plans for a car" in detail
    detail = error_of(post({"start": [8.0, 5.0]}), 400, "InvalidProblemError")
    assert "pose (x, y, theta)" in detail
    detail = error_of(
        client.post("/api/plan", json={"problem": {**point, "goal": [40.5, 5.5, 0.0]}}),
        400,
        "InvalidProblemError",
    )
    assert "kind 'car'" in detail
    point_with_radius = {**point, "robot": {"kind": "point", "turning_radius": 3.0}}
    error_of(client.post("/api/plan", json={"problem": point_with_radius}), 400, "ConfigError")
    assert "region 'none'" in error_of(post(region="optimal"), 400, "ConfigError")
    for path in ("/api/oracle", "/api/problem.png"):
        assert "for a point robot" in error_of(post(path=path), 400, "ConfigError")
    predict = {"problem": good["problem"], "planner": "rpnn-rrt-star"}
    error_of(client.post("/api/predict", json=predict), 400, "ConfigError")
    error_of(post({"robot": {**CAR, "kind": "bus"}}), 422, "ValidationError")
    error_of(post({"start": [8.0, 5.0, "north"]}), 422, "ValidationError")


def test_generate_with_a_car_gives_poses_where_it_fits(client):
    for family, seed in (("parking", 3), ("rooms", 1)):
        request = {"family": family, "height": 96, "width": 96, "seed": seed, "robot": CAR}
        got = client.post("/api/maps/generate", json=request).json()
        assert got == client.post("/api/maps/generate", json=request).json()  # deterministic
        gridmap = decode_map(**got["map"], max_side=128)
        point = client.post("/api/maps/generate", json={**request, "robot": None}).json()
        assert got["map"] == point["map"]  # the same map as for a point
        assert len(got["start"]) == len(got["goal"]) == 3 and got["robot"] == ROBOT.describe()
        problem = CarProblem(gridmap, got["start"], got["goal"], ROBOT)  # both poses free
        for pose in (problem.start, problem.goal):
            assert pose_is_free_exact(gridmap.occupancy, ROBOT.footprint.kernel_params(), *pose)
        if family == "parking":  # the goal is a bay
            bays = bay_poses(gridmap.occupancy, ROBOT.footprint.length)
            assert np.isclose(bays, problem.goal).all(axis=1).any()
    huge = {"family": "maze", "height": 64, "width": 64, "robot": {**CAR, "footprint": "9,9"}}
    detail = error_of(client.post("/api/maps/generate", json=huge), 400, "InvalidProblemError")
    assert "smaller footprint" in detail


def test_the_car_example_is_solved_by_both_planners():
    """The page's "Car example" (app.js's CAR_EXAMPLE, run with seed 0 and its budget):
    both planners find a path whose poses are free."""
    script = (STATIC / "app.js").read_text()
    found = re.search(
        r'const CAR_EXAMPLE = \{ family: "(\w+)", width: (\d+), height: (\d+), seed: (\d+), '
        r"budget: (\d+),\s*"
        r'robot: \{ kind: "car", turning_radius: ([\d.]+), reverse: (true|false),\s*'
        r'footprint: \{ kind: "rectangle", length: ([\d.]+), width: ([\d.]+), '
        r"offset: ([\d.]+) \} \},"
        r'\s*planners: \["([\w-]+)", "([\w-]+)"\] \};',
        script,
    )
    assert found, "app.js's CAR_EXAMPLE is not in the form this test reads"
    family, width, height, seed, budget, radius, reverse, length, fw, offset, a, b = found.groups()
    assert family == "parking" and {PLANNERS[a].space, PLANNERS[b].space} == {"se2"}
    robot = {"kind": "car", "turning_radius": float(radius), "reverse": reverse == "true",
             "footprint": {"kind": "rectangle", "length": float(length), "width": float(fw),
                           "offset": float(offset)}}  # fmt: skip
    request = serve_handlers.GenerateIn(
        family=family, width=int(width), height=int(height), seed=int(seed), robot=robot
    )
    config = ServeConfig()
    got = serve_handlers.generate(request, config)
    car = CarRobot(float(radius), Footprint.rectangle(float(length), float(fw), float(offset)),
                   reverse=reverse == "true")  # fmt: skip
    problem = CarProblem(decode_map(**got["map"], max_side=256), got["start"], got["goal"], car)
    fp = car.footprint.kernel_params()
    for name in (a, b):
        res = rpnn.plan(problem, name, seed=0, max_samples=int(budget))
        assert res.solved, name
        poses = car_path_samples(res.poses, car, car.check_step)
        dense = np.column_stack([poses.x, poses.y, poses.theta])
        assert poses_are_free_exact(problem.map.occupancy, fp, dense), name


def test_the_api_page_and_schema_document_the_car(client):
    schemas = client.get("/openapi.json").json()["components"]["schemas"]
    assert {"RobotIn", "FootprintIn"} <= set(schemas)
    assert set(schemas["RobotIn"]["properties"]) == {
        "kind",
        "turning_radius",
        "reverse",
        "footprint",
    }
    assert (
        "robot" in schemas["ProblemIn"]["properties"]
        and "robot" in schemas["GenerateIn"]["properties"]
    )
    page = client.get("/api").text
    for word in ('"kind": "car"', "car_path", "tree_chords", "space", "theta"):
        assert word in page, word


def test_a_learned_car_planner_shows_its_region(client):
    """``car-rpnn-rrt-star`` on the page: /api/predict gives the car model's heat map (the
    same as the library's), /api/plan the region it sampled from with the car's path."""
    from rpnn.guided import NeuralPlanner

    body = car_body(robot={**CAR, "reverse": True})
    got = client.post("/api/predict", json={"problem": body, "planner": "car-rpnn-rrt-star"})
    assert got.status_code == 200, got.text
    heat = got.json()
    assert heat["model"] == "rpnn-car" and heat["inference_time_s"] > 0
    problem = CarProblem(wall_map(), body["start"], body["goal"],
                         CarRobot(3.0, ROBOT.footprint, reverse=True))  # fmt: skip
    prob, _ = NeuralPlanner("car-rpnn-rrt-star").predict_probabilities(problem)
    sent = np.frombuffer(base64.b64decode(heat["probabilities"]["bytes"]), np.uint8)
    np.testing.assert_allclose(sent.reshape(prob.shape) / 255, prob, atol=1 / 255 + 1e-6)
    request = {"problem": body, "planner": "car-rpnn-rrt-star", "seed": 1, "max_samples": 3000,
               "guidance": "sync"}  # fmt: skip
    res = client.post("/api/plan", json=request).json()
    assert res["cost"] is not None and res["car_path"]["poses"] and res["guidance"] == "sync"
    r = res["region"]
    bits = np.unpackbits(np.frombuffer(base64.b64decode(r["bits"]), np.uint8))
    assert (r["height"], r["width"]) == (48, 48) and bits[: 48 * 48].any()
    assert "predicts regions for a car" in error_of(
        client.post("/api/predict", json={"problem": {**body, "start": [8.5, 5.5],
                    "goal": [40.5, 5.5], "robot": None}, "planner": "car-rpnn-rrt-star"}),
        400, "ConfigError",
    )  # fmt: skip

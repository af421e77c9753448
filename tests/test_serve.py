"""``rpnn serve``'s JSON API through the framework's test client: every endpoint against
the library call it wraps, the 4xx answers to bad input, the body limit, no traceback on
a failure, and no file outside the package's static files."""

from __future__ import annotations

import asyncio
import base64
import io
import re
import time

import numpy as np
import pytest
from fastapi.testclient import TestClient
from PIL import Image

import rpnn
from rpnn.api import PlanSettings
from rpnn.cli import main
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.families import FAMILIES, generate_map, sample_problem
from rpnn.maps.io import (
    MovingAIScenario,
    save_map_png,
    save_movingai_map,
    save_movingai_scen,
)
from rpnn.oracle import default_region_radius, region_mask, shortest_path
from rpnn.planners import PLANNERS, make_planner
from rpnn.serve import STATIC, ServeConfig, asgi_app
from rpnn.serve import handlers as serve_handlers
from rpnn.serve.codec import decode_map, encode_map
from rpnn.serve.limits import BodyLimit

SMALL = ServeConfig(max_side=128, max_samples=3000, max_body_bytes=256 * 1024)


def wall_problem(side: int = 64) -> PlanningProblem:
    """A wall with a gap at the bottom: the optimal path bends round its end."""
    occ = np.zeros((side, side), dtype=bool)
    occ[: side - 8, side // 2] = True
    return PlanningProblem(GridMap(occ), (10.5, 5.5), (side - 10.5, 5.5))


def problem_json(problem: PlanningProblem) -> dict:
    return {
        "map": encode_map(problem.map),
        "start": list(problem.start_xy),
        "goal": list(problem.goal_xy),
    }


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(asgi_app(SMALL), raise_server_exceptions=False)


def error_of(response, status: int, kind: str) -> str:
    assert response.status_code == status, response.text
    body = response.json()
    assert body["error"] == kind, body
    assert "Traceback" not in response.text
    return body["detail"]


# ------------------------------------------------------------------ registries, page


def test_registries_are_listed_from_the_library(client):
    planners = client.get("/api/planners").json()
    assert [p["name"] for p in planners] == list(PLANNERS)
    assert {p["name"]: p["space"] for p in planners}["rrt-star"] == "r2"
    assert {p["name"]: p["neural"] for p in planners}["rpnn-rrt-star"] is True
    assert client.get("/api/families").json() == list(FAMILIES)
    assert client.get("/api/limits").json()["max_side"] == 128


def test_page_static_files_and_openapi(client):
    page = client.get("/")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert "/static/app.js" in page.text
    script = client.get("/static/app.js")
    assert script.status_code == 200 and script.text == (STATIC / "app.js").read_text()
    paths = client.get("/openapi.json").json()["paths"]
    for path in (
        "/api/plan",
        "/api/predict",
        "/api/oracle",
        "/api/planners",
        "/api/families",
        "/api/maps/generate",
        "/api/maps/upload",
    ):
        assert path in paths
    api = client.get("/api")  # the offline API page: no CDN script
    assert api.status_code == 200 and "/openapi.json" in api.text and "https://" not in api.text
    assert client.get("/docs").status_code == 404


@pytest.mark.parametrize(
    "path",
    [
        "/static/../config.py",
        "/static/%2e%2e/config.py",
        "/static/..%2fconfig.py",
        "/static/%2e%2e%2f%2e%2e%2fapi.py",
        "/static/..%5c..%5capi.py",
        "/static//etc/passwd",
        "/static/%2fetc%2fpasswd",
        "/../../../etc/passwd",
        "/static/....//....//etc/passwd",
        "/static/%252e%252e/config.py",
    ],
)
def test_no_file_outside_the_static_folder(client, path):
    response = client.get(path)
    assert response.status_code == 404, (path, response.status_code)
    assert "root:" not in response.text and "ServeConfig" not in response.text


# ------------------------------------------------------------------- maps and problems


def test_generate_is_the_family_and_sampler_of_the_library(client):
    family = list(FAMILIES)[-1]
    body = client.post(
        "/api/maps/generate", json={"family": family, "height": 64, "width": 96, "seed": 5}
    ).json()
    rng = np.random.default_rng(5)
    gridmap = generate_map(family, (64, 96), rng)
    problem = sample_problem(gridmap, rng)
    assert decode_map(**body["map"], max_side=128) == gridmap
    assert (tuple(body["start"]), tuple(body["goal"])) == (problem.start_xy, problem.goal_xy)


def test_map_codec_round_trips():
    rng = np.random.default_rng(0)
    for shape in ((2, 2), (3, 7), (64, 65)):
        gridmap = GridMap(rng.random(shape) < 0.3)
        assert decode_map(**encode_map(gridmap), max_side=128) == gridmap


def test_oracle_is_the_exact_shortest_path(client):
    problem = wall_problem()
    body = client.post("/api/oracle", json={"problem": problem_json(problem)}).json()
    exact = shortest_path(problem)
    assert body["cost"] == exact.cost and body["path"] == exact.path_xy.tolist()


def test_plan_is_rpnn_plan(client):
    problem = wall_problem()
    request = {
        "problem": problem_json(problem),
        "planner": "rrt-star",
        "seed": 3,
        "max_samples": 2000,
        "epsilon": 0.05,
    }
    body = client.post("/api/plan", json=request).json()
    direct = rpnn.plan(problem, "rrt-star", seed=3, max_samples=2000, epsilon=0.05)
    c_star = shortest_path(problem).cost
    assert body["cost"] == direct.cost and body["samples"] == direct.samples
    assert body["path"] == direct.path_xy.tolist() and body["success"] == direct.success
    assert body["c_star"] == c_star and body["cost_ratio"] == direct.cost / c_star
    assert body["epsilon"] == 0.05 and body["target_cost"] == pytest.approx(1.05 * c_star)
    assert len(body["tree"]) == body["vertices"] - 1 and body["region"] is None
    assert body["path"][0] == list(problem.start_xy) and body["path"][-1] == list(problem.goal_xy)


def test_plan_with_a_neural_planner_reports_its_region_and_times(client):
    problem = wall_problem()
    request = {
        "problem": problem_json(problem),
        "planner": "rpnn-rrt-star",
        "max_samples": 2000,
        "c_star": shortest_path(problem).cost,
        "tree": False,
    }
    body = client.post("/api/plan", json=request).json()
    assert body["success"] and body["tree"] is None
    assert body["guidance"] == "async"  # auto: the planner's own mode, as in rpnn.plan
    assert body["total_time_s"] == body["time_s"] and body["inference_time_s"] > 0
    waited = client.post("/api/plan", json={**request, "guidance": "sync"}).json()
    assert waited["guidance"] == "sync"
    assert waited["total_time_s"] == pytest.approx(waited["inference_time_s"] + waited["time_s"])
    region = decode_map(**body["region"], max_side=128).occupancy  # a mask travels as a map
    assert (
        region.shape == (64, 64)
        and region.sum() == body["region_cells"] + (region & problem.map.occupancy).sum()
    )


def test_predict_is_the_models_probabilities(client):
    problem = wall_problem()
    body = client.post("/api/predict", json={"problem": problem_json(problem)}).json()
    prob, _ = make_planner("rpnn-rrt-star").predict_probabilities(problem)
    got = np.frombuffer(base64.b64decode(body["probabilities"]["bytes"]), dtype=np.uint8)
    assert body["model"] == "rpnn" and got.shape == (64 * 64,)
    np.testing.assert_array_equal(got.reshape(64, 64), np.rint(prob * 255).astype(np.uint8))


def png_bytes(rgb_or_mask) -> bytes:
    out = io.BytesIO()
    Image.fromarray(rgb_or_mask).save(out, format="PNG")
    return out.getvalue()


def test_upload_png_map_problem_png_and_movingai(client, tmp_path):
    problem = wall_problem()
    save_map_png(problem.map, tmp_path / "m.png")
    files = {"map": ("walls.png", (tmp_path / "m.png").read_bytes(), "image/png")}
    body = client.post("/api/maps/upload", files=files).json()
    assert decode_map(**body["map"], max_side=128) == problem.map and body["start"] is None

    # The downloaded problem PNG reads back as the same problem.
    png = client.post("/api/problem.png", json=problem_json(problem))
    assert png.headers["content-type"] == "image/png"
    body = client.post("/api/maps/upload", files={"map": ("p.png", png.content)}).json()
    assert (tuple(body["start"]), tuple(body["goal"])) == (problem.start_xy, problem.goal_xy)

    save_movingai_map(problem.map, tmp_path / "m.map")
    scen = MovingAIScenario(0, "m.map", 64, 64, problem.start_xy, problem.goal_xy, 0.0)
    save_movingai_scen([scen, scen], tmp_path / "m.scen")
    files = {
        "map": ("m.map", (tmp_path / "m.map").read_bytes()),
        "scen": ("m.scen", (tmp_path / "m.scen").read_bytes()),
    }
    body = client.post("/api/maps/upload", files=files, data={"index": "1"}).json()
    assert decode_map(**body["map"], max_side=128) == problem.map
    assert tuple(body["start"]) == problem.start_xy
    detail = error_of(
        client.post("/api/maps/upload", files=files, data={"index": "2"}), 400, "ConfigError"
    )
    assert "m.scen holds 2 scenarios" in detail and "/tmp" not in detail


# -------------------------------------------------------------------- bad input: 4xx


def test_bad_input_is_a_4xx_with_the_librarys_message(client):
    problem = wall_problem()
    good = {"problem": problem_json(problem), "max_samples": 100}
    detail = error_of(
        client.post("/api/plan", json={**good, "planner": "nope"}), 400, "ConfigError"
    )
    assert "valid: rrt-star" in detail
    in_wall = {**good["problem"], "start": [32.5, 10.5]}
    detail = error_of(
        client.post("/api/plan", json={**good, "problem": in_wall}), 400, "InvalidProblemError"
    )
    assert "move it into free space" in detail
    occ = np.array(problem.map.occupancy)
    occ[:, 32] = True  # the wall now closes the map
    closed = problem_json(PlanningProblem(GridMap(occ), problem.start_xy, problem.goal_xy))
    error_of(client.post("/api/oracle", json={"problem": closed}), 400, "UnreachableGoalError")
    error_of(
        client.post("/api/plan", json={**good, "problem": closed}), 400, "UnreachableGoalError"
    )
    detail = error_of(
        client.post("/api/plan", json={**good, "max_samples": 10**6}), 400, "ConfigError"
    )
    assert "--max-samples" in detail
    predict = {"problem": good["problem"], "planner": "rrt-star"}
    detail = error_of(client.post("/api/predict", json=predict), 400, "ConfigError")
    assert "predicts no region" in detail
    big = {"family": "maze", "height": 256, "width": 64}
    assert "--max-side" in error_of(client.post("/api/maps/generate", json=big), 400, "ConfigError")
    error_of(client.post("/api/maps/generate", json={"family": "nope"}), 400, "ConfigError")


def test_malformed_maps_and_bodies(client):
    problem = problem_json(wall_problem())
    bad_bits = {**problem, "map": {**problem["map"], "bits": "not base64!"}}
    error_of(client.post("/api/oracle", json={"problem": bad_bits}), 400, "MapFormatError")
    short = {**problem, "map": {**problem["map"], "bits": problem["map"]["bits"][:-8]}}
    assert "needs 512" in error_of(
        client.post("/api/oracle", json={"problem": short}), 400, "MapFormatError"
    )
    error_of(client.post("/api/oracle", content=b'{"problem": {"map"'), 422, "ValidationError")
    error_of(
        client.post("/api/oracle", json={"problem": problem, "extra": 1}), 422, "ValidationError"
    )
    nan = b'{"problem": {"map": {"height": 2, "width": 2, "bits": "AA=="}, "start": [NaN, 1],'
    error_of(client.post("/api/oracle", content=nan + b' "goal": [1, 1]}}'), 422, "ValidationError")


def test_bad_uploads(client):
    error_of(client.post("/api/maps/upload", files={"map": ("a.txt", b"x")}), 400, "MapFormatError")
    detail = error_of(
        client.post("/api/maps/upload", files={"map": ("../../a.png", b"\x89PNGxx")}),
        400,
        "MapFormatError",
    )
    assert "image a.png" in detail and "/tmp" not in detail and ".." not in detail
    tall = png_bytes(np.zeros((200, 4), dtype=bool))
    assert "--max-side" in error_of(
        client.post("/api/maps/upload", files={"map": ("t.png", tall)}), 400, "ConfigError"
    )
    error_of(
        client.post("/api/maps/upload", files={"map": ("m.map", b"type octile\nheight")}),
        400,
        "MapFormatError",
    )
    error_of(client.post("/api/maps/upload", data={"index": "0"}), 422, "ValidationError")


def test_body_limit_refuses_large_and_streamed_bodies(client):
    detail = error_of(
        client.post("/api/oracle", content=b"x" * (SMALL.max_body_bytes + 1)), 413, "TooLarge"
    )
    assert "--max-body-bytes" in detail
    sent = []

    async def app(scope, receive, send):  # never reached
        raise AssertionError

    async def chunks():
        yield {"type": "http.request", "body": b"x" * 60, "more_body": True}
        yield {"type": "http.request", "body": b"x" * 60, "more_body": True}
        raise AssertionError("read past the limit")

    stream = chunks()

    async def send(message):
        sent.append(message)

    asyncio.run(BodyLimit(app, 100)({"type": "http", "headers": []}, stream.__anext__, send))
    assert sent[0]["status"] == 413


# ----------------------------------------------------------------- failures, timeouts


def test_a_failure_is_a_500_without_traceback(client, monkeypatch):
    def broken(body, config):
        raise RuntimeError("secret detail at /srv/rpnn")

    monkeypatch.setattr(serve_handlers, "oracle", broken)
    response = client.post("/api/oracle", json={"problem": problem_json(wall_problem())})
    assert error_of(response, 500, "InternalError") and "secret" not in response.text


def test_a_slow_request_is_answered_503(monkeypatch):
    def slow(body, config):
        time.sleep(1.0)

    monkeypatch.setattr(serve_handlers, "oracle", slow)
    quick = TestClient(asgi_app(ServeConfig(request_timeout_s=0.05)))
    response = quick.post("/api/oracle", json={"problem": problem_json(wall_problem())})
    assert "longer than 0.05 s" in error_of(response, 503, "Timeout")


def test_config_and_command_line(capsys):
    with pytest.raises(rpnn.RpnnError, match="--max-side"):
        ServeConfig(max_side=8)
    with pytest.raises(rpnn.RpnnError, match="--port"):
        ServeConfig(port=70000)
    assert main(["serve", "--port", "-1"]) == 2
    assert "--port must be in 0..65535" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["serve", "--help"])
    out = capsys.readouterr().out
    assert "--max-samples" in out and "/api" in out and "/docs" not in out


def test_the_ready_line_points_at_the_api_page(monkeypatch, capsys):
    import rpnn.serve.server

    def fake_server(config, on_ready):
        on_ready("http://127.0.0.1:8123/")

    monkeypatch.setattr(rpnn.serve.server, "run_server", fake_server)
    assert main(["serve", "--port", "8123"]) == 0
    line = capsys.readouterr().out
    assert "open http://127.0.0.1:8123/ (API docs: http://127.0.0.1:8123/api)" in line


def test_the_first_view_example_shows_what_guidance_does():
    """The page opens on app.js's EXAMPLE run with its default settings (index.html): RRT*
    ends above 1.03 c*, RPNN-RRT* meets it in fewer samples (the browser test checks the
    page; this, the example itself, without a browser)."""
    script = (STATIC / "app.js").read_text()
    found = re.search(
        r'const EXAMPLE = \{ family: "(\w+)", width: (\d+), height: (\d+), seed: (\d+),\s*'
        r'planners: \["([\w-]+)", "([\w-]+)"\] \};',
        script,
    )
    assert found, "app.js's EXAMPLE is not in the form this test reads"
    family, width, height, seed, a, b = found.groups()
    assert (a, b) == ("rrt-star", "rpnn-rrt-star") and family in FAMILIES
    page = (STATIC / "index.html").read_text()
    for field, value in (("seed", "0"), ("budget", "5000"), ("epsilon", "0.03")):
        assert re.search(rf'id="{field}" [^>]*value="{re.escape(value)}"', page), field
    rng = np.random.default_rng(int(seed))
    problem = sample_problem(generate_map(family, (int(height), int(width)), rng), rng)
    c_star = shortest_path(problem).cost
    rrt, ours = (
        rpnn.plan(problem, n, seed=0, max_samples=5000, settings=PlanSettings(c_star=c_star))
        for n in (a, b)
    )
    assert rrt.solved and not rrt.success, "RRT* should end above 1.03 c* on the example"
    assert ours.success and ours.samples < rrt.samples / 2


def test_region_planners_take_the_optimal_region(client):
    problem = wall_problem()
    planners = {p["name"]: p["needs_region"] for p in client.get("/api/planners").json()}
    assert planners["region-rrt-star"] and not planners["rrt-star"]
    assert not planners["rpnn-rrt-star"]
    request = {"problem": problem_json(problem), "planner": "region-rrt-star", "max_samples": 500}
    assert "needs a region" in error_of(client.post("/api/plan", json=request), 400, "ConfigError")
    body = client.post("/api/plan", json={**request, "region": "optimal"}).json()
    exact = shortest_path(problem)
    truth = region_mask(problem.map.occupancy, exact.path_xy, default_region_radius((64, 64)))
    direct = rpnn.plan(
        problem,
        "region-rrt-star",
        max_samples=500,
        settings=PlanSettings(planner={"region": truth}),
    )
    assert body["cost"] == direct.cost and body["samples"] == direct.samples
    assert decode_map(**body["region"], max_side=128).occupancy.tolist() == truth.tolist()

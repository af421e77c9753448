"""The planning page in a real browser: Playwright drives Debian's ``chromium`` headless
against ``rpnn serve`` on 127.0.0.1 (Playwright's own browser downloads are not used).

The first view is the page's example problem with both planners run, checked against the
library and photographed (the screenshot is also written to ``$RPNN_SERVE_SCREENSHOT``
when set: README's image). Then generate a map, place a start and a goal by clicking, run
two planners, check the panel's numbers against the library's result and the path's pixels
on the canvas, then put the start in an obstacle and read the error on the page. Last, a
car: choose it, place its poses by press-and-drag, run two car planners and check both
paths and footprints drawn and reported; then the one-click car example (its screenshot
is written to ``$RPNN_SERVE_CAR_SCREENSHOT`` when set: ``docs/images/serve-car.png``).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest

import rpnn
from rpnn.api import PlanSettings
from rpnn.guided import Guidance
from rpnn.maps import GridMap
from rpnn.maps.families import FAMILIES, generate_map, sample_problem
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.oracle import shortest_path
from rpnn.serve import ServeConfig, background_server

sync_api = pytest.importorskip("playwright.sync_api", reason="the playwright package is missing")

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
PATH_RGB = (230, 0, 126)  # COLORS.path of app.js
SIDE, MAP_SEED, RUN_SEED, BUDGET = 64, 1, 2, 3000
# The page's run settings as it opens (index.html): the example runs with them.
DEFAULT_SEED, DEFAULT_BUDGET, DEFAULT_EPSILON = 0, 5000, 0.03
FIRST_VIEW_S = 120  # a cold start: numba's cached kernels and the model load once
JS_ERRORS: list[str] = []  # uncaught errors of the page's script


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """A browser (one profile) and the URL of a running server."""
    if not Path(CHROMIUM).exists():
        pytest.skip(
            "Debian's chromium is not installed (make test installs it with apt-get when it "
            "runs as root or with sudo)"
        )
    profile = tmp_path_factory.mktemp("chromium-profile")  # empty: no state between runs
    with sync_api.sync_playwright() as pw, background_server(ServeConfig(port=0)) as url:
        context = pw.chromium.launch_persistent_context(
            str(profile),
            executable_path=CHROMIUM,
            headless=True,
            args=FLAGS,
            viewport={"width": 1280, "height": 800},
        )
        yield context, url
        context.close()


def replay(result: dict, budget: int) -> Guidance | None:
    """The guidance that replays a page run: an asynchronous one from its logged arrival
    (never, when the run ended first), so that the same seed gives the same run."""
    if result.get("guidance") != "async":
        return None
    arrived = result["region_arrival_samples"]  # None: it never arrived
    return Guidance(mode="async", arrival_samples=budget if arrived is None else arrived)


def open_page(site):
    context, url = site
    page = context.new_page()
    page.on("pageerror", lambda err: JS_ERRORS.append(str(err)))
    page.goto(url)
    page.wait_for_function("document.querySelectorAll('#family option').length > 0")
    return page


@pytest.fixture(scope="module")
def page(site):
    """A page the tests below drive in turn (its example may still be running)."""
    return open_page(site)


def click_cell(page, canvas: str, xy, side: int) -> None:
    box = page.locator(canvas).bounding_box()
    page.mouse.click(
        box["x"] + xy[0] / side * box["width"], box["y"] + xy[1] / side * box["height"]
    )


def canvas_rgb(page, canvas: str, xy, side: int) -> tuple[int, int, int]:
    return tuple(
        page.evaluate(
            """([id, x, y, side]) => { const c = document.getElementById(id);
             const s = c.width / side;
             return Array.from(c.getContext('2d').getImageData(Math.floor(x * s),
                               Math.floor(y * s), 1, 1).data.slice(0, 3)); }""",
            [canvas, xy[0], xy[1], side],
        )
    )


def path_probe(path) -> tuple[float, float]:
    """The middle of the path's longest segment: away from both markers."""
    pts = np.asarray(path)
    k = int(np.argmax(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
    return tuple((pts[k] + pts[k + 1]) / 2)


def verdict(res, c_star: float, epsilon: float = DEFAULT_EPSILON) -> str:
    """The panel's words for a run of the library (app.js's ``verdict``)."""
    if not res.solved:
        return f"no path within the budget ({res.samples} sample{'' if res.samples == 1 else 's'})"
    cost, ratio = f"cost {res.cost:.2f}", f"ratio {res.cost / c_star:.4f}"
    target = f"{1 + epsilon:g} c*"
    if res.success:
        return f"met {target} ({cost}, c* {c_star:.2f}, {ratio})"
    return f"path found, but above {target} ({cost}, {ratio})"


def test_first_view_is_the_example_with_both_planners_run(site, tmp_path):
    page = open_page(site)
    both_run = "rpnnState.results[0] && rpnnState.results[1]"
    page.wait_for_function(both_run, timeout=FIRST_VIEW_S * 1000)
    page.wait_for_selector("#intro:not([hidden])")
    assert page.locator("#error").is_hidden() and page.text_content("#status") == ""
    ex = page.evaluate("rpnnExample")
    assert ex["planners"] == ["rrt-star", "rpnn-rrt-star"]
    shape = (ex["height"], ex["width"])

    # The example is the generate endpoint's map and problem, and the form says which.
    rng = np.random.default_rng(ex["seed"])
    gridmap = generate_map(ex["family"], shape, rng)
    problem = sample_problem(gridmap, rng)
    occ = np.array(page.evaluate("Array.from(rpnnState.occ)"), dtype=bool).reshape(shape)
    np.testing.assert_array_equal(occ, gridmap.occupancy)
    points = page.evaluate("[rpnnState.start, rpnnState.goal]")
    assert points == [list(problem.start_xy), list(problem.goal_xy)]
    form = {"#family": ex["family"], "#map-seed": str(ex["seed"]), "#map-width": str(shape[1]),
            "#map-height": str(shape[0]), "#planner-a": "rrt-star", "#planner-b": "rpnn-rrt-star",
            "#seed": str(DEFAULT_SEED), "#budget": str(DEFAULT_BUDGET),
            "#epsilon": str(DEFAULT_EPSILON)}  # fmt: skip
    assert {sel: page.input_value(sel) for sel in form} == form
    assert ex["family"] in page.text_content("#intro")

    # Both runs are drawn and in the panel, in the same words, as the library has them.
    c_star = shortest_path(problem).cost
    assert page.text_content("#c-star").startswith(f"c* = {c_star:.2f}")
    results = page.evaluate("rpnnState.results")
    want = {}
    for k, name in enumerate(ex["planners"]):
        want[name] = rpnn.plan(
            problem, name, seed=DEFAULT_SEED, max_samples=DEFAULT_BUDGET,
            settings=PlanSettings(c_star=c_star, guidance=replay(results[k], DEFAULT_BUDGET)),
        )  # fmt: skip
        assert page.text_content(f"#col-{k}") == name == page.text_content(f"#title-{k}")
        assert page.text_content(f"#r-samples-{k}") == str(want[name].samples)
        assert page.text_content(f"#r-vertices-{k}") == str(want[name].vertices)
        assert page.text_content(f"#r-result-{k}") == verdict(want[name], c_star)
        assert len(results[k]["tree"]) == results[k]["vertices"] - 1
        side = shape[1]
        assert canvas_rgb(page, f"canvas-{k}", path_probe(results[k]["path"]), side) == PATH_RGB
    assert page.evaluate("rpnnState.heat[1] !== null && rpnnState.heat[0] === null")
    assert page.evaluate("rpnnState.optimal.length") >= 2

    # The point of the example: the region planner meets 1.03 c* in fewer samples, RRT*
    # does not within the budget.
    rrt, ours = want["rrt-star"], want["rpnn-rrt-star"]
    assert rrt.solved and not rrt.success and ours.success and ours.samples < rrt.samples
    assert page.get_attribute("#r-result-0", "class") == "above"
    assert page.get_attribute("#r-result-1", "class") == "met"
    assert page.text_content("#r-result-0").startswith("path found, but above 1.03 c* (")
    assert page.text_content("#r-result-1").startswith("met 1.03 c* (")

    shot = tmp_path / "first-view.png"
    page.screenshot(path=str(shot))
    assert shot.stat().st_size > 10_000
    if os.environ.get("RPNN_SERVE_SCREENSHOT"):
        shutil.copy(shot, os.environ["RPNN_SERVE_SCREENSHOT"])

    # No path at all reads as such, in both columns; the problem is still the example's.
    page.fill("#budget", "1")
    page.click("#run")
    page.wait_for_function("rpnnState.results[0] && rpnnState.results[1]", timeout=60_000)
    for k, name in enumerate(ex["planners"]):
        got = rpnn.plan(
            problem, name, seed=DEFAULT_SEED, max_samples=1, settings=PlanSettings(c_star=c_star)
        )
        assert page.text_content(f"#r-result-{k}") == verdict(got, c_star)
    assert page.text_content("#r-result-0") == "no path within the budget (1 sample)"
    assert page.get_attribute("#r-result-0", "class") == "none"
    assert page.locator("#intro").is_visible()
    page.close()
    assert not JS_ERRORS


def test_the_panels_words_for_each_outcome(page):
    words = page.evaluate(
        """() => [
          {success: true, cost: 103.0, c_star: 100.0, epsilon: 0.03, samples: 700},
          {success: false, cost: 104.5, c_star: 100.0, epsilon: 0.03, samples: 5000},
          {success: false, cost: null, c_star: 100.0, epsilon: 0.03, samples: 5000},
          {success: true, cost: 109.0, c_star: 100.0, epsilon: 0.1, samples: 9},
          {success: true, cost: 100.0, c_star: 100.0, epsilon: 0, samples: 9},
          {success: false, cost: 104.0, c_star: 100.0, target_cost: 103.0, samples: 9},
        ].map((r) => [rpnnVerdict(r).text, rpnnVerdict(r).kind])"""
    )
    assert words == [
        ["met 1.03 c* (cost 103.00, c* 100.00, ratio 1.0300)", "met"],
        ["path found, but above 1.03 c* (cost 104.50, ratio 1.0450)", "above"],
        ["no path within the budget (5000 samples)", "none"],
        ["met 1.1 c* (cost 109.00, c* 100.00, ratio 1.0900)", "met"],
        ["met c* (cost 100.00, c* 100.00, ratio 1.0000)", "met"],
        ["path found, but above 1.03 c* (cost 104.00, ratio 1.0400)", "above"],
    ]


def test_generate_place_run_two_planners_and_read_the_panel(page):
    family = list(FAMILIES)[0]
    page.fill("#map-width", str(SIDE))
    page.fill("#map-height", str(SIDE))
    page.select_option("#family", family)
    page.fill("#map-seed", str(MAP_SEED))
    page.click("#generate")
    page.wait_for_function(f"rpnnState.width === {SIDE} && rpnnState.start !== null")
    occ = np.array(page.evaluate("Array.from(rpnnState.occ)"), dtype=bool).reshape(SIDE, SIDE)
    gridmap = generate_map(family, (SIDE, SIDE), np.random.default_rng(MAP_SEED))
    np.testing.assert_array_equal(occ, gridmap.occupancy)

    # Place the start and goal by clicking: the sampled pair, swapped.
    sampled_start, sampled_goal = page.evaluate("[rpnnState.start, rpnnState.goal]")
    page.check("input[name=tool][value=start]")
    click_cell(page, "#canvas-0", sampled_goal, SIDE)
    click_cell(page, "#canvas-0", sampled_start, SIDE)  # the tool moved on to the goal
    assert page.evaluate("[rpnnState.start, rpnnState.goal]") == [sampled_goal, sampled_start]

    page.select_option("#planner-a", "rrt-star")
    page.select_option("#planner-b", "rpnn-rrt-star")
    page.fill("#seed", str(RUN_SEED))
    page.fill("#budget", str(BUDGET))
    page.click("#run")
    page.wait_for_function("rpnnState.results[0] && rpnnState.results[1]", timeout=60_000)
    assert page.locator("#error").is_hidden()

    problem = rpnn.PlanningProblem(gridmap, tuple(sampled_goal), tuple(sampled_start))
    c_star = shortest_path(problem).cost
    assert page.text_content("#c-star").startswith(f"c* = {c_star:.2f}")
    results = page.evaluate("rpnnState.results")
    for k, name in enumerate(["rrt-star", "rpnn-rrt-star"]):
        want = rpnn.plan(
            problem, name, seed=RUN_SEED, max_samples=BUDGET,
            settings=PlanSettings(c_star=c_star, guidance=replay(results[k], BUDGET)),
        )  # fmt: skip
        assert page.text_content(f"#col-{k}") == name
        assert page.text_content(f"#r-samples-{k}") == str(want.samples)
        assert page.text_content(f"#r-vertices-{k}") == str(want.vertices)
        if want.solved:
            assert page.text_content(f"#r-cost-{k}") == f"{want.cost:.2f}"
            assert page.text_content(f"#r-ratio-{k}") == f"{want.cost / c_star:.4f}"
            assert canvas_rgb(page, f"canvas-{k}", path_probe(results[k]["path"]), SIDE) == PATH_RGB
        assert page.text_content(f"#r-result-{k}") == verdict(want, c_star)
    assert float(page.text_content("#r-inference-1")) > 0  # the neural planner's column
    assert page.text_content("#r-inference-0") == "–"
    assert results[1]["guidance"] in ("sync", "async")  # auto: async unless one core
    assert page.text_content("#r-arrival-0") == "–"
    arrival = page.text_content("#r-arrival-1")
    assert arrival == str(results[1]["region_arrival_samples"]) or "unused" in arrival
    assert page.evaluate("rpnnState.heat[1] !== null && rpnnState.heat[0] === null")

    assert page.locator("#intro").is_hidden()  # the example's words went with its map

    # Hiding the path takes it off the canvas.
    solved = [k for k in (0, 1) if results[k]["cost"] is not None]
    page.uncheck("#show-path")
    for k in solved:
        assert canvas_rgb(page, f"canvas-{k}", path_probe(results[k]["path"]), SIDE) != PATH_RGB
    page.check("#show-path")

    # A start inside an obstacle: the page says so in words.
    rr, cc = np.argwhere(occ[1:-1, 1:-1])[0] + 1
    page.check("input[name=tool][value=start]")
    click_cell(page, "#canvas-0", (cc + 0.5, rr + 0.5), SIDE)
    page.click("#run")
    page.wait_for_selector("#error:not([hidden])")
    assert "obstacle" in page.text_content("#error")
    assert not JS_ERRORS


def test_draw_on_a_blank_map_and_upload_a_movingai_map(page, tmp_path):
    page.fill("#map-width", str(SIDE))
    page.fill("#map-height", str(SIDE))
    page.click("#blank")
    page.wait_for_function(f"rpnnState.width === {SIDE} && rpnnState.start === null")
    page.check("input[name=tool][value=draw]")
    page.fill("#brush", "1")
    box = page.locator("#canvas-0").bounding_box()
    x = box["x"] + 32.5 / SIDE * box["width"]
    page.mouse.move(x, box["y"] + 2)
    page.mouse.down()
    for y in np.linspace(2, 0.8 * box["height"], 40):
        page.mouse.move(x, box["y"] + y)
    page.mouse.up()
    occ = np.array(page.evaluate("Array.from(rpnnState.occ)"), dtype=bool).reshape(SIDE, SIDE)
    assert occ[:45, 32].all() and not occ[:, :30].any() and not occ[60:].any()

    page.check("input[name=tool][value=start]")
    click_cell(page, "#canvas-0", (10.5, 5.5), SIDE)
    click_cell(page, "#canvas-0", (53.5, 5.5), SIDE)
    page.select_option("#planner-a", "rrt-star")
    page.select_option("#planner-b", "")
    page.click("#run")
    page.wait_for_function("rpnnState.results[0] !== null", timeout=60_000)
    assert page.locator("#view-1").is_hidden()
    problem = rpnn.PlanningProblem(rpnn.GridMap(occ), (10.5, 5.5), (53.5, 5.5))
    assert page.evaluate("rpnnState.cStar") == shortest_path(problem).cost

    # A Moving AI map with a scenario file and an index.
    from rpnn.maps.io import MovingAIScenario, save_movingai_map, save_movingai_scen

    save_movingai_map(problem.map, tmp_path / "drawn.map")
    scen = MovingAIScenario(0, "drawn.map", SIDE, SIDE, (3.5, 60.5), (60.5, 60.5), 0.0)
    save_movingai_scen([scen], tmp_path / "drawn.map.scen")
    page.set_input_files("#upload-map", str(tmp_path / "drawn.map"))
    page.set_input_files("#upload-scen", str(tmp_path / "drawn.map.scen"))
    page.fill("#upload-index", "0")
    page.click("#upload")
    page.wait_for_function("rpnnState.start && rpnnState.start[1] === 60.5")
    assert page.evaluate("[rpnnState.start, rpnnState.goal]") == [[3.5, 60.5], [60.5, 60.5]]
    page.fill("#upload-index", "5")
    page.click("#upload")
    page.wait_for_selector("#error:not([hidden])")
    assert "holds 1 scenarios" in page.text_content("#error")
    assert not JS_ERRORS


# ------------------------------------------------------------------------------ a car

FOOTPRINT_RGB, START_RGB = (224, 112, 0), (224, 32, 32)  # COLORS.footprint, .start of app.js


def drag(page, canvas: str, xy, heading: float, side: int, pixels: float = 40.0) -> None:
    """Press at cell ``xy`` and drag ``pixels`` towards ``heading`` (radians from +x
    towards +y), in small steps, as a hand would."""
    box = page.locator(canvas).bounding_box()
    x0, y0 = box["x"] + xy[0] / side * box["width"], box["y"] + xy[1] / side * box["height"]
    page.mouse.move(x0, y0)
    page.mouse.down()
    for t in np.linspace(0.1, 1.0, 8):
        page.mouse.move(x0 + t * pixels * np.cos(heading), y0 + t * pixels * np.sin(heading))
    page.mouse.up()


def near_rgb(page, canvas: str, xy, side: int, want, reach: int = 2, tol: int = 60) -> bool:
    """Whether a pixel within ``reach`` of cell point ``xy`` has about the colour ``want``
    (thin outlines are anti-aliased)."""
    pixels = page.evaluate(
        """([id, x, y, side, r]) => { const c = document.getElementById(id);
         const s = c.width / side;
         return Array.from(c.getContext('2d').getImageData(Math.floor(x * s) - r,
                           Math.floor(y * s) - r, 2 * r + 1, 2 * r + 1).data); }""",
        [canvas, xy[0], xy[1], side, reach],
    )
    rgb = np.array(pixels).reshape(-1, 4)[:, :3]
    return bool((np.abs(rgb - np.array(want)).max(axis=1) < tol).any())


def test_a_car_run_placed_by_dragging_with_two_planners(page):
    spaces = {p["name"]: p["space"] for p in page.evaluate("rpnnState.planners")}
    page.check("input[name=robot][value=car]")
    offered = page.evaluate(
        "Array.from(document.querySelectorAll('#planner-a option'), o => o.value)"
    )
    assert offered == [n for n, s in spaces.items() if s == "se2"]

    # A blank map with a wall, like the point run's; a 3 x 1.5 car turning on radius 4.
    page.fill("#map-width", str(SIDE))
    page.fill("#map-height", str(SIDE))
    page.click("#blank")
    page.wait_for_function(f"rpnnState.width === {SIDE} && rpnnState.start === null")
    page.check("input[name=tool][value=draw]")
    page.fill("#brush", "1")
    box = page.locator("#canvas-0").bounding_box()
    x = box["x"] + 32.5 / SIDE * box["width"]
    page.mouse.move(x, box["y"] + 2)
    page.mouse.down()
    for y in np.linspace(2, 0.7 * box["height"], 40):
        page.mouse.move(x, box["y"] + y)
    page.mouse.up()
    for sel, value in (("#car-radius", "4"), ("#fp-length", "3"), ("#fp-width", "1.5"),
                       ("#fp-offset", "0.75")):  # fmt: skip
        page.fill(sel, value)
    page.select_option("#fp-kind", "rectangle")
    page.uncheck("#car-reverse")

    # Poses by press-and-drag: the press places, the drag turns; a plain click keeps it.
    page.check("input[name=tool][value=start]")
    drag(page, "#canvas-0", (10.5, 8.5), 0.0, SIDE)
    assert page.evaluate("rpnnState.start") == [10.5, 8.5]
    assert page.is_checked("input[name=tool][value=goal]")  # the tool moved on
    drag(page, "#canvas-0", (50.5, 40.5), np.pi / 2, SIDE)
    click_cell(page, "#canvas-0", (53.5, 20.5), SIDE)  # a click: the heading stays
    state = page.evaluate("[rpnnState.start, rpnnState.goal, rpnnState.theta]")
    start, goal, theta = state
    assert goal == [53.5, 20.5]
    assert abs(theta["start"]) < 0.05 and abs(theta["goal"] - np.pi / 2) < 0.05
    assert near_rgb(page, "canvas-0", (10.5 + 3.0, 8.5), SIDE, START_RGB)  # its heading arrow

    page.select_option("#planner-a", "car-rrt-star")
    page.select_option("#planner-b", "hybrid-a-star")
    page.fill("#seed", str(RUN_SEED))
    page.fill("#budget", str(BUDGET))
    page.click("#run")
    page.wait_for_function("rpnnState.results[0] && rpnnState.results[1]", timeout=60_000)
    assert page.locator("#error").is_hidden() and page.locator("#view-1").is_visible()

    occ = np.array(page.evaluate("Array.from(rpnnState.occ)"), dtype=bool).reshape(SIDE, SIDE)
    robot = CarRobot(4.0, Footprint.rectangle(3.0, 1.5, 0.75))
    problem = CarProblem(GridMap(occ), (*start, theta["start"]), (*goal, theta["goal"]), robot)
    results = page.evaluate("rpnnState.results")
    page.uncheck("#show-footprints")  # the path's own pixels, then the footprints'
    for k, name in enumerate(["car-rrt-star", "hybrid-a-star"]):
        want = rpnn.plan(problem, name, seed=RUN_SEED, max_samples=BUDGET)
        assert want.solved and results[k]["cost"] == want.cost
        assert page.text_content(f"#col-{k}") == name
        assert page.text_content(f"#r-samples-{k}") == str(want.samples)
        assert page.text_content(f"#r-vertices-{k}") == str(want.vertices)
        assert page.text_content(f"#r-cost-{k}") == f"{want.cost:.2f}"
        assert page.text_content(f"#r-result-{k}") == (
            f"path found (cost {want.cost:.2f}, {want.samples} samples; a car has no exact c*)"
        )
        poses = np.array(results[k]["car_path"]["poses"])
        assert canvas_rgb(page, f"canvas-{k}", path_probe(poses[:, :2]), SIDE) == PATH_RGB
    page.check("#show-footprints")
    page.uncheck("#show-path")
    page.uncheck("#show-tree")
    every = 2.2 * 3.0  # app.js draws a footprint every 2.2 car lengths of arc
    for k in (0, 1):
        car_path = results[k]["car_path"]
        i = int(np.searchsorted(car_path["s"], every))  # the first after the start's
        x, y, th = car_path["poses"][i]
        tip = (x + 2.25 * np.cos(th), y + 2.25 * np.sin(th))  # its front edge's middle
        assert near_rgb(page, f"canvas-{k}", tip, SIDE, FOOTPRINT_RGB)
    page.check("#show-path")
    page.check("#show-tree")

    # Back to a point robot: the point planners again.
    page.check("input[name=robot][value=point]")
    offered = page.evaluate(
        "Array.from(document.querySelectorAll('#planner-a option'), o => o.value)"
    )
    assert offered == [n for n, s in spaces.items() if s == "r2"]
    assert not JS_ERRORS


def test_the_car_example_is_one_click(site, tmp_path):
    page = open_page(site)
    page.wait_for_function("rpnnState.results[0] && rpnnState.results[1]", timeout=60_000)
    page.click("#car-example")
    page.wait_for_function(
        "rpnnState.results[0] && rpnnState.results[1] && rpnnState.results[1].car_path",
        timeout=120_000,
    )
    page.wait_for_selector("#intro:not([hidden])")
    ex = page.evaluate("rpnnCarExample")
    assert page.is_checked("input[name=robot][value=car]")
    assert "parking" in page.text_content("#intro") and page.locator("#error").is_hidden()
    assert [page.text_content(f"#col-{k}") for k in (0, 1)] == ex["planners"]
    assert page.input_value("#budget") == str(ex["budget"]) and page.input_value("#seed") == "0"
    results = page.evaluate("rpnnState.results")
    page.uncheck("#show-footprints")  # outlines may cross the probe
    for k in (0, 1):
        assert page.text_content(f"#r-result-{k}").startswith("path found (cost ")
        poses = np.array(results[k]["car_path"]["poses"])
        assert canvas_rgb(page, f"canvas-{k}", path_probe(poses[:, :2]), ex["width"]) == PATH_RGB
    page.check("#show-footprints")
    shot = tmp_path / "car.png"
    page.screenshot(path=str(shot))
    assert shot.stat().st_size > 10_000
    if os.environ.get("RPNN_SERVE_CAR_SCREENSHOT"):
        shutil.copy(shot, os.environ["RPNN_SERVE_CAR_SCREENSHOT"])
    page.close()
    assert not JS_ERRORS

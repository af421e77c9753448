"""Region guidance for a car (issue #28 item 5): the learned rows ``car-rpnn-rrt-star`` and
``car-rpnn-informed-rrt-star``, the corridor planner through the same robust wrapper, and
the heading rules.

* Direction fields (:mod:`rpnn.planning.car_region`) against the plain references of
  ``tests/reference/headings_slow.py``, and along a straight corridor.
* The car neural planners given a region (no model): they solve, keep the car contract,
  report the neural fields; an empty or adversarial region still solves (the floor).
* Spaces: car rows refuse point problems and point rows car problems; a missing car
  bundle is a clear ``CheckpointError``.
* Asynchronous guidance with a test-double predictor replays bit for bit from
  ``region_arrival_samples``; the worker's request carries a car problem.
* The registry rows (``space``, the ``heading`` and ``corridor_width`` settings).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from reference.headings_slow import path_directions_slow, structure_directions_slow
    from test_car_planners import _problem, check_car_contract
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.reference.headings_slow import path_directions_slow, structure_directions_slow
    from tests.test_car_planners import _problem, check_car_contract
from rpnn.errors import CheckpointError, ConfigError
from rpnn.guided import Guidance
from rpnn.guided.worker import _predict
from rpnn.maps import PlanningProblem
from rpnn.maps.poses import CarProblem
from rpnn.oracle import region_mask, shortest_path
from rpnn.planners import PLANNERS, make_planner, planner_entry
from rpnn.planning import Termination
from rpnn.planning.car import WIDTH_FACTOR, CorridorSampler, projection
from rpnn.planning.car_region import (
    DERIVATIVE_SCALE,
    MIN_COHERENCE,
    HeadingRule,
    path_directions,
    structure_directions,
)
from rpnn.planning.repair import RegionRepair

CAR_NEURAL = ["car-rpnn-rrt-star", "car-rpnn-informed-rrt-star"]
LONG = Termination(epsilon=None, max_samples=1500)


def _corridor(problem, width: float = 4.0) -> np.ndarray:
    ref = projection(problem)
    return region_mask(ref.map.occupancy, shortest_path(ref).path_xy, width)


def _solve(name, problem, seed=0, guidance=None, **settings):
    planner = make_planner(name, guidance=guidance, **settings)
    return planner.solve(problem, np.random.default_rng(seed), termination=LONG, seed=seed)


def _same_run(a, b):
    np.testing.assert_array_equal(a.poses, b.poses)
    np.testing.assert_array_equal(a.trace_cost, b.trace_cost)
    assert (a.samples, a.vertices, a.cost) == (b.samples, b.vertices, b.cost)


# ===================================================================== direction fields


def test_structure_directions_match_the_plain_reference():
    rng = np.random.default_rng(0)
    prob = np.clip(rng.random((14, 17)) * 0.3, 0, 1)
    prob[5:9, :] += 0.6  # a band, so most cells have a direction
    prob[:, 12] = 0.9
    fast = structure_directions(prob, 1.5)
    slow = structure_directions_slow(prob, 1.5, MIN_COHERENCE, DERIVATIVE_SCALE)
    np.testing.assert_array_equal(np.isnan(fast), np.isnan(slow))
    assert np.isfinite(fast).mean() > 0.5
    np.testing.assert_allclose(fast[np.isfinite(fast)], slow[np.isfinite(slow)], atol=1e-9)


def test_path_directions_match_the_plain_reference():
    occ = np.zeros((20, 24), dtype=bool)
    path = np.array([[1.5, 1.5], [10.0, 1.5], [10.0, 1.5], [18.25, 15.5], [3.0, 18.0]])
    mask = region_mask(occ, path, 3.0)
    fast = path_directions(mask, path)
    slow = path_directions_slow(mask, path)
    np.testing.assert_array_equal(np.isnan(fast), ~mask)
    np.testing.assert_allclose(fast[mask], slow[mask], atol=1e-12)


@pytest.mark.parametrize("angle", [0.0, math.pi / 2, math.pi / 6, -math.pi / 4])
def test_directions_run_along_a_straight_corridor(angle):
    side = 48
    occ = np.zeros((side, side), dtype=bool)
    c = np.array([side / 2, side / 2])
    u = np.array([math.cos(angle), math.sin(angle)])
    path = np.stack([c - 30 * u, c + 30 * u])
    mask = region_mask(occ, path, 3.0)
    rc = np.indices(occ.shape).transpose(1, 2, 0) + 0.5
    core = region_mask(occ, path, 1.0) & (np.hypot(rc[..., 1] - c[0], rc[..., 0] - c[1]) < 12)
    along = structure_directions(mask, 3.0)[core]
    assert np.all(np.isfinite(along))
    off = np.abs(np.mod(along - angle + math.pi / 2, math.pi) - math.pi / 2)  # no sense
    assert off.max() < 0.05
    exact = path_directions(mask, path)[mask]
    np.testing.assert_allclose(exact, math.atan2(u[1], u[0]), atol=1e-12)


def test_region_headings_take_both_senses_noise_and_a_uniform_share():
    rule = HeadingRule("region", uniform_share=0.2, noise=0.1)
    d = 0.7
    directions = np.full(20_000, d)
    directions[:2000] = np.nan  # no direction there: uniform
    th = rule.draw_along(np.random.default_rng(1), directions)
    assert np.all((th >= -math.pi) & (th < math.pi))
    dev = np.mod(th - d + math.pi / 2, math.pi) - math.pi / 2  # from the axis, either sense
    near = np.abs(dev) < 0.4
    assert abs(near[2000:].mean() - (0.8 + 0.2 * 0.8 / math.pi)) < 0.02
    assert abs(near[:2000].mean() - 0.8 / math.pi) < 0.04
    forward = np.abs(np.mod(th - d + math.pi, 2 * math.pi) - math.pi) < 0.4
    assert abs(forward[2000:].mean() / near[2000:].mean() - 0.5) < 0.03
    spread = 1.4826 * np.median(np.abs(dev[2000:][near[2000:]]))  # robust to the uniform ones
    assert spread == pytest.approx(0.1, rel=0.1)
    uniform = HeadingRule().draw_along(np.random.default_rng(1), directions)
    assert abs((np.abs(np.mod(uniform - d + math.pi / 2, math.pi) - math.pi / 2) < 0.4).mean()
               - 0.8 / math.pi) < 0.02  # fmt: skip


def test_forward_keeps_a_sensed_direction_and_takes_either_of_an_unsensed_one():
    rule = HeadingRule("forward", uniform_share=0.0, noise=0.0)
    directions = np.full(2000, 0.7)
    sensed = rule.draw_along(np.random.default_rng(3), directions, sensed=True)
    np.testing.assert_allclose(sensed, 0.7)
    either = rule.draw_along(np.random.default_rng(3), directions, sensed=False)
    both = HeadingRule("region", uniform_share=0.0, noise=0.0)
    np.testing.assert_array_equal(either, both.draw_along(np.random.default_rng(3), directions))
    assert abs(np.isclose(either, 0.7 - math.pi).mean() - 0.5) < 0.05


@pytest.mark.parametrize("bad", [{"name": "sideways"}, {"uniform_share": 1.5},
                                 {"noise": -0.1}, {"scale": 0.0}])  # fmt: skip
def test_heading_rule_refuses_bad_settings(bad):
    with pytest.raises(ConfigError):
        HeadingRule(**bad)


@pytest.mark.parametrize("name", ["region", "forward"])
def test_corridor_samples_with_region_headings_are_poses_along_the_path(name):
    problem = _problem(False)
    ref = projection(problem)
    path = shortest_path(ref).path_xy
    rule = HeadingRule(name, uniform_share=0.0, noise=0.0)
    bound = CorridorSampler(0.5, 3.0, rule).bind(ref)
    rng = np.random.default_rng(2)
    guided = [p for p in (bound.draw(rng, 16, np.inf) for _ in range(40)) if p.shape[1] == 3]
    assert guided, "no batch from the corridor"
    pts = np.concatenate(guided)
    field = path_directions(_corridor(problem, 3.0), path)
    expect = field[pts[:, 1].astype(int), pts[:, 0].astype(int)]
    dev = np.mod(pts[:, 2] - expect + math.pi / 2, math.pi) - math.pi / 2
    np.testing.assert_allclose(dev, 0.0, atol=1e-9)
    reversed_ = np.abs(np.mod(pts[:, 2] - expect + math.pi, 2 * math.pi) - math.pi) > 1
    assert reversed_.any() == (name == "region")


# ========================================================= the car neural planners


@pytest.mark.parametrize("heading", ["uniform", "region", "forward"])
@pytest.mark.parametrize("name", CAR_NEURAL)
def test_given_region_solves_and_reports_the_neural_fields(name, heading):
    problem = _problem(True)
    region = _corridor(problem)
    res = _solve(name, problem, region=region, heading=heading)
    assert res.solved and res.planner == name
    check_car_contract(res, problem)
    assert res.extras["model"] == "rpnn-car" and res.extras["region_connected"]
    assert res.extras["region_cells"] == int((region & ~problem.map.occupancy).sum())
    assert res.region.shape == problem.map.shape and res.guidance == "sync"
    assert (res.inference_time_s, res.load_time_s, res.region_arrival_samples) == (0.0, 0.0, 0)
    assert res.total_time_s == res.time_s


@pytest.mark.parametrize("heading", ["region", "forward"])
def test_the_corridor_planner_with_region_headings_keeps_the_contract(heading):
    for problem in (_problem(False), _problem(True, "block")):
        res = _solve("car-corridor-rrt-star", problem, heading=heading, corridor_width=3.0)
        assert res.solved
        check_car_contract(res, problem)


def _adversarial(problem) -> np.ndarray:
    """A confident region in the far corner, away from start, goal and path."""
    region = np.zeros(problem.map.shape)
    region[-10:, -10:] = 1.0
    return region * ~problem.map.occupancy


@pytest.mark.parametrize("which", ["empty", "adversarial"])
def test_a_wrong_region_still_solves(which):
    problem = _problem(False, "block")
    region = np.zeros(problem.map.shape) if which == "empty" else _adversarial(problem)
    for name in CAR_NEURAL:
        res = _solve(name, problem, region=region, heading="region")
        assert res.solved, f"{name} on the {which} region"
        check_car_contract(res, problem)
        assert not res.extras["region_connected"] and res.extras["repair_cells"] > 0


def test_no_repair_and_no_free_cell_falls_back_to_the_informed_sampler(monkeypatch):
    from rpnn.guided import planner as gp

    kind = gp.NEURAL_PLANNERS["car-rpnn-rrt-star"]
    monkeypatch.setitem(gp.NEURAL_PLANNERS, "car-rpnn-rrt-star",
                        gp.dataclasses.replace(kind, repair=None))  # fmt: skip
    problem = _problem(False)
    res = _solve("car-rpnn-rrt-star", problem, region=np.zeros(problem.map.shape))
    assert res.solved and res.extras["region_cells"] == 0


def test_car_rows_refuse_point_problems_and_point_rows_car_problems():
    problem = _problem(False)
    point = PlanningProblem(problem.map, problem.start_xy, problem.goal_xy)
    region = _corridor(problem)
    for name in CAR_NEURAL:
        with pytest.raises(ConfigError, match="plans for a car: give a CarProblem"):
            _solve(name, point, region=region)
    with pytest.raises(ConfigError, match="plans for a point robot; for a car use car-rpnn"):
        _solve("rpnn-rrt-star", problem, region=region)


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_a_missing_car_bundle_says_how_to_pass_a_checkpoint(mode, monkeypatch):
    import rpnn.weights

    monkeypatch.delitem(rpnn.weights.BUNDLED, "rpnn-car")  # an install without the bundle
    planner = make_planner("car-rpnn-rrt-star", guidance=Guidance(mode=mode))
    with pytest.raises(CheckpointError, match=r"not bundled.*--checkpoint rpnn-car=PATH"):
        planner.solve(_problem(False), np.random.default_rng(0), termination=LONG)


# ================================================================ asynchronous guidance


class _CorridorPredictor:
    """Duck-typed predictor: a car problem's corridor as probabilities (a point problem is
    refused: the car rows must hand over the car problem itself)."""

    load_time_s = 0.25
    backend, precision, threads = "stub", "f32", 1
    encoding = "car"

    def __init__(self):
        self.calls = 0

    def prepare(self, map_shape, batch=1):
        pass

    def probabilities(self, problems):
        self.calls += 1
        assert all(isinstance(p, CarProblem) for p in problems)
        return np.stack([_corridor(p).astype(np.float32) * 0.8 for p in problems])


@pytest.mark.parametrize("name", CAR_NEURAL)
def test_async_run_replays_from_its_arrival_sample_count(name):
    problem = _problem(True, "block")
    pred = _CorridorPredictor()
    free = _solve(name, problem, 5, Guidance(predictor=pred, mode="async"), heading="region")
    assert free.guidance == "async" and free.extras["region_used"]
    at = free.region_arrival_samples
    assert at is not None and free.load_time_s == pred.load_time_s
    replay = _solve(name, problem, 5, Guidance(predictor=pred, mode="async", arrival_samples=at),
                    heading="region")  # fmt: skip
    _same_run(free, replay)
    check_car_contract(replay, problem)
    sync = _solve(name, problem, 5, Guidance(predictor=pred, mode="sync"), heading="region")
    at0 = _solve(name, problem, 5, Guidance(predictor=pred, mode="async", arrival_samples=0),
                 heading="region")  # fmt: skip
    _same_run(sync, at0)
    given = _solve(name, problem, 5, region=_corridor(problem).astype(np.float32) * 0.8,
                   heading="region")  # fmt: skip
    _same_run(sync, given)


def test_the_worker_predicts_and_repairs_a_car_problem():
    """The child's side of a request (``_predict``): the car problem is rebuilt from the
    map, the poses and the robot; the repair runs on the reference point's problem."""
    problem = _problem(False)
    occ = problem.map.occupancy
    prob_buf = np.zeros(occ.size, dtype=np.float32)
    files = {"stem": (occ.ravel().copy(), prob_buf)}

    class Empty(_CorridorPredictor):
        def probabilities(self, problems):
            assert problems == [problem]
            return np.zeros((1, *occ.shape), dtype=np.float32)

    figures = _predict(Empty(), files, "stem", occ.shape, problem.start, problem.goal,
                       problem.robot, RegionRepair())  # fmt: skip
    assert not figures["region_connected"] and figures["repair_cells"] > 0
    expect = RegionRepair().apply(np.zeros(occ.shape), projection(problem)).prob
    np.testing.assert_array_equal(prob_buf.reshape(occ.shape), expect.astype(np.float32))


# ============================================================================ registry


def test_car_rows_are_se2_with_their_settings():
    for name in (*CAR_NEURAL, "car-corridor-rrt-star"):
        entry = planner_entry(name)
        assert entry.space == "se2" and entry.takes("heading") and entry.takes("bias")
    assert planner_entry("car-corridor-rrt-star").takes("corridor_width")
    assert {planner_entry(n).model for n in CAR_NEURAL} == {"rpnn-car"}
    assert not planner_entry("rpnn-rrt-star").takes("heading")
    assert planner_entry("rpnn-rrt-star").space == "r2"
    described = planner_entry("car-rpnn-rrt-star").describe()["params"]
    choices = [p for p in described if p["name"] == "heading"][0]["choices"]
    assert choices == ["uniform", "region", "forward"]
    assert [n for n, e in PLANNERS.items() if e.needs_model and e.space == "se2"] == CAR_NEURAL


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"heading": "sideways"}, "heading must be one of uniform, region, forward"),
        ({"heading": 0.5}, "heading must be one of"),
        ({"heading": 3}, "heading"),
        ({"corridor_width": -1.0}, "corridor_width"),
    ],
)
def test_the_new_settings_are_checked(settings, message):
    with pytest.raises(ConfigError, match=message):
        make_planner("car-corridor-rrt-star", **settings)


def test_the_corridor_settings_reach_the_sampler():
    assert make_planner("car-corridor-rrt-star").sampler.heading.name == "forward"  # swept
    assert make_planner("car-rpnn-rrt-star").spec.options.get("heading") is None
    assert planner_entry("car-rpnn-rrt-star").param("heading").default == 1.0  # region
    built = make_planner("car-corridor-rrt-star", heading="region", corridor_width=2.5, bias=0.7)
    assert (built.sampler.heading.name, built.sampler.width, built.sampler.bias) == (
        "region", 2.5, 0.7)  # fmt: skip
    assert make_planner("car-corridor-rrt-star", heading=1).sampler.heading.name == "region"
    robot = _problem(False).robot
    rule = make_planner("car-corridor-rrt-star", corridor_width=0).sampler.for_robot(robot)
    want = WIDTH_FACTOR * (robot.footprint.reach + 0.5 * robot.turning_radius)
    assert rule.width == pytest.approx(want)
    with pytest.raises(ConfigError, match="corridor_width"):
        make_planner("car-rpnn-rrt-star", corridor_width=3.0)


# ============================================================ the worker process, end to end


@pytest.fixture(scope="module")
def car_predictor(tmp_path_factory):
    """A car model with random weights (the ``"car"`` encoding), loaded on torch."""
    import torch

    from rpnn.inference import RegionPredictor
    from rpnn.maps.encoding import CAR_CHANNELS
    from rpnn.models import ModelConfig, build_model
    from rpnn.models.checkpoint import save_weights

    torch.manual_seed(0)
    cfg = ModelConfig("rpnn", width=4, in_channels=CAR_CHANNELS)
    path = tmp_path_factory.mktemp("car-model") / "car.safetensors"
    save_weights(path, build_model(cfg), {"model": cfg.to_dict(), "resolution": 32,
                                          "encoding": "car", "epoch": 1})  # fmt: skip
    return RegionPredictor.load(path, backend="torch", threads=1)


def test_the_worker_process_predicts_a_car_problem_as_this_process_does(car_predictor):
    from rpnn.guided.worker import worker_for

    worker = worker_for(car_predictor, 1)
    problem = _problem(True, "block")
    want = car_predictor.probabilities([problem])[0]
    prob, figures = worker.probabilities(problem)
    np.testing.assert_array_equal(prob, want)
    repair = RegionRepair()
    fixed, figures = worker.probabilities(problem, repair)
    ref = repair.apply(want, projection(problem))
    np.testing.assert_array_equal(fixed, ref.prob)
    assert figures["repair_cells"] == ref.added_cells


def test_an_async_car_run_through_the_worker_replays_and_matches_sync(car_predictor):
    problem = _problem(True, "block")

    def run(mode, **kw):
        guidance = Guidance(predictor=car_predictor, mode=mode, **kw)
        return _solve("car-rpnn-rrt-star", problem, 7, guidance)

    sync, at0 = run("sync"), run("async", arrival_samples=0)
    _same_run(sync, at0)
    assert at0.load_time_s > 0.1  # the worker's start and load
    free = run("async")
    k = free.region_arrival_samples  # 0 when the region is there before the first sample
    replay = run("async", arrival_samples=LONG.max_samples if k is None else k)
    _same_run(free, replay)
    check_car_contract(free, problem)

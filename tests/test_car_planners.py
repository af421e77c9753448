"""Car planners (issue #26): the SE(2) RRT* kernel against its plain reference, and the
contract every car planner of the registry keeps.

* Kernel: the neighbour queries under the steering metric against brute force, and a whole
  tree against ``tests/reference/car_rrt_slow.py`` built from the same samples.
* Contract: on the same problems, every ``space == "se2"`` planner returns a path that
  starts and ends at the poses, is free under the plain footprint checker all along its
  curves, whose cost is the curves' length and at least both hard lower bounds (the
  steering distance between the end poses, the point robot's optimum); seeds repeat.
* The problem checks (unreachable for the footprint's inscribed disc), ``rpnn.plan`` and
  ``rpnn plan --robot car``.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from reference import car_rrt_slow
from reference.footprint_slow import path_is_free_slow
from rpnn.api import plan
from rpnn.errors import ConfigError, UnreachableGoalError
from rpnn.geometry import steering as st
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.oracle import region_mask, shortest_path
from rpnn.planners import PLANNERS, make_planner
from rpnn.planning import Termination
from rpnn.planning import _car_kernel as kernel
from rpnn.planning._rrt_kernel import add_vertex, new_tree
from rpnn.planning.car import check_car_problem, curve_through
from rpnn.planning.cspace import build_cspace

CAR_PLANNERS = [n for n, e in PLANNERS.items() if e.space == "se2"]
FP = Footprint.rectangle(2.0, 1.0, 0.5)


def _wall_map(side: int = 64) -> GridMap:
    occ = np.zeros((side, side), dtype=bool)
    occ[: side * 3 // 4, side // 2] = True  # a wall, open at the bottom
    return GridMap(occ)


def _problem(reverse: bool, name: str = "wall") -> CarProblem:
    robot = CarRobot(3.0, FP, reverse=reverse)
    if name == "wall":
        return CarProblem(_wall_map(), (10.0, 5.0, 0.0), (50.0, 5.0, math.pi), robot)
    occ = np.zeros((48, 48), dtype=bool)
    occ[20:28, 10:38] = True
    return CarProblem(GridMap(occ), (6.0, 6.0, 0.5), (40.0, 40.0, -2.0), robot)


def _skip_unavailable(name: str) -> None:
    if PLANNERS[name].extra == "ompl":
        pytest.importorskip("ompl")


# ------------------------------------------------------------------ neighbour queries


def _random_tree(rng, n, side=40.0):
    t = new_tree(n + 5)
    theta = np.zeros(n + 5)
    for i in range(n):
        x, y = rng.uniform(0, side, 2)
        v = add_vertex(t, x, y, -1 if i == 0 else 0, 0.0)
        theta[v] = rng.uniform(-math.pi, math.pi)
    # a few exact duplicates of positions, other headings: ties of the Euclidean bound
    for i in range(5):
        v = add_vertex(t, t.xy[i, 0], t.xy[i, 1], 0, 0.0)
        theta[v] = theta[i] + 0.1
    return t, theta


@pytest.mark.parametrize("kind", [st.DUBINS, st.REEDS_SHEPP])
def test_k_nearest_under_the_steering_metric_is_exact(kind):
    rng = np.random.default_rng(0)
    t, theta = _random_tree(rng, 600)
    n = t.n_vertices
    near = np.zeros(n + 2, dtype=np.int64)
    near_d = np.zeros(n + 2)
    hkey, hid = np.zeros(3 * n + 8), np.zeros(3 * n + 8, dtype=np.int64)
    for _ in range(150):
        px, py = rng.uniform(0, 40, 2)
        pt = rng.uniform(-math.pi, math.pi)
        d = np.array([st.distance(kind, *t.xy[v], theta[v], px, py, pt, 2.5) for v in range(n)])
        order = np.lexsort((np.arange(n), d))  # by (distance, index)
        kmax, max_d = int(rng.integers(1, 40)), float(rng.choice([4.0, 10.0, np.inf]))
        expect = [int(v) for v in order if d[v] <= max_d][:kmax]
        k = kernel.near_set(t.xy, theta, kind, 2.5, px, py, pt, kmax, max_d, near, near_d,
                            hkey, hid, *t.index)  # fmt: skip
        assert near[:k].tolist() == sorted(expect)
        np.testing.assert_allclose(near_d[:k], d[near[:k]], rtol=0, atol=0)
        nn, dn = kernel.nearest(t.xy, theta, kind, 2.5, px, py, pt, near, near_d, hkey, hid,
                                *t.index)  # fmt: skip
        assert nn == order[0] and dn == d[order[0]]


@pytest.mark.parametrize("reverse", [False, True])
def test_kernel_builds_the_reference_tree(reverse):
    problem = _problem(reverse)
    robot = problem.robot
    kind = st.STEERING_KINDS[robot.steering]
    occ = problem.map.occupancy
    fp = robot.footprint.kernel_params()
    rng = np.random.default_rng(5)
    m = 400
    free = np.argwhere(~occ)
    cells = free[rng.integers(0, len(free), m)]
    samples = np.column_stack([cells[:, 1] + rng.random(m), cells[:, 0] + rng.random(m),
                               rng.uniform(-math.pi, math.pi, m)])  # fmt: skip
    step, coeff, goal_radius, ds = 8.0, 1.5 * math.e * 4 / 3, 8.0, robot.check_step
    t = new_tree(m + 1)
    theta = np.zeros(m + 1)
    sd = np.zeros(m + 2)
    hkey, hid = np.zeros(3 * m + 8), np.zeros(3 * m + 8, dtype=np.int64)
    start, goal = np.array(problem.start), np.array(problem.goal)
    state = build_cspace(occ, fp, 32).state
    kernel.add_root(t, theta, occ, fp, state, start, goal, kind, 3.0, goal_radius, ds, -np.inf)
    kernel.extend(t, theta, sd, hkey, hid, occ, fp, state, samples, goal, kind, 3.0, step, coeff,
                  goal_radius, ds, -np.inf)  # fmt: skip
    ref = car_rrt_slow.car_rrt_star(
        occ, fp, start, goal, samples, kind=kind, radius=3.0, step=step, coeff=coeff,
        goal_radius=goal_radius, ds=ds,
    )  # fmt: skip
    n = t.n_vertices
    assert n == len(ref["poses"]) > 50
    np.testing.assert_array_equal(t.xy[:n], ref["poses"][:, :2])
    np.testing.assert_array_equal(theta[:n], ref["poses"][:, 2])
    np.testing.assert_array_equal(t.parent[:n], ref["parent"])
    np.testing.assert_allclose(t.cost[:n], ref["cost"], rtol=1e-12, atol=1e-9)
    assert t.best_cost == pytest.approx(ref["best_cost"], rel=1e-12)
    assert (t.best_goal if t.best_goal is not None else -1) == ref["best_goal"]


# ----------------------------------------------------------------------- contract


def _given_region(name: str, problem: CarProblem) -> dict:
    """A planner that samples a region gets the reference point's exact corridor (a neural
    one then predicts nothing, as in the point contract), the others nothing."""
    if not PLANNERS[name].samples_region:
        return {}
    point = PlanningProblem(problem.map, problem.start_xy, problem.goal_xy)
    return {"region": region_mask(point.map.occupancy, shortest_path(point).path_xy, 4.0)}


def _built(name: str, problem: CarProblem):
    return make_planner(name, **_given_region(name, problem))


def _solve(name, problem, seed=0, term=None, record_tree=False):
    _skip_unavailable(name)
    term = term or Termination(epsilon=None, max_samples=1500)
    return _built(name, problem).solve(problem, np.random.default_rng(seed), termination=term,
                                       record_tree=record_tree, seed=seed)  # fmt: skip


def check_car_contract(res, problem: CarProblem) -> None:
    robot = problem.robot
    if not res.solved:
        assert math.isinf(res.cost) and len(res.path_xy) == 0 and not res.success
        return
    poses = res.poses
    assert poses.ndim == 2 and poses.shape[1] == 3
    np.testing.assert_allclose(poses[0], problem.start, atol=1e-9)
    np.testing.assert_allclose(poses[-1], problem.goal, atol=1e-9)
    np.testing.assert_allclose(res.path_xy[0], problem.start_xy, atol=1e-9)
    np.testing.assert_allclose(res.path_xy[-1], problem.goal_xy, atol=1e-6)
    occ, fp = problem.map.occupancy, robot.footprint.kernel_params()
    total = 0.0
    for a, b in zip(poses[:-1], poses[1:], strict=True):
        path = st.steering_path(robot.steering, a, b, robot.turning_radius)
        total += path.length
        dense = path.poses(robot.check_step)
        np.testing.assert_allclose(dense[-1, :2], b[:2], atol=1e-6)
        assert path_is_free_slow(occ, fp, dense), f"{res.planner}: a curve hits an obstacle"
        fine = path.poses(0.02)[:, :2]  # the length integrated along the curve
        integral = np.hypot(*np.diff(fine, axis=0).T).sum()
        assert path.length - 0.05 <= integral <= path.length + 1e-9  # chords (and cusps) cut
    assert res.cost == pytest.approx(total, rel=1e-9)
    chords = np.hypot(*np.diff(res.path_xy, axis=0).T).sum()  # the 0.25-cell polyline
    assert res.cost * 0.99 <= chords <= res.cost + 1e-9
    direct = st.distance(st.STEERING_KINDS[robot.steering], *problem.start, *problem.goal,
                         robot.turning_radius)  # fmt: skip
    point = shortest_path(PlanningProblem(problem.map, problem.start_xy, problem.goal_xy)).cost
    assert res.cost >= direct - 1e-9 and res.cost >= point - 1e-9
    tc = res.trace_cost
    assert len(tc) >= 1 and np.all(np.diff(tc) <= 0)
    assert tc[-1] == pytest.approx(res.cost, rel=1e-9)


@pytest.mark.parametrize("reverse", [False, True])
@pytest.mark.parametrize("name", CAR_PLANNERS)
def test_contract(name, reverse):
    for which in ("wall", "block"):
        problem = _problem(reverse, which)
        res = _solve(name, problem)
        assert res.planner == name and res.solved, f"{name} found no path on {which}"
        check_car_contract(res, problem)
        assert res.extras["steering"] == problem.robot.steering


@pytest.mark.parametrize("name", CAR_PLANNERS)
def test_same_seed_same_result(name):
    problem = _problem(True, "block")
    a, b = _solve(name, problem, 3), _solve(name, problem, 3)
    np.testing.assert_array_equal(a.poses, b.poses)
    assert (a.samples, a.vertices, a.cost) == (b.samples, b.vertices, b.cost)
    c = _solve(name, problem, 4)
    if a.extras.get("deterministic"):  # a search (Hybrid A*): the seed changes nothing
        np.testing.assert_array_equal(c.poses, a.poses)
        assert (c.samples, c.vertices, c.cost) == (a.samples, a.vertices, a.cost)
    else:
        assert c.cost != a.cost or not np.array_equal(c.poses, a.poses)


@pytest.mark.parametrize("name", CAR_PLANNERS)
def test_target_cost_stops_early(name):
    problem = _problem(False, "block")
    first = _solve(name, problem, 1)
    term = Termination(epsilon=0.5, max_samples=5000)
    _skip_unavailable(name)
    res = _built(name, problem).solve(problem, np.random.default_rng(1), c_star=first.cost,
                                      termination=term)  # fmt: skip
    assert res.success and res.cost <= 1.5 * first.cost and res.samples < term.max_samples
    check_car_contract(res, problem)


def test_record_tree_gives_curves_as_chords():
    problem = _problem(True, "block")
    res = _solve("car-rrt-star", problem, record_tree=True)
    plain = _solve("car-rrt-star", problem)
    np.testing.assert_array_equal(res.poses, plain.poses)
    assert res.tree.ndim == 3 and res.tree.shape[1:] == (2, 2)
    assert len(res.tree) % (res.vertices - 1) == 0


def test_to_dict_has_the_poses():
    res = _solve("car-rrt-star", _problem(False))
    d = json.loads(json.dumps(res.to_dict()))
    assert np.allclose(d["poses"], res.poses) and d["steering"] == "dubins"


def test_curve_through_matches_the_steering_lengths():
    poses = np.array([[5.0, 5.0, 0.0], [15.0, 9.0, 1.0], [20.0, 20.0, -2.5]])
    path, length = curve_through(poses, st.REEDS_SHEPP, 2.0)
    expect = sum(st.steering_path("reeds-shepp", a, b, 2.0).length
                 for a, b in zip(poses[:-1], poses[1:], strict=True))  # fmt: skip
    assert length == pytest.approx(expect, rel=1e-12)
    np.testing.assert_allclose(path[0], poses[0, :2])
    np.testing.assert_allclose(path[-1], poses[-1, :2], atol=1e-9)


# ------------------------------------------------------------------- problem checks


def test_a_gap_narrower_than_the_car_is_unreachable():
    occ = np.zeros((40, 40), dtype=bool)
    occ[:, 20] = True
    occ[18:20, 20] = False  # a 2-cell gap
    robot = CarRobot(3.0, Footprint.rectangle(4.0, 3.0, 1.0))  # 3 wide: the disc has r 1.5
    problem = CarProblem(GridMap(occ), (8.0, 8.0, 0.0), (32.0, 30.0, 0.0), robot)
    with pytest.raises(UnreachableGoalError, match="inscribed disc"):
        check_car_problem(problem)
    with pytest.raises(UnreachableGoalError):
        plan(problem)
    occ[15:23, 20] = False  # 8 cells: passable
    check_car_problem(CarProblem(GridMap(occ), problem.start, problem.goal, robot))


def test_plan_takes_a_car_problem_and_refuses_the_wrong_space():
    problem = _problem(True)
    res = plan(problem, max_samples=1500, epsilon=None)
    assert res.planner == "car-corridor-rrt-star" and res.solved  # the default car planner
    point = PlanningProblem(problem.map, problem.start_xy, problem.goal_xy)
    with pytest.raises(ConfigError, match="plans for a point robot; for a car use car-rrt-star"):
        plan(problem, "rrt-star")
    with pytest.raises(ConfigError, match="plans for a car: give a CarProblem"):
        plan(point, "car-rrt-star")
    with pytest.raises(ConfigError, match="plans for a car"):
        make_planner("car-rrt-star").solve(point, np.random.default_rng(0))


def test_cli_plans_a_car(tmp_path, capsys):
    from rpnn.cli import main

    np.save(tmp_path / "m.npy", _wall_map().occupancy)
    out = tmp_path / "car.png"
    args = ["plan", "--map", str(tmp_path / "m.npy"), "--robot", "car", "--turning-radius", "3",
            "--reverse", "--footprint", "2,1,0.5", "--start", "10,5,0", "--goal", "50,5,3.1416",
            "--max-samples", "1500", "--seed", "1", "--json", "--plot", str(out)]  # fmt: skip
    assert main(args) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["planner"] == "car-corridor-rrt-star" and d["steering"] == "reeds-shepp"
    assert d["cost"] > 40
    assert out.stat().st_size > 1000


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--start", "10,5"], "--robot car needs --start X,Y,THETA"),
        (["--turning-radius", "0"], "turning-radius"),
        (["--start", "32.5,5,0"], "footprint at start"),
        (["--footprint", "2x1"], "cannot read footprint"),
    ],
)
def test_cli_bad_car_input_is_one_line(tmp_path, capsys, extra, message):
    from rpnn.cli import main

    np.save(tmp_path / "m.npy", _wall_map().occupancy)
    args = {"--map": str(tmp_path / "m.npy"), "--robot": "car", "--turning-radius": "3",
            "--start": "10,5,0", "--goal": "50,5,3.1"}  # fmt: skip
    for flag, value in zip(extra[::2], extra[1::2], strict=True):
        args[flag] = value
    try:
        code = main(["plan", *[x for kv in args.items() for x in kv]])
    except SystemExit as err:  # argparse's own errors
        code = err.code
    assert code == 2
    text = capsys.readouterr().err.strip()
    assert message in text and len(text.splitlines()) <= 2


def test_the_car_planner_refuses_the_radius_rule():
    from rpnn.planning import PlannerSpec, RadiusRule, RRTStarConfig

    planner = make_planner("car-rrt-star", PlannerSpec(rrt=RRTStarConfig(neighbours=RadiusRule())))
    with pytest.raises(ConfigError, match="k nearest under the steering metric"):
        planner.solve(_problem(False), np.random.default_rng(0))

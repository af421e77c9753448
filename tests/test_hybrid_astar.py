"""Hybrid A* (issue #27 item 1): the compiled search against its plain reference, known
answers, and the settings through the registry and the CLI.

The car contract (paths free under the plain checker, cost the curves' length, lower
bounds, seeds) runs over every ``se2`` row in ``tests/test_car_planners.py``; here the
planner's own behaviour.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from reference import hybrid_slow
from reference.footprint_slow import path_is_free_slow
from rpnn.api import plan
from rpnn.errors import ConfigError, UnreachableGoalError
from rpnn.geometry import steering as st
from rpnn.maps import GridMap
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.planners import make_planner, planner_entry
from rpnn.planning import Termination
from rpnn.planning import _hybrid_kernel as kernel
from rpnn.planning.hybrid_astar import (
    HybridAStar,
    HybridAStarConfig,
    holonomic_field,
    motion_primitives,
)
from test_car_planners import check_car_contract

FP = Footprint.rectangle(2.0, 1.0, 0.5)
TERM = Termination(epsilon=None, max_samples=20_000)


def _solve(problem, term=TERM, c_star=None, **cfg):
    return HybridAStar(HybridAStarConfig(**cfg)).solve(problem, termination=term, c_star=c_star)


def _small(reverse: bool) -> CarProblem:
    occ = np.zeros((24, 28), dtype=bool)
    occ[:16, 13] = True  # a wall, open below
    occ[20:, 20] = True
    return CarProblem(GridMap(occ), (5.0, 4.0, 0.3), (22.0, 5.0, -2.5), CarRobot(2.5, FP, reverse))


def _dead_end() -> tuple[GridMap, tuple, tuple]:
    """A corridor 3 cells wide, closed at its right end; the car faces the closed end."""
    occ = np.zeros((30, 40), dtype=bool)
    occ[10, 14:] = True
    occ[14, 14:] = True
    occ[10:15, 38:] = True
    return GridMap(occ), (34.0, 12.5, 0.0), (6.0, 12.5, math.pi)


# -------------------------------------------------------------- kernel vs reference


@pytest.mark.parametrize(
    ("reverse", "cfg"),
    [
        (False, dict(bins=16, primitive_length=1.6, expansion_interval=3, heuristic_weight=1.5,
                     goal_radius=3.0, max_analytic=12.0)),
        (True, dict(bins=24, primitive_length=1.5, expansion_interval=4, heuristic_weight=1.2,
                    goal_radius=2.0, max_analytic=10.0, reverse_penalty=1.5, switch_penalty=2.0)),
        (True, dict(bins=12, primitive_length=2.0, expansion_interval=2, heuristic_weight=1.0,
                    goal_radius=5.0, max_analytic=15.0, anytime=True)),
    ],
)  # fmt: skip
def test_kernel_expands_as_the_reference(reverse, cfg):
    problem = _small(reverse)
    planner = HybridAStar(HybridAStarConfig(**cfg))
    term = Termination(epsilon=None, max_samples=400)
    run = planner.search(problem, termination=term)
    s = run.state
    robot = problem.robot
    c = planner.config
    ref = hybrid_slow.hybrid_astar(
        problem.map.occupancy, robot.footprint.kernel_params(), problem.start, problem.goal,
        kind=run.kind, radius=robot.turning_radius, ds=robot.check_step, bins=c.bins,
        prims=motion_primitives(c.primitive_length, reverse), weight=c.heuristic_weight,
        goal_radius=c.goal_radius, max_analytic=c.max_analytic, interval=c.expansion_interval,
        reverse_penalty=c.reverse_penalty, switch_penalty=c.switch_penalty,
        offset=robot.footprint.offset, inscribed=robot.footprint.inscribed_radius,
        anytime=c.anytime,
        max_expansions=term.max_samples,
    )  # fmt: skip
    assert s.ints[kernel.EXPANSIONS] == len(ref["expanded"]) > 10
    assert s.n_nodes == len(ref["poses"])
    np.testing.assert_array_equal(s.nf[: s.n_nodes, :3], ref["poses"])
    np.testing.assert_array_equal(s.trace_cost[: s.ints[kernel.TRACE_LEN]], ref["trace"])
    res = planner.solve(problem, termination=term)
    assert res.solved and ref["path"] is not None
    np.testing.assert_array_equal(res.poses, ref["path"])
    assert res.cost == pytest.approx(ref["best_cost"], rel=1e-12)
    check_car_contract(res, problem)


def test_holonomic_field_is_the_reference_dijkstra():
    problem = _small(False)
    field, cell = holonomic_field(problem)
    keep = hybrid_slow.eroded_free(problem.map.occupancy, FP.inscribed_radius)
    ref = hybrid_slow.grid_field(keep, cell)
    np.testing.assert_allclose(field, ref, rtol=1e-12, atol=0)
    assert np.isinf(field).sum() == np.isinf(ref).sum() > 0  # the eroded walls


def test_a_primitive_arc_is_the_shortest_curve_between_its_ends():
    # what lets PlanResult.poses join consecutive nodes by their steering curve
    for radius, length in ((2.0, 1.5), (3.5, 2.5), (3.5, 10.9), (8.0, 3.0)):
        for reverse in (False, True):
            kind = st.REEDS_SHEPP if reverse else st.DUBINS
            for seg, v in motion_primitives(length, reverse):
                types = np.array([int(seg), -1, -1, -1, -1])
                lengths = np.array([v, 0, 0, 0, 0])
                end = st.pose_at(1.0, 2.0, 0.7, types, lengths, radius, abs(v))
                assert st.distance(kind, 1.0, 2.0, 0.7, *end, radius) == pytest.approx(
                    abs(v), rel=1e-12
                )


# ------------------------------------------------------------------- known answers


@pytest.mark.parametrize("reverse", [False, True])
def test_open_map_path_is_the_analytic_curve(reverse):
    robot = CarRobot(3.0, FP, reverse)
    problem = CarProblem(GridMap(np.zeros((40, 40), bool)), (6, 8, 0.4), (30, 28, -2.0), robot)
    res = _solve(problem, max_analytic=100.0)
    assert res.samples == 1 and res.vertices == 1
    np.testing.assert_array_equal(res.poses, [problem.start, problem.goal])
    kind = st.STEERING_KINDS[robot.steering]
    assert res.cost == pytest.approx(st.distance(kind, *problem.start, *problem.goal, 3.0))
    check_car_contract(res, problem)


@pytest.mark.parametrize("reverse", [False, True])
def test_a_wall_forces_a_detour(reverse):
    robot = CarRobot(3.0, FP, reverse)
    occ = np.zeros((48, 48), dtype=bool)
    occ[:36, 24] = True
    problem = CarProblem(GridMap(occ), (8.0, 8.0, 0.0), (40.0, 8.0, 0.0), robot)
    res = _solve(problem)
    assert res.solved and len(res.poses) > 3
    assert res.cost > math.hypot(16, 28) + math.hypot(15, 28)  # below the wall's end
    assert res.path_xy[:, 1].max() > 36  # around its end
    check_car_contract(res, problem)


def test_a_dead_end_needs_reverse():
    occ, start, goal = _dead_end()
    rs = CarProblem(occ, start, goal, CarRobot(3.0, FP, reverse=True))
    res = _solve(rs, bins=36)
    assert res.solved
    check_car_contract(res, rs)
    types = np.empty(st.MAX_SEGMENTS, dtype=np.int64)
    lengths = np.empty(st.MAX_SEGMENTS)
    backwards = 0.0
    for a, b in zip(res.poses[:-1], res.poses[1:], strict=True):
        st.shortest(st.REEDS_SHEPP, *a, *b, 3.0, types, lengths)
        backwards += -lengths[lengths < 0].sum()
    assert backwards > 10  # out of the corridor in reverse
    dubins = CarProblem(occ, start, goal, CarRobot(3.0, FP, reverse=False))
    res = _solve(dubins, bins=36)
    assert not res.solved and res.extras["exhausted"]  # no room to turn: the search ends


def test_unreachable_goal_is_the_specific_error():
    occ = np.zeros((40, 40), dtype=bool)
    occ[:, 20] = True
    occ[18:20, 20] = False  # a 2-cell gap
    robot = CarRobot(3.0, Footprint.rectangle(4.0, 3.0, 1.0))
    problem = CarProblem(GridMap(occ), (8.0, 8.0, 0.0), (32.0, 30.0, 0.0), robot)
    with pytest.raises(UnreachableGoalError, match="inscribed disc"):
        _solve(problem)
    with pytest.raises(UnreachableGoalError):
        plan(problem, "hybrid-a-star")


def test_a_pinch_point_is_unreachable_for_the_field():
    # 8-connected free cells (the problem check passes) that meet only at a corner
    occ = np.zeros((24, 24), dtype=bool)
    occ[:, 10:12] = True
    occ[10, 10] = occ[11, 11] = False
    occ[10, 11] = occ[11, 10] = True
    robot = CarRobot(2.0, Footprint.disc(0.3))
    problem = CarProblem(GridMap(occ), (4.0, 10.5, 0.0), (18.0, 11.5, 0.0), robot)
    with pytest.raises(UnreachableGoalError, match="centre cannot travel"):
        _solve(problem)


# --------------------------------------------------------------- stopping, anytime


def test_first_solution_by_default_and_anytime_improves():
    problem = _small(True)
    cfg = dict(
        max_analytic=40.0,
        goal_radius=3.0,
        heuristic_weight=4.0,
        primitive_length=2.0,
        expansion_interval=10,
        reverse_penalty=1.0,
    )  # greedy: a poor first solution
    first = _solve(problem, **cfg)
    more = _solve(problem, **cfg, anytime=True)
    assert len(first.trace_cost) == 1 and first.samples < more.samples
    assert more.trace_cost[0] == first.cost and more.cost < first.cost
    assert np.all(np.diff(more.trace_cost) < 0)
    check_car_contract(more, problem)
    # with a target the anytime search stops there, successful
    term = Termination(epsilon=0.0, max_samples=20_000)
    mid = 0.5 * (first.cost + more.cost)
    hit = _solve(problem, term, c_star=mid, **cfg, anytime=True)
    assert hit.success and hit.cost <= mid and hit.samples < more.samples


def test_expansions_are_the_sample_budget():
    problem = _small(False)
    res = _solve(problem, Termination(epsilon=None, max_samples=7), max_analytic=1.0,
                 goal_radius=0.5)  # fmt: skip
    assert res.samples == 7 and not res.solved and not res.extras["exhausted"]
    assert res.first_solution_samples is None and len(res.trace_cost) == 0


def test_record_tree_draws_the_primitives():
    problem = _small(True)
    res = HybridAStar().solve(problem, termination=TERM, record_tree=True)
    assert res.tree.shape == ((res.vertices - 1) * 6, 2, 2)


# ------------------------------------------------------------- registry and the CLI


def test_registry_settings_reach_the_config():
    entry = planner_entry("hybrid-a-star")
    assert entry.space == "se2" and entry.needs == "nothing"
    planner = make_planner("hybrid-a-star", bins=36, primitive_length=3.0, heuristic_weight=2,
                           expansion_interval=7, step=50, goal_radius=4, anytime=1,
                           reverse_penalty=2.0, switch_penalty=1.0)  # fmt: skip
    cfg = planner.config
    assert (cfg.bins, cfg.primitive_length, cfg.heuristic_weight, cfg.expansion_interval) == (
        36, 3.0, 2.0, 7)  # fmt: skip
    assert (cfg.max_analytic, cfg.goal_radius, cfg.anytime) == (50.0, 4.0, True)
    assert (cfg.reverse_penalty, cfg.switch_penalty) == (2.0, 1.0)
    default = make_planner("hybrid-a-star").config
    assert default == HybridAStarConfig() and default.max_analytic == math.inf
    for p in entry.params:
        if p.name != "step":  # 0: no limit
            assert float(getattr(default, p.name)) == p.default, p.name
    with pytest.raises(ConfigError, match="bins"):
        make_planner("hybrid-a-star", bins=2)
    with pytest.raises(ConfigError, match="takes no setting 'bias'"):
        make_planner("hybrid-a-star", bias=0.5)
    with pytest.raises(ConfigError, match="integer"):
        HybridAStarConfig(bins=36.5)


def test_a_primitive_of_half_a_turn_is_refused():
    with pytest.raises(ConfigError, match="half a circle"):
        _solve(_small(False), primitive_length=8.0)  # pi * 2.5 = 7.85


def test_cli_plans_with_hybrid_a_star(tmp_path, capsys):
    from rpnn.cli import main

    occ = np.zeros((64, 64), dtype=bool)
    occ[:48, 32] = True
    np.save(tmp_path / "m.npy", occ)
    args = ["plan", "--map", str(tmp_path / "m.npy"), "--robot", "car", "--turning-radius", "3",
            "--footprint", "2,1,0.5", "--start", "10,5,0", "--goal", "50,5,3.1416",
            "--planner", "hybrid-a-star", "--json"]  # fmt: skip
    assert main(args) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["planner"] == "hybrid-a-star" and d["steering"] == "dubins" and d["cost"] > 80
    poses = np.array(d["poses"])
    problem = CarProblem(GridMap(occ), (10, 5, 0), (50, 5, 3.1416), CarRobot(3.0, FP))
    dense = np.concatenate([st.steering_path("dubins", a, b, 3.0).poses(problem.robot.check_step)
                            for a, b in zip(poses[:-1], poses[1:], strict=True)])  # fmt: skip
    assert path_is_free_slow(occ, FP, dense)

"""What each endpoint computes, as plain functions of validated input (no web framework):
the app (:mod:`rpnn.serve.app`) runs them off the event loop.

Each returns a JSON-ready dict and raises an :class:`rpnn.errors.RpnnError` with a
fix-it message for bad input.
"""

from __future__ import annotations

import io
import math
import threading

import numpy as np
from PIL import Image

from rpnn.api import PlanSettings, plan
from rpnn.errors import ConfigError, InvalidProblemError, UnreachableGoalError
from rpnn.geometry.footprint import straight_is_free_exact
from rpnn.guided import Guidance
from rpnn.maps.families import FAMILIES, MIN_SIDE, generate_map, sample_problem
from rpnn.maps.families.parking import bay_poses
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.io import render_problem_rgb
from rpnn.maps.io.car_path import car_path_samples
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.oracle import default_region_radius, region_mask, resolve_c_star, shortest_path
from rpnn.planners import PLANNERS, make_planner, planner_entry
from rpnn.planning import Termination
from rpnn.planning.car import TREE_CHORDS, check_car_problem
from rpnn.serve.codec import (
    check_side,
    decode_map,
    encode_map,
    encode_mask,
    encode_probabilities,
    read_upload,
)
from rpnn.serve.config import ServeConfig
from rpnn.serve.schemas import (
    FootprintIn,
    GenerateIn,
    OracleIn,
    PlanIn,
    PredictIn,
    ProblemIn,
    RobotIn,
)

__all__ = [
    "families",
    "generate",
    "oracle",
    "planners",
    "plan_run",
    "predict",
    "problem_of",
    "problem_png",
    "robot_of",
    "upload",
]

# A loaded model runs one input at a time (an OpenVINO infer request per input shape is
# not re-entrant), so the runs that predict take turns; the others run concurrently.
_MODEL_LOCK = threading.Lock()
_TREE_DECIMALS = 3  # a thousandth of a cell is below a pixel at any zoom
# A car's tree travels as chords of its curves (TREE_CHORDS per edge); beyond this many
# segments the chords are merged, down to one straight parent-child segment per edge.
_TREE_SEGMENTS = 30_000
# The dense poses of a car's path: at most this spacing (cells), and at most about this
# many poses (longer paths get a wider spacing).
_POSE_SPACING = 0.5
_MAX_POSES = 1500
_CAR_ATTEMPTS = 60  # sampled problems tried for a car's start and goal poses
_HEADINGS = 16  # headings tried at a sampled position (1/16 turns)


def planners() -> list[dict]:
    """Every planner of the registry, read at request time: ``name``, ``space``
    (``"r2"``: a point robot, ``"se2"``: a car), ``neural``, ``model``, ``needs_region``
    and the entry's own description (``needs``, ``sampler``, ``extra``, ``summary``,
    ``params``)."""
    return [
        {**e.describe(), "neural": e.needs_model, "needs_region": e.needs_region}
        for e in PLANNERS.values()
    ]


def families() -> list[str]:
    """Every map family of the registry, in its order."""
    return list(FAMILIES)


def robot_of(body: RobotIn | None) -> CarRobot | None:
    """The car of a request's ``robot`` (``None``: a point robot).

    Raises
    ------
    ConfigError
        A car without a turning radius, a point with car settings, a bad footprint or
        radius (the library's messages).
    """
    if body is None or body.kind == "point":
        if body is not None and (
            body.turning_radius is not None or body.footprint is not None or body.reverse
        ):
            raise ConfigError(
                "a point robot has no turning radius, footprint or reverse; give robot kind "
                "'car' to plan for a car"
            )
        return None
    if body.turning_radius is None:
        raise ConfigError(
            "a car needs a turning_radius (cells, > 0), as rpnn plan --turning-radius"
        )
    if body.footprint is None:  # the library's car, rpnn plan --footprint's default
        return CarRobot(body.turning_radius, reverse=body.reverse)
    return CarRobot(body.turning_radius, _footprint(body.footprint), reverse=body.reverse)


def _footprint(fp: FootprintIn | str) -> Footprint:
    if isinstance(fp, str):
        return Footprint.parse(fp)
    if fp.kind == "disc":
        if fp.radius is not None and fp.length is None and fp.width is None:
            return Footprint.disc(fp.radius, fp.offset)
        if fp.radius is None and fp.length is not None:  # Footprint.describe()'s form
            width = fp.length if fp.width is None else fp.width
            return Footprint("disc", fp.length, width, fp.offset)
        raise ConfigError(
            "a disc footprint takes a radius, or its diameter as length (== width), not both"
        )
    if fp.radius is not None or fp.length is None or fp.width is None:
        raise ConfigError("a rectangle footprint takes a length and a width (cells), no radius")
    return Footprint.rectangle(fp.length, fp.width, fp.offset)


def problem_of(body: ProblemIn, config: ServeConfig) -> PlanningProblem | CarProblem:
    """The planning problem of a request body (start and goal checked): a
    :class:`CarProblem` when its robot is a car, else a :class:`PlanningProblem`."""
    m = body.map
    gridmap = decode_map(m.height, m.width, m.bits, config.max_side)
    robot = robot_of(body.robot)
    want = 2 if robot is None else 3
    for name, value in (("start", body.start), ("goal", body.goal)):
        if len(value) != want:
            raise InvalidProblemError(
                f"a car's {name} is a pose (x, y, theta), theta in radians, got (x, y)"
                if robot is not None
                else f"a point robot's {name} is (x, y), got a pose (x, y, theta); give a "
                "robot of kind 'car' to plan for a car"
            )
    if robot is None:
        return PlanningProblem(gridmap, body.start, body.goal)
    return CarProblem(gridmap, body.start, body.goal, robot)


def _point_problem(body: ProblemIn, config: ServeConfig, what: str) -> PlanningProblem:
    problem = problem_of(body, config)
    if isinstance(problem, CarProblem):
        raise ConfigError(
            f"{what} is for a point robot; send the problem without its car robot and with "
            "(x, y) points (a car's reference point: its optimum is a lower bound of the car's)"
        )
    return problem


def _problem_json(gridmap: GridMap, problem: PlanningProblem | CarProblem | None) -> dict:
    if isinstance(problem, CarProblem):
        return {"map": encode_map(gridmap), "start": list(problem.start),
                "goal": list(problem.goal), "robot": problem.robot.describe()}  # fmt: skip
    return {
        "map": encode_map(gridmap),
        "start": None if problem is None else list(problem.start_xy),
        "goal": None if problem is None else list(problem.goal_xy),
    }


def generate(body: GenerateIn, config: ServeConfig) -> dict:
    """A map of ``body.family`` and a sampled problem, both from ``seed``: points, or for
    a car robot poses where it fits (:func:`_car_problem`; the map is the same)."""
    if body.family not in FAMILIES:
        raise ConfigError(f"unknown map family {body.family!r}; valid: {', '.join(FAMILIES)}")
    check_side(body.height, body.width, config.max_side)
    if min(body.height, body.width) < MIN_SIDE:
        raise ConfigError(f"generated maps need sides of at least {MIN_SIDE} cells")
    robot = robot_of(body.robot)
    rng = np.random.default_rng(body.seed)  # one generator for map and problem, as rpnn demo
    gridmap = generate_map(body.family, (body.height, body.width), rng)
    if robot is not None:
        return _problem_json(gridmap, _car_problem(gridmap, robot, body.family, rng))
    return _problem_json(gridmap, sample_problem(gridmap, rng))


def _car_problem(gridmap: GridMap, robot: CarRobot, family: str, rng) -> CarProblem:
    """Start and goal poses for ``robot``: the positions of :func:`sample_problem`, each
    with the first heading (from the one facing the other position, in 1/16 turns) at
    which the footprint is free and the car can drive straight out of the start and into
    the goal over one turning radius (so that a forward-only car is not born facing a
    wall: the rule of the car problem sets, rpnn.evaluation.car_sets). On a ``parking``
    map the goal is a free bay (:func:`~rpnn.maps.families.parking.bay_poses`)."""
    occ = gridmap.occupancy
    fp = robot.footprint.kernel_params()
    bays = []
    if family == "parking":
        bays = [tuple(map(float, b)) for b in bay_poses(occ, robot.footprint.length)]
        bays = [b for b in bays if _drivable(occ, fp, robot, b, -1.0)]
    for _ in range(_CAR_ATTEMPTS):
        try:
            points = sample_problem(gridmap, rng)
        except InvalidProblemError:
            continue
        goal = bays[int(rng.integers(len(bays)))] if bays else None
        goal = goal or _heading(occ, fp, robot, points.goal_xy, points.start_xy, -1.0)
        start = goal and _heading(occ, fp, robot, points.start_xy, goal[:2], 1.0)
        if start is None:
            continue
        try:
            problem = CarProblem(gridmap, start, goal, robot)
            check_car_problem(problem)
        except (InvalidProblemError, UnreachableGoalError):
            continue
        return problem
    raise InvalidProblemError(
        f"found no start and goal poses where this car fits on the map in {_CAR_ATTEMPTS} "
        "tries; use a smaller footprint or turning radius, a larger map, or another seed"
    )


def _heading(occ, fp, robot: CarRobot, xy, toward, sign: float):
    """The pose at ``xy`` with the first drivable heading from the one towards ``toward``
    (``sign`` +1: the start, facing it; -1: the goal, arriving from it)."""
    base = math.atan2(toward[1] - xy[1], toward[0] - xy[0])
    if sign < 0:
        base += math.pi
    for k in sorted(range(_HEADINGS), key=lambda k: min(k, _HEADINGS - k)):
        pose = (float(xy[0]), float(xy[1]), base + 2.0 * math.pi * k / _HEADINGS)
        if _drivable(occ, fp, robot, pose, sign):
            return pose
    return None


def _drivable(occ, fp, robot: CarRobot, pose, sign: float) -> bool:
    """Whether the footprint is free at ``pose`` and along a straight run of one turning
    radius ahead of it (``sign`` +1) or behind it (-1); either, for a car that reverses."""
    return _straight_free(occ, fp, robot, pose, sign) or (
        robot.reverse and _straight_free(occ, fp, robot, pose, -sign)
    )


def _straight_free(occ, fp, robot: CarRobot, pose, sign: float) -> bool:
    return straight_is_free_exact(occ, fp, *pose, sign * robot.turning_radius, robot.check_step)


def upload(map_name, map_data, scen_name, scen_data, index, config: ServeConfig) -> dict:
    """An uploaded ``.png`` / ``.map`` (with an optional ``.scen`` and index)."""
    gridmap, problem = read_upload(
        map_name, map_data, max_side=config.max_side, scen_name=scen_name, scen_data=scen_data,
        index=index,
    )  # fmt: skip
    return _problem_json(gridmap, problem)


def oracle(body: OracleIn, config: ServeConfig) -> dict:
    """The exact optimal path of a point robot: ``cost``, ``path``, ``time_s``,
    ``expanded``."""
    return shortest_path(_point_problem(body.problem, config, "the exact optimum")).to_dict()


def plan_run(body: PlanIn, config: ServeConfig) -> dict:
    """One run of :func:`rpnn.api.plan`: :meth:`PlanResult.to_dict`'s keys, plus
    ``c_star``, ``epsilon`` (the run met ``(1 + epsilon) c*`` when ``success``),
    ``cost_ratio``, ``tree`` (``[[[x0, y0], [x1, y1]], ...]`` or ``None``),
    ``tree_chords`` (segments per tree edge: 1 for a point planner, a car RRT*'s curves
    as up to :data:`~rpnn.planning.car.TREE_CHORDS` chords; ``None`` when not known),
    ``region`` (the mask sampled from, as a map: a neural planner's, or the one given by
    ``body.region``; else ``None``), ``robot`` (``{"kind": "point"}`` or the car's
    :meth:`CarRobot.describe`) and ``car_path`` (a car's solved path: ``poses`` ``[[x, y,
    theta], ...]`` along its curves every ``spacing`` cells or less, ``direction`` (1
    forward, -1 reverse), ``s`` (arc length), ``length``; else ``None``)."""
    entry = planner_entry(body.planner)
    if body.max_samples > config.max_samples:
        raise ConfigError(
            f"max_samples {body.max_samples} is above this server's limit "
            f"{config.max_samples} (rpnn serve --max-samples)"
        )
    problem = problem_of(body.problem, config)
    car = isinstance(problem, CarProblem)
    if car:  # no exact optimum: a given c_ref, or none (the whole budget runs)
        c_star = body.c_star
    else:
        c_star = resolve_c_star("auto" if body.c_star is None else body.c_star, problem)
    time_limit = min(body.time_limit or config.max_time_s, config.max_time_s)
    region = _region(body.region, problem)
    own = {"region": region} if region is not None else {}
    if entry.takes("bias"):  # the page sends b_h for every planner; only some take it
        own["bias"] = body.bias
    settings = PlanSettings(
        termination=Termination(body.epsilon, body.max_samples, time_limit),
        guidance=Guidance(mode=body.guidance) if entry.needs_model else None,
        planner=own, c_star=c_star, record_tree=body.tree,
    )  # fmt: skip
    if entry.needs_model:
        with _MODEL_LOCK:
            result = plan(problem, body.planner, seed=body.seed, settings=settings)
    else:
        result = plan(problem, body.planner, seed=body.seed, settings=settings)
    record = result.to_dict()
    record["c_star"] = c_star
    record["epsilon"] = body.epsilon
    record["cost_ratio"] = result.cost / c_star if result.solved and c_star else None
    tree, record["tree_chords"] = _tree(result, car)
    record["tree"] = None if tree is None else np.round(tree, _TREE_DECIMALS).tolist()
    sampled = result.region if result.region is not None else region
    record["region"] = None if sampled is None else encode_mask(sampled)
    record["robot"] = problem.robot.describe() if car else {"kind": "point"}
    record["car_path"] = _car_path(result, problem.robot) if car else None
    return record


def _tree(result, car: bool) -> tuple[np.ndarray | None, int | None]:
    """The tree's segments and how many each edge has (see :func:`plan_run`)."""
    tree = result.tree
    if tree is None or not car:
        return tree, 1
    edges = result.vertices - 1
    if edges < 1 or len(tree) != edges * TREE_CHORDS:
        return tree, None  # another car planner's own layout: sent as it is
    chords = TREE_CHORDS
    while chords > 1 and edges * chords > _TREE_SEGMENTS:
        chords = max(d for d in range(1, chords) if TREE_CHORDS % d == 0)
    if chords < TREE_CHORDS:  # each merged segment runs from its first chord's start
        m = TREE_CHORDS // chords  # to its last chord's end, on the curve
        per_edge = tree.reshape(edges, TREE_CHORDS, 2, 2)
        tree = np.stack([per_edge[:, ::m, 0], per_edge[:, m - 1 :: m, 1]], axis=2)
        tree = tree.reshape(-1, 2, 2)
    return tree, chords


def _car_path(result, robot: CarRobot) -> dict | None:
    """A solved car path's poses along its curves, for drawing footprints."""
    if result.poses is None or len(result.poses) < 2 or not result.solved:
        return None
    spacing = max(_POSE_SPACING, result.cost / _MAX_POSES)
    sampled = car_path_samples(result.poses, robot, spacing)
    return {
        "spacing": spacing,
        "length": sampled.meta["length"],
        "poses": np.column_stack([sampled.x, sampled.y, sampled.theta]).tolist(),
        "direction": sampled.direction.tolist(),
        "s": sampled.s.tolist(),
    }


def _region(kind: str, problem: PlanningProblem) -> np.ndarray | None:
    """The region a run is given: none, or the exact label (free cells near the optimal
    path, the training target)."""
    if kind == "none":
        return None
    if isinstance(problem, CarProblem):
        raise ConfigError(
            "region 'optimal' is the point robot's training label; a car planner takes "
            "region 'none'"
        )
    occ = problem.map.occupancy
    return region_mask(occ, shortest_path(problem).path_xy, default_region_radius(occ.shape))


def predict(body: PredictIn, config: ServeConfig) -> dict:
    """The region probabilities of a neural planner's model (the heat map)."""
    if not planner_entry(body.planner).needs_model:
        neural = [n for n, e in PLANNERS.items() if e.needs_model]
        raise ConfigError(f"{body.planner!r} predicts no region; use one of: {', '.join(neural)}")
    entry = planner_entry(body.planner)
    problem = problem_of(body.problem, config)
    car = isinstance(problem, CarProblem)
    if car != (entry.space == "se2"):
        kind = {True: "a car", False: "a point robot"}
        raise ConfigError(
            f"{body.planner!r} predicts regions for {kind[entry.space == 'se2']}; this problem "
            f"is for {kind[car]}: pick a planner of space {'se2' if car else 'r2'} "
            "(GET /api/planners)"
        )
    planner = make_planner(body.planner)
    with _MODEL_LOCK:
        prob, seconds = planner.predict_probabilities(problem)
        load = planner.load().load_time_s
    return {
        "planner": body.planner,
        "model": planner_entry(body.planner).model,
        "probabilities": encode_probabilities(prob),
        "inference_time_s": seconds,
        "load_time_s": load,
    }


def problem_png(body: ProblemIn, config: ServeConfig) -> bytes:
    """The problem as the paper's RGB PNG (:func:`rpnn.maps.io.render_problem_rgb`),
    which the page and ``rpnn plan --map`` read back."""
    rgb = render_problem_rgb(_point_problem(body, config, "the problem PNG"))
    out = io.BytesIO()
    Image.fromarray(rgb).save(out, format="PNG")
    return out.getvalue()

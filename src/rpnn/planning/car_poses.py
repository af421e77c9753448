"""Drawing a car problem's start and goal poses on a map: the rule the car sets and the
SE(2) dataset share (:func:`draw_car_poses`).

A pose is drawn uniformly (position in the map, heading in ``[-pi, pi)``) until the
footprint grown by ``clearance`` cells on every side is free
(:func:`~rpnn.geometry.footprint.pose_is_free_exact`) and the car can drive straight ahead
out of the start, and straight into the goal, over ``straight`` cells with its footprint
free; on ``parking`` maps the goal is a free parking bay
(:func:`~rpnn.maps.families.parking.bay_poses`, so nose in). Start and goal positions lie
at least ``min_distance`` cells apart, and the pair must pass
:func:`~rpnn.planning.car.check_car_problem` (joined in the free space eroded by the
footprint's inscribed disc).
"""

from __future__ import annotations

import math

import numpy as np

from rpnn.errors import InvalidProblemError, UnreachableGoalError
from rpnn.maps.grid import GridMap
from rpnn.maps.poses import CarProblem, CarRobot, Footprint

__all__ = ["DISCONNECTED", "NO_POSES", "draw_car_poses", "grown_footprint"]

NO_POSES = "no free pose pair"
DISCONNECTED = "start and goal disconnected (eroded free space)"


def grown_footprint(fp: Footprint, margin: float) -> np.ndarray:
    """Kernel parameters of ``fp`` grown by ``margin`` cells on every side."""
    if margin <= 0:
        return fp.kernel_params()
    if fp.kind == "disc":
        return Footprint.disc(fp.radius + margin, fp.offset).kernel_params()
    return Footprint.rectangle(
        fp.length + 2 * margin, fp.width + 2 * margin, fp.offset
    ).kernel_params()


def draw_car_poses(
    grid: GridMap,
    family: str,
    robot: CarRobot,
    rng: np.random.Generator,
    *,
    clearance: float,
    straight: float,
    min_distance: float,
    pose_attempts: int = 4000,
) -> tuple[CarProblem | None, str | None]:
    """Draw a start and a goal pose for ``robot`` on ``grid`` (the module's rule).

    Parameters
    ----------
    grid : GridMap
    family : str
        The map's family (``"parking"`` puts the goal in a bay).
    robot : CarRobot
    rng : numpy.random.Generator
        The only source of randomness (same stream, same poses).
    clearance : float
        Free margin around the footprint at a drawn pose (cells).
    straight : float
        Straight run out of the start and into the goal (cells).
    min_distance : float
        Least distance between the start and goal positions (cells).
    pose_attempts : int
        Draws per pose before giving up.

    Returns
    -------
    (CarProblem or None, str or None)
        The problem, or ``None`` and the reason (:data:`NO_POSES`, :data:`DISCONNECTED`).
    """
    from rpnn.geometry.footprint import pose_is_free_exact, straight_is_free_exact
    from rpnn.maps.families.parking import bay_poses
    from rpnn.planning.car import check_car_problem

    occ = grid.occupancy
    h, w = occ.shape
    fp = robot.footprint.kernel_params()
    roomy = grown_footprint(robot.footprint, clearance)
    ds = robot.check_step

    def straight_free(pose, sign: float) -> bool:
        # the car leaves the start (sign +1) / enters the goal (sign -1) along a straight
        return straight_is_free_exact(occ, fp, *pose, sign * straight, ds)

    def free_pose(sign: float):
        for _ in range(pose_attempts):
            x, y = rng.uniform(0.0, (w, h)) if h != w else rng.uniform(0.0, w, 2)
            th = rng.uniform(-math.pi, math.pi)
            if (
                not occ[int(y), int(x)]
                and pose_is_free_exact(occ, roomy, x, y, th)
                and straight_free((x, y, th), sign)
            ):
                return float(x), float(y), float(th)
        return None

    goal = None
    if family == "parking":
        bays = [tuple(map(float, b)) for b in bay_poses(occ, robot.footprint.length)]
        bays = [b for b in bays if pose_is_free_exact(occ, fp, *b) and straight_free(b, -1.0)]
        if bays:
            goal = bays[int(rng.integers(len(bays)))]
    goal = goal or free_pose(-1.0)
    start = None
    for _ in range(50):
        if goal is None:
            break
        s = free_pose(1.0)
        if s is not None and math.hypot(s[0] - goal[0], s[1] - goal[1]) >= min_distance:
            start = s
            break
    if start is None or goal is None:
        return None, NO_POSES
    try:
        problem = CarProblem(grid, start, goal, robot)
    except InvalidProblemError:
        return None, NO_POSES
    try:
        check_car_problem(problem)
    except UnreachableGoalError:
        return None, DISCONNECTED
    return problem, None

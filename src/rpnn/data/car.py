"""SE(2) car samples for a dataset (issue #28): poses, a robot, and a swept-region label.

The generator (:mod:`rpnn.data.generate`) calls :func:`make_car_sample` for a dataset
whose :class:`~rpnn.data.layout.GenerationConfig` has a ``car``
(:class:`~rpnn.data.layout.CarSpec`). Sample ``i`` is deterministic from
``(seed, i)``: its family is ``families[i % F]``, its steering
``steerings[(i // F) % S]``, its turning radius, map and poses come from the sample's
generator in that order. A map whose poses cannot be drawn, or whose label path is not
found, is replaced by a fresh map of the same family from the same generator (up to
:data:`MAP_ATTEMPTS` times).

The label rule (:func:`car_region`, one rule for every family): the cells the footprint
sweeps along the label path (:meth:`rpnn.maps.poses.CarRobot.swept_cells` at the robot's
check step), widened by a disc of ``region_radius`` cells, cut to free cells. The label
path is Hybrid A*'s (:class:`rpnn.planning.hybrid_astar.HybridAStar`) with heuristic
weight ``CarSpec.label_weight`` and an expansion cap of :data:`LABEL_EXPANSIONS`, no
clock: at weight 1.0 it cost 1.000 ``c_ref`` (median; p90 1.045) on the 260 car-set
problems, solved 259 of them, and its swept region's IoU with the ``c_ref`` path's is 0.52,
0.75 after widening both by 2 cells (BENCHMARKS.md, "Car-like robots", label reference).
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy import ndimage

from rpnn.data.layout import CarSpec, GenerationConfig
from rpnn.errors import DatasetError, InvalidMapError, UnreachableGoalError
from rpnn.maps.poses import CarRobot, Footprint

__all__ = ["LABEL_EXPANSIONS", "MAP_ATTEMPTS", "car_region", "car_robot", "make_car_sample"]

#: Maps tried per sample before generation fails.
MAP_ATTEMPTS = 100
#: Hybrid A*'s expansion cap for a label path (on the 260 car-set problems its solved
#: searches took 1 490 expansions median, 40 000 at p99, 92 000 at most: a cap of 50 000
#: loses about 1 % of solvable problems, replaced by fresh maps, and bounds the cost of the
#: many unsolvable ones, e.g. floorplan doors too narrow to turn through).
LABEL_EXPANSIONS = 50_000


def _disc(radius: float) -> np.ndarray:
    k = int(math.floor(radius))
    yy, xx = np.mgrid[-k : k + 1, -k : k + 1]
    return xx * xx + yy * yy <= radius * radius + 1e-9


def car_region(robot: CarRobot, poses: np.ndarray, occupancy: np.ndarray, widen: float):
    """The label rule: the footprint's swept cells along ``poses``, widened, cut to free.

    Parameters
    ----------
    robot : CarRobot
    poses : ndarray of shape (N, 3)
        Waypoints ``(x, y, theta)`` joined by ``robot``'s steering curves.
    occupancy : ndarray of shape (H, W), bool
    widen : float
        Radius of the widening disc, cells (0: the swept cells alone).

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    occ = np.asarray(occupancy, dtype=bool)
    swept = robot.swept_cells(poses, occ.shape)
    if widen >= 1:
        swept = ndimage.binary_dilation(swept, _disc(widen))
    return swept & ~occ


def car_robot(spec: CarSpec, radius: float, steering: str) -> CarRobot:
    """The dataset's robot with a sample's turning radius and steering."""
    return CarRobot(float(radius), Footprint.parse(spec.footprint), reverse=steering != "dubins")


def make_car_sample(index: int, config: GenerationConfig, seed: int) -> dict:
    """Generate car sample ``index`` (see the module docstring).

    Returns
    -------
    dict
        ``seed, family, occupancy (H, W) bool, start_xy (3,), goal_xy (3,)`` (poses),
        ``cost`` (the label path's length), ``path_xy (N, 3)`` (its waypoints),
        ``region (H, W) bool``, ``radius``, ``reverse``, ``oracle_time_s`` (the label
        search), ``total_time_s``.
    """
    from rpnn.maps.families import generate_map
    from rpnn.planning import Termination
    from rpnn.planning.car_poses import draw_car_poses
    from rpnn.planning.cspace import clear_cspace_cache
    from rpnn.planning.hybrid_astar import HybridAStar, HybridAStarConfig

    t0 = time.perf_counter()
    spec = config.car
    n_fam = len(config.families)
    family = config.families[index % n_fam]
    steering = spec.steerings[(index // n_fam) % len(spec.steerings)]
    rng = np.random.default_rng(seed)
    radius = float(rng.uniform(*spec.radius_range))
    robot = car_robot(spec, radius, steering)
    side = max(config.size)
    planner = HybridAStar(HybridAStarConfig(heuristic_weight=spec.label_weight))
    term = Termination(epsilon=None, max_samples=LABEL_EXPANSIONS)
    for _ in range(MAP_ATTEMPTS):
        try:
            grid = generate_map(family, config.size, rng)
        except InvalidMapError:
            continue
        problem, _reason = draw_car_poses(
            grid, family, robot, rng, clearance=spec.clearance,
            straight=radius if spec.straight is None else spec.straight,
            min_distance=config.min_distance_fraction * side,
        )  # fmt: skip
        if problem is None:
            continue
        ts = time.perf_counter()
        try:
            res = planner.solve(problem, termination=term)
        except UnreachableGoalError:
            continue
        finally:
            clear_cspace_cache()  # one map per sample: keep the worker's memory flat
        search_s = time.perf_counter() - ts
        if not res.solved:
            continue
        poses = np.asarray(res.poses, dtype=np.float64)
        region = car_region(robot, poses, grid.occupancy, config.region_radius)
        return {
            "seed": seed,
            "family": family,
            "occupancy": grid.occupancy,
            "start_xy": np.asarray(problem.start, dtype=np.float64),
            "goal_xy": np.asarray(problem.goal, dtype=np.float64),
            "cost": float(res.cost),
            "path_xy": poses,
            "region": region,
            "radius": radius,
            "reverse": robot.reverse,
            "oracle_time_s": search_s,
            "total_time_s": time.perf_counter() - t0,
        }
    raise DatasetError(
        f"family {family!r} gave no car problem with a label path in {MAP_ATTEMPTS} maps "
        f"(sample {index}, size {config.size}); lower min_distance_fraction or the radius"
    )

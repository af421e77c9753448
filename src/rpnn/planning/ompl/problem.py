"""Our planning problem posed to OMPL: state space, validity checks, goal and objective.

What is posed and why is explained in :mod:`rpnn.planning.ompl.adapter` ("The same
problem", "The goal", "Termination"); this module builds the OMPL objects.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rpnn.planning.ompl.bindings import bindings
from rpnn.planning.ompl.callbacks import CallbackStats, callback_classes, state_checker

__all__ = ["OmplProblem", "pose_problem"]


@dataclass(eq=False)
class OmplProblem:
    """The OMPL objects of one run; holding them keeps alive every Python object OMPL
    calls back into while it plans.

    Attributes
    ----------
    si : ob.SpaceInformation
    pdef : ob.ProblemDefinition
    bit_parents : dict or None
        BIT*'s free motions ``(x2, y2) -> (x1, y1)`` as the motion validator records them
        (``None`` for the other planners).
    keep : tuple
        The state space, motion validator, goal and states, which OMPL refers to.
    """

    si: object
    pdef: object
    bit_parents: dict | None
    keep: tuple


def pose_problem(occ: np.ndarray, start: np.ndarray, goal: np.ndarray, goal_radius: float,
                 target: float, stats: CallbackStats, *, batched: bool) -> OmplProblem:  # fmt: skip
    """Pose the problem on ``occ`` to OMPL (call after seeding OMPL's generators).

    Parameters
    ----------
    occ : ndarray of shape (H, W), bool
        The grid to plan on (the region variant's already).
    start, goal : ndarray of shape (2,), float64
    goal_radius : float
    target : float
        The target cost (``inf``: none); the objective gets a cost threshold from it.
    stats : CallbackStats
        Where the callbacks count and time themselves.
    batched : bool
        BIT*: the goal is the exact goal state, the threshold the complete path's cost, and
        the motion validator records the free motions.

    Returns
    -------
    OmplProblem
    """
    ob, _, _ = bindings()
    motion_validator_cls, goal_cls = callback_classes()
    h, w = occ.shape
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, 0.0)
    bounds.setHigh(0, float(w))
    bounds.setLow(1, 0.0)
    bounds.setHigh(1, float(h))
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(state_checker(occ, stats))
    bit_parents: dict | None = {} if batched else None
    motion_validator = motion_validator_cls(si, occ, stats, bit_parents)
    si.setMotionValidator(motion_validator)
    si.setup()

    start_state = space.allocState()
    start_state[0], start_state[1] = float(start[0]), float(start[1])
    pdef = ob.ProblemDefinition(si)
    pdef.addStartState(start_state)
    states = [start_state]
    if batched:
        goal_state = space.allocState()
        goal_state[0], goal_state[1] = float(goal[0]), float(goal[1])
        states.append(goal_state)
        goal_region = ob.GoalState(si)
        goal_region.setState(goal_state)
        goal_region.setThreshold(goal_radius)
    else:
        goal_region = goal_cls(si, occ, goal, goal_radius, stats)
    pdef.setGoal(goal_region)
    objective = ob.PathLengthOptimizationObjective(si)
    if np.isfinite(target):
        # RRT*'s cost stops at a goal vertex, up to goal_radius short of the exact goal
        slack = 0.0 if batched else goal_radius
        objective.setCostThreshold(ob.Cost(max(target - slack, 0.0)))
    pdef.setOptimizationObjective(objective)
    keep = (space, bounds, motion_validator, goal_region, objective, *states)
    return OmplProblem(si=si, pdef=pdef, bit_parents=bit_parents, keep=keep)

"""rpnn: neural-network-guided optimal path planning (RPNN-RRT*).

The package implements the method of "Neural-Network-Driven Method for Optimal Path
Planning via High-Accuracy Region Prediction": exact optimal paths (the oracle), region
labels, the CEMP map families and dataset, the region-prediction networks (with bundled
weights, :mod:`rpnn.weights`) and the RRT* planners. One call plans a path:

>>> import numpy as np
>>> import rpnn
>>> occupancy = np.zeros((64, 64), dtype=bool)
>>> occupancy[10:54, 30:34] = True  # a wall to go round
>>> problem = rpnn.PlanningProblem(rpnn.GridMap(occupancy), (5.5, 32.5), (60.5, 32.5))
>>> result = rpnn.plan(problem, "rrt-star", seed=0)
>>> result.success, round(result.cost / rpnn.shortest_path(problem).cost, 2) <= 1.03
(True, True)

A map file with its start and goal loads with ``rpnn.load_problem(path, start_xy=...,
goal_xy=...)``; ``rpnn.plan(problem, "rpnn-rrt-star")`` plans with the bundled model.

Every name below loads on first use, so ``import rpnn`` costs almost nothing and
``rpnn.plan`` with a planner that needs no model never loads torch.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

__all__ = [
    "GridMap",
    "Guidance",
    "PlanSettings",
    "PlanningProblem",
    "RpnnError",
    "Termination",
    "__version__",
    "load_predictor",
    "load_problem",
    "plan",
    "predict_region",
    "shortest_path",
]

# name -> the module that defines it.
_LAZY = {
    "GridMap": "rpnn.maps.grid",
    "Guidance": "rpnn.guided",
    "PlanSettings": "rpnn.api",
    "Termination": "rpnn.planning.termination",
    "PlanningProblem": "rpnn.maps.grid",
    "RpnnError": "rpnn.errors",
    "__version__": "rpnn.version",
    "load_predictor": "rpnn.inference",
    "load_problem": "rpnn.maps.io",
    "plan": "rpnn.api",
    "predict_region": "rpnn.inference",
    "shortest_path": "rpnn.oracle",
}

if TYPE_CHECKING:
    from rpnn.api import PlanSettings, plan
    from rpnn.errors import RpnnError
    from rpnn.guided import Guidance
    from rpnn.inference import load_predictor, predict_region
    from rpnn.maps.grid import GridMap, PlanningProblem
    from rpnn.maps.io import load_problem
    from rpnn.oracle import shortest_path
    from rpnn.planning.termination import Termination
    from rpnn.version import __version__


def __getattr__(name: str):
    if name not in _LAZY:
        raise AttributeError(f"module 'rpnn' has no attribute {name!r}")
    value = getattr(importlib.import_module(_LAZY[name]), name)
    globals()[name] = value  # later lookups skip __getattr__
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})

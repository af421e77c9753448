"""rpnn: neural-network-guided optimal path planning (RPNN-RRT*).

The package implements the method of "Neural-Network-Driven Method for Optimal Path
Planning via High-Accuracy Region Prediction": exact optimal paths (the oracle), region
labels, the CEMP map families and dataset, the region-prediction networks (with bundled
weights, :mod:`rpnn.weights`) and the RRT* planners. One call plans a path:
``rpnn.plan(problem, "rpnn-rrt-star")`` (:func:`rpnn.api.plan`).
"""

from rpnn.errors import RpnnError
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.version import __version__

__all__ = ["GridMap", "PlanningProblem", "RpnnError", "__version__", "plan", "predict_region"]


def __getattr__(name: str):
    # torch loads only when a model is used, so `rpnn plan` and the oracle stay fast.
    if name == "predict_region":
        from rpnn.inference import predict_region

        return predict_region
    if name == "plan":
        from rpnn.api import plan

        return plan
    raise AttributeError(f"module 'rpnn' has no attribute {name!r}")

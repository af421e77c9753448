"""Neural planners: a trained model predicts the region, RRT* samples from it (§3.3).

This layer composes the two below it: the inference layer (:mod:`rpnn.inference`, which
turns a problem into a region) and the planning layer (:mod:`rpnn.planning`, which takes a
region). :data:`NEURAL_PLANNERS` is the one table of neural planners; the planner registry
(:mod:`rpnn.planners`) makes one entry of each row, and the API, the CLI and the
experiments ask those entries.
"""

from rpnn.guided.planner import (
    GUIDANCE_MODES,
    NEURAL_PLANNERS,
    Guidance,
    NeuralKind,
    NeuralPlanner,
    robust_sampler,
)

__all__ = [
    "GUIDANCE_MODES",
    "NEURAL_PLANNERS",
    "Guidance",
    "NeuralKind",
    "NeuralPlanner",
    "robust_sampler",
]

"""Planners by name for the experiments, neural ones fed a model loaded once.

Planners that use no model (``rrt-star``, ``informed-rrt-star``, ``ompl-*``) come straight
from :func:`rpnn.planners.make_planner`. A neural planner (``rpnn-rrt-star``,
``need-rrt-star``, ...: the registry entries that need a model) gets the experiment's loaded
:class:`~rpnn.inference.RegionPredictor` as ``Guidance(predictor=...)``: the model loads
once per experiment, and the region is still predicted inside every run, so every run's
total time includes its inference.
"""

from __future__ import annotations

from collections.abc import Mapping

from rpnn.guided import Guidance
from rpnn.planners import make_planner, needed_models, planner_entry
from rpnn.planning import DEFAULT_BIAS, PlannerSpec

__all__ = ["build_planners", "needed_models"]


def build_planners(names, predictors: Mapping[str, object], bias: float | None = None) -> dict:
    """Planner objects by name.

    Parameters
    ----------
    names : iterable of str
        Registry names (:data:`rpnn.planners.PLANNERS`).
    predictors : mapping of str to RegionPredictor
        Loaded models by model name; a neural planner whose model is missing is left out.
    bias : float, optional
        ``b_h`` of the region planners (default :data:`rpnn.planning.DEFAULT_BIAS`).

    Returns
    -------
    dict
        ``name -> planner`` for every planner that could be built.

    Raises
    ------
    ConfigError
        An unknown planner name (the message lists the valid ones).
    """
    spec = PlannerSpec(bias=DEFAULT_BIAS if bias is None else float(bias))
    out = {}
    for name in names:
        model = planner_entry(name).model
        if model is None:
            out[name] = make_planner(name, spec)
        elif model in predictors:
            out[name] = make_planner(name, spec, Guidance(predictor=predictors[model]))
    return out

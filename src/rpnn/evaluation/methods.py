"""Planners by name for the experiments, neural ones fed a model loaded once.

Non-neural planners (``rrt-star``, ``informed-rrt-star``, ``ompl-*``) come straight from
:func:`rpnn.planning.make_planner`. A neural planner (``rpnn-rrt-star``,
``need-rrt-star``, ...) gets the experiment's loaded
:class:`~rpnn.inference.RegionPredictor` as ``PlannerSpec(predictor=...)``: the model
loads once per experiment, and the region is still predicted inside every run, so every
run's total time includes its inference.
"""

from __future__ import annotations

from collections.abc import Mapping

from rpnn.errors import ConfigError

__all__ = ["NEURAL_MODEL", "build_planners", "model_of", "needed_models"]

#: Neural planner -> the model that predicts its region.
NEURAL_MODEL: dict[str, str] = {
    "rpnn-rrt-star": "rpnn",
    "rpnn-informed-rrt-star": "rpnn",
    "unet-rrt-star": "unet",
    "need-rrt-star": "need",
    "mpt-rrt-star": "mpt",
}


def model_of(planner: str) -> str | None:
    """The model a planner needs (``None`` for a non-neural planner)."""
    return NEURAL_MODEL.get(planner)


def needed_models(planners) -> list[str]:
    """Models the given planners need, in first-use order."""
    out: list[str] = []
    for p in planners:
        m = model_of(p)
        if m is not None and m not in out:
            out.append(m)
    return out


def build_planners(names, predictors: Mapping[str, object], bias: float | None = None) -> dict:
    """Planner objects by name.

    Parameters
    ----------
    names : iterable of str
        Registry names (:data:`rpnn.planning.PLANNERS`).
    predictors : mapping of str to RegionPredictor
        Loaded models by model name; a neural planner whose model is missing is left out.
    bias : float, optional
        ``b_h`` of the region planners (default :data:`rpnn.planning.DEFAULT_BIAS`).

    Returns
    -------
    dict
        ``name -> planner`` for every planner that could be built.
    """
    from rpnn.planning import DEFAULT_BIAS, PLANNERS, PlannerSpec, make_planner

    b = DEFAULT_BIAS if bias is None else float(bias)
    out = {}
    for name in names:
        if name not in PLANNERS:
            raise ConfigError(f"unknown planner {name!r}; valid: {', '.join(PLANNERS)}")
        model = model_of(name)
        if model is None:
            out[name] = make_planner(name, PlannerSpec(bias=b))
        elif model in predictors:
            out[name] = make_planner(name, PlannerSpec(predictor=predictors[model], bias=b))
    return out

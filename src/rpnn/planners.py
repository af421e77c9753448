"""Every planner by name: the one registry that ``rpnn plan --planner`` accepts.

It joins the planners of :mod:`rpnn.planning` (RRT* with each sampler, OMPL's planners:
:data:`rpnn.planning.registry.BASE_PLANNERS`) and the neural planners of
:mod:`rpnn.guided` (:data:`rpnn.guided.NEURAL_PLANNERS`). Build a planner with
:func:`make_planner`; add a planner by adding a row to one of those two tables.
"""

from __future__ import annotations

from collections.abc import Callable

from rpnn.errors import ConfigError
from rpnn.guided import NEURAL_PLANNERS, Guidance, NeuralPlanner
from rpnn.planning import Planner, PlannerSpec
from rpnn.planning.registry import BASE_PLANNERS

__all__ = ["PLANNERS", "is_neural", "make_planner"]


def _neural(name: str) -> Callable[[PlannerSpec, Guidance], Planner]:
    def build(spec: PlannerSpec, guidance: Guidance) -> Planner:
        return NeuralPlanner(name, spec, guidance)

    return build


def _base(name: str) -> Callable[[PlannerSpec, Guidance], Planner]:
    def build(spec: PlannerSpec, guidance: Guidance) -> Planner:
        return BASE_PLANNERS[name](spec)

    return build


#: ``name -> build(spec, guidance) -> Planner`` for every planner.
PLANNERS: dict[str, Callable[[PlannerSpec, Guidance], Planner]] = {
    **{name: _base(name) for name in BASE_PLANNERS},
    **{name: _neural(name) for name in NEURAL_PLANNERS},
}


def is_neural(name: str) -> bool:
    """Whether planner ``name`` predicts its region with a model."""
    return name in NEURAL_PLANNERS


def make_planner(
    name: str, spec: PlannerSpec | None = None, guidance: Guidance | None = None
) -> Planner:
    """Build planner ``name`` of :data:`PLANNERS`.

    Parameters
    ----------
    name : str
        Registry name, e.g. ``"rrt-star"``, ``"rpnn-rrt-star"``, ``"ompl-bit-star"``.
    spec : PlannerSpec, optional
        Region, ``b_h`` and RRT* parameters (defaults: :class:`~rpnn.planning.PlannerSpec`).
    guidance : Guidance, optional
        Checkpoint or loaded predictor of a neural planner (default: its bundled model).

    Raises
    ------
    ConfigError
        Unknown name (the message lists the valid ones), a checkpoint or predictor given
        to a planner that uses no model, or a region planner without a region.

    Examples
    --------
    >>> make_planner("rrt-star").name, make_planner("rpnn-rrt-star").model
    ('rrt-star', 'rpnn')
    """
    if name not in PLANNERS:
        raise ConfigError(f"unknown planner {name!r}; valid: {', '.join(PLANNERS)}")
    guidance = guidance or Guidance()
    if not is_neural(name) and (guidance.checkpoint is not None or guidance.predictor):
        raise ConfigError(
            f"a checkpoint is for the neural planners ({', '.join(NEURAL_PLANNERS)}), not {name}"
        )
    return PLANNERS[name](spec or PlannerSpec(), guidance)

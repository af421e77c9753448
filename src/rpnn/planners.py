"""Every planner by name: the one registry that ``rpnn plan --planner`` accepts.

:data:`PLANNERS` maps each name to a :class:`~rpnn.planning.entry.PlannerEntry`, which
says what the planner needs (nothing, a region, a model), what it samples, the settings it
takes with their defaults and ranges, and the optional extra it needs. It joins the
planners of :mod:`rpnn.planning` (RRT* with each sampler, OMPL's planners:
:data:`rpnn.planning.registry.BASE_PLANNERS`) and the neural planners of
:mod:`rpnn.guided` (one entry per row of :data:`rpnn.guided.NEURAL_PLANNERS`). Callers
ask the entry (:func:`planner_entry`) rather than testing names. Build a planner with
:func:`make_planner`; add one with :func:`register`, and ``rpnn plan``, ``rpnn bench``,
``rpnn serve`` and the experiment configs all see it.

Examples
--------
>>> planner_entry("region-rrt-star").needs, planner_entry("rpnn-rrt-star").model
('region', 'rpnn')
>>> make_planner("rrt-star", step=10.0).config.step
10.0
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

from rpnn.errors import ConfigError
from rpnn.guided import NEURAL_PLANNERS, Guidance, NeuralKind, NeuralPlanner
from rpnn.planning import Planner, PlannerSpec
from rpnn.planning.entry import BIAS, RRT_PARAMS, PlannerEntry
from rpnn.planning.registry import BASE_PLANNERS, LEARNED_HEADING

__all__ = [
    "DEFAULT_CAR_PLANNER",
    "DEFAULT_PLANNER",
    "GUIDANCE_SETTINGS",
    "PLANNERS",
    "PlannerEntry",
    "make_planner",
    "needed_models",
    "planner_entry",
    "register",
]

#: The planner ``rpnn.plan`` and ``rpnn plan`` use for a point robot when given none.
DEFAULT_PLANNER = "rrt-star"
#: ... and for a car: the corridor-guided RRT*, which solves at least as many problems as
#: the uniform car samplers at every budget from 20 ms to 1 s on both test sets and their
#: held-out families, and reaches 1.05 c_ref in 0.12-0.27x the best one's median time
#: (BENCHMARKS.md, "Learned region guidance for cars"; the learned car-rpnn-rrt-star solves
#: more within 50-200 ms on three of the four groups, but not at 1 s on unseen families).
DEFAULT_CAR_PLANNER = "car-corridor-rrt-star"

#: The settings of :func:`make_planner` that say where a neural planner's model comes from.
GUIDANCE_SETTINGS = tuple(f.name for f in dataclasses.fields(Guidance))


def _neural_entry(name: str, kind: NeuralKind) -> PlannerEntry:
    def build(spec: PlannerSpec, guidance: Guidance | None) -> Planner:
        return NeuralPlanner(name, spec, guidance or Guidance())

    # a car row's region samples take a heading rule
    params = (*RRT_PARAMS, BIAS, *((LEARNED_HEADING,) if kind.space == "se2" else ()))
    return PlannerEntry(
        name, "model", kind.samples, build, params, model=kind.model, summary=kind.summary,
        space=kind.space,
    )  # fmt: skip


#: ``name -> PlannerEntry`` for every planner, in the order the CLI lists them.
PLANNERS: dict[str, PlannerEntry] = {
    **BASE_PLANNERS,
    **{name: _neural_entry(name, kind) for name, kind in NEURAL_PLANNERS.items()},
}


def register(entry: PlannerEntry, *, replace: bool = False) -> PlannerEntry:
    """Add ``entry`` to :data:`PLANNERS` (its one row); returns it.

    Raises
    ------
    ConfigError
        If the name is taken and ``replace`` is false.
    """
    if entry.name in PLANNERS and not replace:
        raise ConfigError(f"a planner named {entry.name!r} is registered already")
    PLANNERS[entry.name] = entry
    return entry


def planner_entry(name: str) -> PlannerEntry:
    """The entry of planner ``name``.

    Raises
    ------
    ConfigError
        Unknown name; the message lists the valid ones.
    """
    try:
        return PLANNERS[name]
    except KeyError:
        raise ConfigError(f"unknown planner {name!r}; valid: {', '.join(PLANNERS)}") from None


def needed_models(planners: Iterable[str]) -> list[str]:
    """The models the given planners predict with, in first-use order."""
    out: list[str] = []
    for name in planners:
        model = planner_entry(name).model
        if model is not None and model not in out:
            out.append(model)
    return out


def make_planner(
    name: str, spec: PlannerSpec | None = None, guidance: Guidance | None = None, **settings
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
    **settings
        Override single fields: ``region``, any setting of the entry's ``params``
        (``bias``, ``step``, ``goal_radius``, ``rewire_factor``, or a planner's own ``Param``
        such as Hybrid A*'s ``bins``, which goes to ``PlannerSpec.options``; each checked
        against its range), and for a planner that needs a model any field of
        :class:`~rpnn.guided.Guidance` (``checkpoint``, ``predictor``, ``backend``,
        ``precision``, ``threads``; a planner that uses no model ignores the last three).

    Raises
    ------
    ConfigError
        Unknown name (the message lists the valid ones), a setting it does not take or out
        of its range, a checkpoint or predictor for a planner that uses no model, or a
        region planner without a region.

    Examples
    --------
    >>> make_planner("rrt-star").name, make_planner("rpnn-rrt-star").model
    ('rrt-star', 'rpnn')
    """
    entry = planner_entry(name)
    spec = spec or PlannerSpec()
    guidance = guidance or Guidance()
    model_settings = {k: settings.pop(k) for k in GUIDANCE_SETTINGS if k in settings}
    if "region" in settings:
        spec = dataclasses.replace(spec, region=settings.pop("region"))
    values = {k: entry.param(k).check(v) for k, v in settings.items()}
    # the shared settings (RRT_PARAMS, BIAS) go to their fields; a planner's own Params,
    # e.g. Hybrid A*'s bins (or its own "step"), to PlannerSpec.options
    if "bias" in values and entry.param("bias") == BIAS:
        spec = dataclasses.replace(spec, bias=values.pop("bias"))
    rrt = {k: v for k, v in values.items() if entry.param(k) in RRT_PARAMS}
    own = {k: v for k, v in values.items() if k not in rrt}
    if rrt:
        spec = dataclasses.replace(spec, rrt=dataclasses.replace(spec.rrt, **rrt))
    if own:
        spec = dataclasses.replace(spec, options={**spec.options, **own})
    if model_settings:
        guidance = dataclasses.replace(guidance, **model_settings)
    uses_model = guidance.checkpoint is not None or guidance.predictor is not None
    if not entry.needs_model and uses_model:
        neural = ", ".join(n for n, e in PLANNERS.items() if e.needs_model)
        raise ConfigError(f"a checkpoint is for the neural planners ({neural}), not {name}")
    return entry.build(spec, guidance if entry.needs_model else None)

"""What each endpoint computes, as plain functions of validated input (no web framework):
the app (:mod:`rpnn.serve.app`) runs them off the event loop.

Each returns a JSON-ready dict and raises an :class:`rpnn.errors.RpnnError` with a
fix-it message for bad input.
"""

from __future__ import annotations

import io
import threading

import numpy as np
from PIL import Image

from rpnn.api import PlanSettings, plan
from rpnn.errors import ConfigError
from rpnn.guided import Guidance
from rpnn.maps.families import FAMILIES, MIN_SIDE, generate_map, sample_problem
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.io import render_problem_rgb
from rpnn.oracle import default_region_radius, region_mask, resolve_c_star, shortest_path
from rpnn.planners import PLANNERS, make_planner, planner_entry
from rpnn.planning import Termination
from rpnn.serve.codec import (
    check_side,
    decode_map,
    encode_map,
    encode_mask,
    encode_probabilities,
    read_upload,
)
from rpnn.serve.config import ServeConfig
from rpnn.serve.schemas import GenerateIn, OracleIn, PlanIn, PredictIn, ProblemIn

__all__ = [
    "families",
    "generate",
    "oracle",
    "planners",
    "plan_run",
    "predict",
    "problem_png",
    "upload",
]

# A loaded model runs one input at a time (an OpenVINO infer request per input shape is
# not re-entrant), so the runs that predict take turns; the others run concurrently.
_MODEL_LOCK = threading.Lock()
_TREE_DECIMALS = 3  # a thousandth of a cell is below a pixel at any zoom


def planners() -> list[dict]:
    """Every point-robot planner of the registry, read at request time: ``name``,
    ``neural``, ``model``, ``needs_region`` and the entry's own description (``needs``,
    ``sampler``, ``extra``, ``summary``, ``params``, ``space``). The car planners
    (``space == "se2"``) are not offered: the page places points, not poses, yet."""
    return [
        {**e.describe(), "neural": e.needs_model, "needs_region": e.needs_region}
        for e in PLANNERS.values()
        if e.space == "r2"
    ]


def families() -> list[str]:
    """Every map family of the registry, in its order."""
    return list(FAMILIES)


def problem_of(body: ProblemIn, config: ServeConfig) -> PlanningProblem:
    """The planning problem of a request body (start and goal checked)."""
    m = body.map
    return PlanningProblem(decode_map(m.height, m.width, m.bits, config.max_side), body.start,
                           body.goal)  # fmt: skip


def _problem_json(gridmap: GridMap, problem: PlanningProblem | None) -> dict:
    return {
        "map": encode_map(gridmap),
        "start": None if problem is None else list(problem.start_xy),
        "goal": None if problem is None else list(problem.goal_xy),
    }


def generate(body: GenerateIn, config: ServeConfig) -> dict:
    """A map of ``body.family`` and a sampled problem, both from ``seed``."""
    if body.family not in FAMILIES:
        raise ConfigError(f"unknown map family {body.family!r}; valid: {', '.join(FAMILIES)}")
    check_side(body.height, body.width, config.max_side)
    if min(body.height, body.width) < MIN_SIDE:
        raise ConfigError(f"generated maps need sides of at least {MIN_SIDE} cells")
    rng = np.random.default_rng(body.seed)  # one generator for map and problem, as rpnn demo
    gridmap = generate_map(body.family, (body.height, body.width), rng)
    return _problem_json(gridmap, sample_problem(gridmap, rng))


def upload(map_name, map_data, scen_name, scen_data, index, config: ServeConfig) -> dict:
    """An uploaded ``.png`` / ``.map`` (with an optional ``.scen`` and index)."""
    gridmap, problem = read_upload(
        map_name, map_data, max_side=config.max_side, scen_name=scen_name, scen_data=scen_data,
        index=index,
    )  # fmt: skip
    return _problem_json(gridmap, problem)


def oracle(body: OracleIn, config: ServeConfig) -> dict:
    """The exact optimal path: ``cost``, ``path``, ``time_s``, ``expanded``."""
    return shortest_path(problem_of(body.problem, config)).to_dict()


def plan_run(body: PlanIn, config: ServeConfig) -> dict:
    """One run of :func:`rpnn.api.plan`: :meth:`PlanResult.to_dict`'s keys, plus
    ``c_star``, ``epsilon`` (the run met ``(1 + epsilon) c*`` when ``success``),
    ``cost_ratio``, ``tree`` (``[[[x0, y0], [x1, y1]], ...]`` or ``None``),
    ``region`` (the mask sampled from, as a map: a neural planner's, or the one given by
    ``body.region``; else ``None``)."""
    entry = planner_entry(body.planner)
    if body.max_samples > config.max_samples:
        raise ConfigError(
            f"max_samples {body.max_samples} is above this server's limit "
            f"{config.max_samples} (rpnn serve --max-samples)"
        )
    problem = problem_of(body.problem, config)
    c_star = resolve_c_star("auto" if body.c_star is None else body.c_star, problem)
    time_limit = min(body.time_limit or config.max_time_s, config.max_time_s)
    region = _region(body.region, problem)
    own = {"region": region} if region is not None else {}
    if entry.takes("bias"):  # the page sends b_h for every planner; only some take it
        own["bias"] = body.bias
    settings = PlanSettings(
        termination=Termination(body.epsilon, body.max_samples, time_limit),
        guidance=Guidance(mode=body.guidance) if entry.needs_model else None,
        planner=own, c_star=c_star, record_tree=body.tree,
    )  # fmt: skip
    if entry.needs_model:
        with _MODEL_LOCK:
            result = plan(problem, body.planner, seed=body.seed, settings=settings)
    else:
        result = plan(problem, body.planner, seed=body.seed, settings=settings)
    record = result.to_dict()
    record["c_star"] = c_star
    record["epsilon"] = body.epsilon
    record["cost_ratio"] = result.cost / c_star if result.solved else None
    record["tree"] = None if result.tree is None else np.round(result.tree, _TREE_DECIMALS).tolist()
    sampled = result.region if result.region is not None else region
    record["region"] = None if sampled is None else encode_mask(sampled)
    return record


def _region(kind: str, problem: PlanningProblem) -> np.ndarray | None:
    """The region a run is given: none, or the exact label (free cells near the optimal
    path, the training target)."""
    if kind == "none":
        return None
    occ = problem.map.occupancy
    return region_mask(occ, shortest_path(problem).path_xy, default_region_radius(occ.shape))


def predict(body: PredictIn, config: ServeConfig) -> dict:
    """The region probabilities of a neural planner's model (the heat map)."""
    if not planner_entry(body.planner).needs_model:
        neural = [n for n, e in PLANNERS.items() if e.needs_model]
        raise ConfigError(f"{body.planner!r} predicts no region; use one of: {', '.join(neural)}")
    problem = problem_of(body.problem, config)
    planner = make_planner(body.planner)
    with _MODEL_LOCK:
        prob, seconds = planner.predict_probabilities(problem)
        load = planner.load().load_time_s
    return {
        "planner": body.planner,
        "model": planner_entry(body.planner).model,
        "probabilities": encode_probabilities(prob),
        "inference_time_s": seconds,
        "load_time_s": load,
    }


def problem_png(body: ProblemIn, config: ServeConfig) -> bytes:
    """The problem as the paper's RGB PNG (:func:`rpnn.maps.io.render_problem_rgb`),
    which the page and ``rpnn plan --map`` read back."""
    rgb = render_problem_rgb(problem_of(body, config))
    out = io.BytesIO()
    Image.fromarray(rgb).save(out, format="PNG")
    return out.getvalue()

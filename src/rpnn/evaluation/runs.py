"""One planning run -> one tidy record; run seeds.

Seeds (docs/architecture.md, convention 3): run ``r`` of unit ``u`` of part ``p`` is seeded by the
:class:`numpy.random.SeedSequence` child ``SeedSequence(seed, spawn_key=(p, u, r))``,
exactly the grandchild ``SeedSequence(seed).spawn(...)[p].spawn(...)[u].spawn(...)[r]``.
Every planner of one run gets the same seed.
"""

from __future__ import annotations

import math

import numpy as np

from rpnn.planning import Termination

__all__ = ["PARTS", "plan_record", "run_seed"]

#: Part codes used in the spawn key.
PARTS: dict[str, int] = {
    "scenarios": 0,
    "split": 1,
    "bias": 2,
    "figure": 3,
    "bench": 4,
    "bench_maps": 5,
}


def run_seed(seed: int, part: str, unit: int, run: int) -> int:
    """The integer seed of one run (the same for every planner).

    Examples
    --------
    >>> run_seed(0, "scenarios", 1, 0) == run_seed(0, "scenarios", 1, 0)
    True
    >>> run_seed(0, "scenarios", 1, 0) != run_seed(0, "scenarios", 1, 1)
    True
    """
    ss = np.random.SeedSequence(seed, spawn_key=(PARTS[part], int(unit), int(run)))
    return int(ss.generate_state(1, np.uint64)[0])


def plan_record(planner, problem, c_star: float, seed: int, termination: Termination,
                *, record_tree: bool = False, stop_at_target: bool = True,
                ) -> tuple[dict, object]:  # fmt: skip
    """Run ``planner`` once; the record's planning fields and the :class:`PlanResult`.

    With ``stop_at_target=False`` the planner is not told ``c*`` and runs to its budget
    (anytime runs); ``success`` still means reaching ``(1 + epsilon) c*``.

    Returns
    -------
    record : dict
        ``success, cost (None without a path), c_star, cost_ratio, vertices, samples,
        plan_time_s, inference_time_s (0 for non-neural planners), total_time_s,
        first_solution_samples, region_cells, backend, precision, threads, guidance,
        region_arrival_s, region_arrival_samples`` (the last seven ``None`` for non-neural
        planners; ``total_time_s`` is the start offset plus the planning, so
        asynchronous inference is not counted twice).
    result : PlanResult
    """
    res = planner.solve(
        problem, np.random.default_rng(seed), c_star=c_star if stop_at_target else None,
        termination=termination, record_tree=record_tree, seed=seed,
    )  # fmt: skip
    inference = float(res.inference_time_s or 0.0)
    total = float(res.total_time_s)
    solved = math.isfinite(res.cost)
    success = res.success if stop_at_target else res.cost <= termination.target(c_star)
    return {
        "success": bool(success),
        "cost": float(res.cost) if solved else None,
        "c_star": float(c_star),
        "cost_ratio": float(res.cost / c_star) if solved else None,
        "vertices": int(res.vertices),
        "samples": int(res.samples),
        "plan_time_s": float(res.time_s),
        "inference_time_s": inference,
        "total_time_s": total,
        "first_solution_samples": res.first_solution_samples,
        "region_cells": res.extras.get("region_cells"),
        "backend": res.extras.get("backend"),
        "precision": res.extras.get("precision"),
        "threads": res.extras.get("threads"),
        "guidance": res.guidance,
        "region_arrival_s": res.region_arrival_s,
        "region_arrival_samples": res.region_arrival_samples,
    }, res

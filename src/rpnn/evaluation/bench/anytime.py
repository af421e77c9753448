"""Anytime figures of one run, and cost-over-time curves of many (OMPL's progress idea).

A run's best-cost trace (:class:`~rpnn.planning.PlanResult`: one point per improvement,
its sample count and planning time) becomes the record fields of :func:`anytime_fields`.
Every time here is the run's *total* time: a neural planner's synchronous inference comes
first, so its trace times are shifted by it (``PlanResult.start_offset_s``; 0 when the
inference ran beside the planning). Before its first solution a run's
cost is infinite; statistics over runs keep those runs (:func:`inf_quartiles` takes the
empirical quantile, ``numpy.percentile(method="inverted_cdf")``, so a quartile is a cost
some run had, or infinite while fewer than that share of runs had a solution).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np

__all__ = ["anytime_fields", "best_cost_at", "cost_curves", "inf_quartiles", "time_grid"]


def _key(value: float) -> str:
    return f"{value:g}"


def anytime_fields(
    res,
    c_star: float,
    offset_s: float,
    checkpoints: Sequence[float],
    unit: str,
    ratios: Sequence[float],
    target: float | None = None,
) -> dict:
    """The anytime fields of a run's record.

    Parameters
    ----------
    res : PlanResult
    c_star : float
    offset_s : float
        Time spent before planning (``PlanResult.start_offset_s``: a neural planner's
        synchronous inference).
    checkpoints : sequence of float
        Where to read the best cost, in ``unit``.
    unit : {"samples", "time_s"}
    ratios : sequence of float
        Cost ratios ``cost / c*`` to time.
    target : float, optional
        The run's target cost ``(1 + epsilon) c*``: adds ``target_time_s``, the first total
        time at which the best cost reached it (``None``: never, or an untimed trace).

    Returns
    -------
    dict
        ``first_solution_time_s``, ``first_solution_cost``, ``time_to`` and
        ``samples_to`` (``{"1.01": value or None, ...}``: the first total time and sample
        count at which ``cost <= ratio * c*``), ``cost_at`` (``{"checkpoint": best cost
        or None}``) and ``trace`` (``time_s`` (None when the planner does not time its
        trace), ``samples``, ``cost``).
    """
    cost = np.asarray(res.trace_cost, dtype=np.float64)
    samples = np.asarray(res.trace_samples, dtype=np.int64)
    timed = len(res.trace_time_s) == len(cost)
    times = np.asarray(res.trace_time_s, dtype=np.float64) + offset_s if timed else None
    first = res.first_solution_time_s
    if times is not None and len(times):
        first = times[0] - offset_s  # the trace's clock, so time_to never precedes it
    out = {
        "first_solution_time_s": None if first is None else offset_s + float(first),
        "first_solution_cost": float(cost[0]) if len(cost) else None,
        "time_to": {},
        "samples_to": {},
    }
    for r in ratios:
        hit = np.flatnonzero(cost <= r * c_star)
        k = int(hit[0]) if hit.size else None
        out["time_to"][_key(r)] = None if k is None or times is None else float(times[k])
        out["samples_to"][_key(r)] = None if k is None else int(samples[k])
    axis = samples if unit == "samples" else times
    out["cost_at"] = {
        _key(v): None if axis is None else _finite(best_cost_at(axis, cost, [v])[0])
        for v in checkpoints
    }
    if target is not None:
        hit = np.flatnonzero(cost <= target)
        out["target_time_s"] = None if not hit.size or times is None else float(times[hit[0]])
    out["trace"] = {
        "time_s": None if times is None else times.tolist(),
        "samples": samples.tolist(),
        "cost": cost.tolist(),
    }
    return out


def _finite(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


def best_cost_at(trace_x, trace_cost, at) -> np.ndarray:
    """The best cost at each of ``at``: the last trace point with ``x <= at``.

    Parameters
    ----------
    trace_x, trace_cost : array_like of shape (T,)
        A non-decreasing axis (time or samples) and the best cost there.
    at : array_like of shape (G,)

    Returns
    -------
    ndarray of shape (G,)
        ``inf`` before the first point.

    Examples
    --------
    >>> best_cost_at([1.0, 3.0], [10.0, 8.0], [0.5, 1.0, 2.0, 9.0]).tolist()
    [inf, 10.0, 10.0, 8.0]
    """
    x = np.asarray(trace_x, dtype=np.float64)
    c = np.concatenate([[np.inf], np.asarray(trace_cost, dtype=np.float64)])
    return c[np.searchsorted(x, np.asarray(at, dtype=np.float64), side="right")]


def inf_quartiles(values: Iterable[float | None]) -> dict:
    """Median and quartiles where ``None`` counts as infinite (not reached).

    Examples
    --------
    >>> inf_quartiles([1.0, 2.0, None, None])
    {'median': 2.0, 'q1': 1.0, 'q3': inf, 'n': 4}
    """
    v = np.array([np.inf if x is None else float(x) for x in values], dtype=np.float64)
    if v.size == 0:
        return {"median": None, "q1": None, "q3": None, "n": 0}
    q1, med, q3 = np.percentile(v, [25, 50, 75], method="inverted_cdf")
    return {"median": float(med), "q1": float(q1), "q3": float(q3), "n": int(v.size)}


def time_grid(records: Sequence[dict], points: int = 80) -> np.ndarray:
    """A log-spaced time grid over the timed traces of ``records``.

    From the earliest first solution to the longest run (total time); empty when no
    run has a timed solution.
    """
    firsts = [
        t
        for r in records
        if (r.get("trace") or {}).get("time_s")
        for t in [r["trace"]["time_s"][0]]
        if t is not None
    ]
    if not firsts:
        return np.zeros(0)
    lo = max(min(firsts), 1e-6)
    hi = max(max(r["total_time_s"] for r in records), lo * 1.01)
    return np.geomspace(lo, hi, points)


def cost_curves(records: Sequence[dict], grid: np.ndarray) -> dict:
    """Median and quartiles of ``cost / c*`` over the runs, at each time of ``grid``.

    Runs without a timed trace are left out. Returns ``{"median", "q1", "q3"}`` arrays
    of shape (G,) (``inf`` where that share of runs had no solution yet) and ``n``.
    """
    rows = []
    for r in records:
        trace = r.get("trace") or {}
        if trace.get("time_s") is None or not r.get("c_star"):
            continue
        rows.append(best_cost_at(trace["time_s"], trace["cost"], grid) / r["c_star"])
    if not rows or grid.size == 0:
        nan = np.full(grid.size, np.inf)
        return {"median": nan, "q1": nan, "q3": nan, "n": 0}
    q1, med, q3 = np.percentile(np.stack(rows), [25, 50, 75], axis=0, method="inverted_cdf")
    return {"median": med, "q1": q1, "q3": q3, "n": len(rows)}

"""Summary statistics of planning runs: means, medians with quartiles (IQR), success rates.

The paper's Table 4 reports means ("the average calculation time", §4.3) and its Fig. 8
medians with quartiles; every metric here carries both. Quartiles use numpy's default
linear interpolation (``numpy.percentile``, method ``"linear"``), the same rule as
matplotlib's box plots (Fig. 8). Every run counts in the vertex and time statistics, a
failed run with the time and vertices it spent until it stopped; the cost ratio
``cost / c*`` is summarised over the runs that found a path.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import numpy as np

__all__ = ["METRICS", "group_records", "quartiles", "reduction", "summarise_runs"]

#: Record fields summarised by mean, median and quartiles.
METRICS: tuple[str, ...] = (
    "vertices",
    "samples",
    "plan_time_s",
    "inference_time_s",
    "total_time_s",
    "cost_ratio",
)


def quartiles(values: Iterable[float | None]) -> dict:
    """Mean, median and first/third quartiles of the finite values.

    Parameters
    ----------
    values : iterable of float or None
        ``None`` and non-finite values are left out.

    Returns
    -------
    dict
        ``mean``, ``median``, ``q1``, ``q3`` (``None`` when no value is left) and ``n``.

    Examples
    --------
    One slow run pulls the mean up, not the median:

    >>> quartiles([1, 2, 3, 10, None])
    {'mean': 4.0, 'median': 2.5, 'q1': 1.75, 'q3': 4.75, 'n': 4}
    """
    v = np.array([float(x) for x in values if x is not None], dtype=np.float64)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return {"mean": None, "median": None, "q1": None, "q3": None, "n": 0}
    q1, med, q3 = np.percentile(v, [25, 50, 75])
    return {
        "mean": float(v.mean()),
        "median": float(med),
        "q1": float(q1),
        "q3": float(q3),
        "n": int(v.size),
    }


def summarise_runs(records: Sequence[Mapping]) -> dict:
    """Statistics of one group of runs (one planner on one scenario, say).

    Parameters
    ----------
    records : sequence of mapping
        Run records with ``success`` and the :data:`METRICS` fields.

    Returns
    -------
    dict
        ``n`` (runs), ``success_rate`` (share of successful runs, ``None`` for no runs),
        ``solved_rate`` (share with any path) and, for every metric, the
        :func:`quartiles` dict.
    """
    n = len(records)
    out: dict = {
        "n": n,
        "success_rate": (sum(bool(r["success"]) for r in records) / n) if n else None,
        "solved_rate": (sum(r.get("cost") is not None for r in records) / n) if n else None,
    }
    for m in METRICS:
        out[m] = quartiles(r.get(m) for r in records)
    return out


def group_records(records: Iterable[Mapping], fields: Sequence[str]) -> dict[tuple, list]:
    """Records grouped by the values of ``fields``, in first-seen order."""
    groups: dict[tuple, list] = {}
    for r in records:
        groups.setdefault(tuple(r.get(f) for f in fields), []).append(r)
    return groups


def reduction(ours: float | None, theirs: float | None) -> float | None:
    """Relative time cut ``1 - ours / theirs`` (``None`` when either is missing or 0).

    Examples
    --------
    >>> reduction(0.1, 1.0)
    0.9
    """
    if ours is None or theirs is None or theirs <= 0:
        return None
    return 1.0 - ours / theirs

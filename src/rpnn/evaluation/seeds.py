"""Statistics over training seeds: is a difference between two rows resolved?

The paper's Tables 1 and 2 give each row one Dice figure (± a small spread, presumably
over its own repeated trainings); ours train every row with several seeds (issue #25).
A step of the paper (one row to the next, e.g. Conv-down → + SE5) is *resolved* here when
the difference of our two rows' seed means exceeds twice the pooled standard deviation of
their per-seed scores (``|Δ| > 2 s_p``), and then it has the paper's sign or the opposite
one; otherwise our seeds cannot tell the two rows apart at this scale.

Examples
--------
>>> a, b = [80.0, 81.0, 79.0], [85.0, 86.0, 84.0]
>>> v = classify_step(+1.73, a, b)
>>> v["delta"], round(v["pooled_std"], 3), v["verdict"]
(5.0, 1.0, 'resolved, same sign')
>>> classify_step(-1.0, a, b)["verdict"]
'resolved, opposite sign'
>>> classify_step(+1.0, [80.0, 82.0], [81.0, 80.5])["verdict"]
'unresolved'
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

__all__ = ["VERDICTS", "classify_step", "pooled_std", "seed_summary"]

#: What :func:`classify_step` concludes about one of the paper's steps.
VERDICTS = ("resolved, same sign", "resolved, opposite sign", "unresolved", "one seed")


def seed_summary(values: Sequence[float]) -> dict:
    """Mean and sample standard deviation (``ddof=1``) of one row's per-seed scores.

    Returns
    -------
    dict
        ``n``, ``mean``, ``std`` (``nan`` for a single seed), ``values``.
    """
    v = np.asarray(values, dtype=np.float64)
    if v.size == 0:
        raise ValueError("a row needs at least one seed's score")
    std = float(v.std(ddof=1)) if v.size > 1 else math.nan
    return {"n": int(v.size), "mean": float(v.mean()), "std": std, "values": v.tolist()}


def pooled_std(a: Sequence[float], b: Sequence[float]) -> float:
    """The pooled sample standard deviation of two rows' per-seed scores.

    ``sqrt(((n_a - 1) s_a² + (n_b - 1) s_b²) / (n_a + n_b - 2))``; ``nan`` when neither row
    has two seeds.
    """
    na, nb = len(a), len(b)
    if na + nb - 2 <= 0:
        return math.nan
    ss = sum(float(np.var(x, ddof=0)) * len(x) for x in (a, b))  # (n - 1) s^2 = n var_0
    return math.sqrt(ss / (na + nb - 2))


def classify_step(paper_delta: float, before: Sequence[float], after: Sequence[float]) -> dict:
    """Whether our seeds resolve one of the paper's steps, and with which sign.

    Parameters
    ----------
    paper_delta : float
        The paper's difference ``after - before`` (Dice points).
    before, after : sequence of float
        Our per-seed scores of the two rows (Dice points).

    Returns
    -------
    dict
        ``delta`` (our mean difference), ``pooled_std``, ``verdict`` (one of
        :data:`VERDICTS`; ``"one seed"`` when the pooled deviation is undefined).
    """
    delta = float(np.mean(after) - np.mean(before))
    sp = pooled_std(before, after)
    if math.isnan(sp):
        verdict = "one seed"
    elif abs(delta) > 2.0 * sp:
        verdict = "resolved, same sign" if delta * paper_delta > 0 else "resolved, opposite sign"
    else:
        verdict = "unresolved"
    return {"delta": delta, "pooled_std": sp, "verdict": verdict}

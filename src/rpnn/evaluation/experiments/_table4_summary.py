"""Table 4's statistics: a pure function of its records (:func:`summarise`).

The paper's Table 4 gives "the average calculation time" (§4.3): the cuts and the
paper-target checks use the **mean** over the runs; the median-based cuts are kept under
their own keys (``median_reductions``, ``median_plan_time_reductions``).
"""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.stats import group_records, reduction, summarise_runs

#: The paper's RPNN-RRT* (hard mask, fixed b_h), whose claims the targets test.
OURS = "rpnn-rrt-star-paper"
#: The library's robust default, held to the paper's 100 % success claim too.
ROBUST = "rpnn-rrt-star"
#: Methods RPNN-RRT*'s time is compared with (those present in the records).
RIVALS = (
    "rrt-star",
    "need-rrt-star",
    "mpt-rrt-star",
    "informed-rrt-star",
    "ompl-rrt-star",
    "ompl-informed-rrt-star",
    "ompl-bit-star",
)


def _stats_by(records, fields):
    return [
        {**dict(zip(fields, key)), **summarise_runs(rs)}
        for key, rs in group_records(records, fields).items()
    ]


def _stat(stats: dict | None, metric: str = "total_time_s", stat: str = "mean"):
    """``stat`` (``"mean"`` or ``"median"``) of ``metric`` in one group's statistics."""
    return stats[metric][stat] if stats else None


def summarise(records: list[dict]) -> dict:
    """Statistics of the records (a pure function of them).

    Returns
    -------
    dict
        ``scenarios`` (per scenario and planner), ``overall`` (per planner over all
        scenario runs), ``split`` (per planner, and per family and planner),
        ``bias_sweep`` (per ``b_h``, and per scenario and ``b_h``), ``reductions``
        (RPNN-RRT*'s cut of the **mean** total time vs each rival, per scenario and
        overall, as the paper computes it), ``plan_time_reductions`` (the same for planning
        time alone, inference left out), ``median_reductions`` and
        ``median_plan_time_reductions`` (the same cuts of the median), ``targets``
        (whether the paper's claims hold, on the mean) and ``beyond`` (against OMPL).
    """
    sc = [r for r in records if r["part"] == "scenarios"]
    sp = [r for r in records if r["part"] == "split"]
    bs = [r for r in records if r["part"] == "bias"]
    out = {
        "scenarios": _stats_by(sc, ("scenario", "family", "sample_index", "planner")),
        "overall": _stats_by(sc, ("planner",)),
        "split": {
            "overall": _stats_by(sp, ("planner",)),
            "by_family": _stats_by(sp, ("family", "planner")),
        },
        "bias_sweep": {
            "by_bias": _stats_by(bs, ("planner", "bias")),
            "by_scenario": _stats_by(bs, ("scenario", "family", "planner", "bias")),
        },
    }
    out["reductions"] = _reductions(out)
    out["plan_time_reductions"] = _reductions(out, "plan_time_s")
    out["median_reductions"] = _reductions(out, stat="median")
    out["median_plan_time_reductions"] = _reductions(out, "plan_time_s", stat="median")
    out["targets"] = _targets(out)
    out["beyond"] = _beyond(out)
    return out


def _reductions(s: dict, metric: str = "total_time_s", stat: str = "mean") -> dict:
    by = {(g["scenario"], g["planner"]): g for g in s["scenarios"]}
    overall = {g["planner"]: g for g in s["overall"]}
    numbers = sorted({g["scenario"] for g in s["scenarios"]})
    out = {}
    if OURS not in overall:
        return out
    for rival in RIVALS:
        if rival not in overall:
            continue
        per = {
            str(k): reduction(
                _stat(by.get((k, OURS)), metric, stat), _stat(by.get((k, rival)), metric, stat)
            )
            for k in numbers
        }
        vals = [v for v in per.values() if v is not None]
        out[rival] = {
            "per_scenario": per,
            "overall": reduction(
                _stat(overall[OURS], metric, stat), _stat(overall[rival], metric, stat)
            ),
            "min": min(vals) if vals else None,
            "max": max(vals) if vals else None,
        }
    return out


def _targets(s: dict) -> dict:
    """The paper's claims, tested on the mean total time (``reductions``) as it states them."""
    red = s["reductions"]
    t = paper.TARGETS
    out = {}
    if "rrt-star" in red:
        v = red["rrt-star"]["min"]
        out["cut_vs_rrt_star"] = {
            "paper": "90-91 %", "statistic": "mean", "ours_min": v,
            "holds": v is not None and v >= t["cut_vs_rrt_star_min"],
        }  # fmt: skip
    for rival in ("need-rrt-star", "mpt-rrt-star"):
        if rival in red:
            v = red[rival]["min"]
            out[f"cut_vs_{rival}"] = {
                "paper": "29-73 %", "statistic": "mean", "ours_min": v,
                "ours_max": red[rival]["max"],
                "holds": v is not None and v >= t["cut_vs_neural_min"],
            }  # fmt: skip
    for key, planner in (("success_100", OURS), ("success_100_robust", ROBUST)):
        rates = [g["success_rate"] for g in s["scenarios"] if g["planner"] == planner]
        if rates:
            out[key] = {
                "paper": "100 %", "ours_min": min(rates),
                "holds": all(r >= t["success_rate"] for r in rates),
            }  # fmt: skip
    return out


#: Beyond the paper: our neural planners against OMPL's strongest anytime planners.
BEYOND_OURS = ("rpnn-rrt-star-paper", "rpnn-rrt-star", "rpnn-informed-rrt-star")
BEYOND_RIVALS = ("ompl-informed-rrt-star", "ompl-bit-star")


def _beyond(s: dict) -> dict:
    """Mean total time of each of ours vs each OMPL rival, per scenario and pooled.

    ``holds`` asks for a lower pooled mean total time than the rival (the statistic of
    the paper's Table 4); ``scenarios_faster`` counts the scenarios with a lower mean.
    The pooled medians stand beside (``ours_median_s``, ``rival_median_s``).
    """
    by = {(g["scenario"], g["planner"]): g for g in s["scenarios"]}
    overall = {g["planner"]: g for g in s["overall"]}
    numbers = sorted({g["scenario"] for g in s["scenarios"]})
    out = {}
    for ours in BEYOND_OURS:
        for rival in BEYOND_RIVALS:
            if ours not in overall or rival not in overall:
                continue
            pairs = [(_stat(by.get((k, ours))), _stat(by.get((k, rival)))) for k in numbers]
            pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
            a, b = _stat(overall[ours]), _stat(overall[rival])
            out[f"{ours} vs {rival}"] = {
                "scenarios_faster": sum(x < y for x, y in pairs),
                "scenarios": len(pairs),
                "ours_s": a,
                "rival_s": b,
                "ours_median_s": _stat(overall[ours], stat="median"),
                "rival_median_s": _stat(overall[rival], stat="median"),
                "holds": a is not None and b is not None and a < b,
            }
    return out

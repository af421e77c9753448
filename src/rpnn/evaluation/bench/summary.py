"""``summary.json`` of a bench: a pure function of its records and ``bench.json``.

Per planner, over all problems and per map group: :func:`rpnn.evaluation.stats.summarise_runs`
(success and solved rates; median and quartiles of vertices, samples, times and
``cost / c*``), plus the anytime figures: first-solution time and ``cost / c*``, for each
ratio of ``bench.json``'s ``ratios`` the share of runs that reached it and the quartiles of
the time it took, the quartiles of ``cost / c*`` at each checkpoint, and by time budget
(``budgets_s``) the share of runs that reached their target ``(1 + epsilon) c*`` within it
(``within``) with the quartiles of the time to it (``target_time_s``). The anytime
quartiles count a run that never got there as infinite
(:func:`~rpnn.evaluation.bench.anytime.inf_quartiles`; ``null`` in the JSON).
"""

from __future__ import annotations

from collections.abc import Sequence

from rpnn.evaluation.bench.anytime import inf_quartiles
from rpnn.evaluation.stats import quartiles, summarise_runs

__all__ = ["order_records", "shown_budgets", "summarise"]


def order_records(records: Sequence[dict], state: dict) -> list[dict]:
    """Records in the bench's order (problem, planner, run), whatever order they came in."""
    pi = {p["id"]: i for i, p in enumerate(state["problems"])}
    pl = {p: i for i, p in enumerate(state["planners"])}
    keep = [r for r in records if r["problem"] in pi and r["planner"] in pl]
    return sorted(keep, key=lambda r: (pi[r["problem"]], pl[r["planner"]], r["run"]))


def groups_of(state: dict) -> list[str]:
    """Map groups in problem order."""
    return list(dict.fromkeys(p["group"] for p in state["problems"]))


def shown_budgets(state: dict) -> list[float]:
    """The budgets of ``state`` up to its time limit (all of them without one)."""
    limit = state["claim"].get("time_limit_s")
    return [b for b in state.get("budgets_s", []) if limit is None or b <= limit * (1 + 1e-9)]


def _ratio(cost, c_star):
    return None if cost is None else cost / c_star


def planner_stats(records: Sequence[dict], state: dict) -> dict:
    """Statistics of one planner's runs (module notes)."""
    s = summarise_runs(records)
    s["first_solution_time_s"] = inf_quartiles(r.get("first_solution_time_s") for r in records)
    s["first_solution_ratio"] = inf_quartiles(
        _ratio(r.get("first_solution_cost"), r["c_star"]) for r in records
    )
    n = len(records)
    s["time_to"] = {}
    for ratio in state["ratios"]:
        k = f"{ratio:g}"
        times = [r["time_to"].get(k) for r in records]
        reached = sum(r["samples_to"].get(k) is not None for r in records)
        s["time_to"][k] = {"reached": reached / n if n else None, **inf_quartiles(times)}
    s["cost_ratio_at"] = {
        k: inf_quartiles(_ratio(r["cost_at"].get(k), r["c_star"]) for r in records)
        for k in (f"{v:g}" for v in state["checkpoints"]["values"])
    }
    if "budgets_s" in state:  # benches made before the budgets have no target times
        reached = [r.get("target_time_s") for r in records]
        s["target_time_s"] = inf_quartiles(reached)
        s["within"] = {
            f"{b:g}": sum(t is not None and t <= b for t in reached) / n if n else None
            for b in state["budgets_s"]
        }
    return s


def summarise(records: Sequence[dict], state: dict) -> dict:
    """The bench's ``summary.json`` (module notes)."""
    records = order_records(records, state)
    planners = state["planners"]
    by_planner = {p: [r for r in records if r["planner"] == p] for p in planners}
    groups = groups_of(state)
    skipped: dict[str, int] = {}
    for s in state["skipped"]:
        skipped[s["reason"]] = skipped.get(s["reason"], 0) + 1
    return {
        "problems": len(state["problems"]),
        "runs": len(records),
        "skipped": skipped,
        "settings": {**state["claim"], "planners": planners, "seeds": state["seeds"]},
        "planners": planners,
        "groups": groups,
        "oracle_time_s": quartiles(p.get("oracle_time_s") for p in state["problems"]),
        "by_planner": {p: planner_stats(rs, state) for p, rs in by_planner.items()},
        "by_group": {
            g: {
                p: planner_stats([r for r in rs if r["group"] == g], state)
                for p, rs in by_planner.items()
            }
            for g in groups
        },
    }

"""``summary.json``, ``report.md``, the figures and the OMPL outputs of a bench."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from rpnn.evaluation.bench.figures import bench_figures
from rpnn.evaluation.bench.summary import order_records, shown_budgets, summarise
from rpnn.evaluation.report import (
    fmt_iqr,
    fmt_pct,
    markdown_table,
    provenance,
    provenance_section,
    write_json,
)
from rpnn.fileio import atomic_write_text

__all__ = ["PROVENANCE", "BenchResult", "render_report", "write_outputs"]

PROVENANCE = "provenance.json"


@dataclass(frozen=True)
class BenchResult:
    """Where a bench wrote its results.

    Attributes
    ----------
    out : Path
    report : Path
        ``report.md``.
    records : int
        Records in ``records.jsonl``.
    skipped : int
        Problems skipped (start/goal not free, goal unreachable).
    ompl_logs : list of Path
    arena_db : Path or None
    """

    out: Path
    report: Path
    records: int
    skipped: int
    ompl_logs: list[Path] = field(default_factory=list)
    arena_db: Path | None = None


def _ms(q: dict | None) -> str:
    return fmt_iqr(q, digits=-1, scale=1e3)


def _ratio(q: dict | None) -> str:
    return fmt_iqr(q, digits=3)


def _inf(q: dict, scale: float = 1.0, digits: int = -1) -> str:
    """``median [q1–q3]`` where an infinite quantile reads ``∞`` (not reached)."""
    if not q or not q.get("n"):
        return "–"

    def f(v):
        if v is None or v == float("inf"):
            return "∞"
        return f"{scale * v:.3g}" if digits < 0 else f"{scale * v:.{digits}f}"

    return f"{f(q['median'])} [{f(q['q1'])}–{f(q['q3'])}]"


def _overall(summary: dict) -> str:
    head = [
        "planner",
        "runs",
        "success",
        "solved",
        "total time (ms)",
        "cost / c*",
        "vertices",
        "samples",
        "first solution (ms)",
    ]
    rows = []
    for p, s in summary["by_planner"].items():
        rows.append(
            [
                f"`{p}`",
                s["n"],
                fmt_pct(s["success_rate"], 1),
                fmt_pct(s["solved_rate"], 1),
                _ms(s["total_time_s"]),
                _ratio(s["cost_ratio"]),
                fmt_iqr(s["vertices"]),
                fmt_iqr(s["samples"]),
                _inf(s["first_solution_time_s"], 1e3),
            ]
        )
    return markdown_table(head, rows)


def _by_group(summary: dict) -> str:
    planners = summary["planners"]
    head = ["map group"] + [f"`{p}`" for p in planners]
    rows = []
    for g, per in summary["by_group"].items():
        cells = []
        for p in planners:
            s = per[p]
            cells.append(
                "–" if not s["n"] else f"{fmt_pct(s['success_rate'])} · {_ms(s['total_time_s'])}"
            )
        rows.append([g] + cells)
    return markdown_table(head, rows, align="l" + "r" * len(planners))


def _anytime(summary: dict, state: dict) -> str:
    ratios = [f"{r:g}" for r in state["ratios"]]
    head = ["planner", "first solution (ms)", "first cost / c*"]
    head += [f"≤ {r} c*: reached · ms" for r in ratios]
    rows = []
    for p, s in summary["by_planner"].items():
        row = [f"`{p}`", _inf(s["first_solution_time_s"], 1e3), _inf(s["first_solution_ratio"])]
        for r in ratios:
            t = s["time_to"][r]
            row.append(f"{fmt_pct(t['reached'])} · {_inf(t, 1e3)}")
        rows.append(row)
    unit = state["checkpoints"]["unit"]
    values = [f"{v:g}" for v in state["checkpoints"]["values"]]
    head2 = ["planner"] + [f"{v} {'s' if unit == 'time_s' else 'samples'}" for v in values]
    rows2 = [
        [f"`{p}`"] + [_inf(s["cost_ratio_at"][v], digits=3) for v in values]
        for p, s in summary["by_planner"].items()
    ]
    return (
        markdown_table(head, rows) + "\n`cost / c*` (median [IQR]; ∞: no path yet) at "
        "fractions of the budget:\n\n" + markdown_table(head2, rows2)
    )


def _budgets(summary: dict, state: dict) -> str:
    """Success within each budget, per map group then over all: what a deadline gets."""
    budgets = shown_budgets(state)
    head = ["planner", *(f"≤ {1e3 * b:g} ms" for b in budgets), "time to target (ms)"]
    parts = []
    panels = [(g, summary["by_group"][g]) for g in summary["groups"]]
    if len(panels) > 1:
        panels.append(("all problems", summary["by_planner"]))
    for title, per in panels:
        rows = [
            [f"`{p}`", *(fmt_pct(s["within"][f"{b:g}"]) for b in budgets),
             _inf(s["target_time_s"], 1e3)]
            for p, s in per.items() if s.get("n") and "within" in s
        ]  # fmt: skip
        parts.append(
            f"**{title}**\n\n" + markdown_table(head, rows, align="l" + "r" * (len(head) - 1))
        )
    return "\n".join(parts)


def _is_car(state: dict) -> bool:
    """Whether the bench's problems are car problems (their identity names a robot)."""
    return any("robot" in p for p in state["problems"])


def _c_star_line(state: dict) -> str:
    if not _is_car(state):
        return "c* is the exact optimum (rpnn.oracle)"
    counts: dict[str, int] = {}
    for p in state["problems"]:
        counts[str(p.get("c_ref_source"))] = counts.get(str(p.get("c_ref_source")), 0) + 1
    sources = ", ".join(f"`{k}` {n}" for k, n in counts.items())
    return (
        "Car problems: c* is each problem's reference cost c_ref, the best of long runs of "
        f"other planners (no exact optimum exists; which run gave it: {sources})"
    )


def render_report(summary: dict, state: dict, prov: dict, figures: dict, extras: list[str]) -> str:
    """The markdown of ``report.md``."""
    claim = state["claim"]
    budget = f"{claim['sample_budget']} samples" + (
        f" or {claim['time_limit_s']:g} s" if claim.get("time_limit_s") else ""
    )
    mode = (
        "anytime: every planner runs to its budget"
        if claim["anytime"]
        else f"each run stops at cost ≤ {1 + claim['epsilon']:g} c*"
    )
    skipped = summary["skipped"]
    lines = [
        "# rpnn bench",
        "",
        f"{summary['problems']} problems from `{' '.join(claim['sources'])}`"
        + (
            f" ({sum(skipped.values())} skipped: "
            + ", ".join(f"{n} {k}" for k, n in skipped.items())
            + ")"
            if skipped
            else ""
        )
        + f"; {len(summary['planners'])} planners × {state['seeds']} seeds; budget {budget}; "
        f"{mode}. {_c_star_line(state)}; success = cost ≤ "
        f"{1 + claim['epsilon']:g} c* within the budget. Times are total times (a neural "
        "planner's inference included), median [IQR].",
        "",
        *(
            []
            if _is_car(state)
            else [f"Oracle time per problem: {_ms(summary['oracle_time_s'])} ms.", ""]
        ),
        "## All problems",
        "",
        _overall(summary),
        "## By map group (success · median total time in ms)",
        "",
        _by_group(summary),
        "## Anytime",
        "",
        _anytime(summary, state),
    ]
    if shown_budgets(state):
        lines += [
            "## Success within a time budget",
            "",
            f"The share of runs whose cost reached {1 + claim['epsilon']:g} c* within each "
            "total time (inference included); time to target: median [IQR] over all runs, "
            "∞ where fewer than that share got there.",
            "",
            _budgets(summary, state),
        ]
    lines += [
        "## Figures",
        "",
    ]
    lines += [f"![{name}](figures/{Path(p).name})" for name, p in figures.items()]
    lines += [
        "",
        "## Files",
        "",
        "- `records.jsonl`: one record per run; `summary.json`; "
        "`bench.json`: settings, problems, c*, skipped problems",
        *extras,
        "",
    ]
    lines.append(provenance_section(prov))
    return "\n".join(lines)


def write_outputs(out: Path, state: dict, records: Sequence[dict], *, ompl_log=None, arena_db=None):
    """Write ``summary.json``, ``report.md``, the figures and the optional OMPL outputs.

    Returns
    -------
    BenchResult
    """
    from rpnn.evaluation.bench.arena import write_arena_db
    from rpnn.evaluation.bench.ompl_log import write_ompl_logs

    out = Path(out)
    prov_path = out / PROVENANCE
    prov = json.loads(prov_path.read_text()) if prov_path.is_file() else provenance("", {})
    records = order_records(records, state)
    summary = summarise(records, state)
    write_json(out / "summary.json", summary)
    figures = bench_figures(records, state, out / "figures")
    extras, logs, db = [], [], None
    if ompl_log is not None:
        logs = write_ompl_logs(ompl_log, state, records, prov)
        extras.append(f"- OMPL benchmark logs, one per problem: `{ompl_log}` ({len(logs)} files)")
    if arena_db is not None:
        db = write_arena_db(arena_db, state, records, prov)
        extras.append(f"- Planner Arena database: `{arena_db}`")
    report = atomic_write_text(
        out / "report.md", render_report(summary, state, prov, figures, extras)
    )
    return BenchResult(
        out=out,
        report=report,
        records=len(records),
        skipped=len(state["skipped"]),
        ompl_logs=logs,
        arena_db=db,
    )

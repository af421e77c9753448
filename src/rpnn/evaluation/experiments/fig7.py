"""Fig. 7: trees and final paths of RRT*, NEED-RRT*, MPT-RRT*, RPNN-RRT* per scenario.

Rows: planners (``planners``); columns: the seven scenarios. One run per panel with the
seed ``run_seed(seed, "figure", scenario, run)`` (the same for every planner); gray:
tree edges, red: final path, deep red: the predicted region sampled from.
"""

from __future__ import annotations

from rpnn.evaluation.experiments import _panels
from rpnn.evaluation.experiments._common import Context
from rpnn.evaluation.figures import label, problem_grid
from rpnn.evaluation.report import (
    markdown_table,
    provenance_section,
    write_json,
)
from rpnn.fileio import atomic_write_text

Config = _panels.PanelConfig
KEY_FIELDS = _panels.KEY_FIELDS
summarise = _panels.summarise


def collect(ctx: Context) -> None:
    _panels.collect_trees(ctx, range(1, 100), ctx.config.planners)


def write_report(ctx: Context, records: list[dict], summary: dict, prov: dict) -> None:
    write_json(ctx.out / "summary.json", {"experiment": ctx.config.experiment, **summary})
    planners = [p for p in ctx.config.planners if any(r["planner"] == p for r in records)]
    numbers = sorted({r["scenario"] for r in records})
    by = {(r["scenario"], r["planner"]): r for r in records}
    panels = [
        [_panels.load_panel(ctx.out, by[(k, p)], _panels.tree_title(by[(k, p)], f"S{k}: "))
         if (k, p) in by else None for k in numbers]
        for p in planners
    ]  # fmt: skip
    fig = problem_grid(panels, ctx.out / "fig7.png", row_labels=[label(p) for p in planners])
    rows = [
        [p, *[f"{by[(k, p)]['vertices']} v, {by[(k, p)]['total_time_s']:.3f} s"
              + ("" if by[(k, p)]["success"] else " ✗") if (k, p) in by else "–"
              for k in numbers]]
        for p in planners
    ]  # fmt: skip
    text = [
        f"# Fig. 7 — vertices and exploration per planner ({ctx.config.scale} scale)\n",
        "One run per panel (run index "
        f"{ctx.config.run}, the same seed for every planner in a scenario), stop rule "
        f"{1 + ctx.config.epsilon:g} c* or {ctx.config.max_samples} samples. Gray: tree "
        "edges (vertices at their ends); red: final path; deep red: predicted region. "
        "✗ = not within the target cost.\n",
        f"![Fig. 7]({fig.name})\n",
        markdown_table(["planner", *[f"S{k}" for k in numbers]], rows),
        "\n" + provenance_section(prov, ctx.resources().get("checkpoints")),
    ]
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

"""Fig. 1: RRT*, NEED-RRT* and RPNN-RRT* on one scenario (``scenario``, default 1).

Map, predicted region (deep red), tree (gray) and path, titled with each run's total
time as in the paper ("RRT* using 0.94 second"). One run, seed
``run_seed(seed, "figure", scenario, run)``.
"""

from __future__ import annotations

from dataclasses import dataclass

from rpnn.evaluation import paper
from rpnn.evaluation.experiments import _panels
from rpnn.evaluation.experiments._common import Context
from rpnn.evaluation.figures import label, problem_grid
from rpnn.evaluation.report import (
    markdown_table,
    provenance_section,
    write_json,
)
from rpnn.fileio import atomic_write_text

KEY_FIELDS = _panels.KEY_FIELDS
summarise = _panels.summarise


@dataclass(frozen=True)
class Fig1Config(_panels.PanelConfig):
    """Fig. 1's config: the panel keys and the scenario shown (default 1)."""

    scenario: int = 1

    def __post_init__(self) -> None:
        super().__post_init__()
        self._check_ints(("scenario",), 1)


Config = Fig1Config


def collect(ctx: Context) -> None:
    _panels.collect_trees(ctx, [ctx.config.scenario], ctx.config.planners)


def write_report(ctx: Context, records: list[dict], summary: dict, prov: dict) -> None:
    write_json(ctx.out / "summary.json", {"experiment": "fig1", **summary})
    recs = [r for r in records if r["scenario"] == ctx.config.scenario]
    order = {p: i for i, p in enumerate(ctx.config.planners)}
    recs.sort(key=lambda r: order.get(r["planner"], 99))
    panels = [[_panels.load_panel(ctx.out, r, _panels.tree_title(r)) for r in recs]]
    fig = problem_grid(panels, ctx.out / "fig1.png", panel_in=3.2) if recs else None
    rows = [
        [label(r["planner"]), f"{r['total_time_s']:.3f}", f"{r['inference_time_s']:.3f}",
         r["vertices"], "yes" if r["success"] else "no",
         f"{paper.FIG1_TIME_S[r['planner']]:.2f}" if r["planner"] in paper.FIG1_TIME_S else "–"]
        for r in recs
    ]  # fmt: skip
    fam = recs[0]["family"] if recs else "?"
    text = [
        f"# Fig. 1 — sampling and exploration on scenario {ctx.config.scenario} ({fam}), "
        f"{ctx.config.scale} scale\n",
        "One run per planner with the same seed; gray: tree, red: path, deep red: the "
        "predicted region. The paper's times are for its own (unnamed) map.\n",
        f"![Fig. 1]({fig.name})\n" if fig else "(no records)\n",
        markdown_table(
            ["planner", "total s", "inference s", "vertices", "within 1.03 c*", "paper s"], rows
        ),  # fmt: skip
        "\n" + provenance_section(prov, ctx.resources().get("checkpoints")),
    ]
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

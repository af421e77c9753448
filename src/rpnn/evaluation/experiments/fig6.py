"""Fig. 6: the scenarios with their true optimal path, then NEED / MPT / RPNN regions.

Rows: the maps with the exact optimal path and the ground-truth region, then one row per
model (``models``) with its predicted region (deep red, thresholded at ``threshold``);
columns: the seven scenarios. Each record carries the region's Dice, path coverage and
connectivity.
"""

from __future__ import annotations

from dataclasses import dataclass

from rpnn.evaluation.config import CommonConfig
from rpnn.evaluation.experiments import _panels
from rpnn.evaluation.experiments._common import Context
from rpnn.evaluation.figures import problem_grid
from rpnn.evaluation.report import (
    markdown_table,
    provenance_section,
    write_json,
)
from rpnn.fileio import atomic_write_text

KEY_FIELDS = _panels.KEY_FIELDS
MODELS = ("need", "mpt", "rpnn")
NAMES = {"truth": "true path", "need": "NEED", "mpt": "MPT", "rpnn": "RPNN", "unet": "UNet"}
summarise = _panels.summarise


@dataclass(frozen=True)
class Fig6Config(CommonConfig):
    """Fig. 6's config: the common keys and the probability threshold of the regions."""

    threshold: float = 0.5


Config = Fig6Config


def collect(ctx: Context) -> None:
    from rpnn.metrics import evaluate_sample

    cfg = ctx.config
    models = [m for m in MODELS if m in cfg.models] or list(MODELS)
    ds, scenarios, predictors, _, _ = _panels.setup(ctx, models=models)
    store = ctx.store(KEY_FIELDS)
    for sc in scenarios:
        s = ds[sc.index]
        head = {"experiment": "fig6", "scale": cfg.scale, "scenario": sc.number,
                "family": sc.family, "sample_index": sc.index}  # fmt: skip
        base = {"occupancy": s.occupancy, "start_xy": s.start_xy, "goal_xy": s.goal_xy}
        if not store.done((sc.number, "truth")):
            a = _panels.save_arrays(ctx, f"s{sc.number}-truth", **base, region=s.region,
                                    path_xy=s.path_xy)  # fmt: skip
            store.append({**head, "method": "truth", "c_star": s.cost, "arrays": a})
        for m, pred in predictors.items():
            if store.done((sc.number, m)):
                continue
            region = pred.probabilities([s.problem()])[0] >= cfg.threshold
            metrics = evaluate_sample(region, s.region, s.occupancy, s.path_xy, s.start_xy,
                                      s.goal_xy)  # fmt: skip
            a = _panels.save_arrays(ctx, f"s{sc.number}-{m}", **base, region=region)
            store.append({**head, "method": m, **metrics, "arrays": a})


def write_report(ctx: Context, records: list[dict], summary: dict, prov: dict) -> None:
    write_json(ctx.out / "summary.json", {"experiment": "fig6", **summary})
    methods = ["truth", *[m for m in MODELS if any(r["method"] == m for r in records)]]
    numbers = sorted({r["scenario"] for r in records})
    by = {(r["scenario"], r["method"]): r for r in records}
    panels = [
        [_panels.load_panel(ctx.out, by[(k, m)], f"S{k} ({by[(k, m)]['family']})" if m ==
                            "truth" else f"Dice {100 * by[(k, m)]['dice']:.1f} %")
         if (k, m) in by else None for k in numbers]
        for m in methods
    ]  # fmt: skip
    fig = problem_grid(panels, ctx.out / "fig6.png", row_labels=[NAMES[m] for m in methods])
    rows = [
        [NAMES[m], *[f"{100 * by[(k, m)]['dice']:.1f} / {100 * by[(k, m)]['path_coverage']:.0f}"
                     + ("" if by[(k, m)]["connectivity"] else " ✗") if (k, m) in by else "–"
                     for k in numbers]]
        for m in methods[1:]
    ]  # fmt: skip
    text = [
        f"# Fig. 6 — predicted regions on the scenarios ({ctx.config.scale} scale)\n",
        "Row 1: each scenario with its exact optimal path (red) and ground-truth region; "
        "then each model's predicted region (deep red; black: obstacles).\n",
        f"![Fig. 6]({fig.name})\n",
        "Dice % / path coverage % per panel; ✗ = the region does not join start and goal.\n",
        markdown_table(["model", *[f"S{k}" for k in numbers]], rows),
        "\n" + provenance_section(prov, ctx.resources().get("checkpoints")),
    ]
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

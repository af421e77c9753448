"""Fig. 8: box plots of total time per scenario and planner, from Table 4's records.

Fig. 8 runs nothing of its own: it reads ``table4_out/records.jsonl`` (default
``reports/table4-<scale>``) and, when that file is absent, runs Table 4 first with
``table4_config`` (default: the shipped ``<scale>/table4.yaml``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rpnn.evaluation.config import ExperimentConfig
from rpnn.evaluation.experiments._common import Context
from rpnn.evaluation.figures import fig8_boxplots
from rpnn.evaluation.report import provenance_section, write_json
from rpnn.evaluation.stats import group_records, summarise_runs
from rpnn.fileio import atomic_write_text

KEY_FIELDS = ()


@dataclass(frozen=True)
class Fig8Config(ExperimentConfig):
    """Fig. 8's config: which Table 4 it is drawn from, which planners it shows.

    Parameters
    ----------
    table4_config, table4_out : str or None
        The Table 4 config and output it reads (default: the same scale's).
    planners : tuple of str
        The planners shown, in this order (default: Table 4's order); registry names.
    """

    table4_config: str | None = None
    table4_out: str | None = None
    planners: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "planners", tuple(self.planners))
        self._check_planners(self.planners)


Config = Fig8Config


def _table4_out(ctx: Context) -> Path:
    from rpnn.evaluation.experiments import default_out

    return Path(ctx.config.table4_out or default_out("table4", ctx.config.scale))


def records_path(ctx: Context) -> Path:
    """Fig. 8 is drawn from Table 4's records."""
    return _table4_out(ctx) / "records.jsonl"


def collect(ctx: Context) -> None:
    """Run Table 4 (resuming it) when its records are absent."""
    if records_path(ctx).exists():
        return
    from rpnn.evaluation.config import load_config
    from rpnn.evaluation.experiments import reproduce

    cfg = load_config("table4", scale=ctx.config.scale, path=ctx.config.table4_config)
    cmd = f"rpnn reproduce table4 --scale {cfg.scale}"
    cmd += f" --config {ctx.config.table4_config}" if ctx.config.table4_config else ""
    cmd += f" --out {ctx.config.table4_out}" if ctx.config.table4_out else ""
    reproduce(cfg, _table4_out(ctx), command=cmd + f"  (for: {ctx.command})",
              progress=ctx.progress, backend=ctx.backend, precision=ctx.precision,
              threads=ctx.threads, executor=ctx.executor)  # fmt: skip


def _planners(ctx: Context, records: list[dict]) -> list[str]:
    from rpnn.evaluation.experiments.table4 import _planner_order

    order = _planner_order(records)
    return [p for p in ctx.config.planners if p in order] if ctx.config.planners else order


def summarise(records: list[dict]) -> dict:
    """Statistics per scenario and planner (the boxes: median and quartiles; the marks: mean)."""
    sc = [r for r in records if r.get("part") == "scenarios"]
    return {
        "groups": [
            {"scenario": k[0], "family": k[1], "planner": k[2], **summarise_runs(rs)}
            for k, rs in group_records(sc, ("scenario", "family", "planner")).items()
        ]
    }


def write_report(ctx: Context, records: list[dict], summary: dict, prov: dict) -> None:
    ctx.out.mkdir(parents=True, exist_ok=True)
    write_json(ctx.out / "summary.json", {"experiment": "fig8", **summary})
    fig = fig8_boxplots(records, _planners(ctx, records), ctx.out / "fig8.png")
    text = [
        f"# Fig. 8 — calculation time per scenario ({ctx.config.scale} scale)\n",
        "Total time (inference + planning) of every Table 4 scenario run, log scale. Box: "
        "q1–q3 with the median in bold; whiskers: the most extreme runs within 1.5 IQR of "
        "the box (as in the paper); dots: runs beyond; white diamond: the mean, the "
        'statistic of Table 4 ("the average calculation time", §4.3). Drawn from '
        f"`{records_path(ctx)}` ({len(records)} records); the numbers are in its "
        "`report.md` and in `summary.json` here.\n",
        f"![Fig. 8]({fig.name})\n" if fig else "(no scenario records)\n",
        provenance_section(prov),
    ]
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

"""The bench's figures, drawn from its records alone (matplotlib Agg, no pyplot state).

One column per map group, after a column for all problems (only the "all" column when
there is one group or more than :data:`MAX_GROUP_PANELS`):

* ``boxplots.png``: total time (log axis) and ``cost / c*`` per planner, box plots with
  whiskers at 1.5 IQR (``cost / c*`` over the runs that found a path);
* ``success.png``: the share of runs that reached ``(1 + epsilon) c*``, per planner;
* ``anytime.png``: ``cost / c*`` against total time, the median over runs as a line and
  the quartiles as a band (:func:`rpnn.evaluation.bench.anytime.cost_curves`; a run
  without a solution yet counts as infinite, so a line starts once half the runs have a
  path);
* ``budget.png`` (runs that record ``target_time_s``): the share of runs that reached
  ``(1 + epsilon) c*`` within each total time, against that time budget (log axis), with
  the report's budgets marked.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from rpnn.evaluation.bench.anytime import cost_curves, time_grid
from rpnn.evaluation.bench.summary import shown_budgets
from rpnn.evaluation.figures import label, save_figure

__all__ = ["MAX_GROUP_PANELS", "bench_figures"]

#: Most map groups drawn one per column.
MAX_GROUP_PANELS = 6


def _panels(records: Sequence[dict], groups: Sequence[str]) -> list[tuple[str, list[dict]]]:
    panels = [("all problems", list(records))]
    if 1 < len(groups) <= MAX_GROUP_PANELS:
        panels += [(g, [r for r in records if r["group"] == g]) for g in groups]
    return panels


def _figure(nrow: int, ncol: int, w: float = 3.2, h: float = 3.0):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(w * ncol, h * nrow), layout="constrained")
    return fig, fig.subplots(nrow, ncol, squeeze=False)


def _boxes(ax, data: list[list[float]], planners: Sequence[str]) -> None:
    keep = [i for i, d in enumerate(data) if d]
    if not keep:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
        return
    bp = ax.boxplot(
        [data[i] for i in keep],
        whis=1.5,
        patch_artist=True,
        widths=0.6,
        medianprops={"color": "black", "lw": 1.5},
        flierprops={"marker": "o", "ms": 2.5},
    )
    for patch, i in zip(bp["boxes"], keep):
        patch.set_facecolor(f"C{i}")
        patch.set_alpha(0.55)
    ax.set_xticks(
        range(1, len(keep) + 1),
        [label(planners[i]) for i in keep],
        rotation=60,
        ha="right",
        fontsize=7,
    )
    ax.grid(axis="y", which="both", alpha=0.3)


def boxplots(records, planners, groups, path: Path) -> Path:
    panels = _panels(records, groups)
    fig, axes = _figure(2, len(panels))
    for j, (title, recs) in enumerate(panels):
        times = [
            [max(r["total_time_s"], 1e-6) for r in recs if r["planner"] == p] for p in planners
        ]
        ratios = [
            [r["cost_ratio"] for r in recs if r["planner"] == p and r["cost_ratio"]]
            for p in planners
        ]
        _boxes(axes[0][j], times, planners)
        axes[0][j].set_yscale("log")
        axes[0][j].set_title(title, fontsize=9)
        _boxes(axes[1][j], ratios, planners)
    axes[0][0].set_ylabel("total time (s)")
    axes[1][0].set_ylabel("cost / c*")
    return save_figure(fig, path)


def success_bars(records, planners, groups, path: Path) -> Path:
    panels = _panels(records, groups)
    fig, axes = _figure(1, 1, w=max(4.0, 0.9 * len(panels) * max(len(planners), 2) / 2))
    ax = axes[0][0]
    width = 0.8 / len(planners)
    for i, p in enumerate(planners):
        rates = []
        for _, recs in panels:
            mine = [r for r in recs if r["planner"] == p]
            rates.append(100 * np.mean([r["success"] for r in mine]) if mine else 0.0)
        ax.bar(
            np.arange(len(panels)) + (i - (len(planners) - 1) / 2) * width,
            rates,
            width,
            color=f"C{i}",
            alpha=0.8,
            label=label(p),
        )
    ax.set_xticks(range(len(panels)), [t for t, _ in panels], fontsize=8)
    ax.set_ylim(0, 105)
    ax.set_ylabel("success (%)")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(axis="y", alpha=0.3)
    return save_figure(fig, path)


def _finish(fig, axes, ylabel: str, path: Path) -> Path:
    """The first panel's y label and legend (when anything was drawn), then save."""
    axes[0][0].set_ylabel(ylabel)
    if axes[0][0].get_legend_handles_labels()[0]:
        axes[0][0].legend(fontsize=7)
    return save_figure(fig, path)


def anytime_curves(records, planners, groups, path: Path) -> Path:
    panels = _panels(records, groups)
    fig, axes = _figure(1, len(panels), w=3.6)
    for j, (title, recs) in enumerate(panels):
        ax = axes[0][j]
        grid = time_grid(recs)
        top = 1.0
        for i, p in enumerate(planners):
            c = cost_curves([r for r in recs if r["planner"] == p], grid)
            if not c["n"]:
                continue
            med = np.where(np.isfinite(c["median"]), c["median"], np.nan)
            hi = np.minimum(c["q3"], 10.0)  # a band open upwards runs off the top
            ax.plot(grid, med, color=f"C{i}", lw=1.5, label=label(p))
            ax.fill_between(
                grid,
                np.minimum(c["q1"], 10.0),
                hi,
                where=np.isfinite(c["q1"]),
                color=f"C{i}",
                alpha=0.2,
                lw=0,
            )
            top = max(top, float(np.nanmax(med, initial=1.0)))
        ax.set_xscale("log")
        ax.set_ylim(0.99, min(top * 1.05, 3.0))
        ax.set_xlabel("total time (s)")
        ax.set_title(title, fontsize=9)
        ax.grid(which="both", alpha=0.3)
    return _finish(fig, axes, "cost / c*  (median, IQR)", path)


def budget_curves(records, planners, groups, budgets, path: Path) -> Path:
    """Success against the time budget: the empirical CDF of each planner's time to its
    target, runs that never got there included (so a curve ends below 100 % then)."""
    panels = _panels(records, groups)
    fig, axes = _figure(1, len(panels), w=3.6)
    times = [r["target_time_s"] for r in records if r.get("target_time_s") is not None]
    lo = min([*times, *budgets, 1e-3]) * 0.8
    hi = max([*times, *budgets, 1e-2]) * 1.2
    grid = np.geomspace(lo, hi, 200)
    for j, (title, recs) in enumerate(panels):
        ax = axes[0][j]
        for i, p in enumerate(planners):
            mine = [r.get("target_time_s") for r in recs if r["planner"] == p]
            if not mine:
                continue
            t = np.sort([x for x in mine if x is not None])
            share = 100.0 * np.searchsorted(t, grid, side="right") / len(mine)
            ax.plot(grid, share, color=f"C{i}", lw=1.5, label=label(p))
        for b in budgets:
            ax.axvline(b, color="0.7", lw=0.6, ls=":")
        ax.set_xscale("log")
        ax.set_ylim(0, 101)
        ax.set_xlabel("time budget (s, total)")
        ax.set_title(title, fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    return _finish(fig, axes, "solved to target within budget (%)", path)


def bench_figures(records: Sequence[dict], state: dict, folder: Path) -> dict[str, Path]:
    """Draw the three figures into ``folder``; ``{name: path}`` (none without records)."""
    if not records:
        return {}
    planners = [p for p in state["planners"] if any(r["planner"] == p for r in records)]
    groups = list(dict.fromkeys(p["group"] for p in state["problems"]))
    return {
        "boxplots": boxplots(records, planners, groups, folder / "boxplots.png"),
        "success": success_bars(records, planners, groups, folder / "success.png"),
        "anytime": anytime_curves(records, planners, groups, folder / "anytime.png"),
        **(
            {
                "budget": budget_curves(
                    records, planners, groups, shown_budgets(state), folder / "budget.png"
                )
            }
            if shown_budgets(state) and any("target_time_s" in r for r in records)
            else {}
        ),  # fmt: skip
    }

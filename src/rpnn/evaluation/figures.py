"""Figures drawn only from stored records and arrays (matplotlib Agg, no pyplot state).

* :func:`fig8_boxplots` -- total time per scenario and planner (paper Fig. 8): box plots
  on a log axis, whiskers at 1.5 IQR, outliers as dots, the mean (Table 4's statistic) as
  a white diamond.
* :func:`problem_grid` -- a grid of map panels (map, region, tree, path) for Figs. 1, 6
  and 7, from the arrays stored beside the records.
Every PNG is written atomically (:func:`rpnn.fileio.atomic_output`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rpnn.fileio import atomic_output

__all__ = ["fig8_boxplots", "problem_grid", "save_figure"]

LABELS = {
    "rrt-star": "RRT*",
    "informed-rrt-star": "Informed RRT*",
    "need-rrt-star": "NEED-RRT*",
    "mpt-rrt-star": "MPT-RRT*",
    "unet-rrt-star": "UNet-RRT*",
    "rpnn-rrt-star-paper": "RPNN-RRT*",
    "rpnn-rrt-star": "RPNN-RRT* (robust)",
    "rpnn-informed-rrt-star": "RPNN-Inf. RRT*",
    "ompl-rrt-star": "OMPL RRT*",
    "ompl-informed-rrt-star": "OMPL Inf. RRT*",
    "ompl-bit-star": "OMPL BIT*",
}


#: How Fig. 8 marks the mean on each box.
MEAN_MARKER = {"marker": "D", "markerfacecolor": "white", "markeredgecolor": "black", "ms": 4}


def label(planner: str) -> str:
    """Display name of a planner."""
    return LABELS.get(planner, planner)


def save_figure(fig, path: str | Path, dpi: int = 110) -> Path:
    """Write a matplotlib ``Figure`` as PNG atomically."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    with atomic_output(path, suffix=".png") as tmp:
        fig.savefig(tmp, format="png", dpi=dpi, bbox_inches="tight")
    return Path(path)


def fig8_boxplots(records: list[dict], planners: list[str], path: str | Path) -> Path | None:
    """Box plots of total time per scenario and planner (paper Fig. 8).

    Box q1–q3, the median as a bold line (as in the paper), whiskers at 1.5 IQR, runs
    beyond as dots, and the mean of the runs (the statistic of the paper's Table 4) as a
    white diamond.

    Parameters
    ----------
    records : list of dict
        Table 4 records; those with ``part == "scenarios"`` are drawn.
    planners : list of str
        Planners to show, in order.
    path : path
        PNG to write.

    Returns
    -------
    Path or None
        ``None`` when there is nothing to draw.
    """
    from matplotlib.figure import Figure

    recs = [r for r in records if r.get("part") == "scenarios"]
    scenarios = sorted({r["scenario"] for r in recs})
    if not scenarios:
        return None
    family = {r["scenario"]: r["family"] for r in recs}
    ncol = min(4, len(scenarios))
    nrow = -(-len(scenarios) // ncol)
    fig = Figure(figsize=(3.2 * ncol, 3.4 * nrow), layout="constrained")
    axes = np.atleast_1d(fig.subplots(nrow, ncol, squeeze=False)).ravel()
    colors = [f"C{i}" for i in range(len(planners))]
    for ax, k in zip(axes, scenarios):
        data = [
            [max(r["total_time_s"], 1e-6) for r in recs if r["scenario"] == k and r["planner"] == p]
            for p in planners
        ]
        keep = [i for i, d in enumerate(data) if d]
        bp = ax.boxplot(
            [data[i] for i in keep], whis=1.5, patch_artist=True, widths=0.6,
            medianprops={"color": "black", "lw": 2}, flierprops={"marker": "o", "ms": 3},
            showmeans=True, meanprops=MEAN_MARKER,
        )  # fmt: skip
        for patch, i in zip(bp["boxes"], keep):
            patch.set_facecolor(colors[i])
            patch.set_alpha(0.55)
        ax.set_yscale("log")
        ax.set_xticks(range(1, len(keep) + 1), [label(planners[i]) for i in keep],
                      rotation=60, ha="right", fontsize=7)  # fmt: skip
        ax.set_title(f"Scenario {k} ({family[k]})", fontsize=9)
        ax.grid(axis="y", which="both", alpha=0.3)
    for ax in axes[len(scenarios) :]:
        ax.set_visible(False)
    for ax in axes[::ncol]:
        ax.set_ylabel("total time (s)")
    return save_figure(fig, path)


def problem_grid(panels: list[list[dict | None]], path: str | Path, *, row_labels=None,
                 panel_in: float = 2.2) -> Path:  # fmt: skip
    """A grid of map panels.

    Parameters
    ----------
    panels : list of list of dict or None
        ``panels[row][col]``: keyword arguments of :func:`rpnn.viz.render_problem`
        (``occupancy`` (H, W) bool, ``start_xy``, ``goal_xy``, optional ``region``,
        ``tree`` (E, 2, 2), ``path_xy`` (N, 2)) plus an optional ``title``; ``None``
        leaves a panel blank.
    path : path
        PNG to write.
    row_labels : list of str, optional
    panel_in : float
        Panel side in inches.
    """
    from matplotlib.figure import Figure

    from rpnn.viz import render_problem

    nrow, ncol = len(panels), max(len(r) for r in panels)
    fig = Figure(figsize=(panel_in * ncol, panel_in * nrow + 0.3), layout="constrained")
    axes = fig.subplots(nrow, ncol, squeeze=False)
    for i, row in enumerate(panels):
        for j in range(ncol):
            ax = axes[i][j]
            p = row[j] if j < len(row) else None
            if p is None:
                ax.set_visible(False)
                continue
            kw = {k: v for k, v in p.items() if k not in ("occupancy", "title")}
            render_problem(ax, np.asarray(p["occupancy"], bool), path_width=1.2,
                           marker_size=4.5, **kw)  # fmt: skip
            if p.get("title"):
                ax.set_title(p["title"], fontsize=7)
            if j == 0 and row_labels:
                ax.set_ylabel(row_labels[i], fontsize=9)
    return save_figure(fig, path)


def seed_dice_figure(rows: list[dict], path: str | Path, *, title: str = "") -> Path:
    """Dice per row: each seed's score, our mean ± std, and the paper's figure beside it.

    Parameters
    ----------
    rows : list of dict
        In display order: ``label`` (str), ``values`` (our per-seed Dice, %), ``paper``
        (the paper's Dice, %, or ``None``) and optionally ``paper_std``.
    path : path
        PNG to write.
    title : str
    """
    from matplotlib.figure import Figure

    from rpnn.evaluation.seeds import seed_summary

    fig = Figure(figsize=(1.1 * len(rows) + 2.0, 3.6), layout="constrained")
    ax = fig.subplots()
    x = np.arange(len(rows), dtype=float)
    for i, row in enumerate(rows):
        s = seed_summary(row["values"])
        ax.scatter(np.full(s["n"], x[i] - 0.12), s["values"], s=14, color="0.55", zorder=2,
                   label="a seed" if i == 0 else None)  # fmt: skip
        err = 0.0 if np.isnan(s["std"]) else s["std"]
        ax.errorbar(x[i] - 0.12, s["mean"], yerr=err, fmt="o", color="C0", capsize=4,
                    zorder=3, label="ours: mean ± std over seeds" if i == 0 else None)  # fmt: skip
        if row.get("paper") is not None:
            ax.errorbar(x[i] + 0.12, row["paper"], yerr=row.get("paper_std") or 0.0, fmt="s",
                        color="C3", capsize=4, zorder=3,
                        label="paper" if i == 0 else None)  # fmt: skip
    ax.set_xticks(x, [r["label"] for r in rows], rotation=20, ha="right")
    ax.set_ylabel("test Dice (%)")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    if title:
        ax.set_title(title)
    return save_figure(fig, path)

"""Pictures of maps and planning problems (matplotlib figures).

:func:`render_problem` draws a map, a promising region, a tree and a path on a matplotlib
``Axes``; :func:`save_problem_figure` writes that picture to a PNG. They use matplotlib's
Agg canvas directly (no screen, no pyplot state); matplotlib is imported only when they
are called. The start and goal have the model input's colours
(:data:`rpnn.maps.encoding.START_RGB`, :data:`~rpnn.maps.encoding.GOAL_RGB`); the model
input itself is :func:`rpnn.maps.encoding.encode_input`.

All drawing is in cell units ``(x, y)`` with ``y`` downwards: the image of an ``(H, W)``
map spans ``x in [0, W]``, ``y in [0, H]`` (``imshow`` extent ``[0, W, H, 0]``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rpnn.maps.encoding import GOAL_RGB, START_RGB
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.poses import CarProblem

__all__ = ["REGION_RGBA", "render_problem", "save_problem_figure"]

REGION_RGBA = (0.55, 0.0, 0.0, 0.6)
"""Colour of a promising region in figures (deep red, semi-transparent; paper Fig. 6/7)."""
PATH_COLOR = "#ff1a1a"
FOOTPRINT_COLOR = "#1f3a93"
TREE_COLOR = "0.55"


def _unpack(problem_or_grid):
    """(occupancy, start_xy or None, goal_xy or None)."""
    if isinstance(problem_or_grid, (PlanningProblem, CarProblem)):
        p = problem_or_grid
        return p.map.occupancy, p.start_xy, p.goal_xy
    if isinstance(problem_or_grid, GridMap):
        return problem_or_grid.occupancy, None, None
    occ = np.asarray(problem_or_grid)
    if occ.ndim != 2:
        raise ValueError(
            "expected a PlanningProblem, a GridMap or an (H, W) occupancy array, "
            f"got an array of shape {occ.shape}"
        )
    return occ.astype(bool), None, None


def render_problem(
    ax,
    problem_or_grid,
    *,
    path_xy=None,
    region=None,
    tree=None,
    start_xy=None,
    goal_xy=None,
    footprints=None,
    path_width: float = 1.6,
    marker_size: float = 7.0,
):
    """Draw a map and, optionally, a region, a tree, a path, a start and a goal.

    Obstacles are black and free space white; the region is deep red and
    semi-transparent (as in the paper's Fig. 6/7), tree edges grey, the path red, the
    start a red disk and the goal a blue disk. Coordinates are cell units with ``y``
    downwards (``imshow`` extent ``[0, W, H, 0]``); ticks are hidden.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    problem_or_grid : PlanningProblem, CarProblem, GridMap or ndarray of shape (H, W), bool
        A problem supplies the start and goal unless ``start_xy``/``goal_xy`` are given.
    path_xy : ndarray of shape (N, 2), float, optional
        Path vertices ``(x, y)``.
    region : ndarray of shape (H, W), bool, optional
        Promising region (e.g. an oracle label or a thresholded prediction).
    tree : ndarray of shape (E, 2, 2), float, optional
        Tree edges as segments ``[[x0, y0], [x1, y1]]``.
    start_xy, goal_xy : array_like of shape (2,), optional
        Override (or supply, for a bare map) the start and goal.
    footprints : sequence of ndarray of shape (K, 2), optional
        Polygons drawn as outlines over the path (a car's footprint along it,
        :meth:`rpnn.maps.poses.Footprint.polygon`).
    path_width, marker_size : float
        Line width of the path and size of the start/goal markers, in points.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.
    """
    from matplotlib.collections import LineCollection

    occ, start, goal = _unpack(problem_or_grid)
    start = start if start_xy is None else start_xy
    goal = goal if goal_xy is None else goal_xy
    h, w = occ.shape
    extent = (0, w, h, 0)
    ax.imshow(
        np.where(occ, 0.0, 1.0),
        cmap="gray",
        vmin=0.0,
        vmax=1.0,
        interpolation="nearest",
        extent=extent,
        zorder=0,
    )
    if region is not None:
        reg = np.asarray(region, dtype=bool)
        if reg.shape != (h, w):
            raise ValueError(f"region must have the map's shape {(h, w)}, got {reg.shape}")
        rgba = np.zeros((h, w, 4), dtype=np.float32)
        rgba[reg] = REGION_RGBA
        ax.imshow(rgba, interpolation="nearest", extent=extent, zorder=1)
    if tree is not None:
        segs = np.asarray(tree, dtype=np.float64).reshape(-1, 2, 2)
        if len(segs):
            ax.add_collection(LineCollection(segs, colors=TREE_COLOR, linewidths=0.4, zorder=2))
    if path_xy is not None:
        p = np.asarray(path_xy, dtype=np.float64).reshape(-1, 2)
        ax.plot(p[:, 0], p[:, 1], color=PATH_COLOR, lw=path_width, zorder=3)
    if footprints is not None:
        from matplotlib.collections import PolyCollection

        polys = [np.asarray(q, dtype=np.float64) for q in footprints]
        ax.add_collection(PolyCollection(polys, facecolors="none", edgecolors=FOOTPRINT_COLOR,
                                         linewidths=0.8, zorder=3.5))  # fmt: skip
    for xy, rgb in ((start, START_RGB), (goal, GOAL_RGB)):
        if xy is not None:
            x, y = np.asarray(xy, dtype=np.float64).reshape(2)
            ax.plot([x], [y], "o", ms=marker_size, mfc=rgb, mec="white", mew=0.8, zorder=4)
    ax.set_xlim(0, w)
    ax.set_ylim(h, 0)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return ax


def save_problem_figure(
    path,
    problem_or_grid,
    *,
    title: str | None = None,
    width_in: float = 3.0,
    dpi: int = 100,
    **render_kwargs,
) -> Path:
    """Render a problem with :func:`render_problem` and write it as a PNG.

    Parameters
    ----------
    path : str or Path
        Output file (parent folders are created).
    problem_or_grid : PlanningProblem, GridMap or ndarray of shape (H, W), bool
    title : str, optional
        Drawn above the map.
    width_in : float
        Figure width in inches; the height follows the map's aspect ratio.
    dpi : int
        Resolution of the PNG.
    **render_kwargs
        ``path_xy``, ``region``, ``tree``, ``start_xy``, ``goal_xy``, ... as for
        :func:`render_problem`.

    Returns
    -------
    Path
        The written file.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    occ, _, _ = _unpack(problem_or_grid)
    h, w = occ.shape
    extra = 0.3 if title else 0.0
    fig = Figure(figsize=(width_in, width_in * h / w + extra), dpi=dpi)
    FigureCanvasAgg(fig)
    top = 1.0 - extra / (width_in * h / w + extra)
    ax = fig.add_axes((0.0, 0.0, 1.0, top))
    render_problem(ax, problem_or_grid, **render_kwargs)
    if title:
        ax.set_title(title, fontsize=9)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    return out

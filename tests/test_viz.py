"""Matplotlib figures of maps and planning problems."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from rpnn.maps import GridMap, PlanningProblem
from rpnn.viz import render_problem, save_problem_figure


def _problem(shape=(64, 64)) -> PlanningProblem:
    occ = np.zeros(shape, dtype=bool)
    h, w = shape
    occ[h // 4 : 3 * h // 4, w // 2 - 2 : w // 2 + 2] = True
    return PlanningProblem(GridMap(occ), (5.5, 10.5), (w - 5.5, h - 10.5))


def test_viz_import_does_not_load_matplotlib():
    code = "import sys, rpnn.viz; sys.exit('matplotlib' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0


def test_render_problem_draws_every_layer():
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    p = _problem()
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    region = ~p.map.occupancy & (np.arange(64)[None, :] < 20)
    tree = np.array([[[5.5, 10.5], [10.0, 12.0]], [[10.0, 12.0], [15.0, 3.0]]])
    path = np.array([p.start_xy, (30.0, 10.0), p.goal_xy])
    out = render_problem(ax, p, path_xy=path, region=region, tree=tree)
    assert out is ax
    assert len(ax.images) == 2 and len(ax.collections) == 1
    assert len(ax.lines) == 3  # path, start, goal
    assert ax.get_xlim() == (0.0, 64.0) and ax.get_ylim() == (64.0, 0.0)
    with pytest.raises(ValueError, match="shape"):
        render_problem(ax, p, region=np.zeros((3, 3), dtype=bool))


def test_save_problem_figure_writes_png(tmp_path):
    p = _problem()
    out = save_problem_figure(
        tmp_path / "sub" / "p.png", p, title="t", path_xy=[p.start_xy, p.goal_xy]
    )
    assert out.exists() and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(out) as im:
        assert im.size[0] == 300
    bare = save_problem_figure(tmp_path / "map.png", np.zeros((40, 80), dtype=bool))
    with Image.open(bare) as im:
        assert im.size == (300, 150)
    save_problem_figure(
        tmp_path / "grid.png",
        GridMap(np.zeros((40, 40), dtype=bool)),
        start_xy=(3.5, 3.5),
        goal_xy=(30.5, 30.5),
    )
    assert (tmp_path / "grid.png").stat().st_size > 0

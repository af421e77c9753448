"""The RGB problem PNG (the paper's encoding): a map with its start and goal marks.

White = free, black = obstacle, a red disk at the start and a blue disk at the goal.
:func:`save_problem_png` / :func:`load_problem_png`; the in-memory versions are
:func:`render_problem_rgb` / :func:`parse_problem_rgb`. Mark pixels are *free* cells. The
disks follow the model-input rule of :mod:`rpnn.maps.encoding` (radius
:func:`~rpnn.maps.encoding.default_mark_radius`, pixels :func:`~rpnn.maps.encoding.disk_mask`).
"""

from __future__ import annotations

import logging
import math
import os

import numpy as np
from PIL import Image

from rpnn.errors import ConfigError, InvalidMapError, InvalidProblemError, MapFormatError
from rpnn.geometry.cells import label_components
from rpnn.geometry.coords import cell_center_xy
from rpnn.maps.encoding import default_mark_radius, disk_mask
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.io._common import _grid, _make_problem
from rpnn.maps.io._raster import (
    GOAL_RGB8,
    START_RGB8,
    _composite,
    _mark_masks,
    _occupancy_from_rgb,
    _read_image,
    _save_image,
)

logger = logging.getLogger(__name__)

__all__ = ["load_problem_png", "parse_problem_rgb", "render_problem_rgb", "save_problem_png"]


def _seed_cell(xy: tuple[float, float], shape: tuple[int, int]) -> tuple[int, int]:
    """A free cell touching a free point (the one below/right of grid lines)."""
    x, y = xy
    return min(int(math.floor(y)), shape[0] - 1), min(int(math.floor(x)), shape[1] - 1)


def _finish_mark(cells: np.ndarray, xy: tuple[float, float], seed: tuple[int, int]) -> np.ndarray:
    """Make a mark whose centroid is the point where possible, connected to its seed.

    For a point at a cell centre or on a grid line the cells are made centrally
    symmetric about it (a cell is kept only with its mirror image), so that the centroid
    read back is exactly the point even where walls or the border clip the disk.
    """
    h, w = cells.shape
    x2, y2 = 2.0 * xy[0], 2.0 * xy[1]
    if abs(x2 - round(x2)) < 1e-9 and abs(y2 - round(y2)) < 1e-9:
        rr, cc = np.nonzero(cells)
        mr = int(round(y2)) - 1 - rr
        mc = int(round(x2)) - 1 - cc
        inside = (mr >= 0) & (mr < h) & (mc >= 0) & (mc < w)
        keep = np.zeros(rr.shape, dtype=np.bool_)
        keep[inside] = cells[mr[inside], mc[inside]]
        cells = np.zeros_like(cells)
        cells[rr[keep], cc[keep]] = True
        cells[seed] = True
    labels, _ = label_components(cells)  # edge-connected, like free space
    return labels == labels[seed]


def render_problem_rgb(problem: PlanningProblem, radius: float | None = None) -> np.ndarray:
    """Encode a problem as the paper's RGB image, at map resolution.

    Parameters
    ----------
    problem : PlanningProblem
    radius : float, optional
        Disk radius in cells; default :func:`default_mark_radius` of the map shape.

    Returns
    -------
    rgb : ndarray of shape (H, W, 3), uint8
        White (255, 255, 255) free, black (0, 0, 0) obstacle, red (255, 0, 0) start
        disk, blue (0, 0, 255) goal disk. A disk covers the free cells whose centre lies
        within ``radius`` of the point and that connect to the point's cell inside the
        disk; where the disks overlap each cell goes to the nearer point. Disks are
        never drawn over obstacles, so mark pixels are free cells.

    Raises
    ------
    InvalidProblemError
        If the start and the goal lie in the same cell (the image cannot tell them apart).
    ConfigError
        If ``radius`` is not a positive number.
    """
    occ = problem.map.occupancy
    shape = occ.shape
    r = default_mark_radius(shape) if radius is None else float(radius)
    if not (math.isfinite(r) and r > 0.0):
        raise ConfigError(f"mark radius must be a positive number of cells, got {radius!r}")
    s_seed = _seed_cell(problem.start_xy, shape)
    g_seed = _seed_cell(problem.goal_xy, shape)
    if s_seed == g_seed:
        raise InvalidProblemError(
            f"start {problem.start_xy} and goal {problem.goal_xy} lie in the same cell "
            f"(row {s_seed[0]}, col {s_seed[1]}); an RGB problem image cannot tell them "
            "apart; move them at least one cell apart"
        )
    start = disk_mask(shape, problem.start_xy, r) & ~occ
    goal = disk_mask(shape, problem.goal_xy, r) & ~occ
    both = start & goal
    if both.any():
        rc = np.argwhere(both)
        centres = cell_center_xy(rc)
        d_start = ((centres - problem.start) ** 2).sum(axis=1)
        d_goal = ((centres - problem.goal) ** 2).sum(axis=1)
        to_goal = d_goal < d_start
        start[rc[to_goal, 0], rc[to_goal, 1]] = False
        goal[rc[~to_goal, 0], rc[~to_goal, 1]] = False
    start[g_seed] = False
    goal[s_seed] = False
    start[s_seed] = True
    goal[g_seed] = True
    rgb = np.full((*shape, 3), 255, dtype=np.uint8)
    rgb[occ] = 0
    rgb[_finish_mark(start, problem.start_xy, s_seed)] = START_RGB8
    rgb[_finish_mark(goal, problem.goal_xy, g_seed)] = GOAL_RGB8
    return rgb


def _mark_point(mark: np.ndarray, gridmap: GridMap) -> tuple[float, float]:
    """Centroid of the largest blob of ``mark``; snapped into the blob if not usable."""
    from scipy import ndimage  # here: it costs ~0.4 s to import, and only RGB problems need it

    labels, n = ndimage.label(mark, structure=np.ones((3, 3), dtype=bool))
    if n > 1:
        sizes = np.bincount(labels.ravel())[1:]
        logger.debug("mark has %d separate blobs; using the largest (%d px)", n, sizes.max())
        mark = labels == (int(np.argmax(sizes)) + 1)
    rc = np.argwhere(mark)
    centres = cell_center_xy(rc)
    centroid = centres.mean(axis=0)
    blob_components = set(np.unique(gridmap.components()[rc[:, 0], rc[:, 1]]).tolist())
    if gridmap.is_free(centroid) and gridmap.component_of(centroid) in blob_components:
        return float(centroid[0]), float(centroid[1])
    nearest = int(np.argmin(((centres - centroid) ** 2).sum(axis=1)))
    return float(centres[nearest, 0]), float(centres[nearest, 1])


def _problem_from_rgb(rgb: np.ndarray, source: str) -> PlanningProblem:
    red, blue = _mark_masks(rgb)
    missing = [name for name, m in (("red start", red), ("blue goal", blue)) if not m.any()]
    if missing:
        raise MapFormatError(
            f"{source}: no {' and no '.join(missing)} mark found; an RGB problem image marks "
            "the start with a red disk and the goal with a blue disk; for a black/white map "
            "use --start X,Y --goal X,Y instead"
        )
    gridmap = _grid(_occupancy_from_rgb(rgb, 0.5, red | blue), source)
    start = _mark_point(red, gridmap)
    goal = _mark_point(blue, gridmap)
    return _make_problem(gridmap, start, goal, source)


def parse_problem_rgb(rgb, source: str = "image") -> PlanningProblem:
    """Decode the paper's RGB encoding (the inverse of :func:`render_problem_rgb`).

    Parameters
    ----------
    rgb : array_like of shape (H, W, 3) or (H, W, 4)
        Values in ``[0, 255]``; an alpha channel is composited over white.
    source : str, default "image"
        Name used in error messages.

    Returns
    -------
    PlanningProblem
        See :func:`load_problem_png` for how pixels are classified.

    Raises
    ------
    MapFormatError
        If there is no red or no blue mark, or the map is smaller than 2x2.
    InvalidProblemError
        If the marks give an invalid problem (e.g. the same point).

    Examples
    --------
    >>> occ = np.zeros((32, 48), dtype=bool)
    >>> rgb = render_problem_rgb(PlanningProblem(GridMap(occ), (4.5, 4.5), (40.5, 20.5)))
    >>> rgb.shape, rgb[4, 4].tolist(), rgb[20, 40].tolist(), rgb[0, 20].tolist()
    ((32, 48, 3), [255, 0, 0], [0, 0, 255], [255, 255, 255])
    >>> p = parse_problem_rgb(rgb)
    >>> p.start_xy, p.goal_xy
    ((4.5, 4.5), (40.5, 20.5))
    """
    arr = np.asarray(rgb)
    if arr.ndim != 3 or arr.shape[2] not in (3, 4) or not np.issubdtype(arr.dtype, np.number):
        raise InvalidMapError(
            f"an RGB problem image must be a numeric (H, W, 3) or (H, W, 4) array, "
            f"got shape {arr.shape} dtype {arr.dtype}"
        )
    arr = arr.astype(np.float32)
    if arr.shape[2] == 4:
        arr = _composite(arr, 255.0)
    return _problem_from_rgb(arr, source)


def save_problem_png(
    problem: PlanningProblem, path: str | os.PathLike, radius: float | None = None
) -> None:
    """Write a problem as the paper's RGB PNG (see :func:`render_problem_rgb`).

    Parameters
    ----------
    problem : PlanningProblem
    path : str or path-like
        Written as PNG whatever its suffix.
    radius : float, optional
        Disk radius in cells; default :func:`default_mark_radius` (1.5 % of the side).
    """
    _save_image(Image.fromarray(render_problem_rgb(problem, radius), mode="RGB"), path)


def load_problem_png(path: str | os.PathLike) -> PlanningProblem:
    """Read a problem from the paper's RGB PNG.

    Each pixel is one cell. A pixel is a *start mark* (red) or a *goal mark* (blue) when
    that is its nearest colour among white, black, red and blue and it is clearly
    coloured (``max(R,G,B) - min(R,G,B) >= 80``), so anti-aliased edges and noise are
    tolerated. Mark pixels are free; every other pixel is an obstacle when its
    luminance is below mid-grey (transparent pixels count as white).

    The start (goal) is the centroid of the centres of the red (blue) pixels — of the
    largest 8-connected blob, so stray specks are ignored. When that centroid is not
    free, or lies in a free region the blob does not touch, it is snapped to the centre
    of the blob pixel nearest to it (a free cell). A problem written by
    :func:`save_problem_png` with points at cell centres or on grid lines reads back
    exactly; other points come back within about a cell.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    PlanningProblem
        Reachability is not checked.

    Raises
    ------
    MapFormatError
        If the file is missing or corrupt, or has no red or no blue mark.
    InvalidProblemError
        If the marks give an invalid problem.
    """
    return _problem_from_rgb(_read_image(path, background=255.0), str(path))

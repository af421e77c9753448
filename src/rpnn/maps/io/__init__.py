"""Map and planning-problem file formats.

Formats
-------
RGB problem PNG (the paper's encoding)
    White = free, black = obstacle, a red disk at the start and a blue disk at the goal.
    :func:`save_problem_png` / :func:`load_problem_png`; the in-memory versions are
    :func:`render_problem_rgb` / :func:`parse_problem_rgb`. Mark pixels are *free* cells;
    the disk radius is :func:`default_mark_radius` (:mod:`rpnn.maps.encoding`, the model
    input's rule). In :mod:`rpnn.maps.io.problem_png`.
Black/white (or greyscale) map PNG
    Dark = obstacle, light = free, transparent = free. :func:`save_map_png` /
    :func:`load_map_png`. In :mod:`rpnn.maps.io.png`.
Region mask PNG
    White = inside the region. :func:`save_mask_png` / :func:`load_mask_png`. In
    :mod:`rpnn.maps.io.png`.
Moving AI benchmark ``.map`` and ``.scen``
    :func:`load_movingai_map` / :func:`save_movingai_map`, :func:`load_movingai_scen` /
    :func:`save_movingai_scen` and :class:`MovingAIScenario`. In
    :mod:`rpnn.maps.io.movingai`.
NumPy ``.npy``
    A bool or 0/1 array of shape ``(H, W)``, ``True``/1 = obstacle. :func:`load_npy` /
    :func:`save_npy`. In :mod:`rpnn.maps.io.npy`.
ROS ``map_server`` ``.yaml`` (+ PGM or PNG image)
    Resolution (metres per cell), origin, ``negate``, thresholds, ``mode``; unknown cells
    are obstacles unless asked otherwise. The map comes with its
    :class:`~rpnn.maps.frame.MetricFrame` (``GridMap.frame``). :func:`load_ros_map` /
    :func:`save_ros_map`, :func:`read_ros_yaml`, :func:`ros_occupancy` in
    :mod:`rpnn.maps.io.ros`; PGM (``P5``/``P2``, 8/16-bit) :func:`read_pgm` /
    :func:`write_pgm` in :mod:`rpnn.maps.io.pgm`.

A car's path (``rpnn plan --robot car --out path.csv``)
    Poses along the curves with arc length, direction and segment type, CSV or JSON,
    schema ``rpnn-car-path`` v2 (cells, or the map's world frame in metres):
    :func:`~rpnn.maps.io.car_path.car_path_samples`,
    :func:`~rpnn.maps.io.car_path.car_path_text`, :func:`~rpnn.maps.io.car_path.read_car_path`
    in :mod:`rpnn.maps.io.car_path` (not re-exported here).

Every name above (but the car path's) is importable from :mod:`rpnn.maps.io` itself.

Front doors
-----------
:func:`load_map` and :func:`save_map` dispatch on the file suffix; :func:`load_problem`
implements the command-line rule for where the start and goal come from (in cells, or
in metres on a map with a metric frame: ``units``).

Every unreadable or malformed file raises :class:`rpnn.errors.MapFormatError` and every
bad start/goal :class:`rpnn.errors.InvalidProblemError`; messages name the file.
"""

from __future__ import annotations

import logging
import operator
import os
from pathlib import Path

from rpnn.errors import ConfigError, InvalidProblemError, MapFormatError
from rpnn.maps.encoding import MARK_RADIUS_FRACTION, default_mark_radius
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.io._common import _existing_file, _make_problem
from rpnn.maps.io._raster import _mark_masks, _read_image
from rpnn.maps.io.movingai import (
    MovingAIScenario,
    load_movingai_map,
    load_movingai_scen,
    save_movingai_map,
    save_movingai_scen,
)
from rpnn.maps.io.npy import load_npy, save_npy
from rpnn.maps.io.pgm import read_pgm, write_pgm
from rpnn.maps.io.png import load_map_png, load_mask_png, save_map_png, save_mask_png
from rpnn.maps.io.problem_png import (
    _problem_from_rgb,
    load_problem_png,
    parse_problem_rgb,
    render_problem_rgb,
    save_problem_png,
)
from rpnn.maps.io.ros import load_ros_map, read_ros_yaml, ros_occupancy, save_ros_map

logger = logging.getLogger(__name__)

__all__ = [
    "MARK_RADIUS_FRACTION",
    "SUPPORTED_MAP_SUFFIXES",
    "MovingAIScenario",
    "default_mark_radius",
    "load_map",
    "load_map_png",
    "load_mask_png",
    "load_movingai_map",
    "load_movingai_scen",
    "load_npy",
    "load_problem",
    "load_problem_png",
    "load_ros_map",
    "parse_problem_rgb",
    "read_pgm",
    "read_ros_yaml",
    "render_problem_rgb",
    "ros_occupancy",
    "save_map",
    "save_map_png",
    "save_mask_png",
    "save_movingai_map",
    "save_movingai_scen",
    "save_npy",
    "save_problem_png",
    "save_ros_map",
    "write_pgm",
]

#: Suffixes :func:`load_map` and :func:`save_map` understand.
SUPPORTED_MAP_SUFFIXES = (".png", ".map", ".npy", ".yaml", ".yml")

_SUFFIX_HELP = (
    ".png (black/white map or RGB problem image), .map (Moving AI), .npy (bool array), "
    ".yaml (ROS map_server: YAML naming a PGM or PNG image)"
)

#: Units of the start and goal given to :func:`load_problem`.
UNITS = ("cells", "m", "auto")


# ---------------------------------------------------------------------- front doors

_LOADERS = {".png": load_map_png, ".map": load_movingai_map, ".npy": load_npy,
            ".yaml": load_ros_map, ".yml": load_ros_map}  # fmt: skip
_SAVERS = {".png": save_map_png, ".map": save_movingai_map, ".npy": save_npy,
           ".yaml": save_ros_map, ".yml": save_ros_map}  # fmt: skip


def _suffix(path: Path, action: str) -> str:
    suffix = path.suffix.lower()
    if suffix in (".pgm", ".pnm"):
        raise MapFormatError(
            f"cannot {action} {path} alone: a PGM map is read through its ROS map_server "
            ".yaml (resolution, origin, thresholds); give the .yaml file"
        )
    if suffix not in SUPPORTED_MAP_SUFFIXES:
        raise MapFormatError(
            f"cannot {action} {path}: unsupported suffix {path.suffix or '(none)'!r}; "
            f"supported: {_SUFFIX_HELP}"
        )
    return suffix


def load_map(path: str | os.PathLike) -> GridMap:
    """Read a map, choosing the format by suffix.

    Parameters
    ----------
    path : str or path-like
        ``.png`` (:func:`load_map_png`; red/blue marks count as free), ``.map``
        (:func:`load_movingai_map`), ``.npy`` (:func:`load_npy`) or ``.yaml``/``.yml``
        (:func:`load_ros_map`: a ROS ``map_server`` map, unknown cells as obstacles);
        case-insensitive.

    Returns
    -------
    GridMap
        With a :class:`~rpnn.maps.frame.MetricFrame` (``frame``) for a ROS map, else
        ``frame`` is ``None``.

    Raises
    ------
    MapFormatError
        If the file is missing, unreadable, or has an unsupported suffix.
    """
    p = _existing_file(path)
    return _LOADERS[_suffix(p, "read")](p)


def save_map(gridmap, path: str | os.PathLike) -> None:
    """Write a map, choosing the format by suffix (``.png``, ``.map``, ``.npy``, ``.yaml``).

    Parameters
    ----------
    gridmap : GridMap or array_like of shape (H, W), bool
        A ``.yaml`` (ROS map, :func:`save_ros_map`: the YAML and a ``.pgm`` beside it)
        needs a GridMap with a ``frame``.
    path : str or path-like
    """
    p = Path(path)
    _SAVERS[_suffix(p, "write")](gridmap, p)


def load_problem(
    map_path: str | os.PathLike,
    start_xy=None,
    goal_xy=None,
    scen_path: str | os.PathLike | None = None,
    scen_index: int | None = None,
    *,
    units: str = "cells",
) -> PlanningProblem:
    """Build a planning problem from files, following the command-line rule.

    1. ``start_xy`` and ``goal_xy`` given (``--start``/``--goal``): use them on the map
       read by :func:`load_map` (any format).
    2. ``scen_path`` and ``scen_index`` given (``--scen``/``--index``): use that
       scenario of the Moving AI ``.scen`` file on the map.
    3. Neither, and the map is an RGB ``.png`` with a red and a blue mark: read them
       (:func:`load_problem_png`).
    4. Otherwise: an error asking for ``--start X,Y --goal X,Y``.

    Parameters
    ----------
    map_path : str or path-like
    start_xy, goal_xy : array_like of shape (2,), float, optional
        Points ``(x, y)`` in ``units``; give both or neither.
    scen_path : str or path-like, optional
    scen_index : int, optional
        0-based line index among the scenarios of ``scen_path``.
    units : {"cells", "m", "auto"}
        Of ``start_xy`` and ``goal_xy``: cells, or world metres through the map's
        :class:`~rpnn.maps.frame.MetricFrame` (a ROS ``.yaml`` map); ``"auto"``: metres
        when the map has a frame. The problem itself is always in cells.

    Returns
    -------
    PlanningProblem
        Reachability is *not* checked; call ``problem.check_reachable()``.

    Raises
    ------
    MapFormatError
        If a file is missing, unreadable or malformed, or the scenario does not fit the map.
    InvalidProblemError
        If a start or goal is invalid, or none is given and the map has no marks.
    ConfigError
        If the options are combined wrongly or ``scen_index`` is out of range.
    """
    map_path = Path(map_path)
    explicit = start_xy is not None or goal_xy is not None
    if explicit and (start_xy is None or goal_xy is None):
        raise ConfigError("give both --start X,Y and --goal X,Y, or neither")
    if explicit and (scen_path is not None or scen_index is not None):
        raise ConfigError("use either --start/--goal or --scen/--index, not both")
    if scen_index is not None and scen_path is None:
        raise ConfigError("--index needs --scen FILE (a Moving AI .scen file)")

    if units not in UNITS:
        raise ConfigError(f"units must be one of {', '.join(UNITS)}, got {units!r}")

    if explicit:
        gridmap = load_map(map_path)
        if units == "m" or (units == "auto" and gridmap.frame is not None):
            if gridmap.frame is None:
                raise ConfigError(
                    f"{map_path} has no metric frame (only a ROS map_server .yaml has one); "
                    "give the start and goal in cells"
                )
            start_xy = _world_point(gridmap, start_xy, "start")
            goal_xy = _world_point(gridmap, goal_xy, "goal")
        return _make_problem(gridmap, start_xy, goal_xy, str(map_path))

    if scen_path is not None:
        scenarios = load_movingai_scen(scen_path)
        n = len(scenarios)
        if scen_index is None:
            raise ConfigError(
                f"{scen_path} holds {n} scenarios; choose one with --index I (0 <= I < {n})"
            )
        try:
            index = operator.index(scen_index)
        except TypeError:
            raise ConfigError(f"--index must be an integer, got {scen_index!r}") from None
        if not 0 <= index < n:
            raise ConfigError(
                f"--index {index} is out of range: {scen_path} holds {n} scenarios "
                f"(valid indices 0..{n - 1})"
                if n
                else f"--index {index} is out of range: {scen_path} holds no scenarios"
            )
        gridmap = load_map(map_path)
        scenario = scenarios[index]
        if Path(scenario.map_name).name != map_path.name:
            logger.warning(
                "%s scenario %d names map %r, but the map given is %s",
                scen_path,
                index,
                scenario.map_name,
                map_path,
            )
        try:
            return scenario.problem(gridmap)
        except (MapFormatError, InvalidProblemError) as err:
            raise type(err)(f"{scen_path} scenario {index} on {map_path}: {err}") from err

    p = _existing_file(map_path)
    if _suffix(p, "read") == ".png":
        rgb = _read_image(p, background=255.0)
        red, blue = _mark_masks(rgb)
        if red.any() and blue.any():
            return _problem_from_rgb(rgb, str(p))
        raise InvalidProblemError(
            f"{p} has no red start and blue goal marks; pass --start X,Y --goal X,Y "
            "(cell units, origin top-left)"
        )
    raise InvalidProblemError(
        f"no start and goal given for {p}; pass --start X,Y --goal X,Y (cell units, origin "
        "top-left; metres on a ROS .yaml map), or --scen FILE --index I for a Moving AI map"
    )


def _world_point(gridmap: GridMap, xy, name: str) -> tuple[float, float]:
    """A world point (metres) in the cells of ``gridmap``, checked to be two numbers."""
    try:
        cells = gridmap.frame.points_to_cells(xy)
    except ConfigError:
        raise InvalidProblemError(f"{name} must be two finite numbers (x, y), got {xy!r}") from None
    if cells.shape != (2,):
        raise InvalidProblemError(f"{name} must be two finite numbers (x, y), got {xy!r}")
    return float(cells[0]), float(cells[1])

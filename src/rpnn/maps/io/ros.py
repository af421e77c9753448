"""ROS ``map_server`` maps: a YAML file naming an image (PGM or PNG), read in metres.

The YAML (``map_server`` requires every key but ``mode``; other keys are ignored)::

    image: parking.pgm          # relative to the YAML file's folder, or absolute
    resolution: 0.05            # metres per cell
    origin: [-3.2, -3.2, 0.0]   # world pose (x, y, yaw) of the image's lower-left corner
    negate: 0                   # 1: white = occupied
    occupied_thresh: 0.65
    free_thresh: 0.25
    mode: trinary               # optional: trinary (default), scale or raw

How a pixel becomes a cell follows ``nav2_map_server`` (ROS 2), which keeps ROS 1's
``map_server`` rule and adds the modes. A pixel's brightness ``v`` is the mean of its red,
green and blue samples (a grey pixel's one sample), in ``0..maxval`` (255 for 8-bit
images, 65535 for 16-bit, a PGM's own ``maxval`` otherwise; a 16-bit sample keeps its full
precision). Its occupancy probability is ``p = (maxval - v) / maxval``, or
``p = v / maxval`` with ``negate``; the comparisons are strict, so a ``p`` equal to a
threshold is on neither side of it. Then, by ``mode``:

``trinary``
    ``p > occupied_thresh``: occupied (100); ``p < free_thresh``: free (0); otherwise
    unknown (-1). An image with transparency has its alpha sample averaged in with the
    three colour samples before this (``nav2_map_server`` keeps that for compatibility;
    ROS 1 averaged a grey-and-alpha pixel's two samples).
``scale``
    A pixel that is not fully opaque is unknown; otherwise occupied and free as above,
    and a pixel in between gets ``rint(100 (p - free_thresh) / (occupied_thresh -
    free_thresh))``, a partial occupancy.
``raw``
    The occupancy is the pixel itself: ``round(255 v / maxval)`` when it is 0..100, else
    unknown; ``negate`` and the thresholds do not apply (ROS 1 applied ``negate`` and
    kept values above 100; ``nav2_map_server`` calls them unknown, as here).

:func:`ros_occupancy` returns those values (``int8``, -1 unknown, 0..100), in image order
(row 0 the top: the rows of a ROS ``OccupancyGrid`` run the other way).

**Planning takes only free cells as free.** :func:`load_ros_map` makes a cell an obstacle
unless ``map_server`` calls it free (0): occupied, partially occupied (``scale`` and
``raw``) and *unknown* cells are all obstacles, since a planner must not drive into space
nobody has seen. ``unknown="free"`` makes unknown cells free instead (for a map whose
unknown area is known to be open). The returned :class:`~rpnn.maps.grid.GridMap` carries
the map's :class:`~rpnn.maps.frame.MetricFrame` (resolution and origin).

:func:`save_ros_map` writes any map as a ``map_saver`` would (trinary, 8-bit PGM with
occupied = 0 and free = 254, ``occupied_thresh`` 0.65, ``free_thresh`` 0.25), so that our
generated maps can be served to ROS.
"""

from __future__ import annotations

import json
import math
import numbers
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from PIL import Image

from rpnn.errors import ConfigError, MapFormatError
from rpnn.maps.frame import MetricFrame
from rpnn.maps.grid import GridMap
from rpnn.maps.io._common import _as_gridmap, _existing_file, _grid, _writing
from rpnn.maps.io._raster import _IMAGE_ERRORS
from rpnn.maps.io.pgm import read_pgm, write_pgm

__all__ = [
    "MAP_MODES",
    "RosMapInfo",
    "load_ros_map",
    "read_ros_image",
    "read_ros_yaml",
    "ros_occupancy",
    "save_ros_map",
]

#: The values of a ROS map YAML's ``mode``.
MAP_MODES = ("trinary", "scale", "raw")
#: What :func:`load_ros_map` may do with unknown cells.
UNKNOWN_RULES = ("occupied", "free")
#: Values of ``map_server``'s occupancy grid.
FREE, OCCUPIED, UNKNOWN = 0, 100, -1

_REQUIRED = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
_PGM_SUFFIXES = (".pgm", ".pnm")
# what map_saver writes (nav2's trinary defaults)
_SAVE_FREE, _SAVE_OCCUPIED = 254, 0
_SAVE_OCCUPIED_THRESH, _SAVE_FREE_THRESH = 0.65, 0.25


@dataclass(frozen=True)
class RosMapInfo:
    """The keys of a ROS map YAML, checked.

    Attributes
    ----------
    image : Path
        The image file, resolved against the YAML file's folder.
    resolution : float
        Metres per cell.
    origin : (float, float, float)
        World pose ``(x, y, yaw)`` of the image's lower-left corner.
    negate : bool
    occupied_thresh, free_thresh : float
    mode : {"trinary", "scale", "raw"}
    """

    image: Path
    resolution: float
    origin: tuple[float, float, float]
    negate: bool
    occupied_thresh: float
    free_thresh: float
    mode: str = "trinary"

    def frame(self, height: int) -> MetricFrame:
        """The :class:`MetricFrame` of a map of ``height`` rows."""
        return MetricFrame(self.resolution, height, *self.origin)


def _number(doc: dict, key: str, where: str, what: str) -> float:
    v = doc[key]
    if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
        raise MapFormatError(f"{where}: {key!r} must be a number ({what}), got {v!r}")
    return float(v)


def read_ros_yaml(path: str | os.PathLike) -> RosMapInfo:
    """Read and check a ROS map YAML (see the module notes).

    Raises
    ------
    MapFormatError
        Not YAML, not a mapping, a required key missing, or a value ``map_server``
        would refuse (the message names the key); the image file missing.
    """
    p = _existing_file(path)
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as err:
        raise MapFormatError(f"cannot read {p}: {err}") from err
    except yaml.YAMLError as err:
        raise MapFormatError(f"{p} is not valid YAML: {err}".replace("\n", " ")) from None
    keys = ", ".join(_REQUIRED)
    if not isinstance(doc, dict):
        raise MapFormatError(
            f"{p} is not a ROS map YAML: expected a mapping with the keys {keys} (and "
            "optionally mode)"
        )
    for key in _REQUIRED:
        if key not in doc:
            raise MapFormatError(
                f"{p}: missing key {key!r}; a ROS map YAML (map_server) needs {keys}"
            )
    image = doc["image"]
    if not isinstance(image, str) or not image.strip():
        raise MapFormatError(f"{p}: 'image' must name the map's image file, got {image!r}")
    resolution = _number(doc, "resolution", str(p), "metres per cell")
    if resolution <= 0:
        raise MapFormatError(f"{p}: 'resolution' must be > 0 metres per cell, got {resolution:g}")
    origin = doc["origin"]
    if (
        not isinstance(origin, list | tuple)
        or len(origin) != 3
        or not all(
            isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)
            for v in origin
        )
    ):
        raise MapFormatError(
            f"{p}: 'origin' must be three numbers [x, y, yaw] (metres, radians), got {origin!r}"
        )
    negate = doc["negate"]
    if not isinstance(negate, numbers.Integral):  # bool is one; map_server takes int or bool
        raise MapFormatError(f"{p}: 'negate' must be 0 or 1, got {negate!r}")
    occ_th = _number(doc, "occupied_thresh", str(p), "a probability in [0, 1]")
    free_th = _number(doc, "free_thresh", str(p), "a probability in [0, 1]")
    for key, v in (("occupied_thresh", occ_th), ("free_thresh", free_th)):
        if not 0.0 <= v <= 1.0:
            raise MapFormatError(f"{p}: {key!r} must lie in [0, 1], got {v:g}")
    if free_th > occ_th:
        raise MapFormatError(
            f"{p}: 'free_thresh' ({free_th:g}) must not exceed 'occupied_thresh' ({occ_th:g})"
        )
    mode = doc.get("mode", "trinary")
    if mode not in MAP_MODES:
        raise MapFormatError(f"{p}: 'mode' must be one of {', '.join(MAP_MODES)}, got {mode!r}")
    image_path = Path(image)
    if not image_path.is_absolute():
        image_path = p.parent / image_path
    if not image_path.is_file():
        raise MapFormatError(
            f"{p}: its image {image!r} is not at {image_path} (a relative 'image' is taken "
            "from the YAML file's folder)"
        )
    return RosMapInfo(
        image_path, resolution, tuple(float(v) for v in origin), bool(negate), occ_th,
        free_th, mode,
    )  # fmt: skip


def read_ros_image(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray | None, int]:
    """An image's samples as ``map_server`` sees them.

    Parameters
    ----------
    path : str or path-like
        A PGM (``.pgm``/``.pnm``, :func:`~rpnn.maps.io.pgm.read_pgm`) or any image Pillow
        reads (PNG, BMP, ...).

    Returns
    -------
    rgb : ndarray of shape (H, W, 3), float64
        Red, green and blue samples in ``0..maxval`` (grey images: three equal ones).
    alpha : ndarray of shape (H, W), float64, or None
        The alpha samples in ``0..maxval`` (``maxval`` = opaque), ``None`` without alpha.
    maxval : int
        255 for 8-bit images, 65535 for 16-bit, a PGM's own ``maxval``.
    """
    p = _existing_file(path)
    if p.suffix.lower() in _PGM_SUFFIXES:
        grey, maxval = read_pgm(p)
        g = grey.astype(np.float64)
        return np.repeat(g[..., None], 3, axis=2), None, maxval
    try:
        with Image.open(p) as img:
            img.load()
            mode = img.mode
            if mode == "I" or mode.startswith("I;16"):
                grey = np.asarray(img).astype(np.float64)
                maxval = 65535
                if grey.min() < 0 or grey.max() > maxval:
                    raise MapFormatError(f"{p}: samples outside 0..65535 (not a 16-bit map?)")
                return np.repeat(grey[..., None], 3, axis=2), None, maxval
            has_alpha = mode in ("RGBA", "LA", "PA") or "transparency" in img.info
            arr = np.asarray(img.convert("RGBA" if has_alpha else "RGB"), dtype=np.float64)
    except _IMAGE_ERRORS as err:
        raise MapFormatError(f"cannot read image {p} (corrupt or not an image?): {err}") from err
    return arr[..., :3], (arr[..., 3] if has_alpha else None), 255


def ros_occupancy(
    rgb, alpha, maxval: int, info: RosMapInfo | None = None, *, negate: bool = False,
    occupied_thresh: float = 0.65, free_thresh: float = 0.25, mode: str = "trinary",
) -> np.ndarray:  # fmt: skip
    """``map_server``'s occupancy of each pixel (see the module notes for the rule).

    Parameters
    ----------
    rgb : array_like of shape (H, W, 3) or (H, W)
        Colour samples (or grey ones) in ``0..maxval``.
    alpha : array_like of shape (H, W), or None
        Alpha samples in ``0..maxval``.
    maxval : int
    info : RosMapInfo, optional
        Takes ``negate``, the thresholds and ``mode`` from a YAML (the keywords otherwise).

    Returns
    -------
    ndarray of shape (H, W), int8
        -1 unknown, 0 free, 1..99 partly occupied (``scale``, ``raw``), 100 occupied;
        row 0 the top of the image.
    """
    if info is not None:
        negate, occupied_thresh, free_thresh, mode = (
            info.negate, info.occupied_thresh, info.free_thresh, info.mode)  # fmt: skip
    if mode not in MAP_MODES:
        raise ConfigError(f"mode must be one of {', '.join(MAP_MODES)}, got {mode!r}")
    c = np.asarray(rgb, dtype=np.float64)
    if c.ndim == 2:
        c = np.repeat(c[..., None], 3, axis=2)
    a = None if alpha is None else np.asarray(alpha, dtype=np.float64)
    m = float(maxval)
    total, n = c.sum(axis=-1), 3
    if mode == "trinary" and a is not None:
        total, n = total + a, 4
    v = total / n
    out = np.empty(v.shape, dtype=np.int8)
    if mode == "raw":
        # round half away from zero, as std::round; v / m * 255 as nav2's shade * 255
        value = np.floor(v / m * 255.0 + 0.5)
        out[:] = np.where(value <= OCCUPIED, value, UNKNOWN)
        return out
    p = v / m if negate else (m - v) / m
    occupied, free = p > occupied_thresh, p < free_thresh
    if mode == "trinary":
        out[:] = UNKNOWN
    else:
        span = occupied_thresh - free_thresh
        # a span of 0 leaves no pixel in between, so the division is never used
        ratio = (p - free_thresh) / span if span > 0 else np.zeros_like(p)
        out[:] = np.rint(np.clip(ratio, 0.0, 1.0) * 100.0)
    out[occupied] = OCCUPIED
    out[free] = FREE
    if mode == "scale" and a is not None:
        out[a < m] = UNKNOWN
    return out


def load_ros_map(path: str | os.PathLike, *, unknown: str = "occupied") -> GridMap:
    """Read a ROS ``map_server`` map (its YAML file) as a grid in its metric frame.

    Parameters
    ----------
    path : str or path-like
        The ``.yaml``; it names the image (PGM 8/16-bit, binary or plain, or PNG).
    unknown : {"occupied", "free"}
        What unknown cells are. ``"occupied"`` (the default): obstacles, so no path enters
        unexplored space. Cells ``map_server`` calls partly occupied (``scale`` and
        ``raw`` maps) are obstacles either way: only free cells are free.

    Returns
    -------
    GridMap
        One cell per pixel, row 0 the image's top; ``frame`` holds the resolution and
        origin.

    Raises
    ------
    MapFormatError
        A bad YAML (the message names the key), a missing or unreadable image.
    """
    if unknown not in UNKNOWN_RULES:
        raise ConfigError(f"unknown must be 'occupied' or 'free', got {unknown!r}")
    info = read_ros_yaml(path)
    rgb, alpha, maxval = read_ros_image(info.image)
    values = ros_occupancy(rgb, alpha, maxval, info)
    occupancy = values != FREE
    if unknown == "free":
        occupancy &= values != UNKNOWN
    grid = _grid(occupancy, f"{path} (image {info.image})")
    return GridMap(grid.occupancy, frame=info.frame(grid.height))


def _yaml_float(v: float) -> str:
    return repr(float(v))


def _yaml_name(name: str) -> str:
    """A file name as a YAML scalar: bare when it is plain, else double-quoted."""
    plain = name and all(ch.isalnum() or ch in "._-" for ch in name) and name[0].isalnum()
    return name if plain else json.dumps(name)


def save_ros_map(
    gridmap, path: str | os.PathLike, *, frame: MetricFrame | None = None,
    image: str | None = None,
) -> Path:  # fmt: skip
    """Write a map as a ROS ``map_server`` YAML and its image, as ``map_saver`` does.

    Parameters
    ----------
    gridmap : GridMap or array_like of shape (H, W), bool
        ``True`` = obstacle.
    path : str or path-like
        The YAML file.
    frame : MetricFrame, optional
        Resolution and origin; default: ``gridmap.frame``, which must then exist.
    image : str, optional
        The image's file name, written beside the YAML: ``.pgm`` (8-bit binary) or
        ``.png``. Default: the YAML's name with ``.pgm``.

    Returns
    -------
    Path
        The image written.

    Raises
    ------
    ConfigError
        No frame given and none on the map, a frame of another height, or an image name
        that is not a plain ``.pgm``/``.png`` file name.
    MapFormatError
        A file cannot be written.
    """
    gm = _as_gridmap(gridmap)
    frame = frame if frame is not None else gm.frame
    if frame is None:
        raise ConfigError(
            "a ROS map needs a resolution and an origin: pass frame=MetricFrame(resolution, "
            "height=H, origin_x=..., origin_y=...) or a GridMap with a frame"
        )
    if frame.height != gm.height:
        raise ConfigError(f"the frame's height {frame.height} is not the map's {gm.height} rows")
    yaml_path = Path(path)
    name = image if image is not None else yaml_path.with_suffix(".pgm").name
    if Path(name).name != name or Path(name).suffix.lower() not in (".pgm", ".png"):
        raise ConfigError(f"image must be a .pgm or .png file name (no folder), got {name!r}")
    pixels = np.where(gm.occupancy, _SAVE_OCCUPIED, _SAVE_FREE).astype(np.uint8)
    image_path = yaml_path.parent / name
    if name.lower().endswith(".pgm"):
        write_pgm(image_path, pixels, comment=f"rpnn {frame.resolution!r} m/cell")
    else:
        try:
            Image.fromarray(pixels).save(image_path, format="PNG")
        except (OSError, ValueError) as err:
            raise MapFormatError(f"cannot write {image_path}: {err}") from err
    ox, oy, oyaw = frame.origin
    text = (
        f"image: {_yaml_name(name)}\nmode: trinary\nresolution: {_yaml_float(frame.resolution)}\n"
        f"origin: [{_yaml_float(ox)}, {_yaml_float(oy)}, {_yaml_float(oyaw)}]\nnegate: 0\n"
        f"occupied_thresh: {_SAVE_OCCUPIED_THRESH}\nfree_thresh: {_SAVE_FREE_THRESH}\n"
    )
    with _writing(yaml_path, "w", encoding="utf-8") as fh:
        fh.write(text)
    return image_path

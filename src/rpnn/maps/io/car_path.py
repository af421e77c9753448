"""A car's path as a file a controller reads: CSV or JSON, schema ``rpnn-car-path`` v2.

A car planner returns waypoints joined by Dubins or Reeds–Shepp curves
(``PlanResult.poses``). :func:`car_path_samples` samples those curves at an even arc-length
spacing (at most ``spacing``, per curve), and :func:`car_path_text` writes the samples.

Frames
------
``cells``
    The planner's own frame: ``x`` along the columns, ``y`` down the rows, origin at the
    map's top-left corner, ``theta`` in radians from ``+x`` towards ``+y`` (clockwise on
    the image). Lengths in cells, or in metres (``units: m``) when written with a
    ``resolution``: then only scaled, still ``y`` down.
``world``
    A ROS map's frame (a map with a :class:`~rpnn.maps.frame.MetricFrame`, e.g. read from
    a ``map_server`` YAML): ``x``, ``y`` in metres with ``y`` up and the origin where the
    map's YAML puts it, ``theta`` the yaw, counter-clockwise. This is what a ROS
    controller takes (``nav_msgs/Path`` poses in the ``map`` frame).

CSV
    ``#`` comment lines first (``# rpnn-car-path v2``, then ``# key: value`` lines:
    ``steering``, ``turning_radius``, ``footprint``, ``units``, ``frame``,
    ``resolution``, ``origin``, ``spacing``, ``length``; a dict, list or ``null`` value is
    JSON), then a header and one row per pose:

    ============  ==========================================================================
    column        meaning
    ============  ==========================================================================
    ``s``         arc length from the start (``units``), growing along the path
    ``x, y``      the reference point (the rear axle's centre), in ``frame`` and ``units``
    ``theta``     heading in radians in ``frame``
    ``direction`` ``1`` driving forward, ``-1`` in reverse
    ``segment``   ``L`` (steering left: ``theta`` grows driving forward, shrinks in
                  reverse), ``S`` (straight), ``R`` (steering right)
    ``curve``     index of the waypoint-to-waypoint curve the pose lies on (0-based)
    ============  ==========================================================================

    A pose exactly where two segments meet belongs to the one that starts there; each
    curve's last pose (the next curve's first) is written once, as the next curve's start.
    ``L`` and ``R`` are the turn in the file's own frame: the flip of ``y`` between the
    frames mirrors the path, so a cells-frame ``L`` is a world-frame ``R``.
JSON
    ``{"format": "rpnn-car-path", "version": 2, "steering", "turning_radius",
    "footprint", "units", "frame", "resolution", "origin", "spacing", "length",
    "waypoints": [[x, y, theta], ...], "poses": {"s": [...], "x": [...], ...}}`` (the
    CSV's columns as lists; ``waypoints`` are the planner's, in the file's frame).

Keys: ``units`` is ``cells`` or ``m``: of ``s``, ``x``, ``y``, ``turning_radius``,
``spacing`` and ``length``; ``footprint`` (``kind``, ``length``, ``width``, ``offset``) is
in metres in a ``world`` file and in cells otherwise; ``resolution`` (metres per cell) and
``origin`` (``[x, y, yaw]``, the world pose of the map's lower-left corner) are the map's
frame, ``null`` where unknown.

Versions: v2 added the ``world`` frame with the ``frame``, ``resolution`` and ``origin``
keys. A v1 file is a ``cells`` file; :func:`read_car_path` reads both (a v1 reader would
misread a ``world`` file's ``y`` and ``theta``, hence the new version).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rpnn.errors import ConfigError, MapFormatError
from rpnn.geometry import steering as st
from rpnn.maps.frame import MetricFrame
from rpnn.maps.io._common import _existing_file

__all__ = ["COLUMNS", "FORMAT", "CarPath", "car_path_samples", "car_path_text", "read_car_path"]

FORMAT = "rpnn-car-path"
VERSION = 2
#: The versions :func:`read_car_path` reads.
READ_VERSIONS = (1, 2)
#: The coordinate frames of a file.
FRAMES = ("cells", "world")
#: The ``# key: value`` lines of a CSV file, in order.
META_KEYS = ("steering", "turning_radius", "footprint", "units", "frame", "resolution",
             "origin", "spacing", "length")  # fmt: skip
#: The CSV's columns, in order.
COLUMNS = ("s", "x", "y", "theta", "direction", "segment", "curve")
_LETTERS = {st.SEG_LEFT: "L", st.SEG_STRAIGHT: "S", st.SEG_RIGHT: "R"}
_MIRROR = {"L": "R", "S": "S", "R": "L"}


@dataclass(frozen=True, eq=False)
class CarPath:
    """A sampled car path and what it was planned for.

    Attributes
    ----------
    s, x, y, theta : ndarray of shape (N,), float64
    direction : ndarray of shape (N,), int8
        ``1`` forward, ``-1`` reverse.
    segment : ndarray of shape (N,), str
        ``"L"``, ``"S"`` or ``"R"``.
    curve : ndarray of shape (N,), int64
    meta : dict
        ``steering``, ``turning_radius``, ``footprint``, ``units``, ``frame``,
        ``resolution``, ``origin``, ``spacing``, ``length`` (and ``waypoints`` from a JSON
        file). A v1 file reads as ``frame: "cells"``.
    """

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    direction: np.ndarray
    segment: np.ndarray
    curve: np.ndarray
    meta: dict

    @property
    def poses(self) -> np.ndarray:
        """``(x, y, theta)`` of every sample: ndarray of shape (N, 3), float64."""
        return np.stack([self.x, self.y, self.theta], axis=1)


def car_path_samples(
    waypoints, robot, spacing: float = 0.25, resolution: float | None = None,
    frame: MetricFrame | None = None,
) -> CarPath:  # fmt: skip
    """Sample the curves through ``waypoints``.

    Parameters
    ----------
    waypoints : array_like of shape (K, 3)
        Poses ``(x, y, theta)`` in cells (``PlanResult.poses``), ``K >= 2``.
    robot : CarRobot
        Its steering and turning radius join the waypoints.
    spacing : float
        Largest arc length between two samples, in the output's units.
    resolution : float, optional
        Metres per cell: the output is then in metres, in the ``cells`` frame (scaled).
    frame : MetricFrame, optional
        The map's frame: the output is then in the ``world`` frame, in metres (see the
        module notes). Not with ``resolution``.

    Returns
    -------
    CarPath
    """
    wp = np.asarray(waypoints, dtype=np.float64).reshape(-1, 3)
    if len(wp) < 2:
        raise ConfigError("a car path needs at least two waypoints (start and goal)")
    if frame is not None:
        if resolution is not None:
            raise ConfigError("give a car path a frame or a resolution, not both")
        if not isinstance(frame, MetricFrame):
            raise ConfigError(f"frame must be a MetricFrame, got {type(frame).__name__}")
        resolution = frame.resolution
    scale = 1.0 if resolution is None else float(resolution)
    if not (math.isfinite(scale) and scale > 0):
        raise ConfigError(f"resolution must be > 0 metres per cell, got {resolution!r}")
    if not (math.isfinite(spacing) and spacing > 0):
        raise ConfigError(f"spacing must be > 0, got {spacing!r}")
    cols = {c: [] for c in COLUMNS}
    s0 = 0.0
    for k, (a, b) in enumerate(zip(wp[:-1], wp[1:], strict=True)):
        path = st.steering_path(robot.steering, a, b, robot.turning_radius)
        poses = path.poses(spacing / scale)
        last = k == len(wp) - 2
        keep = len(poses) if last else len(poses) - 1  # the joint once, as the next start
        h = path.length / (len(poses) - 1)
        ends = np.cumsum(np.abs(path.lengths)) if path.lengths else np.zeros(1)
        for i in range(keep):
            arc = i * h
            j = min(int(np.searchsorted(ends, arc, side="right")), max(len(path.types) - 1, 0))
            seg = path.types[j] if path.types else st.SEG_STRAIGHT
            sign = 1 if (not path.lengths or path.lengths[j] >= 0) else -1
            cols["s"].append((s0 + arc) * scale)
            cols["x"].append(poses[i, 0] * scale)
            cols["y"].append(poses[i, 1] * scale)
            cols["theta"].append(poses[i, 2])
            cols["direction"].append(sign)
            cols["segment"].append(_LETTERS[seg])
            cols["curve"].append(k)
        s0 += path.length
    footprint = robot.footprint.describe()
    x, y, theta = np.array(cols["x"]), np.array(cols["y"]), np.array(cols["theta"])
    segment, waypoints_out = np.array(cols["segment"]), wp * [scale, scale, 1.0]
    if frame is not None:
        # back to cells, then through the frame: it owns the flip and the origin
        world = frame.to_world(np.stack([x / scale, y / scale, theta], axis=1))
        x, y, theta = world[:, 0], world[:, 1], world[:, 2]
        segment = np.array([_MIRROR[c] for c in segment])
        waypoints_out = frame.to_world(wp)
        footprint = {k: v * scale if k != "kind" else v for k, v in footprint.items()}
    meta = {
        "steering": robot.steering,
        "turning_radius": robot.turning_radius * scale,
        "footprint": footprint,
        "units": "cells" if resolution is None else "m",
        "frame": "cells" if frame is None else "world",
        "resolution": None if resolution is None else scale,
        "origin": None if frame is None else list(frame.origin),
        "spacing": float(spacing),
        "length": s0 * scale,
    }
    return CarPath(
        s=np.array(cols["s"]), x=x, y=y, theta=theta,
        direction=np.array(cols["direction"], dtype=np.int8), segment=segment,
        curve=np.array(cols["curve"], dtype=np.int64),
        meta={**meta, "waypoints": waypoints_out.tolist()},
    )  # fmt: skip


def car_path_text(path: CarPath, fmt: str) -> str:
    """``path`` as the text of a ``"csv"`` or ``"json"`` file (see the module notes)."""
    if fmt == "json":
        doc = {"format": FORMAT, "version": VERSION, **path.meta,
               "poses": {c: getattr(path, c).tolist() for c in COLUMNS}}  # fmt: skip
        return json.dumps(doc, indent=1) + "\n"
    if fmt != "csv":
        raise ConfigError(f"a car path is written as csv or json, not {fmt!r}")
    buf = io.StringIO()
    buf.write(f"# {FORMAT} v{VERSION}\n")
    for key in META_KEYS:
        value = path.meta.get(key)
        text = json.dumps(value) if value is None or isinstance(value, dict | list) else value
        buf.write(f"# {key}: {text}\n")
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in zip(*(getattr(path, c) for c in COLUMNS), strict=True):
        s, x, y, th, d, seg, k = row
        writer.writerow([repr(float(s)), repr(float(x)), repr(float(y)), repr(float(th)),
                         int(d), seg, int(k)])  # fmt: skip
    return buf.getvalue()


def read_car_path(path: str | os.PathLike) -> CarPath:
    """Read a file of :func:`car_path_text` (by its ``.csv`` or ``.json`` suffix).

    Raises
    ------
    MapFormatError
        Not such a file, a missing column or key, a value that is not a number.
    """
    p = _existing_file(path)
    try:
        if p.suffix.lower() == ".json":
            doc = json.loads(p.read_text(encoding="utf-8"))
            if doc.get("format") != FORMAT:
                raise ValueError(f"not an {FORMAT} file (format {doc.get('format')!r})")
            version = doc.get("version")
            cols, meta = doc["poses"], {k: v for k, v in doc.items() if k != "poses"}
        else:
            lines = p.read_text(encoding="utf-8").splitlines()
            first = lines[0].split() if lines else []
            if len(first) != 3 or first[:2] != ["#", FORMAT] or not first[2].startswith("v"):
                raise ValueError(f"the first line must be '# {FORMAT} v{VERSION}'")
            version = int(first[2][1:])
            meta = {"format": FORMAT, "version": version}
            for line in lines[1:]:
                if not line.startswith("#"):
                    break
                key, _, value = line[1:].strip().partition(": ")
                is_json = value[:1] in ("{", "[") or value == "null"
                meta[key] = json.loads(value) if is_json else value
            for key in ("turning_radius", "spacing", "length"):
                meta[key] = float(meta[key])
            if meta.get("resolution") is not None:
                meta["resolution"] = float(meta["resolution"])
            rows = list(csv.DictReader(ln for ln in lines if not ln.startswith("#")))
            cols = {c: [r[c] for r in rows] for c in COLUMNS}
        if version not in READ_VERSIONS:
            raise ValueError(f"version {version!r}; this rpnn reads versions 1 and 2")
        meta.setdefault("frame", "cells")
        meta.setdefault("origin", None)
        meta.setdefault("resolution", None)
        if meta["frame"] not in FRAMES:
            raise ValueError(f"frame {meta['frame']!r} is neither cells nor world")
        return CarPath(
            s=np.array(cols["s"], dtype=np.float64), x=np.array(cols["x"], dtype=np.float64),
            y=np.array(cols["y"], dtype=np.float64),
            theta=np.array(cols["theta"], dtype=np.float64),
            direction=np.array(cols["direction"], dtype=np.int8),
            segment=np.array(cols["segment"], dtype=str),
            curve=np.array(cols["curve"], dtype=np.int64), meta=meta,
        )  # fmt: skip
    except (KeyError, ValueError, TypeError, json.JSONDecodeError) as err:
        raise MapFormatError(f"{Path(path)}: not a readable {FORMAT} file: {err}") from None

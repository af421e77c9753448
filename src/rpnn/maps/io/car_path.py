"""A car's path as a file a controller reads: CSV or JSON, schema ``rpnn-car-path`` v1.

A car planner returns waypoints joined by Dubins or Reeds–Shepp curves
(``PlanResult.poses``). :func:`car_path_samples` samples those curves at an even arc-length
spacing (at most ``spacing``, per curve), and :func:`car_path_text` writes the samples as

CSV
    ``#`` comment lines first (``# rpnn-car-path v1``, then ``# key: value`` lines:
    ``steering``, ``turning_radius``, ``footprint``, ``units``, ``spacing``, ``length``),
    then a header and one row per pose:

    ============  ==========================================================================
    column        meaning
    ============  ==========================================================================
    ``s``         arc length from the start (``units``), growing along the path
    ``x, y``      the reference point (``units``; cells: ``x`` along columns, ``y`` along
                  rows, origin at the map's top-left corner)
    ``theta``     heading in radians from ``+x`` towards ``+y``
    ``direction`` ``1`` driving forward, ``-1`` in reverse
    ``segment``   ``L`` (turning left, ``theta`` grows), ``S`` (straight), ``R``
    ``curve``     index of the waypoint-to-waypoint curve the pose lies on (0-based)
    ============  ==========================================================================

    A pose exactly where two segments meet belongs to the one that starts there; each
    curve's last pose (the next curve's first) is written once, as the next curve's start.
JSON
    ``{"format": "rpnn-car-path", "version": 1, "steering", "turning_radius",
    "footprint", "units", "spacing", "length", "waypoints": [[x, y, theta], ...],
    "poses": {"s": [...], "x": [...], ...}}`` (the CSV's columns as lists).

Units are cells unless a resolution (metres per cell) is given; then ``s``, ``x``, ``y``,
``turning_radius``, ``spacing`` and ``length`` are metres and ``units`` says ``m``.
:func:`read_car_path` reads either format back.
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
from rpnn.maps.io._common import _existing_file

__all__ = ["COLUMNS", "FORMAT", "CarPath", "car_path_samples", "car_path_text", "read_car_path"]

FORMAT = "rpnn-car-path"
VERSION = 1
#: The CSV's columns, in order.
COLUMNS = ("s", "x", "y", "theta", "direction", "segment", "curve")
_LETTERS = {st.SEG_LEFT: "L", st.SEG_STRAIGHT: "S", st.SEG_RIGHT: "R"}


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
        ``steering``, ``turning_radius``, ``footprint``, ``units``, ``spacing``,
        ``length`` (and ``waypoints`` from a JSON file).
    """

    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    direction: np.ndarray
    segment: np.ndarray
    curve: np.ndarray
    meta: dict


def car_path_samples(waypoints, robot, spacing: float = 0.25, resolution: float | None = None):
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
        Metres per cell: the output is then in metres.

    Returns
    -------
    CarPath
    """
    wp = np.asarray(waypoints, dtype=np.float64).reshape(-1, 3)
    if len(wp) < 2:
        raise ConfigError("a car path needs at least two waypoints (start and goal)")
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
    meta = {
        "steering": robot.steering,
        "turning_radius": robot.turning_radius * scale,
        "footprint": robot.footprint.describe(),
        "units": "cells" if resolution is None else "m",
        "spacing": float(spacing),
        "length": s0 * scale,
    }
    return CarPath(
        s=np.array(cols["s"]), x=np.array(cols["x"]), y=np.array(cols["y"]),
        theta=np.array(cols["theta"]), direction=np.array(cols["direction"], dtype=np.int8),
        segment=np.array(cols["segment"]), curve=np.array(cols["curve"], dtype=np.int64),
        meta={**meta, "waypoints": (wp * [scale, scale, 1.0]).tolist()},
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
    for key in ("steering", "turning_radius", "footprint", "units", "spacing", "length"):
        value = path.meta[key]
        buf.write(f"# {key}: {json.dumps(value) if isinstance(value, dict) else value}\n")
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
            cols, meta = doc["poses"], {k: v for k, v in doc.items() if k != "poses"}
        else:
            lines = p.read_text(encoding="utf-8").splitlines()
            if not lines or not lines[0].startswith(f"# {FORMAT}"):
                raise ValueError(f"the first line must be '# {FORMAT} v{VERSION}'")
            meta = {}
            for line in lines[1:]:
                if not line.startswith("#"):
                    break
                key, _, value = line[1:].strip().partition(": ")
                meta[key] = json.loads(value) if value.startswith("{") else value
            for key in ("turning_radius", "spacing", "length"):
                meta[key] = float(meta[key])
            rows = list(csv.DictReader(ln for ln in lines if not ln.startswith("#")))
            cols = {c: [r[c] for r in rows] for c in COLUMNS}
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

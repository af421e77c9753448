"""Where a grid lies in the world: the metric frame of a ROS ``map_server`` map.

A :class:`MetricFrame` says how the cell units of :mod:`rpnn.geometry` (``x`` along the
columns, ``y`` down the rows, origin at the image's top-left corner, headings ``theta``
from ``+x`` towards ``+y``) map onto a world frame in metres, as ROS does it:

* ``resolution`` metres per cell;
* ``origin = (origin_x, origin_y, origin_yaw)``: the world pose of the image's
  *lower-left* corner (ROS's "pose of the lower-left pixel"), its yaw counter-clockwise;
* the world's ``y`` points up and its headings (yaw) turn counter-clockwise, while row 0
  is the *top* of the image. So a world point ``(X, Y)`` lies at the map-local
  ``(u, v)`` = rotation by ``-origin_yaw`` of ``(X - origin_x, Y - origin_y)``, which is
  the cell-space point ``(u / resolution, height - v / resolution)``, and a world yaw is
  ``origin_yaw - theta``: the flip of ``y`` mirrors every heading (and turns a left turn
  into a right one).

Nav2's costmap ignores ``origin_yaw`` (the ROS docs warn that "many parts of the system
currently ignore yaw"); the conversions here apply it, as the map message defines it, so
a map with a yaw of 0 (the usual case) means the same to both.

Examples
--------
>>> f = MetricFrame(0.05, height=100, origin_x=-2.0, origin_y=-1.0)
>>> f.to_cells((0.0, 0.0, 0.0)).tolist()  # the world origin: 40 cells right, 20 up
[40.0, 80.0, 0.0]
>>> f.to_world((40.0, 80.0, 0.5)).tolist()  # theta 0.5 (clockwise on the image) = yaw -0.5
[0.0, 0.0, -0.5]
>>> f.to_cells_length(1.0)
20.0
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import numpy as np

from rpnn.errors import ConfigError

__all__ = ["MetricFrame"]


def _wrap(theta: np.ndarray) -> np.ndarray:
    """Angles in ``[-pi, pi)`` (as :func:`rpnn.maps.poses.wrap_angle`)."""
    return (theta + math.pi) % (2.0 * math.pi) - math.pi


def _as_poses(poses, width: int, what: str) -> np.ndarray:
    arr = np.asarray(poses, dtype=np.float64)
    if arr.ndim == 0 or arr.shape[-1] != width or not np.all(np.isfinite(arr)):
        names = "(x, y, theta)" if width == 3 else "(x, y)"
        raise ConfigError(
            f"{what} must be finite {names} values, an array of shape (..., {width}); "
            f"got shape {arr.shape}"
        )
    return arr


@dataclass(frozen=True)
class MetricFrame:
    """A grid's place in the world: metres per cell and the pose of its lower-left corner.

    Parameters
    ----------
    resolution : float
        Metres per cell (> 0).
    height : int
        The map's rows ``H`` (>= 1): row 0 is the top of the image, so the flip of ``y``
        needs it.
    origin_x, origin_y : float
        World position of the image's lower-left corner, metres.
    origin_yaw : float
        The map's rotation in the world, radians counter-clockwise.

    Notes
    -----
    Poses are ``(x, y, theta)``: in cells as everywhere in rpnn, in the world as ROS has
    them (metres, yaw counter-clockwise from the world's ``+x``). Arrays of any leading
    shape convert at once; headings come back wrapped to ``[-pi, pi)``.
    """

    resolution: float
    height: int
    origin_x: float = 0.0
    origin_y: float = 0.0
    origin_yaw: float = 0.0

    def __post_init__(self) -> None:
        r = self.resolution
        if not (isinstance(r, numbers.Real) and math.isfinite(r) and r > 0):
            raise ConfigError(f"a map's resolution must be > 0 metres per cell, got {r!r}")
        h = self.height
        if isinstance(h, bool) or not isinstance(h, numbers.Integral) or h < 1:
            raise ConfigError(f"a frame's height must be a number of rows >= 1, got {h!r}")
        for name in ("origin_x", "origin_y", "origin_yaw"):
            v = getattr(self, name)
            if not (isinstance(v, numbers.Real) and math.isfinite(v)):
                raise ConfigError(f"{name} must be a finite number, got {v!r}")
            object.__setattr__(self, name, float(v))
        object.__setattr__(self, "resolution", float(r))
        object.__setattr__(self, "height", int(h))

    @property
    def origin(self) -> tuple[float, float, float]:
        """``(origin_x, origin_y, origin_yaw)``, as a ROS YAML's ``origin``."""
        return (self.origin_x, self.origin_y, self.origin_yaw)

    # ------------------------------------------------------------------ points

    def points_to_cells(self, xy) -> np.ndarray:
        """World points ``(X, Y)`` (metres) as cell-space points.

        Parameters
        ----------
        xy : array_like of shape (..., 2)

        Returns
        -------
        ndarray of shape (..., 2), float64
        """
        p = _as_poses(xy, 2, "points")
        c, s = math.cos(self.origin_yaw), math.sin(self.origin_yaw)
        dx, dy = p[..., 0] - self.origin_x, p[..., 1] - self.origin_y
        u, v = c * dx + s * dy, -s * dx + c * dy
        return np.stack([u / self.resolution, self.height - v / self.resolution], axis=-1)

    def points_to_world(self, xy) -> np.ndarray:
        """Cell-space points ``(x, y)`` as world points (metres).

        Parameters
        ----------
        xy : array_like of shape (..., 2)

        Returns
        -------
        ndarray of shape (..., 2), float64
        """
        p = _as_poses(xy, 2, "points")
        u = p[..., 0] * self.resolution
        v = (self.height - p[..., 1]) * self.resolution
        c, s = math.cos(self.origin_yaw), math.sin(self.origin_yaw)
        return np.stack([self.origin_x + c * u - s * v, self.origin_y + s * u + c * v], axis=-1)

    # ------------------------------------------------------------------ poses

    def to_cells(self, poses) -> np.ndarray:
        """World poses ``(X, Y, yaw)`` (metres, radians counter-clockwise) in cells.

        Parameters
        ----------
        poses : array_like of shape (..., 3)

        Returns
        -------
        ndarray of shape (..., 3), float64
            ``(x, y, theta)``: cell units, ``theta = origin_yaw - yaw`` in ``[-pi, pi)``.
        """
        p = _as_poses(poses, 3, "poses")
        xy = self.points_to_cells(p[..., :2])
        return np.concatenate([xy, _wrap(self.origin_yaw - p[..., 2:3])], axis=-1)

    def to_world(self, poses) -> np.ndarray:
        """Cell-space poses ``(x, y, theta)`` as world poses ``(X, Y, yaw)``.

        Parameters
        ----------
        poses : array_like of shape (..., 3)

        Returns
        -------
        ndarray of shape (..., 3), float64
            Metres and ``yaw = origin_yaw - theta`` in ``[-pi, pi)``.
        """
        p = _as_poses(poses, 3, "poses")
        xy = self.points_to_world(p[..., :2])
        return np.concatenate([xy, _wrap(self.origin_yaw - p[..., 2:3])], axis=-1)

    # ------------------------------------------------------------------ lengths

    def to_cells_length(self, metres: float) -> float:
        """A length (a radius, a footprint's side, a cost) in metres, in cells."""
        return float(metres) / self.resolution

    def to_world_length(self, cells: float) -> float:
        """A length in cells, in metres."""
        return float(cells) * self.resolution

    def describe(self) -> dict:
        """JSON-ready values: ``resolution``, ``origin`` ``[x, y, yaw]``, ``height``."""
        return {"resolution": self.resolution, "origin": list(self.origin), "height": self.height}

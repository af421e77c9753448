"""Coordinate conventions and exact collision checks (compiled).

Conventions (see docs/architecture.md):

* A grid is a bool array of shape ``(H, W)``, ``True`` = obstacle, indexed ``[row, col]``,
  origin top-left.
* A continuous point is ``(x, y)`` in cell units: cell ``(r, c)`` is the closed square
  ``[c, c + 1] x [r, r + 1]``; ``x`` grows with the column, ``y`` with the row.
* Obstacles are the union of the occupied closed squares and everything outside the map.
"""

from rpnn.geometry.collision import (
    path_is_free,
    point_is_free,
    segment_is_free,
)
from rpnn.geometry.coords import cell_center_xy, rc_to_xy, xy_to_rc
from rpnn.geometry.paths import path_length

__all__ = [
    "cell_center_xy",
    "path_is_free",
    "path_length",
    "point_is_free",
    "rc_to_xy",
    "segment_is_free",
    "xy_to_rc",
]

"""The ``floorplan`` family: building floor plans of rooms and corridors joined by doors."""

from __future__ import annotations

import numpy as np

from rpnn.maps.families._base import _family
from rpnn.maps.families._draw import _carve, _gap_starts, _log_uniform, _pick_cut, _scaled

__all__ = ["floorplan"]


@_family(free_range=(0.5, 0.97))
def floorplan(
    h: int,
    w: int,
    rng: np.random.Generator,
    *,
    room: tuple[float, float] = (6.0, 40.0),
    wall: tuple[int, int] = (1, 3),
    door: tuple[int, int] = (1, 3),
    corridor: tuple[float, float] = (4.0, 12.0),
    corridor_share: float = 0.3,
    stop: float = 0.15,
) -> np.ndarray:
    """A floor plan: the map is one building, partitioned into rooms and corridors.

    A binary space partition splits the floor inside an outer wall. A split is a single
    wall with a door, or (with probability ``corridor_share`` where there is room) a
    corridor between two walls, each with a door; corridors are not split further.
    Doors are carved last and no later wall ends in one, so every room is reachable.
    Sizes are cells at a 256-cell short side, scaled with the map: the smallest room
    side is log-uniform in ``room``; wall thickness (one per map) uniform in ``wall``;
    each door's width uniform in ``door``; corridor widths log-uniform in ``corridor``.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
    room : (float, float)
        Range of the smallest room side.
    wall : (int, int)
        Range of the wall thickness.
    door : (int, int)
        Range of door widths.
    corridor : (float, float)
        Range of corridor widths.
    corridor_share : float
        Probability that a split that has room for it is a corridor.
    stop : float
        Probability that a room below the second level of the partition is not split.

    Returns
    -------
    ndarray of shape (H, W), bool
    """
    s = min(h, w)
    t = _scaled(int(rng.integers(wall[0], wall[1] + 1)), s)
    doors_at = (_scaled(door[0], s), _scaled(door[1], s))
    min_room = max(doors_at[1] + 2, _scaled(_log_uniform(*room, rng), s, 4))
    occ = np.ones((h, w), dtype=bool)
    occ[t:-t, t:-t] = False
    doors: list[tuple[int, int, int, int, bool]] = []  # (r0, r1, c0, c1, vertical wall)
    stack = [(t, t, h - t, w - t, 0)]
    while stack:
        r0, c0, r1, c1, depth = stack.pop()
        rh, rw = r1 - r0, c1 - c0
        can_h, can_v = rh >= 2 * min_room + t, rw >= 2 * min_room + t
        if not (can_h or can_v) or (depth >= 2 and rng.random() < stop):
            continue
        horizontal = can_h and (not can_v or rng.random() < rh / (rh + rw))
        # Work in (across, along) coordinates: (rows, cols) for a horizontal wall.
        box = (r0, c0, r1, c1) if horizontal else (c0, r0, c1, r1)
        near = _abutted_doors(doors, (r0, c0, r1, c1), horizontal)
        parts = _split(box, min_room, t, corridor, s, corridor_share, near, doors_at, rng)
        if parts is None:
            continue
        walls, new_doors, rooms_ = parts
        for a0, a1, b0, b1 in walls:
            if horizontal:
                occ[a0:a1, b0:b1] = True
            else:
                occ[b0:b1, a0:a1] = True
        for a0, a1, b0, b1 in new_doors:
            doors.append((a0, a1, b0, b1, False) if horizontal else (b0, b1, a0, a1, True))
        for a0, b0, a1, b1 in rooms_:
            stack.append(((a0, b0, a1, b1) if horizontal else (b0, a0, b1, a1)) + (depth + 1,))
    _carve(occ, (d[:4] for d in doors))
    return occ


def _abutted_doors(doors, box, horizontal: bool) -> list[tuple[int, int]]:
    """Across-ranges of the doors in the walls that a new wall in ``box`` would end at.

    A horizontal wall ends at the vertical walls left and right of ``box``, so its rows
    must avoid their doors' rows; likewise for a vertical wall.
    """
    r0, c0, r1, c1 = box
    if horizontal:
        return [(a, b) for a, b, x, y, vert in doors if vert and (y == c0 or x == c1)]
    return [(x, y) for a, b, x, y, vert in doors if not vert and (b == r0 or a == r1)]


def _split(box, min_room, t, corridor, s, corridor_share, near, door_widths, rng):
    """Split ``box = (a0, b0, a1, b1)`` across ``a`` by one wall or by a corridor.

    Coordinates are ``(across, along)``: walls run along ``b``. Returns ``(walls,
    doors, rooms)`` as ``(a0, a1, b0, b1)`` wall and door rectangles and ``(a0, b0, a1,
    b1)`` boxes still to split (the corridor itself is not one), or None when no wall
    position keeps clear of the doors ``near`` of the walls it would abut.
    """
    a0, b0, a1, b1 = box
    length = b1 - b0
    cw = _scaled(_log_uniform(*corridor, rng), s, 2)
    corr = rng.random() < corridor_share and a1 - a0 >= 2 * min_room + 2 * t + cw
    span = 2 * t + cw if corr else t
    cut = _pick_cut(a0 + min_room, a1 - min_room - span, span, near, rng)
    if cut is None:
        return None
    walls = [(cut, cut + t, b0, b1)]
    rooms = [(a0, b0, cut, b1), (cut + span, b0, a1, b1)]
    if corr:
        walls.append((cut + t + cw, cut + span, b0, b1))
    doors = []
    for w0, w1, _, _ in walls:
        n = 2 if length > 0.6 * s and rng.random() < 0.4 else 1
        widths = [int(rng.integers(door_widths[0], door_widths[1] + 1)) for _ in range(n)]
        starts = _gap_starts(length, widths, t + 1, rng)
        doors += [(w0, w1, b0 + a, b0 + a + g) for a, g in zip(starts, widths, strict=True)]
    return walls, doors, rooms

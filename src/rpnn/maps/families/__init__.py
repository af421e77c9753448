"""Map families (CEMP's narrow passages and general planning maps), and problem sampling.

Every family is a function ``family(shape, rng, **params) -> ndarray of shape (H, W), bool``
(``True`` = obstacle) that works for any ``H, W >= 32``. Sizes (wall thickness, gap width,
block size) are fractions of the short side ``s = min(H, W)`` and counts are fixed per map,
so a family looks the same at 64, 128 or 256 cells and on non-square maps.

Every map returned by a family has **one** free-space component under 4-connectivity
(cells sharing an edge; diagonal-only contact is a pinch point, which the collision rule
of :mod:`rpnn.geometry` does not let a path cross): small isolated pockets are filled
with obstacles. A map is redrawn (from the same generator, so still deterministic) when
the largest component held less than 80 % of the free cells before filling or when the
free fraction falls outside ``[0.35, 0.9]`` (a general family may set its own bounds, given
below).

:data:`FAMILIES` holds every family; :data:`FAMILY_MIXES` names sets of them for
``rpnn generate --families``: ``cemp`` (the seven CEMP families, in their original order:
the default, so a CEMP dataset is unchanged), ``general`` (the six families below that
imitate the maps people plan on), ``all`` (both: the general model's training mix) and
``car`` (parking lots with five of the others, for car-like robots; ``parking`` is in no
other mix). :func:`resolve_families` turns a mix
name or a comma-separated list of names and mixes into a tuple of family names.

CEMP families (one module each or per small group):

``narrow_gaps``
    1-3 parallel walls crossing the map, each with 1-2 narrow gaps (2-5 % of the side),
    sometimes a cross wall with its own gap, plus scattered blocks kept clear of the gaps.
``maze``
    A random perfect maze (uniform spanning tree) on a coarse lattice, lightly braided,
    12-24 maze cells along the short side (corridors a few percent of it wide), walls 1-3
    cells thick at a 256-cell side and up to ``3 s / 256`` on larger maps.
``forest``
    Rectangular blocks of varied sizes on a jittered lattice plus small clutter; the gaps
    between neighbouring blocks form narrow passages.
``rooms``
    Rooms from a binary space partition, thick walls, narrow doors, some furniture.
``bugtrap``
    Concave U/C-shaped traps with narrow mouths facing random directions, plus clutter.
``spiral``
    Nested rectangular rings, each with one narrow gap on a different side.
``zigzag``
    A serpentine: parallel walls attached alternately to opposite borders, with narrow
    turning gaps, sometimes a narrow shortcut, plus blocks.

General families. Their sizes are quoted in cells at a 256-cell short side and scale
with the map; each draws its feature scale (1 to 30 cells at 256) per map:

``city``
    Street maps: districts (a weighted Voronoi split) with street grids at their own
    angles, blocks of varied size, streets 2-20 cells wide, main roads along district
    borders, diagonal avenues, dead-end stubs and courtyards entered through a gap.
    Free fraction in ``[0.2, 0.85]``.
``floorplan``
    A building floor: rooms and corridors from a binary space partition inside an outer
    wall, walls 1-3 cells thick, doors 1-3 cells wide. Free fraction in ``[0.5, 0.97]``.
``cave``
    Cellular-automaton caves (the 4-5 rule) on a coarse lattice of pitch 1-12 cells,
    smoothed at full resolution.
``game``
    Game-like maps: open areas separated by rock 3-30 cells thick, joined by narrow
    passes (2-10 cells), with scattered blocks and rounded blobs.
``field``
    Random obstacle fields, square cells or round blobs of 1-30 cells, covering 5-35 % of
    the map. Free fraction in ``[0.65, 0.95]``.
``maze_wide``
    Spanning-tree mazes with corridors 1-16 and walls 1-4 cells wide (one of each per map).
    Free fraction in ``[0.15, 0.97]``.

For car-like robots (mix ``car``, with five of the families above):

``parking``
    Parking lots: double rows of bays (about 7 x 12 cells at 256) between aisles, a share
    of them holding a parked car, inside an outer wall with entrances. Free fraction in
    ``[0.4, 0.95]``.

Randomness comes only from the ``rng`` argument: the same generator state gives the
same map.

Examples
--------
>>> import numpy as np
>>> occ = FAMILIES["maze"]((64, 96), np.random.default_rng(0))
>>> occ.shape, occ.dtype
((64, 96), dtype('bool'))
>>> problem = sample_problem(generate_map("narrow_gaps", (64, 64), np.random.default_rng(1)),
...                          np.random.default_rng(2))
"""

from __future__ import annotations

import numpy as np

from rpnn.errors import ConfigError
from rpnn.maps.families._base import MIN_SIDE, Family, connect_free_space
from rpnn.maps.families.cave import cave
from rpnn.maps.families.city import city
from rpnn.maps.families.field import field
from rpnn.maps.families.floorplan import floorplan
from rpnn.maps.families.forest import forest
from rpnn.maps.families.game import game
from rpnn.maps.families.maze import maze
from rpnn.maps.families.maze_wide import maze_wide
from rpnn.maps.families.parking import parking
from rpnn.maps.families.rooms import rooms
from rpnn.maps.families.sampling import ProblemSamplerConfig, sample_problem
from rpnn.maps.families.traps import bugtrap, spiral
from rpnn.maps.families.walls import narrow_gaps, zigzag
from rpnn.maps.grid import GridMap

__all__ = [
    "CAR_FAMILIES",
    "CEMP_FAMILIES",
    "FAMILIES",
    "FAMILY_MIXES",
    "GENERAL_FAMILIES",
    "MIN_SIDE",
    "ProblemSamplerConfig",
    "bugtrap",
    "cave",
    "city",
    "connect_free_space",
    "field",
    "floorplan",
    "forest",
    "game",
    "generate_map",
    "maze",
    "maze_wide",
    "narrow_gaps",
    "parking",
    "resolve_families",
    "rooms",
    "sample_problem",
    "spiral",
    "zigzag",
]


FAMILIES: dict[str, Family] = {
    "narrow_gaps": narrow_gaps,
    "maze": maze,
    "forest": forest,
    "rooms": rooms,
    "bugtrap": bugtrap,
    "spiral": spiral,
    "zigzag": zigzag,
    "city": city,
    "floorplan": floorplan,
    "cave": cave,
    "game": game,
    "field": field,
    "maze_wide": maze_wide,
    "parking": parking,
}
"""Registry of map families: name -> ``family(shape, rng, **params) -> (H, W) bool``."""

CEMP_FAMILIES: tuple[str, ...] = (
    "narrow_gaps",
    "maze",
    "forest",
    "rooms",
    "bugtrap",
    "spiral",
    "zigzag",
)
"""The seven CEMP families in their original order: the default of ``rpnn generate``."""

GENERAL_FAMILIES: tuple[str, ...] = ("city", "floorplan", "cave", "game", "field", "maze_wide")
"""The six general families (street maps, floor plans, caves, game maps, fields, mazes)."""

CAR_FAMILIES: tuple[str, ...] = ("parking", "city", "floorplan", "rooms", "cave", "forest")
"""Where the car-like robot's problem sets come from: parking lots, city blocks, corridors,
rooms, caves and forests (``benchmarks/car_sets.py``)."""

FAMILY_MIXES: dict[str, tuple[str, ...]] = {
    "cemp": CEMP_FAMILIES,
    "general": GENERAL_FAMILIES,
    "all": CEMP_FAMILIES + GENERAL_FAMILIES,
    "car": CAR_FAMILIES,
}
"""Named sets of families for ``rpnn generate --families``: name -> family names."""


def resolve_families(spec: str) -> tuple[str, ...]:
    """Family names from a mix name or a comma-separated list of names and mixes.

    Parameters
    ----------
    spec : str
        E.g. ``"all"``, ``"general,maze"`` or ``"city,field"``. Order is kept; a family
        named twice (directly or through a mix) is kept once, at its first place.

    Returns
    -------
    tuple of str

    Raises
    ------
    ConfigError
        If an item is neither a family nor a mix, or ``spec`` names nothing.

    Examples
    --------
    >>> resolve_families("general,maze")
    ('city', 'floorplan', 'cave', 'game', 'field', 'maze_wide', 'maze')
    """
    items = [part.strip() for part in str(spec).split(",") if part.strip()]
    unknown = [item for item in items if item not in FAMILY_MIXES and item not in FAMILIES]
    if unknown:
        raise ConfigError(
            f"unknown map families {unknown}; give a mix ({', '.join(FAMILY_MIXES)}) or "
            f"comma-separated families ({', '.join(FAMILIES)})"
        )
    names = [name for item in items for name in FAMILY_MIXES.get(item, (item,))]
    if not names:
        raise ConfigError(f"no map family in {spec!r}; give a mix ({', '.join(FAMILY_MIXES)}) "
                         "or comma-separated family names")  # fmt: skip
    return tuple(dict.fromkeys(names))


def generate_map(family: str, shape, rng: np.random.Generator, **params) -> GridMap:
    """Draw one map of a named family.

    Parameters
    ----------
    family : str
        A key of :data:`FAMILIES`.
    shape : (int, int)
        ``(H, W)``, both >= 32.
    rng : numpy.random.Generator
        The only source of randomness.
    **params
        Passed to the family function.

    Returns
    -------
    GridMap

    Raises
    ------
    ValueError
        If ``family`` is not a registered name.
    InvalidMapError
        If the shape is too small or no acceptable map could be drawn.
    """
    try:
        build = FAMILIES[family]
    except (KeyError, TypeError):
        raise ValueError(
            f"unknown map family {family!r}; valid families: {', '.join(sorted(FAMILIES))}"
        ) from None
    return GridMap(build(shape, rng, **params))

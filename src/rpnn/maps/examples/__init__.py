"""Example maps that ship with rpnn, as ROS ``map_server`` files (YAML + PGM).

``parking``
    A 256 x 256 parking lot of the ``parking`` family (seed 1) at 0.05 m per cell (12.8 m
    square: a 1:10 lot for a model car) with its lower-left corner at ``(-0.5, -4.0)`` m.
    :data:`EXAMPLES` holds a car problem on it: from the lot's top-left aisle into a free
    bay, nose first, for a car of 0.25 x 0.125 m turning on 0.3 m that may reverse.

:func:`example_path` (or :func:`ros_example`) gives the YAML's path, from the installed
package (:mod:`importlib.resources`); ``rpnn plan --map example:parking`` reads it too
(:func:`resolve_map`). :func:`write_example` regenerates the files from the family.

Examples
--------
>>> from rpnn.maps.io import load_map
>>> m = load_map(ros_example())
>>> m.shape, m.frame.resolution, m.frame.origin
((256, 256), 0.05, (-0.5, -4.0, 0.0))
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from rpnn.errors import ConfigError

__all__ = ["EXAMPLES", "PREFIX", "ExampleMap", "example_path", "resolve_map", "ros_example",
           "write_example"]  # fmt: skip

#: How the command line names a shipped map: ``example:NAME``.
PREFIX = "example:"


@dataclass(frozen=True)
class ExampleMap:
    """A shipped map: how it was made, where it lies, and a car problem on it.

    Attributes
    ----------
    family, side, seed : str, int, int
        ``generate_map(family, (side, side), numpy.random.default_rng(seed))``.
    resolution : float
        Metres per cell.
    origin : (float, float, float)
        World pose of the lower-left corner.
    start, goal : (float, float, float)
        Poses ``(x, y, yaw)`` in the world frame (metres, radians counter-clockwise).
    turning_radius : float
        Metres.
    footprint : str
        ``rpnn plan --footprint`` text, metres.
    reverse : bool
    """

    family: str
    side: int
    seed: int
    resolution: float
    origin: tuple[float, float, float]
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    turning_radius: float
    footprint: str
    reverse: bool

    def plan_args(self) -> list[str]:
        """The ``rpnn plan`` options of its car problem (after ``--map example:NAME``)."""

        def pose(p):
            return ",".join(f"{v:g}" for v in p)

        args = ["--robot", "car", "--turning-radius", f"{self.turning_radius:g}",
                "--footprint", self.footprint, "--start", pose(self.start),
                "--goal", pose(self.goal)]  # fmt: skip
        return [*args, "--reverse"] if self.reverse else args


#: The shipped maps by name.
EXAMPLES: dict[str, ExampleMap] = {
    "parking": ExampleMap(
        family="parking", side=256, seed=1, resolution=0.05, origin=(-0.5, -4.0, 0.0),
        start=(0.5, 8.3, 0.0), goal=(6.85, 5.1, -1.5708), turning_radius=0.3,
        footprint="0.25,0.125,0.0625", reverse=True,
    ),
}  # fmt: skip


def _check(name: str) -> ExampleMap:
    try:
        return EXAMPLES[name]
    except (KeyError, TypeError):
        raise ConfigError(f"no example map {name!r}; shipped: {', '.join(EXAMPLES)}") from None


def example_path(name: str = "parking") -> Path:
    """The YAML file of the shipped map ``name`` (its PGM lies beside it).

    Raises
    ------
    ConfigError
        No such example.
    """
    _check(name)
    return Path(str(resources.files(__name__).joinpath(f"{name}.yaml")))


def ros_example() -> Path:
    """The shipped ROS map (``parking``): ``example_path("parking")``."""
    return example_path("parking")


def resolve_map(text: str | os.PathLike) -> str | os.PathLike:
    """``example:NAME`` as the shipped file's path; any other map argument unchanged."""
    if isinstance(text, str) and text.startswith(PREFIX):
        return str(example_path(text[len(PREFIX) :]))
    return text


def write_example(name: str, folder: str | os.PathLike) -> Path:
    """Regenerate the files of example ``name`` into ``folder``; returns the YAML's path."""
    import numpy as np

    from rpnn.maps.families import generate_map
    from rpnn.maps.frame import MetricFrame
    from rpnn.maps.grid import GridMap
    from rpnn.maps.io.ros import save_ros_map

    ex = _check(name)
    occ = generate_map(ex.family, (ex.side, ex.side), np.random.default_rng(ex.seed)).occupancy
    gm = GridMap(occ, frame=MetricFrame(ex.resolution, ex.side, *ex.origin))
    path = Path(folder) / f"{name}.yaml"
    save_ros_map(gm, path)
    return path

"""Where a dataset keeps what: its file names, its :class:`GenerationConfig`, its shards.

A dataset directory holds::

    generation.json             GENERATION_FILE: format version and GenerationConfig.params()
    shards/shard-00000.npz      shard_name(j): samples config.shard_range(j) (rpnn.data.shards)
    stats/shard-00000.json      stats_name(shard_name(j)): timings, not checksummed
    parts/part-I-of-K.json      part_record_name((I, K)): part I/K is complete
    manifest.json               MANIFEST_FILE: written last; a dataset without it is unfinished

The generator (:mod:`rpnn.data.generate`), the merger (:mod:`rpnn.data.merge`) and the
reader (:mod:`rpnn.data.reader`) all take these names from here. This module loads
neither the map families nor the oracle until a :class:`GenerationConfig` is validated,
so reading a dataset never imports the generator.
"""

from __future__ import annotations

import hashlib
import json
import logging
from dataclasses import asdict, dataclass, field
from pathlib import Path

from rpnn.data import shards as fmt
from rpnn.errors import ConfigError, DatasetError

log = logging.getLogger(__name__)

__all__ = [
    "GENERATION_FILE",
    "MANIFEST_FILE",
    "CarSpec",
    "GenerationConfig",
    "load_complete_shard",
    "load_generation_config",
    "part_record_name",
    "shard_name",
    "stats_name",
]

GENERATION_FILE = "generation.json"
MANIFEST_FILE = "manifest.json"


def shard_name(shard_id: int) -> str:
    """Relative path of shard ``shard_id`` inside a dataset directory.

    Examples
    --------
    >>> shard_name(3)
    'shards/shard-00003.npz'
    """
    return f"shards/shard-{shard_id:05d}.npz"


def stats_name(shard_file: str) -> str:
    """Relative path of the timing record of the shard at relative path ``shard_file``.

    Examples
    --------
    >>> stats_name(shard_name(3))
    'stats/shard-00003.json'
    """
    return f"stats/{Path(shard_file).stem}.json"


def part_record_name(part: tuple[int, int]) -> str:
    """Relative path of the record that part ``(I, K)`` of a dataset is complete.

    Examples
    --------
    >>> part_record_name((1, 4))
    'parts/part-1-of-4.json'
    """
    return f"parts/part-{part[0]}-of-{part[1]}.json"


def _family_names() -> tuple[str, ...]:
    # Imported here, not above: the reader imports this module and must not load the
    # map generators.
    from rpnn.maps.families import FAMILIES

    return tuple(FAMILIES)


def _default_families() -> tuple[str, ...]:
    # The CEMP seven in their original order: a default dataset stays byte-identical.
    from rpnn.maps.families import CEMP_FAMILIES

    return CEMP_FAMILIES


@dataclass(frozen=True)
class CarSpec:
    """What makes a dataset an SE(2) car dataset (issue #28): the robot and the label rule.

    Sample ``i`` gets steering ``steerings[(i // len(families)) % len(steerings)]`` (so
    every family sees every steering equally often) and a turning radius drawn uniformly
    in ``radius_range``; poses are drawn by
    :func:`rpnn.planning.car_poses.draw_car_poses`. Its label is the region the footprint
    sweeps along the path that Hybrid A* finds with heuristic weight ``label_weight``
    (:meth:`rpnn.maps.poses.CarRobot.swept_cells`), widened by a disc of the dataset's
    ``region_radius`` cells and cut to free cells (:func:`rpnn.data.car.car_region`).

    Parameters
    ----------
    footprint : str
        :meth:`rpnn.maps.poses.Footprint.parse` text (cells), one footprint for the set.
    radius_range : (float, float)
        Turning radii, cells.
    steerings : tuple of str
        ``"dubins"`` and/or ``"reeds-shepp"``.
    clearance : float
        Free margin around the footprint at a drawn pose (cells).
    straight : float or None
        Straight run out of the start and into the goal (cells); ``None``: the radius.
    label_weight : float
        Hybrid A*'s heuristic weight for the label path (1.0: BENCHMARKS.md, "label
        reference": cost 1.000 c_ref median, 259/260 solved).
    """

    footprint: str = "2.5,1.25,0.75"
    radius_range: tuple[float, float] = (2.5, 4.5)
    steerings: tuple[str, ...] = ("dubins", "reeds-shepp")
    clearance: float = 0.5
    straight: float | None = None
    label_weight: float = 1.0

    def __post_init__(self) -> None:
        from rpnn.maps.poses import STEERINGS, Footprint

        object.__setattr__(self, "radius_range", tuple(float(r) for r in self.radius_range))
        steerings = (self.steerings,) if isinstance(self.steerings, str) else self.steerings
        object.__setattr__(self, "steerings", tuple(steerings))
        lo, hi = self.radius_range if len(self.radius_range) == 2 else (0.0, -1.0)
        if not 0 < lo <= hi:
            raise ConfigError(
                f"radius_range must be (low, high) with 0 < low <= high, got {self.radius_range}"
            )
        bad = [s for s in self.steerings if s not in STEERINGS]
        if bad or not self.steerings:
            raise ConfigError(f"unknown steerings {bad}; valid: {', '.join(STEERINGS)}")
        Footprint.parse(self.footprint)  # a bad footprint says how to write one
        if self.clearance < 0 or (self.straight is not None and self.straight < 0):
            raise ConfigError("clearance and straight must be non-negative cells")
        if not self.label_weight >= 1.0:
            raise ConfigError(f"label_weight must be >= 1, got {self.label_weight}")

    @classmethod
    def scaled(cls, side: int, **overrides) -> CarSpec:
        """The car sets' robot at map side ``side`` (their 128-cell values times
        ``side / 128``: :class:`rpnn.evaluation.car_sets.CarSetConfig`), with turning
        radii from 2.5 to 4.5 cells at 128 around the sets' 3.5 (up to 5 made most
        floorplan doors impassable)."""
        u = side / 128
        base = {"footprint": f"{2.5 * u:g},{1.25 * u:g},{0.75 * u:g}",
                "radius_range": (2.5 * u, 4.5 * u), "clearance": 0.5 * u}  # fmt: skip
        return cls(**{**base, **overrides})

    def params(self) -> dict:
        d = asdict(self)
        d["radius_range"] = list(self.radius_range)
        d["steerings"] = list(self.steerings)
        return d


@dataclass(frozen=True)
class GenerationConfig:
    """Parameters of a dataset; all of them are recorded in the manifest.

    Parameters
    ----------
    count : int
        Number of samples.
    size : tuple of int
        Map shape ``(H, W)``; the paper uses ``(256, 256)``.
    families : tuple of str
        Map families (see :data:`rpnn.maps.families.FAMILIES`), assigned round-robin;
        default the seven CEMP families (:data:`rpnn.maps.families.CEMP_FAMILIES`).
    seed : int
        Master seed.
    shard_size : int
        Samples per shard file.
    region_radius : float or None
        Label radius in cells; ``None`` = 3 % of the map side.
    min_distance_fraction : float
        Start and goal are at least this share of the map side apart.
    split : tuple of float
        Train/val/test shares, stratified by family.
    car : CarSpec or None
        A car dataset (poses, a turning radius and steering per sample, swept labels);
        ``None``: a point-robot dataset. Its ``region_radius`` is the label's widening
        (default ``2 side / 128``).
    """

    count: int
    size: tuple[int, int] = (256, 256)
    families: tuple[str, ...] = field(default_factory=_default_families)
    seed: int = 0
    shard_size: int = 500
    region_radius: float | None = None
    min_distance_fraction: float = 0.5
    split: tuple[float, float, float] = (0.8, 0.1, 0.1)
    car: CarSpec | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "size", tuple(int(s) for s in self.size))
        object.__setattr__(self, "families", tuple(self.families))
        if self.count < 1:
            raise ConfigError(f"count must be at least 1, got {self.count}")
        if len(self.size) != 2 or min(self.size) < 32:
            raise ConfigError(f"size must be (H, W) with both at least 32, got {self.size}")
        if not self.families:
            raise ConfigError("give at least one map family")
        valid = _family_names()
        unknown = [f for f in self.families if f not in valid]
        if unknown:
            raise ConfigError(f"unknown map families {unknown}; valid: {', '.join(valid)}")
        if len(set(self.families)) != len(self.families):
            raise ConfigError(f"families listed twice: {list(self.families)}")
        if self.shard_size < 1:
            raise ConfigError(f"shard_size must be at least 1, got {self.shard_size}")
        if not 0 <= self.min_distance_fraction < 1:
            raise ConfigError(
                "min_distance_fraction is a share of the map side in [0, 1), got "
                f"{self.min_distance_fraction}"
            )
        if not (len(self.split) == 3 and min(self.split) >= 0 and abs(sum(self.split) - 1) < 1e-9):
            raise ConfigError(f"split must be three non-negative shares summing to 1: {self.split}")
        if self.region_radius is None and self.car is not None:
            object.__setattr__(self, "region_radius", 2.0 * max(self.size) / 128)
        if self.region_radius is None:
            from rpnn.oracle.region import default_region_radius

            object.__setattr__(self, "region_radius", default_region_radius(self.size))

    @property
    def n_shards(self) -> int:
        return -(-self.count // self.shard_size)

    def shard_range(self, shard_id: int) -> range:
        lo = shard_id * self.shard_size
        return range(lo, min(lo + self.shard_size, self.count))

    def params(self) -> dict:
        """JSON-ready parameters (what the manifest records)."""
        d = asdict(self)
        d["size"] = list(self.size)
        d["families"] = list(self.families)
        d["split"] = list(self.split)
        if self.car is None:
            del d["car"]  # a point dataset's parameters (and hash) predate the field
        else:
            d["car"] = self.car.params()
        return d

    def params_hash(self) -> str:
        blob = json.dumps({"v": fmt.FORMAT_VERSION, **self.params()}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:16]


def load_generation_config(root: Path) -> GenerationConfig:
    """The :class:`GenerationConfig` recorded in ``root/generation.json``.

    Raises
    ------
    DatasetError
        If ``root`` has no such record or it uses another dataset format version.
    """
    path = Path(root) / GENERATION_FILE
    if not path.exists():
        raise DatasetError(f"{root} is not an rpnn dataset directory (no {GENERATION_FILE})")
    record = json.loads(path.read_text())
    if record.get("format_version") != fmt.FORMAT_VERSION:
        raise DatasetError(
            f"{root} uses dataset format {record.get('format_version')}, this rpnn reads "
            f"format {fmt.FORMAT_VERSION}; regenerate it with this version"
        )
    p = dict(record["params"])
    p["size"] = tuple(p["size"])
    p["families"] = tuple(p["families"])
    p["split"] = tuple(p["split"])
    if p.get("car") is not None:
        p["car"] = CarSpec(**p["car"])
    return GenerationConfig(**p)


def load_complete_shard(root: Path, config: GenerationConfig, shard_id: int) -> dict | None:
    """Arrays of shard ``shard_id`` if it exists, reads back and belongs to ``config``.

    Returns
    -------
    dict or None
        As :func:`rpnn.data.shards.read_shard`; ``None`` for a missing, unreadable or
        foreign shard (a damaged one is logged), which the generator then makes again.
    """
    path = Path(root) / shard_name(shard_id)
    if not path.exists():
        return None
    try:
        arrays = fmt.read_shard(path)
    except DatasetError as exc:
        log.warning("%s; regenerating it", exc)
        return None
    meta = arrays["meta"]
    expected = config.shard_range(shard_id)
    ok = (
        meta.get("params_hash") == config.params_hash()
        and meta.get("shard_id") == shard_id
        and arrays["indices"].tolist() == list(expected)
    )
    return arrays if ok else None

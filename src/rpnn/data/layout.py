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
    """

    count: int
    size: tuple[int, int] = (256, 256)
    families: tuple[str, ...] = field(default_factory=_default_families)
    seed: int = 0
    shard_size: int = 500
    region_radius: float | None = None
    min_distance_fraction: float = 0.5
    split: tuple[float, float, float] = (0.8, 0.1, 0.1)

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
        if not (len(self.split) == 3 and min(self.split) >= 0 and abs(sum(self.split) - 1) < 1e-9):
            raise ConfigError(f"split must be three non-negative shares summing to 1: {self.split}")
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

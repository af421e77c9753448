"""Finishing a dataset: the manifest, and merging parts made by ``--shard I/K``."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from rpnn.data import shards as fmt
from rpnn.data.layout import (
    GENERATION_FILE,
    MANIFEST_FILE,
    GenerationConfig,
    load_complete_shard,
    load_generation_config,
    part_record_name,
    shard_name,
    stats_name,
)
from rpnn.errors import DatasetError
from rpnn.fileio import atomic_write_bytes, atomic_write_json, sha256_file
from rpnn.version import __version__


def split_indices(config: GenerationConfig, families: np.ndarray) -> dict[str, list[int]]:
    """Deterministic train/val/test split, stratified by family.

    Samples are ordered family by family, each family in a seeded random order; position
    ``p`` of that order goes to a split by where ``frac(p / golden ratio)`` falls in the
    cumulative shares. That low-discrepancy sequence gives every family and the whole set
    shares within a sample or two of 8:1:1, even for tiny datasets.

    Parameters
    ----------
    config : GenerationConfig
    families : ndarray of shape (count,), int
        Family index of every sample.
    """
    order = np.concatenate(
        [
            np.random.default_rng([config.seed, 0x5B117, fi]).permutation(
                np.flatnonzero(families == fi)
            )
            for fi in range(len(config.families))
        ]
    )
    u = (np.arange(len(order)) * 0.6180339887498949) % 1.0
    train_share, val_share, _ = config.split
    which = np.where(u < train_share, 0, np.where(u < train_share + val_share, 1, 2))
    return {
        name: sorted(order[which == k].tolist()) for k, name in enumerate(("train", "val", "test"))
    }


def finalize(root: Path) -> Path:
    """Check that every shard is present and write ``manifest.json``.

    The manifest holds no timestamps, so equal datasets have byte-equal manifests.
    """
    root = Path(root)
    config = load_generation_config(root)
    shard_records = []
    missing = []
    families = np.empty(config.count, dtype=np.int64)
    for j in range(config.n_shards):
        arrays = load_complete_shard(root, config, j)
        if arrays is None:
            missing.append(j)
            continue
        families[arrays["indices"]] = arrays["families"]
        rng = config.shard_range(j)
        shard_records.append(
            {
                "file": shard_name(j),
                "first_index": rng.start,
                "count": len(rng),
                "sha256": sha256_file(root / shard_name(j)),
            }
        )
    if missing:
        raise DatasetError(
            f"{root} misses {len(missing)} of {config.n_shards} shards (first: "
            f"{shard_name(missing[0])}); generate the missing parts, then merge again"
        )
    split = split_indices(config, families)
    digest = hashlib.sha256("".join(s["sha256"] for s in shard_records).encode()).hexdigest()
    manifest = {
        "format": "rpnn-cemp",
        "format_version": fmt.FORMAT_VERSION,
        "generator": f"rpnn {__version__}",
        "params": config.params(),
        "params_hash": config.params_hash(),
        "shape": list(config.size),
        "families": list(config.families),
        "counts": {
            "total": config.count,
            "per_family": {f: int((families == k).sum()) for k, f in enumerate(config.families)},
            "per_split": {name: len(idx) for name, idx in split.items()},
        },
        "dataset_sha256": digest,
        "shards": shard_records,
        "split": split,
    }
    path = root / MANIFEST_FILE
    # indent=1, sort_keys=True: the manifest's bytes are part of the dataset's identity.
    atomic_write_json(path, manifest, indent=1, sort_keys=True)
    return path


def write_part_record(root: Path, config: GenerationConfig, part: tuple[int, int]) -> Path:
    """Record that part ``I/K`` of ``config`` is complete in ``root``."""
    i, k = part
    shard_ids = [j for j in range(config.n_shards) if j % k == i]
    record = {
        "part": [i, k],
        "params_hash": config.params_hash(),
        "shards": {shard_name(j): sha256_file(root / shard_name(j)) for j in shard_ids},
    }
    path = Path(root) / part_record_name(part)
    atomic_write_json(path, record)
    return path


def merge_parts(out: str | Path, parts: list[str | Path]) -> Path:
    """Merge part directories made by ``rpnn generate --shard I/K`` into ``out``.

    Parts may already live in ``out`` (all parts writing into one shared directory):
    then merging only writes the manifest. Shards are copied atomically, checked against
    the checksums their part recorded.

    Returns
    -------
    Path
        The written ``manifest.json``.
    """
    out = Path(out)
    sources = [Path(p) for p in parts] or [out]
    config = load_generation_config(sources[0])
    for src in sources[1:]:
        if load_generation_config(src) != config:
            raise DatasetError(
                f"{src} was generated with other parameters than {sources[0]}; only parts of "
                "one `rpnn generate` command (same options, different --shard) can be merged"
            )
    out.mkdir(parents=True, exist_ok=True)
    if (out / GENERATION_FILE).exists():
        if load_generation_config(out) != config:
            raise DatasetError(f"{out} holds a dataset with other parameters; pick a new --out")
    else:
        atomic_write_bytes(out / GENERATION_FILE, (sources[0] / GENERATION_FILE).read_bytes())
    for src in sources:
        if src.resolve() == out.resolve():
            continue
        for record_path in sorted((src / "parts").glob("part-*.json")):
            record = json.loads(record_path.read_text())
            for name, digest in record["shards"].items():
                _copy_checked(src / name, out / name, digest)
                stats = stats_name(name)
                if (src / stats).exists():
                    atomic_write_bytes(out / stats, (src / stats).read_bytes())
    return finalize(out)


def _copy_checked(src: Path, dst: Path, digest: str) -> None:
    if dst.exists() and sha256_file(dst) == digest:
        return
    data = src.read_bytes()
    if hashlib.sha256(data).hexdigest() != digest:
        raise DatasetError(f"{src} does not match the checksum its part recorded; regenerate it")
    atomic_write_bytes(dst, data)

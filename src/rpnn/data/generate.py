"""Deterministic, resumable, shardable generation of the CEMP dataset.

Sample ``i`` depends only on ``(seed, i)`` and the generation parameters: its family is
``families[i % len(families)]`` and its generator is seeded with
``SeedSequence([seed, i])``. Samples are grouped into shards of ``shard_size``
consecutive indices, so the bytes written do not depend on how many worker processes
made them, nor on which machines made which shards (``--shard I/K`` gives part ``I`` the
shards ``j`` with ``j % K == I``), nor on the executor: given one (:mod:`rpnn.executors`,
e.g. a Dask cluster), every shard is a task whose worker writes the shard file into the
dataset directory (a folder all workers share); a shard written twice (a retried task)
is written whole both times, with the same bytes.
"""

from __future__ import annotations

import json
import logging
import multiprocessing as mp
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from tqdm.auto import tqdm

from rpnn.data import shards as fmt
from rpnn.data.layout import (
    GENERATION_FILE,
    GenerationConfig,
    load_complete_shard,
    shard_name,
    stats_name,
)
from rpnn.data.merge import finalize, write_part_record
from rpnn.errors import ConfigError, DatasetError, InvalidMapError
from rpnn.fileio import atomic_write_bytes, atomic_write_json
from rpnn.maps.families import generate_map, sample_problem
from rpnn.oracle import region_mask, shortest_path

if TYPE_CHECKING:
    from rpnn.executors import Executor

log = logging.getLogger(__name__)

_MAP_ATTEMPTS = 20


def sample_seed(seed: int, index: int) -> int:
    """The per-sample seed stored with sample ``index``."""
    return int(np.random.SeedSequence([seed, index]).generate_state(1, np.uint64)[0])


def make_sample(index: int, config: GenerationConfig) -> dict:
    """Generate sample ``index``: map, problem, exact optimal path and region label.

    Returns
    -------
    dict
        ``seed, family, occupancy (H, W) bool, start_xy, goal_xy, cost, path_xy (N, 2),
        region (H, W) bool, oracle_time_s, total_time_s``; a car dataset's
        (:func:`rpnn.data.car.make_car_sample`) holds poses, the label path's waypoints
        ``(N, 3)``, ``radius`` and ``reverse``.
    """
    t0 = time.perf_counter()
    seed = sample_seed(config.seed, index)
    if config.car is not None:
        from rpnn.data.car import make_car_sample

        return make_car_sample(index, config, seed)
    family = config.families[index % len(config.families)]
    rng = np.random.default_rng(seed)
    for _ in range(_MAP_ATTEMPTS):
        grid = generate_map(family, config.size, rng)
        try:
            problem = sample_problem(grid, rng, min_distance_fraction=config.min_distance_fraction)
        except InvalidMapError:
            continue
        break
    else:
        raise DatasetError(
            f"family {family!r} gave no map with a valid problem in {_MAP_ATTEMPTS} attempts "
            f"(sample {index}, size {config.size}); lower min_distance_fraction"
        )
    result = shortest_path(problem)
    region = region_mask(grid.occupancy, result.path_xy, config.region_radius)
    return {
        "seed": seed,
        "family": family,
        "occupancy": grid.occupancy,
        "start_xy": problem.start,
        "goal_xy": problem.goal,
        "cost": result.cost,
        "path_xy": result.path_xy,
        "region": region,
        "oracle_time_s": result.time_s,
        "total_time_s": time.perf_counter() - t0,
    }


def _build_shard(config: GenerationConfig, shard_id: int) -> tuple[bytes, dict]:
    samples = [make_sample(i, config) for i in config.shard_range(shard_id)]
    family_index = {f: k for k, f in enumerate(config.families)}
    lengths = [len(s["path_xy"]) for s in samples]
    arrays = {
        "indices": np.array(list(config.shard_range(shard_id)), dtype=np.int64),
        "seeds": np.array([s["seed"] for s in samples], dtype=np.uint64),
        "families": np.array([family_index[s["family"]] for s in samples], dtype=np.int16),
        "maps": fmt.pack_masks(np.stack([s["occupancy"] for s in samples])),
        "regions": fmt.pack_masks(np.stack([s["region"] for s in samples])),
        "starts": np.stack([s["start_xy"] for s in samples]).astype(np.float64),
        "goals": np.stack([s["goal_xy"] for s in samples]).astype(np.float64),
        "costs": np.array([s["cost"] for s in samples], dtype=np.float64),
        "path_offsets": np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64),
        "paths": np.concatenate([s["path_xy"] for s in samples]).astype(np.float64),
        **(
            {
                "radii": np.array([s["radius"] for s in samples], dtype=np.float64),
                "reverse": np.array([s["reverse"] for s in samples], dtype=bool),
            }
            if config.car is not None
            else {}
        ),
        "meta": fmt.encode_meta(
            {
                "format_version": fmt.FORMAT_VERSION,
                "shard_id": shard_id,
                "params_hash": config.params_hash(),
                "count": len(samples),
            }
        ),
    }
    stats = {
        "shard_id": shard_id,
        "family": [s["family"] for s in samples],
        "oracle_time_s": [s["oracle_time_s"] for s in samples],
        "total_time_s": [s["total_time_s"] for s in samples],
    }
    return fmt.encode_shard(arrays), stats


def _write_shard(job: tuple[str, GenerationConfig, int]) -> int:
    out, config, shard_id = job
    data, stats = _build_shard(config, shard_id)
    root = Path(out)
    atomic_write_bytes(root / shard_name(shard_id), data)
    atomic_write_json(root / stats_name(shard_name(shard_id)), stats)
    return shard_id


def _claim_directory(root: Path, config: GenerationConfig) -> None:
    gen_file = root / GENERATION_FILE
    params = {"format_version": fmt.FORMAT_VERSION, "params": config.params()}
    if gen_file.exists():
        existing = json.loads(gen_file.read_text())
        if existing != params:
            raise DatasetError(
                f"{root} already holds a dataset made with other parameters "
                f"({existing.get('params')}); use another --out or delete that directory"
            )
    else:
        atomic_write_json(gen_file, params)


def generate_dataset(
    out: str | Path,
    config: GenerationConfig,
    *,
    workers: int = 1,
    part: tuple[int, int] = (0, 1),
    progress: bool = True,
    executor: Executor | None = None,
) -> Path:
    """Generate (or resume) a dataset, or one part of it.

    Parameters
    ----------
    out : path
        Dataset directory (created).
    config : GenerationConfig
    workers : int
        Worker processes; the output does not depend on it.
    part : (int, int)
        ``(I, K)``: make only shards ``j`` with ``j % K == I``. With ``K > 1`` the part is
        recorded in ``parts/`` and :func:`rpnn.data.merge.merge_parts` writes the manifest.
        File names are those of :mod:`rpnn.data.layout`.
    progress : bool
        Show a progress bar.
    executor : Executor, optional
        Run the shards as its tasks (:mod:`rpnn.executors`) instead of ``workers``
        local processes.

    Returns
    -------
    Path
        ``manifest.json`` when the dataset is complete, else the part record.
    """
    i, k = part
    if not 0 <= i < k:
        raise ConfigError(f"part must satisfy 0 <= I < K, got {i}/{k}")
    if workers < 1:
        raise ConfigError(f"workers must be at least 1, got {workers}")
    root = Path(out)
    root.mkdir(parents=True, exist_ok=True)
    _claim_directory(root, config)
    owned = [j for j in range(config.n_shards) if j % k == i]
    todo = [j for j in owned if load_complete_shard(root, config, j) is None]
    done_samples = sum(len(config.shard_range(j)) for j in owned if j not in todo)
    total = sum(len(config.shard_range(j)) for j in owned)
    if todo:
        log.info("generating %d of %d shards into %s", len(todo), len(owned), root)
    jobs = [(str(root), config, j) for j in todo]
    with tqdm(
        total=total, initial=done_samples, unit="map", disable=not progress, desc="generate"
    ) as bar:
        if executor is not None:
            for _, shard_id in executor.imap(_write_shard, [(job,) for job in jobs]):
                bar.update(len(config.shard_range(shard_id)))
        elif workers == 1 or len(jobs) <= 1:
            for job in jobs:
                bar.update(len(config.shard_range(_write_shard(job))))
        else:
            ctx = mp.get_context("spawn")
            with ctx.Pool(min(workers, len(jobs))) as pool:
                for shard_id in pool.imap_unordered(_write_shard, jobs):
                    bar.update(len(config.shard_range(shard_id)))
    if k == 1:
        return finalize(root)
    return write_part_record(root, config, part)

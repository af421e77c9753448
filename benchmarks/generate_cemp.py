"""Benchmark: wall time to generate the paper-size CEMP, and oracle time per family.

Run (the figure in BENCHMARKS.md comes from this):

    .venv/bin/python benchmarks/generate_cemp.py --count 16000 --workers 2

It generates into a temporary directory (or ``--out``), then reports the wall time,
maps per second, and the oracle / total time per map for each family, read back from
the generation stats. Results go to ``benchmarks/results/generate_cemp.json``.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from rpnn.data import CempDataset, GenerationConfig, generate_dataset
from rpnn.provenance import stamp


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=16000)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", help="keep the dataset here (default: a temp dir, deleted)")
    ap.add_argument("--json", default="benchmarks/results/generate_cemp.json")
    args = ap.parse_args()

    out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="cemp-bench-"))
    config = GenerationConfig(count=args.count, size=(args.size, args.size), seed=args.seed)
    # Warm the numba cache in this process first so the figure is generation, not compiling.
    generate_dataset(out / "warmup", GenerationConfig(count=2, size=(64, 64)), progress=False)
    t0 = time.perf_counter()
    generate_dataset(out / "cemp", config, workers=args.workers)
    wall = time.perf_counter() - t0
    ds = CempDataset(out / "cemp")
    stats = ds.stats()
    per_family = {}
    for fam in ds.families:
        sel = stats["family"] == fam
        per_family[fam] = {
            "count": int(sel.sum()),
            "oracle_ms_median": float(1e3 * np.median(stats["oracle_time_s"][sel])),
            "oracle_ms_p95": float(1e3 * np.percentile(stats["oracle_time_s"][sel], 95)),
            "oracle_ms_max": float(1e3 * stats["oracle_time_s"][sel].max()),
            "total_ms_median": float(1e3 * np.median(stats["total_time_s"][sel])),
        }
    size_mb = sum(f.stat().st_size for f in (out / "cemp").rglob("*.npz")) / 1e6
    record = {
        "provenance": stamp(),
        "count": args.count,
        "size": args.size,
        "workers": args.workers,
        "wall_s": wall,
        "maps_per_s": args.count / wall,
        "dataset_mb": size_mb,
        "per_family": per_family,
        "dataset_sha256": ds.manifest["dataset_sha256"],
    }
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps(record, indent=1) + "\n")
    print(
        f"{args.count} maps {args.size}x{args.size}, {args.workers} workers: "
        f"{wall:.1f} s wall ({args.count / wall:.1f} maps/s), {size_mb:.1f} MB on disk"
    )
    print("| family | maps | oracle ms (median) | p95 | max | total ms/map (median) |")
    print("|---|---:|---:|---:|---:|---:|")
    for fam, r in per_family.items():
        print(
            f"| {fam} | {r['count']} | {r['oracle_ms_median']:.2f} | {r['oracle_ms_p95']:.2f} "
            f"| {r['oracle_ms_max']:.1f} | {r['total_ms_median']:.2f} |"
        )
    if not args.out:
        shutil.rmtree(out)


if __name__ == "__main__":
    main()

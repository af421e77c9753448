"""``rpnn dataset info|show|export|merge``: inspect and assemble datasets."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from rpnn.commands import summary
from rpnn.errors import ConfigError


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("dataset", help=summary("dataset"))
    verbs = p.add_subparsers(dest="verb", metavar="VERB", parser_class=type(p))
    verbs.required = True

    info = verbs.add_parser("info", help="counts per family and split, summary statistics")
    info.add_argument("dir")
    info.add_argument("--json", action="store_true", help="print one JSON object")
    info.add_argument("--verify", action="store_true", help="check every shard's SHA-256")
    info.set_defaults(func=run_info)

    show = verbs.add_parser("show", help="render one sample (map, path, region) to a PNG")
    show.add_argument("dir")
    show.add_argument("--index", type=int, required=True)
    show.add_argument("--out", required=True, help="output PNG")
    show.set_defaults(func=run_show)

    export = verbs.add_parser("export", help="write one sample as plain files")
    export.add_argument("dir")
    export.add_argument("--index", type=int, required=True)
    export.add_argument("--out", required=True, help="output directory")
    export.set_defaults(func=run_export)

    merge = verbs.add_parser("merge", help="merge parts made with `rpnn generate --shard I/K`")
    merge.add_argument("--out", required=True, help="merged dataset directory")
    merge.add_argument("parts", nargs="*", help="part directories (default: --out itself)")
    merge.set_defaults(func=run_merge)


def _open(path: str, **kwargs):
    from rpnn.data.reader import CempDataset

    return CempDataset(path, **kwargs)


def _sample(ds, index: int):
    from rpnn.errors import DatasetError

    if not 0 <= index < len(ds):
        raise DatasetError(f"--index {index} is out of range; {ds.root} has {len(ds)} samples")
    return ds[index]


def info_record(ds) -> dict:
    """Summary of a dataset: counts, cost and timing statistics per family."""
    costs = {f: [] for f in ds.families}
    for i in range(len(ds)):
        s = ds[i]
        costs[s.family].append(s.cost / max(ds.shape))
    stats = ds.stats()
    per_family = {}
    for f in ds.families:
        t = stats["oracle_time_s"][stats["family"] == f]
        c = np.array(costs[f])
        per_family[f] = {
            "count": int(len(c)),
            "cost_over_side_median": float(np.median(c)) if len(c) else None,
            "oracle_ms_median": float(1e3 * np.median(t)) if len(t) else None,
            "oracle_ms_max": float(1e3 * t.max()) if len(t) else None,
        }
    m = ds.manifest
    return {
        "dir": str(ds.root),
        "format_version": m["format_version"],
        "shape": m["shape"],
        "count": len(ds),
        "seed": m["params"]["seed"],
        "region_radius": m["params"]["region_radius"],
        "per_split": m["counts"]["per_split"],
        "per_family": per_family,
        "dataset_sha256": m["dataset_sha256"],
    }


def run_info(args: argparse.Namespace) -> int:
    ds = _open(args.dir, verify=args.verify)
    rec = info_record(ds)
    if args.json:
        print(json.dumps(rec))
        return 0
    h, w = rec["shape"]
    splits = rec["per_split"]
    print(
        f"{rec['dir']}: {rec['count']} samples, {h}x{w}, seed {rec['seed']}, "
        f"format v{rec['format_version']}"
    )
    print(f"split: train {splits['train']}, val {splits['val']}, test {splits['test']}")
    print(f"region radius {rec['region_radius']:.2f} cells; sha256 {rec['dataset_sha256'][:16]}…")
    print(f"{'family':<14}{'count':>7}{'c*/side':>10}{'oracle ms (median)':>20}{'max':>9}")
    for f, r in rec["per_family"].items():
        cost = f"{r['cost_over_side_median']:.2f}" if r["count"] else "-"
        ms = f"{r['oracle_ms_median']:.2f}" if r["oracle_ms_median"] is not None else "-"
        mx = f"{r['oracle_ms_max']:.1f}" if r["oracle_ms_max"] is not None else "-"
        print(f"{f:<14}{r['count']:>7}{cost:>10}{ms:>20}{mx:>9}")
    if args.verify:
        print("checksums: all shards match the manifest")
    return 0


def run_show(args: argparse.Namespace) -> int:
    from rpnn.viz import save_problem_figure

    s = _sample(_open(args.dir), args.index)
    save_problem_figure(
        args.out,
        s.problem(),
        path_xy=s.route_xy(),
        region=s.region,
        title=f"#{s.index} {s.family} ({s.split})  {'label' if s.is_car else 'c*'} = {s.cost:.2f}",
    )
    print(f"wrote {args.out}")
    return 0


def run_export(args: argparse.Namespace) -> int:
    from rpnn.maps.io import save_map_png, save_mask_png

    s = _sample(_open(args.dir), args.index)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out {out} is a file; export writes a directory: give a new path")
    out.mkdir(parents=True, exist_ok=True)
    save_map_png(s.problem().map, out / "map.png")
    save_mask_png(s.region, out / "region.png")
    problem = {
        "index": s.index,
        "family": s.family,
        "split": s.split,
        "seed": s.seed,
        "shape": list(s.occupancy.shape),
        "start": s.start_xy.tolist(),
        "goal": s.goal_xy.tolist(),
        "cost": s.cost,
        "path": s.path_xy.tolist(),
        "units": "cells; (x, y) with x = column, y = row, origin top-left",
    }
    if s.is_car:  # poses (x, y, theta), the label path's waypoints and the robot
        problem.update(
            start=s.start_pose.tolist(), goal=s.goal_pose.tolist(), path=s.path_poses.tolist(),
            robot={"turning_radius": s.turning_radius, "reverse": s.reverse,
                   "footprint": s.footprint},
            units="cells; poses (x, y, theta), theta in radians counter-clockwise in (x, y)",
        )  # fmt: skip
    (out / "problem.json").write_text(json.dumps(problem, indent=1) + "\n")
    print(f"wrote {out}/map.png, region.png, problem.json")
    return 0


def run_merge(args: argparse.Namespace) -> int:
    from rpnn.data.merge import merge_parts

    path = merge_parts(args.out, args.parts)
    print(f"dataset complete: {path}")
    return 0

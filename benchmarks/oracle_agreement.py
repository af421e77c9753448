"""Agreement of the exact oracle with an independent any-angle lattice search.

Draws random maps (every family of :mod:`rpnn.maps.families` in turn, or random blocks
when that module is missing), solves each problem with :func:`rpnn.oracle.shortest_path`
and with ``tests/reference/lattice.py`` (a valid path, so an upper bound of the exact
optimum, found without rpnn's collision code), and reports the relative difference
``(lattice - oracle) / oracle``: its minimum must be ``>= -1e-9`` (the oracle is never
longer than a valid path), its median shows how tight the check is. Both paths are also
checked for validity (the oracle's with the exact rational rule of
``tests/reference/visgraph_slow.py``, the lattice's with the kernel and the exact rule).

Usage::

    .venv/bin/python benchmarks/oracle_agreement.py --count 200 --size 128 --seed 0 --k 2

Prints a Markdown table and writes the JSON (config, summary, per-family stats, one
record per problem) to ``--out``. Exit status 1 if the oracle was ever longer than the
lattice path or any path was invalid.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from reference import lattice, visgraph_slow  # noqa: E402
from rpnn.geometry import path_is_free  # noqa: E402
from rpnn.maps import GridMap, PlanningProblem  # noqa: E402
from rpnn.oracle import shortest_path  # noqa: E402
from rpnn.provenance import stamp  # noqa: E402

try:
    from rpnn.maps.families import CEMP_FAMILIES as FAMILIES
    from rpnn.maps.families import generate_map, sample_problem
except ImportError:  # pragma: no cover - families not written yet
    FAMILIES = None

NEG_TOL = -1e-9


def random_blocks_problem(size: int, rng: np.random.Generator) -> tuple[str, PlanningProblem]:
    """Fallback generator: random rectangles, start/goal in the largest component."""
    while True:
        occ = np.zeros((size, size), dtype=bool)
        for _ in range(int(rng.integers(size // 8, size // 3))):
            r, c = (int(v) for v in rng.integers(0, size, 2))
            hh, ww = (int(v) for v in rng.integers(1, max(3, size // 8), 2))
            occ[r : r + hh, c : c + ww] = True
        grid_map = GridMap(occ)
        labels = grid_map.components()
        if labels.max() == 0:
            continue
        biggest = np.argmax(np.bincount(labels.ravel())[1:]) + 1
        cells = np.argwhere(labels == biggest)
        if len(cells) < 2:
            continue
        a, b = cells[rng.choice(len(cells), 2, replace=False)]
        return "random_blocks", PlanningProblem(
            grid_map, (a[1] + 0.5, a[0] + 0.5), (b[1] + 0.5, b[0] + 0.5)
        )


def draw_problem(i: int, size: int, rng: np.random.Generator) -> tuple[str, PlanningProblem]:
    if FAMILIES is None:
        return random_blocks_problem(size, rng)
    names = sorted(FAMILIES)
    name = names[i % len(names)]
    grid_map = generate_map(name, (size, size), rng)
    return name, sample_problem(grid_map, rng)


def warm_up(k: int, radius: int) -> None:
    """Compile both methods outside the timings."""
    occ = np.zeros((4, 4), dtype=bool)
    occ[1, 1:3] = True
    problem = PlanningProblem(GridMap(occ), (0.5, 0.5), (3.5, 3.5))
    shortest_path(problem)
    lattice.solve(problem, k=k, radius=radius)


def run_one(i: int, family: str, problem: PlanningProblem, k: int, radius: int) -> dict:
    occ = problem.map.occupancy
    t0 = time.perf_counter()
    res = shortest_path(problem)
    t_oracle = time.perf_counter() - t0
    t0 = time.perf_counter()
    lat_cost, lat_path = lattice.solve(problem, k=k, radius=radius)
    t_lattice = time.perf_counter() - t0
    rule = visgraph_slow.ExactRule(occ)
    return {
        "index": i,
        "family": family,
        "start_xy": list(problem.start_xy),
        "goal_xy": list(problem.goal_xy),
        "oracle_cost": float(res.cost),
        "lattice_cost": float(lat_cost),
        "rel_diff": float((lat_cost - res.cost) / res.cost),
        "oracle_time_s": t_oracle,
        "lattice_time_s": t_lattice,
        "oracle_expanded": int(res.expanded),
        "oracle_vertices": int(len(res.path_xy)),
        "lattice_vertices": 0 if lat_path is None else int(len(lat_path)),
        "oracle_path_valid_exact": bool(rule.path_is_free(res.path_xy)),
        "lattice_path_valid": bool(
            lat_path is not None and path_is_free(occ, lat_path) and rule.path_is_free(lat_path)
        ),
    }


def stats(records: list[dict]) -> dict:
    rel = np.array([r["rel_diff"] for r in records])
    return {
        "count": len(records),
        "rel_diff_min": float(rel.min()),
        "rel_diff_median": float(np.median(rel)),
        "rel_diff_max": float(rel.max()),
        "rel_diff_mean": float(rel.mean()),
        "oracle_time_mean_s": float(np.mean([r["oracle_time_s"] for r in records])),
        "lattice_time_mean_s": float(np.mean([r["lattice_time_s"] for r in records])),
        "oracle_invalid": int(sum(not r["oracle_path_valid_exact"] for r in records)),
        "lattice_invalid": int(sum(not r["lattice_path_valid"] for r in records)),
    }


def markdown(summary: dict, per_family: dict[str, dict]) -> str:
    head = (
        "| family | n | min rel | median rel | max rel | oracle ms | lattice ms | invalid |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|"
    )
    rows = [head]
    for name, s in [*per_family.items(), ("**all**", summary)]:
        rows.append(
            f"| {name} | {s['count']} | {s['rel_diff_min']:+.2e} | {s['rel_diff_median']:.3%} "
            f"| {s['rel_diff_max']:.3%} | {1e3 * s['oracle_time_mean_s']:.2f} "
            f"| {1e3 * s['lattice_time_mean_s']:.2f} "
            f"| {s['oracle_invalid'] + s['lattice_invalid']} |"
        )
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--count", type=int, default=200, help="number of problems")
    p.add_argument("--size", type=int, default=128, help="map side in cells")
    p.add_argument("--seed", type=int, default=0, help="root seed (SeedSequence)")
    p.add_argument("--k", type=int, default=2, help="lattice sub-cells per cell side")
    p.add_argument("--radius", type=int, default=4, help="lattice neighbourhood radius")
    p.add_argument(
        "--out",
        type=Path,
        default=ROOT / "benchmarks" / "results" / "oracle_agreement.json",
        help="JSON output path",
    )
    args = p.parse_args(argv)
    if args.count < 1 or args.size < 2 or args.k < 1 or args.radius < 1:
        p.error("--count, --k and --radius must be >= 1 and --size >= 2")

    warm_up(args.k, args.radius)
    seeds = np.random.SeedSequence(args.seed).spawn(args.count)
    records = []
    for i in tqdm(range(args.count), desc="oracle vs lattice", unit="map"):
        rng = np.random.default_rng(seeds[i])
        family, problem = draw_problem(i, args.size, rng)
        records.append(run_one(i, family, problem, args.k, args.radius))

    summary = stats(records)
    summary["oracle_never_longer"] = bool(summary["rel_diff_min"] >= NEG_TOL)
    per_family = {
        name: stats([r for r in records if r["family"] == name])
        for name in sorted({r["family"] for r in records})
    }
    table = markdown(summary, per_family)
    print(
        f"oracle vs lattice (k={args.k}, radius={args.radius}), {args.count} maps of "
        f"{args.size}x{args.size}, seed {args.seed}; rel = (lattice - oracle) / oracle\n"
    )
    print(table)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    payload = {
        "config": {
            "count": args.count,
            "size": args.size,
            "seed": args.seed,
            "k": args.k,
            "radius": args.radius,
            "map_source": "rpnn.maps.families" if FAMILIES is not None else "random_blocks",
        },
        "provenance": stamp(),
        "summary": summary,
        "per_family": per_family,
        "records": records,
    }
    args.out.write_text(json.dumps(payload, indent=1, allow_nan=True) + "\n")
    print(f"\nwrote {args.out}")
    bad = (
        not summary["oracle_never_longer"]
        or summary["oracle_invalid"]
        or summary["lattice_invalid"]
        or not all(math.isfinite(r["lattice_cost"]) for r in records)
    )
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

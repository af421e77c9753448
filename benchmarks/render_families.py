"""Render one example per map family and time the generators.

Writes ``docs/images/family-<name>.png`` (one problem per family: map, start, goal and,
when :mod:`rpnn.oracle` is available, the exact optimal path and its promising region),
``docs/images/families.png`` (the CEMP families in one grid) and
``docs/images/families-general.png`` (the general families), then prints the mean
generation time per family (map + connectivity fix-up, and map + problem sampling).

For each family the example is the problem, among a few sampled ones, whose optimal
path bends the most (largest cost / straight-line distance), so that the pictures show
the narrow passages the optimal path has to use.

Usage::

    .venv/bin/python benchmarks/render_families.py [--size 256] [--seed 0] [--out docs/images]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from rpnn.maps.families import (
    CEMP_FAMILIES,
    FAMILIES,
    FAMILY_MIXES,
    GENERAL_FAMILIES,
    generate_map,
    sample_problem,
)
from rpnn.viz import render_problem, save_problem_figure

try:
    from rpnn.oracle import default_region_radius, region_mask, shortest_path
except ImportError:  # the oracle is optional for this script
    shortest_path = None


GRIDS = {"cemp": "families.png", "general": "families-general.png"}
"""Gallery grid file per family mix."""


def _seed_index(family: str) -> int:
    """A family's seed index: CEMP families keep the one they had before the general ones."""
    if family in CEMP_FAMILIES:
        return sorted(CEMP_FAMILIES).index(family)
    return len(CEMP_FAMILIES) + sorted(GENERAL_FAMILIES).index(family)


def example(family: str, shape: tuple[int, int], seed: int, candidates: int) -> dict:
    """Map, problem and (if available) optimal path and region for one family."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, _seed_index(family)]))
    grid = generate_map(family, shape, rng)
    best = None
    for _ in range(candidates if shortest_path is not None else 1):
        problem = sample_problem(grid, rng)
        item = {"problem": problem, "path_xy": None, "region": None, "ratio": 0.0}
        if shortest_path is not None:
            result = shortest_path(problem)
            straight = float(np.hypot(*(problem.goal - problem.start)))
            item["path_xy"] = result.path_xy
            item["ratio"] = result.cost / straight
            item["cost"] = result.cost
        if best is None or item["ratio"] > best["ratio"]:
            best = item
    if best["path_xy"] is not None:
        occ = grid.occupancy
        best["region"] = region_mask(occ, best["path_xy"], default_region_radius(shape))
    return best


def timings(shape: tuple[int, int], n: int, seed: int) -> dict[str, tuple[float, float]]:
    """Mean milliseconds per map: (generation, generation + problem sampling)."""
    out = {}
    for name, build in FAMILIES.items():
        rng = np.random.default_rng(seed)
        build(shape, rng)  # warm-up
        t0 = time.perf_counter()
        for _ in range(n):
            build(shape, rng)
        t1 = time.perf_counter()
        for _ in range(n):
            sample_problem(generate_map(name, shape, rng), rng)
        t2 = time.perf_counter()
        out[name] = (1e3 * (t1 - t0) / n, 1e3 * (t2 - t1) / n)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("docs/images"))
    parser.add_argument("--candidates", type=int, default=6, help="problems tried per family")
    parser.add_argument("--time-maps", type=int, default=300, help="maps per family timed")
    parser.add_argument(
        "--mix", choices=sorted(GRIDS), action="append", help="gallery to draw (default both)"
    )
    args = parser.parse_args(argv)
    shape = (args.size, args.size)
    args.out.mkdir(parents=True, exist_ok=True)
    for mix in args.mix or list(GRIDS):
        _gallery(FAMILY_MIXES[mix], args.out, GRIDS[mix], shape, args.seed, args.candidates)
    if shortest_path is None:
        print("rpnn.oracle not available: pictures show no optimal path or region")

    print(f"\nmean time per {shape[0]}x{shape[1]} map over {args.time_maps} maps:")
    print(f"{'family':12s} {'generate (ms)':>14s} {'+ sample (ms)':>14s}")
    for name, (gen, both) in timings(shape, args.time_maps, args.seed).items():
        print(f"{name:12s} {gen:14.2f} {both:14.2f}")
    return 0


def _gallery(names, out: Path, grid_name: str, shape, seed: int, candidates: int) -> None:
    """One image per family of ``names`` into ``out`` and all of them in ``out / grid_name``."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    ncols = 4
    nrows = -(-len(names) // ncols)
    grid_fig = Figure(figsize=(2.4 * ncols, 2.75 * nrows), dpi=100)
    FigureCanvasAgg(grid_fig)
    axes = grid_fig.subplots(nrows, ncols, squeeze=False).ravel()
    for ax, name in zip(axes, names, strict=False):
        ex = example(name, shape, seed, candidates)
        kwargs = {"path_xy": ex["path_xy"], "region": ex["region"]}
        title = name if "cost" not in ex else f"{name}  c*={ex['cost']:.0f}"
        save_problem_figure(out / f"family-{name}.png", ex["problem"], title=title, **kwargs)
        render_problem(ax, ex["problem"], marker_size=5.0, **kwargs)
        ax.set_title(name, fontsize=10)
        print(f"wrote {out / f'family-{name}.png'}  cost/straight {ex['ratio']:.3f}")
    for ax in axes[len(names) :]:
        ax.axis("off")
    grid_fig.tight_layout(pad=0.4)
    grid_fig.savefig(out / grid_name, dpi=100)
    print(f"wrote {out / grid_name}")


if __name__ == "__main__":
    raise SystemExit(main())

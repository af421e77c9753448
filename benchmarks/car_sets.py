"""SE(2) problem sets with reference costs: make one, resume it, print its statistics.

``make`` draws car problems from the ``car`` mix of map families and computes each one's
reference cost ``c_ref``, the best of long runs of OMPL's BIT* and ``car-rrt-star``
(:mod:`rpnn.evaluation.car_sets` holds the generator, the file format and the reader);
every ``c_ref`` path is re-validated with the plain reference checker
(``tests/reference/footprint_slow.py``). It appends each candidate to ``DIR/c-ref.jsonl``
as it finishes, so the same command resumes an interrupted set (``--count`` may grow).
``stats`` prints the statistics of one or more sets (kept, discarded by reason, per
family, which source gave ``c_ref``, CPU time).

    python benchmarks/car_sets.py make --out benchmarks/problems/car-dubins-128 \
        --steering dubins --count 100
    python benchmarks/car_sets.py make --out benchmarks/problems/car-rs-128 \
        --steering reeds-shepp --count 100
    python benchmarks/car_sets.py stats benchmarks/problems/car-*-128
    rpnn bench --maps benchmarks/problems/car-dubins-128 \
        --planners car-rrt-star,ompl-car-rrt-star --epsilon 0.05 --budget-time 2

A set's settings (side, steering, robot, sources, seed) are in its ``set.json``; a
resumed set must be given the same ones.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from reference.footprint_slow import path_is_free_slow  # noqa: E402
from rpnn.evaluation.car_sets import (  # noqa: E402
    LOG_FILE,
    SET_FILE,
    CarSetConfig,
    RefSource,
    make_car_set,
    set_statistics,
)
from rpnn.evaluation.records import read_records  # noqa: E402


def _sources(args) -> tuple[RefSource, ...]:
    out = []
    if args.bit_star_s > 0:
        out.append(RefSource("ompl-car-bit-star", 10_000_000, args.bit_star_s))
    if args.rrt_samples > 0:
        out.append(RefSource("car-rrt-star", args.rrt_samples))
    return tuple(out)


def _make(args) -> int:
    config = CarSetConfig(
        side=args.side,
        steering=args.steering,
        families=tuple(args.families.split(",")) if args.families else CarSetConfig.families,
        turning_radius=args.turning_radius,
        footprint=args.footprint,
        clearance=args.clearance,
        min_separation=args.min_separation,
        seed=args.seed,
        sources=_sources(args),
    )
    stats = make_car_set(
        args.out,
        config,
        args.count,
        max_candidates=args.max_candidates,
        path_is_free=None if args.fast_check else path_is_free_slow,
        progress=not args.no_progress,
    )
    _print(Path(args.out), stats)
    return 0


def _print(folder: Path, stats: dict) -> None:
    print(f"## {folder}")
    manifest = folder / SET_FILE
    if manifest.is_file():
        m = json.loads(manifest.read_text())
        r = m["robot"]
        print(
            f"robot: {r['steering']}, turning radius {r['turning_radius']:g}, footprint "
            f"{r['footprint']}; side {m['settings']['side']}; OMPL {m['ompl_version']}"
        )
    print(
        f"candidates {stats['candidates']}, kept {stats['kept']}, discarded "
        f"{stats['discarded']}: {stats['discarded_by_reason']}"
    )
    for fam, f in stats["by_family"].items():
        print(f"  {fam:10s} candidates {f['candidates']:3d} kept {f['kept']:3d} {f['discarded']}")
    print(f"c_ref sources: {stats['c_ref_sources']}")
    cpu = stats["cpu"]
    print(
        f"CPU: {cpu['total_s']:.0f} s (planning {cpu['planning_s']:.0f} s, reference checks "
        f"{cpu['checks_s']:.0f} s, drawing {cpu['candidates_s']:.0f} s)"
    )


def _stats(args) -> int:
    for d in args.sets:
        folder = Path(d)
        _print(folder, set_statistics(read_records(folder / LOG_FILE)))
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    mk = sub.add_parser("make", help="make or resume a set")
    mk.add_argument("--out", required=True, help="the set's folder")
    mk.add_argument("--steering", choices=("dubins", "reeds-shepp"), default="dubins")
    mk.add_argument("--count", type=int, default=100, help="problems to keep (100)")
    mk.add_argument("--max-candidates", type=int, help="stop after this many (4 x count)")
    mk.add_argument("--side", type=int, default=128, help="map side (128; 256 also)")
    mk.add_argument("--families", help="comma-separated families (the car mix)")
    mk.add_argument("--turning-radius", type=float, help="cells (3.5 x side/128)")
    mk.add_argument("--footprint", help="L,W[,OFF] or disc:R (2.5,1.25,0.75 x side/128)")
    mk.add_argument("--clearance", type=float, help="free margin at a pose (0.5 x side/128)")
    mk.add_argument("--min-separation", type=float, default=0.3, help="share of the side (0.3)")
    mk.add_argument("--seed", type=int, default=0)
    mk.add_argument("--bit-star-s", type=float, default=5.0, help="BIT* seconds (5; 0: none)")
    mk.add_argument("--rrt-samples", type=int, default=25_000, help="car-rrt-star samples (25000)")
    mk.add_argument(
        "--fast-check", action="store_true", help="check paths with the compiled checker only"
    )
    mk.add_argument("--no-progress", action="store_true")
    mk.set_defaults(func=_make)
    st = sub.add_parser("stats", help="print the statistics of sets")
    st.add_argument("sets", nargs="+")
    st.set_defaults(func=_stats)
    args = ap.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())

"""``rpnn predict``: the promising region of one problem, as a mask PNG."""

from __future__ import annotations

import argparse
import json

from rpnn.commands import summary
from rpnn.commands._args import add_inference_args, inference_kwargs, point


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("predict", help=summary("predict"))
    p.add_argument("--map", required=True, help="map file: .png (RGB or black/white), .map, .npy")
    p.add_argument("--start", type=point, help="start X,Y in cell units")
    p.add_argument("--goal", type=point, help="goal X,Y in cell units")
    p.add_argument("--scen", help="Moving AI .scen file (with --index)")
    p.add_argument("--index", type=int, help="scenario index in --scen")
    from rpnn.weights import BUNDLED, DEFAULT_BUNDLE

    weights = p.add_mutually_exclusive_group()
    weights.add_argument(
        "--checkpoint", help=".safetensors file or run directory (default: bundled --model)"
    )
    weights.add_argument(
        "--model",
        choices=list(BUNDLED),
        help=f"bundled model to use without --checkpoint: {', '.join(BUNDLED)} "
        f"(default {DEFAULT_BUNDLE['rpnn']}; rpnn, unet, need, mpt: trained on CEMP only)",
    )
    p.add_argument("--out", required=True, help="region mask PNG (white = region)")
    p.add_argument("--overlay", help="also write a picture of the map with the region")
    p.add_argument("--threshold", type=float, default=0.5)
    add_inference_args(p)
    p.add_argument(
        "--json", action="store_true",
        help="print timings, region size, backend and precision as JSON",
    )  # fmt: skip
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import time

    from rpnn.inference import RegionPredictor, resolve_checkpoint
    from rpnn.maps.io import load_problem, save_mask_png

    problem = load_problem(
        args.map, start_xy=args.start, goal_xy=args.goal, scen_path=args.scen,
        scen_index=args.index,
    )  # fmt: skip
    checkpoint = resolve_checkpoint(args.checkpoint or args.model)
    predictor = RegionPredictor.load(checkpoint, **inference_kwargs(args))
    predictor.prepare(problem.map.shape)  # compiling for the shape is load time
    t0 = time.perf_counter()
    mask = predictor.predict(problem, args.threshold)
    inference = time.perf_counter() - t0
    save_mask_png(mask, args.out)
    if args.overlay:
        from rpnn.viz import save_problem_figure

        save_problem_figure(args.overlay, problem, region=mask, title="predicted region")
    record = {
        "out": str(args.out),
        "checkpoint": str(checkpoint),
        "region_cells": int(mask.sum()),
        "load_time_s": predictor.load_time_s,
        "inference_time_s": inference,
        **predictor.runtime(),
    }
    if args.json:
        print(json.dumps(record))
    else:
        print(
            f"wrote {args.out}: {record['region_cells']} region cells; inference "
            f"({predictor.backend}, {predictor.precision}, {predictor.threads} threads) "
            f"{1e3 * inference:.1f} ms (load {1e3 * predictor.load_time_s:.0f} ms)"
        )
    return 0

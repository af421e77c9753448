"""Inference latency on CPU: per backend and precision (the full predict path), or per
model, width and resolution (torch, network only).

Backends (what ``rpnn plan`` pays per prediction), bundled RPNN, CEMP test maps:

    flock /work/notes/bench.lock .venv/bin/python benchmarks/bench_inference.py \\
        --backends torch:f32,onnxruntime:f32,openvino:f32,openvino:bf16,auto \\
        --data /work/data/cemp --maps 100 --rounds 5 --threads 2

int8 (``openvino:int8``) is the bundle's shipped int8 model (``benchmarks/quantize_int8.py``;
the default bundle ``rpnn-general`` and ``rpnn`` have one). The path without bf16 on a CPU
that has it is emulated by capping oneDNN's instruction set before OpenVINO loads, and
labelled so (``--label``; each row records the kernels OpenVINO compiled, so the cap can
be checked: ``brgconv_avx2_*`` instead of ``brgconv_avx512_*``; OpenVINO's own
element-wise kernels ignore the cap):

    ONEDNN_MAX_CPU_ISA=AVX2 .venv/bin/python benchmarks/bench_inference.py \
        --backends openvino:f32,openvino:int8 --model rpnn-general --label "emulated AVX2" \
        --data /work/data/cemp --out-backends benchmarks/results/bench_inference_avx2.json

Every round gives each run in turn (the order rotates round by round, so load changes on
a shared machine hit all runs alike) one block of ``RegionPredictor.predict`` calls over
the maps: encoding, network, sigmoid, upsampling to the map, threshold. Blocks, not
alternating calls, because one runtime's threads and caches slow the next runtime's
first call; each run's input shape is compiled before timing (that is load time). Also
timed: the network alone on each encoded input, and the backend-independent glue
(encoding; sigmoid + upsampling). Results:
``benchmarks/results/bench_inference_backends.json``.

Models (torch only, network only, random input):

    .venv/bin/python benchmarks/bench_inference.py --widths 16,64 --resolutions 128,256

Batch 1, ``torch.inference_mode``, after warm-up; median of ``--repeats`` forward passes
with all of this machine's threads. Results: ``benchmarks/results/bench_inference.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np
import torch

from rpnn.models import MODELS, ModelConfig, build_model
from rpnn.models.registry import count_parameters
from rpnn.provenance import stamp


def _stats(times: list[float]) -> dict:
    ms = 1e3 * np.asarray(times)
    return {"median_ms": float(np.median(ms)), "p95_ms": float(np.percentile(ms, 95)),
            "n": len(ms)}  # fmt: skip


def _kernels(pred) -> dict:
    """Kernel name -> node count of an OpenVINO run's compiled model (empty for others)."""
    if pred.backend != "openvino":
        return {}
    counts: dict[str, int] = {}
    for request in pred.runner._ready.values():
        for op in request.get_compiled_model().get_runtime_model().get_ops():
            kind = op.get_rt_info()["primitiveType"].astype(str)
            if not kind.startswith("unknown"):
                counts[kind] = counts.get(kind, 0) + 1
    return dict(sorted(counts.items(), key=lambda kv: -kv[1]))


def bench_backends(args) -> None:
    import onnxruntime
    import openvino

    from rpnn.data.reader import CempDataset
    from rpnn.inference import RegionPredictor
    from rpnn.inference.predictor import _to_map
    from rpnn.maps.encoding import encode_input, net_input_shape
    from rpnn.weights import bundled_checkpoint

    ds = CempDataset(args.data)
    problems = [ds[int(i)].problem() for i in ds.split_indices("test")[: args.maps]]
    shape = problems[0].map.shape
    runs = {}
    for spec in args.backends.split(","):
        backend, _, precision = spec.partition(":")
        pred = RegionPredictor.load(
            bundled_checkpoint(args.model), backend=backend, precision=precision or "auto",
            threads=args.threads,
        )  # fmt: skip
        pred.prepare(shape)
        runs[spec] = pred
    net_shape = net_input_shape(shape, next(iter(runs.values())).resolution)
    x = np.stack([encode_input(p.map.occupancy, p.start, p.goal, net_shape) for p in problems])
    logits = next(iter(runs.values())).runner.run(x[:1])
    full = {k: [] for k in runs}
    net = {k: [] for k in runs}
    glue = {"encode": [], "sigmoid+upsample": []}
    order = list(runs)
    for r in range(args.rounds):
        for k in order[r % len(order) :] + order[: r % len(order)]:  # rotate the order
            pred = runs[k]
            for p in problems:
                t0 = time.perf_counter()
                pred.predict(p)
                full[k].append(time.perf_counter() - t0)
            for i in range(len(problems)):
                t0 = time.perf_counter()
                pred.runner.run(x[i : i + 1])
                net[k].append(time.perf_counter() - t0)
        for p in problems:
            t0 = time.perf_counter()
            encode_input(p.map.occupancy, p.start, p.goal, net_shape)
            glue["encode"].append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            _to_map(logits, shape)
            glue["sigmoid+upsample"].append(time.perf_counter() - t0)
    rows = []
    for k, pred in runs.items():
        rows.append({"run": k, **pred.runtime(), "load_time_s": pred.load_time_s,
                     "full": _stats(full[k]), "network": _stats(net[k]),
                     "kernels": _kernels(pred)})  # fmt: skip
    meta = {"torch": torch.__version__, "onnxruntime": onnxruntime.__version__,
            "openvino": openvino.__version__, "model": args.model, "maps": len(problems),
            "map_shape": list(shape), "net_shape": list(net_shape), "rounds": args.rounds,
            "glue": {k: _stats(v) for k, v in glue.items()}, "label": args.label,
            "ONEDNN_MAX_CPU_ISA": os.environ.get("ONEDNN_MAX_CPU_ISA")}  # fmt: skip
    # One checkpoint, several runs: each row carries its backend, precision and threads.
    out = {"provenance": stamp(checkpoint=bundled_checkpoint(args.model)), "meta": meta,
           "rows": rows}  # fmt: skip
    Path(args.out_backends).write_text(json.dumps(out, indent=1) + "\n")
    label = f"{args.label}: " if args.label else ""
    print(f"{label}{args.model}, {shape[0]}x{shape[1]} maps at {net_shape[0]}x{net_shape[1]} px, "
          f"{len(problems)} maps x {args.rounds} rounds, {args.threads} threads")  # fmt: skip
    print("| run | backend | precision | full path median (ms) | p95 (ms) | network median (ms) "
          "| network p95 (ms) |")  # fmt: skip
    print("|---|---|---|---:|---:|---:|---:|")
    for r in rows:
        f, n = r["full"], r["network"]
        print(f"| {r['run']} | {r['backend']} | {r['precision']} | {f['median_ms']:.2f} | "
              f"{f['p95_ms']:.2f} | {n['median_ms']:.2f} | {n['p95_ms']:.2f} |")  # fmt: skip
    for k, v in meta["glue"].items():
        print(f"glue {k}: median {v['median_ms']:.3f} ms, p95 {v['p95_ms']:.3f} ms")
    for r in rows:
        if r["kernels"]:
            top = ", ".join(f"{k} {n}" for k, n in list(r["kernels"].items())[:4])
            print(f"kernels {r['run']}: {top}")


def bench_models(args) -> None:
    torch.manual_seed(0)
    rows = []
    for name in args.models.split(","):
        for width in (int(w) for w in args.widths.split(",")):
            model = build_model(ModelConfig(name=name, width=width)).eval()
            for res in (int(r) for r in args.resolutions.split(",")):
                x = torch.rand(1, 3, res, res)
                with torch.inference_mode():
                    for _ in range(2):
                        model(x)
                    times = []
                    for _ in range(args.repeats):
                        t0 = time.perf_counter()
                        model(x)
                        times.append(time.perf_counter() - t0)
                rows.append(
                    {
                        "model": name,
                        "width": width,
                        "resolution": res,
                        "params": count_parameters(model),
                        "median_ms": 1e3 * float(np.median(times)),
                    }
                )
                print(rows[-1])
    # Random weights (no checkpoint), torch eager float32 with all of torch's threads.
    prov = {**stamp(), "backend": "torch", "precision": "f32", "threads": torch.get_num_threads()}
    meta = {"torch": torch.__version__}
    out = {"provenance": prov, "meta": meta, "rows": rows}
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print("| model | width | params | 128 px ms | 256 px ms |")
    print("|---|---:|---:|---:|---:|")
    for name in args.models.split(","):
        for width in (int(w) for w in args.widths.split(",")):
            sel = [r for r in rows if r["model"] == name and r["width"] == width]
            cells = " | ".join(f"{r['median_ms']:.1f}" for r in sel)
            print(f"| {name} | {width} | {sel[0]['params']:,} | {cells} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--backends", help="runs BACKEND[:PRECISION],...: the backend table")
    ap.add_argument("--data", default="data/cemp", help="CEMP dataset (its test maps)")
    ap.add_argument("--model", default="rpnn", help="bundled model of the backend table")
    ap.add_argument("--maps", type=int, default=100)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out-backends", default="benchmarks/results/bench_inference_backends.json")
    ap.add_argument("--label", default="", help='e.g. "emulated AVX2" (stored with the rows)')
    ap.add_argument("--models", default=",".join(MODELS))
    ap.add_argument("--widths", default="16,64")
    ap.add_argument("--resolutions", default="128,256")
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--out", default="benchmarks/results/bench_inference.json")
    args = ap.parse_args()
    if args.backends:
        bench_backends(args)
    else:
        bench_models(args)


if __name__ == "__main__":
    main()

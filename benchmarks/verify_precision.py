"""Accuracy of every backend and precision against torch float32, per bundled model.

    rpnn generate --out /work/data/cemp --count 16000 --workers 2      # seed 0: the
    rpnn generate --out /work/data/general --families all --count 20800 --seed 1 --workers 2
    .venv/bin/python benchmarks/verify_precision.py --data /work/data/cemp \
        --data /work/data/general --write-provenance

On the test split of each bundle's own dataset (``--data`` may repeat; a bundle takes the
one whose manifest SHA-256 its provenance records: CEMP, or the all-families set of
``rpnn-general``), every run of
``--runs`` predicts each map; the mask agreement with torch float32 and the test Dice are
compared with the accuracy rule of :mod:`rpnn.inference.precision` (>= 99.5 % of pixels,
Dice within 0.2 points). ``--write-provenance`` records each run under the model's
``precision`` entry in ``src/rpnn/weights/provenance.json`` (``verified`` = the rule
held), which is what ``precision="auto"`` reads; records of runs not made this time are
kept. An ``openvino:int8`` run measures the bundle's shipped int8 model
(``benchmarks/quantize_int8.py``) and its record names that model's ``int8_sha256``, so
a re-quantized model needs verifying again. Prints a markdown table for BENCHMARKS.md.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from _bundles import own_dataset
from rpnn.evaluation.regions import compare_backends
from rpnn.fileio import atomic_write_json
from rpnn.inference.precision import MAX_DICE_DELTA_POINTS, MIN_MASK_AGREEMENT, record_key
from rpnn.provenance import stamp
from rpnn.weights import BUNDLED, bundled_checkpoint, provenance

PROVENANCE = Path(__file__).resolve().parents[1] / "src" / "rpnn" / "weights" / "provenance.json"


def _versions() -> dict:
    import onnxruntime
    import openvino
    import torch

    return {"torch": torch.__version__, "onnxruntime": onnxruntime.__version__,
            "openvino": openvino.__version__}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--data",
        action="append",
        required=True,
        help="a dataset (repeat: each model takes the one it was trained on)",
    )
    ap.add_argument("--models", default=",".join(BUNDLED))
    ap.add_argument("--runs", default="onnxruntime:f32,openvino:f32,openvino:bf16")
    ap.add_argument("--split", default="test")
    ap.add_argument("--limit", type=int)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--write-provenance", action="store_true")
    args = ap.parse_args()
    runs = [tuple(r.split(":")) for r in args.runs.split(",")]
    versions = _versions()
    table = json.loads(PROVENANCE.read_text())
    rule = (f">= {100 * MIN_MASK_AGREEMENT:g} % of pixels agree with torch f32 and the test "
            f"Dice moves by <= {MAX_DICE_DELTA_POINTS:g} points")  # fmt: skip
    print("| model | backend | precision | maps | mask agreement | lowest map | Dice (torch f32) "
          "| Dice | Δ Dice (points) | rule |")  # fmt: skip
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---|")
    for name in args.models.split(","):
        prov = provenance(name)
        _, ds = own_dataset(args.data, name)
        results = compare_backends(ds, bundled_checkpoint(name), runs, args.split,
                                   limit=args.limit, threads=args.threads)  # fmt: skip
        # The checkpoint, commit and CPU once per model; each record its backend and precision.
        made = stamp(checkpoint=bundled_checkpoint(name))
        records = {}
        for r in results:
            print(f"| {name} | {r.backend} | {r.precision} | {r.count} | "
                  f"{100 * r.mask_agreement:.3f} % | {100 * r.min_map_agreement:.2f} % | "
                  f"{100 * r.dice_reference:.2f} | {100 * r.dice:.2f} | "
                  f"{100 * r.dice_delta:+.3f} | {'holds' if r.passes else 'fails'} |",
                  flush=True)  # fmt: skip
            records[record_key(r.backend, r.precision)] = {
                "verified": r.passes,
                "rule": rule,
                "mask_agreement": round(r.mask_agreement, 6),
                "min_map_agreement": round(r.min_map_agreement, 6),
                "dice": round(r.dice, 6),
                "dice_torch_f32": round(r.dice_reference, 6),
                "dice_delta_points": round(100 * r.dice_delta, 4),
                "split": args.split,
                "count": r.count,
                "dataset_sha256": prov["dataset_sha256"],
                "graph_sha256": prov.get("onnx", {}).get("sha256"),
                "runtime": f"{r.backend} {versions[r.backend]}",
                "threads": args.threads,
                "provenance": made,
                "command": "python benchmarks/verify_precision.py --data DATA --write-provenance",
            }
            if r.precision == "int8":
                records[record_key(r.backend, r.precision)]["int8_sha256"] = prov["int8"][
                    "bin_sha256"
                ]
        table[name]["precision"] = {**table[name].get("precision", {}), **records}
    if args.write_provenance:
        atomic_write_json(PROVENANCE, table, indent=1, sort_keys=False)


if __name__ == "__main__":
    main()

"""INT8 models of the bundled checkpoints for OpenVINO (NNCF post-training quantization).

    .venv/bin/pip install 'rpnn[quantize]'          # NNCF: only this script needs it
    rpnn generate --out /work/data/cemp --count 16000 --workers 2                # seed 0
    rpnn generate --out /work/data/general --families all --count 20800 --seed 1 --workers 2
    .venv/bin/python benchmarks/quantize_int8.py --data /work/data/cemp \\
        --data /work/data/general --models rpnn,rpnn-general --write
    .venv/bin/python benchmarks/verify_precision.py --data /work/data/cemp \\
        --data /work/data/general --models rpnn,rpnn-general --runs openvino:int8 \\
        --write-provenance

Each bundle is calibrated on ``--maps`` maps drawn (``--seed``) from the *train* split of
its own training dataset (the one whose manifest SHA-256 its provenance records: CEMP for
``rpnn``, the all-families set for ``rpnn-general``), encoded at the bundle's resolution
as ``rpnn plan`` encodes them. The recipe is :data:`rpnn.inference.quantize.DEFAULT_RECIPE`
(the squeeze-and-excitation gates stay float32), or with ``--recipe accurate``
:data:`~rpnn.inference.quantize.ACCURATE_RECIPE`: NNCF's accuracy-aware quantization
also returns the layers that cost the most Dice on ``--val-maps`` maps of the *val* split
to float32 (several minutes on 2 cores). ``--write`` puts the IR into
``src/rpnn/weights/<bundle>-int8.xml/.bin`` and its ``int8`` entry (files, SHA-256s, the
checkpoint's SHA-256, calibration, versions) into ``provenance.json``; then
``verify_precision.py`` decides whether ``precision="auto"`` may use it.
"""

from __future__ import annotations

import argparse
import json
import logging
import tempfile
import time
from datetime import date
from pathlib import Path

import numpy as np
import openvino

from _bundles import own_dataset
from rpnn.data.reader import CempDataset
from rpnn.fileio import atomic_write_json, sha256_file
from rpnn.inference import RegionPredictor
from rpnn.inference.quantize import (
    ACCURATE_RECIPE,
    DEFAULT_RECIPE,
    nncf_version,
    quantize_openvino,
    save_ir,
)
from rpnn.maps.encoding import encode_problem, net_input_shape
from rpnn.models.checkpoint import load_model
from rpnn.weights import bundled_checkpoint, provenance

WEIGHTS = Path(__file__).resolve().parents[1] / "src" / "rpnn" / "weights"
PROVENANCE = WEIGHTS / "provenance.json"


def _encoder(name: str):
    """The bundle's input encoding, exactly as its predictor encodes (rpnn plan's input)."""
    pred = RegionPredictor.load(bundled_checkpoint(name), backend="torch", precision="f32")
    record = provenance(name)
    shape = net_input_shape(tuple(record["map_shape"]), pred.resolution)

    def encode(s) -> np.ndarray:
        x = encode_problem(s.problem(), shape, pred.encoding, pred.mark_radius)  # cars too
        return x.astype(np.float32)

    return encode


def calibration_inputs(ds: CempDataset, name: str, maps: int, seed: int) -> tuple[np.ndarray, list]:
    """Encoded inputs of ``maps`` train-split maps drawn with ``seed`` (and their indices)."""
    train = ds.split_indices("train")
    picked = np.sort(np.random.default_rng(seed).choice(train, size=min(maps, len(train)),
                                                        replace=False))  # fmt: skip
    encode = _encoder(name)
    return np.stack([encode(ds[int(i)]) for i in picked]), picked.tolist()


def validation_maps(ds: CempDataset, name: str, maps: int) -> list:
    """``(x, region, occupancy)`` of the first ``maps`` val-split maps (accuracy control)."""
    encode = _encoder(name)
    samples = (ds[int(i)] for i in ds.split_indices("val")[:maps])
    return [(encode(s)[None], s.region, s.occupancy) for s in samples]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--data",
        action="append",
        required=True,
        help="a dataset (repeat: each bundle takes the one it was trained on)",
    )
    ap.add_argument("--models", default="rpnn,rpnn-general")
    ap.add_argument("--maps", type=int, default=300, help="calibration maps (train split)")
    ap.add_argument("--seed", type=int, default=0, help="which train maps calibrate")
    ap.add_argument(
        "--recipe",
        choices=("default", "accurate"),
        default="default",
        help="accurate: accuracy control on the val split's Dice",
    )
    ap.add_argument("--val-maps", type=int, default=300, help="val maps (--recipe accurate)")
    ap.add_argument("--write", action="store_true", help="ship the IR and its provenance")
    ap.add_argument("--out", help="folder for the IRs without --write (default: a temp dir)")
    args = ap.parse_args()
    import nncf  # only to quiet it (it logs one line per node it leaves unquantized)

    nncf.set_log_level(logging.WARNING)

    table = json.loads(PROVENANCE.read_text())
    out_dir = WEIGHTS if args.write else Path(args.out or tempfile.mkdtemp(prefix="int8-"))
    out_dir.mkdir(parents=True, exist_ok=True)
    for name in args.models.split(","):
        path, ds = own_dataset(args.data, name)
        t0 = time.perf_counter()
        x, picked = calibration_inputs(ds, name, args.maps, args.seed)
        checkpoint = bundled_checkpoint(name)
        model, info = load_model(checkpoint)
        recipe = ACCURATE_RECIPE if args.recipe == "accurate" else DEFAULT_RECIPE
        val = validation_maps(ds, name, args.val_maps) if recipe.max_dice_drop else None
        quantized = quantize_openvino(model, info, x, recipe, val)
        xml, weights = save_ir(quantized, out_dir / f"{name}-int8.xml")
        seconds = time.perf_counter() - t0
        entry = {
            "xml": xml.name,
            "bin": weights.name,
            "xml_sha256": sha256_file(xml),
            "bin_sha256": sha256_file(weights),
            "checkpoint_sha256": sha256_file(checkpoint),
            "recipe": recipe.as_dict(),
            "validation": None if val is None else {"split": "val", "maps": len(val)},
            "calibration": {
                "split": "train",
                "maps": len(picked),
                "seed": args.seed,
                "dataset_sha256": ds.manifest["dataset_sha256"],
                "dataset_command": provenance(name)["dataset_command"],
                "net_input": list(x.shape[1:]),
            },
            "nncf": nncf_version(),
            "openvino": openvino.__version__,
            "quantize_time_s": round(seconds, 1),
            "date": date.today().isoformat(),
            "command": "python benchmarks/quantize_int8.py --data DATA --models "
            f"{name} --maps {args.maps} --seed {args.seed} --recipe {args.recipe} --write",
        }
        print(f"{name}: {len(picked)} train maps of {path}, {seconds:.0f} s -> {xml} "
              f"({weights.stat().st_size / 1e6:.2f} MB)", flush=True)  # fmt: skip
        table[name]["int8"] = entry
    if args.write:
        atomic_write_json(PROVENANCE, table, indent=1, sort_keys=False)


if __name__ == "__main__":
    main()

"""Export the ONNX graph of every bundled model into ``src/rpnn/weights/``.

    .venv/bin/python benchmarks/bundle_onnx.py

Each bundled checkpoint ``<stem>.safetensors`` gets ``<stem>.onnx``, unless a bundle of
the same architecture already ships one (then its entry names that file): the graph of its
architecture with the weights left out (:mod:`rpnn.inference.export`; they are bound
from the ``.safetensors`` at load time, so the package does not carry them twice), and
its ``onnx`` entry in ``provenance.json``: file, SHA-256, graph key, opset and the
versions that exported it. Rerun after changing a bundled model or the export code; then
rerun ``benchmarks/verify_precision.py`` (the precision records name the graph's SHA-256).
"""

from __future__ import annotations

import argparse
import json
from datetime import date
from pathlib import Path

import onnxscript
import torch

from rpnn.fileio import atomic_write_bytes, atomic_write_json, sha256_file
from rpnn.inference.export import OPSET, export_graph, graph_key
from rpnn.models.checkpoint import load_model
from rpnn.weights import BUNDLED, bundled_checkpoint

WEIGHTS = Path(__file__).resolve().parents[1] / "src" / "rpnn" / "weights"


def _shipped_entry(table: dict, names: list[str], key: str) -> dict | None:
    """The ``onnx`` entry of a bundle outside ``names`` whose graph has ``key`` and ships."""
    for other, record in table.items():
        onnx = record.get("onnx") or {}
        ships = onnx.get("graph_key") == key and (WEIGHTS / onnx.get("file", "")).is_file()
        if other not in names and ships:
            return dict(onnx)
    return None


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--models", default=",".join(BUNDLED))
    args = ap.parse_args()
    prov_path = WEIGHTS / "provenance.json"
    table = json.loads(prov_path.read_text())
    names = args.models.split(",")
    exported: dict[str, dict] = {}  # graph key -> entry, exported in this run
    for name in names:
        checkpoint = bundled_checkpoint(name)
        model, info = load_model(checkpoint)
        key = graph_key(info["model"])
        shared = exported.get(key) or _shipped_entry(table, names, key)
        if shared is not None:  # one architecture, one graph: only the weights differ
            table[name]["onnx"] = shared
            print(f"{name}: shares {shared['file']} (graph key {key})")
            continue
        graph = export_graph(model, info["model"])
        out = WEIGHTS / f"{checkpoint.stem}.onnx"
        atomic_write_bytes(out, graph.SerializeToString())
        table[name]["onnx"] = {
            "file": out.name,
            "sha256": sha256_file(out),
            "graph_key": key,
            "opset": OPSET,
            "weights": "bound from the .safetensors at load time (graph inputs here)",
            "exported_with": f"torch {torch.__version__}, onnxscript {onnxscript.__version__}",
            "command": "python benchmarks/bundle_onnx.py",
            "date": date.today().isoformat(),
        }
        exported[key] = dict(table[name]["onnx"])
        print(f"{name}: {out.name} {out.stat().st_size / 1e6:.2f} MB")
    atomic_write_json(prov_path, table, indent=1, sort_keys=False)


if __name__ == "__main__":
    main()

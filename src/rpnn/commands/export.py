"""``rpnn export``: a checkpoint as one self-contained ONNX file."""

from __future__ import annotations

import argparse

from rpnn.commands import summary
from rpnn.commands._args import checkpoint_help


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export",
        help=summary("export"),
        description=(
            "Write the network of a checkpoint (or a bundled model) as one ONNX file: input "
            "'x' of shape (B, 3, H, W), float32 in [0, 1] (the rpnn.maps.encoding input; H, W "
            "any multiples of 16), output 'logits' (B, 1, H, W); sigmoid gives the region "
            "probability. Batch, height and width stay dynamic, so any map shape works."
        ),
    )
    p.add_argument(
        "--checkpoint", default="rpnn",
        help=checkpoint_help(),
    )  # fmt: skip
    p.add_argument("--format", default="onnx", choices=["onnx"], help="output format (onnx)")
    p.add_argument("--out", required=True, help="output .onnx file")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.inference import resolve_checkpoint
    from rpnn.inference.export import INPUT, OUTPUT, export_onnx

    out = export_onnx(resolve_checkpoint(args.checkpoint), args.out)
    size = out.stat().st_size / 1e6
    print(f"wrote {out} ({size:.1f} MB): input {INPUT!r} (B, 3, H, W), output {OUTPUT!r}")
    return 0

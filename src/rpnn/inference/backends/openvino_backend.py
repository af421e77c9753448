"""OpenVINO (CPU plugin): float32, bfloat16, or the shipped int8 model.

The float32 and bfloat16 model is read once from the checkpoint's ONNX model
(:func:`rpnn.inference.export.onnx_model`); the int8 model is the checkpoint's shipped
quantized IR (:func:`rpnn.inference.precision.int8_model`: made offline with NNCF, read
here by OpenVINO alone). Either is compiled once per input shape (a static shape runs
faster than OpenVINO's dynamic-shape path); the compile is the runner's
:meth:`~rpnn.inference.backends.base.Runner.prepare`, booked as load time. The precision
is always set explicitly: on CPUs with AMX, OpenVINO's default would be bfloat16; the
int8 model keeps float32 for the layers left unquantized (as it was verified).
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import openvino as ov

from rpnn.errors import BackendError
from rpnn.inference.backends.base import Runner
from rpnn.inference.cpu import native_precisions
from rpnn.inference.export import onnx_model
from rpnn.inference.precision import int8_model

__all__ = ["OpenVinoRunner", "load", "supports"]

#: Precision -> OpenVINO's INFERENCE_PRECISION_HINT (int8: the unquantized layers' type).
_PRECISIONS = {"f32": "f32", "bf16": "bf16", "int8": "f32"}


@cache
def _core() -> ov.Core:
    return ov.Core()


def _capabilities() -> list[str]:
    return list(_core().get_property("CPU", "OPTIMIZATION_CAPABILITIES"))


def supports(precision: str) -> bool:
    """float32 always; bfloat16 where the CPU has it natively (AMX or AVX-512 BF16);
    int8 where OpenVINO offers it and the CPU has VNNI or AVX2
    (:func:`rpnn.inference.cpu.native_precisions`)."""
    if precision == "f32":
        return True
    if precision == "bf16":
        return "BF16" in _capabilities()
    if precision == "int8":
        return "INT8" in _capabilities() and "int8" in native_precisions()
    return False


class OpenVinoRunner(Runner):
    """One compiled model (and infer request) per input shape."""

    backend = "openvino"

    def __init__(self, model: ov.Model, precision: str, threads: int) -> None:
        super().__init__(precision, threads)
        self.model = model
        self.config = {
            "INFERENCE_PRECISION_HINT": _PRECISIONS[precision],
            "INFERENCE_NUM_THREADS": threads,
            "PERFORMANCE_HINT": "LATENCY",
            "NUM_STREAMS": 1,
        }

    def _compile(self, shape: tuple[int, ...]) -> ov.InferRequest:
        model = self.model.clone()
        model.reshape(list(shape))
        return _core().compile_model(model, "CPU", self.config).create_infer_request()

    def _run(self, request: ov.InferRequest, x: np.ndarray) -> np.ndarray:
        return request.infer({0: x}, share_inputs=True)[0]


def load(model, info: dict, *, precision: str, threads: int,
         checkpoint: str | Path | None = None) -> OpenVinoRunner:  # fmt: skip
    """A runner of the checkpoint in ``precision`` with ``threads`` threads.

    Raises
    ------
    BackendError
        ``precision="int8"`` for a checkpoint without a shipped int8 model.
    """
    if precision == "int8":
        ir = int8_model(checkpoint)
        if ir is None:
            raise BackendError(
                "no int8 model ships for this checkpoint (an int8 model is quantized from one "
                "checkpoint: benchmarks/quantize_int8.py); use --precision auto or f32"
            )
        return OpenVinoRunner(_core().read_model(ir, ir.with_suffix(".bin")), precision, threads)
    return OpenVinoRunner(_core().read_model(onnx_model(model, info)), precision, threads)

"""OpenVINO (CPU plugin), float32 or bfloat16.

The model is read once from the checkpoint's ONNX model
(:func:`rpnn.inference.export.onnx_model`) and compiled once per input shape (a static
shape runs faster than OpenVINO's dynamic-shape path); the compile is the runner's
:meth:`~rpnn.inference.backends.base.Runner.prepare`, booked as load time. The precision
is always set explicitly: on CPUs with AMX, OpenVINO's default would be bfloat16.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import openvino as ov

from rpnn.inference.backends.base import Runner
from rpnn.inference.export import onnx_model

__all__ = ["OpenVinoRunner", "load", "supports"]

_PRECISIONS = {"f32": "f32", "bf16": "bf16"}


@cache
def _core() -> ov.Core:
    return ov.Core()


def supports(precision: str) -> bool:
    """float32 always; bfloat16 where the CPU has it natively (AMX or AVX-512 BF16)."""
    if precision == "f32":
        return True
    if precision == "bf16":
        return "BF16" in _core().get_property("CPU", "OPTIMIZATION_CAPABILITIES")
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


def load(model, info: dict, *, precision: str, threads: int) -> OpenVinoRunner:
    """A runner of the checkpoint's ONNX model in ``precision`` with ``threads`` threads."""
    return OpenVinoRunner(_core().read_model(onnx_model(model, info)), precision, threads)

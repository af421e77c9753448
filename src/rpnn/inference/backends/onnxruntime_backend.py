"""ONNX Runtime (CPU execution provider), float32.

The model is the checkpoint's architecture graph with its weights bound
(:func:`rpnn.inference.export.onnx_model`); ONNX Runtime fuses BatchNorm into the
convolutions when the session starts and handles every input shape without recompiling.
"""

from __future__ import annotations

import numpy as np
import onnxruntime as ort

from rpnn.inference.backends.base import Runner
from rpnn.inference.export import INPUT, OUTPUT, onnx_model

__all__ = ["OrtRunner", "load", "supports"]


def supports(precision: str) -> bool:
    """Only float32 (the CPU execution provider has no bfloat16 kernels for these nets)."""
    return precision == "f32"


class OrtRunner(Runner):
    """One ``InferenceSession`` for every input shape."""

    backend = "onnxruntime"

    def __init__(self, model_bytes: bytes, threads: int) -> None:
        super().__init__("f32", threads)
        opts = ort.SessionOptions()
        opts.intra_op_num_threads = threads
        opts.inter_op_num_threads = 1
        opts.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        opts.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        opts.log_severity_level = 3  # errors only: no notes about unused initializers
        self.session = ort.InferenceSession(model_bytes, opts, providers=["CPUExecutionProvider"])

    def _compile(self, shape: tuple[int, ...]) -> ort.InferenceSession:
        return self.session

    def _run(self, session: ort.InferenceSession, x: np.ndarray) -> np.ndarray:
        return session.run([OUTPUT], {INPUT: x})[0]


def load(model, info: dict, *, precision: str, threads: int, checkpoint=None) -> OrtRunner:
    """A session of the checkpoint's ONNX model with ``threads`` intra-op threads."""
    return OrtRunner(onnx_model(model, info), threads)

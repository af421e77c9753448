"""Region prediction with a trained model: from a planning problem to a region.

The inference layer sits on the models (:mod:`rpnn.models`, weights I/O included) and the
numpy model-input contract; the planners never import it. :func:`load_predictor` is the
one cache of loaded models in a process: every caller (``rpnn.plan``, the neural
planners, ``rpnn predict``, the experiments) goes through it or loads a
:class:`RegionPredictor` once and shares it. The network runs on a backend
(:mod:`rpnn.inference.backends`: ``torch``, ``onnxruntime``, ``openvino``; ``"auto"`` picks
the fastest installed one) from the ONNX graphs of :mod:`rpnn.inference.export`, in
float32 unless a reduced precision was verified (:mod:`rpnn.inference.precision`).
"""

from rpnn.inference.backends import AUTO_ORDER, BACKEND_CHOICES, BACKENDS, installed_backends
from rpnn.inference.precision import PRECISIONS
from rpnn.inference.predictor import (
    RegionPredictor,
    load_predictor,
    predict_region,
    resolve_checkpoint,
)

__all__ = [
    "AUTO_ORDER",
    "BACKENDS",
    "BACKEND_CHOICES",
    "PRECISIONS",
    "RegionPredictor",
    "installed_backends",
    "load_predictor",
    "predict_region",
    "resolve_checkpoint",
]

"""Region prediction with a trained model: from a planning problem to a region.

The inference layer sits on the models (:mod:`rpnn.models`, weights I/O included) and the
numpy model-input contract; the planners never import it. :func:`load_predictor` is the
one cache of loaded models in a process: every caller (``rpnn.plan``, the neural
planners, ``rpnn predict``, the experiments) goes through it, so a checkpoint loads once.
"""

from rpnn.inference.predictor import (
    RegionPredictor,
    load_predictor,
    predict_region,
    resolve_checkpoint,
)

__all__ = ["RegionPredictor", "load_predictor", "predict_region", "resolve_checkpoint"]

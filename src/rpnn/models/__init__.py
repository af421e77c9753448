"""Region-prediction networks: RPNN, its Table 1 ablations, and the UNet, NEED and MPT baselines.

Build one by name with :func:`build_model` from a :class:`ModelConfig`; every model maps
``(B, C, H, W)`` in ``[0, 1]`` (``H, W`` divisible by 16) to a :class:`SegOutput`.
Trained weights are saved and loaded (pickle-free, self-describing) by
:mod:`rpnn.models.checkpoint`.
"""

from rpnn.models.base import ModelConfig, SegOutput
from rpnn.models.registry import MODELS, VARIANTS, build_model, count_parameters

__all__ = ["MODELS", "VARIANTS", "ModelConfig", "SegOutput", "build_model", "count_parameters"]

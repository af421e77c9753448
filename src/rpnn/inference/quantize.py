"""INT8 post-training quantization of a checkpoint for OpenVINO, with NNCF (offline only).

:func:`quantize_openvino` turns a checkpoint's network (its ONNX model,
:func:`rpnn.inference.export.onnx_model`, read by OpenVINO) into an int8 OpenVINO model:
NNCF's ``nncf.quantize`` collects activation ranges on calibration inputs (encoded maps
of the bundle's *training* split, never its test split) and inserts quantize/dequantize
nodes. :func:`save_ir` writes it as an IR (``.xml`` + ``.bin``) that OpenVINO alone runs:
nothing of NNCF is needed at run time, and this module is imported only by
``benchmarks/quantize_int8.py`` (NNCF is the optional extra ``quantize``).

The recipe (:class:`Int8Recipe`) is what made the shipped models pass the accuracy rule
of :mod:`rpnn.inference.precision`. NNCF's default (every convolution, the
squeeze-and-excitation gates too) moves the RPNN masks on 1.4 % of the pixels and the
Dice by -5.6 points: the gates' global mean, two tiny fully connected layers and the
sigmoid scale whole channels, so one quantization step there shifts a channel
everywhere. Leaving the gates in float32 (``ignored_types``) keeps every convolution in
int8 and the masks within the rule (BENCHMARKS.md).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from rpnn.errors import BackendError, ConfigError

__all__ = [
    "ACCURATE_RECIPE",
    "DEFAULT_RECIPE",
    "Int8Recipe",
    "nncf_version",
    "quantize_openvino",
    "save_ir",
]

_PRESETS = ("mixed", "performance")


@dataclass(frozen=True)
class Int8Recipe:
    """How a network is quantized.

    Parameters
    ----------
    preset : {"mixed", "performance"}
        NNCF's preset: ``mixed`` quantizes activations asymmetrically (better for the
        leaky-ReLU outputs), ``performance`` symmetrically.
    ignored_types : tuple of str
        OpenVINO operation types left in float32 (an empty tuple: quantize everything
        NNCF would).
    fast_bias_correction : bool
        NNCF's fast bias correction (``False``: the slower, layer-by-layer one).
    max_dice_drop : float or None
        ``None``: plain post-training quantization. A fraction (0.001 = 0.1 points):
        NNCF's accuracy-aware quantization (``nncf.quantize_with_accuracy_control``)
        returns layers to float32, the most harmful first, until the Dice on the
        validation maps (the *val* split, never the test split) drops by at most this.
    """

    preset: str = "mixed"
    ignored_types: tuple[str, ...] = ("ReduceMean", "MatMul", "Sigmoid", "Multiply")
    fast_bias_correction: bool = True
    max_dice_drop: float | None = None

    def __post_init__(self) -> None:
        if self.preset not in _PRESETS:
            raise ConfigError(f"unknown preset {self.preset!r}; valid: {', '.join(_PRESETS)}")
        object.__setattr__(self, "ignored_types", tuple(self.ignored_types))
        if self.max_dice_drop is not None and not 0 <= self.max_dice_drop < 1:
            raise ConfigError(f"max_dice_drop must be in [0, 1), got {self.max_dice_drop}")

    def as_dict(self) -> dict:
        """JSON-ready fields (for ``provenance.json``)."""
        d = asdict(self)
        d["ignored_types"] = list(self.ignored_types)
        return d


#: The recipe of the shipped int8 models: the squeeze-and-excitation gates stay float32.
DEFAULT_RECIPE = Int8Recipe()
#: The same, plus accuracy control on the val split's Dice (at most 0.02 points lost: the
#: test split's Dice drop was larger than the val split's for ``rpnn-general``).
ACCURATE_RECIPE = Int8Recipe(max_dice_drop=0.0002)


def _nncf():
    try:
        import nncf
    except ImportError:
        raise BackendError(
            "quantizing needs NNCF: pip install 'rpnn[quantize]' (running a shipped int8 "
            "model does not)"
        ) from None
    return nncf


def nncf_version() -> str:
    """The installed NNCF's version (raises :class:`~rpnn.errors.BackendError` if none)."""
    return _nncf().__version__


def _dice_of(validation, threshold: float = 0.5):
    """NNCF's validation function: mean Dice of a compiled model on ``validation``."""
    from rpnn.inference.predictor import _to_map
    from rpnn.metrics import dice

    def validate(compiled, items) -> float:
        out = compiled.outputs[0]
        scores = []
        for x, region, occupancy in items:
            prob = _to_map(compiled(x)[out], region.shape)[0]
            prob[occupancy] = 0.0
            scores.append(dice(prob >= threshold, region))
        return float(np.mean(scores))

    return validate


def quantize_openvino(model, info: Mapping, calibration: np.ndarray,
                      recipe: Int8Recipe = DEFAULT_RECIPE, validation=None):  # fmt: skip
    """An int8 OpenVINO model of a loaded checkpoint, calibrated on ``calibration``.

    Parameters
    ----------
    model : torch.nn.Module
        The checkpoint's network (:func:`rpnn.models.checkpoint.load_model`).
    info : mapping
        Its run description.
    calibration : ndarray of shape (N, C, H, W), float32
        Encoded network inputs (:func:`rpnn.maps.encoding.encode_input`) of training maps.
    recipe : Int8Recipe
    validation : sequence of (ndarray, ndarray, ndarray), optional
        For ``recipe.max_dice_drop``: ``(x (1, C, H, W), region (H, W) bool, occupancy
        (H, W) bool)`` of validation maps (the val split).

    Returns
    -------
    openvino.Model
        The quantized model; its input keeps the dynamic batch and spatial sizes.

    Raises
    ------
    BackendError
        If NNCF is not installed.
    ConfigError
        If ``calibration`` is empty or not ``(N, C, H, W)``, or accuracy control has no
        validation maps.
    """
    import openvino as ov

    from rpnn.inference.export import onnx_model

    nncf = _nncf()
    x = np.ascontiguousarray(calibration, dtype=np.float32)
    if x.ndim != 4 or len(x) == 0:
        raise ConfigError(f"calibration must be a non-empty (N, C, H, W) batch, got {x.shape}")
    base = ov.Core().read_model(onnx_model(model, dict(info)))
    preset = {"mixed": nncf.QuantizationPreset.MIXED,
              "performance": nncf.QuantizationPreset.PERFORMANCE}[recipe.preset]  # fmt: skip
    ignored = nncf.IgnoredScope(types=list(recipe.ignored_types), validate=False)
    settings = {
        "preset": preset,
        "subset_size": len(x),
        "fast_bias_correction": recipe.fast_bias_correction,
        "ignored_scope": ignored if recipe.ignored_types else None,
    }
    data = nncf.Dataset(list(x), lambda item: item[None])
    if recipe.max_dice_drop is None:
        return nncf.quantize(base, data, **settings)
    if not validation:
        raise ConfigError("accuracy-aware quantization needs validation maps (the val split)")
    return nncf.quantize_with_accuracy_control(
        base, data, nncf.Dataset(list(validation)), validation_fn=_dice_of(validation),
        max_drop=recipe.max_dice_drop, drop_type=nncf.DropType.ABSOLUTE, **settings,
    )  # fmt: skip


def save_ir(quantized, xml: str | Path) -> tuple[Path, Path]:
    """Write an OpenVINO model as an IR: ``xml`` and the ``.bin`` beside it.

    Weights are kept as they are (int8 where quantized; no float16 compression), so the
    IR computes what was verified. Both files are written in a temporary folder beside
    ``xml`` and moved into place. Returns the two paths.
    """
    import openvino as ov

    xml = Path(xml)
    weights = xml.with_suffix(".bin")
    with tempfile.TemporaryDirectory(dir=xml.parent, prefix=".int8-") as tmp:
        ov.save_model(quantized, Path(tmp) / xml.name, compress_to_fp16=False)
        # The .bin first: an .xml is never left beside another model's weights.
        os.replace(Path(tmp) / weights.name, weights)
        os.replace(Path(tmp) / xml.name, xml)
    return xml, weights

"""When a model may run in reduced precision: the accuracy rule and its verified records.

Inference runs in float32 (``"f32"``) unless a reduced precision keeps the result. The
rule (:func:`meets_rule`), checked on the CEMP test split against the torch float32
reference: the thresholded masks agree on at least :data:`MIN_MASK_AGREEMENT` of the
pixels, and the test Dice moves by at most :data:`MAX_DICE_DELTA_POINTS` points. A run
that met it is recorded in the bundled model's provenance (``precision`` entry, key
``"<backend>-<precision>"``, e.g. ``"openvino-bf16"``; see
``benchmarks/verify_precision.py``); :func:`verified_record` finds that record for a
checkpoint file by its SHA-256, so a retrained or modified checkpoint runs float32 until
it is verified itself.

int8 runs a separate, quantized model: an OpenVINO IR made offline from one checkpoint
(``benchmarks/quantize_int8.py``, NNCF post-training quantization calibrated on the
bundle's training split) and shipped beside it (:func:`rpnn.weights.shipped_int8`).
:func:`int8_model` finds it by the checkpoint's SHA-256 (no other checkpoint ever gets
it), and an ``openvino-int8`` record counts only for the IR it was measured on (its
``int8_sha256``). Nothing of NNCF is needed to run it.

Examples
--------
>>> meets_rule(0.9996, -0.0003), meets_rule(0.990, 0.0), meets_rule(0.999, 0.003)
(True, False, False)
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

from rpnn.fileio import sha256_file

__all__ = [
    "MAX_DICE_DELTA_POINTS",
    "MIN_MASK_AGREEMENT",
    "PRECISIONS",
    "REDUCED",
    "checkpoint_sha256",
    "int8_model",
    "meets_rule",
    "record_key",
    "verified_record",
]

#: What ``precision=`` accepts: ``auto`` (reduced only where verified), or one precision.
PRECISIONS: tuple[str, ...] = ("auto", "f32", "bf16", "int8")
#: The reduced precisions (each backend runs a subset of them), in ``auto``'s preference.
REDUCED: tuple[str, ...] = ("bf16", "int8")
#: Share of the test split's pixels whose mask must equal the float32 reference's.
MIN_MASK_AGREEMENT = 0.995
#: Largest allowed change of the test Dice, in points (percent).
MAX_DICE_DELTA_POINTS = 0.2


def meets_rule(mask_agreement: float, dice_delta: float) -> bool:
    """Whether a run keeps the result (``dice_delta`` as a fraction: 0.002 = 0.2 points)."""
    return mask_agreement >= MIN_MASK_AGREEMENT and abs(100.0 * dice_delta) <= (
        MAX_DICE_DELTA_POINTS + 1e-9
    )


def record_key(backend: str, precision: str) -> str:
    """The provenance key of a backend's precision, e.g. ``"openvino-bf16"``."""
    return f"{backend}-{precision}"


@lru_cache(maxsize=32)
def _digest(path: str, mtime_ns: int, size: int) -> str:
    return sha256_file(path)


def checkpoint_sha256(checkpoint: str | Path) -> str | None:
    """SHA-256 of a checkpoint file (cached by path, size and mtime); ``None`` if no file."""
    path = Path(checkpoint)
    if not path.is_file():
        return None
    stat = path.stat()
    return _digest(str(path.resolve()), stat.st_mtime_ns, stat.st_size)


def int8_model(checkpoint: str | Path | None) -> Path | None:
    """The shipped int8 OpenVINO IR (``.xml``) quantized from this very checkpoint file.

    Parameters
    ----------
    checkpoint : str or path or None
        A ``.safetensors`` file.

    Returns
    -------
    pathlib.Path or None
        The IR whose provenance names the file's SHA-256 (and whose files have the
        recorded SHA-256s); ``None`` for any other checkpoint or where none ships.
    """
    from rpnn.weights import shipped_int8

    digest = None if checkpoint is None else checkpoint_sha256(checkpoint)
    return None if digest is None else shipped_int8(digest)


def verified_record(checkpoint: str | Path, backend: str, precision: str) -> dict | None:
    """The record that verified ``precision`` on ``backend`` for this checkpoint file.

    Parameters
    ----------
    checkpoint : str or path
        A ``.safetensors`` file.
    backend, precision : str
        E.g. ``"openvino"``, ``"bf16"``.

    Returns
    -------
    dict or None
        The bundled model's ``precision[record_key(backend, precision)]`` entry when the
        file is that bundled checkpoint (same SHA-256) and the entry says ``verified``;
        otherwise ``None``. An int8 record also needs the shipped IR it was measured on
        (same ``int8_sha256``).
    """
    from rpnn.weights import BUNDLED, provenance

    digest = checkpoint_sha256(checkpoint)
    if digest is None:
        return None
    for model in BUNDLED:
        record = provenance(model)
        if record.get("sha256") != digest:
            continue
        entry = (record.get("precision") or {}).get(record_key(backend, precision))
        if not entry or not entry.get("verified"):
            return None
        if precision == "int8":
            ir = record.get("int8") or {}
            if int8_model(checkpoint) is None or entry.get("int8_sha256") != ir.get("bin_sha256"):
                return None
        return dict(entry)
    return None

"""Trained region-prediction weights shipped with the package.

:data:`BUNDLED` maps a bundle name to a pickle-free, self-describing ``.safetensors``
checkpoint in this directory. The four named after their model (``rpnn``, ``unet``,
``mpt``, ``need``, as in :data:`rpnn.models.MODELS`) are trained on CEMP at ``cpu`` scale
and serve the paper's experiments; ``rpnn-general`` is RPNN trained on every map family,
the library's default (:data:`DEFAULT_BUNDLE`); ``rpnn-car`` is RPNN for car-like robots (the
``"car"`` encoding: poses, turning radius, reverse; trained on the SE(2) dataset of issue
#28), the model of the car neural planners (``car-rpnn-rrt-star``). ``provenance.json``
says how each one was made (commands, commit, dataset hash, training time, test metrics)
and holds its SHA-256.
Adding a bundle is one line here, its file, and its provenance entry.

Beside the checkpoints ships the ONNX *graph* of each architecture (``<name>-cpu.onnx``,
one per architecture, so bundles of one architecture share it). Its weights are left
out: they are bound from the ``.safetensors`` when a model loads (see
:mod:`rpnn.inference.export`). The entry ``onnx`` in ``provenance.json`` gives the
graph's file, SHA-256 and key, and the entry ``precision`` the reduced-precision runs
verified on the test split of the bundle's own dataset (:mod:`rpnn.inference.precision`).

Where a bundle has an int8 model, it ships as an OpenVINO IR (``<name>-int8.xml`` and
``.bin``: the network with NNCF's quantize/dequantize nodes and its weights in int8), made
offline from that checkpoint by ``benchmarks/quantize_int8.py``; the entry ``int8`` in
``provenance.json`` names its files, their SHA-256s, the SHA-256 of the checkpoint it was
quantized from and how it was calibrated. :func:`shipped_int8` finds it by the
checkpoint's SHA-256, so a retrained checkpoint never runs another one's int8 model.

Examples
--------
>>> sorted(BUNDLED)
['mpt', 'need', 'rpnn', 'rpnn-car', 'rpnn-general', 'unet']
>>> bundled_checkpoint("rpnn").name
'rpnn-cpu.safetensors'
>>> default_checkpoint("rpnn").name
'rpnn-general-cpu.safetensors'
>>> provenance("rpnn")["dataset_sha256"][:12]
'8c1fca3fc4f9'
>>> bundled_checkpoint("nope")
Traceback (most recent call last):
...
rpnn.errors.CheckpointError: no bundled checkpoint for model 'nope'; bundled: rpnn, ...
"""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

from rpnn.errors import CheckpointError
from rpnn.fileio import sha256_file

__all__ = [
    "resolve_checkpoint",
    "BUNDLED",
    "DEFAULT_BUNDLE",
    "bundled_checkpoint",
    "default_checkpoint",
    "provenance",
    "shipped_graph",
    "shipped_int8",
]

_DIR = Path(__file__).resolve().parent

#: Bundle name -> checkpoint file in this directory (only files that ship).
BUNDLED: dict[str, str] = {
    "rpnn": "rpnn-cpu.safetensors",
    "rpnn-general": "rpnn-general-cpu.safetensors",
    "unet": "unet-cpu.safetensors",
    "mpt": "mpt-cpu.safetensors",
    "need": "need-cpu.safetensors",
    "rpnn-car": "rpnn-car-cpu.safetensors",
}


#: Model name -> the bundle the library uses for it when no checkpoint is given
#: (``rpnn plan``, ``rpnn predict``, ``make demo``, the neural planners). ``rpnn reproduce``
#: asks for ``"bundled"`` models by their own name instead: the paper's experiments keep
#: the models trained on CEMP.
DEFAULT_BUNDLE: dict[str, str] = {"rpnn": "rpnn-general"}


def default_checkpoint(model: str = "rpnn") -> Path:
    """The bundled checkpoint the library uses for ``model`` when given none
    (:data:`DEFAULT_BUNDLE`, else ``model``'s own bundle).

    Raises
    ------
    CheckpointError
        If nothing of ``model`` ships.
    """
    return bundled_checkpoint(DEFAULT_BUNDLE.get(model, model))


def resolve_checkpoint(checkpoint: str | Path | None, model: str = "rpnn") -> Path:
    """Where to load weights from: ``checkpoint``, or a bundled model's file.

    Parameters
    ----------
    checkpoint : str, path or None
        A ``.safetensors`` file or run directory; a bundle name (a key of
        :data:`BUNDLED`: ``"rpnn"``, ``"unet"``, ...) that is not an existing path means
        that bundled checkpoint; ``None`` means the library's default for ``model``
        (:func:`default_checkpoint`).
    model : str
        Model whose default checkpoint ``None`` stands for.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    CheckpointError
        If a bundled checkpoint is asked for that does not ship (the message lists those
        that do).
    """
    if checkpoint is None:
        return default_checkpoint(model)
    if isinstance(checkpoint, str) and checkpoint in BUNDLED and not Path(checkpoint).exists():
        return bundled_checkpoint(checkpoint)
    return Path(checkpoint)


def _check_model(model: str) -> None:
    if model not in BUNDLED:
        raise CheckpointError(
            f"no bundled checkpoint for model {model!r}; bundled: {', '.join(BUNDLED)}. "
            f"Train one (rpnn train --model {model} ...) and pass it with --checkpoint "
            "(Python: checkpoint=...)"
        )


def bundled_checkpoint(model: str = "rpnn") -> Path:
    """Path of the bundled checkpoint of ``model``.

    Parameters
    ----------
    model : str
        A key of :data:`BUNDLED` (``"rpnn"``, ``"rpnn-general"``, ...).

    Returns
    -------
    pathlib.Path
        A ``.safetensors`` file readable by :meth:`rpnn.inference.RegionPredictor.load`.

    Raises
    ------
    CheckpointError
        If no checkpoint of ``model`` ships (the message lists the ones that do), or its
        file is missing from the installation.
    """
    _check_model(model)
    path = _DIR / BUNDLED[model]
    if not path.is_file():
        raise CheckpointError(
            f"bundled checkpoint {path} is missing from the installation; reinstall rpnn "
            "(pip install -e .) or pass --checkpoint"
        )
    return path


@cache
def _provenance_table() -> dict:
    return json.loads((_DIR / "provenance.json").read_text())


def provenance(model: str = "rpnn") -> dict:
    """How the bundled checkpoint of ``model`` was made.

    Returns
    -------
    dict
        ``file``, ``sha256`` (of the file), ``training_command``, ``dataset_command``,
        ``dataset_sha256``, ``commit``, ``training_time_s``, ``test_metrics`` and more.

    Raises
    ------
    CheckpointError
        If no checkpoint of ``model`` ships.
    """
    _check_model(model)
    return dict(_provenance_table()[model])


def shipped_graph(graph_key: str) -> Path | None:
    """The shipped ONNX graph with key ``graph_key``, or ``None`` if none ships.

    Parameters
    ----------
    graph_key : str
        :func:`rpnn.inference.export.graph_key` of an architecture.

    Returns
    -------
    pathlib.Path or None
        A ``.onnx`` file in this directory (the graph of a bundled model's architecture).
    """
    for record in _provenance_table().values():
        onnx = record.get("onnx") or {}
        if onnx.get("graph_key") == graph_key and (_DIR / onnx["file"]).is_file():
            return _DIR / onnx["file"]
    return None


@cache
def _file_sha256(path: Path, mtime_ns: int, size: int) -> str:
    return sha256_file(path)


def _matches(path: Path, digest: str | None) -> bool:
    if not digest or not path.is_file():
        return False
    stat = path.stat()
    return _file_sha256(path, stat.st_mtime_ns, stat.st_size) == digest


def shipped_int8(checkpoint_sha256: str) -> Path | None:
    """The shipped int8 OpenVINO IR quantized from the checkpoint with this SHA-256.

    Parameters
    ----------
    checkpoint_sha256 : str
        SHA-256 of a ``.safetensors`` file.

    Returns
    -------
    pathlib.Path or None
        The IR's ``.xml`` (its ``.bin`` beside it) when a bundle of that checkpoint ships
        one and both files have the SHA-256s its ``int8`` provenance entry records;
        otherwise ``None``.
    """
    for record in _provenance_table().values():
        ir = record.get("int8") or {}
        if not ir or record.get("sha256") != checkpoint_sha256:
            continue
        if ir.get("checkpoint_sha256") != checkpoint_sha256:
            continue
        xml, weights = _DIR / ir["xml"], _DIR / ir["bin"]
        if _matches(xml, ir.get("xml_sha256")) and _matches(weights, ir.get("bin_sha256")):
            return xml
    return None

"""ONNX graphs of the region models: one graph per architecture, weights bound per checkpoint.

A *graph* (:func:`export_graph`) is the network of one architecture (a model config:
name, width, variant, input channels, options) exported with the torch exporter
(``torch.onnx.export(dynamo=True)``, opset :data:`OPSET`): input :data:`INPUT` of shape
``(B, C, H, W)`` float32 with ``B``, ``H`` and ``W`` dynamic (``H, W`` multiples of
:data:`rpnn.maps.encoding.NET_MULTIPLE`), output :data:`OUTPUT`, the logits
``(B, 1, H, W)``. Its weights are *graph inputs* named by the model's ``state_dict``
keys, so the graph holds no trained value: the exporter's optimiser cannot fold a weight
into a constant (BatchNorm stays a node; the runtimes fuse it when they load), and one
graph serves every checkpoint of its architecture. :func:`bind_weights` turns the graph
and a checkpoint's tensors into a complete ONNX model (weights as initializers) that
ONNX Runtime, OpenVINO or any ONNX tool loads.

Where graphs come from (:func:`graph_for`): the graphs shipped beside the bundled
weights (:func:`rpnn.weights.shipped_graph`, no export at all), then the user cache
(:func:`cache_dir`), else an export now (a few seconds, once per architecture and
machine), written to the cache. :func:`export_onnx` writes a complete model file
(``rpnn export``).
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import logging
import os
import warnings
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import torch

from rpnn.errors import CheckpointError, ConfigError
from rpnn.fileio import atomic_write_bytes
from rpnn.maps.encoding import NET_MULTIPLE
from rpnn.models.base import ModelConfig

log = logging.getLogger(__name__)

__all__ = [
    "CACHE_ENV",
    "GRAPH_FORMAT",
    "INPUT",
    "OPSET",
    "OUTPUT",
    "bind_weights",
    "cache_dir",
    "export_graph",
    "export_onnx",
    "graph_for",
    "graph_key",
    "onnx_model",
]

#: ONNX opset of the exported graphs.
OPSET = 18
#: Version of the graph layout (input/output names, weights as inputs); part of the key,
#: so a change here re-exports instead of reading an old graph.
GRAPH_FORMAT = 1
INPUT = "x"
OUTPUT = "logits"
#: Environment variable naming the cache directory of exported graphs.
CACHE_ENV = "RPNN_CACHE_DIR"

_KEY_META = "rpnn.graph_key"
_MODEL_META = "rpnn.model"


class _Logits(torch.nn.Module):
    """The network's logits as the one output of the graph."""

    def __init__(self, net: torch.nn.Module) -> None:
        super().__init__()
        self.net = net

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x).logits


def _canonical(model_config: Mapping) -> dict:
    return ModelConfig.from_dict(dict(model_config)).to_dict()


def graph_key(model_config: Mapping) -> str:
    """The cache key of an architecture's graph (16 hex digits).

    Parameters
    ----------
    model_config : mapping
        A checkpoint's ``info["model"]`` (:meth:`rpnn.models.ModelConfig.to_dict`).

    Examples
    --------
    >>> a = graph_key({"name": "rpnn", "width": 16})
    >>> a == graph_key({"name": "rpnn", "width": 16, "variant": "default"}), len(a)
    (True, 16)
    >>> a == graph_key({"name": "rpnn", "width": 8})
    False
    """
    blob = {"format": GRAPH_FORMAT, "opset": OPSET, "model": _canonical(model_config)}
    return hashlib.sha256(json.dumps(blob, sort_keys=True).encode()).hexdigest()[:16]


def cache_dir() -> Path:
    """Where exported graphs are cached: ``$RPNN_CACHE_DIR``, else ``$XDG_CACHE_HOME/rpnn``,
    else ``~/.cache/rpnn``."""
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "rpnn"


@contextlib.contextmanager
def _quiet_exporter():
    """The torch exporter prints progress and warns about optional packages: keep it out
    of the user's output (``rpnn plan --json`` prints one JSON line)."""
    logger = logging.getLogger("torch.onnx")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        with warnings.catch_warnings(), contextlib.redirect_stdout(io.StringIO()):
            warnings.simplefilter("ignore")
            yield
    finally:
        logger.setLevel(level)


def _check_dynamic(proto, what: str) -> None:
    dims = proto.graph.input[0].type.tensor_type.shape.dim
    fixed = [i for i in (0, 2, 3) if not dims[i].dim_param]
    if fixed:
        raise CheckpointError(
            f"{what}: the exported graph fixed input axes {fixed}; the model's forward must "
            "accept any batch size and any height and width that are multiples of "
            f"{NET_MULTIPLE} (no int() of a tensor's shape)"
        )


def export_graph(model: torch.nn.Module, model_config: Mapping) -> object:
    """Export the graph of ``model``'s architecture (its weights stay graph inputs).

    Parameters
    ----------
    model : torch.nn.Module
        Returns a :class:`rpnn.models.SegOutput`; its weights are not stored.
    model_config : mapping
        Its config (``info["model"]``), recorded in the graph's metadata.

    Returns
    -------
    onnx.ModelProto
        Input :data:`INPUT` ``(B, C, H, W)``, then one input per ``state_dict`` entry the
        network uses; output :data:`OUTPUT` ``(B, 1, H, W)``.

    Raises
    ------
    ConfigError
        If ``onnxscript`` (which the torch exporter needs) is not installed.
    CheckpointError
        If the model cannot be exported with dynamic batch, height and width.
    """
    try:
        import onnx_ir as ir
        import onnxscript.optimizer
    except ImportError:
        raise ConfigError(
            "exporting a model to ONNX needs onnx and onnxscript: pip install onnx onnxscript "
            "(or use --backend torch)"
        ) from None
    config = _canonical(model_config)
    wrapper = _Logits(model).eval()
    dim = torch.export.Dim
    shapes = {"x": {0: dim("batch"), 2: NET_MULTIPLE * dim("h"), 3: NET_MULTIPLE * dim("w")}}
    example = torch.rand(2, config["in_channels"], 6 * NET_MULTIPLE, 8 * NET_MULTIPLE)
    with _quiet_exporter(), torch.no_grad():
        program = torch.onnx.export(
            wrapper, (example,), None, input_names=[INPUT], output_names=[OUTPUT],
            dynamic_shapes=shapes, dynamo=True, opset_version=OPSET, optimize=False,
            verbose=False,
        )  # fmt: skip
    graph = program.model.graph
    state = set(model.state_dict())
    for name in list(graph.initializers):
        key = name.removeprefix("net.")
        if key in state:  # a weight: a graph input, so no pass can fold it into a constant
            value = graph.initializers.pop(name)
            value.const_value = None
            value.name = key
            graph.inputs.append(value)
    onnxscript.optimizer.optimize(program.model)
    proto = ir.serde.serialize_model(program.model)
    _check_dynamic(proto, config["name"])
    # The exporter's notes (stack traces with local paths, symbolic ranges in set order)
    # make files differ run to run and double their size: keep the graph alone.
    for node in proto.graph.node:
        del node.metadata_props[:]
    del proto.graph.metadata_props[:]
    del proto.metadata_props[:]
    for k, v in ((_KEY_META, graph_key(config)), (_MODEL_META, json.dumps(config))):
        entry = proto.metadata_props.add()
        entry.key, entry.value = k, v
    proto.producer_name = "rpnn"
    return proto


def bind_weights(graph, tensors: Mapping[str, np.ndarray]) -> bytes:
    """A complete ONNX model: ``graph`` with ``tensors`` as its weight initializers.

    Parameters
    ----------
    graph : onnx.ModelProto
        From :func:`export_graph` (not modified).
    tensors : mapping of str to ndarray
        A ``state_dict`` as numpy arrays.

    Returns
    -------
    bytes
        The serialised model; its one input is :data:`INPUT`.

    Raises
    ------
    CheckpointError
        If a weight the graph needs is missing or has another shape or dtype.
    """
    import onnx
    from onnx import helper, numpy_helper

    model = onnx.ModelProto()
    model.CopyFrom(graph)
    inputs = list(model.graph.input)
    weights = []
    for value in inputs[1:]:
        t = value.type.tensor_type
        array = tensors.get(value.name)
        want = tuple(d.dim_value for d in t.shape.dim)
        dtype = helper.tensor_dtype_to_np_dtype(t.elem_type)
        if array is None or array.shape != want or array.dtype != dtype:
            got = "missing" if array is None else f"{array.dtype}{list(array.shape)}"
            raise CheckpointError(
                f"the ONNX graph needs weight {value.name!r} as {dtype}{list(want)}, the "
                f"checkpoint has {got}; the graph belongs to another architecture"
            )
        weights.append(numpy_helper.from_array(np.ascontiguousarray(array), value.name))
    del model.graph.input[1:]
    model.graph.initializer.extend(weights)
    return model.SerializeToString()


def _read_graph(path: Path, key: str):
    import onnx

    proto = onnx.load(str(path))
    meta = {p.key: p.value for p in proto.metadata_props}
    if meta.get(_KEY_META) != key:
        raise ValueError(f"{path} holds graph {meta.get(_KEY_META)!r}, not {key!r}")
    return proto


#: Graphs read or exported in this process, by :func:`graph_key`.
_GRAPHS: dict[str, object] = {}


def _load_or_export(key: str, config: dict, model: torch.nn.Module):
    from rpnn.weights import shipped_graph

    shipped = shipped_graph(key)
    if shipped is not None:
        return _read_graph(shipped, key)
    cached = cache_dir() / "onnx" / f"{key}.onnx"
    if cached.is_file():
        try:
            return _read_graph(cached, key)
        except Exception as exc:  # a foreign or damaged file: export again over it
            log.warning("re-exporting the ONNX graph: %s is unreadable (%s)", cached, exc)
    log.info("exporting the ONNX graph of %s (once per architecture) to %s", config, cached)
    proto = export_graph(model, config)
    try:
        atomic_write_bytes(cached, proto.SerializeToString())
    except OSError as exc:
        log.warning("cannot cache the ONNX graph in %s (%s); set %s", cached, exc, CACHE_ENV)
    return proto


def graph_for(model: torch.nn.Module, model_config: Mapping):
    """The graph of an architecture: shipped, cached, or exported now (and cached).

    Parameters
    ----------
    model : torch.nn.Module
        A model of that architecture (exported when no graph exists yet).
    model_config : mapping
        Its config (``info["model"]``).

    Returns
    -------
    onnx.ModelProto
        Kept for the rest of the process; do not modify it.
    """
    config = _canonical(model_config)
    key = graph_key(config)
    if key not in _GRAPHS:
        _GRAPHS[key] = _load_or_export(key, config, model)
    return _GRAPHS[key]


def onnx_model(model: torch.nn.Module, info: Mapping) -> bytes:
    """The complete ONNX model of a loaded checkpoint (graph plus its weights).

    Parameters
    ----------
    model : torch.nn.Module
        The checkpoint's network (:func:`rpnn.models.checkpoint.load_model`).
    info : mapping
        Its run description (``info["model"]`` names the architecture).
    """
    tensors = {k: v.detach().cpu().numpy() for k, v in model.state_dict().items()}
    return bind_weights(graph_for(model, info["model"]), tensors)


def export_onnx(checkpoint: str | Path, out: str | Path) -> Path:
    """Write a checkpoint as one self-contained ONNX file (``rpnn export``).

    Parameters
    ----------
    checkpoint : str or path
        A ``.safetensors`` file or a run directory.
    out : path
        The ``.onnx`` file to write (atomically).

    Returns
    -------
    Path
        ``out``: input :data:`INPUT` ``(B, C, H, W)`` float32 in ``[0, 1]`` (the encoding of
        :mod:`rpnn.maps.encoding`; ``H, W`` any multiples of 16), output :data:`OUTPUT`
        ``(B, 1, H, W)``, the logits (``sigmoid`` gives the region probability).

    Raises
    ------
    CheckpointError
        If the checkpoint is missing or corrupt.
    """
    from rpnn.models.checkpoint import load_model

    model, info = load_model(checkpoint)
    return atomic_write_bytes(out, onnx_model(model, info))

"""Region prediction with a trained model: from a problem to a region mask.

The network runs at its training resolution (e.g. 128 px for 256-cell maps; other map
shapes keep their aspect ratio, each side rounded to a multiple of
:data:`rpnn.maps.encoding.NET_MULTIPLE` so every model accepts it) on a backend
(:mod:`rpnn.inference.backends`: torch, ONNX Runtime or OpenVINO); its probability map is
upsampled bilinearly to the map, set to 0 on obstacle cells (issue #15: a region holds
free cells only, as the labels do, so every score and every planner sees the same region)
and thresholded at 0.5 (docs/architecture.md). Encoding
and this post-processing are the same numpy code for every backend, so backends differ
only in the logits (:func:`_to_map` is torch's bilinear interpolation, in numpy). Model
loading, and compiling for an input shape (:meth:`RegionPredictor.prepare`), is
``load_time_s``; the callers time inference and planning separately.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from rpnn.inference.backends import Runner, open_runner
from rpnn.inference.cpu import requested_threads
from rpnn.maps.encoding import encode_problem, label_at, net_input_shape, resample_label
from rpnn.maps.grid import PlanningProblem
from rpnn.models.checkpoint import BEST, load_model
from rpnn.weights import resolve_checkpoint


@dataclass(eq=False)
class RegionPredictor:
    """A trained region model on a backend, with what it needs to encode its input.

    Parameters
    ----------
    runner : Runner
        The network on its backend (:func:`rpnn.inference.backends.open_runner`).
    resolution : int, (int, int) or None
        Network input size (``None`` = map size), as in training.
    encoding : str
        Input encoding (``"rgb"`` or ``"channels"``).
    mark_radius : float or None
        Start/goal disk radius in pixels of the network input, as in training (the run's
        ``mark_radius_px``); ``None`` = :func:`rpnn.maps.encoding.default_mark_radius`.
    info : dict
        The checkpoint's run description.
    path : Path or None
        The ``.safetensors`` file the weights came from (``None`` for a model built in
        memory); :func:`rpnn.provenance.stamp` records its SHA-256.
    load_time_s : float
        Time spent loading the checkpoint and making input shapes ready (compiling).
    """

    runner: Runner
    resolution: object = None
    encoding: str = "rgb"
    mark_radius: float | None = None
    info: dict = field(default_factory=dict)
    path: Path | None = None
    load_time_s: float = 0.0

    @classmethod
    def load(cls, checkpoint: str | Path, *, device: str = "cpu", backend: str = "auto",
             precision: str = "auto", threads: int | None = None) -> RegionPredictor:  # fmt: skip
        """Load a ``.safetensors`` checkpoint or a run directory (its ``best``).

        Parameters
        ----------
        checkpoint : str or path
        device : str
            ``"cpu"``, or a torch device (torch backend only).
        backend, precision, threads
            As in :func:`rpnn.inference.backends.open_runner` (``"auto"``: the fastest
            installed backend, reduced precision only where verified).

        Raises
        ------
        CheckpointError
            Missing or corrupt checkpoint.
        BackendError
            An explicit backend or precision that cannot run here.
        """
        t0 = time.perf_counter()
        model, info = load_model(checkpoint, device=device)
        path = Path(checkpoint) / BEST if Path(checkpoint).is_dir() else Path(checkpoint)
        runner = open_runner(model, info, path, backend=backend, precision=precision,
                             threads=threads, device=device)  # fmt: skip
        return cls(
            runner=runner,
            resolution=info.get("resolution"),
            encoding=info.get("encoding", "rgb"),
            mark_radius=(info.get("train") or {}).get("mark_radius_px"),
            info=info,
            path=path,
            load_time_s=time.perf_counter() - t0,
        )

    @property
    def backend(self) -> str:
        """The backend that runs the network (``"torch"``, ``"onnxruntime"``, ``"openvino"``)."""
        return self.runner.backend

    @property
    def precision(self) -> str:
        """``"f32"`` or the reduced precision it runs in (``"bf16"``)."""
        return self.runner.precision

    @property
    def threads(self) -> int:
        return self.runner.threads

    def runtime(self) -> dict:
        """``backend``, ``precision`` and ``threads`` (for JSON output and reports)."""
        return {"backend": self.backend, "precision": self.precision, "threads": self.threads}

    def input_shape(self, map_shape: tuple[int, int], batch: int = 1) -> tuple[int, ...]:
        """The network input ``(B, C, H', W')`` for ``batch`` maps of ``map_shape``."""
        channels = int(self.info.get("model", {}).get("in_channels", 3))
        return (batch, channels, *net_input_shape(map_shape, self.resolution))

    def prepare(self, map_shape: tuple[int, int], batch: int = 1) -> None:
        """Make the backend ready for ``batch`` maps of ``map_shape`` (compile, warm up);
        the time is added to :attr:`load_time_s`. Predicting calls it too; call it first
        to keep that one-off time out of a timed prediction."""
        self.load_time_s += self.runner.prepare(self.input_shape(map_shape, batch))

    def probabilities(self, problems: list[PlanningProblem]) -> np.ndarray:
        """Region probability of each problem at map resolution.

        All problems must share one map shape ``(H, W)``.

        Returns
        -------
        ndarray of shape (n, H, W), float32
            0 on every obstacle cell.
        """
        shapes = {p.map.shape for p in problems}
        if len(shapes) != 1:
            raise ValueError(f"problems in one batch must share a map shape, got {shapes}")
        (map_shape,) = shapes
        self.prepare(map_shape, len(problems))
        net_shape = net_input_shape(map_shape, self.resolution)
        x = np.stack(
            [encode_problem(p, net_shape, self.encoding, self.mark_radius) for p in problems]
        )
        prob = _to_map(self.runner.run(x), map_shape)
        for p, out in zip(problems, prob):
            out[p.map.occupancy] = 0.0
        return prob

    @property
    def label_rule(self) -> str:
        """The label rule the network was trained on (:data:`rpnn.maps.encoding.LABEL_RULES`;
        ``"max"`` for runs from before the rule was recorded)."""
        return str((self.info.get("train") or {}).get("label", "max"))

    @property
    def output_stride(self) -> int:
        """Pixels per output cell of the network: 1 for a per-pixel model, the patch side
        for MPT (whose logits are constant on each patch)."""
        model = self.info.get("model") or {}
        option = _PATCH_OPTION.get(model.get("name"))
        if option is None:
            return 1
        return int((model.get("options") or {}).get(option[0], option[1]))

    def perfect_probabilities(self, occupancy: np.ndarray, region: np.ndarray) -> np.ndarray:
        """What this predictor would return if its network predicted its training label
        exactly: the region resampled to the network's resolution by :attr:`label_rule`
        (for a patch model, then "any region pixel in the patch", as MPT is trained),
        then post-processed as a prediction is. Its score is the *ceiling* of the
        evaluation protocol (:mod:`rpnn.evaluation.regions`).

        Parameters
        ----------
        occupancy, region : ndarray of shape (H, W), bool

        Returns
        -------
        ndarray of shape (H, W), float32
            0 on every obstacle cell.
        """
        occ = np.asarray(occupancy, dtype=bool)
        label = label_at(region, net_input_shape(occ.shape, self.resolution), self.label_rule)
        stride = self.output_stride
        if stride > 1:  # a patch model can only say "the patch": its label is per patch
            h, w = label.shape
            patches = resample_label(label > 0, (h // stride, w // stride))
            label = np.repeat(np.repeat(patches, stride, axis=0), stride, axis=1)
        prob = resize_to_map(label[None], occ.shape)[0].copy()
        prob[occ] = 0.0
        return prob

    def predict(self, problem: PlanningProblem, threshold: float = 0.5) -> np.ndarray:
        """Region mask of one problem, ndarray of shape (H, W), bool."""
        return self.probabilities([problem])[0] >= threshold


#: Model name -> (option, default) of its output stride; ``rpnn.models.mpt`` defines
#: the default (a test checks the two agree).
_PATCH_OPTION = {"mpt": ("patch_size", 8)}


@lru_cache(maxsize=32)
def _bilinear_taps(n_in: int, n_out: int) -> tuple[np.ndarray, ...]:
    """Source indices and weights of 1-D bilinear resampling with half-pixel centres (as
    ``torch.nn.functional.interpolate(mode="bilinear", align_corners=False)``, float32)."""
    scale = np.float32(n_in) / np.float32(n_out)
    src = np.maximum((np.arange(n_out, dtype=np.float32) + np.float32(0.5)) * scale - 0.5, 0)
    src = src.astype(np.float32)
    i0 = np.minimum(src.astype(np.int64), n_in - 1)
    i1 = np.minimum(i0 + 1, n_in - 1)
    w1 = (src - i0).astype(np.float32)
    return i0, i1, np.float32(1) - w1, w1


def _resize(x: np.ndarray, n_out: int, axis: int) -> np.ndarray:
    i0, i1, w0, w1 = _bilinear_taps(x.shape[axis], n_out)
    shape = [1] * x.ndim
    shape[axis] = n_out
    out = np.take(x, i0, axis=axis)
    out *= w0.reshape(shape)
    far = np.take(x, i1, axis=axis)
    far *= w1.reshape(shape)
    out += far
    return out


def _to_map(logits: np.ndarray, map_shape: tuple[int, int]) -> np.ndarray:
    """Probabilities ``(B, H, W)`` float32 from logits ``(B, 1, H', W')``: sigmoid, then
    :func:`resize_to_map`.

    numpy on one thread, on purpose: after a backend's own thread pool has run, torch's
    OpenMP pool waits for cores that pool still holds (measured 4.5 ms instead of 0.15 ms
    on 2 cores; BENCHMARKS.md).
    """
    with np.errstate(over="ignore"):  # exp(89) = inf: probability 0, as it should be
        prob = np.exp(-logits[:, 0])
    prob += 1
    np.reciprocal(prob, out=prob)
    return resize_to_map(prob, map_shape)


def resize_to_map(prob: np.ndarray, map_shape: tuple[int, int]) -> np.ndarray:
    """Bilinear resampling of network-resolution maps to the map (half-pixel centres,
    columns first, as ``torch.nn.functional.interpolate(mode="bilinear")`` does).

    Parameters
    ----------
    prob : ndarray of shape (B, H', W'), float32
    map_shape : (int, int)
        ``(H, W)``.

    Returns
    -------
    ndarray of shape (B, H, W), float32
        ``prob`` itself when the shapes already agree.
    """
    if prob.shape[2] != map_shape[1]:
        prob = _resize(prob, map_shape[1], axis=2)
    if prob.shape[1] != map_shape[0]:
        prob = _resize(prob, map_shape[0], axis=1)
    return prob


def predict_region(
    problem: PlanningProblem,
    checkpoint: RegionPredictor | str | Path | None = None,
    threshold: float = 0.5,
    *,
    backend: str = "auto",
    precision: str = "auto",
    threads: int | None = None,
) -> np.ndarray:
    """Predict the promising region of ``problem``.

    Parameters
    ----------
    problem : PlanningProblem
    checkpoint : RegionPredictor, str, path or None
        Where the weights come from, the one name :func:`rpnn.plan` and
        :func:`load_predictor` use too: a loaded predictor; a ``.safetensors`` file or run
        directory; the name of a bundle (``"rpnn-general"``, ``"rpnn"``, see
        :data:`rpnn.weights.BUNDLED`); or ``None`` for the library's default, the general
        RPNN.
    threshold : float
        Probability at or above which a cell is in the region.
    backend, precision, threads
        How a checkpoint runs (ignored for a loaded predictor): see
        :func:`rpnn.inference.backends.open_runner`.

    Returns
    -------
    mask : ndarray of shape (H, W), bool

    Raises
    ------
    CheckpointError
        If the checkpoint is missing or corrupt, or the named model is not bundled.
    BackendError
        If an explicit backend or precision cannot run here.
    """
    predictor = load_predictor(checkpoint, backend=backend, precision=precision, threads=threads)
    return predictor.predict(problem, threshold)


def load_predictor(checkpoint: RegionPredictor | str | Path | None = None, model: str = "rpnn",
                   *, backend: str = "auto", precision: str = "auto",
                   threads: int | None = None) -> RegionPredictor:  # fmt: skip
    """A loaded predictor for ``checkpoint`` (as in :func:`resolve_checkpoint`; a loaded
    predictor is returned as it is) on a backend (as in
    :func:`rpnn.inference.backends.open_runner`), cached per file, modification time,
    backend, precision and thread count in this process, so repeated calls do not
    reload. ``model`` is the architecture whose bundled checkpoint ``None`` stands for.

    Raises
    ------
    CheckpointError
        If the checkpoint is missing or corrupt (errors are not cached).
    BackendError
        If an explicit backend or precision cannot run here.
    """
    if isinstance(checkpoint, RegionPredictor):
        return checkpoint
    path = resolve_checkpoint(checkpoint, model).resolve()
    stamp = path.stat().st_mtime_ns if path.exists() else -1
    return _cached_predictor(str(path), stamp, backend, precision, requested_threads(threads))


@lru_cache(maxsize=8)
def _cached_predictor(path: str, mtime_ns: int, backend: str, precision: str,
                      threads: int | None) -> RegionPredictor:  # fmt: skip
    return RegionPredictor.load(path, backend=backend, precision=precision, threads=threads)


#: Forget every cached predictor (e.g. after replacing a checkpoint in place in a test).
load_predictor.cache_clear = _cached_predictor.cache_clear  # type: ignore[attr-defined]

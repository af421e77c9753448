"""Region prediction with a trained model: from a problem to a region mask.

The network runs at its training resolution (e.g. 128 px for 256-cell maps; other map
shapes keep their aspect ratio, each side rounded to a multiple of
:data:`rpnn.maps.encoding.NET_MULTIPLE` so every model accepts it); its probability map
is upsampled bilinearly to the map and thresholded at 0.5 (docs/architecture.md).
Model loading, inference and planning are timed separately by the callers.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from rpnn.maps.encoding import encode_input, net_input_shape
from rpnn.maps.grid import PlanningProblem
from rpnn.models.checkpoint import load_model


@dataclass(eq=False)
class RegionPredictor:
    """A trained region model with what it needs to encode its input.

    Parameters
    ----------
    model : torch.nn.Module
        Returns a :class:`rpnn.models.SegOutput`.
    resolution : int, (int, int) or None
        Network input size (``None`` = map size), as in training.
    encoding : str
        Input encoding (``"rgb"`` or ``"channels"``).
    info : dict
        The checkpoint's run description.
    load_time_s : float
        Time it took to load the checkpoint.
    """

    model: torch.nn.Module
    resolution: object = None
    encoding: str = "rgb"
    info: dict = field(default_factory=dict)
    load_time_s: float = 0.0

    @classmethod
    def load(cls, checkpoint: str | Path, *, device: str = "cpu") -> RegionPredictor:
        """Load a ``.safetensors`` checkpoint or a run directory (its ``best``)."""
        t0 = time.perf_counter()
        model, info = load_model(checkpoint, device=device)
        return cls(
            model=model,
            resolution=info.get("resolution"),
            encoding=info.get("encoding", "rgb"),
            info=info,
            load_time_s=time.perf_counter() - t0,
        )

    @torch.inference_mode()
    def probabilities(self, problems: list[PlanningProblem]) -> np.ndarray:
        """Region probability of each problem at map resolution.

        All problems must share one map shape ``(H, W)``.

        Returns
        -------
        ndarray of shape (n, H, W), float32
        """
        shapes = {p.map.shape for p in problems}
        if len(shapes) != 1:
            raise ValueError(f"problems in one batch must share a map shape, got {shapes}")
        (map_shape,) = shapes
        net_shape = net_input_shape(map_shape, self.resolution)
        x = np.stack(
            [
                encode_input(p.map.occupancy, p.start, p.goal, net_shape, self.encoding)
                for p in problems
            ]
        )
        device = next(self.model.parameters()).device
        logits = self.model(torch.from_numpy(x).to(device)).logits
        prob = torch.sigmoid(logits.float())
        if tuple(prob.shape[-2:]) != tuple(map_shape):
            prob = F.interpolate(prob, size=map_shape, mode="bilinear", align_corners=False)
        return prob[:, 0].cpu().numpy()

    def predict(self, problem: PlanningProblem, threshold: float = 0.5) -> np.ndarray:
        """Region mask of one problem, ndarray of shape (H, W), bool."""
        return self.probabilities([problem])[0] >= threshold


def predict_region(
    problem: PlanningProblem,
    model: RegionPredictor | str | Path | None = None,
    threshold: float = 0.5,
) -> np.ndarray:
    """Predict the promising region of ``problem``.

    Parameters
    ----------
    problem : PlanningProblem
    model : RegionPredictor, str, path or None
        A loaded predictor; a checkpoint (``.safetensors`` or run directory); the name of
        a bundled model (``"rpnn"``, see :data:`rpnn.weights.BUNDLED`); or ``None`` for
        the bundled RPNN.
    threshold : float
        Probability at or above which a cell is in the region.

    Returns
    -------
    mask : ndarray of shape (H, W), bool

    Raises
    ------
    CheckpointError
        If the checkpoint is missing or corrupt, or the named model is not bundled.
    """
    if not isinstance(model, RegionPredictor):
        model = load_predictor(model)
    return model.predict(problem, threshold)


def load_predictor(checkpoint: str | Path | None = None, model: str = "rpnn") -> RegionPredictor:
    """A loaded predictor for ``checkpoint`` (as in :func:`resolve_checkpoint`), cached per
    file and modification time in this process, so repeated calls do not reload.

    Raises
    ------
    CheckpointError
        If the checkpoint is missing or corrupt (errors are not cached).
    """
    path = resolve_checkpoint(checkpoint, model).resolve()
    stamp = path.stat().st_mtime_ns if path.exists() else -1
    return _cached_predictor(str(path), stamp)


@lru_cache(maxsize=8)
def _cached_predictor(path: str, mtime_ns: int) -> RegionPredictor:
    return RegionPredictor.load(path)


#: Forget every cached predictor (e.g. after replacing a checkpoint in place in a test).
load_predictor.cache_clear = _cached_predictor.cache_clear  # type: ignore[attr-defined]


def resolve_checkpoint(checkpoint: str | Path | None, model: str = "rpnn") -> Path:
    """Where to load weights from: ``checkpoint``, or a bundled model's file.

    Parameters
    ----------
    checkpoint : str, path or None
        A ``.safetensors`` file or run directory; a model name (``"rpnn"``, ``"unet"``,
        ``"need"``, ``"mpt"``) that is not an existing path means that model's bundled
        checkpoint; ``None`` means the bundled checkpoint of ``model``.
    model : str
        Model whose bundled checkpoint ``None`` stands for.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    CheckpointError
        If a bundled checkpoint is asked for that does not ship (the message lists those
        that do).
    """
    from rpnn.models.registry import MODELS
    from rpnn.weights import bundled_checkpoint

    if checkpoint is None:
        return bundled_checkpoint(model)
    if isinstance(checkpoint, str) and checkpoint in MODELS and not Path(checkpoint).exists():
        return bundled_checkpoint(checkpoint)
    return Path(checkpoint)

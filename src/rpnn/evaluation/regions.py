"""Region-prediction quality: the code path of ``rpnn evaluate`` and Tables 1-3.

:func:`iter_region_metrics` predicts a batch of problems at map resolution (the network's
output upsampled, thresholded) and scores each sample with
:func:`rpnn.training.metrics.evaluate_sample`; :func:`evaluate_split` summarises those rows
over a dataset split with :func:`rpnn.training.metrics.summarise`, and
:func:`evaluate_checkpoint` does so for a checkpoint file (``rpnn evaluate``).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

__all__ = ["RegionEvaluation", "evaluate_checkpoint", "evaluate_split", "iter_region_metrics"]


def iter_region_metrics(ds, predictor, indices: Sequence[int], *, batch: int = 16,
                        threshold: float = 0.5) -> Iterator[tuple[object, dict]]:  # fmt: skip
    """Yield ``(sample, metrics)`` for every index, predicting ``batch`` maps at a time.

    Parameters
    ----------
    ds : rpnn.data.CempDataset
    predictor : rpnn.inference.RegionPredictor
    indices : sequence of int
        Dataset indices.
    batch : int
        Maps per forward pass.
    threshold : float
        Probability at or above which a cell is in the region.

    Yields
    ------
    sample : rpnn.data.Sample
    metrics : dict
        ``dice, iou, precision, recall, path_coverage`` (float) and ``connectivity``
        (bool), at map resolution.
    """
    from rpnn.training.metrics import evaluate_sample

    for lo in range(0, len(indices), batch):
        samples = [ds[int(i)] for i in indices[lo : lo + batch]]
        probs = predictor.probabilities([s.problem() for s in samples])
        for s, prob in zip(samples, probs):
            m = evaluate_sample(
                prob >= threshold, s.region, s.occupancy, s.path_xy, s.start_xy, s.goal_xy
            )
            yield s, m


def evaluate_split(data, predictor, split: str = "test", *, batch: int = 16,
                   limit: int | None = None, threshold: float = 0.5,
                   progress: bool = True) -> dict:  # fmt: skip
    """Region metrics of ``predictor`` over a dataset split.

    Parameters
    ----------
    data : path or rpnn.data.CempDataset
        The dataset.
    predictor : rpnn.inference.RegionPredictor
    split : {"train", "val", "test"}
    batch : int
        Maps per forward pass.
    limit : int, optional
        Evaluate only the split's first ``limit`` samples.
    threshold : float
        Probability at or above which a cell is in the region.
    progress : bool
        Show a progress bar.

    Returns
    -------
    dict
        :func:`rpnn.training.metrics.summarise` of the per-sample metrics: ``count``,
        ``dice_mean``, ``dice_std``, ``iou``, ``precision``, ``recall``,
        ``path_coverage``, ``connectivity``.
    """
    from tqdm.auto import tqdm

    from rpnn.data.reader import CempDataset
    from rpnn.training.metrics import summarise

    ds = data if isinstance(data, CempDataset) else CempDataset(data)
    indices = ds.split_indices(split)[:limit]
    rows = []
    with tqdm(total=len(indices), unit="map", disable=not progress, desc="evaluate") as bar:
        for _, metrics in iter_region_metrics(ds, predictor, indices, batch=batch,
                                              threshold=threshold):  # fmt: skip
            rows.append(metrics)
            bar.update(1)
    return summarise(rows)


@dataclass(frozen=True)
class RegionEvaluation:
    """The region metrics of one checkpoint over one dataset split.

    Attributes
    ----------
    split : str
    checkpoint : str
        The checkpoint as given (file or run directory).
    model : dict
        The checkpoint's model config (``name``, ``width``, ``variant``, ...).
    resolution : int
        The network's input side in pixels.
    metrics : dict
        :func:`evaluate_split`'s summary.
    """

    split: str
    checkpoint: str
    model: dict
    resolution: int
    metrics: dict

    def to_dict(self) -> dict:
        """The metrics, then ``split``, ``checkpoint`` and ``model`` (``rpnn evaluate --json``)."""
        return {**self.metrics, "split": self.split, "checkpoint": self.checkpoint,
                "model": self.model}  # fmt: skip


def evaluate_checkpoint(data, checkpoint: str | Path, split: str = "test", *, batch: int = 16,
                        limit: int | None = None, threshold: float = 0.5,
                        progress: bool = True) -> RegionEvaluation:  # fmt: skip
    """Load a checkpoint and evaluate it over a split (:func:`evaluate_split`).

    Raises
    ------
    rpnn.errors.CheckpointError
        The checkpoint is missing or unreadable.
    rpnn.errors.DatasetError
        ``data`` is not a finished dataset, or ``split`` is unknown.
    """
    from rpnn.inference import RegionPredictor

    predictor = RegionPredictor.load(checkpoint)
    metrics = evaluate_split(data, predictor, split, batch=batch, limit=limit,
                             threshold=threshold, progress=progress)  # fmt: skip
    return RegionEvaluation(split=split, checkpoint=str(checkpoint),
                            model=predictor.info["model"], resolution=predictor.resolution,
                            metrics=metrics)  # fmt: skip

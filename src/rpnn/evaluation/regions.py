"""Region-prediction metrics per sample: the code path of ``rpnn evaluate``.

:func:`iter_region_metrics` predicts a batch of problems at map resolution (the network's
output upsampled, thresholded) and scores each sample with
:func:`rpnn.training.metrics.evaluate_sample`; ``rpnn evaluate`` summarises the same rows
with :func:`rpnn.training.metrics.summarise`.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

__all__ = ["iter_region_metrics"]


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

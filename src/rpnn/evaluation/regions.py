"""Region-prediction quality: the code path of ``rpnn evaluate`` and Tables 1-3.

:func:`iter_region_metrics` predicts a batch of problems at map resolution (the network's
output upsampled, set to 0 on obstacles, thresholded) and scores each sample with
:func:`rpnn.metrics.evaluate_sample` on free space (the label holds free cells
only), beside the *ceiling*: the same scores for the prediction a perfect network would
make (its training label, resampled and post-processed like a prediction; issue #15).
:func:`evaluate_split` summarises those rows over a dataset split with
:func:`rpnn.metrics.summarise`, and
:func:`evaluate_checkpoint` does so for a checkpoint file (``rpnn evaluate``) on any
inference backend. :func:`compare_backends` measures how far each backend and precision
is from the torch float32 reference (mask agreement, Dice): the accuracy rule of
:mod:`rpnn.inference.precision`.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "CEILING_METRICS",
    "BackendAgreement",
    "RegionEvaluation",
    "compare_backends",
    "evaluate_checkpoint",
    "evaluate_split",
    "iter_region_metrics",
]

#: The metrics scored for the ceiling (a perfect network's prediction) beside each score.
CEILING_METRICS = ("dice", "iou", "precision", "recall")


def iter_region_metrics(ds, predictor, indices: Sequence[int], *, batch: int = 16,
                        threshold: float = 0.5,
                        ceiling: bool = True) -> Iterator[tuple[object, dict]]:  # fmt: skip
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
    ceiling : bool
        Also score the prediction a perfect network would make
        (:meth:`rpnn.inference.RegionPredictor.perfect_probabilities`): ``ceiling_dice``,
        ``ceiling_iou``, ``ceiling_precision``, ``ceiling_recall``.

    Yields
    ------
    sample : rpnn.data.Sample
    metrics : dict
        ``dice, iou, precision, recall, path_coverage`` (float) and ``connectivity``
        (bool), at map resolution on free space (predictions are 0 on obstacles, labels
        hold free cells only), and the ceiling's scores.
    """
    from rpnn.metrics import METRICS, evaluate_sample

    for lo in range(0, len(indices), batch):
        samples = [ds[int(i)] for i in indices[lo : lo + batch]]
        probs = predictor.probabilities([s.problem() for s in samples])
        for s, prob in zip(samples, probs):
            m = evaluate_sample(
                prob >= threshold, s.region, s.occupancy, s.route_xy(), s.start_xy, s.goal_xy
            )
            if ceiling:
                perfect = predictor.perfect_probabilities(s.occupancy, s.region) >= threshold
                for key in CEILING_METRICS:
                    m[f"ceiling_{key}"] = METRICS[key](perfect, s.region)
            yield s, m


def evaluate_split(data, predictor, split: str = "test", *, batch: int = 16,
                   limit: int | None = None, threshold: float = 0.5,
                   progress: bool = True, by_family: bool = False) -> dict:  # fmt: skip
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
    by_family : bool
        Add ``by_family``: the same summary for each map family of the split.

    Returns
    -------
    dict
        :func:`rpnn.metrics.summarise` of the per-sample metrics: ``count``,
        ``dice_mean``, ``dice_std``, ``iou``, ``precision``, ``recall``,
        ``path_coverage``, ``connectivity`` and the ``ceiling_*`` scores.
    """
    from tqdm.auto import tqdm

    from rpnn.data.reader import CempDataset
    from rpnn.metrics import summarise

    ds = data if isinstance(data, CempDataset) else CempDataset(data)
    indices = ds.split_indices(split)[:limit]
    rows, families = [], []
    with tqdm(total=len(indices), unit="map", disable=not progress, desc="evaluate") as bar:
        for sample, metrics in iter_region_metrics(ds, predictor, indices, batch=batch,
                                                   threshold=threshold):  # fmt: skip
            rows.append(metrics)
            families.append(sample.family)
            bar.update(1)
    out = summarise(rows)
    if by_family:
        out["by_family"] = {
            f: summarise([r for r, g in zip(rows, families) if g == f])
            for f in sorted(set(families))
        }
    return out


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
    runtime : dict
        ``backend``, ``precision`` and ``threads`` the network ran with.
    """

    split: str
    checkpoint: str
    model: dict
    resolution: int
    metrics: dict
    runtime: dict

    def to_dict(self) -> dict:
        """The metrics, then ``split``, ``checkpoint``, ``model`` and ``inference`` (the
        runtime: ``backend``, ``precision``, ``threads``) (``rpnn evaluate --json``)."""
        return {**self.metrics, "split": self.split, "checkpoint": self.checkpoint,
                "model": self.model, "inference": dict(self.runtime)}  # fmt: skip


def evaluate_checkpoint(data, checkpoint: str | Path, split: str = "test", *, batch: int = 16,
                        limit: int | None = None, threshold: float = 0.5,
                        progress: bool = True, backend: str = "auto", precision: str = "auto",
                        threads: int | None = None,
                        by_family: bool = False) -> RegionEvaluation:  # fmt: skip
    """Load a checkpoint (a file, a run directory or a bundled model's name) and evaluate
    it over a split (:func:`evaluate_split`).

    ``backend``, ``precision`` and ``threads`` choose how the network runs
    (:func:`rpnn.inference.backends.open_runner`); ``by_family`` adds a summary per map
    family (:func:`evaluate_split`).

    Raises
    ------
    rpnn.errors.CheckpointError
        The checkpoint is missing or unreadable.
    rpnn.errors.DatasetError
        ``data`` is not a finished dataset, or ``split`` is unknown.
    rpnn.errors.BackendError
        An explicit backend or precision that cannot run here.
    """
    from rpnn.inference import RegionPredictor, resolve_checkpoint

    predictor = RegionPredictor.load(resolve_checkpoint(checkpoint), backend=backend,
                                     precision=precision, threads=threads)  # fmt: skip
    metrics = evaluate_split(data, predictor, split, batch=batch, limit=limit,
                             threshold=threshold, progress=progress,
                             by_family=by_family)  # fmt: skip
    return RegionEvaluation(split=split, checkpoint=str(checkpoint),
                            model=predictor.info["model"], resolution=predictor.resolution,
                            metrics=metrics, runtime=predictor.runtime())  # fmt: skip


@dataclass(frozen=True)
class BackendAgreement:
    """How one backend and precision compares with torch float32 over a split.

    Attributes
    ----------
    backend, precision : str
        What ran (after ``auto`` was resolved).
    count : int
        Maps compared.
    mask_agreement : float
        Share of all pixels whose thresholded mask equals the reference's.
    min_map_agreement : float
        The lowest per-map share.
    dice, dice_reference : float
        Mean test Dice against the ground truth, of this run and of torch float32.
    passes : bool
        :func:`rpnn.inference.precision.meets_rule` of the two numbers above.
    """

    backend: str
    precision: str
    count: int
    mask_agreement: float
    min_map_agreement: float
    dice: float
    dice_reference: float
    passes: bool

    @property
    def dice_delta(self) -> float:
        """``dice - dice_reference`` (a fraction; 0.002 = 0.2 points)."""
        return self.dice - self.dice_reference


def compare_backends(data, checkpoint: str | Path, runs: Sequence[tuple[str, str]],
                     split: str = "test", *, batch: int = 16, limit: int | None = None,
                     threshold: float = 0.5, threads: int | None = None,
                     progress: bool = True) -> list[BackendAgreement]:  # fmt: skip
    """Mask agreement and Dice of each ``(backend, precision)`` against torch float32.

    Parameters
    ----------
    data : path or rpnn.data.CempDataset
    checkpoint : str or path
    runs : sequence of (str, str)
        E.g. ``[("openvino", "bf16"), ("onnxruntime", "f32")]``.
    split, batch, limit, threshold, progress
        As in :func:`evaluate_split`.
    threads : int, optional
        Threads of every backend.

    Returns
    -------
    list of BackendAgreement
        One per run, in order.

    Raises
    ------
    rpnn.errors.BackendError
        A run whose backend or precision cannot run here.
    """
    import numpy as np
    from tqdm.auto import tqdm

    from rpnn.data.reader import CempDataset
    from rpnn.inference import RegionPredictor
    from rpnn.inference.precision import meets_rule
    from rpnn.metrics import dice

    ds = data if isinstance(data, CempDataset) else CempDataset(data)
    indices = ds.split_indices(split)[:limit]
    load = RegionPredictor.load
    reference = load(checkpoint, backend="torch", precision="f32", threads=threads)
    preds = [load(checkpoint, backend=b, precision=p, threads=threads) for b, p in runs]
    same = np.zeros((len(preds), len(indices)))  # pixels equal to the reference, per map
    pixels = np.zeros(len(indices))
    dices = np.zeros((len(preds) + 1, len(indices)))  # the last row: the reference
    with tqdm(total=len(indices), unit="map", disable=not progress, desc="compare") as bar:
        for lo in range(0, len(indices), batch):
            samples = [ds[int(i)] for i in indices[lo : lo + batch]]
            problems = [s.problem() for s in samples]
            ref = reference.probabilities(problems) >= threshold
            cols = slice(lo, lo + len(samples))
            pixels[cols] = ref[0].size
            dices[-1, cols] = [dice(m, s.region) for m, s in zip(ref, samples)]
            for k, pred in enumerate(preds):
                masks = pred.probabilities(problems) >= threshold
                same[k, cols] = (masks == ref).sum(axis=(1, 2))
                dices[k, cols] = [dice(m, s.region) for m, s in zip(masks, samples)]
            bar.update(len(samples))
    out = []
    for k, pred in enumerate(preds):
        agreement = float(same[k].sum() / pixels.sum())
        d, d_ref = float(dices[k].mean()), float(dices[-1].mean())
        out.append(BackendAgreement(
            backend=pred.backend, precision=pred.precision, count=len(indices),
            mask_agreement=agreement, min_map_agreement=float((same[k] / pixels).min()),
            dice=d, dice_reference=d_ref, passes=meets_rule(agreement, d - d_ref),
        ))  # fmt: skip
    return out

"""Region-prediction metrics at map resolution (numpy; used by training's validation and by
``rpnn evaluate`` and the experiments, so it lives below both).

Masks are bool arrays of shape ``(H, W)`` indexed ``[row, col]`` (docs/architecture.md);
points are ``(x, y)`` floats in cell units, cell ``(r, c)`` being the closed square
``[c, c+1] x [r, r+1]``.

Overlap metrics
    :func:`dice` (the paper's metric), :func:`iou`, :func:`precision`, :func:`recall`.
    **Empty-mask convention**: when a metric's denominator is 0 it is ``1.0`` if *both*
    masks are empty (perfect agreement) and ``0.0`` otherwise. So ``dice`` and ``iou``
    of two empty masks are 1, ``precision`` of an empty prediction is 1 only for an
    empty target, ``recall`` for an empty target is 1 only for an empty prediction: an
    empty prediction never scores well against a real region.
Planning metrics
    :func:`path_coverage`: the share of the optimal path's *length* inside the predicted
    region, by exact clipping of every segment against the grid cells it crosses; a
    piece running along a cell edge counts as inside when the cell on either side is
    predicted (so a path along a wall is covered by the free cell next to it).
    :func:`connectivity`: whether the predicted free cells, 4-connected, join a cell
    holding the start to a cell holding the goal. Diagonal neighbours are not joined:
    crossing at a corner is forbidden when the other two cells are obstacles (a pinch
    point, docs/architecture.md) and runs outside the region otherwise.
Aggregation
    :func:`evaluate_sample` computes all of them for one sample; :func:`summarise` turns
    per-sample dicts into the keys ``rpnn evaluate --json`` prints.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np

from rpnn.geometry.cells import cells_connect, point_cells

__all__ = [
    "METRICS",
    "connectivity",
    "dice",
    "evaluate_sample",
    "iou",
    "path_coverage",
    "precision",
    "recall",
    "summarise",
]


def _masks(pred, target) -> tuple[np.ndarray, np.ndarray]:
    p = np.asarray(pred, dtype=bool)
    t = np.asarray(target, dtype=bool)
    if p.shape != t.shape:
        raise ValueError(f"pred and target shapes differ: {p.shape} vs {t.shape}")
    return p, t


def _ratio(num: int, den: int, both_empty: bool) -> float:
    if den == 0:
        return 1.0 if both_empty else 0.0
    return num / den


def dice(pred, target) -> float:
    """Dice coefficient ``2 |P ∩ T| / (|P| + |T|)``; 1 for two empty masks.

    Parameters
    ----------
    pred, target : array_like of shape (H, W), bool

    Returns
    -------
    float in [0, 1]

    Examples
    --------
    >>> import numpy as np
    >>> dice(np.array([[1, 1, 0, 0]], bool), np.array([[0, 1, 1, 0]], bool))
    0.5
    """
    p, t = _masks(pred, target)
    inter = int(np.count_nonzero(p & t))
    den = int(np.count_nonzero(p)) + int(np.count_nonzero(t))
    return _ratio(2 * inter, den, den == 0)


def iou(pred, target) -> float:
    """Intersection over union ``|P ∩ T| / |P ∪ T|``; 1 for two empty masks."""
    p, t = _masks(pred, target)
    union = int(np.count_nonzero(p | t))
    return _ratio(int(np.count_nonzero(p & t)), union, union == 0)


def precision(pred, target) -> float:
    """``|P ∩ T| / |P|``; for an empty prediction 1 if the target is empty too, else 0."""
    p, t = _masks(pred, target)
    n = int(np.count_nonzero(p))
    return _ratio(int(np.count_nonzero(p & t)), n, not t.any())


def recall(pred, target) -> float:
    """``|P ∩ T| / |T|``; for an empty target 1 if the prediction is empty too, else 0."""
    p, t = _masks(pred, target)
    n = int(np.count_nonzero(t))
    return _ratio(int(np.count_nonzero(p & t)), n, not p.any())


METRICS = {"dice": dice, "iou": iou, "precision": precision, "recall": recall}
"""The mask-overlap metrics by name: ``metric(pred (H, W) bool, target (H, W) bool) -> float``."""


def _cell(mask: np.ndarray, r, c) -> np.ndarray:
    """``mask[r, c]`` with ``False`` outside the map (vectorised over ``r``, ``c``)."""
    r = np.asarray(r, dtype=np.int64)
    c = np.asarray(c, dtype=np.int64)
    h, w = mask.shape
    ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
    out = np.zeros(np.broadcast(r, c).shape, dtype=bool)
    out[ok] = mask[np.broadcast_to(r, out.shape)[ok], np.broadcast_to(c, out.shape)[ok]]
    return out


def _inside_length(mask: np.ndarray, x0: float, y0: float, x1: float, y1: float) -> float:
    """Length of the segment ``(x0, y0) - (x1, y1)`` lying in cells where ``mask`` is True."""
    dx, dy = x1 - x0, y1 - y0
    length = math.hypot(dx, dy)
    if length == 0.0:
        return 0.0
    ts = [np.array([0.0, 1.0])]
    if dx != 0.0:
        ks = np.arange(math.ceil(min(x0, x1)), math.floor(max(x0, x1)) + 1, dtype=np.float64)
        ts.append((ks - x0) / dx)
    if dy != 0.0:
        ks = np.arange(math.ceil(min(y0, y1)), math.floor(max(y0, y1)) + 1, dtype=np.float64)
        ts.append((ks - y0) / dy)
    t = np.unique(np.clip(np.concatenate(ts), 0.0, 1.0))
    tm = 0.5 * (t[:-1] + t[1:])
    pieces = np.diff(t) * length
    xm = x0 + tm * dx
    ym = y0 + tm * dy
    if dx == 0.0 and x0 == math.floor(x0):  # along a vertical grid line
        r = np.floor(ym).astype(np.int64)
        c = int(x0)
        inside = _cell(mask, r, c - 1) | _cell(mask, r, c)
    elif dy == 0.0 and y0 == math.floor(y0):  # along a horizontal grid line
        r = int(y0)
        c = np.floor(xm).astype(np.int64)
        inside = _cell(mask, r - 1, c) | _cell(mask, r, c)
    else:  # every open piece lies inside one cell
        inside = _cell(mask, np.floor(ym).astype(np.int64), np.floor(xm).astype(np.int64))
    if inside.all():  # exact for fully covered segments (no rounding of the pieces)
        return length
    return float(pieces[inside].sum())


def path_coverage(pred_mask, path_xy) -> float:
    """Share of the path's length inside the predicted region.

    Every segment is cut at its crossings with the grid lines; each open piece lies in
    one cell (counted when that cell is predicted) or runs along one cell edge (counted
    when either cell beside it is predicted). Cells outside the map count as not
    predicted.

    Parameters
    ----------
    pred_mask : array_like of shape (H, W), bool
        Predicted region at map resolution.
    path_xy : array_like of shape (N, 2), float
        Path vertices ``(x, y)`` in cell units (e.g. the oracle's optimal path).

    Returns
    -------
    float in [0, 1]
        Inside length / total length. For a path of zero length: 1.0 if a cell holding
        its point is predicted, else 0.0.

    Examples
    --------
    >>> import numpy as np
    >>> m = np.array([[True, False]])
    >>> path_coverage(m, [[0.0, 0.5], [2.0, 0.5]])
    0.5
    >>> path_coverage(m, [[1.0, 0.0], [1.0, 1.0]])  # on the edge between the cells
    1.0
    """
    mask = np.asarray(pred_mask, dtype=bool)
    if mask.ndim != 2:
        raise ValueError(f"pred_mask must have shape (H, W), got {mask.shape}")
    path = np.asarray(path_xy, dtype=np.float64)
    if path.ndim != 2 or path.shape[1] != 2 or len(path) == 0:
        raise ValueError(f"path_xy must have shape (N, 2) with N >= 1, got {path.shape}")
    if not np.isfinite(path).all():
        raise ValueError("path_xy has non-finite coordinates")
    total = 0.0
    inside = 0.0
    for (x0, y0), (x1, y1) in zip(path[:-1], path[1:]):
        total += math.hypot(x1 - x0, y1 - y0)
        inside += _inside_length(mask, float(x0), float(y0), float(x1), float(y1))
    if total == 0.0:
        x, y = float(path[0, 0]), float(path[0, 1])
        return 1.0 if any(mask[r, c] for r, c in point_cells(mask.shape, x, y)) else 0.0
    return min(1.0, inside / total)


def connectivity(pred_mask, occupancy, start_xy, goal_xy) -> bool:
    """Whether the predicted free cells join the start to the goal.

    The free predicted cells (``pred_mask & ~occupancy``) are labelled 4-connected; two
    cells sharing an edge are joined (their shared edge is free), diagonal neighbours are
    not (a pinch point when the other two cells are obstacles, outside the region
    otherwise). The start (goal) touches every free predicted cell whose closed square
    holds it (up to four for a point on a grid line or grid point).

    Parameters
    ----------
    pred_mask : array_like of shape (H, W), bool
    occupancy : array_like of shape (H, W), bool
        ``True`` = obstacle.
    start_xy, goal_xy : (x, y) float

    Returns
    -------
    bool
        ``True`` when some start cell and some goal cell lie in one component; ``False``
        if the region misses the start's or the goal's cells.

    Examples
    --------
    >>> import numpy as np
    >>> occ = np.zeros((3, 3), bool)
    >>> corridor = np.array([[1, 1, 1], [0, 0, 0], [0, 0, 0]], bool)
    >>> connectivity(corridor, occ, (0.5, 0.5), (2.5, 0.5))
    True
    >>> connectivity(corridor, occ, (0.5, 0.5), (2.5, 2.5))
    False
    """
    pred = np.asarray(pred_mask, dtype=bool)
    occ = np.asarray(occupancy, dtype=bool)
    if pred.ndim != 2 or pred.shape != occ.shape:
        raise ValueError(f"pred_mask {pred.shape} and occupancy {occ.shape} must be equal (H, W)")
    h, w = pred.shape
    for name, (x, y) in (("start_xy", start_xy), ("goal_xy", goal_xy)):
        if not (0.0 <= x <= w and 0.0 <= y <= h):
            raise ValueError(f"{name} = ({x}, {y}) is outside the map [0, {w}] x [0, {h}]")
    return cells_connect(pred & ~occ, start_xy, goal_xy)


def evaluate_sample(pred_mask, target_mask, occupancy, path_xy, start_xy, goal_xy) -> dict:
    """Every metric of one sample, at map resolution.

    Parameters
    ----------
    pred_mask, target_mask, occupancy : array_like of shape (H, W), bool
    path_xy : array_like of shape (N, 2), float
        The optimal path.
    start_xy, goal_xy : (x, y) float

    Returns
    -------
    dict
        ``dice``, ``iou``, ``precision``, ``recall``, ``path_coverage`` (floats) and
        ``connectivity`` (bool): the input of :func:`summarise`.
    """
    return {
        "dice": dice(pred_mask, target_mask),
        "iou": iou(pred_mask, target_mask),
        "precision": precision(pred_mask, target_mask),
        "recall": recall(pred_mask, target_mask),
        "path_coverage": path_coverage(pred_mask, path_xy),
        "connectivity": connectivity(pred_mask, occupancy, start_xy, goal_xy),
    }


_MEANS = ("iou", "precision", "recall", "path_coverage", "connectivity")


def summarise(samples: Iterable[Mapping]) -> dict:
    """Aggregate per-sample metrics (:func:`evaluate_sample` dicts).

    Parameters
    ----------
    samples : iterable of mapping
        Each with some of ``dice``, ``iou``, ``precision``, ``recall``,
        ``path_coverage``, ``connectivity``.

    Returns
    -------
    dict
        ``dice_mean``, ``dice_std`` (population std, ``ddof = 0``), the means of
        ``iou``, ``precision``, ``recall``, ``path_coverage``, ``connectivity`` (the
        share of connected samples), all fractions in ``[0, 1]``, and ``count``. A key
        no sample has (or ``count = 0``) gives ``nan``. Where samples carry
        ``ceiling_<metric>`` (the score of a perfect prediction), its mean too.

    Examples
    --------
    >>> s = summarise([{"dice": 1.0, "connectivity": True}, {"dice": 0.5, "connectivity": False}])
    >>> s["dice_mean"], s["dice_std"], s["connectivity"], s["count"]
    (0.75, 0.25, 0.5, 2)
    """
    rows = list(samples)

    def values(key: str) -> np.ndarray:
        return np.array([float(r[key]) for r in rows if key in r], dtype=np.float64)

    def mean(v: np.ndarray) -> float:
        return float(v.mean()) if v.size else float("nan")

    d = values("dice")
    out = {"dice_mean": mean(d), "dice_std": float(d.std()) if d.size else float("nan")}
    for key in _MEANS:
        out[key] = mean(values(key))
    for key in METRICS:  # a perfect prediction's scores, where they were computed
        if any(f"ceiling_{key}" in r for r in rows):
            out[f"ceiling_{key}"] = mean(values(f"ceiling_{key}"))
    out["count"] = len(rows)
    return out

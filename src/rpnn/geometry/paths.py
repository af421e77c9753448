"""Polyline measures in cell units."""

from __future__ import annotations

import numpy as np


def path_length(path_xy) -> float:
    """Euclidean length of a polyline.

    Parameters
    ----------
    path_xy : array_like of shape (N, 2), float
        Vertices ``(x, y)`` in cell units; fewer than two vertices have length 0.

    Returns
    -------
    float

    Examples
    --------
    >>> path_length([[0, 0], [3, 4], [3, 5]]), path_length([[1, 1]])
    (6.0, 0.0)
    """
    path = np.asarray(path_xy, dtype=np.float64).reshape(-1, 2)
    return float(np.hypot(*np.diff(path, axis=0).T).sum()) if len(path) > 1 else 0.0

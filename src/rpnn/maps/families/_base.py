"""The family contract: shape checks, one connected free space, and the acceptance loop.

:func:`_family` turns a raw builder ``build(h, w, rng, **params)`` into a family
``family(shape, rng, **params)`` that redraws until the map is acceptable (see
:mod:`rpnn.maps.families`; ``@_family(free_range=(lo, hi))`` gives a family its own
free-fraction bounds); :func:`_oriented` lets a builder of horizontal structures
draw vertical ones half the time.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable

import numpy as np
from scipy import ndimage

from rpnn.errors import InvalidMapError

__all__ = ["MIN_SIDE", "Family", "connect_free_space"]

MIN_SIDE = 32
"""Smallest map side a family accepts."""

_MAX_ATTEMPTS = 25
_MIN_LARGEST_SHARE = 0.8
_FREE_RANGE = (0.35, 0.9)

Family = Callable[..., np.ndarray]


def _check_shape(shape) -> tuple[int, int]:
    try:
        h, w = (int(v) for v in shape)
    except (TypeError, ValueError):
        raise InvalidMapError(f"shape must be two integers (H, W), got {shape!r}") from None
    if h < MIN_SIDE or w < MIN_SIDE:
        raise InvalidMapError(
            f"map families need H, W >= {MIN_SIDE}, got shape ({h}, {w}); use a larger map"
        )
    return h, w


def connect_free_space(occupancy: np.ndarray) -> tuple[np.ndarray, float]:
    """Keep the largest 4-connected free component and fill every other one.

    Parameters
    ----------
    occupancy : ndarray of shape (H, W), bool
        ``True`` = obstacle. Not modified.

    Returns
    -------
    occupancy : ndarray of shape (H, W), bool
        The grid with every free cell outside the largest component made an obstacle.
    largest_share : float
        Share of the input's free cells that lie in the largest component (0 when the
        grid has no free cell).
    """
    labels, n = ndimage.label(~occupancy)
    if n == 0:
        return occupancy.copy(), 0.0
    if n == 1:
        return occupancy.copy(), 1.0
    counts = np.bincount(labels.ravel(), minlength=n + 1)
    counts[0] = 0
    keep = int(np.argmax(counts))
    return labels != keep, float(counts[keep] / counts.sum())


def _family(
    build: Callable[..., np.ndarray] | None = None,
    *,
    free_range: tuple[float, float] = _FREE_RANGE,
) -> Family:
    """Turn a raw builder ``build(h, w, rng, **params)`` into a checked family.

    Use as ``@_family`` (free fraction in ``[0.35, 0.9]``) or as
    ``@_family(free_range=(lo, hi))`` for a family with its own bounds.
    """
    if build is None:
        return functools.partial(_family, free_range=free_range)

    @functools.wraps(build)
    def family(shape, rng: np.random.Generator, **params) -> np.ndarray:
        h, w = _check_shape(shape)
        free = largest = 0.0
        for _ in range(_MAX_ATTEMPTS):
            raw = build(h, w, rng, **params)
            occ, largest = connect_free_space(raw)
            free = 1.0 - np.count_nonzero(occ) / occ.size
            if largest >= _MIN_LARGEST_SHARE and free_range[0] <= free <= free_range[1]:
                return occ
        raise InvalidMapError(
            f"family {build.__name__!r} could not make an acceptable {h}x{w} map in "
            f"{_MAX_ATTEMPTS} attempts (last: free fraction {free:.2f}, largest component "
            f"{largest:.0%} of free space; need free in [{free_range[0]}, {free_range[1]}] "
            f"and >= {_MIN_LARGEST_SHARE:.0%}); check the parameters {params!r}"
        )

    # Show the public signature ``(shape, rng, *, <params>)`` in help() and docs.
    sig = inspect.signature(build)
    positional = inspect.Parameter.POSITIONAL_OR_KEYWORD
    family.__signature__ = sig.replace(
        parameters=[
            inspect.Parameter("shape", positional, annotation="tuple[int, int]"),
            inspect.Parameter("rng", positional, annotation="np.random.Generator"),
            *list(sig.parameters.values())[3:],
        ]
    )
    return family


def _oriented(build: Callable[..., np.ndarray]) -> Callable[..., np.ndarray]:
    """Let a builder that draws horizontal structures draw vertical ones half the time."""

    @functools.wraps(build)
    def oriented(h: int, w: int, rng: np.random.Generator, **params) -> np.ndarray:
        if rng.random() < 0.5:
            return build(h, w, rng, **params)
        return np.ascontiguousarray(build(w, h, rng, **params).T)

    return oriented

"""Black/white map PNGs and region mask PNGs.

Black/white (or greyscale) map PNG
    Dark = obstacle, light = free, transparent = free. :func:`save_map_png` /
    :func:`load_map_png`. Red and blue marks of an RGB problem image
    (:mod:`rpnn.maps.io.problem_png`) read as free cells.
Region mask PNG
    White = inside the region. :func:`save_mask_png` / :func:`load_mask_png`.
"""

from __future__ import annotations

import os

import numpy as np
from PIL import Image

from rpnn.errors import ConfigError, InvalidMapError
from rpnn.maps.grid import GridMap
from rpnn.maps.io._common import _as_gridmap, _grid
from rpnn.maps.io._raster import (
    _luminance,
    _mark_masks,
    _occupancy_from_rgb,
    _read_image,
    _save_image,
)

__all__ = ["load_map_png", "load_mask_png", "save_map_png", "save_mask_png"]


def _check_threshold(threshold: float) -> float:
    t = float(threshold)
    if not 0.0 < t <= 1.0:
        raise ConfigError(f"threshold must be in (0, 1] (share of full brightness), got {t:g}")
    return t


def load_map_png(path: str | os.PathLike, threshold: float = 0.5) -> GridMap:
    """Read a black/white or greyscale PNG map.

    Parameters
    ----------
    path : str or path-like
        Any image Pillow reads (1-bit, 8/16-bit grey, palette, RGB, RGBA).
    threshold : float, default 0.5
        A pixel whose luminance (ITU-R 601 luma, as a share of full brightness) is below
        this is an obstacle. Transparent pixels count as white (free). Red and blue mark
        pixels of an RGB problem image (see :func:`rpnn.maps.io.load_problem_png`) are
        free.

    Returns
    -------
    GridMap
        One cell per pixel, shape ``(H, W)`` = image height, width.

    Raises
    ------
    MapFormatError
        If the file is missing, corrupt, or smaller than 2x2.
    """
    t = _check_threshold(threshold)
    rgb = _read_image(path, background=255.0)
    red, blue = _mark_masks(rgb)
    return _grid(_occupancy_from_rgb(rgb, t, red | blue), str(path))


def save_map_png(gridmap, path: str | os.PathLike) -> None:
    """Write a map as a 1-bit PNG: black = obstacle, white = free.

    Parameters
    ----------
    gridmap : GridMap or array_like of shape (H, W), bool
        ``True`` = obstacle.
    path : str or path-like
        Written as PNG whatever its suffix.
    """
    gm = _as_gridmap(gridmap)
    _save_image(Image.fromarray(np.ascontiguousarray(~gm.occupancy)), path)


def save_mask_png(mask, path: str | os.PathLike) -> None:
    """Write a region mask as a 1-bit PNG: white = in the region, black = outside.

    Parameters
    ----------
    mask : array_like of shape (H, W), bool or 0/1
    path : str or path-like
    """
    arr = np.asarray(mask)
    if arr.ndim != 2 or arr.size == 0:
        raise InvalidMapError(f"a mask must be a non-empty 2-D (H, W) array, got shape {arr.shape}")
    if arr.dtype != np.bool_:
        if not np.issubdtype(arr.dtype, np.number) or not np.all(np.isin(arr, (0, 1))):
            raise InvalidMapError("a mask must be bool or hold only 0 and 1; threshold it first")
        arr = arr.astype(np.bool_)
    _save_image(Image.fromarray(np.ascontiguousarray(arr)), path)


def load_mask_png(path: str | os.PathLike) -> np.ndarray:
    """Read a region mask PNG (white = in the region).

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    mask : ndarray of shape (H, W), bool
        ``True`` where the luminance is at least half of full brightness. Transparent
        pixels are outside the region.
    """
    rgb = _read_image(path, background=0.0)
    return _luminance(rgb) >= np.float32(127.5)

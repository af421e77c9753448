"""Private pixel I/O shared by the PNG formats: decoding, writing, classifying pixels.

Both PNG readers classify pixels the same way: a pixel is a *mark* (red start, blue goal)
when that is its nearest colour among white, black, red and blue and it is clearly
coloured; every other pixel is dark (obstacle) or light by its luminance.
"""

from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path

import numpy as np
from PIL import Image

from rpnn.errors import MapFormatError
from rpnn.maps.encoding import GOAL_RGB, START_RGB
from rpnn.maps.io._common import _existing_file

#: Mark colours of the RGB problem image as 8-bit RGB: the model input's colours.
START_RGB8 = tuple(round(255 * c) for c in START_RGB)
GOAL_RGB8 = tuple(round(255 * c) for c in GOAL_RGB)

# Reference colours of the RGB encoding, in the order used to break ties (white, black
# first, so that no neutral grey is ever taken for a mark).
_PALETTE = np.array([[255, 255, 255], [0, 0, 0], START_RGB8, GOAL_RGB8], dtype=np.float32)
_RED_INDEX, _BLUE_INDEX = 2, 3
# A mark pixel must also be clearly coloured: max(R, G, B) - min(R, G, B) at least this.
# Keeps slightly tinted grey (anti-aliasing, JPEG noise) from being read as a mark.
_MIN_MARK_CHROMA = 80.0
_LUMA = np.array([0.299, 0.587, 0.114], dtype=np.float32)  # ITU-R 601, as Pillow's "L"

_IMAGE_ERRORS = (
    OSError,
    SyntaxError,
    ValueError,
    EOFError,
    struct.error,
    zlib.error,
    Image.DecompressionBombError,
)


def _image_to_rgb(img: Image.Image, background: float) -> np.ndarray:
    """``(H, W, 3)`` float32 in ``[0, 255]``, alpha composited over a grey ``background``."""
    mode = img.mode
    if mode.startswith("I;16") or mode == "I":  # 16-bit greyscale PNG
        grey = np.asarray(img).astype(np.float32) * np.float32(255.0 / 65535.0)
        grey = np.clip(grey, 0.0, 255.0)
        return np.repeat(grey[..., None], 3, axis=2)
    return _composite(np.asarray(img.convert("RGBA"), dtype=np.float32), background)


def _composite(rgba: np.ndarray, background: float) -> np.ndarray:
    """``(H, W, 4)`` float32 RGBA alpha composited over grey ``background``; ``(H, W, 3)``."""
    alpha = rgba[..., 3:] / np.float32(255.0)
    return rgba[..., :3] * alpha + np.float32(background) * (np.float32(1.0) - alpha)


def _read_image(path: str | os.PathLike, background: float) -> np.ndarray:
    """Decode an image file into ``(H, W, 3)`` float32 RGB (see :func:`_image_to_rgb`)."""
    p = _existing_file(path)
    try:
        with Image.open(p) as img:
            img.load()
            return _image_to_rgb(img, background)
    except _IMAGE_ERRORS as err:
        raise MapFormatError(f"cannot read image {p} (corrupt or not a PNG?): {err}") from err


def _save_image(img: Image.Image, path: str | os.PathLike) -> None:
    try:
        img.save(Path(path), format="PNG")
    except (OSError, ValueError) as err:
        raise MapFormatError(f"cannot write {path}: {err}") from err


def _luminance(rgb: np.ndarray) -> np.ndarray:
    return rgb @ _LUMA


def _mark_masks(rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Red and blue mark pixels: nearest palette colour, and clearly coloured."""
    dist = np.stack([((rgb - colour) ** 2).sum(axis=-1) for colour in _PALETTE], axis=-1)
    nearest = dist.argmin(axis=-1)
    coloured = (rgb.max(axis=-1) - rgb.min(axis=-1)) >= _MIN_MARK_CHROMA
    return (nearest == _RED_INDEX) & coloured, (nearest == _BLUE_INDEX) & coloured


def _occupancy_from_rgb(rgb: np.ndarray, threshold: float, marks: np.ndarray) -> np.ndarray:
    return (_luminance(rgb) < np.float32(threshold * 255.0)) & ~marks

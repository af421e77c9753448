"""Netpbm greyscale images (PGM): the image half of a ROS ``map_server`` map.

:func:`read_pgm` reads binary (``P5``) and plain (``P2``) PGM with any ``maxval`` from 1
to 65535 (one byte a sample up to 255, two big-endian bytes above), comments (``#`` to
the end of a line) anywhere in the header; :func:`write_pgm` writes ``P5`` (or ``P2``).
The samples come back as stored, with their ``maxval``, so a reader can take
``v / maxval`` as the pixel's brightness exactly (Pillow rescales some ``maxval``\\ s).
"""

from __future__ import annotations

import os

import numpy as np

from rpnn.errors import MapFormatError
from rpnn.maps.io._common import _existing_file, _writing

__all__ = ["read_pgm", "write_pgm"]

_WHITESPACE = b" \t\r\n\v\f"


def _header_tokens(data: bytes, count: int) -> tuple[list[bytes], int]:
    """The first ``count`` whitespace-separated tokens after the magic, skipping
    comments, and the offset just past the last one."""
    tokens: list[bytes] = []
    i, n = 2, len(data)
    while len(tokens) < count:
        while i < n and data[i] in _WHITESPACE:
            i += 1
        if i < n and data[i] == ord("#"):
            while i < n and data[i] not in b"\r\n":
                i += 1
            continue
        if i >= n:
            break
        j = i
        while j < n and data[j] not in _WHITESPACE and data[j] != ord("#"):
            j += 1
        tokens.append(data[i:j])
        i = j
    return tokens, i


def read_pgm(path: str | os.PathLike) -> tuple[np.ndarray, int]:
    """Read a PGM image.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    values : ndarray of shape (H, W), uint16
        The samples, row 0 the top of the image; ``0`` is black, ``maxval`` white.
    maxval : int

    Raises
    ------
    MapFormatError
        Not a PGM (``P2``/``P5``), a bad header, a sample above ``maxval``, or too little
        data for the size the header gives.
    """
    p = _existing_file(path)
    try:
        data = p.read_bytes()
    except OSError as err:
        raise MapFormatError(f"cannot read {p}: {err.strerror or err}") from err
    magic = data[:2]
    if magic not in (b"P2", b"P5"):
        raise MapFormatError(
            f"{p} is not a greyscale PGM (it starts {magic!r}, not P5 or P2); convert it to an "
            "8- or 16-bit greyscale PGM or PNG"
        )
    tokens, end = _header_tokens(data, 3)
    try:
        if len(tokens) < 3:
            raise ValueError("the header ends early")
        width, height, maxval = (int(t) for t in tokens)
    except ValueError as err:
        raise MapFormatError(f"{p}: bad PGM header (width height maxval): {err}") from None
    if width < 1 or height < 1 or not 1 <= maxval <= 65535:
        raise MapFormatError(
            f"{p}: bad PGM header: {width} x {height}, maxval {maxval} (sides >= 1, maxval "
            "1..65535)"
        )
    count = width * height
    if magic == b"P5":
        if end >= len(data) or data[end] not in _WHITESPACE:
            raise MapFormatError(f"{p}: the PGM header must end in one whitespace byte")
        raw = data[end + 1 :]
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype(np.uint8)
        if len(raw) < count * dtype.itemsize:
            raise MapFormatError(
                f"{p}: truncated PGM: {width} x {height} needs {count * dtype.itemsize} bytes "
                f"of samples, the file holds {len(raw)}"
            )
        values = np.frombuffer(raw, dtype=dtype, count=count).astype(np.uint16)
    else:
        body = data[end:]
        # comments may sit between samples too
        text = b"\n".join(line.split(b"#", 1)[0] for line in body.splitlines())
        try:
            values = np.array(text.split()[:count], dtype=np.int64)
        except ValueError:
            raise MapFormatError(f"{p}: a plain PGM sample is not an integer") from None
        if values.size < count:
            raise MapFormatError(
                f"{p}: truncated PGM: {width} x {height} needs {count} samples, found {values.size}"
            )
        if values.min() < 0:
            raise MapFormatError(f"{p}: a PGM sample is negative")
    if values.max() > maxval:
        raise MapFormatError(f"{p}: a PGM sample ({int(values.max())}) exceeds maxval {maxval}")
    return values.astype(np.uint16).reshape(height, width), maxval


def write_pgm(
    path: str | os.PathLike, values, maxval: int = 255, *, plain: bool = False, comment: str = ""
) -> None:
    """Write a PGM image.

    Parameters
    ----------
    path : str or path-like
    values : array_like of shape (H, W), integer
        Samples in ``0..maxval``, row 0 the top of the image.
    maxval : int
        1..65535; above 255 each sample takes two bytes (``P5``).
    plain : bool
        Write ``P2`` (decimal text) instead of ``P5``.
    comment : str
        One header comment line (e.g. who wrote the file); no newlines.

    Raises
    ------
    MapFormatError
        Values that are not integers in ``0..maxval``, or the file cannot be written.
    """
    arr = np.asarray(values)
    if arr.ndim != 2 or arr.size == 0 or not np.issubdtype(arr.dtype, np.integer):
        raise MapFormatError(
            f"a PGM holds a non-empty 2-D array of integers, got {arr.dtype} {arr.shape}"
        )
    if not 1 <= int(maxval) <= 65535:
        raise MapFormatError(f"a PGM's maxval is 1..65535, got {maxval}")
    if arr.min() < 0 or arr.max() > maxval:
        raise MapFormatError(f"PGM samples must lie in 0..{maxval}")
    if "\n" in comment or "\r" in comment:
        raise MapFormatError("a PGM comment is one line")
    h, w = arr.shape
    header = f"{'P2' if plain else 'P5'}\n" + (f"# {comment}\n" if comment else "")
    header += f"{w} {h}\n{int(maxval)}\n"
    if plain:
        body = "\n".join(" ".join(str(int(v)) for v in row) for row in arr).encode() + b"\n"
    else:
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype(np.uint8)
        body = np.ascontiguousarray(arr, dtype=dtype).tobytes()
    with _writing(path, "wb") as fh:
        fh.write(header.encode("ascii") + body)

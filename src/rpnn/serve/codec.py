"""Maps, masks and probabilities in JSON, and uploaded map files.

A map travels as ``{"height": H, "width": W, "bits": B}``: ``B`` is the base64 of
``numpy.packbits`` of the occupancy grid ``(H, W)`` in row-major order (``1`` =
obstacle), so a 2048 x 2048 map is 700 kB of JSON. Probabilities travel as the base64 of
one byte per cell (``round(255 p)``), row-major. Uploaded files are read by the readers of
:mod:`rpnn.maps.io` from a private temporary folder, under names chosen here, never the
client's.
"""

from __future__ import annotations

import base64
import binascii
import io
import re
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image

from rpnn.errors import ConfigError, InvalidProblemError, MapFormatError
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.io import load_map, load_problem

__all__ = [
    "UPLOAD_SUFFIXES",
    "decode_map",
    "encode_map",
    "encode_mask",
    "encode_probabilities",
    "read_upload",
]

#: Map files the page may upload.
UPLOAD_SUFFIXES = (".png", ".map")


def check_side(height: int, width: int, max_side: int) -> None:
    """Refuse a map with a side above ``max_side`` (or below 2)."""
    if not (2 <= height <= max_side and 2 <= width <= max_side):
        raise ConfigError(
            f"the map is {width} x {height} cells; this server takes sides from 2 to "
            f"{max_side} (start it with a larger --max-side for bigger maps)"
        )


def encode_mask(mask: np.ndarray) -> dict:
    """``{"height", "width", "bits"}`` of a bool array of shape (H, W)."""
    arr = np.asarray(mask, dtype=bool)
    bits = base64.b64encode(np.packbits(arr.ravel()).tobytes()).decode("ascii")
    return {"height": int(arr.shape[0]), "width": int(arr.shape[1]), "bits": bits}


def encode_map(gridmap: GridMap) -> dict:
    """JSON form of a map (see the module's docstring)."""
    return encode_mask(gridmap.occupancy)


def decode_map(height: int, width: int, bits: str, max_side: int) -> GridMap:
    """The map of :func:`encode_map`'s fields.

    Raises
    ------
    ConfigError
        A side outside ``2..max_side``.
    MapFormatError
        ``bits`` is not base64 or holds the wrong number of bytes for ``H x W`` cells.
    """
    check_side(height, width, max_side)
    try:
        raw = base64.b64decode(bits, validate=True)
    except (binascii.Error, ValueError):
        raise MapFormatError(
            "map bits must be base64 of numpy.packbits of the (H, W) grid, row-major"
        ) from None
    need = (height * width + 7) // 8
    if len(raw) != need:
        raise MapFormatError(
            f"map bits hold {len(raw)} bytes, but a {width} x {height} map needs {need} "
            "(one bit per cell, row-major, padded to a whole byte)"
        )
    cells = np.unpackbits(np.frombuffer(raw, dtype=np.uint8), count=height * width)
    return GridMap(cells.reshape(height, width).astype(bool))


def encode_probabilities(prob: np.ndarray) -> dict:
    """``{"height", "width", "bytes"}``: one byte ``round(255 p)`` per cell, base64."""
    arr = np.asarray(prob, dtype=np.float32)
    quantised = np.rint(np.clip(arr, 0.0, 1.0) * 255.0).astype(np.uint8)
    data = base64.b64encode(quantised.tobytes()).decode("ascii")
    return {"height": int(arr.shape[0]), "width": int(arr.shape[1]), "bytes": data}


def _display_name(filename: str | None, fallback: str) -> str:
    """The client's file name, cut to a plain base name for messages."""
    name = re.sub(r"[^\w.\- ]", "_", Path(filename or "").name)[:80]
    return name or fallback


def _png_side(data: bytes, max_side: int) -> None:
    """Refuse an oversized image from its header, before decoding its pixels."""
    try:
        with Image.open(io.BytesIO(data)) as img:
            width, height = img.size
    except Exception:  # noqa: BLE001 - Pillow raises many types; the reader says why
        return
    check_side(height, width, max_side)


def read_upload(
    map_name: str | None,
    map_data: bytes,
    *,
    max_side: int,
    scen_name: str | None = None,
    scen_data: bytes | None = None,
    index: int | None = None,
) -> tuple[GridMap, PlanningProblem | None]:
    """Read an uploaded map, and the problem it carries if any.

    Parameters
    ----------
    map_name : str or None
        The client's file name; its suffix (``.png`` or ``.map``) picks the reader.
    map_data : bytes
    max_side : int
    scen_name, scen_data, index
        A Moving AI ``.scen`` file and the 0-based scenario to use on the map.

    Returns
    -------
    gridmap : GridMap
    problem : PlanningProblem or None
        From the scenario, or from the red and blue marks of an RGB problem PNG; ``None``
        for a plain map (the page then asks for a start and a goal).

    Raises
    ------
    MapFormatError, InvalidProblemError, ConfigError
        With the client's file names in the message.
    """
    shown = _display_name(map_name, "map")
    suffix = Path(map_name or "").suffix.lower()
    if suffix not in UPLOAD_SUFFIXES:
        raise MapFormatError(
            f"{shown}: upload a .png (black/white map or RGB problem image) or a Moving AI "
            f".map file, got suffix {suffix or '(none)'!r}"
        )
    if suffix == ".png":
        _png_side(map_data, max_side)
    if (scen_data is None) != (index is None):
        raise ConfigError("a .scen file needs a scenario index, and an index needs a .scen file")
    with tempfile.TemporaryDirectory(prefix="rpnn-serve-") as tmp:
        map_path = Path(tmp) / f"map{suffix}"
        map_path.write_bytes(map_data)
        names = {str(map_path): shown}
        try:
            if scen_data is not None:
                scen_path = Path(tmp) / "problems.scen"
                scen_path.write_bytes(scen_data)
                names[str(scen_path)] = _display_name(scen_name, "scen")
                problem = load_problem(map_path, scen_path=scen_path, scen_index=index)
                gridmap = problem.map
            else:
                gridmap, problem = _map_and_marks(map_path, suffix)
        except (MapFormatError, InvalidProblemError, ConfigError) as err:
            raise type(err)(_renamed(str(err), names)) from None
    check_side(gridmap.height, gridmap.width, max_side)
    return gridmap, problem


def _map_and_marks(path: Path, suffix: str) -> tuple[GridMap, PlanningProblem | None]:
    if suffix == ".png":
        try:
            problem = load_problem(path)
            return problem.map, problem
        except InvalidProblemError:
            pass  # no (usable) marks: a plain map
    return load_map(path), None


def _renamed(message: str, names: dict[str, str]) -> str:
    """``message`` with the temporary paths replaced by the client's file names."""
    for path, shown in names.items():
        message = message.replace(path, shown)
    return message.replace("--index", "the index").replace("--scen", "a .scen file")

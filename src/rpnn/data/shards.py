"""The shard file format: deterministic ``.npz`` bytes and reading them back.

A shard is a ``.npz`` file (a zip of ``.npy`` arrays, readable by :func:`numpy.load`)
holding ``n`` consecutive samples. Maps and regions are bit-packed row-major with
:func:`numpy.packbits`. Arrays (``H, W`` from the manifest):

=================  =================  ====================================================
name               dtype, shape       meaning
=================  =================  ====================================================
``indices``        int64 (n,)         global sample index
``seeds``          uint64 (n,)        per-sample seed: ``make_sample`` regenerates it
``families``       int16 (n,)         index into the manifest's ``families`` list
``maps``           uint8 (n, B)       ``packbits(occupancy.ravel())``, ``B = ceil(H W / 8)``
``regions``        uint8 (n, B)       ``packbits(region.ravel())``
``starts``         float64 (n, 2)     start ``(x, y)``
``goals``          float64 (n, 2)     goal ``(x, y)``
``costs``          float64 (n,)       exact optimal cost ``c*``
``path_offsets``   int64 (n + 1,)     sample ``i`` owns ``paths[path_offsets[i]:path_offsets[i+1]]``
``paths``          float64 (P, 2)     optimal path vertices ``(x, y)``
``meta``           uint8 (m,)         UTF-8 JSON: format version, shard id, parameter hash
=================  =================  ====================================================

A car dataset (issue #28, :class:`rpnn.data.layout.CarSpec`) stores poses instead of
points: ``starts``, ``goals`` are ``(n, 3)`` ``(x, y, theta)``, ``paths`` ``(P, 3)`` the
label path's waypoints (joined by the robot's steering curves), ``costs`` that path's
length, and it adds :data:`CAR_ARRAYS`: ``radii`` float64 (n,) the turning radius (cells)
and ``reverse`` bool (n,) (Reeds–Shepp or Dubins).

Zip entries carry a fixed timestamp so the same content gives the same bytes. The
generator writes a shard with :func:`rpnn.fileio.atomic_write_bytes`, so a file under its
final name (:func:`rpnn.data.layout.shard_name`) is always complete.
"""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path

import numpy as np

from rpnn.errors import DatasetError

FORMAT_VERSION = 1
SHARD_ARRAYS = (
    "indices",
    "seeds",
    "families",
    "maps",
    "regions",
    "starts",
    "goals",
    "costs",
    "path_offsets",
    "paths",
    "meta",
)
#: The extra arrays of a car dataset's shards.
CAR_ARRAYS = ("radii", "reverse")
_ZIP_DATE = (1980, 1, 1, 0, 0, 0)


def encode_shard(arrays: dict[str, np.ndarray]) -> bytes:
    """Serialise shard arrays into deterministic ``.npz`` bytes."""
    missing = set(SHARD_ARRAYS) - set(arrays)
    if missing:
        raise ValueError(f"shard is missing arrays {sorted(missing)}")
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name in (*SHARD_ARRAYS, *(n for n in CAR_ARRAYS if n in arrays)):
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            arr_buf = io.BytesIO()
            np.lib.format.write_array(arr_buf, np.ascontiguousarray(arrays[name]), version=(1, 0))
            zf.writestr(info, arr_buf.getvalue(), compresslevel=6)
    return buf.getvalue()


def encode_meta(meta: dict) -> np.ndarray:
    return np.frombuffer(json.dumps(meta, sort_keys=True).encode(), dtype=np.uint8).copy()


def read_shard(path: Path) -> dict[str, np.ndarray]:
    """Load every array of a shard, raising :class:`DatasetError` if it is unreadable.

    Returns
    -------
    dict
        The arrays of the table above (and :data:`CAR_ARRAYS` where stored), ``meta``
        decoded to a dict.
    """
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {name: z[name] for name in SHARD_ARRAYS}
            arrays.update({name: z[name] for name in CAR_ARRAYS if name in z.files})
    except FileNotFoundError:
        raise DatasetError(
            f"shard {path} is missing; rerun the generate command to finish it"
        ) from None
    except (OSError, ValueError, KeyError, zipfile.BadZipFile, EOFError) as exc:
        raise DatasetError(
            f"shard {path} is corrupt ({exc}); delete it and rerun generate"
        ) from None
    arrays["meta"] = json.loads(arrays["meta"].tobytes().decode())
    return arrays


def pack_masks(masks: np.ndarray) -> np.ndarray:
    """Bit-pack a stack of bool masks of shape (n, H, W) to uint8 (n, ceil(H W / 8))."""
    masks = np.asarray(masks, dtype=bool)
    return np.packbits(masks.reshape(masks.shape[0], -1), axis=1)


def unpack_masks(packed: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Inverse of :func:`pack_masks`: uint8 (n, B) -> bool (n, H, W)."""
    h, w = shape
    bits = np.unpackbits(packed, axis=1, count=h * w)
    return bits.reshape(packed.shape[0], h, w).astype(bool)

"""Atomic file writes and file digests: the one place the library writes files safely.

Every file rpnn writes that a later run reads back (dataset shards and manifests,
checkpoints and resume state, records, reports, figures, stored arrays) goes through
:func:`atomic_output`: the content is written to a temporary file in the same folder,
flushed to disk and moved into place with :func:`os.replace`. A reader therefore sees
either the old file or the complete new one, never a half-written file, and an
interrupted write leaves at most a hidden ``.NAME.*.tmp`` file behind, which no reader
opens.

This module imports nothing of rpnn: any layer may use it.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

__all__ = [
    "atomic_output",
    "atomic_write_bytes",
    "atomic_write_json",
    "atomic_write_text",
    "sha256_file",
]


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike, suffix: str = ".tmp") -> Iterator[Path]:
    """A temporary path to write to; moved onto ``path`` when the block succeeds.

    Parameters
    ----------
    path : str or path-like
        The final file. Its parent folders are created.
    suffix : str
        Suffix of the temporary file, for writers that choose a format by extension
        (e.g. ``".npz"`` for :func:`numpy.savez_compressed`, ``".png"`` for matplotlib).

    Yields
    ------
    pathlib.Path
        An empty file next to ``path``. Write it completely inside the block; it is
        fsynced, made world-readable (``0o644``, as :func:`open` would) and renamed onto
        ``path`` on success, removed if the block raises.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "a" / "out.txt"
    >>> with atomic_output(target) as tmp:
    ...     _ = tmp.write_text("done")
    >>> target.read_text(), sorted(p.name for p in target.parent.iterdir())
    ('done', ['out.txt'])
    """
    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=final.parent, prefix=f".{final.name}.", suffix=suffix)
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)  # mkstemp (and safetensors) create owner-only files
        os.replace(tmp, final)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (:func:`atomic_output`); return the path."""
    with atomic_output(path) as tmp:
        tmp.write_bytes(data)
    return Path(path)


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically; return the path."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_json(
    path: str | os.PathLike, obj: Any, *, indent: int = 1, sort_keys: bool = True
) -> Path:
    """Write ``obj`` as JSON (one trailing newline) to ``path`` atomically; return the path.

    ``sort_keys=True`` (the default) makes the bytes independent of insertion order, so
    files that feed a digest (dataset manifests) are reproducible.
    """
    return atomic_write_text(path, json.dumps(obj, indent=indent, sort_keys=sort_keys) + "\n")


def sha256_file(path: str | os.PathLike) -> str:
    """SHA-256 hex digest of a file, read in 1 MiB blocks."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()

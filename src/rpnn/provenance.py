"""What made a result: the code, the machine and the model, as one dict every record carries.

A speed figure holds for its CPU class only (a 2-core AVX2 laptop runs the network in f32,
an AMX Xeon in bf16), and a quality figure only for its checkpoint, so every benchmark
record and report carries :func:`stamp`: the commit and whether the tree was dirty, the
rpnn version, the date, the CPU's model, instruction-set flags and class, and, where a
model ran, its checkpoint's SHA-256, backend, precision and thread count. The
``benchmarks/`` scripts, ``rpnn bench`` and ``rpnn reproduce`` all take it from here.

This module imports only :mod:`rpnn.fileio` and :mod:`rpnn.version`: any layer may use it.

Examples
--------
>>> s = stamp()
>>> sorted(s)[:4]
['backend', 'checkpoint', 'checkpoint_sha256', 'commit']
>>> s["cpu"]["class"] in CPU_CLASSES
True
"""

from __future__ import annotations

import os
import platform
import subprocess
from datetime import datetime, timezone
from functools import cache
from pathlib import Path

from rpnn.fileio import sha256_file

__all__ = ["CPU_CLASSES", "CPU_FLAGS", "UNKNOWN", "cpu_info", "git_state", "stamp"]

#: The instruction-set flags that decide how fast the network runs (``/proc/cpuinfo`` names).
CPU_FLAGS = (
    "avx2", "fma", "avx512f", "avx512_vnni", "avx512_bf16", "avx_vnni",
    "amx_tile", "amx_bf16", "amx_int8",
)  # fmt: skip

#: CPU classes, fastest inference path first: what a speed figure holds for.
CPU_CLASSES = ("amx", "avx512-bf16", "avx512", "avx2", "other")

#: The value of a field no file or run can prove (old records are never stamped with today's).
UNKNOWN = "unknown"

_CPUINFO = Path("/proc/cpuinfo")


def _cpu_class(flags: set[str]) -> str:
    if {"amx_tile", "amx_bf16"} <= flags:
        return "amx"
    if "avx512_bf16" in flags:
        return "avx512-bf16"
    if "avx512f" in flags:
        return "avx512"
    if "avx2" in flags:
        return "avx2"
    return "other"


@cache
def cpu_info() -> dict:
    """The CPU's model, logical CPUs (all and usable by this process) and vector flags.

    Returns
    -------
    dict
        ``model`` (str), ``logical_cpus`` and ``usable_cpus`` (int), ``flags`` (the
        :data:`CPU_FLAGS` it has, sorted) and ``class`` (one of :data:`CPU_CLASSES`).
        On a system without ``/proc/cpuinfo`` the flags are empty and the class
        ``"other"``.
    """
    model, flags = platform.processor() or platform.machine(), set()
    try:
        for line in _CPUINFO.read_text().splitlines():
            key, _, value = line.partition(":")
            key = key.strip()
            if key == "model name":
                model = value.strip()
            elif key in ("flags", "Features") and not flags:
                flags = set(value.split())
    except OSError:
        pass
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None
    return {
        "model": model,
        "logical_cpus": os.cpu_count(),
        "usable_cpus": usable or os.cpu_count(),
        "flags": sorted(flags & set(CPU_FLAGS)),
        "class": _cpu_class(flags),
    }


def _checkout_root() -> Path | None:
    root = Path(__file__).resolve().parents[2]
    return root if (root / "pyproject.toml").is_file() and (root / ".git").exists() else None


def git_state() -> dict:
    """``commit`` (short hash) and ``dirty`` (tracked files changed) of the checkout rpnn
    runs from; both ``None`` for an installed package or where git is unavailable."""
    root = _checkout_root()
    if root is None:
        return {"commit": None, "dirty": None}

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", *args], cwd=root, capture_output=True, text=True, timeout=10, check=True
        ).stdout.strip()

    try:
        commit = git("rev-parse", "--short", "HEAD")
        dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    except (OSError, subprocess.SubprocessError):
        return {"commit": None, "dirty": None}
    return {"commit": commit, "dirty": dirty}


def stamp(predictor=None, *, checkpoint: str | os.PathLike | None = None) -> dict:
    """Everything a benchmark record must carry about how it was made.

    Parameters
    ----------
    predictor : rpnn.inference.RegionPredictor, optional
        The model that ran: its checkpoint file, backend, precision and threads are
        recorded. Without one those fields are ``None`` (nothing ran a model).
    checkpoint : path, optional
        A checkpoint file to digest when no predictor is given (e.g. a quality benchmark
        that loads weights itself).

    Returns
    -------
    dict
        ``date`` (UTC, ISO 8601), ``rpnn_version``, ``commit``, ``dirty``, ``python``,
        ``platform``, ``cpu`` (:func:`cpu_info`), ``checkpoint`` (its path),
        ``checkpoint_sha256``, ``backend``, ``precision``, ``threads``, ``isa_cap`` (the
        ``ONEDNN_MAX_CPU_ISA`` cap a run emulated a smaller CPU with, else ``None``).
    """
    from rpnn.version import __version__

    path = getattr(predictor, "path", None) if predictor is not None else checkpoint
    return {
        "date": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "rpnn_version": __version__,
        **git_state(),
        "python": platform.python_version(),
        "platform": platform.platform(),
        "cpu": cpu_info(),
        "checkpoint": str(path) if path is not None else None,
        "checkpoint_sha256": sha256_file(path) if path is not None else None,
        "backend": getattr(predictor, "backend", None),
        "precision": getattr(predictor, "precision", None),
        "threads": getattr(predictor, "threads", None),
        "isa_cap": os.environ.get("ONEDNN_MAX_CPU_ISA") or None,
    }

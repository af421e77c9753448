"""What the CPU offers inference: how many threads, and which precisions run fast on it.

:func:`resolve_threads` is the one rule every backend follows: an explicit count wins,
then the :data:`THREADS_ENV` environment variable, then :func:`physical_cores` (hyper-
threads share one core's vector units, so a second thread per core slows a convolution
network down rather than up).

:func:`native_precisions` says which reduced precisions this CPU runs natively, in the
order ``precision="auto"`` prefers them (:data:`NATIVE_FLAGS`): bfloat16 on AMX or
AVX-512 BF16, then int8 on VNNI (AVX-512 or AVX) or AVX2. The flags are the ones
:func:`rpnn.provenance.cpu_info` reads for every benchmark record (one reader of
``/proc/cpuinfo`` for both).

Examples
--------
>>> resolve_threads(3)
3
>>> physical_cores() >= 1
True
>>> native_precisions({"avx2", "fma"}), native_precisions({"avx512_bf16", "avx512_vnni"})
(('int8',), ('bf16', 'int8'))
>>> native_precisions(set())
()
"""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

from rpnn.errors import ConfigError
from rpnn.provenance import cpu_info

__all__ = [
    "ISA_CAPS",
    "NATIVE_FLAGS",
    "THREADS_ENV",
    "cpu_flags",
    "native_precisions",
    "physical_cores",
    "requested_threads",
    "resolve_threads",
]

#: Environment variable that sets the inference thread count (``--threads`` wins over it).
THREADS_ENV = "RPNN_THREADS"

_CPUINFO = Path("/proc/cpuinfo")

#: Reduced precision -> the CPU flags (any one) that run it natively, in the order
#: ``precision="auto"`` prefers them. int8 on plain AVX2 has no dot-product instruction
#: but still beats float32 for these networks (BENCHMARKS.md, emulated AVX2).
NATIVE_FLAGS: dict[str, tuple[str, ...]] = {
    "bf16": ("amx_bf16", "avx512_bf16"),
    "int8": ("amx_int8", "avx512_vnni", "avx_vnni", "avx2"),
}


def _usable_cpus() -> set[int]:
    if hasattr(os, "sched_getaffinity"):
        return set(os.sched_getaffinity(0))
    return set(range(os.cpu_count() or 1))


def _cores_from_cpuinfo(text: str, usable: set[int]) -> int:
    """Distinct ``(physical id, core id)`` pairs of the usable logical CPUs in ``text``."""
    cores: set[tuple[str, str]] = set()
    for block in text.split("\n\n"):
        fields = dict(
            (k.strip(), v.strip()) for k, _, v in (ln.partition(":") for ln in block.splitlines())
        )
        if "processor" not in fields or int(fields["processor"]) not in usable:
            continue
        cores.add((fields.get("physical id", "0"), fields.get("core id", fields["processor"])))
    return len(cores)


@cache
def physical_cores() -> int:
    """Physical cores this process may run on (logical CPUs where that is unknown)."""
    usable = _usable_cpus()
    try:
        n = _cores_from_cpuinfo(_CPUINFO.read_text(), usable)
    except (OSError, ValueError):
        n = 0
    return n or len(usable) or 1


def requested_threads(threads: int | None = None) -> int | None:
    """The thread count asked for: ``threads``, else ``$RPNN_THREADS``, else ``None``.

    Raises
    ------
    ConfigError
        If the count (given or from the environment) is not a positive integer.
    """
    where = "threads"
    if threads is None:
        text = os.environ.get(THREADS_ENV, "").strip()
        if not text:
            return None
        try:
            threads = int(text)
        except ValueError:
            raise ConfigError(
                f"{THREADS_ENV}={text!r} is not a thread count: set a positive integer or unset it"
            ) from None
        where = THREADS_ENV
    if isinstance(threads, bool) or int(threads) != threads or threads < 1:
        raise ConfigError(f"{where} must be a positive integer, got {threads!r}")
    return int(threads)


def resolve_threads(threads: int | None = None) -> int:
    """The inference thread count: ``threads``, else ``$RPNN_THREADS``, else the cores.

    Raises
    ------
    ConfigError
        If the count (given or from the environment) is not a positive integer.
    """
    n = requested_threads(threads)
    return physical_cores() if n is None else n


#: oneDNN's instruction-set cap (``ONEDNN_MAX_CPU_ISA``, which OpenVINO's CPU plugin obeys)
#: -> the flags it takes away: under a cap the precisions it removes are not native either.
ISA_CAPS: dict[str, tuple[str, ...]] = {
    "SSE41": ("avx", "avx2", "avx_vnni", "avx512", "amx"),
    "AVX": ("avx2", "avx_vnni", "avx512", "amx"),
    "AVX2": ("avx_vnni", "avx512", "amx"),
    "AVX2_VNNI": ("avx512", "amx"),
    "AVX512_CORE": ("avx512_vnni", "avx512_bf16", "amx"),
    "AVX512_CORE_VNNI": ("avx512_bf16", "amx"),
    "AVX512_CORE_BF16": ("amx",),
}


def cpu_flags() -> frozenset[str]:
    """The vector flags of this CPU that decide inference speed
    (:data:`rpnn.provenance.CPU_FLAGS`, as :func:`rpnn.provenance.cpu_info` reads them),
    less those an ``ONEDNN_MAX_CPU_ISA`` cap takes away (:data:`ISA_CAPS`; how a machine
    with bf16 emulates one without)."""
    flags = frozenset(cpu_info()["flags"])
    cap = os.environ.get("ONEDNN_MAX_CPU_ISA", "").strip().upper()
    gone = ISA_CAPS.get(cap, ())
    return frozenset(f for f in flags if not any(f.startswith(g) for g in gone))


def native_precisions(flags: set[str] | frozenset[str] | None = None) -> tuple[str, ...]:
    """The reduced precisions a CPU runs natively, preferred first (:data:`NATIVE_FLAGS`).

    Parameters
    ----------
    flags : set of str, optional
        ``/proc/cpuinfo`` flag names (default: this CPU's, :func:`cpu_flags`).

    Returns
    -------
    tuple of str
        A sub-sequence of ``("bf16", "int8")``.
    """
    have = cpu_flags() if flags is None else flags
    return tuple(p for p, need in NATIVE_FLAGS.items() if any(f in have for f in need))

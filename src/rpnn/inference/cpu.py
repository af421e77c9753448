"""How many threads inference uses: the machine's physical cores, or what the user says.

:func:`resolve_threads` is the one rule every backend follows: an explicit count wins,
then the :data:`THREADS_ENV` environment variable, then :func:`physical_cores` (hyper-
threads share one core's vector units, so a second thread per core slows a convolution
network down rather than up).

Examples
--------
>>> resolve_threads(3)
3
>>> physical_cores() >= 1
True
"""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

from rpnn.errors import ConfigError

__all__ = ["THREADS_ENV", "physical_cores", "requested_threads", "resolve_threads"]

#: Environment variable that sets the inference thread count (``--threads`` wins over it).
THREADS_ENV = "RPNN_THREADS"

_CPUINFO = Path("/proc/cpuinfo")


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

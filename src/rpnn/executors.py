"""Where independent tasks run: in this process, or as tasks on a Dask cluster.

Long jobs made of independent tasks (the runs of ``rpnn bench``, the shards of ``rpnn
generate``) hand them to an executor and record each result as it comes back, in the
process that holds the executor. The results do not depend on the executor: a task is a
plain function of its arguments (seeds included), so a run on a cluster gives the records
of a local run. Dask reruns the tasks of a worker that dies (up to its
``distributed.scheduler.allowed-failures``, 3 by default); the caller still gets one
result per task, so nothing is recorded twice.

========  ==============================================================================
kind      where the tasks run
========  ==============================================================================
local     here, one after the other, in order (:class:`LocalExecutor`)
dask      on a ``dask.distributed`` cluster (:class:`DaskExecutor`): the scheduler at
          ``scheduler`` (``tcp://host:8786``), or a local cluster of ``workers``
          processes; results come back in completion order
========  ==============================================================================

``dask[distributed]`` is an optional extra: ``pip install 'rpnn[dask]'``. Tasks on a
cluster write nothing themselves unless the caller says so (``rpnn generate``'s workers
write their shards into the dataset directory, which must then be on a file system every
worker shares).
"""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from rpnn.errors import ConfigError

__all__ = [
    "EXECUTORS",
    "DaskExecutor",
    "Executor",
    "ExecutorSpec",
    "LocalExecutor",
    "open_executor",
]

#: The executor kinds by name.
EXECUTORS = ("local", "dask")

DASK_EXTRA = "--executor dask needs dask.distributed: pip install 'rpnn[dask]'"


class Executor(Protocol):
    """Runs ``fn(*args)`` for many argument tuples."""

    def put(self, obj: Any) -> Any:
        """A handle on ``obj`` to pass to many tasks (the object itself, or a future)."""
        ...

    def imap(self, fn: Callable, arg_tuples: Sequence[tuple]) -> Iterator[tuple[int, Any]]:
        """``(i, fn(*arg_tuples[i]))`` for every ``i``, as the results come in."""
        ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class ExecutorSpec:
    """Which executor to open (the CLI's ``--executor``, ``--scheduler``, ``--workers``).

    Parameters
    ----------
    kind : str
        ``"local"`` or ``"dask"``.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``); ``dask`` only.
    workers : int, optional
        Worker processes of a local Dask cluster (default: one per CPU); ``dask`` without
        ``scheduler`` only.
    processes : bool
        Local cluster workers as processes (``False``: threads of this process).
    timeout_s : float, optional
        How long to try to reach the scheduler (default: Dask's
        ``distributed.comm.timeouts.connect``, 30 s unless configured).
    """

    kind: str = "local"
    scheduler: str | None = None
    workers: int | None = None
    processes: bool = True
    timeout_s: float | None = None

    def __post_init__(self) -> None:
        if self.kind not in EXECUTORS:
            raise ConfigError(f"unknown executor {self.kind!r}; valid: {', '.join(EXECUTORS)}")
        if self.kind == "local" and self.scheduler is not None:
            raise ConfigError("--scheduler is for --executor dask")
        if self.scheduler is not None and self.workers is not None:
            raise ConfigError(
                "--workers starts a local Dask cluster; a --scheduler's cluster has its own "
                "workers: give one of the two"
            )
        if self.workers is not None and self.workers < 1:
            raise ConfigError(f"workers must be at least 1, got {self.workers}")


class LocalExecutor:
    """Every task in this process, in order."""

    def put(self, obj: Any) -> Any:
        return obj

    def imap(self, fn: Callable, arg_tuples: Sequence[tuple]) -> Iterator[tuple[int, Any]]:
        for i, args in enumerate(arg_tuples):
            yield i, fn(*args)

    def close(self) -> None:
        pass


def _identity(obj: Any) -> Any:
    return obj


class DaskExecutor:
    """Tasks on a ``dask.distributed`` cluster.

    Parameters
    ----------
    scheduler : str, optional
        A running scheduler's address; without it a local cluster is started.
    workers : int, optional
        Workers of the local cluster (default: one per CPU), one thread each.
    processes : bool
        Local cluster workers as processes (``False``: threads of this process, as the
        tests use).
    timeout_s : float, optional
        How long to try to reach the scheduler (default: Dask's configured connect
        timeout).

    Raises
    ------
    ConfigError
        If ``dask.distributed`` is not installed or the scheduler cannot be reached.
    """

    def __init__(
        self,
        scheduler: str | None = None,
        workers: int | None = None,
        *,
        processes: bool = True,
        timeout_s: float | None = None,
    ):
        try:
            from dask import distributed
        except ImportError:
            raise ConfigError(DASK_EXTRA) from None
        self._distributed = distributed
        self._cluster = None
        quiet = logging.getLogger().getEffectiveLevel() > logging.INFO  # unless rpnn -v
        if quiet:
            logging.getLogger("distributed").setLevel(logging.WARNING)
        if scheduler is None:
            self._cluster = distributed.LocalCluster(
                n_workers=workers or os.cpu_count() or 1,
                threads_per_worker=1,
                processes=processes,
                dashboard_address=None,
                scheduler_kwargs={"dashboard": False},
                silence_logs=logging.WARNING if quiet else False,
            )
            scheduler = self._cluster.scheduler_address
        try:
            timeout = {} if timeout_s is None else {"timeout": f"{timeout_s}s"}
            self.client = distributed.Client(scheduler, **timeout)
        except (OSError, TimeoutError) as exc:
            self._close_cluster()
            raise ConfigError(
                f"cannot reach the Dask scheduler at {scheduler} ({exc}); start one with "
                "`dask scheduler` and `dask worker ADDRESS`, or use --workers W for a local "
                "cluster"
            ) from None

    def put(self, obj: Any) -> Any:
        # A task that returns the object, not a scatter: if the worker holding it dies,
        # the scheduler recomputes it from the task, where scattered data would be lost.
        return self.client.submit(_identity, obj, pure=False)

    def imap(self, fn: Callable, arg_tuples: Sequence[tuple]) -> Iterator[tuple[int, Any]]:
        futures = [self.client.submit(fn, *args, pure=False) for args in arg_tuples]
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for future in self._distributed.as_completed(futures):
                result = future.result()  # a task's exception is raised here
                yield index[future.key], result
                future.release()
        finally:
            self.client.cancel([f for f in futures if not f.done()])

    def _close_cluster(self) -> None:
        if self._cluster is not None:
            self._cluster.close()
            self._cluster = None

    def close(self) -> None:
        self.client.close()
        self._close_cluster()


@contextlib.contextmanager
def open_executor(spec: ExecutorSpec) -> Iterator[Executor]:
    """The executor ``spec`` names, closed on exit.

    Raises
    ------
    ConfigError
        ``dask`` without ``dask.distributed`` installed (the message names the extra), or
        an unreachable scheduler.
    """
    if spec.kind == "local":
        executor: Executor = LocalExecutor()
    else:
        executor = DaskExecutor(
            spec.scheduler, spec.workers, processes=spec.processes, timeout_s=spec.timeout_s
        )
    try:
        yield executor
    finally:
        executor.close()

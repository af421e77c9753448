"""rpnn.executors: local and Dask executors give the same results; a killed worker's task
is rerun and its result comes back once; bad settings and an unreachable scheduler are
ConfigErrors."""

from __future__ import annotations

import builtins
import os
from pathlib import Path

import pytest

from rpnn.errors import ConfigError
from rpnn.executors import DaskExecutor, ExecutorSpec, LocalExecutor, open_executor


def square(x: int) -> int:
    return x * x


def _die_once(i: int, marker: str) -> int:
    """Kill the worker process the first time task 2 runs."""
    if i == 2 and not Path(marker).exists():
        Path(marker).write_text("killed")
        os._exit(1)
    return 10 * i


def test_local_executor_runs_in_order():
    ex = LocalExecutor()
    assert ex.put(obj := object()) is obj
    assert list(ex.imap(square, [(i,) for i in range(4)])) == [(0, 0), (1, 1), (2, 4), (3, 9)]


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"kind": "spark"}, "unknown executor 'spark'; valid: local, dask"),
        ({"kind": "local", "scheduler": "tcp://x:1"}, "--scheduler is for --executor dask"),
        ({"kind": "dask", "scheduler": "tcp://x:1", "workers": 2}, "give one of the two"),
        ({"kind": "dask", "workers": 0}, "workers must be at least 1"),
    ],
)
def test_bad_specs_are_config_errors(kwargs, match):
    with pytest.raises(ConfigError, match=match):
        ExecutorSpec(**kwargs)


def test_without_dask_the_error_names_the_extra(monkeypatch):
    real = builtins.__import__

    def no_dask(name, *args, **kwargs):
        if name == "dask" or name.startswith("dask."):
            raise ImportError(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_dask)
    with pytest.raises(ConfigError, match=r"pip install 'rpnn\[dask\]'"):
        DaskExecutor(workers=1, processes=False)


def test_unreachable_scheduler_is_a_config_error():
    with pytest.raises(ConfigError, match="cannot reach the Dask scheduler at tcp://127.0.0.1:9"):
        with open_executor(ExecutorSpec("dask", "tcp://127.0.0.1:9", timeout_s=0.5)):
            pass


def test_dask_threads_give_the_local_results():
    items = [(i,) for i in range(12)]
    with open_executor(ExecutorSpec("dask", workers=2, processes=False)) as ex:
        handle = ex.put(7)
        got = dict(ex.imap(square, items))
        assert dict(ex.imap(square, [(handle,)])) == {0: 49}  # a put object as an argument
    assert got == dict(LocalExecutor().imap(square, items))


def test_a_killed_worker_task_is_rerun_and_returned_once(tmp_path):
    marker = tmp_path / "killed"
    with open_executor(ExecutorSpec("dask", workers=2)) as ex:
        got = list(ex.imap(_die_once, [(i, str(marker)) for i in range(6)]))
    assert marker.exists()  # a worker did die
    assert sorted(got) == [(i, 10 * i) for i in range(6)]

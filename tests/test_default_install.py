"""The command line on a default install: no optional extra importable (issue #22).

Each command runs in a fresh interpreter whose import system refuses the optional extras'
packages (``serve``, ``dask``, ``ompl``, ``onnxruntime`` and what they pull in), as on a
machine that ran ``pip install rpnn`` only. Every ``--help`` must work, a small
``rpnn plan`` must plan, and a command that needs an extra must say which one in one line
and exit 2.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from rpnn.commands import COMMANDS

BLOCKED = (
    "fastapi", "starlette", "uvicorn", "pydantic", "pydantic_core", "anyio", "httpx",
    "multipart", "python_multipart", "dask", "distributed", "ompl", "onnxruntime",
)  # fmt: skip

_PRELUDE = textwrap.dedent(
    f"""
    import importlib.abc, sys

    class _NotInstalled(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in {BLOCKED!r}:
                raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
            return None

    sys.meta_path.insert(0, _NotInstalled())
    from rpnn.cli import main
    code = main(sys.argv[1:])
    leaked = sorted(m for m in sys.modules if m.split(".")[0] in {BLOCKED!r})
    assert not leaked, leaked
    sys.exit(code)
    """
)


def _rpnn(*args: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", _PRELUDE, *args],
        capture_output=True, text=True, timeout=300, cwd=cwd,
    )  # fmt: skip


def test_the_blocker_blocks():
    done = subprocess.run(
        [sys.executable, "-c", _PRELUDE.replace("from rpnn.cli import main", "import anyio")],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert done.returncode != 0 and "No module named 'anyio'" in done.stderr


def test_top_level_help_lists_every_command():
    done = _rpnn("--help")
    assert done.returncode == 0, done.stderr
    for name in COMMANDS:
        assert f"\n    {name} " in done.stdout
    assert "interactive planning page" in done.stdout


@pytest.mark.parametrize(
    "words",
    [[name] for name in COMMANDS] + [["dataset", v] for v in ("info", "show", "export", "merge")],
    ids=lambda w: " ".join(w),
)
def test_every_help_works_without_extras(words):
    done = _rpnn(*words, "--help")
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(f"usage: rpnn {' '.join(words)}")


def test_the_help_table_matches_the_commands():
    from rpnn.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    helps = {c.dest: c.help for c in sub._choices_actions}
    assert helps == {name: line for name, (_, line) in COMMANDS.items()}


@pytest.fixture(scope="module")
def small_map(tmp_path_factory):
    path = tmp_path_factory.mktemp("map") / "wall.npy"
    occ = np.zeros((48, 48), dtype=bool)
    occ[8:40, 22:26] = True
    np.save(path, occ)
    return path


def test_plan_runs_without_extras(small_map):
    done = _rpnn("plan", "--map", str(small_map), "--start", "4.5,24.5", "--goal", "44.5,24.5",
                 "--json")  # fmt: skip
    assert done.returncode == 0, done.stderr
    record = json.loads(done.stdout)
    assert record["planner"] == "rrt-star" and record["success"]


@pytest.mark.parametrize(
    ("args", "extra"),
    [
        (["serve", "--port", "0"], "serve"),
        (["plan", "--planner", "ompl-rrt-star"], "ompl"),
        (["plan", "--planner", "rpnn-rrt-star", "--backend", "onnxruntime"], "onnxruntime"),
        (["generate", "--count", "2", "--size", "64", "--executor", "dask"], "dask"),
    ],
    ids=["serve", "ompl", "onnxruntime", "dask"],
)
def test_a_missing_extra_is_one_line_and_exit_2(args, extra, small_map, tmp_path):
    if args[0] == "plan":
        args = [*args, "--map", str(small_map), "--start", "4.5,24.5", "--goal", "44.5,24.5"]
    if args[0] == "generate":
        args = [*args, "--out", str(tmp_path / "data"), "--no-progress"]
    done = _rpnn(*args, cwd=tmp_path)
    assert done.returncode == 2, done.stdout + done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert f"pip install 'rpnn[{extra}]'" in lines[0]


def test_help_and_import_load_no_heavy_module():
    code = (
        "import sys, contextlib, io\n"
        "import rpnn\n"
        "assert 'numpy' not in sys.modules, 'import rpnn loaded numpy'\n"
        "from rpnn.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()), contextlib.suppress(SystemExit):\n"
        "    main(['--help'])\n"
        "heavy = {'numpy', 'numba', 'scipy', 'torch', 'matplotlib'} & set(sys.modules)\n"
        "assert not heavy, heavy\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr

"""Cold start of the command line: a fresh process per call, as a user runs ``rpnn``.

    .venv/bin/python benchmarks/cold_start.py --runs 10

Times, as wall clock of a whole fresh process (interpreter start, imports, numba loading
its cached kernels, the work, exit):

* ``rpnn --help``;
* ``rpnn plan`` with ``rrt-star`` on the 256 x 256 map of ``benchmarks/problems/table4-s1``
  (c* from the exact oracle, stop at 1.03 c* or 5 000 samples).

Bytecode caching is left on (``PYTHONDONTWRITEBYTECODE`` unset), as on a user's machine.
Each is run ``--runs`` times with numba's cache already populated (the steady state after
the first run) and the median is reported; then once more each with numba's cache in an
empty folder (``NUMBA_CACHE_DIR``), which is what the first run after an install pays:
every kernel compiled. The calls alternate between the two commands, so a change in the
machine's load hits both alike. Results: ``benchmarks/results/cold_start.json`` with
:func:`rpnn.provenance.stamp`.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rpnn.fileio import atomic_write_text
from rpnn.provenance import stamp

HERE = Path(__file__).resolve().parent
PROBLEM = HERE / "problems" / "table4-s1"
RESULTS = HERE / "results" / "cold_start.json"
# The console script a user runs (``python -m rpnn.cli`` where it is not installed).
_SCRIPT = Path(sys.executable).with_name("rpnn")
RPNN = [str(_SCRIPT)] if _SCRIPT.is_file() else [sys.executable, "-m", "rpnn.cli"]


def _commands() -> dict[str, list[str]]:
    _, row = (PROBLEM / "problems.csv").read_text().split()[:2]
    name, sx, sy, gx, gy = row.split(",")
    plan = ["plan", "--map", str(PROBLEM / name), "--start", f"{sx},{sy}", "--goal", f"{gx},{gy}"]
    return {"rpnn --help": ["--help"], "rpnn plan (rrt-star, 256²)": plan}


def _time(args: list[str], env: dict) -> float:
    t0 = time.perf_counter()
    done = subprocess.run([*RPNN, *args], env=env, capture_output=True, text=True, timeout=600)
    elapsed = time.perf_counter() - t0
    if done.returncode != 0:
        raise SystemExit(f"rpnn {' '.join(args)} failed:\n{done.stderr}")
    return elapsed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10, help="warm-cache runs per command (10)")
    args = ap.parse_args()
    # As on a user's machine, Python caches the bytecode it compiles (this workplace sets
    # PYTHONDONTWRITEBYTECODE, which would recompile rpnn's sources in every process).
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    commands = _commands()
    for argv in commands.values():  # populate numba's cache before timing the steady state
        _time(argv, env)
    warm: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(args.runs):
        for name, argv in commands.items():
            warm[name].append(_time(argv, env))
    first: dict[str, float] = {}
    for name, argv in commands.items():
        with tempfile.TemporaryDirectory() as cache:
            first[name] = _time(argv, {**env, "NUMBA_CACHE_DIR": cache})
    rows = {
        name: {
            "median_s": statistics.median(times),
            "min_s": min(times),
            "max_s": max(times),
            "runs_s": times,
            "first_run_after_install_s": first[name],
        }
        for name, times in warm.items()
    }
    out = {"provenance": stamp(), "runs": args.runs, "commands": rows}
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(RESULTS, json.dumps(out, indent=1) + "\n")
    print("| command | median (warm cache) | min – max | first run after install |")
    print("|---|---:|---:|---:|")
    for name, r in rows.items():
        print(f"| `{name}` | {r['median_s']:.2f} s | {r['min_s']:.2f} – {r['max_s']:.2f} s | "
              f"{r['first_run_after_install_s']:.1f} s |")  # fmt: skip


if __name__ == "__main__":
    main()

"""Build and call the C++ OMPL car anchor (``car_anchor.cpp``) from Python.

The binary is compiled by ``build.sh`` into ``benchmarks/ompl_cpp/build/`` (ignored by git)
and rebuilt only when its source, the build script or the system OMPL version change (a
stamp file beside it). Nothing is installed silently: :func:`missing_prerequisites` says
what is missing and :data:`INSTALL_COMMAND` how to get it.

Every planning run is one process (:func:`plan`): OMPL 1.5.2's ``RNG::setSeed`` works only
before its first generator exists, so a fresh process per run is how each run gets its own
seed (``car_anchor.cpp``, "Seeding").

Used by ``benchmarks/ompl_cpp_anchor.py`` and ``tests/test_ompl_cpp_anchor.py``.
"""

from __future__ import annotations

import hashlib
import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "car_anchor.cpp"
BUILD_SCRIPT = HERE / "build.sh"
BUILD_DIR = HERE / "build"
INSTALL_COMMAND = "apt-get update && apt-get install -y libompl-dev g++ pkg-config"
#: The planners of the binary by the name their records carry.
PLANNERS = {"ompl-cpp-rrt-star": "rrtstar", "ompl-cpp-bit-star": "bitstar"}


def missing_prerequisites() -> list[str]:
    """What the build needs and this machine lacks (empty: it can build)."""
    missing = [tool for tool in ("g++", "pkg-config") if shutil.which(tool) is None]
    if "pkg-config" not in missing:
        ok = subprocess.run(["pkg-config", "--exists", "ompl"], capture_output=True).returncode
        if ok != 0:
            missing.append("libompl-dev (pkg-config finds no 'ompl')")
    return missing


def ompl_version() -> str:
    """The system OMPL's version (``pkg-config --modversion ompl``)."""
    out = subprocess.run(["pkg-config", "--modversion", "ompl"], capture_output=True, text=True)
    return out.stdout.strip()


def _stamp() -> str:
    h = hashlib.sha256()
    for p in (SOURCE, BUILD_SCRIPT):
        h.update(p.read_bytes())
    h.update(ompl_version().encode())
    return h.hexdigest()


def build(force: bool = False, out_dir: Path = BUILD_DIR) -> Path:
    """The compiled binary, built first when missing or stale.

    Raises
    ------
    RuntimeError
        When a prerequisite is missing (the message gives the install command) or the
        compiler fails (with its output).
    """
    missing = missing_prerequisites()
    if missing:
        raise RuntimeError(
            f"cannot build the C++ OMPL anchor, missing: {', '.join(missing)}; "
            f"install with (as root): {INSTALL_COMMAND}"
        )
    binary = Path(out_dir) / "car_anchor"
    stamp_file = Path(out_dir) / "car_anchor.stamp"
    stamp = _stamp()
    if not force and binary.exists() and stamp_file.exists() and stamp_file.read_text() == stamp:
        return binary
    res = subprocess.run(["sh", str(BUILD_SCRIPT), str(out_dir)], capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"building {SOURCE.name} failed:\n{res.stdout}{res.stderr}")
    stamp_file.write_text(stamp)
    return binary


def write_occ(path: str | Path, occ: np.ndarray) -> Path:
    """Write an occupancy grid ``(H, W)`` (``True`` = obstacle) as the binary's map file:
    ``rpnn-occ H W\\n`` and ``H * W`` bytes, row-major."""
    occ = np.ascontiguousarray(occ, dtype=np.uint8)
    h, w = occ.shape
    p = Path(path)
    p.write_bytes(f"rpnn-occ {h} {w}\n".encode() + occ.tobytes())
    return p


def _fp_arg(fp_params) -> str:
    return ",".join(repr(float(v)) for v in np.asarray(fp_params, dtype=np.float64))


def _pose_arg(pose) -> str:
    return ",".join(repr(float(v)) for v in pose)


def _run(args: list[str], stdin: str = "", timeout: float | None = None) -> str:
    res = subprocess.run(args, input=stdin, capture_output=True, text=True, timeout=timeout)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(args[:2])} failed ({res.returncode}): {res.stderr.strip()}")
    return res.stdout


def check_poses(binary: Path, occ_file: Path, fp_params, poses, repeat: int = 1):
    """The C++ checker's verdict at each pose.

    Parameters
    ----------
    binary, occ_file : Path
    fp_params : array_like of shape (4,)
        :meth:`rpnn.maps.poses.Footprint.kernel_params`.
    poses : array_like of shape (N, 3)
    repeat : int
        Timed passes over the poses.

    Returns
    -------
    free : ndarray of shape (N,), bool
    ns_per_check : float
        Mean time of one check over the ``repeat`` passes.
    """
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    text = "\n".join(f"{x!r} {y!r} {t!r}" for x, y, t in poses.tolist()) + "\n"
    out = _run([str(binary), "check", str(occ_file), "--fp", _fp_arg(fp_params),
                "--repeat", str(int(repeat))], text).splitlines()  # fmt: skip
    free = np.frombuffer(out[0].encode(), dtype=np.uint8) == ord("1") if poses.size else None
    ns = float(out[1].split()[1])
    return (np.zeros(0, dtype=bool) if free is None else free), ns


def segment_counts(binary: Path, occ_file: Path, robot, pairs):
    """OMPL's distance and the states its motion validator checks, per pose pair.

    Parameters
    ----------
    robot : rpnn.maps.poses.CarRobot
    pairs : array_like of shape (N, 6)
        ``(x1, y1, t1, x2, y2, t2)`` rows.

    Returns
    -------
    distance : ndarray of shape (N,), float64
    checks : ndarray of shape (N,), int64
        ``-1`` where the motion is not free.
    """
    pairs = np.asarray(pairs, dtype=np.float64).reshape(-1, 6)
    text = "\n".join(" ".join(repr(v) for v in row) for row in pairs.tolist()) + "\n"
    out = _run([str(binary), "segments", str(occ_file), "--radius", repr(robot.turning_radius),
                "--reverse", "1" if robot.reverse else "0",
                "--fp", _fp_arg(robot.footprint.kernel_params()),
                "--check-step", repr(robot.check_step)], text)  # fmt: skip
    rows = [line.split() for line in out.splitlines()]
    return (np.array([float(r[0]) for r in rows]), np.array([int(r[1]) for r in rows]))


def plan(
    binary: Path,
    occ_file: Path,
    problem,
    planner: str,
    seed: int,
    *,
    time_limit: float,
    target: float | None,
    step: float,
    goal_radius: float,
    rewire: float,
    batch: int = 100,
    max_iterations: int = 1_000_000,
) -> dict:
    """One run of OMPL's C++ planner in its own process: the binary's JSON record.

    Parameters
    ----------
    problem : rpnn.maps.poses.CarProblem
    planner : {"ompl-cpp-rrt-star", "ompl-cpp-bit-star"}
    seed : int
        OMPL's global seed for this run (> 0).
    target : float or None
        Stop at this cost (``None``: run to the limit or the budget).
    step, goal_radius, rewire, batch : the planner parameters (OMPL's range, the goal
        radius in steering length, OMPL's rewire factor, BIT*'s samples per batch).

    Returns
    -------
    dict
        ``solved``, ``reached``, ``cost``, ``time_s``, ``first_solution_s``, ``reached_s``,
        ``crashed`` (an assertion of OMPL's ended the run: ``car_anchor.cpp``) and
        ``crash_message``,
        ``samples``, ``vertices``, ``state_checks``, ``motion_checks``, ``trace`` (``[time,
        cost]`` at each improvement), ``poses`` (``(K, 3)`` list), ``ompl_seed``,
        ``ompl_version``, ``longest_valid_segment``, ``rewire_factor``.
    """
    robot = problem.robot
    args = [
        str(binary), "plan", str(occ_file), "--planner", PLANNERS[planner],
        "--start", _pose_arg(problem.start), "--goal", _pose_arg(problem.goal),
        "--radius", repr(float(robot.turning_radius)), "--reverse", "1" if robot.reverse else "0",
        "--fp", _fp_arg(robot.footprint.kernel_params()), "--check-step", repr(robot.check_step),
        "--seed", str(int(seed)), "--time-limit", repr(float(time_limit)),
        "--target", repr(float(target)) if target is not None else "nan",
        "--range", repr(float(step)), "--goal-radius", repr(float(goal_radius)),
        "--rewire", repr(float(rewire)), "--batch", str(int(batch)),
        "--max-iterations", str(int(max_iterations)),
    ]  # fmt: skip
    timeout = None if math.isinf(time_limit) else 60 + 4 * time_limit
    res = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
    assertion = [line for line in res.stderr.splitlines() if "Assertion" in line]
    if res.returncode != 0:
        if not assertion:
            raise RuntimeError(f"car_anchor plan failed ({res.returncode}): {res.stderr.strip()}")
        # a second assertion while the result was read: the run, with nothing to show
        rec = {"solved": False, "reached": False, "cost": None, "time_s": None,
               "first_solution_s": None, "reached_s": None, "samples": 0, "vertices": 0,
               "crashed": True, "trace": [], "poses": []}  # fmt: skip
    else:
        rec = json.loads(res.stdout)
    rec["crash_message"] = assertion[0] if rec["crashed"] and assertion else None
    for key in ("cost", "first_solution_s", "reached_s"):
        if rec[key] is None:
            rec[key] = math.inf if key == "cost" else None
    return rec

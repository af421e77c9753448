"""A region predictor in its own process, so that planning and inference share no GIL.

Asynchronous guidance (:attr:`rpnn.guided.Guidance.mode`) plans while the network runs.
In a second *thread* the two halve each other's speed on 2 cores (measured: inference
5.3 -> 10 ms beside RRT*, the planner slowed as much): the planner's Python loop and the
network's encoding and resampling take turns on the interpreter lock at every NumPy call.
In a second *process* they do not (6.6 ms beside RRT*, the planner at full speed;
BENCHMARKS.md, "Guidance that pays"). A :class:`PredictorWorker` is that process: it
loads the same checkpoint on the same backend, precision and thread count as the
predictor it stands for, and answers one problem at a time with the region probabilities
(repaired there too, when the planner repairs) and the times measured inside it. The map
goes in and the probabilities come out through two memory-mapped files (in ``/dev/shm``
where there is one); the pipe carries only the small request and reply.

One worker per predictor configuration lives as long as the interpreter
(:func:`worker_for`; started on first use, its start-up counted as load time, stopped at
exit). The child is ``python -m rpnn.guided.worker``: length-prefixed pickles on its
standard input and output, nothing else, so it does not re-import the caller's
``__main__`` as :mod:`multiprocessing` would.
"""

from __future__ import annotations

import atexit
import os
import pickle
import struct
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import numpy as np

from rpnn.errors import BackendError
from rpnn.maps.grid import PlanningProblem

__all__ = ["PredictorWorker", "close_workers", "worker", "worker_for"]

_HEADER = struct.Struct("<Q")


def _send(stream: BinaryIO, obj) -> None:
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(_HEADER.pack(len(data)) + data)
    stream.flush()


def _recv(stream: BinaryIO):
    head = stream.read(_HEADER.size)
    if len(head) < _HEADER.size:
        raise EOFError("the predictor process ended")
    (n,) = _HEADER.unpack(head)
    return pickle.loads(stream.read(n))


@dataclass(frozen=True)
class _Key:
    path: str
    backend: str
    precision: str
    threads: int | None


class PredictorWorker:
    """A child process holding one loaded :class:`~rpnn.inference.RegionPredictor`.

    Parameters
    ----------
    path : str or path
        The ``.safetensors`` checkpoint (or run directory).
    backend, precision : str
        As in :meth:`rpnn.inference.RegionPredictor.load` (``"auto"`` is resolved in the
        child; :attr:`runtime` says what it chose).
    threads : int, optional
        Inference threads (``None``: the child's default).

    Raises
    ------
    CheckpointError, BackendError
        If the child cannot load the model (its exception, raised here), or cannot start.
    """

    def __init__(self, path, backend: str = "auto", precision: str = "auto",
                 threads: int | None = None):  # fmt: skip
        t0 = time.perf_counter()
        self._lock = threading.Lock()
        self._buffers: tuple[str, np.memmap, np.memmap] | None = None  # (stem, map, prob)
        self._proc = subprocess.Popen(
            [sys.executable, "-m", "rpnn.guided.worker"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=_child_env(),
        )  # fmt: skip
        _send(self._proc.stdin, (str(path), backend, precision, threads))
        status, payload = self._reply()
        if status != "ready":
            self.close()
            if isinstance(payload, BaseException):
                raise payload  # the child's CheckpointError or BackendError, as it is
            raise BackendError(f"the predictor process could not start: {payload}")
        self.runtime: dict = payload["runtime"]
        self.shapes: set[tuple[int, int]] = set()
        self.load_time_s = time.perf_counter() - t0

    def _reply(self):
        try:
            return _recv(self._proc.stdout)
        except (EOFError, pickle.UnpicklingError, OSError) as exc:
            return "error", f"{exc} (exit code {self._proc.poll()})"

    def prepare(self, map_shape: tuple[int, int]) -> None:
        """Compile for ``map_shape`` in the child (one-off, added to :attr:`load_time_s`)."""
        shape = (int(map_shape[0]), int(map_shape[1]))
        if shape in self.shapes:
            return
        t0 = time.perf_counter()
        self._call(("prepare", shape))
        self.shapes.add(shape)
        self.load_time_s += time.perf_counter() - t0

    def probabilities(self, problem: PlanningProblem, repair=None) -> tuple[np.ndarray, dict]:
        """The region probabilities of ``problem``, repaired by ``repair`` if given.

        Parameters
        ----------
        problem : PlanningProblem or CarProblem
            A car's poses and robot travel with the request (the model encodes them).
        repair : RegionRepair, optional
            Applied in the child after the prediction (a car's region on the reference
            point's problem, :func:`rpnn.planning.car.projection`).

        Returns
        -------
        prob : ndarray of shape (H, W), float32
        figures : dict
            ``inference_time_s`` (in the child: encoding to probabilities at map
            resolution); with a repair also ``repair_time_s``, ``region_connected`` and
            ``repair_cells``.
        """
        occ = problem.map.occupancy
        stem, occ_buf, prob_buf = self._buffers_for(occ.size)
        flat = occ_buf[: occ.size]
        flat[:] = occ.ravel()
        robot = getattr(problem, "robot", None)  # a CarProblem's: its poses go as they are
        ends = (problem.start, problem.goal) if robot is not None else (
            problem.start_xy, problem.goal_xy)  # fmt: skip
        request = (occ.shape, tuple(ends[0]), tuple(ends[1]), robot, repair)
        figures = self._call(("predict", (stem, *request)))
        return np.array(prob_buf[: occ.size]).reshape(occ.shape), figures

    def _buffers_for(self, size: int):
        """The map and probability files, grown to hold ``size`` cells."""
        if self._buffers is None or self._buffers[1].size < size:
            self._drop_buffers()
            fd, stem = tempfile.mkstemp(prefix="rpnn-guidance-", dir=_SHM)
            os.close(fd)
            occ = np.memmap(stem + ".map", dtype=np.bool_, mode="w+", shape=(size,))
            prob = np.memmap(stem + ".prob", dtype=np.float32, mode="w+", shape=(size,))
            self._buffers = (stem, occ, prob)
        return self._buffers

    def _drop_buffers(self) -> None:
        if self._buffers is None:
            return
        stem = self._buffers[0]
        self._buffers = None
        for suffix in ("", ".map", ".prob"):
            try:
                os.unlink(stem + suffix)
            except OSError:
                pass

    def _call(self, request):
        with self._lock:  # one request at a time: the child serves them in turn
            if self._proc.poll() is not None:
                raise BackendError("the predictor process has ended; start a new one")
            _send(self._proc.stdin, request)
            status, payload = self._reply()
        if status == "error":
            raise payload if isinstance(payload, BaseException) else BackendError(str(payload))
        return payload

    def close(self) -> None:
        """Stop the child (waits a second, then kills it)."""
        proc = self._proc
        if proc.poll() is None:
            try:
                _send(proc.stdin, None)
                proc.wait(timeout=1.0)
            except (OSError, subprocess.TimeoutExpired):
                proc.kill()
                proc.wait()
        for stream in (proc.stdin, proc.stdout):
            stream.close()
        self._drop_buffers()


#: Where the buffer files go: memory, not disk, where the system has it.
_SHM = "/dev/shm" if os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK) else None


def _child_env() -> dict:
    env = dict(os.environ)
    src = str(Path(__file__).resolve().parents[2])  # the rpnn the caller runs, even uninstalled
    env["PYTHONPATH"] = os.pathsep.join(p for p in (src, env.get("PYTHONPATH")) if p)
    return env


_WORKERS: dict[_Key, PredictorWorker] = {}
_WORKERS_LOCK = threading.Lock()


def worker_for(predictor, threads: int | None = None) -> PredictorWorker | None:
    """The worker process standing for a loaded ``predictor`` (same file, backend and
    precision; ``threads`` inference threads, default the predictor's), or ``None`` when
    it cannot have one (a predictor without a checkpoint file, e.g. a test double)."""
    path = getattr(predictor, "path", None)
    if path is None or not Path(path).is_file():
        return None
    return worker(path, predictor.backend, predictor.precision, threads or predictor.threads)


def worker(path, backend: str = "auto", precision: str = "auto",
           threads: int | None = None) -> PredictorWorker:  # fmt: skip
    """The worker process for a checkpoint file and runtime choice, started on first use
    and kept for the next runs (one per configuration).

    Raises
    ------
    CheckpointError, BackendError
        If the model cannot be loaded there.
    """
    key = _Key(str(Path(path).resolve()), backend, precision, threads)
    with _WORKERS_LOCK:
        if key not in _WORKERS:
            _WORKERS[key] = PredictorWorker(key.path, backend, precision, threads)
        return _WORKERS[key]


@atexit.register
def close_workers() -> None:
    """Stop every worker process (at exit, or to free their memory)."""
    with _WORKERS_LOCK:
        workers = list(_WORKERS.values())
        _WORKERS.clear()
    for w in workers:
        w.close()


# ------------------------------------------------------------------------------ the child


def _serve(stdin: BinaryIO, stdout: BinaryIO) -> None:
    try:
        from rpnn.inference import RegionPredictor

        path, backend, precision, threads = _recv(stdin)
        pred = RegionPredictor.load(path, backend=backend, precision=precision, threads=threads)
    except Exception as exc:  # noqa: BLE001 - the parent raises it
        _send(stdout, ("error", exc))
        return
    _send(stdout, ("ready", {"runtime": pred.runtime()}))
    files: dict[str, tuple[np.memmap, np.memmap]] = {}
    while (request := _recv(stdin)) is not None:
        kind, arg = request
        try:
            if kind == "prepare":
                _warm_up(pred, arg)
                _send(stdout, ("ok", None))
            else:
                _send(stdout, ("ok", _predict(pred, files, *arg)))
        except Exception as exc:  # noqa: BLE001 - sent back and raised in the parent
            _send(stdout, ("error", exc))


def _warm_up(pred, shape) -> None:
    """Compile for ``shape`` and run once, the repair too: a first request pays no JIT or
    cold runtime (load time, not inference time)."""
    from rpnn.maps.grid import GridMap
    from rpnn.planning.repair import RegionRepair

    pred.prepare(shape)
    h, w = int(shape[0]), int(shape[1])
    grid = GridMap(np.zeros((h, w), dtype=bool))
    problem = PlanningProblem(grid, (0.5, 0.5), (w - 0.5, h - 0.5))
    if getattr(pred, "encoding", None) == "car":  # a car model encodes poses and a robot
        from rpnn.maps.poses import CarProblem, CarRobot, Footprint

        robot = CarRobot(min(1.0, h / 2, w / 2), Footprint.disc(0.25))
        pred.probabilities([CarProblem(grid, (0.5, 0.5, 0.0), (w - 0.5, h - 0.5, 0.0), robot)])
    else:
        pred.probabilities([problem])
    RegionRepair().apply(np.zeros((h, w)), problem)  # an empty region: the repair's whole path


def _predict(pred, files: dict, stem: str, shape, start, goal, robot, repair) -> dict:
    """Predict (and repair) the problem whose map is in ``stem``'s file (a car's when
    ``robot`` is given: ``start`` and ``goal`` are poses); the probabilities go into its
    ``.prob`` file."""
    from rpnn.maps.grid import GridMap

    if stem not in files:
        files.clear()  # the parent grew its buffers: the old files are gone
        files[stem] = (np.memmap(stem + ".map", dtype=np.bool_, mode="r"),
                       np.memmap(stem + ".prob", dtype=np.float32, mode="r+"))  # fmt: skip
    occ_buf, prob_buf = files[stem]
    n = int(shape[0]) * int(shape[1])
    grid = GridMap(np.array(occ_buf[:n]).reshape(shape))
    reference = problem = PlanningProblem(grid, start, goal) if robot is None else None
    if robot is not None:
        from rpnn.maps.poses import CarProblem
        from rpnn.planning.car import projection

        problem = CarProblem(grid, start, goal, robot)
        reference = projection(problem)
    pred.prepare(problem.map.shape)
    t0 = time.perf_counter()
    prob = pred.probabilities([problem])[0]
    figures = {"inference_time_s": time.perf_counter() - t0}
    if repair is not None:
        t0 = time.perf_counter()
        fixed = repair.apply(prob, reference)
        prob = fixed.prob
        figures.update(
            repair_time_s=time.perf_counter() - t0,
            region_connected=fixed.connected_before,
            repair_cells=fixed.added_cells,
        )
    prob_buf[:n] = np.asarray(prob, dtype=np.float32).ravel()
    return figures


if __name__ == "__main__":
    out = sys.stdout.buffer
    sys.stdout = sys.stderr  # nothing but replies on the pipe
    _serve(sys.stdin.buffer, out)

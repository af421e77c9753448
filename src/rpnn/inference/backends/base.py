"""What every backend's runner does: network input in, logits out, compiled per shape.

A runner (:class:`Runner`) runs one loaded network: :meth:`Runner.run` maps an input batch
``x`` of shape ``(B, C, H, W)``, float32, to the logits ``(B, 1, H, W)``, float32 (numpy
both ways). :meth:`Runner.prepare` does the one-off work for an input shape (compiling
it, the first run's allocations) and returns the seconds it took, which the predictor
books as load time (docs/architecture.md: ``load_time_s``, never ``inference_time_s``).
"""

from __future__ import annotations

import time
from collections import OrderedDict

import numpy as np

__all__ = ["MAX_SHAPES", "Runner"]

#: Input shapes a runner keeps ready (compiled) at once; the least recent is dropped.
MAX_SHAPES = 8


class Runner:
    """Base class of the backends' runners.

    Subclasses set :attr:`backend` and implement ``_compile(shape) -> state`` (what
    ``_run`` needs for that input shape) and ``_run(state, x) -> logits``.

    Attributes
    ----------
    backend : str
        Backend name (a key of :data:`rpnn.inference.backends.BACKENDS`).
    precision : str
        ``"f32"`` or a reduced precision (``"bf16"``).
    threads : int
        Threads the backend computes with.
    """

    backend = ""

    def __init__(self, precision: str, threads: int) -> None:
        self.precision = precision
        self.threads = threads
        self._ready: OrderedDict[tuple[int, ...], object] = OrderedDict()

    def _compile(self, shape: tuple[int, ...]) -> object:
        raise NotImplementedError

    def _run(self, state: object, x: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def prepare(self, shape: tuple[int, ...]) -> float:
        """Make input ``shape`` ``(B, C, H, W)`` ready; seconds spent (0 if it was ready)."""
        shape = tuple(int(s) for s in shape)
        if shape in self._ready:
            self._ready.move_to_end(shape)
            return 0.0
        t0 = time.perf_counter()
        state = self._compile(shape)
        self._run(state, np.zeros(shape, dtype=np.float32))  # first-run allocations
        self._ready[shape] = state
        while len(self._ready) > MAX_SHAPES:
            self._ready.popitem(last=False)
        return time.perf_counter() - t0

    def run(self, x: np.ndarray) -> np.ndarray:
        """Logits of a batch.

        Parameters
        ----------
        x : ndarray of shape (B, C, H, W), float32
            ``H, W`` multiples of :data:`rpnn.maps.encoding.NET_MULTIPLE`.

        Returns
        -------
        ndarray of shape (B, 1, H, W), float32
        """
        x = np.ascontiguousarray(x, dtype=np.float32)
        self.prepare(x.shape)  # a no-op once the caller has prepared the shape
        return self._run(self._ready[x.shape], x)

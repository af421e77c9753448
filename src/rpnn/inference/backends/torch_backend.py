"""The reference backend: the torch network itself, float32, eager, channels-last (the
faster convolution layout on CPU and CUDA, as in training).

It runs wherever torch runs (also on CUDA); :func:`torch.set_num_threads` is
process-wide, so loading it with a thread count sets torch's for the whole process.
"""

from __future__ import annotations

import numpy as np
import torch

from rpnn.errors import BackendError
from rpnn.inference.backends.base import Runner

__all__ = ["TorchRunner", "load", "supports"]


def supports(precision: str) -> bool:
    """Only float32: the reference precision."""
    return precision == "f32"


class TorchRunner(Runner):
    """Eager torch inference (``torch.inference_mode``) of a loaded network."""

    backend = "torch"

    def __init__(self, model: torch.nn.Module, threads: int | None) -> None:
        if threads is not None and threads != torch.get_num_threads():
            torch.set_num_threads(threads)
        super().__init__("f32", torch.get_num_threads())
        self.model = model.eval().to(memory_format=torch.channels_last)
        self.device = next(iter(model.parameters()), torch.empty(0)).device

    def _compile(self, shape: tuple[int, ...]) -> torch.nn.Module:
        return self.model

    @torch.inference_mode()
    def _run(self, model: torch.nn.Module, x: np.ndarray) -> np.ndarray:
        x = torch.from_numpy(x).to(self.device).contiguous(memory_format=torch.channels_last)
        logits = model(x).logits
        return logits.float().cpu().numpy()


def load(model: torch.nn.Module, info: dict, *, precision: str, threads: int | None,
         checkpoint=None) -> TorchRunner:  # fmt: skip
    """A runner of ``model`` (``threads=None`` keeps torch's own count: its physical cores,
    unless something in the process changed it)."""
    if precision != "f32":
        raise BackendError(f"the torch backend runs f32 only, not {precision}")
    return TorchRunner(model, threads)

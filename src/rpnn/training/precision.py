"""How a run computes: its precision mode and memory format, resolved once per run.

``config.amp`` is one switch on every device: on CUDA it means float16 autocast with a
gradient scaler; on a CPU with bfloat16 instructions (AVX-512 BF16 or AMX) it means
bfloat16 autocast (no scaler: bf16 has float32's exponent range); on a CPU without them
the run stays in float32 and says so in one log line. Losses and metrics are always
computed in float32 (:func:`rpnn.training.losses.total_loss` disables autocast).

The resolved mode (:attr:`Mode.precision`, :attr:`Mode.memory_format`) is recorded in the
run description; a resume must resolve to the same mode, because bit-exact resume holds
only within one mode (:func:`check_resume`).
"""

from __future__ import annotations

import contextlib
import logging
from dataclasses import dataclass

import torch

from rpnn.errors import ConfigError

log = logging.getLogger(__name__)

__all__ = ["Mode", "check_resume", "cpu_supports_bf16", "resolve_mode"]

PRECISIONS = ("f32", "bf16", "fp16")
MEMORY_FORMATS = ("contiguous", "channels_last")


def cpu_supports_bf16() -> bool:
    """Whether this CPU has native bfloat16 arithmetic (AVX-512 BF16 or AMX tiles)."""
    cpu = torch.cpu
    checks = ("_is_avx512_bf16_supported", "_is_amx_tile_supported")
    return any(bool(getattr(cpu, name, lambda: False)()) for name in checks)


@dataclass(frozen=True)
class Mode:
    """A run's numeric mode.

    Parameters
    ----------
    device_type : {"cpu", "cuda"}
    precision : {"f32", "bf16", "fp16"}
        Autocast dtype of the forward pass (``"f32"`` = no autocast).
    memory_format : {"contiguous", "channels_last"}
        Layout of the model's weights and of every input batch.
    """

    device_type: str
    precision: str = "f32"
    memory_format: str = "contiguous"

    def __post_init__(self) -> None:
        if self.precision not in PRECISIONS:
            raise ConfigError(f"unknown precision {self.precision!r}; valid: {PRECISIONS}")
        if self.memory_format not in MEMORY_FORMATS:
            raise ConfigError(f"unknown memory format {self.memory_format!r}")

    @property
    def scaler(self) -> bool:
        """Whether gradients need a :class:`torch.amp.GradScaler` (float16 only)."""
        return self.precision == "fp16"

    def autocast(self):
        """The forward pass's autocast context (a no-op in float32)."""
        if self.precision == "f32":
            return contextlib.nullcontext()
        dtype = torch.bfloat16 if self.precision == "bf16" else torch.float16
        return torch.autocast(device_type=self.device_type, dtype=dtype)

    def model(self, module: torch.nn.Module) -> torch.nn.Module:
        """``module`` in this mode's memory format (in place, returned for chaining)."""
        if self.memory_format == "channels_last":
            module.to(memory_format=torch.channels_last)
        return module

    def batch(self, x: torch.Tensor) -> torch.Tensor:
        """An input batch ``(B, C, H, W)`` in this mode's memory format."""
        if self.memory_format == "channels_last":
            return x.contiguous(memory_format=torch.channels_last)
        return x

    def record(self) -> dict:
        """What the run description stores."""
        return {"precision": self.precision, "memory_format": self.memory_format}


def resolve_mode(amp: bool, channels_last: bool, device: torch.device) -> Mode:
    """The mode a run with these options uses on ``device``.

    Examples
    --------
    >>> resolve_mode(False, False, torch.device("cpu"))
    Mode(device_type='cpu', precision='f32', memory_format='contiguous')
    """
    fmt = "channels_last" if channels_last else "contiguous"
    if not amp:
        return Mode(device.type, "f32", fmt)
    if device.type == "cuda":
        return Mode("cuda", "fp16", fmt)
    if cpu_supports_bf16():
        return Mode("cpu", "bf16", fmt)
    log.info("amp: this CPU has no bfloat16 instructions (AVX-512 BF16 / AMX); training in f32")
    return Mode("cpu", "f32", fmt)


def recorded_mode(record: dict, device_type: str) -> Mode:
    """The mode a run description says its run used.

    Runs recorded before modes were recorded trained contiguous, in float16 on CUDA with
    ``amp`` and in float32 otherwise (amp was CUDA-only then).
    """
    train = record.get("train", {})
    if "precision" in record:
        return Mode(device_type, record["precision"], record.get("memory_format", "contiguous"))
    legacy = "fp16" if device_type == "cuda" and train.get("amp", False) else "f32"
    return Mode(device_type, legacy, "contiguous")


def check_resume(record: dict, mode: Mode, out) -> None:
    """Raise unless the run in ``out`` (``record`` = its description) used ``mode``.

    Raises
    ------
    ConfigError
        The modes differ; the message says which options reproduce the run's mode.
    """
    was = recorded_mode(record, record.get("device", mode.device_type))
    if (was.precision, was.memory_format) == (mode.precision, mode.memory_format):
        return
    hint = []
    if was.precision != mode.precision:
        hint.append(
            "--no-amp" if was.precision == "f32" else f"amp on a machine with {was.precision}"
        )
    if was.memory_format != mode.memory_format:
        hint.append(
            "--no-channels-last" if was.memory_format == "contiguous" else "channels_last on"
        )
    raise ConfigError(
        f"--resume: {out} was trained in {was.precision}/{was.memory_format}, this run would "
        f"use {mode.precision}/{mode.memory_format}, and resume is exact only within one mode; "
        f"resume with {' and '.join(hint)}"
    )

"""Inference backends: the runtimes that turn a network input into logits.

==============  ===========================  ============  ==========================
backend         runtime                      precisions    installed by
==============  ===========================  ============  ==========================
``torch``       torch, eager (reference)     f32           always (rpnn needs torch)
``onnxruntime`` ONNX Runtime, CPU            f32           ``pip install 'rpnn[onnxruntime]'``
``openvino``    OpenVINO, CPU plugin         f32, bf16,    the default install
                                             int8
==============  ===========================  ============  ==========================

:func:`open_runner` picks one. ``backend="auto"`` tries :data:`AUTO_ORDER`, the fastest
first (``benchmarks/bench_inference.py``, BENCHMARKS.md), skipping backends that are not
installed or fail to load the model (one log line each); ``torch`` always works.
``precision="auto"`` chooses by what the CPU has (:func:`rpnn.inference.cpu.native_precisions`):
bfloat16 on AMX or AVX-512 BF16, else int8 on VNNI or AVX2, else float32, each only where
the backend offers it and it was verified for this checkpoint
(:func:`rpnn.inference.precision.verified_record`; int8 also needs the checkpoint's own
shipped int8 model); a verified precision the CPU lacks is skipped with one log line,
and the choice is logged once at INFO. An explicit backend or precision that cannot run
raises :class:`~rpnn.errors.BackendError` naming what to install or choose.
"""

from __future__ import annotations

import importlib
import logging
from dataclasses import dataclass
from pathlib import Path

from rpnn.errors import BackendError, ConfigError
from rpnn.inference.backends.base import Runner
from rpnn.inference.cpu import cpu_flags, native_precisions, requested_threads, resolve_threads
from rpnn.inference.precision import PRECISIONS, REDUCED, int8_model, verified_record

log = logging.getLogger(__name__)

__all__ = [
    "AUTO_ORDER",
    "BACKENDS",
    "BACKEND_CHOICES",
    "Backend",
    "Runner",
    "check_choice",
    "installed_backends",
    "open_runner",
    "require",
]


@dataclass(frozen=True)
class Backend:
    """One row of :data:`BACKENDS`.

    Parameters
    ----------
    name : str
    package : str
        The runtime's import name (whether it is installed).
    module : str
        The rpnn module with ``load(model, info, *, precision, threads, checkpoint)`` and
        ``supports(precision)``.
    extra : str or None
        The pip extra that installs it (``None``: always installed).
    reduced : tuple of str
        Reduced precisions it can run.
    """

    name: str
    package: str
    module: str
    extra: str | None = None
    reduced: tuple[str, ...] = ()

    def installed(self) -> bool:
        """Whether the runtime imports."""
        try:
            importlib.import_module(self.package)
        except ImportError:
            return False
        return True

    def impl(self):
        return importlib.import_module(self.module)

    def supports(self, precision: str) -> bool:
        """Whether this CPU runs ``precision`` natively on this backend."""
        return precision == "f32" or (precision in self.reduced and self.impl().supports(precision))


_PKG = "rpnn.inference.backends"

# fmt: off
#: Backends by name.
BACKENDS: dict[str, Backend] = {
    "torch": Backend("torch", "torch", f"{_PKG}.torch_backend"),
    "onnxruntime": Backend(
        "onnxruntime", "onnxruntime", f"{_PKG}.onnxruntime_backend", extra="onnxruntime"
    ),
    "openvino": Backend(
        "openvino", "openvino", f"{_PKG}.openvino_backend", extra="openvino",
        reduced=("bf16", "int8"),
    ),
}
# fmt: on
#: What ``backend=`` accepts.
BACKEND_CHOICES: tuple[str, ...] = ("auto", *BACKENDS)
#: ``auto``'s order: fastest first on the benchmark machine (BENCHMARKS.md).
AUTO_ORDER: tuple[str, ...] = ("openvino", "onnxruntime", "torch")


def check_choice(backend: str, precision: str) -> None:
    """Raise :class:`~rpnn.errors.ConfigError` for an unknown backend or precision name."""
    if backend not in BACKEND_CHOICES:
        raise ConfigError(f"unknown backend {backend!r}; valid: {', '.join(BACKEND_CHOICES)}")
    if precision not in PRECISIONS:
        raise ConfigError(f"unknown precision {precision!r}; valid: {', '.join(PRECISIONS)}")


def require(backend: str, precision: str = "auto") -> None:
    """Check a backend choice before anything loads: known names, and an explicit
    backend's runtime installed (what :func:`open_runner` would raise, raised early, e.g.
    before a worker process starts; :mod:`rpnn.guided.worker`).

    Raises
    ------
    ConfigError
        An unknown backend or precision name.
    BackendError
        An explicit backend that is not installed (the message names its extra).
    """
    check_choice(backend, precision)
    if backend != "auto" and not BACKENDS[backend].installed():
        raise _not_installed(BACKENDS[backend])


def installed_backends() -> list[str]:
    """Names of the backends whose runtime is installed, in :data:`AUTO_ORDER`."""
    return [name for name in AUTO_ORDER if BACKENDS[name].installed()]


def _not_installed(spec: Backend) -> BackendError:
    return BackendError(
        f"backend {spec.name!r} is not installed: pip install 'rpnn[{spec.extra}]' "
        "(or choose --backend auto or torch)"
    )


#: What each reduced precision needs of the CPU, for messages.
_NEEDS = {"bf16": "AMX or AVX-512 BF16", "int8": "VNNI or AVX2"}


def _precision(spec: Backend, precision: str, checkpoint: Path | None) -> str:
    """The precision ``spec`` runs for a request (see the module docstring)."""
    if precision == "f32":
        return "f32"
    if precision != "auto":
        if precision not in spec.reduced:
            offer = [b for b, s in BACKENDS.items() if precision in s.reduced]
            raise BackendError(
                f"backend {spec.name!r} runs f32 only; {precision} needs --backend "
                f"{' or '.join(offer)} (or --precision auto/f32)"
            )
        if not spec.supports(precision):
            raise BackendError(
                f"this CPU has no native {precision} ({_NEEDS[precision]}): use --precision "
                "f32 or auto"
            )
        if precision == "int8" and int8_model(checkpoint) is None:
            raise BackendError(
                "no int8 model ships for this checkpoint: an int8 model is quantized from "
                "one checkpoint and ships for bundled models only (benchmarks/"
                "quantize_int8.py makes them); use --precision auto or f32"
            )
        return precision
    native = native_precisions()
    for reduced in (p for p in REDUCED if p in spec.reduced):
        if checkpoint is None or verified_record(checkpoint, spec.name, reduced) is None:
            continue
        if reduced in native and spec.supports(reduced):
            return reduced
        log.info(
            "%s: %s was verified for this model but this CPU lacks native %s (%s)",
            spec.name, reduced, reduced, _NEEDS[reduced],
        )  # fmt: skip
    return "f32"


def _log_choice(runner: Runner) -> None:
    """The one INFO line of ``precision="auto"``: what runs, and why."""
    flags = ", ".join(sorted(cpu_flags())) or "none of interest"
    if runner.precision == "f32":
        why = "no reduced precision of this backend is verified for this model and native here"
    else:
        why = f"verified for this model, native on this CPU ({_NEEDS[runner.precision]})"
    log.info(
        "precision auto: %s runs %s (%s; CPU flags: %s)",
        runner.backend, runner.precision, why, flags,
    )  # fmt: skip


def _candidates(backend: str, precision: str, device: str) -> tuple[str, ...]:
    if device != "cpu":
        if backend not in ("auto", "torch"):
            raise BackendError(f"backend {backend!r} runs on the CPU; for {device} use torch")
        return ("torch",)
    if backend != "auto":
        return (backend,)
    if precision in REDUCED:
        offer = tuple(n for n in AUTO_ORDER if precision in BACKENDS[n].reduced)
        return offer
    return AUTO_ORDER


def open_runner(model, info: dict, checkpoint: str | Path | None = None, *,
                backend: str = "auto", precision: str = "auto", threads: int | None = None,
                device: str = "cpu") -> Runner:  # fmt: skip
    """A runner of a loaded network on the chosen backend.

    Parameters
    ----------
    model : torch.nn.Module
        The checkpoint's network (:func:`rpnn.models.checkpoint.load_model`).
    info : dict
        Its run description.
    checkpoint : str or path, optional
        Its ``.safetensors`` file (to find a verified reduced precision).
    backend : str
        ``"auto"`` or a key of :data:`BACKENDS`.
    precision : str
        ``"auto"``, ``"f32"``, ``"bf16"`` or ``"int8"``
        (:data:`rpnn.inference.precision.PRECISIONS`).
    threads : int, optional
        Threads (default: ``$RPNN_THREADS``, else the physical cores;
        :func:`rpnn.inference.cpu.resolve_threads`).
    device : str
        ``"cpu"``, or a torch device for the torch backend.

    Returns
    -------
    Runner

    Raises
    ------
    ConfigError
        An unknown backend or precision name, or a bad thread count.
    BackendError
        An explicit backend that is not installed (the message names the extra) or
        cannot run the model or precision here.
    """
    check_choice(backend, precision)
    resolved = resolve_threads(threads)
    path = Path(checkpoint) if checkpoint is not None else None
    names = _candidates(backend, precision, device)
    if not names:
        raise BackendError(f"no backend runs {precision}; use --precision auto or f32")
    failures = []
    for name in names:
        spec = BACKENDS[name]
        if not spec.installed():
            if backend != "auto":
                raise _not_installed(spec)
            log.debug("backend %s is not installed", name)
            failures.append(f"{name}: not installed")
            continue
        try:
            chosen = _precision(spec, precision, path)
            # torch's thread count is process-wide: set it only when asked to.
            n = requested_threads(threads) if name == "torch" else resolved
            runner = spec.impl().load(model, info, precision=chosen, threads=n, checkpoint=path)
            if precision == "auto":
                _log_choice(runner)
            return runner
        except (BackendError, ConfigError):
            if backend != "auto":
                raise
            failures.append(f"{name}: cannot run {precision}")
        except Exception as exc:  # a runtime that cannot compile this model: try the next
            if backend != "auto":
                raise BackendError(f"backend {name!r} cannot load this model: {exc}") from exc
            log.warning("backend %s cannot load this model (%s); trying the next", name, exc)
            failures.append(f"{name}: {exc}")
    raise BackendError(f"no backend can run this model ({'; '.join(failures)})")

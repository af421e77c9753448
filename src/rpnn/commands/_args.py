"""Argument parsers shared by several subcommands."""

from __future__ import annotations

import argparse


def point(text: str) -> tuple[float, float]:
    """Parse ``"X,Y"`` into a point ``(x, y)`` in cell units."""
    parts = text.split(",")
    try:
        if len(parts) != 2:
            raise ValueError
        return float(parts[0]), float(parts[1])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected a point as X,Y in cell units (e.g. 12.5,40.5), got {text!r}"
        ) from None


def point_or_pose(text: str) -> tuple[float, ...]:
    """Parse ``"X,Y"`` (a point) or ``"X,Y,THETA"`` (a car's pose, THETA in radians)."""
    parts = text.split(",")
    try:
        if len(parts) not in (2, 3):
            raise ValueError
        return tuple(float(v) for v in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected X,Y (a point) or X,Y,THETA (a car's pose, THETA in radians) in cell "
            f"units, e.g. 12.5,40.5 or 12.5,40.5,1.57; got {text!r}"
        ) from None


def _number(text: str, cast, ok, what: str):
    """Parse ``text`` with ``cast`` and check ``ok(value)``; one message for both failures."""
    try:
        value = cast(text)
    except ValueError:
        value = None
    if value is None or not ok(value):
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
    return value


def positive_int(text: str) -> int:
    return _number(text, int, lambda v: v >= 1, "a positive integer")


def positive_float(text: str) -> float:
    return _number(text, float, lambda v: v > 0, "a positive number")


def non_negative_int(text: str) -> int:
    return _number(text, int, lambda v: v >= 0, "an integer >= 0")


def shard_spec(text: str) -> tuple[int, int]:
    """Parse ``"I/K"`` (0 <= I < K) for ``--shard``."""
    try:
        i_text, k_text = text.split("/")
        i, k = int(i_text), int(k_text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected --shard I/K, e.g. 0/4, got {text!r}") from None
    if not 0 <= i < k:
        raise argparse.ArgumentTypeError(f"--shard I/K needs 0 <= I < K, got {text!r}")
    return i, k


def map_size(text: str) -> tuple[int, int]:
    """Parse ``"N"`` or ``"HxW"`` (sides >= 32) for ``--size``."""
    try:
        parts = [int(p) for p in text.lower().split("x")]
    except ValueError:
        parts = []
    if len(parts) == 1:
        parts *= 2
    if len(parts) != 2 or min(parts) < 32:
        raise argparse.ArgumentTypeError(f"--size takes N or HxW with sides >= 32, got {text!r}")
    return parts[0], parts[1]


def add_executor_args(p: argparse.ArgumentParser, *, workers: bool = True) -> None:
    """``--executor``, ``--scheduler`` (and ``--workers``) of :mod:`rpnn.executors`."""
    from rpnn.executors import EXECUTORS

    p.add_argument(
        "--executor",
        choices=EXECUTORS,
        default="local",
        help="where the tasks run: local (this process) or dask (a dask.distributed "
        "cluster; pip install 'rpnn[dask]')",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDR",
        help="Dask scheduler address, e.g. tcp://host:8786 (--executor dask)",
    )
    if workers:
        p.add_argument(
            "--workers",
            type=positive_int,
            help="workers of a local Dask cluster (--executor dask; default: one per CPU)",
        )


def executor_spec(args: argparse.Namespace):
    """The :class:`rpnn.executors.ExecutorSpec` of ``--executor``, ``--scheduler`` and, with
    ``dask``, ``--workers`` (the workers of a local cluster)."""
    from rpnn.errors import ConfigError
    from rpnn.executors import ExecutorSpec

    if args.executor == "local":
        if args.scheduler is not None:
            raise ConfigError("--scheduler is for --executor dask")
        return ExecutorSpec()
    return ExecutorSpec("dask", args.scheduler, getattr(args, "workers", None))


def add_inference_args(p: argparse.ArgumentParser) -> None:
    """``--backend``, ``--precision`` and ``--threads``: how a model's network runs.

    The choices are spelled out here (not imported) so building the parser loads no
    inference runtime; :func:`rpnn.inference.backends.check_choice` holds the same names.
    """
    p.add_argument(
        "--backend",
        default="auto",
        choices=["auto", "torch", "onnxruntime", "openvino"],
        help="inference backend: auto (default) picks the fastest installed one",
    )
    p.add_argument(
        "--precision",
        default="auto",
        choices=["auto", "f32", "bf16", "int8"],
        help="auto (default): bf16 (AMX/AVX-512 BF16) or int8 (VNNI/AVX2) where verified "
        "for the model and native on this CPU, else f32",
    )
    p.add_argument(
        "--threads",
        type=positive_int,
        help="inference threads (default: $RPNN_THREADS, else the physical cores)",
    )


def add_guidance_arg(p: argparse.ArgumentParser, default: str = "auto", why: str = "") -> None:
    """``--guidance``: whether a neural planner plans while its network runs
    (:attr:`rpnn.guided.Guidance.mode`; the names of :data:`rpnn.guided.GUIDANCE_MODES`)."""
    p.add_argument(
        "--guidance",
        default=default,
        choices=["auto", "sync", "async"],
        help="sync: plan once the region is predicted; async: plan at once while a worker "
        "process predicts, switching to the region when it arrives; auto: the planner's "
        f"own (rpnn-rrt-star: async, the others sync; one core: sync). Default: {default}{why}",
    )


def inference_kwargs(args: argparse.Namespace) -> dict:
    """``backend``, ``precision`` and ``threads`` from :func:`add_inference_args` options."""
    return {"backend": args.backend, "precision": args.precision, "threads": args.threads}


def checkpoint_help() -> str:
    """Help text of a ``--checkpoint`` that takes a file, a run or any bundle's name."""
    from rpnn.weights import BUNDLED

    return f".safetensors file, run directory or bundled model name ({', '.join(BUNDLED)})"

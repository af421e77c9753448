"""Multi-process training through ``torchrun``: process-group set-up and small collectives.

Launch any training entry point under ``torchrun`` and it becomes data-parallel::

    torchrun --standalone --nproc_per_node 4 -m rpnn.cli train --data D --model rpnn --out RUN
    torchrun --nnodes 2 --node_rank R --master_addr HOST --master_port 29500 \\
        --nproc_per_node 8 -m rpnn.cli train ...

:func:`init_distributed` reads the variables ``torchrun`` sets (``RANK``,
``LOCAL_RANK``, ``WORLD_SIZE``, ``MASTER_ADDR``, ``MASTER_PORT``) and joins the process
group with the ``nccl`` backend on CUDA and ``gloo`` on CPU. Without them (a plain
``python``/``rpnn`` process) it returns a single-process :class:`DistInfo` and the
collectives below are no-ops. Only rank 0 writes files (see :mod:`rpnn.training.loop`).
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass

import torch
import torch.distributed as dist

from rpnn.errors import ConfigError

log = logging.getLogger(__name__)

__all__ = [
    "DistInfo",
    "all_reduce_sum",
    "any_rank",
    "barrier",
    "broadcast_buffers",
    "cleanup",
    "init_distributed",
    "mean_over_ranks",
    "wrap_model",
]


@dataclass(frozen=True)
class DistInfo:
    """Where this process stands in a (possibly single-process) job.

    Attributes
    ----------
    rank, local_rank, world_size : int
        Global rank, rank on this node, number of processes.
    device : torch.device
        The device this process trains on (``cuda:LOCAL_RANK`` under CUDA).
    backend : str or None
        ``"nccl"`` or ``"gloo"``; ``None`` when not distributed.
    owns_group : bool
        Whether :func:`init_distributed` created the process group (and so
        :func:`cleanup` destroys it).
    """

    rank: int = 0
    local_rank: int = 0
    world_size: int = 1
    device: torch.device = torch.device("cpu")
    backend: str | None = None
    owns_group: bool = False

    @property
    def distributed(self) -> bool:
        return self.world_size > 1

    @property
    def is_main(self) -> bool:
        """Rank 0: the process that writes checkpoints, logs and prints."""
        return self.rank == 0


def _pick_device(preference: str, local_rank: int) -> torch.device:
    if preference not in ("auto", "cpu", "cuda"):
        raise ConfigError(f"unknown device {preference!r}; valid: auto, cpu, cuda")
    if preference == "cuda" and not torch.cuda.is_available():
        raise ConfigError("--device cuda was asked for but no CUDA GPU is available")
    if preference == "cpu" or not torch.cuda.is_available():
        return torch.device("cpu")
    return torch.device("cuda", local_rank % torch.cuda.device_count())


def init_distributed(device: str = "auto") -> DistInfo:
    """Join the ``torchrun`` process group if there is one.

    Parameters
    ----------
    device : {"auto", "cpu", "cuda"}
        ``"auto"`` = CUDA when available. Under CUDA each process uses GPU
        ``LOCAL_RANK``.

    Returns
    -------
    DistInfo

    Raises
    ------
    ConfigError
        ``device="cuda"`` without a GPU, or malformed ``torchrun`` variables.
    """
    try:
        world = int(os.environ.get("WORLD_SIZE", "1"))
        rank = int(os.environ.get("RANK", "0"))
        local_rank = int(os.environ.get("LOCAL_RANK", "0"))
    except ValueError as exc:
        raise ConfigError(f"bad torchrun environment (RANK/LOCAL_RANK/WORLD_SIZE): {exc}") from None
    dev = _pick_device(device, local_rank)
    if dev.type == "cuda":
        torch.cuda.set_device(dev)
    if dist.is_available() and dist.is_initialized():
        return DistInfo(
            dist.get_rank(), local_rank, dist.get_world_size(), dev, dist.get_backend(), False
        )
    if world <= 1:
        return DistInfo(0, 0, 1, dev, None, False)
    if not dist.is_available():
        raise ConfigError("this PyTorch build has no torch.distributed; run a single process")
    backend = "nccl" if dev.type == "cuda" else "gloo"
    dist.init_process_group(backend=backend, init_method="env://")
    log.info("rank %d/%d joined the %s process group on %s", rank, world, backend, dev)
    return DistInfo(dist.get_rank(), local_rank, dist.get_world_size(), dev, backend, True)


def cleanup(info: DistInfo) -> None:
    """Leave the process group if :func:`init_distributed` created it."""
    if info.owns_group and dist.is_initialized():
        dist.destroy_process_group()


def barrier(info: DistInfo) -> None:
    """Wait for every rank (no-op in a single process)."""
    if info.distributed:
        if info.backend == "nccl":
            dist.barrier(device_ids=[info.device.index])
        else:
            dist.barrier()


def all_reduce_sum(info: DistInfo, values: list[float]) -> list[float]:
    """Sum a few floats over every rank (identity in a single process)."""
    if not info.distributed:
        return [float(v) for v in values]
    t = torch.tensor(values, dtype=torch.float64, device=info.device)
    dist.all_reduce(t, op=dist.ReduceOp.SUM)
    return [float(v) for v in t.cpu()]


def mean_over_ranks(info: DistInfo, sums: dict[str, float], n: int) -> dict[str, float]:
    """Means over every rank's samples, from each rank's ``sums`` over its ``n`` samples.

    Examples
    --------
    >>> mean_over_ranks(DistInfo(), {"loss": 6.0}, 3)
    {'loss': 2.0}
    """
    keys = sorted(sums)
    reduced = all_reduce_sum(info, [sums[k] for k in keys] + [float(n)])
    return {k: v / reduced[-1] for k, v in zip(keys, reduced[:-1], strict=True)}


def broadcast_buffers(info: DistInfo, module: torch.nn.Module) -> None:
    """Copy rank 0's buffers (e.g. batch-norm running statistics) to every rank."""
    if info.distributed:
        for b in module.buffers():
            dist.broadcast(b, src=0)


def any_rank(info: DistInfo, flag: bool) -> bool:
    """Whether ``flag`` is true on at least one rank (e.g. "I failed, stop everyone")."""
    return all_reduce_sum(info, [1.0 if flag else 0.0])[0] > 0


def wrap_model(info: DistInfo, model: torch.nn.Module) -> torch.nn.Module:
    """``model`` wrapped in :class:`~torch.nn.parallel.DistributedDataParallel` when
    distributed (``model`` itself otherwise); the wrapper broadcasts rank 0's weights.

    Load resumed weights into ``model`` before wrapping it.
    """
    if not info.distributed:
        return model
    from torch.nn.parallel import DistributedDataParallel

    # static_graph: the same parameters take part in every iteration, so DDP copes with
    # parameters that a loss leaves without gradient (e.g. unused side heads) without
    # find_unused_parameters' per-iteration graph traversal.
    return DistributedDataParallel(
        model,
        device_ids=[info.device.index] if info.device.type == "cuda" else None,
        static_graph=True,
    )

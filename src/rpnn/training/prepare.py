"""What one rank does before the first epoch of :func:`rpnn.training.loop.train`.

Each function is one step of the set-up, in the order the loop calls them:
:func:`prepare` (loss, datasets, the freshly initialised model, whether to resume),
:func:`place_model` (device, memory format), :func:`optimisers` (Adam, the schedule, the
gradient scaler) and :func:`loaders`. The seeding that makes a resumed run equal an
uninterrupted one is here too: :func:`epoch_seed` and :func:`backend_flags`.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader, DistributedSampler, RandomSampler, Sampler, Subset

from rpnn.data.augment import Augmentation
from rpnn.data.reader import CempDataset
from rpnn.data.torch_dataset import RegionDataset
from rpnn.errors import ConfigError, DatasetError
from rpnn.models import build_model
from rpnn.training import distributed as D
from rpnn.training import rundir
from rpnn.training.config import TrainConfig
from rpnn.training.losses import LossConfig, loss_preset
from rpnn.training.precision import Mode, check_resume

__all__ = [
    "Loaders",
    "Prepared",
    "backend_flags",
    "epoch_seed",
    "loaders",
    "optimisers",
    "place_model",
    "prepare",
]


def epoch_seed(seed: int, epoch: int) -> int:
    """The seed of epoch ``epoch`` (0-based) of a run seeded with ``seed``.

    Examples
    --------
    >>> epoch_seed(0, 1) == epoch_seed(0, 1) != epoch_seed(0, 2)
    True
    """
    return int(np.random.SeedSequence([int(seed), int(epoch)]).generate_state(1, np.uint64)[0] >> 1)


@contextlib.contextmanager
def backend_flags(device: torch.device):
    """Deterministic kernels on CPU (cheap there); cuDNN autotuning on CUDA (fast there).

    The flags are global; they are put back as they were on exit.
    """
    if device.type == "cuda":
        before = torch.backends.cudnn.benchmark
        torch.backends.cudnn.benchmark = True
        try:
            yield
        finally:
            torch.backends.cudnn.benchmark = before
        return
    before = torch.are_deterministic_algorithms_enabled()
    warn_only = torch.is_deterministic_algorithms_warn_only_enabled()
    torch.use_deterministic_algorithms(True, warn_only=True)
    try:
        yield
    finally:
        torch.use_deterministic_algorithms(before, warn_only=warn_only)


@dataclass(frozen=True)
class Prepared:
    """What :func:`prepare` returns.

    Attributes
    ----------
    loss : LossConfig
    cemp : CempDataset
        The dataset (its manifest is recorded in the run).
    train_ds, val_ds : RegionDataset
        The ``train`` split (augmented as the config says) and the ``val`` split.
    model : torch.nn.Module
        Freshly initialised, on the CPU.
    resume : bool
        Whether the run continues from the run directory's resume point.
    """

    loss: LossConfig
    cemp: CempDataset
    train_ds: RegionDataset
    val_ds: RegionDataset
    model: torch.nn.Module
    resume: bool


def prepare(data_dir: Path, config: TrainConfig, out: Path, resume: bool, mode: Mode) -> Prepared:
    """Loss preset, datasets and the freshly initialised model; whether to resume.

    The weights are initialised right after ``torch.manual_seed(config.seed)``.

    Raises
    ------
    DatasetError
        A split without samples (or not a dataset).
    ConfigError
        A model input not divisible by 16, or a bad config / run directory
        (:func:`rpnn.training.rundir.check_run`).
    """
    loss = loss_preset(config.loss)
    cemp = CempDataset(data_dir, in_memory=config.in_memory)
    kw = {
        "resolution": config.resolution,
        "encoding": config.encoding,
        "label": config.label,
        "mark_radius": config.mark_radius_px,
    }
    augment = Augmentation(
        symmetries=config.symmetries,
        fresh_pairs=config.fresh_pairs,
        min_distance_fraction=cemp.manifest["params"].get("min_distance_fraction", 0.5),
    )
    train_ds = RegionDataset(cemp, "train", augment=augment, seed=config.seed, **kw)
    val_ds = RegionDataset(cemp, "val", **kw)
    for name, ds in (("train", train_ds), ("val", val_ds)):
        if len(ds) == 0:
            raise DatasetError(
                f"{data_dir} has no {name} samples; generate a larger dataset "
                "(at least 10 maps for an 8:1:1 split)"
            )
    if any(s % 16 for s in train_ds.shape):
        raise ConfigError(
            f"the model input {train_ds.shape[0]}x{train_ds.shape[1]} (maps "
            f"{cemp.shape[0]}x{cemp.shape[1]} at --resolution {config.resolution}) must "
            "have both sides divisible by 16: choose another --resolution"
        )
    torch.manual_seed(config.seed)
    model = build_model(config.model)
    do_resume = rundir.check_run(out, config, cemp.manifest["dataset_sha256"], resume)
    if do_resume:
        check_resume(rundir.read_run(out)[0], mode, out)
    return Prepared(loss, cemp, train_ds, val_ds, model, do_resume)


def place_model(model: torch.nn.Module, dist: D.DistInfo, mode: Mode) -> torch.nn.Module:
    """``model`` on this rank's device in the run's memory format (in place where torch
    allows; use the returned module).

    Under DDP on CUDA the batch norms become :class:`torch.nn.SyncBatchNorm`, which keeps
    the ``state_dict`` keys, so checkpoints load into the plain model.
    """
    if dist.distributed and dist.device.type == "cuda":
        model = torch.nn.SyncBatchNorm.convert_sync_batchnorm(model)
    model.to(dist.device)
    return mode.model(model)


def optimisers(model: torch.nn.Module, config: TrainConfig, mode: Mode) -> tuple:
    """``(optimizer, scheduler, scaler)``: Adam, cosine warm restarts, the gradient scaler.

    The scheduler's ``T_0`` is in epochs: the loop steps it after every iteration with the
    fractional epoch. The scaler is active for float16 only.
    """
    optimizer = torch.optim.Adam(model.parameters(), lr=config.lr, weight_decay=config.weight_decay)
    scheduler = torch.optim.lr_scheduler.CosineAnnealingWarmRestarts(
        optimizer, T_0=config.t_0, T_mult=config.t_mult, eta_min=config.eta_min
    )
    scaler = torch.amp.GradScaler("cuda", enabled=mode.scaler)
    return optimizer, scheduler, scaler


@dataclass(frozen=True)
class Loaders:
    """What :func:`loaders` returns.

    Attributes
    ----------
    train : DataLoader
        This rank's share of the training split.
    val : DataLoader
        This rank's share of the validation split (every ``world_size``-th sample).
    sampler : Sampler
        The training sampler (its epoch is set by the loop under DDP).
    order : torch.Generator
        Drives the training order in a single process; the loop seeds it per epoch.
    """

    train: DataLoader
    val: DataLoader
    sampler: Sampler
    order: torch.Generator


def loaders(
    train_ds: RegionDataset, val_ds: RegionDataset, config: TrainConfig, dist: D.DistInfo
) -> Loaders:
    """The training and validation loaders of this rank; the order of epoch ``e`` depends
    only on ``(seed, e)``."""
    order = torch.Generator()
    if dist.distributed:
        sampler = DistributedSampler(
            train_ds,
            num_replicas=dist.world_size,
            rank=dist.rank,
            shuffle=True,
            seed=config.seed,
        )
    else:
        sampler = RandomSampler(train_ds, generator=order)
    loader_kw = {
        "batch_size": config.batch_size,
        "num_workers": config.num_workers,
        "pin_memory": dist.device.type == "cuda",
        "persistent_workers": config.num_workers > 0,
    }
    # Workers copy the dataset when they start: an augmented one must restart them every
    # epoch to see set_epoch.
    train_kw = {**loader_kw, "persistent_workers": loader_kw["persistent_workers"]
                and train_ds.augment is None}  # fmt: skip
    train = DataLoader(train_ds, sampler=sampler, drop_last=False, **train_kw)
    val_share = Subset(val_ds, list(range(dist.rank, len(val_ds), dist.world_size)))
    val = DataLoader(val_share, shuffle=False, **loader_kw)
    return Loaders(train, val, sampler, order)

"""The training loop: :func:`train`.

What one run does (paper §4.1 where it says, our choices where it does not):

* **Data.** :class:`~rpnn.data.torch_dataset.RegionDataset` of the manifest's ``train``
  and ``val`` splits (8:1:1, stratified by family when the dataset was generated) at
  ``config.resolution``.
* **Optimisation.** Adam (``lr``, ``weight_decay``) with
  :class:`~torch.optim.lr_scheduler.CosineAnnealingWarmRestarts` (``t_0``, ``t_mult``,
  ``eta_min``; ``t_0`` in epochs) stepped after every iteration with the fractional
  epoch, as PyTorch documents: iteration ``i`` of ``n`` in epoch ``e`` runs at the rate
  of ``t = e + i / n``. Optional gradient-norm clipping.
* **Validation.** After every ``val_every`` epochs (and the last): mean over validation
  samples of the Dice coefficient (:func:`rpnn.training.metrics.dice`) between
  ``sigmoid(logits) > 0.5`` and the label, both at the training resolution.
* **Checkpoints.** ``best.safetensors`` (highest validation Dice so far) and
  ``last.safetensors`` + ``last.state.*`` after every epoch, ``config.json`` and
  ``log.csv`` (see :mod:`rpnn.training.rundir`); all writes are atomic.
* **Resume.** ``resume=True`` continues from ``last.*`` and gives the same weights as an
  uninterrupted run: weights are initialised after ``torch.manual_seed(seed)``; at the
  start of epoch ``e`` both the data order (a generator seeded from ``(seed, e)``) and
  the global RNG (dropout) are reseeded from ``(seed, e)``; the optimiser, scheduler
  and gradient-scaler states are restored; on CPU
  ``torch.use_deterministic_algorithms`` is on during training. (Identical on the same
  machine, PyTorch build and thread count.) The global RNG state is restored when
  :func:`train` returns.
* **Devices and precision.** CUDA when available (``config.device="auto"``). With
  ``config.amp``: float16 autocast and :class:`torch.amp.GradScaler` on CUDA, bfloat16
  autocast on a CPU that has it; ``config.channels_last`` stores weights and batches
  channels-last (:mod:`rpnn.training.precision`; the mode is recorded and a resume must
  use the same one); under ``torchrun`` every process
  trains a :class:`~torch.nn.parallel.DistributedDataParallel` replica on its
  :class:`~torch.utils.data.DistributedSampler` share (``nccl`` on CUDA, ``gloo`` on
  CPU, see :mod:`rpnn.training.distributed`); validation is split over the ranks and
  reduced; only rank 0 writes files, prints or shows a progress bar.
* **Logging.** ``log.csv`` (``kind`` = ``iter`` every ``log_every`` iterations, ``epoch``
  once per epoch), a tqdm progress bar, and TensorBoard event files in ``RUN/tb`` when
  ``tensorboard`` is installed (see :mod:`rpnn.training.logs`).
"""

from __future__ import annotations

import contextlib
import logging
import math
import time
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader, DistributedSampler, RandomSampler, Subset
from tqdm.auto import tqdm

from rpnn.errors import ConfigError, DatasetError, RpnnError
from rpnn.training import distributed as D
from rpnn.training import rundir
from rpnn.training.config import TrainConfig
from rpnn.training.logs import TrainingLog
from rpnn.training.precision import Mode, check_resume, resolve_mode
from rpnn.training.resume import load_training_state, save_training_state

log = logging.getLogger(__name__)

__all__ = ["TrainingError", "train", "validate"]


class TrainingError(RpnnError):
    """Training cannot go on (e.g. the loss became NaN or infinite)."""


# ---------------------------------------------------------------------- helpers


def epoch_seed(seed: int, epoch: int) -> int:
    """The seed of epoch ``epoch`` (0-based) of a run seeded with ``seed``."""
    return int(np.random.SeedSequence([int(seed), int(epoch)]).generate_state(1, np.uint64)[0] >> 1)


@contextlib.contextmanager
def _backend_flags(device: torch.device):
    """Deterministic kernels on CPU (cheap there); cuDNN autotuning on CUDA (fast there)."""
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


# ---------------------------------------------------------------------- validation


@torch.no_grad()
def validate(model, loader, device, *, mode: Mode | None = None) -> tuple[float, int]:
    """Sum and count of per-sample Dice (threshold 0.5 on the sigmoid) over ``loader``.

    Parameters
    ----------
    model : nn.Module
        Put in eval mode here and back in its previous mode afterwards.
    loader : iterable of dict
        Batches with ``"input"`` (B, 3, H, W) and ``"label"`` (B, 1, H, W).
    device : torch.device
    mode : Mode, optional
        Precision and memory format of the forward pass (default float32, contiguous).

    Returns
    -------
    (float, int)
        ``Σ dice`` and the number of samples (mean = sum / count).
    """
    from rpnn.training.metrics import dice

    mode = mode or Mode(device.type)
    was_training = model.training
    model.eval()
    total, count = 0.0, 0
    try:
        for batch in loader:
            x = mode.batch(batch["input"].to(device, non_blocking=True))
            with mode.autocast():
                logits = model(x).logits
            pred = (logits.float() > 0).cpu().numpy()  # sigmoid(z) > 0.5  <=>  z > 0
            label = batch["label"].numpy() > 0.5
            for p, t in zip(pred, label, strict=True):
                total += dice(p[0], t[0])
                count += 1
    finally:
        model.train(was_training)
    return total, count


# ---------------------------------------------------------------------- training


def _loss_step(model, batch, device, loss_cfg, mode: Mode, label: str = "max"):
    """Forward + loss of one batch (module-level so tests can interrupt a run here)."""
    from rpnn.models.base import SegOutput
    from rpnn.training.losses import LABEL_POOLING, total_loss

    x = mode.batch(batch["input"].to(device, non_blocking=True))
    y = batch["label"].to(device, non_blocking=True)
    with mode.autocast():
        out = model(x)
    out = SegOutput(
        out.logits.float(),
        tuple(s.float() for s in out.side),
        None if out.patch_logits is None else out.patch_logits.float(),
    )
    return total_loss(out, y, loss_cfg, LABEL_POOLING[label])


def train(
    data_dir: str | Path,
    config: TrainConfig,
    out_dir: str | Path,
    *,
    resume: bool = False,
    progress: bool = True,
) -> dict:
    """Train a region-prediction model on a CEMP dataset.

    Parameters
    ----------
    data_dir : path
        A finished dataset directory (``rpnn generate``).
    config : TrainConfig
    out_dir : path
        The run directory ``RUN/`` (created). It must not hold another run unless
        ``resume`` (see :mod:`rpnn.training.rundir` for what it gets).
    resume : bool
        Continue from ``RUN/last.*``; the config must equal the run's except for
        ``epochs`` (which may grow), ``num_workers``, ``log_every``, ``device`` and
        ``in_memory``.
    progress : bool
        Show a progress bar (rank 0 only).

    Returns
    -------
    dict
        ``run_dir``, ``epoch`` (epochs done), ``epochs``, ``train_loss`` (last epoch's
        mean), ``val_dice`` (last validation), ``best_val_dice``, ``best_epoch``,
        ``history`` (one dict per epoch: ``epoch``, ``iter``, ``lr``, ``train_loss``,
        each loss term, ``val_dice``, ``time_s``), ``parameters``, ``world_size``,
        ``rank`` (of this process), ``device``, ``time_s``.

    Raises
    ------
    DatasetError
        Not a dataset, or a split without samples.
    ConfigError
        Bad config (unknown model/variant/loss, resolution not divisible by 16), or
        ``out_dir`` holding another run.
    CheckpointError
        ``resume`` without a (readable) last checkpoint.
    TrainingError
        The loss became NaN or infinite.
    """
    dist = D.init_distributed(config.device)
    cuda_devices = [dist.device.index] if dist.device.type == "cuda" else []
    try:
        with (
            torch.random.fork_rng(devices=cuda_devices),
            _backend_flags(dist.device),
        ):
            return _train(Path(data_dir), config, Path(out_dir), resume, progress, dist)
    finally:
        D.cleanup(dist)


def _agree(dist: D.DistInfo, fn):
    """Run ``fn`` on every rank; if it raised anywhere, raise on every rank (no hang)."""
    error = None
    try:
        result = fn()
    except Exception as exc:  # re-raised below, after the ranks agree
        error, result = exc, None
    if D.any_rank(dist, error is not None):
        if error is not None:
            raise error
        raise TrainingError("another rank failed while preparing the run; see its message")
    return result


def _prepare(data_dir: Path, config: TrainConfig, out: Path, resume: bool, mode: Mode) -> tuple:
    """Loss preset, datasets and the freshly initialised model; whether to resume.

    Returns ``(loss_cfg, cemp, train_ds, val_ds, model, do_resume)``. The weights are
    initialised right after ``torch.manual_seed(config.seed)``.

    Raises
    ------
    DatasetError
        A split without samples (or not a dataset).
    ConfigError
        A model input not divisible by 16, or a bad config / run directory
        (:func:`rpnn.training.rundir.check_run`).
    """
    from rpnn.data.augment import Augmentation
    from rpnn.data.reader import CempDataset
    from rpnn.data.torch_dataset import RegionDataset
    from rpnn.models import build_model
    from rpnn.training.losses import loss_preset

    loss_cfg = loss_preset(config.loss)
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
    return loss_cfg, cemp, train_ds, val_ds, model, do_resume


def _train(data_dir, config, out, resume, progress, dist) -> dict:
    """The body of :func:`train` on one rank (inside its RNG fork and backend flags)."""
    return _Run(data_dir, config, out, progress, dist).run(resume)


class _Run:
    """One rank's training run: its state and the steps of :func:`train`.

    :meth:`run` does, in order: :meth:`_setup` (datasets, model, optimiser, scheduler,
    scaler, resume state), :meth:`_wrap_model` (DDP), :meth:`_build_loaders`,
    :meth:`_init_run_dir` (rank 0), then per epoch :meth:`_epoch` and finally
    :meth:`_result`.
    """

    def __init__(self, data_dir: Path, config: TrainConfig, out: Path, progress: bool, dist):
        self.data_dir = data_dir
        self.config = config
        self.out = out
        self.progress = progress
        self.dist = dist
        self.main = dist.is_main
        self.device = dist.device
        self.mode = resolve_mode(config.amp, config.channels_last, self.device)
        # Loop state: saved in last.state.* after every epoch and restored on resume.
        self.start_epoch, self.global_iter, self.elapsed = 0, 0, 0.0
        self.best: dict = {"epoch": None, "val_dice": None}
        self.history: list[dict] = []

    def run(self, resume: bool) -> dict:
        """Set up, train the remaining epochs, close the logs; the :func:`train` result."""
        do_resume = self._setup(resume)
        self._wrap_model()
        self._build_loaders()
        if self.main:
            self._init_run_dir(do_resume)
        D.barrier(self.dist)
        self.logs = TrainingLog(self.out, self.main, self.start_epoch if do_resume else None)
        self.t_start = time.perf_counter() - self.elapsed
        try:
            for epoch in range(self.start_epoch, self.config.epochs):
                self._epoch(epoch)
        finally:
            self.logs.close()
        log.info(
            "rank %d/%d finished after epoch %d",
            self.dist.rank,
            self.dist.world_size,
            self._last().get("epoch", 0),
        )
        return self._result()

    # ------------------------------------------------------------------ setup

    def _setup(self, resume: bool) -> bool:
        """Data, model, optimiser, scheduler, scaler and (on resume) the saved state.

        Returns ``True`` when the run resumes. Errors while preparing are raised on
        every rank (:func:`_agree`).
        """
        from rpnn.models import count_parameters

        config, dist = self.config, self.dist
        self.loss_cfg, self.cemp, self.train_ds, self.val_ds, model, do_resume = _agree(
            dist, lambda: _prepare(self.data_dir, config, self.out, resume, self.mode)
        )
        self.data_sha = self.cemp.manifest["dataset_sha256"]
        self.n_params = count_parameters(model)
        if dist.distributed and self.device.type == "cuda":
            model = torch.nn.SyncBatchNorm.convert_sync_batchnorm(model)  # same state_dict keys
        model.to(self.device)
        self.model = self.mode.model(model)
        self.optimizer = torch.optim.Adam(
            model.parameters(), lr=config.lr, weight_decay=config.weight_decay
        )
        self.scheduler = torch.optim.lr_scheduler.CosineAnnealingWarmRestarts(
            self.optimizer, T_0=config.t_0, T_mult=config.t_mult, eta_min=config.eta_min
        )
        self.scaler = torch.amp.GradScaler("cuda", enabled=self.mode.scaler)
        if do_resume:
            self._restore()
        return do_resume

    def _restore(self) -> None:
        """Load ``last.state.*`` into the model, optimiser, scheduler, scaler and loop state."""
        state = _agree(
            self.dist,
            lambda: load_training_state(
                self.out,
                optimizer=self.optimizer,
                scheduler=self.scheduler,
                scaler=self.scaler,
                model=self.model,
            ),
        )
        self.start_epoch, self.global_iter = int(state["epoch"]), int(state["iter"])
        self.elapsed = float(state["elapsed_s"])
        self.best, self.history = dict(state["best"]), list(state["history"])
        log.info("resuming %s after epoch %d", self.out, self.start_epoch)

    def _wrap_model(self) -> None:
        """``self.net``: the model, wrapped in DDP when distributed; in train mode."""
        net = self.model
        if self.dist.distributed:
            from torch.nn.parallel import DistributedDataParallel

            # static_graph: the same parameters take part in every iteration, so DDP copes
            # with parameters that a loss leaves without gradient (e.g. unused side heads)
            # without find_unused_parameters' per-iteration graph traversal.
            net = DistributedDataParallel(
                net,
                device_ids=[self.device.index] if self.device.type == "cuda" else None,
                static_graph=True,
            )
        net.train()
        self.net = net

    def _build_loaders(self) -> None:
        """Training loader (this rank's share, order from ``(seed, epoch)``), validation loader."""
        config, dist, train_ds = self.config, self.dist, self.train_ds
        # Data: the order of epoch e depends only on (seed, e).
        self.order = torch.Generator()
        if dist.distributed:
            self.sampler = DistributedSampler(
                train_ds,
                num_replicas=dist.world_size,
                rank=dist.rank,
                shuffle=True,
                seed=config.seed,
            )
        else:
            self.sampler = RandomSampler(train_ds, generator=self.order)
        loader_kw = {
            "batch_size": config.batch_size,
            "num_workers": config.num_workers,
            "pin_memory": self.device.type == "cuda",
            "persistent_workers": config.num_workers > 0,
        }
        # Workers copy the dataset when they start: an augmented one must restart them every
        # epoch to see set_epoch.
        train_kw = {**loader_kw, "persistent_workers": loader_kw["persistent_workers"]
                    and train_ds.augment is None}  # fmt: skip
        self.train_loader = DataLoader(train_ds, sampler=self.sampler, drop_last=False, **train_kw)
        val_share = Subset(self.val_ds, list(range(dist.rank, len(self.val_ds), dist.world_size)))
        self.val_loader = DataLoader(val_share, shuffle=False, **loader_kw)
        self.iters = len(self.train_loader)

    def _init_run_dir(self, do_resume: bool) -> None:
        """Rank 0: create ``out``; a fresh run clears old checkpoints and writes ``config.json``.

        On resume, an interruption between the state file and the copies after it may
        have left ``last.safetensors`` / ``config.json`` one epoch behind: they are brought
        up to date.
        """
        if not do_resume:
            rundir.start_fresh(self.out, self._record(0, {}))
        elif self.history and rundir.last_is_stale(self.out, self.start_epoch, self.global_iter):
            self._write_epoch_files(self.history[-1], False, state=False)

    # ------------------------------------------------------------------ one epoch

    def _epoch(self, epoch: int) -> None:
        """Train epoch ``epoch`` (0-based), validate, log, and (rank 0) write its files."""
        means = self._train_epoch(epoch)
        val_dice = self._validate(epoch)
        entry, is_best = self._end_epoch(epoch, means, val_dice)
        if self.main:
            self._report_epoch(entry, is_best)
            self._write_epoch_files(entry, is_best)
        D.barrier(self.dist)

    def _train_epoch(self, epoch: int) -> dict[str, float]:
        """One pass over this rank's training share.

        Returns the per-term mean losses (``"total"`` and each term) over all ranks'
        samples. Reseeds the global RNG and the data order from ``(seed, epoch)`` first.
        """
        config, dist = self.config, self.dist
        torch.manual_seed(epoch_seed(config.seed, epoch))  # dropout etc.
        self.order.manual_seed(epoch_seed(config.seed, epoch))
        self.train_ds.set_epoch(epoch)  # augmentation draws of this epoch
        if dist.distributed:
            self.sampler.set_epoch(epoch)
        sums: dict[str, float] = {}
        n_seen = 0
        bar = tqdm(
            total=self.iters,
            desc=f"epoch {epoch + 1}/{config.epochs}",
            disable=not (self.progress and self.main),
            leave=True,
            dynamic_ncols=True,
        )
        for i, batch in enumerate(self.train_loader):
            lr = self.optimizer.param_groups[0]["lr"]
            terms = self._step(epoch, i, batch)
            b = int(batch["input"].shape[0])
            n_seen += b
            for k, v in terms.items():
                sums[k] = sums.get(k, 0.0) + v * b
            if self.main:
                bar.update(1)
                bar.set_postfix(loss=f"{terms['total']:.4f}", lr=f"{lr:.2e}", refresh=False)
                self._log_iter(epoch, terms, lr)
        bar.close()
        keys = sorted(sums)
        reduced = D.all_reduce_sum(dist, [sums[k] for k in keys] + [float(n_seen)])
        return {k: v / reduced[-1] for k, v in zip(keys, reduced[:-1], strict=True)}

    def _step(self, epoch: int, i: int, batch: dict) -> dict[str, float]:
        """One optimisation step on ``batch`` (iteration ``i`` of ``epoch``); its loss terms.

        Raises
        ------
        TrainingError
            The loss is NaN or infinite (on any rank; not checked under AMP, where the
            gradient scaler skips such steps).
        """
        config, optimizer, scaler = self.config, self.optimizer, self.scaler
        optimizer.zero_grad(set_to_none=True)
        loss, terms = _loss_step(
            self.net, batch, self.device, self.loss_cfg, self.mode, self.config.label
        )
        bad = not math.isfinite(terms["total"]) and not self.mode.scaler
        if self.dist.distributed:
            bad = D.any_rank(self.dist, bad)
        if bad:
            raise TrainingError(
                f"the training loss became {terms['total']} at epoch {epoch + 1}, "
                f"iteration {i + 1}; lower --lr (now {config.lr:g}) or set grad_clip"
            )
        scaler.scale(loss).backward()
        if config.grad_clip is not None:
            scaler.unscale_(optimizer)
            torch.nn.utils.clip_grad_norm_(self.model.parameters(), config.grad_clip)
        scaler.step(optimizer)
        scaler.update()
        self.scheduler.step(epoch + (i + 1) / self.iters)
        self.global_iter += 1
        return terms

    def _log_iter(self, epoch: int, terms: dict[str, float], lr: float) -> None:
        """Rank 0, every ``log_every`` iterations: an ``iter`` row and TensorBoard scalars."""
        if self.global_iter % self.config.log_every != 0:
            return
        self.logs.iteration(
            epoch=epoch + 1,
            step=self.global_iter,
            lr=lr,
            terms=terms,
            time_s=time.perf_counter() - self.t_start,
        )

    def _validate(self, epoch: int) -> float | None:
        """Validation Dice over all ranks after every ``val_every`` epochs and the last."""
        config = self.config
        if not ((epoch + 1) % config.val_every == 0 or epoch + 1 == config.epochs):
            return None
        D.broadcast_buffers(self.dist, self.model)  # every rank scores rank 0's model
        s, c = validate(self.model, self.val_loader, self.device, mode=self.mode)
        s, c = D.all_reduce_sum(self.dist, [s, float(c)])
        return s / c

    def _end_epoch(self, epoch: int, means: dict, val_dice: float | None) -> tuple[dict, bool]:
        """Append the epoch's history entry and update the best; ``(entry, is_best)``."""
        self.elapsed = time.perf_counter() - self.t_start
        entry = {
            "epoch": epoch + 1,
            "iter": self.global_iter,
            "lr": self.optimizer.param_groups[0]["lr"],
            "train_loss": means["total"],
            **{k: v for k, v in means.items() if k != "total"},
            "val_dice": val_dice,
            "time_s": self.elapsed,
        }
        self.history.append(entry)
        best = self.best["val_dice"]
        is_best = val_dice is not None and (best is None or val_dice > best)
        if is_best:
            self.best = {"epoch": epoch + 1, "val_dice": val_dice}
        return entry, is_best

    def _report_epoch(self, entry: dict, is_best: bool) -> None:
        """Rank 0: the epoch summary (log, progress output), its ``epoch`` row, TensorBoard."""
        epoch, train_loss, val_dice = entry["epoch"], entry["train_loss"], entry["val_dice"]
        summary = (
            f"epoch {epoch}/{self.config.epochs}: train loss {train_loss:.4f}"
            + (f", val Dice {val_dice:.4f}" if val_dice is not None else "")
            + (" (best)" if is_best else "")
        )
        if self.progress:
            tqdm.write(summary)
        log.info(summary)
        self.logs.epoch(entry)

    # ------------------------------------------------------------------ files and result

    def _record(self, epoch: int, metrics: dict) -> dict:
        """The run description (``config.json``, weights metadata) after epoch ``epoch``."""
        return rundir.run_record(
            self.config,
            data_dir=self.data_dir,
            cemp=self.cemp,
            shape=self.train_ds.shape,
            dist=self.dist,
            n_params=self.n_params,
            epoch=epoch,
            metrics=metrics,
            best=self.best,
            mode=self.mode,
        )

    def _write_epoch_files(self, entry: dict, is_best: bool, state: bool = True) -> None:
        """Rank 0: the files of the epoch that ``entry`` (a history entry) describes.

        Order: best, then the resume point (one self-contained file), then the copies
        for users (last weights, config.json).
        """
        out = self.out
        metrics = {k: v for k, v in entry.items() if k not in ("epoch", "iter")}
        rec = self._record(entry["epoch"], metrics)
        rec["iter"] = entry["iter"]
        if is_best:
            rundir.save_best(out, self.model, rec)
        if state:
            save_training_state(
                out,
                optimizer=self.optimizer,
                scheduler=self.scheduler,
                scaler=self.scaler,
                model=self.model,
                extra={
                    "epoch": entry["epoch"],
                    "iter": entry["iter"],
                    "elapsed_s": entry["time_s"],
                    "best": self.best,
                    "history": self.history,
                    "dataset_sha256": self.data_sha,
                    "train": self.config.to_dict(),
                },
            )
        rundir.save_last(out, self.model, rec)

    def _last(self) -> dict:
        """The latest epoch's history entry (``{}`` before the first)."""
        return self.history[-1] if self.history else {}

    def _result(self) -> dict:
        """What :func:`train` returns (see there)."""
        last = self._last()
        return {
            "run_dir": str(self.out),
            "epoch": last.get("epoch", self.start_epoch),
            "epochs": self.config.epochs,
            "train_loss": last.get("train_loss"),
            "val_dice": next(
                (h["val_dice"] for h in reversed(self.history) if h["val_dice"] is not None),
                None,
            ),
            "best_val_dice": self.best["val_dice"],
            "best_epoch": self.best["epoch"],
            "history": self.history,
            "parameters": self.n_params,
            "world_size": self.dist.world_size,
            "rank": self.dist.rank,
            "device": self.device.type,
            "time_s": time.perf_counter() - self.t_start,
        }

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
  samples of the Dice coefficient (:func:`rpnn.metrics.dice`) between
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

Reading order: :func:`train` (processes, RNG fork, backend flags), then :func:`_train`,
the whole run of one rank top to bottom: set-up (:mod:`rpnn.training.prepare`), resume
(:mod:`rpnn.training.resume`), DDP (:mod:`rpnn.training.distributed`), then the epoch
loop, whose step loop holds forward and loss (:func:`_loss_step`), backward, optimiser
step, schedule and logging, followed by validation, the epoch's history and its files
(:mod:`rpnn.training.rundir`).
"""

from __future__ import annotations

import functools
import logging
import math
import time
from pathlib import Path

import torch
from tqdm.auto import tqdm

from rpnn.errors import RpnnError
from rpnn.metrics import dice
from rpnn.models import count_parameters
from rpnn.models.base import SegOutput
from rpnn.training import distributed as D
from rpnn.training import prepare as P
from rpnn.training import rundir
from rpnn.training.config import TrainConfig
from rpnn.training.logs import TrainingLog
from rpnn.training.losses import LABEL_POOLING, total_loss
from rpnn.training.precision import Mode, resolve_mode
from rpnn.training.resume import LoopState, load_training_state

log = logging.getLogger(__name__)

__all__ = ["TrainingError", "train", "validate"]


class TrainingError(RpnnError):
    """Training cannot go on (e.g. the loss became NaN or infinite)."""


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
            P.backend_flags(dist.device),
        ):
            return _train(Path(data_dir), config, Path(out_dir), resume, progress, dist)
    finally:
        D.cleanup(dist)


def _train(
    data_dir: Path, config: TrainConfig, out: Path, resume: bool, progress: bool, dist: D.DistInfo
) -> dict:
    """The run of one rank, top to bottom (inside :func:`train`'s RNG fork and flags)."""
    main, device = dist.is_main, dist.device
    mode = resolve_mode(config.amp, config.channels_last, device)

    # Set-up: data, model, optimiser. An error on one rank is raised on every rank, so
    # that none waits forever in a collective.
    run = _agree(dist, lambda: P.prepare(data_dir, config, out, resume, mode))
    n_params = count_parameters(run.model)
    model = P.place_model(run.model, dist, mode)
    optimizer, scheduler, scaler = P.optimisers(model, config, mode)
    state = LoopState()
    if run.resume:
        # Weights, optimiser, scheduler, scaler and RNG states as the last epoch left them.
        saved = _agree(
            dist,
            lambda: load_training_state(
                out, optimizer=optimizer, scheduler=scheduler, scaler=scaler, model=model
            ),
        )
        state = LoopState.from_json(saved)
        log.info("resuming %s after epoch %d", out, state.epoch)
    net = D.wrap_model(dist, model)  # after the resumed weights are in: DDP broadcasts them
    net.train()
    data = P.loaders(run.train_ds, run.val_ds, config, dist)
    iters = len(data.train)
    describe = functools.partial(
        rundir.run_record,
        config,
        data_dir=data_dir,
        cemp=run.cemp,
        shape=run.train_ds.shape,
        dist=dist,
        n_params=n_params,
        mode=mode,
    )
    data_sha = run.cemp.manifest["dataset_sha256"]
    if main:
        if not run.resume:
            rundir.start_fresh(out, describe(epoch=0, metrics={}, best=state.best))
        elif state.history and rundir.last_is_stale(out, state.epoch, state.iter):
            # Interrupted between the resume point and the copies written after it.
            rec = _epoch_record(describe, state.history[-1], state.best)
            rundir.save_epoch(out, model, rec, is_best=False, resume_point=None)
    D.barrier(dist)

    logs = TrainingLog(out, main, state.epoch if run.resume else None)
    t_start = time.perf_counter() - state.elapsed_s
    try:
        for epoch in range(state.epoch, config.epochs):
            # Epoch `epoch` depends on (seed, epoch) alone: data order, augmentation
            # draws, dropout. This is what makes a resumed run equal an uninterrupted one.
            torch.manual_seed(P.epoch_seed(config.seed, epoch))
            data.order.manual_seed(P.epoch_seed(config.seed, epoch))
            run.train_ds.set_epoch(epoch)
            if dist.distributed:
                data.sampler.set_epoch(epoch)
            sums: dict[str, float] = {}
            n_seen = 0
            bar = tqdm(
                total=iters,
                desc=f"epoch {epoch + 1}/{config.epochs}",
                disable=not (progress and main),
                leave=True,
                dynamic_ncols=True,
            )
            for i, batch in enumerate(data.train):
                lr = optimizer.param_groups[0]["lr"]
                optimizer.zero_grad(set_to_none=True)
                loss, terms = _loss_step(net, batch, device, run.loss, mode, config.label)
                # Under float16 the scaler skips steps with inf/NaN gradients itself.
                bad = not math.isfinite(terms["total"]) and not mode.scaler
                if dist.distributed:
                    bad = D.any_rank(dist, bad)
                if bad:
                    raise TrainingError(
                        f"the training loss became {terms['total']} at epoch {epoch + 1}, "
                        f"iteration {i + 1}; lower --lr (now {config.lr:g}) or set grad_clip"
                    )
                scaler.scale(loss).backward()
                if config.grad_clip is not None:
                    scaler.unscale_(optimizer)
                    torch.nn.utils.clip_grad_norm_(model.parameters(), config.grad_clip)
                scaler.step(optimizer)
                scaler.update()
                scheduler.step(epoch + (i + 1) / iters)  # fractional epochs, as PyTorch documents
                state.iter += 1
                b = int(batch["input"].shape[0])
                n_seen += b
                for k, v in terms.items():
                    sums[k] = sums.get(k, 0.0) + v * b
                if main:
                    bar.update(1)
                    bar.set_postfix(loss=f"{terms['total']:.4f}", lr=f"{lr:.2e}", refresh=False)
                    if state.iter % config.log_every == 0:
                        logs.iteration(
                            epoch=epoch + 1,
                            step=state.iter,
                            lr=lr,
                            terms=terms,
                            time_s=time.perf_counter() - t_start,
                        )
            bar.close()
            means = D.mean_over_ranks(dist, sums, n_seen)

            # Validation after every `val_every` epochs and the last, split over the ranks.
            val_dice = None
            if (epoch + 1) % config.val_every == 0 or epoch + 1 == config.epochs:
                D.broadcast_buffers(dist, model)  # every rank scores rank 0's model
                s, c = validate(model, data.val, device, mode=mode)
                s, c = D.all_reduce_sum(dist, [s, float(c)])
                val_dice = s / c

            # The epoch's history entry, the best so far, and (rank 0) its files.
            state.epoch, state.elapsed_s = epoch + 1, time.perf_counter() - t_start
            entry = {
                "epoch": epoch + 1,
                "iter": state.iter,
                "lr": optimizer.param_groups[0]["lr"],
                "train_loss": means["total"],
                **{k: v for k, v in means.items() if k != "total"},
                "val_dice": val_dice,
                "time_s": state.elapsed_s,
            }
            state.history.append(entry)
            best = state.best["val_dice"]
            is_best = val_dice is not None and (best is None or val_dice > best)
            if is_best:
                state.best = {"epoch": epoch + 1, "val_dice": val_dice}
            if main:
                _report_epoch(entry, is_best, config.epochs, progress)
                logs.epoch(entry)
                rundir.save_epoch(
                    out,
                    model,
                    _epoch_record(describe, entry, state.best),
                    is_best=is_best,
                    resume_point={
                        "optimizer": optimizer,
                        "scheduler": scheduler,
                        "scaler": scaler,
                        "extra": state.to_json(dataset_sha256=data_sha, train=config.to_dict()),
                    },
                )
            D.barrier(dist)
    finally:
        logs.close()
    log.info("rank %d/%d finished after epoch %d", dist.rank, dist.world_size, state.epoch)
    return {
        "run_dir": str(out),
        "epoch": state.epoch,
        "epochs": config.epochs,
        "train_loss": state.history[-1]["train_loss"] if state.history else None,
        "val_dice": next(
            (h["val_dice"] for h in reversed(state.history) if h["val_dice"] is not None),
            None,
        ),
        "best_val_dice": state.best["val_dice"],
        "best_epoch": state.best["epoch"],
        "history": state.history,
        "parameters": n_params,
        "world_size": dist.world_size,
        "rank": dist.rank,
        "device": device.type,
        "time_s": time.perf_counter() - t_start,
    }


# ---------------------------------------------------------------------- the loop's parts


def _loss_step(model, batch, device, loss_cfg, mode: Mode, label: str = "max"):
    """Forward + loss of one batch: ``(loss, terms)`` of :func:`total_loss`.

    Module-level so that tests can interrupt a run here and benchmarks time it. The
    outputs are cast to float32 before the loss, whatever the autocast precision.
    """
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


def _epoch_record(describe, entry: dict, best: dict) -> dict:
    """The run description after the epoch of history entry ``entry``."""
    metrics = {k: v for k, v in entry.items() if k not in ("epoch", "iter")}
    rec = describe(epoch=entry["epoch"], metrics=metrics, best=best)
    rec["iter"] = entry["iter"]
    return rec


def _report_epoch(entry: dict, is_best: bool, epochs: int, progress: bool) -> None:
    """Rank 0: the one-line summary of an epoch, to the log and the progress output."""
    summary = (
        f"epoch {entry['epoch']}/{epochs}: train loss {entry['train_loss']:.4f}"
        + (f", val Dice {entry['val_dice']:.4f}" if entry["val_dice"] is not None else "")
        + (" (best)" if is_best else "")
    )
    if progress:
        tqdm.write(summary)
    log.info(summary)

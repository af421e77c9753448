"""What a training run logs: ``log.csv`` rows and TensorBoard scalars (rank 0 only).

``log.csv`` has one ``iter`` row every ``log_every`` iterations and one ``epoch`` row per
epoch, columns ``kind, epoch, iter, lr``, the loss terms (sorted), then
``train_loss, val_dice, time_s``; it is flushed after every row so that
``tail -f log.csv`` follows a run. TensorBoard event files go to ``RUN/tb`` when
``tensorboard`` is installed (``train/loss``, ``train/lr`` per logged iteration,
``epoch/train_loss``, ``epoch/val_dice`` per epoch).
"""

from __future__ import annotations

import csv
from pathlib import Path

from rpnn.fileio import atomic_output
from rpnn.training.rundir import LOG_FILE, TB_DIR

__all__ = ["CsvLog", "TrainingLog"]


def _fmt(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


class CsvLog:
    """``log.csv``: header fixed by the first row; on resume, rows past the checkpoint go.

    Parameters
    ----------
    path : Path
    enabled : bool
        ``False`` on ranks other than 0: nothing is read or written.
    keep_epochs : int or None
        On resume, the epochs done at the resume point: rows of later epochs (written
        before an interruption) are dropped. ``None`` starts a new log.
    """

    FIXED = ("kind", "epoch", "iter", "lr")
    TAIL = ("train_loss", "val_dice", "time_s")

    def __init__(self, path: Path, enabled: bool, keep_epochs: int | None):
        self.path = path
        self.enabled = enabled
        self.columns: list[str] | None = None
        self._fh = None
        if not enabled:
            return
        if keep_epochs is None or not path.exists():
            path.unlink(missing_ok=True)
            return
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
        if rows:
            self.columns = rows[0]
            kept = [r for r in rows[1:] if r and int(r[1]) <= keep_epochs]
            with atomic_output(path) as tmp, open(tmp, "w", newline="") as fh:
                csv.writer(fh).writerows([self.columns, *kept])

    def write(self, row: dict) -> None:
        """Append ``row`` (missing columns empty); the first row fixes the header."""
        if not self.enabled:
            return
        if self.columns is None:
            terms = sorted(k for k in row if k not in self.FIXED + self.TAIL)
            self.columns = [*self.FIXED, *terms, *self.TAIL]
            with open(self.path, "w", newline="") as fh:
                csv.writer(fh).writerow(self.columns)
        if self._fh is None:
            self._fh = open(self.path, "a", newline="")  # noqa: SIM115 - kept open for the run
        csv.writer(self._fh).writerow([_fmt(row.get(c)) for c in self.columns])
        self._fh.flush()  # so `tail -f log.csv` follows a run as it goes

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None


def _tensorboard(log_dir: Path):
    try:
        from torch.utils.tensorboard import SummaryWriter
    except Exception:  # tensorboard not installed (ImportError) or broken: skip silently
        return None
    return SummaryWriter(log_dir=str(log_dir))


class TrainingLog:
    """The logs of one run: ``RUN/log.csv`` and, if available, TensorBoard in ``RUN/tb``.

    Parameters
    ----------
    run_dir : Path
    enabled : bool
        Rank 0 logs; other ranks get a log that does nothing.
    keep_epochs : int or None
        See :class:`CsvLog`.
    """

    def __init__(self, run_dir: Path, enabled: bool, keep_epochs: int | None):
        self.csv = CsvLog(run_dir / LOG_FILE, enabled, keep_epochs)
        self.tb = _tensorboard(run_dir / TB_DIR) if enabled else None

    def iteration(
        self, *, epoch: int, step: int, lr: float, terms: dict[str, float], time_s: float
    ) -> None:
        """An ``iter`` row: 1-based ``epoch``, global ``step``, loss ``terms`` with ``total``."""
        row = {k: v for k, v in terms.items() if k != "total"}
        row.update(
            kind="iter", epoch=epoch, iter=step, lr=lr, train_loss=terms["total"], time_s=time_s
        )
        self.csv.write(row)
        if self.tb is not None:
            self.tb.add_scalar("train/loss", terms["total"], step)
            self.tb.add_scalar("train/lr", lr, step)

    def epoch(self, entry: dict) -> None:
        """An ``epoch`` row from a history entry (``epoch``, ``train_loss``, ``val_dice``, ...)."""
        self.csv.write({"kind": "epoch", **entry})
        if self.tb is not None:
            epoch, val_dice = entry["epoch"], entry["val_dice"]
            self.tb.add_scalar("epoch/train_loss", entry["train_loss"], epoch)
            if val_dice is not None:
                self.tb.add_scalar("epoch/val_dice", val_dice, epoch)
            self.tb.flush()

    def close(self) -> None:
        self.csv.close()
        if self.tb is not None:
            self.tb.close()

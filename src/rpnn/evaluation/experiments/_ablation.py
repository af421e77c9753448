"""Tables 1 and 2: RPNN trained once per row (a variant, a loss), Dice on the test split.

Each row of the config's ``rows`` is trained with ``train_preset`` (plus
``train_overrides``) into ``runs_dir/<run>/`` by :mod:`rpnn.training` (``<run>`` is the
row's ``run``, default ``<experiment>-<row>``), reused when finished and resumed when
interrupted, then evaluated like Table 3. A row that names the run of a row of the other
table shares its training: the shipped configs train the model of the paper's Table 1
row 5 and Table 2 row 1 (both 88.24 %) once, as ``rpnn-bce+dice``.
"""

from __future__ import annotations

from dataclasses import dataclass

from rpnn.evaluation.config import RegionConfig
from rpnn.evaluation.experiments import _regions
from rpnn.evaluation.experiments._common import Context
from rpnn.evaluation.inputs import TrainRow
from rpnn.evaluation.report import markdown_table, provenance_section, write_json
from rpnn.evaluation.resources import (
    ModelUnavailable,
    checkpoint_provenance,
    ensure_dataset,
    resolve_checkpoint,
)
from rpnn.fileio import atomic_write_text

KEY_FIELDS = _regions.KEY_FIELDS
summarise = _regions.summarise


@dataclass(frozen=True)
class AblationConfig(RegionConfig):
    """Tables 1 and 2: the region-scoring keys and the rows to train.

    Parameters
    ----------
    rows : tuple of TrainRow
    """

    rows: tuple[TrainRow, ...] = ()


def collect(ctx: Context) -> None:
    cfg = ctx.config
    ds = ensure_dataset(cfg.dataset, progress=ctx.progress)
    prov, skipped = {}, {}
    for row in cfg.rows:
        try:
            path = resolve_checkpoint(
                cfg, "rpnn", row.checkpoint, run_name=row.run_name(cfg.experiment),
                variant=row.variant, loss=row.loss, dataset=ds, progress=ctx.progress,
            )  # fmt: skip
        except ModelUnavailable as exc:
            skipped[row.name] = str(exc)
            continue
        pred = ctx.load_predictor(path)
        prov[row.name] = checkpoint_provenance(path, pred.info, pred.runtime())
        ctx.save_resources({"checkpoints": prov, "skipped": skipped})
        _regions.collect_method(ctx, ds, row.name, pred, "rpnn")
    ctx.save_resources({"checkpoints": prov, "skipped": skipped, "dataset": str(ds.root)})


def _runs_md(cfg) -> str:
    """Which run directory each trained row uses, and which rows share one with another table."""
    lines = []
    for r in cfg.rows:
        if r.checkpoint != "train":
            continue
        shared = " (named in the config: shared with any row of Table 1 or 2 that names it)"
        lines.append(f"- {r.name}: `{cfg.runs_root / r.run_name(cfg.experiment)}`"
                     + (shared if r.run else ""))  # fmt: skip
    return ("Runs (reused when finished):\n\n" + "\n".join(lines) + "\n") if lines else ""


def write(ctx: Context, records, summary, prov, *, title: str, paper_rows: dict,
          key: str, label: str, reading: str = "") -> None:  # fmt: skip
    """Report of an ablation table; the paper's number of a row is found by its name, else
    by its field ``key``; ``reading`` is how we read the paper's table (a paragraph)."""
    cfg = ctx.config
    write_json(ctx.out / "summary.json", {"experiment": cfg.experiment, **summary})
    res = ctx.resources()
    rows_cfg = {r.name: r for r in cfg.rows}
    by = {g["method"]: g for g in summary["methods"]}
    rows = []
    for name, r in rows_cfg.items():
        g = by.get(name)
        p = paper_rows.get(name, paper_rows.get(getattr(r, key)))  # by row name, else key
        rows.append([
            name, r.variant, r.loss,
            _regions.dice_cell(g["dice_mean"], g["dice_std"]) if g else "not run",
            f"{p[0]:.2f} ± {p[1]:.2f}" if p else "–",
            g["count"] if g else 0,
        ])  # fmt: skip
    table = markdown_table([label, "variant", "loss", "Dice % (ours)", "Dice % (paper)", "maps"],
                           rows, "lll" + "rrr")  # fmt: skip
    text = [
        f"# {title} ({cfg.scale} scale)\n",
        f"Every row is trained with the `{cfg.train_preset}` training preset"
        + (f" (overrides {dict(cfg.train_overrides)})" if cfg.train_overrides else "")
        + f" on `{cfg.dataset.dir}` and evaluated on its {cfg.split} split. "
        + _regions.NOTE.format(threshold=cfg.threshold)
        + "\n",
        table,
    ]
    if reading:
        text.append("\n" + reading + "\n")
    if _runs_md(cfg):
        text.append(_runs_md(cfg))
    if res.get("skipped"):
        text.append("**Not run**: " + ", ".join(f"{k} ({v})" for k, v in res["skipped"].items()))
    if summary["methods"]:
        text += ["\n## All metrics\n", _regions.methods_table(summary, {}, label)]
        text += ["\n## Dice per family (%)\n", _regions.family_table(summary)]
    text.append("\n" + provenance_section(prov, res.get("checkpoints")))
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

"""Table 3: region prediction of UNet, NEED, MPT and RPNN on the test split.

Each model's checkpoint (``models``: bundled, a path, or trained) is evaluated on every
test map as ``rpnn evaluate`` does (:mod:`rpnn.evaluation.regions`); one record per map
and model (:mod:`rpnn.evaluation.experiments._regions`).

Seeded rows (issue #25; ``rows``, ``seeds``, ``train_missing`` as in Tables 1 and 2,
:mod:`rpnn.evaluation.experiments._ablation`): at ``cpu`` scale UNet is Table 1's row 1
(run ``t1-unet``), RPNN Table 2's last row (``t2-wbce+dice+purity``), NEED and MPT their
own runs, each trained with three seeds by the training queue under one recipe; the
bundled RPNN (``models.rpnn``, trained longer) is shown beside them. The summary compares
RPNN with each baseline by the seed rule of :mod:`rpnn.evaluation.seeds`.

Losses (:data:`LOSSES`): the paper's UNet figure (76.14 ± 0.08) is Table 1's row 1, so
UNet is trained with BCE + Dice ("All models use the BCE and Dice loss"); RPNN's (88.90)
is Table 2's row 4, the hybrid loss of Eq. 9; the paper does not say how NEED and MPT
were trained. The report states each row's loss and checks the checkpoint's recorded
loss against the config's (``models.<name>.loss``).
"""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.experiments import _ablation, _regions
from rpnn.evaluation.experiments._common import Context, load_predictors
from rpnn.evaluation.report import markdown_table, provenance_section, write_json
from rpnn.evaluation.resources import ensure_dataset
from rpnn.fileio import atomic_write_text

Config = _ablation.AblationConfig
KEY_FIELDS = _regions.KEY_FIELDS
MODELS = ("unet", "need", "mpt", "rpnn")
NAMES = {"unet": "UNet", "need": "NEED", "mpt": "MPT", "rpnn": "RPNN"}

#: The paper's lead of RPNN over each baseline, checked by the seed rule on seeded rows.
STEPS = (("unet", "rpnn"), ("need", "rpnn"), ("mpt", "rpnn"))

#: Said first in a report with an MPT row: why its Dice cannot approach the paper's.
MPT_NOTE = (
    "**MPT's Dice is capped here.** MPT predicts a union of fixed-size patches (Johnson et "
    "al.), which under our protocol (Dice on free cells at map resolution against the "
    "optimal path's region label) cannot fit the thin label: a perfect prediction of its "
    "own patch label scores about 65 % Dice (the `ceiling` column below), so no retraining "
    "brings it near the paper's 85.68 %. Read the MPT row as a patch planner's region, "
    "not as a retrained paper figure."
)


def summarise(records: list[dict]) -> dict:
    """Per method and family; per seeded row over its seeds and RPNN's lead classified."""
    return _ablation.summarise(records, steps=STEPS, paper_rows=paper.TABLE3)


#: Per model: the loss preset its row is trained with, and why (what the paper implies).
LOSSES: dict[str, tuple[str, str]] = {
    "unet": ("bce+dice", "the paper's UNet (76.14 ± 0.08) is Table 1's row 1, BCE + Dice"),
    "need": ("hybrid", "not given by the paper; ours: the hybrid loss, as RPNN"),
    "mpt": ("mpt", "not given by the paper; ours: MPT's own patch loss (Johnson et al.)"),
    "rpnn": ("hybrid", "the paper's RPNN (88.90) is Table 2's row 4, Eq. 9"),
}


def _losses_md(ctx: Context, checkpoints: dict) -> str:
    """Each row's loss per the paper, the config's, and the checkpoint's recorded one."""
    from rpnn.training.config import default_loss

    rows, stale = [], []
    for m in MODELS:
        if m not in ctx.config.models:
            continue
        paper_loss, why = LOSSES[m]
        want = ctx.config.models[m].loss or default_loss(m)
        got = (checkpoints.get(m) or {}).get("loss")
        if got is not None and got != want:
            stale.append(f"{NAMES[m]} (trained with {got}, its row says {want})")
        rows.append([NAMES[m], f"`{paper_loss}`: {why}", f"`{want}`", f"`{got}`" if got else "–"])
    text = markdown_table(["model", "loss of its row", "config", "checkpoint"], rows, "llll")
    if stale:
        text += ("\n**Checkpoint trained with another loss than its row**: " + "; ".join(stale)
                 + ". Retrain it with the row's loss (`checkpoint: train`) before reading "
                 "its figure against the paper's.\n")  # fmt: skip
    return text


def collect(ctx: Context) -> None:
    ds = ensure_dataset(ctx.config.dataset, progress=ctx.progress)
    models = [m for m in MODELS if m in ctx.config.models]
    predictors, prov, missing = load_predictors(ctx, models, ds)
    ctx.save_resources({"checkpoints": prov, "skipped": missing, "dataset": str(ds.root),
                        "dataset_sha256": ds.manifest.get("dataset_sha256")})  # fmt: skip
    for m, pred in predictors.items():
        _regions.collect_method(ctx, ds, m, pred, m)
    if ctx.config.rows:
        _ablation.collect_rows(ctx, ds, prov, missing)


def _bundled_label(m: str, checkpoints: dict) -> str:
    """A ``models`` entry's row label: its name, the bundle's recipe and its epochs."""
    c = checkpoints.get(m) or {}
    epochs = (c.get("train") or {}).get("epochs")
    bundled = "weights/" in c.get("path", "")
    how = "bundled" if bundled else "given"
    if bundled:
        from rpnn import weights

        preset = (weights.provenance(m) or {}).get("preset") if m in weights.BUNDLED else None
        how += f" {preset}" if preset else ""
    return f"{NAMES[m]} ({how}" + (f", {epochs} epochs)" if epochs else ")")


def _seeded_md(ctx: Context, summary: dict, res: dict) -> list[str]:
    """The seeded rows beside the paper's, the ``models`` rows, the steps and the figure."""
    from rpnn.evaluation.figures import seed_dice_figure

    cfg = ctx.config
    ckpts = res.get("checkpoints") or {}
    labels = {r.name: NAMES.get(r.name, r.name) for r in cfg.rows}
    by = {g["method"]: g for g in summary["methods"]}
    extra = [m for m in MODELS if m in by and m in cfg.models]  # one training each, no seeds
    cells = []
    for m in extra:
        p, dice = paper.TABLE3[m], 100 * by[m]["dice_mean"]
        loss = (ckpts.get(m) or {}).get("loss", "–")
        cells.append([_bundled_label(m, ckpts), m, loss, f"{dice:.2f}", 1, f"{dice:.2f}",
                      f"{p[0]:.2f} ± {p[1]:.2f}"])  # fmt: skip
    table = _ablation.seeded_table(cfg, summary, paper.TABLE3, label="Region Prediction Model",
                                   labels=labels, extra=cells)  # fmt: skip
    text = [table]
    if summary["steps"]:
        text += ["\n### RPNN's lead over each baseline (seeded rows)\n",
                 _ablation.steps_table(summary["steps"], labels),
                 "\n" + _ablation.STEPS_NOTE + "\n"]  # fmt: skip
    fig = _ablation.figure_rows(summary["rows"], [r.name for r in cfg.rows], paper.TABLE3,
                                labels)  # fmt: skip
    for m in extra:
        p = paper.TABLE3[m]
        fig.append({"label": _bundled_label(m, ckpts), "values": [100 * by[m]["dice_mean"]],
                    "paper": p[0], "paper_std": p[1]})  # fmt: skip
    if fig:
        seed_dice_figure(fig, ctx.out / _ablation.FIGURE,
                         title=f"Table 3 ({cfg.scale} scale)")  # fmt: skip
        text.append(f"\n![Dice per model, seeds and the paper's]({_ablation.FIGURE})\n")
    return text


def write_report(ctx: Context, records: list[dict], summary: dict, prov: dict) -> None:
    write_json(ctx.out / "summary.json", {"experiment": "table3", **summary})
    res = ctx.resources()
    skipped = res.get("skipped") or {}
    cfg = ctx.config
    text = [
        f"# Table 3 — region prediction on the {cfg.split} split ({cfg.scale} scale)\n",
    ]
    if "mpt" in cfg.models or any(r.model == "mpt" for r in cfg.rows):
        text.append(MPT_NOTE + "\n")
    if _ablation.update_md(ctx):
        text.append(_ablation.update_md(ctx))
    if cfg.rows:
        text.append(
            f"Seeded rows: trained with the `{cfg.train_preset}` preset, once per seed "
            + ", ".join(map(str, cfg.seeds or ())) + "; a seed's score is its mean Dice over "
            "the split's maps (%), a row's the mean ± sample std over the seeds done so far "
            "(n). As in the paper, UNet is Table 1's row 1 and RPNN Table 2's last row. "
            "A row after them without seeds is a `models` checkpoint (the bundled RPNN, "
            "trained with the longer `cpu-long` recipe), shown for comparison: its distance "
            "from the seeded RPNN row is what the longer recipe buys. "
            + _regions.NOTE.format(threshold=cfg.threshold) + "\n"
        )  # fmt: skip
        text += _seeded_md(ctx, summary, res)
        runs_missing = {k: v for k, v in skipped.items() if k not in MODELS}
        if runs_missing:
            text.append(_ablation.missing_md(runs_missing, cfg))
        skipped = {k: v for k, v in skipped.items() if k in MODELS}
        text.append("\n## All metrics (one row per seed's run)\n")
    else:
        text.append(_regions.NOTE.format(threshold=cfg.threshold) + "\n")
    names = {**NAMES, **({m: _bundled_label(m, res.get("checkpoints") or {})
                         for m in MODELS} if cfg.rows else {})}  # fmt: skip
    text.append(_regions.methods_table(summary, paper.TABLE3, "Region Prediction Model", names))
    if skipped:
        text.append("**Not run** (no checkpoint): " + ", ".join(
            f"{m} ({why})" for m, why in skipped.items()) + ".\n")  # fmt: skip
    text += [
        "\n## Training losses\n",
        _losses_md(ctx, res.get("checkpoints") or {}),
        "\n## Dice per family (%)\n",
        _regions.family_table(summary),
    ]
    if cfg.rows:
        text.append(_ablation.checkpoints_md(res.get("checkpoints") or {}, summary))
    text.append("\n" + provenance_section(prov, res.get("checkpoints")))
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

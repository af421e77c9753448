"""Table 3: region prediction of UNet, NEED, MPT and RPNN on the test split.

Each model's checkpoint (``models``: bundled, a path, or trained) is evaluated on every
test map as ``rpnn evaluate`` does (:mod:`rpnn.evaluation.regions`); one record per map
and model (:mod:`rpnn.evaluation.experiments._regions`).

Losses (:data:`LOSSES`): the paper's UNet figure (76.14 ± 0.08) is Table 1's row 1, so
UNet is trained with BCE + Dice ("All models use the BCE and Dice loss"); RPNN's (88.90)
is Table 2's row 4, the hybrid loss of Eq. 9; the paper does not say how NEED and MPT
were trained. The report states each row's loss and checks the checkpoint's recorded
loss against the config's (``models.<name>.loss``).
"""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.config import RegionConfig
from rpnn.evaluation.experiments import _regions
from rpnn.evaluation.experiments._common import Context, load_predictors
from rpnn.evaluation.report import markdown_table, provenance_section, write_json
from rpnn.evaluation.resources import ensure_dataset
from rpnn.fileio import atomic_write_text

Config = RegionConfig
KEY_FIELDS = _regions.KEY_FIELDS
MODELS = ("unet", "need", "mpt", "rpnn")
NAMES = {"unet": "UNet", "need": "NEED", "mpt": "MPT", "rpnn": "RPNN"}
summarise = _regions.summarise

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


def write_report(ctx: Context, records: list[dict], summary: dict, prov: dict) -> None:
    write_json(ctx.out / "summary.json", {"experiment": "table3", **summary})
    res = ctx.resources()
    skipped = res.get("skipped") or {}
    text = [
        f"# Table 3 — region prediction on the {ctx.config.split} split "
        f"({ctx.config.scale} scale)\n",
        _regions.NOTE.format(threshold=ctx.config.threshold) + "\n",
        _regions.methods_table(summary, paper.TABLE3, "Region Prediction Model", NAMES),
    ]
    if skipped:
        text.append("**Not run** (no checkpoint): " + ", ".join(
            f"{m} ({why})" for m, why in skipped.items()) + ".\n")  # fmt: skip
    text += [
        "\n## Training losses\n",
        _losses_md(ctx, res.get("checkpoints") or {}),
        "\n## Dice per family (%)\n",
        _regions.family_table(summary),
        "\n" + provenance_section(prov, res.get("checkpoints")),
    ]
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

"""Table 3: region prediction of UNet, NEED, MPT and RPNN on the test split.

Each model's checkpoint (``models``: bundled, a path, or trained) is evaluated on every
test map as ``rpnn evaluate`` does (:mod:`rpnn.evaluation.regions`); one record per map
and model (:mod:`rpnn.evaluation.experiments._regions`).
"""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.experiments import _regions
from rpnn.evaluation.experiments._common import Context, load_predictors
from rpnn.evaluation.report import provenance_section, write_json
from rpnn.evaluation.resources import ensure_dataset
from rpnn.fileio import atomic_write_text

KEY_FIELDS = _regions.KEY_FIELDS
MODELS = ("unet", "need", "mpt", "rpnn")
NAMES = {"unet": "UNet", "need": "NEED", "mpt": "MPT", "rpnn": "RPNN"}
summarise = _regions.summarise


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
        "\n## Dice per family (%)\n",
        _regions.family_table(summary),
        "\n" + provenance_section(prov, res.get("checkpoints")),
    ]
    atomic_write_text(ctx.out / "report.md", "\n".join(text))

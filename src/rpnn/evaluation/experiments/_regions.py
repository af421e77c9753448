"""Region-prediction experiments (Tables 1-3): per-sample records, summaries, tables.

Record: ``experiment, scale, method, model, split, sample_index, family, dice, iou,
precision, recall, path_coverage, connectivity`` and ``ceiling_dice, ceiling_iou,
ceiling_precision, ceiling_recall`` (the scores of a perfect prediction at the model's
resolution under its label rule; records from before issue #15 lack them); a trained row
of Tables 1-3 adds ``row`` and ``seed`` (its training seed, ``None`` for the preset's); key
``(method, sample_index)``.
"""

from __future__ import annotations

from tqdm.auto import tqdm

from rpnn.evaluation.experiments._common import Context
from rpnn.evaluation.regions import iter_region_metrics
from rpnn.evaluation.report import fmt_pct, markdown_table
from rpnn.evaluation.stats import group_records

KEY_FIELDS = ("method", "sample_index")
METRIC_KEYS = ("dice", "iou", "precision", "recall", "path_coverage", "connectivity",
               "ceiling_dice", "ceiling_iou", "ceiling_precision", "ceiling_recall")  # fmt: skip


def collect_method(ctx: Context, ds, method: str, predictor, model: str,
                   extra: dict | None = None) -> None:  # fmt: skip
    """Append the missing per-sample records of one method (one loaded model); ``extra``
    fields (a trained row's ``row`` and ``seed``) join each record's head."""
    cfg = ctx.config
    store = ctx.store(KEY_FIELDS)
    indices = [int(i) for i in ds.split_indices(cfg.split)[: cfg.limit]]
    todo = [i for i in indices if not store.done((method, i))]
    if not todo:
        return
    head = {"experiment": cfg.experiment, "scale": cfg.scale, "method": method, "model": model,
            "split": cfg.split, **(extra or {})}  # fmt: skip
    with tqdm(total=len(todo), desc=f"{cfg.experiment} {method}", unit="map",
              disable=not ctx.progress) as bar:  # fmt: skip
        for s, m in iter_region_metrics(ds, predictor, todo, batch=cfg.batch,
                                        threshold=cfg.threshold):  # fmt: skip
            store.append({**head, "sample_index": s.index, "family": s.family, **m})
            bar.update(1)


def summarise(records: list[dict]) -> dict:
    """Per method (and per method and family): ``rpnn.metrics.summarise`` keys."""
    from rpnn.metrics import summarise as summarise_metrics

    def rows(rs):
        return [{k: r[k] for k in METRIC_KEYS if k in r} for r in rs]

    return {
        "methods": [
            {"method": k[0], **summarise_metrics(rows(rs))}
            for k, rs in group_records(records, ("method",)).items()
        ],
        "by_family": [
            {"method": k[0], "family": k[1], **summarise_metrics(rows(rs))}
            for k, rs in group_records(records, ("method", "family")).items()
        ],
    }


def dice_cell(mean, std) -> str:
    return "–" if mean is None else f"{100 * mean:.2f} ± {100 * std:.2f}"


def methods_table(summary: dict, paper: dict, label: str, names: dict | None = None) -> str:
    """Dice (ours, its ceiling, the paper's) and the other metrics per method."""
    rows = []
    for g in summary["methods"]:
        m = g["method"]
        p = paper.get(m)
        rows.append([
            (names or {}).get(m, m), dice_cell(g["dice_mean"], g["dice_std"]),
            fmt_pct(g.get("ceiling_dice"), 2),
            f"{p[0]:.2f} ± {p[1]:.2f}" if p else "–", fmt_pct(g["iou"], 1),
            fmt_pct(g["precision"], 1), fmt_pct(g["recall"], 1),
            fmt_pct(g["path_coverage"], 1), fmt_pct(g["connectivity"], 1), g["count"],
        ])  # fmt: skip
    header = [label, "Dice % (ours)", "ceiling", "Dice % (paper)", "IoU", "precision", "recall",
              "path coverage", "connectivity", "maps"]  # fmt: skip
    return markdown_table(header, rows)


def family_table(summary: dict) -> str:
    """Dice mean ± std per family (rows) and method (columns)."""
    methods = [g["method"] for g in summary["methods"]]
    fams = sorted({g["family"] for g in summary["by_family"]})
    by = {(g["method"], g["family"]): g for g in summary["by_family"]}
    rows = [
        [f, *[dice_cell(by[(m, f)]["dice_mean"], by[(m, f)]["dice_std"]) if (m, f) in by
              else "–" for m in methods]]
        for f in fams
    ]  # fmt: skip
    return markdown_table(["family", *methods], rows)


NOTE = (
    "Dice: mean ± std over the test maps, at map resolution on free space (the network's "
    "output upsampled to the map, set to 0 on obstacle cells and thresholded at "
    "{threshold}; the label holds free cells only). Ceiling: the mean Dice a perfect "
    "network would score under this protocol, i.e. its own training label (at its "
    "resolution, by the label rule its checkpoint records: area shares, or max-pooling "
    "for checkpoints trained before issue #15; at 128 px a ceiling of 99.5 % means area "
    "shares and 96.4 % max-pooling) upsampled, masked and thresholded the same way; the gap to "
    "100 % is what the resolution and the label rule cost, not the network. The paper's "
    "± is much smaller and presumably over "
    "repeated trainings. Path coverage: share of the exact optimal path's length inside "
    "the predicted region; connectivity: share of maps whose region joins start and goal."
)

"""Table 2: loss ablation, RPNN trained with each loss of the paper's Table 2 (``_ablation``)."""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.experiments import _ablation

Config = _ablation.AblationConfig
KEY_FIELDS = _ablation.KEY_FIELDS
collect = _ablation.collect

#: The paper's steps within this table (:data:`rpnn.evaluation.paper.ABLATION_STEPS`).
STEPS = tuple((a, b) for t, a, b in paper.ABLATION_STEPS if t == "table2")


def summarise(records: list[dict]) -> dict:
    """Per method and family, per row over its seeds, and the paper's steps classified."""
    return _ablation.summarise(records, steps=STEPS, paper_rows=paper.TABLE2)


#: How we read the paper's Table 2 (shown in the report).
READING = (
    "**How we read the paper.** Every row trains the full RPNN, deep supervision included "
    "(Eq. 9 keeps L_sup; the rows differ only in the terms the table names). Row 1 "
    "(L_BCE + L_Dice, 88.24 %) is the same model as Table 1's row 5 (88.24 %, \"all models "
    'use the BCE and Dice loss"): one training, run `rpnn-bce+dice`, reused by both '
    "tables. Row 4 (L_wBCE + L_Dice + L_p, 88.90 %) is the hybrid loss of Eq. 9 and "
    "Table 3's RPNN (88.90 %)."
)


def write_report(ctx, records, summary, prov) -> None:
    _ablation.write(ctx, records, summary, prov, title="Table 2 — loss ablation of RPNN",
                    paper_rows=paper.TABLE2, key="loss", label="row",
                    reading=READING)  # fmt: skip

"""Table 1: structure ablation, each RPNN variant trained with BCE + Dice (see ``_ablation``)."""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.experiments import _ablation

Config = _ablation.AblationConfig
KEY_FIELDS = _ablation.KEY_FIELDS
collect = _ablation.collect

#: The paper's steps within this table (:data:`rpnn.evaluation.paper.ABLATION_STEPS`).
STEPS = tuple((a, b) for t, a, b in paper.ABLATION_STEPS if t == "table1")


def summarise(records: list[dict]) -> dict:
    """Per method and family, per row over its seeds, and the paper's steps classified."""
    return _ablation.summarise(records, steps=STEPS, paper_rows=paper.TABLE1)


#: How we read the paper's Table 1 (shown in the report).
READING = (
    '**How we read the paper.** "All models use the BCE and Dice loss" (§4.2): every row '
    "is trained with BCE + Dice. Row 5 (Conv-down, SE5, SE-Res Conv) is the one the paper "
    "calls the RPNN, and its 88.24 % is also Table 2's first row (RPNN with "
    "L_BCE + L_Dice): we read the two as **one model**, the RPNN with its deep-supervision "
    "module (§3.1; Eq. 9 keeps L_sup in every Table 2 row) trained with BCE + Dice on the "
    "output and on each side output, and train it once (run `rpnn-bce+dice`) for both "
    "tables. Rows 1-4 name only blocks and have no side outputs; row 1 is also Table 3's "
    "UNet (the same 76.14 ± 0.08). Row 5 therefore adds the SE-Res Conv block and the "
    "deep-supervision module to row 4; the variant `se-res-conv` (row 5's blocks without "
    "side outputs) separates the two when added as a row."
)


def write_report(ctx, records, summary, prov) -> None:
    _ablation.write(ctx, records, summary, prov, title="Table 1 — structure ablation of RPNN",
                    paper_rows=paper.TABLE1, key="variant", label="row",
                    reading=READING)  # fmt: skip

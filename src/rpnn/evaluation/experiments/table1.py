"""Table 1: structure ablation, each RPNN variant trained with BCE + Dice (see ``_ablation``)."""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.experiments import _ablation

KEY_FIELDS = _ablation.KEY_FIELDS
collect = _ablation.collect
summarise = _ablation.summarise


def write_report(ctx, records, summary, prov) -> None:
    _ablation.write(ctx, records, summary, prov, title="Table 1 — structure ablation of RPNN",
                    paper_rows=paper.TABLE1, key="variant", label="row")  # fmt: skip

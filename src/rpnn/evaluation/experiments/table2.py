"""Table 2: loss ablation, RPNN trained with each loss of the paper's Table 2 (``_ablation``)."""

from __future__ import annotations

from rpnn.evaluation import paper
from rpnn.evaluation.experiments import _ablation

KEY_FIELDS = _ablation.KEY_FIELDS
collect = _ablation.collect
summarise = _ablation.summarise


def write_report(ctx, records, summary, prov) -> None:
    _ablation.write(ctx, records, summary, prov, title="Table 2 — loss ablation of RPNN",
                    paper_rows=paper.TABLE2, key="loss", label="row")  # fmt: skip

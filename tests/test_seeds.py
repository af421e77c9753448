"""Seed statistics of Tables 1-3 (issue #25): pooled deviation, the step verdicts, the figure."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rpnn.evaluation import paper
from rpnn.evaluation.figures import seed_dice_figure
from rpnn.evaluation.seeds import VERDICTS, classify_step, pooled_std, seed_summary


def test_pooled_std_matches_the_textbook_formula():
    rng = np.random.default_rng(0)
    a, b = rng.normal(80, 2, 3), rng.normal(82, 1, 4)
    want = math.sqrt((2 * np.var(a, ddof=1) + 3 * np.var(b, ddof=1)) / 5)
    assert pooled_std(a, b) == pytest.approx(want)
    assert math.isnan(pooled_std([1.0], [2.0]))
    assert pooled_std([1.0], [2.0, 4.0]) == pytest.approx(math.sqrt(2.0))


def test_seed_summary():
    s = seed_summary([80.0, 82.0, 84.0])
    assert (s["n"], s["mean"], s["std"]) == (3, 82.0, 2.0)
    assert math.isnan(seed_summary([80.0])["std"])
    with pytest.raises(ValueError, match="at least one seed"):
        seed_summary([])


@pytest.mark.parametrize(
    ("paper_delta", "before", "after", "verdict"),
    [
        (+1.73, [77, 78, 76], [80, 81, 79], "resolved, same sign"),
        (+1.73, [80, 81, 79], [77, 78, 76], "resolved, opposite sign"),
        (-1.74, [88, 86, 90], [87, 89, 85], "unresolved"),  # |0.33| < 2 * 2
        (+0.10, [88.0], [88.5], "one seed"),
    ],
)
def test_classify_step(paper_delta, before, after, verdict):
    v = classify_step(paper_delta, before, after)
    assert v["verdict"] == verdict and v["verdict"] in VERDICTS
    assert v["delta"] == pytest.approx(np.mean(after) - np.mean(before))


def test_the_rule_is_strictly_more_than_two_pooled_deviations():
    before = [-1.0, 0.0, 1.0]  # sample std 1, as is every shift of it: pooled std 1
    assert pooled_std(before, [1.0, 2.0, 3.0]) == pytest.approx(1.0)
    assert classify_step(1.0, before, [1.0, 2.0, 3.0])["verdict"] == "unresolved"  # delta 2
    assert classify_step(1.0, before, [1.1, 2.1, 3.1])["verdict"] == "resolved, same sign"


def test_the_paper_steps_name_rows_of_its_tables():
    tables = {"table1": paper.TABLE1, "table2": paper.TABLE2}
    deltas = [tables[t][b][0] - tables[t][a][0] for t, a, b in paper.ABLATION_STEPS]
    assert len(paper.ABLATION_STEPS) == 7
    assert [round(d, 2) for d in deltas] == [1.73, 9.89, 0.38, 0.10, -1.74, 0.34, 0.32]


def test_seed_dice_figure(tmp_path):
    rows = [
        {"label": "unet", "values": [75.0, 76.5, 74.2], "paper": 76.14, "paper_std": 0.08},
        {"label": "conv-down", "values": [77.0], "paper": 77.87},
        {"label": "ours only", "values": [80.0, 81.0], "paper": None},
    ]
    out = seed_dice_figure(rows, tmp_path / "fig.png", title="Table 1")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 5000

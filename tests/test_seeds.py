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


# ------------------------------------------------ from records to the verdicts (end to end)

#: Per (row, seed): the Dice (%) every test map of that run scores.
SEEDED = {
    "table1": {
        "unet": [76.0, 77.0, 78.0],
        "conv-down": [80.0, 81.0, 82.0],  # +4 with s_p 1: resolved, the paper's sign
        "conv-down-se5": [79.0, 80.0, 81.0],  # -1: unresolved
        "res-conv": [70.0, 71.0, 72.0],  # -9 against the paper's +0.38: opposite sign
        # se-res-conv: no seed finished yet -> not run
    },
    "table2": {"bce+dice": [88.0], "bce+dice+purity": [86.0]},  # one seed each
}


def _records(experiment: str) -> list[dict]:
    out = []
    for row, values in SEEDED[experiment].items():
        for seed, v in enumerate(values):
            for i in range(2):  # two maps, the same score: the run's mean is v
                m = {k: v / 100 for k in ("dice", "iou", "precision", "recall", "path_coverage")}
                out.append({"experiment": experiment, "method": f"{row}-s{seed}", "row": row,
                            "seed": seed, "sample_index": i, "family": "forest",
                            "connectivity": True, **m})  # fmt: skip
    return out


def test_steps_are_classified_from_the_records():
    import json

    from rpnn.evaluation.experiments import _ablation, table1, table2

    s1 = table1.summarise(_records("table1"))
    assert s1 == json.loads(json.dumps(s1))  # JSON-ready: no nan
    rows = {r["row"]: r for r in s1["rows"]}
    assert rows["unet"]["n"] == 3 and rows["unet"]["seeds"] == [0, 1, 2]
    assert rows["unet"]["mean"] == pytest.approx(77.0) and rows["unet"]["std"] == pytest.approx(1)
    verdicts = {(s["before"], s["after"]): s["verdict"] for s in s1["steps"]}
    assert verdicts == {
        ("unet", "conv-down"): "resolved, same sign",
        ("conv-down", "conv-down-se5"): "unresolved",
        ("conv-down-se5", "res-conv"): "resolved, opposite sign",
        ("res-conv", "se-res-conv"): "not run",
    }
    step = s1["steps"][0]
    assert step["delta"] == pytest.approx(4.0) and step["pooled_std"] == pytest.approx(1.0)
    assert step["paper_delta"] == pytest.approx(1.73) and step["n_before"] == 3

    s2 = table2.summarise(_records("table2"))
    first = s2["steps"][0]
    assert (first["verdict"], first["pooled_std"]) == ("one seed", None)
    assert first["delta"] == pytest.approx(-2.0)
    assert [s["verdict"] for s in s2["steps"][1:]] == ["not run", "not run"]

    text = _ablation.steps_table(s1["steps"] + s2["steps"])
    assert "| unet → conv-down | +1.73 | +4.00 | 2.00 | 3 / 3 | **resolved, same sign** |" in text
    assert "**resolved, opposite sign**" in text and "| 0 / 0 | not run |" in text
    assert (
        "| bce+dice → bce+dice+purity | -1.74 | -2.00 | – | 1 / 1 | unresolved (1 seed) |" in text
    )

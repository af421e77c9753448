"""`rpnn demo` end to end: the report compares RPNN-RRT* with RRT* and links its figures."""

from __future__ import annotations

import re

import pytest

from rpnn.cli import main
from rpnn.maps.families import CEMP_FAMILIES


@pytest.mark.slow
def test_demo_writes_report_with_both_planners(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "--out", str(out), "--runs", "1"]) == 0
    report = (out / "report.md").read_text()
    assert "RPNN-RRT*" in report and "RRT*" in report
    rows = [line for line in report.splitlines() if line.startswith("| ") and "---" not in line]
    assert [r.split("|")[1].strip() for r in rows[1:]] == list(CEMP_FAMILIES)
    for family in CEMP_FAMILIES:
        assert (out / f"{family}.png").stat().st_size > 10_000
        assert f"]({family}.png)" in report
    # every success cell is a percentage
    assert all(re.fullmatch(r"\d+ %", r.split("|")[5].strip()) for r in rows[1:])
    assert str((out / "report.md").resolve()) in capsys.readouterr().out


def test_demo_bad_checkpoint_is_one_line(tmp_path, capsys):
    missing = tmp_path / "nope.safetensors"
    assert main(["demo", "--out", str(tmp_path / "d"), "--checkpoint", str(missing)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "nope.safetensors" in err[0]

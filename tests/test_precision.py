"""Precision modes of training: which mode a run resolves to, what it records, and that a
resume must use the run's own mode (bit-exact resume holds only within one mode)."""

from __future__ import annotations

import json
import logging

import pytest
import torch

from conftest import TINY_TRAIN
from rpnn.errors import ConfigError
from rpnn.training import precision, train
from rpnn.training.precision import Mode, recorded_mode, resolve_mode

CPU = torch.device("cpu")


def test_amp_on_cpu_is_bf16_where_the_cpu_has_it(monkeypatch):
    monkeypatch.setattr(precision, "cpu_supports_bf16", lambda: True)
    assert resolve_mode(True, True, CPU) == Mode("cpu", "bf16", "channels_last")
    assert resolve_mode(False, True, CPU) == Mode("cpu", "f32", "channels_last")
    assert resolve_mode(True, False, torch.device("cuda")).precision == "fp16"


def test_cpu_without_bf16_trains_f32_and_says_so_once(monkeypatch, caplog):
    monkeypatch.setattr(precision, "cpu_supports_bf16", lambda: False)
    with caplog.at_level(logging.INFO, logger="rpnn.training.precision"):
        mode = resolve_mode(True, False, CPU)
    assert mode == Mode("cpu", "f32", "contiguous")
    assert len(caplog.records) == 1 and "bfloat16" in caplog.text


def test_modes_cast_and_lay_out_as_named():
    x = torch.rand(2, 3, 8, 8)
    cl = Mode("cpu", "bf16", "channels_last")
    assert cl.batch(x).is_contiguous(memory_format=torch.channels_last)
    conv = cl.model(torch.nn.Conv2d(3, 4, 3))
    assert conv.weight.is_contiguous(memory_format=torch.channels_last)
    with cl.autocast():
        assert conv(cl.batch(x)).dtype == torch.bfloat16
    with Mode("cpu").autocast():
        assert conv(x).dtype == torch.float32
    assert not Mode("cpu", "bf16").scaler and Mode("cuda", "fp16").scaler
    with pytest.raises(ConfigError, match="precision"):
        Mode("cpu", "f16")


def test_runs_recorded_before_modes_were_f32_contiguous_on_cpu():
    old = {"device": "cpu", "train": {"amp": True}}
    assert recorded_mode(old, "cpu") == Mode("cpu", "f32", "contiguous")
    assert recorded_mode(old, "cuda").precision == "fp16"


def test_run_records_its_mode_and_resume_needs_the_same(tiny_data, tmp_path):
    cfg = TINY_TRAIN.override(epochs=1, amp=False, channels_last=False)
    out = tmp_path / "f32"
    train(tiny_data, cfg, out, progress=False)
    rec = json.loads((out / "config.json").read_text())
    assert (rec["precision"], rec["memory_format"]) == ("f32", "contiguous")
    more = cfg.override(epochs=2)
    with pytest.raises(ConfigError, match="--no-channels-last"):
        train(tiny_data, more.override(channels_last=True), out, resume=True, progress=False)
    if precision.cpu_supports_bf16():
        with pytest.raises(ConfigError, match="--no-amp"):
            train(tiny_data, more.override(amp=True), out, resume=True, progress=False)
    result = train(tiny_data, more, out, resume=True, progress=False)
    assert result["epoch"] == 2

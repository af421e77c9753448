"""rpnn.provenance: the one stamp every benchmark record carries."""

from __future__ import annotations

import pytest

from rpnn import provenance
from rpnn.provenance import CPU_CLASSES, _cpu_class, cpu_info, git_state, stamp


@pytest.mark.parametrize(
    ("flags", "expected"),
    [
        ({"avx2", "avx512f", "avx512_bf16", "amx_tile", "amx_bf16"}, "amx"),
        ({"avx2", "avx512f", "avx512_bf16"}, "avx512-bf16"),
        ({"avx2", "avx512f"}, "avx512"),
        ({"avx2", "fma"}, "avx2"),
        (set(), "other"),
    ],
)
def test_cpu_class(flags, expected):
    assert _cpu_class(flags) == expected


def test_cpu_info_reads_cpuinfo(tmp_path, monkeypatch):
    fake = tmp_path / "cpuinfo"
    fake.write_text(
        "processor\t: 0\nmodel name\t: Test CPU 9000\nflags\t\t: fpu sse2 avx2 fma avx_vnni\n\n"
        "processor\t: 1\nmodel name\t: Test CPU 9000\nflags\t\t: fpu sse2 avx2 fma avx_vnni\n"
    )
    monkeypatch.setattr(provenance, "_CPUINFO", fake)
    cpu_info.cache_clear()
    try:
        info = cpu_info()
    finally:
        cpu_info.cache_clear()
    assert info["model"] == "Test CPU 9000"
    assert info["flags"] == ["avx2", "avx_vnni", "fma"]
    assert info["class"] == "avx2"


def test_stamp_records_the_model_that_ran(tmp_path):
    weights = tmp_path / "w.safetensors"
    weights.write_bytes(b"abc")

    class Ran:  # what stamp reads of a RegionPredictor
        path, backend, precision, threads = weights, "openvino", "bf16", 2

    s = stamp(Ran())
    assert s["checkpoint_sha256"] == (
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    )
    assert (s["backend"], s["precision"], s["threads"]) == ("openvino", "bf16", 2)
    assert s["cpu"]["class"] in CPU_CLASSES
    assert set(git_state()) == {"commit", "dirty"}
    assert stamp()["checkpoint_sha256"] is None


def test_a_loaded_predictor_knows_its_file():
    from rpnn.inference import load_predictor
    from rpnn.weights import default_checkpoint

    pred = load_predictor(None, "rpnn", backend="torch")
    assert pred.path is not None and pred.path.name == default_checkpoint("rpnn").name
    assert stamp(pred)["backend"] == "torch"

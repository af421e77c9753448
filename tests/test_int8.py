"""INT8 inference: the shipped int8 models against torch float32, how ``precision="auto"``
chooses by the CPU's flags, the fix-it messages where int8 cannot run, the tie between an
int8 model and its checkpoint, and a runtime that needs no NNCF.

No timing here (benchmarks/bench_inference.py); making an int8 model needs NNCF (the
optional extra ``quantize``) and is skipped without it, running one does not.
"""

from __future__ import annotations

import hashlib
import logging
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from conftest import is_car_bundle
from rpnn.errors import BackendError, ConfigError
from rpnn.inference import BACKENDS, RegionPredictor
from rpnn.inference import cpu as cpu_module
from rpnn.inference.cpu import native_precisions
from rpnn.inference.precision import (
    MIN_MASK_AGREEMENT,
    PRECISIONS,
    REDUCED,
    int8_model,
    verified_record,
)
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.encoding import encode_input, net_input_shape
from rpnn.maps.families import CEMP_FAMILIES, generate_map, sample_problem
from rpnn.models.checkpoint import load_model, save_weights
from rpnn.weights import BUNDLED, bundled_checkpoint, provenance, shipped_int8

#: The bundles that ship an int8 model.
INT8_BUNDLES = [name for name in BUNDLED if "int8" in provenance(name)]
OPENVINO = BACKENDS["openvino"]
INT8 = OPENVINO.supports("int8")
BF16 = OPENVINO.supports("bf16")
needs_int8 = pytest.mark.skipif(not INT8, reason="this CPU or OpenVINO has no int8 path")

AVX2_LAPTOP = frozenset({"avx2", "fma"})
BF16_SERVER = frozenset({"avx2", "fma", "avx512f", "avx512_bf16", "avx512_vnni"})


def _load(model: str, backend: str = "openvino", precision: str = "int8") -> RegionPredictor:
    return RegionPredictor.load(bundled_checkpoint(model), backend=backend, precision=precision)


@pytest.fixture(scope="module")
def problems():
    """One 256 x 256 problem per CEMP family (fixed seed)."""
    out = []
    for k, family in enumerate(CEMP_FAMILIES):
        rng = np.random.default_rng([11, k])
        out.append(sample_problem(generate_map(family, (256, 256), rng), rng))
    return out


@pytest.fixture
def cpu(monkeypatch):
    """Set this CPU's flags: ``cpu(AVX2_LAPTOP)``."""

    def set_flags(flags):
        monkeypatch.setattr(cpu_module, "cpu_flags", lambda: frozenset(flags))

    return set_flags


# ============================================================ the shipped int8 models


def test_int8_is_a_precision_and_some_bundles_ship_one():
    assert "int8" in PRECISIONS and "int8" in REDUCED and "int8" in OPENVINO.reduced
    assert {"rpnn", "rpnn-general"} <= set(INT8_BUNDLES)


@pytest.mark.parametrize("model", INT8_BUNDLES)
def test_shipped_int8_model_is_tied_to_its_checkpoint(model):
    record = provenance(model)
    ir = record["int8"]
    checkpoint = bundled_checkpoint(model)
    assert ir["checkpoint_sha256"] == record["sha256"]
    assert hashlib.sha256(checkpoint.read_bytes()).hexdigest() == ir["checkpoint_sha256"]
    xml = int8_model(checkpoint)
    assert xml is not None and xml.name == ir["xml"]
    assert hashlib.sha256(xml.with_suffix(".bin").read_bytes()).hexdigest() == ir["bin_sha256"]
    assert ir["calibration"]["split"] == "train"
    assert ir["calibration"]["dataset_sha256"] == record["dataset_sha256"]
    assert shipped_int8("0" * 64) is None


@needs_int8
@pytest.mark.parametrize("model", INT8_BUNDLES)
def test_int8_masks_agree_with_torch_f32(model, problems, car_problems):
    problems = car_problems if is_car_bundle(model) else problems
    reference = _load(model, "torch", "f32").probabilities(problems) >= 0.5
    pred = _load(model)
    assert (pred.backend, pred.precision) == ("openvino", "int8")
    masks = pred.probabilities(problems) >= 0.5
    assert masks.shape == reference.shape
    # The rule holds on the test split (provenance); on seven maps allow a little less.
    assert float(np.mean(masks == reference)) >= MIN_MASK_AGREEMENT - 0.005


@needs_int8
def test_int8_runs_any_map_shape():
    pred = _load("rpnn-general")
    for shape in [(40, 72), (16, 16), (100, 30)]:
        occ = np.zeros(shape, dtype=bool)
        occ[shape[0] // 2, 1:-1] = True
        problem = PlanningProblem(GridMap(occ), (1.5, 1.5), (shape[1] - 1.5, shape[0] - 1.5))
        assert pred.predict(problem).shape == shape


# ====================================================== auto: by what the CPU has


def test_native_precisions_follow_the_flags():
    assert native_precisions(AVX2_LAPTOP) == ("int8",)
    assert native_precisions({"avx_vnni"}) == ("int8",)
    assert native_precisions(BF16_SERVER) == ("bf16", "int8")
    assert native_precisions({"amx_tile", "amx_bf16", "amx_int8"}) == ("bf16", "int8")
    assert native_precisions({"sse4_2"}) == ()


@needs_int8
@pytest.mark.parametrize("model", INT8_BUNDLES)
def test_auto_picks_int8_on_an_avx2_cpu_where_verified(model, cpu, caplog):
    cpu(AVX2_LAPTOP)
    verified = verified_record(bundled_checkpoint(model), "openvino", "int8") is not None
    with caplog.at_level(logging.INFO, logger="rpnn.inference.backends"):
        pred = _load(model, "auto", "auto")
    assert (pred.backend, pred.precision) == ("openvino", "int8" if verified else "f32")
    assert pred.runtime()["precision"] == pred.precision  # what --json reports
    chosen = [r for r in caplog.records if r.getMessage().startswith("precision auto:")]
    assert len(chosen) == 1 and f"runs {pred.precision}" in chosen[0].getMessage()


def test_auto_prefers_bf16_where_the_cpu_has_it(cpu):
    cpu(BF16_SERVER)
    pred = _load("rpnn", "auto", "auto")
    if BF16:
        assert pred.precision == "bf16"
    else:  # OpenVINO offers no bf16 here: the next verified native precision
        assert pred.precision in ("int8", "f32")


def test_auto_is_f32_on_a_cpu_without_avx2(cpu, caplog):
    cpu({"sse4_2"})
    with caplog.at_level(logging.INFO, logger="rpnn.inference.backends"):
        pred = _load("rpnn", "auto", "auto")
    assert pred.precision == "f32"
    assert "lacks native int8 (VNNI or AVX2)" in caplog.text


def test_auto_never_gives_int8_to_another_checkpoint(tmp_path, cpu):
    cpu(AVX2_LAPTOP)
    model, info = load_model(bundled_checkpoint("rpnn-general"))
    other = tmp_path / "retrained.safetensors"
    save_weights(other, model, {**info, "epoch": 99})  # same weights, another file
    assert int8_model(other) is None
    assert verified_record(other, "openvino", "int8") is None
    assert RegionPredictor.load(other, backend="openvino").precision == "f32"
    with pytest.raises(BackendError, match="no int8 model ships for this checkpoint"):
        RegionPredictor.load(other, backend="openvino", precision="int8")


def test_a_record_counts_only_for_the_int8_model_it_measured(monkeypatch):
    import rpnn.weights

    real = rpnn.weights.provenance

    def requantized(model):
        record = real(model)
        if model == "rpnn":
            entry = dict(record["precision"]["openvino-int8"], int8_sha256="f" * 64)
            record["precision"] = {**record["precision"], "openvino-int8": entry}
        return record

    checkpoint = bundled_checkpoint("rpnn")
    assert verified_record(checkpoint, "openvino", "int8") is not None
    monkeypatch.setattr(rpnn.weights, "provenance", requantized)
    assert verified_record(checkpoint, "openvino", "int8") is None
    assert verified_record(checkpoint, "openvino", "bf16") is not None


# ========================================================== where int8 cannot run


def test_int8_on_an_f32_backend_names_openvino():
    for backend in ("torch", "onnxruntime"):
        with pytest.raises(BackendError, match="needs --backend openvino"):
            _load("rpnn", backend, "int8")


def test_int8_on_a_cpu_without_it_says_what_it_needs(cpu):
    cpu({"sse4_2"})
    with pytest.raises(BackendError, match=r"no native int8 \(VNNI or AVX2\)"):
        _load("rpnn")


def test_int8_where_no_model_ships_says_so(cpu):
    cpu(AVX2_LAPTOP)
    without = [name for name in BUNDLED if name not in INT8_BUNDLES]
    if not without:
        pytest.skip("every bundle ships an int8 model")
    with pytest.raises(BackendError, match="no int8 model ships"):
        _load(without[0])


def test_unknown_precision_lists_int8():
    with pytest.raises(ConfigError, match="valid: auto, f32, bf16, int8"):
        _load("rpnn", "openvino", "int4")


# ======================================================= runtime without NNCF


@needs_int8
def test_running_int8_needs_no_nncf():
    code = textwrap.dedent(
        """
        import importlib.abc, sys

        class _NotInstalled(importlib.abc.MetaPathFinder):
            def find_spec(self, name, path=None, target=None):
                if name.split(".")[0] == "nncf":
                    raise ModuleNotFoundError(f"No module named {name!r}", name=name)
                return None

        sys.meta_path.insert(0, _NotInstalled())
        import numpy as np
        from rpnn.inference import RegionPredictor
        from rpnn.maps import GridMap, PlanningProblem
        from rpnn.weights import bundled_checkpoint

        pred = RegionPredictor.load(bundled_checkpoint("rpnn-general"), backend="openvino",
                                    precision="int8")
        occ = np.zeros((64, 64), dtype=bool)
        mask = pred.predict(PlanningProblem(GridMap(occ), (1.5, 1.5), (62.5, 62.5)))
        assert pred.precision == "int8" and mask.shape == (64, 64)
        assert not [m for m in sys.modules if m.split(".")[0] == "nncf"]
        """
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300)  # fmt: skip
    assert done.returncode == 0, done.stderr


def test_quantizing_without_nncf_names_the_extra(monkeypatch):
    from rpnn.inference.quantize import nncf_version

    monkeypatch.setitem(sys.modules, "nncf", None)
    with pytest.raises(BackendError, match=r"pip install 'rpnn\[quantize\]'"):
        nncf_version()


def test_quantize_module_does_not_import_nncf_at_import_time():
    done = subprocess.run(
        [sys.executable, "-c", "import sys, rpnn.inference.quantize; "
         "assert 'nncf' not in sys.modules"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr


@needs_int8
def test_quantize_openvino_makes_an_ir_that_openvino_alone_runs(tmp_path, problems):
    pytest.importorskip("nncf")
    import openvino as ov

    from rpnn.inference.quantize import Int8Recipe, quantize_openvino, save_ir

    model, info = load_model(bundled_checkpoint("rpnn"))
    shape = net_input_shape((256, 256), info.get("resolution", 128))
    x = np.stack([encode_input(p.map.occupancy, p.start, p.goal, shape) for p in problems])
    xml, weights = save_ir(quantize_openvino(model, info, x[:4]), tmp_path / "m.xml")
    assert xml.is_file() and weights.is_file()
    compiled = ov.Core().compile_model(ov.Core().read_model(xml), "CPU")
    ops = {op.get_type_name() for op in ov.Core().read_model(xml).get_ops()}
    assert "FakeQuantize" in ops
    import torch

    with torch.inference_mode():
        expected = model(torch.from_numpy(x)).logits.numpy()
    got = compiled(x)[0]
    assert float(np.mean((got >= 0) == (expected >= 0))) >= 0.97
    with pytest.raises(ConfigError, match="preset"):
        Int8Recipe(preset="fast")
    with pytest.raises(ConfigError, match="calibration"):
        quantize_openvino(model, info, np.zeros((0, 3, 16, 16), np.float32))
    with pytest.raises(ConfigError, match="max_dice_drop"):
        Int8Recipe(max_dice_drop=2.0)
    with pytest.raises(ConfigError, match="val split"):
        quantize_openvino(model, info, x[:2], Int8Recipe(max_dice_drop=0.001))


def test_an_isa_cap_takes_the_precisions_above_it_away(monkeypatch):
    from rpnn.inference import cpu

    flags = frozenset({"avx2", "fma", "avx512f", "avx512_vnni", "avx512_bf16"})
    monkeypatch.setattr(cpu, "cpu_info", lambda: {"flags": sorted(flags)})
    assert cpu.native_precisions(cpu.cpu_flags()) == ("bf16", "int8")
    monkeypatch.setenv("ONEDNN_MAX_CPU_ISA", "avx2")
    assert cpu.cpu_flags() == {"avx2", "fma"}
    assert cpu.native_precisions(cpu.cpu_flags()) == ("int8",)
    monkeypatch.setenv("ONEDNN_MAX_CPU_ISA", "AVX512_CORE_VNNI")
    assert "avx512_bf16" not in cpu.cpu_flags() and "avx512_vnni" in cpu.cpu_flags()

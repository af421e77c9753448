"""Inference backends: each against torch float32, any map shape, ``auto`` and its fallbacks,
precision, threads, the ONNX graphs and ``rpnn export``.

Speed is not tested here (benchmarks/bench_inference.py); these tests check that every
backend computes the same region and that ``auto`` chooses as documented.
"""

from __future__ import annotations

import hashlib
import logging
import sys

import numpy as np
import pytest

from conftest import is_car_bundle
from rpnn.cli import main
from rpnn.errors import BackendError, CheckpointError, ConfigError
from rpnn.inference import BACKENDS, RegionPredictor, predict_region
from rpnn.inference.backends import AUTO_ORDER
from rpnn.inference.cpu import THREADS_ENV, _cores_from_cpuinfo, resolve_threads
from rpnn.inference.export import INPUT, bind_weights, graph_for, graph_key
from rpnn.inference.precision import MIN_MASK_AGREEMENT, verified_record
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.families import CEMP_FAMILIES, generate_map, sample_problem
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.models import ModelConfig, build_model
from rpnn.models.checkpoint import load_model, save_weights
from rpnn.weights import BUNDLED, bundled_checkpoint, provenance, shipped_graph

BF16 = BACKENDS["openvino"].supports("bf16")
#: (backend, precision) runs compared with torch float32; bf16 where this CPU has it.
RUNS = [("onnxruntime", "f32"), ("openvino", "f32")] + ([("openvino", "bf16")] if BF16 else [])


def _load(model: str, backend: str, precision: str = "f32") -> RegionPredictor:
    return RegionPredictor.load(bundled_checkpoint(model), backend=backend, precision=precision)


@pytest.fixture(scope="module")
def all_problems(car_problems) -> dict[bool, list]:
    """Real inputs, not noise: one 256 x 256 problem per CEMP family (fixed seed) for the
    point models (``False``), conftest's car problems for the car models (``True``)."""
    point = []
    for k, family in enumerate(CEMP_FAMILIES):
        rng = np.random.default_rng([7, k])
        point.append(sample_problem(generate_map(family, (256, 256), rng), rng))
    return {False: point, True: car_problems}


@pytest.fixture(scope="module")
def reference(all_problems) -> dict:
    """Torch float32 logits and masks of every bundled model on its problems."""
    out = {}
    for model in BUNDLED:
        pred = _load(model, "torch")
        problems = all_problems[is_car_bundle(model)]
        x = _inputs(pred, problems)
        out[model] = (pred.runner.run(x), pred.probabilities(problems) >= 0.5)
    return out


def _inputs(pred: RegionPredictor, problems) -> np.ndarray:
    from rpnn.maps.encoding import encode_problem, net_input_shape

    shape = net_input_shape(problems[0].map.shape, pred.resolution)
    return np.stack([encode_problem(p, shape, pred.encoding, pred.mark_radius) for p in problems])


# ======================================================================= vs torch f32


@pytest.mark.parametrize("run", RUNS, ids=lambda r: "-".join(r))
@pytest.mark.parametrize("model", list(BUNDLED))
def test_backend_matches_torch_f32(model, run, all_problems, reference):
    """float32: the same logits to 1e-4 and the same masks; bf16: >= 99.5 % of pixels."""
    problems = all_problems[is_car_bundle(model)]
    backend, precision = run
    pred = _load(model, backend, precision)
    assert (pred.backend, pred.precision) == run
    logits, masks = reference[model]
    agreement = float(np.mean((pred.probabilities(problems) >= 0.5) == masks))
    if precision == "f32":
        np.testing.assert_allclose(pred.runner.run(_inputs(pred, problems)), logits, atol=1e-4)
        assert agreement >= 0.9999
    else:
        assert agreement >= MIN_MASK_AGREEMENT


@pytest.mark.parametrize("model", list(BUNDLED))
def test_every_backend_predicts_any_map_shape(model):
    """Non-square, not multiples of 16, tiny: every backend, every model, torch's mask."""
    preds = {backend: _load(model, backend) for backend in BACKENDS}
    for shape in [(40, 72), (37, 53), (100, 30), (16, 16)]:
        occ = np.zeros(shape, dtype=bool)
        occ[shape[0] // 2, 1:-1] = True
        problem = PlanningProblem(GridMap(occ), (1.5, 1.5), (shape[1] - 1.5, shape[0] - 1.5))
        if is_car_bundle(model):  # the same map, poses for the car the model was trained for
            car = CarRobot(3.5, Footprint.parse("2.5,1.25,0.75"))
            goal = (shape[1] - 4.5, shape[0] - 2.5, 0.0)
            problem = CarProblem(GridMap(occ), (2.5, 2.5, 0.0), goal, car)
        masks = {backend: pred.predict(problem) for backend, pred in preds.items()}
        for backend, mask in masks.items():
            assert mask.shape == shape and mask.dtype == bool
            assert np.mean(mask == masks["torch"]) >= 0.999, (backend, shape)


@pytest.mark.parametrize(
    ("net", "out"),
    [((128, 128), (256, 256)), ((64, 112), (100, 173)), ((128, 32), (100, 30)),
     ((16, 16), (16, 16)), ((16, 16), (5, 9))],
)  # fmt: skip
def test_post_processing_is_torchs_sigmoid_and_bilinear(net, out):
    import torch
    import torch.nn.functional as F

    from rpnn.inference.predictor import _to_map

    logits = (np.random.default_rng(0).normal(size=(2, 1, *net)) * 4).astype(np.float32)
    logits[0, 0, 0, :4] = [-200, -89, 89, 200]  # saturated: no overflow warning, exact 0/1
    prob = torch.sigmoid(torch.from_numpy(logits))
    if net != out:
        prob = F.interpolate(prob, size=out, mode="bilinear", align_corners=False)
    got = _to_map(logits, out)
    assert got.shape == (2, *out) and got.dtype == np.float32
    np.testing.assert_allclose(got, prob[:, 0].numpy(), atol=1e-6)


# ===================================================================== auto, fallbacks


def test_auto_takes_the_first_installed_backend_in_order():
    assert AUTO_ORDER[0] == "openvino" and AUTO_ORDER[-1] == "torch"
    assert _load("rpnn", "auto", "auto").backend == "openvino"


def test_auto_falls_back_when_a_backend_is_missing(monkeypatch):
    monkeypatch.setitem(sys.modules, "openvino", None)  # import openvino now fails
    assert not BACKENDS["openvino"].installed()
    assert _load("rpnn", "auto", "auto").runtime()["backend"] == "onnxruntime"
    monkeypatch.setitem(sys.modules, "onnxruntime", None)
    assert _load("rpnn", "auto", "auto").backend == "torch"


def test_auto_falls_back_when_a_backend_cannot_load_the_model(monkeypatch, caplog):
    impl = BACKENDS["openvino"].impl()

    def broken(*args, **kwargs):
        raise RuntimeError("no kernel for this op")

    monkeypatch.setattr(impl, "load", broken)
    with caplog.at_level(logging.WARNING, logger="rpnn.inference.backends"):
        assert _load("rpnn", "auto", "auto").backend == "onnxruntime"
    assert "no kernel for this op" in caplog.text
    with pytest.raises(BackendError, match="cannot load this model"):
        _load("rpnn", "openvino")


def test_a_missing_backend_asked_for_is_one_line_naming_the_extra(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "openvino", None)
    with pytest.raises(BackendError, match=r"pip install 'rpnn\[openvino\]'"):
        _load("rpnn", "openvino")
    np.save(tmp_path / "m.npy", np.zeros((32, 32), dtype=bool))
    args = ["predict", "--map", str(tmp_path / "m.npy"), "--start", "1.5,1.5", "--goal",
            "30.5,30.5", "--out", str(tmp_path / "r.png"), "--backend", "openvino"]  # fmt: skip
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "rpnn[openvino]" in err


def test_unknown_backend_or_precision_names_the_valid_ones():
    with pytest.raises(ConfigError, match="valid: auto, torch"):
        predict_region(_problem(), backend="tensorrt")
    with pytest.raises(ConfigError, match="valid: auto, f32, bf16"):
        predict_region(_problem(), precision="fp8")


def _problem() -> PlanningProblem:
    return PlanningProblem(GridMap(np.zeros((32, 32), dtype=bool)), (1.5, 1.5), (30.5, 30.5))


# ========================================================================== precision


def test_bf16_only_where_verified_and_the_cpu_has_it(tmp_path, monkeypatch, caplog):
    record = verified_record(bundled_checkpoint("rpnn"), "openvino", "bf16")
    assert record is not None and record["mask_agreement"] >= MIN_MASK_AGREEMENT
    assert abs(record["dice_delta_points"]) <= 0.2 and record["count"] > 1000
    # bf16 first where the CPU has it, else the verified int8 model (tests/test_int8.py).
    fallback = "int8" if BACKENDS["openvino"].supports("int8") else "f32"
    assert _load("rpnn", "openvino", "auto").precision == ("bf16" if BF16 else fallback)
    assert _load("rpnn", "onnxruntime", "auto").precision == "f32"

    # Another checkpoint of the same architecture: not verified, so f32.
    model, info = load_model(bundled_checkpoint("rpnn"))
    other = tmp_path / "retrained.safetensors"
    save_weights(other, model, {**info, "epoch": 99})
    assert verified_record(other, "openvino", "bf16") is None
    assert RegionPredictor.load(other, backend="openvino").precision == "f32"

    # A CPU without native bf16: f32, with one log line.
    monkeypatch.setattr(BACKENDS["openvino"].impl(), "supports", lambda p: p == "f32")
    with caplog.at_level(logging.INFO, logger="rpnn.inference.backends"):
        pred = _load("rpnn", "auto", "auto")
    assert (pred.backend, pred.precision) == ("openvino", "f32")
    assert len([r for r in caplog.records if "lacks native bf16" in r.getMessage()]) == 1
    with pytest.raises(BackendError, match="no native bf16"):
        _load("rpnn", "openvino", "bf16")


def test_reduced_precision_on_an_f32_backend_says_which_backend_has_it():
    with pytest.raises(BackendError, match="needs --backend openvino"):
        _load("rpnn", "torch", "bf16")
    with pytest.raises(BackendError, match="needs --backend openvino"):
        _load("rpnn", "onnxruntime", "bf16")


# ============================================================================ threads


def test_threads_come_from_the_argument_then_the_environment(monkeypatch):
    monkeypatch.setenv(THREADS_ENV, "3")
    assert resolve_threads() == 3 and resolve_threads(2) == 2
    assert _load("rpnn", "onnxruntime").threads == 3
    monkeypatch.setenv(THREADS_ENV, "many")
    with pytest.raises(ConfigError, match="RPNN_THREADS"):
        resolve_threads()
    with pytest.raises(ConfigError, match="positive"):
        resolve_threads(0)
    monkeypatch.delenv(THREADS_ENV)
    assert resolve_threads() >= 1


def test_physical_cores_count_each_core_once():
    text = "\n\n".join(
        f"processor\t: {i}\nphysical id\t: 0\ncore id\t\t: {i // 2}" for i in range(8)
    )  # 8 logical CPUs, 2 hyper-threads per core
    assert _cores_from_cpuinfo(text, set(range(8))) == 4
    assert _cores_from_cpuinfo(text, {0, 1, 2}) == 2


# ========================================================================== load time


@pytest.mark.parametrize("backend", list(BACKENDS))
def test_compiling_for_a_shape_is_load_time_not_inference(backend):
    pred = _load("rpnn", backend)
    before = pred.load_time_s
    pred.prepare((64, 96))
    prepared = pred.load_time_s
    assert prepared > before
    occ = np.zeros((64, 96), dtype=bool)
    pred.predict(PlanningProblem(GridMap(occ), (1.5, 1.5), (90.5, 60.5)))
    assert pred.load_time_s == prepared  # the shape was ready: nothing more booked


# ======================================================================= ONNX graphs


@pytest.mark.parametrize("model", list(BUNDLED))
def test_shipped_graph_matches_its_provenance(model):
    record = provenance(model)["onnx"]
    path = shipped_graph(record["graph_key"])
    assert path is not None and path.name == record["file"]
    assert hashlib.sha256(path.read_bytes()).hexdigest() == record["sha256"]
    assert record["graph_key"] == graph_key(provenance(model)["model"])


def test_a_graph_serves_any_weights_of_its_architecture(tiny_run):
    """The graph holds no weight: bound with another model's weights it computes that
    model (here a freshly initialised one)."""
    import onnxruntime as ort
    import torch

    trained, info = load_model(tiny_run[0])
    graph = graph_for(trained, info["model"])  # exported (and cached) for this architecture
    fresh = build_model(ModelConfig.from_dict(info["model"])).eval()
    tensors = {k: v.numpy() for k, v in fresh.state_dict().items()}
    session = ort.InferenceSession(bind_weights(graph, tensors))
    x = np.random.default_rng(0).random((2, 3, 32, 48), dtype=np.float32)
    with torch.inference_mode():
        expected = fresh(torch.from_numpy(x)).logits.numpy()
    np.testing.assert_allclose(session.run(None, {INPUT: x})[0], expected, atol=1e-4)
    tensors.pop(next(iter(tensors)))
    with pytest.raises(CheckpointError, match="another architecture"):
        bind_weights(graph, tensors)


@pytest.mark.parametrize("model", list(BUNDLED))
def test_rpnn_export_writes_a_self_contained_onnx_model(model, tmp_path, capsys, reference,
                                                        all_problems):  # fmt: skip
    import onnxruntime as ort

    problems = all_problems[is_car_bundle(model)]
    out = tmp_path / f"{model}.onnx"
    assert main(["export", "--checkpoint", model, "--format", "onnx", "--out", str(out)]) == 0
    assert str(out) in capsys.readouterr().out
    session = ort.InferenceSession(str(out))
    x = _inputs(_load(model, "torch"), problems[:2])
    np.testing.assert_allclose(session.run(None, {INPUT: x})[0], reference[model][0][:2],
                               atol=1e-4)  # fmt: skip


def test_cli_offers_exactly_the_registered_backends_and_precisions():
    from rpnn.cli import build_parser
    from rpnn.inference import BACKEND_CHOICES, PRECISIONS

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    for name in ("plan", "predict", "evaluate", "demo", "reproduce"):
        opts = {a.dest: a for a in sub.choices[name]._actions}
        assert tuple(opts["backend"].choices) == BACKEND_CHOICES, name
        assert tuple(opts["precision"].choices) == PRECISIONS, name


def test_plan_and_predict_json_say_which_backend_ran(tmp_path, capsys):
    import json

    np.save(tmp_path / "m.npy", np.zeros((48, 40), dtype=bool))
    where = ["--map", str(tmp_path / "m.npy"), "--start", "1.5,1.5", "--goal", "38.5,46.5"]
    assert main(["plan", *where, "--planner", "rpnn-rrt-star", "--backend", "onnxruntime",
                 "--threads", "1", "--json"]) == 0  # fmt: skip
    rec = json.loads(capsys.readouterr().out)
    assert (rec["backend"], rec["precision"]) == ("onnxruntime", "f32")
    assert main(["predict", *where, "--out", str(tmp_path / "r.png"), "--backend", "torch",
                 "--json"]) == 0  # fmt: skip
    rec = json.loads(capsys.readouterr().out)
    assert (rec["backend"], rec["precision"], rec["threads"]) == ("torch", "f32", 1)
    with pytest.raises(SystemExit) as exc:
        main(["plan", *where, "--planner", "rpnn-rrt-star", "--threads", "0"])
    assert exc.value.code == 2 and "positive integer" in capsys.readouterr().err

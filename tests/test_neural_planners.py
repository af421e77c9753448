"""Neural planners (region predicted by a bundled model, then RRT*) and the bundled weights.

The contract of tests/test_planners.py runs here with *predicted* regions (there the
neural planners get the ground-truth region through ``PlannerSpec.region``).
"""

from __future__ import annotations

import hashlib
import logging
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import is_car_bundle

try:  # pytest puts tests/ on sys.path (no tests/__init__.py)
    from test_planners import DEFAULT_TERM, PROBLEMS, case, check_contract
except ImportError:  # pragma: no cover - run from the repository root as a package
    from tests.test_planners import DEFAULT_TERM, PROBLEMS, case, check_contract

from rpnn.errors import CheckpointError, InvalidProblemError
from rpnn.guided import NEURAL_PLANNERS, Guidance, NeuralPlanner
from rpnn.inference import RegionPredictor, load_predictor, predict_region, resolve_checkpoint
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.metrics import connectivity
from rpnn.planners import PLANNERS, make_planner
from rpnn.planning import PlannerSpec
from rpnn.weights import BUNDLED, bundled_checkpoint, default_checkpoint, provenance

NAMES = [
    "rpnn-rrt-star",
    "rpnn-rrt-star-paper",
    "rpnn-informed-rrt-star",
    "unet-rrt-star",
    "need-rrt-star",
    "mpt-rrt-star",
]
#: Neural planners whose model ships with weights.
AVAILABLE = [n for n in NAMES if NEURAL_PLANNERS[n].model in BUNDLED]
TIMING_KEYS = {"inference_time_s", "total_time_s", "load_time_s", "region_cells", "model"}


@pytest.fixture(scope="module")
def predictor() -> RegionPredictor:
    return RegionPredictor.load(bundled_checkpoint("rpnn"))


def _solve(planner, name="wall-gap", seed=0, term=DEFAULT_TERM):
    c = case(name)
    return planner.solve(
        c.problem, np.random.default_rng(seed), c_star=c.c_star, termination=term, seed=seed
    )


# ==================================================================== bundled weights


def test_bundled_rpnn_ships():
    assert {"rpnn", "rpnn-general"} <= set(BUNDLED)
    assert set(BUNDLED) <= {"rpnn", "rpnn-general", "unet", "need", "mpt", "rpnn-car"}


def test_library_default_is_the_general_rpnn_and_the_paper_keeps_cemp():
    from rpnn.evaluation.resources import resolve_checkpoint as experiment_checkpoint

    general = bundled_checkpoint("rpnn-general")
    assert default_checkpoint("rpnn") == general == resolve_checkpoint(None, "rpnn")
    assert provenance("rpnn-general")["model"]["name"] == "rpnn"
    assert "--families all" in provenance("rpnn-general")["dataset_command"]
    # rpnn reproduce asks for "bundled" models by their own name: trained on CEMP
    cemp = experiment_checkpoint(None, "rpnn", "bundled")
    assert cemp == bundled_checkpoint("rpnn") != general
    assert "--families" not in provenance("rpnn")["dataset_command"]
    assert default_checkpoint("unet") == bundled_checkpoint("unet")


@pytest.mark.parametrize("model", list(BUNDLED))
def test_bundled_file_matches_its_provenance(model):
    path = bundled_checkpoint(model)
    record = provenance(model)
    assert path.name == BUNDLED[model] == record["file"]
    assert hashlib.sha256(path.read_bytes()).hexdigest() == record["sha256"]
    for key in ("training_command", "dataset_command", "dataset_sha256", "commit"):
        assert record[key]
    assert record["training_time_s"] > 0 and 0 < record["test_metrics"]["dice_mean"] <= 1


@pytest.mark.parametrize("model", list(BUNDLED))
def test_bundled_checkpoint_loads_and_predicts_map_shape(model):
    pred = RegionPredictor.load(bundled_checkpoint(model))
    assert pred.info["model"]["name"] == provenance(model)["model"]["name"]
    assert pred.info["dataset_sha256"] == provenance(model)["dataset_sha256"]
    for shape in ((256, 256), (64, 64), (40, 72)):
        problem = PlanningProblem(GridMap(np.zeros(shape, dtype=bool)), (2.5, 2.5), (30.5, 30.5))
        if is_car_bundle(model):  # poses and the car it was trained for
            car = CarRobot(3.5, Footprint.parse("2.5,1.25,0.75"), reverse=True)
            problem = CarProblem(problem.map, (2.5, 2.5, 0.0), (30.5, 30.5, 1.0), car)
        mask = pred.predict(problem)
        assert mask.shape == shape and mask.dtype == bool


def test_missing_bundled_model_lists_the_bundled_ones():
    with pytest.raises(CheckpointError, match="bundled: rpnn"):
        bundled_checkpoint("nope")
    with pytest.raises(CheckpointError, match="no bundled checkpoint"):
        provenance("nope")


def test_resolve_checkpoint_and_predict_region_default_to_the_general_bundle(predictor):
    assert resolve_checkpoint(None) == bundled_checkpoint("rpnn-general")
    assert resolve_checkpoint("rpnn") == bundled_checkpoint("rpnn")
    assert str(resolve_checkpoint("some/run")) == "some/run"
    problem = case("forest").problem
    general = RegionPredictor.load(bundled_checkpoint("rpnn-general")).predict(problem)
    np.testing.assert_array_equal(predict_region(problem), general)
    np.testing.assert_array_equal(predict_region(problem, "rpnn-general"), general)
    np.testing.assert_array_equal(predict_region(problem, "rpnn"), predictor.predict(problem))
    for name in ("unet", "need", "mpt"):  # every baseline is bundled too
        assert predict_region(problem, name).shape == problem.map.shape


# ==================================================================== registry, laziness


def test_registry_has_the_neural_planners():
    point = {n for n, kind in NEURAL_PLANNERS.items() if kind.space == "r2"}
    assert set(NAMES) == point and set(NEURAL_PLANNERS) <= set(PLANNERS)  # cars: test_car_guided
    for name in NAMES:
        planner = make_planner(name)
        assert isinstance(planner, NeuralPlanner) and planner.name == name
        assert planner.model == NEURAL_PLANNERS[name].model


def test_importing_planners_and_planning_without_a_model_leave_torch_unloaded(tmp_path):
    code = (
        "import sys, numpy as np\n"
        "from rpnn.cli import main\n"
        "np.save(sys.argv[1], np.zeros((16, 16), dtype=bool))\n"
        "assert main(['plan', '--map', sys.argv[1], '--start', '1.5,1.5', '--goal',"
        " '14.5,14.5', '--max-samples', '50']) == 0\n"
        "from rpnn.planners import make_planner\n"
        "make_planner('rpnn-rrt-star')\n"
        "assert 'torch' not in sys.modules, 'torch was imported'\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, str(tmp_path / "m.npy")], capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr


# ==================================================================== contract, predicted


@pytest.mark.parametrize("problem", PROBLEMS)
@pytest.mark.parametrize("name", AVAILABLE)
def test_contract_with_predicted_region(name, problem, predictor):
    c = case(problem)
    res = _solve(make_planner(name, guidance=Guidance(predictor=predictor)), problem)
    check_contract(res, name, c, DEFAULT_TERM, c.c_star)
    assert TIMING_KEYS <= set(res.to_dict())
    assert res.region.shape == c.problem.map.shape and res.region.dtype == bool
    assert res.extras["region_cells"] == int((res.region & ~c.problem.map.occupancy).sum()) > 0
    assert res.solved or problem == "maze"  # as for the planners without a region


@pytest.mark.parametrize("name", AVAILABLE)
def test_timings_add_up(name):
    res = _solve(make_planner(name, mode="sync"))  # asynchronous: test_async_guidance.py
    assert res.extras["model"] == NEURAL_PLANNERS[name].model
    assert res.inference_time_s > 0 and res.load_time_s > 0 and res.time_s > 0
    assert res.total_time_s == pytest.approx(res.inference_time_s + res.time_s, abs=1e-12)
    assert (res.region_arrival_samples, res.region_arrival_s) == (0, res.inference_time_s)
    d = res.to_dict()
    assert TIMING_KEYS <= set(d) and "region" not in d
    assert d["total_time_s"] == res.total_time_s


@pytest.mark.parametrize("name", AVAILABLE)
def test_same_seed_same_path_and_region(name):
    a = _solve(make_planner(name, mode="sync"), "forest", seed=4)
    b = _solve(make_planner(name, mode="sync"), "forest", seed=4)
    np.testing.assert_array_equal(a.region, b.region)
    np.testing.assert_array_equal(a.path_xy, b.path_xy)
    assert (a.samples, a.vertices, a.cost) == (b.samples, b.vertices, b.cost)


def test_predict_is_public_and_matches_the_result(predictor):
    planner = make_planner("rpnn-rrt-star", guidance=Guidance(predictor=predictor))
    problem = case("rooms").problem
    mask, seconds = planner.predict(problem)
    assert mask.shape == problem.map.shape and seconds > 0
    np.testing.assert_array_equal(mask, predictor.predict(problem))
    np.testing.assert_array_equal(_solve(planner, "rooms").region, mask)


# ==================================================================== where the region comes from


@pytest.mark.parametrize("name", ["rpnn-rrt-star", "rpnn-rrt-star-paper"])
def test_given_region_is_used_without_loading_a_model(tmp_path, name):
    c = case("bugtrap")
    missing = tmp_path / "nope.safetensors"  # never opened: the region is given
    planner = make_planner(name, PlannerSpec(region=c.region), Guidance(checkpoint=missing))
    res = _solve(planner, "bugtrap")
    np.testing.assert_array_equal(res.region, c.region)  # connected: nothing to repair
    assert res.inference_time_s == 0 and res.load_time_s == 0
    assert res.total_time_s == res.time_s
    assert res.extras["region_cells"] == int((c.region & ~c.problem.map.occupancy).sum())
    if name == "rpnn-rrt-star":
        assert res.extras["region_connected"] and res.extras["repair_cells"] == 0
    else:  # the paper's planner: the same samples as region-rrt-star with that region
        assert "region_connected" not in res.extras
        ref = _solve(make_planner("region-rrt-star", PlannerSpec(region=c.region)), "bugtrap")
        np.testing.assert_array_equal(res.path_xy, ref.path_xy)
    with pytest.raises(CheckpointError, match="does not exist"):
        make_planner(name, guidance=Guidance(checkpoint=missing)).predict(c.problem)


def test_given_probabilities_are_thresholded_by_the_paper_planner():
    c = case("forest")
    prob = np.where(c.region, 0.75, 0.25)
    res = _solve(make_planner("rpnn-rrt-star-paper", PlannerSpec(region=prob)), "forest")
    ref = _solve(make_planner("rpnn-rrt-star-paper", PlannerSpec(region=c.region)), "forest")
    np.testing.assert_array_equal(res.region, c.region)
    np.testing.assert_array_equal(res.path_xy, ref.path_xy)


def test_given_region_of_wrong_shape_says_so():
    for name in ("rpnn-rrt-star", "rpnn-rrt-star-paper"):
        planner = make_planner(name, PlannerSpec(region=np.ones((8, 8), dtype=bool)))
        with pytest.raises(InvalidProblemError, match="shape"):
            _solve(planner)


class _EmptyPredictor:
    """Duck-typed predictor whose region is empty."""

    load_time_s = 0.25
    backend, precision, threads = "stub", "f32", 1

    def prepare(self, map_shape, batch=1):
        pass

    def probabilities(self, problems):
        return np.zeros((len(problems), *problems[0].map.shape), dtype=np.float32)


@pytest.mark.parametrize(
    ("name", "spec", "guidance"),
    [
        ("rpnn-rrt-star-paper", PlannerSpec(), Guidance(predictor=_EmptyPredictor())),
        ("rpnn-informed-rrt-star", PlannerSpec(), Guidance(predictor=_EmptyPredictor())),
        ("rpnn-rrt-star-paper", PlannerSpec(region=np.zeros((64, 64), dtype=bool)), Guidance()),
    ],
)
def test_empty_region_falls_back_to_sampling_without_it(name, spec, guidance, caplog):
    c = case("wall-gap")
    with caplog.at_level(logging.WARNING, logger="rpnn.guided.planner"):
        res = _solve(make_planner(name, spec, guidance))
    assert "no free cell" in caplog.text
    assert res.extras["region_cells"] == 0 and not res.region.any()
    check_contract(res, name, c, DEFAULT_TERM, c.c_star)
    assert res.solved
    if guidance.predictor is not None:
        assert res.load_time_s == 0.25


def test_region_of_obstacles_only_falls_back_too(caplog):
    c = case("wall-gap")
    spec = PlannerSpec(region=c.problem.map.occupancy.copy())
    with caplog.at_level(logging.WARNING, logger="rpnn.guided.planner"):
        res = _solve(make_planner("rpnn-rrt-star-paper", spec))
    assert res.extras["region_cells"] == 0 and res.solved and "no free cell" in caplog.text


@pytest.mark.parametrize(
    "spec", [PlannerSpec(region=np.zeros((64, 64), dtype=bool)), PlannerSpec()]
)
def test_robust_planner_repairs_an_empty_region(spec, caplog):
    """The robust planner joins start and goal instead of giving up on the region."""
    c = case("wall-gap")
    guidance = Guidance(predictor=_EmptyPredictor()) if spec.region is None else Guidance()
    with caplog.at_level(logging.WARNING, logger="rpnn.guided.planner"):
        res = _solve(make_planner("rpnn-rrt-star", spec, guidance, mode="sync"))
    assert "no free cell" not in caplog.text
    x = res.extras
    assert not x["region_connected"] and x["repair_cells"] == x["region_cells"] > 0
    assert x["repair_time_s"] > 0 and res.total_time_s == res.inference_time_s + res.time_s
    assert connectivity(res.region, c.problem.map.occupancy, c.problem.start, c.problem.goal)
    check_contract(res, "rpnn-rrt-star", c, DEFAULT_TERM, c.c_star)
    assert res.success


def test_model_loads_once_per_process_and_not_at_all_when_shared(monkeypatch, predictor):
    load_predictor.cache_clear()
    calls = []
    real = RegionPredictor.load.__func__

    def counting(cls, checkpoint, **kw):
        calls.append(checkpoint)
        return real(cls, checkpoint, **kw)

    monkeypatch.setattr(RegionPredictor, "load", classmethod(counting))
    planner = make_planner("rpnn-rrt-star", mode="sync")
    runs = [_solve(planner, p) for p in ("wall-gap", "forest", "rooms")]
    assert [Path(c) for c in calls] == [default_checkpoint("rpnn").resolve()]
    assert len({r.load_time_s for r in runs}) == 1
    calls.clear()
    for name in AVAILABLE:
        shared = Guidance(predictor=predictor, mode="sync")
        res = _solve(make_planner(name, guidance=shared), "forest")
        assert res.load_time_s == predictor.load_time_s
    assert calls == []
    load_predictor.cache_clear()
    res = _solve(make_planner("rpnn-rrt-star", mode="async"), "forest")
    assert res.guidance == "async" and calls == []  # the worker process loaded it


def test_explicit_checkpoint_equals_bundled(predictor):
    guidance = Guidance(checkpoint=str(bundled_checkpoint("rpnn")), mode="sync")
    a = _solve(make_planner("rpnn-rrt-star", guidance=guidance), "zigzag")
    shared = Guidance(predictor=predictor, mode="sync")
    b = _solve(make_planner("rpnn-rrt-star", guidance=shared), "zigzag")
    np.testing.assert_array_equal(a.region, b.region)
    np.testing.assert_array_equal(a.path_xy, b.path_xy)


def test_neural_planner_without_weights_says_how_to_get_them(monkeypatch):
    import rpnn.weights

    monkeypatch.delitem(rpnn.weights.BUNDLED, "need")
    with pytest.raises(CheckpointError, match="--checkpoint"):
        _solve(make_planner("need-rrt-star"))


# ==================================================================== a wrong region (fixed seeds)


@pytest.mark.parametrize("problem", ["rooms", "zigzag"])
def test_a_wrong_region_costs_the_robust_planner_little(problem):
    """The true region mirrored: the paper's planner mostly fails, the robust one succeeds
    as uniform RRT* does (20 seeds)."""
    c = case(problem)
    wrong = PlannerSpec(region=c.region[:, ::-1].copy())
    wins = {}
    for name, spec in (
        ("rrt-star", None),
        ("rpnn-rrt-star-paper", wrong),
        ("rpnn-rrt-star", wrong),
    ):
        planner = make_planner(name, spec)
        wins[name] = sum(_solve(planner, problem, seed).success for seed in range(20))
    assert wins["rpnn-rrt-star-paper"] <= 5
    assert wins["rpnn-rrt-star"] >= wins["rrt-star"] - 1 >= 18

"""The one-call API: ``rpnn.plan`` and ``rpnn.predict_region``."""

import inspect
import subprocess
import sys

import numpy as np
import pytest

import rpnn
from rpnn.api import PlanSettings
from rpnn.errors import ConfigError
from rpnn.guided import Guidance
from rpnn.inference import RegionPredictor
from rpnn.maps import GridMap, PlanningProblem
from rpnn.oracle import region_mask, shortest_path
from rpnn.planning import Termination
from rpnn.weights import default_checkpoint

SYNC = Guidance(mode="sync")
ASYNC = Guidance(mode="async")


@pytest.fixture(scope="module")
def problem():
    occ = np.zeros((64, 64), dtype=bool)
    occ[:56, 32] = True
    occ[60:, 20:24] = True
    return PlanningProblem(GridMap(occ), (10.5, 5.5), (50.5, 5.5))


def test_plan_is_exported_lazily():
    assert rpnn.plan is rpnn.api.plan and "plan" in rpnn.__all__
    assert callable(rpnn.predict_region)
    code = "import sys, rpnn; rpnn.plan; assert 'torch' not in sys.modules, 'torch imported'"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr


def test_plan_default_uses_the_oracle(problem):
    res = rpnn.plan(problem)
    c_star = shortest_path(problem).cost
    assert res.planner == "rrt-star" and res.seed == 0
    assert res.target_cost == pytest.approx(1.03 * c_star)
    assert res.success == (res.cost <= 1.03 * c_star)
    same = rpnn.plan(problem)
    np.testing.assert_array_equal(res.path_xy, same.path_xy)


def test_plan_options_reach_the_planner(problem):
    settings = PlanSettings(planner={"step": 8.0}, c_star=None, record_tree=True)
    res = rpnn.plan(problem, "informed-rrt-star", max_samples=321, seed=5, settings=settings)
    assert res.samples == 321 and np.isnan(res.target_cost) and res.seed == 5
    assert res.tree is not None and len(res.tree) == res.vertices - 1
    assert np.hypot(*np.diff(res.tree, axis=1)[:, 0].T).max() <= 8.0 + 1e-9
    loose = rpnn.plan(problem, epsilon=0.0, settings=PlanSettings(c_star=500.0))
    assert loose.target_cost == 500.0 and loose.success


def test_the_oracle_runs_only_when_the_termination_has_a_target(problem, monkeypatch):
    import rpnn.oracle

    calls = []
    real = rpnn.oracle.shortest_path
    monkeypatch.setattr(rpnn.oracle, "shortest_path", lambda p: calls.append(p) or real(p))
    budget = PlanSettings(termination=Termination(epsilon=None, max_samples=200))
    res = rpnn.plan(problem, settings=budget)
    assert calls == [] and res.samples == 200 and np.isnan(res.target_cost)
    rpnn.plan(problem, max_samples=200)
    assert len(calls) == 1


def test_the_typed_and_the_short_form_agree(problem):
    short = rpnn.plan(problem, "rpnn-rrt-star", seed=2, max_samples=800, epsilon=0.05,
                      checkpoint="rpnn")  # fmt: skip
    typed = rpnn.plan(problem, "rpnn-rrt-star", seed=2, settings=PlanSettings(
        termination=Termination(0.05, 800), guidance=Guidance("rpnn")))  # fmt: skip
    np.testing.assert_array_equal(short.path_xy, typed.path_xy)
    assert short.samples == typed.samples


def test_plan_takes_at_most_eight_parameters():
    params = inspect.signature(rpnn.plan).parameters
    assert len(params) <= 8
    assert {"seed", "max_samples", "epsilon", "time_limit", "checkpoint"} <= set(params)


def test_plan_region_planner_and_neural_planner(problem):
    best = shortest_path(problem)
    region = region_mask(problem.map.occupancy, best.path_xy, 2.0)
    own = PlanSettings(planner={"region": region, "bias": 0.8})
    res = rpnn.plan(problem, "region-rrt-star", settings=own)
    assert res.success
    given = rpnn.plan(problem, "rpnn-rrt-star-paper", settings=own)
    np.testing.assert_array_equal(given.path_xy, res.path_xy)
    assert given.inference_time_s == 0
    neural = rpnn.plan(problem, "rpnn-rrt-star")
    assert neural.success and neural.region.shape == (64, 64)
    assert neural.guidance == "async"  # the robust planner's own mode: no wait for the network
    assert neural.total_time_s == neural.time_s
    waited = rpnn.plan(problem, "rpnn-rrt-star", settings=PlanSettings(guidance=SYNC))
    assert waited.total_time_s == pytest.approx(waited.inference_time_s + waited.time_s)
    beside = rpnn.plan(problem, "rpnn-rrt-star", settings=PlanSettings(guidance=ASYNC))
    assert beside.guidance == "async"


def test_plan_caches_the_predictor_and_accepts_a_loaded_one(problem, monkeypatch):
    rpnn.plan(problem, "rpnn-rrt-star")  # warm the cache
    calls = []
    real = RegionPredictor.load.__func__
    monkeypatch.setattr(
        RegionPredictor, "load", classmethod(lambda cls, p, **kw: calls.append(p) or real(cls, p))
    )
    sync = PlanSettings(guidance=SYNC)  # a seed's identity is the synchronous mode's
    a = rpnn.plan(problem, "rpnn-rrt-star", seed=3, settings=sync)
    rpnn.plan(problem, "rpnn-rrt-star", checkpoint=default_checkpoint(), seed=3)
    explicit = Guidance(default_checkpoint(), mode="sync")
    b = rpnn.plan(problem, "rpnn-rrt-star", seed=3, settings=PlanSettings(guidance=explicit))
    assert calls == []
    predictor = real(RegionPredictor, default_checkpoint())
    loaded = PlanSettings(guidance=Guidance(predictor=predictor, mode="sync"))
    c = rpnn.plan(problem, "rpnn-rrt-star", seed=3, settings=loaded)
    assert c.load_time_s == predictor.load_time_s
    for other in (b, c):
        np.testing.assert_array_equal(a.path_xy, other.path_xy)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"planner": "rrt-starr"}, "valid"),
        ({"settings": PlanSettings(c_star="exact")}, "c_star"),
        ({"settings": PlanSettings(c_star=-1.0)}, "c_star"),
        ({"epsilon": -0.1}, "epsilon"),
        ({"planner": "region-rrt-star"}, "region"),
        ({"settings": PlanSettings(planner={"bias": 0.5})}, "takes no setting 'bias'"),
        ({"max_samples": 10, "settings": PlanSettings(termination=Termination())}, "not both"),
        ({"checkpoint": "rpnn", "settings": PlanSettings(guidance=Guidance())}, "not both"),
    ],
)
def test_plan_bad_options_raise_config_error(problem, kwargs, message):
    with pytest.raises(ConfigError, match=message):
        rpnn.plan(problem, **kwargs)


def test_predict_region_none_means_the_default_bundle(problem):
    mask = rpnn.predict_region(problem)
    assert mask.shape == (64, 64) and mask.dtype == bool and mask.any()
    np.testing.assert_array_equal(mask, rpnn.predict_region(problem, default_checkpoint()))

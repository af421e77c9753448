"""The one-call API: ``rpnn.plan`` and ``rpnn.predict_region``."""

import subprocess
import sys

import numpy as np
import pytest

import rpnn
from rpnn.errors import ConfigError
from rpnn.inference import RegionPredictor
from rpnn.maps import GridMap, PlanningProblem
from rpnn.oracle import region_mask, shortest_path
from rpnn.planning import RRTStarConfig
from rpnn.weights import default_checkpoint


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
    res = rpnn.plan(problem, "informed-rrt-star", c_star=None, max_samples=321, seed=5,
                    rrt=RRTStarConfig(step=8.0), record_tree=True)  # fmt: skip
    assert res.samples == 321 and np.isnan(res.target_cost) and res.seed == 5
    assert res.tree is not None and len(res.tree) == res.vertices - 1
    assert np.hypot(*np.diff(res.tree, axis=1)[:, 0].T).max() <= 8.0 + 1e-9
    loose = rpnn.plan(problem, c_star=500.0, epsilon=0.0)
    assert loose.target_cost == 500.0 and loose.success


def test_plan_region_planner_and_neural_planner(problem):
    best = shortest_path(problem)
    region = region_mask(problem.map.occupancy, best.path_xy, 2.0)
    res = rpnn.plan(problem, "region-rrt-star", region=region, bias=0.8)
    assert res.success
    given = rpnn.plan(problem, "rpnn-rrt-star-paper", region=region, bias=0.8)
    np.testing.assert_array_equal(given.path_xy, res.path_xy)
    assert given.extras["inference_time_s"] == 0
    neural = rpnn.plan(problem, "rpnn-rrt-star")
    assert neural.success and neural.region.shape == (64, 64)
    assert neural.extras["total_time_s"] == pytest.approx(
        neural.extras["inference_time_s"] + neural.time_s
    )


def test_plan_caches_the_predictor_and_accepts_a_loaded_one(problem, monkeypatch):
    rpnn.plan(problem, "rpnn-rrt-star")  # warm the cache
    calls = []
    real = RegionPredictor.load.__func__
    monkeypatch.setattr(
        RegionPredictor, "load", classmethod(lambda cls, p, **kw: calls.append(p) or real(cls, p))
    )
    a = rpnn.plan(problem, "rpnn-rrt-star", seed=3)
    b = rpnn.plan(problem, "rpnn-rrt-star", checkpoint=default_checkpoint(), seed=3)
    assert calls == []
    predictor = real(RegionPredictor, default_checkpoint())
    c = rpnn.plan(problem, "rpnn-rrt-star", checkpoint=predictor, seed=3)
    assert c.extras["load_time_s"] == predictor.load_time_s
    for other in (b, c):
        np.testing.assert_array_equal(a.path_xy, other.path_xy)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"planner": "rrt-starr"}, "valid"),
        ({"c_star": "exact"}, "c_star"),
        ({"c_star": -1.0}, "c_star"),
        ({"epsilon": -0.1}, "epsilon"),
        ({"planner": "region-rrt-star"}, "region"),
    ],
)
def test_plan_bad_options_raise_config_error(problem, kwargs, message):
    with pytest.raises(ConfigError, match=message):
        rpnn.plan(problem, **kwargs)


def test_predict_region_none_means_the_default_bundle(problem):
    mask = rpnn.predict_region(problem)
    assert mask.shape == (64, 64) and mask.dtype == bool and mask.any()
    np.testing.assert_array_equal(mask, rpnn.predict_region(problem, default_checkpoint()))

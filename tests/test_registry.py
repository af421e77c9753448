"""The planner registry: entries that describe themselves, and one row is all a planner needs.

A dummy planner registered as one row of :data:`rpnn.planners.PLANNERS` must appear in
``rpnn.plan``, ``rpnn bench``, ``rpnn serve``'s planner list and an experiment config with
no other edit (issue #23); and nothing outside the registry may test a planner's name.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

import rpnn
from rpnn.cli import main
from rpnn.errors import ConfigError
from rpnn.evaluation.config import ExperimentConfig
from rpnn.planners import PLANNERS, make_planner, planner_entry
from rpnn.planning import RRTStar, UniformSampler
from rpnn.planning.entry import NEEDS, RRT_PARAMS, Param, PlannerEntry

DUMMY = "dummy-rrt-star"


def _dummy_build(spec, guidance):
    return RRTStar(UniformSampler(), spec.rrt, name=DUMMY)


@pytest.fixture
def dummy(monkeypatch):
    entry = PlannerEntry(DUMMY, "nothing", "uniform", _dummy_build, RRT_PARAMS,
                         summary="a test planner")  # fmt: skip
    monkeypatch.setitem(PLANNERS, DUMMY, entry)
    return entry


def _problem():
    occ = np.zeros((48, 48), dtype=bool)
    occ[6:42, 22:26] = True
    return rpnn.PlanningProblem(rpnn.GridMap(occ), (4.5, 24.5), (44.5, 24.5))


def test_a_registered_row_plans(dummy):
    res = rpnn.plan(_problem(), DUMMY, seed=0)
    assert res.planner == DUMMY and res.success


def test_a_registered_row_benches(dummy, tmp_path):
    out = tmp_path / "bench"
    code = main(["bench", "--maps", "maze:1", "--size", "64", "--planners", f"rrt-star,{DUMMY}",
                 "--out", str(out), "--no-progress"])  # fmt: skip
    assert code == 0
    recs = [json.loads(line) for line in (out / "records.jsonl").read_text().splitlines()]
    assert {r["planner"] for r in recs} == {"rrt-star", DUMMY}


def test_a_registered_row_is_listed_by_the_server(dummy):
    from rpnn.serve import handlers

    listed = {p["name"]: p for p in handlers.planners()}
    assert listed[DUMMY]["needs"] == "nothing" and listed[DUMMY]["summary"] == "a test planner"
    assert [p["name"] for p in listed[DUMMY]["params"]] == ["step", "goal_radius", "rewire_factor"]


def test_a_registered_row_is_accepted_by_an_experiment_config(dummy):
    cfg = ExperimentConfig.from_dict("table4", {"planners": ["rrt-star", DUMMY]})
    assert cfg.planners == ("rrt-star", DUMMY)


def test_an_experiment_config_refuses_an_unknown_planner():
    with pytest.raises(ConfigError, match="table4 config: unknown planner 'no-such'"):
        ExperimentConfig.from_dict("table4", {"planners": ["no-such"]})


def test_every_entry_describes_itself():
    for name, entry in PLANNERS.items():
        assert entry.name == name and entry.needs in NEEDS and entry.sampler
        d = json.loads(json.dumps(entry.describe()))
        assert d["needs"] == entry.needs and len(d["params"]) == len(entry.params)
        assert (entry.model is not None) == entry.needs_model
        assert all(p.low <= p.default <= p.high for p in entry.params)
    assert planner_entry("ompl-bit-star").extra == "ompl"
    assert planner_entry("ompl-region-rrt-star").needs_region
    assert planner_entry("rpnn-rrt-star").model == "rpnn"
    assert planner_entry("rrt-star").extra is None


def test_make_planner_takes_the_entrys_settings():
    assert make_planner("rrt-star", step=7.5, goal_radius=3.0).config.goal_radius == 3.0
    region = np.ones((4, 4), dtype=bool)
    assert make_planner("region-rrt-star", region=region, bias=0.4).sampler.bias == 0.4
    with pytest.raises(ConfigError, match=r"step \(steer length in cells\) must be in \(0, inf\)"):
        make_planner("rrt-star", step=0)
    with pytest.raises(ConfigError, match="takes no setting 'bias'; valid: step"):
        make_planner("rrt-star", bias=0.5)
    with pytest.raises(ConfigError, match="checkpoint is for the neural planners"):
        make_planner("rrt-star", checkpoint="rpnn")
    with pytest.raises(ConfigError, match="needs a region"):
        make_planner("region-rrt-star")
    assert make_planner("rpnn-rrt-star", checkpoint="rpnn", threads=1).guidance.threads == 1


def test_param_ranges():
    p = Param("x", 0.5, 0.0, 1.0, low_open=False)
    assert p.check(0) == 0.0 and p.check("1e-3") == 0.001
    for bad in (1.0, -0.1, "a", None, float("nan")):
        with pytest.raises(ConfigError, match=r"x must be in \[0, 1\)"):
            p.check(bad)


# Names that only the registry's own modules may use: a caller asks an entry instead.
_REGISTRY_ONLY = re.compile(r"\bNEURAL_PLANNERS\b|\bBASE_PLANNERS\b|\bOMPL_PLANNERS\b|"
                            r"\bis_neural\b|\bmodel_of\b|\"region\" in |'region' in ")  # fmt: skip
_REGISTRY = {"planners.py", "planning/registry.py", "planning/ompl/__init__.py",
             "planning/ompl/adapter.py", "guided/planner.py", "guided/__init__.py"}  # fmt: skip


def test_no_caller_outside_the_registry_tests_a_planners_name():
    src = Path(rpnn.__file__).parent
    offenders = []
    for path in sorted(src.rglob("*.py")):
        rel = path.relative_to(src).as_posix()
        if rel in _REGISTRY:
            continue
        for i, line in enumerate(path.read_text().splitlines(), 1):
            code = line.split("#")[0]
            if _REGISTRY_ONLY.search(code) and not code.lstrip().startswith(("``", ":")):
                offenders.append(f"{rel}:{i}: {line.strip()}")
    assert not offenders, "\n".join(offenders)

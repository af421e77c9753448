"""The one evaluation harness: job lists, the shared runner, the configs each experiment owns.

``rpnn bench`` and the experiments that plan (Table 4, Figs. 1 and 7) run their job lists
through :func:`rpnn.evaluation.bench.harness.run_jobs`; Table 4's three parts map onto one
job list whose heads (order, fields, seeds) are those of the loop it replaced.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from rpnn.errors import ConfigError
from rpnn.evaluation.bench import harness
from rpnn.evaluation.bench.harness import JobList, LazyProblems, PlanJob, RunSettings, run_jobs
from rpnn.evaluation.config import EXPERIMENTS, ExperimentConfig, config_class, load_config
from rpnn.evaluation.records import RecordStore
from rpnn.evaluation.runs import run_seed
from rpnn.executors import LocalExecutor
from rpnn.maps import GridMap, PlanningProblem
from rpnn.planning import DEFAULT_BIAS, Termination


@dataclass
class _Scenario:
    number: int
    family: str
    index: int


SCENARIOS = [_Scenario(1, "bugtrap", 4), _Scenario(2, "maze", 9)]
SPLIT = [(4, "bugtrap"), (11, "maze")]  # a split problem may be a scenario's too


def _old_heads(cfg, scenarios, split_idx, planners, sweep):
    """The record heads of the sequential loop Table 4 had before the harness (its
    ``_jobs``, kept here as the reference), in run order."""
    from rpnn.evaluation.experiments.table4 import cfg_bias

    base = {"experiment": "table4", "scale": cfg.scale}
    for sc in scenarios:
        for r in range(cfg.runs):
            seed = run_seed(cfg.seed, "scenarios", sc.number, r)
            for name in planners:
                yield {**base, "part": "scenarios", "scenario": sc.number, "family": sc.family,
                       "sample_index": sc.index, "planner": name,
                       "bias": cfg_bias(cfg, name), "run": r, "seed": seed}  # fmt: skip
    for idx, family in split_idx:
        seed = run_seed(cfg.seed, "split", idx, 0)
        for name in planners:
            yield {**base, "part": "split", "scenario": None, "family": family,
                   "sample_index": idx, "planner": name, "bias": cfg_bias(cfg, name),
                   "run": 0, "seed": seed}  # fmt: skip
    for sc in scenarios if sweep else ():
        for r in range(cfg.sweep_runs):
            seed = run_seed(cfg.seed, "bias", sc.number, r)
            for b in sweep:
                yield {**base, "part": "bias", "scenario": sc.number, "family": sc.family,
                       "sample_index": sc.index, "planner": cfg.sweep_planner, "bias": b,
                       "run": r, "seed": seed}  # fmt: skip


@pytest.mark.parametrize("bias", [None, 0.3])
def test_table4_job_list_yields_the_heads_of_the_old_loop(bias):
    from rpnn.evaluation.experiments.table4 import table4_jobs

    cfg = ExperimentConfig.from_dict("table4", {
        "planners": ["rrt-star", "rpnn-rrt-star-paper", "rpnn-rrt-star"], "runs": 3, "seed": 5,
        "bias": bias, "sweep_biases": [0.5, 1.0], "sweep_runs": 2,
    })  # fmt: skip
    read = []
    jobs = table4_jobs(cfg, SCENARIOS, SPLIT, list(cfg.planners), cfg.sweep_biases,
                       lambda i: read.append(i) or f"problem {i}")  # fmt: skip
    old = list(_old_heads(cfg, SCENARIOS, SPLIT, cfg.planners, cfg.sweep_biases))
    assert [j.head for j in jobs.jobs] == old
    assert [list(j.head) for j in jobs.jobs] == [list(h) for h in old]  # field order too
    # each job points at its own dataset index; problems are read only when asked for
    assert all(jobs.problems.keys[j.problem] == j.head["sample_index"] for j in jobs.jobs)
    assert read == [] and jobs.problems[2] == "problem 11" and read == [11]
    assert [(j.head["planner"], j.head["bias"]) for j in jobs.warmup] == [
        ("rrt-star", None), ("rpnn-rrt-star-paper", bias or DEFAULT_BIAS),
        ("rpnn-rrt-star", bias or DEFAULT_BIAS),
        ("rpnn-rrt-star-paper", 0.5), ("rpnn-rrt-star-paper", 1.0),
    ]  # fmt: skip
    no_warmup = ExperimentConfig.from_dict("table4", {"planners": ["rrt-star"], "warmup": False})
    assert not table4_jobs(no_warmup, SCENARIOS, [], ["rrt-star"], (), str).warmup


def _problem(shift: int = 0) -> PlanningProblem:
    occ = np.zeros((48, 48), dtype=bool)
    occ[6:42, 22 + shift : 26 + shift] = True
    return PlanningProblem(GridMap(occ), (4.5, 24.5), (44.5, 24.5))


def test_a_job_list_runs_resumes_and_takes_per_run_settings(tmp_path):
    jobs = JobList(
        [_problem(), _problem(4)],
        [
            PlanJob(
                {"planner": p, "unit": k, "seed": run_seed(0, "bench", k, 0)},
                k,
                {"step": 10.0} if k else {},
            )  # fmt: skip
            for k in (0, 1)
            for p in ("rrt-star", "region-rrt-star")
        ],
        warmup=[PlanJob({"planner": "rrt-star", "seed": 0}, 0)],
    )
    settings = RunSettings(Termination(max_samples=400), anytime_record=False,
                           extras=("callback_time_s",))  # fmt: skip
    store = RecordStore(tmp_path / "records.jsonl", ("planner", "unit"))
    assert run_jobs(LocalExecutor(), jobs, store, settings, progress=False) == 4
    recs = store.records
    assert [(r["planner"], r["unit"]) for r in recs] == [(j.head["planner"], j.head["unit"])
                                                         for j in jobs.jobs]  # fmt: skip
    assert list(recs[0])[:3] == ["planner", "unit", "seed"] and "callback_time_s" in recs[0]
    assert "time_to" not in recs[0]  # no anytime fields: the plain record
    assert recs[1]["planner"] == "region-rrt-star"  # built with the oracle's region label
    # resume: the same job list again appends nothing; a lost record is run again, same result
    assert run_jobs(LocalExecutor(), jobs, store, settings, progress=False) == 0
    (tmp_path / "records.jsonl").write_text(
        "".join(line for line in (tmp_path / "records.jsonl").read_text().splitlines(True)[:3])
    )
    store2 = RecordStore(tmp_path / "records.jsonl", ("planner", "unit"))
    assert run_jobs(LocalExecutor(), jobs, store2, settings, progress=False) == 1
    untimed = [{k: v for k, v in r.items() if not k.endswith("_time_s")} for r in recs]
    assert [{k: v for k, v in r.items() if not k.endswith("_time_s")}
            for r in store2.records] == untimed  # fmt: skip


def test_bench_and_table4_share_the_runner(monkeypatch, tmp_path):
    """``rpnn bench`` and Table 4's job list both reach the harness's run task."""
    from rpnn.evaluation.bench import BenchConfig, run_bench
    from rpnn.evaluation.experiments.table4 import table4_jobs

    seen = []
    real = harness.run_task

    def spy(problem, oracle, head, settings, job=None):
        seen.append(head["planner"])
        return real(problem, oracle, head, settings, job)

    monkeypatch.setattr(harness, "run_task", spy)
    cfg = BenchConfig(sources=("maze:1",), planners=("rrt-star",), size=(64, 64),
                      max_samples=300)  # fmt: skip
    run_bench(cfg, tmp_path / "bench", progress=False)
    assert seen == ["rrt-star"]
    t4 = ExperimentConfig.from_dict(
        "table4", {"planners": ["informed-rrt-star"], "runs": 1, "max_samples": 300,
                   "warmup": False},
    )  # fmt: skip
    scenario = [_Scenario(1, "test", 0)]
    jobs = table4_jobs(t4, scenario, [], ["informed-rrt-star"], (), lambda i: _problem())
    store = RecordStore(tmp_path / "t4.jsonl", ("part", "scenario", "planner", "run"))
    run_jobs(LocalExecutor(), jobs, store, RunSettings(t4.termination(), anytime_record=False),
             progress=False)  # fmt: skip
    assert seen == ["rrt-star", "informed-rrt-star"]
    assert store.records[0]["part"] == "scenarios" and store.records[0]["bias"] is None


def test_lazy_problems_read_on_demand():
    calls = []
    ps = LazyProblems([3, 1], lambda k: calls.append(k) or k * 10)
    assert len(ps) == 2 and calls == []
    assert (ps[1], ps[0], calls) == (10, 30, [1, 3])


# ------------------------------------------------------------------- the configs

#: The keys each experiment accepted under the old central whitelist (``EXPERIMENT_KEYS``),
#: plus those added since (Tables 1-3's training seeds, issue #25).
_COMMON = {"dataset", "models", "seed", "train_preset", "train_overrides", "runs_dir"}
_PLAN = {"planners", "epsilon", "max_samples", "bias", "warmup"}
_REGION = {"split", "batch", "limit", "threshold"}
_SEEDED = {"seeds", "train_missing", "train_command"}
OLD_KEYS = {
    "table1": _COMMON | _REGION | _SEEDED | {"rows"},
    "table2": _COMMON | _REGION | _SEEDED | {"rows"},
    "table3": _COMMON | _REGION | _SEEDED | {"rows"},
    "table4": _COMMON
    | _PLAN
    | {
        "runs",
        "split_problems_per_family",
        "sweep_planner",
        "sweep_biases",
        "sweep_runs",
    },  # fmt: skip
    "fig1": _COMMON | _PLAN | {"scenario", "run"},
    "fig6": _COMMON | {"threshold"},
    "fig7": _COMMON | _PLAN | {"run"},
    "fig8": {"table4_config", "table4_out", "planners"},
}


@pytest.mark.parametrize("experiment", EXPERIMENTS)
def test_each_experiment_owns_a_config_with_the_old_keys(experiment):
    cls = config_class(experiment)
    assert cls is not ExperimentConfig and issubclass(cls, ExperimentConfig)
    assert cls.keys() - {"experiment", "scale"} == OLD_KEYS[experiment]
    cfg = ExperimentConfig.from_dict(experiment, {})
    assert type(cfg) is cls and cfg.experiment == experiment
    for scale in ("cpu", "paper"):
        assert type(load_config(experiment, scale=scale)) is cls
    foreign = next(k for e, keys in OLD_KEYS.items() for k in sorted(keys)
                   if k not in OLD_KEYS[experiment])  # fmt: skip
    with pytest.raises(ConfigError, match=f"{experiment} config: unknown key '{foreign}'"):
        ExperimentConfig.from_dict(experiment, {foreign: 1})


def test_config_file_overrides_keys_and_names_an_unknown_one(tmp_path):
    path = tmp_path / "fig7.yaml"
    path.write_text("run: 3\nplanners: [rrt-star]\ndataset: {dir: elsewhere}\n")
    cfg = load_config("fig7", path=path)
    assert (cfg.run, cfg.planners, cfg.dataset.dir) == (3, ("rrt-star",), "elsewhere")
    assert cfg.dataset.count == load_config("fig7").dataset.count  # the rest of dataset kept
    path.write_text("runs: 3\n")  # a Table 4 key
    with pytest.raises(ConfigError, match=r"fig7\.yaml: fig7 config: unknown key 'runs'"):
        load_config("fig7", path=path)
    with pytest.raises(ConfigError, match="fig8 config: unknown planner 'nope'"):
        ExperimentConfig.from_dict("fig8", {"planners": ["nope"]})
    with pytest.raises(ConfigError, match="table4 config: unknown planner 'nope'"):
        ExperimentConfig.from_dict("table4", {"sweep_biases": [0.5], "sweep_planner": "nope"})

"""``rpnn reproduce``: configs, records, statistics, the scenario rule, table4 end to end."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from rpnn.cli import main
from rpnn.errors import ConfigError
from rpnn.evaluation.config import ExperimentConfig, load_config
from rpnn.evaluation.records import RecordsError, RecordStore, read_records
from rpnn.evaluation.scenarios import detour_ratio, median_index
from rpnn.evaluation.stats import quartiles, reduction, summarise_runs

# ------------------------------------------------------------------------- configs


@pytest.mark.parametrize("scale", ["cpu", "paper"])
@pytest.mark.parametrize(
    "experiment", ["table1", "table2", "table3", "table4", "fig1", "fig6", "fig7", "fig8"]
)
def test_shipped_configs_load(experiment, scale):
    cfg = load_config(experiment, scale=scale)
    assert cfg.experiment == experiment and cfg.scale == scale


def test_cpu_table4_config_is_the_papers_protocol():
    cfg = load_config("table4", scale="cpu")
    assert (cfg.runs, cfg.epsilon, cfg.max_samples) == (50, 0.03, 5000)
    assert cfg.planners[:4] == (
        "rrt-star", "need-rrt-star", "mpt-rrt-star", "rpnn-rrt-star-paper",
    )  # fmt: skip
    assert "rpnn-rrt-star" in cfg.planners and cfg.sweep_planner == "rpnn-rrt-star-paper"
    assert cfg.split_problems_per_family == 30
    assert cfg.sweep_biases == (0.5, 0.7, 0.8, 0.9, 0.95, 1.0) and cfg.sweep_runs == 20
    assert (cfg.dataset.dir, cfg.dataset.count, cfg.dataset.size, cfg.dataset.seed) == (
        "data/cemp", 16000, 256, 0,
    )  # fmt: skip
    assert cfg.models["rpnn"].checkpoint == "bundled"


@pytest.mark.parametrize(
    "data, word",
    [
        ({"runz": 3}, "'runz'"),
        ({"dataset": {"dri": "x"}}, "'dri'"),
        ({"models": {"rpnn": {"chekpoint": "x"}}}, "'chekpoint'"),
        ({"models": {"resnet": "bundled"}}, "'resnet'"),
        ({"scenario": 1}, "'scenario'"),  # a fig1 key is not a table4 key
        ({"runs": 0}, "runs"),
        ({"sweep_biases": [1.5]}, "bias"),
    ],
)
def test_config_errors_name_the_problem(data, word):
    with pytest.raises(ConfigError, match=word):
        ExperimentConfig.from_dict("table4", data)


def test_config_file_errors(tmp_path):
    with pytest.raises(ConfigError, match="valid scales"):
        load_config("table4", scale="nope")
    bad = tmp_path / "bad.yaml"
    bad.write_text("runs: [\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config("table4", path=bad)
    bad.write_text("plannerz: []\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml.*'plannerz'"):
        load_config("table4", path=bad)


def test_cli_turns_config_errors_into_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("plannerz: []\n")
    assert main(["reproduce", "table4", "--config", str(bad), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "'plannerz'" in err[0]


# ------------------------------------------------------------------------- records


def test_torn_last_line_is_ignored_and_truncated(tmp_path):
    p = tmp_path / "records.jsonl"
    s = RecordStore(p, ["k"])
    s.append({"k": 1, "v": 1.5})
    s.append({"k": 2, "v": float("inf")})
    good = p.read_bytes()
    with p.open("ab") as f:
        f.write(b'{"k": 3, "v"')
    assert [r["k"] for r in read_records(p)] == [1, 2]
    s2 = RecordStore(p, ["k"])
    assert p.read_bytes() == good
    assert s2.done({"k": 2}) and not s2.done({"k": 3})
    assert s2.records[1]["v"] is None  # non-finite -> null
    s2.append({"k": 3})
    assert [r["k"] for r in read_records(p)] == [1, 2, 3]


def test_torn_last_line_with_newline_and_damage_before_it(tmp_path):
    p = tmp_path / "records.jsonl"
    p.write_text('{"k": 1}\n{"k": 2, "v\n')
    assert [r["k"] for r in RecordStore(p, ["k"]).records] == [1]
    assert p.read_text() == '{"k": 1}\n'
    p.write_text('{"k": 1}\n{"k": oops}\n{"k": 3}\n')
    with pytest.raises(RecordsError, match="line 2"):
        RecordStore(p, ["k"])


# ------------------------------------------------------------------------- statistics


def test_quartiles_known_answers():
    assert quartiles([4, 1, 3, 2]) == {"mean": 2.5, "median": 2.5, "q1": 1.75, "q3": 3.25, "n": 4}
    assert quartiles([5.0]) == {"mean": 5.0, "median": 5.0, "q1": 5.0, "q3": 5.0, "n": 1}
    empty = quartiles([None, float("inf")])
    assert empty["median"] is None and empty["mean"] is None and empty["n"] == 0
    assert quartiles(range(1, 10)) == {"mean": 5.0, "median": 5.0, "q1": 3.0, "q3": 7.0, "n": 9}
    assert quartiles([1, 1, 1, 13])["mean"] == 4.0  # a slow run moves the mean, not the median


def test_summarise_runs_known_answers():
    recs = [
        {"success": True, "cost": 10.0, "cost_ratio": 1.0, "vertices": 10, "total_time_s": 1.0},
        {"success": False, "cost": None, "cost_ratio": None, "vertices": 30, "total_time_s": 3.0},
        {"success": True, "cost": 11.0, "cost_ratio": 1.1, "vertices": 20, "total_time_s": 2.0},
        {"success": False, "cost": 12.0, "cost_ratio": 1.2, "vertices": 40, "total_time_s": 4.0},
    ]
    s = summarise_runs(recs)
    assert s["n"] == 4 and s["success_rate"] == 0.5 and s["solved_rate"] == 0.75
    assert s["vertices"] == {"mean": 25.0, "median": 25.0, "q1": 17.5, "q3": 32.5, "n": 4}
    assert s["total_time_s"]["median"] == 2.5
    assert s["cost_ratio"]["n"] == 3 and s["cost_ratio"]["median"] == pytest.approx(1.1)
    assert reduction(0.1, 1.0) == pytest.approx(0.9) and reduction(1.0, None) is None


# ------------------------------------------------------------------------- scenarios


def test_scenario_rule_lower_median_lowest_index():
    assert median_index([5, 3, 9, 7], [2.0, 1.0, 3.0, 2.0]) == 5
    assert median_index([4, 2, 8], [3.0, 1.0, 2.0]) == 8  # odd count: the median
    assert median_index([1, 2, 3, 4], [1.0, 2.0, 3.0, 4.0]) == 2  # even: lower median
    assert median_index([9, 3, 6], [1.5, 1.5, 1.5]) == 3  # all tied: lowest index
    assert detour_ratio(5.0, (0, 0), (3, 4)) == 1.0
    with pytest.raises(ValueError):
        median_index([], [])


# ------------------------------------------------------------------------- end to end


def _recompute(records):
    from rpnn.evaluation.experiments import table4

    return table4.summarise(records)


@pytest.mark.slow
def test_reproduce_table4_tiny_end_to_end_and_resume(scenario_data, dataset_section, tmp_path):
    out = tmp_path / "out"
    cfg = {
        "dataset": dataset_section(scenario_data),
        "models": {"rpnn": "bundled"},
        "runs": 2,
        "max_samples": 800,
        "planners": ["rrt-star", "rpnn-rrt-star-paper", "rpnn-rrt-star"],
        "split_problems_per_family": 1,
        "sweep_biases": [0.5, 1.0],
        "sweep_runs": 1,
    }  # fmt: skip
    path = tmp_path / "t4.yaml"
    path.write_text(yaml.safe_dump(cfg))
    argv = ["reproduce", "table4", "--config", str(path), "--out", str(out), "--no-progress"]
    assert main(argv) == 0
    for name in ("records.jsonl", "summary.json", "report.md", "fig8.png", "resources.json"):
        assert (out / name).is_file(), name
    records = read_records(out / "records.jsonl")
    # 7 scenarios x 2 runs x 3 planners + 7 split problems x 3 + 7 x 1 run x 2 biases
    assert len(records) == 42 + 21 + 14
    sc = [r for r in records if r["part"] == "scenarios"]
    assert {r["scenario"] for r in sc} == set(range(1, 8))
    assert all(r["inference_time_s"] > 0 for r in sc if r["planner"].startswith("rpnn"))
    assert all(r["inference_time_s"] == 0 for r in sc if r["planner"] == "rrt-star")
    seeds = {(r["scenario"], r["run"]): set() for r in sc}
    for r in sc:
        seeds[(r["scenario"], r["run"])].add(r["seed"])
    assert all(len(s) == 1 for s in seeds.values())  # one seed per run, every planner
    summary = json.loads((out / "summary.json").read_text())
    again = json.loads(json.dumps(_recompute(records)))
    assert {k: v for k, v in summary.items() if k != "experiment"} == again
    g = next(g for g in summary["scenarios"] if g["scenario"] == 1 and g["planner"] == "rrt-star")
    mine = [r for r in sc if r["scenario"] == 1 and r["planner"] == "rrt-star"]
    assert g["n"] == 2
    assert g["vertices"]["median"] == float(np.median([r["vertices"] for r in mine]))
    report = (out / "report.md").read_text()
    assert "Scenario 7" in report and "(1017)" in report and "rpnn reproduce table4" in report

    # Resume: tear the last record and drop a few, rerun -> same keys, no duplicates.
    text = (out / "records.jsonl").read_text().splitlines(keepends=True)
    torn = "".join(text[:-3]) + text[-3][: len(text[-3]) // 2]
    (out / "records.jsonl").write_text(torn)
    assert main(argv) == 0
    records2 = read_records(out / "records.jsonl")
    keys = [
        (r["part"], r["scenario"], r["sample_index"], r["planner"], r["bias"], r["run"])
        for r in records2
    ]
    assert len(keys) == len(set(keys)) == len(records)
    assert records2[: len(text) - 3] == records[: len(text) - 3]

    # --report-only rebuilds summary and report from the records alone.
    (out / "summary.json").unlink()
    (out / "fig8.png").unlink()
    assert main([*argv, "--report-only"]) == 0
    summary3 = json.loads((out / "summary.json").read_text())
    assert {k: v for k, v in summary3.items() if k != "experiment"} == json.loads(
        json.dumps(_recompute(records2))
    )
    assert (out / "fig8.png").is_file()

    # A dataset made with other parameters than the config's is refused.
    cfg["dataset"]["seed"] = 4
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError, match="seed"):
        from rpnn.evaluation.resources import ensure_dataset

        ensure_dataset(load_config("table4", path=path).dataset)


# ------------------------------------------------------------ every experiment, tiny

EXPERIMENTS = ("table1", "table2", "table3", "table4", "fig1", "fig6", "fig7", "fig8")
#: The figure each experiment draws.
FIGURES = {"table4": "fig8.png", "fig1": "fig1.png", "fig6": "fig6.png", "fig7": "fig7.png",
           "fig8": "fig8.png"}  # fmt: skip


def _tiny_config(experiment, tmp, tiny, scenarios, run) -> tuple[dict, int]:
    """A config that runs ``experiment`` in seconds, and how many records it makes.

    ``tiny`` and ``scenarios`` are ``dataset:`` sections (the training tests' dataset,
    whose test split has 2 maps; the one whose test split holds every family); ``run`` is
    the shared tiny trained RPNN.
    """
    plan = {"dataset": scenarios, "models": {"rpnn": run}, "max_samples": 300,
            "warmup": False, "planners": ["rrt-star", "rpnn-rrt-star"]}  # fmt: skip
    if experiment == "table1":  # trains its row with the shipped cpu preset, made tiny
        overrides = {"epochs": 1, "resolution": 32, "batch_size": 8, "device": "cpu"}
        # one seed, trained here (train_missing: true) into <run>-s0
        return {"dataset": tiny, "runs_dir": str(tmp / "runs"), "train_preset": "cpu",
                "train_overrides": overrides, "batch": 4, "seeds": [0], "train_missing": True,
                "rows": [{"name": "conv-down", "variant": "conv-down",
                          "loss": "bce+dice"}]}, 2  # fmt: skip
    if experiment == "table2":  # a given checkpoint: one training, no seeds
        return {"dataset": tiny, "seeds": None,
                "rows": [{"name": "shared", "checkpoint": run}]}, 2  # fmt: skip
    if experiment == "table3":  # a missing checkpoint is skipped and named in the report;
        # the tiny run was trained with the hybrid loss, not the row's declared one
        return {"dataset": tiny, "rows": [], "seeds": None,
                "models": {"rpnn": {"checkpoint": run, "loss": "wbce+dice"},
                           "mpt": str(tmp / "nope")}}, 2  # fmt: skip
    if experiment == "table4":  # 7 scenarios x 2 planners + 7 split problems x 2 + sweep 7
        return {**plan, "runs": 1, "split_problems_per_family": 1, "sweep_biases": [1.0],
                "sweep_runs": 1}, 14 + 14 + 7  # fmt: skip
    if experiment == "fig1":
        return {**plan, "scenario": 2}, 2
    if experiment == "fig6":  # truth and RPNN per scenario
        return {"dataset": scenarios, "models": {"rpnn": run}}, 14
    if experiment == "fig7":
        return plan, 14
    table4 = tmp / "t4.yaml"  # fig8 runs Table 4 first when its records are absent
    table4.write_text(
        yaml.safe_dump(
            {
                **plan,
                "planners": ["rrt-star"],
                "runs": 1,
                "split_problems_per_family": 0,
                "sweep_biases": [],
            }
        )
    )
    return {"table4_config": str(table4), "table4_out": str(tmp / "t4"),
            "planners": ["rrt-star"]}, 7  # fmt: skip


def _outputs(out, figure) -> dict[str, bytes]:
    names = ["summary.json", "report.md", *([figure] if figure else [])]
    return {n: (out / n).read_bytes() for n in names}


@pytest.mark.slow
@pytest.mark.parametrize("experiment", EXPERIMENTS)
def test_every_experiment_runs_tiny(experiment, tiny_data, scenario_data, tiny_run,
                                    dataset_section, tmp_path, monkeypatch):  # fmt: skip
    from rpnn.evaluation.experiments import module

    monkeypatch.chdir(tmp_path)  # nothing lands in the checkout (runs/, reports/)
    cfg, count = _tiny_config(experiment, tmp_path, dataset_section(tiny_data),
                              dataset_section(scenario_data), str(tiny_run[0]))  # fmt: skip
    path = tmp_path / f"{experiment}.yaml"
    path.write_text(yaml.safe_dump(cfg))
    out = tmp_path / "out"
    argv = ["reproduce", experiment, "--config", str(path), "--out", str(out), "--no-progress"]
    assert main(argv) == 0

    source = tmp_path / "t4" if experiment == "fig8" else out
    records = read_records(source / "records.jsonl")
    assert len(records) == count
    summary = json.loads((out / "summary.json").read_text())
    assert summary.pop("experiment") == experiment
    assert summary == json.loads(json.dumps(module(experiment).summarise(records)))
    report = (out / "report.md").read_text()
    assert report.startswith("# ") and "## How this was made" in report
    assert f"rpnn reproduce {experiment} --scale cpu --config {path}" in report
    figure = FIGURES.get(experiment)
    if figure:
        assert (out / figure).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"({figure})" in report
    for r in records:  # the figure experiments store each panel's arrays beside its record
        if "arrays" in r:
            with np.load(out / r["arrays"]) as z:
                assert z["occupancy"].shape == (64, 64)
    if experiment == "table1":  # its row was trained, with the experiment's run name
        assert (tmp_path / "runs" / "table1-conv-down-s0" / "best.safetensors").is_file()
        assert {r["method"] for r in records} == {"conv-down-s0"}
        assert {(r["row"], r["seed"]) for r in records} == {("conv-down", 0)}
    if experiment == "table3":
        assert "mpt" in report.split("**Not run**")[1]
        assert "RPNN (trained with hybrid, its row says wbce+dice)" in report

    # --report-only redraws the same summary, report and figure from the stored files.
    before = _outputs(out, figure)
    for name in before:
        (out / name).unlink()
    assert main([*argv, "--report-only"]) == 0
    assert _outputs(out, figure) == before


@pytest.mark.parametrize("scale", ["cpu", "paper"])
def test_table1_row5_and_table2_row1_are_one_training(scale):
    from rpnn.evaluation.resources import train_config

    t1, t2 = load_config("table1", scale=scale), load_config("table2", scale=scale)
    row5 = next(r for r in t1.rows if r.name == "se-res-conv")
    row1 = next(r for r in t2.rows if r.name == "bce+dice")
    assert row5.run_name("table1") == row1.run_name("table2") == "rpnn-bce+dice"
    assert t1.runs_root == t2.runs_root
    assert (row5.variant, row5.loss) == (row1.variant, row1.loss) == ("default", "bce+dice")
    same = train_config(t1, "rpnn", variant=row5.variant, loss=row5.loss)
    assert not same.differences(train_config(t2, "rpnn", variant=row1.variant, loss=row1.loss))
    others = [r.run_name(c.experiment) for c in (t1, t2) for r in c.rows]
    assert len(others) == len(set(others)) + 1  # only that one run is shared


@pytest.mark.parametrize("scale", ["cpu", "paper"])
def test_table3_trains_the_unet_baseline_as_table1_row1(scale):
    cfg = load_config("table3", scale=scale)
    t1, t2 = load_config("table1", scale=scale), load_config("table2", scale=scale)
    assert t1.rows[0].loss == "bce+dice"
    if scale == "paper":
        assert cfg.models["unet"].loss == "bce+dice"
        return
    # cpu: the seeded rows read the runs of Table 1 row 1 and Table 2's last row
    rows = {r.name: r for r in cfg.rows}
    assert rows["unet"].run_name("table3") == t1.rows[0].run_name("table1") == "t1-unet"
    assert (rows["unet"].model, rows["unet"].variant, rows["unet"].loss) == (
        "rpnn", "unet", "bce+dice",
    )  # fmt: skip
    last = t2.rows[-1]
    assert rows["rpnn"].run_name("table3") == last.run_name("table2") == "t2-wbce+dice+purity"
    assert (rows["need"].model, rows["mpt"].model) == ("need", "mpt")
    assert list(cfg.models) == ["rpnn"] and cfg.models["rpnn"].checkpoint == "bundled"


def test_cpu_tables_read_the_training_queue_and_never_train():
    """The seeded cpu configs name the queue's runs (reports/training/ablation/queue.yaml)
    with its recipe, and only read them."""
    from pathlib import Path

    from rpnn.evaluation.resources import train_config

    queue = yaml.safe_load(
        (Path(__file__).parents[1] / "reports/training/ablation/queue.yaml").read_text()
    )
    rows = {r["name"]: r for r in queue["rows"]}
    for experiment in ("table1", "table2", "table3"):
        cfg = load_config(experiment, scale="cpu")
        assert cfg.seeds == tuple(queue["seeds"]) and cfg.train_missing is False
        assert str(cfg.runs_root) == queue["out"] and cfg.train_preset == queue["preset"]
        assert "ablation_queue.py run" in cfg.train_command
        for r in cfg.rows:
            q = rows[r.run_name(experiment)]
            assert (r.model, r.variant, r.loss) == (q["model"], q["variant"], q["loss"])
            assert train_config(cfg, r.model, variant=r.variant, loss=r.loss, seed=2).seed == 2


@pytest.mark.parametrize(
    "data, word",
    [
        ({"seeds": []}, "seeds"),
        ({"seeds": [0, 0]}, "seeds"),
        ({"seeds": [-1]}, "seeds"),
        ({"seeds": [0], "rows": [{"name": "a", "checkpoint": "x.safetensors"}]}, "one seed"),
        ({"train_missing": "no"}, "train_missing"),
        ({"rows": [{"name": "a"}, {"name": "a"}]}, "distinct"),
    ],
)
def test_seeded_config_errors(data, word):
    with pytest.raises(ConfigError, match=word):
        ExperimentConfig.from_dict("table1", data)


@pytest.mark.slow
def test_tables_1_and_2_share_a_named_run(tiny_data, dataset_section, tmp_path, monkeypatch):
    from rpnn.fileio import sha256_file

    monkeypatch.chdir(tmp_path)
    overrides = {"epochs": 1, "resolution": 32, "batch_size": 8, "device": "cpu"}
    row = {"variant": "default", "loss": "bce+dice", "run": "shared"}
    common = {"dataset": dataset_section(tiny_data), "runs_dir": str(tmp_path / "runs"),
              "train_preset": "cpu", "train_overrides": overrides, "batch": 4,
              "seeds": None, "train_missing": True}  # fmt: skip
    shas = {}
    for experiment, name in (("table1", "se-res-conv"), ("table2", "bce+dice")):
        path = tmp_path / f"{experiment}.yaml"
        path.write_text(yaml.safe_dump({**common, "rows": [{"name": name, **row}]}))
        out = tmp_path / experiment
        argv = ["reproduce", experiment, "--config", str(path), "--out", str(out), "--no-progress"]
        assert main(argv) == 0
        if experiment == "table1":
            ckpt = tmp_path / "runs" / "shared" / "best.safetensors"
            before = (ckpt.stat().st_mtime_ns, sha256_file(ckpt))
        shas[experiment] = json.loads((out / "resources.json").read_text())["checkpoints"]
        assert "`rpnn-bce+dice`" in (out / "report.md").read_text()  # how we read it
    assert (ckpt.stat().st_mtime_ns, sha256_file(ckpt)) == before  # Table 2 trained nothing
    assert shas["table1"]["se-res-conv"]["sha256"] == shas["table2"]["bce+dice"]["sha256"]
    assert sorted(p.name for p in (tmp_path / "runs").iterdir()) == ["shared"]


def _queue_run(src, out, seed, *, epoch=None):
    """A copy of the run ``src`` as the training queue leaves it in ``out``: trained with
    ``seed`` (its ``config.json`` says so) and, with ``epoch``, stopped after that epoch."""
    import shutil

    shutil.copytree(src, out)
    rec = json.loads((out / "config.json").read_text())
    rec["train"]["seed"] = seed
    if epoch is not None:
        rec["epoch"] = epoch
        (out / "best.safetensors").unlink()
    (out / "config.json").write_text(json.dumps(rec))


@pytest.mark.slow
def test_seeded_table_reads_finished_runs_and_lists_the_missing(
    tiny_data, tiny_run, dataset_section, tmp_path, monkeypatch
):
    """Seeds x rows read from a queue's run folder, never trained: an unfinished or absent
    seed is listed as missing with the queue's command; rerun once it finished, it joins."""
    from conftest import TINY_TRAIN

    monkeypatch.chdir(tmp_path)
    runs = tmp_path / "queue"
    runs.mkdir()
    _queue_run(tiny_run[0], runs / "q-unet-s0", 0)
    _queue_run(tiny_run[0], runs / "q-unet-s1", 1)
    _queue_run(tiny_run[0], runs / "q-conv-s0", 0)
    _queue_run(tiny_run[0], runs / "q-conv-s1", 1, epoch=1)  # still training
    preset = tmp_path / "preset.yaml"
    preset.write_text(yaml.safe_dump(TINY_TRAIN.to_dict()))
    row = {"variant": "default", "loss": TINY_TRAIN.loss}
    cfg = {"dataset": dataset_section(tiny_data), "runs_dir": str(runs), "batch": 4,
           "train_preset": str(preset), "seeds": [0, 1, 2], "train_missing": False,
           "train_command": "python queue.py run",
           "rows": [{"name": "unet", "run": "q-unet", **row},
                    {"name": "conv-down", "run": "q-conv", **row}]}  # fmt: skip
    path = tmp_path / "t1.yaml"
    path.write_text(yaml.safe_dump(cfg))
    out = tmp_path / "out"
    argv = ["reproduce", "table1", "--config", str(path), "--out", str(out), "--no-progress"]
    before = sorted(str(p.relative_to(runs)) for p in runs.rglob("*"))
    assert main(argv) == 0
    assert sorted(str(p.relative_to(runs)) for p in runs.rglob("*")) == before  # read only

    records = read_records(out / "records.jsonl")
    assert sorted({(r["method"], r["row"], r["seed"]) for r in records}) == [
        ("conv-down-s0", "conv-down", 0), ("unet-s0", "unet", 0), ("unet-s1", "unet", 1),
    ]  # fmt: skip
    assert len(records) == 3 * 2  # two test maps per run
    summary = json.loads((out / "summary.json").read_text())
    rows = {r["row"]: r for r in summary["rows"]}
    assert (rows["unet"]["n"], rows["unet"]["seeds"], rows["conv-down"]["n"]) == (2, [0, 1], 1)
    assert rows["unet"]["std"] == 0.0 and rows["conv-down"]["std"] is None  # one checkpoint
    steps = {(s["before"], s["after"]): s for s in summary["steps"]}
    assert steps[("unet", "conv-down")]["verdict"] == "unresolved"  # equal scores, s_p 0
    assert steps[("conv-down", "conv-down-se5")]["verdict"] == "not run"
    resources = json.loads((out / "resources.json").read_text())
    missing = resources["skipped"]
    assert sorted(missing) == ["conv-down-s1", "conv-down-s2", "unet-s2"]
    assert "still training (1/3 epochs)" in missing["conv-down-s1"]
    assert "not trained yet" in missing["unet-s2"]
    report = (out / "report.md").read_text()
    assert "**Missing**" in report and "`python queue.py run`" in report
    assert "| 2.00 ± 0.00" not in report  # Dice in %, not a fraction
    assert "(seed-dice.png)" in report and (out / "seed-dice.png").is_file()
    assert "read when finished, never trained here" in report

    # The queue finishes conv-down's seed 1: rerunning scores it alone and drops it from
    # the missing list; the records already there stay as they were.
    import shutil

    shutil.rmtree(runs / "q-conv-s1")
    _queue_run(tiny_run[0], runs / "q-conv-s1", 1)
    assert main(argv) == 0
    records2 = read_records(out / "records.jsonl")
    assert records2[: len(records)] == records and len(records2) == len(records) + 2
    assert sorted(json.loads((out / "resources.json").read_text())["skipped"]) == [
        "conv-down-s2", "unet-s2",
    ]  # fmt: skip
    summary2 = json.loads((out / "summary.json").read_text())
    assert {r["row"]: r["n"] for r in summary2["rows"]} == {"unet": 2, "conv-down": 2}


@pytest.mark.parametrize(
    "name",
    ["config", "records", "stats", "scenarios", "runs", "report"],
)
def test_docstring_examples(name):
    import doctest
    import importlib

    mod = importlib.import_module(f"rpnn.evaluation.{name}")
    result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0


def _group(planner, mean, median=None, scenario=None):
    med = mean if median is None else median
    t = {"mean": mean, "median": med, "q1": med, "q3": med, "n": 1}
    g = {"planner": planner, "total_time_s": t, "plan_time_s": t, "success_rate": 1.0}
    if scenario is not None:
        g.update(scenario=scenario)
    return g


def test_beyond_the_paper_compares_pooled_means_with_ompl():
    from rpnn.evaluation.experiments._table4_summary import _beyond

    s = {
        "scenarios": [
            _group("rpnn-rrt-star", 0.02, scenario=1), _group("ompl-bit-star", 0.5, scenario=1),
            _group("rpnn-rrt-star", 0.30, scenario=2), _group("ompl-bit-star", 0.1, scenario=2),
        ],
        # ours has the lower mean but the higher median: the mean decides, as in Table 4
        "overall": [_group("rpnn-rrt-star", 0.05, 0.3), _group("ompl-bit-star", 0.2, 0.1)],
    }  # fmt: skip
    out = _beyond(s)
    assert list(out) == ["rpnn-rrt-star vs ompl-bit-star"]
    v = out["rpnn-rrt-star vs ompl-bit-star"]
    assert (v["scenarios_faster"], v["scenarios"], v["holds"]) == (1, 2, True)
    assert (v["ours_s"], v["rival_s"]) == (0.05, 0.2)
    assert (v["ours_median_s"], v["rival_median_s"]) == (0.3, 0.1)


def test_table4_cuts_and_targets_use_the_mean_and_keep_the_median():
    from rpnn.evaluation.experiments._table4_summary import _reductions, _targets

    s = {
        "scenarios": [
            _group("rpnn-rrt-star-paper", 0.1, 0.5, scenario=1),
            _group("rrt-star", 1.0, 0.5, scenario=1),
        ],
        "overall": [_group("rpnn-rrt-star-paper", 0.1, 0.5), _group("rrt-star", 1.0, 0.5)],
    }
    s["reductions"] = _reductions(s)
    median = _reductions(s, stat="median")
    assert s["reductions"]["rrt-star"]["overall"] == pytest.approx(0.9)
    assert s["reductions"]["rrt-star"]["per_scenario"]["1"] == pytest.approx(0.9)
    assert median["rrt-star"]["overall"] == pytest.approx(0.0)
    target = _targets(s)["cut_vs_rrt_star"]
    assert target["holds"] and target["statistic"] == "mean"

"""rpnn bench: Moving AI maps to records, summary, report, figures, OMPL logs (read by
OMPL's own parser) and the Planner Arena database; resume; anytime; Dask gives the local
records; bad input is one line, exit 2, nothing written."""

from __future__ import annotations

import contextlib
import io
import json
import sqlite3
from pathlib import Path

import numpy as np
import pytest

from rpnn.cli import main
from rpnn.evaluation.bench import BenchConfig, resolve_sources, run_bench
from rpnn.evaluation.bench.sources import NOT_FREE
from rpnn.executors import ExecutorSpec
from rpnn.maps.families import generate_map, sample_problem
from rpnn.maps.io import MovingAIScenario, save_map_png, save_movingai_map, save_movingai_scen
from rpnn.oracle import shortest_path

SIDE = 48
#: Fields that depend on the clock; the rest of a record depends only on its seed.
TIMED = {"plan_time_s", "inference_time_s", "total_time_s", "first_solution_time_s", "time_to",
         "target_time_s", "region_arrival_s"}  # fmt: skip


def _scenarios(family: str, seed: int, n: int):
    rng = np.random.default_rng(seed)
    grid = generate_map(family, (SIDE, SIDE), rng)
    problems = [sample_problem(grid, rng) for _ in range(n)]
    return grid, [
        MovingAIScenario(k, f"{family}.map", SIDE, SIDE, p.start_xy, p.goal_xy, 0.0)
        for k, p in enumerate(problems)
    ]


@pytest.fixture(scope="module")
def movingai(tmp_path_factory) -> Path:
    """Two Moving AI maps with 3 scenarios each, plus one whose start is an obstacle."""
    folder = tmp_path_factory.mktemp("movingai")
    for seed, family in enumerate(("maze", "rooms")):
        grid, scen = _scenarios(family, seed, 3)
        r, c = np.argwhere(grid.occupancy)[0]
        scen.append(
            MovingAIScenario(
                9, f"{family}.map", SIDE, SIDE, (c + 0.5, r + 0.5), scen[0].goal_xy, 0.0
            )
        )
        save_movingai_map(grid, folder / f"{family}.map")
        save_movingai_scen(scen, folder / f"{family}.map.scen")
    return folder


def _records(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "records.jsonl").read_text().splitlines()]


def _untimed(records: list[dict]) -> dict:
    out = {}
    for r in records:
        rest = {k: v for k, v in r.items() if k not in TIMED}
        rest["trace"] = {k: v for k, v in r["trace"].items() if k != "time_s"}
        out[(r["problem"], r["planner"], r["run"])] = rest
    return out


def _db_dump(path) -> dict:
    con = sqlite3.connect(path)
    out = {}
    for name, kind in con.execute(
        "SELECT name, type FROM sqlite_master WHERE name NOT LIKE 'sqlite_%' ORDER BY name"
    ):
        rows = con.execute(f"SELECT * FROM {name}").fetchall()
        out[name] = (kind, con.execute(f"PRAGMA table_info({name})").fetchall(), rows)
    con.close()
    return out


def _bench(*args) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        code = main(["bench", *args, "--no-progress"])
    return code, err.getvalue()


PLANNERS = "rrt-star,region-rrt-star,ompl-rrt-star,rpnn-rrt-star"


@pytest.fixture(scope="module")
def bench_out(movingai, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("bench") / "out"
    code, err = _bench(
        "--maps",
        str(movingai),
        "--planners",
        PLANNERS,
        "--seeds",
        "2",
        "--out",
        str(out),
        "--ompl-log",
        str(out / "ompl"),
        "--arena-db",
        str(out / "arena.db"),
    )
    assert code == 0, err
    return out


def test_every_planner_runs_every_problem_with_the_same_seeds(bench_out, movingai):
    recs = _records(bench_out)
    assert len(recs) == 6 * 4 * 2  # 6 valid problems, 4 planners, 2 seeds
    assert len({(r["problem"], r["planner"], r["run"]) for r in recs}) == len(recs)
    seeds = {}
    for r in recs:
        seeds.setdefault((r["problem"], r["run"]), set()).add(r["seed"])
    assert all(len(s) == 1 for s in seeds.values())  # one seed per run, for every planner
    assert len({s.pop() for s in seeds.values()}) == len(seeds)
    state = json.loads((bench_out / "bench.json").read_text())
    assert [s["reason"] for s in state["skipped"]] == [NOT_FREE, NOT_FREE]
    first = state["problems"][0]
    from rpnn.maps.io import load_problem

    problem = load_problem(
        movingai / "maze.map", scen_path=movingai / "maze.map.scen", scen_index=0
    )
    assert first["id"] == "maze.map#0" and first["c_star"] == shortest_path(problem).cost
    for r in recs:
        assert r["c_star"] == next(
            p["c_star"] for p in state["problems"] if p["id"] == r["problem"]
        )
        assert r["success"] == (r["cost"] is not None and r["cost"] <= 1.03 * r["c_star"])
        assert (r["inference_time_s"] > 0) == (r["planner"] == "rpnn-rrt-star")


def test_summary_report_and_figures(bench_out):
    summary = json.loads((bench_out / "summary.json").read_text())
    assert summary["problems"] == 6 and summary["runs"] == 48
    assert summary["skipped"] == {NOT_FREE: 2}
    assert summary["groups"] == ["maze", "rooms"]
    assert summary["by_planner"]["region-rrt-star"]["n"] == 12
    assert summary["by_group"]["rooms"]["rrt-star"]["n"] == 6
    report = (bench_out / "report.md").read_text()
    for p in PLANNERS.split(","):
        assert f"`{p}`" in report
    for name in ("boxplots", "success", "anytime"):
        png = bench_out / "figures" / f"{name}.png"
        assert f"](figures/{name}.png)" in report and png.read_bytes()[:4] == b"\x89PNG"


def test_report_only_redraws_the_same_files(bench_out, tmp_path):
    names = [
        "summary.json",
        "report.md",
        *(f"ompl/{p.name}" for p in (bench_out / "ompl").iterdir()),
    ]
    before = {n: (bench_out / n).read_bytes() for n in names}
    (tmp_path / "before.db").write_bytes((bench_out / "arena.db").read_bytes())
    code, err = _bench(
        "--report-only",
        "--out",
        str(bench_out),
        "--ompl-log",
        str(bench_out / "ompl"),
        "--arena-db",
        str(bench_out / "arena.db"),
    )
    assert code == 0, err
    assert {n: (bench_out / n).read_bytes() for n in names} == before
    assert _db_dump(bench_out / "arena.db") == _db_dump(tmp_path / "before.db")


def test_ompl_logs_parse_with_ompls_parser_into_our_arena_db(bench_out, tmp_path):
    from ompl.tools import computeViews, readBenchmarkLog

    logs = sorted(str(p) for p in (bench_out / "ompl").glob("*.log"))
    assert len(logs) == 6
    ref = tmp_path / "ompl.db"
    with contextlib.redirect_stdout(io.StringIO()):
        readBenchmarkLog(str(ref), logs, False)
        computeViews(str(ref), False)
    theirs, ours = _db_dump(ref), _db_dump(bench_out / "arena.db")
    assert set(ours) == {
        "experiments",
        "plannerConfigs",
        "enums",
        "runs",
        "progress",
        "bestPlannerConfigs",
        "bestPlannerConfigsPerExperiment",
    }
    assert ours == theirs  # same tables, columns (names, types, keys), rows and view rows
    con = sqlite3.connect(bench_out / "arena.db")
    names = [n for (n,) in con.execute("SELECT DISTINCT name FROM experiments")]
    planners = [n for (n,) in con.execute("SELECT name FROM plannerConfigs")]
    runs = con.execute("SELECT COUNT(*), SUM(solved), MIN(time) > 0 FROM runs").fetchone()
    assert names == ["maze", "rooms"] and planners == PLANNERS.split(",")
    assert runs[0] == 48 and runs[2] == 1
    assert con.execute("SELECT COUNT(*) FROM progress WHERE best_cost IS NOT NULL").fetchone()[0]


def test_an_interrupted_bench_resumes_and_can_grow(movingai, tmp_path):
    out = tmp_path / "out"
    args = ["--maps", str(movingai / "rooms.map"), "--out", str(out), "--seeds", "2"]
    assert _bench(*args, "--planners", "rrt-star")[0] == 0
    lines = (out / "records.jsonl").read_text().splitlines(keepends=True)
    assert len(lines) == 6
    (out / "records.jsonl").write_text("".join(lines[:2]) + lines[2][:40])  # killed mid-line
    code, err = _bench(*args, "--planners", "rrt-star,informed-rrt-star")
    assert code == 0, err
    again = (out / "records.jsonl").read_text().splitlines(keepends=True)
    assert again[:2] == lines[:2] and len(again) == 12
    recs = _untimed(_records(out))
    assert len(recs) == 12
    for key, r in recs.items():  # the new planner got the seeds of the first
        if key[1] == "informed-rrt-star":
            assert r["seed"] == recs[(key[0], "rrt-star", key[2])]["seed"]
    code, err = _bench(*args, "--planners", "rrt-star", "--epsilon", "0.1")
    assert code == 2 and "holds a bench with other settings (epsilon differ)" in err


def test_anytime_runs_to_the_budget(tmp_path):
    out = tmp_path / "out"
    code, err = _bench(
        "--maps",
        "maze:2",
        "--size",
        str(SIDE),
        "--planners",
        "rrt-star,informed-rrt-star",
        "--anytime",
        "--budget-samples",
        "600",
        "--out",
        str(out),
    )
    assert code == 0, err
    recs = _records(out)
    assert len(recs) == 4
    for r in recs:
        assert r["samples"] == 600  # no early stop
        costs = [c for c in r["cost_at"].values() if c is not None]
        assert list(r["cost_at"]) == ["6", "12", "30", "60", "120", "300", "600"]
        assert costs == sorted(costs, reverse=True)
        trace = r["trace"]
        assert len(trace["time_s"]) == len(trace["cost"]) == len(trace["samples"])
        assert trace["time_s"] == sorted(trace["time_s"])
        for ratio, t in r["time_to"].items():
            n = r["samples_to"][ratio]
            reached = any(c <= float(ratio) * r["c_star"] for c in trace["cost"])
            assert (n is not None) == reached == (t is not None)
            if t is not None:
                assert t >= r["first_solution_time_s"] and n >= r["first_solution_samples"]
    report = (out / "report.md").read_text()
    assert "anytime: every planner runs to its budget" in report


def test_success_within_a_time_budget_is_counted_from_the_target_times(tmp_path):
    out = tmp_path / "out"
    code, err = _bench(
        "--maps", "maze:2", "forest:1", "--size", str(SIDE),
        "--planners", "rrt-star,rpnn-rrt-star", "--guidance", "sync",
        "--anytime", "--budget-time", "0.05", "--out", str(out),
    )  # fmt: skip
    assert code == 0, err
    recs = _records(out)
    for r in recs:  # the first total time at target, from the timed trace
        hits = [t for t, c in zip(r["trace"]["time_s"], r["trace"]["cost"])
                if c <= 1.03 * r["c_star"]]  # fmt: skip
        assert r["target_time_s"] == (hits[0] if hits else None)
        assert r["guidance"] == ("sync" if r["planner"] == "rpnn-rrt-star" else None)
    summary = json.loads((out / "summary.json").read_text())
    budgets = json.loads((out / "bench.json").read_text())["budgets_s"]
    for p, s in summary["by_planner"].items():
        mine = [r["target_time_s"] for r in recs if r["planner"] == p]
        want = [sum(t is not None and t <= b for t in mine) / len(mine) for b in budgets]
        assert list(s["within"].values()) == pytest.approx(want)
        assert want == sorted(want)
    report = (out / "report.md").read_text()
    assert "## Success within a time budget" in report
    assert "≤ 50 ms" in report and "≤ 100 ms" not in report  # up to the time limit only
    assert (out / "figures" / "budget.png").is_file()


def test_time_budget_checkpoints_are_in_seconds(tmp_path):
    out = tmp_path / "out"
    code, err = _bench(
        "--maps",
        "forest:1",
        "--size",
        str(SIDE),
        "--planners",
        "rrt-star",
        "--anytime",
        "--budget-time",
        "0.05",
        "--out",
        str(out),
    )
    assert code == 0, err
    (rec,) = _records(out)
    assert list(rec["cost_at"]) == ["0.0005", "0.001", "0.0025", "0.005", "0.01", "0.025", "0.05"]
    assert rec["samples"] < 1_000_000


def test_dask_gives_the_records_of_a_local_run(tmp_path):
    cfg = BenchConfig(
        sources=("forest:2", "spiral:1"),
        planners=("rrt-star", "informed-rrt-star"),
        seeds=2,
        size=(SIDE, SIDE),
        max_samples=2000,
    )
    local = run_bench(cfg, tmp_path / "local", progress=False)
    dask = run_bench(
        cfg,
        tmp_path / "dask",
        progress=False,
        executor=ExecutorSpec("dask", workers=2, processes=False),
    )
    assert local.records == dask.records == 12
    assert _untimed(_records(tmp_path / "dask")) == _untimed(_records(tmp_path / "local"))


@pytest.mark.parametrize(
    "case, message",
    [
        (["--maps", "{maps}", "--planners", "rrt-star,warp-drive"], "unknown planner 'warp-drive'"),
        (["--maps", "nosuch:3", "--planners", "rrt-star"], "unknown map family 'nosuch'"),
        (["--maps", "{bad}", "--planners", "rrt-star"], "but the map has width 48"),
        (["--maps", "{maps}/none.map", "--planners", "rrt-star"], "no such file or folder"),
        (
            [
                "--maps",
                "{maps}",
                "--planners",
                "rrt-star",
                "--executor",
                "dask",
                "--scheduler",
                "tcp://127.0.0.1:9",
            ],
            "cannot reach the Dask scheduler",
        ),
        (["--maps", "{maps}", "--planners", "rrt-star", "--workers", "2"], "--executor dask"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_writes_nothing(movingai, tmp_path, case, message):
    import dask

    bad = tmp_path / "bad.scen"  # the rooms scenarios said to be for a 50 x 50 map
    scen = (movingai / "rooms.map.scen").read_text().replace("\t48\t48\t", "\t50\t50\t")
    bad.write_text(scen)
    (tmp_path / "rooms.map").write_bytes((movingai / "rooms.map").read_bytes())
    args = [a.format(maps=movingai, bad=bad) for a in case]
    out = tmp_path / "out"
    with dask.config.set({"distributed.comm.timeouts.connect": "0.5s"}):
        code, err = _bench(*args, "--out", str(out))
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("rpnn bench: error:") and message in err
    assert not out.exists()


def test_problems_csv_folder_and_dataset_sources(tmp_path, tiny_data):
    grid, scen = _scenarios("forest", 5, 2)
    save_map_png(grid, tmp_path / "a.png")
    r, c = np.argwhere(grid.occupancy)[0]
    rows = [f"a.png,{s.start_xy[0]},{s.start_xy[1]},{s.goal_xy[0]},{s.goal_xy[1]}" for s in scen]
    rows.append(f"a.png,{c + 0.5},{r + 0.5},{scen[0].goal_xy[0]},{scen[0].goal_xy[1]}")
    (tmp_path / "problems.csv").write_text("map,start_x,start_y,goal_x,goal_y\n" + "\n".join(rows))
    res = resolve_sources(
        BenchConfig(sources=(str(tmp_path), str(tiny_data)), planners=("rrt-star",))
    )
    ids = [p.id for p in res.problems]
    assert ids[:2] == ["a.png#0", "a.png#1"] and res.skipped_counts() == {NOT_FREE: 1}
    from rpnn.data import CempDataset

    ds = CempDataset(tiny_data)
    test = ds.split_indices("test")
    assert ids[2:] == [f"{tiny_data.name}/test/{i}" for i in test]
    assert [p.c_star for p in res.problems[2:]] == [ds[int(i)].cost for i in test]
    assert res.problems[2].group == ds[int(test[0])].family


def test_family_sources_follow_the_seed():
    def starts(seed):
        cfg = BenchConfig(
            sources=("zigzag:2",),
            planners=("rrt-star",),
            seed=seed,
            size=(SIDE, SIDE),
            problems_per_map=2,
        )
        return [p.problem.start_xy for p in resolve_sources(cfg).problems]

    assert starts(0) == starts(0) and len(starts(0)) == 4
    assert starts(0) != starts(1)

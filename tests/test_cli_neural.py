"""``rpnn plan`` with neural planners and ``rpnn predict`` with the bundled weights."""

import json
from pathlib import Path

import numpy as np
import pytest

from rpnn.cli import main
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.io import load_mask_png, save_map_png, save_npy
from rpnn.oracle import shortest_path
from rpnn.weights import bundled_checkpoint

START, GOAL = "10.5,5.5", "50.5,5.5"
NEURAL_KEYS = {"inference_time_s", "total_time_s", "load_time_s", "region_cells", "model"}


@pytest.fixture
def maps(tmp_path):
    occ = np.zeros((64, 64), dtype=bool)
    occ[:56, 32] = True
    save_map_png(GridMap(occ), tmp_path / "map.png")
    save_npy(GridMap(occ), tmp_path / "map.npy")
    c_star = shortest_path(PlanningProblem(GridMap(occ), (10.5, 5.5), (50.5, 5.5))).cost
    return tmp_path, c_star


def _plan(path, *extra):
    return main(["plan", "--map", str(path), "--start", START, "--goal", GOAL, *extra])


@pytest.mark.parametrize("suffix", ["png", "npy"])
@pytest.mark.parametrize("planner", ["rpnn-rrt-star", "rpnn-informed-rrt-star"])
def test_plan_neural_json(maps, capsys, planner, suffix):
    tmp, c_star = maps
    assert _plan(tmp / f"map.{suffix}", "--planner", planner, "--json", "--seed", "2") == 0
    rec = json.loads(capsys.readouterr().out)
    assert NEURAL_KEYS <= set(rec) and "region" not in rec
    assert rec["planner"] == planner and rec["model"] == "rpnn" and rec["region_cells"] > 0
    offset = rec["inference_time_s"] if rec["guidance"] == "sync" else 0.0
    assert rec["guidance"] == "sync"  # auto: the planner's own mode
    assert rec["total_time_s"] == pytest.approx(offset + rec["time_s"])
    assert rec["inference_time_s"] > 0 and rec["load_time_s"] > 0
    assert rec["success"] and rec["cost"] <= 1.03 * c_star + 1e-9


def test_plan_neural_text_plot_and_explicit_checkpoint(maps, capsys):
    tmp, _ = maps
    plot = tmp / "plan.png"
    args = ["--planner", "rpnn-rrt-star", "--checkpoint", str(bundled_checkpoint()),
            "--plot", str(plot), "--max-samples", "400"]  # fmt: skip
    assert _plan(tmp / "map.png", *args) == 0
    out = capsys.readouterr().out
    assert "inference" in out and "planning" in out and "total" in out and " ms" in out
    assert plot.stat().st_size > 2000


def test_plan_uniform_planner_prints_no_inference(maps, capsys):
    tmp, _ = maps
    assert _plan(tmp / "map.png", "--max-samples", "200", "--json") == 0
    assert "inference_time_s" not in json.loads(capsys.readouterr().out)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--planner", "rpnn-rrt-star", "--checkpoint", "MISSING"], "does not exist"),
        (["--planner", "mpt-rrt-star", "--bias", "1.5"], "b_h) must be in [0, 1], got 1.5"),
        (["--checkpoint", "MISSING"], "neural planners"),
    ],
)
def test_plan_checkpoint_errors_one_line_exit_2(maps, capsys, extra, message):
    tmp, _ = maps
    extra = [str(tmp / "nope.safetensors") if e == "MISSING" else e for e in extra]
    assert _plan(tmp / "map.png", *extra) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def _predict(tmp, *extra):
    return main(["predict", "--map", str(tmp / "map.png"), "--start", START, "--goal", GOAL,
                 "--out", str(tmp / "r.png"), *extra])  # fmt: skip


@pytest.mark.parametrize(
    ("extra", "file"),
    [
        ([], "rpnn-general-cpu.safetensors"),  # the library's default: the general RPNN
        (["--model", "rpnn-general"], "rpnn-general-cpu.safetensors"),
        (["--model", "rpnn"], "rpnn-cpu.safetensors"),  # a bundle by name: CEMP-only
        (["--checkpoint", "rpnn"], "rpnn-cpu.safetensors"),
    ],
)
def test_predict_defaults_to_the_general_rpnn(maps, capsys, extra, file):
    tmp, _ = maps
    assert _predict(tmp, "--json", *extra) == 0
    rec = json.loads(capsys.readouterr().out)
    assert Path(rec["checkpoint"]).name == file
    mask = load_mask_png(tmp / "r.png")
    assert mask.shape == (64, 64) and rec["region_cells"] == int(mask.sum()) > 0


def test_predict_bad_checkpoint_and_model(maps, capsys):
    tmp, _ = maps
    assert _predict(tmp, "--checkpoint", str(tmp / "nope.safetensors")) == 2
    err = capsys.readouterr().err
    assert "does not exist" in err and err.count("\n") == 1
    with pytest.raises(SystemExit) as exc:
        _predict(tmp, "--model", "nope")
    assert exc.value.code == 2
    assert "invalid choice" in capsys.readouterr().err
    assert _predict(tmp, "--checkpoint", "unet") == 0  # a bundled model's name


def test_plan_async_reports_the_arrival(maps, capsys):
    tmp, _ = maps
    args = ("--planner", "rpnn-rrt-star", "--guidance", "async", "--seed", "2")
    assert _plan(tmp / "map.png", *args, "--json") == 0
    rec = json.loads(capsys.readouterr().out)
    assert rec["guidance"] == "async" and rec["total_time_s"] == rec["time_s"]
    assert _plan(tmp / "map.png", *args) == 0
    assert "beside the planning: region arrived" in capsys.readouterr().out

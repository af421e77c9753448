"""The built wheel works without the source tree: presets and experiment configs ship inside.

Builds the wheel (``pip wheel . --no-deps``) from a copy of the sources, installs it with
``pip install --no-deps --target``, and runs ``rpnn train --preset cpu`` and ``rpnn
reproduce table4 --config`` from a folder outside the repository with only the installed
copy of rpnn importable (the virtualenv still provides torch, numpy and the rest).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from rpnn.evaluation.records import read_records

ROOT = Path(__file__).resolve().parents[1]


def _pip(*args: str, cwd: Path) -> None:
    subprocess.run([sys.executable, "-m", "pip", *args], cwd=cwd, check=True,
                   capture_output=True, text=True, timeout=300)  # fmt: skip


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> tuple[Path, dict]:
    """``(target folder, environment)`` of a wheel built and installed from this tree."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src-copy"  # builds write build/ and *.egg-info: not into the checkout
    ignore = shutil.ignore_patterns("__pycache__", "*.egg-info", "*.pyc")
    shutil.copytree(ROOT / "src", src / "src", ignore=ignore)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    _pip("wheel", ".", "--no-deps", "--quiet", "-w", str(tmp / "dist"), cwd=src)
    (wheel,) = (tmp / "dist").glob("rpnn-*.whl")
    site = tmp / "site"
    _pip("install", "--no-deps", "--quiet", "--target", str(site), str(wheel), cwd=tmp)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(PYTHONPATH=str(site), OMP_NUM_THREADS="1")
    return site, env


def _run(cmd: list[str], env: dict, cwd: Path) -> str:
    done = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


@pytest.mark.slow
def test_installed_wheel_trains_a_preset_and_reproduces(
    installed, scenario_data, dataset_section, tmp_path
):
    site, env = installed
    work = tmp_path / "work"  # outside the repository: nothing of the checkout on sys.path
    work.mkdir()
    probe = "import json, rpnn; print(json.dumps([rpnn.__file__, rpnn.__version__]))"
    where, version = json.loads(_run([sys.executable, "-c", probe], env, work))
    assert Path(where).is_relative_to(site), where  # not the editable install of the venv
    assert version != "0+unknown" and next(site.glob(f"rpnn-{version}.dist-info"))

    # The cpu preset, shipped in the wheel, with a tiny epoch on top.
    run = work / "run"
    _run([sys.executable, "-m", "rpnn.cli", "train", "--preset", "cpu", "--data",
          str(scenario_data), "--model", "rpnn", "--out", str(run), "--epochs", "1",
          "--width", "4", "--resolution", "32", "--batch", "8", "--device", "cpu",
          "--no-progress"], env, work)  # fmt: skip
    train = json.loads((run / "config.json").read_text())["train"]
    assert (train["epochs"], train["model"]["width"], train["resolution"]) == (1, 4, 32)
    assert (train["t_0"], train["lr"]) == (2, 1e-3)  # from the shipped cpu preset

    # Table 4 from the shipped cpu config, its keys overridden by a tiny file.
    config = work / "t4.yaml"
    config.write_text(yaml.safe_dump({
        "dataset": dataset_section(scenario_data), "models": {"rpnn": str(run)},
        "planners": ["rrt-star", "rpnn-rrt-star"], "runs": 1, "max_samples": 300,
        "warmup": False, "split_problems_per_family": 0, "sweep_biases": [],
    }))  # fmt: skip
    out = work / "t4"
    rpnn = site / "bin" / "rpnn"  # the console script of the wheel
    _run([str(rpnn), "reproduce", "table4", "--config", str(config), "--out", str(out),
          "--no-progress"], env, work)  # fmt: skip
    assert len(read_records(out / "records.jsonl")) == 7 * 2  # seven scenarios, two planners
    assert json.loads((out / "summary.json").read_text())["experiment"] == "table4"
    prov = json.loads((out / "provenance.json").read_text())
    assert prov["rpnn_version"] == version and prov["git_commit"] is None  # no checkout
    assert "git commit unknown" in (out / "report.md").read_text()


@pytest.mark.slow
def test_installed_wheel_serves_its_page(installed, tmp_path):
    """The page's static files ship in the wheel and the installed app serves them."""
    site, env = installed
    probe = (
        "import json; from fastapi.testclient import TestClient; from rpnn.serve import "
        "STATIC, create_app; c = TestClient(create_app()); "
        "print(json.dumps([str(STATIC), c.get('/').text, c.get('/static/app.js').status_code,"
        " c.get('/static/style.css').status_code]))"
    )
    static, page, script, style = json.loads(_run([sys.executable, "-c", probe], env, tmp_path))
    assert Path(static).is_relative_to(site)
    assert "/static/app.js" in page and (script, style) == (200, 200)

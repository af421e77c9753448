"""Training: config and presets, a tiny run whose loss falls, exact resume, DDP on gloo, CLI."""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
import torch
from safetensors.torch import load_file

from conftest import TINY_TRAIN as TINY  # the config of the shared tiny_run fixture
from rpnn.commands import train as train_cmd
from rpnn.data.torch_dataset import RegionDataset
from rpnn.errors import CheckpointError, ConfigError
from rpnn.metrics import dice
from rpnn.models import ModelConfig, build_model
from rpnn.training import TrainConfig, list_presets, load_model, load_preset, rundir, train
from rpnn.training import loop as loop_mod
from rpnn.training.precision import recorded_mode


def _weights(path) -> dict[str, torch.Tensor]:
    return load_file(str(path))


def _assert_same_weights(a, b):
    wa, wb = _weights(a), _weights(b)
    assert wa.keys() == wb.keys()
    diff = [k for k in wa if not torch.equal(wa[k], wb[k])]
    assert not diff, f"{len(diff)} tensors differ, e.g. {diff[:3]}"


def _log_rows(run) -> list[dict]:
    with open(run / "log.csv", newline="") as fh:
        return list(csv.DictReader(fh))


# ---------------------------------------------------------------------- config


def test_presets_load_and_round_trip():
    assert {"cpu", "paper"} <= set(list_presets())
    paper = load_preset("paper")
    assert (paper.resolution, paper.model.width, paper.model.name) == (256, 64, "rpnn")
    assert paper.loss == "hybrid"
    cpu = load_preset("cpu")
    assert cpu.resolution <= 128 and cpu.model.width <= 32
    for cfg in (paper, cpu, TINY):
        assert TrainConfig.from_dict(json.loads(json.dumps(cfg.to_dict()))) == cfg


def test_preset_errors(tmp_path):
    with pytest.raises(ConfigError, match="unknown training preset 'nope'; valid: .*cpu.*paper"):
        load_preset("nope")
    bad = tmp_path / "bad.yaml"
    bad.write_text("epochs: 3\nbatchsize: 4\n")
    with pytest.raises(ConfigError, match="training config: unknown key 'batchsize'; valid: amp, "):
        load_preset(bad)
    bad.write_text("model: {name: rpnn, depth: 3}\n")
    with pytest.raises(ConfigError, match="model config: unknown key 'depth'; valid: in_channels"):
        load_preset(bad)
    good = tmp_path / "good.yaml"
    good.write_text("model: {name: unet, width: 8}\nresolution: 64\n")
    cfg = load_preset(good)
    assert (cfg.model.name, cfg.model.width, cfg.resolution, cfg.loss) == ("unet", 8, 64, "hybrid")


def test_config_validation_and_overrides():
    with pytest.raises(ConfigError, match="multiple of 16"):
        TrainConfig(resolution=100)
    with pytest.raises(ConfigError, match="epochs must be a positive integer"):
        TrainConfig(epochs=0)
    with pytest.raises(ConfigError, match="eta_min"):
        TrainConfig(lr=1e-4, eta_min=1e-3)
    assert TrainConfig(model=ModelConfig("mpt")).loss == "mpt"
    cpu = load_preset("cpu")
    mpt = cpu.override(model="mpt")
    assert (mpt.model.name, mpt.loss) == ("mpt", "mpt")
    assert cpu.override(model="mpt", loss="hybrid").loss == "hybrid"
    o = cpu.override(width=8, epochs=2, batch_size=3, lr=0.01, seed=5, resolution=64)
    assert (o.model.width, o.epochs, o.batch_size, o.lr, o.seed, o.resolution) == (
        8,
        2,
        3,
        0.01,
        5,
        64,
    )
    assert o.differences(cpu) == ["batch_size", "epochs", "lr", "model.width", "resolution", "seed"]


def test_package_import_is_lazy():
    """A submodule loads without the loop and DDP; the package names load on first use."""
    code = (
        "import sys, rpnn.training, rpnn.training.losses\n"
        "heavy = ('rpnn.training.loop', 'rpnn.training.distributed', 'rpnn.data.reader')\n"
        "print(sorted(m for m in heavy if m in sys.modules))\n"
        "from rpnn.training import train, load_model\n"
        "import rpnn.training.loop, rpnn.models.checkpoint\n"
        "print(train is rpnn.training.loop.train, load_model is rpnn.models.checkpoint.load_model)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split("\n")[:2] == ["[]", "True True"]
    import rpnn.training

    assert set(rpnn.training.__all__) <= set(dir(rpnn.training))
    assert all(getattr(rpnn.training, name) is not None for name in rpnn.training.__all__)
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        rpnn.training.nope  # noqa: B018


# ---------------------------------------------------------------------- a tiny run


@pytest.mark.slow
def test_tiny_run_loss_falls_and_writes_run(tiny_run, tiny_data):
    out, result = tiny_run
    hist = result["history"]
    assert [h["epoch"] for h in hist] == [1, 2, 3]
    # The same 20 training maps every epoch: the mean loss falls epoch after epoch.
    losses = [h["train_loss"] for h in hist]
    assert losses[-1] < losses[0], losses
    assert all(np.isfinite(losses))
    for name in ("best.safetensors", "last.safetensors", "last.state.safetensors"):
        assert (out / name).is_file()
    rec = json.loads((out / "config.json").read_text())
    manifest = json.loads((tiny_data / "manifest.json").read_text())
    assert rec["dataset_sha256"] == manifest["dataset_sha256"]
    assert rec["model"] == TINY.model.to_dict() and rec["loss"] == "hybrid"
    assert (rec["resolution"], rec["encoding"], rec["epoch"]) == (32, "rgb", 3)
    assert rec["rpnn_version"] and rec["metrics"]["train_loss"] == pytest.approx(losses[-1])
    assert TrainConfig.from_dict(rec["train"]) == TINY
    assert result["best_epoch"] == rec["best"]["epoch"]
    assert result["best_val_dice"] == max(h["val_dice"] for h in hist)
    # log.csv: iteration rows every log_every, one epoch row per epoch
    rows = _log_rows(out)
    epochs = [r for r in rows if r["kind"] == "epoch"]
    assert [int(r["epoch"]) for r in epochs] == [1, 2, 3]
    assert {"lr", "wbce", "dice", "purity", "sup", "train_loss", "val_dice", "time_s"} <= set(
        rows[0]
    )
    iters = [int(r["iter"]) for r in rows if r["kind"] == "iter"]
    assert iters and all(i % TINY.log_every == 0 for i in iters)
    # The learning rate follows the cosine schedule per iteration (fractional epochs).
    n = result["history"][0]["iter"]
    eta = TINY.eta_min + (TINY.lr - TINY.eta_min) * (1 + np.cos(np.pi * 3 / TINY.t_0)) / 2
    assert hist[-1]["lr"] == pytest.approx(eta) and hist[-1]["iter"] == 3 * n


@pytest.mark.slow
def test_validation_dice_matches_metrics(tiny_run, tiny_data):
    """The loop's validation Dice = mean of metrics.dice over val samples at 32 px."""
    out, result = tiny_run
    model, info = load_model(out, which="last")
    mode = recorded_mode(json.loads((out / "config.json").read_text()), "cpu")
    model = mode.model(model)
    ds = RegionDataset(tiny_data, "val", resolution=info["resolution"])
    scores = []
    with torch.no_grad():
        for i in range(len(ds)):
            item = ds[i]
            with mode.autocast():
                logits = model(mode.batch(item["input"][None])).logits
            prob = torch.sigmoid(logits.float())[0, 0]
            scores.append(dice(prob.numpy() > 0.5, item["label"][0].numpy() > 0.5))
    assert result["history"][-1]["val_dice"] == pytest.approx(np.mean(scores), abs=1e-12)


@pytest.mark.slow
def test_resume_equals_uninterrupted(tiny_data, tmp_path, monkeypatch):
    cfg = TINY.override(epochs=2)
    straight = train(tiny_data, cfg, tmp_path / "straight", progress=False)

    # Interrupt in the middle of epoch 2 (after the epoch-1 checkpoint), then resume.
    real_step = loop_mod._loss_step
    calls = {"n": 0}
    per_epoch = straight["history"][0]["iter"]

    def interrupting(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == per_epoch + 3:
            raise KeyboardInterrupt
        return real_step(*args, **kwargs)

    monkeypatch.setattr(loop_mod, "_loss_step", interrupting)
    with pytest.raises(KeyboardInterrupt):
        train(tiny_data, cfg, tmp_path / "resumed", progress=False)
    monkeypatch.setattr(loop_mod, "_loss_step", real_step)
    assert json.loads((tmp_path / "resumed" / "config.json").read_text())["epoch"] == 1
    # As if the interruption had hit between the resume point and the copies after it:
    # last.state.safetensors alone is enough; last.safetensors is rewritten.
    (tmp_path / "resumed" / "last.safetensors").unlink()
    resumed = train(tiny_data, cfg, tmp_path / "resumed", resume=True, progress=False)

    # The weights, and the resume points too: Adam's moments and the RNG states.
    for name in ("last.safetensors", "best.safetensors", "last.state.safetensors"):
        _assert_same_weights(tmp_path / "straight" / name, tmp_path / "resumed" / name)
    keys = ("epoch", "iter", "lr", "train_loss", "val_dice")
    assert [{k: h[k] for k in keys} for h in resumed["history"]] == [
        {k: h[k] for k in keys} for h in straight["history"]
    ]
    # The log keeps no rows of the lost half-epoch: same rows as the straight run.
    drop = ("time_s",)
    a = [{k: v for k, v in r.items() if k not in drop} for r in _log_rows(tmp_path / "straight")]
    b = [{k: v for k, v in r.items() if k not in drop} for r in _log_rows(tmp_path / "resumed")]
    assert a == b

    # Extending a finished run (epochs 1 -> 2) also matches the straight run.
    train(tiny_data, cfg.override(epochs=1), tmp_path / "extended", progress=False)
    train(tiny_data, cfg, tmp_path / "extended", resume=True, progress=False)
    _assert_same_weights(
        tmp_path / "straight" / "last.safetensors", tmp_path / "extended" / "last.safetensors"
    )


@pytest.mark.slow
def test_other_models_train(tiny_data, tmp_path):
    """One epoch of each baseline through the same loop (MPT with its patch loss)."""
    for name in ("unet", "need", "mpt"):
        cfg = TINY.override(model=name, width=4, epochs=1)
        result = train(tiny_data, cfg, tmp_path / name, progress=False)
        assert np.isfinite(result["train_loss"]) and result["val_dice"] is not None
        rec = json.loads((tmp_path / name / "config.json").read_text())
        assert rec["loss"] == ("mpt" if name == "mpt" else "hybrid")
        model, _ = load_model(tmp_path / name)
        assert type(model) is type(build_model(cfg.model))


def test_run_directory_guards(tiny_run, tiny_data, tmp_path):
    out, _ = tiny_run
    with pytest.raises(ConfigError, match="different config \\(differs in: lr\\)"):
        train(tiny_data, TINY.override(lr=1e-2), out, progress=False)
    with pytest.raises(ConfigError, match="already holds this run.*--resume"):
        train(tiny_data, TINY, out, progress=False)
    with pytest.raises(ConfigError, match="--resume: .*different config \\(differs in: seed\\)"):
        train(tiny_data, TINY.override(seed=9), out, resume=True, progress=False)
    with pytest.raises(CheckpointError, match="holds no training run"):
        train(tiny_data, TINY, tmp_path / "empty", resume=True, progress=False)
    # A run that stopped before its first checkpoint: --resume explains, a rerun restarts.
    half = tmp_path / "half"
    half.mkdir()
    shutil.copy(out / "config.json", half / "config.json")
    with pytest.raises(CheckpointError, match="has no last checkpoint"):
        train(tiny_data, TINY, half, resume=True, progress=False)
    # Resuming a finished run trains nothing more and reports its result.
    again = train(tiny_data, TINY, out, resume=True, progress=False)
    assert again["epoch"] == 3 and len(again["history"]) == 3


def test_bad_inputs(tiny_data, tmp_path):
    with pytest.raises(ConfigError, match="unknown loss preset"):
        train(tiny_data, TINY.override(loss="nope"), tmp_path / "a", progress=False)
    with pytest.raises(ConfigError, match="unknown model"):
        train(tiny_data, TINY.override(model="nonet"), tmp_path / "b", progress=False)
    from rpnn.errors import DatasetError

    with pytest.raises(DatasetError, match="not a finished rpnn dataset"):
        train(tmp_path, TINY, tmp_path / "c", progress=False)
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs CUDA")
def test_cuda_amp_run_and_resume(tiny_data, tmp_path):
    """The CUDA path: float16 autocast + GradScaler, checkpoints that load on the CPU."""
    cfg = TINY.override(device="cuda", epochs=1)
    assert cfg.amp
    first = train(tiny_data, cfg, tmp_path / "gpu", progress=False)
    assert first["device"] == "cuda" and np.isfinite(first["train_loss"])
    state = json.loads((tmp_path / "gpu" / rundir.LAST_STATE_JSON).read_text())
    assert state["scaler"]["scale"] > 0  # the GradScaler's state is part of the resume point
    again = train(tiny_data, cfg.override(epochs=2), tmp_path / "gpu", resume=True, progress=False)
    assert again["epoch"] == 2 and len(again["history"]) == 2
    model, info = load_model(tmp_path / "gpu", which="last")
    x = torch.rand(1, 3, 32, 32)
    with torch.no_grad():
        assert torch.isfinite(model(x).logits).all()


# ---------------------------------------------------------------------- DDP


@pytest.mark.slow
def test_ddp_two_cpu_processes(tiny_data, tmp_path):
    """torchrun, 2 processes, gloo: both ranks finish; rank 0 alone writes the run."""
    out = tmp_path / "ddp"
    env = {**os.environ, "OMP_NUM_THREADS": "1", "PYTHONWARNINGS": "ignore"}
    cmd = [
        sys.executable,
        "-m",
        "torch.distributed.run",
        "--standalone",
        "--nproc_per_node",
        "2",
        "-m",
        "rpnn.cli",
        "-v",
        "train",
        "--data",
        str(tiny_data),
        "--model",
        "rpnn",
        "--resolution",
        "32",
        "--width",
        "4",
        "--epochs",
        "1",
        "--batch",
        "4",
        "--device",
        "cpu",
        "--out",
        str(out),
        "--no-progress",
    ]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]
    for rank in (0, 1):
        assert f"rank {rank}/2 finished" in proc.stderr, proc.stderr[-3000:]
    assert proc.stdout.count("best val Dice") == 1  # only rank 0 prints
    rec = json.loads((out / "config.json").read_text())
    assert rec["world_size"] == 2 and rec["epoch"] == 1
    rows = [r for r in _log_rows(out) if r["kind"] == "epoch"]
    assert len(rows) == 1
    model, info = load_model(out)
    assert info["world_size"] == 2 and type(model).__name__ == "RPNN"
    assert not list(out.glob(".*tmp*"))
    # --resume under torchrun: every rank restores the same state and goes on.
    epochs_at = cmd.index("--epochs") + 1
    cmd[epochs_at] = "2"
    proc = subprocess.run([*cmd, "--resume"], env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "rank 1/2 finished after epoch 2" in proc.stderr
    assert json.loads((out / "config.json").read_text())["epoch"] == 2
    assert [int(r["epoch"]) for r in _log_rows(out) if r["kind"] == "epoch"] == [1, 2]


# ---------------------------------------------------------------------- CLI


def _cli(argv, monkeypatch):
    import rpnn.cli

    return rpnn.cli.main(argv)


def _base(data, out, *extra):
    return [
        "train",
        "--data",
        str(data),
        "--model",
        "rpnn",
        "--resolution",
        "32",
        "--width",
        "4",
        "--epochs",
        "1",
        "--batch",
        "4",
        "--device",
        "cpu",
        "--out",
        str(out),
        "--no-progress",
        *extra,
    ]


def test_cli_parser_overrides():
    parser = argparse.ArgumentParser()
    train_cmd.add_parser(parser.add_subparsers())
    args = parser.parse_args(
        ["train", "--data", "D", "--model", "mpt", "--out", "R", "--preset", "paper"]
        + ["--width", "8", "--epochs", "2", "--batch", "3", "--lr", "0.01", "--workers", "0"]
        + ["--seed", "4", "--resolution", "64", "--variant", "default", "--no-amp"]
    )
    cfg = train_cmd.build_config(args)
    assert (cfg.model.name, cfg.model.width, cfg.loss, cfg.resolution) == ("mpt", 8, "mpt", 64)
    assert (cfg.epochs, cfg.batch_size, cfg.lr, cfg.num_workers, cfg.seed, cfg.amp) == (
        2,
        3,
        0.01,
        0,
        4,
        False,
    )
    assert cfg.t_0 == load_preset("paper").t_0
    assert args.func is train_cmd.run


@pytest.mark.slow
def test_cli_train_and_errors(tiny_data, tmp_path, monkeypatch, capsys):
    out = tmp_path / "run"
    assert _cli(_base(tiny_data, out), monkeypatch) == 0
    text = capsys.readouterr().out
    assert "best val Dice" in text and "wrote" in text
    assert (out / "best.safetensors").is_file() and (out / "log.csv").is_file()

    def error(argv) -> str:
        assert _cli(argv, monkeypatch) == 2
        err = capsys.readouterr().err.strip()
        assert err.count("\n") == 0 and "Traceback" not in err
        return err

    assert "different config (differs in: lr)" in error(_base(tiny_data, out, "--lr", "0.01"))
    assert "add --resume" in error(_base(tiny_data, out))
    assert "no training run" in error(_base(tiny_data, tmp_path / "new", "--resume"))
    assert "unknown --model 'nonet'; valid: rpnn" in error(
        [a if a != "rpnn" else "nonet" for a in _base(tiny_data, tmp_path / "x")]
    )
    assert "unknown --variant" in error(_base(tiny_data, tmp_path / "x", "--variant", "zzz"))
    assert "unknown --loss" in error(_base(tiny_data, tmp_path / "x", "--loss", "zzz"))
    assert "multiple of 16" in error(_base(tiny_data, tmp_path / "x", "--resolution", "40"))
    assert "unknown training preset" in error(_base(tiny_data, tmp_path / "x", "--preset", "zz"))
    assert "not a directory" in error(_base(tmp_path / "nodata", tmp_path / "x"))
    # --resume of the finished run continues for more epochs
    assert _cli(_base(tiny_data, out, "--resume", "--epochs", "2"), monkeypatch) == 0
    assert json.loads((out / "config.json").read_text())["epoch"] == 2

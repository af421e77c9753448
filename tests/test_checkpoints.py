"""Checkpoints: pickle-free round trips, self-describing weights files, resume state, errors."""

from __future__ import annotations

import json
import struct
import subprocess
import sys

import pytest
import torch
from safetensors import safe_open
from safetensors.torch import save_file

from rpnn.fileio import atomic_write_json
from rpnn.models import ModelConfig, build_model
from rpnn.models import checkpoint as ckpt
from rpnn.models.checkpoint import CheckpointError, load_model, read_info
from rpnn.training import resume


def _model(name="rpnn", width=4, seed=0, **kw):
    torch.manual_seed(seed)
    return build_model(ModelConfig(name, width=width, **kw))


def _info(model_cfg: ModelConfig, **extra) -> dict:
    return {"model": model_cfg.to_dict(), "resolution": 32, "epoch": 1, **extra}


def _assert_safetensors(path):
    """The file is a safetensors container: u64 header length + JSON header, no pickle/zip."""
    raw = path.read_bytes()
    assert raw[:1] != b"\x80"  # pickle protocol 2+ opcode PROTO
    assert raw[:2] != b"PK"  # torch.save's zip container
    (n,) = struct.unpack("<Q", raw[:8])
    header = json.loads(raw[8 : 8 + n])
    assert "__metadata__" in header
    with safe_open(str(path), framework="pt") as fh:
        assert list(fh.keys())


def test_round_trip_same_outputs(tmp_path):
    model = _model()
    model.eval()
    path = tmp_path / "w.safetensors"
    ckpt.save_weights(path, model, _info(ModelConfig("rpnn", width=4), loss="hybrid"))
    _assert_safetensors(path)
    loaded, info = load_model(path)
    assert not loaded.training
    assert info["loss"] == "hybrid" and info["model"]["width"] == 4
    x = torch.rand(2, 3, 32, 32)
    with torch.no_grad():
        a, b = model(x), loaded(x)
    assert torch.equal(a.logits, b.logits)
    for s, t in zip(a.side, b.side, strict=True):
        assert torch.equal(s, t)
    sd_a, sd_b = model.state_dict(), loaded.state_dict()
    assert sd_a.keys() == sd_b.keys()
    assert all(torch.equal(sd_a[k], sd_b[k]) for k in sd_a)


@pytest.mark.parametrize("name", ["unet", "need", "mpt"])
def test_round_trip_every_model(tmp_path, name):
    model = _model(name, width=4)
    model.eval()
    cfg = ModelConfig(name, width=4)
    path = tmp_path / f"{name}.safetensors"
    ckpt.save_weights(path, model, _info(cfg))
    loaded, info = load_model(path)
    x = torch.rand(1, 3, 32, 32)
    with torch.no_grad():
        assert torch.equal(model(x).logits, loaded(x).logits)
    assert info["model"]["name"] == name


def test_lone_file_is_self_describing(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    model = _model(variant="res-conv")
    cfg = ModelConfig("rpnn", width=4, variant="res-conv")
    ckpt.save_weights(run / ckpt.BEST, model, _info(cfg))
    atomic_write_json(run / ckpt.CONFIG, _info(cfg))
    lone = tmp_path / "elsewhere" / "model.safetensors"
    lone.parent.mkdir()
    lone.write_bytes((run / ckpt.BEST).read_bytes())
    m1, i1 = load_model(run)  # run directory -> best.safetensors
    m2, i2 = load_model(lone)
    assert i1 == i2 and i2["model"]["variant"] == "res-conv"
    x = torch.rand(1, 3, 32, 32)
    with torch.no_grad():
        assert torch.equal(m1(x).logits, m2(x).logits)


def test_plain_safetensors_uses_config_json(tmp_path):
    model = _model()
    cfg = ModelConfig("rpnn", width=4)
    save_file(model.state_dict(), str(tmp_path / "best.safetensors"))  # no metadata
    with pytest.raises(CheckpointError, match="not an rpnn checkpoint"):
        load_model(tmp_path / "best.safetensors")
    atomic_write_json(tmp_path / ckpt.CONFIG, _info(cfg))
    loaded, info = load_model(tmp_path)
    assert info["model"] == cfg.to_dict()


def test_missing_files(tmp_path):
    with pytest.raises(CheckpointError, match="does not exist"):
        load_model(tmp_path / "nope.safetensors")
    with pytest.raises(CheckpointError, match="has no best.safetensors.*no checkpoint yet"):
        load_model(tmp_path)
    ckpt.save_weights(tmp_path / ckpt.LAST, _model(), _info(ModelConfig("rpnn", width=4)))
    with pytest.raises(CheckpointError, match="it has last.safetensors"):
        load_model(tmp_path)
    model, _ = load_model(tmp_path, which="last")
    assert type(model).__name__ == "RPNN"


def test_wrong_model(tmp_path):
    path = tmp_path / "w.safetensors"
    # Weights of width 4 described as width 8: strict loading refuses, with a hint.
    ckpt.save_weights(path, _model(width=4), _info(ModelConfig("rpnn", width=8)))
    with pytest.raises(CheckpointError, match="does not fit this model.*width"):
        load_model(path)
    # ... and weights of another architecture.
    ckpt.save_weights(path, _model("unet", width=4), _info(ModelConfig("rpnn", width=4)))
    with pytest.raises(CheckpointError, match="does not fit"):
        load_model(path)
    # Unknown model name in the description.
    ckpt.save_weights(path, _model(), _info(ModelConfig("nonet", width=4)))
    with pytest.raises(CheckpointError, match="cannot be built.*valid"):
        load_model(path)


def test_corrupt_files(tmp_path):
    path = tmp_path / "w.safetensors"
    ckpt.save_weights(path, _model(), _info(ModelConfig("rpnn", width=4)))
    raw = path.read_bytes()
    (tmp_path / "trunc.safetensors").write_bytes(raw[: len(raw) // 2])
    with pytest.raises(CheckpointError, match="truncated or corrupt"):
        load_model(tmp_path / "trunc.safetensors")
    (tmp_path / "junk.safetensors").write_bytes(b"\x80\x04junk" * 100)
    with pytest.raises(CheckpointError, match="not a readable safetensors"):
        read_info(tmp_path / "junk.safetensors")
    (tmp_path / "empty.safetensors").write_bytes(b"")
    with pytest.raises(CheckpointError):
        load_model(tmp_path / "empty.safetensors")


def test_training_state_round_trip(tmp_path):
    torch.manual_seed(1)
    model = torch.nn.Sequential(
        torch.nn.Linear(4, 8), torch.nn.BatchNorm1d(8), torch.nn.Linear(8, 1)
    )

    def make():
        opt = torch.optim.Adam(model.parameters(), lr=1e-2, weight_decay=1e-4)
        sched = torch.optim.lr_scheduler.CosineAnnealingWarmRestarts(opt, T_0=2, T_mult=2)
        return opt, sched

    opt, sched = make()
    for i in range(5):
        opt.zero_grad()
        model(torch.randn(6, 4)).pow(2).mean().backward()
        opt.step()
        sched.step(i / 3)
    rng_before = torch.get_rng_state()
    extra = {"epoch": 3, "iter": 5, "history": [{"epoch": 1, "val_dice": 0.5}]}
    resume.save_training_state(tmp_path, optimizer=opt, scheduler=sched, model=model, extra=extra)
    _assert_safetensors(tmp_path / resume.LAST_STATE)
    raw = (tmp_path / resume.LAST_STATE_JSON).read_text()
    sidecar = json.loads(raw)
    assert raw == json.dumps(sidecar, indent=1) + "\n"  # the bytes of earlier versions
    assert sidecar["epoch"] == 3 and sidecar["scheduler"]["T_0"] == 2
    torch.rand(10)  # move the RNG on; loading restores it

    saved = {k: v.clone() for k, v in model.state_dict().items()}
    with torch.no_grad():
        for p in model.parameters():
            p.add_(1.0)
    opt2, sched2 = make()
    state = resume.load_training_state(tmp_path, optimizer=opt2, scheduler=sched2, model=model)
    assert all(torch.equal(v, model.state_dict()[k]) for k, v in saved.items())
    assert state["history"] == extra["history"]
    assert torch.equal(torch.get_rng_state(), rng_before)
    a, b = opt.state_dict(), opt2.state_dict()
    assert a["param_groups"] == b["param_groups"]
    assert a["state"].keys() == b["state"].keys()
    for pid in a["state"]:
        for k, v in a["state"][pid].items():
            assert torch.equal(v, b["state"][pid][k]), (pid, k)
    assert sched.state_dict() == sched2.state_dict()
    # A state that does not fit the optimiser is refused clearly.
    small = torch.nn.Linear(2, 2)
    other = torch.optim.Adam(small.parameters())
    with pytest.raises(CheckpointError, match="does not fit this optimiser"):
        resume.load_training_state(tmp_path, optimizer=other, scheduler=sched2)
    with pytest.raises(CheckpointError, match="does not fit this model"):
        resume.load_training_state(tmp_path, optimizer=other, scheduler=sched2, model=small)


def test_atomic_writes_leave_no_temp_files(tmp_path):
    ckpt.save_weights(tmp_path / "w.safetensors", _model(), _info(ModelConfig("rpnn", width=4)))
    ckpt.save_weights(tmp_path / "w.safetensors", _model(), _info(ModelConfig("rpnn", width=4)))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["w.safetensors"]
    assert (tmp_path / "w.safetensors").stat().st_mode & 0o777 == 0o644


def test_weights_io_does_not_import_training():
    """Inference reads weights through rpnn.models.checkpoint alone (layering, issue #9)."""
    code = (
        "import sys, rpnn.models.checkpoint\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[:2] in "
        "(['rpnn', 'training'], ['rpnn', 'data'], ['rpnn', 'planning']))\n"
        "print(bad)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_ddp_wrapper_is_unwrapped(tmp_path):
    """A DistributedDataParallel-wrapped model saves without the ``module.`` prefix."""
    import torch.distributed as dist

    model = _model()
    store = dist.HashStore()
    dist.init_process_group("gloo", store=store, rank=0, world_size=1)
    try:
        ddp = torch.nn.parallel.DistributedDataParallel(model)
        ckpt.save_weights(tmp_path / "w.safetensors", ddp, _info(ModelConfig("rpnn", width=4)))
    finally:
        dist.destroy_process_group()
    with safe_open(str(tmp_path / "w.safetensors"), framework="pt") as fh:
        assert not any(k.startswith("module.") for k in fh.keys())
    load_model(tmp_path / "w.safetensors")

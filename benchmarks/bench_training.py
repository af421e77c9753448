"""Training throughput on a CPU: precision, memory format, the hybrid loss, end to end.

    .venv/bin/python benchmarks/bench_training.py step --data /work/data/cemp2k
    .venv/bin/python benchmarks/bench_training.py train --data /work/data/cemp2k \\
        --baseline-src /path/to/old/checkout/src --rounds 2
    .venv/bin/python benchmarks/bench_training.py accuracy --data /work/data/cemp1k --epochs 6

``step``: one optimiser step (forward, loss, backward, Adam) of each model of the
registry at the ``cpu`` preset (width 16, 128 px, batch 8, its default loss) in four
modes, interleaved round by round so machine load hits every variant alike: float32
contiguous (how training ran before, here with the new loss), float32 channels-last,
bfloat16 autocast, and bfloat16 channels-last (the new ``cpu`` default). Reported:
median ms per map, maps/s, the speed-up over float32 contiguous, achieved GFLOP/s
(forward + backward FLOPs counted once with
:class:`torch.utils.flop_counter.FlopCounterMode`), and the hybrid loss's share of the
step.

``train``: one-epoch ``rpnn train`` runs (``cpu`` preset) on the same data, interleaved
round by round: the code before this change (``--baseline-src``), this code in float32
contiguous (``--no-amp --no-channels-last``) and this code with the preset's defaults
(bfloat16 channels-last on a CPU that has bf16). Reported: training maps/s (validation
included, as a user sees it), the speed-up over the code before (median over rounds of
the round's ratio), and the share of wall time outside the optimisation steps (data
loading, validation, logging, checkpoints).

``accuracy``: this code in float32 and in the fast mode, the same ``--epochs`` schedule
on the same data and seed: validation Dice of each and their difference in points.

Results: ``benchmarks/results/bench_training.json`` (``step`` and ``train`` sections)."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from rpnn.provenance import stamp

OUT = Path("benchmarks/results/bench_training.json")
MODES = {
    "f32": (False, "contiguous"),
    "f32-cl": (False, "channels_last"),
    "bf16": (True, "contiguous"),
    "bf16-cl": (True, "channels_last"),
}


def _meta() -> dict:
    return {
        "torch": torch.__version__,
        "threads": torch.get_num_threads(),
        "cpu_bf16": _bf16(),
    }


def _bf16() -> bool:
    from rpnn.training.precision import cpu_supports_bf16

    return cpu_supports_bf16()


def _save(section: str, payload: dict) -> None:
    data = json.loads(OUT.read_text()) if OUT.exists() else {}
    data[section] = {"provenance": stamp(), "meta": _meta(), **payload}
    OUT.write_text(json.dumps(data, indent=1) + "\n")


# ------------------------------------------------------------------------------ step


def _batch(data: str, batch: int):
    from rpnn.data.torch_dataset import RegionDataset

    ds = RegionDataset(data, split="train", resolution=128, in_memory=True)
    return torch.utils.data.default_collate([ds[i] for i in range(batch)])


def _flops(model, batch, loss) -> float:
    from torch.utils.flop_counter import FlopCounterMode

    from rpnn.training.loop import _loss_step
    from rpnn.training.precision import Mode

    with FlopCounterMode(display=False) as counter:
        value, _ = _loss_step(model, batch, torch.device("cpu"), loss, Mode("cpu"))
        value.backward()
    model.zero_grad(set_to_none=True)
    return float(counter.get_total_flops())


def _loss_time(model, batch, loss, mode) -> float:
    """Seconds of the loss alone (forward + backward) on this model's detached output."""
    from rpnn.models.base import SegOutput
    from rpnn.training.losses import total_loss

    with torch.no_grad(), mode.autocast():
        out = model(mode.batch(batch["input"]))

    def leaf(t):
        return None if t is None else t.float().detach().requires_grad_()

    out = SegOutput(leaf(out.logits), tuple(leaf(s) for s in out.side), leaf(out.patch_logits))
    t0 = time.perf_counter()
    value, _ = total_loss(out, batch["label"], loss)
    value.backward()
    return time.perf_counter() - t0


def run_step(args) -> None:
    from rpnn.models import ModelConfig, build_model
    from rpnn.training.config import default_loss
    from rpnn.training.loop import _loss_step
    from rpnn.training.losses import loss_preset
    from rpnn.training.precision import Mode

    torch.set_num_threads(args.threads)
    torch.use_deterministic_algorithms(True, warn_only=True)  # as the training loop on CPU
    batch = _batch(args.data, args.batch)
    rows = []
    for name in args.models.split(","):
        loss = loss_preset(default_loss(name))
        nets, modes = {}, {}
        for variant, (amp, fmt) in MODES.items():
            torch.manual_seed(0)
            model = build_model(ModelConfig(name, width=16))
            modes[variant] = mode = Mode("cpu", "bf16" if amp else "f32", fmt)
            nets[variant] = (mode.model(model), torch.optim.Adam(model.parameters(), 1e-3))
        flops = _flops(build_model(ModelConfig(name, width=16)), batch, loss)
        times = {v: [] for v in MODES}
        loss_times = {v: [] for v in MODES}
        for r in range(args.rounds + 2):
            for variant in MODES:
                model, opt = nets[variant]
                t0 = time.perf_counter()
                opt.zero_grad(set_to_none=True)
                value, _ = _loss_step(model, batch, torch.device("cpu"), loss, modes[variant])
                value.backward()
                opt.step()
                dt = time.perf_counter() - t0
                lt = _loss_time(model, batch, loss, modes[variant])
                if r >= 2:  # warm-up rounds
                    times[variant].append(dt)
                    loss_times[variant].append(lt)
        base = float(np.median(times["f32"]))
        for variant in MODES:
            med = float(np.median(times[variant]))
            row = {
                "model": name,
                "variant": variant,
                "ms_per_map": 1e3 * med / args.batch,
                "maps_per_s": args.batch / med,
                "speedup_vs_f32": base / med,
                "gflop_per_map": flops / args.batch / 1e9,
                "gflop_per_s": flops / med / 1e9,
                "loss_share": float(np.median(loss_times[variant])) / med,
            }
            rows.append(row)
            print(
                f"{name:5s} {variant:8s} {row['ms_per_map']:6.1f} ms/map  "
                f"x{row['speedup_vs_f32']:.2f}  {row['gflop_per_s']:5.0f} GFLOP/s  "
                f"loss {100 * row['loss_share']:4.1f} %",
                flush=True,
            )
    _save("step", {"batch": args.batch, "rounds": args.rounds, "rows": rows})


# ------------------------------------------------------------------------------ train


def _child(args) -> None:
    """Run one training in this process, timing the optimisation steps."""
    from rpnn.commands.train import build_config
    from rpnn.training import train

    # A step of the loop runs from the optimiser's zero_grad to the scheduler's step; the
    # scheduler's first step, in its constructor, has no zero_grad before it.
    step_time, started = [0.0], [None]
    adam, schedule = torch.optim.Adam, torch.optim.lr_scheduler.CosineAnnealingWarmRestarts
    real_zero_grad, real_schedule = adam.zero_grad, schedule.step

    def start(self, *a, **kw):
        started[0] = time.perf_counter()
        return real_zero_grad(self, *a, **kw)

    def stop(self, *a, **kw):
        try:
            return real_schedule(self, *a, **kw)
        finally:
            if started[0] is not None:
                step_time[0] += time.perf_counter() - started[0]
                started[0] = None

    adam.zero_grad, schedule.step = start, stop
    ns = argparse.Namespace(
        preset="cpu", model="rpnn", width=None, variant=None, loss=None, resolution=None,
        encoding=None, label=None, mark_radius=None, symmetries=None, fresh_pairs=None,
        epochs=args.epochs, batch=None, lr=None, workers=None, seed=None,
        device="cpu", no_amp=args.f32, no_channels_last=args.f32,
    )  # fmt: skip
    result = train(args.data, build_config(ns), args.out, progress=False)
    result["step_time_s"] = step_time[0]
    Path(args.result).write_text(json.dumps(result))


def _run(cmd: list[str], env: dict) -> None:
    out = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if out.returncode:
        sys.exit(f"{' '.join(cmd)} failed:\n{out.stderr[-2000:]}")


def _before(args, tmp: Path, tag: str) -> float:
    """Seconds of one epoch of ``rpnn train`` with the code before this change."""
    out = tmp / f"before-{tag}"
    cmd = [sys.executable, "-m", "rpnn.cli", "train", "--data", args.data, "--model", "rpnn",
           "--out", str(out), "--epochs", "1", "--device", "cpu", "--no-progress"]  # fmt: skip
    _run(cmd, {**os.environ, "PYTHONPATH": args.baseline_src})
    return float(json.loads((out / "config.json").read_text())["metrics"]["time_s"])


def _now(args, tmp: Path, tag: str, f32: bool, epochs: int) -> dict:
    """One ``rpnn train`` of this code (fast defaults, or ``--f32``): its result."""
    out, res = tmp / f"{tag}-run", tmp / f"{tag}.json"
    cmd = [sys.executable, __file__, "_child", "--data", args.data, "--out", str(out),
           "--epochs", str(epochs), "--result", str(res)]  # fmt: skip
    if f32:
        cmd.append("--f32")
    _run(cmd, {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[1] / "src")})
    return json.loads(res.read_text())


def run_train(args) -> None:
    """Epoch wall time, interleaved: before / f32 / fast, one epoch each, ``--rounds``."""
    from rpnn.data.reader import CempDataset

    n_train = len(CempDataset(args.data).split_indices("train"))
    epoch_s: dict[str, list[float]] = {"before": [], "f32": [], "fast": []}
    outside: dict[str, list[float]] = {"f32": [], "fast": []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            epoch_s["before"].append(_before(args, Path(tmp), str(r)))
            for name in ("f32", "fast"):
                res = _now(args, Path(tmp), f"{name}-{r}", name == "f32", 1)
                t = res["history"][0]["time_s"]
                epoch_s[name].append(t)
                outside[name].append(1.0 - res["step_time_s"] / t)
            print({k: [round(x, 1) for x in v] for k, v in epoch_s.items()}, flush=True)
    # Paired by round: a busy stretch of the shared machine slows one round, not one variant.
    runs = {
        name: {
            "epoch_s": times,
            "maps_per_s": n_train / float(np.median(times)),
            "speedup_vs_before": float(
                np.median([b / t for b, t in zip(epoch_s["before"], times, strict=True)])
            ),
            **({"outside_step_share": float(np.median(outside[name]))} if name in outside else {}),
        }
        for name, times in epoch_s.items()
    }
    _save("train", {"data": args.data, "train_maps": n_train, "rounds": args.rounds, "runs": runs})
    for name, r in runs.items():
        print(name, {k: v for k, v in r.items() if k != "epoch_s"})


def run_accuracy(args) -> None:
    """Validation Dice of this code in f32 and in the fast mode after one schedule."""
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("f32", "fast"):
            res = _now(args, Path(tmp), name, name == "f32", args.epochs)
            runs[name] = {
                "val_dice": res["val_dice"],
                "best_val_dice": res["best_val_dice"],
                "history": [
                    {k: h[k] for k in ("epoch", "train_loss", "val_dice", "time_s")}
                    for h in res["history"]
                ],
            }
            print(name, runs[name]["val_dice"], flush=True)
    diff = 100 * (runs["fast"]["val_dice"] - runs["f32"]["val_dice"])
    _save("accuracy", {"data": args.data, "epochs": args.epochs, "runs": runs, "diff_points": diff})
    print(f"fast - f32 validation Dice: {diff:+.2f} points")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("step")
    s.add_argument("--data", required=True)
    s.add_argument("--models", default="rpnn,unet,need,mpt")
    s.add_argument("--batch", type=int, default=8)
    s.add_argument("--rounds", type=int, default=8)
    s.add_argument("--threads", type=int, default=2)
    s.set_defaults(func=run_step)
    t = sub.add_parser("train")
    t.add_argument("--data", required=True)
    t.add_argument("--rounds", type=int, default=2)
    t.add_argument("--baseline-src", required=True, help="src/ of a checkout before this change")
    t.set_defaults(func=run_train)
    a = sub.add_parser("accuracy")
    a.add_argument("--data", required=True)
    a.add_argument("--epochs", type=int, default=6)
    a.set_defaults(func=run_accuracy)
    c = sub.add_parser("_child")
    for a in ("--data", "--out", "--result"):
        c.add_argument(a, required=True)
    c.add_argument("--epochs", type=int, required=True)
    c.add_argument("--f32", action="store_true")
    c.set_defaults(func=_child)
    args = ap.parse_args()
    args.func(args)


if __name__ == "__main__":
    main()

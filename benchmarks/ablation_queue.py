"""The training queue of issue #25: every row of Tables 1-3 with each seed, one at a time.

    .venv/bin/python benchmarks/ablation_queue.py status
    .venv/bin/python benchmarks/ablation_queue.py run [--data DIR] [--max-runs N]

The queue is ``reports/training/ablation/queue.yaml``: the recipe (a training preset), the
seeds and the rows. Runs are ordered seed by seed (every row's seed 0 first), and each run
trains into ``OUT/<row>-s<seed>/`` with ``rpnn train``. ``run`` trains the first run that is
not finished, resuming it (``--resume``) when it holds a resume point, scores it on the test
split (``rpnn evaluate --json`` into ``evaluate-test.json``), then the next, until the queue
is done, ``--max-runs`` runs have finished, or it is interrupted; an interrupted
run loses at most the epoch in progress (every epoch's files are written atomically), so
rerunning the same command continues where it stopped. The resume points and logs are
committed under the run folders as they go, so a later session picks them up.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import yaml

from rpnn.fileio import atomic_write_text
from rpnn.training.resume import LAST_STATE
from rpnn.training.rundir import read_run

QUEUE = Path(__file__).resolve().parents[1] / "reports" / "training" / "ablation" / "queue.yaml"
EVALUATION = "evaluate-test.json"


@dataclass(frozen=True)
class Run:
    """One training of the queue."""

    row: str
    model: str
    variant: str
    loss: str
    seed: int
    out: Path

    @property
    def name(self) -> str:
        return self.out.name

    def state(self) -> tuple[str, int, int]:
        """``("done" | "resumable" | "new", epochs finished, epochs asked)``."""
        rec, config = read_run(self.out)
        if rec is None:
            return "new", 0, 0
        done, total = int(rec.get("epoch", 0)), int(rec.get("epochs", config.epochs))
        if done >= total:
            return "done", done, total
        return ("resumable" if (self.out / LAST_STATE).is_file() else "new"), done, total

    @property
    def evaluation(self) -> Path:
        return self.out / EVALUATION

    def evaluate_command(self, data: str) -> list[str]:
        rpnn = str(Path(sys.executable).with_name("rpnn"))
        return [rpnn, "evaluate", "--data", data, "--checkpoint", str(self.out),
                "--split", "test", "--json", "--no-progress"]  # fmt: skip

    def command(self, data: str, preset: str) -> list[str]:
        cmd = [str(Path(sys.executable).with_name("rpnn")), "train", "--data", data,
               "--model", self.model, "--preset", preset, "--variant", self.variant,
               "--loss", self.loss, "--seed", str(self.seed), "--out", str(self.out),
               "--no-progress"]  # fmt: skip
        return cmd + (["--resume"] if self.state()[0] == "resumable" else [])


def load_queue(path: Path = QUEUE) -> tuple[dict, list[Run]]:
    """The queue's settings and its runs, in training order."""
    q = yaml.safe_load(path.read_text())
    root = path.parents[3] if not Path(q["out"]).is_absolute() else Path("/")
    out = root / q["out"]
    runs = [
        Run(
            r["name"], r["model"], r["variant"], r["loss"], int(seed), out / f"{r['name']}-s{seed}"
        )  # fmt: skip
        for seed in q["seeds"]
        for r in q["rows"]
    ]
    return q, runs


def status(runs: list[Run]) -> None:
    print("| run | model | variant | loss | seed | state | epochs | test Dice |")
    print("|---|---|---|---|---:|---|---:|---:|")
    for r in runs:
        state, done, total = r.state()
        dice = "–"
        if r.evaluation.is_file():
            dice = f"{100 * json.loads(r.evaluation.read_text())['dice_mean']:.2f} %"
        print(f"| {r.name} | {r.model} | {r.variant} | {r.loss} | {r.seed} | {state} | "
              f"{done}/{total or '–'} | {dice} |")  # fmt: skip


def run(q: dict, runs: list[Run], data: str | None, max_runs: int | None) -> int:
    finished = 0
    data = data or q["data"]
    for r in runs:
        if r.state()[0] == "done" and r.evaluation.is_file():
            continue
        if r.state()[0] != "done":
            cmd = r.command(data, q["preset"])
            print("$", " ".join(cmd), flush=True)
            code = subprocess.run(cmd, cwd=QUEUE.parents[3]).returncode
            if code != 0:
                print(f"{r.name}: rpnn train exited {code}; rerun to resume", file=sys.stderr)
                return code
        done = subprocess.run(r.evaluate_command(data), cwd=QUEUE.parents[3],
                              capture_output=True, text=True)  # fmt: skip
        if done.returncode != 0:
            print(f"{r.name}: rpnn evaluate failed: {done.stderr.strip()}", file=sys.stderr)
            return done.returncode
        atomic_write_text(r.evaluation, done.stdout)
        finished += 1
        if max_runs is not None and finished >= max_runs:
            break
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("status", help="each run's state")
    r = sub.add_parser("run", help="train the queue, one run at a time, resuming")
    r.add_argument("--data", help="the seed-0 CEMP dataset (default: the queue's)")
    r.add_argument("--max-runs", type=int, help="stop after this many runs finished")
    args = ap.parse_args()
    q, runs = load_queue()
    if args.cmd == "status":
        status(runs)
        return 0
    return run(q, runs, args.data, args.max_runs)


if __name__ == "__main__":
    sys.exit(main())

"""Figure experiments (Figs. 1, 6, 7): panels stored as ``.npz`` beside the records.

A panel's arrays (``occupancy`` (H, W) bool, ``start_xy``, ``goal_xy``, optional
``region`` (H, W) bool, ``tree`` (E, 2, 2), ``path_xy`` (N, 2)) go to
``OUT/arrays/<name>.npz`` *before* its record (which names the file) is appended, so a
record always has its arrays and the figure is redrawn from stored data alone.
Planning panels use one run with the seed ``run_seed(seed, "figure", scenario, run)``,
the same for every planner, and ``record_tree=True``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rpnn.evaluation.bench.harness import JobList, LazyProblems, PlanJob
from rpnn.evaluation.config import PlanningConfig
from rpnn.evaluation.experiments._common import Context, plan_models, plan_settings, run_planning
from rpnn.evaluation.figures import label
from rpnn.evaluation.resources import ensure_dataset
from rpnn.evaluation.runs import run_seed
from rpnn.evaluation.scenarios import pick_scenarios
from rpnn.fileio import atomic_output

KEY_FIELDS = ("scenario", "method")
ARRAYS = "arrays"


def save_arrays(ctx: Context, name: str, **arrays) -> str:
    """Write ``OUT/arrays/<name>.npz`` atomically; return its path relative to ``OUT``."""
    with atomic_output(ctx.out / ARRAYS / f"{name}.npz", suffix=".npz") as tmp:
        np.savez_compressed(tmp, **{k: v for k, v in arrays.items() if v is not None})
    return f"{ARRAYS}/{name}.npz"


def load_panel(out: Path, record: dict, title: str | None = None) -> dict:
    """Keyword arguments of :func:`rpnn.viz.render_problem` (plus ``occupancy``) of a record."""
    with np.load(out / record["arrays"]) as z:
        p = {k: z[k] for k in z.files}
    if title:
        p["title"] = title
    return p


@dataclass(frozen=True)
class PanelConfig(PlanningConfig):
    """A figure of planning panels (Figs. 1 and 7): the planning keys and the run shown.

    Parameters
    ----------
    run : int
        Run index whose seed the panels use.
    """

    run: int = 0

    def __post_init__(self) -> None:
        super().__post_init__()
        self._check_ints(("run",), 0)


def setup(ctx: Context, planners=(), models=()) -> tuple:
    """Dataset, scenarios, the planners that can run and their models' checkpoints (the
    models in ``models`` loaded too: ``predictors``)."""
    cfg = ctx.config
    ds = ensure_dataset(cfg.dataset, progress=ctx.progress)
    scenarios = pick_scenarios(ds)
    available, checkpoints, prov, missing = plan_models(ctx, list(planners), ds, models)
    predictors = {m: ctx.load_predictor(checkpoints[m], m) for m in models if m in checkpoints}
    skipped = {p: "no checkpoint" for p in planners if p not in available}
    skipped.update({m: why for m, why in missing.items()})
    ctx.save_resources({"checkpoints": prov, "skipped": skipped, "dataset": str(ds.root),
                        "scenarios": [s.__dict__ for s in scenarios]})  # fmt: skip
    return ds, scenarios, predictors, available, checkpoints


def panel_jobs(cfg: PanelConfig, scenarios, planners, problem) -> JobList:
    """One run per scenario and planner, seeded ``run_seed(seed, "figure", scenario, run)``
    (the same for every planner); ``problem(dataset index)`` reads a scenario's problem
    when a job needs it; warm-up runs on the first scenario."""
    jobs = [
        PlanJob(
            {
                "experiment": cfg.experiment,
                "scale": cfg.scale,
                "scenario": sc.number,
                "family": sc.family,
                "sample_index": sc.index,
                "method": name,
                "planner": name,
                "run": cfg.run,
                "seed": run_seed(cfg.seed, "figure", sc.number, cfg.run),
            },
            k,
        )
        for k, sc in enumerate(scenarios)
        for name in planners
    ]
    warm = [PlanJob({"planner": n, "seed": 0}, 0) for n in planners] if cfg.warmup else []
    return JobList(LazyProblems([sc.index for sc in scenarios], problem), jobs, warmup=warm)


def collect_trees(ctx: Context, scenario_numbers, planner_names) -> None:
    """One recorded run with its tree per scenario and planner."""
    cfg = ctx.config
    ds, scenarios, _, planners, checkpoints = setup(ctx, planner_names)
    shown = [sc for sc in scenarios if sc.number in scenario_numbers]
    if not shown:
        return

    def finish(rec: dict) -> dict:
        """Store the panel's arrays before the record that names them."""
        arrays = rec.pop("_arrays")
        s = ds[rec["sample_index"]]
        rec["arrays"] = save_arrays(
            ctx, f"s{rec['scenario']}-{rec['method']}", occupancy=s.occupancy,
            start_xy=s.start_xy, goal_xy=s.goal_xy, **arrays,
        )  # fmt: skip
        return rec

    jobs = panel_jobs(cfg, shown, planners, lambda i: ds[i].problem())
    settings = plan_settings(cfg, ctx, checkpoints, record_tree=True)
    run_planning(ctx, jobs, KEY_FIELDS, settings, finish=finish)


def tree_title(r: dict, prefix: str = "") -> str:
    """Two-line panel title: planner and total time, then vertices (and a failure mark)."""
    ok = "" if r["success"] else ", cost > target"
    return (
        f"{prefix}{label(r['planner'])} using {r['total_time_s']:.3f} s\n"
        f"{r['vertices']} vertices{ok}"
    )


def summarise(records: list[dict]) -> dict:
    """The figure's records without the array file names."""
    return {"panels": [{k: v for k, v in r.items() if k != "arrays"} for r in records]}

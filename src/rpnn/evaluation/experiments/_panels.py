"""Figure experiments (Figs. 1, 6, 7): panels stored as ``.npz`` beside the records.

A panel's arrays (``occupancy`` (H, W) bool, ``start_xy``, ``goal_xy``, optional
``region`` (H, W) bool, ``tree`` (E, 2, 2), ``path_xy`` (N, 2)) go to
``OUT/arrays/<name>.npz`` *before* its record (which names the file) is appended, so a
record always has its arrays and the figure is redrawn from stored data alone.
Planning panels use one run with the seed ``run_seed(seed, "figure", scenario, run)``,
the same for every planner, and ``record_tree=True``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from tqdm.auto import tqdm

from rpnn.evaluation.experiments._common import Context, load_predictors, termination
from rpnn.evaluation.figures import label
from rpnn.evaluation.methods import build_planners, needed_models
from rpnn.evaluation.resources import ensure_dataset
from rpnn.evaluation.runs import plan_record, run_seed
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


def setup(ctx: Context, planners=(), models=()) -> tuple:
    """Dataset, scenarios, loaded models and planner objects of a figure experiment."""
    cfg = ctx.config
    ds = ensure_dataset(cfg.dataset, progress=ctx.progress)
    scenarios = pick_scenarios(ds)
    predictors, prov, missing = load_predictors(
        ctx, list(dict.fromkeys([*needed_models(planners), *models])), ds
    )
    built = build_planners(planners, predictors, cfg.bias)
    skipped = {p: "no checkpoint" for p in planners if p not in built}
    skipped.update({m: why for m, why in missing.items()})
    ctx.save_resources({"checkpoints": prov, "skipped": skipped, "dataset": str(ds.root),
                        "scenarios": [s.__dict__ for s in scenarios]})  # fmt: skip
    return ds, scenarios, predictors, built


def collect_trees(ctx: Context, scenario_numbers, planner_names) -> None:
    """One recorded run with its tree per scenario and planner."""
    from rpnn.oracle import shortest_path

    cfg = ctx.config
    ds, scenarios, _, planners = setup(ctx, planner_names)
    store = ctx.store(KEY_FIELDS)
    todo = [
        (sc, name, pl) for sc in scenarios if sc.number in scenario_numbers
        for name, pl in planners.items() if not store.done((sc.number, name))
    ]  # fmt: skip
    if not todo:
        return
    term = termination(cfg)
    if cfg.warmup:
        p0 = ds[scenarios[0].index].problem()
        for pl in planners.values():
            plan_record(pl, p0, shortest_path(p0).cost, 0, term)
    for sc, name, pl in tqdm(todo, desc=cfg.experiment, disable=not ctx.progress):
        s = ds[sc.index]
        problem = s.problem()
        c_star = shortest_path(problem).cost
        seed = run_seed(cfg.seed, "figure", sc.number, cfg.run)
        rec, res = plan_record(pl, problem, c_star, seed, term, record_tree=True)
        arrays = save_arrays(
            ctx, f"s{sc.number}-{name}", occupancy=s.occupancy, start_xy=s.start_xy,
            goal_xy=s.goal_xy, region=res.region, tree=res.tree, path_xy=res.path_xy,
        )  # fmt: skip
        store.append({
            "experiment": cfg.experiment, "scale": cfg.scale, "scenario": sc.number,
            "family": sc.family, "sample_index": sc.index, "method": name, "planner": name,
            "run": cfg.run, "seed": seed, **rec, "arrays": arrays,
        })  # fmt: skip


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

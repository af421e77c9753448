"""Table 4: planning on the scenarios (50 runs each), a split part, and a ``b_h`` sweep.

Parts (field ``part`` of every record)
    ``scenarios``: the seven scenarios of :mod:`rpnn.evaluation.scenarios` (one per
    family), ``runs`` independent runs each, every configured planner on every run with
    the same seed. ``split``: the first ``split_problems_per_family`` test problems of
    each family, one run per planner (``scenario`` is ``null``). ``bias``:
    ``sweep_planner`` with each ``b_h`` in ``sweep_biases``, ``sweep_runs`` runs per
    scenario.
Runs
    A configuration of the evaluation harness (:mod:`rpnn.evaluation.bench.harness`):
    :func:`table4_jobs` maps the three parts onto one job list, and :func:`collect` runs
    it on the executor of ``rpnn reproduce --executor`` (this process by default), skipping
    the keys ``records.jsonl`` holds (:data:`KEY_FIELDS`).
Record
    ``experiment, scale, part, scenario, family, sample_index, planner, bias, run, seed,
    success, cost, c_star, cost_ratio, vertices, samples, plan_time_s, inference_time_s,
    total_time_s, first_solution_samples, region_cells, backend, precision``. ``c*`` is
    the oracle's exact cost; the stop rule is ``cost <= (1 + epsilon) c*`` or
    ``max_samples`` samples.
Statistic
    The paper's Table 4 gives "the average calculation time" (§4.3): its cells, its time
    cuts and the paper-target checks here use the **mean** over the runs; the median and
    quartiles stand beside every mean, and the median-based cuts are kept under their own
    keys (``median_reductions``, ``median_plan_time_reductions``). Fig. 8 shows medians
    and IQRs, with the mean marked.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

from rpnn.errors import ConfigError
from rpnn.evaluation import paper
from rpnn.evaluation.bench.harness import JobList, LazyProblems, PlanJob
from rpnn.evaluation.config import PlanningConfig
from rpnn.evaluation.experiments._common import Context, plan_models, plan_settings, run_planning
from rpnn.evaluation.experiments._table4_summary import (
    OURS,
    summarise,
)
from rpnn.evaluation.figures import fig8_boxplots
from rpnn.evaluation.report import (
    fmt_mean_iqr,
    fmt_pct,
    markdown_table,
    provenance_section,
    write_json,
)
from rpnn.evaluation.resources import ensure_dataset
from rpnn.evaluation.runs import run_seed
from rpnn.evaluation.scenarios import pick_scenarios, split_problems
from rpnn.fileio import atomic_write_text
from rpnn.planners import planner_entry

log = logging.getLogger(__name__)

KEY_FIELDS = ("part", "scenario", "sample_index", "planner", "bias", "run")
__all__ = [
    "KEY_FIELDS",
    "Config",
    "Table4Config",
    "cfg_bias",
    "collect",
    "summarise",
    "table4_jobs",
    "write_report",
]


# ------------------------------------------------------------------------------ config


@dataclass(frozen=True)
class Table4Config(PlanningConfig):
    """Table 4's config: the planning keys and its three parts.

    Parameters
    ----------
    runs : int
        Independent runs per scenario and planner (paper: 50).
    split_problems_per_family : int
        The second part: this many test problems per family, one run each.
    sweep_planner, sweep_biases, sweep_runs : str, tuple of float, int
        The ``b_h`` sweep (no sweep without biases).
    """

    runs: int = 50
    split_problems_per_family: int = 0
    sweep_planner: str = OURS
    sweep_biases: tuple[float, ...] = ()
    sweep_runs: int = 20

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "sweep_biases", tuple(float(b) for b in self.sweep_biases))
        self._check_ints(("runs", "sweep_runs"), 1)
        self._check_ints(("split_problems_per_family",), 0)
        for b in self.sweep_biases:
            if not 0.0 <= b <= 1.0:
                self._fail(f"a bias must lie in [0, 1], got {b}")
        if self.sweep_biases:
            self._check_planners((self.sweep_planner,))


Config = Table4Config


# ----------------------------------------------------------------------------- collect


def cfg_bias(cfg, planner: str) -> float | None:
    """``b_h`` a neural planner runs with (``None`` for the others)."""
    from rpnn.planning import DEFAULT_BIAS

    if not planner_entry(planner).needs_model:
        return None
    return DEFAULT_BIAS if cfg.bias is None else float(cfg.bias)


def table4_jobs(cfg: Table4Config, scenarios, split, planners, sweep_biases, problem) -> JobList:
    """Table 4's job list: its three parts, in record order.

    Parameters
    ----------
    cfg : Table4Config
    scenarios : list of Scenario
    split : list of (int, str)
        ``(dataset index, family)`` of the split part's problems.
    planners : list of str
        The planners that run (in the config's order).
    sweep_biases : sequence of float
        The sweep's ``b_h`` values (empty: no sweep).
    problem : callable
        ``problem(dataset index) -> PlanningProblem``, called only for the problems a job
        still needs.

    Returns
    -------
    JobList
        Problems indexed by first use (scenarios, then split problems); every planner of
        one run has the seed ``run_seed(seed, part, unit, run)`` (unit: the scenario's
        number, a split problem's dataset index); warm-up runs (seed 0, scenario 1) when
        ``cfg.warmup``.
    """
    indices = list(dict.fromkeys([sc.index for sc in scenarios] + [i for i, _ in split]))
    at = {idx: k for k, idx in enumerate(indices)}
    base = {"experiment": "table4", "scale": cfg.scale}
    jobs = []

    def add(part, scenario, family, idx, planner, bias, run, seed):
        head = {**base, "part": part, "scenario": scenario, "family": family,
                "sample_index": idx, "planner": planner, "bias": bias, "run": run,
                "seed": seed}  # fmt: skip
        jobs.append(PlanJob(head, at[idx]))

    for sc in scenarios:
        for r in range(cfg.runs):
            seed = run_seed(cfg.seed, "scenarios", sc.number, r)
            for name in planners:
                add("scenarios", sc.number, sc.family, sc.index, name, cfg_bias(cfg, name), r,
                    seed)  # fmt: skip
    for idx, family in split:
        seed = run_seed(cfg.seed, "split", idx, 0)
        for name in planners:
            add("split", None, family, idx, name, cfg_bias(cfg, name), 0, seed)
    for sc in scenarios if sweep_biases else ():
        for r in range(cfg.sweep_runs):
            seed = run_seed(cfg.seed, "bias", sc.number, r)
            for b in sweep_biases:
                add("bias", sc.number, sc.family, sc.index, cfg.sweep_planner, b, r, seed)
    warm = []
    if cfg.warmup and scenarios:  # numba kernels, torch: outside every measurement
        first = at[scenarios[0].index]
        warm = [PlanJob({"planner": n, "bias": cfg_bias(cfg, n), "seed": 0}, first)
                for n in planners]  # fmt: skip
        warm += [PlanJob({"planner": cfg.sweep_planner, "bias": b, "seed": 0}, first)
                 for b in sweep_biases]  # fmt: skip
    return JobList(LazyProblems(indices, problem), jobs, warmup=warm)


def collect(ctx: Context) -> None:
    """Run every missing run of the experiment, appending one record per run."""
    cfg = ctx.config
    if not cfg.planners:
        raise ConfigError("table4 config: `planners` is empty; list at least one planner")
    ds = ensure_dataset(cfg.dataset, progress=ctx.progress)
    scenarios = pick_scenarios(ds)
    split = [(i, ds[i].family) for i in split_problems(ds, cfg.split_problems_per_family)]
    sweep_names = [cfg.sweep_planner] if cfg.sweep_biases else []
    named = list(dict.fromkeys([*cfg.planners, *sweep_names]))
    available, checkpoints, prov, missing = plan_models(ctx, named, ds)
    model = {p: planner_entry(p).model for p in named}
    skipped = {p: missing[m] for p, m in model.items() if m in missing}
    ctx.save_resources({
        "checkpoints": prov, "skipped": skipped,
        "scenarios": [sc.__dict__ for sc in scenarios], "dataset": str(ds.root),
        "dataset_sha256": ds.manifest.get("dataset_sha256"),
    })  # fmt: skip
    planners = [p for p in cfg.planners if p in available]
    biases = cfg.sweep_biases if cfg.sweep_planner in available else ()
    jobs = table4_jobs(cfg, scenarios, split, planners, biases, lambda i: ds[i].problem())
    run_planning(ctx, jobs, KEY_FIELDS, plan_settings(cfg, ctx, checkpoints))


def _beyond_md(summary: dict) -> str:
    beyond = summary.get("beyond") or {}
    if not beyond:
        return "(OMPL's Informed RRT* / BIT* or our RPNN planners were not run)\n"
    lines = []
    for key, v in beyond.items():
        verdict = "**holds**" if v["holds"] else "**does not hold**"
        lines.append(
            f"- {key}, mean total time pooled over the scenario runs: {verdict} "
            f"({v['ours_s']:.4f} s vs {v['rival_s']:.4f} s; medians {v['ours_median_s']:.4f} "
            f"s vs {v['rival_median_s']:.4f} s; lower mean in {v['scenarios_faster']} of "
            f"{v['scenarios']} scenarios)"
        )
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------- report


def _planner_order(records) -> list[str]:
    seen = list(dict.fromkeys(r["planner"] for r in records if r["part"] == "scenarios"))
    first = [p for p in paper.TABLE4_PLANNERS if p in seen]
    return first + [p for p in seen if p not in first]


def _table4_md(summary: dict, planners: list[str]) -> str:
    by = {(g["scenario"], g["planner"]): g for g in summary["scenarios"]}
    fam = {g["scenario"]: (g["family"], g["sample_index"]) for g in summary["scenarios"]}
    rows = []
    for k in sorted(fam):
        ppr = paper.TABLE4.get(k, {})
        label = f"Scenario {k} ({fam[k][0]}, #{fam[k][1]})"
        for j, (what, cell) in enumerate(
            (
                ("Vertices", lambda g: fmt_mean_iqr(g["vertices"], 0)),
                ("Time (sec)", lambda g: fmt_mean_iqr(g["total_time_s"], 3)),
                ("Success Rate", lambda g: fmt_pct(g["success_rate"])),
            )
        ):
            row = [label if j == 0 else "", what]
            for p in planners:
                g = by.get((k, p))
                txt = cell(g) if g else "–"
                if p in ppr:
                    v = ppr[p][j]
                    txt += f" ({v:.0%})" if j == 2 else f" ({v:g})"
                row.append(txt)
            rows.append(row)
    return markdown_table(["", "", *planners], rows, "ll" + "r" * len(planners))


def _overall_md(groups: list[dict], planners: list[str], label: str) -> str:
    by = {g["planner"]: g for g in groups}
    rows = []
    for p in planners:
        g = by.get(p)
        if g:
            rows.append([
                p, g["n"], fmt_pct(g["success_rate"], 1), fmt_mean_iqr(g["vertices"], 0),
                fmt_mean_iqr(g["plan_time_s"], 4), fmt_mean_iqr(g["inference_time_s"], 4),
                fmt_mean_iqr(g["total_time_s"], 4), fmt_mean_iqr(g["cost_ratio"], 3),
            ])  # fmt: skip
    header = [label, "runs", "success", "vertices", "plan s", "inference s", "total s", "cost/c*"]
    return markdown_table(header, rows)


#: What each reductions table of the summary cuts, for its header.
_REDUCTION_LABELS = {
    "reductions": "mean total time",
    "plan_time_reductions": "mean planning time",
    "median_reductions": "median total time",
    "median_plan_time_reductions": "median planning time",
}


def _reductions_md(summary: dict, key: str = "reductions") -> str:
    red = summary[key]
    if not red:
        return f"(no {OURS} records: no time reductions)\n"
    numbers = sorted({g["scenario"] for g in summary["scenarios"]})
    header = [f"{_REDUCTION_LABELS[key]}: {OURS} vs", *[f"S{k}" for k in numbers]]
    header += ["min", "max", "overall"]
    rows = [
        [rival, *[fmt_pct(v["per_scenario"][str(k)]) for k in numbers],
         fmt_pct(v["min"]), fmt_pct(v["max"]), fmt_pct(v["overall"])]
        for rival, v in red.items()
    ]  # fmt: skip
    return markdown_table(header, rows)


def _targets_md(summary: dict) -> str:
    lines = []
    names = {
        "cut_vs_rrt_star": "time cut vs RRT* >= 90 % in every scenario",
        "cut_vs_need-rrt-star": "time cut vs NEED-RRT* >= 29 % in every scenario (paper 29-73 %)",
        "cut_vs_mpt-rrt-star": "time cut vs MPT-RRT* >= 29 % in every scenario (paper 29-73 %)",
        "success_100": "RPNN-RRT* succeeds in 100 % of runs in every scenario",
        "success_100_robust": "robust rpnn-rrt-star: 100 % success in every scenario",
    }
    for key, label in names.items():
        t = summary["targets"].get(key)
        if t is None:
            lines.append(f"- {label}: **not tested** (method not run)")
            continue
        ours = fmt_pct(t["ours_min"], 1)
        if "ours_max" in t:
            ours += f" to {fmt_pct(t['ours_max'], 1)}"
        verdict = "**holds**" if t["holds"] else "**does not hold**"
        lines.append(f"- {label}: {verdict} (ours: {ours})")
    return "\n".join(lines) + "\n"


def _sweep_md(summary: dict) -> str:
    groups = summary["bias_sweep"]["by_bias"]
    if not groups:
        return "(no b_h sweep in this config)\n"
    rows = [
        [g["planner"], f"{g['bias']:g}", g["n"], fmt_pct(g["success_rate"], 1),
         fmt_mean_iqr(g["vertices"], 0), fmt_mean_iqr(g["total_time_s"], 4)]
        for g in sorted(groups, key=lambda g: g["bias"])
    ]  # fmt: skip
    return markdown_table(["planner", "b_h", "runs", "success", "vertices", "total s"], rows)


def write_report(ctx: Context, records: list[dict], summary: dict, prov: dict) -> None:
    """``summary.json``, ``report.md`` and ``fig8.png`` from the records."""
    write_json(ctx.out / "summary.json", {"experiment": "table4", **summary})
    res = ctx.resources()
    planners = _planner_order(records)
    fig = fig8_boxplots(records, planners, ctx.out / "fig8.png")
    cfg = ctx.config
    skipped = res.get("skipped") or {}
    parts = [
        f"# Table 4 — optimal path planning ({cfg.scale} scale)\n",
        "Cells: **mean** / median [q1–q3] over the runs (the paper's Table 4 gives \"the "
        'average calculation time", §4.3: its time cuts and the claims below use the mean; '
        "the median and IQR stand beside it, as in Fig. 8), success rate; in parentheses the "
        "paper's value for its four methods. Time (sec) is the total time of a run: region "
        "inference plus planning (the model loads once, before the runs). The stop rule is "
        "the paper's: "
        f"cost <= {1 + cfg.epsilon:g} c* (c* = the exact optimal cost from the oracle) or "
        f"{cfg.max_samples} samples; a failed run counts with the time and vertices it "
        "spent. Region planners sample the region with b_h = "
        f"{cfg_bias(cfg, OURS)} (the robust rpnn-rrt-star starts its adaptive share "
        "there).\n",
        "**Scenarios.** The paper shows five unnamed test maps; we use all seven CEMP "
        "families, one scenario each: the test-split problem whose detour ratio "
        "c*/|goal − start| is the family's (lower) median, ties to the lowest index. Our "
        "scenario k is *not* the paper's scenario k: the paper's values are beside ours "
        "for scale only.\n",
    ]
    if skipped:
        parts.append("**Not run** (no checkpoint): " + ", ".join(
            f"{p} ({why})" for p, why in skipped.items()) + ".\n")  # fmt: skip
    parts += [
        f"{cfg.runs} runs per scenario and planner, the same seed for every planner on one run.\n",
        _table4_md(summary, planners),
        "\n## Time reductions of RPNN-RRT* (mean total time, as the paper)\n",
        _reductions_md(summary),
        "\nPlanning time alone (mean; inference left out; on a CPU the network's inference "
        "can outweigh the planning it saves):\n",
        _reductions_md(summary, "plan_time_reductions"),
        "\nThe same cuts of the **median** (total time, then planning time alone; a few slow "
        "runs move the mean, not the median):\n",
        _reductions_md(summary, "median_reductions"),
        "\n",
        _reductions_md(summary, "median_plan_time_reductions"),
        "\n## The paper's claims (on the mean total time)\n",
        _targets_md(summary),
        "\n## Beyond the paper: against OMPL\n",
        _beyond_md(summary),
        "\n## All scenario runs pooled (mean / median [q1–q3])\n",
        _overall_md(summary["overall"], planners, "planner"),
        "\n## Many test problems (one run each; mean / median [q1–q3])\n",
        (
            _overall_md(summary["split"]["overall"], planners, "planner")
            if summary["split"]["overall"]
            else "(no split part in this config)\n"
        ),  # fmt: skip
        "\n## b_h sweep (all scenarios pooled; mean / median [q1–q3])\n",
        _sweep_md(summary),
        "\n## Figure 8\n",
        (f"![Fig. 8]({fig.name})\n" if fig else "(no records)\n"),
        "\n" + provenance_section(prov, res.get("checkpoints")),
    ]
    atomic_write_text(ctx.out / "report.md", "\n".join(parts))

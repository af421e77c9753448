"""Table 4: planning on the scenarios (50 runs each), a split part, and a ``b_h`` sweep.

Parts (field ``part`` of every record)
    ``scenarios``: the seven scenarios of :mod:`rpnn.evaluation.scenarios` (one per
    family), ``runs`` independent runs each, every configured planner on every run with
    the same seed. ``split``: the first ``split_problems_per_family`` test problems of
    each family, one run per planner (``scenario`` is ``null``). ``bias``:
    ``sweep_planner`` with each ``b_h`` in ``sweep_biases``, ``sweep_runs`` runs per
    scenario.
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

from tqdm.auto import tqdm

from rpnn.errors import ConfigError
from rpnn.evaluation import paper
from rpnn.evaluation.experiments._common import Context, load_predictors, termination
from rpnn.evaluation.figures import fig8_boxplots
from rpnn.evaluation.methods import build_planners, needed_models
from rpnn.evaluation.report import (
    fmt_mean_iqr,
    fmt_pct,
    markdown_table,
    provenance_section,
    write_json,
)
from rpnn.evaluation.resources import ensure_dataset
from rpnn.evaluation.runs import plan_record, run_seed
from rpnn.evaluation.scenarios import pick_scenarios, split_problems
from rpnn.evaluation.stats import group_records, reduction, summarise_runs
from rpnn.fileio import atomic_write_text
from rpnn.planners import planner_entry

log = logging.getLogger(__name__)

KEY_FIELDS = ("part", "scenario", "sample_index", "planner", "bias", "run")
#: The paper's RPNN-RRT* (hard mask, fixed b_h), whose claims the targets test.
OURS = "rpnn-rrt-star-paper"
#: The library's robust default, held to the paper's 100 % success claim too.
ROBUST = "rpnn-rrt-star"
#: Methods RPNN-RRT*'s time is compared with (those present in the records).
RIVALS = (
    "rrt-star",
    "need-rrt-star",
    "mpt-rrt-star",
    "informed-rrt-star",
    "ompl-rrt-star",
    "ompl-informed-rrt-star",
    "ompl-bit-star",
)


# ----------------------------------------------------------------------------- collect


def _jobs(cfg, scenarios, split_idx, planners, sweep):
    """Every (record head, planner object, problem index) of the experiment, in run order."""
    base = {"experiment": "table4", "scale": cfg.scale}
    for sc in scenarios:
        for r in range(cfg.runs):
            seed = run_seed(cfg.seed, "scenarios", sc.number, r)
            for name, pl in planners.items():
                head = {**base, "part": "scenarios", "scenario": sc.number, "family": sc.family,
                        "sample_index": sc.index, "planner": name,
                        "bias": cfg_bias(cfg, name), "run": r, "seed": seed}  # fmt: skip
                yield head, pl, sc.index
    for idx, family in split_idx:
        seed = run_seed(cfg.seed, "split", idx, 0)
        for name, pl in planners.items():
            head = {**base, "part": "split", "scenario": None, "family": family,
                    "sample_index": idx, "planner": name, "bias": cfg_bias(cfg, name),
                    "run": 0, "seed": seed}  # fmt: skip
            yield head, pl, idx
    for sc in scenarios if sweep else ():
        for r in range(cfg.sweep_runs):
            seed = run_seed(cfg.seed, "bias", sc.number, r)
            for b, pl in sweep.items():
                head = {**base, "part": "bias", "scenario": sc.number, "family": sc.family,
                        "sample_index": sc.index, "planner": cfg.sweep_planner, "bias": b,
                        "run": r, "seed": seed}  # fmt: skip
                yield head, pl, sc.index


def cfg_bias(cfg, planner: str) -> float | None:
    """``b_h`` a neural planner runs with (``None`` for the others)."""
    from rpnn.planning import DEFAULT_BIAS

    if not planner_entry(planner).needs_model:
        return None
    return DEFAULT_BIAS if cfg.bias is None else float(cfg.bias)


def collect(ctx: Context) -> None:
    """Run every missing run of the experiment, appending one record per run."""
    from rpnn.oracle import shortest_path

    cfg = ctx.config
    if not cfg.planners:
        raise ConfigError("table4 config: `planners` is empty; list at least one planner")
    ds = ensure_dataset(cfg.dataset, progress=ctx.progress)
    scenarios = pick_scenarios(ds)
    fam_of = {sc.index: sc.family for sc in scenarios}
    split_idx = split_problems(ds, cfg.split_problems_per_family)
    split_idx = [(i, ds[i].family) for i in split_idx]
    fam_of.update(dict(split_idx))
    sweep_names = [cfg.sweep_planner] if cfg.sweep_biases else []
    predictors, prov, missing = load_predictors(
        ctx, needed_models(list(cfg.planners) + sweep_names), ds
    )
    planners = build_planners(cfg.planners, predictors, cfg.bias)
    sweep = {}
    if cfg.sweep_biases and planner_entry(cfg.sweep_planner).model in predictors:
        for b in cfg.sweep_biases:
            sweep[b] = build_planners([cfg.sweep_planner], predictors, b)[cfg.sweep_planner]
    model = {p: planner_entry(p).model for p in list(cfg.planners) + sweep_names}
    skipped = {p: missing[m] for p, m in model.items() if m in missing}
    ctx.save_resources({
        "checkpoints": prov, "skipped": skipped,
        "scenarios": [sc.__dict__ for sc in scenarios], "dataset": str(ds.root),
        "dataset_sha256": ds.manifest.get("dataset_sha256"),
    })  # fmt: skip
    store = ctx.store(KEY_FIELDS)
    todo = [j for j in _jobs(cfg, scenarios, split_idx, planners, sweep) if not store.done(j[0])]
    if not todo:
        return
    term = termination(cfg)
    problems: dict[int, tuple] = {}

    def problem(idx):
        if idx not in problems:
            if len(problems) > 64:
                problems.clear()
            p = ds[idx].problem()
            problems[idx] = (p, shortest_path(p).cost)
        return problems[idx]

    if cfg.warmup:  # compile numba kernels, start torch: outside every measurement
        p, c = problem(scenarios[0].index)
        for pl in list(planners.values()) + list(sweep.values()):
            plan_record(pl, p, c, 0, term)
    for head, pl, idx in tqdm(todo, desc="table4", unit="run", disable=not ctx.progress):
        p, c = problem(idx)
        rec, _ = plan_record(pl, p, c, head["seed"], term)
        store.append({**head, **rec})


# ----------------------------------------------------------------------------- summary


def _stats_by(records, fields):
    return [
        {**dict(zip(fields, key)), **summarise_runs(rs)}
        for key, rs in group_records(records, fields).items()
    ]


def _stat(stats: dict | None, metric: str = "total_time_s", stat: str = "mean"):
    """``stat`` (``"mean"`` or ``"median"``) of ``metric`` in one group's statistics."""
    return stats[metric][stat] if stats else None


def summarise(records: list[dict]) -> dict:
    """Statistics of the records (a pure function of them).

    Returns
    -------
    dict
        ``scenarios`` (per scenario and planner), ``overall`` (per planner over all
        scenario runs), ``split`` (per planner, and per family and planner),
        ``bias_sweep`` (per ``b_h``, and per scenario and ``b_h``), ``reductions``
        (RPNN-RRT*'s cut of the **mean** total time vs each rival, per scenario and
        overall, as the paper computes it), ``plan_time_reductions`` (the same for planning
        time alone, inference left out), ``median_reductions`` and
        ``median_plan_time_reductions`` (the same cuts of the median), ``targets``
        (whether the paper's claims hold, on the mean) and ``beyond`` (against OMPL).
    """
    sc = [r for r in records if r["part"] == "scenarios"]
    sp = [r for r in records if r["part"] == "split"]
    bs = [r for r in records if r["part"] == "bias"]
    out = {
        "scenarios": _stats_by(sc, ("scenario", "family", "sample_index", "planner")),
        "overall": _stats_by(sc, ("planner",)),
        "split": {
            "overall": _stats_by(sp, ("planner",)),
            "by_family": _stats_by(sp, ("family", "planner")),
        },
        "bias_sweep": {
            "by_bias": _stats_by(bs, ("planner", "bias")),
            "by_scenario": _stats_by(bs, ("scenario", "family", "planner", "bias")),
        },
    }
    out["reductions"] = _reductions(out)
    out["plan_time_reductions"] = _reductions(out, "plan_time_s")
    out["median_reductions"] = _reductions(out, stat="median")
    out["median_plan_time_reductions"] = _reductions(out, "plan_time_s", stat="median")
    out["targets"] = _targets(out)
    out["beyond"] = _beyond(out)
    return out


def _reductions(s: dict, metric: str = "total_time_s", stat: str = "mean") -> dict:
    by = {(g["scenario"], g["planner"]): g for g in s["scenarios"]}
    overall = {g["planner"]: g for g in s["overall"]}
    numbers = sorted({g["scenario"] for g in s["scenarios"]})
    out = {}
    if OURS not in overall:
        return out
    for rival in RIVALS:
        if rival not in overall:
            continue
        per = {
            str(k): reduction(
                _stat(by.get((k, OURS)), metric, stat), _stat(by.get((k, rival)), metric, stat)
            )
            for k in numbers
        }
        vals = [v for v in per.values() if v is not None]
        out[rival] = {
            "per_scenario": per,
            "overall": reduction(
                _stat(overall[OURS], metric, stat), _stat(overall[rival], metric, stat)
            ),
            "min": min(vals) if vals else None,
            "max": max(vals) if vals else None,
        }
    return out


def _targets(s: dict) -> dict:
    """The paper's claims, tested on the mean total time (``reductions``) as it states them."""
    red = s["reductions"]
    t = paper.TARGETS
    out = {}
    if "rrt-star" in red:
        v = red["rrt-star"]["min"]
        out["cut_vs_rrt_star"] = {
            "paper": "90-91 %", "statistic": "mean", "ours_min": v,
            "holds": v is not None and v >= t["cut_vs_rrt_star_min"],
        }  # fmt: skip
    for rival in ("need-rrt-star", "mpt-rrt-star"):
        if rival in red:
            v = red[rival]["min"]
            out[f"cut_vs_{rival}"] = {
                "paper": "29-73 %", "statistic": "mean", "ours_min": v,
                "ours_max": red[rival]["max"],
                "holds": v is not None and v >= t["cut_vs_neural_min"],
            }  # fmt: skip
    for key, planner in (("success_100", OURS), ("success_100_robust", ROBUST)):
        rates = [g["success_rate"] for g in s["scenarios"] if g["planner"] == planner]
        if rates:
            out[key] = {
                "paper": "100 %", "ours_min": min(rates),
                "holds": all(r >= t["success_rate"] for r in rates),
            }  # fmt: skip
    return out


#: Beyond the paper: our neural planners against OMPL's strongest anytime planners.
BEYOND_OURS = ("rpnn-rrt-star-paper", "rpnn-rrt-star", "rpnn-informed-rrt-star")
BEYOND_RIVALS = ("ompl-informed-rrt-star", "ompl-bit-star")


def _beyond(s: dict) -> dict:
    """Mean total time of each of ours vs each OMPL rival, per scenario and pooled.

    ``holds`` asks for a lower pooled mean total time than the rival (the statistic of
    the paper's Table 4); ``scenarios_faster`` counts the scenarios with a lower mean.
    The pooled medians stand beside (``ours_median_s``, ``rival_median_s``).
    """
    by = {(g["scenario"], g["planner"]): g for g in s["scenarios"]}
    overall = {g["planner"]: g for g in s["overall"]}
    numbers = sorted({g["scenario"] for g in s["scenarios"]})
    out = {}
    for ours in BEYOND_OURS:
        for rival in BEYOND_RIVALS:
            if ours not in overall or rival not in overall:
                continue
            pairs = [(_stat(by.get((k, ours))), _stat(by.get((k, rival)))) for k in numbers]
            pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
            a, b = _stat(overall[ours]), _stat(overall[rival])
            out[f"{ours} vs {rival}"] = {
                "scenarios_faster": sum(x < y for x, y in pairs),
                "scenarios": len(pairs),
                "ours_s": a,
                "rival_s": b,
                "ours_median_s": _stat(overall[ours], stat="median"),
                "rival_median_s": _stat(overall[rival], stat="median"),
                "holds": a is not None and b is not None and a < b,
            }
    return out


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

"""Tables 1-3's trained rows: a model per row (a variant, a loss) and per training seed.

Each row of the config's ``rows`` is trained with ``train_preset`` (plus
``train_overrides``) into ``runs_dir/<run>/`` by :mod:`rpnn.training` (``<run>`` is the
row's ``run``, default ``<experiment>-<row>``), reused when finished and resumed when
interrupted, then evaluated like Table 3. A row that names the run of a row of the other
table shares its training: the shipped configs train the model of the paper's Table 1
row 5 and Table 2 row 1 (both 88.24 %) once, as ``rpnn-bce+dice``.

With ``seeds`` (issue #25), every row is trained once per seed, into
``runs_dir/<run>-s<seed>/``, and scored as the method ``<row>-s<seed>`` (its records carry
``row`` and ``seed``). With ``train_missing: false`` the runs are only read
(:func:`rpnn.evaluation.resources.finished_run`): something else trains them (the
training queue, ``train_command``), and a run not finished yet is listed as missing in the
report. The summary gives each row's mean ± std over the seeds done and classifies each
of the paper's steps (:mod:`rpnn.evaluation.seeds`); the report draws the figure of Dice per
row with seed error bars beside the paper's (:func:`rpnn.evaluation.figures.seed_dice_figure`).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from rpnn.evaluation.config import RegionConfig
from rpnn.evaluation.experiments import _regions
from rpnn.evaluation.experiments._common import Context
from rpnn.evaluation.inputs import TrainRow
from rpnn.evaluation.report import markdown_table, provenance_section, write_json
from rpnn.evaluation.resources import (
    ModelUnavailable,
    RunNotFinished,
    checkpoint_provenance,
    ensure_dataset,
    finished_run,
    resolve_checkpoint,
    train_config,
)
from rpnn.fileio import atomic_write_text

KEY_FIELDS = _regions.KEY_FIELDS

#: The figure of a seeded table: Dice per row with seed error bars beside the paper's.
FIGURE = "seed-dice.png"

#: The file in which the training queue leaves a finished run's test scores.
QUEUE_EVALUATION = "evaluate-test.json"


@dataclass(frozen=True)
class AblationConfig(RegionConfig):
    """Tables 1-3: the region-scoring keys, the rows to train and their seeds.

    Parameters
    ----------
    rows : tuple of TrainRow
    seeds : tuple of int or None
        Training seeds: each row is trained (or read) once per seed, in
        ``runs_dir/<run>-s<seed>/``. ``None``: once, with the preset's seed, in
        ``runs_dir/<run>/``.
    train_missing : bool
        Train a row's run when it is not finished (``True``), or only read finished runs
        and list the others as missing (``False``: another process trains them).
    train_command : str or None
        The command that trains the runs when ``train_missing`` is ``False`` (quoted with
        each missing run).
    """

    rows: tuple[TrainRow, ...] = ()
    seeds: tuple[int, ...] | None = None
    train_missing: bool = True
    train_command: str | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.seeds is not None:
            seeds = tuple(self.seeds)
            if not seeds or len(set(seeds)) != len(seeds) or any(
                isinstance(s, bool) or not isinstance(s, int) or s < 0 for s in seeds
            ):  # fmt: skip
                self._fail(f"seeds must be distinct ints >= 0 (or null), got {self.seeds!r}")
            object.__setattr__(self, "seeds", seeds)
            given = [r.name for r in self.rows if r.checkpoint != "train"]
            if given:
                self._fail(f"rows {given} give a checkpoint, which has one seed: with seeds, "
                           "every row is `checkpoint: train` (or set seeds: null)")  # fmt: skip
        if not isinstance(self.train_missing, bool):
            self._fail(f"train_missing must be true or false, got {self.train_missing!r}")
        names = [r.name for r in self.rows]
        if len(set(names)) != len(names):
            self._fail(f"row names must be distinct, got {names}")


@dataclass(frozen=True)
class SeedRun:
    """One training of a row: the row and its seed (``None``: the preset's)."""

    row: TrainRow
    seed: int | None

    @property
    def method(self) -> str:
        """The records' method name: ``<row>-s<seed>`` (``<row>`` without a seed)."""
        return self.row.name if self.seed is None else f"{self.row.name}-s{self.seed}"

    def run_name(self, experiment: str) -> str:
        """The run directory under ``runs_dir``: ``<run>-s<seed>`` (``<run>`` without)."""
        base = self.row.run_name(experiment)
        return base if self.seed is None else f"{base}-s{self.seed}"


def seed_runs(cfg: AblationConfig) -> list[SeedRun]:
    """Every (row, seed) of the config, row by row."""
    seeds = cfg.seeds if cfg.seeds is not None else (None,)
    return [SeedRun(r, s) for r in cfg.rows for s in seeds]


def _checkpoint(ctx: Context, run: SeedRun, ds) -> Path:
    """The run's checkpoint: trained (or reused) unless ``train_missing`` is off."""
    cfg, row = ctx.config, run.row
    if row.checkpoint == "train" and not cfg.train_missing:
        tc = train_config(cfg, row.model, variant=row.variant, loss=row.loss, seed=run.seed)
        how = cfg.train_command or "rpnn train ... (or set train_missing: true)"
        return finished_run(cfg.runs_root / run.run_name(cfg.experiment), tc, how_to_train=how,
                            dataset_sha256=ds.manifest.get("dataset_sha256"))  # fmt: skip
    return resolve_checkpoint(
        cfg, row.model, row.checkpoint, run_name=run.run_name(cfg.experiment),
        variant=row.variant, loss=row.loss, seed=run.seed, dataset=ds, progress=ctx.progress,
    )  # fmt: skip


def _queue_dice(path: Path) -> float | None:
    """The test Dice the training queue recorded beside a run's checkpoint, if any."""
    f = Path(path).parent / QUEUE_EVALUATION
    try:
        return float(json.loads(f.read_text())["dice_mean"]) if f.is_file() else None
    except (ValueError, KeyError, TypeError):
        return None


def collect_rows(ctx: Context, ds, prov: dict | None = None, skipped: dict | None = None):
    """Score every finished (row, seed) on the split; list the missing ones.

    ``prov`` and ``skipped`` (checkpoints and missing methods found before, e.g. Table 3's
    bundled models) are extended and saved in ``resources.json`` as ``checkpoints`` and
    ``skipped``.
    """
    prov, skipped = dict(prov or {}), dict(skipped or {})
    for run in seed_runs(ctx.config):
        try:
            path = _checkpoint(ctx, run, ds)
        except RunNotFinished as exc:  # the run's folder and state; the report adds how
            skipped[run.method] = (
                f"`{ctx.config.runs_root / run.run_name(ctx.config.experiment)}` {exc.state}"
            )
            continue
        except ModelUnavailable as exc:
            skipped[run.method] = str(exc)
            continue
        pred = ctx.load_predictor(path, run.row.model)
        p = checkpoint_provenance(path, pred.info, pred.runtime())
        prov[run.method] = {**p, "row": run.row.name, "seed": run.seed,
                            "queue_dice": _queue_dice(path)}  # fmt: skip
        ctx.save_resources({"checkpoints": prov, "skipped": skipped})
        _regions.collect_method(ctx, ds, run.method, pred, run.row.model,
                                extra={"row": run.row.name, "seed": run.seed})  # fmt: skip
    ctx.save_resources({"checkpoints": prov, "skipped": skipped})
    return prov, skipped


def collect(ctx: Context) -> None:
    ds = ensure_dataset(ctx.config.dataset, progress=ctx.progress)
    collect_rows(ctx, ds)
    ctx.save_resources({"dataset": str(ds.root),
                        "dataset_sha256": ds.manifest.get("dataset_sha256")})  # fmt: skip


# ----------------------------------------------------------------------------- summary


def _finite(x):
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else x


def row_summaries(records: list[dict], methods: list[dict]) -> list[dict]:
    """Per trained row (records with a ``row``): each seed's mean Dice (%), and the mean and
    sample std over the seeds (:func:`rpnn.evaluation.seeds.seed_summary`)."""
    from rpnn.evaluation.seeds import seed_summary

    dice = {g["method"]: g["dice_mean"] for g in methods}
    seeds: dict[str, dict] = {}
    for r in records:
        if "row" in r and dice.get(r["method"]) is not None:
            seeds.setdefault(r["row"], {})[r["method"]] = r.get("seed")
    out = []
    for row, by_method in seeds.items():
        runs = sorted(by_method.items(), key=lambda kv: (kv[1] is None, kv[1] or 0, kv[0]))
        values = [100.0 * dice[m] for m, _ in runs]
        s = seed_summary(values)
        out.append({"row": row, "methods": [m for m, _ in runs], "seeds": [s for _, s in runs],
                    "values": values, "n": s["n"], "mean": s["mean"],
                    "std": _finite(s["std"])})  # fmt: skip
    return out


def step_summaries(rows: list[dict], steps, paper_rows: dict) -> list[dict]:
    """Each of the paper's steps ``(before, after)`` classified by our seeds
    (:func:`rpnn.evaluation.seeds.classify_step`); ``"not run"`` where a row has no seed."""
    from rpnn.evaluation.seeds import classify_step

    by = {r["row"]: r for r in rows}
    out = []
    for before, after in steps:
        pd = paper_rows[after][0] - paper_rows[before][0]
        s = {"before": before, "after": after, "paper_delta": round(pd, 4)}
        if before in by and after in by:
            a, b = by[before]["values"], by[after]["values"]
            v = classify_step(pd, a, b)
            s.update(delta=v["delta"], pooled_std=_finite(v["pooled_std"]), n_before=len(a),
                     n_after=len(b), verdict=v["verdict"])  # fmt: skip
        else:
            n = {k: len(by[k]["values"]) if k in by else 0 for k in (before, after)}
            s.update(delta=None, pooled_std=None, n_before=n[before], n_after=n[after],
                     verdict="not run")  # fmt: skip
        out.append(s)
    return out


def summarise(records: list[dict], *, steps=(), paper_rows: dict | None = None) -> dict:
    """:func:`rpnn.evaluation.experiments._regions.summarise`, plus ``rows`` (each trained
    row over its seeds, :func:`row_summaries`) and ``steps`` (the paper's ``steps``
    classified, :func:`step_summaries`)."""
    s = _regions.summarise(records)
    s["rows"] = row_summaries(records, s["methods"])
    s["steps"] = step_summaries(s["rows"], steps, paper_rows or {})
    return s


# ----------------------------------------------------------------------------- report


def verdict_text(step: dict) -> str:
    """How the report says a step's verdict: ``"unresolved (1 seed)"`` for one seed."""
    v = step["verdict"]
    if v == "one seed":
        return "unresolved (1 seed)"
    if v in ("unresolved", "not run"):
        return v
    return f"**{v}**"


def _num(x, digits=2, sign=False) -> str:
    return "–" if x is None else f"{x:+.{digits}f}" if sign else f"{x:.{digits}f}"


def steps_table(steps: list[dict], labels: dict | None = None) -> str:
    """The paper's steps: its Δ, ours (mean over seeds), 2·s_p, the seeds, the verdict."""
    name = (labels or {}).get
    rows = [
        [f"{name(s['before'], s['before'])} → {name(s['after'], s['after'])}",
         _num(s["paper_delta"], sign=True), _num(s["delta"], sign=True),
         _num(None if s["pooled_std"] is None else 2 * s["pooled_std"]),
         f"{s['n_before']} / {s['n_after']}", verdict_text(s)]
        for s in steps
    ]  # fmt: skip
    header = ["step", "Δ Dice (paper)", "Δ Dice (ours)", "2·s_p", "seeds", "verdict"]
    return markdown_table(header, rows, "lrrrrl")


STEPS_NOTE = (
    "Δ: Dice of the later row minus the earlier one, in points (ours: the difference of the "
    "two rows' means over seeds). s_p: the pooled sample standard deviation of the two "
    "rows' per-seed scores. A step is *resolved* when |Δ| > 2·s_p, with the paper's sign or "
    "the opposite one; otherwise our seeds cannot tell the two rows apart at this scale "
    "(with one seed per row there is no spread to compare with: unresolved (1 seed)). "
    "`rpnn.evaluation.seeds` holds the rule."
)


def seed_cell(row: dict | None) -> str:
    """``mean ± std`` of a row over its seeds (``mean`` alone for one seed)."""
    if row is None:
        return "not run"
    if row["std"] is None:
        return f"{row['mean']:.2f}"
    return f"{row['mean']:.2f} ± {row['std']:.2f}"


def figure_rows(rows: list[dict], order, paper_rows: dict, labels: dict | None = None):
    """The rows of :func:`rpnn.evaluation.figures.seed_dice_figure`, in ``order``."""
    by = {r["row"]: r for r in rows}
    out = []
    for name in order:
        if name not in by:
            continue
        p = paper_rows.get(name)
        out.append({"label": (labels or {}).get(name, name), "values": by[name]["values"],
                    "paper": p[0] if p else None, "paper_std": p[1] if p else None})  # fmt: skip
    return out


def missing_md(skipped: dict, cfg) -> str:
    """The (row, seed) runs not scored, with why (and how to train them)."""
    if not skipped:
        return ""
    lines = [f"- {k}: {v}" for k, v in skipped.items()]
    head = f"**Missing** ({len(skipped)} runs not scored"
    if getattr(cfg, "train_missing", True) is False:
        how = cfg.train_command or "another process"
        head += f"; `{how}` trains them, and rerunning this report's command scores them"
    return head + "):\n\n" + "\n".join(lines) + "\n"


def update_md(ctx: Context) -> str:
    """How to bring a seeded report up to date as the queue finishes runs."""
    cfg = ctx.config
    if cfg.seeds is None or cfg.train_missing:
        return ""
    return (f"**To update** as the training queue finishes runs (`{cfg.train_command}`; "
            f"its state: `python benchmarks/ablation_queue.py status`), rerun `{ctx.command}`: "
            "it scores only the runs not yet in `records.jsonl`.\n")  # fmt: skip


def _runs_md(cfg) -> str:
    """Which run directory each trained row uses, and which rows share one with another table."""
    lines = []
    for r in cfg.rows:
        if r.checkpoint != "train":
            continue
        shared = " (named in the config: shared with any row of Tables 1-3 that names it)"
        where = cfg.runs_root / r.run_name(cfg.experiment)
        if cfg.seeds is not None:  # every seeded row names its run
            where, shared = f"{where}-s<seed>", ""
        lines.append(f"- {r.name}: `{where}`" + (shared if r.run else ""))
    if not lines:
        return ""
    how = "reused when finished" if cfg.train_missing else "read when finished, never trained here"
    return f"Runs ({how}):\n\n" + "\n".join(lines) + "\n"


def _model_cell(r: TrainRow, rows) -> str:
    """The variant (every row an RPNN), else the model and its variant when not default."""
    if all(x.model == "rpnn" for x in rows):
        return r.variant
    return r.model if r.variant == "default" else f"{r.model} ({r.variant})"


def _per_seed(g: dict) -> str:
    return ", ".join(f"{v:.2f}" if s is None else f"s{s}: {v:.2f}"
                     for s, v in zip(g["seeds"], g["values"]))  # fmt: skip


def seeded_table(cfg, summary: dict, paper_rows: dict, *, label: str, key: str = "",
                 labels: dict | None = None, extra=()) -> str:  # fmt: skip
    """Per row: its variant and loss, our Dice over seeds (n), each seed's, the paper's;
    ``extra`` rows (lists of cells) are appended."""
    by = {r["row"]: r for r in summary["rows"]}
    out = []
    for r in cfg.rows:
        g = by.get(r.name)
        p = paper_rows.get(r.name, paper_rows.get(getattr(r, key, None)) if key else None)
        per_seed = _per_seed(g) if g else "–"
        out.append([
            (labels or {}).get(r.name, r.name), _model_cell(r, cfg.rows),
            r.loss, seed_cell(g), g["n"] if g else 0, per_seed,
            f"{p[0]:.2f} ± {p[1]:.2f}" if p else "–",
        ])  # fmt: skip
    header = [label, "variant" if all(r.model == "rpnn" for r in cfg.rows) else "model / variant",
              "loss", "Dice % (ours, mean ± std over seeds)", "seeds (n)", "Dice % per seed",
              "Dice % (paper)"]  # fmt: skip
    return markdown_table(header, [*out, *extra], "lll" + "rrlr")


def write(ctx: Context, records, summary, prov, *, title: str, paper_rows: dict,
          key: str, label: str, reading: str = "") -> None:  # fmt: skip
    """Report of an ablation table; the paper's number of a row is found by its name, else
    by its field ``key``; ``reading`` is how we read the paper's table (a paragraph)."""
    cfg = ctx.config
    write_json(ctx.out / "summary.json", {"experiment": cfg.experiment, **summary})
    res = ctx.resources()
    seeded = cfg.seeds is not None
    recipe = (
        f"Every row is trained with the `{cfg.train_preset}` training preset"
        + (f" (overrides {dict(cfg.train_overrides)})" if cfg.train_overrides else "")
        + (f", once per seed {', '.join(map(str, cfg.seeds))}," if seeded else "")
        + f" on `{cfg.dataset.dir}` and evaluated on its {cfg.split} split. "
    )
    text = [f"# {title} ({cfg.scale} scale)\n"]
    if update_md(ctx):
        text.append(update_md(ctx))
    if seeded:
        text += [
            recipe + "A seed's score is its mean Dice over the split's maps (%); a row's, the "
            "mean ± sample std over the seeds done so far (n). "
            + _regions.NOTE.format(threshold=cfg.threshold) + "\n",
            seeded_table(cfg, summary, paper_rows, label=label, key=key),
        ]  # fmt: skip
        if summary["steps"]:
            text += ["\n## The paper's steps\n", steps_table(summary["steps"]),
                     "\n" + STEPS_NOTE + "\n"]  # fmt: skip
        fig = figure_rows(summary["rows"], [r.name for r in cfg.rows], paper_rows)
        if fig:
            from rpnn.evaluation.figures import seed_dice_figure

            seed_dice_figure(fig, ctx.out / FIGURE, title=f"{title} ({cfg.scale} scale)")
            text.append(f"\n![Dice per row, seeds and the paper's]({FIGURE})\n")
    else:
        text += [recipe + _regions.NOTE.format(threshold=cfg.threshold) + "\n",
                 _plain_table(cfg, summary, paper_rows, key, label)]  # fmt: skip
    if reading:
        text.append("\n" + reading + "\n")
    if _runs_md(cfg):
        text.append(_runs_md(cfg))
    if res.get("skipped"):
        text.append(missing_md(res["skipped"], cfg))
    if summary["methods"]:
        text += ["\n## All metrics" + (" (one row per seed's run)" if seeded else "") + "\n",
                 _regions.methods_table(summary, {}, label)]  # fmt: skip
        text += ["\n## Dice per family (%)\n", _regions.family_table(summary)]
    if seeded:
        text.append(checkpoints_md(res.get("checkpoints") or {}, summary))
    text.append("\n" + provenance_section(prov, res.get("checkpoints")))
    atomic_write_text(ctx.out / "report.md", "\n".join(text))


def _plain_table(cfg, summary, paper_rows, key, label) -> str:
    """One training per row: Dice mean ± std over the test maps beside the paper's."""
    by = {g["method"]: g for g in summary["methods"]}
    rows = []
    for r in cfg.rows:
        g = by.get(r.name)
        p = paper_rows.get(r.name, paper_rows.get(getattr(r, key)))  # by row name, else key
        rows.append([
            r.name, r.variant, r.loss,
            _regions.dice_cell(g["dice_mean"], g["dice_std"]) if g else "not run",
            f"{p[0]:.2f} ± {p[1]:.2f}" if p else "–",
            g["count"] if g else 0,
        ])  # fmt: skip
    return markdown_table([label, "variant", "loss", "Dice % (ours)", "Dice % (paper)", "maps"],
                          rows, "lll" + "rrr")  # fmt: skip


def checkpoints_md(checkpoints: dict, summary: dict) -> str:
    """Each scored seed run: our mean Dice (from the per-map records) beside the one the
    training queue recorded with ``rpnn evaluate`` (``evaluate-test.json``): the same
    scoring code, so the two agree up to the inference backend's rounding."""
    dice = {g["method"]: g["dice_mean"] for g in summary["methods"]}
    rows = [
        [m, _num(None if dice.get(m) is None else 100 * dice[m]),
         _num(None if c.get("queue_dice") is None else 100 * c["queue_dice"])]
        for m, c in checkpoints.items() if "row" in c
    ]  # fmt: skip
    if not rows:
        return ""
    header = ["run", "Dice % (these records)", "Dice % (queue's evaluate-test.json)"]
    return "\n## Runs scored\n\n" + markdown_table(header, rows, "lrr") + "\n"

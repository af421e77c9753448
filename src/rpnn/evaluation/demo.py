"""The ``rpnn demo`` comparison: RPNN-RRT* against RRT* on unseen CEMP problems, as a report.

Then a car parks (:mod:`rpnn.evaluation.demo_car`): the SE(2) planners against Hybrid A*.

One 256 x 256 problem per map family is generated from a seed the bundled models never
saw; a region model (default: the bundled general RPNN) predicts each promising region;
RRT* and RPNN-RRT* plan with the paper's stopping rule (1.03 c* or 5 000 samples) for a
few seeds each. ``OUT/report.md`` gets a results table and, per family, a figure in the style of
the paper's Fig. 1 / Fig. 7 (map, predicted region, tree, path) for the first run.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rpnn.fileio import atomic_output, atomic_write_text

__all__ = ["PLANNERS", "DemoResult", "FamilyResult", "run_demo"]

#: The two planners compared, baseline first.
PLANNERS = ("rrt-star", "rpnn-rrt-star")
_LABELS = ("RRT*", "RPNN-RRT*")


def _total(result) -> float:
    return float(result.total_time_s)


_PICK = {
    "total": _total,
    "vertices": lambda r: r.vertices,
    "inference": lambda r: r.inference_time_s or 0.0,
}


@dataclass(frozen=True)
class FamilyResult:
    """The runs of both planners on one family's problem.

    Attributes
    ----------
    family : str
    c_star : float
        The problem's optimal cost (cells).
    results : dict of str to list of rpnn.planning.PlanResult
        ``planner -> runs`` (the first run records its tree).
    """

    family: str
    c_star: float
    results: dict

    def median(self, planner: str, what: str) -> float:
        """Median over the runs of ``"total"`` time (s), ``"vertices"`` or ``"inference"`` (s)."""
        return float(np.median([_PICK[what](r) for r in self.results[planner]]))

    def success(self, planner: str) -> float:
        """Share of runs within the target cost, in percent."""
        runs = self.results[planner]
        return 100.0 * sum(r.success for r in runs) / len(runs)


@dataclass(frozen=True)
class DemoResult:
    """What :func:`run_demo` made: the report's path and the results per family."""

    report: Path
    families: tuple[FamilyResult, ...]
    car: object = None


def run_demo(out: str | Path, *, seed: int = 2024, runs: int = 5,
             checkpoint: str | Path | None = None, command: str = "rpnn demo",
             on_family: Callable[[int, int, str], None] | None = None, backend: str = "auto",
             precision: str = "auto", threads: int | None = None,
             car: bool = True) -> DemoResult:  # fmt: skip
    """Plan the demo problems with both planners; write ``out/report.md`` and the figures.

    Parameters
    ----------
    out : path
        Output folder (created): ``report.md`` and ``<family>.png``.
    seed : int
        Seed of the unseen problems (and of the runs).
    runs : int
        Runs per planner and family.
    checkpoint : path, optional
        Region model for RPNN-RRT* (default: the library's, ``rpnn-general``).
    command : str
        The command line, quoted in the report.
    on_family : callable, optional
        ``on_family(i, n, family)`` before the ``i``-th of ``n`` families is planned (the
        car problem, when planned, is family ``"car"``, the ``n``-th).
    backend, precision, threads
        How the region model runs (:func:`rpnn.inference.backends.open_runner`; named in
        the report).
    car : bool
        Also plan the car problem (:func:`rpnn.evaluation.demo_car.run_car_demo`, same
        seed and runs, ``car.png``).

    Returns
    -------
    DemoResult

    Raises
    ------
    rpnn.errors.CheckpointError
        ``checkpoint`` is missing or unreadable.
    rpnn.errors.BackendError
        An explicit backend or precision that cannot run here.
    """
    from rpnn.inference import RegionPredictor
    from rpnn.weights import default_checkpoint

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    checkpoint = checkpoint or default_checkpoint("rpnn")
    predictor = RegionPredictor.load(checkpoint, backend=backend, precision=precision,
                                     threads=threads)  # fmt: skip
    problems = _problems(seed)
    _plan_family(*problems[0], predictor, 1, seed)  # warm-up: JIT and first inference
    rows = []
    n = len(problems) + car
    for i, (family, problem) in enumerate(problems):
        if on_family is not None:
            on_family(i + 1, n, family)
        rows.append(_plan_family(family, problem, predictor, runs, seed))
        _figure(out / f"{family}.png", problem, rows[-1])
    car_demo = None
    if car:
        from rpnn.evaluation.demo_car import run_car_demo

        if on_family is not None:
            on_family(n, n, "car")
        car_demo = run_car_demo(out, seed=seed, runs=runs)
    text = _report(rows, seed=seed, runs=runs, predictor=predictor, checkpoint=checkpoint,
                   command=command, seconds=time.perf_counter() - t0, car=car_demo)  # fmt: skip
    report = atomic_write_text(out / "report.md", text)
    return DemoResult(report=report, families=tuple(rows), car=car_demo)


def _problems(seed: int) -> list:
    """One 256 x 256 problem per CEMP family, from ``seed``."""
    from rpnn.maps.families import CEMP_FAMILIES, generate_map, sample_problem

    seqs = np.random.SeedSequence(seed).spawn(len(CEMP_FAMILIES))
    out = []
    for family, seq in zip(CEMP_FAMILIES, seqs):
        rng = np.random.default_rng(seq)
        out.append((family, sample_problem(generate_map(family, (256, 256), rng), rng)))
    return out


def _plan_family(family, problem, predictor, runs: int, seed: int) -> FamilyResult:
    from rpnn.oracle import shortest_path
    from rpnn.planners import make_planner, planner_entry
    from rpnn.planning import Termination

    c_star = shortest_path(problem).cost
    results = {}
    for name in PLANNERS:
        model = {"predictor": predictor} if planner_entry(name).needs_model else {}
        planner = make_planner(name, **model)
        results[name] = [
            planner.solve(
                problem,
                np.random.default_rng([seed, k]),
                c_star=c_star,
                termination=Termination(0.03, 5000),
                record_tree=(k == 0),
                seed=k,
            )
            for k in range(runs)
        ]
    return FamilyResult(family, c_star, results)


def _figure(path: Path, problem, row: FamilyResult) -> None:
    from matplotlib.figure import Figure

    from rpnn.viz import render_problem

    fig = Figure(figsize=(8.0, 4.2), layout="constrained")
    axes = fig.subplots(1, 2)
    for ax, name, label in zip(axes, PLANNERS, _LABELS):
        first = row.results[name][0]
        render_problem(
            ax,
            problem,
            path_xy=first.path_xy if first.solved else None,
            region=first.region,
            tree=first.tree,
        )
        ax.set_title(
            f"{label}: {first.vertices} vertices, {1e3 * _total(first):.0f} ms"
            + ("" if first.success else " (no 1.03 c*)"),
            fontsize=9,
        )
    fig.suptitle(f"{row.family}: c* = {row.c_star:.1f} cells", fontsize=10)
    with atomic_output(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110)


def _report(rows, *, seed, runs, predictor, checkpoint, command, seconds: float, car) -> str:
    def ratio(what: str) -> float:
        return float(
            np.median([r.median("rpnn-rrt-star", what) / r.median("rrt-star", what) for r in rows])
        )

    ours = [x for r in rows for x in r.results["rpnn-rrt-star"]]
    theirs = [x for r in rows for x in r.results["rrt-star"]]
    inference = float(np.median([x.inference_time_s or 0.0 for x in ours]))
    planning = float(np.median([x.time_s for x in ours]))
    pooled = [float(np.median([_total(x) for x in runs_])) for runs_ in (theirs, ours)]
    lines = [
        "# rpnn demo: RPNN-RRT* against RRT*",
        "",
        f"One unseen 256 × 256 CEMP problem per map family (seed {seed}), "
        f"{runs} runs per planner, stopping at 1.03 c* or 5 000 samples (paper §4.3). "
        f"Region model: `{Path(checkpoint).name}` "
        f"({predictor.info.get('model', {}).get('name', '?')}, "
        f"{predictor.info.get('resolution', '?')} px, loaded in "
        f"{1e3 * predictor.load_time_s:.0f} ms), run by {predictor.backend} in "
        f"{predictor.precision} with {predictor.threads} threads. RPNN-RRT* starts planning "
        "at once while its network runs, and samples the region when it arrives "
        "(asynchronous guidance, the library's default): its times are wall clock, "
        "inference included. Medians over the runs.",
        "",
        "| family | c* | RRT* vertices | RRT* time (ms) | RRT* success | "
        "RPNN-RRT* vertices | inference (ms) | RPNN-RRT* total (ms) | RPNN-RRT* success |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        a, b = "rrt-star", "rpnn-rrt-star"
        lines.append(
            f"| {r.family} | {r.c_star:.1f} | {r.median(a, 'vertices'):.0f} | "
            f"{1e3 * r.median(a, 'total'):.1f} | {r.success(a):.0f} % | "
            f"{r.median(b, 'vertices'):.0f} | {1e3 * r.median(b, 'inference'):.1f} | "
            f"{1e3 * r.median(b, 'total'):.1f} | {r.success(b):.0f} % |"
        )
    lines += [
        "",
        f"Per family, RPNN-RRT* / RRT* (median over families): vertices × {ratio('vertices'):.2f}, "
        f"total time × {ratio('total'):.2f} (the paper reports about × 0.1 for time). "
        f"Pooled over all runs, the median total time is {1e3 * pooled[0]:.1f} ms for RRT* and "
        f"{1e3 * pooled[1]:.1f} ms for RPNN-RRT* (× {pooled[1] / pooled[0]:.2f}). "
        f"RPNN-RRT*'s time splits into a median {1e3 * inference:.1f} ms of network inference "
        f"and {1e3 * planning:.1f} ms of planning"
        + (
            ": our compiled RRT* is fast enough that, on a CPU, inference is most of the time."
            if inference > planning
            else "."
        ),
        "",
        "Each figure: left RRT*, right RPNN-RRT* (deep red: predicted region; grey: tree; "
        "red: path) for the first run.",
        "",
    ]
    lines += [f"![{r.family}]({r.family}.png)" for r in rows]
    if car is not None:
        from rpnn.evaluation.demo_car import car_report_lines

        lines += ["", *car_report_lines(car)]
    lines += ["", f"Made by `{command}` in {seconds:.0f} s.", ""]
    return "\n".join(lines)

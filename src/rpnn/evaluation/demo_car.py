"""The car part of ``rpnn demo``: one parking manoeuvre, sampling planners against Hybrid A*.

A car-like robot (Reeds–Shepp: it may reverse; a rectangular footprint) must reach a
parking bay on a generated map of the ``parking`` family, from a seed no set or model
saw. Each planner of :data:`CAR_PLANNERS` (and OMPL's RRT* in its Reeds–Shepp space when
the ``ompl`` extra is installed) plans it for a fixed time budget, a few seeds each:

- the sampling planners (RRT* in SE(2), and the same RRT* sampling the point robot's
  optimal corridor) keep improving until the budget ends;
- Hybrid A* (lattice search with analytic expansion) stops at its first path.

There is no exact optimum for a car, so costs are compared with the best path any run
found (``c_best``). The figure draws each planner's first run: map, tree, the path and
the footprint along it.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rpnn.fileio import atomic_output

__all__ = ["CAR_PLANNERS", "CarDemoResult", "car_demo_planners", "car_problem", "run_car_demo"]

#: The planners every install runs, baseline first.
CAR_PLANNERS = ("car-rrt-star", "car-corridor-rrt-star", "hybrid-a-star")
#: Added when its pip extra is installed.
OPTIONAL_CAR_PLANNERS = ("ompl-car-rrt-star",)
_LABELS = {
    "car-rrt-star": "RRT* (SE(2))",
    "car-corridor-rrt-star": "corridor RRT*",
    "hybrid-a-star": "Hybrid A*",
    "ompl-car-rrt-star": "OMPL RRT*",
}
#: Map side, cells.
SIDE = 128


@dataclass(frozen=True)
class CarDemoResult:
    """The car demo's runs.

    Attributes
    ----------
    problem : rpnn.maps.poses.CarProblem
    budget_s : float
        Each run's time limit.
    results : dict of str to list of rpnn.planning.PlanResult
        ``planner -> runs``; the first run of each keeps its tree.
    missing : tuple of str
        Optional planners left out, each ``"name (pip install 'rpnn[extra]')"``.
    figure : Path
    """

    problem: object
    budget_s: float
    results: dict
    missing: tuple[str, ...]
    figure: Path

    @property
    def best_cost(self) -> float:
        """The cheapest path of any run (``inf`` when none solved)."""
        costs = [r.cost for runs in self.results.values() for r in runs if r.solved]
        return min(costs, default=float("inf"))

    def median(self, planner: str, what: str) -> float:
        """Median over the solved runs of ``"cost"``, ``"first"`` (s) or ``"time"`` (s)."""
        pick = {
            "cost": lambda r: r.cost,
            "first": lambda r: r.first_solution_time_s,
            "time": lambda r: r.time_s,
        }[what]
        values = [pick(r) for r in self.results[planner] if r.solved]
        return float(np.median(values)) if values else float("nan")

    def solved(self, planner: str) -> float:
        """Share of runs that found a path, percent."""
        runs = self.results[planner]
        return 100.0 * sum(r.solved for r in runs) / len(runs)


def car_demo_planners() -> tuple[tuple[str, ...], tuple[str, ...]]:
    """``(planners to run, optional ones whose extra is missing)``."""
    from rpnn.planners import planner_entry

    run, missing = list(CAR_PLANNERS), []
    for name in OPTIONAL_CAR_PLANNERS:
        extra = planner_entry(name).extra
        if extra is None or importlib.util.find_spec(extra) is not None:
            run.append(name)
        else:
            missing.append(f"{name} (pip install 'rpnn[{extra}]')")
    return tuple(run), tuple(missing)


def car_problem(seed: int):
    """The demo's parking problem: the first valid candidate of a Reeds–Shepp set drawn
    from ``seed`` on ``parking`` maps (:func:`rpnn.evaluation.car_sets.draw_candidate`)."""
    from rpnn.evaluation.car_sets import CarSetConfig, draw_candidate

    config = CarSetConfig(side=SIDE, steering="reeds-shepp", families=("parking",), seed=seed)
    for index in range(50):
        candidate = draw_candidate(config, index)
        if candidate.problem is not None:
            return candidate.problem
    raise RuntimeError(f"no valid parking problem in 50 candidates of seed {seed}")


def run_car_demo(out: str | Path, *, seed: int = 2024, runs: int = 3, budget_s: float = 1.0,
                 on_planner: Callable[[str], None] | None = None) -> CarDemoResult:  # fmt: skip
    """Plan the demo's parking problem with every car planner; draw ``out/car.png``.

    Parameters
    ----------
    out : path
        Output folder (created).
    seed : int
        Seed of the problem and of the runs.
    runs : int
        Runs per planner (seeds ``0 .. runs - 1``).
    budget_s : float
        Time limit of every run (Hybrid A* usually stops sooner, at its first path).
    on_planner : callable, optional
        ``on_planner(name)`` before a planner's runs.

    Returns
    -------
    CarDemoResult
    """
    from rpnn.api import PlanSettings, plan
    from rpnn.planning import Termination

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    problem = car_problem(seed)
    names, missing = car_demo_planners()
    term = Termination(epsilon=None, max_samples=10**6, time_limit_s=budget_s)
    warm = PlanSettings(termination=Termination(epsilon=None, max_samples=200, time_limit_s=0.5))
    results = {}
    for name in names:
        if on_planner is not None:
            on_planner(name)
        plan(problem, name, seed=seed, settings=warm)  # compile the kernels first
        results[name] = [
            plan(problem, name, seed=seed + k,
                 settings=PlanSettings(termination=term, record_tree=(k == 0)))
            for k in range(runs)
        ]  # fmt: skip
    figure = out / "car.png"
    result = CarDemoResult(problem, budget_s, results, missing, figure)
    _figure(figure, result)
    return result


def _figure(path: Path, demo: CarDemoResult) -> None:
    from matplotlib.figure import Figure

    from rpnn.viz import render_problem

    names = list(demo.results)
    fig = Figure(figsize=(3.3 * len(names), 3.7), layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, len(names)))
    robot = demo.problem.robot
    for ax, name in zip(axes, names, strict=True):
        first = demo.results[name][0]
        render_problem(
            ax, demo.problem, path_xy=first.path_xy if first.solved else None, tree=first.tree,
            footprints=robot.footprints_along(first.poses, 6.0) if first.solved else None,
            marker_size=5.0,
        )  # fmt: skip
        what = (
            f"cost {first.cost:.1f}, first path {1e3 * first.first_solution_time_s:.0f} ms"
            if first.solved
            else "no path"
        )
        ax.set_title(f"{_LABELS.get(name, name)}\n{what}", fontsize=9)
    fig.suptitle(
        f"A car parks (Reeds–Shepp, turning radius {robot.turning_radius:g} cells), "
        f"{1e3 * demo.budget_s:.0f} ms per run",
        fontsize=10,
    )
    with atomic_output(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110)


def car_report_lines(demo: CarDemoResult) -> list[str]:
    """The car section of the demo's ``report.md``."""
    from rpnn.evaluation.car_sets import footprint_text

    robot = demo.problem.robot
    fp = robot.footprint
    shape = (
        f"a disc of radius {fp.radius:g}"
        if fp.kind == "disc"
        else f"a {fp.length:g} × {fp.width:g} rectangle, its centre {fp.offset:g} ahead of the "
        "rear axle"
    )
    best = demo.best_cost
    runs = len(next(iter(demo.results.values())))
    lines = [
        "## A car-like robot",
        "",
        f"A car parks on an unseen {SIDE} × {SIDE} map of the `parking` family: Reeds–Shepp "
        f"steering (it may reverse), turning radius {robot.turning_radius:g} cells, "
        f"footprint {shape} (`--footprint {footprint_text(fp)}`). Each planner runs {runs} "
        f"times with a {1e3 * demo.budget_s:.0f} ms budget; the sampling planners improve their "
        "path until it ends, Hybrid A* stops at its first path. A car has no exact optimum: "
        f"costs are relative to the best path of any run (c_best = {best:.2f} cells). "
        "Medians over the solved runs.",
        "",
        "| planner | solved | first path (ms) | cost at the end | cost / c_best |",
        "|---|---:|---:|---:|---:|",
    ]
    for name in demo.results:
        cost = demo.median(name, "cost")
        lines.append(
            f"| {_LABELS.get(name, name)} (`{name}`) | {demo.solved(name):.0f} % | "
            f"{1e3 * demo.median(name, 'first'):.1f} | {cost:.2f} | {cost / best:.3f} |"
        )
    lines += [""]
    if demo.missing:
        lines += [f"Not run here (extra not installed): {', '.join(demo.missing)}.", ""]
    lines += [
        "First run of each planner. Grey: the sampling planners' trees, red: the path, "
        "outlines: the footprint along it.",
        "",
        f"![car]({demo.figure.name})",
        "",
    ]
    return lines

"""SE(2) problem sets: car problems with a reference cost ``c_ref``, generated and read back.

No exact optimum exists for a car, so a set stores, with each problem, the best cost that
long runs of planners other than the benchmarked ones found (``c_ref``) and which run gave
it (``c_ref_source``). ``rpnn bench --maps DIR`` reads such a folder
(:mod:`rpnn.evaluation.bench.sources`): each problem's ``c*`` is its ``c_ref``.

The folder
    ``car-problems.csv``
        One row per problem, columns :data:`COLUMNS`: ``map`` (a path relative to the
        folder, any format of :func:`rpnn.maps.io.load_map`; generated sets write PNG),
        ``start_x, start_y, start_theta, goal_x, goal_y, goal_theta`` (cell units, radians
        counter-clockwise in ``(x, y)``: :mod:`rpnn.maps.poses`), ``turning_radius``
        (cells), ``reverse`` (``0``: Dubins, ``1``: Reeds–Shepp), ``footprint``
        (:meth:`Footprint.parse <rpnn.maps.poses.Footprint.parse>` syntax: ``L,W,OFFSET``
        or ``disc:R[,OFFSET]``), ``c_ref`` (cells of arc length), ``c_ref_source`` (the
        planner and budget that gave it, e.g. ``ompl-car-bit-star:time=5s``) and
        ``family``. Written by hand it needs no other file.
    ``set.json``
        The manifest of a generated set: the generator's settings and seed, the counts of
        generated, kept and discarded problems (by reason, by family), which source gave
        each ``c_ref``, the CPU time spent, the OMPL version, the dates and the commit.
    ``c-ref.jsonl``
        The generator's log, one line per candidate problem (kept or discarded and why,
        every reference run's cost, samples and times, the ``c_ref`` path's waypoints):
        what a resumed generation skips.
    ``maps/``
        The maps, one PNG per kept problem (``NNNN-<family>.png``).

Generation (:func:`make_car_set`)
    Candidate ``i`` is drawn from ``SeedSequence(seed, spawn_key=(i, 0))``: a map of family
    ``families[i % len(families)]`` (:data:`rpnn.maps.families.CAR_FAMILIES` by default)
    at the set's side, then the poses. A pose is drawn uniformly (position in the map,
    heading in ``[-pi, pi)``) until the footprint grown by ``clearance`` cells on every side
    is free (:func:`~rpnn.geometry.footprint.pose_is_free_exact`) and the car can drive
    straight ahead out of the start, and straight into the goal, over ``straight`` cells (the
    turning radius by default) with its footprint free; on ``parking`` maps the goal is a
    free parking bay (:func:`~rpnn.maps.families.parking.bay_poses`; so nose in). Start
    and goal positions lie at least ``min_separation`` times the side apart.
    The candidate does not depend on the steering, so the Dubins and
    the Reeds–Shepp sets of one seed and side are drawn from the same problems.
    A candidate is discarded (and counted, by reason, :data:`REASONS`) when no map or no
    pose pair is found, when start and goal are disconnected in the free space eroded by
    the footprint's inscribed disc (:func:`~rpnn.planning.car.check_car_problem`), or when
    no reference run finds a path whose check passes.
``c_ref``
    Each reference source (:class:`RefSource`: a registry planner and its budget; default
    OMPL's BIT* for 5 s of wall clock and ``car-rrt-star`` with 25 000 samples, no target
    cost) runs once, seeded from ``SeedSequence(seed, spawn_key=(i, 1, k))``. Each path is
    checked (:func:`check_path`): its ends are the problem's poses, its length recomputed
    along the steering curves equals the reported cost, the cost is at least the steering
    distance between the end poses and the point-robot optimum of the reference point
    (hard lower bounds), and the footprint is free at every pose of the curves at the
    robot's check step under the given pose checker (``benchmarks/car_sets.py`` passes the
    plain reference checker of ``tests/reference/footprint_slow.py``). ``c_ref`` is the
    lowest cost of a path that passes. A time-limited source makes ``c_ref`` depend on the
    machine's speed: the candidates are the same bit for bit, the costs need not be.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from rpnn.errors import (
    ConfigError,
    InvalidMapError,
    MapFormatError,
)
from rpnn.evaluation.records import RecordStore, read_records
from rpnn.evaluation.report import write_json
from rpnn.fileio import atomic_output, atomic_write_text
from rpnn.maps.families import CAR_FAMILIES
from rpnn.maps.grid import GridMap
from rpnn.maps.poses import CarProblem, CarRobot, Footprint
from rpnn.planning.car_poses import DISCONNECTED, NO_POSES

log = logging.getLogger(__name__)

__all__ = [
    "CAR_PROBLEMS_CSV",
    "COLUMNS",
    "LOG_FILE",
    "REASONS",
    "SET_FILE",
    "CarSetConfig",
    "CarSetRow",
    "RefSource",
    "check_path",
    "draw_candidate",
    "footprint_text",
    "make_car_set",
    "read_car_set",
    "set_statistics",
    "write_car_csv",
]

CAR_PROBLEMS_CSV = "car-problems.csv"
SET_FILE = "set.json"
LOG_FILE = "c-ref.jsonl"
MAPS_DIR = "maps"
COLUMNS = (
    "map", "start_x", "start_y", "start_theta", "goal_x", "goal_y", "goal_theta",
    "turning_radius", "reverse", "footprint", "c_ref", "c_ref_source", "family",
)  # fmt: skip
_FORMAT = 1

#: Why a candidate problem was discarded.
NO_MAP = "no map"
UNSOLVED = "no reference run found a path"
REJECTED = "every reference path failed its check"
REASONS = (NO_MAP, NO_POSES, DISCONNECTED, UNSOLVED, REJECTED)
_KEPT = "kept"
#: Reference side of the default robot's sizes (they scale with the side).
_BASE_SIDE = 128


def footprint_text(fp: Footprint) -> str:
    """The :meth:`Footprint.parse` text of ``fp`` (shortest round-trip floats).

    Examples
    --------
    >>> footprint_text(Footprint.rectangle(2.5, 1.25, 0.75)), footprint_text(Footprint.disc(1))
    ('2.5,1.25,0.75', 'disc:1.0,0.0')
    """
    if fp.kind == "disc":
        return f"disc:{fp.radius!r},{fp.offset!r}"
    return f"{fp.length!r},{fp.width!r},{fp.offset!r}"


# ------------------------------------------------------------------------ the file


@dataclass(frozen=True)
class CarSetRow:
    """One row of ``car-problems.csv``."""

    map: str
    start: tuple[float, float, float]
    goal: tuple[float, float, float]
    turning_radius: float
    reverse: bool
    footprint: str
    c_ref: float
    c_ref_source: str
    family: str

    def robot(self) -> CarRobot:
        return CarRobot(self.turning_radius, Footprint.parse(self.footprint), self.reverse)

    def problem(self, gridmap: GridMap) -> CarProblem:
        """The :class:`CarProblem` on ``gridmap`` (the map this row names, loaded)."""
        return CarProblem(gridmap, self.start, self.goal, self.robot())

    def to_csv(self) -> dict:
        return {
            "map": self.map,
            **{f"start_{k}": repr(float(v)) for k, v in zip(("x", "y", "theta"), self.start)},
            **{f"goal_{k}": repr(float(v)) for k, v in zip(("x", "y", "theta"), self.goal)},
            "turning_radius": repr(float(self.turning_radius)),
            "reverse": "1" if self.reverse else "0",
            "footprint": self.footprint,
            "c_ref": repr(float(self.c_ref)),
            "c_ref_source": self.c_ref_source,
            "family": self.family,
        }


def write_car_csv(folder: str | Path, rows: Sequence[CarSetRow]) -> Path:
    """Write ``folder/car-problems.csv`` atomically."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow(row.to_csv())
    return atomic_write_text(Path(folder) / CAR_PROBLEMS_CSV, buf.getvalue())


def read_car_set(path: str | Path) -> list[CarSetRow]:
    """The rows of a set's ``car-problems.csv`` (``path``: the folder or the file).

    Raises
    ------
    MapFormatError
        A missing file or column, or a value that is not what its column holds (the
        message names the row).
    """
    p = Path(path)
    p = p / CAR_PROBLEMS_CSV if p.is_dir() else p
    if not p.is_file():
        raise MapFormatError(f"{p} does not exist; a car problem set holds {CAR_PROBLEMS_CSV}")
    with p.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or ())]
        if missing:
            raise MapFormatError(
                f"{p}: missing column(s) {', '.join(missing)}; the header must name "
                f"{','.join(COLUMNS)}"
            )
        raw = list(reader)
    rows = []
    for i, r in enumerate(raw):
        try:
            nums = [float(r[c]) for c in COLUMNS[1:8]]
            c_ref = float(r["c_ref"])
            if r["reverse"].strip() not in ("0", "1"):
                raise ValueError("reverse must be 0 or 1")
            Footprint.parse(r["footprint"])
            if not (math.isfinite(c_ref) and c_ref > 0 and all(map(math.isfinite, nums))):
                raise ValueError("poses, turning radius and c_ref must be finite, c_ref > 0")
        except (TypeError, ValueError, ConfigError) as err:
            raise MapFormatError(f"{p}: row {i + 2}: {err}") from None
        rows.append(
            CarSetRow(
                map=r["map"],
                start=tuple(nums[0:3]),
                goal=tuple(nums[3:6]),
                turning_radius=nums[6],
                reverse=r["reverse"].strip() == "1",
                footprint=r["footprint"].strip(),
                c_ref=c_ref,
                c_ref_source=r["c_ref_source"],
                family=r["family"],
            )
        )
    return rows


# ---------------------------------------------------------------------- settings


@dataclass(frozen=True)
class RefSource:
    """One reference run: a registry planner (``space == "se2"``) and its budget.

    Parameters
    ----------
    planner : str
    max_samples : int
    time_limit_s : float, optional
        Wall-clock limit (then ``max_samples`` is only a cap).
    """

    planner: str
    max_samples: int
    time_limit_s: float | None = None

    @property
    def label(self) -> str:
        """``planner:samples=N`` or ``planner:time=Ts`` (the ``c_ref_source`` value)."""
        if self.time_limit_s is not None:
            return f"{self.planner}:time={self.time_limit_s:g}s"
        return f"{self.planner}:samples={self.max_samples}"

    def termination(self):
        from rpnn.planning import Termination

        return Termination(
            epsilon=None, max_samples=self.max_samples, time_limit_s=self.time_limit_s
        )


def default_sources() -> tuple[RefSource, ...]:
    """OMPL's BIT* for 5 s (sample cap 10 000 000) and ``car-rrt-star`` with 25 000 samples."""
    return (RefSource("ompl-car-bit-star", 10_000_000, 5.0), RefSource("car-rrt-star", 25_000))


@dataclass(frozen=True)
class CarSetConfig:
    """How a set is generated.

    Parameters
    ----------
    side : int
        Map side in cells (square maps).
    steering : {"dubins", "reeds-shepp"}
    families : tuple of str
        Map families, used in turn (candidate ``i`` has family ``i % len(families)``).
    turning_radius : float, optional
        Cells; default ``3.5 side / 128``.
    footprint : str, optional
        :meth:`Footprint.parse` text; default a ``2.5 x 1.25`` rectangle whose centre lies
        ``0.75`` ahead of the rear axle (the reference), times ``side / 128``: the car the
        ``parking`` family's bays are sized for (at 256 cells, 5 x 2.5 with a turning
        radius of 7).
    clearance : float, optional
        Free margin around the footprint at a sampled pose (a parking bay's goal pose needs
        only the footprint free); default ``0.5 side / 128``.
    straight : float, optional
        The car must be able to drive straight ahead out of the start pose, and straight
        into the goal pose, over this many cells with its footprint free; default the
        turning radius. (Without it a forward-only car sampled facing a wall is often
        trapped, and a parking bay's nose-out pose cannot be entered forwards.)
    min_separation : float
        Least distance between the start and goal positions, as a share of the side.
    seed : int
    sources : tuple of RefSource
        The reference runs (:func:`default_sources`).
    pose_attempts : int
        Pose draws per candidate before it is discarded.
    """

    side: int = 128
    steering: str = "dubins"
    families: tuple[str, ...] = CAR_FAMILIES
    turning_radius: float | None = None
    footprint: str | None = None
    clearance: float | None = None
    min_separation: float = 0.3
    seed: int = 0
    sources: tuple[RefSource, ...] = field(default_factory=default_sources)
    straight: float | None = None
    pose_attempts: int = 4000

    def __post_init__(self) -> None:
        from rpnn.maps.families import FAMILIES
        from rpnn.maps.poses import STEERINGS
        from rpnn.planners import planner_entry

        if self.steering not in STEERINGS:
            raise ConfigError(
                f"steering must be one of {', '.join(STEERINGS)}, got {self.steering!r}"
            )
        unknown = [f for f in self.families if f not in FAMILIES]
        if unknown or not self.families:
            raise ConfigError(f"unknown map families {unknown}; valid: {', '.join(FAMILIES)}")
        if self.side < 32:
            raise ConfigError(f"map side must be >= 32 cells, got {self.side}")
        if not 0 <= self.min_separation < 1:
            raise ConfigError(
                f"min_separation is a share of the side in [0, 1), got {self.min_separation}"
            )
        if not self.sources:
            raise ConfigError("give at least one reference source")
        for s in self.sources:
            if planner_entry(s.planner).space != "se2":
                raise ConfigError(f"reference planner {s.planner!r} does not plan for a car")
        self.robot()  # checks the radius and footprint

    @property
    def scale(self) -> float:
        return self.side / _BASE_SIDE

    def robot(self) -> CarRobot:
        u = self.scale
        fp = (
            Footprint.parse(self.footprint)
            if self.footprint is not None
            else Footprint.rectangle(2.5 * u, 1.25 * u, 0.75 * u)
        )
        radius = self.turning_radius if self.turning_radius is not None else 3.5 * u
        return CarRobot(float(radius), fp, reverse=self.steering == "reeds-shepp")

    def straight_run(self) -> float:
        """How far the car must drive straight out of the start and into the goal."""
        if self.straight is not None:
            return float(self.straight)
        return self.robot().turning_radius

    def margin(self) -> float:
        return float(self.clearance) if self.clearance is not None else 0.5 * self.scale

    def describe(self) -> dict:
        """JSON-ready settings, defaults filled in (what a resumed set must share)."""
        d = asdict(self)
        robot = self.robot()
        d["families"] = list(self.families)
        d["sources"] = [asdict(s) | {"label": s.label} for s in self.sources]
        d["turning_radius"] = robot.turning_radius
        d["footprint"] = footprint_text(robot.footprint)
        d["clearance"] = self.margin()
        d["straight"] = self.straight_run()
        return d


# ------------------------------------------------------------------- candidates


@dataclass(frozen=True, eq=False)
class Candidate:
    """A drawn problem (``problem`` is ``None`` when it was discarded: ``reason``)."""

    index: int
    family: str
    problem: CarProblem | None
    reason: str | None = None


def draw_candidate(config: CarSetConfig, index: int) -> Candidate:
    """Candidate ``index`` of a set (deterministic from ``config.seed`` and ``index``;
    poses by :func:`rpnn.planning.car_poses.draw_car_poses`)."""
    from rpnn.maps.families import generate_map
    from rpnn.planning.car_poses import draw_car_poses

    family = config.families[index % len(config.families)]
    rng = np.random.default_rng(np.random.SeedSequence(config.seed, spawn_key=(index, 0)))
    side = config.side
    try:
        grid = generate_map(family, (side, side), rng)
    except InvalidMapError:
        return Candidate(index, family, None, NO_MAP)
    problem, reason = draw_car_poses(
        grid, family, config.robot(), rng, clearance=config.margin(),
        straight=config.straight_run(), min_distance=config.min_separation * side,
        pose_attempts=config.pose_attempts,
    )  # fmt: skip
    return Candidate(index, family, problem, reason)


# ------------------------------------------------------------------------ checks


def check_path(
    problem: CarProblem,
    poses,
    cost: float,
    path_is_free: Callable[[np.ndarray, np.ndarray, np.ndarray], bool] | None = None,
    *,
    point_optimum: float | None = None,
) -> str | None:
    """Why a planner's path is not a valid solution of ``problem`` (``None``: it is).

    Parameters
    ----------
    problem : CarProblem
    poses : array_like of shape (K, 3)
        The path's waypoints (``PlanResult.poses``).
    cost : float
        Its reported cost.
    path_is_free : callable, optional
        ``path_is_free(occupancy, footprint_params, poses) -> bool`` over the poses of the
        curves at the robot's check step; default the compiled
        :func:`~rpnn.geometry.footprint.pose_is_free_exact` at each.
    point_optimum : float, optional
        The point-robot optimum of the reference point (computed when not given).
    """
    from rpnn.geometry.footprint import pose_is_free_exact
    from rpnn.geometry.steering import steering_path

    robot = problem.robot
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    if len(poses) < 2 or not math.isfinite(cost):
        return "no path"
    d_th = lambda a, b: abs((a - b + math.pi) % (2 * math.pi) - math.pi)  # noqa: E731
    for name, want, got in (("start", problem.start, poses[0]), ("goal", problem.goal, poses[-1])):
        if math.hypot(got[0] - want[0], got[1] - want[1]) > 1e-6 or d_th(got[2], want[2]) > 1e-6:
            return f"the path does not end at the {name} pose"
    length = sum(
        steering_path(robot.steering, a, b, robot.turning_radius).length
        for a, b in zip(poses[:-1], poses[1:], strict=True)
    )
    if abs(length - cost) > 1e-9 * max(1.0, cost):
        return f"length along the curves {length!r} differs from the cost {cost!r}"
    direct = steering_path(robot.steering, problem.start, problem.goal, robot.turning_radius).length
    if cost < direct * (1 - 1e-9):
        return f"cost {cost!r} below the steering distance {direct!r}"
    if point_optimum is None:
        point_optimum = _point_optimum(problem)
    if point_optimum is not None and cost < point_optimum * (1 - 1e-9):
        return f"cost {cost!r} below the point-robot optimum {point_optimum!r}"
    dense = robot.curve_poses(poses)
    occ = problem.map.occupancy
    fp = robot.footprint.kernel_params()
    if path_is_free is None:
        free = all(pose_is_free_exact(occ, fp, *p) for p in dense)
    else:
        free = bool(path_is_free(occ, fp, dense))
    return None if free else "the footprint collides along the path"


def _point_optimum(problem: CarProblem) -> float | None:
    from rpnn.maps.grid import PlanningProblem
    from rpnn.oracle import shortest_path

    try:
        return float(shortest_path(PlanningProblem(problem.map, problem.start_xy,
                                                   problem.goal_xy)).cost)  # fmt: skip
    except Exception:  # the reference point alone cannot reach: no bound
        return None


# ------------------------------------------------------------------- generation


def _ompl_version() -> str | None:
    import importlib.metadata

    try:
        return importlib.metadata.version("ompl")
    except importlib.metadata.PackageNotFoundError:
        return None


def reference_runs(problem: CarProblem, config: CarSetConfig, index: int, path_is_free=None):
    """Run every reference source on ``problem``; the log fields of the candidate.

    Returns
    -------
    dict
        ``runs`` (per source: ``source``, ``cost`` (None: no path), ``samples``,
        ``time_s``, ``cpu_s``, ``check`` (None: passed, else why not)), ``c_ref``,
        ``c_ref_source``, ``poses`` (the chosen path's waypoints) and ``point_optimum``.
    """
    from rpnn.planners import make_planner

    point = _point_optimum(problem)
    runs, best = [], None
    for k, src in enumerate(config.sources):
        seed = int(np.random.SeedSequence(config.seed, spawn_key=(index, 1, k))
                   .generate_state(1, np.uint64)[0])  # fmt: skip
        planner = make_planner(src.planner)
        c0, w0 = time.process_time(), time.perf_counter()
        res = planner.solve(problem, np.random.default_rng(seed), termination=src.termination(),
                            seed=seed)  # fmt: skip
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
        solved = math.isfinite(res.cost)
        c1 = time.process_time()
        why = (
            check_path(problem, res.poses, res.cost, path_is_free, point_optimum=point)
            if solved
            else "no path"
        )
        run = {
            "source": src.label,
            "cost": float(res.cost) if solved else None,
            "samples": int(res.samples),
            "time_s": wall,
            "cpu_s": cpu,
            "check": why,
            "check_cpu_s": time.process_time() - c1,
        }
        runs.append(run)
        if why is None and (best is None or res.cost < best[0]):
            best = (float(res.cost), src.label, np.asarray(res.poses).tolist())
    out = {"runs": runs, "point_optimum": point}
    if best is not None:
        out.update(c_ref=best[0], c_ref_source=best[1], poses=best[2])
    else:
        reason = UNSOLVED if all(r["cost"] is None for r in runs) else REJECTED
        out.update(c_ref=None, c_ref_source=None, poses=None, reason=reason)
    return out


def _map_name(index: int, family: str) -> str:
    return f"{MAPS_DIR}/{index:04d}-{family}.png"


def _rows(records: Sequence[dict]) -> list[CarSetRow]:
    return [
        CarSetRow(
            map=r["map"], start=tuple(r["start"]), goal=tuple(r["goal"]),
            turning_radius=r["turning_radius"], reverse=r["reverse"], footprint=r["footprint"],
            c_ref=r["c_ref"], c_ref_source=r["c_ref_source"], family=r["family"],
        )
        for r in sorted(records, key=lambda r: r["index"]) if r["status"] == _KEPT
    ]  # fmt: skip


def set_statistics(records: Sequence[dict]) -> dict:
    """Counts of a set's log: candidates, kept, discarded by reason, per family, the
    ``c_ref`` sources, and CPU time (planning and checks), in seconds."""
    fams: dict[str, dict] = {}
    reasons: dict[str, int] = {}
    sources: dict[str, int] = {}
    cpu = {"planning_s": 0.0, "checks_s": 0.0, "candidates_s": 0.0}
    kept = 0
    for r in records:
        f = fams.setdefault(r["family"], {"candidates": 0, "kept": 0, "discarded": {}})
        f["candidates"] += 1
        cpu["candidates_s"] += float(r.get("draw_cpu_s") or 0.0)
        for run in r.get("runs") or ():
            cpu["planning_s"] += float(run["cpu_s"])
            cpu["checks_s"] += float(run.get("check_cpu_s") or 0.0)
        if r["status"] == _KEPT:
            kept += 1
            f["kept"] += 1
            src = r["c_ref_source"]
            sources[src] = sources.get(src, 0) + 1
        else:
            reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
            f["discarded"][r["reason"]] = f["discarded"].get(r["reason"], 0) + 1
    cpu["total_s"] = sum(cpu.values())
    return {
        "candidates": len(records),
        "kept": kept,
        "discarded": sum(reasons.values()),
        "discarded_by_reason": reasons,
        "by_family": fams,
        "c_ref_sources": sources,
        "cpu": cpu,
    }


def _manifest(config: CarSetConfig, records, created: str | None) -> dict:
    from rpnn.provenance import stamp

    st = stamp()
    return {
        "format": _FORMAT,
        "kind": "rpnn car problem set",
        "settings": config.describe(),
        "robot": config.robot().describe(),
        "statistics": set_statistics(records),
        "ompl_version": _ompl_version(),
        "created": created or st["date"],
        "updated": st["date"],
        "rpnn_version": st["rpnn_version"],
        "commit": st.get("commit"),
        "dirty": st.get("dirty"),
        "cpu": {k: st["cpu"].get(k) for k in ("model", "logical_cpus", "usable_cpus")},
    }


def make_car_set(
    folder: str | Path,
    config: CarSetConfig,
    count: int,
    *,
    max_candidates: int | None = None,
    path_is_free=None,
    progress: bool = True,
) -> dict:
    """Generate (or resume) a set of ``count`` problems in ``folder``.

    Candidates ``0, 1, ...`` are drawn (:func:`draw_candidate`), their reference runs made
    (:func:`reference_runs`) and each outcome appended to ``c-ref.jsonl``; after each one
    ``car-problems.csv`` and ``set.json`` are rewritten atomically (a kept problem's map
    first). A rerun skips the candidates in the log and stops once ``count`` are kept
    (or ``max_candidates``, default ``4 count``, were drawn).

    Parameters
    ----------
    folder : path
    config : CarSetConfig
    count : int
        Problems to keep.
    max_candidates : int, optional
    path_is_free : callable, optional
        The pose checker of :func:`check_path` (default the compiled one).
    progress : bool
        A progress bar (kept problems).

    Returns
    -------
    dict
        The statistics (:func:`set_statistics`).

    Raises
    ------
    ConfigError
        ``folder`` holds a set made with other settings.
    """
    from tqdm.auto import tqdm

    from rpnn.maps.io import save_map

    folder = Path(folder)
    manifest_path = folder / SET_FILE
    created = None
    settings = config.describe()
    if manifest_path.is_file():
        old = json.loads(manifest_path.read_text())
        now = json.loads(json.dumps(settings))
        then = old.get("settings") or {}
        diff = sorted(k for k in now.keys() | then.keys() if now.get(k) != then.get(k))
        if diff:
            raise ConfigError(
                f"{folder} holds a car set made with other settings ({', '.join(diff)} "
                "differ); use another folder, or the same settings to resume it"
            )
        created = old.get("created")
    store = RecordStore(folder / LOG_FILE, ("index",))
    limit = max_candidates if max_candidates is not None else 4 * count
    kept = sum(r["status"] == _KEPT for r in store.records)
    robot = config.robot()
    fp_text = footprint_text(robot.footprint)
    with tqdm(total=count, initial=min(kept, count), desc=f"car set {folder.name}",
              unit="problem", disable=not progress) as bar:  # fmt: skip
        index = 0
        while kept < count and index < limit:
            if store.done((index,)):
                index += 1
                continue
            c0 = time.process_time()
            cand = draw_candidate(config, index)
            rec = {"index": index, "family": cand.family, "draw_cpu_s": time.process_time() - c0}
            if cand.problem is None:
                rec.update(status="discarded", reason=cand.reason)
            else:
                p = cand.problem
                rec.update(start=list(p.start), goal=list(p.goal))
                out = reference_runs(p, config, index, path_is_free)
                rec.update(out)
                if out["c_ref"] is None:
                    rec["status"] = "discarded"
                else:
                    name = _map_name(index, cand.family)
                    with atomic_output(folder / name, suffix=".png") as tmp:
                        save_map(p.map, tmp)
                    rec.update(status=_KEPT, reason=None, map=name,
                               turning_radius=robot.turning_radius, reverse=robot.reverse,
                               footprint=fp_text)  # fmt: skip
                    kept += 1
                    bar.update()
            store.append(rec)
            write_car_csv(folder, _rows(store.records))
            write_json(manifest_path, _manifest(config, store.records, created))
            created = created or json.loads(manifest_path.read_text())["created"]
            bar.set_postfix(candidates=len(store.records), discarded=len(store.records) - kept)
            index += 1
    if kept < count:
        log.warning("%s: %d of %d problems kept after %d candidates", folder, kept, count, index)
    write_car_csv(folder, _rows(store.records))
    write_json(manifest_path, _manifest(config, store.records, created))
    return set_statistics(read_records(folder / LOG_FILE))

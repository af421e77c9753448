"""Where a bench's problems come from: ``--maps SOURCE ...`` -> :class:`BenchProblem` list.

A SOURCE is one of

``FILE.scen``
    A Moving AI scenario file, on the map it names (looked up beside the ``.scen`` file,
    by its path and by its file name).
``FILE.map``
    A Moving AI map with its scenarios in ``FILE.map.scen`` or ``FILE.scen`` beside it.
``DIR``
    An rpnn dataset (a folder with ``manifest.json``): the samples of ``--split``; a
    folder with ``problems.csv`` (columns ``map,start_x,start_y,goal_x,goal_y``, a map
    path relative to the folder in any format of :func:`rpnn.maps.io.load_map`, points in
    cell units); a car problem set (a folder with ``car-problems.csv``,
    :mod:`rpnn.evaluation.car_sets`: SE(2) poses, a robot per row and its reference cost
    ``c_ref``, which becomes the problem's ``c*``); or a folder of ``.scen`` files (each as
    above, in name order).
``FAMILY:COUNT``
    ``COUNT`` maps of a map family (:data:`rpnn.maps.families.FAMILIES`, CEMP or
    general) of ``size``, drawn from the master seed.

``problems_per_map`` keeps that many problems per map (of a scenario file or
``problems.csv``: evenly spaced over the map's rows, so every difficulty bucket of a
Moving AI file is represented; of a family map: sampled). ``max_maps`` keeps the first
maps of each source. A problem whose start or goal is not in free space, or whose goal
cannot be reached, is skipped and counted (:attr:`Resolved.skipped`); a malformed file or
a scenario whose map has another size is an error.

A bench plans for one robot: point problems (:class:`~rpnn.maps.grid.PlanningProblem`)
with the planners whose registry entry has ``space == "r2"``, or car problems
(:class:`~rpnn.maps.poses.CarProblem`) with those of ``space == "se2"``; sources or
planners of both are refused (:func:`check_spaces`).
"""

from __future__ import annotations

import csv
import hashlib
import logging
import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rpnn.errors import ConfigError, InvalidMapError, InvalidProblemError, MapFormatError
from rpnn.evaluation.runs import PARTS
from rpnn.maps.grid import GridMap, PlanningProblem
from rpnn.maps.poses import CarProblem

log = logging.getLogger(__name__)

__all__ = [
    "PROBLEMS_CSV",
    "BenchProblem",
    "Resolved",
    "check_spaces",
    "problem_space",
    "resolve_sources",
]

PROBLEMS_CSV = "problems.csv"
_CSV_COLUMNS = ("map", "start_x", "start_y", "goal_x", "goal_y")
_FAMILY_SOURCE = re.compile(r"([A-Za-z_][A-Za-z0-9_]*):(\d+)")
_MAP_ATTEMPTS = 20

#: Why a problem was skipped.
NOT_FREE = "start or goal not in free space"
UNREACHABLE = "goal unreachable"


@dataclass(frozen=True, eq=False)
class BenchProblem:
    """One problem of a bench.

    Attributes
    ----------
    id : str
        Unique within the bench, stable across runs (e.g. ``"arena.map#12"``).
    group : str
        Map group of the report (a Moving AI map's stem, a family).
    source : str
        The SOURCE it came from.
    map_name : str
    problem : PlanningProblem or CarProblem
    c_star : float or None
        The optimal cost when the source knows it (an rpnn dataset's oracle cost); for a
        car problem its reference cost ``c_ref`` (always known).
    path_xy : ndarray of shape (N, 2) or None
        The optimal path when the source knows it (``None`` for a car problem).
    c_ref_source : str or None
        A car problem's: which run gave ``c_ref``.
    """

    id: str
    group: str
    source: str
    map_name: str
    problem: PlanningProblem | CarProblem
    c_star: float | None = None
    path_xy: np.ndarray | None = None
    c_ref_source: str | None = None

    @property
    def is_car(self) -> bool:
        return isinstance(self.problem, CarProblem)

    def meta(self) -> dict:
        """JSON-ready identity of the problem (no arrays but its points or poses).

        A car problem's ``start`` and ``goal`` are poses ``[x, y, theta]``, and it adds
        ``robot`` (:meth:`CarRobot.describe <rpnn.maps.poses.CarRobot.describe>`) and
        ``c_ref_source``.
        """
        occ = self.problem.map.occupancy
        if self.is_car:
            ends = {"start": list(self.problem.start), "goal": list(self.problem.goal)}
        else:
            ends = {"start": list(self.problem.start_xy), "goal": list(self.problem.goal_xy)}
        out = {
            "id": self.id,
            "group": self.group,
            "source": self.source,
            "map": self.map_name,
            "shape": list(occ.shape),
            **ends,
            "map_sha256": map_digest(occ),
        }
        if self.is_car:
            out["robot"] = self.problem.robot.describe()
            out["c_ref_source"] = self.c_ref_source
        return out


def map_digest(occupancy: np.ndarray) -> str:
    """SHA-256 of a grid's shape and bits."""
    h = hashlib.sha256(np.asarray(occupancy.shape, dtype=np.int64).tobytes())
    h.update(np.packbits(occupancy).tobytes())
    return h.hexdigest()


@dataclass
class Resolved:
    """The problems of the sources and the ones skipped.

    Attributes
    ----------
    problems : list of BenchProblem
    skipped : list of dict
        ``{"id", "reason", "message"}`` per skipped problem.
    """

    problems: list[BenchProblem] = field(default_factory=list)
    skipped: list[dict] = field(default_factory=list)

    def skipped_counts(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for s in self.skipped:
            out[s["reason"]] = out.get(s["reason"], 0) + 1
        return out


def resolve_sources(config) -> Resolved:
    """The problems of ``config.sources`` (a :class:`BenchConfig`), in source order.

    Raises
    ------
    ConfigError
        An unknown family, a source that is no file, folder or ``FAMILY:COUNT``, point and
        car problems or planners mixed (:func:`check_spaces`), a problem named twice, or
        no valid problem at all.
    MapFormatError
        A malformed map, scenario or problems file, or a scenario whose map has another
        size.
    """
    out = Resolved()
    for source in config.sources:
        for item in _expand(source, config):
            if isinstance(item, dict):
                out.skipped.append(item)
            else:
                out.problems.append(item)
    check_spaces(config.planners, out.problems)
    seen: set[str] = set()
    for p in out.problems:
        if p.id in seen:
            raise ConfigError(f"problem {p.id!r} comes twice from the sources; give each once")
        seen.add(p.id)
    if out.skipped:
        counts = ", ".join(f"{n} {reason}" for reason, n in out.skipped_counts().items())
        log.warning("skipped %d problems: %s", len(out.skipped), counts)
    if not out.problems:
        raise ConfigError(
            f"no valid problem in {' '.join(config.sources)}"
            + (f" ({len(out.skipped)} skipped: {out.skipped[0]['message']})" if out.skipped else "")
        )
    return out


def problem_space(problem) -> str:
    """``"se2"`` for a :class:`CarProblem`, else ``"r2"`` (:data:`rpnn.planning.entry.SPACES`)."""
    return "se2" if isinstance(problem, CarProblem) else "r2"


_ROBOT = {"r2": "point-robot", "se2": "car"}


def check_spaces(planners, problems=()) -> None:
    """Refuse a bench that mixes point and car planners, or problems, or plans one robot's
    problems with the other's planners (one line, :class:`~rpnn.errors.ConfigError`).

    Parameters
    ----------
    planners : sequence of str
        Registry names (asked for ``planner_entry(name).space``).
    problems : sequence of BenchProblem
    """
    from rpnn.planners import planner_entry

    by_space: dict[str, list[str]] = {}
    for name in planners:
        by_space.setdefault(planner_entry(name).space, []).append(name)
    if len(by_space) > 1:
        raise ConfigError(
            "--planners mixes "
            + " and ".join(f"{_ROBOT[k]} planners ({', '.join(v)})" for k, v in by_space.items())
            + "; a bench plans for one robot: run them in two benches"
        )
    kinds: dict[str, str] = {}
    for p in problems:
        kinds.setdefault(problem_space(p.problem), p.source)
    if len(kinds) > 1:
        raise ConfigError(
            "--maps mixes "
            + " and ".join(f"{_ROBOT[k]} problems ({src})" for k, src in kinds.items())
            + "; a bench plans for one robot: run them in two benches"
        )
    if kinds and by_space and set(kinds) != set(by_space):
        (space, names), (kind, src) = next(iter(by_space.items())), next(iter(kinds.items()))
        raise ConfigError(
            f"planners {', '.join(names)} plan for a {_ROBOT[space]}, but {src} holds "
            f"{_ROBOT[kind]} problems; give "
            + ("a car problem set (a folder with car-problems.csv)" if space == "se2"
               else "point problems (a .scen, problems.csv, dataset or FAMILY:COUNT)")
            + f" or {_ROBOT[kind]} planners"
        )  # fmt: skip


# ------------------------------------------------------------------------ dispatch


def _expand(source: str, config) -> Iterator:
    path = Path(source)
    if path.is_dir():
        yield from _directory(path, source, config)
    elif path.is_file():
        suffix = path.suffix.lower()
        if suffix == ".scen":
            yield from _scenario_file(path, source, config, None)
        elif suffix == ".map":
            yield from _scenario_file(_scen_of(path), source, config, path)
        else:
            raise ConfigError(
                f"--maps {source}: a file source is a Moving AI .map or .scen; put PNG maps "
                f"in a folder with a {PROBLEMS_CSV} ({','.join(_CSV_COLUMNS)})"
            )
    elif m := _FAMILY_SOURCE.fullmatch(source):
        yield from _family(m.group(1), int(m.group(2)), source, config)
    else:
        from rpnn.maps.families import FAMILIES

        raise ConfigError(
            f"--maps {source}: no such file or folder; a source is a Moving AI .map or .scen, "
            f"a folder (rpnn dataset, {PROBLEMS_CSV}, or .scen files) or FAMILY:COUNT with a "
            f"family of: {', '.join(FAMILIES)}"
        )


def _directory(path: Path, source: str, config) -> Iterator:
    from rpnn.data.layout import MANIFEST_FILE
    from rpnn.evaluation.car_sets import CAR_PROBLEMS_CSV

    if (path / MANIFEST_FILE).is_file():
        yield from _dataset(path, source, config)
    elif (path / PROBLEMS_CSV).is_file():
        yield from _problems_csv(path / PROBLEMS_CSV, source, config)
    elif (path / CAR_PROBLEMS_CSV).is_file():
        yield from _car_problems_csv(path, source, config)
    else:
        scens = sorted(path.glob("*.scen"))
        if not scens:
            raise ConfigError(
                f"--maps {source}: the folder holds no manifest.json (rpnn dataset), no "
                f"{PROBLEMS_CSV}, no {CAR_PROBLEMS_CSV} (car problem set) and no .scen files"
            )
        for scen in scens[: config.max_maps]:
            yield from _scenario_file(scen, source, config, None)


def _checked(bp: BenchProblem) -> BenchProblem | dict:
    if not bp.problem.is_reachable():
        return _skip(bp.id, UNREACHABLE, f"{bp.id}: the goal cannot be reached from the start")
    return bp


def _skip(pid: str, reason: str, message: str) -> dict:
    return {"id": pid, "reason": reason, "message": message}


def spread(n: int, m: int | None) -> list[int]:
    """``m`` indices evenly spaced over ``range(n)`` (all of them when ``m`` is None or >= n).

    Examples
    --------
    >>> spread(10, 3), spread(3, 5)
    ([0, 4, 9], [0, 1, 2])
    """
    if m is None or m >= n:
        return list(range(n))
    return [int(i) for i in np.linspace(0, n - 1, m).round()]


# ------------------------------------------------------------------------ Moving AI


def _scen_of(map_path: Path) -> Path:
    for cand in (map_path.with_name(map_path.name + ".scen"), map_path.with_suffix(".scen")):
        if cand.is_file():
            return cand
    raise ConfigError(
        f"--maps {map_path}: no scenario file beside it; put {map_path.name}.scen next to the "
        "map or give the .scen file as the source"
    )


def _map_of(scen: Path, map_name: str) -> Path:
    named = Path(map_name)
    cands = [scen.parent / named, scen.parent / named.name]
    if scen.name.endswith(".map.scen"):
        cands.append(scen.with_suffix(""))
    for cand in cands:
        if cand.is_file():
            return cand
    raise MapFormatError(
        f"{scen} names the map {map_name!r}, which is not beside it; put the .map file next "
        "to the .scen file or give the .map as the source"
    )


def _scenario_file(scen: Path, source: str, config, map_path: Path | None) -> Iterator:
    from rpnn.maps.io import load_map, load_movingai_scen

    scenarios = load_movingai_scen(scen)
    by_map: dict[str, list[int]] = {}
    for i, s in enumerate(scenarios):
        by_map.setdefault(s.map_name, []).append(i)
    for map_name, rows in list(by_map.items())[: config.max_maps]:
        path = map_path or _map_of(scen, map_name)
        if map_path is not None and Path(map_name).name != map_path.name:
            log.warning("%s names map %r, but the map given is %s", scen, map_name, map_path)
        gridmap = load_map(path)
        for i in (rows[k] for k in spread(len(rows), config.problems_per_map)):
            pid = f"{path.name}#{i}"
            s = scenarios[i]
            try:
                problem = s.problem(gridmap)
            except MapFormatError as err:
                raise MapFormatError(f"{scen} scenario {i} on {path}: {err}") from None
            except InvalidProblemError as err:
                yield _skip(pid, NOT_FREE, f"{scen} scenario {i}: {err}")
                continue
            yield _checked(BenchProblem(pid, path.stem, source, path.name, problem))


# ------------------------------------------------------------------ problems.csv


def _problems_csv(path: Path, source: str, config) -> Iterator:
    from rpnn.maps.io import load_map

    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        missing = [c for c in _CSV_COLUMNS if c not in (reader.fieldnames or ())]
        if missing:
            raise MapFormatError(
                f"{path}: missing column(s) {', '.join(missing)}; the header must name "
                f"{','.join(_CSV_COLUMNS)}"
            )
        rows = list(reader)
    by_map: dict[str, list[int]] = {}
    for i, row in enumerate(rows):
        by_map.setdefault(row["map"], []).append(i)
    for map_name, idx in list(by_map.items())[: config.max_maps]:
        gridmap = load_map(path.parent / map_name)
        for i in (idx[k] for k in spread(len(idx), config.problems_per_map)):
            pid = f"{map_name}#{i}"
            row = rows[i]
            try:
                pts = [float(row[c]) for c in _CSV_COLUMNS[1:]]
            except (TypeError, ValueError):
                raise MapFormatError(
                    f"{path}: row {i + 2}: start_x, start_y, goal_x, goal_y must be numbers, "
                    f"got {[row[c] for c in _CSV_COLUMNS[1:]]}"
                ) from None
            try:
                problem = PlanningProblem(gridmap, pts[:2], pts[2:])
            except InvalidProblemError as err:
                yield _skip(pid, NOT_FREE, f"{path}: row {i + 2}: {err}")
                continue
            yield _checked(BenchProblem(pid, Path(map_name).stem, source, map_name, problem))


# -------------------------------------------------------------- car-problems.csv


def _car_problems_csv(folder: Path, source: str, config) -> Iterator:
    from rpnn.errors import UnreachableGoalError
    from rpnn.evaluation.car_sets import CAR_PROBLEMS_CSV, read_car_set
    from rpnn.maps.io import load_map
    from rpnn.planning.car import check_car_problem

    path = folder / CAR_PROBLEMS_CSV
    rows = read_car_set(path)
    by_map: dict[str, list[int]] = {}
    for i, row in enumerate(rows):
        by_map.setdefault(row.map, []).append(i)
    for map_name, idx in list(by_map.items())[: config.max_maps]:
        gridmap = load_map(folder / map_name)
        for i in (idx[k] for k in spread(len(idx), config.problems_per_map)):
            pid = f"{map_name}#{i}"
            row = rows[i]
            try:
                problem = row.problem(gridmap)
            except InvalidProblemError as err:
                yield _skip(pid, NOT_FREE, f"{path}: row {i + 2}: {err}")
                continue
            except ConfigError as err:
                raise MapFormatError(f"{path}: row {i + 2}: {err}") from None
            try:
                check_car_problem(problem)
            except UnreachableGoalError as err:
                yield _skip(pid, UNREACHABLE, f"{path}: row {i + 2}: {err}")
                continue
            yield BenchProblem(pid, row.family or Path(map_name).stem, source, map_name, problem,
                               c_star=row.c_ref, c_ref_source=row.c_ref_source)  # fmt: skip


# ------------------------------------------------------------------- generated, dataset


def _family(name: str, count: int, source: str, config) -> Iterator:
    from rpnn.maps.families import FAMILIES, generate_map, sample_problem

    if name not in FAMILIES:
        raise ConfigError(
            f"--maps {source}: unknown map family {name!r}; valid: {', '.join(FAMILIES)}"
        )
    fam = list(FAMILIES).index(name)
    h, w = config.size
    per_map = config.problems_per_map or 1
    for i in range(min(count, config.max_maps or count)):
        ss = np.random.SeedSequence(config.seed, spawn_key=(PARTS["bench_maps"], fam, i))
        rng = np.random.default_rng(ss)
        for _ in range(_MAP_ATTEMPTS):
            grid = generate_map(name, (h, w), rng)
            try:
                problems = [sample_problem(grid, rng) for _ in range(per_map)]
            except InvalidMapError:
                continue
            break
        else:
            raise ConfigError(f"family {name!r} gave no map with a valid problem at {h}x{w}")
        map_name = f"{name}-{h}x{w}-{i}"
        for k, problem in enumerate(problems):
            yield _checked(BenchProblem(f"{map_name}#{k}", name, source, map_name, problem))


def _dataset(path: Path, source: str, config) -> Iterator:
    from rpnn.data.reader import CempDataset

    ds = CempDataset(path)
    for i in ds.split_indices(config.split)[: config.max_maps]:
        s = ds[int(i)]
        problem = PlanningProblem(GridMap(s.occupancy), s.start_xy, s.goal_xy)
        pid = f"{path.name}/{config.split}/{int(i)}"
        yield _checked(
            BenchProblem(pid, s.family, source, pid, problem, c_star=s.cost, path_xy=s.path_xy)
        )

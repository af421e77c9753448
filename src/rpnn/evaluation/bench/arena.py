"""A bench as a Planner Arena database, written directly (no ``ompl`` package needed).

OMPL's ``ompl_benchmark_statistics.py`` reads benchmark logs (:mod:`.ompl_log`) into the
SQLite database that Planner Arena (plannerarena.org) loads; :func:`write_arena_db` writes
that database from the same :class:`~rpnn.evaluation.bench.ompl_log.Experiment` objects,
with the same tables (``experiments``, ``plannerConfigs``, ``enums``, ``runs``,
``progress``), columns, rows and views.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Sequence
from pathlib import Path

from rpnn.evaluation.bench.ompl_log import (
    Experiment,
    PlannerBlock,
    experiments,
)
from rpnn.fileio import atomic_output

__all__ = ["write_arena_db"]

#: The 12 fixed columns of the experiments table; experiment properties follow them.
_EXPERIMENT_COLUMNS = (
    ("id", "INTEGER PRIMARY KEY AUTOINCREMENT"),
    ("name", "VARCHAR(512)"),
    ("totaltime", "REAL"),
    ("timelimit", "REAL"),
    ("memorylimit", "REAL"),
    ("runcount", "INTEGER"),
    ("version", "VARCHAR(128)"),
    ("hostname", "VARCHAR(1024)"),
    ("cpuinfo", "TEXT"),
    ("date", "DATETIME"),
    ("seed", "VARCHAR(24)"),
    ("setup", "TEXT"),
)


def _value(v: str) -> str | None:
    """What OMPL's log reader stores for a log value (blank, nan and inf: NULL)."""
    return None if v in ("", "nan", "inf") else v


def _add_columns(cur, table: str, columns: Sequence[tuple[str, str]]) -> None:
    have = {row[1] for row in cur.execute(f"PRAGMA table_info({table})")}
    for name, kind in columns:
        if name not in have:
            cur.execute(f"ALTER TABLE {table} ADD {name} {kind}")
            have.add(name)


def _create_tables(cur) -> None:
    cols = ", ".join(f"{n} {t}" for n, t in _EXPERIMENT_COLUMNS)
    cur.execute(f"CREATE TABLE IF NOT EXISTS experiments ({cols})")
    cur.execute(
        "CREATE TABLE IF NOT EXISTS plannerConfigs (id INTEGER PRIMARY KEY "
        "AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT)"
    )
    cur.execute(
        "CREATE TABLE IF NOT EXISTS enums (name VARCHAR(512), value INTEGER, "
        "description TEXT, PRIMARY KEY (name, value))"
    )
    cur.execute(
        "CREATE TABLE IF NOT EXISTS runs (id INTEGER PRIMARY KEY AUTOINCREMENT, "
        "experimentid INTEGER, plannerid INTEGER, "
        "FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE, "
        "FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE)"
    )
    cur.execute(
        "CREATE TABLE IF NOT EXISTS progress (runid INTEGER, time REAL, "
        "PRIMARY KEY (runid, time), "
        "FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE)"
    )


def _column(name: str) -> str:
    return name.replace(" ", "_")


def _insert_experiment(cur, e: Experiment) -> None:
    _add_columns(cur, "experiments", sorted((n, t) for n, t, _ in e.properties))
    cols = [
        "name",
        "totaltime",
        "timelimit",
        "memorylimit",
        "runcount",
        "version",
        "hostname",
        "cpuinfo",
        "date",
        "seed",
        "setup",
    ] + [n for n, _, _ in e.properties]
    vals = [
        e.name,
        e.total_time,
        e.time_limit,
        e.memory_limit,
        e.runs_per_planner,
        " ".join(e.version),
        e.hostname,
        "".join(f"{s}\n" for s in e.cpuinfo),
        e.date,
        e.seed,
        "".join(f"{s}\n" for s in e.setup),
    ] + [v for _, _, v in e.properties]
    cur.execute(
        f"INSERT INTO experiments ({','.join(cols)}) VALUES ({','.join('?' * len(cols))})", vals
    )
    exp_id = cur.lastrowid
    for name, values in e.enums:
        if cur.execute("SELECT 1 FROM enums WHERE name = ?", (name,)).fetchone() is None:
            cur.executemany(
                "INSERT INTO enums VALUES (?, ?, ?)", [(name, j, d) for j, d in enumerate(values)]
            )
    for p in e.planners:
        _insert_planner(cur, exp_id, p)


def _insert_planner(cur, exp_id: int, p: PlannerBlock) -> None:
    settings = "".join(f"{s}\n;" for s in p.settings)
    row = cur.execute(
        "SELECT id FROM plannerConfigs WHERE name = ? AND settings = ?", (p.name, settings)
    ).fetchone()
    if row is None:
        cur.execute("INSERT INTO plannerConfigs VALUES (?, ?, ?)", (None, p.name, settings))
        planner_id = cur.lastrowid
    else:
        planner_id = row[0]
    _add_columns(cur, "runs", [(_column(n), t) for n, t in p.properties])
    cols = ["experimentid", "plannerid"] + [_column(n) for n, _ in p.properties]
    insert = f"INSERT INTO runs ({','.join(cols)}) VALUES ({','.join('?' * len(cols))})"
    run_ids = []
    for run in p.runs:
        cur.execute(insert, [exp_id, planner_id, *(_value(v) for v in run)])
        run_ids.append(cur.lastrowid)
    _add_columns(cur, "progress", [(_column(n), t) for n, t in p.progress_properties])
    cols = ["runid"] + [_column(n) for n, _ in p.progress_properties]
    insert = f"INSERT INTO progress ({','.join(cols)}) VALUES ({','.join('?' * len(cols))})"
    for run_id, points in zip(run_ids, p.progress):
        cur.executemany(insert, [[run_id, *(_value(v) for v in pt)] for pt in points])


def _create_views(cur) -> None:
    """The two views OMPL's statistics script adds: best configuration per planner name,
    over all experiments and per experiment (highest solved share, then lowest mean time).
    """
    runs = (
        "SELECT plannerid, plannerConfigs.name AS plannerName, experimentid, solved, "
        "time AS total_time FROM plannerConfigs INNER JOIN experiments INNER JOIN runs "
        "ON plannerConfigs.id = runs.plannerid AND experiments.id = runs.experimentid"
    )
    for view, by in (
        ("bestPlannerConfigsPerExperiment", ", experimentid"),
        ("bestPlannerConfigs", ""),
    ):
        sel = ", experimentid" if by else ""
        means = (
            f"SELECT plannerid, plannerName{sel}, AVG(solved) AS avg_solved, "
            f"AVG(total_time) AS avg_total_time FROM ({runs}) GROUP BY plannerid{by}"
        )
        best = (
            f"SELECT plannerid{sel}, MIN(avg_solved) AS avg_solved, avg_total_time "
            f"FROM ({means}) GROUP BY plannerName{by} "
            "ORDER BY avg_solved DESC, avg_total_time ASC"
        )
        cur.execute(f"DROP VIEW IF EXISTS {view}")
        cur.execute(f"CREATE VIEW IF NOT EXISTS {view} AS {best}")


def write_arena_db(path: str | Path, state: dict, records: Sequence[dict], prov: dict) -> Path:
    """The Planner Arena database of the bench, written atomically (replacing ``path``).

    It holds what OMPL's ``ompl_benchmark_statistics.py`` makes of :func:`write_ompl_logs`'
    files: the same tables, columns, rows and views.
    """
    with atomic_output(path, suffix=".db") as tmp:
        con = sqlite3.connect(tmp)
        try:
            cur = con.cursor()
            _create_tables(cur)
            for e in experiments(state, records, prov):
                _insert_experiment(cur, e)
            _create_views(cur)
            con.commit()
        finally:
            con.close()
    return Path(path)

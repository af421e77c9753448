"""The resumable record store: ``records.jsonl``, one JSON object per line.

Records are appended one line at a time and flushed, so an interrupted experiment loses
at most the line being written. On open, a torn last line (no newline, or not valid
JSON) is ignored and truncated away; a damaged line *before* the last one is an error
(the file was edited or two writers shared it). A record's *key* (a tuple of some of its
fields) says which unit of work it finishes; :meth:`RecordStore.done` lets a runner skip
finished work on restart.
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Iterable, Sequence
from pathlib import Path

from rpnn.errors import RpnnError

log = logging.getLogger(__name__)

__all__ = ["RecordsError", "RecordStore", "read_records", "to_json"]


class RecordsError(RpnnError):
    """A records file is damaged before its last line."""


def _clean(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if hasattr(value, "item") and not isinstance(value, (list, dict, str)):  # numpy scalar
        return _clean(value.item())
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def to_json(record: dict) -> str:
    """One line of JSON; non-finite floats become ``null``, numpy scalars plain numbers."""
    return json.dumps(_clean(record), sort_keys=False, allow_nan=False)


def _scan(path: Path) -> tuple[list[dict], int]:
    """Parse ``path``; return the records and the byte length of the valid prefix."""
    data = path.read_bytes()
    records: list[dict] = []
    pos = 0
    while pos < len(data):
        end = data.find(b"\n", pos)
        if end < 0:  # torn last line: no newline
            break
        line = data[pos:end].strip()
        if line:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError as exc:
                if data[end + 1 :].strip():
                    raise RecordsError(
                        f"{path}: line {len(records) + 1} is not valid JSON ({exc}) and is not "
                        "the last line; the file was damaged: delete it to start over"
                    ) from None
                break  # torn last line that happens to end in a newline
        pos = end + 1
    return records, pos


def read_records(path: str | Path) -> list[dict]:
    """All complete records of ``path`` (``[]`` if it does not exist); never writes.

    Parameters
    ----------
    path : path
        A ``records.jsonl`` file.

    Returns
    -------
    list of dict
    """
    p = Path(path)
    return _scan(p)[0] if p.exists() else []


class RecordStore:
    """Append-only records with keys, resumable after an interruption.

    Parameters
    ----------
    path : path
        ``records.jsonl`` (created with its folder).
    key_fields : sequence of str
        Fields whose values identify a unit of work.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "records.jsonl"
    >>> s = RecordStore(p, ["planner", "run"])
    >>> s.append({"planner": "rrt-star", "run": 0, "cost": 1.5})
    >>> _ = p.open("a").write('{"planner": "rrt-st')   # an interrupted write
    >>> s2 = RecordStore(p, ["planner", "run"])
    >>> len(s2.records), s2.done({"planner": "rrt-star", "run": 0})
    (1, True)
    """

    def __init__(self, path: str | Path, key_fields: Sequence[str]):
        self.path = Path(path)
        self.key_fields = tuple(key_fields)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self.path.exists():
            self.records, valid = _scan(self.path)
            if valid < self.path.stat().st_size:
                log.warning("%s: dropping a torn last line (interrupted write)", self.path)
                with self.path.open("r+b") as f:
                    f.truncate(valid)
        else:
            self.records = []
        self._keys = {self.key(r) for r in self.records}

    def key(self, record: dict) -> tuple:
        """The key of ``record`` (missing fields count as ``None``)."""
        return tuple(_clean(record.get(k)) for k in self.key_fields)

    def done(self, key_or_record) -> bool:
        """Whether a record with this key (a tuple, or a dict with the key fields) exists."""
        key = key_or_record if isinstance(key_or_record, tuple) else self.key(key_or_record)
        return key in self._keys

    def append(self, record: dict) -> None:
        """Write ``record`` as one line and flush it to the OS."""
        line = to_json(record) + "\n"
        with self.path.open("a", encoding="utf-8") as f:
            f.write(line)
            f.flush()
        rec = json.loads(line)
        self.records.append(rec)
        self._keys.add(self.key(rec))

    def extend(self, records: Iterable[dict]) -> None:
        for r in records:
            self.append(r)

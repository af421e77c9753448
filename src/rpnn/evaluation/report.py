"""Report plumbing: provenance, JSON summaries and markdown tables.

Every ``report.md`` starts with :func:`provenance_section`: the exact command, the
machine (platform, CPU count), the date, the rpnn version, the git commit (when the
package runs from a source checkout) and the config. Reports and summaries are written
atomically (:mod:`rpnn.fileio`), so a reader never sees half a summary.
"""

from __future__ import annotations

import json
import os
import platform
from datetime import datetime, timezone
from pathlib import Path

import yaml

from rpnn.fileio import atomic_write_text
from rpnn.provenance import cpu_info, git_state

__all__ = [
    "fmt_iqr",
    "fmt_mean_iqr",
    "fmt_pct",
    "git_commit",
    "machine",
    "markdown_table",
    "provenance",
    "provenance_section",
    "write_json",
]


def write_json(path: str | Path, obj) -> Path:
    """Write ``obj`` atomically as indented JSON (non-finite floats -> null)."""
    from rpnn.evaluation.records import _clean

    return atomic_write_text(path, json.dumps(_clean(obj), indent=1, allow_nan=False) + "\n")


def git_commit() -> str | None:
    """Short commit of the checkout rpnn runs from (``+dirty`` with local changes).

    ``None`` for an installed package (no checkout) or where git is unavailable.
    """
    g = git_state()
    return None if g["commit"] is None else g["commit"] + ("+dirty" if g["dirty"] else "")


def machine() -> dict:
    """Platform, processor, CPU count, CPU model and flags, Python and torch versions."""
    d = {
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "cpu": cpu_info(),
        "python": platform.python_version(),
    }
    try:
        import torch

        d["torch"] = torch.__version__
        d["torch_threads"] = torch.get_num_threads()
        d["cuda"] = torch.cuda.get_device_name(0) if torch.cuda.is_available() else None
    except ImportError:  # pragma: no cover - torch is a dependency
        pass
    return d


def provenance(command: str, config: dict) -> dict:
    """What made a result: command, config, machine, date, rpnn version, git commit."""
    from rpnn.version import __version__

    return {
        "command": command,
        "date": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "rpnn_version": __version__,
        "git_commit": git_commit(),
        "machine": machine(),
        "config": config,
    }


def _cpu_text(m: dict) -> str:
    """The CPU of a ``machine()`` dict; records written before it had ``cpu`` name the
    processor only."""
    cpu = m.get("cpu")
    if not cpu:
        return str(m.get("processor"))
    return f"{cpu['model']} ({cpu['class']}: {' '.join(cpu['flags']) or 'no vector flags'})"


def provenance_section(prov: dict, checkpoints: dict | None = None) -> str:
    """The markdown "How this was made" section of a report."""
    m = prov["machine"]
    lines = [
        "## How this was made",
        "",
        f"- command: `{prov['command']}`",
        f"- date: {prov['date']}; rpnn {prov['rpnn_version']}, "
        f"git commit {prov.get('git_commit') or 'unknown'}",
        f"- machine: {m.get('platform')}, {_cpu_text(m)}, {m.get('cpu_count')} CPUs, "
        f"Python {m.get('python')}, torch {m.get('torch')} ({m.get('torch_threads')} threads)"
        + (f", GPU {m['cuda']}" if m.get("cuda") else ""),
    ]
    if checkpoints:
        lines.append("- checkpoints:")
        for name, c in checkpoints.items():
            model = c.get("model", {})
            desc = f"{model.get('name', '?')} width {model.get('width', '?')}"
            if model.get("variant", "default") != "default":
                desc += f" variant {model['variant']}"
            ran = (
                f"; inference {c['backend']} {c['precision']}, {c['threads']} threads"
                if c.get("backend")
                else ""
            )
            lines.append(
                f"  - {name}: `{c['path']}` sha256 `{c['sha256'][:16]}…` ({desc}, "
                f"{c.get('resolution', '?')} px, loss {c.get('loss', '?')}{ran})"
            )
    lines += ["", "Config:", "", "```yaml", yaml.safe_dump(prov["config"], sort_keys=False)]
    lines += ["```", ""]
    return "\n".join(lines)


def markdown_table(header: list[str], rows: list[list[str]], align: str | None = None) -> str:
    """A GitHub markdown table; ``align`` is one of ``l``/``r`` per column."""
    align = align or "l" + "r" * (len(header) - 1)
    sep = ["---" if a == "l" else "---:" for a in align]
    out = ["| " + " | ".join(header) + " |", "| " + " | ".join(sep) + " |"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


def _num(v: float, digits: int) -> str:
    return f"{v:.{digits}f}" if digits >= 0 else f"{v:.3g}"


def fmt_iqr(q: dict | None, digits: int = 0, scale: float = 1.0) -> str:
    """``median [q1–q3]`` of a :func:`~rpnn.evaluation.stats.quartiles` dict."""
    if not q or q.get("median") is None:
        return "–"
    med, q1, q3 = (scale * q[k] for k in ("median", "q1", "q3"))
    return f"{_num(med, digits)} [{_num(q1, digits)}–{_num(q3, digits)}]"


def fmt_mean_iqr(q: dict | None, digits: int = 0, scale: float = 1.0) -> str:
    """``mean / median [q1–q3]`` of a :func:`~rpnn.evaluation.stats.quartiles` dict.

    Examples
    --------
    >>> fmt_mean_iqr({"mean": 4.0, "median": 2.5, "q1": 1.75, "q3": 4.75, "n": 4}, 1)
    '4.0 / 2.5 [1.8–4.8]'
    """
    if not q or q.get("mean") is None:
        return "–"
    return f"{_num(scale * q['mean'], digits)} / {fmt_iqr(q, digits, scale)}"


def fmt_pct(v: float | None, digits: int = 0) -> str:
    """A fraction as a percentage (``–`` for ``None``)."""
    return "–" if v is None else f"{100 * v:.{digits}f} %"

"""CLI subcommands. Each module has ``add_parser(subparsers)`` setting ``func=run``.

:data:`COMMANDS` is the one table of them: ``rpnn --help`` lists it without importing any
command module, and :mod:`rpnn.cli` imports only the module of the command that runs, so a
command's dependencies (torch, the web stack, ...) load only when that command is used.
"""

from __future__ import annotations

__all__ = ["COMMANDS", "summary"]

# name -> (module under rpnn.commands, one-line help); this order is the help's order.
COMMANDS: dict[str, tuple[str, str]] = {
    "oracle": ("rpnn.commands.oracle", "exact Euclidean shortest path (c*) of one problem"),
    "plan": ("rpnn.commands.plan", "plan a path with an RRT* variant or OMPL"),
    "generate": (
        "rpnn.commands.generate",
        "generate a dataset (maps, exact optimal paths, region labels; CEMP by default)",
    ),
    "dataset": ("rpnn.commands.dataset", "inspect, render, export or merge a dataset"),
    "train": ("rpnn.commands.train", "train a region-prediction model (rpnn, unet, need, mpt)"),
    "evaluate": (
        "rpnn.commands.evaluate",
        "Dice, IoU, precision, recall, path coverage and connectivity of a checkpoint",
    ),
    "predict": ("rpnn.commands.predict", "predict the promising region of one problem"),
    "export": (
        "rpnn.commands.export",
        "write a checkpoint as an ONNX model (dynamic batch, height and width)",
    ),
    "reproduce": (
        "rpnn.commands.reproduce",
        "reproduce a table or figure of the paper (records, summary, report, figures)",
    ),
    "bench": (
        "rpnn.commands.bench",
        "benchmark planners on map sets (records, report, OMPL log, Planner Arena DB)",
    ),
    "demo": (
        "rpnn.commands.demo",
        "RPNN-RRT* vs RRT* on unseen CEMP problems, and a car parking: report with figures",
    ),
    "serve": ("rpnn.commands.serve", "interactive planning page in the browser, with a JSON API"),
}


def summary(name: str) -> str:
    """The one-line help of command ``name`` (what ``rpnn --help`` lists)."""
    return COMMANDS[name][1]

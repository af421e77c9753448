"""The ``rpnn`` command line: one thin subcommand per module in :mod:`rpnn.commands`.

Each command module exposes ``add_parser(subparsers)`` and ``run(args) -> int``. User
errors (:class:`rpnn.errors.RpnnError`) become one line on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys

from rpnn.errors import RpnnError
from rpnn.version import __version__

# name -> module under rpnn.commands; explicit so the help lists them in this order.
COMMANDS: dict[str, str] = {
    "oracle": "rpnn.commands.oracle",
    "plan": "rpnn.commands.plan",
    "generate": "rpnn.commands.generate",
    "dataset": "rpnn.commands.dataset",
    "train": "rpnn.commands.train",
    "evaluate": "rpnn.commands.evaluate",
    "predict": "rpnn.commands.predict",
    "export": "rpnn.commands.export",
    "reproduce": "rpnn.commands.reproduce",
    "bench": "rpnn.commands.bench",
    "demo": "rpnn.commands.demo",
    "serve": "rpnn.commands.serve",
}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2, like every other user error
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="rpnn",
        description="Neural-network-guided optimal path planning (RPNN-RRT*): exact oracle, "
        "CEMP dataset, region prediction and planners. `rpnn COMMAND -h` for details.",
    )
    parser.add_argument("--version", action="version", version=f"rpnn {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress details")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for module_name in COMMANDS.values():
        importlib.import_module(module_name).add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # for reports' provenance
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
    )
    try:
        return int(args.func(args) or 0)
    except RpnnError as exc:
        print(f"rpnn {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(
            f"rpnn {args.command}: interrupted; rerun the same command to resume", file=sys.stderr
        )
        return 130


if __name__ == "__main__":
    sys.exit(main())

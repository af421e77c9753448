"""The ``rpnn`` command line: one thin subcommand per module in :mod:`rpnn.commands`.

Each command module exposes ``add_parser(subparsers)`` and ``run(args) -> int``; only the
module of the command that runs is imported (:data:`rpnn.commands.COMMANDS` lists them
all for the help). User errors (:class:`rpnn.errors.RpnnError`) become one line on stderr
and exit code 2.
"""

from __future__ import annotations

import argparse
import gc
import importlib
import logging
import sys
from collections.abc import Collection

from rpnn.commands import COMMANDS
from rpnn.errors import RpnnError


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2, like every other user error
        self.exit(2, f"{self.prog}: error: {message}\n")


class _Version(argparse.Action):
    # argparse's "version" action needs the string up front; reading the installed
    # version (importlib.metadata, ~50 ms) is left to the one call that prints it.
    def __call__(self, parser, namespace, values, option_string=None) -> None:
        from rpnn.version import __version__

        parser.exit(0, f"rpnn {__version__}\n")


def build_parser(full: Collection[str] | None = None) -> argparse.ArgumentParser:
    """The ``rpnn`` parser, with the full sub-parsers of the commands in ``full`` only.

    Every other command gets a stub that shows its one-line help from
    :data:`rpnn.commands.COMMANDS`, so ``rpnn --help`` and ``rpnn plan ...`` import no
    other command's module, nor what those import (torch, the web stack, ...).
    ``full=None`` (the default) builds every sub-parser, for tests and documentation.
    """
    parser = _Parser(
        prog="rpnn",
        description="Neural-network-guided optimal path planning (RPNN-RRT*): exact oracle, "
        "CEMP dataset, region prediction and planners. `rpnn COMMAND -h` for details.",
    )
    parser.add_argument("--version", action=_Version, nargs=0, help="print the version and exit")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress details")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name, (module_name, help_line) in COMMANDS.items():
        if full is None or name in full:
            importlib.import_module(module_name).add_parser(sub)
        else:
            sub.add_parser(name, help=help_line, add_help=False)
    return parser


def _named_command(argv: list[str]) -> list[str]:
    """The command ``argv`` names, as a list of at most one: its first word that is not an
    option (no top-level option takes a value)."""
    return [a for a in argv if not a.startswith("-")][:1]


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser(_named_command(argv)).parse_args(argv)
    args.argv = argv  # for reports' provenance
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


def console() -> None:
    """The ``rpnn`` console script: :func:`main`, then exit with its code."""
    code = main()
    # The interpreter's last garbage collections walk every object that numba and the
    # planners made (about 0.5 s after `rpnn plan`), only to free memory the exit frees
    # anyway. Frozen objects are skipped; atexit handlers and flushing still run. Not
    # after OMPL ran: its nanobind bindings report objects still alive at exit as leaks.
    if "ompl" not in sys.modules:
        gc.freeze()
    sys.exit(code)


if __name__ == "__main__":
    console()

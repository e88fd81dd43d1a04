"""The ``muscletrace`` command line: argument parsing and the one place where a user error becomes
a one-line message on stderr and exit code 2.

Each sub-command lives in ``muscletrace/commands/<name>.py`` and provides ``register(subparsers)``,
which adds its parser and sets ``func`` (a callable taking the parsed namespace and returning the
exit code).
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from collections.abc import Sequence

from . import __version__
from .errors import UserError

#: sub-command modules, in the order ``--help`` lists them
COMMANDS = ("validate", "inspect", "render", "sheet", "export", "figures")


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose usage errors are one line and exit 2."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="muscletrace",
                     description="Path-traced visualisation of skeletal muscles bulging with motion.")
    parser.add_argument("--version", action="version", version=f"muscletrace {__version__}")
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="more log output (-vv for debug)")
    parser.add_argument("-q", "--quiet", action="store_true", help="only warnings and errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMANDS:
        try:
            module = importlib.import_module(f"muscletrace.commands.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"muscletrace.commands.{name}":
                raise
            continue
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``muscletrace`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    level = logging.WARNING if args.quiet else (logging.DEBUG if args.verbose > 1 else logging.INFO)
    logging.basicConfig(level=level, format="%(message)s", stream=sys.stderr)
    try:
        return int(args.func(args) or 0)
    except UserError as err:
        print(str(err).splitlines()[0] if str(err) else "error", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("muscletrace: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`: stop quietly
        sys.stderr.close()
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

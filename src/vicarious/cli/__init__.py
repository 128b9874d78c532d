"""The ``vicarious`` command line: one module per group of commands, joined here."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from typing import NoReturn

from vicarious import __version__
from vicarious.cli import (
    demonstrations,
    experiments,
    foraging,
    imitation,
    planning,
    reproduce,
    segmentation,
)
from vicarious.errors import VicariousError
from vicarious.planning import PlanningError
from vicarious.reactive import ReactiveError
from vicarious.segmentation import SegmentationError

__all__ = ["COMMAND_GROUPS", "main"]

#: Modules that add commands; each has ``add_commands(subparsers)`` and sets ``handler``.
COMMAND_GROUPS = (
    experiments,
    demonstrations,
    foraging,
    segmentation,
    planning,
    imitation,
    reproduce,
)


class _OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (the project's rule for bad input)."""

    def error(self, message: str) -> NoReturn:
        """Print ``PROG: error: MESSAGE`` and exit with status 2."""
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="vicarious",
        description="Robots that learn by watching: the CH and GMMH reproductions.",
    )
    parser.add_argument("--version", action="version", version=f"vicarious {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for group in COMMAND_GROUPS:
        group.add_commands(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status.

    Bad input exits with status 2 and one line on stderr; a command may return another
    status (``vicarious plan`` returns 1 when there is no plan).
    """
    try:
        args = _parser().parse_args(argv)
    except SystemExit as exc:  # --help, --version, or a usage error already printed
        return exc.code if isinstance(exc.code, int) else 2
    try:
        status: int | None = args.handler(args)
    except (VicariousError, PlanningError, SegmentationError, ReactiveError) as exc:
        # The three stand-alone libraries have exception families of their own (they import
        # nothing of the project); at the command line all bad input looks the same.
        print(f"vicarious: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        # A path that cannot be read or written (an existing file where a folder must go,
        # no permission, a full disk): the file and the reason, not a traceback.
        where = f" {exc.filename!r}" if exc.filename is not None else ""
        print(f"vicarious: error: cannot use{where}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("vicarious: interrupted", file=sys.stderr)
        return 130
    return status or 0


if __name__ == "__main__":
    sys.exit(main())

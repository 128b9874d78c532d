"""The ``vicarious`` command line: one module per group of commands, joined here."""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence
from typing import NoReturn

from vicarious import __version__

__all__ = ["COMMANDS", "main"]

#: Every command: the module (under ``vicarious.cli``) whose ``add_commands(subparsers)``
#: defines it, and its one-line help. A command's module, and what it imports, loads
#: only when that command runs: ``vicarious --help`` and ``--version`` import nothing
#: of the library.
COMMANDS: dict[str, tuple[str, str]] = {
    "list": ("experiments", "list the registered experiments and what each reproduces"),
    "run": ("experiments", "run one experiment and write DIR/EXPERIMENT/results.json"),
    "demo": ("experiments", "robots in each arena, every demonstrator recorded"),
    "record": ("demonstrations", "record a demonstration to DIR (Parquet + meta/info.json)"),
    "show": ("demonstrations", "animate a recorded demonstration or imitator run as a GIF"),
    "forage": ("foraging", "GMMH: train experience files, recall with them"),
    "segment": ("segmentation", "cut a demonstration (DIR) or a CSV stream into steps"),
    "learn": ("planning", "learn STRIPS operators from demonstrations (CH §3.3)"),
    "plan": ("plan", "plan for a STRIPS PDDL task by goal regression"),
    "imitate": ("imitation", "run a CH imitator once and keep the run (draw it with `show`)"),
    "recipes": ("imitation", "list the imitators' recipes, or show one part by part"),
    "reproduce": ("reproduce", "run every experiment (resumable) and write DIR/report/index.html"),
    "report": ("reproduce", "write DIR/report/index.html and REPORT.md from a reproduce run"),
}
#: The bad-input exception families, by module: the project's, and the three
#: stand-alone libraries' own (they import nothing of the project). They are looked up
#: among the modules already loaded, so that catching them imports nothing: a module
#: that raised one is loaded.
_FAMILIES = (
    ("vicarious.errors", "VicariousError"),
    ("vicarious.planning.strips", "PlanningError"),
    ("vicarious.segmentation._checks", "SegmentationError"),
    ("vicarious.reactive.errors", "ReactiveError"),
)


class _OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line (the project's rule for bad input)."""

    def error(self, message: str) -> NoReturn:
        """Print ``PROG: error: MESSAGE`` and exit with status 2."""
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _command(argv: Sequence[str]) -> str | None:
    """The command named on the line: its first word that is not an option."""
    return next((word for word in argv if not word.startswith("-")), None)


def _parser(command: str | None) -> argparse.ArgumentParser:
    """The parser: ``command``'s module loaded, or, when no known command is named, every
    command as a name only (for the help and the error that list them).

    The other commands' stubs are left out when one is named: each is an argparse parser
    of its own, and twelve of them cost ``vicarious plan`` 10 ms of its start-up.
    """
    parser = _OneLineParser(
        prog="vicarious",
        description="Robots that learn by watching: the CH and GMMH reproductions.",
    )
    parser.add_argument("--version", action="version", version=f"vicarious {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    wanted = COMMANDS[command][0] if command in COMMANDS else None
    if wanted is None:
        for name, (_, text) in COMMANDS.items():
            sub.add_parser(name, help=text)
    else:
        importlib.import_module(f"vicarious.cli.{wanted}").add_commands(sub)
    return parser


def _bad_input(exc: BaseException) -> bool:
    """Whether ``exc`` is of one of the bad-input families (``_FAMILIES``)."""
    for module, name in _FAMILIES:
        family = getattr(sys.modules.get(module), name, None)
        if isinstance(family, type) and isinstance(exc, family):
            return True
    return False


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status.

    Bad input exits with status 2 and one line on stderr; a command may return another
    status (``vicarious plan`` returns 1 when there is no plan).
    """
    words = list(sys.argv[1:] if argv is None else argv)
    try:
        args = _parser(_command(words)).parse_args(words)
    except SystemExit as exc:  # --help, --version, or a usage error already printed
        return exc.code if isinstance(exc.code, int) else 2
    try:
        status: int | None = args.handler(args)
    except KeyboardInterrupt:
        print("vicarious: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader went away (``vicarious plan … | head``): not an error of ours. Point
        # stdout at /dev/null so that flushing it at exit does not raise again.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141  # 128 + SIGPIPE, what a shell reports for a command stopped by it
    except Exception as exc:
        if _bad_input(exc):
            # At the command line all bad input looks the same, whatever its family.
            print(f"vicarious: error: {exc}", file=sys.stderr)
            return 2
        if isinstance(exc, OSError):
            # A path that cannot be read or written (an existing file where a folder
            # must go, no permission, a full disk): the file and the reason.
            where = f" {exc.filename!r}" if exc.filename is not None else ""
            print(f"vicarious: error: cannot use{where}: {exc.strerror or exc}", file=sys.stderr)
            return 2
        raise
    return status or 0


if __name__ == "__main__":
    sys.exit(main())

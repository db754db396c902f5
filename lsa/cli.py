"""What every command line shares: bad input is one line naming the value or file, exit status 2."""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path

BAD_INPUT = 2  # argparse's own status for a bad argument


class _OneLine(argparse.ArgumentParser):
    """argparse, but a bad argument is one line (argparse prints its usage too), exit status 2."""

    def error(self, message: str):
        self.exit(BAD_INPUT, f"error: {' '.join(message.split())} (see {self.prog} --help)\n")


# How the running command was called (lsa.__main__ sets it): `lsa data`, or the old name `python -m lsa.cohorts`,
# so that usage lines and errors name what the user typed.
invoked_as: str | None = None


def parser(command: str, description: str) -> argparse.ArgumentParser:
    """The argument parser of subcommand ``command`` (``lsa COMMAND``)."""
    return _OneLine(prog=invoked_as or f"lsa {command}", description=description)


def write_table(table, out) -> int:
    """Write a command's result table as CSV (folders made as needed), say so, and return success."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out, index=False, float_format="%.6g")
    print(f"wrote {len(table)} rows to {out}")
    return 0


def _one_line(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"warning: {' '.join(str(message).split())}", file=sys.stderr)


def run(main: Callable[[Sequence[str] | None], int], argv: Sequence[str] | None = None) -> int:
    """Run a command's ``main``; the kit's errors, bad files and bad ``LSA_*`` settings become one line
    on stderr, and its warnings (a modified data copy, say) one line each."""
    from lsa.data import settings

    with warnings.catch_warnings():
        warnings.showwarning = _one_line
        try:
            settings.check_environment()  # before any work: a bad value stops the command, whichever reads it
            return main(argv)
        except (ValueError, OSError) as exc:  # the logs' LogError is a ValueError
            print(f"error: {' '.join(str(exc).split())}", file=sys.stderr)
            return BAD_INPUT

"""What every command line shares: bad input is one line naming the value or file, exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path

BAD_INPUT = 2  # argparse's own status for a bad argument


class _OneLine(argparse.ArgumentParser):
    """argparse, but a bad argument is one line (argparse prints its usage too), exit status 2."""

    def error(self, message: str):
        self.exit(BAD_INPUT, f"error: {' '.join(message.split())} (see {self.prog} --help)\n")


# How the running command was called: `lsa data` when ``lsa`` dispatched it (lsa.__main__ sets it), else
# the module's own `python -m lsa.cohorts`, so that usage lines and errors name what the user typed.
invoked_as: str | None = None


def parser(prog: str, description: str) -> argparse.ArgumentParser:
    return _OneLine(prog=invoked_as or f"python -m {prog}", description=description)


def write_table(table, out) -> int:
    """Write a command's result table as CSV (folders made as needed), say so, and return success."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out, index=False, float_format="%.6g")
    print(f"wrote {len(table)} rows to {out}")
    return 0


def read_notebook(path):
    """A notebook file as nbformat 4 (not yet validated), or LogError naming it: its JSON
    bounded in size and depth as the kit's logs are, then a shape nbformat can load at all."""
    import nbformat

    from lsa.data.logs import LogError, read_json

    value = read_json(path)
    try:
        if not isinstance(value, dict):
            raise TypeError(f"a JSON {type(value).__name__}, not an object")
        return nbformat.reads(json.dumps(value), as_version=4, capture_validation_error={})
    except (ValueError, KeyError, TypeError, AttributeError, IndexError, nbformat.ValidationError) as exc:
        why = (str(exc).strip().splitlines() or [""])[0]  # nbformat's messages run to many lines
        raise LogError(f"{path}: not a notebook nbformat can read ({type(exc).__name__}: {why})") from None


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

"""What every command line shares: bad input is one line naming the value or file, exit status 2."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from lsa.data.logs import LogError

BAD_INPUT = 2  # argparse's own status for a bad argument


def parser(prog: str, description: str) -> argparse.ArgumentParser:
    return argparse.ArgumentParser(prog=f"python -m {prog}", description=description)


def write_table(table, out) -> int:
    """Write a command's result table as CSV (folders made as needed), say so, and return success."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out, index=False, float_format="%.6g")
    print(f"wrote {len(table)} rows to {out}")
    return 0


def run(main: Callable[[Sequence[str] | None], int], argv: Sequence[str] | None = None) -> int:
    """Run a command's ``main``; the kit's errors and bad files become one line on stderr."""
    try:
        return main(argv)
    except (LogError, ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return BAD_INPUT

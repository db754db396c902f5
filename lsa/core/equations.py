"""Where each equation of the paper lives, read from the code's own docstrings.

Every function or method (not class) of the core whose docstring opens with "Eq. N:" defines
equation N. ``equation_table()`` lists them; the README's table is checked
against it (``tests/commands/test_equations.py``), so the two cannot drift.
"""

from __future__ import annotations

import inspect
import re

from lsa.core import assist, authority, legibility, measures, model

MODULES = (assist, authority, legibility, measures, model)
OPENING = re.compile(r"^Eq\. (\d+): (.*)")


def equation_table() -> list[tuple[int, str, str]]:
    """(equation number, its docstring's first line, ``module.qualified.name``), by equation."""
    rows = []
    for module in MODULES:
        for name, obj in vars(module).items():
            if getattr(obj, "__module__", None) != module.__name__ or name.startswith("_"):
                continue
            members = [] if inspect.isclass(obj) else [(name, obj)]
            if inspect.isclass(obj):
                members += [(f"{name}.{m}", f) for m, f in vars(obj).items() if inspect.isfunction(f) and not m.startswith("_")]
            for qualname, member in members:
                match = OPENING.match(inspect.getdoc(member) or "")
                if match:
                    where = f"{module.__name__.rpartition('.')[2]}.{qualname}"
                    rows.append((int(match.group(1)), match.group(2).split(". ")[0].rstrip("."), where))
    return sorted(rows)


def markdown() -> str:
    """The table as the README shows it."""
    lines = ["| Eq. | what the code says | where (`lsa/core/`) |", "|---|---|---|"]
    lines += [f"| {eq} | {what.replace('|', chr(92) + '|')} | `{where}` |" for eq, what, where in equation_table()]
    return "\n".join(lines)

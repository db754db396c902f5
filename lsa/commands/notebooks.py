"""lsa notebooks {refresh,check} [PATH...]: refresh or check the committed notebooks' stored outputs (`make notebooks`).

What a committed notebook may hold, and how it is refreshed, is ``lsa.study.notebooks``.
"""

from __future__ import annotations

from pathlib import Path

from lsa import cli
from lsa.study.notebooks import NOTEBOOKS, problems, refresh


def main(argv=None) -> int:
    parser = cli.parser("notebooks", "refresh or check the committed notebooks' stored outputs")
    parser.add_argument("command", choices=["refresh", "check"])
    parser.add_argument("paths", nargs="*", type=Path)
    args = parser.parse_args(argv)
    paths = args.paths or sorted(NOTEBOOKS.glob("*.ipynb"))
    for p in paths:
        if not p.is_file():
            raise FileNotFoundError(f"{p}: no such notebook")
    if args.command == "refresh":
        refresh(paths)
        return 0
    bad = {p: problems(p) for p in paths}
    for p, found in bad.items():
        for msg in found:
            print(f"{p}: {msg}")
    return 1 if any(bad.values()) else 0

"""lsa book [--notebooks DIR] [--out DIR]: the executed notebooks as a static site (`make book`).

The site is ``lsa.study.book``'s: one page per notebook, figures and formulas offline.
"""

from __future__ import annotations

from lsa import cli
from lsa.data import paths
from lsa.study.book import render


def main(argv=None) -> int:
    parser = cli.parser("book", __doc__.split(": ")[1].split(" (`")[0])
    parser.add_argument("--notebooks", default=str(paths.ROOT / "build" / "notebooks"),
                        help="executed notebooks (default: build/notebooks, from make reproduce)")
    parser.add_argument("--out", default=str(paths.ROOT / "build" / "book"), help="the site's folder")
    args = parser.parse_args(argv)
    written = render(args.notebooks, args.out)
    print(f"{len(written) - 1} notebook page(s) and the index: {written[0]}")
    return 0

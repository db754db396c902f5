"""lsa fetch --dest DIR: the pinned, checksummed download of the authors' CR5 logs."""

from __future__ import annotations

from lsa import cli
from lsa.data.fetch import DEFAULT_BASE_URL, fetch
from lsa.data.paperdata import manifest


def main(argv=None) -> int:
    parser = cli.parser("fetch", __doc__.split(": ")[1])
    parser.add_argument("--dest", default="data/external/cr5-study")
    parser.add_argument("--base-url", default=DEFAULT_BASE_URL, help="where the files are (default: pinned commit)")
    args = parser.parse_args(argv)
    written = fetch(args.dest, args.base_url)
    print(f"{len(manifest())} files verified in {args.dest} ({len(written)} downloaded)")
    return 0

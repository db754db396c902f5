"""lsa collect ZIP_OR_DIR... --study plane --out DIR: merge a class's sessions into one dataset.

Each source is a session exported as a zip ("Export my session") or a folder of logs
(a student's ``data/raw``, or every student's space on the class server). Every
participant is validated first; duplicates, mismatches and names are refused with one
line, and nothing is written then. See ``lsa.data.collect``.
"""

from __future__ import annotations

from lsa import cli
from lsa.data.collect import STUDIES, collect


def main(argv=None) -> int:
    parser = cli.parser("collect", __doc__.split(": ")[1].split("\n")[0])
    parser.add_argument("sources", nargs="+", metavar="ZIP_OR_DIR", help="exported .zip files and folders of logs")
    parser.add_argument("--study", required=True, choices=STUDIES)
    parser.add_argument("--out", required=True, help="the dataset folder (new, or collected before: adds to it)")
    parser.add_argument("--name", help="the dataset's name in tables and figures (default: the folder's name)")
    parser.add_argument("--include", action="append", default=[], metavar="PATH",
                        help="a source (zip or participant folder) to take as it is, e.g. an unfinished "
                             "session (repeatable); refused by default")
    args = parser.parse_args(argv)
    result = collect(args.sources, args.study, args.out, args.name, include=args.include)
    for note in result.skipped:
        print(f"note: {note}")
    if result.already:
        print(f"already in the dataset (identical, not counted again): {', '.join(result.already)}")
    kind = "SYNTHETIC (simulated participants)" if result.synthetic else "real sessions"
    print(f"added {len(result.added)} participant(s) ({', '.join(result.added) or 'none'}); dataset "
          f"{result.name!r} in {result.out}: {result.participants} {result.study} participant(s), "
          f"{result.trials} trials, {kind}")
    # the results go beside the dataset: a file inside it is not part of the log layout
    print(f"next: lsa analysis {result.study} --data {result.out} --out {result.out}-tests.csv")
    return 0

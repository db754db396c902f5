"""python -m lsa.analysis {plane,cr5} --data DIR --out FILE.csv: every reported test of a study."""

from __future__ import annotations

import sys

from lsa import cli
from lsa.data.logs import LogError
from lsa.stats.analysis import cr5_report, load_study_trials, plane_report


def main(argv=None) -> int:
    parser = cli.parser("lsa.analysis", __doc__.split(": ")[1])
    parser.add_argument("study", choices=["plane", "cr5"])
    parser.add_argument("--data", required=True, help="folder of logged trials")
    parser.add_argument("--out", required=True, help="CSV file for the results table")
    parser.add_argument("--include", action="append", default=[], metavar="PATH",
                        help="a stray file or folder to accept (repeatable); refused by default")
    parser.add_argument("--allow-modified", action="store_true",
                        help="analyse a copy of the published CR5 logs that differs from the pinned release")
    args = parser.parse_args(argv)
    trials = load_study_trials(args.study, args.data, include=args.include, allow_modified=args.allow_modified)
    if trials.empty:
        parser.error(f"no {args.study} trials in {args.data}")
    if trials.participant.nunique() < 2:
        raise LogError(f"{args.data}: the {args.study} tests compare conditions across participants and need "
                       f"at least 2; found {trials.participant.nunique()}")
    table = (cr5_report if args.study == "cr5" else plane_report)(trials)
    if trials["synthetic"].any():
        table.insert(0, "data", "synthetic")
    return cli.write_table(table, args.out)


if __name__ == "__main__":
    sys.exit(cli.run(main))

"""python -m lsa.analysis {plane,cr5} --data DIR --out FILE.csv: every reported test of a study."""

from __future__ import annotations

import sys

from lsa import cli
from lsa.stats.analysis import cr5_report, load_study_trials, plane_report


def main(argv=None) -> int:
    parser = cli.parser("lsa.analysis", __doc__.split(": ")[1])
    parser.add_argument("study", choices=["plane", "cr5"])
    parser.add_argument("--data", required=True, help="folder of logged trials")
    parser.add_argument("--out", required=True, help="CSV file for the results table")
    args = parser.parse_args(argv)
    trials = load_study_trials(args.study, args.data)
    if trials.empty:
        parser.error(f"no {args.study} trials in {args.data}")
    table = (cr5_report if args.study == "cr5" else plane_report)(trials)
    if trials["synthetic"].any():
        table.insert(0, "data", "synthetic")
    return cli.write_table(table, args.out)


if __name__ == "__main__":
    sys.exit(cli.run(main))

"""lsa analysis {plane,cr5} --data DIR --out FILE.csv: every reported test of a study.

``--paper FILE.csv`` also writes the results beside the paper's numbers, ``--figures DIR``
the study's results figure. Tables and figures say what the data are: "synthetic" for
simulated participants, else a collected dataset's name (``lsa.collect``).
"""

from __future__ import annotations

from lsa import cli
from lsa.data.logs import LogError
from lsa.stats import figures, reported
from lsa.stats.analysis import cr5_report, dataset_label, load_study_trials, plane_report


def main(argv=None) -> int:
    parser = cli.parser("analysis", __doc__.split(": ")[1].split("\n")[0])
    parser.add_argument("study", choices=["plane", "cr5"])
    parser.add_argument("--data", required=True, help="folder of logged trials")
    parser.add_argument("--out", required=True, help="CSV file for the results table")
    parser.add_argument("--include", action="append", default=[], metavar="PATH",
                        help="a stray file or folder to accept (repeatable); refused by default")
    parser.add_argument("--allow-modified", action="store_true",
                        help="analyse a copy of the published CR5 logs that differs from the pinned release")
    parser.add_argument("--paper", help="CSV file for the results beside the paper's numbers")
    parser.add_argument("--figures", help="folder for the results figure (PNG and PDF)")
    args = parser.parse_args(argv)
    trials = load_study_trials(args.study, args.data, include=args.include, allow_modified=args.allow_modified)
    if trials.empty:
        parser.error(f"no {args.study} trials in {args.data}")
    if trials.participant.nunique() < 2:
        raise LogError(f"{args.data}: the {args.study} tests compare conditions across participants and need "
                       f"at least 2; found {trials.participant.nunique()}")
    table = (cr5_report if args.study == "cr5" else plane_report)(trials)
    synthetic, name = dataset_label(trials, args.data)
    label = "synthetic" if synthetic else name
    if label:
        table.insert(0, "data", label)
    if args.paper:
        beside = reported.beside_paper(args.study, table)
        if label:
            beside.insert(0, "data", label)
        cli.write_table(beside, args.paper)
    if args.figures:
        figures.style()
        draw = figures.cr5_results if args.study == "cr5" else figures.plane_results
        fig = draw(trials, table, synthetic=synthetic, dataset=name)
        for path in figures.save(fig, f"{args.study}_results", args.figures, synthetic=synthetic, dataset=name):
            print(f"wrote {path}")
    return cli.write_table(table, args.out)

"""lsa fit cr5 --data DIR --out FILE.csv: maximum-likelihood β_r of Eq. 4 per participant and pooled."""

from __future__ import annotations

import pandas as pd

from lsa import cli
from lsa.data import paperdata
from lsa.stats import fit, replay


def main(argv=None) -> int:
    parser = cli.parser("fit", __doc__.split(": ")[1])
    parser.add_argument("study", choices=["cr5"])
    parser.add_argument("--data", required=True, help="folder of the authors' published CR5 logs (P*.json)")
    parser.add_argument("--out", required=True, help="CSV file for the fitted parameters")
    parser.add_argument("--presets", default="authors_cr5,paper_cr5",
                        help="comma-separated presets whose form of Eq. 4 is fitted (default: authors_cr5,paper_cr5)")
    args = parser.parse_args(argv)
    names = [m.strip() for m in args.presets.split(",") if m.strip()]
    if not names:
        parser.error("--presets: name at least one preset")
    presets = [replay.at_geometry(replay.preset_named(n)) for n in names]  # the geometry the logs were recorded in
    trials, frames_mm = paperdata.read_cr5_study(args.data, length_unit="mm")  # once; each form gets its unit
    tables = [fit.fit_table(paperdata.frames_in_unit(frames_mm, p.length_unit), trials, p.goals_array(),
                            [fit.form_of(p)]) for p in presets]
    table = pd.concat(tables, ignore_index=True)
    return cli.write_table(table, args.out)

"""python -m lsa.fit cr5 --data DIR --out FILE.csv: maximum-likelihood β_r of Eq. 4 per participant and pooled."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from lsa import cli
from lsa.stats import fit, paperdata


def main(argv=None) -> int:
    parser = cli.parser("lsa.fit", __doc__.split(": ")[1])
    parser.add_argument("study", choices=["cr5"])
    parser.add_argument("--data", required=True, help="folder of the authors' published CR5 logs (P*.json)")
    parser.add_argument("--out", required=True, help="CSV file for the fitted parameters")
    parser.add_argument("--models", default="authors,paper", help="comma-separated forms of Eq. 4: authors, paper")
    args = parser.parse_args(argv)
    forms = {"authors": fit.authors_form, "paper": fit.paper_form}
    names = [m.strip() for m in args.models.split(",") if m.strip()]
    unknown = [m for m in names if m not in forms]
    if unknown or not names:
        parser.error(f"--models: unknown form(s) {unknown or names}; choose from {', '.join(forms)}")
    trials, frames = paperdata.read_cr5_study(args.data)
    table = fit.fit_table(frames, trials, np.asarray(paperdata.AUTHORS_GOALS), [forms[m]() for m in names])
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(args.out, index=False, float_format="%.6g")
    print(f"wrote {len(table)} rows to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(cli.run(main))

"""lsa reproduce [--jobs N]: rerun every notebook, write figures and tables (`make reproduce`).

First the synthetic cohorts (if missing), then, where the published CR5 logs are, the full
validation (``lsa validate``), whose tables notebook 08 reads; then the notebooks and the summary
(``lsa.study.reproduce``).
"""

from __future__ import annotations

import argparse
import os

from lsa import cli
from lsa.commands import validate
from lsa.data import paperdata
from lsa.study import reproduce, validation


def _jobs(text: str) -> int:
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"--jobs must be a whole number of at least 1, got {text!r}")
    return int(text)


def main(argv=None) -> int:
    parser = cli.parser("reproduce", "rerun every notebook, write figures and tables (`make reproduce`)")
    parser.add_argument("--jobs", type=_jobs, default=min(2, os.cpu_count() or 1),
                        help="notebooks run at once (default 2, or 1 on one core)")
    args = parser.parse_args(argv)
    reproduce.simulate_cohorts()
    if paperdata.default_data_dir() is not None:  # notebook 08 reads the full validation's tables: made first
        validate.main(validation.command_args())
    return reproduce.run(args.jobs)

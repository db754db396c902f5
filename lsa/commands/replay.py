"""lsa replay cr5 --data DIR --preset NAME --out FILE.csv: logged frames through a preset."""

from __future__ import annotations

from pathlib import Path

from lsa import cli
from lsa.data import paperdata
from lsa.stats import replay


def main(argv=None) -> int:
    parser = cli.parser("replay", __doc__.split(": ")[1])
    parser.add_argument("study", choices=["cr5"], help="the log format (the authors' CR5 JSON)")
    parser.add_argument("--data", required=True, type=Path, help="folder of P*.json (and Scores_P*.xlsx) files")
    parser.add_argument("--preset", default="authors_cr5", help="paper_cr5, authors_cr5, ...")
    parser.add_argument("--out", required=True, type=Path, help="CSV file: one row per trial")
    parser.add_argument("--allow-modified", action="store_true",
                        help="replay a changed or partial copy of the published logs (one warning line)")
    args = parser.parse_args(argv)
    preset = replay.preset_named(args.preset)
    trials, frames = paperdata.read_cr5_study(args.data, length_unit=preset.length_unit,
                                              allow_modified=args.allow_modified)
    table = replay.replay(trials, frames, preset)
    print(replay.summary(table, preset.name))
    return cli.write_table(table, args.out)

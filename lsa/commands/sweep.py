"""lsa sweep --grid NAME=V1,V2 ... --out FILE.csv: synthetic 2D cohorts over a parameter grid.

One synthetic study per grid point and seed (``lsa.sim.sweep.sweep``), on every local core or,
with ``--address``, on a Dask cluster; one row per cohort and λ. Every row is SYNTHETIC.
"""

from __future__ import annotations

from lsa import cli


def _value(text: str):
    """A grid value as the preset holds it: a number where it reads as one, else the word."""
    try:
        return float(text)
    except ValueError:
        return text


def grid_entry(text: str) -> tuple[str, list]:
    name, sep, values = text.partition("=")
    if not sep or not name.strip() or not values.strip():
        raise ValueError(f"--grid {text!r}: write NAME=V1,V2,... (for example lam=0,5,10)")
    return name.strip(), [_value(v.strip()) for v in values.split(",") if v.strip()]


def main(argv=None) -> int:
    parser = cli.parser("sweep", __doc__.split(": ")[1].split("\n")[0])
    parser.add_argument("--grid", action="append", required=True, metavar="NAME=V1,V2",
                        help="a preset or ParticipantParams field, or lam, and its values (repeatable: crossed)")
    parser.add_argument("--seeds", default="2026", help="comma-separated base seeds (default 2026)")
    parser.add_argument("--participants", type=int, default=20)
    parser.add_argument("--per-condition", type=int, default=5, help="Phase-1 trials per λ condition")
    parser.add_argument("--address", help="a Dask scheduler (tcp://host:8786); default: local processes")
    parser.add_argument("--workers", type=int, help="local worker processes (default: every core)")
    parser.add_argument("--out", required=True, help="CSV file for the table")
    args = parser.parse_args(argv)
    grid = dict(grid_entry(g) for g in args.grid)
    try:
        seeds = [int(s) for s in args.seeds.split(",") if s.strip()]
    except ValueError:
        parser.error(f"--seeds {args.seeds!r}: comma-separated integers")
    if args.address:
        try:
            import distributed  # noqa: F401
        except ImportError:
            raise ValueError("--address needs Dask, the kit's `dask` extra: `make setup` installs it") from None
    from lsa.sim.sweep import sweep

    table = sweep(grid, seeds, participants=args.participants, per_condition=args.per_condition,
                  address=args.address, workers=args.workers, progress=False)
    return cli.write_table(table, args.out)

"""lsa validate --out FILE.csv: every number of §IV-B and §V-B predicted by SYNTHETIC cohorts, with intervals.

The 2D study's unseen parameters are calibrated by ABC-SMC on a declared subset of §IV-B (``lsa.sim.calibrate``);
every other number is held out. ``--model`` picks who the simulated participants are: ``population`` (default:
each draws its own parameters from the population fitted on the real CR5 participants, ``lsa.sim.population``) or
``fitted`` (one fitted participant for everyone, ``lsa.sim.fitted.FITTED_CR5``). ``--trials-out`` checks that
model on real CR5 participants held out of each fold. ``--quick`` runs a tiny budget (a smoke test: its calibration does not converge).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from lsa import cli
from lsa.data import paths


def _data_folder(given: Path | None) -> Path:
    from lsa.data import paperdata

    folder = given or paperdata.default_data_dir()
    if folder is None:
        raise ValueError("no CR5 logs: give --data DIR or set LSA_CR5_DATA (make fetch-paper-data fetches them)")
    if not folder.is_dir():
        raise ValueError(f"{folder}: not a folder (--data needs the published CR5 logs)")
    if not any(folder.glob("Scores_*.xlsx")):
        raise ValueError(f"{folder}: no Scores_P*.xlsx files (the rated trials the ratings model is fitted on)")
    return folder


def _client(address: str | None):
    if address is None:
        return None
    try:
        from distributed import Client
    except ImportError:
        raise ValueError("--address needs Dask, the kit's `dask` extra: `make setup` installs it") from None
    try:
        return Client(address, timeout="10s")
    except Exception as exc:  # an address distributed cannot parse, or no scheduler answering there
        raise ValueError(f"--address {address}: no Dask scheduler reached ({type(exc).__name__})") from None


def main(argv=None) -> int:
    parser = cli.parser("validate", __doc__.split(": ")[1].split("\n")[0])
    parser.add_argument("--out", required=True, type=Path, help="CSV file: one row per paper number")
    parser.add_argument("--trials-out", type=Path, help="CSV file: held-out real CR5 participants, KS per measure")
    parser.add_argument("--data", type=Path, help="the published CR5 logs (default: $LSA_CR5_DATA, data/external)")
    parser.add_argument("--address", help="a Dask scheduler (host:port) to run the calibration's cohorts on")
    parser.add_argument("--seed", type=int, default=2026, help="base seed: the same seed gives the same tables")
    parser.add_argument("--model", choices=("population", "fitted"), default="population",
                        help="the participant model: a population (default) or one fitted participant")
    parser.add_argument("--quick", action="store_true", help="a tiny budget: a smoke test, not a validation")
    parser.add_argument("--history", type=Path, help="keep pyabc's History (sqlite) here instead of a temp folder")
    args = parser.parse_args(argv)
    if args.seed < 0:
        raise ValueError(f"--seed must be >= 0, got {args.seed}")
    data = _data_folder(args.data)
    if args.history is not None and paths.ROOT / "data" / "raw" in args.history.resolve().parents:
        raise ValueError(f"--history {args.history}: never under data/raw (the logged trials live there)")
    client = _client(args.address)
    from lsa.sim import calibrate

    start = time.monotonic()
    try:
        result = calibrate.validate(data, model=calibrate.MODELS[args.model](), budget=calibrate.QUICK if args.quick else calibrate.FULL, seed=args.seed,
                                    client=client, trials_out=args.trials_out is not None, db=args.history)
    finally:
        if client is not None:
            client.close()
    print("\n".join(result.summary()))
    cli.write_table(result.table, args.out)
    if result.trials is not None:
        cli.write_table(result.trials, args.trials_out)
    print(f"took {time.monotonic() - start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(cli.run(main))

"""Where the kit reads and writes, with environment overrides for tests and CI.

* ``LSA_OUT``: root for outputs (``figures/``, ``data/processed/``); default the
  repository, so `make reproduce` refreshes the tracked figures. Tests point it
  at a temporary folder.
* ``LSA_FAST=1``: notebooks run short versions of long simulations (nbval in
  `make test`); the cells are the same, only their sizes shrink.
"""

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def out_root() -> Path:
    return Path(os.environ.get("LSA_OUT", ROOT))


def figures_dir() -> Path:
    return out_root() / "figures"


def tables_dir() -> Path:
    return out_root() / "data" / "processed"


def fast() -> bool:
    """True when LSA_FAST=1: notebooks shrink their simulations."""
    return os.environ.get("LSA_FAST", "") == "1"

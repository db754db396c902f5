"""Where the kit reads and writes, with environment overrides for tests and CI.

``LSA_OUT`` (``lsa.data.settings``) moves the outputs; by default they go into the repository,
so `make reproduce` refreshes the tracked figures. ``LSA_FAST=1`` makes notebooks run short
versions of long simulations (nbval in `make test`): the cells are the same, only their sizes shrink.
"""

from pathlib import Path

from lsa.data import settings

ROOT = Path(__file__).resolve().parents[2]


def out_root() -> Path:
    return settings.get("LSA_OUT") or ROOT


def figures_dir() -> Path:
    return out_root() / "figures"


def tables_dir() -> Path:
    return out_root() / "data" / "processed"


def fast() -> bool:
    """True when LSA_FAST=1: notebooks shrink their simulations."""
    return settings.get("LSA_FAST")

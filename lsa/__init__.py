"""lsa: Legible Shared Autonomy, a reproducible analysis and teaching kit.

Where each equation of the paper lives, with every copy of it (compiled stages, exercise
solutions, the fit): ``lsa.core.equations.equation_table()`` (read from the docstrings; the
README prints the same table). The command line is ``lsa`` (``lsa --help``).

The core (``lsa.core``) is pure numpy, the specification; ``lsa.data``,
``lsa.stats``, ``lsa.sim`` and ``lsa.study`` sit around it in that order, each
importing only the layers below it. ``import lsa`` loads the core alone (numpy):
``check_participant_id`` (the log schema module) and ``CR5_URDF`` (pybullet) load on first use.
"""

# First: sets numba's cache folder (outside the source tree) before anything below imports numba.
from lsa.sim import cache as _cache  # noqa: F401

# isort: split
from lsa.core.assist import SharedAutonomy, StepRecord
from lsa.core.authority import Authority
from lsa.core.legibility import Evaluation, LegiblePolicy, cone_directions, legibility, task_value
from lsa.core.model import UserModel, action_grid, unit_directions, update_belief
from lsa.core.presets import AUTHORS_2D, AUTHORS_CR5, PAPER_2D, PAPER_CR5, StudyPreset
from lsa.data import __version__ as __version__

# Names whose modules pull in heavy packages, loaded on first access (PEP 562).
_LAZY = {"check_participant_id": "lsa.data.schema", "CR5_URDF": "lsa.sim.worlds.cr5"}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value  # once loaded, an ordinary attribute
        return value
    raise AttributeError(f"module 'lsa' has no attribute {name!r}")


__all__ = [
    "AUTHORS_2D", "AUTHORS_CR5", "CR5_URDF", "PAPER_2D", "PAPER_CR5", "Authority", "Evaluation", "LegiblePolicy", "SharedAutonomy",
    "StepRecord", "StudyPreset", "UserModel", "action_grid", "check_participant_id", "cone_directions", "legibility",
    "task_value", "unit_directions", "update_belief",
]

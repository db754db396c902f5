"""lsa: Legible Shared Autonomy, a reproducible analysis and teaching kit.

Where each equation of the paper lives: ``lsa.core.equations.equation_table()``
(read from the docstrings; the README prints the same table).

The core (``lsa.core``) is pure numpy, the specification; ``lsa.data``,
``lsa.stats``, ``lsa.sim`` and ``lsa.study`` sit around it in that order, each
importing only the layers below it. ``lsa.sim.batch`` compiles Eq. 1 for many
2D trials at once and is tested against the core.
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
from lsa.data.logs import check_participant_id
from lsa.sim.worlds.cr5 import CR5_URDF

__all__ = [
    "AUTHORS_2D", "AUTHORS_CR5", "CR5_URDF", "PAPER_2D", "PAPER_CR5", "Authority", "Evaluation", "LegiblePolicy", "SharedAutonomy",
    "StepRecord", "StudyPreset", "UserModel", "action_grid", "check_participant_id", "cone_directions", "legibility",
    "task_value", "unit_directions", "update_belief",
]

"""lsa: Legible Shared Autonomy, a reproducible analysis and teaching kit.

Where each equation of the paper lives:

=========  ==========================================  ==================
Eq.        what                                        where
=========  ==========================================  ==================
1          one shared-autonomy step                    ``SharedAutonomy.step``
2          Bayesian belief update                      ``update_belief``
4          Boltzmann user model                        ``UserModel.log_prob``
5          progress-minus-effort reward                ``UserModel.reward``
7          action-level legibility                     ``legibility``
8          legible robot action                        ``LegiblePolicy.act``
9          task value                                  ``task_value``
10         authority blend                             ``Authority.blend``
11-13      adaptive authority β(b, d)                  ``Authority.beta``
14         control effort                              ``lsa.stats.analysis.control_effort``
=========  ==========================================  ==================

The core (``model``, ``legibility``, ``authority``, ``assist``, ``presets``) is
pure numpy; worlds, widgets, logs, statistics and figures live around it.
``lsa.sim.batch`` compiles Eq. 1 for many 2D trials at once (what-if studies and
sweeps) and is tested against the functions above, which stay the specification.
"""

from lsa.core.assist import SharedAutonomy, StepRecord
from lsa.core.authority import Authority
from lsa.core.legibility import Evaluation, LegiblePolicy, cone_directions, legibility, task_value
from lsa.core.model import UserModel, action_grid, unit_directions, update_belief
from lsa.core.presets import AUTHORS_2D, AUTHORS_CR5, PAPER_2D, PAPER_CR5, StudyPreset
from lsa.data import __version__ as __version__
from lsa.sim.worlds.cr5 import CR5_URDF

__all__ = [
    "AUTHORS_2D", "AUTHORS_CR5", "CR5_URDF", "PAPER_2D", "PAPER_CR5", "Authority", "Evaluation", "LegiblePolicy", "SharedAutonomy",
    "StepRecord", "StudyPreset", "UserModel", "action_grid", "cone_directions", "legibility",
    "task_value", "unit_directions", "update_belief",
]

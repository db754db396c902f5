"""``SharedAutonomy``'s interface over N trials at once: a thin wrapper of the compiled engine's step.

``BatchSharedAutonomy`` keeps the beliefs of N independent trials and steps them all with
``lsa.sim.engine.Engine.step`` (the paper's method; 2D or 3D), returning what ``StepRecord`` holds per trial.
``tests/sim/test_batch.py`` holds it to the specification, each step to 1e-12 on random inputs. The normaliser's
tables (``LogZTable``, ``LogZTable3D``) are ``lsa.stats.logz``'s, named here too for notebook 07.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lsa.core import checks
from lsa.core.presets import StudyPreset
from lsa.sim.engine import Engine
from lsa.stats.logz import TABLE_TOLERANCE, TABLE_TOLERANCE_3D, LogZTable, LogZTable3D

__all__ = ["TABLE_TOLERANCE", "TABLE_TOLERANCE_3D", "BatchSharedAutonomy", "BatchStep", "LogZTable", "LogZTable3D"]


@dataclass(frozen=True)
class BatchStep:
    """One step of N trials: row i is what ``StepRecord`` holds for trial i."""

    action: np.ndarray  # (N, D) fused a^t (Eq. 10)
    a_r: np.ndarray  # (N, D) robot action (Eq. 8)
    beta: np.ndarray  # (N,) user authority (Eq. 11)
    belief: np.ndarray  # (N, G) b^t the robot acted on
    theta_star: np.ndarray  # (N,) argmax b^t
    legibility: np.ndarray  # (N,) L(a_R | s, θ*) (Eq. 7), nats
    distance: np.ndarray  # (N,) ‖θ* − s‖
    updated: np.ndarray  # (N,) whether a_H updated the belief


class BatchSharedAutonomy:
    """``SharedAutonomy`` over N independent trials at once, on the compiled engine.

    Parameters
    ----------
    preset : StudyPreset
        A preset the engine follows (``lsa.sim.engine.check_preset``): its scalars, goals and action sets.
    lams : array (N,)
        Legibility weight λ of each trial (conditions may be mixed in one batch).
    normaliser : {"table", "exact", "auto"}
        How log Z of Eq. 4 is computed (``lsa.stats.logz``; "auto": the table in 2D, the exact sum in 3D).

    Examples
    --------
    >>> import numpy as np, lsa
    >>> from lsa.sim.batch import BatchSharedAutonomy
    >>> sa = BatchSharedAutonomy(lsa.PAPER_2D, lams=[0.0, 5.0, 10.0])
    >>> out = sa.step(np.tile([100.0, 300.0], (3, 1)), np.tile([50.0, 0.0], (3, 1)))
    >>> out.action.shape, sa.belief.shape
    ((3, 2), (3, 2))
    """

    def __init__(self, preset: StudyPreset, lams, *, normaliser: str = "table"):
        self.engine = Engine(preset, normaliser)
        self.preset = preset
        self.lams = checks.finite_array("lams", np.atleast_1d(np.asarray(lams, dtype=float)), ndim=1)
        if np.any(self.lams < 0):
            raise ValueError(f"lams must be >= 0, got {self.lams[self.lams < 0]!r}")
        self.goals, self.model = self.engine.goals, self.engine.model
        self.methods = ["paper"] * self.n
        self.reset()

    @property
    def n(self) -> int:
        return self.lams.shape[0]

    def reset(self, belief=None) -> None:
        """Uniform beliefs, or ``belief`` (G,) or (N, G) for every trial."""
        g = self.goals.shape[0]
        if belief is None:
            self.belief = np.full((self.n, g), 1.0 / g)
            return
        b = np.broadcast_to(np.asarray(belief, dtype=float), (self.n, g)).copy()
        for row in b:
            checks.distribution("belief", row, g)
        self.belief = b

    def step(self, states, a_h) -> BatchStep:
        """Act on b^t, fuse with a_H^t, update to b^{t+1}, for every trial; shapes (N, D)."""
        dim = self.preset.dim
        states = checks.finite_array("states", states, dim=dim, ndim=2)
        a_h = checks.finite_array("a_h", a_h, dim=dim, ndim=2)
        if states.shape[0] != self.n or a_h.shape[0] != self.n:
            raise ValueError(f"states and a_h need {self.n} rows, got {states.shape[0]} and {a_h.shape[0]}")
        before = self.belief.copy()
        out = self.engine.step(self.methods, states, a_h, self.belief, self.lams)
        return BatchStep(belief=before, **out)

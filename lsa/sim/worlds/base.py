"""What every world shares: speed clipping, goal detection and the trial clock."""

from __future__ import annotations

import numpy as np

from lsa.core.model import norm
from lsa.core.presets import StudyPreset


def clip_speed(a: np.ndarray, vmax: float) -> np.ndarray:
    """Scale ``a`` down to speed ``vmax`` if it is faster (direction kept)."""
    speed = norm(a)
    return a * (vmax / speed) if speed > vmax else a


class World:
    """Base of the worlds: holds the preset, the clock and the goal test.

    ``inside_goals`` lists the goal regions the state is in. The worlds do not
    end trials: in the paper's 2D layout the two 20 px regions overlap (the
    goals are 36 px apart), so a straight approach to Goal 1 passes through
    Goal 0's region; a trial ends when its own goal is reached (``lsa.sim.trial``).

    Subclasses implement ``_reset(rng) -> state`` and ``_advance(velocity) -> state``
    (one control period at a velocity already clipped to ``vmax``).
    """

    def __init__(self, preset: StudyPreset):
        self.preset = preset
        self.goals = preset.goals_array()
        self.rng = np.random.default_rng()
        self.state = preset.start_array()
        self.time = 0.0

    def reset(self, seed: int | None = None) -> np.ndarray:
        """Start a trial at the preset's start; ``seed`` fixes the world's randomness."""
        self.rng = np.random.default_rng(seed)
        self.time = 0.0
        self.state = np.array(self._reset(self.rng), dtype=float)
        return self.state.copy()

    def step(self, action) -> np.ndarray:
        """Apply velocity ``action`` for one control period; returns the new state."""
        a = np.asarray(action, dtype=float)
        if a.shape != (self.preset.dim,) or not np.all(np.isfinite(a)):
            raise ValueError(f"action must be a finite ({self.preset.dim},) velocity, got {action!r}")
        self.state = np.array(self._advance(clip_speed(a, self.preset.vmax)), dtype=float)
        self.time += self.preset.dt
        return self.state.copy()

    @property
    def inside_goals(self) -> list[int]:
        """Indices of the goals whose region (``goal_radius``) holds the state."""
        key = self.state.tobytes()
        if getattr(self, "_inside_of", None) != key:  # a trial asks several times per state
            self._inside_of = key
            self._inside = np.flatnonzero(norm(self.goals - self.state) < self.preset.goal_radius).tolist()
        return list(self._inside)

    @property
    def timed_out(self) -> bool:
        return self.time >= self.preset.timeout - 1e-9

    def _reset(self, rng) -> np.ndarray:
        raise NotImplementedError

    def _advance(self, velocity: np.ndarray) -> np.ndarray:
        raise NotImplementedError

"""Free-space kinematics: the reference world, with no simulator."""

from __future__ import annotations

import numpy as np

from lsa.sim.worlds.base import World


class KinematicWorld(World):
    """s ← clip_box(s + Δt·a): exact integration of a velocity command, any dimension.

    The state is clipped to the workspace box shrunk by the agent's radius,
    which stands in for the walls of the physics worlds; in free space it
    agrees with them.
    """

    def __init__(self, preset):
        super().__init__(preset)
        self.lo = np.asarray(preset.workspace_lo, dtype=float) + preset.agent_radius
        self.hi = np.asarray(preset.workspace_hi, dtype=float) - preset.agent_radius

    def _reset(self, rng):
        return self.preset.start_array()

    def _advance(self, velocity):
        return np.clip(self.state + self.preset.dt * velocity, self.lo, self.hi)

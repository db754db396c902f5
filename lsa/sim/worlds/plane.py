"""The paper's 2D study world on pymunk (§IV-A).

An 800×600 px workspace closed by walls. The agent is a circle (``agent_radius``,
10 px) on a dynamic body, driven by velocity, not teleported: a kinematic
control body moves at the commanded velocity and pulls the agent through a
pivot joint that matches velocities only (no positional bias) with a finite
force, pymunk's usual top-down control. In free space the agent follows the
command exactly; at a wall the contact wins and the agent stops at its rim. Coordinates
are screen pixels with y pointing down, as in the paper's layout: Goal 0
[650, 290] is the upper goal on screen.
"""

from __future__ import annotations

import numpy as np
import pymunk

from lsa.core.presets import StudyPreset
from lsa.sim.worlds.base import World

WALL_THICKNESS = 5.0  # px; segments sit just outside the workspace so the full 800×600 is usable
DRIVE_FORCE = 1e4  # mass·px/s²: reaches 50 px/s within one substep (needs 6000), yet loses to contacts


class PlaneWorld(World):
    """The pymunk world with ``reset(seed=...)`` / ``step(action)`` like every world.

    Each control period (``preset.dt``) runs ``substeps`` fixed physics steps.
    """

    def __init__(self, preset: StudyPreset, substeps: int = 4):
        if preset.dim != 2:
            raise ValueError(f"PlaneWorld needs a 2D preset, got {preset.dim}-D {preset.name!r}")
        if substeps < 1:
            raise ValueError(f"substeps must be >= 1, got {substeps!r}")
        super().__init__(preset)
        self.substeps = substeps
        self.space = self.body = self.control = None

    def _reset(self, rng):
        space = pymunk.Space()
        space.gravity = (0.0, 0.0)
        (x0, y0), (x1, y1) = self.preset.workspace_lo, self.preset.workspace_hi
        r = WALL_THICKNESS
        corners = [(x0 - r, y0 - r), (x1 + r, y0 - r), (x1 + r, y1 + r), (x0 - r, y1 + r)]
        for a, b in zip(corners, corners[1:] + corners[:1], strict=True):
            wall = pymunk.Segment(space.static_body, a, b, r)
            wall.elasticity, wall.friction = 0.0, 0.0
            space.add(wall)
        body = pymunk.Body(mass=1.0, moment=float("inf"))  # no rotation
        body.position = tuple(self.preset.start)
        shape = pymunk.Circle(body, self.preset.agent_radius)
        shape.elasticity, shape.friction = 0.0, 0.0
        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        control.position = body.position
        drive = pymunk.PivotJoint(control, body, (0.0, 0.0), (0.0, 0.0))
        drive.max_bias = 0.0  # match velocity only; never yank the agent through a wall
        drive.max_force = DRIVE_FORCE
        space.add(body, shape, control, drive)
        self.space, self.body, self.control = space, body, control
        return np.array(body.position)

    def _advance(self, velocity):
        h = self.preset.dt / self.substeps
        self.control.velocity = (float(velocity[0]), float(velocity[1]))
        # Chipmunk moves bodies before it solves joints, so the agent would lag one substep
        # behind each new command; starting it at the command (minus any push into a wall it
        # touches) removes the lag without driving it into the wall.
        self.body.velocity = tuple(self._free_part(np.asarray(velocity, dtype=float)))
        for _ in range(self.substeps):
            self.space.step(h)
        return np.array(self.body.position)

    def _free_part(self, v: np.ndarray) -> np.ndarray:
        normals = []
        self.body.each_arbiter(lambda arb: normals.append(
            np.array(arb.normal) * (1.0 if arb.shapes[0].body is self.body else -1.0)))
        for n in normals:  # n points from the agent into the wall
            v = v - max(float(v @ n), 0.0) * n
        return v

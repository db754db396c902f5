"""Worlds the shared-autonomy loop drives: same ``reset(seed=...)`` / ``step(action)`` shape.

* ``KinematicWorld``: free space, s ← s + Δt·a (no simulator), any dimension.
* ``PlaneWorld``: the 2D study on pymunk (walls, contacts).
* ``ArmWorld``: the CR5 arm on pybullet.

The simulator-backed worlds import their simulator only when used:
``from lsa.sim.worlds.plane import PlaneWorld``, ``from lsa.sim.worlds.arm import ArmWorld``.
"""

from lsa.sim.worlds.base import World, clip_speed
from lsa.sim.worlds.kinematic import KinematicWorld

__all__ = ["KinematicWorld", "World", "clip_speed"]

"""Worlds the shared-autonomy loop drives: same ``reset(seed=...)`` / ``step(action)`` shape.

* ``KinematicWorld``: free space, s ← s + Δt·a (no simulator), any dimension.
* ``PlaneWorld``: the 2D study on pymunk (walls, contacts).
* ``ArmWorld``: the CR5 arm on pybullet.

The simulator-backed worlds import their simulator only when used:
``from lsa.worlds.plane import PlaneWorld``, ``from lsa.worlds.arm import ArmWorld``.
"""

from lsa.worlds.base import World, clip_speed
from lsa.worlds.kinematic import KinematicWorld

__all__ = ["KinematicWorld", "World", "clip_speed"]

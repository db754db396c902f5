"""The CR5 study world on pybullet (§V-A): the arm, a table and two small boxes.

State s is the tool point (m, robot base frame). Each control period the fused
Cartesian velocity (clipped to vmax by the base class) advances a reference
point, kept inside the workspace box and never more than ``MAX_LEAD`` ahead of
the tool. Resolved-rate IK on the
published kinematics (``lsa.sim.worlds.cr5``) turns it into joint targets, holding
the tool pointing at the table. pybullet then tracks them under position control
(``maxVelocity`` passed, since POSITION_CONTROL ignores URDF limits) for
``substeps`` physics steps. ``tracking_error`` is the distance between the
reference and where the tool got to.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import os
import sys

import numpy as np

from lsa.core.presets import PAPER_CR5, StudyPreset
from lsa.sim.worlds import cr5
from lsa.sim.worlds.base import World

TABLE_TOP = 0.325  # m, base frame; the goal boxes (5 cm cubes) stand on it
BOX_SIZE = 0.05  # m
PHYSICS_HZ = 240
MAX_LEAD = 0.005  # m: the reference waits for a tool that cannot follow (no wind-up)
# the motors' command, the same every control period
_JOINTS, _FORCES, _GAINS = list(range(6)), cr5.JOINT_FORCE.tolist(), [0.3] * 6
# The table (a box standing on the floor beside the arm); lsa.study.arm3d draws the same one in the browser
TABLE_CENTRE = (0.70, 0.0, TABLE_TOP / 2)
TABLE_HALF_EXTENTS = (0.25, 0.40, TABLE_TOP / 2)
TABLE_COLOUR = (0.76, 0.65, 0.52, 1.0)


# Where the camera stands: beside the table, facing the boxes, as a person watching the arm
# would. On screen +x (away from the robot) runs to the right and +y away from the viewer
# (up the picture); ``lsa.study.joystick.KeyboardJoystick.KEYS_ARM`` maps the arrows to match.
CAMERA = {"eye": (0.50, -0.82, 0.98), "target": (0.50, -0.03, 0.42), "up": (0, 0, 1), "fov": 45.0,
          "near": 0.05, "far": 4.0}

# Goal box colours (RGBA). The scene figure (notebook 04, ``fig:robot_setup`` (a)) keeps its purple and blue;
# the study apps use Okabe-Ito orange and blue, which stay apart under every common colour-vision deficiency
# (purple and blue both read as blue to protan and deutan eyes). ``lsa.data.protocol.GOAL_DESCRIPTIONS`` names
# the study colours in the instructions.
FIGURE_GOAL_COLOURS = ((0.42, 0.30, 0.58, 1.0), (0.10, 0.51, 0.77, 1.0))
STUDY_GOAL_COLOURS = ((230 / 255, 159 / 255, 0.0, 1.0), (0.0, 114 / 255, 178 / 255, 1.0))


@contextlib.contextmanager
def _quiet_c_output():
    """Send file descriptors 1 and 2 to /dev/null for the duration (C-level prints only),
    flushing C's buffers before they come back, so nothing printed inside leaks out later."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        ctypes.CDLL(None).fflush(None)
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


with _quiet_c_output():  # pybullet prints a build-time banner on import (an alarming red box in a notebook)
    import pybullet
    from pybullet_utils.bullet_client import BulletClient


@functools.cache
def _home(start: tuple) -> np.ndarray:
    """The joint angles that put the tool at ``start``, pointing down: the same for every world of a preset, and
    30 IK iterations to find (each live trial builds its world afresh)."""
    q = cr5.solve_ik(cr5.HOME_GUESS, np.array(start, dtype=float), cr5.TOOL_DOWN, iterations=30)
    q.flags.writeable = False  # shared by every world of the preset
    return q


class ArmWorld(World):
    """The CR5 world with ``reset(seed=...)`` / ``step(action)`` like every world."""

    def __init__(self, preset: StudyPreset = PAPER_CR5, gui: bool = False, goal_colours=FIGURE_GOAL_COLOURS):
        if preset.dim != 3:
            raise ValueError(f"ArmWorld needs a 3D preset, got {preset.dim}-D {preset.name!r}")
        super().__init__(preset)
        if gui and not os.environ.get("DISPLAY"):
            raise RuntimeError("gui=True needs a display (DISPLAY is unset); use the notebook's camera view")
        with _quiet_c_output():  # pybullet's C code prints "argv[0]=" on every connection
            self.client = BulletClient(connection_mode=pybullet.GUI if gui else pybullet.DIRECT)
        self.substeps = max(1, int(round(PHYSICS_HZ * preset.dt)))
        self.client.setTimeStep(preset.dt / self.substeps)
        self.client.setGravity(0, 0, -9.81)
        self.goal_colours = tuple(goal_colours)
        # pybullet's functions bound to this client once (BulletClient looks each one up again on every call)
        self._set_motors, self._step_physics, self._link_state = (
            getattr(self.client, name) for name in ("setJointMotorControlArray", "stepSimulation", "getLinkState"))
        self._build_scene()
        self.q_home = _home(tuple(preset.start))
        self.lo = np.asarray(preset.workspace_lo, dtype=float)
        self.hi = np.asarray(preset.workspace_hi, dtype=float)
        self.q_target = self.q_home.copy()
        self.reference = preset.start_array()
        self.tracking_error = 0.0

    def _build_scene(self):
        c = self.client
        self.robot = c.loadURDF(str(cr5.CR5_URDF), useFixedBase=True)
        self.tool_link = c.getNumJoints(self.robot) - 1
        for j in range(6):  # POSITION_CONTROL ignores the URDF's velocity limits unless told
            c.changeDynamics(self.robot, j, maxJointVelocity=float(cr5.JOINT_VELOCITY[j]))
        table_col = c.createCollisionShape(pybullet.GEOM_BOX, halfExtents=TABLE_HALF_EXTENTS)
        table_vis = c.createVisualShape(pybullet.GEOM_BOX, halfExtents=TABLE_HALF_EXTENTS, rgbaColor=TABLE_COLOUR)
        c.createMultiBody(0, table_col, table_vis, basePosition=TABLE_CENTRE)
        for goal, colour in zip(self.goals, self.goal_colours, strict=False):
            # visual only: the tool point may enter a goal region without pushing the box away
            vis = c.createVisualShape(pybullet.GEOM_BOX, halfExtents=[BOX_SIZE / 2] * 3, rgbaColor=colour)
            c.createMultiBody(0, -1, vis, basePosition=[goal[0], goal[1], TABLE_TOP + BOX_SIZE / 2])

    def goal_box_pixels(self, width: int = 320, height: int = 240) -> np.ndarray:
        """Pixel (column, row) of the top centre of each goal box in ``render``'s picture: where a label goes
        (TinyRenderer draws no debug text, so the app writes the labels onto the picture itself)."""
        tops = np.column_stack([self.goals[:, :2], np.full(len(self.goals), TABLE_TOP + BOX_SIZE)])
        return self.project(tops, width, height)

    def _reset(self, rng):
        for j, qj in enumerate(self.q_home):
            self.client.resetJointState(self.robot, j, qj, 0.0)
        self.q_target = self.q_home.copy()
        self.reference = self.preset.start_array()
        self.tracking_error = 0.0
        return self.tool_point()

    def joint_positions(self) -> np.ndarray:
        return np.array([s[0] for s in self.client.getJointStates(self.robot, range(6))])

    def tool_point(self) -> np.ndarray:
        state = self._link_state(self.robot, self.tool_link, computeForwardKinematics=True)
        return np.array(state[4])

    def _advance(self, velocity):
        # np.clip's and np.linalg.norm's bits (max then min; the square root of the dot product) without their
        # dispatch, which costs more than the arithmetic on three numbers, 30 times a second
        reference = np.minimum(np.maximum(self.reference + self.preset.dt * velocity, self.lo), self.hi)
        lead = reference - self.state
        distance = np.sqrt(lead.dot(lead))
        if distance > MAX_LEAD:
            reference = self.state + lead * (MAX_LEAD / distance)
        self.reference = reference
        q_next = cr5.solve_ik(self.q_target, reference, cr5.TOOL_DOWN, iterations=1)
        q_rate = (q_next - self.q_target) / self.preset.dt
        self.q_target = q_next
        self._set_motors(self.robot, _JOINTS, pybullet.POSITION_CONTROL, targetPositions=q_next.tolist(),
                         targetVelocities=q_rate.tolist(), forces=_FORCES, positionGains=_GAINS)
        for _ in range(self.substeps):
            self._step_physics()
        tool = self.tool_point()
        miss = tool - reference
        self.tracking_error = float(np.sqrt(miss.dot(miss)))
        return tool

    def _camera(self, width: int, height: int):
        c = self.client
        view = c.computeViewMatrix(cameraEyePosition=CAMERA["eye"], cameraTargetPosition=CAMERA["target"],
                                   cameraUpVector=CAMERA["up"])
        proj = c.computeProjectionMatrixFOV(fov=CAMERA["fov"], aspect=width / height, nearVal=CAMERA["near"],
                                           farVal=CAMERA["far"])
        return view, proj

    def render(self, width: int = 320, height: int = 240) -> np.ndarray:
        """RGB image (height, width, 3) from the fixed ``CAMERA`` beside the table (TinyRenderer)."""
        view, proj = self._camera(width, height)
        _, _, rgba, _, _ = self.client.getCameraImage(width, height, view, proj,
                                                      renderer=pybullet.ER_TINY_RENDERER)
        return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]

    def project(self, points, width: int = 320, height: int = 240) -> np.ndarray:
        """Pixel coordinates (column right, row down) of base-frame points in ``render``'s picture."""
        view, proj = (np.asarray(m, dtype=float).reshape(4, 4).T for m in self._camera(width, height))
        points = np.atleast_2d(points)
        clip = np.column_stack([points, np.ones(len(points))]) @ (proj @ view).T
        ndc = clip[:, :2] / clip[:, 3:]
        return np.column_stack([(ndc[:, 0] + 1) / 2 * width, (1 - ndc[:, 1]) / 2 * height])

    def close(self):
        if self.client is not None:
            self.client.disconnect()
            self.client = None

    def __del__(self):
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown may have torn pybullet down
            pass

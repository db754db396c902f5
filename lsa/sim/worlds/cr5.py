"""The Dobot CR5: the published kinematics (modified DH) and the kit's URDF.

Facts from Dobot's own robot descriptions and spec sheet (see
``../shared/reference/cr5.md``); the URDF ``cr5.urdf`` beside this file is the kit's
own, with primitive shapes sized from the official meshes' bounding boxes.

* Tool point: a 5 cm stub beyond the flange along the flange's z axis (the
  official files have no tool). The study's state s is this point.
* Joint velocity limit: π rad/s on every joint (the official files give 0;
  third-party models use π). The study's 5 cm/s tool speed needs well under
  0.5 rad/s, so the limit never binds in the study; it keeps a bad IK solution
  from whipping the arm.
* Motor forces: 300 N·m (J1, J2), 150 N·m (J3), 100 N·m (J4-J6): ample for a
  23 kg arm with no payload, so tracking is limited by the controller, not torque.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

CR5_URDF = Path(__file__).with_name("cr5.urdf")
TOOL_OFFSET = 0.05  # m beyond the flange, along its z axis

# Modified DH (Craig): alpha_{i-1} (deg), a_{i-1} (m), d_i (m), theta offset (deg)
MDH = np.array([
    [0.0, 0.000, 0.147, 0.0],
    [90.0, 0.000, 0.000, 90.0],
    [0.0, 0.427, 0.000, 0.0],
    [0.0, 0.357, 0.141, -90.0],
    [-90.0, 0.000, 0.116, 0.0],
    [90.0, 0.000, 0.105, 0.0],
])
JOINT_LIMITS = np.array([3.14, 3.14, 2.86, 3.14, 3.14, 6.28])  # rad, symmetric
JOINT_VELOCITY = np.full(6, np.pi)  # rad/s
JOINT_FORCE = np.array([300.0, 300.0, 150.0, 100.0, 100.0, 100.0])  # N·m


def mdh_transform(alpha, a, d, theta) -> np.ndarray:
    """Craig's link transform RotX(alpha) TransX(a) RotZ(theta) TransZ(d)."""
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    return np.array([[ct, -st, 0.0, a],
                     [st * ca, ct * ca, -sa, -sa * d],
                     [st * sa, ct * sa, ca, ca * d],
                     [0.0, 0.0, 0.0, 1.0]])


# The live loop solves the IK every control period, so the table's constant parts are worked out once here, each
# by the very operation ``mdh_transform`` does on them: the link transforms come out the same bits.
_ALPHA = [np.radians(alpha) for alpha in MDH[:, 0]]
_OFFSET = [np.radians(offset) for offset in MDH[:, 3]]
_CA = np.array([np.cos(alpha) for alpha in _ALPHA])
_SA = np.array([np.sin(alpha) for alpha in _ALPHA])
_LINKS = np.zeros((6, 4, 4))
_LINKS[:, 0, 3] = MDH[:, 1]
_LINKS[:, 1, 2] = -_SA
_LINKS[:, 1, 3] = -_SA * MDH[:, 2]
_LINKS[:, 2, 2] = _CA
_LINKS[:, 2, 3] = _CA * MDH[:, 2]
_LINKS[:, 3, 3] = 1.0


def _tool(offset: float) -> np.ndarray:
    return np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, offset], [0, 0, 0, 1.0]])


_TOOL = _tool(TOOL_OFFSET)


def _link_transforms(q) -> np.ndarray:
    """The six ``mdh_transform`` matrices of the table at joint angles ``q``, (6, 4, 4)."""
    theta = [qi + offset for qi, offset in zip(np.asarray(q, dtype=float), _OFFSET, strict=True)]
    ct = np.array([np.cos(t) for t in theta])
    st = np.array([np.sin(t) for t in theta])
    links = _LINKS.copy()
    links[:, 0, 0], links[:, 0, 1] = ct, -st
    links[:, 1, 0], links[:, 1, 1] = st * _CA, ct * _CA
    links[:, 2, 0], links[:, 2, 1] = st * _SA, ct * _SA
    return links


def forward_kinematics(q, tool: float = 0.0) -> np.ndarray:
    """4×4 pose of the flange (``tool`` = 0) or of a point ``tool`` m along its z axis."""
    q = np.asarray(q, dtype=float)
    if q.shape != (6,):
        raise ValueError(f"q must hold 6 joint angles, got shape {q.shape}")
    return _frames(q)[-1] @ (_TOOL if tool == TOOL_OFFSET else _tool(tool))


def _frames(q) -> np.ndarray:
    """``frames`` as one (6, 4, 4) array."""
    pose, out = np.eye(4), np.empty((6, 4, 4))
    for i, link in enumerate(_link_transforms(q)):
        pose = np.matmul(pose, link, out=out[i])
    return out


def frames(q) -> list[np.ndarray]:
    """World poses of the six joint frames (their z axes are the joint axes)."""
    return list(_frames(q))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``np.cross`` of rows of 3-vectors, the same products and differences without its per-call overhead."""
    a0, a1, a2 = a.T
    b0, b1, b2 = b.T
    out = np.empty((3, len(a)))
    out[0], out[1], out[2] = a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0
    return out.T


def jacobian(q, tool: float = TOOL_OFFSET) -> tuple[np.ndarray, np.ndarray]:
    """Geometric Jacobian (6×6: linear over angular) of the tool point, and its pose."""
    fs = _frames(q)
    tip = fs[-1] @ (_TOOL if tool == TOOL_OFFSET else _tool(tool))
    z = fs[:, :3, 2]
    jac = np.empty((6, 6))
    jac[:3], jac[3:] = _cross(z, tip[:3, 3] - fs[:, :3, 3]).T, z.T
    return jac, tip


def orientation_error(rotation: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Small-angle rotation vector taking ``rotation`` to ``target`` (both 3×3)."""
    c = _cross(rotation.T, target.T)  # row k: the cross product of the k-th columns
    return 0.5 * (0 + c[0] + c[1] + c[2])


_EYE6 = np.eye(6)
_LOWER = -JOINT_LIMITS


def solve_ik(q, position, rotation, iterations: int = 3, damping: float = 1e-4) -> np.ndarray:
    """Damped least-squares steps from ``q`` toward the tool ``position`` and ``rotation``."""
    q = np.array(q, dtype=float)
    damped = damping * _EYE6  # the same product every iteration
    err = np.empty(6)
    for _ in range(iterations):
        jac, tip = jacobian(q)
        np.subtract(position, tip[:3, 3], out=err[:3])
        err[3:] = orientation_error(tip[:3, :3], rotation)
        q += jac.T @ np.linalg.solve(jac @ jac.T + damped, err)
    # np.clip's bits (max, then min) without its dispatch, which costs as much as the clipping here
    return np.minimum(np.maximum(q, _LOWER), JOINT_LIMITS)


# An elbow-up, tool-down configuration near the authors' home (0.300, -0.025, 0.500) m;
# ArmWorld refines it onto the preset's start exactly.
HOME_GUESS = np.array([0.409, 0.450, -1.668, -0.353, 1.571, -1.162])
TOOL_DOWN = np.diag([1.0, -1.0, -1.0])  # tool z axis pointing at the table

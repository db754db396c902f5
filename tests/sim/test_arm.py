"""The CR5 model and ArmWorld: FK against the published table, IK tracking, limits, goals."""

import numpy as np
import pybullet
import pytest

import lsa
from lsa.sim.trial import Trial, run, straight_user
from lsa.sim.worlds import cr5
from lsa.sim.worlds.arm import ArmWorld

P = lsa.PAPER_CR5


@pytest.fixture(scope="module")
def world():
    w = ArmWorld(P)
    yield w
    w.close()


def test_urdf_matches_the_published_mdh_table_over_random_configurations():
    client = pybullet.connect(pybullet.DIRECT)
    try:
        robot = pybullet.loadURDF(str(lsa.CR5_URDF), useFixedBase=True, physicsClientId=client)
        rng = np.random.default_rng(0)
        worst = 0.0
        for _ in range(200):
            q = rng.uniform(-cr5.JOINT_LIMITS, cr5.JOINT_LIMITS)
            for j, qj in enumerate(q):
                pybullet.resetJointState(robot, j, qj, physicsClientId=client)
            tool = pybullet.getLinkState(robot, 6, computeForwardKinematics=True, physicsClientId=client)[4]
            worst = max(worst, np.linalg.norm(np.array(tool) - cr5.forward_kinematics(q, cr5.TOOL_OFFSET)[:3, 3]))
        assert worst < 1e-5  # 10 µm: the URDF's 1.5708 for π/2 is the only difference
    finally:
        pybullet.disconnect(client)


def test_upright_pose_matches_the_reference():
    flange = cr5.forward_kinematics(np.zeros(6))
    np.testing.assert_allclose(flange[:3, 3], [0.0, -0.246, 1.047], atol=1e-9)
    np.testing.assert_allclose(flange[:3, 2], [0.0, -1.0, 0.0], atol=1e-9)


def test_home_is_the_preset_start_with_the_tool_down(world):
    s = world.reset(seed=0)
    np.testing.assert_allclose(s, P.start_array(), atol=2e-6)
    np.testing.assert_allclose(cr5.forward_kinematics(world.q_home, cr5.TOOL_OFFSET)[:3, 2], [0, 0, -1], atol=1e-9)


def test_tool_tracks_the_commanded_velocity_within_a_millimetre(world):
    s0 = world.reset()
    errors = []
    for k in range(150):
        v = P.vmax * np.array([np.cos(k / 20), np.sin(k / 20), 0.5 * np.sin(k / 13)])
        world.step(v)
        errors.append(world.tracking_error)
    assert max(errors) < 1e-3
    world.reset()
    for _ in range(30):
        s = world.step(np.array([P.vmax, 0.0, 0.0]))
    np.testing.assert_allclose(s - s0, [0.05, 0.0, 0.0], atol=1e-3)  # 1 s at 5 cm/s


def test_speed_and_workspace_limits(world):
    s0 = world.reset()
    s = world.step(np.array([1.0, 0.0, 0.0]))  # 20× too fast: clipped to 5 cm/s
    assert np.linalg.norm(s - s0) < P.vmax * P.dt + 1e-3
    for _ in range(30 * 8):
        s = world.step(np.array([0.0, 0.0, -P.vmax]))
    assert s[2] == pytest.approx(P.workspace_lo[2], abs=1e-3)  # the box floor holds, above the table


def test_goals_are_reached_and_runs_are_deterministic():
    def once():
        trial = Trial(ArmWorld(P), lsa.SharedAutonomy.from_preset(P, lam=1.0), true_goal=1, seed=5)
        run(trial, straight_user())
        trial.world.close()
        return trial

    a, b = once(), once()
    assert a.reached and a.world.inside_goals == [1]
    assert a.frames().equals(b.frames())


def test_camera_view_shows_the_scene(world):
    world.reset()
    image = world.render(160, 120)
    assert image.shape == (120, 160, 3) and image.std() > 10  # not a blank frame


def test_arm_world_needs_3d():
    with pytest.raises(ValueError, match="ArmWorld needs a 3D preset"):
        ArmWorld(lsa.PAPER_2D)


def test_keys_and_controller_move_the_tool_as_the_camera_shows_it(world):
    from lsa.study import joystick as js

    s = world.reset(seed=0)
    keys = js.KeyboardJoystick(keys=js.KeyboardJoystick.KEYS_ARM)

    class Axis:
        def __init__(self):
            self.value = 0.0

    class Pad:
        connected, axes = True, [Axis() for _ in range(4)]

    pad = js.GamepadJoystick(controller=Pad(), axes=js.GamepadJoystick.ARM_AXES, signs=js.GamepadJoystick.ARM_SIGNS)
    # screen direction (column right, row down) each input must move the tool point's picture
    expected = {"ArrowRight": ((1, 0), (0, 1.0)), "ArrowLeft": ((-1, 0), (0, -1.0)),
                "ArrowUp": ((0, -1), (1, -1.0)), "ArrowDown": ((0, 1), (1, 1.0))}
    for key, (screen, (axis, value)) in expected.items():
        keys.held.clear()
        keys.held.add(key)
        Pad.axes[axis].value, other = value, Pad.axes[1 - axis]
        other.value = 0.0
        for stick in (keys, pad):
            picture = world.project([s, s + 0.05 * stick.read()], 480, 360)
            move = picture[1] - picture[0]
            along = move @ np.array(screen, dtype=float)
            assert along > 2 * abs(move @ np.array(screen[::-1], dtype=float)) and along > 10, (key, stick, move)
        Pad.axes[axis].value = 0.0


def _textbook_jacobian(q):
    """The Jacobian as the equations read, link by link with ``mdh_transform`` and ``np.cross``: what the live
    loop's faster ``cr5.jacobian`` must equal bit for bit, or the logged CR5 frames change."""
    pose, frames = np.eye(4), []
    for (alpha, a, d, offset), qi in zip(cr5.MDH, q, strict=True):
        pose = pose @ cr5.mdh_transform(np.radians(alpha), a, d, qi + np.radians(offset))
        frames.append(pose)
    tip = frames[-1] @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, cr5.TOOL_OFFSET], [0, 0, 0, 1.0]])
    jac = np.empty((6, 6))
    for i, f in enumerate(frames):
        jac[:3, i], jac[3:, i] = np.cross(f[:3, 2], tip[:3, 3] - f[:3, 3]), f[:3, 2]
    error = 0.5 * sum(np.cross(tip[:3, k], cr5.TOOL_DOWN[:, k]) for k in range(3))
    return frames, jac, tip, error


def test_the_fast_kinematics_are_the_textbook_ones_bit_for_bit():
    rng = np.random.default_rng(3)
    for _ in range(300):
        q = rng.uniform(-cr5.JOINT_LIMITS, cr5.JOINT_LIMITS)
        frames, jac, tip, error = _textbook_jacobian(q)
        fast_jac, fast_tip = cr5.jacobian(q)
        assert fast_jac.tobytes() == jac.tobytes() and fast_tip.tobytes() == tip.tobytes()
        assert all(a.tobytes() == b.tobytes() for a, b in zip(cr5.frames(q), frames, strict=True))
        assert cr5.orientation_error(tip[:3, :3], cr5.TOOL_DOWN).tobytes() == error.tobytes()


def _textbook_ik(q, position, iterations, damping=1e-4):
    """Damped least squares as the equations read, on the textbook Jacobian."""
    q = np.array(q, dtype=float)
    for _ in range(iterations):
        _, jac, tip, error = _textbook_jacobian(q)
        err = np.concatenate([position - tip[:3, 3], error])
        q += jac.T @ np.linalg.solve(jac @ jac.T + damping * np.eye(6), err)
    return np.clip(q, -cr5.JOINT_LIMITS, cr5.JOINT_LIMITS)


def test_the_live_ik_and_the_home_pose_are_the_textbook_ones_bit_for_bit():
    rng = np.random.default_rng(4)
    clipped = 0
    for _ in range(200):  # far targets too, so that the joint limits clip some solutions
        q, target = rng.uniform(-cr5.JOINT_LIMITS, cr5.JOINT_LIMITS), rng.uniform(-0.9, 0.9, 3)
        iterations, damping = int(rng.integers(1, 4)), float(rng.choice([1e-4, 1e-3]))
        expected = _textbook_ik(q, target, iterations, damping)
        assert cr5.solve_ik(q, target, cr5.TOOL_DOWN, iterations, damping).tobytes() == expected.tobytes()
        clipped += bool(np.any(np.abs(expected) == cr5.JOINT_LIMITS))
    assert clipped > 0
    # the home pose is solved once per preset and shared by its worlds: the textbook solve, and read-only
    home = _textbook_ik(cr5.HOME_GUESS, P.start_array(), 30)
    first, second = ArmWorld(P), ArmWorld(P)
    try:
        assert first.q_home.tobytes() == second.q_home.tobytes() == home.tobytes()
        with pytest.raises(ValueError):
            first.q_home[0] = 0.0
    finally:
        first.close()
        second.close()

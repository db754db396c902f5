"""The CR5 scene drawn in the browser (lsa.study.arm3d) from the kernel's side, and the frame clock that keeps
simulated time: what is sent, when pictures are dropped, and when the view falls back to the camera picture.
The browser's side is tests/e2e/test_browser.py::test_cr5_trial_in_the_browser_drawn_scene."""

from __future__ import annotations

import asyncio
import time

import numpy as np
import pytest

from lsa.sim.worlds import arm
from lsa.study import apps, arm3d, views
from lsa.study.loop import FrameClock
from lsa.study.session import CR5


@pytest.fixture
def view(monkeypatch):
    monkeypatch.delenv("LSA_ARM_VIEW", raising=False)
    return arm3d.Arm3DView(CR5)


@pytest.fixture
def world():
    w = CR5.make_world(CR5.preset)
    w.reset(seed=0)
    yield w
    w.close()


def test_the_bundle_ships_in_the_package_and_fetches_nothing():
    text = arm3d.BUNDLE.read_text()
    assert "export" in text and len(text) > 100_000  # three.js and urdf-loader inside, not imported from a URL
    assert "https://cdn" not in text and "unpkg.com" not in text and "esm.sh" not in text


def test_the_scene_is_the_one_pybullet_builds(view, world):
    scene = view.scene.scene
    assert scene["camera"]["eye"] == list(arm.CAMERA["eye"]) and scene["camera"]["fov"] == arm.CAMERA["fov"]
    joints = [world.client.getJointInfo(world.robot, j)[1].decode() for j in range(6)]
    assert scene["joints"] == joints  # the order of ArmWorld.joint_positions
    assert [g["label"] for g in scene["goals"]] == ["Goal 0", "Goal 1"]
    # the study's colours, as goal_legend names them under the view
    legend = views._study_box_colours()
    assert ["#" + "".join(f"{round(c * 255):02x}" for c in g["colour"]) for g in scene["goals"]] == list(legend)
    assert [g["centre"][:2] for g in scene["goals"]] == world.goals[:, :2].tolist()


def test_a_frame_is_76_binary_bytes_and_carries_no_belief(view, world):
    overlay = {"belief": np.array([0.123, 0.877]), "beta": 0.456, "legibility": 0.0789, "theta_star": 1, "lam": 1.0}
    view.draw(world.tool_point(), world.goals, overlay, world=world)
    message = view.scene.frame
    assert isinstance(message, bytes) and len(message) == 4 * arm3d.FRAME_FLOATS == 76
    frame = arm3d.read_frame(message)
    assert frame["number"] == 1
    assert frame["joints"].tolist() == world.joint_positions().astype(np.float32).tolist()
    assert frame["tool"].tolist() == world.tool_point().astype(np.float32).tolist()
    values = np.frombuffer(message, dtype="<f4")
    assert not np.isin(np.float32([0.123, 0.877, 0.456, 0.0789]), values).any()
    # the state the kernel sends is binary: its JSON part names the buffer and holds no numbers
    from ipywidgets.widgets.widget import _remove_buffers  # as ipywidgets sends a state

    state, buffer_paths, buffers = _remove_buffers(view.scene.get_state(["frame"]))
    assert state == {} and buffer_paths == [["frame"]] and bytes(buffers[0]) == message


def _play(view, world, frames, velocity, behind_at=()):
    """``frames`` control frames of a world moving at ``velocity(k)``; returns, per frame, whether the view sent
    a frame, and how far the browser's pose (the last frame carried on at its rates) is from the arm."""
    sent, strays = [], []
    for k in range(frames):
        world.step(velocity(k))
        before = view.frames_drawn
        token = FrameClock._behind.set(k in behind_at)
        try:
            view.draw(world.state, world.goals, world=world)
        finally:
            FrameClock._behind.reset(token)
        sent.append(view.frames_drawn > before)
        f = arm3d.read_frame(view.scene.frame)
        ahead = min((view.count - f["number"]) * CR5.preset.dt, arm3d.HORIZON)
        strays.append((np.abs(f["joints"] + ahead * f["joint_rates"] - world.joint_positions()).max(),
                       np.abs(f["tool"] + ahead * f["tool_rates"] - world.state).max()))
    return np.array(sent), np.array(strays)


@pytest.mark.parametrize("turn, most", [(0.0, 15), (1 / 40, 30)])  # a straight line, a 7 cm circle at 5 cm/s
def test_a_steady_motion_sends_few_frames_and_the_browser_keeps_up(view, world, turn, most):
    vmax = CR5.preset.vmax
    sent, strays = _play(view, world, 150, lambda k: vmax * np.array([np.cos(k * turn), np.sin(k * turn), 0.2]))
    # the old view sent every third frame, 50 here; carried on at its rates, fewer are needed
    assert 150 / arm3d.KEEP <= sent.sum() <= most, sent.sum()
    gaps = np.diff(np.flatnonzero(sent))
    assert gaps.min() >= view.every and gaps.max() <= arm3d.KEEP  # at most 10/s, at least twice a second
    # wherever the view could have sent a frame and did not, the browser's pose was within the tolerance
    since = np.array([k - np.flatnonzero(sent[:k + 1])[-1] for k in range(150)])
    quiet = ~sent & (since >= view.every)
    assert quiet.any()
    assert strays[quiet, 0].max() < arm3d.TOLERANCE["joints"] and strays[quiet, 1].max() < arm3d.TOLERANCE["tool"]


def test_a_turn_is_sent_at_once(view, world):
    vmax = CR5.preset.vmax
    sent, _ = _play(view, world, 90, lambda k: vmax * np.array([1.0, 0, 0] if k < 45 else [0, 1.0, 0]))
    after = np.flatnonzero(sent[45:])
    assert after[0] <= view.every + 3, after  # the turn, not the next keep-alive (15 frames)


def test_a_late_frame_drops_its_picture_not_the_frame(view, world):
    vmax = CR5.preset.vmax
    turn = lambda k: vmax * np.array([1.0, 0, 0] if k < 20 else [0, -1.0, 0])  # noqa: E731
    sent, _ = _play(view, world, 40, turn, behind_at=range(20, 26))
    assert not sent[20:26].any() and sent[26:30].any()  # the turn waits for the first frame on time
    assert view.dropped >= 1


def test_a_trial_that_ends_leaves_the_arm_at_rest(view, world):
    vmax = CR5.preset.vmax
    _play(view, world, 10, lambda k: vmax * np.array([1.0, 0, 0]))
    drawn = view.frames_drawn
    view.hold()
    frame = arm3d.read_frame(view.scene.frame)
    assert view.frames_drawn == drawn + 1 and frame["number"] == view.count
    assert not frame["joint_rates"].any() and not frame["tool_rates"].any()
    assert frame["joints"].tolist() == world.joint_positions().astype(np.float32).tolist()
    view.hold()  # at rest already: nothing more to send
    assert view.frames_drawn == drawn + 1


def test_a_participant_app_sends_no_status_line(tmp_path, monkeypatch):
    monkeypatch.delenv("LSA_ARM_VIEW", raising=False)
    app = apps.StudyApp(CR5, root=tmp_path, per_condition=1)
    world = CR5.make_world(CR5.preset)
    try:
        world.reset(seed=0)
        for _ in range(40):
            world.step(np.array([CR5.preset.vmax, 0, 0]))
            app.view.draw(world.state, world.goals, world=world)
    finally:
        world.close()
    assert app.view.frames_drawn > 0 and app.view.overlay_text.value == ""


def test_free_play_sends_its_status_line_twice_a_second(monkeypatch):
    monkeypatch.delenv("LSA_ARM_VIEW", raising=False)
    app = apps.PlayApp(CR5, lam=1.0, goal=1)
    lines = []
    app.status.observe(lambda change: lines.append(change["new"]), "value")
    for _ in range(60):
        app._tick(0.0, app.stand_in)
    assert len(lines) == 60 // apps.STATUS_EVERY and lines[-1].startswith("t =")  # was 60 a second, 18 kB/s


def test_the_clock_never_slows_simulated_time_after_a_stall():
    """A 1 s stall (a loaded machine) is caught up frame by frame, never given up: the old clock dropped
    anything past 0.5 s and went on as if the second had not passed."""

    async def run():
        clock, lateness = FrameClock(1 / 30), []
        async for late in clock.frames():
            lateness.append(late)
            if len(lateness) == 3:
                time.sleep(1.0)
            if len(lateness) == 60:
                return clock, lateness

    clock, lateness = asyncio.run(run())
    assert clock.lost == 0.0
    caught_up = [late for late in lateness[3:] if late >= clock.period]
    # the second's 30 frames run back to back, each a period less late than the one before
    assert len(caught_up) >= 25 and lateness[3] >= 0.9, lateness[:10]


def test_a_browser_error_falls_back_to_the_picture_in_one_line(view):
    assert view.mode == "3d" and view.stage.children == (view.scene,)
    view.scene.error = "no WebGL"
    assert view.mode == "picture" and view.stage.children == (view.image,)
    assert view.image.value[:2] == b"\xff\xd8"  # a JPEG of the scene, not a broken image
    assert "no WebGL in this browser" in view.notice.value and "\n" not in view.notice.value
    assert view.notice in view.captions()


def test_picture_mode_by_setting(monkeypatch):
    monkeypatch.setenv("LSA_ARM_VIEW", "picture")
    view = views.make_view(CR5)
    assert view.mode == "picture" and "LSA_ARM_VIEW=picture" in view.notice.value
    assert view.scene is None and view.stage.children == (view.image,)  # the module is not even sent


def test_a_browser_that_never_draws_gets_the_picture(view, world):
    view.keys.sink.value = "1||1"  # a browser shows the app (its key pad reported) ...
    for _ in range(int(arm3d.READY_WITHIN / CR5.preset.dt) + 2):
        view.draw(world.tool_point(), world.goals, world=world)
    assert view.mode == "picture" and "did not draw" in view.notice.value  # ... but the scene never said ready


def test_no_browser_no_fallback(view, world):
    for _ in range(int(arm3d.READY_WITHIN / CR5.preset.dt) + 2):  # headless kernels (the benchmark): no page
        view.draw(world.tool_point(), world.goals, world=world)
    assert view.mode == "3d"

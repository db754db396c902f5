"""The CR5 scene drawn in the browser (lsa.study.arm3d) from the kernel's side, and the frame clock that keeps
simulated time: what is sent, when pictures are dropped, and when the view falls back to the camera picture.
The browser's side is tests/test_browser.py::test_cr5_trial_in_the_browser_drawn_scene."""

from __future__ import annotations

import asyncio
import json
import time

import numpy as np
import pytest

from lsa.sim.worlds import arm
from lsa.study import arm3d, live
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
    legend = live._study_box_colours()
    assert ["#" + "".join(f"{round(c * 255):02x}" for c in g["colour"]) for g in scene["goals"]] == list(legend)
    assert [g["centre"][:2] for g in scene["goals"]] == world.goals[:, :2].tolist()


def test_a_frame_is_a_hundred_bytes_and_carries_no_belief(view, world):
    overlay = {"belief": np.array([0.123, 0.877]), "beta": 0.456, "legibility": 0.0789, "theta_star": 1, "lam": 1.0}
    for _ in range(view.every):
        view.draw(world.tool_point(), world.goals, overlay, world=world)
    frame = view.scene.frame
    assert len(frame) == 1 + 6 + 3 and len(json.dumps(frame)) < 120
    assert frame[1:7] == [round(float(q), 4) for q in world.joint_positions()]
    assert not {0.123, 0.877, 0.456, 0.0789} & set(frame)


def test_a_late_frame_drops_its_picture_not_the_frame(view, world):
    async def run():
        clock, sent = live.FrameClock(CR5.preset.dt), []
        async for _lateness in clock.frames():
            view.draw(world.tool_point(), world.goals, world=world)
            sent.append((live.FrameClock.behind_now(), view.scene.frame[0]))
            if len(sent) == 6:
                time.sleep(4 * clock.period)  # a stall: the next frames are late
            if len(sent) == 30:
                return clock, sent

    clock, sent = asyncio.run(run())
    late = [i for i, (behind, _) in enumerate(sent) if behind]
    assert late and late[0] == 6, late
    assert view.dropped >= 1 and view.frames_drawn < 30 // view.every + 1


def test_the_clock_never_slows_simulated_time_after_a_stall():
    """A 1 s stall (a loaded machine) is caught up frame by frame, never given up: the old clock dropped
    anything past 0.5 s and went on as if the second had not passed."""

    async def run():
        clock, lateness = live.FrameClock(1 / 30), []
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
    view = live.make_view(CR5)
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

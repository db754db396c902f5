"""The CR5 scene drawn in the browser: three.js and ``urdf-loader`` as an anywidget.

The kernel sends the URDF (primitive shapes, no meshes) and the scene (table, goal boxes with their
labels and colours, the camera of ``lsa.sim.worlds.arm.CAMERA``) once; each frame after that carries
only ``[frame number, six joint angles, tool point]``: about a hundred bytes of JSON, where the
camera picture was tens of kB. pybullet stays the physics and still renders the paper's scene figure.

The module is ``arm3d/arm3d.js``, built from ``arm3d/src`` by esbuild with three.js and urdf-loader
pinned in ``arm3d/package-lock.json`` (``make arm-scene``), committed and shipped inside the package, so
nothing is fetched at run time.

Where the browser cannot draw the scene (no WebGL, the module did not load) or with
``LSA_ARM_VIEW=picture``, the view falls back to ``lsa.study.live.ArmView``'s TinyRenderer picture
and says so in one line under it.
"""

from __future__ import annotations

import html
import os
import xml.etree.ElementTree as ET
from functools import cache
from pathlib import Path

import anywidget
import ipywidgets as w
import numpy as np
import traitlets

from lsa.sim.worlds import arm, cr5
from lsa.study.live import ArmView, FrameClock

BUNDLE = Path(__file__).with_name("arm3d") / "arm3d.js"
# the 3D view waits this long into a live trial for the browser to say it draws, once a browser is known to show
# the app (the key pad has reported), before it falls back to the picture
READY_WITHIN = 3.0  # s of simulated time


@cache
def _bundle() -> str:
    return BUNDLE.read_text(encoding="utf-8")


@cache
def _urdf() -> tuple[str, tuple[str, ...]]:
    """The URDF text and its revolute joints in chain order (the order of ``ArmWorld.joint_positions``)."""
    text = cr5.CR5_URDF.read_text(encoding="utf-8")
    joints = tuple(j.get("name") for j in ET.fromstring(text).iter("joint") if j.get("type") == "revolute")
    return text, joints


class SceneWidget(anywidget.AnyWidget):
    """The browser side: ``urdf`` and ``scene`` once, ``frame`` per picture; ``ready``/``error`` come back."""

    _esm = traitlets.Unicode().tag(sync=True)
    urdf = traitlets.Unicode().tag(sync=True)
    scene = traitlets.Dict().tag(sync=True)
    frame = traitlets.List().tag(sync=True)
    banner = traitlets.Unicode("").tag(sync=True)
    ready = traitlets.Bool(False).tag(sync=True)
    error = traitlets.Unicode("").tag(sync=True)

    def __init__(self, **kwargs):
        super().__init__(_esm=_bundle(), **kwargs)


def scene_description(goals, colours, size) -> dict:
    """What the browser needs to build the scene, in the robot base frame (m), as ``ArmWorld`` builds it."""
    cam = arm.CAMERA
    return {
        "size": list(size),
        "joints": list(_urdf()[1]),
        "camera": {k: (list(cam[k]) if isinstance(cam[k], tuple) else cam[k])
                   for k in ("eye", "target", "up", "fov", "near", "far")},
        "background": [1.0, 1.0, 1.0],  # TinyRenderer's
        "light": [0.3, -1.0, 2.0],
        "table": {"centre": list(arm.TABLE_CENTRE), "size": [2 * h for h in arm.TABLE_HALF_EXTENTS],
                  "colour": list(arm.TABLE_COLOUR[:3])},
        "goals": [{"label": f"Goal {i}", "centre": [float(g[0]), float(g[1]), arm.TABLE_TOP + arm.BOX_SIZE / 2],
                   "size": arm.BOX_SIZE, "colour": [float(c) for c in colours[i % len(colours)][:3]]}
                  for i, g in enumerate(np.asarray(goals, dtype=float))],
    }


def frame_message(number: int, joints, tool) -> list[float]:
    """One frame as sent: its number, the joint angles (rad) and the tool point (m), to 0.1 mrad / 0.1 mm."""
    return [int(number), *(round(float(v), 4) for v in joints), *(round(float(v), 4) for v in tool)]


class Arm3DView(ArmView):
    """The CR5 view for the apps: the browser draws the scene; ``ArmView``'s picture is the fallback.

    Drawing the scene costs the kernel one small message, so it runs every ``every``-th control frame and
    skips frames the clock reports as behind (``FrameClock.behind_now``): under load the view drops
    pictures, never control periods. ``dropped`` counts the skipped pictures.
    """

    def __init__(self, design, size=(480, 360), width_px: int = 640, mode: str | None = None):
        super().__init__(design, size=size, width_px=width_px)
        self.picture_every = ArmView.every
        self.text_every = 15  # the line under the 3D view: 2 times/s
        self.dropped = 0
        self.notice = w.HTML(layout={"width": f"{width_px}px"})
        self.notice.add_class("lsa-arm3d-notice")
        # room for the teaching overlay's two lines from the start, so turning it on never pushes the controls
        self.overlay_text.layout.min_height = "5em"
        self.stage = w.Box([self.image])
        self.widget = self.keys.overlay(self.stage)
        self.mode, self.scene = "picture", None
        if (mode or os.environ.get("LSA_ARM_VIEW", "3d")) == "picture":  # nor is the scene's module sent
            self._notify("LSA_ARM_VIEW=picture")
            return
        height_px = int(width_px * size[1] / size[0])
        world = design.make_world(design.preset)
        try:
            world.reset(seed=0)
            start = frame_message(0, world.joint_positions(), world.tool_point())
            colours = world.goal_colours
        finally:
            world.close()
        self.scene = SceneWidget(urdf=_urdf()[0], scene=scene_description(design.preset.goals, colours,
                                                                          (width_px, height_px)),
                                 frame=start, layout={"width": f"{width_px}px", "height": f"{height_px}px"})
        self.scene.observe(lambda change: change["new"] and self.fall_back(f"{change['new'][:60]} in this browser"),
                           "error")
        # 10 frames/s at 30 Hz control (the browser eases between them at its own repaint rate): each message
        # costs ~0.6 kB of headers, and a student's budget is 10 kB/s
        self.mode, self.every = "3d", 3
        self.stage.children = (self.scene,)

    def fall_back(self, reason: str) -> None:
        """Show the camera picture instead of the scene from now on, with one line saying why."""
        if self.mode == "picture":
            return
        self.mode, self.every = "picture", self.picture_every
        self.stage.children = (self.image,)
        self._notify(reason)
        self.placeholder()

    def _notify(self, reason: str) -> None:
        self.notice.value = f"<small>The camera picture, not the 3D scene: {html.escape(reason)}.</small>"

    def captions(self) -> list:
        return [self.notice, *super().captions()]

    def placeholder(self) -> None:
        if self.mode == "picture":
            super().placeholder()
        else:
            self.scene.banner = "The trial starts when you press Start trial."

    def draw(self, state, goals, overlay: dict | None = None, world=None) -> None:
        behind = FrameClock.behind_now() and world is not None
        if self.mode == "picture":  # ArmView's picture, but never for a frame that is already late
            if behind:
                self.dropped += self.count % self.every == 0  # a frame that would have had a picture
                self.count += 1
                return
            return super().draw(state, goals, overlay, world=world)
        self.count += 1
        self.scene.banner = ""
        if not self.scene.ready and self.keys.sink.value and self.count * self.design.preset.dt > READY_WITHIN:
            self.fall_back("this browser did not draw the scene")
            return
        if world is None or (self.count - 1) % self.every:
            return
        if behind:
            self.dropped += 1
            return
        self.scene.frame = frame_message(self.count, world.joint_positions(), state)
        self.frames_drawn += 1
        if (self.count - 1) % self.text_every == 0:
            self.overlay_text.value = f"<small>{status_line(state, overlay)}</small>"


def status_line(state, overlay: dict | None) -> str:
    """The line under the teaching app's scene: where the tool is and, with the overlay on, what the robot
    believes (``PlayApp`` only; a participant's app never shows it)."""
    x, y, z = np.asarray(state, dtype=float) * 1000
    line = f"tool point x {x:.0f}, y {y:.0f}, z {z:.0f} mm"
    if not overlay:
        return line
    beliefs = ", ".join(f"b(goal {i}) = {b:.2f}" for i, b in enumerate(overlay["belief"]))
    return (f"{line} · {beliefs} (robot's guess θ* = goal {overlay['theta_star']}) · "
            f"β = {overlay['beta']:.2f} (your share) · L(a_R) = {overlay['legibility']:+.3f} nats")

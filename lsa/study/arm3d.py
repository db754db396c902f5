"""The CR5 scene drawn in the browser: three.js and ``urdf-loader`` as an anywidget.

The kernel sends the URDF (primitive shapes, no meshes) and the scene (table, goal boxes with their
labels and colours, the camera of ``lsa.sim.worlds.arm.CAMERA``) once; each frame after that carries
only the frame number, the six joint angles and the tool point with their rates of change, as 76 bytes
of float32 (``frame_message``), where the camera picture was tens of kB. The browser carries the pose on
at those rates (for at most ``HORIZON``), so the kernel sends a frame only when that prediction strays
from the arm (``TOLERANCE``), at most 10 times a second and at least twice; a trial that ends or
pauses sends one frame at rest (``Arm3DView.hold``). Each message costs ~0.5 kB of Jupyter headers
whatever it carries, so sending fewer is what keeps a student under 10 kB/s. pybullet stays the physics
and still renders the paper's scene figure.

The module is ``arm3d/arm3d.js``, built from ``arm3d/src`` by esbuild with three.js and urdf-loader
pinned in ``arm3d/package-lock.json`` (``make arm-scene``), committed and shipped inside the package, so
nothing is fetched at run time.

Where the browser cannot draw the scene (no WebGL, the module did not load) or with
``LSA_ARM_VIEW=picture``, the view falls back to ``lsa.study.views.ArmView``'s TinyRenderer picture
and says so in one line under it.
"""

from __future__ import annotations

import html
import xml.etree.ElementTree as ET
from functools import cache
from pathlib import Path

import anywidget
import ipywidgets as w
import numpy as np
import traitlets

from lsa.data import settings
from lsa.sim.worlds import arm, cr5
from lsa.study.loop import FrameClock
from lsa.study.views import ArmView, Carrier

BUNDLE = Path(__file__).with_name("arm3d") / "arm3d.js"
# the 3D view waits this long into a live trial for the browser to say it draws, once a browser is known to show
# the app (the key pad has reported), before it falls back to the picture
READY_WITHIN = 3.0  # s of simulated time
# The browser carries a frame's pose on at its rates for at most HORIZON s; the kernel sends the next frame once
# the pose strays from that prediction by TOLERANCE (rad for the joints, m for the tool point; 1 mm is under a
# pixel on the 640 px view), and at the latest KEEP control frames after the last.
HORIZON = 0.6
TOLERANCE = {"joints": 2e-3, "tool": 1e-3}
KEEP = 15
FRAME_FLOATS = 1 + 2 * (6 + 3)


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
    """The browser side: ``urdf`` and ``scene`` once, ``frame`` (binary, ``frame_message``) when the arm strays
    from where the last one said it would be; ``ready``/``error`` come back."""

    _esm = traitlets.Unicode().tag(sync=True)
    urdf = traitlets.Unicode().tag(sync=True)
    scene = traitlets.Dict().tag(sync=True)
    frame = traitlets.Bytes().tag(sync=True)  # sent as a binary buffer, not JSON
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
        "horizon": HORIZON,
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


def frame_message(number: int, joints, tool, joint_rates=None, tool_rates=None) -> bytes:
    """One frame as sent: 19 little-endian float32, its number, the six joint angles (rad), the tool point (m),
    then their rates (per s; zero, the default, for a pose at rest)."""
    rates = np.zeros(9) if joint_rates is None else np.concatenate([joint_rates, tool_rates])
    return np.concatenate([[number], joints, tool, rates]).astype("<f4").tobytes()


def read_frame(message: bytes) -> dict:
    """``frame_message`` read back (tests, the curious)."""
    f = np.frombuffer(message, dtype="<f4").astype(float)
    return {"number": int(f[0]), "joints": f[1:7], "tool": f[7:10], "joint_rates": f[10:16], "tool_rates": f[16:19]}


class Arm3DView(ArmView):
    """The CR5 view for the apps: the browser draws the scene; ``ArmView``'s picture is the fallback.

    Drawing the scene costs the kernel one small message, sent no more often than every ``every``-th control
    frame and only when the browser's prediction from the last one strays (see the module's docstring). It
    skips frames the clock reports as behind (``FrameClock.behind_now``): under load the view drops
    pictures, never control periods. ``dropped`` counts the skipped pictures, ``frames_drawn`` the frames sent.
    """

    def __init__(self, design, size=(480, 360), width_px: int = 640, mode: str | None = None):
        super().__init__(design, size=size, width_px=width_px)
        self.picture_every = ArmView.every
        self.text_every = 15  # the line under the 3D view: 2 times/s
        self.dropped = 0
        # the six joint angles then the tool point, carried on by the browser between frames
        self.carrier = Carrier(design.preset.dt, KEEP, KEEP, HORIZON, [TOLERANCE["joints"]] * 6 + [TOLERANCE["tool"]] * 3)
        self.notice = w.HTML(layout={"width": f"{width_px}px"})
        self.notice.add_class("lsa-arm3d-notice")
        # room for the teaching overlay's two lines from the start, so turning it on never pushes the controls
        self.overlay_text.layout.min_height = "5em"
        self.stage = w.Box([self.image])
        self.widget = self.keys.overlay(self.stage)
        self.mode, self.scene = "picture", None
        if (mode or settings.get("LSA_ARM_VIEW")) == "picture":  # nor is the scene's module sent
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
        # at most 10 frames/s at 30 Hz control (the browser carries the pose on at its own repaint rate)
        self.mode, self.every = "3d", 3
        self.carrier.every = self.every
        self._banner_shown = True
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
            self._banner_shown = True

    def clear_trail(self):
        super().clear_trail()
        self.carrier.reset()

    def draw(self, state, goals, overlay: dict | None = None, world=None) -> None:
        behind = FrameClock.behind_now() and world is not None
        if self.mode == "picture":  # ArmView's picture, but never for a frame that is already late
            if behind:
                self.dropped += self.count % self.every == 0  # a frame that would have had a picture
                self.count += 1
                return
            return super().draw(state, goals, overlay, world=world)
        self.count += 1
        if self._banner_shown:
            self.scene.banner, self._banner_shown = "", False
        if not self.scene.ready and self.count * self.design.preset.dt > READY_WITHIN and self.keys.sink.value:
            self.fall_back("this browser did not draw the scene")
            return
        if world is None:
            return
        if self.show_status and not behind and (self.count - 1) % self.text_every == 0:
            self.overlay_text.value = f"<small>{status_line(state, overlay)}</small>"
        pose = np.concatenate([world.joint_positions(), np.asarray(state, dtype=float)])
        if not self.carrier.due(self.count, pose):
            return
        if behind:
            self.dropped += 1
            return
        self._send(pose, self.carrier.rates())

    def _send(self, pose, rates) -> None:
        message = frame_message(self.count, pose[:6], pose[6:], rates[:6], rates[6:])
        self.scene.frame = message
        f = np.frombuffer(message, dtype="<f4").astype(float)  # predict from the float32 values the browser reads
        self.carrier.sent = (self.count, f[1:10], f[10:19])
        self.frames_drawn += 1

    def hold(self) -> None:
        """The trial ended or paused: send the pose at rest, so that the browser does not carry it on."""
        if self.mode != "3d" or self.carrier.last is None or self.carrier.at_rest():
            return  # nothing drawn yet, or that very pose went out at rest already
        self._send(self.carrier.last[1], np.zeros(9))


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

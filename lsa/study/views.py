"""The live views: the 2D workspace and the CR5 camera picture, and the goals' labels and legend.

Both views draw in the browser from few, small messages. The kernel sends a scene once, then now and then a
frame that the browser carries on at its rates (``Carrier``): a message costs ~0.6 kB of Jupyter headers
whatever it carries, so sending fewer of them is what keeps a student's page under 10 kB/s. The 2D workspace is
``plane2d.js`` (a plain canvas); the CR5 scene is ``lsa.study.arm3d`` (three.js), whose fallback is
``ArmView``'s TinyRenderer picture.

Keys go to whatever has the browser's focus, so each view carries a ``joystick.KeyCapture``: it takes the
keyboard when play starts, shows whether it has it, and keeps keys from reaching JupyterLab while it does.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import anywidget
import ipywidgets as w
import numpy as np
import traitlets

from lsa.data.protocol import goal_name
from lsa.study import joystick as js
from lsa.study.loop import FrameClock

GOAL_COLOURS = ("#6a4c93", "#1982c4", "#8ac926", "#ff924c")
PLANE_BUNDLE = Path(__file__).with_name("plane2d.js")


class Carrier:
    """Which control frames a view sends, when the browser carries the last frame sent on at its rates.

    A frame goes out at most every ``every``-th control frame and at the latest every ``keep``-th; in between,
    only once the browser's pose (the last frame carried on for at most ``horizon`` s) strays from the kernel's
    by ``tolerance`` (per value). ``due`` decides and records the frame just run; the view then sends it, or drops
    it (a late frame), and tells ``sent`` what the browser will read.
    """

    def __init__(self, dt: float, every: int, keep: int, horizon: float, tolerance):
        self.dt, self.every, self.keep, self.horizon = dt, every, keep, horizon
        self.tolerance = np.asarray(tolerance, dtype=float)
        self.reset()

    def reset(self) -> None:
        """A new trial: nothing run, nothing sent."""
        self.last = self.before = None  # (frame number, values) of the frame just run, and of the one before
        self.sent = None  # (frame number, values, rates) as the browser read them

    def due(self, number: int, values, keep: int | None = None) -> bool:
        """Whether frame ``number`` (pose ``values``) should go out; ``keep`` overrides how long the view may wait."""
        self.before, self.last = self.last, (number, values)
        if self.sent is None:
            return True
        since = number - self.sent[0]
        if since < self.every:
            return False
        return since >= (keep or self.keep) or not self.predicted(number, values)

    def predicted(self, number: int, values) -> bool:
        """Whether the browser, carrying the last frame sent on at its rates, still shows ``values``."""
        sent, pose, rates = self.sent
        ahead = min((number - sent) * self.dt, self.horizon)
        return bool((np.abs(pose + ahead * rates - values) < self.tolerance).all())

    def rates(self) -> np.ndarray:
        """The values' rates of change over the frame just run (zero after a gap: a new trial, a dropped frame)."""
        (number, values), before = self.last, self.before
        if before is not None and before[0] == number - 1:
            return (values - before[1]) / self.dt
        return np.zeros_like(values)

    def at_rest(self) -> bool:
        """Whether the frame just run went out at rest already (nothing more to send when a trial stops)."""
        return self.sent is not None and self.sent[0] == self.last[0] and not self.sent[2].any()


@cache
def _plane_bundle() -> str:
    return PLANE_BUNDLE.read_text(encoding="utf-8")


class PlaneScene(anywidget.AnyWidget):
    """The browser side of ``PlaneView``: ``scene`` once, ``frame`` (binary, 7 float32: number, trail, agent, x, y,
    vx, vy) when the agent strays from where the last one said it would be, ``overlay`` with a frame while the
    teaching overlay is on (binary, ``overlay_message``) and ``fan`` once (the candidates around the axis),
    ``trail`` (binary: trail, then x, y of each state) when a trial pauses or ends."""

    _esm = traitlets.Unicode().tag(sync=True)
    scene = traitlets.Dict().tag(sync=True)
    frame = traitlets.Bytes().tag(sync=True)
    overlay = traitlets.Bytes().tag(sync=True)
    fan = traitlets.Bytes().tag(sync=True)
    trail = traitlets.Bytes().tag(sync=True)

    def __init__(self, **kwargs):
        super().__init__(_esm=_plane_bundle(), **kwargs)


def plane_frame(number: int, trail: int, agent: bool, state, rates=None) -> bytes:
    """One 2D frame as sent: 7 little-endian float32 (frame number, trial's trail number, whether the agent is
    shown, its position in px and its velocity in px/s; zero, the default, at rest)."""
    return np.concatenate([[number, trail, float(agent)], state, np.zeros(2) if rates is None else rates]
                          ).astype("<f4").tobytes()


class PlaneView:
    """The 2D workspace at the world's pixel resolution (CSS scales it on screen), drawn in the browser.

    The browser draws the walls, goals and labels once, and the agent and its trail from the frames: one
    message every ``every``-th control frame at most, when the motion turns (``Carrier``, ``TOLERANCE`` px), and
    at least every ``KEEP``-th; the old ipycanvas view sent the whole picture, trail and all, every frame
    (135 kB/s). With the teaching overlay on, a frame and the overlay go at least every ``OVERLAY_EVERY``-th.
    Frames the clock reports as behind are dropped (``dropped``), never control periods.
    """

    every, KEEP, HORIZON, TOLERANCE = 2, 15, 0.6, 0.5
    OVERLAY_EVERY = 3  # the overlay's bars and numbers 10 times a second; its fan turns with the agent between

    def __init__(self, preset, width_px: int = 640, trail: int = 600):
        w_, h_ = (np.subtract(preset.workspace_hi, preset.workspace_lo)).astype(int)
        self.preset, self.trail_len = preset, trail
        height_px = int(width_px * h_ / w_)
        # canvas y grows downward: Goal 0 (upper) labelled above, the others below
        goals = [{"x": float(g[0]), "y": float(g[1]), "colour": GOAL_COLOURS[i % len(GOAL_COLOURS)],
                  "label": f"Goal {i}", "label_dy": -14 if i == 0 else 26} for i, g in enumerate(preset.goals_array())]
        scene = {"size": [int(w_), int(h_)], "css": [width_px, height_px], "goals": goals, "colours": GOAL_COLOURS,
                 "goal_radius": preset.goal_radius, "agent_radius": preset.agent_radius, "dt": preset.dt,
                 "horizon": self.HORIZON, "trail": trail}
        self.scene = PlaneScene(scene=scene, frame=plane_frame(0, 0, False, preset.start_array()),
                                layout={"width": f"{width_px}px", "height": f"{height_px}px"})
        self.carrier = Carrier(preset.dt, self.every, self.KEEP, self.HORIZON, self.TOLERANCE)
        self.trail: list[np.ndarray] = []
        self.trails = self.count = self.frames_drawn = self.dropped = 0
        self.keys = js.KeyCapture()
        self.widget = self.keys.overlay(self.scene)
        self.overlay_text = w.HTML(layout={"min_height": "1.5em", "width": f"{width_px}px"})

    def clear_trail(self):
        self.trail, self.count = [], 0
        self.trails += 1
        self.carrier.reset()

    def hold(self) -> None:
        """The trial ended or paused: the agent at rest, and the kernel's own trail, so that the picture now is
        exactly the kernel's."""
        if self.carrier.last is None:
            return
        with self.scene.hold_sync():  # one message
            if not self.carrier.at_rest():
                self._send(self.carrier.last[1], np.zeros(2))
            self.scene.trail = np.concatenate([[self.trails], np.ravel(self.trail)]).astype("<f4").tobytes()

    def captions(self) -> list:
        """Lines under the view: none, the canvas labels its goals itself."""
        return []

    def placeholder(self) -> None:
        """The layout before any trial: walls, goals and the start, no agent."""
        self.clear_trail()
        self.draw(self.preset.start_array(), self.preset.goals_array(), agent=False)

    def draw(self, state, goals, overlay: dict | None = None, world=None, agent: bool = True) -> None:
        state = np.asarray(state, dtype=float)
        self.count += 1
        if not agent:
            self.carrier.reset()
            self.scene.frame = plane_frame(self.count, self.trails, False, state)
            return
        self.trail.append(state)
        self.trail = self.trail[-self.trail_len:]
        if not self.carrier.due(self.count, state, keep=self.OVERLAY_EVERY if overlay is not None else None):
            return
        if FrameClock.behind_now():
            self.dropped += 1
            return
        with self.scene.hold_sync():  # the frame and its overlay in one message
            self._send(state, self.carrier.rates())
            if overlay is not None:
                self.scene.fan = np.asarray(overlay["local"], dtype="<f4").tobytes()  # sent when it changes only
                self.scene.overlay = overlay_message(overlay)
            else:
                self.scene.overlay = b""

    def _send(self, state, rates) -> None:
        message = plane_frame(self.count, self.trails, True, state, rates)
        self.scene.frame = message
        f = np.frombuffer(message, dtype="<f4").astype(float)  # predict from what the browser reads
        self.carrier.sent = (self.count, f[3:5], f[5:7])
        self.frames_drawn += 1


def overlay_message(o: dict) -> bytes:
    """The teaching overlay as the browser draws it, as little-endian float32: θ*, β, L(a_R), λ, a_R (2), the fan's
    kind and vector (2), then the belief per goal. The fan (Eq. 8's candidates) is the policy's fixed set ``local``
    turned onto the axis toward θ* (kind 1: the vector is that unit axis, and the browser turns ``fan`` by it), or
    the one landing move when θ* is in reach (kind 2: the vector is that move)."""
    cands, local = np.asarray(o["candidates"], dtype=float), np.asarray(o["local"], dtype=float)
    if len(cands) == 1:
        kind, vector = 2, cands[0]
    else:  # candidate = local @ [[ux, uy], [-uy, ux]]: as complex numbers, c = l · u
        k = int(np.argmax(np.abs(local).sum(axis=1)))
        u = complex(*cands[k]) / complex(*local[k])
        kind, vector = 1, (u.real, u.imag)
    head = [o["theta_star"], o["beta"], o["legibility"], o["lam"], *o["a_r"], kind, *vector]
    return np.concatenate([head, o["belief"]]).astype("<f4").tobytes()


class ArmView:
    """The CR5 scene through pybullet's TinyRenderer camera, as a JPEG image widget.

    Rendering costs ~21 ms at 480×360 here, so it runs every ``every``-th control
    frame (15 frames/s at 30 Hz control); the loop itself stays at 30 Hz. CSS shows
    the picture at ``width_px``. TinyRenderer draws no debug text, so the goal labels are
    written onto each picture here, and ``legend`` says under it which box is which.
    """

    every = 2

    def __init__(self, design, size=(480, 360), width_px: int = 640):
        self.design, self.size, self.count = design, size, 0
        height_px = int(width_px * size[1] / size[0])
        self.image = w.Image(format="jpeg", layout={"width": f"{width_px}px", "height": f"{height_px}px"})
        self.keys = js.KeyCapture()
        self.widget = self.keys.overlay(self.image)
        # as wide as the picture and never wider: a longer line would push the controls sideways
        self.overlay_text = w.HTML(layout={"min_height": "3em", "width": f"{width_px}px"})
        self.legend = w.HTML(goal_legend(design.name, len(design.preset.goals)), layout={"width": f"{width_px}px"})
        self.legend.add_class("lsa-goal-legend")
        self.frames_drawn = 0
        self.show_status = True  # the line under the view; an app that does not show ``overlay_text`` turns it off

    def clear_trail(self):
        self.count = 0

    def hold(self) -> None:
        """The trial ended or paused (the picture shows its last frame as it is)."""

    def captions(self) -> list:
        """Lines under the view: which box is which goal."""
        return [self.legend]

    def placeholder(self) -> None:
        """The scene at its start, labelled, with a caption (never a broken-image icon)."""
        world = self.design.make_world(self.design.preset)
        try:
            world.reset(seed=0)
            picture = self._picture(world)
        finally:
            world.close()
        _banner(picture, "The trial starts when you press Start trial.")
        self._show(picture)

    def _picture(self, world):
        from PIL import Image

        picture = Image.fromarray(world.render(*self.size))
        label_goals(picture, world.goal_box_pixels(*self.size))
        return picture

    def _show(self, picture) -> None:
        import io

        buf = io.BytesIO()
        picture.save(buf, format="JPEG", quality=80)
        self.image.value = buf.getvalue()

    def draw(self, state, goals, overlay: dict | None = None, world=None) -> None:
        self.count += 1
        if world is None or (self.count - 1) % self.every:
            return
        self._show(self._picture(world))
        self.frames_drawn += 1
        if not self.show_status:
            return
        s = np.asarray(state) * 1000
        text = f"tool point x {s[0]:.0f}, y {s[1]:.0f}, z {s[2]:.0f} mm"
        if overlay:
            beliefs = ", ".join(f"b(goal {i}) = {b:.2f}" for i, b in enumerate(overlay["belief"]))
            text += (f" · {beliefs} (robot's guess θ* = goal {overlay['theta_star']}) · β = {overlay['beta']:.2f}"
                     f" (your share) · L(a_R) = {overlay['legibility']:+.3f} nats")
        self.overlay_text.value = f"<small>{text}</small>"


def _font(size: int):
    from PIL import ImageFont

    return ImageFont.load_default(size=size)


def label_goals(picture, pixels) -> None:
    """Write "Goal i" beside each goal box of a camera picture, on a white tag with a leader line. The boxes
    stand a few pixels apart, so Goal 0 (the left one) is labelled to its left and the others to their right."""
    from PIL import ImageDraw

    draw, font = ImageDraw.Draw(picture), _font(max(12, picture.size[0] // 30))
    for i, (x, y) in enumerate(pixels):
        text = f"Goal {i}"
        left, top, right, bottom = draw.textbbox((0, 0), text, font=font)
        width, height = right - left, bottom - top
        tx = x - 28 - width if i == 0 else x + 28
        ty = y - 34 - height if i == 0 else y - 6
        draw.line([(x, y - 2), (tx + (width if i == 0 else 0), ty + height)], fill="#222", width=2)
        draw.rectangle([tx - 4, ty - 3, tx + width + 4, ty + height + 5], fill="#ffffff", outline="#222")
        draw.text((tx - left, ty - top), text, fill="#111", font=font)


def _banner(picture, text: str) -> None:
    from PIL import ImageDraw

    draw, font = ImageDraw.Draw(picture), _font(max(12, picture.size[0] // 30))
    draw.rectangle([0, 0, picture.size[0], picture.size[1] // 9], fill="#f2efe9")
    draw.text((12, 8), text, fill="#333", font=font)


def goal_legend(study: str, n_goals: int) -> str:
    """One caption line naming each goal as the instructions do, with a swatch of its colour."""
    colours = {"cr5": _study_box_colours(), "plane": GOAL_COLOURS}.get(study, GOAL_COLOURS)
    items = [f"<span style='display:inline-block;width:0.9em;height:0.9em;background:{colours[i % len(colours)]};"
             f"vertical-align:middle;border:1px solid #333'></span> {goal_name(study, i)}" for i in range(n_goals)]
    return "<div style='font-size:14px'>" + " &nbsp;·&nbsp; ".join(items) + "</div>"


def _study_box_colours() -> tuple[str, ...]:
    from lsa.sim.worlds.arm import STUDY_GOAL_COLOURS

    return tuple("#" + "".join(f"{round(c * 255):02x}" for c in rgba[:3]) for rgba in STUDY_GOAL_COLOURS)


def make_view(design):
    """The 2D canvas, or the CR5 scene drawn in the browser (``lsa.study.arm3d``; it falls back to ``ArmView``'s
    camera picture where the browser cannot draw it, or with ``LSA_ARM_VIEW=picture``)."""
    if design.preset.dim == 2:
        return PlaneView(design.preset)
    from lsa.study.arm3d import Arm3DView

    return Arm3DView(design)



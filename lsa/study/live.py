"""Live play in JupyterLab: a 30 Hz loop that never blocks the kernel, a canvas view, apps.

The loop is an asyncio task on the kernel's event loop. A ``while`` loop in a
cell would block the kernel, so widget messages (stick, keys, clicks) would never
arrive. Each frame simulates exactly one control period whatever the wall clock
says: a late frame is logged as ``lateness`` and never stretches Δt.

Headless runs (nbconvert, nbval, ``make reproduce``; ``LSA_HEADLESS=1``) have no
frontend, so no widget can move. There the same apps run their stand-in
participant synchronously and log to a temporary folder, not ``data/raw``.
"""

from __future__ import annotations

import asyncio
import os
import tempfile
from pathlib import Path

import ipywidgets as w
import numpy as np
from ipycanvas import Canvas, hold_canvas

from lsa.core.assist import SharedAutonomy
from lsa.data import paths
from lsa.data.protocol import Participant
from lsa.sim.trial import Trial
from lsa.study import joystick as js
from lsa.study.session import StudyDesign, StudySession, run_session

GOAL_COLOURS = ("#6a4c93", "#1982c4", "#8ac926", "#ff924c")


def headless() -> bool:
    """True under nbconvert/nbval/make (``LSA_HEADLESS=1``): no frontend to drive widgets."""
    return os.environ.get("LSA_HEADLESS", "") == "1"


def log_root() -> Path:
    """Where live sessions log: ``$LSA_LOG_ROOT`` if set, a fresh temporary folder when
    headless, else ``data/raw``."""
    if os.environ.get("LSA_LOG_ROOT"):
        return Path(os.environ["LSA_LOG_ROOT"])
    if headless():
        return Path(tempfile.mkdtemp(prefix="lsa-headless-logs-"))
    return paths.ROOT / "data" / "raw"


def describe_state(state) -> str:
    """The agent's position for a status line: px in 2D, mm for the arm's tool point."""
    s = np.asarray(state, dtype=float)
    if s.shape[0] == 2:
        return f"x {s[0]:.1f} px, y {s[1]:.1f} px"
    return "tool " + ", ".join(f"{a} {v * 1000:.0f}" for a, v in zip("xyz", s, strict=True)) + " mm"


class FrameClock:
    """Fixed-rate frames for asyncio code: ``async for lateness in clock.frames(): ...``.

    Each frame yields how late it started (s). Waiting happens in ``asyncio.sleep``,
    so the kernel keeps handling widget messages between frames.
    """

    def __init__(self, period: float):
        self.period = period
        self.starts: list[float] = []
        self.deadline = 0.0

    def restart(self) -> None:
        """Start timing afresh (after a pause, which is not a late frame)."""
        self.deadline = asyncio.get_event_loop().time()
        self.starts = []

    async def frames(self):
        loop = asyncio.get_event_loop()
        self.restart()
        while True:
            now = loop.time()
            self.starts.append(now)
            yield max(0.0, now - self.deadline)
            self.deadline += self.period
            if loop.time() - self.deadline > 0.5:  # far behind (tab asleep): resynchronise, no burst
                self.deadline = loop.time()
            await asyncio.sleep(max(0.0, self.deadline - loop.time()))

    def measured_rate(self) -> float:
        """Frames per second since the last restart (0 before two frames)."""
        t = self.starts
        return (len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 and t[-1] > t[0] else 0.0


class PlaneView:
    """Draws the 2D workspace at the world's pixel resolution; CSS scales it on screen."""

    every = 1  # draw every control frame

    def __init__(self, preset, width_px: int = 640, trail: int = 600):
        w_, h_ = (np.subtract(preset.workspace_hi, preset.workspace_lo)).astype(int)
        self.preset, self.trail_len = preset, trail
        self.canvas = Canvas(width=int(w_), height=int(h_),
                             layout={"width": f"{width_px}px", "height": f"{int(width_px * h_ / w_)}px"})
        self.trail: list[np.ndarray] = []
        self.widget = self.focus = self.canvas
        self.overlay_text = w.HTML()

    def clear_trail(self):
        self.trail = []

    def draw(self, state, goals, overlay: dict | None = None, world=None) -> None:
        c, p = self.canvas, self.preset
        self.trail.append(np.asarray(state, dtype=float))
        self.trail = self.trail[-self.trail_len:]
        with hold_canvas(c):
            c.clear()
            c.fill_style = "#fbfbf8"
            c.fill_rect(0, 0, c.width, c.height)
            c.stroke_style, c.line_width = "#3d3d3d", 4
            c.stroke_rect(0, 0, c.width, c.height)
            for i, g in enumerate(goals):
                c.fill_style = GOAL_COLOURS[i % len(GOAL_COLOURS)]
                c.global_alpha = 0.35
                c.fill_circle(float(g[0]), float(g[1]), p.goal_radius)
                c.global_alpha = 1.0
                c.font, c.fill_style = "16px sans-serif", "#222"
                c.fill_text(f"Goal {i}", float(g[0]) + 24, float(g[1]) + (-14 if i == 0 else 26))
            if len(self.trail) > 1:
                c.stroke_style, c.line_width = "#9aa5ad", 2
                c.stroke_lines(np.array(self.trail))
            if overlay:
                self._overlay(overlay, state)
            c.fill_style = "#d1495b"
            c.fill_circle(float(state[0]), float(state[1]), p.agent_radius)

    def _overlay(self, o: dict, state) -> None:
        """Teaching overlay: belief bars, β, candidate fan, L of the chosen action."""
        c = self.canvas
        for i, b in enumerate(o["belief"]):
            c.fill_style = GOAL_COLOURS[i % len(GOAL_COLOURS)]
            c.fill_rect(20, 20 + 26 * i, 200 * float(b), 18)
            c.fill_style = "#222"
            c.font = "14px sans-serif"
            c.fill_text(f"b(goal {i}) = {float(b):.2f}", 230, 34 + 26 * i)
        c.fill_text(f"β = {o['beta']:.2f} (user share)   L(a_R) = {o['legibility']:+.3f} nats   λ = {o['lam']:g}",
                    20, 40 + 26 * len(o["belief"]))
        if "candidates" in o:
            c.stroke_style, c.line_width = "#edae49", 1
            for a in o["candidates"]:
                tip = state + 1.2 * a
                c.stroke_line(float(state[0]), float(state[1]), float(tip[0]), float(tip[1]))
            tip = state + 1.6 * o["a_r"]
            c.stroke_style, c.line_width = "#00798c", 3
            c.stroke_line(float(state[0]), float(state[1]), float(tip[0]), float(tip[1]))


class ArmView:
    """The CR5 scene through pybullet's TinyRenderer camera, as a JPEG image widget.

    Rendering costs ~7 ms at 320×240 here, so it runs every ``every``-th control
    frame (15 frames/s at 30 Hz control); the loop itself stays at 30 Hz.
    """

    every = 2

    def __init__(self, preset, size=(400, 300)):
        self.size, self.count = size, 0
        self.widget = self.focus = w.Image(format="jpeg", layout={"width": f"{size[0]}px"})
        self.overlay_text = w.HTML()
        self.frames_drawn = 0

    def clear_trail(self):
        self.count = 0

    def draw(self, state, goals, overlay: dict | None = None, world=None) -> None:
        import io

        from PIL import Image

        self.count += 1
        if world is None or (self.count - 1) % self.every:
            return
        buf = io.BytesIO()
        Image.fromarray(world.render(*self.size)).save(buf, format="JPEG", quality=80)
        self.widget.value = buf.getvalue()
        self.frames_drawn += 1
        s = np.asarray(state) * 1000
        text = f"tool point x {s[0]:.0f}, y {s[1]:.0f}, z {s[2]:.0f} mm"
        if overlay:
            beliefs = ", ".join(f"b(goal {i}) = {b:.2f}" for i, b in enumerate(overlay["belief"]))
            text += f" · {beliefs} · β = {overlay['beta']:.2f} · L(a_R) = {overlay['legibility']:+.3f}"
        self.overlay_text.value = f"<small>{text}</small>"


def make_view(preset):
    return PlaneView(preset) if preset.dim == 2 else ArmView(preset)


def input_joystick(dim: int = 2, keyboard_source=None):
    """Gamepad, keyboard (over ``keyboard_source``) and on-screen pads, all live at once.
    Returns (joystick, widgets to display)."""
    if dim == 2:
        pad = js.PadJoystick()
        gamepad = js.GamepadJoystick()
        keys = js.KeyboardJoystick(keyboard_source if keyboard_source is not None else pad.canvas)
        help_text = w.HTML("<small>Controller: left stick (press a button once so the browser sees it). "
                           "Keyboard: arrows or WASD with the pointer over the view. Or drag the pad.</small>")
        return js.AnyJoystick([gamepad, keys, pad]), [gamepad.controller, pad.canvas, help_text]
    plane_pad, height_pad = js.PadJoystick(), js.PadJoystick(size=100)
    gamepad = js.GamepadJoystick(axes=js.GamepadJoystick.ARM_AXES, signs=js.GamepadJoystick.ARM_SIGNS)
    keys = js.KeyboardJoystick(keyboard_source if keyboard_source is not None else plane_pad.canvas,
                               keys=js.KeyboardJoystick.KEYS_ARM)
    # pad up = away from the robot (+x), pad right = -y; the second pad's vertical = height
    on_plane = js.MappedJoystick(plane_pad, [[0, -1], [-1, 0], [0, 0]])
    on_height = js.MappedJoystick(height_pad, [[0, 0], [0, 0], [0, -1]])
    help_text = w.HTML("<small>Controller: left stick moves over the table, right stick up/down the height. "
                       "Keyboard (pointer over the view): arrows over the table, W/S height. "
                       "Or drag the pads (left: table plane, right: height).</small>")
    return (js.AnyJoystick([gamepad, keys, on_plane, on_height]),
            [gamepad.controller, w.HBox([plane_pad.canvas, height_pad.canvas]), help_text])


class PlayApp:
    """Free play on the 2D layout with an optional teaching overlay (off by default).

    ``stand_in`` is the joystick used when headless (no frontend); by default a
    scripted stick pushing straight at the goal.
    """

    def __init__(self, design: StudyDesign, lam: float = 5.0, goal: int = 1, overlay: bool = False,
                 stand_in: js.Joystick | None = None, seconds: float = 8.0):
        self.design, self.preset = design, design.preset
        self.view = make_view(self.preset)
        self.joystick, input_widgets = input_joystick(self.preset.dim, keyboard_source=self.view.focus)
        self.stand_in = stand_in or js.toward_goal()
        self.headless_seconds = seconds
        self.lam = w.Dropdown(options=[(f"λ = {v:g}", v) for v in self.preset.lambdas], value=lam,
                              description="condition")
        self.goal = w.Dropdown(options=list(range(len(self.preset.goals))), value=goal, description="goal")
        self.overlay = w.Checkbox(value=overlay, description="teaching overlay (belief, β, fan)")
        self.button = w.ToggleButton(description="Start", icon="play")
        self.status = w.HTML()
        self.button.observe(self._toggle, "value")
        self.clock = FrameClock(self.preset.dt)
        self.task: asyncio.Task | None = None
        self.trial: Trial | None = None
        # the view's column keeps its full width; the controls take what is left
        view_column = w.VBox([self.view.widget, self.view.overlay_text], layout={"flex": "0 0 auto"})
        self.widget = w.HBox([view_column, w.VBox([self.lam, self.goal, self.overlay, self.button, self.status,
                                                   *input_widgets])])
        # stable names for browser tests and custom styling
        for widget, name in ((self.view.widget, "lsa-play-view"), (self.button, "lsa-play-start"),
                             (self.status, "lsa-play-status")):
            widget.add_class(name)
        self._new_trial()

    def _new_trial(self):
        system = SharedAutonomy.from_preset(self.preset, lam=self.lam.value)
        self.trial = Trial(self.design.make_world(self.preset), system, true_goal=self.goal.value)
        self.view.clear_trail()
        self.view.draw(self.trial.state, system.goals, world=self.trial.world)

    def _toggle(self, change):
        if change["new"]:
            self.start()
        else:
            self.stop()

    def stop(self):
        if self.task is not None and not self.task.done():
            self.task.cancel()
        self.button.description, self.button.icon = "Start", "play"

    def start(self):
        """Start a new run: an asyncio task live, or the stand-in synchronously when headless."""
        self._new_trial()
        if headless():
            while not self.trial.done and self.trial.time < self.headless_seconds - 1e-9:
                self._tick(0.0, self.stand_in)
            return self.trial
        self.button.description, self.button.icon = "Stop", "stop"
        if self.task is not None and not self.task.done():
            self.task.cancel()
        self.task = asyncio.get_event_loop().create_task(self._run())
        return self.trial

    async def _run(self):
        async for lateness in self.clock.frames():
            if not self._tick(lateness):
                break

    def _tick(self, lateness: float, stick: js.Joystick | None = None) -> bool:
        trial = self.trial
        rec = trial.step((stick or self.joystick).velocity(self.preset.vmax, trial), lateness)
        overlay = None
        if self.overlay.value:
            ev = rec.evaluation  # the candidates this step's a_R was chosen from
            overlay = {"belief": rec.belief, "beta": rec.beta, "legibility": rec.legibility,
                       "lam": self.lam.value, "candidates": ev.candidates, "a_r": ev.action}
        self.view.draw(trial.state, trial.system.goals, overlay, world=trial.world)
        rate = self.clock.measured_rate()
        self.status.value = (f"t = {trial.time:5.2f} s · {describe_state(trial.state)} · {rate:4.1f} frames/s · "
                             f"{'reached the goal' if trial.reached else 'running'}")
        if trial.done:
            self.button.value = False
        return not trial.done

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)


class StudyApp:
    """Runs a participant through a study design: ID entry, instructions, trials,
    midpoint questions, ratings; each trial logged when it ends. No overlay, ever:
    participants never see λ or the belief.

    ``stand_in`` answers everything when headless (no frontend).
    """

    def __init__(self, design: StudyDesign, root=None, stand_in: Participant | None = None,
                 per_condition: int = 5):
        self.design, self.preset = design, design.preset
        self.root = Path(root) if root is not None else log_root()
        self.stand_in, self.per_condition = stand_in, per_condition
        self.view = make_view(self.preset)
        self.joystick, input_widgets = input_joystick(self.preset.dim, keyboard_source=self.view.focus)
        self.participant = w.Text(description="participant ID", placeholder="e.g. P07 (no names)")
        self.resume = w.Checkbox(description="resume this participant")
        self.begin = w.Button(description="Begin session", button_style="primary")
        self.message = w.HTML()
        self.go = w.Button(description="Start trial", icon="play", layout={"display": "none"})
        self.q_understood = w.ToggleButtons(options=[("Yes", True), ("No", False)], value=None,
                                            description="Did the robot understand your intention?",
                                            style={"description_width": "initial"})
        self.q_goal = w.ToggleButtons(options=[(f"Goal {i}", i) for i in range(len(self.preset.goals))],
                                      value=None, description="What goal did the robot infer?",
                                      style={"description_width": "initial"})
        self.q_submit = w.Button(description="Continue", button_style="success")
        self.questions = w.VBox([self.q_understood, self.q_goal, self.q_submit], layout={"display": "none"})
        self.r_intuitive = w.IntSlider(5, 1, 10, description="How intuitive was the robot's behavior?",
                                       style={"description_width": "initial"})
        self.r_collab = w.IntSlider(5, 1, 10, description="How well did you collaborate with the robot?",
                                    style={"description_width": "initial"})
        self.r_submit = w.Button(description="Submit ratings", button_style="success")
        self.ratings = w.VBox([self.r_intuitive, self.r_collab, self.r_submit], layout={"display": "none"})
        self.begin.on_click(lambda _: self.start(self.participant.value.strip(), resume=self.resume.value))
        self.widget = w.VBox([w.HBox([self.participant, self.resume, self.begin]), self.message,
                              w.HBox([self.view.widget, w.VBox([self.go, self.questions, self.ratings,
                                                                 *input_widgets])])])
        for widget, name in ((self.view.widget, "lsa-study-view"), (self.participant, "lsa-study-id"),
                             (self.begin, "lsa-study-begin"), (self.go, "lsa-study-go"),
                             (self.message, "lsa-study-message"), (self.q_understood, "lsa-q-understood"),
                             (self.q_goal, "lsa-q-goal"), (self.q_submit, "lsa-q-submit")):
            widget.add_class(name)
        self.session: StudySession | None = None
        self.task: asyncio.Task | None = None
        self.clock = FrameClock(self.preset.dt)
        self.frame_rates: list[float] = []

    def start(self, participant: str, resume: bool = False, seed: int | None = None):
        """Open the participant's session (an error message if the ID is taken) and run it."""
        if self.session is not None:  # free the previous participant's folder (it holds a writer lock)
            self.session.close()
        try:
            self.session = StudySession(self.design, self.root, participant, seed=seed, resume=resume,
                                        synthetic=headless(), per_condition=self.per_condition)
        except ValueError as exc:
            self.message.value = f"<b style='color:#b00'>{exc}</b>"
            if headless():
                raise
            return None
        self.message.value = f"Logging to <code>{self.session.logger.folder}</code>"
        if headless():
            if self.stand_in is None:
                raise RuntimeError("headless: give StudyApp a stand_in participant")
            return run_session(self.session, self.stand_in)
        self.task = asyncio.get_event_loop().create_task(self._run())
        return self.task

    @staticmethod
    def _show(box, shown: bool):
        box.layout.display = None if shown else "none"

    async def _click(self, button: w.Button):
        future = asyncio.get_event_loop().create_future()

        def done(_):
            if not future.done():
                future.set_result(True)

        button.on_click(done)
        try:
            await future
        finally:
            button.on_click(done, remove=True)

    async def _run(self):
        session = self.session
        while not session.finished:
            self.message.value = session.instructions()
            self._show(self.go, True)
            await self._click(self.go)
            self._show(self.go, False)
            trial = session.begin_trial()
            self.view.clear_trail()
            await self._play(session, trial)
            if session.spec.rate:
                self.message.value = "Please rate this trial."
                self._show(self.ratings, True)
                await self._click(self.r_submit)
                session.rate(self.r_intuitive.value, self.r_collab.value)
                self._show(self.ratings, False)
            path = session.finish_trial()
            self.message.value = f"Saved {path.name}."
        self.message.value = f"Session complete: {len(session.specs)} trials in {session.logger.folder}"

    async def _play(self, session: StudySession, trial: Trial):
        async for lateness in self.clock.frames():
            event = session.tick(self.joystick.velocity(self.preset.vmax, trial), lateness)
            self.view.draw(trial.state, trial.system.goals, world=trial.world)
            if event == "pause":
                self.frame_rates.append(self.clock.measured_rate())
                await self._ask(session)
                self.clock.restart()
            elif event == "ended":
                break
        self.frame_rates.append(self.clock.measured_rate())

    async def _ask(self, session: StudySession):
        self.message.value = "Paused: please answer."
        self.q_understood.value = self.q_goal.value = None
        self._show(self.questions, True)
        while self.q_understood.value is None or self.q_goal.value is None:
            await self._click(self.q_submit)
        session.answer(self.q_understood.value, self.q_goal.value)
        self._show(self.questions, False)
        self.message.value = session.instructions()

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)

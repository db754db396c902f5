"""The live apps: free play (``PlayApp``, notebooks 03 and 04), the participant's study (``StudyApp``, Voilà
and the notebooks) and the input wiring they share.

Both run on ``lsa.study.loop``'s frame clock and draw through ``lsa.study.views``; ``LiveApp`` is their common
setup (the view, the joysticks on it, the clock). Headless (``lsa.study.loop.headless``), the same apps run
their stand-in participant synchronously.
"""

from __future__ import annotations

import asyncio
import html
from pathlib import Path

import ipywidgets as w
import numpy as np

from lsa.core.assist import SharedAutonomy
from lsa.data import logs, settings
from lsa.data.protocol import Participant, goal_name
from lsa.sim.trial import Trial
from lsa.study import joystick as js
from lsa.study.download import ExportButton
from lsa.study.loop import FrameClock, headless, log_root
from lsa.study.session import (
    RATING_RANGE,
    StudyDesign,
    StudySession,
    has_resume_code,
    issue_resume_code,
    resume_code_matches,
    run_session,
)
from lsa.study.views import make_view


class _Refused(Exception):
    """An ID the participant app will not open; its text is the message the participant reads."""


def describe_state(state) -> str:
    """The agent's position for a status line: px in 2D, mm for the arm's tool point."""
    s = np.asarray(state, dtype=float)
    if s.shape[0] == 2:
        return f"x {s[0]:.1f} px, y {s[1]:.1f} px"
    return "tool " + ", ".join(f"{a} {v * 1000:.0f}" for a, v in zip("xyz", s, strict=True)) + " mm"


def _gamepad_line(gamepad: js.GamepadJoystick) -> w.HTML:
    """One line that appears only once a game controller is connected (keyboard users see nothing)."""
    line = w.HTML()

    def show(_=None):
        line.value = "<small>Game controller connected: its stick steers too.</small>" \
            if gamepad.controller.connected else ""

    gamepad.controller.observe(show, "connected")
    show()
    return line


HELP_STYLE = "<div style='max-width:30em;font-size:12px;line-height:1.35;color:#333'>"


def input_joystick(dim: int, keys: js.KeyCapture):
    """Gamepad, keyboard (through the view's ``keys``) and on-screen pads, all live at once.
    Returns (joystick, widgets to display). The gamepad's own widget is not shown: the
    browser polls it anyway, and its "Connect gamepad" prompt would puzzle keyboard users."""
    if dim == 2:
        pad = js.PadJoystick()
        gamepad = js.GamepadJoystick()
        keyboard = js.KeyboardJoystick(keys)
        help_text = w.HTML(f"{HELP_STYLE}Keyboard: arrows or WASD while the view has the keyboard (its frame turns "
                           "green; click the view to give it back). Or drag the pad, or use a game controller's "
                           "left stick.</div>")
        return js.AnyJoystick([gamepad, keyboard, pad]), [pad.canvas, help_text, _gamepad_line(gamepad)]
    plane_pad, height_pad = js.PadJoystick(), js.PadJoystick(size=100)
    gamepad = js.GamepadJoystick(axes=js.GamepadJoystick.ARM_AXES, signs=js.GamepadJoystick.ARM_SIGNS)
    keyboard = js.KeyboardJoystick(keys, keys=js.KeyboardJoystick.KEYS_ARM)
    # as on screen: pad right = +x (right in the picture), pad up = +y (away from you); second pad = height
    on_plane = js.MappedJoystick(plane_pad, [[1, 0], [0, -1], [0, 0]])
    on_height = js.MappedJoystick(height_pad, [[0, 0], [0, 0], [0, -1]])
    help_text = w.HTML(f"{HELP_STYLE}Keyboard, while the view has it (green frame): arrows move the tool over the "
                       "table as in the picture (right, left, away from you, toward you), W/S raise and lower "
                       "it. Or drag the pads (left: over the table, right: height), or use a game controller "
                       "(left stick over the table, right stick height).</div>")
    return (js.AnyJoystick([gamepad, keyboard, on_plane, on_height]),
            [w.HBox([plane_pad.canvas, height_pad.canvas], layout={"flex_flow": "row wrap"}),  # a narrow column
             help_text, _gamepad_line(gamepad)])


WIDE = {"description_width": "initial"}
STATUS_EVERY = 15  # free play's status line twice a second (at 30 Hz control; ~0.85 kB a message), and at the end


def free_play_help(dim: int) -> str:
    """What free play shows and what the robot does, in the app itself."""
    unit = "px" if dim == 2 else "mm"
    return (
        "<div style='max-width:34em;font-size:13px;line-height:1.35'>"
        "<b>How it works.</b> <i>Your goal</i> is where you mean to go: the trial ends when you reach it. "
        "The robot is <b>not told</b> your goal; it guesses from how you steer (50/50 at first, and on a tie it "
        "picks Goal 0). While you steer, the motion is a blend of your input and the robot's. "
        "<b>Let go and the robot takes over</b>: it drives on its own to the goal it currently believes in, "
        "which may not be yours.<br>"
        "<b>The overlay</b> (teaching only; study participants never see it): b(goal i) is the robot's "
        "belief that you want goal i; θ* its current guess; β your share of control (1 = all yours); "
        "the yellow fan the directions it considered, teal the one it chose; L(a_R) how clearly that motion "
        f"points to θ* rather than the other goal (nats); λ how much it values that clarity. Lengths in {unit}."
        "</div>")


class LiveApp:
    """What both live apps set up: the study's view, every input on it (``input_joystick``: its widgets in
    ``input_widgets``), the frame clock, and the asyncio task that plays."""

    def __init__(self, design: StudyDesign):
        self.design, self.preset = design, design.preset
        self.view = make_view(design)
        self.joystick, self.input_widgets = input_joystick(self.preset.dim, self.view.keys)
        self.clock = FrameClock(self.preset.dt)
        self.task: asyncio.Task | None = None

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)


class PlayApp(LiveApp):
    """Free play on a study's layout with an optional teaching overlay (off by default).

    ``stand_in`` is the joystick used when headless (no frontend); by default a
    scripted stick pushing straight at the goal.
    """

    def __init__(self, design: StudyDesign, lam: float = 5.0, goal: int = 1, overlay: bool = False,
                 stand_in: js.Joystick | None = None, seconds: float = 8.0):
        super().__init__(design)
        self.stand_in = stand_in or js.toward_goal()
        self.headless_seconds = seconds
        self.lam = w.Dropdown(options=[(f"λ = {v:g}", v) for v in self.preset.lambdas], value=lam,
                              description="robot's λ", style=WIDE, layout={"width": "auto"})
        self.goal = w.Dropdown(options=[(goal_name(design.name, i), i) for i in range(len(self.preset.goals))],
                               value=goal,
                               description="your goal (the robot is not told)", style=WIDE,
                               layout={"width": "auto"})
        self.overlay = w.Checkbox(value=overlay, description="teaching overlay (belief, β, choices)",
                                  indent=False, layout={"width": "auto"})
        self.button = w.ToggleButton(description="Start", icon="play")
        self.status = w.HTML(layout={"min_height": "4.5em"})
        self.button.observe(self._toggle, "value")
        self.trial: Trial | None = None
        # the view's column keeps its full width; the controls take what is left
        view_column = w.VBox([self.view.widget, *self.view.captions(), self.view.overlay_text],
                             layout={"flex": "0 0 auto"})
        controls = w.VBox([self.lam, self.goal, self.overlay, self.button, self.status, *self.input_widgets],
                          layout={"flex": "1 1 auto", "min_width": "22em"})
        self.widget = w.VBox([w.HBox([view_column, controls], layout={"flex_flow": "row wrap"}),
                              w.HTML(free_play_help(self.preset.dim))])
        # stable names for browser tests and custom styling
        for widget, name in ((self.view.widget, "lsa-play-view"), (self.button, "lsa-play-start"),
                             (self.status, "lsa-play-status")):
            widget.add_class(name)
        self._new_trial()

    def _new_trial(self):
        self._ticks = 0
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
        self.view.keys.take_focus()  # the Start button has the focus now; the keys belong to the view
        if self.task is not None and not self.task.done():
            self.task.cancel()
        self.task = asyncio.get_event_loop().create_task(self._run())
        return self.trial

    async def _run(self):
        try:
            async for lateness in self.clock.frames():
                if not self._tick(lateness):
                    break
        finally:
            self.view.hold()

    def _tick(self, lateness: float, stick: js.Joystick | None = None) -> bool:
        trial = self.trial
        rec = trial.step((stick or self.joystick).velocity(self.preset.vmax, trial), lateness)
        overlay = None
        if self.overlay.value:
            ev = rec.evaluation  # the candidates this step's a_R was chosen from
            overlay = {"belief": rec.belief, "beta": rec.beta, "legibility": rec.legibility, "theta_star": rec.theta_star,
                       "lam": self.lam.value, "candidates": ev.candidates, "a_r": ev.action,
                       "local": trial.system.policy.local_candidates}
        self.view.draw(trial.state, trial.system.goals, overlay, world=trial.world)
        self._ticks += 1
        if not trial.done and self._ticks % STATUS_EVERY != 1:  # the text changes each frame: not sent each frame
            return True
        rate = self.clock.measured_rate()
        if trial.done:
            who = "reached your goal" if trial.reached else "time is up"
        elif not rec.updated:
            who = "stick released: the robot drives alone" + (f", toward Goal {rec.theta_star}" if overlay else "")
        else:
            who = "you steer, the robot blends in" + (f" (your share β = {rec.beta:.2f})" if overlay else "")
        keys = "keyboard: the view has it" if self.view.keys.focused else "keyboard: not on the view (click it)"
        self.status.value = (f"t = {trial.time:5.2f} s · {describe_state(trial.state)} · {rate:4.1f} frames/s<br>"
                             f"<b>{who}</b><br><small>{keys}</small>")
        if trial.done:
            self.button.value = False
        return not trial.done


ANSWER_FIRST = "Please answer both questions, then press Continue."
RATE_FIRST = "Please give both ratings first: move each slider (drag it, or click it and use the arrow keys)."
QUESTION = "<div style='font-size:14px;margin:0.4em 0 0.2em 0'><b>{}</b></div>"


class Rating:
    """One 1–10 rating as a participant gives it: the question on its own line, a slider across the full width
    with both ends labelled, and no answer until the participant moves the slider (mouse or arrow keys) or
    confirms where it starts with its button. So an untouched default can never be submitted as a rating."""

    def __init__(self, question: str, low: str, high: str, name: str, on_answer=None):
        lo, hi = RATING_RANGE
        self.on_answer = on_answer
        self.start = (lo + hi) // 2
        self.slider = w.IntSlider(self.start, lo, hi, readout=False, continuous_update=True,
                                  layout={"width": "100%"})
        self.keep = w.Button(description=f"{self.start} is my answer", layout={"width": "max-content"})
        self.readout = w.HTML()
        self.answered, self._quiet = False, False
        self.slider.observe(self._moved, "value")
        self.keep.on_click(lambda _: self._set())
        # the ends' labels above the track's ends, so that the track keeps the full width in a narrow column
        ends = w.HBox([w.HTML(f"<small>← {lo} = {low}</small>"), w.HTML(f"<small>{hi} = {high} →</small>")],
                      layout={"width": "100%", "justify_content": "space-between"})
        self.widget = w.VBox([w.HTML(QUESTION.format(question)), ends, self.slider,
                              w.HBox([self.readout, self.keep], layout={"align_items": "center", "flex_flow": "row wrap"})],
                             layout={"width": "100%"})
        self.widget.add_class(name)
        self.reset()

    @property
    def value(self) -> int | None:
        """The rating given, or None while the participant has not given one."""
        return int(self.slider.value) if self.answered else None

    def reset(self) -> None:
        self._quiet = True  # putting the handle back is not an answer
        self.slider.value = self.start
        self._quiet = False
        self.answered = False
        self._render()

    def _moved(self, _) -> None:
        if not self._quiet:
            self._set()

    def _set(self) -> None:
        self.answered = True
        self._render()
        if self.on_answer is not None:
            self.on_answer()

    def _render(self) -> None:
        self.keep.layout.display = "none" if self.answered else None
        self.readout.value = (f"Your rating: <b>{self.slider.value}</b>" if self.answered else
                              "<span style='color:#b00'>Not rated yet</span>: drag the slider, or click it and "
                              "use the arrow keys;&nbsp;")


class StudyApp(LiveApp):
    """Runs a participant through a study design: ID entry, instructions, trials,
    midpoint questions, ratings; each trial logged when it ends. No overlay, ever:
    participants never see λ or the belief.

    Each new participant is shown a resume code when their session starts (only its salted hash is kept, in
    their folder: ``lsa.study.session.issue_resume_code``); opening an ID that already has a session needs
    that code, so nobody at the app can open, extend or export someone else's session.

    ``stand_in`` answers everything when headless (no frontend). ``buttons`` is the
    row beside the ID; other tools may add theirs to it.
    """

    def __init__(self, design: StudyDesign, root=None, stand_in: Participant | None = None,
                 per_condition: int = 5):
        super().__init__(design)
        self.root = Path(root) if root is not None else log_root()
        self.stand_in, self.per_condition = stand_in, per_condition
        self.view.show_status = False  # a participant sees no status line (nor is it sent)
        self.view.placeholder()
        self.participant = w.Text(description="Participant ID", placeholder="e.g. P07 (no names)", style=WIDE)
        self.resume = w.Checkbox(description="resume this participant (continue an ID that has trials)",
                                 indent=False, layout={"width": "auto"})
        self.code = w.Password(description="its resume code", placeholder="e.g. ABCD-EFGH", style=WIDE,
                               layout={"width": "18em", "display": "none"})
        self.resume.observe(lambda change: self._show(self.code, change["new"]), "value")
        self.begin = w.Button(description="Begin session", button_style="primary")
        self.buttons = w.HBox([self.begin])
        self.message = w.HTML(layout={"min_height": "1.6em", "max_width": "660px"})  # wraps over the view, not wider
        self.saved = w.HTML(layout={"min_height": "1.4em"})
        self.code_line = w.HTML()
        self.go = w.Button(description="Start trial", icon="play", button_style="primary",
                           layout={"display": "none"})
        goals = [(f"Goal {i}", i) for i in range(len(self.preset.goals))]
        narrow = {"button_width": "6.5em"}  # two answers side by side in a laptop's narrow column
        self.q_understood = w.ToggleButtons(options=[("Yes", True), ("No", False)], value=None, style=narrow)
        self.q_goal = w.ToggleButtons(options=goals, value=None, style=narrow)
        self.q_submit = w.Button(description="Continue", button_style="success", disabled=True,
                                 tooltip=ANSWER_FIRST)
        self.q_hint = w.HTML(f"<small>{ANSWER_FIRST}</small>")
        for question in (self.q_understood, self.q_goal):
            question.observe(self._answered, "value")
        # each question on its own line above its buttons: a label beside them was cut off on a laptop
        self.questions = w.VBox([w.HTML(QUESTION.format("Did the robot understand your intention?")),
                                 self.q_understood, w.HTML(QUESTION.format("What goal did the robot infer?")),
                                 self.q_goal, w.HBox([self.q_submit, self.q_hint], layout={"flex_flow": "row wrap"})],
                                layout={"display": "none"})
        self.r_intuitive = Rating("How intuitive was the robot's behavior?", "not at all", "very",
                                  "lsa-r-intuitive", on_answer=self._rated)
        self.r_collab = Rating("How well did you collaborate with the robot?", "very poorly", "very well",
                               "lsa-r-collab", on_answer=self._rated)
        self.r_submit = w.Button(description="Submit ratings", button_style="success")
        self.r_hint = w.HTML()
        self.ratings = w.VBox([self.r_intuitive.widget, self.r_collab.widget,
                               w.HBox([self.r_submit, self.r_hint], layout={"flex_flow": "row wrap"})],
                              layout={"display": "none", "width": "100%"})
        self.begin.on_click(lambda _: self.start(self.participant.value.strip(), resume=self.resume.value,
                                                 code=self.code.value))
        self.form = w.HBox([self.participant, self.resume, self.code, self.buttons],
                           layout={"flex_flow": "row wrap", "align_items": "center"})
        self.export = ExportButton(self._own_session)
        # The controls take the width left beside the view (a notebook with its file browser open on a 1280 px
        # laptop leaves ~14em), and wrap under it only when even that is missing. The instruction line sits on
        # the view, and the two are scrolled into sight together when a trial starts (``lsa-scroll-target``).
        controls = w.VBox([self.go, self.questions, self.ratings, *self.input_widgets],
                          layout={"flex": "1 1 14em", "min_width": "14em", "max_width": "48em"})
        stage = w.VBox([self.message, self.view.widget, *self.view.captions()], layout={"flex": "0 0 auto"})
        stage.add_class("lsa-scroll-target")
        self.widget = w.VBox([self.form, self.code_line, self.saved,
                              w.HBox([stage, controls], layout={"flex_flow": "row wrap"}), self.export.widget])
        for widget, name in ((self.view.widget, "lsa-study-view"), (self.participant, "lsa-study-id"),
                             (self.resume, "lsa-study-resume"), (self.code, "lsa-study-code"),
                             (self.begin, "lsa-study-begin"), (self.code_line, "lsa-study-resume-code"),
                             (self.go, "lsa-study-go"), (self.message, "lsa-study-message"),
                             (self.saved, "lsa-study-saved"), (self.q_understood, "lsa-q-understood"),
                             (self.q_goal, "lsa-q-goal"), (self.q_submit, "lsa-q-submit"),
                             (self.questions, "lsa-q-box"), (self.ratings, "lsa-r-box"),
                             (self.r_submit, "lsa-r-submit"), (self.r_hint, "lsa-r-hint")):
            widget.add_class(name)
        self.session: StudySession | None = None
        self.frame_rates: list[float] = []

    def _own_session(self) -> StudySession | None:
        """The session this page opened, for export, and only while the form still names its participant."""
        if self.session is None or self.participant.value.strip() != self.session.participant:
            return None
        return self.session

    def _answered(self, _=None) -> None:
        ready = self.q_understood.value is not None and self.q_goal.value is not None
        self.q_submit.disabled = not ready
        self.q_hint.value = "" if ready else f"<small>{ANSWER_FIRST}</small>"

    def _rated(self) -> None:
        if self.r_intuitive.value is not None and self.r_collab.value is not None:
            self.r_hint.value = ""  # a "give both ratings first" from an early Submit no longer applies

    def _refuse(self, text: str) -> None:
        self.message.value = f"<b style='color:#b00'>{html.escape(text)}</b>"

    def _access(self, folder: Path, participant: str, resume: bool, code: str) -> bool:
        """Whether opening ``participant`` resumes a session, after checking the person may (``_Refused`` says
        why not). An ID with trials or a resume code is someone's session: only its resume code opens it."""
        done = logs.completed_trials(folder)  # read only, without the lock: another app may hold it
        if not (done or has_resume_code(folder)):
            return False
        if not resume:
            saved = f"already has {len(done)} saved trial(s)" if done else "is already in use"
            raise _Refused(f"ID {participant} {saved}. Tick “resume this participant” and enter its resume code "
                           "to continue it, or enter a new ID.")
        if not has_resume_code(folder):
            raise _Refused(f"ID {participant} has no resume code on file (its session began before the app gave "
                           "codes), so it cannot be resumed here: ask the experimenter, or enter a new ID.")
        if not code.strip():
            raise _Refused(f"Enter the resume code you were given when ID {participant} began, then press "
                           "Begin session again.")
        if not resume_code_matches(folder, code):
            raise _Refused(f"That resume code does not open ID {participant}. Check it (letters and digits, as "
                           "shown when the session began), or ask the experimenter.")
        return True

    def _lock_form(self, locked: bool) -> None:
        for widget in (self.participant, self.resume, self.code, self.begin):
            widget.disabled = locked

    def start(self, participant: str, resume: bool = False, seed: int | None = None, code: str = ""):
        """Open the participant's session (a message on the form if the ID is refused) and run it.

        Live, an ID that already has a session opens only with ``resume`` and its resume ``code``; a new one
        gets a code, shown on the form. Headless runs (a stand-in in a temporary folder) need none."""
        if self.task is not None and not self.task.done():
            return self.task  # one session at a time (Begin is disabled meanwhile)
        if self.session is not None:  # free the previous participant's folder (it holds a writer lock)
            self.session.close()
        self.session, self.code_line.value = None, ""  # a refused ID leaves nothing of anyone's to export
        self.code.value = ""
        issued = None
        try:
            if not participant:
                raise ValueError("Enter a participant ID first (letters then digits, e.g. P07; never a name).")
            folder = logs.participant_folder(self.root, self.design.name, participant)
            resumed = resume if headless() else self._access(folder, participant, resume, code)
            session = StudySession(self.design, self.root, participant, seed=seed, resume=resumed,
                                   synthetic=headless(), per_condition=self.per_condition)
            if not headless() and not resumed:
                try:
                    issued = issue_resume_code(folder)
                except logs.LogError:  # someone opened this ID between the check and the lock
                    session.close()
                    raise _Refused(f"ID {participant} was just taken by another session; enter a new ID.") from None
            self.session = session
        except _Refused as exc:
            self._refuse(str(exc))
            return None
        except (logs.LogError, ValueError) as exc:
            if headless():
                raise
            self._refuse(str(exc)[0].upper() + str(exc)[1:])
            return None
        if headless():
            if self.stand_in is None:
                raise RuntimeError("headless: give StudyApp a stand_in participant")
            return run_session(self.session, self.stand_in)
        if issued:
            self.code_line.value = (f"<div style='font-size:15px;padding:4px 8px;background:#fff6d6;"
                                    f"border:1px solid #c9a227;display:inline-block'>Your resume code: "
                                    f"<b style='font-family:monospace;font-size:17px'>{issued}</b>. Write it down: "
                                    f"with your ID it continues this session after a break or a reload. It is "
                                    f"shown only now.</div>")
        self._lock_form(True)
        done = self.session.position
        self.saved.value = (f"Resumed: your {done} saved trial(s) are kept; this session continues at trial "
                            f"{done + 1}." if resumed and done else "")
        self.task = asyncio.get_event_loop().create_task(self._run())
        self.task.add_done_callback(self._ended)
        return self.task

    def _ended(self, task: asyncio.Task) -> None:
        """A session that stops on an error says so on the form (a task's error is otherwise silent)."""
        if not task.cancelled() and task.exception() is not None:
            err = task.exception()
            self._refuse(f"The session stopped: {type(err).__name__}: {err}. Saved trials are kept; "
                         "tick resume and enter your resume code to continue.")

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
            # poll rather than sleep on the future alone: under ipykernel 7 a loop with nothing
            # scheduled handled a click only when some other message woke it (seen in JupyterLab)
            while not future.done():
                await asyncio.sleep(0.05)
        finally:
            button.on_click(done, remove=True)

    async def _run(self):
        session = self.session
        try:
            while not session.finished:
                self.message.value = session.instructions() + " Press <b>Start trial</b> when ready."
                self._show(self.go, True)
                await self._click(self.go)
                self._show(self.go, False)
                self.message.value = session.instructions()
                trial = session.begin_trial()
                self.view.clear_trail()
                self.view.keys.take_focus()
                await self._play(session, trial)
                if session.spec.rate:
                    await self._rate(session)
                path = session.finish_trial()
                done = session.position
                self.saved.value = f"<span style='color:#2a7a2a'>✔ Trial {done} of {len(session.specs)} saved ({path.name}).</span>"
            self.code_line.value = ""  # a finished session has nothing left to resume
            self.message.value = f"<b>Session complete: all {len(session.specs)} trials saved. Thank you!</b>"
        finally:
            self._lock_form(False)

    async def _rate(self, session: StudySession) -> None:
        """The ratings after a trial: Submit takes them only once both are given, else says what is missing."""
        self.message.value = ("Please rate this trial. (If this page is reloaded now, this trial is played again "
                              "after you resume; your saved trials are kept.)")
        for rating in (self.r_intuitive, self.r_collab):
            rating.reset()
        self.r_hint.value = ""
        self._show(self.ratings, True)
        while True:
            await self._click(self.r_submit)
            if self.r_intuitive.value is not None and self.r_collab.value is not None:
                break
            self.r_hint.value = f"<b style='color:#b00'>{RATE_FIRST}</b>"
        session.rate(self.r_intuitive.value, self.r_collab.value)
        self._show(self.ratings, False)

    async def _play(self, session: StudySession, trial: Trial):
        async for lateness in self.clock.frames():
            event = session.tick(self.joystick.velocity(self.preset.vmax, trial), lateness)
            self.view.draw(trial.state, trial.system.goals, world=trial.world)
            if event == "pause":
                self.frame_rates.append(self.clock.measured_rate())
                self.view.hold()
                await self._ask(session)
                self.view.keys.take_focus()  # Continue had the focus; the keys go back to the view
                self.clock.restart()
            elif event == "ended":
                break
        self.view.hold()
        self.frame_rates.append(self.clock.measured_rate())

    async def _ask(self, session: StudySession):
        self.message.value = "Paused: please answer."
        self.q_understood.value = self.q_goal.value = None
        self._answered()
        self._show(self.questions, True)
        await self._click(self.q_submit)  # enabled only once both are answered
        session.answer(self.q_understood.value, self.q_goal.value)
        self._show(self.questions, False)
        self.message.value = session.instructions()

    def my_trials(self):
        """This app's participant's logged trials (one row each), or a line saying there are none yet.

        Only the session opened here: never the rest of the log root (other people, synthetic cohorts)."""
        from IPython.display import Markdown

        folder = self.session.logger.folder if self.session is not None else None
        if folder is None or not any(folder.glob("trial-*[0-9].json")):
            return Markdown("*No trials of yours yet.* Enter an ID in the form above, press **Begin session**, play "
                            "a trial to its end, then run this cell again.")
        trials = logs.load_trials(folder, include=[folder])  # a session in progress is unfinished by design
        shown = ["participant", "trial", "phase", "lam", "true_goal", "reached_goal", "duration", "understood",
                 "inferred_goal_answer", "intuitiveness", "collaboration", "synthetic"]
        return trials[[c for c in shown if c in trials]].sort_values("trial").reset_index(drop=True)


def participant_app(study: str | None = None, root=None, per_condition: int | None = None) -> StudyApp:
    """The study as a participant sees it (``make study``, Voilà): the form, the view and the
    questions; no code, no overlay, no belief. Settings come from the arguments or from
    ``LSA_STUDY`` (plane or cr5), ``LSA_LOG_ROOT`` and ``LSA_PER_CONDITION``, which
    ``python -m lsa.serve`` sets from its command line."""
    from lsa.study.session import CR5, PLANE

    designs = {"plane": PLANE, "cr5": CR5}
    name = study or settings.get("LSA_STUDY")
    if name not in designs:
        raise ValueError(f"study {name!r} must be one of {sorted(designs)}")
    per = per_condition or settings.get("LSA_PER_CONDITION")
    return StudyApp(designs[name], root=root, per_condition=per)

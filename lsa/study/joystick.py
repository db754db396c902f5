"""One small joystick interface: gamepad, keyboard, on-screen pad, scripted and replay.

Every joystick's ``read(trial=None)`` returns the stick deflection in the
world's frame (2D: screen x right, y down), each component in [-1, 1], with
the dead zone applied; ``velocity(vmax, trial)`` scales it to a_H. Widget
joysticks ignore ``trial``; scripted ones use it to see the state.

Dead zone: radial, ``StudyPreset.dead_zone`` (0.1 of full deflection in both PAPER presets). Below it the stick
reads zero (a resting stick drifts a few percent); above it the magnitude is
rescaled so that output still spans 0..1 smoothly. The authors' code zeroed
each axis below 0.1 (2D) and 0.15 (CR5).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from lsa.core.presets import PAPER_2D
from lsa.sim.stick import apply_dead_zone

DEAD_ZONE = PAPER_2D.dead_zone  # the joysticks' default; a session passes its preset's


class Joystick:
    """Base: subclasses implement ``raw(trial)``, the deflection before the dead zone."""

    def __init__(self, dim: int = 2, dead_zone: float = DEAD_ZONE, mapping: str = "radial"):
        if not 0.0 <= dead_zone < 1.0:
            raise ValueError(f"dead_zone must be in [0, 1), got {dead_zone!r}")
        self.dim, self.dead_zone, self.mapping = dim, dead_zone, mapping

    def raw(self, trial=None) -> np.ndarray:
        raise NotImplementedError

    def read(self, trial=None) -> np.ndarray:
        return apply_dead_zone(self.raw(trial), self.dead_zone, self.mapping)

    def velocity(self, vmax: float, trial=None) -> np.ndarray:
        return vmax * self.read(trial)


class ScriptedJoystick(Joystick):
    """Deflection from a function of the trial, e.g. ``lambda trial: [1, 0]``."""

    def __init__(self, fn: Callable, dim: int = 2, dead_zone: float = DEAD_ZONE):
        super().__init__(dim, dead_zone)
        self.fn = fn

    def raw(self, trial=None):
        return np.asarray(self.fn(trial), dtype=float)


def toward_goal(strength: float = 1.0) -> ScriptedJoystick:
    """A scripted stick pushed at ``strength`` straight at the trial's true goal."""
    return ScriptedJoystick(lambda trial: strength * trial.direction_to_goal())


class ReplayJoystick(Joystick):
    """Replays logged stick deflections, one row per read; zeros after the end."""

    def __init__(self, sticks: Sequence, dead_zone: float = 0.0):
        sticks = np.asarray(sticks, dtype=float)
        super().__init__(sticks.shape[1], dead_zone)
        self.sticks, self.index = sticks, 0

    @classmethod
    def from_frames(cls, frames, vmax: float) -> ReplayJoystick:
        """Replay the a_H of a logged frame table (already dead-zoned when logged)."""
        cols = [c for c in ("a_h_x", "a_h_y", "a_h_z") if c in frames]
        return cls(frames[cols].to_numpy() / vmax)

    def raw(self, trial=None):
        if self.index >= len(self.sticks):
            return np.zeros(self.dim)
        self.index += 1
        return self.sticks[self.index - 1]


class GamepadJoystick(Joystick):
    """A game controller through ``ipywidgets.Controller`` (the browser's Gamepad API).

    ``axes`` picks the controller axes for each world axis and ``signs`` their
    direction. The 2D default is the left stick (axes 0, 1). The browser reports
    y growing downward, like the screen. ``ARM_AXES``/``ARM_SIGNS`` follow the kit's CR5
    camera (``lsa.sim.worlds.arm.CAMERA``), as the arrow keys do: left stick right → +x
    (right in the picture), left stick up → +y (away from the viewer), right stick up
    raises. (The authors, standing at the robot, mapped left stick up → +x, left → +y.)
    """

    ARM_AXES, ARM_SIGNS = (0, 1, 3), (1.0, -1.0, -1.0)

    def __init__(self, controller=None, axes=(0, 1), signs=None, dead_zone: float = DEAD_ZONE):
        import ipywidgets

        super().__init__(len(axes), dead_zone)
        self.controller = controller if controller is not None else ipywidgets.Controller(index=0)
        self.axes = tuple(axes)
        self.signs = np.ones(len(axes)) if signs is None else np.asarray(signs, dtype=float)

    def raw(self, trial=None):
        pad = self.controller
        if not pad.connected or len(pad.axes) <= max(self.axes):
            return np.zeros(self.dim)
        return self.signs * np.array([pad.axes[i].value for i in self.axes], dtype=float)


class KeyCapture:
    """Takes the keyboard for a view while it has focus, wherever the pointer is.

    A transparent, focusable pad lies over the view (same grid cell). While it has focus
    every key but Tab stops there: no scrolling, no JupyterLab shortcut. Escape gives
    the focus back. It shows plainly whether it has the keyboard (a coloured frame and a
    caption) and clicking it takes the keyboard. ``take_focus()`` moves the focus to it
    from Python (at Start), whatever was clicked last.

    Why not ipyevents: it listens to keys only while the pointer is over the widget, so
    a student whose pointer rests on the Start button drives JupyterLab instead. Why not
    ipycanvas' key events: they have no key-up. The pad's few lines of inline script
    report the held keys through a hidden text widget, ``sink``, which works the same
    in JupyterLab and Voilà without a browser extension.
    """

    STYLE = """<style>
.lsa-keys-pad-widget,.lsa-keys-pad-widget .widget-html-content{width:100%;height:100%;margin:0;padding:0}
.lsa-keys-pad{width:100%;height:100%;box-sizing:border-box;border:4px dashed #c0392b;outline:none;
  position:relative;cursor:pointer}
.lsa-keys-pad:focus{border:4px solid #2a9d8f}
.lsa-keys-pad::after{position:absolute;left:8px;bottom:8px;padding:3px 8px;border-radius:4px;
  font:600 15px sans-serif;color:#fff;background:#c0392b;content:"Keys off: click here to steer with the keyboard"}
.lsa-keys-pad:focus::after{background:#2a9d8f;content:"Keys on: arrows steer (Esc to leave)"}
</style>"""
    # Runs in the pad's element: report focus and the held keys as "<focus 0/1>|<key,key>|<n>".
    REPORT = ("var s=this.closest('.lsa-keys-box').querySelector('.lsa-keys-sink input');"
              "var h=this.lsaHeld||(this.lsaHeld=new Set());this.lsaN=(this.lsaN||0)+1;"
              "s.value=(document.activeElement===this?'1':'0')+'|'+Array.from(h).join(',')+'|'+this.lsaN;"
              "s.dispatchEvent(new Event('input',{bubbles:true}));")
    KEYDOWN = ("if(event.key==='Tab')return;event.preventDefault();event.stopPropagation();"
               "if(event.key==='Escape'){this.blur();return;}"
               "(this.lsaHeld=this.lsaHeld||new Set()).add(event.key.length===1?event.key.toLowerCase():event.key);")
    KEYUP = ("if(event.key==='Tab')return;event.preventDefault();event.stopPropagation();"
             "(this.lsaHeld=this.lsaHeld||new Set()).delete(event.key.length===1?event.key.toLowerCase():event.key);")

    def __init__(self):
        import ipywidgets as w

        self.held: set[str] = set()
        self.focused = False
        self.sink = w.Text(continuous_update=True, layout={"display": "none"})
        self.sink.add_class("lsa-keys-sink")
        self.pad = w.HTML(layout={"width": "100%", "height": "100%", "grid_area": "view"})
        self.pad.add_class("lsa-keys-pad-widget")
        self._focus_requests = 0
        self.sink.observe(self._reported, "value")
        self._render(focus=False)

    def _render(self, focus: bool) -> None:
        report = self.REPORT.replace('"', "&quot;")
        grab = ""
        if focus:  # a new element each request, so its onerror runs once: take the focus now
            self._focus_requests += 1
            # and bring the whole view on screen (a laptop's short window had the arena below the fold at Start),
            # with what an app puts around it in an ``lsa-scroll-target`` box (the study's instruction line);
            # 'nearest' scrolls no more than that, and not at all when it is already in sight
            grab = (f'<img src="data:," alt="" style="display:none" data-n="{self._focus_requests}" '
                    'onerror="this.parentNode.focus({preventScroll:true});'
                    "(this.closest('.lsa-scroll-target')||this.closest('.lsa-keys-box'))"
                    ".scrollIntoView({block:'nearest',inline:'nearest'})\">")
        self.pad.value = (f'{self.STYLE}<div class="lsa-keys-pad" tabindex="0" '
                          f'onkeydown="{self.KEYDOWN}{report}" onkeyup="{self.KEYUP}{report}" '
                          f'onfocus="{report}" onblur="this.lsaHeld&&this.lsaHeld.clear();{report}">{grab}</div>')

    def take_focus(self) -> None:
        """Give the pad the keyboard (the browser moves the focus when it redraws the pad)."""
        self._render(focus=True)

    def _reported(self, change) -> None:
        focus, keys, _ = (change["new"].split("|") + ["", "", ""])[:3]
        self.focused = focus == "1"
        self.held = {k for k in keys.split(",") if k} if self.focused else set()

    def overlay(self, view):
        """The view with the pad over it: one grid cell holding both, plus the hidden sink."""
        import ipywidgets as w

        view.layout.grid_area = "view"
        box = w.GridBox([view, self.pad, self.sink], layout={"grid_template_areas": '"view"',
                                                             "width": "max-content", "flex": "0 0 auto"})
        box.add_class("lsa-keys-box")
        return box


class KeyboardJoystick(Joystick):
    """Arrow keys or WASD held down, as a ``KeyCapture`` reports them.

    ``keys`` maps each world axis to its (negative, positive) key names. The 2D
    default: left/right (A/D) for x, up/down (W/S) for y, screen frame (down is +y).
    """

    KEYS_2D = ((("ArrowLeft", "a"), ("ArrowRight", "d")), (("ArrowUp", "w"), ("ArrowDown", "s")))
    # The arm (robot base frame), as the kit's camera shows it (``lsa.sim.worlds.arm.CAMERA``):
    # right/left arrows move ±x (right/left in the picture), up/down ±y (away from / toward the
    # viewer, up/down in the picture), W/S raise and lower the tool.
    KEYS_ARM = ((("ArrowLeft",), ("ArrowRight",)), (("ArrowDown",), ("ArrowUp",)), (("s",), ("w",)))

    def __init__(self, capture: KeyCapture | None = None, keys=KEYS_2D, dead_zone: float = 0.0):
        super().__init__(len(keys), dead_zone)
        self.keys = keys
        self.capture = capture if capture is not None else KeyCapture()

    @property
    def held(self) -> set[str]:
        return self.capture.held

    def handle(self, event: dict) -> None:
        """Apply one key event by hand (tests, scripts): ``{"type": "keydown", "key": "a"}``."""
        key = event.get("key", "")
        key = key.lower() if len(key) == 1 else key
        (self.held.add if event.get("type") == "keydown" else self.held.discard)(key)

    def raw(self, trial=None):
        v = np.array([float(any(k in self.held for k in pos)) - float(any(k in self.held for k in neg))
                      for neg, pos in self.keys])
        mag = np.linalg.norm(v)
        return v / mag if mag > 1 else v  # diagonals at full speed, not √2 faster


class PadJoystick(Joystick):
    """An on-screen pad (ipycanvas) for laptops without a controller: drag inside the circle."""

    def __init__(self, size: int = 140, dead_zone: float = DEAD_ZONE):
        from ipycanvas import Canvas

        super().__init__(2, dead_zone)
        self.size, self.stick = size, np.zeros(2)
        self.canvas = Canvas(width=size, height=size, layout={"width": f"{size}px", "height": f"{size}px"})
        self._dragging = False
        self.canvas.on_mouse_down(self._down)
        self.canvas.on_mouse_move(self._move)
        self.canvas.on_mouse_up(self._up)
        self.canvas.on_mouse_out(self._up)
        self.canvas.on_touch_start(lambda touches: self._down(*touches[0]))
        self.canvas.on_touch_move(lambda touches: self._move(*touches[0]))
        self.canvas.on_touch_end(lambda touches: self._up())
        self.canvas.on_client_ready(self.draw)  # Voilà: the first drawing is sent before the page shows
        self.draw()

    def _to_stick(self, x, y):
        half = self.size / 2
        v = (np.array([x, y]) - half) / (half * 0.8)
        mag = np.linalg.norm(v)
        return v / mag if mag > 1 else v

    def _down(self, x, y):
        self._dragging = True
        self._move(x, y)

    def _move(self, x, y):
        if self._dragging:
            self.stick = self._to_stick(x, y)
            self.draw()

    def _up(self, *_):
        self._dragging = False
        self.stick = np.zeros(2)
        self.draw()

    def draw(self):
        from ipycanvas import hold_canvas

        c, half = self.canvas, self.size / 2
        with hold_canvas():
            c.clear()
            c.fill_style, c.stroke_style = "#eef2f5", "#5b6770"
            c.fill_circle(half, half, half * 0.8)
            c.stroke_circle(half, half, half * 0.8)
            c.fill_style = "#1982c4"
            knob = half + self.stick * half * 0.8
            c.fill_circle(float(knob[0]), float(knob[1]), half * 0.22)

    def raw(self, trial=None):
        return self.stick.copy()


class MappedJoystick(Joystick):
    """Another joystick's deflection through a matrix: ``read() = M @ inner.read()``
    (e.g. a 2D on-screen pad driving two of the arm's three axes)."""

    def __init__(self, inner: Joystick, matrix):
        self.matrix = np.asarray(matrix, dtype=float)
        super().__init__(self.matrix.shape[0], 0.0)
        self.inner = inner

    def raw(self, trial=None):
        return self.matrix @ self.inner.read(trial)


class AnyJoystick(Joystick):
    """Several inputs at once: the first one deflected beyond its dead zone wins."""

    def __init__(self, joysticks: Sequence[Joystick]):
        super().__init__(joysticks[0].dim, 0.0)
        self.joysticks = list(joysticks)

    def raw(self, trial=None):
        for js in self.joysticks:
            v = js.read(trial)
            if np.any(v):
                return v
        return np.zeros(self.dim)

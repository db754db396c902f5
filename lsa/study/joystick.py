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
    y growing downward, like the screen. ``ARM_AXES``/``ARM_SIGNS`` are the authors'
    CR5 mapping: left stick vertical → x, left horizontal → y, right vertical → z,
    each reversed (pushing up moves away, left moves +y, right stick up raises).
    """

    ARM_AXES, ARM_SIGNS = (1, 0, 3), (-1.0, -1.0, -1.0)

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


class KeyboardJoystick(Joystick):
    """Arrow keys or WASD held down, seen through ipyevents on a focusable widget.

    ``keys`` maps each world axis to its (negative, positive) key names. The 2D
    default: left/right (A/D) for x, up/down (W/S) for y, screen frame (down is +y).
    """

    KEYS_2D = ((("ArrowLeft", "a"), ("ArrowRight", "d")), (("ArrowUp", "w"), ("ArrowDown", "s")))
    # The arm (robot base frame): up/down arrows move away/toward along x, left/right along ±y,
    # W/S raise and lower the tool.
    KEYS_ARM = ((("ArrowDown",), ("ArrowUp",)), (("ArrowRight",), ("ArrowLeft",)), (("s",), ("w",)))

    def __init__(self, source, keys=KEYS_2D, dead_zone: float = 0.0):
        from ipyevents import Event

        super().__init__(len(keys), dead_zone)
        self.keys, self.held = keys, set()
        self.event = Event(source=source, watched_events=["keydown", "keyup"],
                           prevent_default_action=True)
        self.event.on_dom_event(self.handle)

    def handle(self, event: dict) -> None:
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
        with hold_canvas(c):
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

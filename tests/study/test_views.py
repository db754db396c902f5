"""The 2D workspace drawn in the browser (lsa.study.views.PlaneView) from the kernel's side: what a live 2D student's
page is sent, and that the browser, carrying the last frame on, shows the agent where it is. The picture itself
was compared with the old ipycanvas view's in headless Chromium (the report of the change that made it)."""

from __future__ import annotations

import json

import ipywidgets
import numpy as np
import pytest

from lsa.study import apps, views
from lsa.study.loop import FrameClock
from lsa.study.session import PLANE

HEADERS = 600  # bytes of Jupyter headers each widget message carries, whatever it holds (benchmarks/bench_class.py)


@pytest.fixture
def sent(monkeypatch):
    """Every widget message sent meanwhile, as (widget, bytes on the wire with its headers)."""
    seen = []
    original = ipywidgets.Widget._send

    def counting(self, msg, buffers=None):
        size = len(json.dumps(msg, default=str)) + sum(len(b) for b in buffers or []) + HEADERS
        seen.append((self, size))
        return original(self, msg, buffers)

    monkeypatch.setattr(ipywidgets.Widget, "_send", counting)
    return seen


def _free_play(sent, overlay=False):
    app = apps.PlayApp(PLANE, lam=5.0, goal=1, overlay=overlay)
    app._new_trial()
    sent.clear()
    while app._tick(0.0, app.stand_in):
        pass
    return app


def test_a_live_2d_student_is_sent_under_10_kb_a_second(sent):
    """The old view sent its whole picture, trail and all, every frame: 135 kB/s measured, 30 messages/s."""
    app = _free_play(sent)
    seconds = app.trial.time
    assert app.trial.reached and seconds > 5
    assert sum(size for _, size in sent) / seconds <= 10_000, sum(size for _, size in sent) / seconds
    view = [size for widget, size in sent if widget is not app.status]
    assert len(view) / seconds <= 10, len(view) / seconds  # at most every second frame, mostly far fewer


def test_the_overlay_goes_with_a_frame_and_the_browser_turns_the_same_fan(sent):
    """The teaching overlay (notebook 03's default) too stays under 10 kB/s: its fan is sent once and turned."""
    app = _free_play(sent, overlay=True)
    assert sum(size for _, size in sent) / app.trial.time <= 10_000, sum(size for _, size in sent) / app.trial.time
    app._new_trial()
    for k in range(60):  # to a sent frame more than a second in, far from the goals: the whole fan
        drawn = app.view.frames_drawn
        app._tick(0.0, app.stand_in)
        if k > 30 and app.view.frames_drawn > drawn:
            break
    ev, f = app.trial.last.evaluation, np.frombuffer(app.view.scene.overlay, dtype="<f4").astype(float)
    assert f[6] == 1 and f[9:].tolist() == np.float32(app.trial.last.belief).tolist()
    local = np.frombuffer(app.view.scene.fan, dtype="<f4").astype(float).reshape(-1, 2)
    ux, uy = f[7:9]
    fan = np.column_stack([local[:, 0] * ux - local[:, 1] * uy, local[:, 0] * uy + local[:, 1] * ux])
    assert np.abs(fan - ev.candidates).max() < 1e-3  # px/s: the kernel's candidates, to float32
    assert np.abs(f[4:6] - ev.action).max() < 1e-4
    app.overlay.value = False
    for _ in range(2 * views.PlaneView.KEEP):
        app._tick(0.0, app.stand_in)
    assert app.view.scene.overlay == b""


def _frame(view) -> np.ndarray:
    return np.frombuffer(view.scene.frame, dtype="<f4").astype(float)


def _browser(view, number: int) -> np.ndarray:
    """Where the browser shows the agent at frame ``number``: the last frame carried on at its rates."""
    f = _frame(view)
    return f[3:5] + min((number - f[0]) * PLANE.preset.dt, view.HORIZON) * f[5:7]


def test_a_frame_is_28_binary_bytes_and_the_browser_keeps_up_with_a_turning_agent():
    view = views.PlaneView(PLANE.preset)
    view.clear_trail()
    state, sent, strays = np.array([100.0, 300.0]), [], []
    for k in range(300):  # 50 px/s on a circle of 80 px, then straight on
        heading = k / 48 if k < 150 else 150 / 48
        state = state + PLANE.preset.dt * 50.0 * np.array([np.cos(heading), np.sin(heading)])
        before = view.frames_drawn
        view.draw(state, PLANE.preset.goals_array())
        sent.append(view.frames_drawn > before)
        strays.append(np.abs(_browser(view, view.count) - state).max())
    assert len(view.scene.frame) == 28
    sent, strays = np.array(sent), np.array(strays)
    since = np.array([k - np.flatnonzero(sent[:k + 1])[-1] for k in range(300)])
    quiet = ~sent & (since >= view.every)  # wherever the view could have sent a frame and did not ...
    assert quiet.any() and strays[quiet].max() < view.TOLERANCE  # ... the browser showed the agent within 0.5 px
    gaps = np.diff(np.flatnonzero(sent))
    assert gaps.min() >= view.every and gaps.max() <= view.KEEP
    assert sent[150:].sum() <= 150 / view.KEEP + 2  # the straight run: keep-alives only
    assert sent[:150].sum() < 150 / view.every  # the turn: fewer than every second frame


def test_a_new_trial_clears_the_trail_and_a_stop_leaves_the_kernels_trail_at_rest():
    view = views.PlaneView(PLANE.preset)
    view.clear_trail()
    states = [np.array([100.0 + 2 * k, 300.0]) for k in range(20)]
    for s in states:
        view.draw(s, PLANE.preset.goals_array())
    view.hold()
    f = _frame(view)
    assert f[0] == 20 and f[2] == 1 and not f[5:].any() and f[3:5].tolist() == [138.0, 300.0]
    trail = np.frombuffer(view.scene.trail, dtype="<f4")
    assert trail[0] == f[1] and trail[1:].reshape(-1, 2).tolist() == np.array(states).tolist()
    drawn = view.frames_drawn
    view.hold()  # at rest already
    assert view.frames_drawn == drawn
    view.clear_trail()
    view.draw(states[0], PLANE.preset.goals_array())
    assert _frame(view)[1] == f[1] + 1  # the browser starts a new trail


def test_a_late_frame_drops_its_picture_not_the_frame():
    view = views.PlaneView(PLANE.preset)
    view.clear_trail()
    for k in range(20):
        token = FrameClock._behind.set(k >= 10)
        try:
            view.draw(np.array([100.0, 300.0 + (0 if k < 10 else 5 * (k - 9))]), PLANE.preset.goals_array())
        finally:
            FrameClock._behind.reset(token)
    assert view.dropped >= 1 and _frame(view)[0] < 10


def test_the_placeholder_shows_no_agent():
    view = views.PlaneView(PLANE.preset)
    view.placeholder()
    assert _frame(view)[2] == 0

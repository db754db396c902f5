"""The participant's screen in a real browser (issues 22 and 27): laptop and desktop layouts, ratings set by mouse
and keys, resume codes, and bad input answered on the page.

Layouts are judged from the DOM: during play the whole view, and at a question every question and its button, lie
inside the visible area, and no label or button text is cut off or runs past the window's edge. Screenshots of
each state at 1280 × 720 and 1920 × 1080 go to the artifacts folder (``$LSA_BROWSER_SHOTS`` to keep them). The
servers and the skip rule are tests/e2e/test_browser.py's; the browser and the shared JupyterLab are tests/conftest.py's.
"""

from __future__ import annotations

import hashlib
import json
import re
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest
from test_browser import (  # noqa: F401
    FAKE_GAMEPAD,
    _artifacts,
    _hold_until,
    _to_goal,
    pytestmark,
    run_all,
    running_study,
)

import lsa

SIZES = ((1280, 720), (1920, 1080))

# Problems with what the participant should see, from element boxes. ``frame`` is the scrolling element the app
# lives in (JupyterLab's notebook panel), or the window (Voilà). Text is cut off when an element is narrower than
# its text (an ellipsis), or runs past the frame's right or left edge.
LAYOUT_PROBLEMS = """([root, mustSee, frame]) => {
  const f = frame ? document.querySelector(frame).getBoundingClientRect()
                  : {left: 0, top: 0, right: innerWidth, bottom: innerHeight};
  const view = {left: Math.max(0, f.left), top: Math.max(0, f.top),
                right: Math.min(innerWidth, f.right), bottom: Math.min(innerHeight, f.bottom)};
  const shown = e => e.offsetParent !== null && e.getClientRects().length > 0;
  const box = r => `[${r.left.toFixed(0)}, ${r.top.toFixed(0)}, ${r.right.toFixed(0)}, ${r.bottom.toFixed(0)}]`;
  const problems = [];
  for (const sel of mustSee) {
    const all = Array.from(document.querySelectorAll(sel)).filter(shown);
    if (!all.length) { problems.push(`${sel}: not shown`); continue; }
    for (const e of all) {
      const r = e.getBoundingClientRect();
      if (r.left < view.left - 1 || r.top < view.top - 1 || r.right > view.right + 1 || r.bottom > view.bottom + 1)
        problems.push(`${sel}: box ${box(r)} outside the visible ${box(view)}`);
    }
  }
  const scope = document.querySelector(root) || document.body;
  const edge = Math.min(view.right, scope.getBoundingClientRect().right);  // a notebook's output clips at its edge
  const texts = scope.querySelectorAll('label, button, .widget-label, .widget-html-content, .widget-readout');
  for (const e of texts) {
    if (!shown(e) || !e.textContent.trim()) continue;
    const name = JSON.stringify(e.textContent.trim().slice(0, 40));
    if (e.scrollWidth > e.clientWidth + 1 && getComputedStyle(e).overflowX !== 'visible')
      problems.push(`${name}: text cut off (${e.scrollWidth} px of text in ${e.clientWidth} px)`);
  }
  for (const e of scope.querySelectorAll('label, button, .widget-label, .widget-html-content, canvas, img, input, .widget-slider')) {
    const r = e.getBoundingClientRect();
    if (!shown(e) || r.width === 0 || e.closest('.lsa-keys-sink')) continue;
    const name = JSON.stringify(e.textContent.trim().slice(0, 40) || e.tagName.toLowerCase() + '.' + e.className);
    if (r.right > edge + 1 || r.left < view.left - 1) problems.push(`${name}: past the edge, box ${box(r)}`);
  }
  return problems;
}"""


def check_layout(page, shots: Path, name: str, must_see: list[str], root: str = "body", frame: str | None = None):
    """At each size: a screenshot, and no layout problem (asserted with the list of them). The page is then put
    back at the first size and scroll position, as a participant's window would have stayed."""
    page.evaluate("window.__scrolled = Array.from(document.querySelectorAll('*')).filter(e => e.scrollTop > 0)"
                  ".map(e => [e, e.scrollTop])")
    for width, height in SIZES:
        page.set_viewport_size({"width": width, "height": height})
        time.sleep(0.8)  # the widgets re-lay themselves out
        page.screenshot(path=shots / f"{name}-{width}x{height}.png")
        problems = page.evaluate(LAYOUT_PROBLEMS, [root, must_see, frame])
        assert problems == [], f"{name} at {width}×{height}: {problems}"
    page.set_viewport_size({"width": SIZES[0][0], "height": SIZES[0][1]})
    time.sleep(0.5)
    page.evaluate("window.__scrolled.forEach(([e, top]) => { e.scrollTop = top; })")


def _voila(browser, url: str):
    context = browser.new_context(viewport={"width": SIZES[0][0], "height": SIZES[0][1]})
    context.add_init_script(FAKE_GAMEPAD)
    page = context.new_page()
    page.goto(url)
    page.locator(".lsa-study-id input").wait_for(timeout=120_000)
    return page


def _begin(page, participant: str, resume: bool = False, code: str = "") -> None:
    page.locator(".lsa-study-id input").fill(participant)
    page.locator(".lsa-study-resume input").set_checked(resume)
    if resume:  # the code's field shows once resume is ticked
        page.locator(".lsa-study-code input").fill(code)
    page.locator(".lsa-study-begin").click()


def _resume_code(page) -> str:
    line = page.locator(".lsa-study-resume-code", has_text="Your resume code")
    line.wait_for(timeout=15_000)
    return re.search(r"[A-Z2-9]{4}-[A-Z2-9]{4}", line.inner_text()).group(0)


def _message(page, text: str):
    page.locator(".lsa-study-message", has_text=text).wait_for(timeout=15_000)
    return page.locator(".lsa-study-message").inner_text()


FORM = [".lsa-study-id", ".lsa-study-begin"]
PLAY = [".lsa-study-view", ".lsa-study-message"]  # the arena and the instruction that names the goal
PAUSE = [*PLAY, ".lsa-q-box", ".lsa-q-understood", ".lsa-q-goal", ".lsa-q-submit"]
RATE = [".lsa-study-message", ".lsa-r-intuitive", ".lsa-r-collab", ".lsa-r-submit"]


def test_plane_app_at_laptop_and_desktop_sizes_and_resume_needs_the_code(browser):
    """Issue 27 item 3 (plane Voilà app) and issue 22 failure 4: another ID's session opens only with its code."""
    work = Path(tempfile.mkdtemp(prefix="lsa-voila-layout-"))
    shots, root = _artifacts(work), work / "logs"
    with running_study("plane", root) as url:
        page = _voila(browser, url)
        check_layout(page, shots, "20-voila-plane-form", FORM)
        _begin(page, "P951")
        code = _resume_code(page)
        page.locator(".lsa-study-go").click()
        page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
        to_goal = _to_goal(page)
        page.keyboard.down("ArrowRight")
        time.sleep(1.0)
        check_layout(page, shots, "21-voila-plane-play", PLAY)
        submit = page.locator(".lsa-q-submit")
        assert _hold_until(page, "ArrowRight", submit.is_visible, 30.0), "the trial never reached its pause"
        check_layout(page, shots, "22-voila-plane-pause", PAUSE)
        page.locator(".lsa-q-understood button", has_text="Yes").click()
        page.locator(".lsa-q-goal button", has_text="Goal 1").click()
        page.locator(".lsa-q-submit:enabled").wait_for(timeout=5_000)
        submit.click()
        # keys pressed before the view has the keyboard back never reach it (the robot alone then ran the trial out)
        page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
        record = root / "plane" / "P951" / "trial-001.json"
        assert _hold_until(page, to_goal, record.exists), "the finished trial was not logged"
        saved = record.read_bytes()

        # another person, a fresh page: P951's session opens with neither a ticked box nor a wrong code
        page.reload()
        page.locator(".lsa-study-id input").wait_for(timeout=120_000)
        _begin(page, "P951")
        assert "Tick “resume this participant” and enter its resume code" in _message(page, "already has 1")
        _begin(page, "P951", resume=True)
        _message(page, "Enter the resume code")
        _begin(page, "P951", resume=True, code="ABCD-EFGH")
        _message(page, "That resume code does not open ID P951")
        page.screenshot(path=shots / "23-voila-plane-wrong-code.png")
        page.locator(".lsa-study-export").click()
        page.locator(".lsa-study-export-link", has_text="Begin a session first").wait_for(timeout=10_000)
        assert page.locator(".lsa-study-export-link a").count() == 0, "another ID's session was offered for export"
        assert code not in page.inner_text("body")
        # the participant's own code opens it at trial 2, their trial untouched
        _begin(page, "P951", resume=True, code=code)
        _message(page, "Trial 2 of 6")
        page.locator(".lsa-study-saved", has_text="your 1 saved trial(s) are kept").wait_for(timeout=10_000)
        page.screenshot(path=shots / "24-voila-plane-resumed.png")
        assert record.read_bytes() == saved
        page.context.close()
    assert code.replace("-", "") not in (work / "voila-plane.log").read_text().replace("-", "")


def _slider(page, rating: str):
    return page.locator(f".lsa-{rating} .noUi-target").first, page.locator(f".lsa-{rating} .noUi-handle").first


def _drag_to(page, rating: str, value: int) -> None:
    """Drag the rating's handle to ``value`` on its 1-10 track."""
    track, handle = _slider(page, rating)
    t, h = track.bounding_box(), handle.bounding_box()
    page.mouse.move(h["x"] + h["width"] / 2, h["y"] + h["height"] / 2)
    page.mouse.down()
    page.mouse.move(t["x"] + t["width"] * (value - 1) / 9, t["y"] + t["height"] / 2, steps=8)
    page.mouse.up()


def _key_to(page, rating: str, value: int) -> None:
    """Focus the rating's handle and step it to ``value`` with the arrow keys (it starts at 5)."""
    _, handle = _slider(page, rating)
    handle.focus()
    for _ in range(abs(value - 5)):
        page.keyboard.press("ArrowRight" if value > 5 else "ArrowLeft")
        time.sleep(0.1)


def _readout(page, rating: str, value: int) -> None:
    page.locator(f".lsa-{rating}", has_text=f"Your rating: {value}").wait_for(timeout=10_000)


def _steer_to_goal(page, ratings) -> None:
    """Push the fake controller's sticks straight from the start at the instructed goal until the ratings show."""
    goal = int(re.search(r"move to Goal (\d)", page.locator(".lsa-study-message").inner_text()).group(1))
    P = lsa.PAPER_CR5
    d = np.subtract(P.goals[goal], P.start)
    d = d / np.linalg.norm(d)
    # the kit's arm mapping (GamepadJoystick.ARM_AXES, ARM_SIGNS): x = axis 0, y = -axis 1, z = -axis 3
    page.evaluate(f"window.__pad.axes = [{d[0]}, {-d[1]}, 0, {-d[2]}]; window.__pad.timestamp += 1")
    try:
        ratings.wait_for(state="visible", timeout=90_000)  # the goal, or the 60 s timeout
    finally:
        page.evaluate("window.__pad.axes = [0, 0, 0, 0]; window.__pad.timestamp += 1")


def test_cr5_app_labels_its_goals_and_ratings_are_set_by_mouse_and_keys_and_survive_a_reload(browser):
    """Issue 27 items 1-3 and its bad input, in the CR5 Voilà app (each CR5 trial is rated)."""
    work = Path(tempfile.mkdtemp(prefix="lsa-voila-cr5-"))
    shots, root = _artifacts(work), work / "logs"
    folder = root / "cr5" / "P952"
    with running_study("cr5", root) as url:
        page = _voila(browser, url)
        legend = page.locator(".lsa-goal-legend", has_text="Goal 0, the orange box on the left")
        assert "Goal 1, the blue box on the right" in page.inner_text("body")
        check_layout(page, shots, "30-voila-cr5-form", FORM)
        _begin(page, "P952")
        code = _resume_code(page)
        instruction = _message(page, "Trial 1 of 2")
        assert re.search(r"move to Goal 0, the orange box on the left|move to Goal 1, the blue box on the right",
                         instruction), instruction
        page.locator(".lsa-study-go").click()
        page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
        check_layout(page, shots, "31-voila-cr5-play", PLAY)
        assert legend.count() == 1 and legend.is_visible()
        ratings = page.locator(".lsa-r-box")
        _steer_to_goal(page, ratings)
        check_layout(page, shots, "32-voila-cr5-ratings", RATE)
        # nothing rated yet: Submit says so and keeps waiting; the untouched middle is no answer
        page.locator(".lsa-r-submit").click()
        page.locator(".lsa-r-hint", has_text="Please give both ratings first").wait_for(timeout=10_000)
        _drag_to(page, "r-intuitive", 7)
        _readout(page, "r-intuitive", 7)
        page.locator(".lsa-r-submit").click()  # one still skipped
        time.sleep(1.0)
        assert not (folder / "trial-001.json").exists() and ratings.is_visible()
        _key_to(page, "r-collab", 3)
        _readout(page, "r-collab", 3)
        page.screenshot(path=shots / "33-voila-cr5-rated.png")
        page.locator(".lsa-r-submit").click()
        page.locator(".lsa-study-saved", has_text="Trial 1 of 2 saved").wait_for(timeout=15_000)
        first = json.loads((folder / "trial-001.json").read_text())
        assert (first["intuitiveness"], first["collaboration"]) == (7, 3)

        # trial 2 to its ratings, then the page reloads: trial 1 stays as logged, trial 2 is played again
        page.locator(".lsa-study-go").click()
        page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
        _steer_to_goal(page, ratings)
        logged = {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in folder.iterdir()}
        page.reload()
        page.locator(".lsa-study-id input").wait_for(timeout=120_000)
        _begin(page, "P952", resume=True, code=code)
        _message(page, "Trial 2 of 2")
        page.locator(".lsa-study-saved", has_text="your 1 saved trial(s) are kept").wait_for(timeout=10_000)
        page.screenshot(path=shots / "34-voila-cr5-resumed-after-reload.png")
        assert {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in folder.iterdir()} == logged
        page.locator(".lsa-study-go").click()
        page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
        _steer_to_goal(page, ratings)
        _key_to(page, "r-intuitive", 7)
        _readout(page, "r-intuitive", 7)
        _drag_to(page, "r-collab", 3)
        _readout(page, "r-collab", 3)
        page.locator(".lsa-r-submit").click()
        page.locator(".lsa-study-message", has_text="Session complete").wait_for(timeout=15_000)
        second = json.loads((folder / "trial-002.json").read_text())
        assert (second["intuitiveness"], second["collaboration"]) == (7, 3)
        assert hashlib.sha256((folder / "trial-001.json").read_bytes()).hexdigest() == logged["trial-001.json"]
        page.context.close()


def _lab_page(browser, lab, notebook: str):
    context = browser.new_context(viewport={"width": SIZES[0][0], "height": SIZES[0][1]})
    context.add_init_script(FAKE_GAMEPAD)
    page = context.new_page()
    page.goto(f"{lab['url']}/lab/workspaces/layout{notebook[:2]}/tree/{notebook}?reset&token={lab['token']}")
    return run_all(page)


NOTEBOOK = ".jp-WindowedPanel-outer"  # JupyterLab's scrolling notebook panel: what is visible of the app


@pytest.mark.parametrize("notebook", ["03-plane-study.ipynb", "04-cr5-study.ipynb"])
def test_notebook_study_apps_fit_a_laptop_and_a_desktop(browser, lab, notebook):
    """Issue 27 item 3 in JupyterLab: free play and the study app, as a student runs the notebook."""
    page = _lab_page(browser, lab, notebook)
    shots, tag = lab["artifacts"], notebook[:2]
    page.locator(".lsa-study-view").first.wait_for(state="visible", timeout=240_000)
    page.wait_for_function(
        "document.querySelector('.jp-Notebook-ExecutionIndicator')?.dataset.status === 'idle'", timeout=240_000)
    play_root = ".jp-OutputArea:has(.lsa-play-view)"
    page.locator(".lsa-play-start").first.click()
    page.locator(".lsa-play-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
    time.sleep(1.0)
    problems = page.evaluate(LAYOUT_PROBLEMS, [play_root, [".lsa-play-view"], NOTEBOOK])
    page.screenshot(path=shots / f"40-lab-{tag}-free-play-at-start-1280x720.png")
    assert problems == [], f"free play right after Start, 1280×720: {problems}"
    check_layout(page, shots, f"41-lab-{tag}-free-play", [".lsa-play-view"], play_root, NOTEBOOK)
    page.locator(".lsa-play-start").first.click()  # stop free play

    study_root = ".jp-OutputArea:has(.lsa-study-view)"
    page.locator(".lsa-study-id input").scroll_into_view_if_needed()
    _begin(page, "P953")
    _resume_code(page)
    page.locator(".lsa-study-go").click()
    page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
    time.sleep(1.0)
    problems = page.evaluate(LAYOUT_PROBLEMS, [study_root, PLAY, NOTEBOOK])
    page.screenshot(path=shots / f"42-lab-{tag}-study-at-start-1280x720.png")
    assert problems == [], f"the study right after Start trial, 1280×720: {problems}"
    check_layout(page, shots, f"43-lab-{tag}-study-play", PLAY, study_root, NOTEBOOK)
    if tag == "03":
        submit = page.locator(".lsa-q-submit")
        page.locator(".lsa-study-view .lsa-keys-pad").first.focus()
        assert _hold_until(page, "ArrowRight", submit.is_visible, 30.0), "the trial never reached its pause"
        check_layout(page, shots, f"44-lab-{tag}-study-pause", PAUSE, study_root, NOTEBOOK)
    else:
        assert page.locator(study_root, has_text="Goal 1, the blue box on the right").count() == 1
    page.context.close()

"""The classroom path in a real browser: JupyterLab in headless Chromium, driven by Playwright.

nbval proves the notebooks execute; this proves a student's keys and controller move the
agent, the study pauses and takes clicked answers, and the trial log lands on disk.
Chromium comes from Debian (no Playwright browser download). Without it the test skips
with its reason, except under CI=true, where a skip would hide the classroom path: there
it fails.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import secrets
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import pytest
from serving import free_port, serving

ROOT = Path(__file__).resolve().parents[2]
CI = os.environ.get("CI") == "true"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]

# A game controller the page believes in: ipywidgets.Controller polls navigator.getGamepads().
FAKE_GAMEPAD = """
window.__pad = {id: 'lsa test pad', index: 0, mapping: 'standard', connected: true, timestamp: 0,
                buttons: Array.from({length: 16}, () => ({value: 0, pressed: false})), axes: [0, 0, 0, 0]};
Object.defineProperty(navigator, 'getGamepads', {value: () => [window.__pad, null, null, null]});
window.addEventListener('load', () => {
  const e = new Event('gamepadconnected'); e.gamepad = window.__pad; window.dispatchEvent(e);
});
"""


def chromium() -> str | None:
    """Debian's chromium, installed with apt when we are root and it is missing."""
    found = shutil.which("chromium")
    if found is None and os.geteuid() == 0 and shutil.which("apt-get"):
        subprocess.run(["apt-get", "install", "-y", "-qq", "chromium"], capture_output=True,
                       env={**os.environ, "DEBIAN_FRONTEND": "noninteractive"})
        found = shutil.which("chromium")
    return found


CHROMIUM = chromium()
try:
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
    from playwright.sync_api import sync_playwright
except ImportError:  # pragma: no cover - the lock installs it
    sync_playwright = None
REASON = ("Debian's chromium is not installed (apt-get install chromium)" if CHROMIUM is None
          else "the playwright package is missing" if sync_playwright is None else "")
if REASON and CI:
    raise RuntimeError(f"CI must run the browser test: {REASON}")
pytestmark = pytest.mark.skipif(bool(REASON), reason=REASON)


def _artifacts(work: Path) -> Path:
    """Screenshots go to ``$LSA_BROWSER_SHOTS`` if set (to keep them), else to the run's temporary folder."""
    folder = Path(os.environ.get("LSA_BROWSER_SHOTS") or work / "artifacts")
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@contextlib.contextmanager
def running_lab():
    """JupyterLab on 127.0.0.1 with a token, serving a copy of the notebooks."""
    work = Path(tempfile.mkdtemp(prefix="lsa-browser-"))
    shutil.copytree(ROOT / "notebooks", work / "notebooks")
    shutil.copy(WHAT_IF_APPS, work / "notebooks")
    settings = work / "settings" / "@jupyterlab" / "apputils-extension"
    settings.mkdir(parents=True)
    (settings / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    artifacts = _artifacts(work)
    port, token = free_port(), secrets.token_hex(16)
    env = {k: v for k, v in os.environ.items() if k not in ("LSA_HEADLESS", "LSA_FAST")}
    # fast mode keeps notebook 07's checks and sweep small; outputs go to the temporary folder, or to make test's
    # shared one (LSA_TEST_OUT), so that the small cohorts simulated here serve nbval afterwards
    env.update(LSA_FAST="1", LSA_OUT=os.environ.get("LSA_TEST_OUT") or str(work / "out"))
    env.update(LSA_LOG_ROOT=str(work / "logs"), JUPYTERLAB_SETTINGS_DIR=str(work / "settings"),
               JUPYTER_RUNTIME_DIR=str(work / "runtime"))
    cmd = [str(Path(sys.executable).with_name("jupyter")), "lab", "--no-browser", "--ip=127.0.0.1",
           f"--port={port}", f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={work / 'notebooks'}",
           "--LabApp.expose_app_in_browser=True", "--allow-root"]
    server = subprocess.Popen(cmd, env=env, stdout=open(work / "lab.log", "w"), stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    with serving(server, f"{url}/api/status?token={token}", f"JupyterLab did not start; see {work / 'lab.log'}"):
        print(f"\nbrowser test artifacts: {artifacts}")
        yield {"url": url, "token": token, "logs": work / "logs", "artifacts": artifacts, "log": work / "lab.log"}


# The fixtures ``lab`` (one JupyterLab per worker) and ``browser`` are tests/conftest.py's.


def _open(browser, lab, notebook: str):
    context = browser.new_context(viewport={"width": 1500, "height": 1100})
    context.add_init_script(FAKE_GAMEPAD)
    page = context.new_page()
    # a fresh workspace per notebook, so JupyterLab restores no other tab behind it
    workspace = notebook.split("-")[0]
    page.goto(f"{lab['url']}/lab/workspaces/{workspace}/tree/{notebook}?reset&token={lab['token']}")
    return run_all(page)


def run_all(page):
    """Wait for the notebook open in ``page`` to be ready, then run all its cells."""
    page.wait_for_function("window.jupyterapp && document.querySelector('.jp-Notebook')", timeout=120_000)
    page.wait_for_function(
        "document.querySelector('.jp-Notebook-ExecutionIndicator')?.dataset.status === 'idle'", timeout=120_000)
    time.sleep(3)  # let the notebook settle its kernel connection before taking commands
    # A loaded machine can drop the command (two fresh-clone CI runs: the kernel then sat at 0 s of CPU while the
    # test waited for its view). The frontend marks a queued cell [*] at once, however slow the kernel, so a command
    # that leaves no cell marked within 30 s was lost and is sent again; one that was taken is never sent twice.
    # (stored outputs keep their old numbers, so only the queued mark tells; the first cell imports lsa, which
    # keeps the later cells marked for seconds)
    started = "[...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')].some(p => p.textContent.includes('[*]'))"
    for _ in range(3):
        page.locator(".jp-Notebook").first.click()  # run-all acts on the focused notebook
        page.keyboard.press("Escape")
        # fire and forget: the command's promise settles only when every cell has run
        page.evaluate("() => { window.jupyterapp.commands.execute('notebook:run-all-cells'); }")
        try:
            page.wait_for_function(started, timeout=30_000)
            return page
        except PlaywrightTimeout:
            print("run-all left no cell queued; sending it again")
    raise AssertionError("JupyterLab never queued the notebook's cells (run-all sent three times)")


def _live_view(browser, lab, notebook: str, timeout: float = 600_000):
    """Open ``notebook``, run it, and return the page and its live view once shown. The timeout is a ceiling against
    a hang only: on a fresh clone, the first notebook JupyterLab opens beside make test's notebooks under nbval took
    over 120 s to show its view (CI, 2 cores); a failure leaves a screenshot of the page."""
    page = _open(browser, lab, notebook)
    view = page.locator(".lsa-play-view").first
    try:
        view.wait_for(state="visible", timeout=timeout)
    except Exception:
        page.screenshot(path=lab["artifacts"] / f"00-{notebook.split('-')[0]}-no-live-view.png", full_page=True)
        raise
    view.scroll_into_view_if_needed()
    return page, view


def _state(page, css=".lsa-play-status") -> tuple[float, list[float]]:
    status = page.locator(css, has_text="t =")
    status.wait_for(timeout=20_000)  # empty until the loop's first frame after Start
    text = status.inner_text()
    t = float(re.search(r"t = *([\d.]+) s", text).group(1))
    return t, [float(v) for v in re.findall(r"[xyz] (-?[\d.]+)", text)]


def _velocity(page, seconds: float) -> list[float]:
    """Velocity of the agent (status units per simulated second) over ``seconds`` of wall time."""
    t0, s0 = _state(page)
    time.sleep(seconds)
    t1, s1 = _state(page)
    return [(b - a) / (t1 - t0) for a, b in zip(s0, s1, strict=True)]


def _hold(page, key: str, seconds: float, css=".lsa-play-status") -> list[float]:
    """Hold ``key`` down and measure the velocity it produces once held. The measurement waits for the kernel to
    show that the key took effect, not for a fixed time: first the previous key's release ("stick released"), then
    this key ("you steer"). On a loaded machine a key event can reach the kernel seconds late: a CR5 up arrow read
    -8.0 mm/s in a fresh-clone make test after a fixed half-second wait, the robot's own motion."""
    status = page.locator(css)
    status.filter(has_text="stick released").wait_for(timeout=20_000)
    page.keyboard.down(key)
    try:
        status.filter(has_text="you steer").wait_for(timeout=20_000)
        return _velocity(page, seconds)
    finally:
        page.keyboard.up(key)


SCROLLER = ".jp-WindowedPanel-outer"  # the notebook's scrolling element


def _notebook_position(page) -> tuple[float, int]:
    """How far the notebook is scrolled (px) and which cell is active: keys reaching JupyterLab change them."""
    return page.evaluate(f"""() => [document.querySelector('{SCROLLER}').scrollTop,
                                     window.jupyterapp.shell.currentWidget.content.activeCellIndex]""")


def _truncated_labels(page) -> list[str]:
    """Widget labels whose text does not fit (shown with an ellipsis)."""
    return page.evaluate("""() => Array.from(document.querySelectorAll(
        '.jp-OutputArea .widget-label, .jp-OutputArea .widget-label-basic, .jp-OutputArea label'))
        .filter(e => e.offsetParent !== null && e.scrollWidth > e.clientWidth + 1).map(e => e.textContent)""")


def _run_last_cell(page) -> None:
    page.evaluate("""() => { const nb = window.jupyterapp.shell.currentWidget.content;
                             nb.activeCellIndex = nb.widgets.length - 1;
                             window.jupyterapp.commands.execute('notebook:run-cell'); }""")


def _hold_until(page, keys: str | tuple[str, ...], done, seconds: float = 60.0) -> bool:
    """Hold ``keys`` (one or several) until ``done()`` or ``seconds`` pass; whether it came true."""
    keys = (keys,) if isinstance(keys, str) else keys
    for key in keys:
        page.keyboard.down(key)
    try:
        deadline = time.time() + seconds
        while not done() and time.time() < deadline:
            time.sleep(0.25)
        return bool(done())
    finally:
        for key in keys:
            page.keyboard.up(key)


def _to_goal(page) -> tuple[str, str]:
    """The keys that steer the plane trial under way on to the goal its instruction names: right, with up for Goal 0
    (above the start on screen) or down for Goal 1. Right alone, held from the midpoint pause, leaves some λ = 5
    trials in the other goal's region, which ends no trial, until the 60 s timeout; with the second key every
    condition ends at its goal (within 17 simulated seconds over 20 seeds each), so the trial ends the same way,
    and soon, whichever order the session's fresh seed gives."""
    message = page.locator(".lsa-study-message", has_text="move to Goal")
    message.wait_for(timeout=15_000)
    goal = int(re.search(r"move to Goal (\d)", message.inner_text()).group(1))
    return "ArrowRight", ("ArrowUp", "ArrowDown")[goal]


def play_study_trial(page, participant: str, record: Path, shots: Path, prefix: str = "") -> dict:
    """A participant's first study trial, as a student plays it: ID, Begin, Start trial, the
    right arrow to the midpoint pause, Yes and Goal 1 clicked, on to the goal. Returns the
    trial record once it is on disk."""
    page.locator(".lsa-study-id input").fill(participant)
    page.locator(".lsa-study-begin").click()
    page.locator(".lsa-study-go").click()
    page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
    to_goal = _to_goal(page)
    submit = page.locator(".lsa-q-submit")
    assert _hold_until(page, "ArrowRight", submit.is_visible, 30.0), "the trial never reached its pause"
    page.screenshot(path=shots / f"{prefix}04-midpoint-questions.png")
    page.locator(".lsa-q-understood button", has_text="Yes").click()
    page.locator(".lsa-q-goal button", has_text="Goal 1").click()
    page.locator(".lsa-q-submit:enabled").wait_for(timeout=5_000)
    submit.click()
    page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
    assert _hold_until(page, to_goal, record.exists), f"the finished trial was not logged to {record}"
    page.screenshot(path=shots / f"{prefix}05-trial-logged.png")
    return json.loads(record.read_text())


def export_session(page, shots: Path, prefix: str = "") -> Path:
    """Click "Export my session" and return the zip the browser downloaded."""
    button = page.locator(".lsa-study-export")
    button.scroll_into_view_if_needed()
    with page.expect_download(timeout=30_000) as download:
        button.click()
    page.screenshot(path=shots / f"{prefix}05c-exported.png")
    arrived = shots / f"{prefix}{download.value.suggested_filename}"
    download.value.save_as(arrived)
    return arrived


def test_plane_study_in_the_browser(browser, lab):
    page, view = _live_view(browser, lab, "03-plane-study.ipynb")
    shots = lab["artifacts"]
    # item 4: with nothing logged yet, the last cell says so (no LogError, nobody else's trials)
    empty = page.get_by_text("No trials of yours yet")
    empty.wait_for(timeout=120_000)
    empty.scroll_into_view_if_needed()
    page.screenshot(path=shots / "01-plane-notebook-no-session-yet.png")
    view.scroll_into_view_if_needed()

    # item 1: Start hands the keyboard to the view; the pointer stays on the button (and then moves
    # off the view entirely), yet the keys steer, and none reaches JupyterLab
    start = page.locator(".lsa-play-start")
    start.click()
    page.locator(".lsa-play-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
    before = _notebook_position(page)
    page.mouse.move(5, 600)  # over JupyterLab's side bar, far from the view
    vx, vy = _hold(page, "ArrowRight", 2.0)
    page.screenshot(path=shots / "02-keyboard-right-pointer-elsewhere.png")
    # the user pushes right at 50 px/s with β = 0.6; the robot's share also heads right
    assert 35.0 < vx < 55.0, (vx, vy)
    assert _notebook_position(page) == before, "the arrow key scrolled the notebook or moved its cell selection"
    assert "keyboard: the view has it" in page.locator(".lsa-play-status").inner_text()

    vx, vy = _hold(page, "ArrowDown", 1.5)
    assert vy > 10.0, f"the down key did not move the agent down: vy = {vy:.1f} px/s"
    assert _notebook_position(page) == before

    page.evaluate("window.__pad.axes = [0, 1, 0, 0]; window.__pad.timestamp += 1")
    time.sleep(0.5)
    vx, vy = _velocity(page, 1.5)
    page.evaluate("window.__pad.axes = [0, 0, 0, 0]")
    page.screenshot(path=shots / "03-gamepad-down.png")
    assert vy > 10.0, f"the game controller's stick did not move the agent down: vy = {vy:.1f} px/s"
    status = page.locator(".lsa-play-status").inner_text()
    rate = float(re.search(r"([\d.]+) frames/s", status).group(1))
    print(f"2D live view: {rate:.1f} frames/s in the browser (kernel loop, with the page connected)")
    # the loop runs; its rate against the study's 30 Hz is benchmarks/bench_ui.py's (machines differ 3-4x)
    assert rate > 0.0, status
    page.keyboard.press("Escape")  # gives the keyboard back: the view says so
    page.locator(".lsa-play-view .lsa-keys-pad:not(:focus)").wait_for(timeout=5_000)
    start.click()  # stop free play

    # item 6: the study form's feedback
    assert _truncated_labels(page) == []
    assert "Connect gamepad" not in page.inner_text("body")
    page.locator(".lsa-study-begin").click()  # no ID yet
    page.locator(".lsa-study-message", has_text="Enter a participant ID").wait_for(timeout=10_000)
    page.locator(".lsa-study-id input").fill("P801")
    page.locator(".lsa-study-begin").click()
    page.locator(".lsa-study-go").click()
    assert page.locator(".lsa-study-begin").is_disabled(), "Begin must be locked while a session runs"
    study_keys = page.locator(".lsa-study-view .lsa-keys-pad:focus")
    study_keys.wait_for(timeout=10_000)  # Start trial hands the keyboard to the view
    to_goal = _to_goal(page)
    page.mouse.move(5, 600)  # the pointer nowhere near the view: the keys still steer
    submit = page.locator(".lsa-q-submit")
    assert _hold_until(page, "ArrowRight", submit.is_visible, 30.0), "the trial never reached its pause"
    page.screenshot(path=shots / "04-midpoint-questions.png")
    assert submit.is_disabled(), "Continue must wait for both answers"
    page.locator(".lsa-q-understood button", has_text="Yes").click()
    time.sleep(0.5)  # the kernel's answer to the click has arrived
    assert submit.is_disabled(), "Continue must wait for both answers"
    page.locator(".lsa-q-goal button", has_text="Goal 1").click()
    page.locator(".lsa-q-submit:enabled").wait_for(timeout=5_000)
    submit.click()
    study_keys.wait_for(timeout=10_000)  # and back to the view once the questions are answered
    record = lab["logs"] / "plane" / "P801" / "trial-001.json"
    assert _hold_until(page, to_goal, record.exists), "the finished trial was not logged"
    saved = page.locator(".lsa-study-saved", has_text="Trial 1 of 18 saved")
    saved.wait_for(timeout=10_000)
    time.sleep(3)  # the next trial's instructions are up, and the saved line is still there
    assert saved.is_visible() and "Trial 2 of 18" in page.locator(".lsa-study-message").inner_text()
    page.screenshot(path=shots / "05-trial-logged.png")
    logged = json.loads(record.read_text())
    assert logged["understood"] is True and logged["inferred_goal_answer"] == 1
    assert logged["participant"] == "P801" and logged["synthetic"] is False

    # item 4: the last cell now shows this student's own trial, and only theirs
    _run_last_cell(page)
    own = page.locator(".jp-Cell").last.locator(".jp-OutputArea-output table")
    try:
        own.wait_for(timeout=30_000)
    except Exception:
        page.locator(".jp-Cell").last.scroll_into_view_if_needed()
        page.screenshot(path=shots / "05b-my-session-fail.png")
        print(page.locator(".jp-Cell").last.inner_text())
        raise
    own.scroll_into_view_if_needed()
    page.screenshot(path=shots / "05b-my-session.png")
    rows = own.locator("tbody tr")
    assert rows.count() == 1 and "P801" in rows.first.inner_text()
    # "Export my session": one click, and the zip arrives through the browser's download
    arrived = export_session(page, shots)
    assert arrived.name == "lsa-plane-P801.zip"
    with zipfile.ZipFile(arrived) as zf:
        assert zf.read("plane/P801/trial-001.json") == record.read_bytes()
    page.context.close()


def test_cr5_study_in_the_browser(browser, lab):
    page, view = _live_view(browser, lab, "04-cr5-study.ipynb")
    shots = lab["artifacts"]
    page.wait_for_function(
        "document.querySelector('.jp-Notebook-ExecutionIndicator')?.dataset.status === 'idle'", timeout=180_000)
    view.scroll_into_view_if_needed()
    picture = view.locator(".lsa-arm3d canvas")  # the scene drawn in the browser (lsa.study.arm3d)
    assert picture.bounding_box()["width"] >= 640, "the camera view is too small to see the tool move"
    assert _truncated_labels(page) == []
    before = view.locator(".lsa-arm3d").get_attribute("data-frame")
    start = page.locator(".lsa-play-start").first
    where = start.bounding_box()
    start.click()
    time.sleep(0.5)
    moved = start.bounding_box()
    assert abs(moved["y"] - where["y"]) < 3 and abs(moved["x"] - where["x"]) < 3, ("Start jumped", where, moved)
    page.mouse.move(5, 600)  # keys go to the view wherever the pointer is
    vx, vy, vz = _hold(page, "ArrowRight", 2.0)  # right in the picture: away from the robot, +x
    page.screenshot(path=shots / "06-cr5-camera.png")
    assert view.locator(".lsa-arm3d").get_attribute("data-frame") != before, "the camera view did not update"
    assert vx > 20.0, f"the right arrow did not move the tool point along +x: {vx:.1f} mm/s"
    vx, vy, vz = _hold(page, "ArrowUp", 2.0)  # up in the picture: away from the viewer, +y
    assert vy > 10.0, f"the up arrow did not move the tool away from the viewer (+y): {vy:.1f} mm/s"
    # the robot alone (stick released) lowers the tool toward the boxes; the right stick pushed up
    # must raise it against the robot's share
    *_, vz_released = _velocity(page, 1.0)
    page.evaluate("window.__pad.axes = [0, 0, 0, -1]")
    time.sleep(0.3)
    *_, vz_stick = _velocity(page, 1.0)
    page.evaluate("window.__pad.axes = [0, 0, 0, 0]")
    page.screenshot(path=shots / "07-cr5-gamepad-up.png")
    assert vz_stick - vz_released > 15.0, (vz_released, vz_stick)
    start.click()
    # the study form before a session: the scene and its caption, never a broken-image icon
    study = page.locator(".lsa-study-view .lsa-arm3d canvas").first
    study.scroll_into_view_if_needed()
    page.locator(".lsa-study-view .lsa-arm3d-banner", has_text="Start trial").wait_for(timeout=10_000)
    page.screenshot(path=shots / "07b-cr5-study-form.png")
    page.context.close()


def _figure_digest(page, study: str) -> str:
    """A digest of the what-if figure's pixels as the browser shows them (so a redraw of the same picture is not a change)."""
    selector = f".lsa-whatif-{study} img.lsa-whatif-figure"
    page.wait_for_function(f"(e => e && e.complete && e.naturalWidth > 0)(document.querySelector('{selector}'))",
                           timeout=30_000)
    return page.evaluate("""study => {
      const img = document.querySelector(`.lsa-whatif-${study} img.lsa-whatif-figure`);
      const canvas = document.createElement('canvas');
      canvas.width = img.naturalWidth; canvas.height = img.naturalHeight;
      const ctx = canvas.getContext('2d'); ctx.drawImage(img, 0, 0);
      const px = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      let h = 0;
      for (let i = 0; i < px.length; i += 4) h = (Math.imul(h, 31) + px[i] + 7 * px[i + 1] + 13 * px[i + 2]) | 0;
      return `${canvas.width}x${canvas.height}:${h}`;
    }""", study)


def _drag(page, lab, study: str, slider: str) -> tuple[str, str, float, str]:
    """Drag one slider of the ``study`` what-if app a little: the readout before and after, the seconds from the
    release to the new figure (printed, not judged: ``benchmarks/bench_ui.py`` holds the aims) and the status."""
    app = page.locator(f".lsa-whatif-{study}")
    figure = app.locator("img.lsa-whatif-figure")
    figure.scroll_into_view_if_needed()
    page.evaluate("""study => {
      window.__changed = null; window.__released = null;
      new MutationObserver(() => { window.__changed = performance.now(); })
        .observe(document.querySelector(`.lsa-whatif-${study} img.lsa-whatif-figure`),
                 {attributes: true, attributeFilter: ['src']});
      document.addEventListener('pointerup', () => { window.__released = performance.now(); }, {capture: true});
    }""", study)
    readout = app.locator(f".lsa-whatif-{slider} .widget-readout")
    handle = app.locator(f".lsa-whatif-{slider} .noUi-handle").first
    handle.scroll_into_view_if_needed()
    time.sleep(0.5)  # let the notebook finish scrolling (and render the cell) before reading the handle
    before = readout.inner_text()
    assert before, f"the {study} slider {slider} shows no value"
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 12, y, steps=4)  # a few steps along the track
    page.mouse.up()
    try:
        # a ceiling against a hang only; how fast the redraw is, is benchmarks/bench_ui.py's question
        page.wait_for_function("window.__changed !== null && window.__released !== null", timeout=30_000)
    except Exception:
        print(f"what-if {study}: no redraw seen; changed, released =",
              page.evaluate("[window.__changed, window.__released]"), readout.inner_text(),
              app.locator(".lsa-whatif-status").inner_text(), box)
        page.screenshot(path=lab["artifacts"] / f"08-what-if-{study}-fail.png")
        raise
    latency = page.evaluate("(window.__changed - window.__released) / 1000")
    figure.scroll_into_view_if_needed()
    page.screenshot(path=lab["artifacts"] / f"08-what-if-{study}.png")
    return before, readout.inner_text(), latency, app.locator(".lsa-whatif-status").inner_text()


# Notebook 07's two what-if apps alone: the browser drags their sliders, and nbval runs notebook 07 whole.
WHAT_IF_APPS = ROOT / "tests" / "notebooks" / "what-if-apps.ipynb"


def test_the_what_if_apps_notebook_builds_them_as_notebook_07_does():
    import nbformat

    def code(path):
        return [c.source for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code"]

    apps = [c for c in code(WHAT_IF_APPS) if "WhatIfApp(" in c]
    assert len(apps) == 2 and all(c in code(ROOT / "notebooks" / "07-what-if.ipynb") for c in apps)


def test_what_if_redraws_after_slider_release(browser, lab):
    page = _open(browser, lab, WHAT_IF_APPS.name)
    # ceilings against a hang only: on a loaded 2-core machine a first cohort with an empty cache took minutes
    page.locator(".lsa-whatif-plane img.lsa-whatif-figure").wait_for(state="visible", timeout=600_000)
    # the cells after the apps must finish: a busy kernel cannot answer the slider
    page.wait_for_function(
        "document.querySelector('.jp-Notebook-ExecutionIndicator')?.dataset.status === 'idle'", timeout=600_000)
    for study, slider in (("plane", "beta_min"), ("cr5", "lam_1")):
        status_before = page.locator(f".lsa-whatif-{study} .lsa-whatif-status").inner_text()
        picture_before = _figure_digest(page, study)
        before, after, latency, status = _drag(page, lab, study, slider)
        print(f"what-if {study}: {slider} {before} -> {after}, figure updated {latency:.2f} s after release "
              f"(aims: benchmarks/bench_ui.py); {status}")
        assert after != before, f"the drag did not move the {study} slider"
        assert latency > 0, f"the {study} figure changed before the slider was released"
        assert "synthetic trials re-simulated" in status and status != status_before, status
        assert _figure_digest(page, study) != picture_before, f"the {study} figure shows the same numbers"
    page.context.close()


@contextlib.contextmanager
def running_study(study: str, root: Path):
    """``python -m lsa.serve`` (what ``make study`` runs) on a free port, the short protocol."""
    port = free_port()
    log = root.parent / f"voila-{study}.log"
    env = {k: v for k, v in os.environ.items() if k not in ("LSA_HEADLESS", "LSA_FAST")}
    server = subprocess.Popen([sys.executable, "-m", "lsa.serve", "--study", study, "--root", str(root),
                               "--protocol", "short", "--port", str(port)], env=env, cwd=ROOT,
                              stdout=open(log, "w"), stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}/"
    with serving(server, url, f"Voilà did not start; see {log}"):
        yield url


@contextlib.contextmanager
def participant_page(browser, study: str, prefix: str):
    """``make study`` for ``study`` on a fresh log root, and a 1440 × 900 page showing its form, ready for an ID:
    the page, its ID field, the server's URL, the screenshot folder and the log root."""
    work = Path(tempfile.mkdtemp(prefix=prefix))
    shots, root = _artifacts(work), work / "logs"
    with running_study(study, root) as url:
        page = browser.new_page(viewport={"width": 1440, "height": 900})
        page.goto(url)
        ident = page.locator(".lsa-study-id input")
        ident.wait_for(timeout=120_000)
        yield page, ident, url, shots, root


def test_participant_app_in_voila_from_the_form_to_the_saved_log(browser):
    with participant_page(browser, "plane", "lsa-voila-") as (page, ident, _, shots, root):
        page.screenshot(path=shots / "10-voila-form.png")
        text = page.inner_text("body")
        # a participant sees no code, no overlay, no belief, no λ
        assert page.locator(".jp-CodeCell .jp-InputArea, .cm-editor, .jp-InputPrompt").count() == 0
        for hidden in ("participant_app", "import", "b(goal", "belief", "β", "λ", "Connect gamepad"):
            assert hidden not in text, f"the participant app shows {hidden!r}"
        ident.fill("P901")
        page.locator(".lsa-study-begin").click()
        code = page.locator(".lsa-study-resume-code", has_text="Your resume code")
        code.wait_for(timeout=10_000)
        code = re.search(r"[A-Z2-9]{4}-[A-Z2-9]{4}", code.inner_text()).group(0)
        page.locator(".lsa-study-go").click()
        keys = page.locator(".lsa-study-view .lsa-keys-pad:focus")
        keys.wait_for(timeout=10_000)
        to_goal = _to_goal(page)
        submit = page.locator(".lsa-q-submit")
        assert _hold_until(page, "ArrowRight", submit.is_visible, 30.0), "the trial never reached its pause"
        page.screenshot(path=shots / "11-voila-question.png")
        page.locator(".lsa-q-understood button", has_text="Yes").click()
        page.locator(".lsa-q-goal button", has_text="Goal 0").click()
        submit.click()
        keys.wait_for(timeout=10_000)
        record = root / "plane" / "P901" / "trial-001.json"
        assert _hold_until(page, to_goal, record.exists), "the finished trial was not logged"
        page.locator(".lsa-study-saved", has_text="Trial 1 of 6 saved").wait_for(timeout=10_000)
        page.screenshot(path=shots / "12-voila-saved.png")
        logged = json.loads(record.read_text())
        assert logged["participant"] == "P901" and logged["synthetic"] is False
        assert logged["understood"] is True and logged["inferred_goal_answer"] == 0

        # the same ID again, in a fresh page: refused in the form's words, then resumed with its checkbox and code
        page.reload()
        ident.wait_for(timeout=120_000)
        ident.fill("P901")
        page.locator(".lsa-study-begin").click()
        message = page.locator(".lsa-study-message", has_text="already has 1 saved trial")
        message.wait_for(timeout=10_000)
        assert "resume=True" not in message.inner_text() and "resume this participant" in message.inner_text()
        page.screenshot(path=shots / "13-voila-id-taken.png")
        page.locator(".lsa-study-resume input").check()
        page.locator(".lsa-study-code input").fill(code)
        page.locator(".lsa-study-begin").click()
        page.locator(".lsa-study-message", has_text="Trial 2 of 6").wait_for(timeout=10_000)
        page.close()


# WebGL refused, as in a browser without it: the CR5 scene cannot start and the app must fall back to the picture
NO_WEBGL = """
const _getContext = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
  return /webgl/i.test(kind) ? null : _getContext.call(this, kind, ...rest);
};
"""


def _scene_pixels(page, canvas, points) -> list[list[int]]:
    """RGB of the scene's canvas at CSS pixel ``points`` (the canvas keeps its last drawing buffer)."""
    return page.evaluate("""([c, points]) => {
        const copy = document.createElement('canvas'); copy.width = c.width; copy.height = c.height;
        const ctx = copy.getContext('2d'); ctx.drawImage(c, 0, 0);
        const k = c.width / c.clientWidth;
        return points.map(([x, y]) => Array.from(ctx.getImageData(Math.round(x * k), Math.round(y * k), 1, 1).data.slice(0, 3)));
    }""", [canvas.element_handle(), points])


def test_cr5_trial_in_the_browser_drawn_scene(browser):
    """A CR5 participant plays a trial in Voilà on the scene three.js draws in the browser: labelled goal boxes in
    the study's colours where pybullet's camera sees them, frames arriving while the keys steer, the trial logged.
    Then a browser without WebGL gets the camera picture and one line saying why."""
    import numpy as np

    from lsa.sim.worlds.arm import BOX_SIZE, STUDY_GOAL_COLOURS, TABLE_TOP
    from lsa.study.session import CR5

    with participant_page(browser, "cr5", "lsa-voila-cr5-") as (page, ident, url, shots, root):
        scene = page.locator(".lsa-study-view .lsa-arm3d canvas")
        scene.wait_for(timeout=60_000)
        page.locator(".lsa-arm3d-banner", has_text="Start trial").wait_for(timeout=10_000)
        page.screenshot(path=shots / "20-cr5-scene-form.png")
        box = scene.bounding_box()
        assert box["width"] >= 640 and box["height"] >= 480, box
        assert page.locator(".lsa-study-view img.widget-image").count() == 0, "the picture is shown, not the scene"
        assert page.locator(".lsa-arm3d-notice").inner_text().strip() == ""
        # the goal boxes where pybullet's own camera projects them, in the study's colours, labelled
        world = CR5.make_world(CR5.preset)
        try:
            centres = np.column_stack([world.goals[:, :2], np.full(2, TABLE_TOP + BOX_SIZE / 2)])
            pixels = world.project(centres, int(box["width"]), int(box["height"]))
        finally:
            world.close()
        seen = _scene_pixels(page, scene, pixels.tolist())
        for i, (rgb, want) in enumerate(zip(seen, STUDY_GOAL_COLOURS, strict=True)):
            hue = np.asarray(want[:3]) * 255
            # shading darkens a face, never changes which channel leads
            assert np.argmax(rgb) == np.argmax(hue) and np.argmin(rgb) == np.argmin(hue), (i, rgb, hue)
        labels = page.locator(".lsa-arm3d-label")
        assert labels.all_inner_texts() == ["Goal 0", "Goal 1"]
        for i, label in enumerate(labels.all()):
            tag = label.bounding_box()
            inside = box["x"] <= tag["x"] and tag["x"] + tag["width"] <= box["x"] + box["width"]
            assert inside and box["y"] <= tag["y"], (i, tag, box)
            # Goal 0 (left box) labelled to its left, Goal 1 to its right
            centre_x = box["x"] + pixels[i][0]
            assert (tag["x"] + tag["width"] < centre_x) if i == 0 else (tag["x"] > centre_x), (i, tag, centre_x)

        ident.fill("P902")
        page.locator(".lsa-study-begin").click()
        page.locator(".lsa-study-go").click()
        page.locator(".lsa-study-view .lsa-keys-pad:focus").wait_for(timeout=10_000)
        goal = 0 if "Goal 0" in page.locator(".lsa-study-message").inner_text() else 1
        frame0 = int(page.locator(".lsa-arm3d").get_attribute("data-frame"))
        ratings = page.locator(".lsa-r-box")
        # toward the boxes: right (+x), S lowers the tool; Goal 1 also lies toward the viewer (down arrow)
        keys = ["ArrowRight", "s"] + (["ArrowDown"] if goal == 1 else [])
        for key in keys:
            page.keyboard.down(key)
        try:
            time.sleep(3.0)
            page.screenshot(path=shots / "21-cr5-scene-playing.png")
            frame1 = int(page.locator(".lsa-arm3d").get_attribute("data-frame"))
            assert frame1 > frame0 + 10, f"the scene got frames {frame0} then {frame1}: it did not follow the arm"
            deadline = time.time() + 70
            while not ratings.is_visible() and time.time() < deadline:
                time.sleep(0.25)
        finally:
            for key in keys:
                page.keyboard.up(key)
        assert ratings.is_visible(), "the CR5 trial never ended"
        page.screenshot(path=shots / "22-cr5-scene-ended.png")
        for name in ("intuitive", "collab"):
            page.locator(f".lsa-r-{name} button", has_text="is my answer").click()
        page.locator(".lsa-r-submit").click()
        record = root / "cr5" / "P902" / "trial-001.json"
        page.locator(".lsa-study-saved", has_text="Trial 1 of").wait_for(timeout=20_000)
        logged = json.loads(record.read_text())
        assert logged["participant"] == "P902" and logged["synthetic"] is False
        assert page.locator(".lsa-study-view img.widget-image").count() == 0, "the scene fell back during play"
        page.close()

        # no WebGL: the camera picture instead, and one line saying why
        context = browser.new_context(viewport={"width": 1440, "height": 900})
        context.add_init_script(NO_WEBGL)
        page = context.new_page()
        page.goto(url)
        page.locator(".lsa-study-id input").wait_for(timeout=120_000)
        notice = page.locator(".lsa-arm3d-notice", has_text="camera picture")
        notice.wait_for(timeout=30_000)
        assert "no WebGL in this browser" in notice.inner_text()
        assert notice.bounding_box()["height"] < 30, "the reason takes more than one line"
        picture = page.locator(".lsa-study-view img.widget-image")
        picture.wait_for(timeout=30_000)
        page.wait_for_function("e => e.complete && e.naturalWidth > 0", arg=picture.element_handle(), timeout=30_000)
        page.screenshot(path=shots / "23-cr5-no-webgl-fallback.png")
        context.close()

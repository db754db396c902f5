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
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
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
    from playwright.sync_api import sync_playwright
except ImportError:  # pragma: no cover - the lock installs it
    sync_playwright = None
REASON = ("Debian's chromium is not installed (apt-get install chromium)" if CHROMIUM is None
          else "the playwright package is missing" if sync_playwright is None else "")
if REASON and CI:
    raise RuntimeError(f"CI must run the browser test: {REASON}")
pytestmark = pytest.mark.skipif(bool(REASON), reason=REASON)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def running_lab():
    """JupyterLab on 127.0.0.1 with a token, serving a copy of the notebooks."""
    work = Path(tempfile.mkdtemp(prefix="lsa-browser-"))
    shutil.copytree(ROOT / "notebooks", work / "notebooks")
    settings = work / "settings" / "@jupyterlab" / "apputils-extension"
    settings.mkdir(parents=True)
    (settings / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    artifacts = work / "artifacts"
    artifacts.mkdir()
    port, token = _free_port(), secrets.token_hex(16)
    env = {k: v for k, v in os.environ.items() if k not in ("LSA_HEADLESS", "LSA_FAST")}
    # fast mode keeps notebook 07's checks and sweep small; outputs go to the temporary folder
    env.update(LSA_FAST="1", LSA_OUT=str(work / "out"))
    env.update(LSA_LOG_ROOT=str(work / "logs"), JUPYTERLAB_SETTINGS_DIR=str(work / "settings"),
               JUPYTER_RUNTIME_DIR=str(work / "runtime"))
    cmd = [str(Path(sys.executable).with_name("jupyter")), "lab", "--no-browser", "--ip=127.0.0.1",
           f"--port={port}", f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={work / 'notebooks'}",
           "--LabApp.expose_app_in_browser=True", "--allow-root"]
    server = subprocess.Popen(cmd, env=env, stdout=open(work / "lab.log", "w"), stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    for _ in range(120):
        try:
            urllib.request.urlopen(f"{url}/api/status?token={token}", timeout=1)
            break
        except OSError:
            time.sleep(0.5)
    else:
        server.kill()
        raise RuntimeError(f"JupyterLab did not start; see {work / 'lab.log'}")
    print(f"\nbrowser test artifacts: {artifacts}")
    try:
        yield {"url": url, "token": token, "logs": work / "logs", "artifacts": artifacts, "log": work / "lab.log"}
    finally:
        server.terminate()  # by its own PID
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()


@pytest.fixture(scope="module")
def lab():
    with running_lab() as served:
        yield served


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        yield b
        b.close()


def _open(browser, lab, notebook: str):
    context = browser.new_context(viewport={"width": 1500, "height": 1100})
    context.add_init_script(FAKE_GAMEPAD)
    page = context.new_page()
    # a fresh workspace per notebook, so JupyterLab restores no other tab behind it
    workspace = notebook.split("-")[0]
    page.goto(f"{lab['url']}/lab/workspaces/{workspace}/tree/{notebook}?reset&token={lab['token']}")
    page.wait_for_function("window.jupyterapp && document.querySelector('.jp-Notebook')", timeout=120_000)
    page.wait_for_function(
        "document.querySelector('.jp-Notebook-ExecutionIndicator')?.dataset.status === 'idle'", timeout=120_000)
    time.sleep(3)  # let the notebook settle its kernel connection before taking commands
    page.locator(".jp-Notebook").first.click()  # run-all acts on the focused notebook
    page.keyboard.press("Escape")
    # fire and forget: the command's promise settles only when every cell has run
    page.evaluate("() => { window.jupyterapp.commands.execute('notebook:run-all-cells'); }")
    return page


def _live_view(browser, lab, notebook: str, timeout: float):
    """Open ``notebook``, run it, and return the page and its live view once shown."""
    page = _open(browser, lab, notebook)
    view = page.locator(".lsa-play-view").first
    view.wait_for(state="visible", timeout=timeout)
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


def _hold(page, key: str, seconds: float) -> list[float]:
    """Hold ``key`` down and measure the velocity it produces."""
    page.keyboard.down(key)
    try:
        return _velocity(page, seconds)
    finally:
        page.keyboard.up(key)


def test_plane_study_in_the_browser(browser, lab):
    page, view = _live_view(browser, lab, "03-plane-study.ipynb", timeout=120_000)
    shots = lab["artifacts"]
    page.screenshot(path=shots / "01-plane-notebook.png")

    page.locator(".lsa-play-start").click()
    view.hover()
    vx, vy = _hold(page, "ArrowRight", 2.0)
    page.screenshot(path=shots / "02-keyboard-right.png")
    # the user pushes right at 50 px/s with β = 0.6; the robot's share also heads right
    assert 35.0 < vx < 55.0, (vx, vy)

    vx, vy = _hold(page, "ArrowDown", 1.5)
    assert vy > 10.0, f"the down key did not move the agent down: vy = {vy:.1f} px/s"

    page.evaluate("window.__pad.axes = [0, 1, 0, 0]; window.__pad.timestamp += 1")
    time.sleep(0.5)
    vx, vy = _velocity(page, 1.5)
    page.evaluate("window.__pad.axes = [0, 0, 0, 0]")
    page.screenshot(path=shots / "03-gamepad-down.png")
    assert vy > 10.0, f"the game controller's stick did not move the agent down: vy = {vy:.1f} px/s"
    status = page.locator(".lsa-play-status").inner_text()
    rate = float(re.search(r"([\d.]+) frames/s", status).group(1))
    print(f"2D live view: {rate:.1f} frames/s in the browser (kernel loop, with the page connected)")
    assert rate > 25.0
    page.locator(".lsa-play-start").click()  # stop free play

    # the study: ID, begin, one trial to the midpoint pause, answers by clicking, finish
    page.locator(".lsa-study-id input").fill("P801")
    page.locator(".lsa-study-begin").click()
    page.locator(".lsa-study-go").click()
    study_view = page.locator(".lsa-study-view").first
    study_view.hover()
    page.keyboard.down("ArrowRight")
    page.locator(".lsa-q-submit").wait_for(state="visible", timeout=30_000)
    page.keyboard.up("ArrowRight")
    page.screenshot(path=shots / "04-midpoint-questions.png")
    page.locator(".lsa-q-understood button", has_text="Yes").click()
    page.locator(".lsa-q-goal button", has_text="Goal 1").click()
    page.locator(".lsa-q-submit").click()
    record = lab["logs"] / "plane" / "P801" / "trial-001.json"
    study_view.hover()
    page.keyboard.down("ArrowRight")
    deadline = time.time() + 60
    while not record.exists() and time.time() < deadline:
        time.sleep(0.25)
    page.keyboard.up("ArrowRight")
    page.screenshot(path=shots / "05-trial-logged.png")
    assert record.exists(), "the finished trial was not logged"
    logged = json.loads(record.read_text())
    assert logged["understood"] is True and logged["inferred_goal_answer"] == 1
    assert logged["participant"] == "P801" and logged["synthetic"] is False
    page.context.close()


def test_cr5_study_in_the_browser(browser, lab):
    page, view = _live_view(browser, lab, "04-cr5-study.ipynb", timeout=180_000)
    shots = lab["artifacts"]
    before = view.get_attribute("src")
    page.locator(".lsa-play-start").first.click()
    view.hover()
    vx, vy, vz = _hold(page, "ArrowUp", 2.0)  # away from the robot: +x
    page.screenshot(path=shots / "06-cr5-camera.png")
    assert view.get_attribute("src") != before, "the camera view did not update"
    assert vx > 20.0, f"the arrow key did not move the tool point along +x: {vx:.1f} mm/s"
    # the robot alone (stick released) lowers the tool toward the boxes; the right stick pushed up
    # must raise it against the robot's share
    *_, vz_released = _velocity(page, 1.0)
    page.evaluate("window.__pad.axes = [0, 0, 0, -1]")
    time.sleep(0.3)
    *_, vz_stick = _velocity(page, 1.0)
    page.evaluate("window.__pad.axes = [0, 0, 0, 0]")
    page.screenshot(path=shots / "07-cr5-gamepad-up.png")
    assert vz_stick - vz_released > 15.0, (vz_released, vz_stick)
    page.context.close()


def test_what_if_redraws_within_a_second_of_slider_release(browser, lab):
    page = _open(browser, lab, "07-what-if.ipynb")
    figure = page.locator("img.lsa-whatif-figure").first
    figure.wait_for(state="visible", timeout=180_000)
    # the cells after the app (the sweep) must finish: a busy kernel cannot answer the slider
    page.wait_for_function(
        "document.querySelector('.jp-Notebook-ExecutionIndicator')?.dataset.status === 'idle'", timeout=300_000)
    figure.scroll_into_view_if_needed()
    page.evaluate("""() => {
      window.__changed = null; window.__released = null;
      new MutationObserver(() => { window.__changed = performance.now(); })
        .observe(document.querySelector('img.lsa-whatif-figure'), {attributes: true, attributeFilter: ['src']});
      document.addEventListener('pointerup', () => { window.__released = performance.now(); }, {capture: true});
    }""")
    readout = page.locator(".lsa-whatif-beta_min .widget-readout")
    before = readout.inner_text()
    handle = page.locator(".lsa-whatif-beta_min .noUi-handle").first
    handle.scroll_into_view_if_needed()
    time.sleep(0.5)  # let the notebook finish scrolling before reading where the handle is
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 12, y, steps=4)  # about +0.1 on the 0..1 track
    page.mouse.up()
    try:
        page.wait_for_function("window.__changed !== null && window.__released !== null", timeout=15_000)
    except Exception:
        print("what-if: no redraw seen; changed, released =", page.evaluate("[window.__changed, window.__released]"), readout.inner_text(),
              page.locator(".lsa-whatif-status").inner_text(), box)
        page.screenshot(path=lab["artifacts"] / "08-what-if-fail.png")
        raise
    latency = page.evaluate("(window.__changed - window.__released) / 1000")
    page.screenshot(path=lab["artifacts"] / "08-what-if.png")
    status = page.locator(".lsa-whatif-status").inner_text()
    print(f"what-if: beta_min {before} -> {readout.inner_text()}, figure updated {latency:.2f} s after release; {status}")
    assert readout.inner_text() != before, "the drag did not move the slider"
    assert "synthetic trials re-simulated" in status
    assert 0 < latency < 1.0, f"the figure took {latency:.2f} s after the slider's release"
    page.context.close()

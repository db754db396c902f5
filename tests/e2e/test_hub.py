"""The class server: JupyterHub with deploy/jupyterhub_config.py, two students in headless Chromium.

Each student logs in, gets their own server and kernel, opens notebook 03, plays a study
trial and exports it; then the teacher collects both students' spaces (and, separately,
the two downloaded zips) with ``lsa.collect``. Runs as ``make test-hub`` (JupyterHub and
two single-user servers take about two minutes, more than `make test` can spare); needs
the proxy from ``make hub-proxy``. Without it, or without Chromium, it skips with the
reason, and under CI=true it fails.
"""

from __future__ import annotations

import contextlib
import json
import os
import stat
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest
from serving import free_port
from test_browser import (
    CHROMIUM,
    FAKE_GAMEPAD,
    FLAGS,
    REASON,
    export_session,
    play_study_trial,
    run_all,
)

ROOT = Path(__file__).resolve().parents[2]
PROXY = ROOT / "deploy" / "node_modules" / ".bin" / "configurable-http-proxy"
MISSING = REASON or ("" if PROXY.exists() else "JupyterHub's proxy is not installed (make hub-proxy)")
if MISSING and os.environ.get("CI") == "true":
    raise RuntimeError(f"CI must run the class-server test: {MISSING}")
pytestmark = pytest.mark.skipif(bool(MISSING), reason=MISSING)

STUDENTS = {"s01": "P901", "s02": "P902"}  # hub username (an ID, never a name) -> participant ID
PASSWORD = "class-password"


@contextlib.contextmanager
def running_hub(root: Path):
    root.mkdir(parents=True, exist_ok=True)
    port = free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith(("LSA_", "JUPYTER"))}
    env.update(LSA_CLASS_ROOT=str(root), LSA_HUB_AUTH="dummy", LSA_HUB_PASSWORD=PASSWORD,
               LSA_HUB_IP="127.0.0.1", LSA_HUB_PORT=str(port), LSA_HUB_API_PORT=str(free_port()),
               LSA_PROXY_API_PORT=str(free_port()), PYTHONPATH=str(ROOT),
               LSA_HUB_SERVER_ARGS="--LabApp.expose_app_in_browser=True")  # run_all drives window.jupyterapp
    if os.geteuid() == 0:  # dummy mode refuses root, except in a throwaway container such as CI's
        env.update(LSA_HUB_ROOT_SANDBOX="yes")
    log = root / "hub.log"
    hub = subprocess.Popen([str(Path(sys.executable).with_name("jupyterhub")), "-f",
                            str(ROOT / "deploy" / "jupyterhub_config.py")], cwd=root, env=env,
                           stdout=open(log, "w"), stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            try:
                urllib.request.urlopen(f"{url}/hub/api/", timeout=1)
                break
            except OSError:
                if hub.poll() is not None:
                    break
                time.sleep(0.5)
        else:
            raise RuntimeError(f"JupyterHub did not start; see {log}")
        if hub.poll() is not None:
            raise RuntimeError(f"JupyterHub exited with {hub.returncode}; see {log}")
        print(f"\nclass server test: {root} (hub.log, home/, artifacts/)")
        yield url
    finally:
        hub.terminate()  # by its own PID; it stops the students' servers and its proxy
        try:
            hub.wait(timeout=60)
        except subprocess.TimeoutExpired:
            hub.kill()


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def login_and_open(browser, url: str, user: str):
    """A student's browser: the hub's login form, then notebook 03 in their own JupyterLab."""
    context = browser.new_context(viewport={"width": 1500, "height": 1100}, accept_downloads=True)
    context.add_init_script(FAKE_GAMEPAD)
    page = context.new_page()
    page.goto(f"{url}/hub/login")
    notice = page.locator(".announcement").inner_text()  # which mode, and the name rule (issues 22 and 27)
    assert "Trusted-room mode" in notice and "s07" in notice, notice
    page.locator("#username_input").fill(user)
    page.locator("#password_input").fill(PASSWORD)
    page.locator("#login_submit").click()
    page.wait_for_url(f"**/user/{user}/lab/**", timeout=180_000)  # the spawn page waits for the server
    page.goto(f"{url}/user/{user}/lab/workspaces/study/tree/notebooks/03-plane-study.ipynb?reset")
    return run_all(page)


def test_two_students_on_the_class_server_and_the_teacher_collects_both(tmp_path):
    from playwright.sync_api import sync_playwright

    root, shots = tmp_path / "class", tmp_path / "artifacts"
    shots.mkdir()
    with running_hub(root) as url, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        zips = {}
        for user, pid in STUDENTS.items():
            page = login_and_open(browser, url, user)
            page.locator(".lsa-study-view").first.wait_for(state="visible", timeout=120_000)
            page.screenshot(path=shots / f"{user}-01-notebook.png")
            record = root / "home" / user / "lsa-logs" / "plane" / pid / "trial-001.json"
            logged = play_study_trial(page, pid, record, shots, prefix=f"{user}-")
            assert logged["participant"] == pid and logged["synthetic"] is False
            zips[user] = export_session(page, shots, prefix=f"{user}-")
            page.context.close()
        browser.close()
        api = json.loads(urllib.request.urlopen(f"{url}/hub/api/", timeout=5).read())
        assert "version" in api
    # one server per student, each in its own space: nothing of s01's is in s02's
    for user, pid in STUDENTS.items():
        own = root / "home" / user / "lsa-logs" / "plane"
        assert sorted(p.name for p in own.iterdir()) == [pid]
        # private: the space and its log folder 0700, the logs readable by their owner only
        assert mode(root / "home" / user) == mode(own.parent) == 0o700
        assert [f for f in (own / pid).iterdir() if mode(f) & 0o077] == []
    assert mode(root / "hub") == 0o700 and mode(root / "hub" / "jupyterhub.sqlite") == 0o600

    spaces = sorted((root / "home").glob("*/lsa-logs"))
    # each student played 1 of 18 trials: an unfinished session, which collect takes only when named
    unfinished = [f for space in spaces for f in (space / "plane").iterdir()] + list(zips.values())

    def collect(*sources, out):
        include = [a for f in unfinished for a in ("--include", str(f))]
        return subprocess.run([sys.executable, "-m", "lsa.collect", *map(str, sources), "--study", "plane",
                               "--out", str(out), *include], capture_output=True, text=True,
                              env={**os.environ, "PYTHONPATH": str(ROOT)})

    done = collect(*spaces, out=tmp_path / "class-data")
    assert done.returncode == 0, done.stderr
    collected = tmp_path / "class-data" / "plane"
    assert sorted(p.name for p in collected.iterdir()) == sorted(STUDENTS.values())
    from_zips = collect(*zips.values(), out=tmp_path / "from-zips")
    assert from_zips.returncode == 0, from_zips.stderr
    for pid in STUDENTS.values():  # the downloads carry exactly what the server logged
        ours = tmp_path / "from-zips" / "plane" / pid
        assert {p.name: p.read_bytes() for p in ours.iterdir()} == \
               {p.name: p.read_bytes() for p in (collected / pid).iterdir()}
    refused = subprocess.run([sys.executable, "-m", "lsa.collect", *map(str, spaces), "--study", "plane", "--out",
                              str(tmp_path / "strict")], capture_output=True, text=True,
                             env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert refused.returncode == 2 and "unfinished" in refused.stderr
    twice = collect(*spaces, *zips.values(), out=tmp_path / "twice")
    assert twice.returncode == 2 and "comes from both" in twice.stderr and len(twice.stderr.splitlines()) == 1

"""make lab: as root (containers, class machines) it adds --allow-root and says so in one line, and
the kit's JupyterLab defaults (lsa/lab_config) keep the news pop-up from greeting a first start.

Each test runs the real Makefile recipe in a copy of the kit's layout whose .venv is up to date
and points at this environment's jupyter, so no test can rebuild the shared .venv."""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import subprocess
import sys
import urllib.request
from pathlib import Path

import pytest
from serving import free_port, serving

ROOT = Path(__file__).resolve().parents[2]
MESSAGE = "make lab: running as root"


@pytest.fixture
def kit(tmp_path):
    shutil.copy(ROOT / "Makefile", tmp_path / "Makefile")
    shutil.copytree(ROOT / "lsa" / "lab_config", tmp_path / "lsa" / "lab_config")
    (tmp_path / "notebooks").mkdir()
    for name in ("environment.lock", "pyproject.toml"):
        (tmp_path / name).write_text("")
    (tmp_path / ".venv" / "bin").mkdir(parents=True)
    (tmp_path / ".venv" / "bin" / "jupyter").symlink_to(Path(sys.executable).with_name("jupyter"))
    stamp = tmp_path / ".venv" / ".installed"
    stamp.write_text("")
    later = (tmp_path / "pyproject.toml").stat().st_mtime + 60
    os.utime(stamp, (later, later))  # up to date: make never rebuilds the environment here
    return tmp_path


def as_user(tmp_path: Path, uid: int) -> dict:
    """The environment of a user whose `id -u` says ``uid``."""
    bin_dir = tmp_path / f"id-{uid}"
    bin_dir.mkdir()
    (bin_dir / "id").write_text(f"#!/bin/sh\necho {uid}\n")
    (bin_dir / "id").chmod(0o755)
    return {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}"}


@pytest.mark.parametrize("uid", [0, 1000])
def test_allow_root_only_for_root(kit, tmp_path, uid):
    dry = subprocess.run(["make", "-n", "-C", str(kit), "lab"], env=as_user(tmp_path, uid), capture_output=True,
                         text=True, check=True).stdout
    jupyter = next(line for line in dry.splitlines() if "jupyter lab notebooks" in line)
    assert ("--allow-root" in jupyter) == (uid == 0)
    assert f'if [ -n "{"0" if uid == 0 else ""}" ]' in dry  # the line saying so runs for root only


def test_make_lab_starts_here_without_the_news_popup(kit, tmp_path):
    port, token = free_port(), secrets.token_hex(16)
    env = {**os.environ, "JUPYTERLAB_SETTINGS_DIR": str(tmp_path / "settings"),  # a first start: no user settings
           "JUPYTER_RUNTIME_DIR": str(tmp_path / "runtime")}
    env.pop("JUPYTER_CONFIG_PATH", None)
    args = f"--no-browser --ip=127.0.0.1 --port={port} --IdentityProvider.token={token}"
    log = tmp_path / "lab.log"
    server = subprocess.Popen(["make", "-s", "-C", str(kit), "lab", f"LAB_ARGS={args}"], env=env,
                              stdout=open(log, "w"), stderr=subprocess.STDOUT, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    try:
        with serving(server, f"{url}/api/status?token={token}", f"make lab did not start; see {log}"):
            settings = json.load(urllib.request.urlopen(
                f"{url}/lab/api/settings/@jupyterlab/apputils-extension:notification?token={token}", timeout=30))
    finally:  # make's child, jupyter, is in the session started for make
        try:
            os.killpg(server.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
    # JupyterLab asks "Would you like to get notified about official Jupyter news?" while fetchNews is "none"
    # (the kit's defaults are the schema's; a student's own choice, in "settings", would still win)
    defaults = {name: prop.get("default") for name, prop in settings["schema"]["properties"].items()}
    assert defaults["fetchNews"] == "false" and defaults["checkForUpdates"] is False, defaults
    assert "fetchNews" not in settings["settings"]
    said = [line for line in log.read_text().splitlines() if line.startswith(MESSAGE)]
    assert len(said) == (1 if os.geteuid() == 0 else 0), log.read_text()

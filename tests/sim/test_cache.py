"""numba's cache folder for the compiled engines (lsa.sim.cache, python -m lsa.precompile).

Each subprocess compiles one small kernel (argmax_kernel), never the engines. Running as root,
a chmod does not stop writes, so "read-only" is also made so in the subprocess by refusing
writes to that folder in lsa.sim.cache's own test of a folder.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from lsa import precompile
from lsa.sim import cache

KERNEL = """
import numpy as np
import lsa.sim.kernels as k
k.argmax_kernel(np.zeros(3))
from lsa.sim import cache
print(cache.folders()[0])
print(sum(k.argmax_kernel.stats.cache_hits.values()))
"""


def _run(tmp_path, shared_setting, code=KERNEL, refuse=None):
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", cache.SETTING, "CI")}
    env.update(HOME=str(tmp_path / "home"), XDG_CACHE_HOME=str(tmp_path / "xdg"), **{cache.SETTING: str(shared_setting)})
    if refuse is not None:  # what a student who cannot write `refuse` sees
        code = (f"import lsa.sim.cache as cache\nwritable = cache._writable\n"
                f"cache._writable = lambda p: not str(p).startswith({str(refuse)!r}) and writable(p)\n"
                f"cache.configure()\n") + code
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    folder, hits = out.stdout.split()
    return Path(folder), int(hits), out.stderr.splitlines()


def _files(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if p.is_file() or p.is_symlink()]


def test_a_missing_shared_cache_compiles_privately_with_one_line(tmp_path):
    missing = tmp_path / "hub-cache"
    folder, hits, err = _run(tmp_path, missing)
    assert len(err) == 1 and "is missing" in err[0] and str(missing) in err[0], err
    assert folder.is_relative_to(tmp_path / "xdg") and hits == 0
    assert any(folder.rglob("*argmax_kernel*.nbi"))  # compiled and kept for this user's next kernel
    assert not missing.exists()  # a student never creates the class's folder


def test_a_read_only_empty_shared_cache_compiles_privately_with_one_line(tmp_path):
    shared = tmp_path / "hub-cache"
    shared.mkdir()
    shared.chmod(0o555)
    try:
        folder, hits, err = _run(tmp_path, shared, refuse=shared)
    finally:
        shared.chmod(0o755)
    assert len(err) == 1 and "read-only" in err[0] and str(shared) in err[0], err
    assert folder.is_relative_to(tmp_path / "xdg") and hits == 0
    assert any(folder.rglob("*argmax_kernel*.nbi"))
    assert _files(shared) == []


def test_a_built_read_only_shared_cache_is_read_not_compiled(tmp_path):
    shared = tmp_path / "hub-cache"
    shared.mkdir()
    built, hits, err = _run(tmp_path, shared)  # the admin's build: writes the shared folder itself
    assert built.parent == shared and hits == 0 and err == []
    (built / cache.COMPLETE).write_text("built\n")
    folder, hits, err = _run(tmp_path, shared, refuse=shared)  # a student, who cannot write it
    assert err == [] and hits == 1, err  # loaded from the shared files: no line, no compile
    assert folder.is_relative_to(tmp_path / "xdg") and folder.name == built.name
    index = next(folder.rglob("*argmax_kernel*.nbi"))
    assert index.is_symlink() and index.resolve().is_relative_to(shared)


def test_the_folder_name_follows_the_compiled_sources(tmp_path, monkeypatch):
    """numba checks only a function's own file, so an edit to kernels.py (or to the constants the kernels
    read from participants.py) must name a new folder; an edit to uncompiled code need not."""
    sim = tmp_path / "sim"
    shutil.copytree(cache.SIM, sim, ignore=shutil.ignore_patterns("__pycache__", "worlds"))
    monkeypatch.setattr(cache, "SIM", sim)
    names = {p.name for p in cache.compiled_sources()}
    assert {"kernels.py", "engine.py", "participants.py"} <= names and not {"cohort.py", "batch.py"} & names
    keys = [cache.key()]
    for edited in ("cohort.py", "cache.py", "kernels.py", "participants.py"):
        with open(sim / edited, "a") as f:
            f.write("\n# edited\n")
        keys.append(cache.key())
    assert keys[0] == keys[1] == keys[2] != keys[3] != keys[4]


def test_the_folder_name_follows_eq_4s_normaliser_in_the_stats_layer():
    """The engine calls lsa.stats.logz's compiled log Z (the fit reads it too): an edit there is an edit to the
    engine, so the key hashes it."""
    assert cache.SIM.parent / "stats" / "logz.py" in cache.compiled_sources()
    assert cache.SIM.parent / "stats" / "fit.py" not in cache.compiled_sources()  # compiled, but the engine never calls it


def test_under_ci_the_caches_stay_in_the_project(monkeypatch):
    if cache.PROJECT is None:
        pytest.skip("lsa is installed, not a source checkout")
    monkeypatch.delenv(cache.SETTING, raising=False)
    monkeypatch.setattr(sys, "prefix", "/usr")  # an interpreter outside the project
    monkeypatch.setenv("CI", "false")
    assert cache.shared_root() == Path("/usr/var/cache/lsa-numba")
    monkeypatch.setenv("CI", "true")
    assert cache.shared_root().is_relative_to(cache.PROJECT)
    assert cache.private_root().is_relative_to(cache.PROJECT)


def test_precompile_refuses_arguments_and_a_folder_it_cannot_write(capsys, monkeypatch, tmp_path):
    assert precompile.main(["--now"]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and "--now" in err[0]
    monkeypatch.setattr(cache, "folders", lambda: (tmp_path / "private", tmp_path / "shared"))
    assert precompile.main([]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and str(tmp_path / "shared") in err[0]

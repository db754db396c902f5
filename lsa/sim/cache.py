"""Where numba keeps the compiled engines: one folder outside the source tree, built once for every kernel.

Importing this module (``import lsa`` does, first) calls ``configure()``, which sets ``NUMBA_CACHE_DIR`` before anything imports numba
(it reads the variable when it compiles and when a cached function is defined). The folder:

- ``$LSA_NUMBA_CACHE`` if set (a hub-wide folder), else ``<sys.prefix>/var/cache/lsa-numba`` (the
  kit's ``.venv``); under ``CI=true``, a default outside the project becomes ``<project>/build/lsa-numba``.
- inside it, ``engines-<key>``: the key hashes numba's and Python's versions and the compiled sources
  (the ``lsa.sim`` modules that import numba, the ``lsa.sim`` modules they import, and ``lsa.stats.logz``).
  numba checks only the calling function's own file, so an engine compiled against an older ``kernels.py``
  would otherwise be loaded after ``kernels.py`` changed.

``python -m lsa.precompile`` (``make setup``, and the class server when it starts) compiles the
engines a synthetic cohort and the what-if apps run, then marks the folder complete. A student's
kernel usually cannot write that folder: numba refuses an unwritable cache folder, so the student
gets a private folder (``$XDG_CACHE_HOME/lsa-numba``, ``~/.cache`` by default) of links to the
shared files, where numba reads them and writes only what it compiles anew. A shared folder that
is missing, or read-only and not complete, falls back to compiling into the private folder, and the
first engine import prints one line saying so.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

from lsa.data import settings

SETTING = "LSA_NUMBA_CACHE"
COMPLETE = "complete"  # written by build() once the engines are in the folder
SIM = Path(__file__).parent
PROJECT = SIM.parents[1] if (SIM.parents[1] / "pyproject.toml").is_file() else None  # a source checkout
_state = {"dir": None, "shared": None, "note": None, "announced": False}


def _compiled(path: Path) -> bool:
    return bool(re.search(r"^import numba", path.read_text(), re.M))


def compiled_sources() -> list[Path]:
    """The ``lsa.sim`` modules that import numba, the ``lsa.sim`` modules they import (whose constants
    numba freezes into the compiled code), and the compiled modules of other layers they call
    (``lsa.stats.logz``, Eq. 4's normaliser)."""
    files = sorted(SIM.glob("*.py"))
    compiled = {p for p in files if _compiled(p)}
    used = set()
    for p in compiled:
        for package, name in re.findall(r"^from lsa\.(\w+)\.(\w+) import", p.read_text(), re.M):
            path = SIM.parent / package / f"{name}.py"
            if path.is_file() and (package == SIM.name or _compiled(path)):
                used.add(path)
    return sorted(compiled | used)


def key() -> str:
    """12 hex digits naming the compiled sources and the compiler: a new key is a new, empty folder."""
    spec = importlib.util.find_spec("numba")  # found, not imported: its version file names the compiler
    version = Path(spec.origin).with_name("_version.py") if spec and spec.origin else None
    h = hashlib.sha256(f"python {sys.version_info[:2]}".encode())
    h.update(version.read_bytes() if version and version.is_file() else b"no numba")
    for path in compiled_sources():
        h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:12]


def _ci() -> bool:
    return os.environ.get("CI") == "true"


def _inside_project(path: Path) -> bool:
    return PROJECT is not None and path.resolve().is_relative_to(PROJECT.resolve())


def shared_root() -> Path:
    """The shared folder: ``$LSA_NUMBA_CACHE``, else under the environment (the project's under CI)."""
    if (chosen := settings.get(SETTING)) is not None:
        return chosen
    root = Path(sys.prefix) / "var" / "cache" / "lsa-numba"
    if _ci() and PROJECT is not None and not _inside_project(root):
        root = PROJECT / "build" / "lsa-numba"
    return root


def private_root() -> Path:
    """A folder only this user writes: the XDG cache (the project's build/ under CI), else the temp dir."""
    if _ci() and PROJECT is not None:
        return PROJECT / "build" / "lsa-numba-private"
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "lsa-numba"


def _writable(path: Path) -> bool:
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()  # numba's own test of a cache folder
        return True
    except OSError:
        return False


def _link_tree(shared: Path, private: Path) -> None:
    """Mirror ``shared`` into ``private`` as links to its files: numba reads through them, and replaces
    a link by a file of its own (never writing through it) when it compiles something anew."""
    for folder, _, names in os.walk(shared):
        here = private / Path(folder).relative_to(shared)
        here.mkdir(parents=True, exist_ok=True)
        for name in names:
            link = here / name
            if name == COMPLETE or link.exists():
                continue
            if link.is_symlink():  # dangling: the shared folder was rebuilt
                link.unlink(missing_ok=True)
            try:
                link.symlink_to(Path(folder) / name)
            except FileExistsError:  # another kernel of this user linked it first
                pass


def prune(folder: Path) -> None:
    """Remove other keys' folders beside ``folder``: compiled from sources that have changed since.
    Only the build does this (a kernel still running on the old sources may be writing there)."""
    for old in folder.parent.glob("engines-*"):
        if old != folder and old.is_dir():
            shutil.rmtree(old, ignore_errors=True)


def resolve() -> tuple[Path, Path, str | None]:
    """The folder numba should use, the shared folder, and the line to print if the engines must compile."""
    k = f"engines-{key()}"
    root = shared_root()
    shared = root / k
    explicit = settings.get(SETTING) is not None
    if not (explicit and not root.is_dir()) and _writable(shared):  # the admin's own folder, or a single user's
        return shared, shared, None
    for private in (private_root() / k, Path(tempfile.gettempdir()) / f"lsa-numba-{os.getuid()}" / k):
        if _writable(private):
            break
    else:
        return shared, shared, f"lsa: no writable folder for numba's cache (tried {shared}, {private}); the engines compile in every kernel"
    if (shared / COMPLETE).is_file():
        _link_tree(shared, private)
        return private, shared, None
    if not root.is_dir():
        shared, why = root, "is missing"
    else:
        if shared.is_dir() and os.access(shared, os.R_OK | os.X_OK):
            _link_tree(shared, private)  # what there is
        why = "is read-only and holds no complete build of these engines (python -m lsa.precompile)"
    return private, root / k, f"lsa: the shared engine cache {shared} {why}; the engines compile into {private} on first use (about a minute, once)"


# The engine's parallel regions are short (one chunk of trials), and GNU OpenMP, numba's threading layer here, keeps
# its idle threads spinning after each one: measured, a 2D cohort took 0.80 s of CPU with them spinning and 0.62 s
# with them asleep, in 0.44 and 0.40 s. On a shared class server that spinning is CPU taken from other students.
# A value the user set is kept; it must be set before OpenMP starts, which numba does at its first parallel run.
WAIT_POLICY = ("OMP_WAIT_POLICY", "PASSIVE")


def configure() -> Path:
    """Set ``NUMBA_CACHE_DIR`` for this process (and its children), and ``OMP_WAIT_POLICY`` unless set (see
    ``WAIT_POLICY``); called by ``import lsa``."""
    folder, shared, note = resolve()
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    os.environ.setdefault(*WAIT_POLICY)
    _state.update(dir=folder, shared=shared, note=note)
    if "numba" in sys.modules:  # imported before lsa: numba re-reads its settings only when it compiles
        sys.modules["numba"].core.config.reload_config()
    return folder


def folders() -> tuple[Path, Path]:
    """(the folder numba uses in this process, the shared folder)."""
    return _state["dir"], _state["shared"]


def announce() -> None:
    """Print, once per process, why the engines will compile here (called where lsa imports numba)."""
    if _state["note"] and not _state["announced"]:
        print(_state["note"], file=sys.stderr)
        _state["announced"] = True


configure()

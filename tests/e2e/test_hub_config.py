"""deploy/jupyterhub_config.py without a running hub (issue 22, items 1, 7, 10; issue 27's name rule).

The real config file is executed with a traitlets ``Config`` as its ``c``, and its
pre-spawn hook is called with a fake spawner for a student ``s07`` whose account (a spare
uid with no passwd entry, faked through ``pwd.getpwnam``) lives in a root-owned temporary
tree. The symlink tests need root, as the class server's hub does; without root, or
without JupyterHub, they skip with the reason, and under CI=true they fail.
"""

from __future__ import annotations

import asyncio
import grp
import inspect
import logging
import os
import pwd
import shutil
import stat
import tempfile
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "deploy" / "jupyterhub_config.py"
CI = os.environ.get("CI") == "true"
try:
    from jupyterhub.app import JupyterHub
    from jupyterhub.auth import (
        Authenticator,
        DummyAuthenticator,
        LocalAuthenticator,
        PAMAuthenticator,
    )
    from jupyterhub.proxy import ConfigurableHTTPProxy
    from jupyterhub.spawner import LocalProcessSpawner, SimpleLocalProcessSpawner, Spawner
    from traitlets.config import Config
    MISSING = ""
except ImportError as e:
    MISSING = f"JupyterHub is not installed ({e})"
if MISSING and CI:
    raise RuntimeError(f"CI must test the class server's config: {MISSING}")
pytestmark = pytest.mark.skipif(bool(MISSING), reason=MISSING)
NOT_ROOT = "" if os.geteuid() == 0 else "needs root, as the hub has, to build a root-owned tree and become a student"
needs_root = pytest.mark.skipif(bool(NOT_ROOT) and not CI, reason=NOT_ROOT)
STUDENT = "s07"


def load(monkeypatch, class_root: Path, euid: int | None = None, kit: Path | None = None, **env: str):
    """The config as JupyterHub runs it: its ``c`` and the umask it leaves the hub with. ``kit``: run it as the
    config of a kit at that folder (the notebooks it copies come from there)."""
    for name in [n for n in os.environ if n.startswith("LSA_HUB") or n in ("LSA_CLASS_ROOT", "LSA_PROXY_API_PORT")]:
        monkeypatch.delenv(name)
    for name, value in {"LSA_CLASS_ROOT": str(class_root), **env}.items():
        monkeypatch.setenv(name, value)
    if euid is not None:
        monkeypatch.setattr(os, "geteuid", lambda: euid)
    c = Config()
    before = os.umask(0o022)  # a typical shell's, so that a config that sets none is seen
    try:
        where = kit / "deploy" / CONFIG.name if kit else CONFIG
        exec(compile(CONFIG.read_text(), str(CONFIG), "exec"), {"get_config": lambda: c, "__file__": str(where)})
    finally:
        umask = os.umask(before)
    return c, umask


def refusal(monkeypatch, tmp_path, **env) -> str:
    with pytest.raises(SystemExit) as refused:
        load(monkeypatch, tmp_path / "class", **env)
    message = str(refused.value.code)
    assert "\n" not in message
    return message


# --- the pre-spawn setup never lends a student root's rights (failure 1) --------------------------------------

@pytest.fixture
def tree(monkeypatch):
    """A root-owned tree: ``victim/`` (root's files) and ``home/s07`` (the student's, 0755 as useradd makes it)."""
    if NOT_ROOT:
        raise RuntimeError(f"CI must run the symlink tests: {NOT_ROOT}")
    base = Path(tempfile.mkdtemp(prefix="lsa-hub-config-"))
    os.chmod(base, 0o755)  # the student's own process must reach their home, as /home is reachable
    uid = next(u for u in range(54321, 65000) if not _has_account(u))
    home = base / "home" / STUDENT
    home.mkdir(parents=True)
    os.chown(home, uid, uid)
    (base / "victim" / "sub").mkdir(parents=True)
    (base / "victim" / "secret").write_text("root's\n")
    (base / "victim" / "sub" / "key").write_text("root's too\n")
    # the kit as a class server holds it, readable by students: a checkout may sit in a private folder (mktemp's)
    shutil.copytree(CONFIG.parents[1] / "notebooks", base / "kit" / "notebooks")
    for folder, _, files in os.walk(base / "kit"):
        os.chmod(folder, 0o755)
        for name in files:
            os.chmod(Path(folder) / name, 0o644)
    account = pwd.struct_passwd((STUDENT, "x", uid, uid, "", str(home), "/bin/sh"))
    real = pwd.getpwnam
    fake = lambda name: account if name == STUDENT else real(name)  # noqa: E731
    monkeypatch.setattr(pwd, "getpwnam", fake)
    monkeypatch.setattr(shutil, "getpwnam", fake, raising=False)  # shutil.chown's own copy
    try:
        yield SimpleNamespace(base=base, home=home, victim=base / "victim", uid=uid)
    finally:
        shutil.rmtree(base)


def _has_account(uid: int) -> bool:
    try:
        return bool(pwd.getpwuid(uid))
    except KeyError:
        return False


def spawn(monkeypatch, tree) -> dict:
    """Load the config in pam mode, as root, and run its pre-spawn hook for s07; the spawner's environment."""
    c, _ = load(monkeypatch, tree.base / "class", kit=tree.base / "kit", LSA_HUB_USERS=STUDENT)
    spawner = SimpleNamespace(user=SimpleNamespace(name=STUDENT), environment={}, log=logging.getLogger(__name__))
    done = c.Spawner.pre_spawn_hook(spawner)
    if inspect.isawaitable(done):
        asyncio.run(done)
    return spawner.environment


def owners(top: Path) -> dict:
    """Every path under top (top too, links not followed): its owner, group and mode."""
    found = {}
    for folder, dirs, files in os.walk(top):
        for path in [Path(folder), *(Path(folder) / n for n in dirs + files)]:
            st = path.lstat()
            found[str(path.relative_to(top))] = (st.st_uid, st.st_gid, stat.S_IMODE(st.st_mode))
    return found


def plant(home: Path, rel: str, target: Path, uid: int):
    """The student's ``ln -s target ~/rel``, inside real folders of theirs for a nested link."""
    link = home / rel
    for folder in reversed(link.parents[: len(Path(rel).parts) - 1]):
        folder.mkdir()
        os.chown(folder, uid, uid)
    link.symlink_to(target)
    os.lchown(link, uid, uid)


@needs_root
@pytest.mark.parametrize("rel", ["notebooks", "lsa-logs", ".jupyter", "notebooks/mine", "lsa-logs/plane",
                                 ".jupyter/lab"])
def test_a_students_planted_link_to_roots_tree_stays_roots(monkeypatch, tree, rel):
    before = owners(tree.victim)
    plant(tree.home, rel, tree.victim, tree.uid)
    spawn(monkeypatch, tree)
    assert owners(tree.victim) == before  # nothing chowned, chmodded or written through the link
    assert all(uid == 0 for uid, _, _ in before.values())
    assert (tree.home / rel).is_symlink()  # the student's own link is theirs to keep


@needs_root
def test_a_fresh_space_is_the_students_own_and_private(monkeypatch, tree):
    env = spawn(monkeypatch, tree)
    assert env["LSA_LOG_ROOT"] == str(tree.home / "lsa-logs")
    made = owners(tree.home)
    assert {uid for uid, _, _ in made.values()} == {tree.uid}
    assert made["."][2] == made["lsa-logs"][2] == 0o700
    # what is made here is neither group- nor world-readable (the copied notebooks keep the kit's modes, in a 0700 home)
    assert all(mode & 0o077 == 0 for path, (_, _, mode) in made.items() if not path.startswith("notebooks"))
    assert (tree.home / "notebooks" / "03-plane-study.ipynb").is_file()
    assert list((tree.home / ".jupyter" / "lab" / "user-settings").rglob("*.jupyterlab-settings"))
    (tree.home / "notebooks" / "03-plane-study.ipynb").write_text("the student's edit")
    spawn(monkeypatch, tree)  # a second login keeps their edits
    assert (tree.home / "notebooks" / "03-plane-study.ipynb").read_text() == "the student's edit"


# --- who may log in (failures 7 and 10; issue 27's name rule on the login page) ---------------------------------

def test_dummy_mode_refuses_to_run_as_root(monkeypatch, tmp_path):
    message = refusal(monkeypatch, tmp_path, euid=0, LSA_HUB_AUTH="dummy", LSA_HUB_PASSWORD="pw")
    assert "root" in message and "LSA_HUB_AUTH" in message
    assert refusal(monkeypatch, tmp_path, euid=0, LSA_HUB_AUTH="dummy", LSA_HUB_PASSWORD="pw",
                   LSA_HUB_ROOT_SANDBOX="1") == message  # only the exact word opens the sandbox
    # a throwaway container that has only root (the kit's CI): said in so many words, and on the login page
    c, _ = load(monkeypatch, tmp_path / "class", euid=0, LSA_HUB_AUTH="dummy", LSA_HUB_PASSWORD="pw",
                LSA_HUB_ROOT_SANDBOX="yes")
    assert "--allow-root" in c.Spawner.args and "root" in c.JupyterHub.template_vars["announcement_login"]


def test_dummy_mode_as_an_ordinary_user_says_which_mode_on_the_login_page(monkeypatch, tmp_path):
    c, _ = load(monkeypatch, tmp_path / "class", euid=1000, LSA_HUB_AUTH="dummy", LSA_HUB_PASSWORD="pw")
    page = c.JupyterHub.template_vars["announcement_login"]
    assert "shared class password" in page and "s07" in page and "never your name" in page.lower()
    assert "--allow-root" not in c.Spawner.args
    assert c.Authenticator.allow_all is True
    c, _ = load(monkeypatch, tmp_path / "class", euid=1000, LSA_HUB_AUTH="dummy", LSA_HUB_PASSWORD="pw",
                LSA_HUB_USERS="s01,s02")
    assert c.Authenticator.allow_all is False and c.Authenticator.allowed_users == {"s01", "s02"}


def test_pam_refuses_without_a_list_of_who_may_log_in(monkeypatch, tmp_path):
    assert "LSA_HUB_USERS" in refusal(monkeypatch, tmp_path, LSA_HUB_AUTH="pam")
    assert "LSA_HUB_USERS" in refusal(monkeypatch, tmp_path)  # pam is the default
    assert "alice" in refusal(monkeypatch, tmp_path, LSA_HUB_USERS="s01,alice")  # IDs, never names
    assert "no-such-group" in refusal(monkeypatch, tmp_path, LSA_HUB_GROUP="no-such-group")


def test_pam_lets_in_only_the_listed_users_or_group(monkeypatch, tmp_path):
    c, _ = load(monkeypatch, tmp_path / "class", LSA_HUB_USERS="s01,s02")
    assert c.Authenticator.allowed_users == {"s01", "s02"} and c.Authenticator.allow_all is False
    name = grp.getgrgid(0).gr_name  # a group every machine has
    c, _ = load(monkeypatch, tmp_path / "class", LSA_HUB_GROUP=name)
    assert c.LocalAuthenticator.allowed_groups == {name} and c.Authenticator.allow_all is False
    page = c.JupyterHub.template_vars["announcement_login"]
    assert "Class accounts" in page and "s07" in page


# --- exposure (failure 10) ---------------------------------------------------------------------------------------

def test_it_listens_on_loopback_unless_given_a_certificate(monkeypatch, tmp_path):
    c, _ = load(monkeypatch, tmp_path / "class", LSA_HUB_USERS="s01")
    assert c.JupyterHub.ip == "127.0.0.1" and "ssl_cert" not in c.JupyterHub
    cert, key = tmp_path / "cert.pem", tmp_path / "key.pem"
    cert.write_text("certificate"), key.write_text("key")
    c, _ = load(monkeypatch, tmp_path / "class", LSA_HUB_USERS="s01", LSA_HUB_TLS=f"{cert},{key}")
    assert (c.JupyterHub.ssl_cert, c.JupyterHub.ssl_key, c.JupyterHub.ip) == (str(cert), str(key), "")
    assert "LSA_HUB_TLS" in refusal(monkeypatch, tmp_path, LSA_HUB_USERS="s01", LSA_HUB_TLS=str(cert))
    assert "LSA_HUB_TLS" in refusal(monkeypatch, tmp_path, LSA_HUB_USERS="s01",
                                    LSA_HUB_TLS=f"{cert},{tmp_path / 'missing.pem'}")


def test_the_hubs_state_is_private(monkeypatch, tmp_path):
    state = tmp_path / "class" / "hub"  # as an older run left it
    state.mkdir(parents=True, mode=0o755)
    os.chmod(state, 0o755)
    (state / "jupyterhub.sqlite").write_text("")
    os.chmod(state / "jupyterhub.sqlite", 0o644)
    c, umask = load(monkeypatch, tmp_path / "class", LSA_HUB_USERS="s01")
    assert stat.S_IMODE(state.stat().st_mode) == 0o700
    assert stat.S_IMODE((state / "jupyterhub.sqlite").stat().st_mode) == 0o600
    assert umask == 0o077  # what the hub, its proxy and every student's server create next is private too
    assert c.JupyterHub.db_url == f"sqlite:///{state / 'jupyterhub.sqlite'}"


def test_every_setting_names_a_real_jupyterhub_option(monkeypatch, tmp_path):
    classes = {k.__name__: k for k in (JupyterHub, Authenticator, DummyAuthenticator, LocalAuthenticator,
                                       PAMAuthenticator, ConfigurableHTTPProxy, Spawner, LocalProcessSpawner,
                                       SimpleLocalProcessSpawner)}
    for c in (load(monkeypatch, tmp_path / "class", LSA_HUB_GROUP=grp.getgrgid(0).gr_name)[0],
              load(monkeypatch, tmp_path / "class", euid=1000, LSA_HUB_AUTH="dummy", LSA_HUB_PASSWORD="pw")[0]):
        for section, settings in c.items():
            known = classes[section].class_traits(config=True)
            assert set(settings) <= set(known), (section, set(settings) - set(known))

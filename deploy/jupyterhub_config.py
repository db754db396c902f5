"""JupyterHub for a class running the lsa kit: `make hub` (or `jupyterhub -f deploy/jupyterhub_config.py`).

Every student logs in and gets their own Jupyter server and kernel, started in their own
space, with the kit's notebooks copied there the first time (their edits are never
overwritten). The study apps log to ``<their space>/lsa-logs/<study>/<ID>/``. The teacher
collects every space at once:

    lsa collect $LSA_CLASS_ROOT/home/*/lsa-logs --study plane --out class-data

Settings are environment variables, each described in deploy/README.md: ``LSA_CLASS_ROOT``,
``LSA_HUB_AUTH`` (``pam`` or ``dummy``), ``LSA_HUB_USERS``, ``LSA_HUB_GROUP``,
``LSA_HUB_PASSWORD``, ``LSA_HUB_IP``, ``LSA_HUB_PORT``, ``LSA_HUB_TLS``,
``LSA_HUB_API_PORT``, ``LSA_PROXY_API_PORT``, ``LSA_HUB_SERVER_ARGS``, ``LSA_HUB_ROOT_SANDBOX``.

Safety rules (issue 22): the root-run hub never touches a student's files itself; their
space is made by a forked child that has become the student. Everything the hub and
the students' servers write is private (umask 077). It listens on loopback unless given a
TLS certificate or an explicit address. ``pam`` needs a list of who may log in, and the
shared-password ``dummy`` mode refuses to run as root (outside a throwaway sandbox).
"""

import asyncio
import grp
import os
import pwd
import re
import shutil
import sys
from pathlib import Path

c = get_config()  # noqa: F821 (JupyterHub provides it)

KIT = Path(__file__).resolve().parents[1]
CLASS_ROOT = Path(os.environ.get("LSA_CLASS_ROOT", "/srv/lsa-class"))
STATE = CLASS_ROOT / "hub"
AUTH = os.environ.get("LSA_HUB_AUTH", "pam")
LOGS = "lsa-logs"  # inside each student's space
ID_PATTERN = r"^[a-z]{1,3}\d{1,4}$"  # usernames are IDs such as s07, never a name
# JupyterLab's news and update checks would greet every student with a pop-up
LAB_SETTINGS = {"@jupyterlab/apputils-extension/notification.jupyterlab-settings":
                '{"fetchNews": "false", "checkForUpdates": false}'}
NAME_RULE = ("Your username is your student ID, such as <b>s07</b>: one to three letters, then one to four "
             "digits. Never your name.")

# inherited by the proxy, every student's server and kernel: the hub's database and cookie
# secret, and each student's logs, are 0600 and their folders 0700
os.umask(0o077)
STATE.mkdir(mode=0o700, parents=True, exist_ok=True)
os.chmod(STATE, 0o700)  # a state folder from an older run may be 0755
for old in STATE.iterdir():
    if old.is_file() and not old.is_symlink():
        os.chmod(old, 0o600)

c.JupyterHub.db_url = f"sqlite:///{STATE / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(STATE / "jupyterhub_cookie_secret")
c.ConfigurableHTTPProxy.pid_file = str(STATE / "proxy.pid")
# the proxy from `make hub-proxy` (deploy/node_modules), else one on PATH
proxy = KIT / "deploy" / "node_modules" / ".bin" / "configurable-http-proxy"
c.ConfigurableHTTPProxy.command = [str(proxy) if proxy.exists() else "configurable-http-proxy"]

# Plain HTTP carries the students' passwords, so by default only this machine (a reverse
# proxy with HTTPS, deploy/README.md) can reach it; with a certificate, every interface.
tls = [p for p in os.environ.get("LSA_HUB_TLS", "").split(",") if p]
if tls:
    if len(tls) != 2 or not all(os.access(p, os.R_OK) for p in tls):
        sys.exit(f"LSA_HUB_TLS must be CERT,KEY: two readable PEM files, got {os.environ['LSA_HUB_TLS']!r}")
    c.JupyterHub.ssl_cert, c.JupyterHub.ssl_key = tls
c.JupyterHub.ip = os.environ.get("LSA_HUB_IP", "" if tls else "127.0.0.1")
if not tls and c.JupyterHub.ip not in ("127.0.0.1", "localhost", "::1"):
    print(f"jupyterhub_config: plain HTTP on {c.JupyterHub.ip or 'every interface'}: passwords cross the network "
          "unencrypted unless an HTTPS proxy is in front (deploy/README.md)", file=sys.stderr)
c.JupyterHub.port = int(os.environ.get("LSA_HUB_PORT", "8000"))
c.JupyterHub.hub_port = int(os.environ.get("LSA_HUB_API_PORT", "8081"))
c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{os.environ.get('LSA_PROXY_API_PORT', '8001')}"

# one single-user Jupyter server (and so its own kernels) per student, from the kit's environment
c.Spawner.cmd = [str(Path(sys.executable).with_name("jupyterhub-singleuser"))]
c.Spawner.default_url = "/lab/tree/notebooks/03-plane-study.ipynb"
c.Spawner.start_timeout = c.Spawner.http_timeout = 180  # a busy 2-core server starts slowly
c.JupyterHub.allow_named_servers = False
# extra options for every student's server, e.g. the browser test's --LabApp.expose_app_in_browser=True
c.Spawner.args = os.environ.get("LSA_HUB_SERVER_ARGS", "").split()
# LSA_NUMBA_CACHE: a class-wide folder of compiled engines (lsa.sim.cache), read by every kernel
c.Spawner.env_keep = ["PATH", "PYTHONPATH", "VIRTUAL_ENV", "LANG", "LC_ALL", "LSA_NUMBA_CACHE"]
c.Authenticator.username_pattern = ID_PATTERN
c.Authenticator.allow_all = False
users = set(filter(None, os.environ.get("LSA_HUB_USERS", "").split(",")))
if any(not re.match(ID_PATTERN, u) for u in users):
    sys.exit(f"LSA_HUB_USERS must list IDs such as s07, never names, got {os.environ['LSA_HUB_USERS']!r}")
c.Authenticator.allowed_users = users


def make_space(home: Path) -> list[str]:
    """The student's space, as the student: the steps that could not be done, one line each.

    HOME is made 0700 (created first in dummy mode). The kit's notebooks are copied the first
    time; anything already at ``notebooks``, even a dangling link, is the student's and stays.
    The log folder is made 0700, and JupyterLab's news pop-up is turned off unless the
    student set it. A link the student planted is followed with their own rights only, so a
    step it makes fail (it points where they cannot write) is skipped and reported.
    """
    home.mkdir(mode=0o700, parents=True, exist_ok=True)
    os.chmod(home, 0o700)  # a home made by useradd may be 0755: students' logs stay their own
    skipped = []
    for step, what in [(copy_notebooks, "notebooks not copied"), (private_logs, "log folder not made private"),
                       (quiet_lab, "JupyterLab settings not written")]:
        try:
            step(home)
        except OSError as e:
            skipped.append(f"{what}: {e}")
    return skipped


def copy_notebooks(home: Path):
    if not os.path.lexists(home / "notebooks"):
        shutil.copytree(KIT / "notebooks", home / "notebooks", ignore=shutil.ignore_patterns(".ipynb_checkpoints"))


def private_logs(home: Path):
    (home / LOGS).mkdir(mode=0o700, exist_ok=True)
    os.chmod(home / LOGS, 0o700)


def quiet_lab(home: Path):
    for name, text in LAB_SETTINGS.items():
        path = home / ".jupyter" / "lab" / "user-settings" / name
        if not os.path.lexists(path):
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)


def as_user(work, account, *args) -> tuple[int, str]:
    """``work(*args)`` in a forked child that is the user ``account`` (or the hub's user, for None).

    The hub itself never creates, copies or chowns anything in a student's home, so a link
    they planted cannot lend them root's rights. Blocking: run it in a thread.
    """
    read, write = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: only system calls and this function, then _exit, never back into the hub
        status, report = 1, ""
        try:
            os.close(read)
            if account is not None:
                os.setgroups(os.getgrouplist(account.pw_name, account.pw_gid))
                os.setgid(account.pw_gid)
                os.setuid(account.pw_uid)
            os.umask(0o077)
            report, status = "\n".join(work(*args)), 0
        except BaseException as e:  # noqa: B036 (whatever happens, the child must exit here)
            report = f"{type(e).__name__}: {e}"
        finally:
            try:
                os.write(write, report.encode(errors="replace"))
            finally:
                os._exit(status)
    os.close(write)
    with os.fdopen(read, "rb") as pipe:
        report = pipe.read().decode(errors="replace")
    return os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]), report


async def prepare_space(spawner):
    """The student's space (make_space), made as the student, and where their study apps log."""
    if AUTH == "dummy":
        home, account = Path(spawner.home_dir), None
    else:
        account = pwd.getpwnam(spawner.user.name)
        home = Path(account.pw_dir)
    status, report = await asyncio.get_running_loop().run_in_executor(
        None, as_user, make_space, account if os.geteuid() == 0 else None, home)
    if status:
        raise RuntimeError(f"the space of {spawner.user.name} at {home} could not be prepared: {report}")
    for line in filter(None, report.splitlines()):
        spawner.log.warning("%s: %s", spawner.user.name, line)
    spawner.environment.update(LSA_LOG_ROOT=str(home / LOGS))
    if os.environ.get("LSA_CLASS_KEY"):  # the class key signs exports (README: what it does and does not prove)
        spawner.environment["LSA_CLASS_KEY"] = os.environ["LSA_CLASS_KEY"]


c.Spawner.pre_spawn_hook = prepare_space

if AUTH == "dummy":
    if os.geteuid() == 0 and os.environ.get("LSA_HUB_ROOT_SANDBOX") != "yes":
        sys.exit("LSA_HUB_AUTH=dummy refuses to run as root: anyone with the class password would run code as "
                 "root. Start the hub as an ordinary user, or use LSA_HUB_AUTH=pam")
    if os.geteuid() == 0:  # a throwaway container where everything is root anyway, such as the kit's CI
        c.Spawner.args.append("--allow-root")
    if not os.environ.get("LSA_HUB_PASSWORD"):
        sys.exit("LSA_HUB_AUTH=dummy needs the class password in LSA_HUB_PASSWORD")
    c.JupyterHub.authenticator_class = "dummy"
    c.DummyAuthenticator.password = os.environ["LSA_HUB_PASSWORD"]
    c.Authenticator.allow_all = not users  # any ID, unless LSA_HUB_USERS lists them
    c.JupyterHub.spawner_class = "simple"
    c.SimpleLocalProcessSpawner.home_dir_template = str(CLASS_ROOT / "home" / "{username}")
    mode = ("<b>Trusted-room mode</b>: one shared class password, and every student's server runs as the same "
            "user, so students can read each other's files." + (" It runs as root, in a throwaway sandbox."
                                                                 if os.geteuid() == 0 else ""))
elif AUTH == "pam":
    groups = set(filter(None, os.environ.get("LSA_HUB_GROUP", "").split(",")))
    if not users and not groups:
        sys.exit("LSA_HUB_AUTH=pam needs LSA_HUB_USERS=s01,s02,... or LSA_HUB_GROUP=<Unix group>: "
                 "otherwise every account on this machine may log in")
    for group in groups:
        try:
            grp.getgrnam(group)
        except KeyError:
            sys.exit(f"LSA_HUB_GROUP: no Unix group {group!r} on this machine")
    c.JupyterHub.authenticator_class = "pam"
    c.JupyterHub.spawner_class = "localprocess"
    c.LocalAuthenticator.allowed_groups = groups
    mode = "<b>Class accounts</b>: sign in with your account on this server; your space is yours alone."
else:
    sys.exit(f"LSA_HUB_AUTH must be pam or dummy, got {AUTH!r}")
c.JupyterHub.template_vars = {"announcement_login": f"{mode} {NAME_RULE}"}

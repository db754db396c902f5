"""JupyterHub for a class running the lsa kit: `make hub` (or `jupyterhub -f deploy/jupyterhub_config.py`).

Every student logs in and gets their own Jupyter server and kernel, started in their own
space, with the kit's notebooks copied there the first time (their edits are never
overwritten). The study apps log to ``<their space>/lsa-logs/<study>/<ID>/``. The teacher
collects every space at once:

    python -m lsa.collect $LSA_CLASS_ROOT/home/*/lsa-logs --study plane --out class-data

Settings, all environment variables (deploy/README.md has the walk-through):

* ``LSA_CLASS_ROOT`` (default /srv/lsa-class): the hub's state (``hub/``) and, with the
  simple spawner, the students' spaces (``home/<username>/``).
* ``LSA_HUB_AUTH``: ``pam`` (default: the machine's user accounts; each student runs as
  their own Unix user in their own home, JupyterHub's LocalProcessSpawner) or ``dummy``
  (one shared password in ``LSA_HUB_PASSWORD``, everyone runs as the hub's user under
  ``LSA_CLASS_ROOT/home``: JupyterHub's SimpleLocalProcessSpawner, for a demo or the test,
  without isolation between students). Dummy usernames must look like IDs (``s07``), so
  no one's name becomes a folder.
* ``LSA_HUB_IP``, ``LSA_HUB_PORT`` (default all interfaces, 8000): where students connect;
  ``LSA_HUB_API_PORT``, ``LSA_PROXY_API_PORT``: the hub's and the proxy's internal ports.
* ``LSA_HUB_SERVER_ARGS``: extra command-line options for every student's server.
"""

import os
import shutil
import sys
from pathlib import Path

c = get_config()  # noqa: F821 (JupyterHub provides it)

KIT = Path(__file__).resolve().parents[1]
CLASS_ROOT = Path(os.environ.get("LSA_CLASS_ROOT", "/srv/lsa-class"))
STATE = CLASS_ROOT / "hub"
STATE.mkdir(parents=True, exist_ok=True)
AUTH = os.environ.get("LSA_HUB_AUTH", "pam")
LOGS = "lsa-logs"  # inside each student's space
# JupyterLab's news and update checks would greet every student with a pop-up
LAB_SETTINGS = {"@jupyterlab/apputils-extension/notification.jupyterlab-settings":
                '{"fetchNews": "false", "checkForUpdates": false}'}

c.JupyterHub.ip = os.environ.get("LSA_HUB_IP", "")
c.JupyterHub.port = int(os.environ.get("LSA_HUB_PORT", "8000"))
c.JupyterHub.hub_port = int(os.environ.get("LSA_HUB_API_PORT", "8081"))
c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{os.environ.get('LSA_PROXY_API_PORT', '8001')}"
c.JupyterHub.db_url = f"sqlite:///{STATE / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(STATE / "jupyterhub_cookie_secret")
c.ConfigurableHTTPProxy.pid_file = str(STATE / "proxy.pid")
# the proxy from `make hub-proxy` (deploy/node_modules), else one on PATH
proxy = KIT / "deploy" / "node_modules" / ".bin" / "configurable-http-proxy"
c.ConfigurableHTTPProxy.command = [str(proxy) if proxy.exists() else "configurable-http-proxy"]

# one single-user Jupyter server (and so its own kernels) per student, from the kit's environment
c.Spawner.cmd = [str(Path(sys.executable).with_name("jupyterhub-singleuser"))]
c.Spawner.default_url = "/lab/tree/notebooks/03-plane-study.ipynb"
c.Spawner.start_timeout = c.Spawner.http_timeout = 180  # a busy 2-core server starts slowly
c.JupyterHub.allow_named_servers = False
# extra options for every student's server, e.g. the browser test's --LabApp.expose_app_in_browser=True
c.Spawner.args = os.environ.get("LSA_HUB_SERVER_ARGS", "").split()


def student_space(spawner) -> Path:
    return Path(spawner.home_dir) if AUTH == "dummy" else Path(os.path.expanduser(f"~{spawner.user.name}"))


def prepare_space(spawner):
    """The notebooks (first login only), the log folder, quiet JupyterLab settings."""
    home = student_space(spawner)
    notebooks = home / "notebooks"
    if not notebooks.exists():
        shutil.copytree(KIT / "notebooks", notebooks, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    (home / LOGS).mkdir(parents=True, exist_ok=True)
    for name, text in LAB_SETTINGS.items():
        path = home / ".jupyter" / "lab" / "user-settings" / name
        if not path.exists():
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
    if AUTH != "dummy":  # the student, not root, owns what was made for them
        for path in [notebooks, home / LOGS, home / ".jupyter"]:
            for p in [path, *path.rglob("*")]:
                shutil.chown(p, spawner.user.name)
    spawner.environment.update(LSA_LOG_ROOT=str(home / LOGS))


c.Spawner.pre_spawn_hook = prepare_space
c.Spawner.env_keep = ["PATH", "PYTHONPATH", "VIRTUAL_ENV", "LANG", "LC_ALL"]

if AUTH == "dummy":
    if not os.environ.get("LSA_HUB_PASSWORD"):
        sys.exit("LSA_HUB_AUTH=dummy needs the class password in LSA_HUB_PASSWORD")
    c.JupyterHub.authenticator_class = "dummy"
    c.DummyAuthenticator.password = os.environ["LSA_HUB_PASSWORD"]
    c.Authenticator.allow_all = True
    c.Authenticator.username_pattern = r"^[a-z]{1,3}\d{1,4}$"  # IDs such as s07, never a name
    c.JupyterHub.spawner_class = "simple"
    c.SimpleLocalProcessSpawner.home_dir_template = str(CLASS_ROOT / "home" / "{username}")
    if os.geteuid() == 0:  # a container or sandbox where everything runs as root
        c.Spawner.args.append("--allow-root")
elif AUTH == "pam":
    c.JupyterHub.authenticator_class = "pam"
    c.JupyterHub.spawner_class = "localprocess"
    c.Authenticator.allowed_users = set(filter(None, os.environ.get("LSA_HUB_USERS", "").split(",")))
    c.Authenticator.allow_all = not c.Authenticator.allowed_users
else:
    sys.exit(f"LSA_HUB_AUTH must be pam or dummy, got {AUTH!r}")

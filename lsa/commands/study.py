"""lsa study: serve a study to participants as a Voilà app (`make study`).

Participants see the form, the view and the questions, nothing else: no code, no teaching
overlay, no robot belief. The study (2D plane or CR5), the log root and the protocol are
chosen here; each participant's trials land in ``<root>/<study>/<ID>/`` as in the notebooks.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from lsa import cli
from lsa.data import paths

APP = Path(__file__).resolve().parents[1] / "study" / "participant.ipynb"
PROTOCOLS = {"paper": 5, "short": 1}  # Phase-1 trials per condition: the paper's, or a quick class demo


def command(study: str, root: Path, per_condition: int, port: int, ip: str) -> tuple[list[str], dict]:
    """The Voilà command line and environment that serve ``study``."""
    env = {**os.environ, "LSA_STUDY": study, "LSA_LOG_ROOT": str(root), "LSA_PER_CONDITION": str(per_condition)}
    env.pop("LSA_HEADLESS", None)  # a real browser drives this app
    voila = str(Path(sys.executable).with_name("voila"))
    # A closed or reloaded page asks Voilà to shut its kernel down with a beacon that carries no _xsrf token, so
    # Voilà refuses it (voila issue #1458) and the kernel, which holds the participant's writer lock, lives on.
    # The check is off for this app alone so that a participant who reloads the page can resume.
    return [voila, str(APP), "--no-browser", f"--port={port}", f"--Voila.ip={ip}", "--strip_sources=True",
            "--show_tracebacks=False", "--theme=light", "--Voila.tornado_settings=disable_check_xsrf=True"], env


def main(argv=None) -> int:
    parser = cli.parser("study", __doc__.split(": ")[1].split("\n")[0])
    parser.add_argument("--study", choices=["plane", "cr5"], default="plane", help="the 2D study or the CR5 study")
    parser.add_argument("--root", type=Path, default=paths.ROOT / "data" / "raw",
                        help="log root (default data/raw); trials go to <root>/<study>/<participant ID>/")
    parser.add_argument("--protocol", choices=sorted(PROTOCOLS), default="paper",
                        help="paper: 5 Phase-1 trials per condition (§IV-A, §V-A); short: 1, for a class demo")
    parser.add_argument("--port", type=int, default=8866)
    parser.add_argument("--ip", default="127.0.0.1", help="address to listen on (0.0.0.0 for a classroom network)")
    args = parser.parse_args(argv)
    if not 1 <= args.port <= 65535:
        raise ValueError(f"--port {args.port} is not a TCP port (1-65535)")
    root = args.root.resolve()
    if root.exists() and not root.is_dir():
        raise ValueError(f"--root {root} is a file, not a folder")
    root.mkdir(parents=True, exist_ok=True)
    cmd, env = command(args.study, root, PROTOCOLS[args.protocol], args.port, args.ip)
    if not Path(cmd[0]).is_file():
        raise ValueError(f"{cmd[0]} not found: Voilà (the kit's serve extra) is not installed; `make setup` installs it")
    print(f"serving the {args.study} study ({args.protocol} protocol) at http://{args.ip}:{args.port}/ ; "
          f"logs in {root / args.study}; Ctrl-C stops", flush=True)
    # Voilà takes this process over, so a stop signal (Ctrl-C, or a terminate from a supervisor) reaches Voilà
    # itself and its kernels end with it; a child Voilà would outlive a terminated parent.
    os.execve(cmd[0], cmd, env)

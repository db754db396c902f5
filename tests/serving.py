"""Servers the tests start (JupyterLab, Voilà, the study command): a free port, and a server that is stopped."""

from __future__ import annotations

import contextlib
import socket
import subprocess
import time
import urllib.request


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def port_is_free(port: int) -> bool:
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) != 0


@contextlib.contextmanager
def serving(server: subprocess.Popen, url: str, failure: str):
    """Wait until ``url`` answers, run the block, then stop ``server`` by its own PID."""
    for _ in range(120):
        try:
            urllib.request.urlopen(url, timeout=15)  # Voilà renders the page (a kernel) per request: no retry storm
            break
        except OSError:
            time.sleep(0.5)
    else:
        server.kill()
        raise RuntimeError(failure)
    try:
        yield
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()

"""``make study`` (python -m lsa.serve): what it serves, and bad input as one line with exit status 2."""

from lsa import cli, serve


def test_the_command_serves_the_participant_app_with_its_settings(tmp_path):
    cmd, env = serve.command("cr5", tmp_path, 1, 8899, "127.0.0.1")
    assert cmd[1] == str(serve.APP) and serve.APP.exists()
    assert "--strip_sources=True" in cmd and "--port=8899" in cmd  # participants never see code
    assert (env["LSA_STUDY"], env["LSA_LOG_ROOT"], env["LSA_PER_CONDITION"]) == ("cr5", str(tmp_path), "1")
    assert "LSA_HEADLESS" not in env


def test_bad_settings_are_one_line(tmp_path, capsys):
    (tmp_path / "file").write_text("")
    assert cli.run(serve.main, ["--port", "70000"]) == cli.BAD_INPUT
    assert cli.run(serve.main, ["--root", str(tmp_path / "file")]) == cli.BAD_INPUT
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 2 and "70000" in lines[0] and "is a file" in lines[1]


def test_stopping_the_command_stops_voila_and_frees_its_port(tmp_path):
    """A terminated ``make study`` leaves no Voilà (and no kernel holding a writer lock) behind."""
    import socket
    import subprocess
    import sys
    import time
    import urllib.request

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    server = subprocess.Popen([sys.executable, "-m", "lsa.serve", "--root", str(tmp_path), "--port", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}/"
    try:
        for _ in range(120):
            try:
                urllib.request.urlopen(url, timeout=1)
                break
            except OSError:
                time.sleep(0.5)
        else:
            raise AssertionError("Voilà did not start")
    finally:
        server.terminate()
        server.wait(timeout=30)
    time.sleep(1.0)
    with socket.socket() as s:
        assert s.connect_ex(("127.0.0.1", port)) != 0, "something still serves the study after the command stopped"

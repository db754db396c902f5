"""``make study`` (python -m lsa.serve): what it serves, and bad input as one line with exit status 2."""

from lsa import cli
from lsa.commands import study as serve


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
    import subprocess
    import sys
    import time

    from serving import free_port, port_is_free, serving

    port = free_port()
    server = subprocess.Popen([sys.executable, "-m", "lsa.serve", "--root", str(tmp_path), "--port", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with serving(server, f"http://127.0.0.1:{port}/", "Voilà did not start"):
        pass
    time.sleep(1.0)
    assert port_is_free(port), "something still serves the study after the command stopped"

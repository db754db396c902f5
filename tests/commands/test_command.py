"""The `lsa` command: its subcommands, the old `python -m lsa.X` aliases, bad input as one line, missing extras."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from lsa import __main__ as command
from lsa import cli

LSA = Path(sys.executable).with_name("lsa")  # the console script of [project.scripts]


def _run(*args, exe=(str(LSA),)):
    return subprocess.run([*exe, *args], capture_output=True, text=True)


def test_lsa_help_lists_every_subcommand_with_one_line_each():
    out = _run("--help")
    assert out.returncode == 0, out.stderr
    listed = [line.split()[0] for line in out.stdout.splitlines() if line.startswith("  ")]
    assert listed == list(command.COMMANDS)
    for name in ("data", "analysis", "replay", "fit", "validate", "collect", "fetch", "sweep", "study", "book",
                 "reproduce"):
        assert name in listed


def test_lsa_help_imports_no_subcommand():
    probe = ("import sys\nfrom lsa.__main__ import main\nmain(['--help'])\n"
             "print(sorted(m for m in sys.modules if m in {'lsa.cli', 'lsa.commands.analysis', 'pandas', 'jsonschema'}))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.splitlines()[-1] == "[]"


@pytest.mark.parametrize("name", list(command.COMMANDS))
def test_every_subcommand_has_help_under_its_lsa_name(name, capsys):
    if importlib.util.find_spec(command.COMMANDS[name][0]) is None:
        pytest.skip(f"{command.COMMANDS[name][0]} is not written yet")
    try:
        status = command.main([name, "--help"])
    except SystemExit as stop:  # argparse's --help
        status = stop.code
    assert status == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: lsa {name}") or name == "precompile"
    assert cli.invoked_as is None


def test_a_real_subcommand_writes_its_table(tmp_path):
    out = _run("sweep", "--grid", "lam=0,5", "--seeds", "1", "--participants", "2", "--per-condition", "1",
               "--workers", "0", "--out", str(tmp_path / "sweep.csv"))
    assert out.returncode == 0, out.stderr
    table = pd.read_csv(tmp_path / "sweep.csv")
    assert table.lam.tolist() == [0, 5] and set(table.data) == {"synthetic"}


def test_python_m_lsa_is_the_same_command():
    out = _run("no-such-command", exe=(sys.executable, "-m", "lsa"))
    assert out.returncode == 2 and len(out.stderr.splitlines()) == 1


@pytest.mark.parametrize("module", ["lsa.cohorts", "lsa.fetch", "lsa.serve", "lsa.replay"])
def test_the_old_python_m_lines_still_work(module):
    out = _run("--help", exe=(sys.executable, "-m", module))
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith(f"usage: python -m {module}")


def test_lsa_teach_is_the_study_module():
    from lsa import teach
    from lsa.study import teach as study_teach

    assert teach is study_teach


@pytest.mark.parametrize("argv", [["no-such-command"], ["anlysis"], ["data", "--no-such-flag"], ["sweep", "--grid",
                                                                                                   "lam", "--out", "x"]])
def test_bad_input_is_one_line_and_exit_2(argv):
    out = _run(*argv)
    assert out.returncode == 2
    assert len(out.stderr.strip().splitlines()) == 1, out.stderr
    assert "Traceback" not in out.stderr


def test_a_notebook_cell_that_fails_in_a_refresh_is_one_line_and_leaves_the_notebook(tmp_path):
    import nbformat

    path = tmp_path / "broken.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("raise ValueError('no such file: x.csv')")]),
                   path)
    before = path.read_bytes()
    out = _run("notebooks", "refresh", str(path))
    assert out.returncode == 2 and "Traceback" not in out.stderr
    err = [line for line in out.stderr.strip().splitlines() if not line.startswith("warning:")]
    assert err == [f"error: {path}: a cell failed, nothing was written: ValueError: no such file: x.csv"], out.stderr
    assert path.read_bytes() == before


def test_a_command_whose_module_is_missing_says_so_in_one_line(monkeypatch, capsys):
    monkeypatch.setitem(command.COMMANDS, "validate", ("lsa.no_such_module", "a command not written yet"))
    assert command.main(["validate"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "lsa.no_such_module" in err


def test_no_subcommand_prints_the_list_and_exit_2():
    out = _run()
    assert out.returncode == 2 and "commands:" in out.stderr


def test_the_participant_app_without_voila_names_make_setup(tmp_path, monkeypatch, capsys):
    from lsa.commands import study as serve

    monkeypatch.setattr(serve.sys, "executable", str(tmp_path / "bin" / "python"))  # no voila beside it
    monkeypatch.setattr(cli, "invoked_as", None)
    assert cli.run(serve.main, ["--root", str(tmp_path / "logs")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "make setup" in err and "serve extra" in err


def test_a_cluster_sweep_without_dask_names_make_setup(tmp_path, monkeypatch, capsys):
    from lsa import sweep

    monkeypatch.setitem(sys.modules, "distributed", None)  # as if the dask extra were not installed
    assert cli.run(sweep.main, ["--grid", "lam=0", "--address", "tcp://127.0.0.1:1", "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "make setup" in err and "dask" in err


def test_a_sweep_on_a_cluster_from_python_without_dask_names_make_setup(monkeypatch):
    from lsa.sim import sweep

    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(ImportError, match="make setup"):
        sweep.run_tasks(print, [((1,), {})], address="tcp://127.0.0.1:1", progress=False)

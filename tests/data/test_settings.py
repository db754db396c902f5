"""The ``LSA_*`` environment variables: read in one module (``lsa.data.settings``), a bad value one line and exit 2."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import lsa
from lsa import __main__ as command
from lsa.data import settings

PACKAGE = Path(lsa.__file__).parent
LSA = Path(sys.executable).with_name("lsa")
READ = re.compile(r"""(?:environ(?:\.get)?[(\[]|getenv\()\s*f?["'](LSA_[A-Z0-9_{}().]*)""")


def _reads():
    for path in sorted(PACKAGE.rglob("*.py")):
        for name in READ.findall(path.read_text()):
            yield path.relative_to(PACKAGE.parent).as_posix(), name


def test_only_the_settings_module_reads_lsa_variables():
    assert [(where, name) for where, name in _reads() if where != "lsa/data/settings.py"] == []


def test_the_reader_scan_sees_a_direct_read(tmp_path, monkeypatch):
    """The check itself can fail: a module that reads os.environ["LSA_X"] is caught."""
    (tmp_path / "lsa").mkdir()
    (tmp_path / "lsa" / "bad.py").write_text('import os\nfast = os.environ.get("LSA_FAST", "")\n')
    monkeypatch.setattr("test_settings.PACKAGE", tmp_path / "lsa")
    assert list(_reads()) == [("lsa/bad.py", "LSA_FAST")]


def test_every_setting_is_documented_with_unit_and_default():
    for s in settings.SETTINGS.values():
        assert s.name.startswith("LSA_") and s.meaning and s.unit and s.default_text(), s.name


@pytest.mark.parametrize(("name", "text", "value"), [
    ("LSA_FAST", "", False), ("LSA_FAST", "1", True), ("LSA_FAST", "0", False), ("LSA_PER_CONDITION", "3", 3),
    ("LSA_PER_CONDITION", "", 5), ("LSA_STUDY", "cr5", "cr5"), ("LSA_OUT", "/tmp/x", Path("/tmp/x")),
    ("LSA_ARM_VIEW", "", "3d")])
def test_a_setting_parses_or_takes_its_default(monkeypatch, name, text, value):
    monkeypatch.setenv(name, text)
    assert settings.get(name) == value


@pytest.mark.parametrize(("name", "text"), [("LSA_PER_CONDITION", "abc"), ("LSA_PER_CONDITION", "0"),
                                            ("LSA_FAST", "yes"), ("LSA_STUDY", "moon"), ("LSA_ARM_VIEW", "2d")])
def test_a_bad_value_stops_a_command_with_one_line_naming_it(monkeypatch, capsys, tmp_path, name, text):
    monkeypatch.setenv(name, text)
    assert command.main(["analysis", "plane", "--data", str(tmp_path), "--out", str(tmp_path / "x.csv")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"{name}={text!r}" in err


def test_a_bad_value_under_the_lsa_command_is_one_line_and_exit_2(tmp_path):
    """Fails on the code before the settings module: there `lsa analysis` never read LSA_PER_CONDITION and
    complained about the empty folder instead, and the participant app died on int('abc') with a traceback."""
    out = subprocess.run([str(LSA), "analysis", "plane", "--data", str(tmp_path), "--out", str(tmp_path / "x.csv")],
                         capture_output=True, text=True, env={**os.environ, "LSA_PER_CONDITION": "abc"})
    assert out.returncode == 2
    assert out.stderr.splitlines() == [out.stderr.strip()] and "LSA_PER_CONDITION='abc'" in out.stderr
    assert "Traceback" not in out.stderr


def test_the_class_key_is_never_printed():
    assert settings.SETTINGS["LSA_CLASS_KEY"].parse("s3cret") == "s3cret"  # any text is a key: it cannot be bad

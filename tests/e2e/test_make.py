"""The Makefile: `make help` lists every target; `make clean` never deletes logged trials."""

import re
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_help_is_the_default_and_lists_every_target():
    text = (ROOT / "Makefile").read_text()
    targets = set(re.findall(r"^([a-z][a-z-]*):", text, flags=re.M))
    out = subprocess.run(["make", "-s", "-C", str(ROOT)], capture_output=True, text=True, check=True).stdout
    listed = set(re.findall(r"^  make (\S+)", out, flags=re.M))  # the target column, not "make" in a help text
    assert targets == listed, f"targets without a help line: {targets - listed}"


def test_clean_keeps_logged_trials_and_removes_derived_tables(tmp_path):
    shutil.copy(ROOT / "Makefile", tmp_path / "Makefile")
    trial = tmp_path / "data" / "raw" / "plane" / "P01" / "trial-001.json"
    fetched = tmp_path / "data" / "external" / "cr5-study" / "P1.json"
    derived = tmp_path / "data" / "processed" / "summary.md"
    for path in (trial, fetched, derived):
        path.parent.mkdir(parents=True)
        path.write_text("{}")
    subprocess.run(["make", "-s", "-C", str(tmp_path), "clean"], check=True, capture_output=True)
    assert trial.exists() and fetched.exists() and not derived.exists()


def test_the_recipes_run_the_kit_through_the_lsa_command():
    from lsa.__main__ import COMMANDS

    text = (ROOT / "Makefile").read_text()
    assert re.search(r"^LSA := \$\(VENV\)/bin/lsa$", text, flags=re.M)
    assert not re.findall(r"-m lsa\.\w+", text), "a recipe calls python -m lsa.X: use $(LSA) X"
    used = re.findall(r"\$\(LSA\) (\S+)", text)
    assert used and set(used) <= set(COMMANDS)

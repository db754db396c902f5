"""conftest's lists name real tests: a moved or renamed file would otherwise silently lose its e2e marker (and run in
make test-fast) or its place in the start order."""

import ast
from pathlib import Path

import pytest
from conftest import BROWSER_FILES, E2E, LONGEST

ROOT = Path(__file__).resolve().parents[2]


def missing(entry: str) -> str | None:
    """Why ``path[::name]`` names no test: the file is not there, or has no such function or class."""
    path, _, name = entry.partition("::")
    if not (ROOT / path).is_file():
        return f"{path} is not a file"
    if name and path.endswith(".py") and not path.startswith("lsa/"):  # lsa/...::module is a doctest
        tree = ast.parse((ROOT / path).read_text())
        defined = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
        if name.split("[")[0] not in defined:
            return f"{path} has no {name}"
    return None


@pytest.mark.parametrize("entry", dict.fromkeys([*E2E, *BROWSER_FILES, *(unit for unit in LONGEST if "/" in unit)]),
                         ids=str)
def test_every_listed_test_exists(entry):
    assert missing(entry) is None, missing(entry)


def test_the_check_sees_a_moved_file_and_a_renamed_test():
    assert missing("tests/test_make.py") == "tests/test_make.py is not a file"
    assert missing("tests/e2e/test_make.py::test_gone") == "tests/e2e/test_make.py has no test_gone"
    assert missing("tests/e2e/test_make.py::test_help_is_the_default_and_lists_every_target") is None

"""Committed notebooks are clean, and each one has key numbers that nbval really checks."""

import pytest

from lsa import notebooks

PATHS = sorted(notebooks.NOTEBOOKS.glob("*.ipynb"))


@pytest.mark.parametrize("path", PATHS, ids=[p.name for p in PATHS])
def test_notebook_is_clean_and_checks_key_numbers(path):
    assert notebooks.problems(path) == []
    import nbformat

    nb = nbformat.read(path, as_version=4)
    assert any(notebooks.is_check_cell(c) for c in nb.cells), "no key-number cell for nbval to check"

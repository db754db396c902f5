"""Committed notebooks are valid and clean, and each one has key numbers that nbval really checks."""

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_notebook, new_output

from lsa.commands import notebooks as notebooks_command
from lsa.study import notebooks

PATHS = sorted(notebooks.NOTEBOOKS.glob("*.ipynb"))


@pytest.mark.parametrize("path", PATHS, ids=[p.name for p in PATHS])
def test_notebook_is_valid_nbformat(path):
    # JupyterLab, nbconvert and the book refuse a notebook that fails the schema
    nbformat.validate(nbformat.read(path, as_version=4))


@pytest.mark.parametrize("path", PATHS, ids=[p.name for p in PATHS])
def test_notebook_is_clean_and_checks_key_numbers(path):
    assert notebooks.problems(path) == []
    nb = nbformat.read(path, as_version=4)
    assert any(notebooks.is_check_cell(c) for c in nb.cells), "no key-number cell for nbval to check"


def test_strip_keeps_a_check_cells_result_valid_and_drops_the_rest():
    """`make notebooks` stores a check cell's execute_result: nbformat requires its count."""
    result = new_output("execute_result", {"text/plain": "42"}, execution_count=9, metadata={"x": 1})
    nb = new_notebook(cells=[
        new_code_cell("plot()", execution_count=3, outputs=[new_output("stream", name="stdout", text="a")]),
        new_code_cell(f"{notebooks.CHECK}\n6 * 7", execution_count=9, outputs=[result]),
    ])
    nb.metadata["widgets"] = {}
    notebooks.strip(nb)
    assert notebooks.invalid(nb) == []
    first, check = nb.cells
    assert first.outputs == [] and first.execution_count is None
    assert check.execution_count == 2 and check.outputs[0]["execution_count"] == 2
    assert check.outputs[0]["metadata"] == {} and "widgets" not in nb.metadata


def test_check_reports_an_invalid_notebook(tmp_path, capsys):
    nb = new_notebook(cells=[new_code_cell(f"{notebooks.CHECK}\n1", execution_count=1, outputs=[
        new_output("execute_result", {"text/plain": "1"}, execution_count=1)])])
    del nb.cells[0].outputs[0]["execution_count"]  # as the old `make notebooks` wrote notebook 09
    path = tmp_path / "bad.ipynb"
    nbformat.write(nb, path)
    assert notebooks_command.main(["check", str(path)]) == 1
    assert "not a valid notebook: 'execution_count' is a required property" in capsys.readouterr().out


def test_wrapped_table_keeps_long_strings_whole_and_its_bytes_stable():
    long = "chosen: " + "a reason that runs on well past the fifty characters pandas shows " * 2
    rows = [{"parameter": "dt", "value": 1 / 30, "source": long}, {"parameter": "x<y", "value": None, "source": "s"}]
    page = notebooks.wrapped_table(rows).to_html()
    assert long.strip() in page and "…" not in page and "0.0333333<" in page and "x&lt;y" in page
    assert "white-space: normal" in page and notebooks.wrapped_table(rows).to_html() == page

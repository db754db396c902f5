"""make book: executed notebooks to a static site with figures, tables and an index."""

from __future__ import annotations

import base64
import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import nbformat  # noqa: E402
import pandas as pd  # noqa: E402
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output  # noqa: E402

from lsa import book, cli  # noqa: E402


def executed(title: str, lead: str):
    """A notebook as nbconvert leaves it: a figure, a table and a live app among its outputs."""
    fig, ax = plt.subplots()
    ax.plot([0, 1], [1, 0])
    png = io.BytesIO()
    fig.savefig(png, format="png")
    plt.close(fig)
    table = pd.DataFrame({"measure": ["intuitiveness"], "p": [0.003]}).to_html()
    widget = {"model_id": "abc", "version_major": 2, "version_minor": 0}
    nb = new_notebook(cells=[
        new_markdown_cell(f"# {title}\n\n{lead}\n\nMore prose."),
        new_code_cell("fig", outputs=[new_output("display_data", {"image/png": base64.b64encode(png.getvalue()).decode()})]),
        new_code_cell("table", outputs=[new_output("execute_result", {"text/html": table}, execution_count=2)]),
        new_code_cell("app", outputs=[new_output("display_data", {"application/vnd.jupyter.widget-view+json": widget,
                                                                  "text/plain": "VBox(...)"})]),
    ])
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    return nb


def test_book_pages_carry_figures_and_tables_and_the_index_links_them(tmp_path, capsys):
    src = tmp_path / "executed"
    src.mkdir()
    nbformat.write(executed("05 · The 2D study's statistics", "Every test of §IV-B."), src / "05-plane-analysis.ipynb")
    nbformat.write(executed("02 · Adaptive authority", "Eq. 11 sets the share."), src / "02-authority.ipynb")
    out = tmp_path / "book"
    assert cli.run(book.main, ["--notebooks", str(src), "--out", str(out)]) == 0
    index = (out / "index.html").read_text()
    assert index.index("02-authority.html") < index.index("05-plane-analysis.html")
    assert "05 · The 2D study&#x27;s statistics" in index and "Every test of §IV-B." in index
    page = (out / "05-plane-analysis.html").read_text()
    assert "data:image/png;base64," in page and "<td>intuitiveness</td>" in page
    assert "lsa-live-note" in page and "widget-state" not in page and "VBox(...)" not in page
    first = {p.name: p.read_bytes() for p in out.iterdir()}
    assert cli.run(book.main, ["--notebooks", str(src), "--out", str(out)]) == 0
    assert {p.name: p.read_bytes() for p in out.iterdir()} == first  # same notebooks, same bytes
    capsys.readouterr()
    assert cli.run(book.main, ["--notebooks", str(tmp_path / "none"), "--out", str(out)]) == cli.BAD_INPUT
    assert "run `make reproduce` first" in capsys.readouterr().err

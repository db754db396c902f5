"""make book: executed notebooks to a static site with figures, tables, formulas, links and an index.

The last test builds the book from the committed notebooks (notebook 01 executed as
``make test`` runs it) and opens it in headless Chromium with every request that is not a
local file refused: the figures load and MathJax typesets the formulas without the network.
"""

from __future__ import annotations

import base64
import io
import json
import re
import shutil
from html.parser import HTMLParser

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import nbformat  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output  # noqa: E402

import lsa  # noqa: E402
from lsa import cli  # noqa: E402
from lsa.commands import book as book_command  # noqa: E402
from lsa.study import book, notebooks  # noqa: E402

WIDGET = "application/vnd.jupyter.widget-view+json"


def png() -> str:
    fig, ax = plt.subplots()
    ax.plot([0, 1], [1, 0])
    out = io.BytesIO()
    fig.savefig(out, format="png")
    plt.close(fig)
    return base64.b64encode(out.getvalue()).decode()


def app_state(picture: str) -> dict:
    """An interact app as nbclient stores it: a box holding a slider and the output area it drew into."""
    model = lambda name, **state: {"model_name": name, "model_module": "@jupyter-widgets/controls",  # noqa: E731
                                   "model_module_version": "2.0.0", "state": state}
    return {
        "box": model("VBoxModel", children=["IPY_MODEL_slider", "IPY_MODEL_out"]),
        "slider": model("FloatSliderModel", description="state x (px)", value=300.0),
        "out": model("OutputModel", outputs=[{"output_type": "display_data", "metadata": {},
                                              "data": {"image/png": picture, "text/plain": "<Figure>"}}]),
    }


def nav_links(page: str) -> dict:
    """{"prev": href, "next": href} of a page's links (nbconvert's parser reorders attributes)."""
    found = {}

    class Links(HTMLParser):
        def handle_starttag(self, tag, attrs):
            attrs = dict(attrs)
            if tag == "a" and attrs.get("rel") in ("prev", "next"):
                found.setdefault(attrs["rel"], attrs["href"])

    Links().feed(page)
    return found


def executed(title: str, lead: str):
    """A notebook as nbconvert leaves it: a figure, a table, an app with its picture, and one without."""
    table = pd.DataFrame({"measure": ["intuitiveness"], "p": [0.003]}).to_html()
    view = lambda model: {WIDGET: {"model_id": model, "version_major": 2, "version_minor": 0},  # noqa: E731
                          "text/plain": "VBox(...)"}
    nb = new_notebook(cells=[
        new_markdown_cell(f"# {title}\n\n{lead}\n\nMore prose, $b^{{t+1}}(\\theta)$."),
        new_code_cell("fig", outputs=[new_output("display_data", {"image/png": png()})]),
        new_code_cell("table", execution_count=2, outputs=[new_output("execute_result", {"text/html": table},
                                                                      execution_count=2)]),
        new_code_cell("w.interact(plot)", outputs=[new_output("display_data", view("box"))]),
        new_code_cell("live.app()", outputs=[new_output("display_data", view("gone"))]),
    ])
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": app_state(png())}}
    return nb


def test_book_pages_carry_figures_tables_app_pictures_and_links(tmp_path, capsys):
    src = tmp_path / "executed"
    src.mkdir()
    nbformat.write(executed("05 · The 2D study's statistics", "Every test of §IV-B."), src / "05-plane-analysis.ipynb")
    nbformat.write(executed("02 · Adaptive authority", "Eq. 11 sets the share."), src / "02-authority.ipynb")
    out = tmp_path / "book"
    assert cli.run(book_command.main, ["--notebooks", str(src), "--out", str(out)]) == 0
    index = (out / "index.html").read_text()
    assert index.index("02-authority.html") < index.index("05-plane-analysis.html")
    assert "05 · The 2D study&#x27;s statistics" in index and "Every test of §IV-B." in index
    page = (out / "05-plane-analysis.html").read_text()
    assert "<td>intuitiveness</td>" in page
    # the figure and the app's picture, the app's setting, and a note for the app that left none
    assert len(re.findall(r"<img[^>]+src=.data:image/png;base64,", page)) == 2 and "as the notebook ran, at state x (px) = 300." in page
    assert "An interactive app was here" in page
    assert "widget-state" not in page and "VBox(...)" not in page and WIDGET not in page
    # previous, next and index on every page, each to a page that exists
    links = {p.name: nav_links(p.read_text()) for p in out.glob("*.html")}
    assert links == {"index.html": {"next": "02-authority.html"},
                     "02-authority.html": {"prev": "index.html", "next": "05-plane-analysis.html"},
                     "05-plane-analysis.html": {"prev": "02-authority.html"}}
    assert all(re.search(r"href=.index.html.>Index</a>", (out / name).read_text()) for name in links if name != "index.html")
    assert all(name in links for page_links in links.values() for name in page_links.values())
    # nothing from a CDN: the kit's MathJax sits beside the pages
    for p in out.glob("*.html"):
        assert not re.search(r"<script[^>]+src=['\"]?(https?:)?//", p.read_text()), p.name
        assert re.search(r"<script[^>]+src=.tex-svg-full.js.", p.read_text()), p.name
    assert (out / "tex-svg-full.js").read_bytes() == (book.ASSETS / "tex-svg-full.js").read_bytes()
    first = {p.name: p.read_bytes() for p in out.iterdir()}
    assert cli.run(book_command.main, ["--notebooks", str(src), "--out", str(out)]) == 0
    assert {p.name: p.read_bytes() for p in out.iterdir()} == first  # same notebooks, same bytes
    capsys.readouterr()
    assert cli.run(book_command.main, ["--notebooks", str(tmp_path / "none"), "--out", str(out)]) == cli.BAD_INPUT
    assert "run `make reproduce` first" in capsys.readouterr().err


def test_an_invalid_notebook_is_one_line_and_status_2(tmp_path, capsys):
    src = tmp_path / "executed"
    src.mkdir()
    nb = executed("02 · Adaptive authority", "Eq. 11 sets the share.")
    del nb.cells[2].outputs[0]["execution_count"]  # as the committed notebook 09 was
    (src / "09-paper-and-code.ipynb").write_text(json.dumps(nb))
    (src / "10-broken.ipynb").write_text("{not json")
    assert cli.run(book_command.main, ["--notebooks", str(src), "--out", str(tmp_path / "book")]) == cli.BAD_INPUT
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "09-paper-and-code.ipynb: not a valid notebook" in err
    assert "'execution_count' is a required property" in err and not (tmp_path / "book").exists()
    (src / "09-paper-and-code.ipynb").unlink()
    assert cli.run(book_command.main, ["--notebooks", str(src), "--out", str(tmp_path / "book")]) == cli.BAD_INPUT
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: ") and "10-broken.ipynb: not " in err


def test_mathjax_is_the_pinned_npm_package():
    pin = json.loads((book.ASSETS / "package.json").read_text())["dependencies"]["mathjax"]
    lock = json.loads((book.ASSETS / "package-lock.json").read_text())["packages"]["node_modules/mathjax"]
    assert lock["version"] == pin
    assert f'VERSION="{pin}"' in (book.ASSETS / "tex-svg-full.js").read_text()


# The browser half needs Debian's chromium and playwright, as the classroom test does (and fails
# rather than skips under CI there).
from test_browser import CHROMIUM, FLAGS, REASON, sync_playwright  # noqa: E402

PAGE_FACTS = """() => {
  const prose = [...document.querySelectorAll('.jp-RenderedMarkdown, .lead')];
  return {
    formulas: document.querySelectorAll('mjx-container').length,
    errors: document.querySelectorAll('mjx-merror, [data-mjx-error]').length,
    rawTeX: prose.map(e => e.innerText).join('\\n').match(/\\$[^$\\n]+\\$/g) || [],
    images: document.images.length,
    broken: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).length,
    cut: [...document.querySelectorAll('td')].filter(td => td.innerText.trim().endsWith('…')).length,
    text: document.body.innerText,
  };
}"""


@pytest.fixture(scope="module")
def built_book(tmp_path_factory):
    """The committed notebooks, with notebook 01 executed as nbval runs it, as a book."""
    src = tmp_path_factory.mktemp("notebooks")
    for path in notebooks.NOTEBOOKS.glob("*.ipynb"):
        shutil.copy(path, src / path.name)
    first = src / "01-formulation.ipynb"
    nbformat.write(notebooks.execute(nbformat.read(first, as_version=4), notebooks.NOTEBOOKS), first)
    out = tmp_path_factory.mktemp("book")
    book.render(src, out)
    return out


@pytest.mark.skipif(bool(REASON), reason=REASON)
def test_the_book_shows_figures_and_formulas_offline(built_book):
    refused = []

    def offline(route):
        url = route.request.url
        if url.startswith(("file://", "data:")):
            route.continue_()
        else:
            refused.append(url)
            route.abort()

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        context = browser.new_context(viewport={"width": 1280, "height": 900})
        context.route("**/*", offline)
        facts = {}
        for page_file in sorted(built_book.glob("*.html")):
            page = context.new_page()
            page.goto(page_file.as_uri())
            page.wait_for_function("window.MathJax && MathJax.startup && MathJax.startup.promise")
            page.evaluate("MathJax.startup.promise")
            facts[page_file.name] = page.evaluate(PAGE_FACTS)
            page.close()
        browser.close()
    assert refused == []
    for name, f in facts.items():
        assert f["errors"] == 0 and f["rawTeX"] == [] and f["broken"] == 0, name
    assert all(facts[n]["formulas"] > 0 for n in ("01-formulation.html", "02-authority.html", "index.html"))
    one = facts["01-formulation.html"]
    # the five apps' pictures and the paths figure, and no app left as a note
    assert one["images"] >= 6 and "An interactive app was here" not in one["text"], one["images"]
    assert one["text"].count("A picture of this interactive app") == 5
    # the parameter table's sources in full
    longest = max((r["source"] for r in lsa.PAPER_2D.table()), key=len)
    assert one["cut"] == 0 and " ".join(longest.split()) in " ".join(one["text"].split())

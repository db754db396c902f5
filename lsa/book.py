"""python -m lsa.book [--notebooks DIR] [--out DIR]: the executed notebooks as a static site (`make book`).

Reads the notebooks ``make reproduce`` executed (``build/notebooks/``) and writes one HTML
page per notebook, with its figures and tables embedded, and ``index.html`` listing them
with their opening lines and, when present, ``data/processed/summary.md`` (the kit's
numbers beside the paper's). A class reads the results in any browser without running
anything. The live apps (widgets) need a kernel, so each is replaced by a line saying where
to use it. Same notebooks, same bytes. Formulas are typeset by MathJax, which the pages
load from its public CDN as every nbconvert page does; offline they show as TeX.
"""

from __future__ import annotations

import html
import re
import sys
from pathlib import Path

import nbformat
from nbconvert import HTMLExporter
from nbconvert.filters import markdown2html

from lsa import cli
from lsa.data import paths
from lsa.data.logs import LogError

WIDGET = "application/vnd.jupyter.widget-view+json"
LIVE_NOTE = ("<p class='lsa-live-note'><em>An interactive app was here: open this notebook in JupyterLab "
             "(<code>make lab</code>) to use it.</em></p>")


def without_widgets(nb):
    """The notebook with each widget view replaced by a note (in place)."""
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            if WIDGET in out.get("data", {}):
                out["data"] = {"text/html": LIVE_NOTE}
    return nb


def summary_of(nb) -> tuple[str, str]:
    """The notebook's title (its first heading) and first paragraph of prose."""
    title, para = "", ""
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        for block in re.split(r"\n\s*\n", cell.source):
            block = block.strip()
            if not title and block.startswith("#"):
                title = block.splitlines()[0].lstrip("#").strip()
                block = "\n".join(block.splitlines()[1:]).strip()
            if title and block and not para and not block.startswith("#"):
                para = block
        if title and para:
            break
    return title, para


def render(notebooks, out) -> list[Path]:
    """Write ``out/<notebook>.html`` for each executed notebook and ``out/index.html``."""
    notebooks, out = Path(notebooks), Path(out)
    found = sorted(notebooks.glob("*.ipynb"))
    if not found:
        raise LogError(f"no executed notebooks in {notebooks}; run `make reproduce` first")
    out.mkdir(parents=True, exist_ok=True)
    exporter = HTMLExporter(template_name="lab")
    entries, written = [], []
    for path in found:
        nb = without_widgets(nbformat.read(path, as_version=4))
        body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": path.stem}})
        page = out / f"{path.stem}.html"
        page.write_text(body)
        written.append(page)
        title, para = summary_of(nb)
        entries.append(f"<li><a href='{page.name}'>{html.escape(title or path.stem)}</a>"
                       f"<div class='lead'>{markdown2html(para)}</div></li>")
    summary = paths.tables_dir() / "summary.md"
    results = markdown2html(summary.read_text()) if summary.exists() else ""
    index = out / "index.html"
    index.write_text(INDEX.format(entries="\n".join(entries), results=results, mathjax=exporter.mathjax_url))
    return [index, *written]


INDEX = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>lsa: Legible Shared Autonomy, executed notebooks</title>
<script type="text/x-mathjax-config">MathJax.Hub.Config({{tex2jax: {{inlineMath: [["$", "$"]]}}}});</script>
<script src="{mathjax}"></script>
<style>
body {{ font: 16px/1.5 system-ui, sans-serif; max-width: 60rem; margin: 2rem auto; padding: 0 1rem; color: #222; }}
li {{ margin: 0 0 1rem; }} li > a {{ font-weight: 600; font-size: 1.1rem; }} .lead p {{ margin: .2rem 0; color: #444; }}
table {{ border-collapse: collapse; font-size: .9rem; }} td, th {{ border: 1px solid #ccc; padding: .2rem .5rem; }}
</style></head><body>
<h1>Legible Shared Autonomy: the kit's notebooks, executed</h1>
<p>Each page is a notebook as <code>make reproduce</code> ran it, with its figures and tables. Nothing here runs:
open the notebooks in JupyterLab for the live apps.</p>
<ol>
{entries}
</ol>
{results}
</body></html>
"""


def main(argv=None) -> int:
    parser = cli.parser("lsa.book", __doc__.split(": ")[1].split(" (`")[0])
    parser.add_argument("--notebooks", default=str(paths.ROOT / "build" / "notebooks"),
                        help="executed notebooks (default: build/notebooks, from make reproduce)")
    parser.add_argument("--out", default=str(paths.ROOT / "build" / "book"), help="the site's folder")
    args = parser.parse_args(argv)
    written = render(args.notebooks, args.out)
    print(f"{len(written) - 1} notebook page(s) and the index: {written[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(cli.run(main))

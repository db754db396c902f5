"""The executed notebooks as a static site (``lsa book``, ``make book``).

Reads the notebooks ``make reproduce`` executed (``build/notebooks/``) and writes one HTML
page per notebook, with its figures and tables embedded, and ``index.html`` listing them
with their opening lines and, when present, ``data/processed/summary.md`` (the kit's
numbers beside the paper's). Every page links to the previous and next page and to the
index. A class reads the results in any browser, offline, without running anything.

The live apps (widgets) need a kernel. The notebook ran them headless, and each one's
output area then held a picture of its starting state: the page shows that picture with the
settings it was drawn at, and says where to use the app. Formulas are typeset by the
kit's own copy of MathJax (``lsa/book_assets``), copied beside the pages: nothing is
fetched from the network. Same notebooks, same bytes. A notebook that fails nbformat's
schema is refused with one line naming it.
"""

from __future__ import annotations

import html
import json
import re
import shutil
from pathlib import Path

import nbformat
from nbconvert import HTMLExporter
from nbconvert.filters import markdown2html

from lsa.data import paths
from lsa.data.schema import LogError
from lsa.study.notebooks import read_notebook

ASSETS = Path(__file__).resolve().parents[1] / "book_assets"
# MathJax 3's single-file TeX-to-SVG build (its fonts are inside): npm's mathjax, pinned in
# book_assets/package.json and package-lock.json; book_assets/README.md says how to update it.
MATHJAX = ("tex-svg-full.js", "MATHJAX-LICENSE")
# nbconvert's own MathJax settings, in MathJax 3's form: $…$ inline, $$…$$ displayed.
MATHJAX_HTML = """<script>
window.MathJax = {tex: {inlineMath: [["$", "$"], ["\\\\(", "\\\\)"]], displayMath: [["$$", "$$"], ["\\\\[", "\\\\]"]],
                        processEscapes: true, processEnvironments: true, tags: "ams"},
                  svg: {fontCache: "global"}};
</script>
<script src="tex-svg-full.js" defer></script>"""
NAV_CSS = """.lsa-nav { display: flex; justify-content: space-between; gap: 1rem; max-width: 60rem; margin: 1rem auto;
  padding: .5rem 1rem; font: 15px/1.4 system-ui, sans-serif; border-top: 1px solid #ddd; border-bottom: 1px solid #ddd; }
.lsa-nav a { text-decoration: none; } .lsa-nav a:hover { text-decoration: underline; } .lsa-nav span { flex: 1; }
.lsa-nav .next { text-align: right; } .lsa-nav .up { text-align: center; }"""

WIDGET = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"
LIVE_NOTE = ("<p class='lsa-live-note'><em>An interactive app was here: open this notebook in JupyterLab "
             "(<code>make lab</code>) to use it.</em></p>")
PICTURE_NOTE = ("<p class='lsa-live-note'><em>A picture of this interactive app as the notebook ran{settings}. "
                "Open the notebook in JupyterLab (<code>make lab</code>) to move the controls.</em></p>")


def _model(state: dict, ref) -> dict | None:
    """The widget model a view or a child reference (``IPY_MODEL_<id>``) names."""
    if not isinstance(ref, str):
        return None
    return state.get(ref.removeprefix("IPY_MODEL_"))


def _setting(model: dict) -> str | None:
    """``description = value`` for a control (slider, dropdown, checkbox, text), else None."""
    st = model.get("state", {})
    label = st.get("description")
    if not label:
        return None
    if "_options_labels" in st and isinstance(st.get("index"), int):
        value = st["_options_labels"][st["index"]]
    elif isinstance(st.get("value"), bool | int | float | str):
        value = st["value"]
    else:
        return None
    shown = format(value, "g") if isinstance(value, float) else str(value)
    return f"{label} = {shown}"


def app_picture(model_id: str, state: dict) -> tuple[list, list[str]]:
    """What an app showed when its notebook ran: the outputs its Output widgets held, and
    its controls' settings, found by walking the widget tree from ``model_id``."""
    outputs, settings, seen = [], [], set()
    todo = [model_id]
    while todo:
        ref = todo.pop(0)
        model = _model(state, ref)
        if model is None or id(model) in seen:
            continue
        seen.add(id(model))
        st = model.get("state", {})
        if model.get("model_name") == "OutputModel":
            outputs += st.get("outputs", [])
        elif (setting := _setting(model)) is not None:
            settings.append(setting)
        children = st.get("children", [])
        todo += children if isinstance(children, list) else []
    return outputs, settings


def _as_output(out: dict):
    """An output captured by an Output widget as a notebook output (display data, no count)."""
    out = dict(out)
    if out.get("output_type") == "execute_result":
        out["output_type"] = "display_data"
        out.pop("execution_count", None)
    return nbformat.from_dict(out)


def with_pictures(nb):
    """The notebook with each widget view replaced by the picture its app showed, and a note
    saying where to use it; a note alone when the app held no picture (in place)."""
    state = nb.metadata.pop("widgets", {}).get(WIDGET_STATE, {}).get("state", {})
    for cell in nb.cells:
        new = []
        for out in cell.get("outputs", []):
            view = out.get("data", {}).get(WIDGET)
            if view is None:
                new.append(out)
                continue
            shown, settings = app_picture(view.get("model_id"), state)
            shown = [o for o in shown if o.get("output_type") in ("display_data", "execute_result", "stream")]
            note = (PICTURE_NOTE.format(settings=f", at {html.escape('; '.join(settings))}" if settings else "")
                    if shown else LIVE_NOTE)
            new.append(nbformat.v4.new_output("display_data", {"text/html": note}))
            new += [_as_output(o) for o in shown]
        if "outputs" in cell:
            cell.outputs = new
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


def read_valid(path: Path):
    """The notebook at ``path``, or one line saying why it is not a notebook nbformat accepts."""
    try:
        nb = read_notebook(path)  # bounded JSON, a shape nbformat loads
        nbformat.validate(nb)
    except nbformat.ValidationError as err:
        raise LogError(f"{path}: not a valid notebook ({err.message}); `lsa notebooks check` "
                       "lists what is wrong") from None
    except (json.JSONDecodeError, UnicodeDecodeError, nbformat.reader.NotJSONError) as err:
        raise LogError(f"{path}: not a notebook ({err})") from None
    return nb


def nav(pages: list[tuple[str, str]], i: int) -> str:
    """Links from page ``i`` of ``pages`` ((file, title), the index first) to the previous
    and next page and to the index."""
    prev = f"<a rel='prev' href='{pages[i - 1][0]}'>← {html.escape(pages[i - 1][1])}</a>" if i > 0 else ""
    up = f"<a href='index.html'>Index</a> · {i} of {len(pages) - 1}" if i > 0 else ""
    nxt = f"<a rel='next' href='{pages[i + 1][0]}'>{html.escape(pages[i + 1][1])} →</a>" if i + 1 < len(pages) else ""
    return (f"<nav class='lsa-nav' aria-label='pages'><span class='prev'>{prev}</span>"
            f"<span class='up'>{up}</span><span class='next'>{nxt}</span></nav>")


def render(notebooks, out) -> list[Path]:
    """Write ``out/<notebook>.html`` for each executed notebook, ``out/index.html`` and MathJax."""
    notebooks, out = Path(notebooks), Path(out)
    found = sorted(notebooks.glob("*.ipynb"))
    if not found:
        raise LogError(f"no executed notebooks in {notebooks}; run `make reproduce` first")
    read = [(path, read_valid(path)) for path in found]  # all checked before anything is written
    out.mkdir(parents=True, exist_ok=True)
    for name in MATHJAX:
        shutil.copyfile(ASSETS / name, out / name)
    exporter = HTMLExporter(template_name="lsa-book", extra_template_basedirs=[str(ASSETS)])
    summaries = [summary_of(nb) for _, nb in read]
    pages = [("index.html", "Index")] + [(f"{path.stem}.html", title or path.stem)
                                        for (path, _), (title, _) in zip(read, summaries, strict=True)]
    entries, written = [], []
    for i, ((path, nb), (_, para)) in enumerate(zip(read, summaries, strict=True), start=1):
        resources = {"metadata": {"name": path.stem}, "lsa_mathjax": MATHJAX_HTML, "lsa_nav": nav(pages, i),
                     "lsa_nav_css": NAV_CSS}
        body, _ = exporter.from_notebook_node(with_pictures(nb), resources=resources)
        page = out / pages[i][0]
        page.write_text(body)
        written.append(page)
        entries.append(f"<li><a href='{page.name}'>{html.escape(pages[i][1])}</a>"
                       f"<div class='lead'>{markdown2html(para)}</div></li>")
    summary = paths.tables_dir() / "summary.md"
    results = markdown2html(summary.read_text()) if summary.exists() else ""
    index = out / "index.html"
    index.write_text(INDEX.format(entries="\n".join(entries), results=results, mathjax=MATHJAX_HTML,
                                  nav=nav(pages, 0), nav_css=NAV_CSS))
    return [index, *written]


INDEX = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>lsa: Legible Shared Autonomy, executed notebooks</title>
{mathjax}
<style>
body {{ font: 16px/1.5 system-ui, sans-serif; max-width: 60rem; margin: 2rem auto; padding: 0 1rem; color: #222; }}
li {{ margin: 0 0 1rem; }} li > a {{ font-weight: 600; font-size: 1.1rem; }} .lead p {{ margin: .2rem 0; color: #444; }}
table {{ border-collapse: collapse; font-size: .9rem; }} td, th {{ border: 1px solid #ccc; padding: .2rem .5rem; }}
{nav_css}
</style></head><body>
<h1>Legible Shared Autonomy: the kit's notebooks, executed</h1>
<p>Each page is a notebook as <code>make reproduce</code> ran it, with its figures and tables. Nothing here runs:
open the notebooks in JupyterLab for the live apps.</p>
<ol>
{entries}
</ol>
{results}
{nav}
</body></html>
"""

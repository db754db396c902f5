"""The README's generated tables are the code's: every copy of each equation (``lsa.docs``), and each module's role."""

import importlib
from pathlib import Path

import pytest

from lsa.commands import docs
from lsa.core import equations

README = Path(__file__).resolve().parents[2] / "README.md"


def test_every_equation_of_the_paper_has_a_home():
    numbers = {eq for eq, _, _ in equations.equation_table()}
    assert numbers == {1, 2, 4, 5, 7, 8, 9, 10, 11, 12, 13, 14}
    # Eqs. 3 and 6 have no function of their own; the map says why instead
    assert [row["eq"] for row in docs.equation_rows()] == list(range(1, 15))


@pytest.mark.parametrize("name", sorted(docs.BLOCKS))
def test_the_readme_tables_are_generated_from_the_code(name):
    match = docs.block(README.read_text(), name)
    assert match is not None, f"README.md has no generated {name} block"
    assert match.group(2) == docs.BLOCKS[name](), f"README.md's {name} table is stale: run `lsa docs`"


def test_every_compiled_function_names_what_it_mirrors():
    """A stage names its core function and equation; a helper its numpy or Python twin (``Mirrors numpy.argmax``)."""
    _, bare = docs.scan()
    assert bare == [], "compiled functions without a `Mirrors lsa.core.<module>.<function> (Eq. N).` line"


def _resolve(dotted: str):
    module, _, rest = dotted.removeprefix("lsa.core.").partition(".")
    obj = importlib.import_module(f"lsa.core.{module}")
    for part in rest.split("."):
        obj = getattr(obj, part)
    return obj


def test_every_twin_mirrors_a_real_core_function_under_its_equation_and_is_in_the_table():
    block = docs.block(README.read_text(), "equations").group(2)
    rows = {line.split(" | ")[0].strip("| "): line for line in block.splitlines()[2:]}
    defines = {f"lsa.core.{where}": eq for eq, _, where in equations.equation_table()}
    twins, _ = docs.scan()
    assert any(t.kind == "exercise" for t in twins) and any(t.kind == "compiled" for t in twins)
    for twin in twins:
        _resolve(twin.target)  # a renamed core function leaves its twins pointing at nothing
        defined = docs.defined_by(twin.target, defines)  # () for a helper such as lsa.core.model.norm
        eqs = twin.eqs or defined
        assert set(defined) <= set(eqs), f"{twin.where}: {twin.target} is Eq. {defined[0]}, not {eqs}"
        for eq in eqs:
            assert f"`{twin.where.removeprefix('lsa.')}`" in rows[str(eq)], f"{twin.where} is not in Eq. {eq}'s row"


def test_the_scanner_sees_a_twin_and_a_compiled_function_that_mirrors_nothing(tmp_path, monkeypatch):
    """The checks themselves can fail: a stage without its line is caught, a twin with one is listed."""
    package = tmp_path / "lsa"
    (package / "sim").mkdir(parents=True)
    (package / "sim" / "fast.py").write_text(
        "import numba as nb\n\n\n@nb.njit(cache=True)\ndef stage(x):\n"
        "    '''Eq. 5 here.\n\n    Mirrors lsa.core.model.UserModel.reward (Eq. 5).'''\n    return x\n\n\n"
        "@nb.njit\ndef helper(x):\n    return x\n")
    monkeypatch.setattr(docs, "PACKAGE", package)
    monkeypatch.setattr(docs, "ROOT", tmp_path)
    twins, bare = docs.scan()
    assert twins == [docs.Twin("lsa.sim.fast.stage", "lsa.core.model.UserModel.reward", (5,), "compiled")]
    assert bare == ["lsa.sim.fast.helper"]
    row = next(r for r in docs.equation_rows() if r["eq"] == 5)
    assert row["compiled"] == ["sim.fast.stage"]


def test_equation_numbers_read_from_a_mirrors_line():
    assert docs._numbers("11") == (11,)
    assert docs._numbers("11–13") == (11, 12, 13)
    assert docs._numbers("2, 4") == (2, 4)


def test_the_module_table_names_the_notebooks_that_import_a_module(tmp_path, monkeypatch):
    nb = tmp_path / "01-x.ipynb"
    cell = {"cell_type": "code", "source": ["%matplotlib inline\n", "import lsa\nfrom lsa.sim import sweep\n",
                                            "lsa.UserModel\n"]}
    nb.write_text(__import__("json").dumps({"cells": [cell]}))
    modules = {m for _, m in docs._sources()}
    assert docs._notebook_imports(nb, modules) == {"lsa", "lsa.sim.sweep", "lsa.core.model"}


def test_lsa_docs_rewrites_a_stale_table_and_check_says_so(tmp_path, capsys):
    readme = tmp_path / "README.md"
    text = README.read_text()
    match = docs.block(text, "modules")
    readme.write_text(text[:match.start(2)] + "| stale |" + text[match.end(2):])
    assert docs.main(["--check", "--readme", str(readme)]) == 1
    assert docs.main(["--readme", str(readme)]) == 0
    assert docs.stale(readme.read_text()) == []
    said = capsys.readouterr().out
    assert "stale: " in said and "modules" in said.splitlines()[0]


DOCS = ("README.md", "data/README.md", "deploy/README.md", "pyproject.toml")


def _defined(module_path: Path) -> set[str]:
    """The names a module's source defines or imports at its top level."""
    names = set()
    for node in __import__("ast").parse(module_path.read_text()).body:
        names |= {getattr(node, "name", None)} | {t.id for t in getattr(node, "targets", []) if hasattr(t, "id")}
        names |= {a.asname or a.name.split(".")[0] for a in getattr(node, "names", []) if hasattr(a, "name")}
    return names


def stale_pointers(text: str) -> list[str]:
    """Every ``lsa.x.y`` name and ``lsa/x.py`` path in ``text`` that the package does not have."""
    import re

    sources = dict((module, path) for path, module in docs._sources())
    bad = [p for p in re.findall(r"\b(lsa/[\w/]+\.py)\b", text) if not (README.parent / p).is_file()]
    for dotted in re.findall(r"(?<![\w/.-])(lsa(?:\.[A-Za-z_]\w*)+)", text):
        if dotted.endswith((".edu", ".org", ".com")):  # a host name in the deploy examples
            continue
        parts = dotted.split(".")
        cut = max(i for i in range(1, len(parts) + 1) if ".".join(parts[:i]) in sources)
        module, rest = ".".join(parts[:cut]), parts[cut:]
        exported = docs._exported() if module == "lsa" else {}
        if rest and rest[0] not in _defined(sources[module]) and rest[0] not in exported:
            bad.append(dotted)
    return bad


@pytest.mark.parametrize("name", DOCS)
def test_the_docs_name_only_modules_and_names_that_exist(name):
    assert stale_pointers((README.parent / name).read_text()) == []


def test_the_pointer_check_sees_the_old_stale_names():
    """The check itself can fail: the names the README, pyproject and data/README carried before issue 23."""
    old = "see `lsa/presets.py`; a sweep (`lsa.sweep`, `lsa.sweep.sweep`); the engine (lsa.batch); `lsa.sim.sweep.nope`"
    assert stale_pointers(old) == ["lsa/presets.py", "lsa.sweep.sweep", "lsa.batch", "lsa.sim.sweep.nope"]

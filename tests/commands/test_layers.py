"""The import layers: each package imports only from its own layer and the layers below.

core < data < stats < sim < study < the commands and apps at the top of ``lsa``. The core
imports nothing outside numpy and itself. Walked from the source, so a lazy import
inside a function counts as much as one at the top.
"""

import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import lsa

PACKAGE = Path(lsa.__file__).parent
LAYERS = ["core", "data", "stats", "sim", "study"]  # bottom to top; top-level modules sit above all
CORE_THIRD_PARTY = {"numpy"}
STDLIB_OK = {"__future__", "dataclasses", "math", "typing", "collections", "functools", "inspect", "re"}  # the standard library


def _module_layer(dotted: str) -> int:
    parts = dotted.split(".")
    if parts[0] != "lsa" or len(parts) == 1:
        return len(LAYERS)  # `import lsa` (the public namespace) counts as the top
    return LAYERS.index(parts[1]) if parts[1] in LAYERS else len(LAYERS)


def _imports(path: Path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            if node.module == "lsa":  # `from lsa import x`: x is a submodule or a public name
                for alias in node.names:
                    yield node.lineno, f"lsa.{alias.name}"
            else:
                yield node.lineno, node.module


def _sources():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        yield path, ".".join(rel.parts).removesuffix(".__init__")


def _upward_imports():
    bad = []
    for path, module in _sources():
        here = _module_layer(module)
        for line, target in _imports(path):
            if target.startswith("lsa") and _module_layer(target) > here:
                bad.append(f"{path.relative_to(PACKAGE.parent)}:{line} ({LAYERS[here] if here < len(LAYERS) else 'top'}) imports {target}")
    return bad


def test_nothing_imports_upward():
    assert _upward_imports() == []


def test_core_imports_only_numpy_and_itself():
    bad = []
    for path, module in _sources():
        if _module_layer(module) != 0:
            continue
        for line, target in _imports(path):
            root = target.split(".")[0]
            inside = target.startswith("lsa.core")
            if not (inside or root in CORE_THIRD_PARTY or root in STDLIB_OK):
                bad.append(f"{path.name}:{line} imports {target}")
    assert bad == []


def test_the_walker_sees_an_upward_import(tmp_path, monkeypatch):
    """The check itself can fail: a core module that imports the study layer is caught."""
    fake = tmp_path / "lsa" / "core"
    fake.mkdir(parents=True)
    (fake / "bad.py").write_text("def f():\n    from lsa.study import live\n")
    monkeypatch.setattr("test_layers.PACKAGE", tmp_path / "lsa")
    assert _upward_imports() == ["lsa/core/bad.py:2 (core) imports lsa.study"]


# At the top of lsa: the package, the `lsa` command, what its subcommands share, and old names. Every other
# module there is an old `python -m lsa.<name>` line kept for users' scripts: an alias of a subcommand
# (lsa.commands), with no code of its own (issue 23: the logic lives in the layers, the command lines in commands).
TOP = {"__init__", "__main__", "cli", "teach"}


def _code_of_aliases(package: Path) -> list[str]:
    found = []
    for path in sorted(package.glob("*.py")):
        if path.stem in TOP:
            continue
        for node in ast.parse(path.read_text()).body:
            imports = isinstance(node, ast.ImportFrom) and (node.module == "lsa.__main__"
                                                            or (node.module or "").startswith("lsa.commands."))
            docstring = isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)
            runs = isinstance(node, ast.Expr) and ast.unparse(node) == "alias(__name__, __spec__)"
            if not (imports or docstring or runs):
                found.append(f"{path.name}:{node.lineno} {type(node).__name__}")
    return found


def test_the_old_top_level_modules_are_aliases_without_code():
    assert _code_of_aliases(PACKAGE) == []


def test_the_alias_check_sees_code(tmp_path):
    """The check itself can fail: a top-level module with a function of its own is caught."""
    (tmp_path / "fetch.py").write_text('"""old name"""\nfrom lsa.commands.fetch import main\n\n\ndef helper():\n    pass\n')
    assert _code_of_aliases(tmp_path) == ["fetch.py:5 FunctionDef"]


@pytest.mark.parametrize("name", lsa.__all__)
def test_public_names_stay_importable_from_lsa(name):
    assert getattr(lsa, name) is not None


# What a notebook-03 kernel (the live 2D study) must not load: the CR5's physics, the sweeps' cluster,
# the class server, the fitting and statistics stack.
HEAVY = ("pybullet", "dask", "distributed", "jupyterhub", "statsmodels", "pingouin")
NOTEBOOK_03 = PACKAGE.parent / "notebooks" / "03-plane-study.ipynb"


def _heavy_modules_after(code: str) -> list[str]:
    probe = code + f"\nimport sys\nprint(sorted({{m.split('.')[0] for m in sys.modules}} & {set(HEAVY)!r}))\n"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=NOTEBOOK_03.parent,
                         env={**os.environ, "LSA_HEADLESS": "1"})
    assert out.returncode == 0, out.stderr
    return ast.literal_eval(out.stdout.splitlines()[-1])


def test_notebook_03s_first_cell_loads_only_the_2d_study():
    if not NOTEBOOK_03.is_file():
        pytest.skip("lsa is installed without its notebooks")
    cell = next(c for c in json.loads(NOTEBOOK_03.read_text())["cells"] if c["cell_type"] == "code")
    assert _heavy_modules_after("".join(cell["source"])) == []


def test_the_heavy_module_probe_sees_an_import():
    """The check itself can fail: the paper's tests pull in the statistics stack."""
    assert "pingouin" in _heavy_modules_after("import lsa.stats.analysis")


# What `import lsa` must not load (issue 23): each took seconds, for names a user of the core never needs.
NOT_AT_IMPORT = ("jsonschema", "pandas", "pybullet", "numba")


def test_import_lsa_loads_only_the_core():
    probe = f"import sys, lsa\nprint(sorted({{m.split('.')[0] for m in sys.modules}} & {set(NOT_AT_IMPORT)!r}))\n"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert ast.literal_eval(out.stdout.splitlines()[-1]) == []


def test_the_lazy_names_of_lsa_load_on_first_use_and_a_wrong_name_is_an_attribute_error():
    probe = ("import sys, lsa\nprint(lsa.check_participant_id('P01'), lsa.CR5_URDF.name, 'lsa.data.schema' in sys.modules)\n"
             "from lsa import check_participant_id, CR5_URDF\n"
             "try:\n    lsa.no_such_name\nexcept AttributeError as e:\n    print(e)\n")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert out.stdout.splitlines() == ["P01 cr5.urdf True", "module 'lsa' has no attribute 'no_such_name'"]

"""lsa docs [--check]: the README's generated tables, read from the code: every copy of each equation, each module's role and notebooks, and the settings.

The equation map starts from the core (``lsa.core.equations``: a docstring opening "Eq. N:"
defines equation N) and adds every copy of it found by one docstring line,
``Mirrors lsa.core.<module>.<function> (Eq. N).``: the compiled stages (numba), the
exercises' reference solutions (``lsa.study.teach``) and the fit (``lsa.stats``). Every
compiled function names what it mirrors. The sources are read, not imported, so nothing
compiles. ``lsa docs`` rewrites the README's generated blocks; ``--check`` only says
whether they are current (``tests/commands/test_equations.py`` holds the README to them).
"""

from __future__ import annotations

import ast
import json
import re
from dataclasses import dataclass
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1]  # lsa/, this module being lsa/commands/docs.py
ROOT = PACKAGE.parent
README = ROOT / "README.md"
NOTEBOOKS = ROOT / "notebooks"

# `Mirrors lsa.core.model.UserModel.reward (Eq. 5).`, the name possibly in ``...``, "Eqs. 11, 12" for several.
MIRRORS = re.compile(r"Mirrors `{0,2}([A-Za-z_][\w.]*[\w])`{0,2}(?: \(Eqs?\. ([\d, –-]+)\))?")
# The paper's equations that no function computes alone, and why.
NO_HOME = {
    3: "a_R = π_R(s, b): the robot policy, which Eq. 8 defines; computed by Eq. 8's function",
    6: "the likelihood ratio of which Eq. 7 is the logarithm; only its log is computed (the ratio underflows)",
}
KINDS = ("compiled", "exercise", "fit")


@dataclass(frozen=True)
class Twin:
    """A function outside the core that mirrors ``target`` (``lsa.core...``) for equations ``eqs``."""

    where: str  # module.qualified.name
    target: str
    eqs: tuple[int, ...]
    kind: str  # compiled, exercise or fit


def _sources():
    for path in sorted(PACKAGE.rglob("*.py")):
        if "node_modules" in path.parts or "__pycache__" in path.parts:
            continue
        rel = path.relative_to(ROOT).with_suffix("")
        yield path, ".".join(rel.parts).removesuffix(".__init__")


def _functions(tree):
    """(qualified name, node) of every function, methods as Class.name."""
    todo = [("", node) for node in tree.body]
    while todo:
        prefix, node = todo.pop(0)
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            yield prefix + node.name, node
        elif isinstance(node, ast.ClassDef):
            todo += [(f"{prefix}{node.name}.", child) for child in node.body]


def _compiled(node) -> bool:
    """Whether a decorator compiles the function with numba (``@nb.njit``, ``@njit(cache=True)``, ``@numba.jit``)."""
    for deco in node.decorator_list:
        deco = deco.func if isinstance(deco, ast.Call) else deco
        name = deco.attr if isinstance(deco, ast.Attribute) else getattr(deco, "id", "")
        if name.endswith("jit"):
            return True
    return False


def _numbers(text: str | None) -> tuple[int, ...]:
    numbers = []
    for part in (text or "").split(","):
        lo, _, hi = part.strip().replace("–", "-").partition("-")
        if lo:
            numbers += range(int(lo), int(hi or lo) + 1)
    return tuple(numbers)


def _kind(module: str) -> str:
    """Which column a twin goes in: the exercises, the fit (``lsa.stats.fit``), else the compiled engine."""
    return {"lsa.study.teach": "exercise", "lsa.stats.fit": "fit"}.get(module, "compiled")


def scan() -> tuple[list[Twin], list[str]]:
    """Every twin of a core function, and every compiled function whose docstring mirrors nothing."""
    twins, bare = [], []
    for path, module in _sources():
        if module.startswith("lsa.core"):
            continue
        for qualname, node in _functions(ast.parse(path.read_text(), filename=str(path))):
            found = MIRRORS.findall(ast.get_docstring(node) or "")
            where = f"{module}.{qualname}"
            if _compiled(node) and not found:
                bare.append(where)
            shown = where if _compiled(node) or _kind(module) != "compiled" else f"{where} (numpy)"
            twins += [Twin(shown, target, _numbers(eqs), _kind(module)) for target, eqs in found
                      if target.startswith("lsa.core.")]
    return twins, bare


def defined_by(target: str, core_eq: dict[str, int]) -> tuple[int, ...]:
    """The equation a core function defines (``name_kernel`` that of its checked ``name``), or ()."""
    for name in (target, target.removesuffix("_kernel")):
        if name in core_eq:
            return (core_eq[name],)
    return ()


def equation_rows() -> list[dict]:
    """One row per equation of the paper: what the core says, its core functions and every twin by kind."""
    from lsa.core.equations import equation_table

    rows: dict[int, dict] = {}
    core_eq = {}
    for eq, what, where in equation_table():
        row = rows.setdefault(eq, {"eq": eq, "what": what, "core": [], **{k: [] for k in KINDS}})
        row["core"].append(where)
        core_eq[f"lsa.core.{where}"] = eq
    for eq, why in NO_HOME.items():
        rows.setdefault(eq, {"eq": eq, "what": f"no function of its own: {why}", "core": [], **{k: [] for k in KINDS}})
    twins, _ = scan()
    for twin in twins:
        for eq in twin.eqs or defined_by(twin.target, core_eq):
            if eq in rows:
                rows[eq][twin.kind].append(twin.where.removeprefix("lsa."))
    return [rows[eq] for eq in sorted(rows)]


def _cell(names: list[str]) -> str:
    return ", ".join(f"`{n}`" for n in dict.fromkeys(names))


def equations_markdown() -> str:
    """The equation map as the README shows it."""
    lines = ["| Eq. | what the code says | core (`lsa/core/`) | compiled | exercise solution | fit |",
             "|---|---|---|---|---|---|"]
    for r in equation_rows():
        cells = [r["what"].replace("|", "\\|"), _cell(r["core"]), *(_cell(r[k]) for k in KINDS)]
        lines.append(f"| {r['eq']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _exported() -> dict[str, str]:
    """Each public name of ``lsa`` (``lsa.UserModel``) and the module it comes from, read from ``lsa/__init__.py``."""
    tree = ast.parse((PACKAGE / "__init__.py").read_text())
    names = {a.asname or a.name: node.module for node in tree.body if isinstance(node, ast.ImportFrom) and node.module
             for a in node.names}
    lazy = next((node.value for node in tree.body if isinstance(node, ast.Assign)
                 and getattr(node.targets[0], "id", "") == "_LAZY"), None)
    return names | (ast.literal_eval(lazy) if lazy is not None else {})


def _notebook_imports(path: Path, modules: set[str]) -> set[str]:
    """The ``lsa`` modules of ``modules`` a notebook's code cells import (``from lsa.x import y``: ``lsa.x.y`` if
    that is a module, else ``lsa.x``)."""
    cells = [c for c in json.loads(path.read_text())["cells"] if c.get("cell_type") == "code"]
    found, exported = set(), _exported()
    for cell in cells:
        source = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        code = "\n".join("" if line.lstrip().startswith(("%", "!")) else line for line in source.splitlines())
        for node in ast.walk(ast.parse(code)):
            if isinstance(node, ast.Import):
                found |= {a.name for a in node.names if a.name.split(".")[0] == "lsa"}
            elif isinstance(node, ast.Attribute) and getattr(node.value, "id", "") == "lsa" and node.attr in exported:
                found.add(exported[node.attr])  # lsa.UserModel: the module it comes from
            elif isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "lsa":
                found |= {f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in modules else node.module
                          for a in node.names}
    return found


def module_rows() -> list[tuple[str, str, list[str]]]:
    """(module, its docstring's first line, the notebooks that import it) for every module of ``lsa``."""
    sources = list(_sources())
    used: dict[str, list[str]] = {}
    for nb in sorted(NOTEBOOKS.glob("*.ipynb")):
        for module in _notebook_imports(nb, {m for _, m in sources}):
            used.setdefault(module, []).append(nb.stem.split("-")[0])
    rows = []
    for path, module in sources:
        doc = ast.get_docstring(ast.parse(path.read_text())) or ""
        role = " ".join(doc.split("\n\n")[0].split())
        rows.append((module, role, used.get(module, [])))
    return rows


def modules_markdown() -> str:
    """The module → role → notebook table as the README shows it."""
    lines = ["| module | role (its docstring's opening) | notebooks that import it |", "|---|---|---|"]
    lines += [f"| `{m}` | {role.replace('|', chr(92) + '|')} | {', '.join(nbs)} |" for m, role, nbs in module_rows()]
    return "\n".join(lines)


def settings_markdown() -> str:
    """Every ``LSA_*`` environment variable, from ``lsa.data.settings`` (the one place that reads them)."""
    from lsa.data.settings import table

    return "\n".join(table())


BLOCKS = {"equations": equations_markdown, "modules": modules_markdown, "settings": settings_markdown}


def block(text: str, name: str) -> re.Match | None:
    return re.search(rf"(<!-- {name}: generated by `lsa docs` -->\n)(.*?)(\n<!-- /{name} -->)", text, re.S)


def stale(text: str) -> list[str]:
    """The generated blocks of ``text`` (the README) that differ from the code, or are missing."""
    return [name for name, make in BLOCKS.items() if (m := block(text, name)) is None or m.group(2) != make()]


def main(argv=None) -> int:
    from lsa import cli

    parser = cli.parser("docs", "rewrite the README's generated tables (equations, modules, settings) from the code")
    parser.add_argument("--check", action="store_true", help="only say whether they are current (exit 1 if not)")
    parser.add_argument("--readme", type=Path, default=README)
    args = parser.parse_args(argv)
    text = args.readme.read_text()
    old = stale(text)
    missing = [name for name in BLOCKS if block(text, name) is None]
    if missing:
        raise ValueError(f"{args.readme}: no generated block {', '.join(missing)} "
                         f"(<!-- NAME: generated by `lsa docs` --> ... <!-- /NAME -->)")
    if args.check:
        print(f"{args.readme}: {'stale: ' + ', '.join(old) if old else 'current'}")
        return 1 if old else 0
    for name in old:
        m = block(text, name)
        text = text[:m.start(2)] + BLOCKS[name]() + text[m.end(2):]
    args.readme.write_text(text)
    print(f"{args.readme}: {'rewrote ' + ', '.join(old) if old else 'already current'}")
    return 0

"""``lsa COMMAND [ARGS]`` (also ``python -m lsa``): every command line of the kit under one name.

Each command is a module of ``lsa.commands`` with ``main(argv)``, imported only when it runs, so ``lsa --help``
loads nothing heavy. The old ``python -m lsa.<module>`` lines still work: each of those modules is an alias
(``alias``) that runs the same ``main`` under the name the user typed.
"""

from __future__ import annotations

import difflib
import importlib
import sys

BAD_INPUT = 2  # as lsa.cli: a bad argument is one line and exit status 2

# command: (module whose main(argv) runs it, one line for `lsa --help`)
COMMANDS = {
    "data": ("lsa.commands.data", "simulate the SYNTHETIC cohorts and check them against the engine (make data)"),
    "analysis": ("lsa.commands.analysis", "every reported test of a study from a folder of logs"),
    "replay": ("lsa.commands.replay", "logged CR5 frames through a preset, one row per trial"),
    "fit": ("lsa.commands.fit", "maximum-likelihood β_r of Eq. 4 from logged CR5 frames"),
    "validate": ("lsa.commands.validate", "every number of §IV-B and §V-B predicted by SYNTHETIC cohorts, with intervals"),
    "collect": ("lsa.commands.collect", "validate and merge a class's exported sessions into one dataset"),
    "fetch": ("lsa.commands.fetch", "the pinned, checksummed download of the authors' CR5 logs (make fetch-paper-data)"),
    "sweep": ("lsa.commands.sweep", "synthetic 2D cohorts over a parameter grid, on every core or a Dask cluster"),
    "study": ("lsa.commands.study", "serve a study to participants as a Voilà app (make study)"),
    "book": ("lsa.commands.book", "the executed notebooks as a static site (make book)"),
    "reproduce": ("lsa.commands.reproduce", "rerun every notebook, write figures and tables (make reproduce)"),
    "notebooks": ("lsa.commands.notebooks", "refresh or check the committed notebooks' stored outputs (make notebooks)"),
    "precompile": ("lsa.commands.precompile", "compile the engines once into the shared cache (make setup)"),
    "docs": ("lsa.commands.docs", "rewrite the README's generated tables (equations, modules, settings)"),
}
# The old `python -m lsa.<module>` names (users' scripts call them) whose subcommand has another name.
OLD_NAMES = {"lsa.cohorts": "data", "lsa.serve": "study"}


def usage() -> str:
    width = max(map(len, COMMANDS))
    lines = ["usage: lsa COMMAND [ARGS]   (lsa COMMAND --help for its arguments)", "", "commands:"]
    lines += [f"  {name:<{width}}  {line}" for name, (_, line) in COMMANDS.items()]
    return "\n".join(lines)


def _bad(message: str) -> int:
    print(f"error: {message}", file=sys.stderr)
    return BAD_INPUT


def main(argv=None, *, invoked_as: str | None = None) -> int:
    """Run ``lsa COMMAND ARGS`` (``argv``); ``invoked_as``: what the user typed instead, for usage lines."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv:
        print(usage(), file=sys.stderr)
        return BAD_INPUT
    name, rest = argv[0], argv[1:]
    if name in ("-h", "--help", "help"):
        print(usage())
        return 0
    if name == "--version":
        from lsa.data import __version__

        print(f"lsa {__version__}")
        return 0
    if name not in COMMANDS:
        close = difflib.get_close_matches(name, COMMANDS, n=1)
        hint = f"did you mean {close[0]!r}? " if close else ""
        return _bad(f"no command {name!r}; {hint}the commands are {', '.join(COMMANDS)} (see lsa --help)")
    module_name = COMMANDS[name][0]
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name == module_name:
            return _bad(f"lsa {name}: this kit has no {module_name} module yet")
        return _bad(f"lsa {name} needs {exc.name}, which is not installed; `make setup` installs every package")
    from lsa import cli

    cli.invoked_as = invoked_as or f"lsa {name}"
    try:
        return cli.run(module.main, rest)
    finally:
        cli.invoked_as = None  # a test or a notebook may call other commands' main() in this process


def alias(name: str, spec) -> None:
    """What an old ``python -m lsa.<module>`` line runs: nothing on import; run as ``__main__``, the
    subcommand it names, as ``lsa`` would, its usage lines naming what the user typed."""
    if name != "__main__":
        return
    module = spec.name
    command = OLD_NAMES.get(module, module.removeprefix("lsa."))
    sys.exit(main([command, *sys.argv[1:]], invoked_as=f"python -m {module}"))


if __name__ == "__main__":
    sys.exit(main())

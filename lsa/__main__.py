"""``lsa COMMAND [ARGS]`` (also ``python -m lsa``): every command line of the kit under one name.

Each command is a module with ``main(argv)``, imported only when it runs, so ``lsa --help`` loads
nothing heavy. The old ``python -m lsa.<module>`` lines still work: they are the same ``main``.
"""

from __future__ import annotations

import difflib
import importlib
import sys

BAD_INPUT = 2  # as lsa.cli: a bad argument is one line and exit status 2

# command: (module whose main(argv) runs it, one line for `lsa --help`)
COMMANDS = {
    "data": ("lsa.cohorts", "simulate the SYNTHETIC cohorts and check them against the engine (make data)"),
    "analysis": ("lsa.analysis", "every reported test of a study from a folder of logs"),
    "replay": ("lsa.replay", "logged CR5 frames through a preset, one row per trial"),
    "fit": ("lsa.fit", "maximum-likelihood β_r of Eq. 4 from logged CR5 frames"),
    "validate": ("lsa.validate", "every number of §IV-B and §V-B predicted by SYNTHETIC cohorts, with intervals"),
    "collect": ("lsa.collect", "validate and merge a class's exported sessions into one dataset"),
    "fetch": ("lsa.fetch", "the pinned, checksummed download of the authors' CR5 logs (make fetch-paper-data)"),
    "sweep": ("lsa.sweep", "synthetic 2D cohorts over a parameter grid, on every core or a Dask cluster"),
    "study": ("lsa.serve", "serve a study to participants as a Voilà app (make study)"),
    "book": ("lsa.book", "the executed notebooks as a static site (make book)"),
    "reproduce": ("lsa.reproduce", "rerun every notebook, write figures and tables (make reproduce)"),
    "notebooks": ("lsa.notebooks", "refresh or check the committed notebooks' stored outputs (make notebooks)"),
    "precompile": ("lsa.precompile", "compile the engines once into the shared cache (make setup)"),
    "docs": ("lsa.docs", "rewrite the README's generated tables (every copy of each equation; modules)"),
}


def usage() -> str:
    width = max(map(len, COMMANDS))
    lines = ["usage: lsa COMMAND [ARGS]   (lsa COMMAND --help for its arguments)", "", "commands:"]
    lines += [f"  {name:<{width}}  {line}" for name, (_, line) in COMMANDS.items()]
    return "\n".join(lines)


def _bad(message: str) -> int:
    print(f"error: {message}", file=sys.stderr)
    return BAD_INPUT


def main(argv=None) -> int:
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

    cli.invoked_as = f"lsa {name}"
    try:
        return cli.run(module.main, rest)
    finally:
        cli.invoked_as = None  # a test or a notebook may call other commands' main() in this process


if __name__ == "__main__":
    sys.exit(main())

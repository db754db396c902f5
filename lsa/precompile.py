"""``python -m lsa.precompile``: the old name of ``lsa precompile`` (``lsa.commands.precompile``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.precompile import main  # noqa: F401  (``from lsa.precompile import main`` still works)

alias(__name__, __spec__)

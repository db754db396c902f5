"""``python -m lsa.fit``: the old name of ``lsa fit`` (``lsa.commands.fit``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.fit import main  # noqa: F401  (``from lsa.fit import main`` still works)

alias(__name__, __spec__)

"""``python -m lsa.notebooks``: the old name of ``lsa notebooks`` (``lsa.commands.notebooks``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.notebooks import main  # noqa: F401  (``from lsa.notebooks import main`` still works)

alias(__name__, __spec__)

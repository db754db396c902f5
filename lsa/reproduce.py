"""``python -m lsa.reproduce``: the old name of ``lsa reproduce`` (``lsa.commands.reproduce``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.reproduce import main  # noqa: F401  (``from lsa.reproduce import main`` still works)

alias(__name__, __spec__)

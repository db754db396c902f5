"""``python -m lsa.sweep``: the old name of ``lsa sweep`` (``lsa.commands.sweep``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.sweep import main  # noqa: F401  (``from lsa.sweep import main`` still works)

alias(__name__, __spec__)

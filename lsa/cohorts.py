"""``python -m lsa.cohorts``: the old name of ``lsa data`` (``lsa.commands.data``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.data import main  # noqa: F401  (``from lsa.cohorts import main`` still works)

alias(__name__, __spec__)

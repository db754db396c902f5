"""``python -m lsa.serve``: the old name of ``lsa study`` (``lsa.commands.study``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.study import main  # noqa: F401  (``from lsa.serve import main`` still works)

alias(__name__, __spec__)

"""``python -m lsa.replay``: the old name of ``lsa replay`` (``lsa.commands.replay``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.replay import main  # noqa: F401  (``from lsa.replay import main`` still works)

alias(__name__, __spec__)

"""``python -m lsa.docs``: the old name of ``lsa docs`` (``lsa.commands.docs``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.docs import main  # noqa: F401  (``from lsa.docs import main`` still works)

alias(__name__, __spec__)

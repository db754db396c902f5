"""``python -m lsa.fetch``: the old name of ``lsa fetch`` (``lsa.commands.fetch``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.fetch import main  # noqa: F401  (``from lsa.fetch import main`` still works)

alias(__name__, __spec__)

"""``python -m lsa.book``: the old name of ``lsa book`` (``lsa.commands.book``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.book import main  # noqa: F401  (``from lsa.book import main`` still works)

alias(__name__, __spec__)

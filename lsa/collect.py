"""``python -m lsa.collect``: the old name of ``lsa collect`` (``lsa.commands.collect``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.collect import main  # noqa: F401  (``from lsa.collect import main`` still works)

alias(__name__, __spec__)

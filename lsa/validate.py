"""``python -m lsa.validate``: the old name of ``lsa validate`` (``lsa.commands.validate``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.validate import main  # noqa: F401  (``from lsa.validate import main`` still works)

alias(__name__, __spec__)

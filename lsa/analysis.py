"""``python -m lsa.analysis``: the old name of ``lsa analysis`` (``lsa.commands.analysis``), kept for users' scripts."""
from lsa.__main__ import alias
from lsa.commands.analysis import main  # noqa: F401  (``from lsa.analysis import main`` still works)

alias(__name__, __spec__)

"""The ``lsa`` subcommands, one module each (``lsa.__main__`` lists them): the command line, then a call below.

Each module reads its arguments and calls the layer that does the work; bad input is one line and
exit status 2 (``lsa.cli``). The old ``python -m lsa.<name>`` modules at the top of ``lsa`` run the same
``main``.
"""

"""The specification: the paper's equations in pure numpy, 2D and 3D alike.

Nothing here imports outside numpy and the core itself (``tests/commands/test_layers.py``).

One naming rule for every equation: ``name`` is the checked function a user calls
(it validates shapes, ranges and finiteness and names any bad value), and
``name_kernel`` is the same equation on inputs already checked, for callers that
checked once (``SharedAutonomy.step``, the simulated participant). The compiled
engine (``lsa.sim.engine``, its stages in ``lsa.sim.kernels``) names the function each stage mirrors.
"""

"""The specification: the paper's equations in pure numpy, 2D and 3D alike.

Nothing here imports outside numpy and the core itself (``tests/test_layers.py``).
"""

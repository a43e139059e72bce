"""The float facade: the same pipeline in numpy/scipy floats, for comparison. It shares
structure (integers: which edges, which fingers) with the exact core, never numbers: it imports
no number code of `exactgrasp.core` (tests/test_layers.py).
"""

"""The exact core: numbers, linear algebra, the cddlib adaptor, polygon ... analysis.

Imports only itself (and the standard library, python-flint, sympy, pycddlib); never numpy,
scipy, matplotlib, `exactgrasp.outputs` or `exactgrasp.floating` (tests/test_layers.py).
"""

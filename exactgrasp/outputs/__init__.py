"""Inputs and outputs: input files, tables, the JSON schema and golden files, the paper report,
the comparison with the float facade, figures and the interactive page, the corpus and its Dask
runner. May import `exactgrasp.core` and `exactgrasp.floating`; only `exactgrasp.cli` (and the
top package's re-exports) import it (tests/test_layers.py).
"""

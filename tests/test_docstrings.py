"""The examples in the package's docstrings run as doctests and print what they show."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import exactgrasp


def _modules_with_examples() -> list[str]:
    names = ["exactgrasp"] + [m.name for m in pkgutil.walk_packages(exactgrasp.__path__,
                                                                     "exactgrasp.")]
    out = []
    for name in names:
        if name.endswith("__main__"):  # running it is the command line
            continue
        mod = importlib.import_module(name)
        if doctest.DocTestFinder().find(mod) and any(
                t.examples for t in doctest.DocTestFinder().find(mod)):
            out.append(name)
    return out


MODULES = _modules_with_examples()


def test_the_package_docstring_has_examples():
    assert "exactgrasp" in MODULES


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    res = doctest.testmod(importlib.import_module(name), verbose=False, report=True)
    assert res.attempted > 0 and res.failed == 0, f"{name}: {res.failed} of {res.attempted} failed"

"""The docstrings: the examples in every module's docstrings run as doctests and print what
they show; every name ``exactgrasp`` exports has a docstring with an example, and each of its
functions says what it takes, gives and raises (Args, Returns, Raises: the sections the API
reference shows); every other public name (a module's ``__all__``) has a docstring."""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil

import pytest

import exactgrasp


def _all_modules() -> list[str]:
    names = ["exactgrasp"] + [m.name for m in pkgutil.walk_packages(exactgrasp.__path__,
                                                                     "exactgrasp.")]
    return [n for n in names if not n.endswith("__main__")]  # running it is the command line


def _modules_with_examples() -> list[str]:
    out = []
    for name in _all_modules():
        mod = importlib.import_module(name)
        if any(t.examples for t in doctest.DocTestFinder().find(mod)):
            out.append(name)
    return out


MODULES = _modules_with_examples()


def _public() -> list[tuple[str, str, object]]:
    """(module, name, object) for every name of a module's ``__all__`` defined in it."""
    out = []
    for name in _all_modules():
        mod = importlib.import_module(name)
        for attr in getattr(mod, "__all__", ()):
            obj = getattr(mod, attr)
            if (inspect.isfunction(obj) or inspect.isclass(obj)) and obj.__module__ == name:
                out.append((name, attr, obj))
    return out


def test_the_package_docstring_has_examples():
    assert "exactgrasp" in MODULES
    assert {"exactgrasp.core.analysis", "exactgrasp.core.numbers", "exactgrasp.errors",
            "exactgrasp.outputs.schema"} <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    res = doctest.testmod(importlib.import_module(name), verbose=False, report=True)
    assert res.attempted > 0 and res.failed == 0, f"{name}: {res.failed} of {res.attempted} failed"


@pytest.mark.parametrize("name", exactgrasp.__all__)
def test_every_exported_name_documents_itself_with_an_example(name):
    obj = getattr(exactgrasp, name)
    doc = inspect.getdoc(obj) or ""
    examples = [e for t in doctest.DocTestFinder(recurse=False).find(obj, name) for e in
                t.examples]
    assert examples, f"exactgrasp.{name}: no example in its docstring"
    if inspect.isfunction(obj):
        for section in ("Args:", "Returns:", "Raises:"):
            assert f"\n{section}\n" in f"\n{doc}\n", f"exactgrasp.{name}: no {section} section"
        params = [p for p in inspect.signature(obj).parameters]
        args = doc.split("Args:", 1)[1].split("Returns:", 1)[0]
        missing = [p for p in params if p not in args]
        assert not missing, f"exactgrasp.{name}: parameters not described: {missing}"


def test_every_public_name_has_a_docstring():
    def written(obj) -> bool:  # a dataclass's generated "Name(field: type, ...)" is not
        doc = (obj.__doc__ or "").strip()
        return bool(doc) and not (inspect.isclass(obj) and doc.startswith(obj.__name__ + "("))

    undocumented = [f"{mod}.{name}" for mod, name, obj in _public() if not written(obj)]
    assert undocumented == []
    assert len(_public()) > 200  # the check sees the whole API


def test_every_public_name_has_an_example_that_runs():
    """Each function and class of a module's ``__all__`` shows a doctest example (the doctests
    above run them), and a function's docstring describes every parameter under Args."""
    bare, undescribed = [], []
    for mod, name, obj in _public():
        doc = inspect.getdoc(obj) or ""
        if ">>>" not in doc:
            bare.append(f"{mod}.{name}")
        if inspect.isfunction(obj) and "Args:" in doc:
            args = doc.split("Args:", 1)[1].split("Returns:", 1)[0]
            params = [p for p in inspect.signature(obj).parameters if p not in ("self", "cls")]
            if any(p not in args for p in params):
                undescribed.append(f"{mod}.{name}")
    assert bare == []
    assert undescribed == []
    assert len(_public()) > 300

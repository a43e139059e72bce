"""Sphinx configuration of the exactgrasp documentation (``make docs``).

The pages are MyST markdown. The API reference is generated at each build from the package
itself (``_write_api_pages``): one page per module that has an ``__all__``, documenting exactly
those names, and an index page listing the names ``exactgrasp`` exports with links to where
they are defined. So a new public function appears without an edit here, and a name that leaves
``__all__`` leaves the reference.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
import sys
from importlib.metadata import version as _dist_version
from pathlib import Path

from sphinx.ext.napoleon import Config as NapoleonConfig
from sphinx.ext.napoleon.docstring import GoogleDocstring

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS.parent))  # the package of this tree, not another installed copy

import exactgrasp  # noqa: E402

project = "exactgrasp"
author = "exactgrasp authors"
copyright = "2026, exactgrasp authors"
release = exactgrasp.__version__
version = release

extensions = ["myst_parser", "sphinx.ext.autodoc"]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "api/_template*"]
# the heading anchors GitHub makes, so links such as design.md#analysis-output---format-json
# work both on GitHub and in the built site
myst_heading_anchors = 4
myst_enable_extensions = ["dollarmath"]
# the docs show shell transcripts, JSON and text; none of them is Python to highlight strictly
highlight_language = "none"

autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "description"
# types beside the arguments a docstring describes; a dataclass's fields are listed once
autodoc_typehints_description_target = "documented"

html_theme = "alabaster"
html_title = f"exactgrasp {release}"
html_static_path: list[str] = []
html_theme_options = {"description": "exact analytical grasp planning", "fixed_sidebar": False,
                      "page_width": "1140px", "sidebar_width": "240px"}


def public_modules() -> list[str]:
    """Every module of the package with an ``__all__`` (the public ones), in import order."""
    names = ["exactgrasp"] + sorted(m.name for m in pkgutil.walk_packages(
        exactgrasp.__path__, "exactgrasp."))
    return [n for n in names if not n.endswith("__main__")
            and hasattr(importlib.import_module(n), "__all__")]


def _module_page(name: str) -> str:
    mod = importlib.import_module(name)
    title = f"``{name}``"
    return (f"{title}\n{'=' * len(title)}\n\n.. automodule:: {name}\n"
            f"   :members: {', '.join(mod.__all__)}\n   :undoc-members:\n"
            "   :show-inheritance:\n")


def _exports_table() -> str:
    """The names ``exactgrasp`` exports, each linked to where it is documented."""
    rows = []
    for name in exactgrasp.__all__:
        obj = getattr(exactgrasp, name)
        where = obj.__module__
        role = "class" if inspect.isclass(obj) else "func"
        summary = (inspect.getdoc(obj) or "").split("\n\n")[0].replace("\n", " ")
        rows.append(f"   * - :py:{role}:`~{where}.{name}`\n     - {summary}")
    return ("\n.. list-table::\n   :header-rows: 1\n   :widths: 25 75\n\n"
            "   * - name\n     - what it is\n" + "\n".join(rows) + "\n")


def _write_api_pages(app) -> None:
    out = DOCS / "api"
    out.mkdir(exist_ok=True)
    mods = [m for m in public_modules() if m != "exactgrasp"]
    index = ["API reference\n=============\n",
             "Everything below is generated from the docstrings. ``from exactgrasp import ...``"
             " gives the names of this table; the pages after it document every module's"
             " ``__all__``.\n",
             ".. automodule:: exactgrasp\n   :no-members:\n", _exports_table(),
             "\n.. toctree::\n   :maxdepth: 1\n\n" + "".join(f"   {m}\n" for m in mods)]
    _write_if_changed(out / "index.rst", "\n".join(index))
    for m in mods:
        _write_if_changed(out / f"{m}.rst", _module_page(m))


def _write_if_changed(path: Path, text: str) -> None:
    # an unchanged page keeps its time stamp, so an incremental build does not redo it
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


# ---------------------------------------------------------------- docstrings as written
# The package's docstrings are plain text for a reader of the source (|x - g| is an absolute
# value, an indented synopsis is a synopsis), with Google-style sections and doctests where a
# function has them. Before napoleon reads them, plain text is made safe for reStructuredText:
# bars are escaped, and an indented block that is not a napoleon section, a list item's
# continuation or an announced literal block ("::") becomes a literal block, so it renders as
# written.

_SECTION = re.compile(r"^\s*(Args|Arguments|Parameters|Returns?|Raises|Yields?|Examples?|Notes?|"
                      r"Attributes|See Also|Warnings?|Warns|Other Parameters|Keyword Args|"
                      r"References|Todo|Methods)\s*:\s*$")
_BULLET = re.compile(r"^(\s*)([*+-]|\d+[.)]|\(\w\))\s+")


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def _escape(line: str) -> str:
    # bars, outside inline literals, are text; ``...`` spans are left alone
    parts = re.split(r"(``.*?``)", line)
    return "".join(p if p.startswith("``") else re.sub(r"(?<!\\)\|", r"\\|", p)
                   for p in parts)


def plain_to_rst(lines: list[str]) -> list[str]:
    """The docstring ``lines`` with the plain-text conventions above made reStructuredText."""
    out: list[str] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.strip() or _indent(line) == 0:
            if _BULLET.match(line) and out and out[-1].strip() and not _BULLET.match(out[-1]):
                out.append("")  # a list needs a blank line before it
            out.append(_escape(line) if not line.lstrip().startswith(">>>") else line)
            i += 1
            continue
        j = i
        while j < len(lines) and (not lines[j].strip() or _indent(lines[j]) > 0):
            j += 1
        region = lines[i:j]
        prev = next((x for x in reversed(out) if x.strip()), "")
        keep = (prev.rstrip().endswith("::") or _SECTION.match(prev)
                or (out and out[-1].strip() and _BULLET.match(prev)))
        if keep:
            out.extend(x if x.lstrip().startswith(">>>") or prev.rstrip().endswith("::")
                       else _escape(x) for x in region)
        else:
            while region and not region[-1].strip():
                region.pop()
            out.extend(["", "::", ""] + region + [""])
        i = j
    return out


#: napoleon's reading of Google-style sections (Args, Returns, Raises, Example)
NAPOLEON = NapoleonConfig(napoleon_google_docstring=True, napoleon_numpy_docstring=False,
                          napoleon_use_rtype=False)


def _docstring(app, what, name, obj, options, lines) -> None:
    lines[:] = plain_to_rst(list(lines))
    # a constant's comment ("Default tolerances (text, ...): ...") is prose, not napoleon's
    # "type: description" of an attribute
    if what not in ("data", "attribute", "property"):
        lines[:] = GoogleDocstring(lines, NAPOLEON, app, what, name, obj, options).lines()


#: pages of the Reference toctree that another part of the project adds; listed in index.md,
#: and left out of the toctree while the file does not exist (so a missing one is no warning)
OPTIONAL_PAGES = ("implementers", "certificates", "gfprcheck")


def _optional_pages(app, docname, source) -> None:
    if docname != "index":
        return
    for name in OPTIONAL_PAGES:
        if not any((DOCS / f"{name}{ext}").exists() for ext in (".md", ".rst")):
            source[0] = re.sub(rf"^{name}\n", "", source[0], flags=re.M)


def _index_outdated(app, env, added, changed, removed) -> list[str]:
    # the index's toctree depends on which optional pages exist: read it again every build
    return ["index"]


def setup(app):
    app.connect("source-read", _optional_pages)
    app.connect("env-get-outdated", _index_outdated)
    app.connect("builder-inited", _write_api_pages)
    app.connect("autodoc-process-docstring", _docstring)

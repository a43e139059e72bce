"""The documentation site builds without a warning, and no internal link of it is broken.

The site is built as ``make docs`` builds it (``sphinx-build -W``: a warning fails), into a
temporary directory. Every ``href`` and ``src`` of every built page that points inside the
site must name a file that exists and, with a ``#fragment``, an element of that file with that
``id``. External links (``http:``, ``mailto:``) are not followed: the test needs no network.
The entry page links straight to what a newcomer looks for: how to run the paper's example,
what each command does, the API of ``analyze`` with an example, and how to check an
implementation of one's own.
"""

from __future__ import annotations

import os
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parent.parent

# make test installs the docs extra; elsewhere (pip install '.[test]' alone) the site is not
# built here. In CI a missing extra is a failure, not a skip, so a broken install cannot pass.
if not os.environ.get("CI"):
    pytest.importorskip("sphinx", reason="the docs extra (pip install -e '.[docs]') builds it")
    pytest.importorskip("myst_parser", reason="the docs extra (pip install -e '.[docs]')")


class _Links(HTMLParser):
    """The ids of a page and the links it makes (href and src)."""

    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("id", "name") and value:
                self.ids.add(value)
            elif name in ("href", "src") and value is not None:
                self.links.append(value)


def _parse(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8"))
    return p


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("html")
    p = subprocess.run([sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html",
                        str(ROOT / "docs"), str(out)], cwd=ROOT, capture_output=True, text=True,
                       timeout=1200)
    assert p.returncode == 0, p.stdout + p.stderr
    assert p.stderr.strip() == "", p.stderr  # -q: nothing but warnings would be printed
    return out


def broken_links(site: Path) -> list[str]:
    """Every internal link of the built ``site`` that names a missing file or anchor."""
    pages = {path: _parse(path) for path in site.rglob("*.html")}
    broken = []
    for path, page in pages.items():
        for link in page.links:
            parts = urlsplit(link)
            if parts.scheme or parts.netloc or link.startswith(("mailto:", "javascript:")):
                continue
            target = (path.parent / unquote(parts.path)).resolve() if parts.path else path
            where = f"{path.relative_to(site)}: {link}"
            if not target.exists():
                broken.append(f"{where} (no such file)")
            elif parts.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else _parse(target).ids
                if unquote(parts.fragment) not in ids:
                    broken.append(f"{where} (no such anchor)")
    return broken


def test_the_site_builds_without_a_warning_and_every_internal_link_resolves(site):
    assert (site / "index.html").exists()
    assert broken_links(site) == []


def test_the_link_checker_finds_a_broken_file_and_a_broken_anchor(tmp_path):
    (tmp_path / "a.html").write_text('<p id="here"><a href="b.html#nowhere">b</a>'
                                     '<a href="#here">a</a><a href="c.html">c</a>'
                                     '<img src="_images/x.png"><a href="https://x.org/">x</a>')
    (tmp_path / "b.html").write_text('<p id="there">b</p>')
    assert broken_links(tmp_path) == ["a.html: b.html#nowhere (no such anchor)",
                                      "a.html: c.html (no such file)",
                                      "a.html: _images/x.png (no such file)"]


def test_the_entry_page_leads_to_what_a_newcomer_looks_for(site):
    index = _parse(site / "index.html").links
    for page in ("getting-started.html", "commands.html", "guides/conformance.html",
                 "api/index.html", "tutorial.html"):
        assert page in index, page
    analyze = "api/exactgrasp.core.analysis.html#exactgrasp.core.analysis.analyze"
    assert analyze in index
    # the paper's example, the commands, analyze with an example that runs
    assert "make demo" in (site / "getting-started.html").read_text(encoding="utf-8")
    commands = (site / "commands.html").read_text(encoding="utf-8")
    for command in ("analyze", "paper", "compare", "golden", "corpus", "plot", "html",
                    "verify"):
        assert f"<code class=\"docutils literal notranslate\"><span class=\"pre\">{command}" \
               f"</span></code>" in commands, command
    api = (site / "api" / "exactgrasp.core.analysis.html").read_text(encoding="utf-8")
    at = api.index('id="exactgrasp.core.analysis.analyze"')
    assert "&gt;&gt;&gt;" in api[at:at + 20000]
    conformance = (site / "guides" / "conformance.html").read_text(encoding="utf-8")
    assert "exactgrasp verify" in conformance


def test_the_api_reference_has_every_public_module():
    sys.path.insert(0, str(ROOT / "docs"))
    try:
        import conf  # noqa: the site's configuration, which writes the pages
    finally:
        sys.path.pop(0)
    mods = conf.public_modules()
    assert "exactgrasp.core.analysis" in mods and "exactgrasp.outputs.verify" in mods
    assert len(mods) >= 40

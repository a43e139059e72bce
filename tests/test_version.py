"""The version is written in one place, ``exactgrasp.__version__``: pyproject.toml reads it
(setuptools' dynamic version), ``exactgrasp --version`` prints it, and the citation file and the
changelog name the same version."""

from __future__ import annotations

import re
import subprocess
import sys
import tomllib
from pathlib import Path

import exactgrasp

ROOT = Path(__file__).resolve().parent.parent


def test_pyproject_reads_the_version_from_the_package():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert "version" not in project["project"]
    assert project["project"]["dynamic"] == ["version"]
    attr = project["tool"]["setuptools"]["dynamic"]["version"]["attr"]
    assert attr == "exactgrasp.__version__"
    # setuptools reads the attribute without importing the package: a plain string literal
    init = (ROOT / "exactgrasp" / "__init__.py").read_text(encoding="utf-8")
    assert re.findall(r'^__version__ = "([^"]+)"$', init, re.M) == [exactgrasp.__version__]


def test_the_command_prints_the_version():
    p = subprocess.run([sys.executable, "-m", "exactgrasp", "--version"], capture_output=True,
                       text=True, cwd=ROOT)
    assert p.returncode == 0 and p.stdout == f"exactgrasp {exactgrasp.__version__}\n"


def test_the_citation_and_the_changelog_name_the_version():
    cff = (ROOT / "CITATION.cff").read_text(encoding="utf-8")
    assert re.findall(r"^version: (\S+)$", cff, re.M) == [exactgrasp.__version__]
    changelog = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    released = re.findall(r"^## (\d+\.\d+\.\d+)", changelog, re.M)
    assert released and released[0] == exactgrasp.__version__

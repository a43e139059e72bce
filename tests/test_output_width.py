"""Readable output beyond the analyze tables: compare's lines stay within 160
characters on inputs with very long exact values, and an ASCII-only output stream gets escapes
instead of a UnicodeEncodeError traceback."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _run(*args, env=None):
    return subprocess.run([sys.executable, "-m", "exactgrasp", *args], capture_output=True,
                          text=True, cwd=ROOT, env=env)


@pytest.mark.float_rounding
@pytest.mark.parametrize("name", ["mu-1e-150", "paper-float-dump"])
def test_compare_lines_fit(name):
    r = _run("compare", f"examples/{name}.json")
    # 1: exact and float disagree (which decisions the floats get wrong depends on rounding)
    agree = "Combinatorics: exact and float agree" in r.stdout
    assert r.returncode == (0 if agree else 1) and r.stderr == "", r.stderr
    widths = [len(line) for line in r.stdout.splitlines()]
    assert max(widths) <= 160
    best = next(line for line in r.stdout.splitlines() if line.startswith("Best: exact"))
    assert "…" in best and "--format json has every value whole" in r.stdout


def test_ascii_stdout_gets_escapes():
    env = dict(os.environ, PYTHONIOENCODING="ascii")
    r = subprocess.run([sys.executable, "-m", "exactgrasp", "analyze", "examples/paper.json"],
                       capture_output=True, cwd=ROOT, env=env)
    assert r.returncode == 0 and r.stderr == b""
    out = r.stdout.decode("ascii")
    assert "\\u2026" in out or "\\u2248" in out or "\\xb7" in out
    assert "5*sqrt(2)/4" in out

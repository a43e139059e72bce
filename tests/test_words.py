"""Shipped files describe behaviour in words a stranger understands: no reference to the
project's internal tracker ("issue 12"), to the sittings the work was done in ("this
session"), or to who found what ("a review found"). A test says what it checks; a comment says
why the code is so.

Every file the repository tracks is read (``git ls-files``; without git, every file under the
repository's root but .git), except this file, whose patterns would match themselves, and
binary files.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: words that only make sense to the people who wrote the code
PROCESS_WORDS = re.compile(
    r"\bissues? #?\d+|\bthis session\b|\bsessions?\b|\ba review(?: found)?\b|"
    r"\breview(?:er)? found\b|\bfound by a review\b|\bbefore this work\b",
    re.I)
#: generated or not ours: the built site and the API pages written at build time
SKIP_PARTS = {".git", "_build", "__pycache__", ".venv", ".hypothesis", ".pytest_cache"}


def shipped_files() -> list[Path]:
    try:
        out = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                             check=True).stdout.decode()
        files = [ROOT / f for f in out.split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = [p for p in ROOT.rglob("*") if p.is_file()]
    here = Path(__file__).resolve()
    return [f for f in files if f.is_file() and f.resolve() != here
            and not SKIP_PARTS & set(f.relative_to(ROOT).parts)]


def process_words(text: str) -> list[str]:
    return [m.group(0) for m in PROCESS_WORDS.finditer(text)]


def test_the_pattern_finds_what_it_is_for():
    assert process_words("as issue 9's target says") == ["issue 9"]
    assert process_words("(Issue 12, item 4)") == ["Issue 12"]
    assert process_words("this session's run; a review found it; Before this work") == [
        "this session", "a review found", "Before this work"]
    assert process_words("found by a review") == ["found by a review"]
    # behaviour words are not process words
    assert process_words("start_new_session=True; the issue of scale; a reviewed file") == []


def test_no_process_words_in_shipped_files():
    files = shipped_files()
    assert ROOT / "README.md" in files and ROOT / "exactgrasp" / "__init__.py" in files
    found = []
    for f in files:
        try:
            text = f.read_text(encoding="utf-8")
        except UnicodeDecodeError:  # a picture
            continue
        for n, line in enumerate(text.splitlines(), 1):
            for word in process_words(line):
                found.append(f"{f.relative_to(ROOT)}:{n}: {word!r}")
    assert found == [], "\n".join(found)

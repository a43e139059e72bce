"""Every command README.md and the documentation show is run, and the output they show is
checked.

The documents: README.md, docs/*.md and docs/guides/*.md (:data:`DOCUMENTS`), except
docs/tutorial.md, which tests/test_tutorial.py runs with its whole output and its figures.

A fenced block labelled ``console`` is a shell transcript. Each line starting with ``$ `` is a
command (a line ending in a backslash, or an open ``for``/``do`` loop, continues it on the next
line); the lines up to the next ``$ `` line are an excerpt of what the command prints, stdout and
stderr together:

- a line ``...`` stands for any number of lines (none included);
- ``...`` inside a line stands for any text on that line;
- every other line must be printed, in that order, the lines between two ``...`` lines
  consecutively; trailing white space is ignored.

The commands of one block run one after another in one shell (``bash -e``), in a fresh
temporary directory holding the repository's ``examples/``, ``tests/golden/`` and ``schemas/``,
with the virtualenv's ``exactgrasp`` first on PATH. A block that shows something a test cannot
run here (a cluster of several machines, the synopsis of the command line) is not labelled
``console``; :data:`NOT_RUN` names those blocks by their first line, with the reason, and
:func:`test_every_command_block_is_run_or_declared` fails on any other block that shows a
command, so a new example cannot escape the check. A ``python`` block is a doctest and runs in
the same directory.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
#: the documents whose blocks are run: the README and the pages of the documentation site
DOCUMENTS = [README, *sorted((ROOT / "docs").glob("*.md")),
             *sorted((ROOT / "docs" / "guides").glob("*.md"))]
DOCUMENTS.remove(ROOT / "docs" / "tutorial.md")  # tests/test_tutorial.py runs it whole
#: a fence opens with a language (``console``) or a MyST directive (``{toctree}``)
FENCE = re.compile(r"^```([\w-]*|\{[\w-]+\}[^\n]*?)[ \t]*\n(.*?)^```[ \t]*$", re.M | re.S)
BIN = Path(sys.executable).parent
#: what a command may take at most (the slowest block runs the float facade over every
#: golden file)
TIMEOUT = 900

#: blocks that show commands but are not run, by their first line: (why)
NOT_RUN = {
    "exactgrasp analyze FILE [--fingers N] [--edges 1,2,4] [--mu M] [--format table|json]":
        "the synopsis of the command line, not a command",
    "make demo     # set-up, then the paper's example: its numbers beside the exact ones, the "
    "analysis,": "make itself: the test suite runs under it",
    "scheduler$ .venv/bin/dask scheduler --port 8786":
        "three machines (a scheduler and workers elsewhere); tests/test_corpus.py starts a "
        "real scheduler and worker on this one",
}


@dataclass
class Block:
    lang: str
    body: str
    line: int  # line of the opening fence, 1-based
    doc: str = "README.md"  # the document, relative to the repository

    @property
    def where(self) -> str:
        return f"{self.doc}:{self.line}"

    @property
    def first(self) -> str:
        return self.body.splitlines()[0] if self.body.strip() else ""


@dataclass
class Command:
    text: str
    line: int
    expected: list[str]


def blocks(text: str, doc: str = "README.md") -> list[Block]:
    return [Block(m.group(1), m.group(2), text.count("\n", 0, m.start()) + 1, doc)
            for m in FENCE.finditer(text)]


def _opens(text: str) -> bool:
    """Whether a shell command is still open at the end of ``text`` (a continued line or a loop
    without its ``done``)."""
    if text.endswith("\\"):
        return True
    words = re.findall(r"\b(for|while|until|done)\b", text)
    return words.count("done") < len(words) - words.count("done")


def commands(block: Block) -> list[Command]:
    """The commands of a console block, each with the excerpt of output shown under it."""
    out: list[Command] = []
    lines = block.body.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("$ "):
            text, start = line[2:], block.line + 1 + i
            while _opens(text) and i + 1 < len(lines):
                i += 1
                text += "\n" + lines[i]
            out.append(Command(text, start, []))
        elif out:
            out[-1].expected.append(line.rstrip())
        else:
            raise ValueError(f"{block.doc}:{block.line + 1 + i}: output before any command")
        i += 1
    return out


def _line_pattern(line: str) -> re.Pattern:
    return re.compile(".*".join(re.escape(part) for part in line.split("...")) + r"\Z")


def excerpt_matches(expected: list[str], got: list[str]) -> str | None:
    """None when ``got`` shows the excerpt ``expected`` (the rules of the module docstring),
    else the first expected line that could not be matched."""
    groups: list[list[str]] = [[]]
    for line in expected:
        if line == "...":
            groups.append([])
        else:
            groups[-1].append(line)
    pos = 0
    for k, group in enumerate(groups):
        if not group:
            continue
        pats = [_line_pattern(x) for x in group]
        anchored = k == 0  # before the first "...": the output starts with the excerpt
        starts = [pos] if anchored else range(pos, len(got) - len(pats) + 1)
        for s in starts:
            if s + len(pats) <= len(got) and all(p.match(got[s + j].rstrip())
                                                 for j, p in enumerate(pats)):
                pos = s + len(pats)
                break
        else:
            if anchored:  # name the first line that differs
                return next((x for j, (x, p) in enumerate(zip(group, pats))
                             if pos + j >= len(got) or not p.match(got[pos + j].rstrip())),
                            group[0])
            return group[0]
    return None


def _workdir(tmp: Path) -> Path:
    for sub in ("examples", "schemas"):
        (tmp / sub).symlink_to(ROOT / sub)
    (tmp / "tests").mkdir()
    (tmp / "tests" / "golden").symlink_to(ROOT / "tests" / "golden")
    return tmp


def run_block(block: Block, tmp: Path) -> list[str]:
    """Run a console block's commands in order; the problems found, as readable lines."""
    work = _workdir(tmp)
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}")
    env.pop("COLUMNS", None)
    problems = []
    for cmd in commands(block):
        p = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", cmd.text], cwd=work, env=env,
                           stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=TIMEOUT)
        got = p.stdout.splitlines()
        if "Traceback (most recent call last)" in p.stdout:
            problems.append(f"{block.doc}:{cmd.line}: $ {cmd.text}\n  printed a traceback")
        missing = excerpt_matches(cmd.expected, got)
        if missing is not None:
            problems.append(f"{block.doc}:{cmd.line}: $ {cmd.text}\n  (exit {p.returncode}) "
                            f"does not print the line shown: {missing!r}\n  it printed:\n"
                            + "\n".join("    " + x for x in got[:80]))
    return problems


# ------------------------------------------------------------------ the checker checks itself

def test_excerpt_rules():
    got = ["a 1", "b 2", "c 3", "d 4"]
    assert excerpt_matches(["a 1", "b 2"], got) is None
    assert excerpt_matches(["a 1", "...", "d 4"], got) is None
    assert excerpt_matches(["a ...", "...", "c ..."], got) is None
    assert excerpt_matches(["...", "c 3", "d 4"], got) is None
    assert excerpt_matches([], got) is None
    assert excerpt_matches(["b 2"], got) == "b 2"  # the output starts with the excerpt
    assert excerpt_matches(["a 1", "c 3"], got) == "c 3"  # consecutive without "..."
    assert excerpt_matches(["...", "b 2", "d 4"], got) == "b 2"
    assert excerpt_matches(["...", "d 4", "...", "a 1"], got) == "a 1"  # in order
    assert excerpt_matches(["a 2"], got) == "a 2"
    assert excerpt_matches(["a ...1"], got) is None and excerpt_matches(["a ...2"], got)


def test_commands_are_split_as_a_shell_would_read_them():
    b = Block("console", "$ mkdir -p mine\n$ for g in a b; do\n  echo $g\ndone\nx\n"
                         "$ echo 1 \\\n  2\n...\n", 1)
    cs = commands(b)
    assert [c.text for c in cs] == ["mkdir -p mine", "for g in a b; do\n  echo $g\ndone",
                                    "echo 1 \\\n  2"]
    assert [c.expected for c in cs] == [[], ["x"], ["..."]]


# ------------------------------------------------------------------ the documents

def _readme_blocks() -> list[Block]:
    """The blocks of every document of :data:`DOCUMENTS`."""
    return [b for d in DOCUMENTS
            for b in blocks(d.read_text(encoding="utf-8"), d.relative_to(ROOT).as_posix())]


def test_the_documents_are_the_readme_and_the_site():
    names = {d.relative_to(ROOT).as_posix() for d in DOCUMENTS}
    assert {"README.md", "docs/commands.md", "docs/guides/conformance.md",
            "docs/guides/corpus.md"} <= names
    assert "docs/tutorial.md" not in names


def _console_blocks() -> list[Block]:
    return [b for b in _readme_blocks() if b.lang == "console"]


def test_every_command_block_is_run_or_declared():
    """A block showing a command (a line starting with ``$ ``, ``exactgrasp `` or ``make ``) is
    either run (``console``) or named in NOT_RUN with its reason."""
    shows = re.compile(r"^(\S*\$ |exactgrasp |make |\.venv/)", re.M)
    loose = [f"{b.where}: {b.first!r}" for b in _readme_blocks()
             if b.lang not in ("console", "json", "python") and shows.search(b.body)
             and b.first.rstrip() not in NOT_RUN]
    assert not loose, "blocks that show commands but are neither run nor declared:\n" + "\n".join(
        loose)
    firsts = {b.first.rstrip() for b in _readme_blocks()}
    assert set(NOT_RUN) <= firsts, "NOT_RUN names blocks the documents no longer have"
    for b in _console_blocks():
        assert b.first.startswith("$ "), f"{b.where}: a console block starts with '$ '"
    assert len(_console_blocks()) >= 6
    assert [b for b in _console_blocks() if b.doc == "README.md"]


def _params() -> list:
    """The console blocks; one that runs the float facade (``--engine float``) shows what its
    rounding gives, so ``make test-cpus`` runs it under every BLAS kernel too."""
    return [pytest.param(b, id=b.where,
                         marks=[pytest.mark.float_rounding] if "--engine float" in b.body else [])
            for b in _console_blocks()]


@pytest.mark.parametrize("block", _params())
def test_readme_console_block(block, tmp_path):
    problems = run_block(block, tmp_path)
    assert not problems, "\n".join(problems)


def _python_blocks() -> list[Block]:
    return [b for b in _readme_blocks() if b.lang == "python"]


def test_python_blocks_are_doctests_that_pass(tmp_path):
    """Every Python block of the documents runs as a doctest (in the directory of the console
    blocks) and prints what it shows."""
    import doctest
    import io

    pys = _python_blocks()
    assert pys
    work = _workdir(tmp_path)
    old = Path.cwd()
    os.chdir(work)
    try:
        for b in pys:
            assert b.body.lstrip().startswith(">>> "), f"{b.where}: not a doctest"
            test = doctest.DocTestParser().get_doctest(b.body, {}, b.where,
                                                       str(ROOT / b.doc), b.line)
            report = io.StringIO()
            res = doctest.DocTestRunner(verbose=False).run(test, out=report.write)
            assert res.attempted > 0 and res.failed == 0, report.getvalue()
    finally:
        os.chdir(old)

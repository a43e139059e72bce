"""docs/tutorial.md is executed: its Python blocks as doctests, its `$ exactgrasp ...` lines through
the CLI, every output compared exactly; and its images under docs/img/ must be pixel-identical to
what those blocks write now.

Everything runs in a temporary directory holding a copy of examples/, in the order of the
document, the Python blocks sharing one namespace (as when pasted into one interpreter).

To regenerate docs/img/ after a deliberate change to the figures (then look at them, and commit):

    .venv/bin/python tests/test_tutorial.py --update-images
"""

from __future__ import annotations

import contextlib
import doctest
import io
import json
import os
import re
import shlex
import shutil
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "tutorial.md"
IMG = ROOT / "docs" / "img"
FENCE = re.compile(r"^```([\w-]*)[ \t]*\n(.*?)^```[ \t]*$", re.M | re.S)
IMAGE = re.compile(r"!\[[^\]]*\]\(img/([^)\s]+)\)")
#: images the tutorial shows that its code does not write: screenshots taken by a browser test
#: (tests/test_html_browser.py checks and retakes them)
BROWSER_SHOTS = {"html_paper_1-2-4.png", "html_paper_1-2-4_corner.png"}


@dataclass
class Block:
    lang: str
    body: str
    line: int  # line of the opening fence, 1-based


@dataclass
class Outcome:
    kind: str  # "python" or "console"
    line: int
    ok: bool
    detail: str


def blocks(text: str) -> list[Block]:
    return [Block(m.group(1), m.group(2), text.count("\n", 0, m.start()) + 1)
            for m in FENCE.finditer(text)]


def console_commands(body: str) -> list[tuple[list[str], str]]:
    """(argv after 'exactgrasp', expected stdout) for each '$ exactgrasp ...' line."""
    out: list[tuple[list[str], list[str]]] = []
    for line in body.splitlines():
        if line.startswith("$ "):
            argv = shlex.split(line[2:])
            if not argv or argv[0] != "exactgrasp":
                raise ValueError(f"console blocks may only run exactgrasp: {line!r}")
            out.append((argv[1:], []))
        elif out:
            out[-1][1].append(line)
        else:
            raise ValueError(f"console block output before any command: {line!r}")
    return [(argv, "".join(x + "\n" for x in lines)) for argv, lines in out]


def run_console(argv: list[str]) -> tuple[int, str, str]:
    from exactgrasp.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(argv)
    return rc, out.getvalue(), err.getvalue()


def run_tutorial(workdir: Path, text: str) -> list[Outcome]:
    """Run every block of the tutorial in ``workdir`` (which gets a copy of examples/)."""
    shutil.copytree(ROOT / "examples", workdir / "examples", dirs_exist_ok=True)
    outcomes: list[Outcome] = []
    globs: dict = {"__name__": "tutorial"}
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(verbose=False, optionflags=0)
    old = Path.cwd()
    os.chdir(workdir)
    try:
        for b in blocks(text):
            if b.lang == "python":
                test = parser.get_doctest(b.body, globs, f"tutorial.md:{b.line}", str(DOC), b.line)
                test.globs = globs  # DocTest copies its globals; share one namespace instead
                report = io.StringIO()
                res = runner.run(test, out=report.write, clear_globs=False)
                outcomes.append(Outcome("python", b.line, res.failed == 0 and res.attempted > 0,
                                        report.getvalue()))
            elif b.lang == "console":
                for argv, expected in console_commands(b.body):
                    rc, got, err = run_console(argv)
                    ok = rc == 0 and got == expected and not err
                    detail = "" if ok else (f"$ exactgrasp {shlex.join(argv)}\n(rc {rc})\n"
                                            f"--- expected\n{expected}--- got\n{got}{err}")
                    outcomes.append(Outcome("console", b.line, ok, detail))
    finally:
        os.chdir(old)
    return outcomes


# ------------------------------------------------------------------ tests

@pytest.fixture(scope="module")
def text() -> str:
    return DOC.read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def ran(text, tmp_path_factory):
    work = tmp_path_factory.mktemp("tutorial")
    return work, run_tutorial(work, text)


def test_tutorial_has_code_and_every_python_block_is_a_doctest(text):
    bs = blocks(text)
    py = [b for b in bs if b.lang == "python"]
    assert len(py) >= 15
    for b in py:  # no Python here that the tests would not run
        assert b.body.lstrip().startswith(">>> "), f"tutorial.md:{b.line}: not a doctest block"
    examples = sum(len(doctest.DocTestParser().get_examples(b.body)) for b in py)
    assert examples >= 50
    assert sum(len(console_commands(b.body)) for b in bs if b.lang == "console") >= 2
    assert {b.lang for b in bs} <= {"python", "console", "json"}


def test_python_blocks_give_the_outputs_shown(ran):
    _, outcomes = ran
    bad = [o for o in outcomes if o.kind == "python" and not o.ok]
    assert not bad, "\n".join(o.detail for o in bad)


def test_console_commands_give_the_outputs_shown(ran):
    _, outcomes = ran
    cons = [o for o in outcomes if o.kind == "console"]
    assert cons
    bad = [o for o in cons if not o.ok]
    assert not bad, "\n".join(o.detail for o in bad)


def test_json_block_is_the_paper_input_file(text):
    js = [b for b in blocks(text) if b.lang == "json"]
    assert len(js) == 1
    assert json.loads(js[0].body) == json.loads((ROOT / "examples" / "paper.json").read_text())


def test_images_are_what_the_tutorial_writes(text, ran):
    from matplotlib import image as mpimg
    import numpy as np

    work, _ = ran
    refs = IMAGE.findall(text)
    assert len(refs) >= 6 and len(set(refs)) == len(refs)
    assert sorted(p.name for p in IMG.iterdir()) == sorted(refs), "unreferenced or missing images"
    for name in refs:
        if name in BROWSER_SHOTS:
            continue
        fresh = work / "out" / name
        assert fresh.exists(), f"the tutorial's code does not write out/{name}"
        a, b = mpimg.imread(IMG / name), mpimg.imread(fresh)
        assert a.shape == b.shape and np.array_equal(a, b), (
            f"docs/img/{name} is not what the tutorial writes now; look at the new figures, then "
            f"run: .venv/bin/python tests/test_tutorial.py --update-images")


def _update_images() -> int:
    text = DOC.read_text(encoding="utf-8")
    with tempfile.TemporaryDirectory() as d:
        outcomes = run_tutorial(Path(d), text)
        bad = [o for o in outcomes if not o.ok]
        for o in bad:
            print(o.detail, file=sys.stderr)
        IMG.mkdir(parents=True, exist_ok=True)
        for name in IMAGE.findall(text):
            if name in BROWSER_SHOTS:
                continue
            shutil.copyfile(Path(d) / "out" / name, IMG / name)
            print(f"wrote {IMG / name}")
    return 1 if bad else 0


if __name__ == "__main__":
    if sys.argv[1:] != ["--update-images"]:
        sys.exit(__doc__)
    sys.exit(_update_images())

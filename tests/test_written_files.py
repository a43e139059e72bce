"""Files the commands write are whole or absent: each goes under a temporary name beside its
target and is renamed into place only when complete (exactgrasp.outputs.files), so a failure in
the middle of writing (here a disk that fills up after a few bytes) leaves no file, or the old
one untouched. And a name that is valid JSON but not valid UTF-8 (a lone surrogate) gives a
valid page, as analyze, plot and golden accept it.
"""

from __future__ import annotations

import errno
import json
import os
from pathlib import Path

import pytest

from exactgrasp.cli import main
from exactgrasp.errors import InputError
from exactgrasp.outputs import files, golden, html
from html_pages import PAPER as PAPER_VERTICES, candidate, embedded

ROOT = Path(__file__).resolve().parent.parent
PAPER = str(ROOT / "examples" / "paper.json")
FULL = "No space left on device"


def _every_file(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())


class _FillsUp:
    """A file that takes ``room`` bytes and then fails as a full disk does."""

    def __init__(self, f, room: int):
        self.f, self.room = f, room

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.f.close()

    def write(self, b) -> int:
        b = bytes(b)
        self.f.write(b[:self.room])
        self.f.flush()
        taken, self.room = min(len(b), self.room), max(0, self.room - len(b))
        if self.room == 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return taken

    def __getattr__(self, name):
        return getattr(self.f, name)


@pytest.fixture
def disk_full_after(monkeypatch):
    """Make every file written through exactgrasp.outputs.files take ``room`` bytes and fail."""
    real = open

    def arm(room: int):
        monkeypatch.setattr(files, "open", lambda *a, **k: _FillsUp(real(*a, **k), room),
                            raising=False)
    return arm


# ------------------------------------------------------------------ the helper

def test_write_atomic_writes_text_bytes_and_by_function(tmp_path):
    assert files.write_atomic(tmp_path / "t", "a\nb…\n").read_bytes() == "a\nb…\n".encode()
    assert files.write_atomic(tmp_path / "b", b"\x00\xff").read_bytes() == b"\x00\xff"
    assert files.write_atomic(tmp_path / "f", lambda f: f.write(b"xy")).read_bytes() == b"xy"
    assert _every_file(tmp_path) == ["b", "f", "t"]
    mask = os.umask(0)
    os.umask(mask)
    assert (tmp_path / "t").stat().st_mode & 0o777 == 0o666 & ~mask  # as any new file


@pytest.mark.parametrize("error", [OSError(errno.ENOSPC, os.strerror(errno.ENOSPC)),
                                   MemoryError(), KeyboardInterrupt()])
def test_failure_mid_write_keeps_the_old_file(tmp_path, error):
    target = tmp_path / "out.json"
    target.write_text("old\n")

    def half_then_fail(f):
        f.write(b'{"half": ')
        raise error

    expect = InputError if isinstance(error, OSError) else type(error)
    with pytest.raises(expect) as e:
        files.write_atomic(target, half_then_fail)
    if expect is InputError:
        assert str(e.value) == f"--out: cannot write {target} ({FULL})"
    assert _every_file(tmp_path) == ["out.json"] and target.read_text() == "old\n"


def test_golden_still_offers_write_atomic():
    assert golden.write_atomic is files.write_atomic


# ------------------------------------------------------------------ each command

@pytest.mark.parametrize("args", [
    ["html", PAPER, "--edges", "1,2,4"],
    ["plot", PAPER, "--edges", "1,2,4"],
    ["plot", PAPER, "--edges", "1,2,4", "--format", "svg"],
    ["golden", PAPER, "--fingers", "2,3"],
    ["corpus", "--count", "1", "--seed", "1", "--fingers", "2"],
])
def test_full_disk_mid_write_leaves_no_file(tmp_path, capsys, disk_full_after, args):
    pytest.importorskip({"html": "plotly", "plot": "matplotlib"}.get(args[0], "json"))
    disk_full_after(100)
    out = tmp_path / "out"
    assert main(args + ["--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"exactgrasp: --out: cannot write {out}/") and err.count("\n") == 1
    assert err.endswith(f" ({FULL})\n")
    assert _every_file(out) == []


def test_full_disk_keeps_the_page_written_before(tmp_path, capsys, disk_full_after):
    pytest.importorskip("plotly")
    args = ["html", PAPER, "--edges", "1,2,4", "--out", str(tmp_path)]
    assert main(args) == 0
    page = tmp_path / "paper_1-2-4.html"
    before = page.read_bytes()
    disk_full_after(1 << 20)  # a megabyte of the page's five, then the disk is full
    assert main(args) == 2
    assert capsys.readouterr().err.endswith(f"cannot write {page} ({FULL})\n")
    assert page.read_bytes() == before and _every_file(tmp_path) == ["paper_1-2-4.html"]


def test_figure_that_fails_while_drawing_leaves_no_file(tmp_path, capsys, monkeypatch):
    Figure = pytest.importorskip("matplotlib.figure").Figure

    def savefig(self, f, **kw):  # to a file name or an open file, as matplotlib's
        out = open(f, "wb") if isinstance(f, (str, os.PathLike)) else f
        out.write(b"\x89PNG half a figure")
        out.flush()
        raise OSError(errno.EIO, os.strerror(errno.EIO))

    monkeypatch.setattr(Figure, "savefig", savefig)
    assert main(["plot", PAPER, "--edges", "1,2,4", "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err == (f"exactgrasp: --out: cannot write "
                                       f"{tmp_path}/paper_1-2-4_object.png "
                                       f"({os.strerror(errno.EIO)})\n")
    assert _every_file(tmp_path) == []


# ------------------------------------------------------------------ a lone surrogate

def test_lone_surrogate_name_gives_a_valid_page(tmp_path, capsys):
    pytest.importorskip("plotly")
    pytest.importorskip("matplotlib")
    src = tmp_path / "s.json"
    # json.dumps spells the lone surrogate as \ud800: valid JSON, not encodable in UTF-8
    src.write_text(json.dumps({"vertices": PAPER_VERTICES, "mu": "1/2", "name": "a\ud800b"}))
    assert '"a\\ud800b"' in src.read_text()
    assert main(["html", str(src), "--edges", "1,2,4", "--out", str(tmp_path / "o")]) == 0
    assert capsys.readouterr().err == ""
    text = (tmp_path / "o" / "s_1-2-4.html").read_bytes().decode("utf-8")  # strict UTF-8
    assert "<title>exactgrasp: candidate 1-2-4 (a\\ud800b)</title>" in text
    assert '<span class="name">a\\ud800b</span>' in text
    assert embedded(text)["name"] == "a\\ud800b"
    assert _every_file(tmp_path / "o") == ["s_1-2-4.html"]
    for cmd in (["analyze", str(src)], ["plot", str(src), "--out", str(tmp_path / "p")]):
        assert main(cmd + ["--edges", "1,2,4"]) == 0  # as html now does


def test_page_of_a_lone_surrogate_name_is_encodable():
    pytest.importorskip("plotly")
    poly, c = candidate(PAPER_VERTICES, "1/2", (1, 2, 4))
    text = html.page(poly, c, "x\udcffy\u00e9")  # \udcff: a byte of a non-UTF-8 file name
    text.encode("utf-8")
    assert embedded(text)["name"] == "x\\udcffy\u00e9"  # other characters as they are

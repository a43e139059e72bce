"""Running out of memory anywhere ends the command with one line naming the input and the
options that bound the work, exit status 2, no traceback and no partial file. The MemoryError
is injected (the analysis of one candidate raises it), so the test does not depend on how much
memory the machine has or how fast it runs out."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from exactgrasp.cli import main
from exactgrasp.core import analysis

ROOT = Path(__file__).resolve().parent.parent
PAPER = str(ROOT / "examples" / "paper.json")
SQUARE = str(ROOT / "examples" / "square.json")
PEAK = r" \(peak resident memory (\d+ MB|\d+\.\d GB)\)"
HINT = "; limit the work with --edges, --fingers or --max-memory"


@pytest.fixture
def memory_runs_out(monkeypatch):
    """The analysis of the ``n``-th candidate (from 1) raises MemoryError; the count so far."""
    real, calls = analysis._build_candidate, []

    def arm(n: int):
        def build(*a, **kw):
            calls.append(a[2])
            if len(calls) == n:
                raise MemoryError
            return real(*a, **kw)
        monkeypatch.setattr(analysis, "_build_candidate", build)
        return calls
    return arm


def one_line(capsys) -> str:
    out, err = capsys.readouterr()
    assert out == "" and "Traceback" not in err and err.count("\n") == 1, err
    return err.rstrip("\n")


@pytest.mark.parametrize("fmt", ["table", "json"])
def test_analyze_out_of_memory_is_one_line(capsys, memory_runs_out, fmt):
    calls = memory_runs_out(3)
    assert main(["analyze", PAPER, "--fingers", "3", "--jobs", "1", "--format", fmt]) == 2
    assert len(calls) == 3  # it stopped at the third candidate
    assert re.fullmatch(f"exactgrasp: out of memory analysing {re.escape(PAPER)}{PEAK}{HINT}",
                        one_line(capsys))


def test_golden_out_of_memory_leaves_no_file(capsys, monkeypatch, tmp_path):
    from exactgrasp.outputs import golden

    real, made = golden.golden_text, []

    def golden_text(problem, n, **kw):  # square's file is made; paper's runs out of memory
        if made:
            raise MemoryError
        made.append(real(problem, n, **kw))
        return made[-1]

    monkeypatch.setattr(golden, "golden_text", golden_text)
    out = tmp_path / "g"
    assert main(["golden", SQUARE, PAPER, "--fingers", "2", "--out", str(out)]) == 2
    assert re.fullmatch(f"exactgrasp: out of memory analysing {re.escape(SQUARE)}, "
                        f"{re.escape(PAPER)}{PEAK}{HINT}", one_line(capsys))
    assert len(made) == 1 and list(out.iterdir()) == []  # no file takes its name


def test_html_out_of_memory_is_one_line(capsys, memory_runs_out, tmp_path):
    memory_runs_out(1)
    assert main(["html", PAPER, "--edges", "1,2,4", "--out", str(tmp_path)]) == 2
    assert re.fullmatch(f"exactgrasp: out of memory analysing {re.escape(PAPER)}{PEAK}{HINT}",
                        one_line(capsys))
    assert list(tmp_path.iterdir()) == []


def test_verify_out_of_memory_names_its_files(capsys, monkeypatch):
    from exactgrasp.outputs import verify

    def verify_paths(*a, **kw):
        raise MemoryError

    monkeypatch.setattr(verify, "verify_paths", verify_paths)
    golden = str(ROOT / "tests" / "golden")
    assert main(["verify", golden, golden]) == 2
    assert re.fullmatch(f"exactgrasp: out of memory verifying {re.escape(golden)}{PEAK}",
                        one_line(capsys))

"""analyze --format json holds the pieces of one candidate at a time, not of all: each
candidate's text is made as soon as the candidate is, whatever --jobs, and its pieces are then
dropped (the peak memory of a large analysis is that of its largest candidate)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# Run in a fresh process: a process that met an unsplit radicand before renders every
# candidate at the end (its texts could depend on its history), keeping their pieces.
SCRIPT = r"""
import io, sys, weakref
from exactgrasp import cli
from exactgrasp.core import analysis

refs, alive_before = [], []
build = analysis._build_candidate

def counting(*args, **kw):
    # pieces of the earlier candidates still alive when the next one is made
    alive_before.append(sum(r() is not None for r in refs))
    cand = build(*args, **kw)
    refs.extend(weakref.ref(p) for p in cand.pieces)
    return cand

analysis._build_candidate = counting
out = io.StringIO()
sys.stdout = out
rc = cli.main(["analyze", sys.argv[1], "--format", "json", "--jobs", "1"])
sys.stdout = sys.__stdout__
print(rc, len(out.getvalue()), max(alive_before), len(refs))
"""


def test_json_keeps_one_candidates_pieces_at_a_time():
    r = subprocess.run([sys.executable, "-c", SCRIPT, str(ROOT / "examples" / "paper.json")],
                       capture_output=True, text=True, cwd=ROOT, check=True)
    rc, size, alive, pieces = map(int, r.stdout.split())
    assert rc == 0 and size > 100_000 and pieces == 100
    # the paper's 4 candidates of 25 pieces: at most the stable and the best-cube piece of
    # each earlier one (kept for the ranking) survive the candidate's text
    assert alive <= 2 * 3


def test_json_jobs_1_is_the_same_document(tmp_path):
    """The text made candidate by candidate is the document made at the end, byte for byte."""
    from exactgrasp import analyze
    from exactgrasp.outputs import report
    from exactgrasp.outputs.inputs import parse_problem

    path = ROOT / "examples" / "paper.json"
    r = subprocess.run([sys.executable, "-m", "exactgrasp", "analyze", str(path), "--format",
                        "json", "--jobs", "1"], capture_output=True, text=True, cwd=ROOT,
                       check=True)
    prob = parse_problem(path.read_text())
    assert r.stdout == report.analysis_json(analyze(prob.polygon, prob.mus, 3))

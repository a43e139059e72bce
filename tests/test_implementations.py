"""One test table for every implementation (sympy's habit: test_xxm.py runs one table of examples
against every matrix type).

The table is the golden corpus (tests/golden/*.json, and a sample of the shipped corpus
tests/corpus/): each file's combinatorial answers -- which candidates are graspable, how many
span vectors each has, the names of its full-dimensional pieces, its stable piece, and the best
candidate -- are read from the file's JSON and compared with what each implementation computes
from the input: the exact pipeline (``exactgrasp.analyze``) and the float facade
(``exactgrasp.floating.facade.float_analyze``, default tolerance). One parametrised test over
(golden file, implementation).

Where the facade legitimately differs, the case is marked xfail (strict, so a case that starts
to agree is reported too) with the reason (:data:`DIFFERS`): only the inputs built to be hard
for floats -- coordinates near 10^9 and 10^-9 (the golden corpus's two, as in
test_verify_facade.py, and the shipped corpus's) and edges parallel to within 10^-12. Every
other file, exact ties included (the square's congruent candidates, the paper's four pieces at
radius 5/2), agrees in both implementations.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pytest

from exactgrasp import analyze
from exactgrasp.errors import InputError
from exactgrasp.floating.facade import float_analyze
from exactgrasp.outputs import golden
from exactgrasp.outputs.inputs import load_problem
from exactgrasp.structure import piece_name

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"
CORPUS = ROOT / "tests" / "corpus"


@dataclass(frozen=True)
class Answers:
    """The combinatorial answers of one analysis: per candidate (labels) whether it is
    graspable, its number of span vectors, its full-dimensional pieces' names (in order) and
    its stable piece's name (None without one); and the best candidate's labels."""

    candidates: tuple[tuple[tuple[int, ...], bool, int, tuple[str, ...], str | None], ...]
    best: tuple[int, ...] | None


def golden_answers(doc: dict) -> Answers:
    """The answers as a golden file records them (schema exactgrasp.analysis/2)."""
    rows = []
    for c in doc["candidates"]:
        full = tuple(piece_name(p["side"], p["q"], p["r"]) for p in c.get("pieces", [])
                     if p["full_dimensional"])
        s = c.get("stable")
        rows.append((tuple(c["edges"]), c["graspable"], len(c.get("span_vectors", [])), full,
                     piece_name(s["side"], s["q"], s["r"]) if s else None))
    best = doc.get("best")
    return Answers(tuple(rows), tuple(best["edges"]) if best else None)


def _answers(res, name_of) -> Answers:
    rows = tuple((c.labels, c.graspable, len(c.rays),
                  tuple(name_of(p) for p in c.pieces if name_of(p) is not None),
                  None if c.stable is None else name_of(c.stable))
                 for c in res.candidates)
    return Answers(rows, None if res.best is None else res.best.labels)


def exact_answers(problem, n: int) -> Answers:
    def name(p):  # a PieceResult
        return p.piece.name if p.piece.full_dimensional else None
    return _answers(analyze(problem.polygon, problem.mus, n), name)


def float_answers(problem, n: int) -> Answers:
    def name(p):  # a FloatPiece
        return p.name if p.full_dimensional else None
    return _answers(float_analyze(problem.polygon.vertices, list(problem.mus), n), name)


IMPLEMENTATIONS = {"exact": exact_answers, "float": float_answers}

def _differs(reason: str, raises=AssertionError):
    return pytest.mark.xfail(raises=raises, strict=True, reason=reason)


ZERO_AREA = _differs("coordinates near 10^9: the facade's float polygon has zero area, so it "
                     "refuses it (test_verify_facade.HARD)", raises=InputError)
SWALLOWED = _differs("coordinates near 10^-9: the facade's absolute tolerance 1e-9 swallows the "
                     "polygon, pieces are judged empty or flat (test_verify_facade.HARD)")
LOST_DIGITS = _differs("coordinates near 10^9: the float cone edges lose nine digits and the "
                       "facade finds other span vectors (supports 123, 234 for 124, 134), so "
                       "other pieces")
NEAR_PARALLEL = _differs("edges parallel to within 10^-12: the facade's tolerance takes them as "
                         "parallel and finds 2-column span vectors for the exact 3-column ones, "
                         "so V^1_12 and V^2_12 trade places")
#: (golden file stem, implementation) -> why the answers differ. Every other file agrees.
DIFFERS = {("coords-1e9-2f", "float"): ZERO_AREA, ("coords-1e9-3f", "float"): ZERO_AREA,
           ("coords-1e-9-2f", "float"): SWALLOWED, ("coords-1e-9-3f", "float"): SWALLOWED,
           ("s12-0005-coords-1e9-2f", "float"): LOST_DIGITS,
           ("s12-0006-coords-1e-9-3f", "float"): SWALLOWED,
           ("s12-0007-nearly-parallel-2f", "float"): NEAR_PARALLEL}

#: The shipped corpus's first input of each kind (inputs are of kind i mod 9), at the finger
#: count it was written with: one of everything the generator makes.
CORPUS_SAMPLE = ("s12-0000-convex-2f", "s12-0001-star-2f", "s12-0002-near-tie-2f",
                 "s12-0003-parallel-2f", "s12-0004-frictionless-3f", "s12-0005-coords-1e9-2f",
                 "s12-0006-coords-1e-9-3f", "s12-0007-nearly-parallel-2f",
                 "s12-0008-many-fingers-4f")


def _table():
    """(golden path, input path, finger count) of every row of the table."""
    rows = [(GOLDEN / golden.golden_name(stem, n), ROOT / "examples" / f"{stem}.json", n)
            for stem, fs in golden.CORPUS for n in fs]
    for name in CORPUS_SAMPLE:
        stem, n = name.rsplit("-", 1)
        rows.append((CORPUS / f"{name}.json", CORPUS / "inputs" / f"{stem}.json",
                     int(n.rstrip("f"))))
    return rows


def _cases():
    for path, source, n in _table():
        for impl in IMPLEMENTATIONS:
            mark = DIFFERS.get((path.stem, impl))
            yield pytest.param(path, source, n, impl, marks=[mark] if mark else [],
                               id=f"{path.stem}-{impl}")


def test_corpus_sample_exists():
    for path, source, n in _table():
        assert path.is_file() and source.is_file(), path
        assert json.loads(path.read_text())["input"]["fingers"] == n


@pytest.mark.parametrize("path,source,n,impl", list(_cases()))
def test_combinatorial_answers(path, source, n, impl):
    expected = golden_answers(json.loads(path.read_text(encoding="utf-8")))
    got = IMPLEMENTATIONS[impl](load_problem(str(source)), n)
    assert [c[0] for c in got.candidates] == [c[0] for c in expected.candidates]
    for g, e in zip(got.candidates, expected.candidates):
        assert g == e, (g[0], g, e)
    assert got.best == expected.best

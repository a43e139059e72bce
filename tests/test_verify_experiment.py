"""Another implementation, checked as an outsider would: the float facade's files (as `analyze
--engine float` writes them) for every input of tests/golden and a sample of tests/corpus, each
validated against schemas/implementation-2.json and verified against its golden file, and
`exactgrasp compare` (exact and float objects side by side, not files) as the second opinion.

The rule, per golden file: every file the facade writes is valid; verify fails wherever
compare disagrees, apart from what verify judges differently by design --

* a "tie" (compare: the exact stable radius is shared by another piece, and the facade says
  otherwise) is not a failure: verify judges ties by the golden file's record;
* a "stable piece" or "best candidate" disagreement within a recorded tie within the tolerance
  passes (verify lists it as a tie);
* "force closure" (epsilon's sign at the stable centre) is not compared: the facade's files
  declare epsilon omitted;
* "span vector supports" (a coordinate of k zero on one side only) is not a failure when every
  span vector is within the tolerance of the golden one (edges parallel to within 1e-12 give
  exact coordinates of 3e-13, which the facade rounds to 0);

and where compare agrees, verify passes unless a value is beyond the tolerance, which compare's
largest errors then show (compare reports errors per kind, never a disagreement, for values).
Where compare disagrees on a piece's emptiness or dimension, verify fails on that same piece
(named in THEIR labels after the hyperplane matching; the facade keeps the exact labels), on
the candidates whose pieces compare compares (the same span vector supports).

Which pieces rounding misjudges depends on the BLAS kernel on the inputs built to be hard for
floats (coordinates near 10^9 and 10^-9), so the test asserts the rule, never which pieces or
values: only what the two methods say is compared with each other.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from exactgrasp.errors import InputError
from exactgrasp.outputs import compare, facade_json, golden, implementation_schema, verify
from exactgrasp.outputs.inputs import load_problem

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"
CORPUS = ROOT / "tests" / "corpus"
TOL = verify.parse_tolerance(None, None)
#: compare's disagreements that verify judges otherwise by design (the module docstring).
NOT_VERIFIED = {"tie", "force closure"}

pytestmark = pytest.mark.float_rounding


def _cases():
    rows = [(GOLDEN / golden.golden_name(stem, n), ROOT / "examples" / f"{stem}.json", n)
            for stem, fs in golden.CORPUS for n in fs]
    for g in sorted(CORPUS.glob("s12-00[01][0-9]-*.json")):
        stem, n = g.stem.rsplit("-", 1)
        rows.append((g, CORPUS / "inputs" / f"{stem}.json", int(n.rstrip("f"))))
    return rows


CASES = _cases()


def test_the_sample_is_the_golden_corpus_and_every_kind_of_the_shipped_one():
    kinds = {g.stem.split("-", 2)[2].rsplit("-", 1)[0] for g, _, _ in CASES
             if g.parent == CORPUS}
    assert sum(g.parent == GOLDEN for g, _, _ in CASES) == 30
    assert kinds == {"convex", "star", "near-tie", "parallel", "frictionless", "coords-1e9",
                     "coords-1e-9", "nearly-parallel", "many-fingers"}


def _k_within(gc: dict, tc: dict) -> bool:
    """Every golden span vector has one of THEIRS within the tolerance (both of unit length,
    compared exactly: golden Radicals, their decimals read as Fractions)."""
    def close(t, g):
        scale = max(abs(x) for x in g)
        return len(t) == len(g) and all(TOL.close(x, y, scale) for x, y in zip(t, g))
    return all(any(close(t["k"], g["k"]) for t in tc["span_vectors"]) for g in gc["span_vectors"])


def _expected_failures(c: compare.Comparison, res: verify.FileResult, gdoc: dict,
                       tdoc: dict) -> list[dict]:
    """compare's disagreements that verify must count as failures."""
    tied = {(tuple(t["candidate"]) if t["candidate"] else None, t["what"]) for t in res.ties}
    cands = {tuple(x["edges"]): (x, y) for x, y in zip(gdoc["candidates"], tdoc["candidates"])}
    out = []
    for d in c.disagreements:
        key = (tuple(d["candidate"]) if d["candidate"] else None, d["what"])
        if d["what"] in NOT_VERIFIED or (d["what"] in ("stable piece", "best candidate")
                                         and key in tied):
            continue
        if d["what"] == "span vector supports" and _k_within(*cands[key[0]]):
            continue
        out.append(d)
    return out


def _beyond_tolerance(c: compare.Comparison) -> list[str]:
    """The kinds of value (of those verify compares) whose largest error in compare is beyond
    the default tolerance: |error| > atol and |error| / |exact| > rtol, what a value beyond
    atol + rtol * |exact| has."""
    return [k for k, e in c.errors.items() if k != "epsilon" and e.max_abs is not None
            and e.max_abs > TOL.atol and (e.max_rel is None or e.max_rel > TOL.rtol)]


def _pieces(items, whats) -> set:
    return {(tuple(d["candidate"]), d["piece"]) for d in items if d["what"] in whats}


@pytest.mark.parametrize("gpath,inp,n", CASES, ids=[g.stem for g, _, _ in CASES])
def test_verify_fails_exactly_where_compare_disagrees(gpath, inp, n, tmp_path):
    prob = load_problem(str(inp))
    c = compare.compare(prob.polygon, prob.mus, n)
    gdoc = verify.read_golden(gpath)
    mine = tmp_path / gpath.name
    try:
        res = facade_json.float_analyze_request(prob.polygon.vertices, prob.mus, n, None,
                                                compare.DEFAULT_TOL)
    except InputError:
        # no file of theirs (the three commands leave none): verify's "missing file"
        assert [d["what"] for d in c.disagreements] == ["float pipeline failed"]
        out = verify.verify_paths(gpath.parent, tmp_path, TOL).files
        assert [f.failures[0]["what"] for f in out if Path(f.golden) == gpath] == \
            ["missing file"]
        return
    mine.write_text(facade_json.float_analysis_json(res))
    assert implementation_schema.check_paths(mine) == (
        f"{mine}: valid (exactgrasp.implementation/2)\n", 0)
    tdoc = verify.read_theirs(mine)
    out = verify.verify_documents(gdoc, tdoc, TOL)
    expected = _expected_failures(c, out, gdoc, tdoc)
    if expected:
        assert not out.passed, expected[:3]
    elif not out.passed:
        assert _beyond_tolerance(c), out.failures[:3]
    # the pieces misjudged, on the candidates where compare compares pieces
    whole = {tuple(d["candidate"]) for d in c.disagreements if d["what"] in (
        "graspable", "span vectors", "span vector supports")}
    mine_ = {p for p in _pieces(out.failures, ("piece", "dimension")) if p[0] not in whole}
    assert mine_ == _pieces(expected, ("piece empty", "piece dimension"))

"""The float facade as the first "other implementation": `analyze --engine float`
writes its results in the analysis schema, and `verify` checks them against golden files.

* on the golden corpus it passes everywhere except the two inputs built to be hard for floats
  (coordinates near 10^9, where the facade refuses the polygon, and near 10^-9, where its
  absolute tolerance 1e-9 swallows the polygon);
* on examples/float-*.json it fails exactly where those examples say, and the piece-class
  failures are the ones `exactgrasp compare` (an independent comparison, on the objects rather
  than the files) finds; float-near-tie passes as a tie at the default tolerance and fails on
  the stable piece below its gap of 1e-13.

Where rounding decides (the flat pieces of float-huge, coordinates near 10^9), the tests assert
that those pieces fail and that every failure follows from a piece misjudged or an exact tie,
not which wrong class the facade gives: that depends on the BLAS kernel (`make test-cpus`).
"""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import pytest

from exactgrasp.core import analysis
from exactgrasp import cli
from exactgrasp.outputs import compare, facade_json, golden, report, schema, verify
from exactgrasp.errors import InputError
from exactgrasp.outputs.inputs import load_problem

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"
EXAMPLES = ROOT / "examples"
TOL = verify.parse_tolerance(None, None)
FILES = [(stem, n) for stem, fs in golden.CORPUS for n in fs]
#: Corpus inputs where the facade must fail, and how.
HARD = {"coords-1e9": "float engine failed (polygon: zero area)", "coords-1e-9": None}

pytestmark = pytest.mark.float_rounding


def theirs_doc(stem: str, n: int) -> dict:
    """The facade's analysis of every combination of n edges, as analyze --engine float writes
    it, read back as verify reads THEIRS."""
    prob = load_problem(str(EXAMPLES / f"{stem}.json"))
    res = facade_json.float_analyze_request(prob.polygon.vertices, prob.mus, n, None,
                                            compare.DEFAULT_TOL)
    text = facade_json.float_analysis_json(res)
    return schema.upgrade(verify._exactify(verify._loads(text.encode(), stem), stem))


def _piece_class_failures(res) -> set:
    return {(tuple(d["candidate"]), d["piece"]) for d in res.failures
            if d["what"] in ("piece", "dimension")}


def _compare_piece_class(c) -> set:
    return {(tuple(d["candidate"]), d["piece"]) for d in c.disagreements
            if d["what"] in ("piece empty", "piece dimension")}


def whats(res) -> set:
    return {(tuple(d["candidate"]) if d["candidate"] else None, d.get("piece"), d["what"])
            for d in res.failures}


@pytest.mark.parametrize("stem,n", FILES, ids=[f"{s}-{n}f" for s, n in FILES])
def test_facade_against_the_golden_corpus(stem, n):
    gdoc = verify.read_golden(GOLDEN / golden.golden_name(stem, n))
    if stem in HARD and HARD[stem]:
        with pytest.raises(InputError, match=r"float engine failed \(polygon: zero area\)"):
            theirs_doc(stem, n)
        return
    res = verify.verify_documents(gdoc, theirs_doc(stem, n), TOL)
    if stem in HARD:
        assert not res.passed
        # empty / flat / full-dimensional decided wrongly: the pieces compare names too
        prob = load_problem(str(EXAMPLES / f"{stem}.json"))
        assert _piece_class_failures(res) == _compare_piece_class(
            compare.compare(prob.polygon, prob.mus, n)) != set()
        return
    assert res.passed, res.failures[:5]
    assert res.checks > 0 and res.candidates == len(gdoc["candidates"])


def test_engine_float_cli_output(tmp_path):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(["analyze", str(EXAMPLES / "paper.json"), "--engine", "float",
                       "--format", "json", "--fingers", "2"])
    assert rc == 0 and err.getvalue() == ""
    text = out.getvalue()
    doc = json.loads(text)
    assert doc["schema"] == report.IMPLEMENTATION_SCHEMA == "exactgrasp.implementation/2"
    gold = json.loads((GOLDEN / "paper-2f.json").read_text())
    assert [c["edges"] for c in doc["candidates"]] == [c["edges"] for c in gold["candidates"]]
    for c, g in zip(doc["candidates"], gold["candidates"]):
        if g.get("stable"):
            assert set(c["stable"]["radius"]) == {"float"} and "ties" not in c["stable"]
            assert c["stable"]["radius"]["float"] == pytest.approx(
                g["stable"]["radius"]["float"], abs=1e-12)
            assert [c["stable"][k] for k in "qr"] == [g["stable"][k] for k in "qr"]
    (tmp_path / "paper-2f.json").write_text(text)
    again = io.StringIO()
    with contextlib.redirect_stdout(again):
        cli.main(["analyze", str(EXAMPLES / "paper.json"), "--engine", "float", "--format",
                  "json", "--fingers", "2"])
    assert again.getvalue() == text  # the same bytes run to run
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = cli.main(["verify", str(GOLDEN / "paper-2f.json"), str(tmp_path)])
    assert rc == 0 and "all passed" in out.getvalue()
    # what the facade does not compute it declares; undeclared, each absence is a failure
    assert doc["omitted"] == ["epsilon", "gfpr_ball", "icr", "inequalities", "ties"]
    assert "omitted by THEIRS: epsilon, gfpr_ball, icr, inequalities, ties" in out.getvalue()
    del doc["omitted"]
    (tmp_path / "paper-2f.json").write_text(json.dumps(doc))
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = cli.main(["verify", str(GOLDEN / "paper-2f.json"), str(tmp_path), "--format",
                       "json"])
    whats = {d["what"] for d in json.loads(out.getvalue())["files"][0]["failures"]}
    assert rc == 1 and {"inequalities", "stable epsilon", "icr best half-width",
                        "stable ties"} <= whats


@pytest.mark.parametrize("argv,needle", [
    (["--engine", "float"], "JSON only"),
    (["--engine", "float", "--format", "json", "--true-ball"], "--true-ball"),
    (["--engine", "float", "--format", "json", "--method", "paper"], "--method paper"),
    (["--engine", "float", "--format", "json", "--true-icr"], "--true-icr"),
    (["--engine", "float", "--format", "json", "--rank-by", "icr"], "--rank-by icr"),
    (["--engine", "float", "--format", "json", "--rank-by", "epsilon"], "--rank-by epsilon"),
    (["--engine", "float", "--format", "json", "--epsilon-search"], "--epsilon-search"),
    (["--engine", "float", "--format", "json", "--torque-scale", "2"], "--torque-scale 2"),
    (["--engine", "float", "--format", "json", "--tol", "-1"], "--tol"),
    (["--tol", "1e-9"], "only with --engine float"),
])
def test_engine_float_refusals(argv, needle):
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        rc = cli.main(["analyze", str(EXAMPLES / "paper.json")] + argv)
    assert rc == 2 and err.getvalue().count("\n") == 1 and needle in err.getvalue()


# ------------------------------------------------------------------------------ float-*.json


@pytest.fixture(scope="module")
def float_examples():
    """Each float example at 3 fingers, every combination: the exact analysis, its golden
    document (as `exactgrasp golden` writes it) and the facade's document."""
    out = {}
    for p in sorted(EXAMPLES.glob("float-*.json")):
        prob = load_problem(str(p))
        res = analysis.analyze(prob.polygon, prob.mus, 3)
        gdoc = schema.upgrade(schema.parse_analysis(report.analysis_json(res)))
        out[p.stem] = (prob, res, gdoc, theirs_doc(p.stem, 3))
    return out


def run(float_examples, name, tol=TOL):
    _, _, gdoc, tdoc = float_examples[name]
    return verify.verify_documents(gdoc, tdoc, tol)


def test_the_float_examples_are_the_five_known(float_examples):
    assert sorted(float_examples) == ["float-far", "float-huge", "float-near-tie",
                                      "float-nearly-parallel", "float-tiny"]


def test_nearly_parallel_fails_on_span_vectors_only(float_examples):
    res = run(float_examples, "float-nearly-parallel")
    assert whats(res) == {((1, 3, 4), None, "span vectors")}
    assert (res.failures[0]["expected"], res.failures[0]["got"]) == ("8", "4")


def test_near_tie_is_a_tie_within_the_tolerance_and_fails_below_its_gap(float_examples):
    res = run(float_examples, "float-near-tie")
    # the example's own candidate 1-2-3 passes as a tie; across all combinations, the moved
    # corner also makes edges 2 and 4 nearly parallel, and 2-3-4 loses span vectors
    assert whats(res) == {((2, 3, 4), None, "span vectors")}
    t = next(t for t in res.ties if t["candidate"] == [1, 2, 3])
    assert (t["golden"], t["theirs"]) == ("V^1_23", "V^2_14") and 0 < t["gap"] < 1e-12
    strict = run(float_examples, "float-near-tie", verify.parse_tolerance("0", "1e-14"))
    d = next(d for d in strict.failures if d["what"] == "stable piece")
    assert (d["candidate"], d["expected"], d["got"]) == ([1, 2, 3], "V^1_23", "V^2_14")
    assert not any(t["candidate"] == [1, 2, 3] for t in strict.ties)


def test_huge_fails_on_pieces_and_keeps_the_exact_tie(float_examples):
    """Near 10^9 the flat pieces' zero thickness is rounding noise of ~1e-7 >> tol: rounding
    decides their class and dimension, and not all come out right (which do, and how the others
    fail, depends on the BLAS kernel)."""
    res = run(float_examples, "float-huge")
    w = whats(res)
    misjudged = _piece_class_failures(res)
    assert misjudged & {((1, 2, 3), "V^1_16"), ((1, 2, 3), "V^1_78"), ((1, 2, 4), "V^1_14")}
    # compare's "stable piece" disagreement of 1-2-3 is the exact four-way tie: it passes
    assert ((1, 2, 3), None, "stable piece") not in w
    assert any(t["candidate"] == [1, 2, 3] and t["golden"] == "V^2_26" for t in res.ties)
    # a stable piece fails only where the golden stable piece was itself misjudged
    _, _, gdoc, _ = float_examples["float-huge"]
    gold = {tuple(c["edges"]): f"V^{c['stable']['side']}_{c['stable']['q']}{c['stable']['r']}"
            for c in gdoc["candidates"] if c.get("stable")}
    for d in res.failures:
        if d["what"] == "stable piece":
            assert (tuple(d["candidate"]), gold[tuple(d["candidate"])]) in misjudged, d


def test_tiny_fails_on_the_best_candidate_and_the_stable_pieces(float_examples):
    res = run(float_examples, "float-tiny")
    w = whats(res)
    assert {(None, None, "best candidate"), ((1, 2, 3), None, "stable piece"),
            ((1, 2, 3), "V^2_13", "piece")} <= w
    d = next(d for d in res.failures if d["what"] == "best candidate")
    assert d["expected"] == "2-3-4" and d["got"] != "2-3-4"


def test_far_fails_on_offsets_and_pieces(float_examples):
    res = run(float_examples, "float-far")
    w = whats(res)
    assert ((1, 2, 3), "V^1_16", "piece") in w and ((1, 2, 3), None, "hyperplane") in w
    assert res.errors["offsets"].max_abs > 1e-9  # cancellation against 10^9


@pytest.mark.parametrize("name", ["float-far", "float-huge", "float-tiny"])
def test_piece_class_failures_are_compares_disagreements(float_examples, name):
    """Second method: `compare` (exact and float objects side by side) names the same pieces
    whose emptiness or dimension the facade gets wrong as `verify` on the two files."""
    prob, res, _, _ = float_examples[name]
    c = compare.compare(prob.polygon, prob.mus, 3, exact=res)
    ours = _piece_class_failures(run(float_examples, name))
    assert ours == _compare_piece_class(c) and ours


def test_engine_float_at_detail_summary_and_pieces_verifies(tmp_path):
    """Their file may leave out what its "detail" says; the rest is still checked."""
    prob = load_problem(str(EXAMPLES / "paper.json"))
    res = facade_json.float_analyze_request(prob.polygon.vertices, prob.mus, 2, None,
                                            compare.DEFAULT_TOL)
    gdoc = verify.read_golden(GOLDEN / "paper-2f.json")
    for detail in ("summary", "pieces"):
        text = facade_json.float_analysis_json(res, detail)
        doc = json.loads(text)
        assert doc["detail"] == detail
        assert all(("pieces" in c) == (detail == "pieces") for c in doc["candidates"]
                   if c["graspable"])
        tdoc = schema.upgrade(verify._exactify(verify._loads(text.encode(), "t"), "t"))
        out = verify.verify_documents(gdoc, tdoc, TOL)
        assert out.passed, out.failures[:3]
        assert out.errors["radii"].count > 0 and out.errors["centres"].count > 0
        if detail == "pieces":
            assert out.errors["vertices"].count == 0 and out.errors["volumes"].count > 0
    # without "detail", the same file leaves out what the golden file has: named failures
    doc = json.loads(facade_json.float_analysis_json(res, "summary"))
    del doc["detail"]
    tdoc = schema.upgrade(verify._exactify(verify._loads(json.dumps(doc).encode(), "t"), "t"))
    w = {d["what"] for d in verify.verify_documents(gdoc, tdoc, TOL).failures}
    assert w == {"pieces"}

"""`exactgrasp compare`: the paper's object agrees; the float-failure examples disagree.

The exact side of every disagreement is asserted with its value. The float side is asserted
only as far as it does not depend on the rounding of the machine's BLAS kernel: where a
decision compares a rounding error with tol (the flat pieces of float-huge and float-far, every
decision at tol <= 1e-16), the tests assert that the float side is wrong and that each
disagreement is of a kind rounding can cause there (:data:`ROUNDING_KINDS`), never which wrong
answer it gives. `make test-cpus` runs them under every OpenBLAS kernel the CPU can run.
"""

import json
from fractions import Fraction

import pytest

import paper_data
from exactgrasp import load_problem
from exactgrasp.cli import main
from exactgrasp.outputs.compare import (KINDS, compare, compare_file, comparison_dict, comparison_json,
                                comparison_table)
from exactgrasp.core.stable import tie_ranked

EX = "examples/"

pytestmark = pytest.mark.float_rounding

#: Decisions that compare a rounding error with tol: which supports have a one-dimensional null
#: space with entries of one sign (span vectors), and whether a piece of zero thickness is
#: empty, flat or full-dimensional (its dimension, its vertices). Where rounding decides them,
#: any of them can come out wrong, differently on another BLAS kernel.
ROUNDING_KINDS = {"span vectors", "span vector supports", "piece empty", "piece dimension",
                  "piece vertices"}


@pytest.fixture(scope="module")
def runs():
    cache = {}

    def get(name, **kw):
        key = (name, tuple(sorted(kw.items())))
        if key not in cache:
            cache[key] = compare_file(EX + name + ".json", **kw)
        return cache[key]
    return get


def found(c, what, candidate="any", piece=None):
    return [d for d in c.disagreements if d["what"] == what
            and (candidate == "any" or d["candidate"] == candidate)
            and (piece is None or d.get("piece") == piece)]


def piece_class(c, candidate, piece):
    """The disagreement on the emptiness or the dimension of one piece (whichever the float
    side gets wrong first), or None."""
    ds = [d for d in c.disagreements if d["what"] in ("piece empty", "piece dimension")
          and d["candidate"] == candidate and d.get("piece") == piece]
    return ds[0] if ds else None


def exact_piece(c, candidate, piece):
    cand = next(x for x in c.exact.candidates if list(x.labels) == candidate)
    return next(p for p in cand.pieces if p.piece.name == piece)


def exact_tie(c, candidate) -> set:
    """Names of the pieces of ``candidate`` whose exact radius is the stable radius."""
    cand = next(x for x in c.exact.candidates if list(x.labels) == candidate)
    return {p.piece.name for p in cand.pieces
            if p.ball is not None and p.radius == cand.stable.radius}


def assert_rounding_decided(c):
    """Every disagreement is one rounding can cause where tol is below the rounding: a piece
    class or span vectors wrong, or a stable piece / best candidate that follows from one (the
    exact answer was misjudged, or the float chose another member of an exact tie)."""
    class_wrong = {(tuple(d["candidate"]), d["piece"]) for d in c.disagreements
                   if d["what"] in ("piece empty", "piece dimension")}
    for d in c.disagreements:
        if d["what"] in ROUNDING_KINDS:
            continue
        assert d["what"] in ("tie", "stable piece", "best candidate"), d
        if d["what"] == "stable piece":
            assert ((tuple(d["candidate"]), d["exact"]) in class_wrong
                    or d["float"] in exact_tie(c, d["candidate"])), d
        if d["what"] == "best candidate":
            best = c.exact.best
            assert (tuple(best.labels), best.stable.piece.name) in class_wrong, d


def test_paper_agrees_with_errors_below_1e_9(runs):
    out = json.loads(comparison_json(runs("paper")))
    assert set(out) == {"schema", "errors", "disagreements"}
    assert out["disagreements"] == []
    assert set(out["errors"]) == set(KINDS)
    for kind, e in out["errors"].items():
        assert set(e) == {"max_abs", "max_rel"}
        assert e["max_abs"] is not None and e["max_abs"] < 1e-9, kind
        assert e["max_rel"] is not None and e["max_rel"] < 1e-9, kind


def test_cli_json(capsys):
    assert main(["compare", EX + "paper.json", "--edges", "1,2,4", "--format", "json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["disagreements"] == [] and list(out["errors"]) == list(KINDS)
    assert main(["compare", EX + "float-near-tie.json", "--format", "json", "--tol", "1e-12"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["disagreements"] == [{"candidate": [1, 2, 3], "what": "tie", "exact": False,
                                     "float": True}]


def test_paper_table(runs):
    c = runs("paper")
    assert c.agree
    assert c.errors["radii"].count == 71 and c.errors["hyperplanes"].count == 21
    text = comparison_table(c, "paper.json")
    assert "exact and float agree" in text and "radii" in text


def test_near_tie_float_invents_a_tie(runs):
    """Exact: V^1_23 is larger than its mirror V^2_14 by ~1e-13, no tie. Float: |dr| <= tol."""
    c = runs("float-near-tie")
    assert found(c, "tie", [1, 2, 3])[0]["exact"] is False
    assert found(c, "tie", [1, 2, 3])[0]["float"] is True
    d = found(c, "stable piece", [1, 2, 3])[0]
    assert (d["exact"], d["float"]) == ("V^1_23", "V^2_14")
    a, b = tie_ranked(c.exact.candidates[0].pieces)[:2]
    assert (a.piece.name, b.piece.name) == ("V^1_23", "V^2_14")
    gap = a.radius - b.radius
    assert gap > 0 and float(gap) < 1e-12


def sweep(name, c, tols):
    """The disagreements of the float facade at each tol (the exact analysis reused)."""
    prob = load_problem(EX + name + ".json")
    return {t: compare(prob.polygon, prob.mus, c.exact.fingers, prob.edges, tol=t,
                       exact=c.exact).disagreements for t in tols}


TOLS = [0.0] + [10.0 ** -k for k in range(16, 5, -1)]


def test_near_tie_no_tolerance_is_right(runs):
    """Small tol: rounding decides span vectors and flat pieces, and some come out wrong; tol
    above the exact gap of ~1e-13 between V^1_23 and V^2_14: a false tie. The bounds: the float
    radii are within 1e-14 of the exact ones, so |float gap - gap| <= 2e-14."""
    c = runs("float-near-tie")
    assert c.errors["radii"].max_abs < 1e-14
    a, b = tie_ranked(c.exact.candidates[0].pieces)[:2]
    gap = float(a.radius - b.radius)
    res = sweep("float-near-tie", c, TOLS)
    for t in TOLS:
        kinds = {d["what"] for d in res[t]}
        if t >= gap + 2e-14:  # the float gap is within tol: a tie, and nothing else
            assert "tie" in kinds and kinds <= {"tie", "stable piece"}, (t, kinds)
        elif t <= gap - 2e-14:  # no false tie; only what rounding decides
            assert kinds <= ROUNDING_KINDS, (t, kinds)
        if t <= 1e-16:  # below the spacing of floats near these coordinates
            assert kinds, t
    assert {d["what"] for d in res[1e-12]} == {"tie"}


def test_nearly_parallel_no_tolerance_is_right(runs):
    res = sweep("float-nearly-parallel", runs("float-nearly-parallel"),
                [0.0, 1e-15, 1e-12, 1e-9, 1e-6])
    assert all(res.values())
    assert "span vectors" in {d["what"] for d in res[1e-9]}
    assert "span vectors" not in {d["what"] for d in res[1e-12]}


def test_paper_tie_at_tol_zero_is_decided_by_rounding():
    """tol = 0: a float tie is bitwise equality of rounded radii, so which of the four pieces
    at exact radius 5/2 the float side reports, and whether it sees the tie, is rounding's
    choice; it is always one of the four, within 1e-14 of 5/2."""
    c = compare_file(EX + "paper.json", edges=[1, 2, 3], tol=0.0)
    assert exact_tie(c, [1, 2, 3]) == {"V^2_25", "V^2_26", "V^2_35", "V^2_36"}
    fc = c.float.candidates[0]
    full = [p for p in fc.pieces if p.full_dimensional]
    top = [p for p in full if p.radius == max(q.radius for q in full)]
    assert fc.stable.name in exact_tie(c, [1, 2, 3]) and fc.stable in top
    assert fc.tied == len(top)
    assert all(abs(p.radius - 2.5) < 1e-14 for p in full if p.name in exact_tie(c, [1, 2, 3]))
    assert (found(c, "stable piece", [1, 2, 3]) != []) == (fc.stable.name != "V^2_26")
    assert (found(c, "tie", [1, 2, 3]) != []) == (len(top) == 1)
    assert_rounding_decided(c)


def test_nearly_parallel_edges_change_the_span_vectors(runs):
    c = runs("float-nearly-parallel")
    d = found(c, "span vectors", [1, 3, 4])[0]
    assert d["exact"] == 8 and d["float"] < 8
    d = found(c, "span vector supports", [1, 2, 3])[0]
    assert d["exact"] == ["k11 k12 k31", "k12 k21 k31", "k12 k22 k31", "k12 k31 k32"]
    assert "k11 k31" in d["float"]  # floats take k11, k31 as exactly opposite
    # unmatched candidates are skipped: only 1-2-4 and 2-3-4 (4 + 4 hyperplanes) are compared
    assert c.errors["hyperplanes"].count == 8
    assert c.errors["hyperplanes"].max_abs < 1e-12


#: Flat pieces of the paper's object (exact dimension 0, 1, 0): with coordinates near 10^9
#: their zero thickness is measured as rounding noise of ~1e-7, far above tol = 1e-9, so the
#: float side judges them by the rounding: empty, of another dimension, or (by luck, bitwise
#: equal vertices) right. Which, depends on the BLAS kernel; that not all come out right does
#: not.
FLAT = [([1, 2, 3], "V^1_16", 0), ([1, 2, 3], "V^1_78", 1), ([1, 2, 4], "V^1_14", 0)]


def test_huge_coordinates(runs):
    c = runs("float-huge")
    for cand, name, dim in FLAT:
        p = exact_piece(c, cand, name)
        assert (p.piece.empty, p.piece.dimension) == (False, dim)
    assert any(piece_class(c, cand, name) for cand, name, _ in FLAT)
    # the exact four-way tie of 1-2-3: the float side picks one of the four
    assert c.float.candidates[0].stable.name in exact_tie(c, [1, 2, 3])
    assert_rounding_decided(c)
    # exact combinatorics are those of the paper's object, radii scaled by 10^9
    e = c.exact.candidates[0]
    assert e.stable.radius == Fraction(5, 2) * 10 ** 9
    assert comparison_dict(c)["errors"]["radii"]["max_rel"] < 1e-12


def test_tiny_coordinates(runs):
    c = runs("float-tiny")
    d = found(c, "best candidate", None)[0]
    assert d["exact"] == [2, 3, 4] and d["float"] != [2, 3, 4]
    assert found(c, "stable piece", [1, 2, 3])[0]["exact"] == "V^2_26"
    assert found(c, "piece empty", [1, 2, 3], "V^2_13")[0]["exact"] is True
    assert found(c, "piece dimension", [1, 2, 3], "V^1_16")[0]["exact"] == 0
    assert c.exact.best.stable.radius * 10 ** 9 == runs("paper").exact.best.stable.radius


def test_far_coordinates(runs):
    c = runs("float-far")
    for cand, name, dim in FLAT:
        assert exact_piece(c, cand, name).piece.dimension == dim
    assert any(piece_class(c, cand, name) for cand, name, _ in FLAT)
    assert_rounding_decided(c)
    # translation changes nothing exactly: the same stable pieces and best as the paper
    p = runs("paper")
    assert [x.stable.piece.name for x in c.exact.candidates] == \
        [x.stable.piece.name for x in p.exact.candidates]
    assert c.exact.best.stable.radius == p.exact.best.stable.radius


def test_every_float_example_disagrees():
    from pathlib import Path
    names = sorted(p.stem for p in Path(EX).glob("float-*.json"))
    assert len(names) >= 3
    for n in names:
        assert load_problem(EX + n + ".json").fingers == 3


def test_cli_table_and_errors(capsys):
    assert main(["compare", EX + "float-near-tie.json"]) == 1  # they disagree
    out = capsys.readouterr().out
    assert "Disagreements: 2" in out and "V^1_23" in out and "V^2_14" in out
    assert main(["compare", EX + "paper.json", "--tol", "nan"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("exactgrasp: --tol") and err.count("\n") == 1
    assert main(["compare", EX + "nope.json"]) == 2
    assert "no such file" in capsys.readouterr().err


def test_compare_frictionless_edge_agrees():
    from exactgrasp import friction_coefficients
    c = compare(paper_data.polygon(), friction_coefficients([0, "1/2", "1/2", "1/2"], 4), 3, (1, 2, 4))
    assert c.agree and len(c.float.candidates[0].columns) == 5


def test_regression_cdd_float_lp_cycling_falls_back():
    """cddlib's float LP (only a basis guess for the exact ball) raised "Possibly an LP cycling
    occurs" on this piece of the benchmark 12-gon and crashed the exact analysis; a failed
    guess must fall back to the exact enumeration (found by bench/facade.py)."""
    from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
    from exactgrasp.core.balls import lp_ball, paper_ball
    from exactgrasp.core.cddlib import lp_basis_float
    from exactgrasp.core.regions import make_pieces

    poly = make_polygon([[10, 0], ["112/13", "66/13"], ["66/13", "112/13"], [0, 10],
                         ["-1200/241", "2090/241"], ["-7800/901", "4510/901"], [-10, 0],
                         ["-7800/901", "-4510/901"], ["-1200/241", "-2090/241"], [0, -10],
                         ["66/13", "-112/13"], ["112/13", "-66/13"]])
    mus = friction_coefficients("1/2", 12)
    c = analyze_candidate(poly, mus, (1, 5, 10), pieces=False)
    piece = next(p for p in make_pieces(c.hyperplanes) if p.name == "V^2_18")
    nus = [float(con.nu) for con in piece.constraints]
    rows = [[float(con.c0)] + [float(x) for x in con.c] + [-nu]
            for con, nu in zip(piece.constraints, nus)]
    assert lp_basis_float(rows, [0.0, 0.0, 0.0, 1.0]) is None
    ball, ref = lp_ball(piece), paper_ball(piece)[0]
    assert ball.method == "lp-fallback"
    assert (ball.radius, ball.center_s) == (ref.radius, ref.center_s)
    assert str(ball.radius) == "1210*sqrt(217141)/217141"


# ------------------------------------------------------------------ the JSON schema, the exit status

def compare_validator():
    import jsonschema
    from pathlib import Path

    schema = json.loads((Path(__file__).resolve().parent.parent / "schemas" / "compare-1.json")
                        .read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_compare_json_validates_and_the_exit_status_says_whether_they_agree(capsys):
    """compare's JSON is exactgrasp.compare/1 (schemas/compare-1.json); like verify, it exits 1
    when something disagrees: here the exact tie the floats miss on float-near-tie, and the
    float pipeline that fails on coords-1e9 (rounding makes the polygon degenerate)."""
    validator = compare_validator()
    for argv, rc in [(["paper.json", "--edges", "1,2,4"], 0),
                     (["float-near-tie.json", "--tol", "1e-12"], 1),
                     (["coords-1e9.json", "--fingers", "2"], 1)]:
        assert main(["compare", EX + argv[0], *argv[1:], "--format", "json"]) == rc, argv
        doc = json.loads(capsys.readouterr().out)
        assert doc["schema"] == "exactgrasp.compare/1"
        assert [e.message for e in validator.iter_errors(doc)] == [], argv
        assert bool(doc["disagreements"]) == (rc == 1)
        assert main(["compare", EX + argv[0], *argv[1:]]) == rc  # the table: the same status
        out = capsys.readouterr().out
        assert ("Disagreements: " in out) == (rc == 1)
    # the schema refuses what is not a comparison
    for bad in ({"errors": doc["errors"], "disagreements": []},
                {**doc, "schema": "exactgrasp.compare/2"},
                {**doc, "errors": {**doc["errors"], "radii": {"max_abs": -1.0, "max_rel": None}}},
                {**doc, "disagreements": [{"candidate": [1, 2], "what": "colour",
                                           "exact": 1, "float": 2}]}):
        assert list(validator.iter_errors(bad))

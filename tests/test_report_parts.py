"""Direct tests of exactgrasp.outputs.report's parts (test_report.py runs the command): the row
builders of the human tables and the pieces of the JSON document, on the paper's candidate 1-2-4.

Expected values are the paper's (section 5: eq. 56's span vectors, eqs. 58-61's hyperplanes,
eq. 63's vertex count, eq. 66's radius and volume), the unit normals derived by hand ((0, 1, 1)/
sqrt 2 twice, (4, 3, 5) and (4, 5, 3) over 5 sqrt 2, as test_paper derives them in sympy), and
values recomputed here from the input (edge lengths, contact points r_0i + l_i t_i, eq. 9).
"""

from __future__ import annotations

import json
import math
from fractions import Fraction

import pytest

import paper_data
from exactgrasp.core.numbers import sqrt
from exactgrasp.errors import LimitError
from exactgrasp.outputs import report
from exactgrasp.outputs.expression import parse_exact

F = Fraction
PRINTED = F(5, 10000)  # the paper prints 3 decimals


@pytest.fixture(scope="module")
def c124():
    return paper_data.candidate((1, 2, 4))


def _exact_list(text):
    return [parse_exact(x) for x in text.strip("[]()").split(", ")]


# ------------------------------------------------------------------------------ table rows

def test_hyperplane_rows_are_eqs_58_to_61(c124):
    s2 = sqrt(2)
    normals = [(0, 1 / s2, 1 / s2), (0, 1 / s2, 1 / s2),
               (F(4) / (5 * s2), F(3) / (5 * s2), F(5) / (5 * s2)),
               (F(4) / (5 * s2), F(5) / (5 * s2), F(3) / (5 * s2))]
    printed_offsets = ["-6.010", "-2.475", "-5.303", "-4.313"]  # eqs. 58-61
    rows = report.hyperplane_rows(c124)
    assert [r[0] for r in rows] == ["P1", "P2", "P3", "P4"]
    for row, n, off in zip(rows, normals, printed_offsets):
        label, n_dec, off_dec, n_exact, off_exact = row
        assert _exact_list(n_exact) == list(n)
        assert n_dec == "[" + " ".join(f"{float(x):.3f}" for x in n) + "]"
        assert off_dec == off
        assert abs(float(parse_exact(off_exact)) - float(off)) <= PRINTED


def test_stable_rows_radius_volume_and_contact_points(c124):
    rows = {r[0]: r[1:] for r in report.stable_rows(c124)}
    assert parse_exact(rows["radius"][1]) == 5 * sqrt(2) / 4 and rows["radius"][0] == "1.768"
    assert parse_exact(rows["volume"][1]) == F(1075, 8) and rows["volume"][0] == "134.375"
    l = c124.stable.ball.center_l
    # the paper's stable centre of V^2_12, (5/2, 3, 3) (section 5, by hand in test_stable)
    assert list(l) == [F(5, 2), 3, 3]
    assert _exact_list(rows["finger positions l"][1]) == list(l)
    V = paper_data.VERTICES
    for k, label in enumerate((1, 2, 4)):
        a, b = V[label - 1], V[label % len(V)]
        length = sqrt((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2)
        point = [a[i] + l[k] * (b[i] - a[i]) / length for i in (0, 1)]  # eq. 9
        dec_text, exact_text = rows[f"contact on edge {label}"]
        assert _exact_list(exact_text) == point
        assert dec_text == "(" + ", ".join(f"{float(x):.3f}" for x in point) + ")"
    assert "epsilon (Ferrari-Canny)" in rows


def test_piece_rows_of_the_stable_piece(c124):
    (row,) = report.piece_rows([c124.stable])
    name, vertices, r_dec, w_dec, v_dec, centre_dec, r_exact, v_exact = row
    assert name == "V^2_12" and vertices == "10"  # eq. 63 announces 10 vertices
    assert (r_dec, v_dec) == ("1.768", "134.375")  # eq. 66
    r, w = parse_exact(r_exact), float(w_dec)
    assert r == 5 * sqrt(2) / 4 and parse_exact(v_exact) == F(1075, 8)
    # the largest cube of V^2_12: w = 5/4, the slab 7/2 <= l_2 + l_4 <= 17/2 (by hand in
    # test_icr); it lies in the piece, so within its ball, and beats the ball's own cube r/sqrt 3
    assert w_dec == "1.250"
    assert float(r) / math.sqrt(3) < w <= float(r)
    assert centre_dec == "(" + ", ".join(f"{float(x):.3f}" for x in
                                         c124.stable.ball.center_l) + ")"


# ------------------------------------------------------------------------------ JSON pieces

def test_num_objects():
    assert report.num(F(1, 2)) == {"exact": "1/2", "float": 0.5}
    x = 5 * sqrt(2) / 4
    assert report.num(x) == {"exact": "5*sqrt(2)/4", "float": float(x)}
    assert parse_exact(report.num(x)["exact"]) == x
    with pytest.raises(TypeError):
        report.num(0.5)
    with pytest.raises(LimitError, match="range of a double"):
        report.num(F(10 ** 400))


def test_candidate_dict_span_vectors_are_eq_56(c124):
    d = report.candidate_dict(c124)
    assert d["edges"] == [1, 2, 4] and d["graspable"] is True
    assert [parse_exact(x["exact"]) for x in d["lengths"]] == [5, 11, 6]
    assert [e["name"] for e in d["cone_edges"]] == ["k11", "k12", "k21", "k22", "k41", "k42"]
    # eq. 56: rows k11 k12 k21 k22 k41 k42, columns h_11 ... h_14
    printed = [[0, 0, .707, 0, .707, 0], [0, 0, 0, .707, 0, .707],
               [.566, 0, .424, 0, 0, .707], [0, .566, .707, 0, 0, .424]]
    names = ["k11", "k12", "k21", "k22", "k41", "k42"]
    for j, (sv, col) in enumerate(zip(d["span_vectors"], printed), 1):
        assert sv["label"] == j
        assert sv["support"] == [n for n, x in zip(names, col) if x]
        assert all(abs(float(parse_exact(k["exact"])) - x) <= PRINTED
                   for k, x in zip(sv["k"], col))
    s = d["stable"]
    assert (s["q"], s["r"], s["side"]) == (1, 2, 2) and s["ties"] == []
    assert parse_exact(s["radius"]["exact"]) == 5 * sqrt(2) / 4
    assert len(d["pieces"]) == 2 * math.comb(4, 2)
    assert sum(p["full_dimensional"] for p in d["pieces"]) == sum(
        p.piece.full_dimensional for p in c124.pieces)


def test_candidate_dict_of_a_candidate_that_is_not_graspable():
    from exactgrasp import analyze
    from exactgrasp.outputs.inputs import load_problem

    prob = load_problem(str(paper_data.PATH.parent / "triangle.json"))
    c = next(c for c in analyze(prob.polygon, prob.mus, 2).candidates if not c.graspable)
    assert report.candidate_dict(c) == {"edges": list(c.labels), "graspable": False}


def test_analysis_dict_top_level_and_details():
    a = paper_data.analysis()
    d = report.analysis_dict(a)
    assert d["schema"] == report.SCHEMA == "exactgrasp.analysis/2"
    assert [[x["float"] for x in v] for v in d["input"]["vertices"]] == [
        [float(x) for x in v] for v in paper_data.VERTICES]
    assert [parse_exact(m["exact"]) for m in d["input"]["mu"]] == [paper_data.MU] * 4
    V = paper_data.VERTICES
    lengths = [sqrt((V[(i + 1) % 4][0] - V[i][0]) ** 2 + (V[(i + 1) % 4][1] - V[i][1]) ** 2)
               for i in range(4)]
    assert [parse_exact(e["length"]["exact"]) for e in d["edges"]] == lengths
    assert d["best"]["edges"] == [2, 3, 4] and d["best"]["rank_by"] == "ball"
    assert "detail" not in d
    lean = report.analysis_dict(a, detail="pieces")
    assert lean["detail"] == "pieces"
    assert all("vertices" not in p for c in lean["candidates"] for p in c.get("pieces", []))
    assert sum(len(c.get("pieces", [])) for c in lean["candidates"]) == sum(
        len(c.pieces) for c in a.candidates) > 0  # the pieces are there, without vertices
    summary = report.analysis_dict(a, detail="summary")
    assert all("pieces" not in c for c in summary["candidates"])
    assert "best" not in report.analysis_dict(a, pieces=False)
    with pytest.raises(ValueError, match="detail"):
        report.analysis_dict(a, detail="some")


def test_dumps_layout_and_round_trip():
    obj = {"a": [1, 2], "b": {"c": report.num(F(1, 2))}, "d": [{"x": 1}]}
    assert report.dumps(obj) == ('{\n "a": [1, 2],\n "b": {\n  "c": {"exact": "1/2", '
                                 '"float": 0.5}\n },\n "d": [\n  {\n   "x": 1\n  }\n ]\n}')
    assert json.loads(report.dumps(obj)) == json.loads(json.dumps(obj))
    a = paper_data.analysis()
    assert json.loads(report.analysis_json(a)) == json.loads(json.dumps(report.analysis_dict(a)))

"""`exactgrasp paper`: every number of the paper's section 5 beside the exact value, with pinned
verdicts. The five disagreements are re-derived here independently (sympy from the physics,
plane intersections by hand, lrs and scipy volumes).
"""

from __future__ import annotations

import itertools
import json
import math
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest
import sympy
from scipy.spatial import ConvexHull

import oracles
import paper_data
from exactgrasp import cli
from exactgrasp.outputs import paper
from exactgrasp.core.numbers import Radical

F = Fraction

KEYS = {"quantity", "equation", "paper", "exact", "float", "verdict"}

# the only rows that differ: (quantity, paper, exact, difference)
DIFFERS = [
    ("P_4 normal", "[0.506, 0.707, 0.424]", "[2*sqrt(2)/5, sqrt(2)/2, 3*sqrt(2)/10]", "+0.0597"),
    ("V^2_34: vertex", "[0.000, 6.098, 0.000]", "[0, 61/10, 0]", "+0.0020"),
    ("V^2_34: vertex", "[5.000, 2.099, 0.000]", "[5, 21/10, 0]", "+0.0010"),
    ("V^2_14: volume", "94.833", "6069/64", "-0.0049"),
    ("V^1_23: volume", "99.532", "35837/360", "+0.0152"),
]

# every quantity, in order (57 rows)
QUANTITIES = (
    [f"r_0{i}" for i in range(1, 5)] + [f"t_{i}" for i in range(1, 5)]
    + [f"L_{i}" for i in range(1, 5)] + [f"e_{i}{c}" for i in range(1, 5) for c in (1, 2)]
    + ["graspable candidates of 3 edges", "span vectors of 1-2-4"]
    + [f"h_1{j} (column {j} of k)" for j in range(1, 5)]
    + [f"P_{j} {w}" for j in range(1, 5) for w in ("normal", "offset")]
    + ["V^1_12 is empty", "V^2_12: number of vertices"] + ["V^2_12: vertex"] * 5
    + ["V^2_34: number of vertices"] + ["V^2_34: vertex"] * 8
    + [f"{v}: {w}" for v in ("V^2_12", "V^2_14", "V^1_23") for w in ("inscribed radius", "volume")]
    + ["Stable GFPR of 1-2-4"])


@pytest.fixture(scope="module")
def rows():
    return paper.paper_rows()


def test_rows_shape_and_every_verdict(rows):
    assert [r["quantity"] for r in rows] == QUANTITIES
    for r in rows:
        assert KEYS <= set(r) <= KEYS | {"difference", "note"}
        assert r["verdict"] in ("agrees", "differs")
        assert ("difference" in r) == (r["verdict"] == "differs")
    got = [(r["quantity"], r["paper"], r["exact"], r["difference"]) for r in rows
           if r["verdict"] == "differs"]
    assert got == DIFFERS
    assert sum(r["verdict"] == "agrees" for r in rows) == 52


def test_exact_strings_parse_and_match_the_floats(rows):
    for r in rows:
        if r["float"] is None:
            assert r["quantity"] in ("V^1_12 is empty", "Stable GFPR of 1-2-4")
            continue
        text = r["exact"]
        parts = text[1:-1].split(", ") if text.startswith("[") else [text]
        floats = r["float"] if isinstance(r["float"], list) else [r["float"]]
        assert len(parts) == len(floats)
        for p, f in zip(parts, floats):
            assert math.isclose(float(sympy.sympify(p)), f, rel_tol=1e-15, abs_tol=1e-15)


def test_agreement_is_decided_exactly(rows):
    """Recompute each verdict from the exact strings with sympy: |exact - printed| <= 0.0005."""
    for r in rows:
        if r["float"] is None:
            continue
        ex = r["exact"][1:-1].split(", ") if r["exact"].startswith("[") else [r["exact"]]
        pr = r["paper"][1:-1].split(", ") if r["paper"].startswith("[") else [r["paper"]]
        worst = max(abs(sympy.sympify(e) - sympy.Rational(p)) for e, p in zip(ex, pr))
        ok = bool(sympy.Rational(5, 10000) - worst >= 0)
        assert ok == (r["verdict"] == "agrees"), r


def test_selected_agreeing_rows(rows):
    by = {}
    for r in rows:
        by.setdefault(r["quantity"], []).append(r)
    assert by["V^2_12: inscribed radius"][0]["exact"] == "5*sqrt(2)/4"
    assert by["V^2_14: inscribed radius"][0]["exact"] == "-48/41 + 80*sqrt(2)/41"
    assert by["V^1_23: inscribed radius"][0]["exact"] == "-81/46 + 54*sqrt(2)/23"
    assert by["V^2_12: volume"][0]["exact"] == "1075/8"
    assert by["V^1_12 is empty"][0]["exact"] == "empty"
    assert by["Stable GFPR of 1-2-4"][0]["exact"] == "V^2_12"
    assert by["P_4 offset"][0]["exact"] == "-61*sqrt(2)/20"
    assert by["P_1 normal"][0]["note"] == "matched to exactgrasp P1"
    assert [r["note"] for r in rows if r["quantity"].startswith("P_") and "note" in r] == [
        f"matched to exactgrasp P{j}" for j in range(1, 5)]  # the identity mapping
    assert by["h_14 (column 4 of k)"][0]["note"] == "support k12 k21 k42"


def test_vertex_rows_match_distinct_exact_vertices(rows):
    """Each printed vertex is compared with the nearest exact vertex; the matches are distinct
    vertices of the piece (so the unfolding of eq. (64) is a bijection onto the 8 vertices)."""
    P = {p.piece.key: p.piece for p in paper_data.candidate((1, 2, 4)).pieces}
    for label, key, count in [("V^2_12", (1, 2, 2), 5), ("V^2_34", (3, 4, 2), 8)]:
        got = [tuple(Radical(x) for x in r["exact"][1:-1].split(", "))
               for r in rows if r["quantity"] == f"{label}: vertex"]
        assert len(got) == len(set(got)) == count
        assert set(got) <= set(P[key].vertices_l)
    assert len(P[(3, 4, 2)].vertices_l) == 8


def test_reading_of_eq_64():
    """The 6 x 4 matrix of eq. (64) read as paper.py does (rows 1-3 = vertices 1-4, rows 4-6 =
    vertices 5-8) lands within 0.002 of the 8 distinct exact vertices; two other readings do
    not give vertices of the piece."""
    M = [[F(x) for x in row] for row in paper._V34_PRINTED]
    verts = {p.piece.key: p.piece for p in paper_data.candidate((1, 2, 4)).pieces}[
        (3, 4, 2)].vertices_l

    def nearest(pt):
        return min(verts, key=lambda v: max(abs(a - b) for a, b in zip(v, pt)))

    def dist(pt):
        return max(abs(a - b) for a, b in zip(nearest(pt), pt))
    chosen = [(M[0][c], M[1][c], M[2][c]) for c in range(4)] + \
             [(M[3][c], M[4][c], M[5][c]) for c in range(4)]
    assert [tuple(map(str, p)) for p in paper._unfold64()] == [
        tuple(f"{float(x):.3f}" for x in p) for p in chosen]
    assert max(dist(p) for p in chosen) == F(2, 1000)
    assert len({nearest(p) for p in chosen}) == 8
    interleaved = [(M[0][c], M[2][c], M[4][c]) for c in range(4)] + \
                  [(M[1][c], M[3][c], M[5][c]) for c in range(4)]
    flat = [x for row in M for x in row]
    row_major = [tuple(flat[i:i + 3]) for i in range(0, 24, 3)]
    for reading in (interleaved, row_major):
        assert max(dist(p) for p in reading) > 1


# -- the five disagreements, independently ---------------------------------------------------

def test_p4_normal_from_the_physics_in_sympy():
    """Cone edges e = (n -+ mu t)/|.|, internal forces k >= 0 with E1 k = 0 on 2- and 3-column
    supports (the extreme rays),
    moment sum p_i(l) x F_i as a function of l (sympy, no exactgrasp): the four unit normals are
    (0, 1, 1)/sqrt 2 twice, (4, 3, 5)/(5 sqrt 2) and (4, 5, 3)/(5 sqrt 2). The printed
    (0.506, 0.707, 0.424) is not even a unit vector; with 0.566 it is."""
    V = [sympy.Matrix(v) for v in paper_data.VERTICES]
    mu = sympy.Rational(1, 2)
    l1, l2, l4 = sympy.symbols("l1 l2 l4")
    cols, pos = [], []
    for i, li in [(0, l1), (1, l2), (3, l4)]:
        d = V[(i + 1) % 4] - V[i]
        t = d / d.norm()
        n = sympy.Matrix([-t[1], t[0]])  # counter-clockwise polygon: inward = t rotated +90
        for sgn in (-1, 1):
            e = n + sgn * mu * t
            cols.append(e / e.norm())
            pos.append(V[i] + li * t)
    E1 = sympy.Matrix.hstack(*cols)
    normals, rays = set(), 0
    for S in itertools.chain(itertools.combinations(range(6), 2),
                             itertools.combinations(range(6), 3)):
        ns = E1[:, list(S)].nullspace()
        if len(ns) != 1:
            continue
        k = (ns[0] / ns[0][0]).applyfunc(sympy.radsimp)
        if not all(x > 0 for x in k):  # an extreme ray of {k >= 0 : E1 k = 0}
            continue
        rays += 1
        moment = sum(pos[c][0] * k[j] * cols[c][1] - pos[c][1] * k[j] * cols[c][0]
                     for j, c in enumerate(S))
        coef = sympy.Matrix([sympy.diff(moment, v) for v in (l1, l2, l4)]).applyfunc(
            sympy.nsimplify)
        unit = (coef / coef.norm()).applyfunc(sympy.radsimp)
        if unit[1] < 0:
            unit = -unit
        normals.add(tuple(sympy.nsimplify(x) for x in unit))
    s2 = sympy.sqrt(2)
    assert rays == 4
    assert normals == {(0, s2 / 2, s2 / 2), (2 * s2 / 5, 3 * s2 / 10, s2 / 2),
                       (2 * s2 / 5, s2 / 2, 3 * s2 / 10)}
    printed = [F("0.506"), F("0.707"), F("0.424")]
    assert abs(sum(x * x for x in printed) - 1) > F(6, 100)
    assert abs(F("0.566") ** 2 + F("0.707") ** 2 + F("0.424") ** 2 - 1) < F(1, 1000)


def test_v2_34_vertices_by_plane_intersection():
    """In l (P3: 4 l1 + 3 l2 + 5 l4 = 75/2, P4: 4 l1 + 5 l2 + 3 l4 = 61/2): l1 = l4 = 0 on P4
    gives l2 = 61/10; l1 = 5, l4 = 0 on P4 gives l2 = 21/10; both satisfy P3^- strictly and lie
    in the box, so they are vertices of V^2_34, not (0, 6.098, 0) and (5, 2.099, 0)."""
    P4 = lambda l1, l2, l4: 4 * l1 + 5 * l2 + 3 * l4 - F(61, 2)  # noqa: E731
    P3 = lambda l1, l2, l4: 4 * l1 + 3 * l2 + 5 * l4 - F(75, 2)  # noqa: E731
    a = (F(0), (F(61, 2) - 0) / 5, F(0))
    b = (F(5), (F(61, 2) - 20) / 5, F(0))
    assert a == (0, F(61, 10), 0) and b == (5, F(21, 10), 0)
    for v in (a, b):
        assert P4(*v) == 0 and P3(*v) < 0
        assert 0 <= v[0] <= 5 and 0 <= v[1] <= 11 and 0 <= v[2] <= 6
    P = {p.piece.key: p.piece for p in paper_data.candidate((1, 2, 4)).pieces}
    assert {a, b} <= set(P[(3, 4, 2)].vertices_l)
    # and the printed points are off P4 by more than rounding of the printed l2 could explain
    for printed in [(0, F("6.098"), 0), (5, F("2.099"), 0)]:
        assert abs(P4(*printed)) >= F(5, 1000)


@pytest.mark.parametrize("key,exact_vol,printed", [((1, 4, 2), F(6069, 64), "94.833"),
                                                   ((2, 3, 1), F(35837, 360), "99.532")])
def test_differing_volumes_by_lrs_and_hull(key, exact_vol, printed):
    cand = paper_data.candidate((1, 2, 4))
    P = {p.piece.key: p for p in cand.pieces}
    H = {h.label: h for h in cand.hyperplanes}
    assert P[key].volume == exact_vol
    pts = np.array([[float(x) for x in v] for v in P[key].piece.vertices_l])
    hull = ConvexHull(pts).volume
    assert math.isclose(hull, float(exact_vol), rel_tol=1e-9)
    assert abs(hull - float(printed)) > 0.004
    if oracles.lrs_available():
        # s-coordinates: vol_l = vol_s * 5 * 11 * 6
        assert oracles.lrs_volume(oracles.halfspaces_s(H[key[0]], H[key[1]], key[2])) * 330 == exact_vol


# -- the command -----------------------------------------------------------------------------

def test_paper_json_api_and_cli_in_process(rows, capsys, monkeypatch):
    """In process, with the (already computed, identical) analysis reused to keep this fast."""
    monkeypatch.setattr(paper, "paper_analysis", paper_data.analysis)
    text = paper.paper_json()
    assert json.loads(text) == {"rows": json.loads(json.dumps(rows))}
    assert cli.main(["paper", "--format", "json"]) == 0
    assert capsys.readouterr().out == text
    assert cli.main(["paper"]) == 0
    table = capsys.readouterr().out
    assert table.rstrip().endswith("57 numbers compared, 5 differ.")
    assert "differs (+0.0597)" in table and table.count("differs") == 5


def test_paper_cli_subprocess(rows):
    """End to end, as a user runs it."""
    res = subprocess.run([sys.executable, "-m", "exactgrasp", "paper", "--format", "json"],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0 and res.stderr == ""
    data = json.loads(res.stdout)
    assert list(data) == ["rows"]
    assert data["rows"] == json.loads(json.dumps(rows))

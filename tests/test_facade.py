"""The float facade: same shape as the exact API, the paper's numbers in floats, one tolerance."""

import ast
import math
from pathlib import Path

import numpy as np
import pytest

import paper_data
from exactgrasp.floating import facade
from exactgrasp.errors import InputError
from exactgrasp.floating.facade import float_analyze, float_span_vectors

PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
R2 = math.sqrt(2)

pytestmark = pytest.mark.float_rounding


@pytest.fixture(scope="module")
def paper():
    return float_analyze([[float(x), float(y)] for x, y in PAPER], 0.5, 3)


def cand(a, labels):
    return next(c for c in a.candidates if c.labels == labels)


def test_candidates_span_vectors_and_labels(paper):
    assert [c.labels for c in paper.candidates] == [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]
    assert [len(c.rays) for c in paper.candidates] == [8, 4, 4, 5]
    c = cand(paper, (1, 2, 4))
    # the paper's order of eq. (56): support size, then support (columns k11 k12 k21 k22 k41 k42)
    assert c.supports == [(2, 4), (3, 5), (0, 2, 5), (1, 2, 5)]
    assert [col.name for col in c.columns] == ["k11", "k12", "k21", "k22", "k41", "k42"]
    np.testing.assert_allclose(c.rays[0], [0, 0, R2 / 2, 0, R2 / 2, 0], atol=1e-15)
    np.testing.assert_allclose(c.rays[2], [2 * R2 / 5, 0, 3 * R2 / 10, 0, 0, R2 / 2], atol=1e-15)


def test_hyperplanes_unit_form(paper):
    c = cand(paper, (1, 2, 4))
    normal, offset = c.hyperplanes[0].unit_form()  # P1 = [0, sqrt2/2, sqrt2/2], -17 sqrt2/4
    np.testing.assert_allclose(normal, [0, R2 / 2, R2 / 2], atol=1e-15)
    assert offset == pytest.approx(-17 * R2 / 4, abs=1e-14)
    normal, offset = c.hyperplanes[3].unit_form()  # P4 = [2 sqrt2/5, sqrt2/2, 3 sqrt2/10]
    np.testing.assert_allclose(normal, [2 * R2 / 5, R2 / 2, 3 * R2 / 10], atol=1e-15)
    assert offset == pytest.approx(-61 * R2 / 20, abs=1e-14)


def test_pieces_order_and_fields(paper):
    c = cand(paper, (1, 2, 4))
    assert [p.key for p in c.pieces] == [(q, r, s) for q in range(1, 5) for r in range(q + 1, 5)
                                         for s in (1, 2)]
    by = {p.name: p for p in c.pieces}
    assert by["V^1_12"].empty and by["V^1_12"].dimension == -1 and by["V^1_12"].vertices_l == ()
    assert by["V^1_14"].dimension == 0 and len(by["V^1_14"].vertices_l) == 1
    assert by["V^1_14"].radius == 0.0 and by["V^1_14"].center_l is None
    s = by["V^2_12"]
    assert s.full_dimensional and len(s.vertices_l) == 10
    assert s.vertices_l == tuple(sorted(s.vertices_l))
    assert s.volume == pytest.approx(1075 / 8, rel=1e-13)
    assert s.radius == pytest.approx(5 * R2 / 4, rel=1e-14)


def test_stable_best_and_canonical_centre(paper):
    c = cand(paper, (1, 2, 4))
    assert c.stable.name == "V^2_12" and not c.tie
    # the Chebyshev centre of V^2_12 is not unique (the ball touches only P_1, P_2 and the
    # box on l1); the lexicographic max-min centre is (5/2, 3, 3), as on the exact path
    np.testing.assert_allclose(c.stable.center_l, [2.5, 3, 3], atol=1e-13)
    np.testing.assert_allclose(c.contact_points(), [(2, 4.5), (5, 2), (5, 7)], atol=1e-13)
    c = cand(paper, (1, 2, 3))  # four pieces tie at radius 5/2; volume 2957 sqrt2 / 16 wins
    assert c.stable.name == "V^2_26" and c.tie and c.tied == 4
    assert c.stable.volume == pytest.approx(2957 * R2 / 16, rel=1e-13)
    best = 783 / 4 - 135 * R2 + 189 * math.sqrt(17) / 4 - 135 * math.sqrt(34) / 4
    assert paper.best.labels == (2, 3, 4) and paper.best.stable.name == "V^1_23"
    assert paper.best.stable.radius == pytest.approx(best, abs=1e-12)
    assert [c.labels for c in paper.ranking] == [(2, 3, 4), (1, 2, 3), (1, 2, 4), (1, 3, 4)]


def test_tolerance_decides_the_paper_tie():
    # tol = 0: comparisons of float radii are exact comparisons of rounded numbers, so the
    # four radii 5/2 tie only as far as they round to the same float (which of them do
    # depends on the BLAS kernel); tol = 1e-9, far above their rounding, sees all four
    four = {"V^2_25", "V^2_26", "V^2_35", "V^2_36"}
    c = float_analyze(PAPER, "1/2", 3, edges=(1, 2, 3), tol=0.0).candidates[0]
    radii = {p.name: p.radius for p in c.pieces if p.full_dimensional}
    assert all(abs(radii[n] - 2.5) < 1e-14 for n in four)
    top = max(radii.values())
    assert c.tied == sum(r == top for r in radii.values()) and c.stable.name in four
    c = float_analyze(PAPER, "1/2", 3, edges=(1, 2, 3), tol=1e-9).candidates[0]
    assert c.tied == 4 and c.stable.name == "V^2_26"


def test_frictionless_edge_has_one_column():
    a = float_analyze(PAPER, [0, 0.5, 0.5, 0.5], 3, edges=(1, 2, 4))
    c = a.candidates[0]
    assert [col.name for col in c.columns] == ["k11", "k21", "k22", "k41", "k42"]
    np.testing.assert_allclose(c.columns[0].e, [1, 0], atol=1e-16)  # the inward normal


def test_span_vectors_by_support():
    e = np.array([[1.0, -1.0, 0.0], [0.0, 0.0, 1.0]])  # columns 1 and 2 antiparallel
    [(S, k)] = float_span_vectors(e, 1e-9)
    assert S == (0, 1)
    np.testing.assert_allclose(k, [R2 / 2, R2 / 2, 0], atol=1e-16)
    # nearly antiparallel: whether it is a ray depends on tol
    d = 1e-12
    e = np.array([[1.0, -math.cos(d)], [0.0, math.sin(d)]])
    assert len(float_span_vectors(e, 1e-9)) == 1
    assert float_span_vectors(e, 1e-15) == []


def test_inputs_are_floats_or_text():
    a = float_analyze([["2", "7"], [2.0, 2], ["13/1", 2], [8, "7.0"]], "1/2", 2)
    assert [c.labels for c in a.candidates][:2] == [(1, 2), (1, 3)]
    assert [c.labels for c in a.candidates if c.graspable] == [(1, 3), (2, 3), (2, 4)]


@pytest.mark.parametrize("kwargs, msg", [
    (dict(vertices=PAPER, mu=0.5, fingers=5), "fingers"),
    (dict(vertices=PAPER, mu=0.5, fingers=1), "fingers"),
    (dict(vertices=PAPER, mu=-0.5, fingers=3), "negative"),
    (dict(vertices=PAPER, mu=[0.5, 0.5], fingers=3), "one value per edge"),
    (dict(vertices=PAPER, mu=0.5, fingers=3, edges=(1, 1, 2)), "edges"),
    (dict(vertices=[[0, 0], [1, 1], [2, 2]], mu=0.5, fingers=2), "zero area"),
    (dict(vertices=[[0, 0], [1, float("nan")], [2, 0]], mu=0.5, fingers=2), "finite"),
    (dict(vertices=PAPER, mu="x", fingers=3), "not a number"),
    (dict(vertices=PAPER, mu=0.5, fingers=3, tol=-1.0), "negative"),
])
def test_bad_inputs(kwargs, msg):
    with pytest.raises(InputError, match=msg):
        float_analyze(**kwargs)


def test_one_explicit_tolerance_and_no_exact_number_code():
    """The module's only tolerance literal is the default of ``tol``; no exact modules."""
    src = Path(facade.__file__).read_text()
    tree = ast.parse(src)
    floats = [n.value for n in ast.walk(tree)
              if isinstance(n, ast.Constant) and isinstance(n.value, float)]
    assert sorted(set(floats) - {0.0, 1.0}) == [1e-9]
    assert floats.count(1e-9) == 1
    imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    imported |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    # structure is shared (which edges: integers), never numbers (tests/test_layers.py)
    assert {m for m in imported if m.startswith("exactgrasp")} == {"exactgrasp.errors",
                                                                   "exactgrasp.structure"}

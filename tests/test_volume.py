"""Exact piece volumes (volume.py, eqs. 54-55) against Debian's lrs (exact) and scipy's hull.

lrs's input format, as used here (lrslib 7.1):

    name
    H-representation            (or V-representation)
    begin
    m n+1 rational
    b a_1 ... a_n               one row per inequality  b + a . x >= 0
    end                         (V-representation rows:  1 x_1 ... x_n  per vertex)
    volume                      (option line after 'end')

Its 'volume' option works on a V-representation only and prints "*Volume=p/q". Given an
H-representation it prints "*Pseudovolume=..." instead, which is *not* the volume (pinned
below). So each piece goes through lrs twice: H-representation (s-coordinates, rebuilt from the
two hyperplanes and the unit box) -> vertices, then V-representation + volume.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

import oracles
import paper_data
import strategies as sg
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import make_piece
from exactgrasp.core.volume import simplex_volume, triangulate, volume_l, volume_s

F = Fraction
needs_lrs = pytest.mark.skipif(not oracles.lrs_available(),
                               reason="Debian's lrs (package lrslib) is not on PATH; "
                                      "install it with `make deps` to cross-check volumes")

SQ2 = sqrt(2)


def _hyper(cand):
    return {h.label: h for h in cand.hyperplanes}


def _hull_volume_l(piece) -> float:
    pts = np.array([[float(x) for x in v] for v in piece.vertices_l])
    return ConvexHull(pts).volume


def _check_piece(piece, hq, hr, use_lrs=True):
    vs = volume_s(piece)
    vl = volume_l(piece)
    assert vl == vs * sqrt(math.prod(piece.lengths2))
    if not piece.full_dimensional:
        assert vs == 0 and triangulate(piece) == []
        return
    assert vs > 0
    simplices = triangulate(piece)
    assert all(simplex_volume([piece.vertices_s[i] for i in S]) > 0 for S in simplices)
    assert {i for S in simplices for i in S} <= set(range(len(piece.vertices_s)))
    if use_lrs and oracles.lrs_available():
        lv = oracles.lrs_volume(oracles.halfspaces_s(hq, hr, piece.side))
        # else a known misprint of lrs (see lrs_misprint); the float hull below decides
        assert lv == vs or oracles.lrs_misprint(lv, vs), (lv, vs)
    assert math.isclose(_hull_volume_l(piece), float(vl), rel_tol=1e-9)


# -- lrs itself --------------------------------------------------------------------------------

@needs_lrs
def test_lrs_format():
    """The box [0,1] x [0,1/2]: H -> V gives its 4 corners; V + volume gives 1/2; H + volume gives
    a 'Pseudovolume' and no 'Volume=' line."""
    rows = [((F(1), F(0)), F(0)), ((F(-1), F(0)), F(1)), ((F(0), F(1)), F(0)),
            ((F(0), F(-1)), F(1, 2))]
    text = oracles.lrs_h_input(rows)
    assert text.splitlines()[1:4] == ["H-representation", "begin", "4 3 rational"]
    assert text.splitlines()[4] == "0 1 0"
    assert oracles.lrs_vertices(rows) == [(0, 0), (0, F(1, 2)), (1, 0), (1, F(1, 2))]
    assert oracles.lrs_v_volume(oracles.lrs_vertices(rows)) == F(1, 2)
    out = oracles.run_lrs(text + "volume\n")
    assert "*Pseudovolume=" in out and "*Volume=" not in out
    # a simplex of volume 1/6 and a non-unimodular one
    assert oracles.lrs_v_volume([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]) == F(1, 6)
    assert oracles.lrs_v_volume([(0, 0), (F(3, 7), 0), (0, F(5, 11))]) == F(15, 154)


# -- the paper's object -----------------------------------------------------------------------

def test_v2_12_volume_is_1075_over_8():
    """By hand: the (l2, l4) pentagon {7/2 <= l2 + l4 <= 17/2} in [0,11] x [0,6] has area
    (17/2)^2/2 - (5/2)^2/2 - (7/2)^2/2 = 215/8; times L_1 = 5: 1075/8 = 134.375 (eq. 66)."""
    pr = {p.piece.key: p for p in paper_data.candidate((1, 2, 4)).pieces}[(1, 2, 2)]
    assert pr.volume == F(1075, 8)
    assert volume_s(pr.piece) == F(1075, 8) / (5 * 11 * 6)
    assert F(17, 2) ** 2 / 2 - F(5, 2) ** 2 / 2 - F(7, 2) ** 2 / 2 == F(215, 8)


def test_pinned_volumes_of_124():
    P = {p.piece.key: p for p in paper_data.candidate((1, 2, 4)).pieces}
    assert P[(1, 4, 2)].volume == F(6069, 64)        # paper prints 94.833
    assert P[(2, 3, 1)].volume == F(35837, 360)      # paper prints 99.532
    assert P[(3, 4, 2)].volume == F(176551, 2880)
    # candidate 2-3-4 has L_3 = 5 sqrt(2): the same slab piece has an irrational volume
    Q = {p.piece.key: p for p in paper_data.candidate((2, 3, 4)).pieces}
    assert Q[(1, 2, 2)].volume == F(1075, 8) * SQ2


@pytest.mark.parametrize("labels", [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)])
def test_paper_volumes_lrs_and_hull(labels):
    cand = paper_data.candidate(labels)
    H = _hyper(cand)
    for pr in cand.pieces:
        p = pr.piece
        assert pr.volume == volume_l(p)
        _check_piece(p, H[p.q], H[p.r])


# -- random pieces ----------------------------------------------------------------------------

@settings(max_examples=50, deadline=None)
@given(st.sampled_from([2, 3]).flatmap(sg.hyperplane_pairs), st.sampled_from([1, 2]))
def test_random_piece_volumes(hh, side):
    hq, hr = hh
    _check_piece(make_piece(hq, hr, side), hq, hr)


@pytest.mark.parametrize("fingers,convex", [(2, None), (3, True), (3, False)])
def test_random_candidate_volumes(fingers, convex):
    @settings(max_examples=15, deadline=None)
    @given(sg.candidates(fingers, convex=convex), st.data())
    def check(pmc, data):
        _, _, cand = pmc
        H = cand.hyperplanes
        keys = [(a, b, s) for a in range(len(H)) for b in range(a + 1, len(H)) for s in (1, 2)]
        for a, b, side in data.draw(st.lists(st.sampled_from(keys), min_size=1, max_size=4,
                                             unique=True)):
            _check_piece(make_piece(H[a], H[b], side), H[a], H[b])
    check()


@settings(max_examples=30, deadline=None)
@given(st.integers(2, 4).flatmap(lambda n: st.lists(
    st.lists(st.fractions(-3, 3, max_denominator=5), min_size=n, max_size=n),
    min_size=n + 1, max_size=n + 1)))
def test_simplex_volume_against_lrs(points):
    pts = [tuple(p) for p in points]
    v = simplex_volume(pts)
    M = np.array([[float(x) for x in p] for p in pts])
    n = len(pts) - 1
    assert math.isclose(v, abs(np.linalg.det(M[1:] - M[0])) / math.factorial(n),
                        rel_tol=1e-9, abs_tol=1e-12)
    if v > 0 and oracles.lrs_available():
        assert oracles.lrs_v_volume(pts) == v


# ------------------------------------------------------------------ the GFPR's own volume

def test_gfpr_volume_of_the_paper_candidate_124():
    """vol(GFPR) = vol(box) - vol(all g >= 0) - vol(all g <= 0); checked against a float
    Monte Carlo estimate with the membership criterion min g <= 0 <= max g."""
    import random

    from exactgrasp.core.regions import sign_regions
    from exactgrasp.core.volume import gfpr_volume

    c = next(c for c in paper_data.analysis().candidates if c.labels == (1, 2, 4))
    pos, neg = sign_regions(c.hyperplanes)
    assert volume_l(pos.in_box) == F(49041, 320) and volume_l(neg.in_box) == F(7007, 240)
    v = gfpr_volume(c.hyperplanes)
    assert v == F(141649, 960) == 330 - F(49041, 320) - F(7007, 240)
    # the pieces overlap: their volumes add up to more than the box
    assert sum((p.volume for p in c.pieces), Radical(0)) == F(283439, 576)
    rng = random.Random(1)
    Ls = [5.0, 11.0, 6.0]
    planes = [([float(a) for a in h.normal_l], float(h.c0)) for h in c.hyperplanes]
    hits, N = 0, 40000
    for _ in range(N):
        l = [rng.uniform(0, L) for L in Ls]
        g = [sum(a * x for a, x in zip(n, l)) + c0 for n, c0 in planes]
        hits += min(g) <= 0 <= max(g)
    est = 330 * hits / N
    assert abs(est - float(v)) < 0.02 * 330  # 4 sigma is about 0.008 * 330


def test_gfpr_volume_with_two_fingers_is_the_sum_of_the_two_pieces():
    # with two span vectors V^1_12 and V^2_12 meet only on P_1 ∩ P_2 (zero area), so the
    # union's area is the sum: an independent check of the sign-region construction
    from exactgrasp.core.volume import gfpr_volume

    a = paper_data.analysis()
    from exactgrasp import analyze, friction_coefficients, make_polygon

    for poly, mu in ((make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]]), F(1, 3)),
                     (a.polygon, F(1, 2))):
        res = analyze(poly, friction_coefficients(mu, len(poly.edges)), 2)
        for cand in res.candidates:
            if len(cand.rays) != 2:
                continue
            total = sum((p.volume for p in cand.pieces), Radical(0))
            assert gfpr_volume(cand.hyperplanes) == total, cand.labels


def test_lrs_misprint_is_recognised_and_ours_is_right():
    """A piece where Debian's lrs 7.1 prints 24213870441373327/1677716049085255800 (a zero of
    the denominator dropped): our volume equals sympy's determinant of the same tetrahedron."""
    import sympy
    from exactgrasp.core.friction import friction_coefficients
    from exactgrasp.core.polygon import make_polygon
    from exactgrasp.core import analysis
    from exactgrasp.core.regions import make_piece

    V = [(F(2), F(11, 2)), (F(0), F(5)), (F(-12), F(4, 3)), (F(-11, 2), F(-12)), (F(2), F(-4)),
         (F(3), F(2))]
    cand = analysis.analyze_candidate(make_polygon(V), friction_coefficients(F(3, 4), 6),
                                      (3, 5, 6), pieces=False)
    piece = make_piece(cand.hyperplanes[3], cand.hyperplanes[4], 1)
    want = F(24213870441373327, 16077716049085255800)
    assert volume_s(piece) == want and len(piece.vertices_s) == 4
    M = sympy.Matrix([[1] * 4] + [[sympy.Rational(v[i].numerator, v[i].denominator)
                                   for v in piece.vertices_s] for i in range(3)])
    assert abs(M.det()) / 6 == sympy.Rational(want.numerator, want.denominator)
    assert oracles.lrs_misprint(F(24213870441373327, 1677716049085255800), want)
    assert not oracles.lrs_misprint(F(24213870441373327, 1677716049085255801), want)
    assert not oracles.lrs_misprint(want, want)
    if oracles.lrs_available():
        lv = oracles.lrs_volume(oracles.halfspaces_s(cand.hyperplanes[3], cand.hyperplanes[4], 1))
        assert lv == want or oracles.lrs_misprint(lv, want)

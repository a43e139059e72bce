"""Pieces V^1_qr, V^2_qr (regions.py, eqs. 22-31) and exact GFPR membership.

Membership is checked against an independent criterion that never uses the span vectors: an
exact LP in the forces (cddlib, rational): is there k >= 0 with sum k = 1, E1 k = 0 (force
balance, eq. 5) and zero moment at the contact points p_i = r_0i + s_i d_i (eq. 3)? In the
fractions s_i = l_i / L_i that moment row is rational, so points are drawn as rational s and
passed to in_gfpr as l = L s.
"""

from __future__ import annotations

import dataclasses
import itertools
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import oracles
import paper_data
import strategies as sg
from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.cddlib import cdd_lp_feasible
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.numbers import sqrt
from exactgrasp.core.polygon import make_polygon
from exactgrasp.core.regions import (Piece, Polytope, affine_dimension, facet_vertices, in_gfpr,
                                     make_piece, make_pieces, make_polytope, section,
                                     sign_regions, vertex_masks)

F = Fraction


# -- independent references ------------------------------------------------------------------

def force_lp(cand, s) -> bool:
    """Exact LP in the forces: exists k >= 0, sum k = 1, E1 k = 0, moment(p(s)) k = 0?"""
    cols = cand.columns
    m = len(cols)
    at = {e.label: e.point(si) for e, si in zip(cand.edges, s)}  # p_i = r_0i + s_i d_i
    moment = [at[c.edge][0] * c.v[1] - at[c.edge][1] * c.v[0] for c in cols]  # p x e_ic
    rows = [[F(0)] + [F(int(i == j)) for i in range(m)] for j in range(m)]
    rows.append([F(-1)] + [F(1)] * m)
    rows.append([F(0)] + [c.v[0] for c in cols])
    rows.append([F(0)] + [c.v[1] for c in cols])
    rows.append([F(0)] + moment)
    return cdd_lp_feasible(rows, eq_rows=range(m, m + 4))


def reference_member(cand, s) -> bool:
    return all(0 <= x <= 1 for x in s) and force_lp(cand, s)


def to_l(cand, s):
    return [sqrt(e.length2) * x for e, x in zip(cand.edges, s)]


def _solve(M, b):
    """Gauss-Jordan over Fractions (kept here, apart from exactgrasp.core.linalg); None if singular."""
    n = len(M)
    A = [list(map(F, row)) + [F(v)] for row, v in zip(M, b)]
    for c in range(n):
        p = next((i for i in range(c, n) if A[i][c] != 0), None)
        if p is None:
            return None
        A[c], A[p] = A[p], A[c]
        A[c] = [x / A[c][c] for x in A[c]]
        for i in range(n):
            if i != c and A[i][c] != 0:
                A[i] = [x - A[i][c] * y for x, y in zip(A[i], A[c])]
    return tuple(A[i][n] for i in range(n))


def brute_vertices(rows):
    """Vertices of {c . s + c0 >= 0}: every n-subset of planes, solved, kept if feasible."""
    n = len(rows[0][0])
    out = set()
    for S in itertools.combinations(rows, n):
        x = _solve([c for c, _ in S], [-c0 for _, c0 in S])
        if x is not None and all(sum(a * b for a, b in zip(c, x)) + c0 >= 0 for c, c0 in rows):
            out.add(x)
    return sorted(out)


def _hyper(cand):
    return {h.label: h for h in cand.hyperplanes}


def _pieces(cand):
    return {p.piece.key: p.piece for p in cand.pieces}


# -- the paper's candidate 1-2-4 ----------------------------------------------------------------

def test_hyperplanes_of_124_in_arc_length():
    """P1: l2 + l4 = 17/2, P2: l2 + l4 = 7/2, P3: 4 l1 + 3 l2 + 5 l4 = 75/2,
    P4: 4 l1 + 5 l2 + 3 l4 = 61/2 (positive multiples of the eqs. 58-61 forms)."""
    H = _hyper(paper_data.candidate((1, 2, 4)))
    want = {1: ((0, 1, 1), F(-17, 2)), 2: ((0, 1, 1), F(-7, 2)),
            3: ((4, 3, 5), F(-75, 2)), 4: ((4, 5, 3), F(-61, 2))}
    for j, (a, a0) in want.items():
        nl = H[j].normal_l  # coefficient of l_i
        lam = nl[1] / a[1]
        assert lam > 0
        assert tuple(x / lam for x in nl) == a and H[j].c0 / lam == a0


def test_v1_12_empty_and_v2_12_ten_vertices():
    """V^2_12 = {7/2 <= l2 + l4 <= 17/2} in the box 5 x 11 x 6: a pentagon
    (7/2,0) (17/2,0) (5/2,6) (0,6) (0,7/2) in (l2, l4), times l1 in {0, 5}. V^1_12 asks
    l2 + l4 >= 17/2 and <= 7/2 at once: empty."""
    c = paper_data.candidate((1, 2, 4))
    P = _pieces(c)
    assert P[(1, 2, 1)].empty and P[(1, 2, 1)].vertices_s == () and P[(1, 2, 1)].dimension == -1
    v = P[(1, 2, 2)]
    assert v.full_dimensional and len(v.vertices_s) == 10
    pent = [(F(7, 2), 0), (F(17, 2), 0), (F(5, 2), 6), (0, 6), (0, F(7, 2))]
    want = sorted((l1, a, b) for l1 in (0, 5) for a, b in pent)
    assert sorted(v.vertices_l) == want
    # irredundant H-representation: the two slab walls and the 6 box faces except l2 <= 11
    names = [v.constraints[i].name for i in v.facets]
    # (box faces are named by edge label: the finger on edge 4 has l4, as in the paper)
    assert sorted(names) == sorted(["P1-", "P2+", "l1>=0", "l1<=L1", "l2>=0", "l4>=0", "l4<=L4"])
    assert v.equalities == ()


def test_flat_pieces_of_124():
    """V^1_14 is the single point (0, 5/2, 6): l2 + l4 >= 17/2 with l4 <= 6 forces
    5 l2 + 3 l4 >= 61/2, so P4^- holds only with equality and l1 = 0, l4 = 6."""
    P = _pieces(paper_data.candidate((1, 2, 4)))
    assert P[(1, 4, 1)].dimension == 0 and P[(1, 4, 1)].vertices_l == ((0, F(5, 2), 6),)
    assert P[(2, 3, 2)].dimension == 0
    assert [k for k, p in P.items() if p.empty] == [(1, 2, 1)]


def test_v2_34_vertices_by_hand():
    """V^2_34 = P3^- ∩ P4^+: 4 l1 + 3 l2 + 5 l4 <= 75/2, 4 l1 + 5 l2 + 3 l4 >= 61/2. E.g. on
    l1 = l4 = 0, P4 gives l2 = 61/10 (the paper prints 6.098); on l1 = 5, l4 = 0, l2 = 21/10
    (printed 2.099)."""
    P = _pieces(paper_data.candidate((1, 2, 4)))
    want = [(0, F(5, 2), 6), (5, 0, F(7, 2)), (F(9, 8), 11, 0), (0, F(61, 10), 0),
            (5, F(21, 10), 0), (5, F(35, 6), 0), (0, 11, F(9, 10)), (0, 11, 0)]
    assert sorted(P[(3, 4, 2)].vertices_l) == sorted(want)


@pytest.mark.parametrize("labels", [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)])
def test_vertices_match_brute_force_and_lrs(labels):
    cand = paper_data.candidate(labels)
    H = _hyper(cand)
    for pr in cand.pieces:
        p = pr.piece
        rows = oracles.halfspaces_s(H[p.q], H[p.r], p.side)
        # the piece's constraints are the rebuilt rows, in the documented order
        assert [(c.c, c.c0) for c in p.constraints] == rows
        verts = brute_vertices(rows)
        assert list(p.vertices_s) == verts
        assert p.dimension == affine_dimension(verts)
        if p.full_dimensional and oracles.lrs_available():
            assert oracles.lrs_vertices(rows) == verts


@pytest.mark.parametrize("labels", [(1, 2, 3), (1, 2, 4)])
def test_facets_are_irredundant(labels):
    """Each reported facet touches n vertices spanning a facet; every constraint whose tight
    vertices span a facet is reported (or repeats a reported one)."""
    for pr in paper_data.candidate(labels).pieces:
        p = pr.piece
        if not p.full_dimensional:
            continue
        n = len(p.lengths2)

        def tight_dim(con):
            return affine_dimension([v for v in p.vertices_s if con.slack(v) == 0])
        facet_rows = [p.constraints[i].row() for i in p.facets]
        for j, con in enumerate(p.constraints):
            if j in p.facets:
                assert tight_dim(con) == n - 1
            elif tight_dim(con) == n - 1:
                assert any(_positive_multiple(con.row(), f) for f in facet_rows)


def _positive_multiple(u, v) -> bool:
    k = next(i for i, x in enumerate(v) if x != 0)
    lam = u[k] / v[k]
    return lam > 0 and all(a == lam * b for a, b in zip(u, v))


@pytest.mark.parametrize("labels", [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)])
def test_equalities_of_flat_pieces(labels):
    """A non-empty piece of dimension d has implicit equalities of rank n - d, each tight at
    every vertex; full-dimensional pieces have none."""
    from exactgrasp.core.linalg import rank
    for pr in paper_data.candidate(labels).pieces:
        p = pr.piece
        if p.empty:
            continue
        n = len(p.lengths2)
        eq = [p.constraints[i] for i in p.equalities]
        assert (rank([list(c.c) for c in eq]) if eq else 0) == n - p.dimension
        assert all(c.slack(v) == 0 for c in eq for v in p.vertices_s)
        assert not set(p.equalities) & set(p.facets)


# -- membership ---------------------------------------------------------------------------------

def _special_points(cand, rng_s):
    """Box corners, box-face points, points on each hyperplane and on pairs of them, and every
    vertex of every piece; s is the drawn base point."""
    n = len(cand.edges)
    pts = [tuple(F(b) for b in bits) for bits in itertools.product((0, 1), repeat=n)]
    for i in range(n):
        for b in (0, 1):
            pts.append(tuple(F(b) if k == i else x for k, x in enumerate(rng_s)))
    for h in cand.hyperplanes:
        for i in range(n):
            if h.c[i] == 0:
                continue
            s = list(rng_s)
            s[i] = -(h.c0 + sum(h.c[k] * s[k] for k in range(n) if k != i)) / h.c[i]
            assert h.g_s(s) == 0
            pts.append(tuple(s))
    if n >= 2:
        for h1, h2 in itertools.combinations(cand.hyperplanes, 2):
            for i, k in itertools.combinations(range(n), 2):
                rest = [m for m in range(n) if m not in (i, k)]
                x = _solve([[h1.c[i], h1.c[k]], [h2.c[i], h2.c[k]]],
                           [-(h.c0 + sum(h.c[m] * rng_s[m] for m in rest)) for h in (h1, h2)])
                if x is not None:
                    s = list(rng_s)
                    s[i], s[k] = x
                    pts.append(tuple(s))
    return pts


def _check_points(cand, points):
    pieces = make_pieces(cand.hyperplanes)
    agree_in = 0
    for s in points:
        ref = reference_member(cand, s)
        assert in_gfpr(cand.hyperplanes, to_l(cand, s)) == ref, s
        if all(0 <= x <= 1 for x in s):
            assert any(p.contains_s(s) for p in pieces) == ref, s
        agree_in += ref
    return agree_in


def test_membership_paper_candidates():
    total = inside = 0
    for cand in paper_data.analysis().candidates:
        base = tuple(F(k + 2, 7 + k) for k in range(len(cand.edges)))
        pts = _special_points(cand, base)
        for pr in cand.pieces:
            pts.extend(pr.piece.vertices_s)
        # a grid of rational points, in and a little outside the box
        grid = [F(-1, 10), F(0), F(1, 3), F(1, 2), F(7, 8), F(1), F(11, 10)]
        pts.extend(itertools.product(grid, repeat=len(cand.edges)))
        inside += _check_points(cand, pts)
        total += len(pts)
    assert inside > 100 and total - inside > 100


def test_canonical_centres_are_members():
    cand = paper_data.candidate((1, 2, 4))
    for pr in cand.pieces:
        if pr.ball is not None:
            assert in_gfpr(cand.hyperplanes, pr.ball.center_l)
            assert pr.piece.contains_s(pr.ball.center_s)


_unit = st.fractions(min_value=-F(1, 4), max_value=F(5, 4), max_denominator=12)


@pytest.mark.parametrize("fingers,convex", [(2, True), (2, False), (3, True), (3, False)])
def test_membership_random(fingers, convex):
    @settings(max_examples=20, deadline=None)
    @given(sg.candidates(fingers, convex=convex), st.lists(_unit, min_size=fingers,
                                                           max_size=fingers))
    def check(pmc, base):
        _, _, cand = pmc
        pts = _special_points(cand, tuple(base))
        pts.append(tuple(base))
        _check_points(cand, pts)
    check()


@settings(max_examples=40, deadline=None)
@given(sg.candidates(3), st.lists(st.lists(_unit, min_size=3, max_size=3), min_size=5,
                                  max_size=10))
def test_membership_random_points_three_fingers(pmc, points):
    _, _, cand = pmc
    _check_points(cand, [tuple(p) for p in points])


def test_single_span_vector_is_outside_the_union():
    """m = 1 (documented in regions.py): two frictionless fingers on opposite sides of a
    rectangle have one internal force; the union of eq. (31) is empty, so in_gfpr is False even
    where that force balances (the force LP says yes there)."""
    poly = make_polygon([[0, 0], [4, 0], [4, 2], [0, 2]])
    cand = analyze_candidate(poly, friction_coefficients(0, 4), (1, 3))
    assert len(cand.rays) == 1 and cand.pieces == ()
    s = (F(1, 4), F(3, 4))  # (1, 0) and (1, 2): opposite points
    assert force_lp(cand, s)
    assert not in_gfpr(cand.hyperplanes, to_l(cand, s))


def test_in_gfpr_rejects_points_outside_the_box():
    cand = paper_data.candidate((1, 2, 4))
    centre = [F(5, 2), 3, 3]
    assert in_gfpr(cand.hyperplanes, centre)
    for i, bad in [(0, F(-1, 10**9)), (0, F(5) + F(1, 10**9)), (1, F(11) + F(1, 10**9))]:
        l = list(centre)
        l[i] = bad
        assert not in_gfpr(cand.hyperplanes, l)


@settings(max_examples=40, deadline=None)
@given(st.sampled_from([2, 3]).flatmap(sg.hyperplane_pairs), st.sampled_from([1, 2]))
def test_random_piece_vertices_brute_force(hh, side):
    hq, hr = hh
    p = make_piece(hq, hr, side)
    rows = oracles.halfspaces_s(hq, hr, side)
    verts = brute_vertices(rows)
    assert list(p.vertices_s) == verts
    assert p.dimension == affine_dimension(verts)
    assert p.empty == (not verts)


# -- the constructions others use: sections, facet vertex sets, polytopes, sign regions -------

def test_sections_of_124_match_brute_force():
    """regions.section(P_j) = the vertices of P_j ∩ box (as {g_j >= 0, -g_j >= 0} ∩ box)."""
    cand = paper_data.candidate((1, 2, 4))
    Ls = [sqrt(e.length2) for e in cand.edges]
    n = len(Ls)
    box = [(tuple(F(int(i == k)) for i in range(n)), F(0)) for k in range(n)]
    box += [(tuple(F(-int(i == k)) for i in range(n)), F(1)) for k in range(n)]
    for h in cand.hyperplanes:
        rows = [(h.c, h.c0), (tuple(-x for x in h.c), -h.c0)] + box
        want = [tuple(L * x for L, x in zip(Ls, v)) for v in brute_vertices(rows)]
        assert list(section(h)) == want and len(want) >= 3
        assert all(h.g_l(v) == 0 for v in want)
    # P_1 ∥ P_2 (l2 + l4 = 17/2 and 7/2) cut the box in rectangles with 4 vertices
    assert len(section(_hyper(cand)[1])) == len(section(_hyper(cand)[2])) == 4


def test_facet_vertices_with_and_without_the_stored_masks():
    """BoxCuts stores the tight masks; a piece without them (analysis keeps pieces lean) gives
    the same facet vertex sets, computed from exact slacks."""
    cand = paper_data.candidate((1, 2, 4))
    for hq, hr in itertools.combinations(cand.hyperplanes, 2):
        for side in (1, 2):
            p = make_piece(hq, hr, side)
            lean = dataclasses.replace(p, tight_masks=(), vertices_h=())
            assert vertex_masks(p) == vertex_masks(lean)
            got = facet_vertices(lean)
            assert got == facet_vertices(p) and len(got) == len(p.facets)
            for f, ids in zip(p.facets, got):
                con = p.constraints[f]
                assert ids == tuple(i for i, v in enumerate(p.vertices_s) if con.slack(v) == 0)
                if p.full_dimensional:
                    assert affine_dimension([p.vertices_s[i] for i in ids]) == p.dimension - 1


def test_make_polytope_is_a_polytope_unless_labelled():
    cand = paper_data.candidate((1, 2, 4))
    hq, hr = cand.hyperplanes[0], cand.hyperplanes[2]
    piece = make_piece(hq, hr, 1)
    plain = make_polytope(piece.constraints, piece.lengths2)
    assert type(plain) is Polytope and not isinstance(plain, Piece)
    assert plain.vertices_s == piece.vertices_s and plain.facets == piece.facets
    labelled = make_polytope(piece.constraints, piece.lengths2, piece.key)
    assert labelled == piece and labelled.name == "V^1_13"


def test_sign_regions_of_124():
    """K+ and K- of candidate 1-2-4: the half-spaces P_j^+ / P_j^-, nonempty open parts, and
    K± ∩ box consistent with K± and the box."""
    cand = paper_data.candidate((1, 2, 4))
    kp, km = sign_regions(cand.hyperplanes)
    m = len(cand.hyperplanes)
    assert [h.name for h in kp.halves] == [f"P{j}+" for j in range(1, m + 1)]
    assert [h.name for h in km.halves] == [f"P{j}-" for j in range(1, m + 1)]
    assert kp.nonempty and km.nonempty
    for K in (kp, km):
        box = K.in_box
        assert type(box) is Polytope and box.full_dimensional
        assert box.constraints == K.halves + K.box
        assert all(K.contains(v) for v in box.vertices_s)
    # outside the box K+ goes on: s = (0, 2, 2) is in K+ (l2 + l4 > 17/2) but not in the box
    far = (F(0), F(2), F(2))
    assert kp.contains(far) and not kp.in_box.contains_s(far)


def test_in_gfpr_reads_exact_texts_as_the_numbers_they_print():
    """A point given as exact texts ("5/2", "sqrt(2)") is judged as the same point in numbers."""
    from exactgrasp import analyze_candidate, friction_coefficients, in_gfpr, make_polygon
    poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
    c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
    assert in_gfpr(c.hyperplanes, ["5/2", "3", 3]) is in_gfpr(c.hyperplanes, [Fraction(5, 2), 3, 3])
    assert in_gfpr(c.hyperplanes, ["5/2", "3", 3]) is True
    assert in_gfpr(c.hyperplanes, ["0", "0", "0"]) is False

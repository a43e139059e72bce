"""Largest inscribed balls (balls.py, eqs. 39-53): pinned values on the paper's object, the two
exact methods against each other, against scipy's float Chebyshev LP, against a float
re-implementation of the canonical (lexicographic max-min) centre, and an exact optimality
certificate recomputed in sympy.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import random
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

import oracles
import paper_data
import strategies as sg
from exactgrasp.core import balls
from exactgrasp.core.balls import inscribed_ball, lp_ball, paper_ball
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import make_piece

SQ2 = sqrt(2)

# the three balls of eqs. (66)-(68), verified below (float LP, sympy certificate)
PINNED = {
    (1, 2, 2): (5 * SQ2 / 4, "1.768"),
    (1, 4, 2): (Fraction(-48, 41) + 80 * SQ2 / 41, "1.589"),
    (2, 3, 1): (Fraction(-81, 46) + 54 * SQ2 / 23, "1.559"),
}

# the paper's enumeration on candidate 1-2-4: (tried, solvable, inscribed) per piece
COUNTS_124 = {
    (1, 2, 2): (70, 52, 10), (1, 3, 1): (70, 63, 3), (1, 3, 2): (70, 63, 4),
    (1, 4, 2): (70, 63, 5), (2, 3, 1): (70, 63, 6), (2, 4, 1): (70, 63, 4),
    (2, 4, 2): (70, 63, 2), (3, 4, 1): (70, 67, 3), (3, 4, 2): (70, 67, 5),
}


def _hyper(cand):
    return {h.label: h for h in cand.hyperplanes}


def _pieces(cand):
    return {p.piece.key: p for p in cand.pieces}


def _q(x: Fraction):
    return sympy.Rational(x.numerator, x.denominator)


def _sym_sign(e) -> int:
    """Exact sign of a sympy expression in a square-root field (radsimp + expand; nonzero values
    are then evaluated to 60 digits and must be clearly away from 0)."""
    e = sympy.expand(sympy.radsimp(e))
    if e == 0:
        return 0
    v = e.evalf(60)
    assert abs(v) > sympy.Float("1e-40", 60), e
    return 1 if v > 0 else -1


def _same_ball(a, b) -> bool:
    return a.radius == b.radius and a.center_s == b.center_s and a.center_l == b.center_l


def _check_float(hq, hr, side, ball, piece=None):
    r, _ = oracles.chebyshev_float(hq, hr, side)
    assert math.isclose(r, float(ball.radius), rel_tol=1e-7, abs_tol=1e-12)
    piece = piece or make_piece(hq, hr, side)
    radii, centre = oracles.lexicographic_centre_float(hq, hr, side, rows=piece.facets)
    exact_centre = np.array([float(v) for v in ball.center_l])
    assert np.max(np.abs(centre - exact_centre)) <= 1e-6 * max(1.0, np.max(np.abs(exact_centre)))


# -- the paper's object -----------------------------------------------------------------------

@pytest.mark.parametrize("key", sorted(PINNED))
def test_paper_radii_exact_and_to_three_decimals(key):
    c = paper_data.candidate((1, 2, 4))
    pr = _pieces(c)[key]
    value, printed = PINNED[key]
    assert pr.radius == value
    # "agrees to 3 decimals", decided exactly: |r - printed| <= 0.0005
    assert abs(pr.radius - Fraction(printed)) <= Fraction(5, 10000)
    hq, hr = _hyper(c)[key[0]], _hyper(c)[key[1]]
    r, _ = oracles.chebyshev_float(hq, hr, key[2])
    assert abs(r - float(value)) <= 1e-9


@pytest.mark.parametrize("key", sorted(PINNED))
def test_paper_ball_exact_certificate_sympy(key):
    """In sympy, not exactgrasp's Radical: the ball at the reported centre lies in the piece
    (distance >= r to all 8 planes, rebuilt from the hyperplanes), and a dual certificate on the
    tight planes proves r maximal: y >= 0, sum y_j u_j = 0, sum y_j = 1 (u_j unit normals)."""
    c = paper_data.candidate((1, 2, 4))
    pr = _pieces(c)[key]
    hq, hr = _hyper(c)[key[0]], _hyper(c)[key[1]]
    rows = oracles.halfspaces_s(hq, hr, key[2])
    L = [sympy.sqrt(_q(x)) for x in hq.lengths2]
    centre = [v.to_sympy() for v in pr.ball.center_l]
    r = PINNED[key][0].to_sympy()
    units, tight = [], []
    for j, (cc, c0) in enumerate(rows):
        a = [_q(x) / Li for x, Li in zip(cc, L)]  # c . s + c0 = a . l + c0
        na = sympy.sqrt(sum(x ** 2 for x in a))
        units.append([x / na for x in a])
        dist = (sum(x * y for x, y in zip(a, centre)) + _q(c0)) / na
        s = _sym_sign(dist - r)
        assert s >= 0, (j, dist)
        if s == 0:
            tight.append(j)
    n = len(L)
    # V^2_12 is a slab (P1 parallel to P2): only its two walls touch the ball, the Chebyshev
    # centre is not unique; the other two balls touch n + 1 = 4 planes.
    assert tight == {(1, 2, 2): [0, 1], (1, 4, 2): [0, 1, 3, 6], (2, 3, 1): [0, 1, 2, 6]}[key]
    ys = sympy.symbols(f"y0:{len(tight)}")
    eqs = [sum(y * units[j][i] for y, j in zip(ys, tight)) for i in range(n)]
    eqs.append(sum(ys) - 1)
    sol = sympy.solve(eqs, ys, dict=True)
    assert len(sol) == 1 and len(sol[0]) == len(ys)
    assert all(_sym_sign(sol[0][y]) >= 0 for y in ys)


def test_canonical_centre_of_v2_12():
    """The lexicographic max-min centre (balls.py), by hand: r_1 = 5*sqrt(2)/4 fixes the slab
    walls 7/2 <= l2 + l4 <= 17/2 and puts the centre on l2 + l4 = 6; among those centres the
    smallest other distance min(l1, 5 - l1, l2, 11 - l2, l4, 6 - l4) is at most 5/2 (from l1) and
    5/2 is reached exactly for l1 = 5/2 with l2, l4 >= 5/2; fixing l1's faces, the next stage
    maximises min(l2, l4, 11 - l2, 6 - l4) on l2 + l4 = 6: l2 = l4 = 3 (value 3)."""
    pr = _pieces(paper_data.candidate((1, 2, 4)))[(1, 2, 2)]
    assert pr.ball.center_l == (Fraction(5, 2), 3, 3)
    assert pr.ball.center_s == (Fraction(1, 2), Fraction(3, 11), Fraction(1, 2))
    hq, hr = _hyper(paper_data.candidate((1, 2, 4)))[1], _hyper(paper_data.candidate((1, 2, 4)))[2]
    radii, centre = oracles.lexicographic_centre_float(hq, hr, 2)
    assert np.allclose(radii, [5 * 2 ** 0.5 / 4, 2.5, 3.0], atol=1e-9)
    assert np.allclose(centre, [2.5, 3, 3], atol=1e-9)


def test_pinned_centres_of_v2_14_and_v1_23():
    P = _pieces(paper_data.candidate((1, 2, 4)))
    assert P[(1, 4, 2)].ball.center_l == (Fraction(253, 41) - 80 * SQ2 / 41,
                                          Fraction(473, 82) - 32 * SQ2 / 41,
                                          Fraction(-48, 41) + 80 * SQ2 / 41)
    assert P[(2, 3, 1)].ball.center_l == (Fraction(-81, 46) + 54 * SQ2 / 23,
                                          Fraction(229, 23) - 189 * SQ2 / 46,
                                          Fraction(-81, 46) + 54 * SQ2 / 23)


def test_methods_agree_on_every_piece_of_the_paper_object():
    """(a) and (b) give identical radius and centre on all 100 pieces of the 4 candidates (71
    full-dimensional), and both agree with scipy's LP and the float lexicographic centre."""
    full = flat = 0
    for cand in paper_data.analysis().candidates:
        H = _hyper(cand)
        for pr in cand.pieces:
            p = pr.piece
            a, counts = paper_ball(p)
            b = lp_ball(p)
            if not p.full_dimensional:
                assert a is None and b is None and pr.ball is None and pr.radius == 0
                assert counts.tried == 0
                flat += 1
                continue
            full += 1
            assert _same_ball(a, b), (cand.labels, p.name)
            assert _same_ball(a, pr.ball)
            assert a.method == "enumeration" and b.method in ("lp", "lp-fallback")
            # n = 3, J = 8 hyperplanes: C(8, 4) = 70 subsets, always
            assert counts.tried == 70
            assert 1 <= counts.inscribed <= counts.solvable <= counts.tried
            _check_float(H[p.q], H[p.r], p.side, a)
            Ls = [sqrt(x) for x in p.lengths2]
            assert a.center_l == tuple(L * x for L, x in zip(Ls, a.center_s))
    assert (full, flat) == (71, 29)


def test_enumeration_counts_of_candidate_124():
    """Pinned counts, recomputed in floats: a subset is solvable when its (n+1) x (n+1) system
    [u_j, -1] is nonsingular, inscribed when its solution has r >= 0 and is at distance >= r
    from all 8 planes (eq. 51). The float decisions are checked to be far from ambiguous."""
    cand = paper_data.candidate((1, 2, 4))
    H = _hyper(cand)
    for key, want in COUNTS_124.items():
        pr = _pieces(cand)[key]
        assert dataclasses.astuple(paper_ball(pr.piece)[1]) == want
        A, b = oracles.halfspaces_l_float(H[key[0]], H[key[1]], key[2])
        nrm = np.linalg.norm(A, axis=1)
        U, beta = -A / nrm[:, None], b / nrm  # distance_j(l) = U_j . l + beta_j
        solvable = inscribed = 0
        for S in itertools.combinations(range(8), 4):
            M = np.c_[U[list(S)], -np.ones(4)]
            d = abs(np.linalg.det(M))
            assert d < 1e-12 or d > 1e-4
            if d < 1e-12:
                continue
            solvable += 1
            x = np.linalg.solve(M, -beta[list(S)])
            slack = U @ x[:3] + beta - x[3]
            worst = min(slack.min(), x[3])
            assert worst > -1e-12 or worst < -1e-6
            inscribed += worst > -1e-12
        assert (70, solvable, inscribed) == want, key


def test_lower_dimensional_pieces_have_no_ball():
    P = _pieces(paper_data.candidate((1, 2, 4)))
    for key in [(1, 4, 1), (2, 3, 2)]:  # single points
        assert P[key].piece.dimension == 0
        assert paper_ball(P[key].piece) == (None, balls.EnumerationCounts())
        assert lp_ball(P[key].piece) is None and P[key].radius == 0
    assert paper_ball(P[(1, 2, 1)].piece)[0] is None  # empty


def _shuffled(piece, rng):
    perm = list(range(len(piece.constraints)))
    rng.shuffle(perm)  # new position k holds old constraint perm[k]
    where = {old: new for new, old in enumerate(perm)}
    return dataclasses.replace(piece, constraints=tuple(piece.constraints[i] for i in perm),
                               facets=tuple(sorted(where[i] for i in piece.facets)),
                               equalities=tuple(sorted(where[i] for i in piece.equalities)),
                               tight_masks=tuple(piece.tight_masks[i] for i in perm)
                               if piece.tight_masks else ())


def test_centre_independent_of_constraint_order_paper():
    """Shuffling Piece.constraints changes neither radius nor centre (both methods): all pieces
    of 1-2-4, and the four pieces of 1-2-3 whose Chebyshev centres are not unique."""
    rng = random.Random(1234)
    ties = [(2, 6, 2), (3, 6, 2), (2, 5, 2), (3, 5, 2)]
    prs = [pr for pr in paper_data.candidate((1, 2, 4)).pieces if pr.ball is not None]
    prs += [_pieces(paper_data.candidate((1, 2, 3)))[k] for k in ties]
    for pr in prs:
        for _ in range(2):
            q = _shuffled(pr.piece, rng)
            assert _same_ball(lp_ball(q), pr.ball)
            assert _same_ball(paper_ball(q)[0], pr.ball)
    v212 = _pieces(paper_data.candidate((1, 2, 4)))[(1, 2, 2)].piece
    for _ in range(10):
        q = _shuffled(v212, rng)
        assert lp_ball(q).center_l == (Fraction(5, 2), 3, 3)
        assert paper_ball(q)[0].center_l == (Fraction(5, 2), 3, 3)


def test_lp_falls_back_to_enumeration_when_the_float_basis_is_wrong(monkeypatch):
    """A wrong or missing float basis is caught by the exact certificate; the result is then
    the enumeration's, identical."""
    P = _pieces(paper_data.candidate((1, 2, 4)))
    for key in [(1, 2, 2), (1, 4, 2), (2, 3, 1)]:
        piece, want = P[key].piece, P[key].ball
        for bad in ([0, 1, 2, 3], [4, 5, 6, 7], None, [0, 1]):
            monkeypatch.setattr(balls, "lp_basis_float", lambda rows, obj, bad=bad: bad)
            got = lp_ball(piece)
            assert got.method == "lp-fallback"
            assert _same_ball(got, want)
    monkeypatch.undo()
    # a basis that is primal feasible but not optimal must not be certified: of the 4-subsets
    # of V^2_14's facets, only its tight set (found in sympy above) passes the certificate
    piece = P[(1, 4, 2)].piece
    certified = []
    for B in itertools.combinations(range(len(piece.facets)), 4):
        monkeypatch.setattr(balls, "lp_basis_float", lambda rows, obj, B=B: list(B))
        if lp_ball(piece).method == "lp":
            certified.append(tuple(piece.facets[i] for i in B))
    monkeypatch.undo()
    assert certified == [(0, 1, 3, 6)]


def test_inscribed_ball_dispatch():
    piece = _pieces(paper_data.candidate((1, 2, 4)))[(2, 3, 1)].piece
    assert inscribed_ball(piece, "paper").method == "enumeration"
    assert inscribed_ball(piece).method == "lp"
    assert inscribed_ball(piece).radius == inscribed_ball(piece, "paper").radius


# -- random instances ---------------------------------------------------------------------------

@settings(max_examples=60, deadline=None)
@given(st.sampled_from([2, 3]).flatmap(sg.hyperplane_pairs), st.sampled_from([1, 2]),
       st.randoms(use_true_random=False))
def test_methods_agree_random_hyperplanes(hh, side, rng):
    hq, hr = hh
    piece = make_piece(hq, hr, side)
    a, counts = paper_ball(piece)
    b = lp_ball(piece)
    if not piece.full_dimensional:
        assert a is None and b is None
        return
    n = len(hq.c)
    assert counts.tried == math.comb(2 * n + 2, n + 1)
    assert _same_ball(a, b)
    assert _same_ball(lp_ball(_shuffled(piece, rng)), a)
    _check_float(hq, hr, side, a)


def _candidate_pieces(fingers, convex):
    @settings(max_examples=25 if fingers == 3 else 30, deadline=None)
    @given(sg.candidates(fingers, convex=convex), st.data())
    def check(pmc, data):
        _, _, cand = pmc
        H = cand.hyperplanes
        keys = [(a, b, s) for a in range(len(H)) for b in range(a + 1, len(H)) for s in (1, 2)]
        for a, b, side in data.draw(st.lists(st.sampled_from(keys), min_size=1, max_size=3,
                                             unique=True)):
            piece = make_piece(H[a], H[b], side)
            pa, _ = paper_ball(piece)
            pb = lp_ball(piece)
            if not piece.full_dimensional:
                assert pa is None and pb is None
                continue
            assert _same_ball(pa, pb)
            _check_float(H[a], H[b], side, pa)
    return check


@pytest.mark.parametrize("fingers,convex", [(2, True), (2, False), (3, True), (3, False)])
def test_methods_agree_random_polygons(fingers, convex):
    _candidate_pieces(fingers, convex)()


def test_implicit_active_rows_agree_with_cddlib():
    """The implicit equalities of the LP stages' optimal cones decided in one dimension or for
    two rows (balls._implicit_active) are cddlib's, on random small rational cones (many of
    them degenerate: repeated, opposite and zero rows)."""
    import random

    from exactgrasp.core import balls
    from exactgrasp.core.cddlib import implicit_equalities
    from exactgrasp.core.linalg import rank

    F = Fraction
    rng = random.Random(7)
    decided = 0
    for _ in range(600):
        d = rng.randint(1, 4)
        base = [[F(rng.randint(-2, 2)) for _ in range(d)] for _ in range(3)]
        rows = []
        for _ in range(rng.randint(2, 6)):  # new rows, or multiples (of either sign) of others
            if rows and rng.random() < 0.4:
                rows.append(tuple(F(rng.choice([-2, -1, 1, 3])) * x for x in rng.choice(rows)))
            else:
                rows.append(tuple(rng.choice(base + [[F(rng.randint(-3, 3)) for _ in range(d)]])))
        active = sorted(rng.sample(range(len(rows)), rng.randint(1, len(rows))))
        surely = set(rng.sample(active, rng.randint(0, len(active))))
        expected = set(surely)
        if len(surely) < len(active) and rank([rows[i] for i in sorted(surely)] or
                                              [[F(0)] * d]) < d:
            lin = {k for k, i in enumerate(active) if i in surely}
            expected |= {active[k] for k in implicit_equalities([rows[i] for i in active], lin)}
        got = set(surely)
        if len(surely) < len(active):
            got |= balls._implicit_active(rows, active, surely, d)
        assert got == expected, (rows, active, surely)
        decided += got != set(surely)
    assert decided > 50  # the cases met include implicit equalities beyond the fixed rows

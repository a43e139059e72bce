"""The Stable GFPR (stable.py): largest radius, exact ties broken by the larger volume, then by
(q, r, side); contact points; the ranking of candidates.
"""

from __future__ import annotations

import math
from fractions import Fraction

import pytest

import oracles
import paper_data
from exactgrasp.core.balls import Ball, lp_ball, paper_ball
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import make_piece
from exactgrasp.core.stable import (PieceResult, choose_stable, contact_points, rank_key_compare,
                               tie_ranked)
from exactgrasp.core.volume import volume_l, volume_s

F = Fraction
SQ2 = sqrt(2)


def _pieces(cand):
    return {p.piece.key: p for p in cand.pieces}


def _hyper(cand):
    return {h.label: h for h in cand.hyperplanes}


# -- candidate 1-2-4 ------------------------------------------------------------------------------

def test_stable_gfpr_of_124_and_contact_points():
    """Stable GFPR V^2_12, centre l = (5/2, 3, 3); on edge 1 (from (2,7), t = (0,-1)):
    (2, 7 - 5/2); edge 2 (from (2,2), t = (1,0)): (2 + 3, 2); edge 4 (from (8,7), t = (-1,0)):
    (8 - 3, 7)."""
    c = paper_data.candidate((1, 2, 4))
    assert c.stable.piece.key == (1, 2, 2) and c.stable.piece.name == "V^2_12"
    assert c.stable.radius == 5 * SQ2 / 4 and c.stable.volume == F(1075, 8)
    assert c.contact_points() == [(2, F(9, 2)), (5, 2), (5, 7)]
    assert contact_points(c.edges, c.stable.ball.center_s) == c.contact_points()
    # r_i = r_0i + l_i t_i with the unit t_i, in Radicals
    for e, li, p in zip(c.edges, c.stable.ball.center_l, c.contact_points()):
        assert (e.start[0] + li * e.t[0], e.start[1] + li * e.t[1]) == p
    # the next two of eqs. (67)-(68) are strictly smaller, exactly
    order = [p.piece.key for p in tie_ranked(c.pieces)]
    assert order[:3] == [(1, 2, 2), (1, 4, 2), (2, 3, 1)]


def test_stable_with_the_paper_method_is_the_same():
    """analyze(method="paper") chooses the same pieces with identical balls."""
    from exactgrasp.core.analysis import analyze_candidate
    c = analyze_candidate(paper_data.polygon(), paper_data.mus(), (1, 2, 4), method="paper")
    ref = paper_data.candidate((1, 2, 4))
    assert c.stable.piece.key == ref.stable.piece.key
    assert c.stable.ball.center_l == ref.stable.ball.center_l
    assert [p.piece.key for p in tie_ranked(c.pieces)] == [p.piece.key for p in
                                                           tie_ranked(ref.pieces)]


# -- the exact tie of candidate 1-2-3 --------------------------------------------------------------

TIE_123 = {  # piece -> volume (arc length); all four have radius exactly 5/2 = L_1 / 2
    (2, 6, 2): F(2957, 16) * SQ2,
    (3, 6, 2): F(17063, 96) * SQ2,
    (2, 5, 2): F(47727, 280) * SQ2,
    (3, 5, 2): F(141161, 864) * SQ2,
}


def test_exact_radius_tie_in_123_broken_by_volume():
    """Four pieces tie at radius 5/2: the box bound 0 <= l_1 <= L_1 = 5 caps every radius at
    5/2, and each piece has a centre at distance >= 5/2 from all its planes (checked exactly).
    The volume decides: V^2_26, 2957*sqrt(2)/16."""
    c = paper_data.candidate((1, 2, 3))
    P = _pieces(c)
    assert c.edges[0].length2 == 25
    H = _hyper(c)
    for key, vol in TIE_123.items():
        pr = P[key]
        assert pr.radius == F(5, 2)
        assert pr.volume == vol
        # independent lower bound: the reported centre is at distance >= 5/2 from every plane
        for con in pr.piece.constraints:
            assert con.slack(pr.ball.center_s) >= F(5, 2) * sqrt(con.nu2)
        assert pr.ball.center_l[0] == F(5, 2)
        # the volume also by lrs (exact) and as vol_s * L1 L2 L3 = vol_s * 5 * 11 * 5 sqrt(2)
        hq, hr = H[key[0]], H[key[1]]
        if oracles.lrs_available():
            assert oracles.lrs_volume(oracles.halfspaces_s(hq, hr, key[2])) * 275 * SQ2 == vol
        assert volume_s(pr.piece) * 275 * SQ2 == vol
        # the float LP cannot see a difference between the four radii
        r, _ = oracles.chebyshev_float(hq, hr, key[2])
        assert abs(r - 2.5) < 1e-12
    # every other piece is strictly smaller
    others = [p for k, p in P.items() if k not in TIE_123 and p.ball is not None]
    assert all(p.radius < F(5, 2) for p in others)
    assert max(others, key=lambda p: float(p.radius)).radius == F(189, 32) - F(27, 32) * sqrt(17)
    # the decision
    assert c.stable.piece.key == (2, 6, 2) and c.stable.piece.name == "V^2_26"
    assert [p.piece.key for p in tie_ranked(c.pieces)[:4]] == sorted(
        TIE_123, key=lambda k: TIE_123[k], reverse=True)
    # floats alone: the four radii are the same double, so radius order is no order at all
    assert len({float(P[k].radius) for k in TIE_123}) == 1
    vols = sorted(float(v) for v in TIE_123.values())
    assert min(b - a for a, b in zip(vols, vols[1:])) > 9  # the volumes are far apart


def test_tie_123_with_both_methods():
    P = _pieces(paper_data.candidate((1, 2, 3)))
    for key in TIE_123:
        a, _ = paper_ball(P[key].piece)
        b = lp_ball(P[key].piece)
        assert a.radius == b.radius == F(5, 2) and a.center_s == b.center_s


# -- radii closer than a double can tell ---------------------------------------------------------

def _sqrt2_convergent_below(min_q: int) -> tuple[int, int]:
    p, q = 1, 1
    while True:
        p, q = p + 2 * q, p + q
        if q > min_q and p * p < 2 * q * q:
            return p, q


def test_radii_below_float_resolution_real_pieces():
    """Two pieces over one box 100 x 100: A = {50 <= l1 + l2 <= 52}, radius sqrt(2)/2, area 102;
    B = {10 <= l1 <= 10 + p/q} with p/q < sqrt(2) a convergent (q > 10^10), radius p/(2q), area
    100 p/q ~ 141.4. r_A - r_B ~ 1e-22: the same double. Exactly, A has the larger radius and is
    the Stable GFPR, although it has the smaller volume (a float comparison would tie on the
    radius and pick B by volume)."""
    p, q = _sqrt2_convergent_below(10 ** 10)
    L2 = (F(10000), F(10000))
    h1 = Hyperplane(1, (F(100), F(100)), F(-50), L2)
    h2 = Hyperplane(2, (F(100), F(100)), F(-52), L2)
    h3 = Hyperplane(3, (F(100), F(0)), F(-10), L2)
    h4 = Hyperplane(4, (F(100), F(0)), F(-10) - F(p, q), L2)
    A, B = make_piece(h1, h2, 1), make_piece(h3, h4, 1)
    results = []
    for piece, radius, vol in [(A, SQ2 / 2, F(102)), (B, F(p, 2 * q), F(100 * p, q))]:
        ball, _ = paper_ball(piece)
        assert ball.radius == radius and lp_ball(piece).radius == radius
        assert volume_l(piece) == vol
        results.append(PieceResult(piece, volume_l(piece), ball))
    ra, rb = results[0].radius, results[1].radius
    assert float(ra) == float(rb) and ra > rb
    assert 0 < float(ra - rb) < 1e-20
    assert choose_stable(results) is results[0]
    assert choose_stable(results[::-1]) is results[0]
    # what a float ranking (radius, then volume) would do
    float_pick = max(results, key=lambda r: (float(r.radius), float(r.volume)))
    assert float_pick is results[1]


def _fake(piece, radius, volume) -> PieceResult:
    return PieceResult(piece, Radical(volume), Ball(Radical(radius), (), ()))


def test_choose_stable_crafted_results():
    P = _pieces(paper_data.candidate((1, 2, 4)))
    a, b, c = P[(1, 2, 2)].piece, P[(1, 3, 1)].piece, P[(3, 4, 2)].piece
    eps = F(1, 10 ** 30)
    # radius differs by 1e-30: the larger radius wins although its volume is smaller
    x, y = _fake(a, 1, 10), _fake(b, 1 + eps, 1)
    assert float(x.radius) == float(y.radius)
    assert choose_stable([x, y]) is y and choose_stable([y, x]) is y
    # equal radii, volumes differ by 1e-30: the larger volume wins
    x, y = _fake(a, 1, 10 + eps), _fake(b, 1, 10)
    assert choose_stable([x, y]) is x and choose_stable([y, x]) is x
    # radius and volume equal: the smallest (q, r, side) wins, whatever the order
    x, y, z = _fake(c, 2, 5), _fake(b, 2, 5), _fake(a, 2, 5)
    assert choose_stable([x, y, z]) is z and choose_stable([z, y, x]) is z
    assert tie_ranked([x, y, z]) == [z, y, x]
    # flat pieces never win; none full-dimensional -> None
    flat = PieceResult(P[(1, 4, 1)].piece, Radical(0), None)
    assert choose_stable([flat]) is None and choose_stable([]) is None
    assert choose_stable([flat, x]) is x and tie_ranked([flat, x]) == [x]
    # a radius that is a sum of square roots against a rational less than 1e-30 below it
    r = SQ2 + sqrt(3)
    q = _rational_below(r, eps)
    assert 0 < r - q < eps
    x, y = _fake(a, r, 1), _fake(b, q, 100)
    assert float(x.radius) == float(y.radius)
    assert choose_stable([y, x]) is x


def _rational_below(r: Radical, eps: Fraction) -> Fraction:
    """lo < r < lo + eps by bisection with exact comparisons (r irrational)."""
    lo, hi = F(math.floor(float(r)) - 1), F(math.floor(float(r)) + 2)
    while hi - lo >= eps:
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if mid < r else (lo, mid)
    return lo


# -- ranking across candidates -------------------------------------------------------------------

def test_ranking_of_the_paper_candidates():
    """Stable radii: 2-3-4 ~ 2.853 (V^1_23), 1-2-3 = 5/2 (V^2_26), 1-2-4 = 5 sqrt(2)/4
    (V^2_12), 1-3-4 ~ 0.553 (V^2_24); best is 2-3-4."""
    a = paper_data.analysis()
    assert [c.labels for c in a.ranking] == [(2, 3, 4), (1, 2, 3), (1, 2, 4), (1, 3, 4)]
    assert [c.stable.piece.name for c in a.ranking] == ["V^1_23", "V^2_26", "V^2_12", "V^2_24"]
    assert a.best.labels == (2, 3, 4)
    s = a.best.stable
    assert s.radius == (F(783, 4) - 135 * SQ2 + F(189, 4) * sqrt(17) - F(135, 4) * sqrt(34))
    H = _hyper(a.best)
    r, _ = oracles.chebyshev_float(H[2], H[3], 1)
    assert abs(r - float(s.radius)) < 1e-9
    for c in a.candidates:  # each stable piece is a max of its candidate, checked by floats too
        best_float = max(oracles.chebyshev_float(_hyper(c)[p.piece.q], _hyper(c)[p.piece.r],
                                            p.piece.side)[0]
                         for p in c.pieces if p.ball is not None)
        assert abs(best_float - float(c.stable.radius)) < 1e-9


def test_rank_key_compare():
    P = _pieces(paper_data.candidate((1, 2, 4)))
    a, b = P[(1, 2, 2)].piece, P[(1, 3, 1)].piece
    big, small = _fake(a, 2, 1), _fake(b, 1, 100)
    assert rank_key_compare((big, (1, 2)), (small, (0, 1))) < 0
    assert rank_key_compare((small, (0, 1)), (big, (1, 2))) > 0
    tie1, tie2 = _fake(a, 1, 5), _fake(b, 1, 5)
    assert rank_key_compare((tie1, (1, 2, 4)), (tie2, (1, 3, 4))) < 0
    assert rank_key_compare((_fake(a, 1, 6), (2, 3)), (tie2, (1, 3))) < 0
    assert rank_key_compare((None, (1, 2)), (small, (3, 4))) > 0
    assert rank_key_compare((small, (3, 4)), (None, (1, 2))) < 0
    assert rank_key_compare((None, (1, 2)), (None, (3, 4))) < 0


@pytest.mark.parametrize("labels", [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)])
def test_stable_is_the_maximum(labels):
    c = paper_data.candidate(labels)
    s = c.stable
    for p in c.pieces:
        if p.ball is None:
            continue
        assert p.radius <= s.radius
        if p.radius == s.radius:
            assert p.volume <= s.volume
            if p.volume == s.volume:
                assert s.piece.key <= p.piece.key

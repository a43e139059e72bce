"""Tests of exactgrasp.core.cone: graspable candidates and span vectors h_1j (eqs. 4-8).

Oracles: section 5.1 (all four 3-edge combinations are candidates; eq. (56) for 1-2-4, whose
canonical rational rays are derived by hand below), geometric reasoning for graspable and
non-graspable examples, and -- on random rational polygons -- agreement of cddlib's double
description with the independent support enumeration, plus the defining properties of a ray.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import paper_data
from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.cone import canonical_ray, extreme_rays_cdd, extreme_rays_supports, support
from exactgrasp.core.friction import cone_columns, friction_coefficients
from exactgrasp.core.hyperplanes import paper_k
from exactgrasp.core.linalg import rank
from exactgrasp.core.numbers import sqrt
from exactgrasp.core.polygon import make_polygon

from strategies import mu_lists, polygons

F = Fraction
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
HALF_MILLI = F(5, 10000)


def E1_of(cols):
    return [[c.v[0] for c in cols], [c.v[1] for c in cols]]


def candidate_cols(vertices, mu, labels):
    poly = make_polygon(vertices)
    mus = friction_coefficients(mu, len(poly.edges))
    return cone_columns([poly.edge(i) for i in labels], mus)


def check_ray(E1, r):
    """r >= 0, nonzero, E1 r = 0, support <= 3, extreme, canonical (primitive integers)."""
    assert all(x >= 0 for x in r) and any(r)
    assert all(sum(row[i] * r[i] for i in range(len(r))) == 0 for row in E1)
    S = support(r)
    assert 2 <= len(S) <= 3
    # extreme: the support's columns have a one-dimensional null space
    assert rank([[row[i] for i in S] for row in E1]) == len(S) - 1
    assert all(x.denominator == 1 for x in r)
    assert math.gcd(*(int(x) for x in r)) == 1


# ------------------------------------------------------------------------------ the paper

def test_paper_all_three_edge_combinations_are_candidates():
    poly = make_polygon(PAPER)
    mus = friction_coefficients("1/2", 4)
    for labels in itertools.combinations(range(1, 5), 3):
        cols = cone_columns([poly.edge(i) for i in labels], mus)
        E1 = E1_of(cols)
        rays = extreme_rays_cdd(E1)
        assert rays, labels
        assert rays == extreme_rays_supports(E1)
        for r in rays:
            check_ray(E1, r)


def test_paper_124_span_vectors():
    cols = candidate_cols(PAPER, "1/2", (1, 2, 4))
    names = [c.name for c in cols]
    assert names == ["k11", "k12", "k21", "k22", "k41", "k42"]
    E1 = E1_of(cols)
    rays = extreme_rays_cdd(E1)
    assert [[names[i] for i in support(r)] for r in rays] == [
        ["k21", "k41"], ["k22", "k42"], ["k11", "k21", "k42"], ["k12", "k21", "k42"]]
    # By hand, in the rational basis ê (friction.py): ê21 = (-11/2, 11), ê41 = (3, -6) give
    # 6 ê21 + 11 ê41 = 0; ê11 = (5, 5/2), ê42 = (-3, -6) give 264 ê11 + 90 ê21 + 275 ê42 = 0;
    # ê12 = (5, -5/2) gives 88 ê12 + 50 ê21 + 55 ê42 = 0.
    assert rays == [(0, 0, 6, 0, 11, 0), (0, 0, 0, 6, 0, 11),
                    (264, 0, 90, 0, 0, 275), (0, 88, 50, 0, 0, 55)]
    assert extreme_rays_supports(E1) == rays


def test_paper_124_k_matches_eq56():
    cols = candidate_cols(PAPER, "1/2", (1, 2, 4))
    rays = extreme_rays_cdd(E1_of(cols))
    printed = [  # the columns of eq. (56), rows k11 k12 k21 k22 k41 k42
        ["0.000", "0.000", "0.707", "0.000", "0.707", "0.000"],
        ["0.000", "0.000", "0.000", "0.707", "0.000", "0.707"],
        ["0.566", "0.000", "0.424", "0.000", "0.000", "0.707"],
        ["0.000", "0.566", "0.707", "0.000", "0.000", "0.424"],
    ]
    r2 = sqrt(2)
    exact = [(0, 0, r2 / 2, 0, r2 / 2, 0), (0, 0, 0, r2 / 2, 0, r2 / 2),
             (2 * r2 / 5, 0, 3 * r2 / 10, 0, 0, r2 / 2),
             (0, 2 * r2 / 5, r2 / 2, 0, 0, 3 * r2 / 10)]
    for r, col, ex in zip(rays, printed, exact):
        k = paper_k(r, cols)
        assert sum((x * x for x in k), F(0)) == 1
        assert all(abs(x - F(p)) <= HALF_MILLI for x, p in zip(k, col)), [str(x) for x in k]
        assert k == ex
    assert [str(x) for x in paper_k(rays[2], cols)] == [
        "2*sqrt(2)/5", "0", "3*sqrt(2)/10", "0", "0", "sqrt(2)/2"]


def test_paper_two_finger_candidates():
    # Two fingers hold the object iff some cone edge direction of one edge is opposite to one
    # of the other: with mu = 1/2 (half-angle atan(1/2)) the inward normals must be at least
    # 180 - 2 atan(1/2) ~ 126.9 degrees apart. The normals are (1,0), (0,1), -(1,1)/sqrt2, (0,-1):
    # 1-3 (135), 2-3 (135) and 2-4 (180) qualify; 1-2, 1-4, 3-4 (90, 90, 45) do not.
    poly = make_polygon(PAPER)
    mus = friction_coefficients("1/2", 4)
    graspable = []
    for labels in itertools.combinations(range(1, 5), 2):
        E1 = E1_of(cone_columns([poly.edge(i) for i in labels], mus))
        rays = extreme_rays_cdd(E1)
        assert rays == extreme_rays_supports(E1)
        if rays:
            graspable.append(labels)
    assert graspable == [(1, 3), (2, 3), (2, 4)]
    # 2-4: parallel opposite edges; ê21 = -(11/6) ê41 and ê22 = -(11/6) ê42 are antiparallel
    E1 = E1_of(cone_columns([poly.edge(2), poly.edge(4)], mus))
    assert extreme_rays_cdd(E1) == [(6, 0, 11, 0), (0, 6, 0, 11)]


# ------------------------------------------------------------------------------ (non-)graspable

SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]


def test_square_adjacent_edges_frictionless_not_graspable():
    # normals (0,1) and (-1,0): a (0,1) + b (-1,0) = 0 forces a = b = 0
    E1 = E1_of(candidate_cols(SQUARE, 0, (1, 2)))
    assert E1 == [[0, -1], [1, 0]]
    assert extreme_rays_cdd(E1) == [] == extreme_rays_supports(E1)
    cand = analyze_candidate(make_polygon(SQUARE), (F(0),) * 4, (1, 2))
    assert not cand.graspable and cand.hyperplanes == ()


def test_square_adjacent_edges_friction_threshold():
    # cones of half-angle atan(mu) around perpendicular normals contain opposite directions iff
    # 90 + 2 atan(mu) >= 180, i.e. mu >= 1; at mu = 1 exactly one pair: ê12 = (1,1), ê21 = (-1,-1)
    E1 = E1_of(candidate_cols(SQUARE, 1, (1, 2)))
    assert extreme_rays_cdd(E1) == [(0, 1, 1, 0)] == extreme_rays_supports(E1)
    E1 = E1_of(candidate_cols(SQUARE, "99/100", (1, 2)))
    assert extreme_rays_cdd(E1) == [] == extreme_rays_supports(E1)


def test_square_opposite_edges_frictionless():
    # the only internal force: equal and opposite normal forces
    E1 = E1_of(candidate_cols(SQUARE, 0, (1, 3)))
    assert extreme_rays_cdd(E1) == [(1, 1)] == extreme_rays_supports(E1)


def test_three_edges_in_a_quarter_turn():
    # edges 1, 2, 3 of this pentagon have inward normals at 90, 135 and 180 degrees: with
    # mu = 1/3 the cones span 90 + 2 atan(1/3) ~ 126.9 < 180 degrees, so no nonzero k >= 0
    # balances; at mu = 1 they span exactly 180 and the extreme cone edges are opposite.
    pent = [(0, 0), (2, 0), (3, 1), (3, 3), (0, 3)]
    for mu, expect in (("1/3", False), (0, False), (1, True)):
        E1 = E1_of(candidate_cols(pent, mu, (1, 2, 3)))
        rays = extreme_rays_cdd(E1)
        assert bool(rays) is expect, mu
        assert rays == extreme_rays_supports(E1)
    # at mu = 1: ê11 = (-2,2), ê12 = (2,2), ê21 = (-2,0), ê22 = (0,2), ê31 = (-2,-2),
    # ê32 = (-2,2) span the directions 45..225 degrees; only the two extreme ones, ê12 and
    # ê31, are opposite, so they form the one span vector
    E1 = E1_of(candidate_cols(pent, 1, (1, 2, 3)))
    assert extreme_rays_cdd(E1) == [(0, 1, 0, 0, 1, 0)]


def test_triangle_frictionless_graspable():
    # sum_i L_i n_i = 0 for any closed polygon: with mu = 0 the three normals of a triangle
    # balance with weights proportional to the edge lengths, here 3, 4, 5 (inward ê = L n)
    tri = [(0, 0), (4, 0), (0, 3)]
    E1 = E1_of(candidate_cols(tri, 0, (1, 2, 3)))
    assert extreme_rays_cdd(E1) == [(1, 1, 1)] == extreme_rays_supports(E1)


def test_duplicate_columns_collinear_edges():
    # two collinear edges (same normal) with the opposite edge, mu = 0: two rays, one per
    # collinear edge; the pair of equal columns never forms a ray
    vs = [(0, 0), (1, 0), (2, 0), (2, 2), (0, 2)]
    E1 = E1_of(candidate_cols(vs, 0, (1, 2, 4)))
    assert E1 == [[0, 0, 0], [1, 1, -2]]
    assert extreme_rays_cdd(E1) == [(2, 0, 1), (0, 2, 1)] == extreme_rays_supports(E1)


def test_canonical_ray():
    assert canonical_ray([F(1, 2), F(0), F(3, 4)]) == (2, 0, 3)
    assert canonical_ray([F(6), F(9)]) == (2, 3)


# ------------------------------------------------------------------------------ random

@settings(max_examples=200, deadline=None)
@given(polygons(), st.data())
def test_cdd_agrees_with_support_enumeration(tp, data):
    poly = make_polygon(tp.vertices)
    n = len(poly.edges)
    if data.draw(st.booleans()):
        mus = friction_coefficients(data.draw(mu_lists(n)), n)
    else:
        mus = friction_coefficients(data.draw(st.sampled_from(["0", "1/3", "1/2", "1", "2"])), n)
    for size in (2, 3):
        for labels in itertools.combinations(range(1, n + 1), size):
            cols = cone_columns([poly.edge(i) for i in labels], mus)
            E1 = E1_of(cols)
            rays = extreme_rays_cdd(E1)
            assert rays == extreme_rays_supports(E1), (tp, mus, labels)
            for r in rays:
                check_ray(E1, r)
            # canonical order: by support size, then support
            keys = [(len(support(r)), support(r)) for r in rays]
            assert keys == sorted(keys) and len(set(keys)) == len(keys)

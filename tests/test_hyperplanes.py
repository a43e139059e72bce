"""Tests of exactgrasp.core.hyperplanes: A, b and the boundary hyperplanes P_j (eqs. 13-21).

Oracles: an independent sympy computation from the paper's formulas (14)-(18) with eq. (56)'s
exact columns; the printed eqs. (58)-(61) to 3 decimals (except P_4's first coefficient, which
the paper misprints: see test_p4_printed_first_coefficient); the moment of the internal force
computed directly from the contact points (eq. 3); and exact invariances (translating or
rotating the polygon by a rational rotation leaves every g_j unchanged, scaling by sigma
multiplies it by sigma^2).
"""

from __future__ import annotations

import itertools
from fractions import Fraction

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import paper_data
from exactgrasp.core.cone import extreme_rays_cdd
from exactgrasp.core.friction import cone_columns, friction_coefficients
from exactgrasp.core.hyperplanes import boundary_hyperplane, moment_matrices, paper_k
from exactgrasp.core.linalg import cross
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.polygon import make_polygon

from strategies import mu_lists, polygons, rationals

F = Fraction
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
HALF_MILLI = F(5, 10000)
R2 = sqrt(2)


def close3(x, printed) -> bool:
    return abs(x - F(printed)) <= HALF_MILLI


def candidate(vertices, mus, labels):
    """(edges, cols, rays, hyperplanes) of one combination."""
    poly = make_polygon(vertices)
    if not isinstance(mus, (list, tuple)):
        mus = friction_coefficients(mus, len(poly.edges))
    edges = [poly.edge(i) for i in labels]
    cols = cone_columns(edges, mus)
    rays = extreme_rays_cdd([[c.v[0] for c in cols], [c.v[1] for c in cols]])
    hyps = [boundary_hyperplane(j, edges, cols, r) for j, r in enumerate(rays, 1)]
    return edges, cols, rays, hyps


def paper_124():
    return candidate(PAPER, "1/2", (1, 2, 4))


# ------------------------------------------------------------------------------ the paper

#: eqs. (58)-(61): (normal, offset) as printed
PRINTED = [(("0.000", "0.707", "0.707"), "-6.010"),
           (("0.000", "0.707", "0.707"), "-2.475"),
           (("0.566", "0.424", "0.707"), "-5.303"),
           (("0.506", "0.707", "0.424"), "-4.313")]

#: the exact unit forms the method gives (verified independently in test_sympy_oracle_124)
EXACT = [((0, R2 / 2, R2 / 2), -17 * R2 / 4),
         ((0, R2 / 2, R2 / 2), -7 * R2 / 4),
         ((2 * R2 / 5, 3 * R2 / 10, R2 / 2), -15 * R2 / 4),
         ((2 * R2 / 5, R2 / 2, 3 * R2 / 10), -61 * R2 / 20)]


def test_paper_124_hyperplanes_exact():
    _, _, _, hyps = paper_124()
    assert [h.label for h in hyps] == [1, 2, 3, 4]
    assert [h.unit_form() for h in hyps] == EXACT
    assert [str(h.unit_form()[1]) for h in hyps] == [
        "-17*sqrt(2)/4", "-7*sqrt(2)/4", "-15*sqrt(2)/4", "-61*sqrt(2)/20"]
    # P1 by hand: ray (0,0,6,0,11,0) puts F2 = 6 ê21 = (-33, 66) and F4 = 11 ê41 = (33, -66);
    # c_i = d_i x F_i = (0, 11*66, (-6)(-66)) and c0 = r02 x F2 + r04 x F4 = 198 - 759
    assert (hyps[0].c, hyps[0].c0) == ((0, 726, 396), -561)
    assert hyps[0].normal_l == (0, 66, 66)
    assert hyps[0].lengths2 == (25, 121, 36)
    assert all(sum((x * x for x in h.unit_form()[0]), Radical(0)) == 1 for h in hyps)


def test_paper_124_hyperplanes_vs_printed():
    _, _, _, hyps = paper_124()
    for j, (h, (pn, po)) in enumerate(zip(hyps, PRINTED), 1):
        normal, offset = h.unit_form()
        assert close3(offset, po), (j, str(offset))
        for i, (x, p) in enumerate(zip(normal, pn)):
            if (j, i) == (4, 0):
                continue  # the misprint, pinned below
            assert close3(x, p), (j, i, str(x))


def test_p4_printed_first_coefficient_is_not_what_the_method_gives():
    _, _, _, hyps = paper_124()
    first = hyps[3].unit_form()[0][0]
    assert first == 2 * R2 / 5
    assert close3(first, "0.566")
    assert abs(first - F("0.506")) > F(1, 20)


def test_p4_from_the_papers_own_printed_numbers():
    """Recompute P_4 from the printed k (eq. 56, column 4), e_ij, t_i and r_0i of section 5.

    The coefficient of l_i is sum_c k_ic ([t_i x] e_ic) (eqs. 13-17). With the printed values:
    l1: 0.566 * 0.894 = 0.506, l2: 0.707 * 0.894 = 0.632, l4: 0.424 * 0.894 = 0.379, whose norm
    is 0.894; normalised, (0.566, 0.707, 0.424). So the printed 0.506 is the first coefficient
    before normalisation, while 0.707, 0.424 and the offset are normalised.
    """
    k = {"11": F("0"), "12": F("0.566"), "21": F("0.707"), "22": F("0"), "41": F("0"),
         "42": F("0.424")}
    e = {"11": ("0.894", "0.447"), "12": ("0.894", "-0.447"), "21": ("-0.447", "0.894"),
         "22": ("0.447", "0.894"), "41": ("0.447", "-0.894"), "42": ("-0.447", "-0.894")}
    t = {"1": (0, -1), "2": (1, 0), "4": (-1, 0)}
    r0 = {"1": (2, 7), "2": (2, 2), "4": (8, 7)}
    coef = {i: F(0) for i in "124"}
    const = F(0)
    for name, kk in k.items():
        i = name[0]
        ev = (F(e[name][0]), F(e[name][1]))
        coef[i] += kk * cross(t[i], ev)     # [t_i x] e = -t_y e_x + t_x e_y (eq. 17)
        const += kk * cross(r0[i], ev)     # eq. 18
    a = [coef["1"], coef["2"], coef["4"]]
    assert a == [F("0.506004"), F("0.632058"), F("0.379056")]
    assert close3(a[0], "0.506")           # the printed number, unnormalised
    norm = sqrt(sum((x * x for x in a), F(0)))
    unit = [x / norm for x in a]
    assert close3(unit[0], "0.566") and close3(unit[1], "0.707") and close3(unit[2], "0.424")
    assert abs(unit[0] - F("0.506")) > F(1, 20)
    # the offset agrees with the printed -4.313 up to the rounding of the printed inputs
    assert abs(const / norm - F("-4.313")) < F(5, 1000)


def test_sympy_oracle_124():
    """eqs. (13)-(18) in sympy, with eq. (56)'s exact columns, give EXACT (unit form)."""
    s2 = sp.sqrt(2)
    V = [sp.Matrix(v) for v in PAPER]
    mu = sp.Rational(1, 2)
    E, T, R0 = {}, {}, {}
    for i in (1, 2, 4):
        a, b = V[i - 1], V[i % 4]
        d = b - a
        t = d / sp.sqrt(d.dot(d))
        n = sp.Matrix([-t[1], t[0]])  # the polygon is counter-clockwise (2 * area = 85 > 0)
        e1, e2 = n - mu * t, n + mu * t
        E[i] = (e1 / sp.sqrt(e1.dot(e1)), e2 / sp.sqrt(e2.dot(e2)))
        T[i], R0[i] = t, a
    A = sp.zeros(3, 6)
    b = sp.zeros(1, 6)
    for row, i in enumerate((1, 2, 4)):
        for c in (0, 1):
            A[row, 2 * row + c] = (sp.Matrix([[-T[i][1], T[i][0]]]) * E[i][c])[0]   # eq. 17
            b[0, 2 * row + c] = (sp.Matrix([[-R0[i][1], R0[i][0]]]) * E[i][c])[0]   # eq. 18
    cols56 = [[0, 0, s2 / 2, 0, s2 / 2, 0], [0, 0, 0, s2 / 2, 0, s2 / 2],
              [2 * s2 / 5, 0, 3 * s2 / 10, 0, 0, s2 / 2], [0, 2 * s2 / 5, s2 / 2, 0, 0, 3 * s2 / 10]]
    E1 = sp.Matrix.hstack(*[E[i][c] for i in (1, 2, 4) for c in (0, 1)])
    _, _, _, hyps = paper_124()
    for h, col in zip(hyps, cols56):
        k = sp.Matrix(col)
        assert sp.simplify(E1 * k) == sp.zeros(2, 1)          # a force-balanced internal force
        coef = A * k
        const = (b * k)[0]
        nrm = sp.sqrt(sum(x ** 2 for x in coef))
        normal, offset = h.unit_form()
        for x, y in zip(normal, coef):
            assert sp.simplify(x.to_sympy() - y / nrm) == 0
        assert sp.simplify(offset.to_sympy() - const / nrm) == 0


def test_moment_matrices_paper():
    edges, cols, rays, hyps = paper_124()
    A, b = moment_matrices(edges, cols)
    r5 = sqrt(5) / 5
    # row 1: [t1 x] = (1, 0) times e11 = (2,1)/sqrt5 and e12 = (2,-1)/sqrt5
    assert A[0] == [2 * r5, 2 * r5, 0, 0, 0, 0]
    assert A[1] == [0, 0, 2 * r5, 2 * r5, 0, 0]
    assert A[2] == [0, 0, 0, 0, 2 * r5, 2 * r5]
    # b_ic = r_0i x e_ic, r01 = (2,7), r02 = (2,2), r04 = (8,7)
    assert b == [-12 * r5, -16 * r5, 6 * r5, 2 * r5, -23 * r5, -9 * r5]


# ------------------------------------------------------------------------------ A, b and g

def _g_from_A_b(A, b, k, l):
    """(l^T A + b) k."""
    total = Radical(0)
    for c in range(len(k)):
        coef = b[c] + sum((l[i] * A[i][c] for i in range(len(l))), Radical(0))
        total = total + coef * k[c]
    return total


def _moment(edges, cols, k, l):
    """sum_i r_i x F_i with r_i = r_0i + l_i t_i and F_i = sum_c k_ic e_ic (eq. 3)."""
    total = Radical(0)
    for e, li in zip(edges, l):
        r = (e.start[0] + li * e.t[0], e.start[1] + li * e.t[1])
        fx = sum((kk * c.unit[0] for kk, c in zip(k, cols) if c.edge == e.label), Radical(0))
        fy = sum((kk * c.unit[1] for kk, c in zip(k, cols) if c.edge == e.label), Radical(0))
        total = total + cross(r, (fx, fy))
    return total


def _check_candidate(edges, cols, rays, hyps, ls):
    A, b = moment_matrices(edges, cols)
    for r, h in zip(rays, hyps):
        k_unit = paper_k(r, cols)
        k_raw = [x * c.norm for x, c in zip(r, cols)]   # the same ray in the paper's basis
        lam = 1 / sqrt(sum((x * x * c.length2 for x, c in zip(r, cols)), F(0)))
        assert all(a == lam * x for a, x in zip(k_unit, k_raw))
        normal, offset = h.unit_form()
        for l in ls:
            g = h.g_l(l)
            assert _g_from_A_b(A, b, k_raw, l) == g
            assert _g_from_A_b(A, b, k_unit, l) == lam * g
            assert _moment(edges, cols, k_raw, l) == g
            # P_j^+ = {g_j >= 0}: the unit form is a positive multiple of g_j
            u = offset + sum((a * x for a, x in zip(normal, l)), Radical(0))
            assert u.sign() == g.sign()
            assert u * h.norm_l == g
            # s-coordinates: s_i = l_i / L_i
            assert h.g_s([x / e.length for x, e in zip(l, edges)]) == g


def test_paper_g_equals_l_A_b_k():
    edges, cols, rays, hyps = paper_124()
    ls = [(0, 0, 0), (5, 11, 6), (F(5, 2), 3, 3), (1, F(17, 3), F(1, 7)), (R2, 2 - R2, 3 * R2)]
    _check_candidate(edges, cols, rays, hyps, ls)
    # the paper's Stable GFPR centre l = (5/2, 3, 3) (V^2_12) lies in P_1^- and P_2^+
    g = [h.g_l((F(5, 2), 3, 3)) for h in hyps]
    assert g[0] < 0 < g[1]


@settings(max_examples=40, deadline=None)
@given(polygons(), st.data())
def test_random_g_equals_l_A_b_k(tp, data):
    poly = make_polygon(tp.vertices)
    n = len(poly.edges)
    mus = friction_coefficients(data.draw(mu_lists(n)), n)
    size = data.draw(st.sampled_from([2, 3]) if n >= 3 else st.just(2))
    labels = data.draw(st.sampled_from(list(itertools.combinations(range(1, n + 1), size))))
    edges, cols, rays, hyps = candidate(tp.vertices, mus, labels)
    ls = [tuple(data.draw(rationals(0, 12, 5)) for _ in labels) for _ in range(2)]
    _check_candidate(edges, cols, rays, hyps, ls)


# ------------------------------------------------------------------------------ invariances

@settings(max_examples=40, deadline=None)
@given(polygons(), st.data())
def test_hyperplanes_invariant_under_rigid_motions(tp, data):
    n = len(tp.vertices)
    mus = friction_coefficients(data.draw(mu_lists(n)), n)
    tx, ty = data.draw(rationals(-9, 9, 3)), data.draw(rationals(-9, 9, 3))
    w = data.draw(rationals(-3, 3, 4))
    cs, sn = (1 - w * w) / (1 + w * w), 2 * w / (1 + w * w)   # a rational rotation
    sigma = data.draw(st.sampled_from([F(1), F(2), F(1, 3), F(5, 2)]))
    moved = [(sigma * (cs * x - sn * y) + tx, sigma * (sn * x + cs * y) + ty)
             for x, y in tp.vertices]
    for size in (2, 3):
        for labels in itertools.combinations(range(1, n + 1), size):
            _, _, rays, hyps = candidate(tp.vertices, mus, labels)
            _, _, rays2, hyps2 = candidate(moved, mus, labels)
            assert rays2 == rays
            # the moment of a force-balanced system does not depend on the origin or on a
            # rotation; scaling multiplies arm and force by sigma
            assert [h.c for h in hyps2] == [tuple(sigma ** 2 * x for x in h.c) for h in hyps]
            assert [h.c0 for h in hyps2] == [sigma ** 2 * h.c0 for h in hyps]
            assert [h.unit_form() for h in hyps2] == [
                (u, o * sigma) for u, o in (h.unit_form() for h in hyps)]

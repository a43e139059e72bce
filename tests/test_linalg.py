"""Tests of exactgrasp.core.linalg: exact dense linear algebra over any field.

Oracles: sympy's exact Matrix (rank, rref, nullspace, det, inverse, products) on random rational
matrices drawn by hypothesis; for the square-root field, the generic routines on Radical entries
against the same matrix's rational answers (row and column scaling by nonzero Radicals keeps the
rank; det scales by the product of the factors) and against sympy's division-free determinant.
The rational fast path (python-flint) and the generic path must agree value for value.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from exactgrasp.core.linalg import (cross, det, is_rational_matrix, nullspace, q_inverse,
                                    q_left_null_vector, q_matmul, rank, rref, solve)
from exactgrasp.core.numbers import Radical, sqrt

F = Fraction

#: small rationals, zero often (singular and rank-deficient matrices come up)
_entries = st.one_of(st.just(F(0)), st.fractions(min_value=-9, max_value=9, max_denominator=6))


def matrices(min_rows=1, max_rows=4, min_cols=1, max_cols=4):
    return st.integers(min_rows, max_rows).flatmap(lambda r: st.integers(min_cols, max_cols).flatmap(
        lambda c: st.lists(st.lists(_entries, min_size=c, max_size=c), min_size=r, max_size=r)))


def square(max_n=4):
    return st.integers(1, max_n).flatmap(lambda n: st.lists(
        st.lists(_entries, min_size=n, max_size=n), min_size=n, max_size=n))


def low_rank():
    """Products A B of an r x k and a k x c matrix: rank at most k (often a repeated row)."""
    return st.tuples(st.integers(1, 4), st.integers(1, 3), st.integers(1, 4)).flatmap(
        lambda d: st.tuples(st.lists(st.lists(_entries, min_size=d[1], max_size=d[1]),
                                     min_size=d[0], max_size=d[0]),
                            st.lists(st.lists(_entries, min_size=d[2], max_size=d[2]),
                                     min_size=d[1], max_size=d[1])))


def sym(M) -> sympy.Matrix:
    return sympy.Matrix([[sympy.Rational(x.numerator, x.denominator) for x in row] for row in M])


def frac(x) -> Fraction:
    x = sympy.Rational(x)
    return F(int(x.p), int(x.q))


def as_radicals(M):
    """The same matrix with every entry a Radical: the generic (non-flint) path."""
    return [[Radical(x) for x in row] for row in M]


def _product(A, B):
    return [[sum((a * b for a, b in zip(row, col)), F(0)) for col in zip(*B)] for row in A]


# ------------------------------------------------------------------------------ rationals vs sympy

@settings(max_examples=150, deadline=None)
@given(st.one_of(matrices(), low_rank().map(lambda ab: _product(*ab))))
def test_rank_rref_nullspace_match_sympy(M):
    S = sym(M)
    assert rank(M) == S.rank()
    R, piv = rref(M)
    SR, spiv = S.rref()
    assert piv == list(spiv)
    assert R == [[frac(x) for x in SR.row(i)] for i in range(SR.rows)]
    ns = nullspace(M)
    assert ns == [[frac(x) for x in v] for v in S.nullspace()]
    assert len(ns) == len(M[0]) - rank(M)


@settings(max_examples=150, deadline=None)
@given(square())
def test_det_and_solve_match_sympy(M):
    S = sym(M)
    assert det(M) == frac(S.det())
    b = [F(i + 1, 2) for i in range(len(M))]
    x = solve(M, b)
    if S.det() == 0:
        assert x is None
        assert q_inverse(M) is None
    else:
        assert x == [frac(v) for v in S.LUsolve(sym([[v] for v in b]))]
        assert q_inverse(M) == [[frac(v) for v in S.inv().row(i)] for i in range(S.rows)]


@settings(max_examples=60, deadline=None)
@given(low_rank())
def test_q_matmul_matches_sympy(ab):
    A, B = ab
    P = q_matmul(A, B)
    assert P == [tuple(frac(x) for x in (sym(A) * sym(B)).row(i)) for i in range(len(A))]
    assert all(type(x) is Fraction for row in P for x in row)


@settings(max_examples=80, deadline=None)
@given(st.integers(1, 3).flatmap(lambda k: st.lists(st.lists(_entries, min_size=k, max_size=k),
                                                      min_size=k + 1, max_size=k + 1)))
def test_left_null_vector(M):
    y = q_left_null_vector(M)
    k = len(M[0])
    if sym(M).rank() < k:
        assert y is None
        return
    assert y is not None and any(y)
    assert all(sum((yi * row[j] for yi, row in zip(y, M)), F(0)) == 0 for j in range(k))


# ------------------------------------------------------------------------------ the generic path

@settings(max_examples=100, deadline=None)
@given(matrices())
def test_generic_path_agrees_with_the_rational_fast_path(M):
    G = as_radicals(M)
    assert not is_rational_matrix(G) and is_rational_matrix(M)
    assert rank(G) == rank(M)
    R, piv = rref(G)
    assert (R, piv) == rref(M)
    assert nullspace(G) == nullspace(M)
    if len(M) == len(M[0]):
        assert det(G) == det(M)
        b = [F(1)] * len(M)
        assert solve(G, b) == solve(M, b)


_SCALES = [sqrt(2), 1 + sqrt(3), sqrt(6) / 5, -sqrt(5), 3 - sqrt(2), Radical(F(-2, 3))]


@settings(max_examples=100, deadline=None)
@given(st.one_of(matrices(), low_rank().map(lambda ab: _product(*ab))), st.data())
def test_radical_scaling_keeps_rank_and_nullity(M, data):
    """Row i times s_i, column j times t_j (nonzero Radicals): the rank is that of M, and each
    null vector of the scaled matrix solves it exactly."""
    s = [data.draw(st.sampled_from(_SCALES)) for _ in M]
    t = [data.draw(st.sampled_from(_SCALES)) for _ in M[0]]
    G = [[x * si * tj for x, tj in zip(row, t)] for row, si in zip(M, s)]
    assert rank(G) == sym(M).rank()
    ns = nullspace(G)
    assert len(ns) == len(M[0]) - rank(G)
    for v in ns:
        assert all(sum((a * x for a, x in zip(row, v)), Radical(0)) == 0 for row in G)
    if len(M) == len(M[0]):
        assert det(G) == det(M) * math.prod(s) * math.prod(t)


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 3).flatmap(lambda n: st.lists(
    st.lists(st.tuples(_entries, _entries, st.sampled_from([2, 3, 6])), min_size=n, max_size=n),
    min_size=n, max_size=n)))
def test_radical_det_matches_sympy(rows):
    """Entries a + b sqrt(m): det against sympy's division-free (Berkowitz) determinant."""
    M = [[a + b * sqrt(m) for a, b, m in row] for row in rows]
    S = sympy.Matrix([[sympy.Rational(a.numerator, a.denominator)
                       + sympy.Rational(b.numerator, b.denominator) * sympy.sqrt(m)
                       for a, b, m in row] for row in rows])
    d = det(M)
    expected = sympy.expand(S.det(method="berkowitz"))
    got = d.to_sympy() if isinstance(d, Radical) else sympy.Rational(d.numerator, d.denominator)
    assert sympy.expand(got - expected) == 0


# ------------------------------------------------------------------------------ edge cases

def test_empty_and_degenerate_shapes():
    assert rank([]) == 0 and rank([[]]) == 0
    assert nullspace([], ncols=3) == [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    assert nullspace([], ncols=0) == []
    assert det([]) == 1  # the empty product, as sympy's det of a 0 x 0 matrix
    assert det([[F(0)]]) == 0 and det([[F(5, 3)]]) == F(5, 3)
    assert rref([[0, 0], [0, 0]]) == ([[0, 0], [0, 0]], [])
    assert nullspace([[0, 0]]) == [[1, 0], [0, 1]]
    assert solve([[0, 0], [0, 0]], [0, 0]) is None
    assert solve([[1, 2], [2, 4]], [1, 3]) is None  # singular and inconsistent
    assert solve([[2, 0], [0, 4]], [1, 1]) == [F(1, 2), F(1, 4)]
    assert q_inverse([[1, 2], [2, 4]]) is None


def test_zero_pivot_needs_a_row_swap():
    M = [[0, 1], [1, 0]]
    assert det(M) == -1 and det(as_radicals(M)) == -1
    assert solve(as_radicals(M), [F(3), F(4)]) == [4, 3]
    assert rref(as_radicals([[0, 2], [3, 0]]))[1] == [0, 1]


def test_integer_entries_give_fractions():
    for f in (lambda M: det(M), lambda M: rref(M)[0][0][0], lambda M: solve(M, [1, 1])[0]):
        assert type(f([[2, 1], [1, 1]])) is Fraction


def test_radicals_that_cancel_are_exact_zeros():
    """Zeros that appear only during elimination: row 2 of [[sqrt 2, 1], [2, sqrt 2]] is
    sqrt(2) times row 1, so rank 1 and det = 2 - sqrt(2)*sqrt(2) = 0 only after the products
    (a float elimination leaves about 4e-16); the null vector (1, -sqrt 2) / sqrt 2 up to
    scale. A column zero only after cancellation (sqrt(2)*sqrt(2) - 2) is seen too."""
    M = [[sqrt(2), 1], [2, sqrt(2)]]
    assert rank(M) == 1 and det(M) == 0
    (v,) = nullspace(M)
    assert sqrt(2) * v[0] + v[1] == 0 and 2 * v[0] + sqrt(2) * v[1] == 0 and any(v)
    z = sqrt(2) * sqrt(2) - 2
    M = [[z, sqrt(3)], [z, 2 * sqrt(3)]]
    assert rank(M) == 1 and det(M) == 0
    assert nullspace(M) == [[1, 0]]


def test_cross_is_the_papers():
    """a (x) b = a_x b_y - a_y b_x (eqs. 17-18), antisymmetric, exact on Radicals."""
    assert cross((1, 0), (0, 1)) == 1 and cross((0, 1), (1, 0)) == -1
    a, b = (sqrt(2), F(1, 3)), (F(2), sqrt(2))
    assert cross(a, b) == F(2) - F(2, 3) and cross(a, b) == -cross(b, a)
    for u, v in itertools.product([(1, 2), (3, -1), (0, 0)], repeat=2):
        assert cross(u, v) == -cross(v, u)


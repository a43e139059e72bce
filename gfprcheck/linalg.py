"""Small exact linear algebra over :class:`~gfprcheck.numbers.Num` (and Fractions), division-free.

Matrices here have at most a handful of rows (the dimension n is the finger count, the wrench
space is 3-D), so determinants are expanded along the first row (Laplace): no pivoting and no
division, hence no case analysis on which entry is nonzero. Rank tests look for a nonzero
maximal minor.
"""
from __future__ import annotations

from itertools import combinations

from .numbers import Num


def sgn(x) -> int:
    """The exact sign of a Num or a Fraction/int."""
    return x.sign() if isinstance(x, Num) else (x > 0) - (x < 0)


def dot(u, v) -> Num:
    """The inner product sum u_i v_i."""
    s = 0
    for a, b in zip(u, v):
        s = a * b + s
    return s


def cross2(a, b) -> Num:
    """a ⊗ b = a_x b_y - a_y b_x (the paper's planar cross product, eqs. 17-18)."""
    return a[0] * b[1] - a[1] * b[0]


def sub(u, v) -> list:
    return [a - b for a, b in zip(u, v)]


def scale(c, u) -> list:
    return [c * a for a in u]


def det(rows) -> Num:
    """The determinant of a square matrix, by expansion along the first row."""
    n = len(rows)
    if n == 0:
        return 1
    if n == 1:
        return rows[0][0]
    if n == 2:
        return rows[0][0] * rows[1][1] - rows[0][1] * rows[1][0]
    s = 0
    for j in range(n):
        x = rows[0][j]
        if not isinstance(x, Num) and not x:  # an exact rational zero adds nothing
            continue
        term = x * det([r[:j] + r[j + 1:] for r in rows[1:]])
        s = s + term if j % 2 == 0 else s - term
    return s


def has_rank(rows, k: int) -> bool:
    """Whether the matrix (a list of rows) has rank at least k: some k x k minor is nonzero."""
    if k == 0:
        return True
    if not rows or len(rows) < k or len(rows[0]) < k:
        return False
    for rs in combinations(range(len(rows)), k):
        for cs in combinations(range(len(rows[0])), k):
            if sgn(det([[rows[i][j] for j in cs] for i in rs])) != 0:
                return True
    return False


def parallel_positive(u, v) -> bool:
    """Whether u = c v for some c > 0 (u, v nonzero): all 2x2 minors vanish and u.v > 0."""
    for i in range(len(u)):
        for j in range(i + 1, len(u)):
            if sgn(u[i] * v[j] - u[j] * v[i]) != 0:
                return False
    return sgn(dot(u, v)) > 0

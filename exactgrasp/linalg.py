"""Small exact dense linear algebra over any ordered field.

Entries may be :class:`fractions.Fraction` or :class:`exactgrasp.numbers.Radical` (or ints); the
routines only use + - * / and the exact test ``x == 0`` (never a tolerance). Matrices are lists
of rows. Nothing here knows which field it works in.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Sequence

__all__ = ["det", "solve", "rank", "nullspace", "rref", "dot", "cross"]


def _copy(M: Sequence[Sequence]) -> list[list]:
    return [list(row) for row in M]


def rref(M: Sequence[Sequence]) -> tuple[list[list], list[int]]:
    """Reduced row echelon form and the pivot columns (Gauss-Jordan, exact)."""
    A = _copy(M)
    rows = len(A)
    cols = len(A[0]) if rows else 0
    pivots: list[int] = []
    r = 0
    for c in range(cols):
        p = next((i for i in range(r, rows) if A[i][c] != 0), None)
        if p is None:
            continue
        A[r], A[p] = A[p], A[r]
        inv = 1 / A[r][c] if not isinstance(A[r][c], int) else Fraction(1, A[r][c])
        A[r] = [x * inv for x in A[r]]
        for i in range(rows):
            if i != r and A[i][c] != 0:
                f = A[i][c]
                A[i] = [x - f * y for x, y in zip(A[i], A[r])]
        pivots.append(c)
        r += 1
        if r == rows:
            break
    return A, pivots


def rank(M: Sequence[Sequence]) -> int:
    """Rank of M."""
    if not M or not M[0]:
        return 0
    return len(rref(M)[1])


def det(M: Sequence[Sequence]):
    """Determinant of a square matrix (Gaussian elimination with exact pivots)."""
    A = _copy(M)
    n = len(A)
    d = Fraction(1)
    for c in range(n):
        p = next((i for i in range(c, n) if A[i][c] != 0), None)
        if p is None:
            return Fraction(0) * d
        if p != c:
            A[c], A[p] = A[p], A[c]
            d = -d
        piv = A[c][c]
        d = d * piv
        for i in range(c + 1, n):
            if A[i][c] != 0:
                f = A[i][c] / piv
                A[i] = [x - f * y for x, y in zip(A[i], A[c])]
    return d


def solve(M: Sequence[Sequence], b: Sequence):
    """The unique x with M x = b for square M, or None when M is singular."""
    n = len(M)
    aug = [list(row) + [bi] for row, bi in zip(M, b)]
    R, piv = rref(aug)
    if piv[:n] != list(range(n)):
        return None
    return [R[i][n] for i in range(n)]


def nullspace(M: Sequence[Sequence], ncols: int | None = None) -> list[list]:
    """A basis of {x : M x = 0}: one vector per free column, that column's entry = 1."""
    if not M:
        return [[Fraction(int(i == j)) for i in range(ncols or 0)] for j in range(ncols or 0)]
    cols = len(M[0])
    R, piv = rref(M)
    free = [c for c in range(cols) if c not in piv]
    basis = []
    for f in free:
        v = [Fraction(0)] * cols
        v[f] = Fraction(1)
        for i, pc in enumerate(piv):
            v[pc] = -R[i][f]
        basis.append(v)
    return basis


def dot(a: Sequence, b: Sequence):
    """Inner product sum a_i b_i."""
    s = Fraction(0)
    for x, y in zip(a, b):
        s = s + x * y
    return s


def cross(a: Sequence, b: Sequence):
    """The paper's planar cross product a (x) b = a_x b_y - a_y b_x (eqs. 17-18)."""
    return a[0] * b[1] - a[1] * b[0]

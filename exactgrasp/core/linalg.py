"""Small exact dense linear algebra over any ordered field.

Entries may be :class:`fractions.Fraction` or :class:`exactgrasp.core.numbers.Radical` (or ints); the
generic routines only use + - * / and the exact test ``x == 0`` (never a tolerance). Matrices are
lists of rows. Nothing here knows which field it works in.

Rational matrices (every entry an int or a Fraction, the common case: cone rays, piece
constraints in s-coordinates, simplex determinants) take a fast path through python-flint's
``fmpq_mat`` (exact rationals in C); results are handed back as Fractions, so callers see the
same values either way.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Sequence

import flint

__all__ = ["det", "solve", "rank", "nullspace", "rref", "cross", "is_rational_matrix",
           "q_inverse", "q_left_null_vector", "q_matmul"]

_QTYPES = (int, Fraction)


def is_rational_matrix(M: Sequence[Sequence]) -> bool:
    """True when every entry is an int or a Fraction (bools excluded).

    Such a matrix takes the fast ``fmpq_mat`` path.

    Args:
        M: a matrix (a sequence of rows).

    Returns:
        Whether every entry's type is exactly int or Fraction.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.core.linalg import is_rational_matrix
        >>> is_rational_matrix([[1, Fraction(1, 2)]]), is_rational_matrix([[1, 0.5]])
        (True, False)
    """
    return all(type(x) in _QTYPES for row in M for x in row)


def _fmpq(x) -> "flint.fmpq":
    if type(x) is int:
        return flint.fmpq(x)
    return flint.fmpq(x.numerator, x.denominator)


def _qmat(M: Sequence[Sequence]) -> "flint.fmpq_mat":
    rows, cols = len(M), len(M[0])
    return flint.fmpq_mat(rows, cols, [_fmpq(x) for row in M for x in row])


def _frac(x: "flint.fmpq") -> Fraction:
    return Fraction(int(x.p), int(x.q))


def _q_rref(M: Sequence[Sequence]) -> tuple[list[list[Fraction]], list[int]]:
    R, rk = _qmat(M).rref()
    cols = R.ncols()
    out = [[_frac(R[i, j]) for j in range(cols)] for i in range(R.nrows())]
    piv = []
    for i in range(rk):
        piv.append(next(j for j in range(cols) if out[i][j] != 0))
    return out, piv


def _q_nullspace(M: Sequence[Sequence]) -> list[list[Fraction]]:
    # nullspace() on rationals: fmpq rref, converting only the entries the basis needs
    R, rk = _qmat(M).rref()
    cols = R.ncols()
    piv = []
    for i in range(rk):
        piv.append(next(j for j in range(cols) if R[i, j] != 0))
    zero, one = Fraction(0), Fraction(1)
    basis = []
    for f in (c for c in range(cols) if c not in piv):
        v = [zero] * cols
        v[f] = one
        for i, pc in enumerate(piv):
            x = R[i, f]
            if x != 0:
                v[pc] = -_frac(x)
        basis.append(v)
    return basis


def q_matmul(A: Sequence[Sequence], B: Sequence[Sequence]) -> list[tuple[Fraction, ...]]:
    """The product A B of rational matrices (rows of Fractions), in C.

    Args:
        A: an m x n rational matrix (ints or Fractions).
        B: an n x p rational matrix.

    Returns:
        The m x p product as a list of row tuples of Fractions.

    Example:
        >>> from exactgrasp.core.linalg import q_matmul
        >>> q_matmul([[1, 2]], [[3], [4]])
        [(Fraction(11, 1),)]
    """
    P = _qmat(A) * _qmat(B)
    return [tuple(_frac(P[i, k]) for k in range(P.ncols())) for i in range(P.nrows())]


def q_inverse(M: Sequence[Sequence]) -> list[list[Fraction]] | None:
    """The inverse of a square rational matrix (Fractions), or None when it is singular.

    Args:
        M: a square rational matrix (ints or Fractions).

    Returns:
        The inverse as rows of Fractions, or None when M is singular.

    Example:
        >>> from exactgrasp.core.linalg import q_inverse
        >>> q_inverse([[2, 0], [0, 4]])
        [[Fraction(1, 2), Fraction(0, 1)], [Fraction(0, 1), Fraction(1, 4)]]
        >>> q_inverse([[1, 2], [2, 4]]) is None
        True
    """
    try:
        inv = _qmat(M).inv()
    except ZeroDivisionError:
        return None
    n = len(M)
    return [[_frac(inv[i, j]) for j in range(n)] for i in range(n)]


def q_left_null_vector(M: Sequence[Sequence]) -> list[Fraction] | None:
    """For a rational (k+1) x k matrix M of rank k: the y != 0 with y^T M = 0 (unique up to
    scale; the null-space basis vector of nullspace(M^T), its free entry 1). None when
    rank M < k.

    Args:
        M: a (k+1) x k rational matrix.

    Returns:
        The left null vector as a list of Fractions, or None.

    Example:
        >>> from exactgrasp.core.linalg import q_left_null_vector
        >>> q_left_null_vector([[1, 0], [0, 1], [1, 1]])
        [Fraction(-1, 1), Fraction(-1, 1), Fraction(1, 1)]
    """
    ns = nullspace([list(col) for col in zip(*M)]) if M and M[0] else None
    if ns is None or len(ns) != 1:
        return None
    return ns[0]


def _copy(M: Sequence[Sequence]) -> list[list]:
    return [list(row) for row in M]


def rref(M: Sequence[Sequence]) -> tuple[list[list], list[int]]:
    """Reduced row echelon form and the pivot columns (Gauss-Jordan, exact).

    Args:
        M: a matrix of exact numbers (ints, Fractions or Radicals).

    Returns:
        The pair (R, pivots): the reduced matrix and its pivot column indices.

    Example:
        >>> from exactgrasp.core.linalg import rref
        >>> R, pivots = rref([[1, 2, 3], [2, 4, 7]])
        >>> [[str(x) for x in row] for row in R], pivots
        ([['1', '2', '0'], ['0', '0', '1']], [0, 2])
    """
    if M and M[0] and is_rational_matrix(M):
        return _q_rref(M)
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
    """Rank of M.

    Args:
        M: a matrix of exact numbers.

    Returns:
        Its rank.

    Example:
        >>> from exactgrasp.core.linalg import rank
        >>> rank([[1, 2], [2, 4]])
        1
    """
    if not M or not M[0]:
        return 0
    if is_rational_matrix(M):
        return _qmat(M).rank()
    return len(rref(M)[1])


def det(M: Sequence[Sequence]):
    """Determinant of a square matrix (Gaussian elimination with exact pivots).

    Args:
        M: a square matrix (rows of exact numbers: ints, Fractions or Radicals).

    Returns:
        The exact determinant.

    Example:
        >>> from exactgrasp.core.linalg import det
        >>> det([[1, 2], [3, 4]])
        Fraction(-2, 1)
    """
    if M and is_rational_matrix(M):
        return _frac(_qmat(M).det())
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
    """The unique x with M x = b for square M, or None when M is singular.

    Args:
        M: a square matrix of exact numbers.
        b: the right-hand side.

    Returns:
        The list x, or None.

    Example:
        >>> from exactgrasp.core.linalg import solve
        >>> solve([[2, 0], [0, 4]], [1, 1])
        [Fraction(1, 2), Fraction(1, 4)]
    """
    n = len(M)
    aug = [list(row) + [bi] for row, bi in zip(M, b)]
    R, piv = rref(aug)
    if piv[:n] != list(range(n)):
        return None
    return [R[i][n] for i in range(n)]


def nullspace(M: Sequence[Sequence], ncols: int | None = None) -> list[list]:
    """A basis of {x : M x = 0}: one vector per free column, that column's entry = 1.

    Args:
        M: a matrix of exact numbers (ints, Fractions or Radicals).
        ncols: the number of columns, used only when M has no rows (then the basis is the
            identity of that size).

    Returns:
        The basis vectors, each a list of exact numbers.

    Example:
        >>> from exactgrasp.core.linalg import nullspace
        >>> nullspace([[1, 1, 0], [0, 0, 1]])
        [[Fraction(-1, 1), Fraction(1, 1), Fraction(0, 1)]]
    """
    if not M:
        return [[Fraction(int(i == j)) for i in range(ncols or 0)] for j in range(ncols or 0)]
    cols = len(M[0])
    if is_rational_matrix(M):
        return _q_nullspace(M)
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


def cross(a: Sequence, b: Sequence):
    """The paper's planar cross product a (x) b = a_x b_y - a_y b_x (eqs. 17-18).

    Args:
        a: a planar vector (x, y) of exact numbers.
        b: a planar vector (x, y) of exact numbers.

    Returns:
        The scalar a_x b_y - a_y b_x.

    Example:
        >>> from exactgrasp.core.linalg import cross
        >>> cross((1, 2), (3, 4))
        -2
    """

    return a[0] * b[1] - a[1] * b[0]

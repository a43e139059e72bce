"""Largest inscribed balls of the pieces (eqs. 39-52), exact, two independent ways.

A piece is {l : (a_j, l) - b_j >= 0, j = 1..J}, J = 2n + 2 (eqs. 37-39), with the distance from
l to the j-th hyperplane t'_j = ((a_j, l) - b_j) / |a_j| (eq. 46). In s-coordinates each
constraint is c_j . s + c0_j >= 0 with |a_j| = nu_j = sqrt(nu2_j) (regions.Constraint), so a
ball of radius r centred at s lies in the piece iff  c_j . s + c0_j - nu_j r >= 0  for all j.

(a) :func:`paper_ball` -- the paper's method as written: for every (n+1)-subset of the J
    hyperplanes solve the equal-distance system (48)-(50), t'_j = r; keep the solutions with
    r >= 0 that satisfy (51), r <= t'_j for all j; the radius is their maximum (52).
(b) :func:`lp_ball` -- the LP  max r  s.t.  c_j . s + c0_j - nu_j r >= 0. cddlib's float LP only
    proposes an optimal basis; the basic solution is then certified exactly: primal feasibility
    (all J constraints) and dual feasibility (G_B^T y = -e_r with y >= 0). If certification
    fails, (a) decides.

Both are exact: each basic solution is computed in the square-root field (Radical) and every
comparison is an exact sign. Lower-dimensional pieces have radius 0 and no ball.

Canonical centre (the Chebyshev centre is often not unique, e.g. a slab inside a box). We take
the lexicographic max-min centre: maximise the radius r_1; among all centres of radius r_1, fix
the constraints that are at distance r_1 from every one of them, and maximise the smallest
distance r_2 to the remaining constraints; repeat until one point remains. Each stage is solved
exactly by enumerating basic solutions (stage 1 is method (a)); the optimal set of a stage is the
convex hull of its optimal basic solutions, so "at distance r_k from every optimal centre" is
"tight at every optimal basic solution". The result depends only on the piece, not on the order
of its constraints.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

from exactgrasp.cone import lp_basis_float
from exactgrasp.linalg import nullspace, rank, rref, solve
from exactgrasp.numbers import Radical, sqrt
from exactgrasp.regions import Piece

__all__ = ["Ball", "EnumerationCounts", "paper_ball", "lp_ball", "inscribed_ball"]


@dataclass(frozen=True)
class Ball:
    """An inscribed ball of a piece: radius and centre (s- and arc-length coordinates)."""

    radius: Radical
    center_s: tuple[Radical, ...]
    center_l: tuple[Radical, ...]
    method: str = ""  # "enumeration" or "lp"


@dataclass
class EnumerationCounts:
    """How the paper's enumeration went: (n+1)-subsets tried, solvable, inscribed (eq. 51)."""

    tried: int = 0
    solvable: int = 0
    inscribed: int = 0


@dataclass
class _Basic:
    s: tuple
    rho: Radical
    rows: tuple[int, ...] = field(default=())


def _stage(piece: Piece, nus: Sequence[Radical], fixed: dict[int, Radical],
           counts: EnumerationCounts | None = None) -> list[_Basic]:
    """Feasible basic solutions of: max rho, fixed rows at their radius, others >= nu rho."""
    cons = piece.constraints
    n = len(piece.lengths2)
    free = [j for j in range(len(cons)) if j not in fixed]
    E: list[int] = []
    for e in sorted(fixed):
        if rank([list(cons[x].c) for x in E + [e]]) > len(E):
            E.append(e)
    need = n + 1 - len(E)
    out = []
    for S in itertools.combinations(free, need):
        if counts is not None:
            counts.tried += 1
        C = [cons[e].c for e in E] + [cons[j].c for j in S]
        nu_col = [Radical(0)] * len(E) + [nus[j] for j in S]
        rhs = [nus[e] * fixed[e] - cons[e].c0 for e in E] + [Radical(-cons[j].c0) for j in S]
        x = _solve_basic(C, nu_col, rhs)
        if x is None:
            continue
        if counts is not None:
            counts.solvable += 1
        s, rho = x
        if rho < 0:
            continue
        if not all(cons[j].slack(s) - nus[j] * rho >= 0 for j in free):
            continue
        if not all(cons[e].slack(s) == nus[e] * fixed[e] for e in fixed):
            continue
        if counts is not None:
            counts.inscribed += 1
        out.append(_Basic(s, rho, tuple(S)))
    return out


def _solve_basic(C: Sequence[Sequence[Fraction]], nu_col: Sequence[Radical],
                 rhs: Sequence[Radical]):
    """Solve C s - nu_col rho = rhs for (s, rho); C is rational (n+1) x n. None if singular.

    The system matrix M = [C | -nu_col] has one irrational column, so we stay rational as long
    as possible: a left null vector y of C (y^T C = 0) gives -(y . nu_col) rho = y . rhs, i.e.
    rho = -(y . rhs) / (y . nu_col), and M is singular iff rank C < n or y . nu_col = 0. Then s
    solves the n rows of C left after dropping one row with y_i != 0 (they are independent).
    """
    n = len(C[0])
    ys = nullspace([[C[i][k] for i in range(n + 1)] for k in range(n)])
    if len(ys) != 1:
        return None
    y = ys[0]
    D = sum((yi * nu for yi, nu in zip(y, nu_col) if yi), Radical(0))
    if D.is_zero():
        return None
    rho = -sum((yi * b for yi, b in zip(y, rhs) if yi), Radical(0)) / D
    drop = next(i for i, yi in enumerate(y) if yi)
    keep = [i for i in range(n + 1) if i != drop]
    inv = _rational_inverse([C[i] for i in keep])
    v = [rhs[i] + nu_col[i] * rho for i in keep]
    s = tuple(sum((inv[k][m] * v[m] for m in range(n) if inv[k][m]), Radical(0))
              for k in range(n))
    return s, rho


def _rational_inverse(M: Sequence[Sequence[Fraction]]) -> list[list[Fraction]]:
    n = len(M)
    R, piv = rref([list(row) + [Fraction(int(i == j)) for j in range(n)]
                   for i, row in enumerate(M)])
    if piv[:n] != list(range(n)):
        raise AssertionError("rows expected independent")
    return [row[n:] for row in R]


def _canonical_center(piece: Piece, nus: Sequence[Radical], sols: list[_Basic]):
    """Lexicographic max-min centre from the stage-1 basic solutions (see module doc)."""
    fixed: dict[int, Radical] = {}
    n_rows = len(piece.constraints)
    while True:
        rho = max(b.rho for b in sols)
        opt = [b for b in sols if b.rho == rho]
        points = list({b.s for b in opt})
        if len(points) == 1:
            return points[0]
        tight = [j for j in range(n_rows) if j not in fixed
                 and all(piece.constraints[j].slack(p) == nus[j] * rho for p in points)]
        if not tight:  # cannot happen for a bounded piece (the optimal face is proper)
            raise AssertionError("optimal face without tight constraints")
        for j in tight:
            fixed[j] = rho
        sols = _stage(piece, nus, fixed)


def _nus(piece: Piece) -> list[Radical]:
    return [sqrt(c.nu2) for c in piece.constraints]


def _ball(piece: Piece, s, rho, method) -> Ball:
    Ls = [sqrt(L2) for L2 in piece.lengths2]
    return Ball(rho, tuple(s), tuple(L * x for L, x in zip(Ls, s)), method)


def paper_ball(piece: Piece) -> tuple[Ball | None, EnumerationCounts]:
    """Method (a): the paper's (n+1)-hyperplane enumeration, eqs. (47)-(52)."""
    counts = EnumerationCounts()
    if not piece.full_dimensional:
        return None, counts
    nus = _nus(piece)
    sols = _stage(piece, nus, {}, counts)
    if not sols:
        raise AssertionError(f"{piece.name}: no inscribed ball found for a full-dimensional piece")
    center = _canonical_center(piece, nus, sols)
    return _ball(piece, center, max(b.rho for b in sols), "enumeration"), counts


def lp_ball(piece: Piece) -> Ball | None:
    """Method (b): float LP for the basis, exact certificate; falls back to (a) when needed."""
    if not piece.full_dimensional:
        return None
    cons = piece.constraints
    n = len(piece.lengths2)
    nus = _nus(piece)
    try:
        rows = [[float(c.c0)] + [float(x) for x in c.c] + [-float(nu)] for c, nu in zip(cons, nus)]
    except OverflowError:  # beyond the double range: no float guess, the exact fallback decides
        rows = None
    basis = None
    if rows is not None and all(math.isfinite(x) for r in rows for x in r):
        basis = lp_basis_float(rows, [0.0] * n + [1.0])
    cert = _certify(piece, nus, basis) if basis is not None and len(basis) == n + 1 else None
    if cert is None:
        ball, _ = paper_ball(piece)
        return Ball(ball.radius, ball.center_s, ball.center_l, "lp-fallback")
    s, rho, unique = cert
    if unique:
        return _ball(piece, s, rho, "lp")
    # several optimal centres: the canonical one needs the enumeration of optimal bases
    sols = _stage(piece, nus, {})
    return _ball(piece, _canonical_center(piece, nus, sols), rho, "lp")


def _certify(piece: Piece, nus: Sequence[Radical], basis: Sequence[int]):
    """Exact primal/dual check of a basis; returns (s, rho, unique optimum?) or None."""
    cons = piece.constraints
    n = len(piece.lengths2)
    G = [list(cons[j].c) + [-nus[j]] for j in basis]
    x = _solve_basic([cons[j].c for j in basis], [nus[j] for j in basis],
                     [Radical(-cons[j].c0) for j in basis])
    if x is None:
        return None
    s, rho = x
    if not all(c.slack(s) - nu * rho >= 0 for c, nu in zip(cons, nus)):
        return None
    GT = [[G[i][k] for i in range(n + 1)] for k in range(n + 1)]
    y = solve(GT, [Fraction(0)] * n + [Fraction(-1)])
    if y is None or any(v < 0 for v in y):
        return None
    return s, rho, all(v > 0 for v in y)


def inscribed_ball(piece: Piece, method: str = "lp") -> Ball | None:
    """The largest inscribed ball with the canonical centre, by ``method`` "lp" or "paper"."""
    if method == "paper":
        return paper_ball(piece)[0]
    return lp_ball(piece)

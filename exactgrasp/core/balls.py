"""Largest inscribed balls of the pieces (eqs. 39-52), exact, two independent ways.

A piece is {l : (a_j, l) - b_j >= 0, j = 1..J}, J = 2n + 2 (eqs. 37-39), with the distance from
l to the j-th hyperplane t'_j = ((a_j, l) - b_j) / |a_j| (eq. 46). In s-coordinates each
constraint is c_j . s + c0_j >= 0 with |a_j| = nu_j = sqrt(nu2_j) (regions.Constraint), so a
ball of radius r centred at s lies in the piece iff  c_j . s + c0_j - nu_j r >= 0  for all j.

(a) :func:`paper_ball` -- the paper's method as written: for every (n+1)-subset of the J
    hyperplanes solve the equal-distance system (48)-(50), t'_j = r; keep the solutions with
    r >= 0 that satisfy (51), r <= t'_j for all j; the radius is their maximum (52).
(b) :func:`lp_ball` -- the LP  max r  s.t.  c_j . s + c0_j - nu_j r >= 0, solved as a sequence of
    certified LP stages (below): cddlib's float LP only *proposes* an optimal basis, and an exact
    certificate in the square-root field accepts it (primal feasibility of the basic solution,
    dual feasibility of its multipliers). Where a certificate fails, the exact enumeration of
    (a) decides (``Ball.method == "lp-fallback"``).

Canonical centre. The Chebyshev centre is often not unique (a slab inside a box), so we take the
**lexicographic max-min centre of the piece as a point set**, defined on its irredundant
H-representation (``Piece.facets``; redundant defining constraints, a P_q^+ whose plane does
not touch the piece, take no part): maximise the radius r_1; among all centres of radius r_1,
fix the facets that are at distance r_1 from every one of them, and maximise the smallest
distance r_2 to the remaining facets; repeat until one point remains. Identical pieces get
identical centres, whatever their defining constraints and their order.

Stage k of (b). With the centres confined to an affine subspace s = p + M u (M rational: the
fixed facets eliminated), stage k is the LP  max rho  s.t.  a_j . u + b_j - nu_j rho >= 0  over
the free facets j (a_j = c_j M rational, b_j = c_j . p + c0_j in the square-root field). A basis
B of n_k + 1 rows is certified by: its basic solution (u*, rho*) is primal feasible, and the
multipliers y = w / (nu_B . w) are >= 0, where w is the rational left null vector of the
rational part a_B (so y solves G_B^T y = -e_rho, G_B = [a_B | -nu_B]). The facets tight at
*every* optimal centre of the stage are decided exactly, without enumerating bases: those with
y_j > 0 are (complementary slackness); of the others active at u*, exactly the implicit
equalities of the rational cone {d : a_j . d >= 0, j active} are (the optimal set near u* is
u* plus that cone; cddlib's exact ``implicit_linearity_rows`` decides them). Those facets are
fixed, the subspace shrinks to their null space through u*, and the next stage starts; when it
is a point, that point is the centre.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

import flint

from exactgrasp.core.cddlib import implicit_equalities, lp_basis_float
from exactgrasp.core.linalg import nullspace, q_inverse, q_left_null_vector, q_matmul, rank
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import Piece

__all__ = ["Ball", "EnumerationCounts", "paper_ball", "lp_ball", "inscribed_ball",
           "enumeration_centre", "lp_stages", "stage_solutions", "NoCertificate", "Work"]


@dataclass(frozen=True)
class Ball:
    """An inscribed ball of a piece: radius and centre (s- and arc-length coordinates).

    ``method`` says how it was found ("enumeration", "lp" or "lp-fallback"); ``solves`` counts
    the exact basic solves it took and ``stages`` the LP stages of the canonical centre (work
    figures for the benchmark, not part of the value: they do not take part in ``==``).

    Example:
        The ball of the piece V^2_12 of candidate (1, 2, 4) of the paper's object, the
        Stable GFPR of that candidate:

        >>> from exactgrasp.core.balls import lp_ball
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> b = lp_ball(piece)
        >>> print(b.radius, [str(x) for x in b.center_l], [str(x) for x in b.center_s], b.method)
        5*sqrt(2)/4 ['5/2', '3', '3'] ['1/2', '3/11', '1/2'] lp
    """

    radius: Radical
    center_s: tuple[Radical, ...]
    center_l: tuple[Radical, ...]
    method: str = ""
    solves: int = field(default=0, compare=False)
    stages: int = field(default=0, compare=False)
    #: per LP stage of the canonical centre (method "lp"), its optimum r_k and the facets it
    #: fixes (constraint indices): what certify.py's certificate of the centre restates
    trace: tuple = field(default=(), compare=False, repr=False)


@dataclass
class EnumerationCounts:
    """How the paper's enumeration went: (n+1)-subsets tried, solvable, inscribed (eq. 51).

    Example:
        Of the C(8, 4) = 70 subsets of the eight hyperplanes of V^2_12 (candidate (1, 2, 4) of
        the paper's object), 52 have a solution of (48)-(50) and 10 of those satisfy (51):

        >>> from exactgrasp.core.balls import paper_ball
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> paper_ball(piece)[1]
        EnumerationCounts(tried=70, solvable=52, inscribed=10)
    """

    tried: int = 0
    solvable: int = 0
    inscribed: int = 0


def _nus(piece: Piece) -> list[Radical]:
    # numbers.sqrt caches: the same nu2 recurs in every piece of a candidate
    return [sqrt(c.nu2) for c in piece.constraints]


# -- one basic solution -----------------------------------------------------------------------

@dataclass(frozen=True)
class _Basic:
    """Basic solution of the rows B: C u - nu rho = rhs, with w the left null vector of C and
    D = nu . w (the multipliers of the stage LP are y = w / D)."""

    u: tuple
    rho: Radical
    w: tuple[Fraction, ...]
    D: Radical


def _solve_basic(C: Sequence[Sequence[Fraction]], nu_col: Sequence[Radical],
                 rhs: Sequence[Radical]) -> _Basic | None:
    """Solve C u - nu_col rho = rhs for (u, rho); C is rational (d+1) x d. None if singular.

    The system matrix M = [C | -nu_col] has one irrational column, so we stay rational as long
    as possible: the left null vector w of C (w^T C = 0) gives -(w . nu_col) rho = w . rhs, i.e.
    rho = -(w . rhs) / (w . nu_col), and M is singular iff rank C < d or w . nu_col = 0. Then u
    solves the d rows of C left after dropping one row with w_i != 0 (they are independent).
    """
    d = len(C[0]) if C else 0
    if d == 0:  # one row, no coordinate left: -nu rho = rhs
        if not nu_col[0]:
            return None
        return _Basic((), -rhs[0] / nu_col[0], (Fraction(1),), nu_col[0])
    w = q_left_null_vector(C)
    if w is None:
        return None
    D = sum((wi * nu for wi, nu in zip(w, nu_col) if wi), Radical(0))
    if D.is_zero():
        return None
    rho = -sum((wi * b for wi, b in zip(w, rhs) if wi), Radical(0)) / D
    drop = next(i for i, wi in enumerate(w) if wi)
    keep = [i for i in range(d + 1) if i != drop]
    inv = q_inverse([C[i] for i in keep])
    v = [rhs[i] + nu_col[i] * rho for i in keep]
    u = tuple(sum((inv[k][m] * v[m] for m in range(d) if inv[k][m]), Radical(0))
              for k in range(d))
    return _Basic(u, rho, tuple(w), D)


# -- (b) certified LP stages --------------------------------------------------------------------

class NoCertificate(Exception):
    """Raised by :func:`lp_stages` when the exact certificate rejects cddlib's float proposal
    (or there is none): the caller lets the enumeration decide (:func:`enumeration_centre`).

    Example:
        The fallback as :func:`lp_ball` makes it (here the certificate holds):

        >>> from exactgrasp.core.balls import NoCertificate, enumeration_centre, lp_stages
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> nus = [sqrt(con.nu2) for con in piece.constraints]
        >>> try:
        ...     s, r = lp_stages(piece, nus)
        ... except NoCertificate:
        ...     s, r = enumeration_centre(piece, nus)
        >>> print(r, [str(x) for x in s])
        5*sqrt(2)/4 ['1/2', '3/11', '1/2']
    """


@dataclass
class Work:
    """Work counts of one canonical centre: exact basic solves and LP stages (``Ball.solves``,
    ``Ball.stages``; figures for the benchmark, not part of any value).

    Example:
        The canonical centre of V^2_12 (candidate (1, 2, 4) of the paper's object) takes
        three stages of one solve each; they fix the facets (0, 1), (2, 3), (4, 6):

        >>> from exactgrasp.core.balls import Work, lp_stages
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> work = Work()
        >>> _ = lp_stages(piece, [sqrt(con.nu2) for con in piece.constraints], work)
        >>> work.solves, work.stages, [(str(r), fixed) for r, fixed in work.trace]
        (3, 3, [('5*sqrt(2)/4', (0, 1)), ('5/2', (2, 3)), ('3', (4, 6))])
    """

    solves: int = 0
    stages: int = 0
    #: per completed stage: (its optimum, the constraint indices of the facets it fixes)
    trace: list = field(default_factory=list)


def _dot(a: Sequence[Fraction], x: Sequence) -> object:
    v = Radical(0)
    for ai, xi in zip(a, x):
        if ai:
            v = v + ai * xi
    return v


def _float_basis(A, Bf, nuf, shared: bool = False) -> list[int] | None:
    """cddlib's float LP on max rho s.t. a_j.u + b_j - nu_j rho >= 0: a proposed basis (Bf and
    nuf are float copies of b and nu, for the proposal only; ``shared``: the rows of A are the
    constraints' own, whose copies are kept)."""
    try:
        rows = [[b, *(_float_copy(a, _floats) if shared else _floats(a)), -nu]
                for a, b, nu in zip(A, Bf, nuf)]
    except OverflowError:  # beyond the double range: no float guess, the exact fallback decides
        return None
    if not all(math.isfinite(x) for r in rows for x in r):
        return None
    return lp_basis_float(rows, [0.0] * len(A[0]) + [1.0])


#: float copies of the rows and norms the LP stages meet again, by identity (id -> (object,
#: copy)): the pieces of a candidate share their constraint objects (regions.BoxCuts) and
#: their norms (numbers.sqrt and icr.l1_column cache them); hashing Fractions would cost more
#: than converting them again
_FLOAT_COPIES: dict[int, tuple] = {}


def _float_copy(x, make):
    hit = _FLOAT_COPIES.get(id(x))
    if hit is not None and hit[0] is x:
        return hit[1]
    f = make(x)
    if len(_FLOAT_COPIES) >= 1 << 14:
        _FLOAT_COPIES.clear()
    _FLOAT_COPIES[id(x)] = (x, f)  # x kept: its id stays its own
    return f


def _floats(a: Sequence[Fraction]) -> tuple[float, ...]:
    return tuple(float(x) for x in a)


def _float(x) -> float:
    try:
        return float(x)
    except OverflowError:
        return math.inf


def lp_stages(piece: Piece, nus: Sequence[Radical], work: Work | None = None,
              first_only: bool = False):
    """Lexicographic max-min centre by certified LP stages (module doc): (s, r_1), for the LP
    max r s.t. c_j . s + c0_j - nu_j r >= 0 over the facets j (eqs. 46-52 as an LP).

    ``piece`` needs only ``constraints``, ``facets`` and ``lengths2``, and ``nus`` may be any
    positive column (icr.py solves the largest cube with the l1 norms). ``first_only`` stops
    after the first stage: (an optimal vertex, the certified optimum r_1). ``work`` (optional)
    counts the solves and stages. Raises :class:`NoCertificate` when a float proposal is
    rejected: the caller falls back to :func:`enumeration_centre`.

    Args:
        piece: the region: a :class:`~exactgrasp.core.regions.Piece` (or any object with
            ``constraints``, ``facets`` and ``lengths2``).
        nus: one positive exact norm per constraint (nu_j = |a_j| for balls).
        work: a :class:`Work` to count the solves, stages and the trace in, or None.
        first_only: stop after the first stage.

    Returns:
        (s, r_1): the centre in s-coordinates (a tuple of Radicals) and the largest radius.

    Raises:
        NoCertificate: the exact certificate rejects cddlib's float proposal.

    Example:
        >>> from exactgrasp.core.balls import lp_stages
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> s, r = lp_stages(piece, [sqrt(con.nu2) for con in piece.constraints])
        >>> print(r, [str(x) for x in s])
        5*sqrt(2)/4 ['1/2', '3/11', '1/2']
    """
    work = Work() if work is None else work
    cons = piece.constraints
    n = len(piece.lengths2)
    free = list(piece.facets)
    p: list = [Radical(0)] * n                          # s = p + M u
    M = None                                            # None: the identity (stage 1)
    r1 = None
    filt = _ArbFilter()
    nuf_all = {j: _float_copy(nus[j], _float) for j in free}
    while True:
        work.stages += 1
        nu = [nus[j] for j in free]
        nuf = [nuf_all[j] for j in free]
        if M is None:
            d = n
            A = [cons[j].c for j in free]
            Bf = [_float(cons[j].c0) for j in free]
            B = {i: Radical(cons[j].c0) for i, j in enumerate(free)}
            Ba = None
        else:
            d = len(M[0])
            A = q_matmul([cons[j].c for j in free], M)
            pf = [_float(x) for x in p]
            Bf = [_float(cons[j].c0) + sum(float(ci) * x for ci, x in zip(cons[j].c, pf) if ci)
                  for j in free]
            B = {}  # exact b_j = c0_j + c_j . p, made only where needed
            pa = [filt(x) for x in p]
            Ba = [filt.affine(cons[j].c, cons[j].c0, pa) for j in free]

        def b(i):
            if i not in B:
                B[i] = cons[free[i]].c0 + _dot(cons[free[i]].c, p)
            return B[i]

        basis = _float_basis(A, Bf, nuf, M is None)
        if (basis is None or len(set(basis)) != d + 1
                or not all(0 <= i < len(free) for i in basis)):
            raise NoCertificate
        work.solves += 1
        x = _solve_basic([A[i] for i in basis], [nu[i] for i in basis], [-b(i) for i in basis])
        if x is None:
            raise NoCertificate
        dsign = x.D.sign()
        if any(wi * dsign < 0 for wi in x.w):           # a negative multiplier: not optimal
            raise NoCertificate
        # primal feasibility; basis rows hold with equality by construction
        in_basis = set(basis)
        active = sorted(in_basis)
        ua, ra = [filt(v) for v in x.u], filt(x.rho)
        for i in range(len(free)):
            if i in in_basis:
                continue
            bi = filt(b(i)) if Ba is None else Ba[i]
            sg = filt.sign(A[i], bi, nu[i], ua, ra,
                           lambda i=i: _dot(A[i], x.u) + b(i) - nu[i] * x.rho)
            if sg < 0:                                  # not primal feasible
                raise NoCertificate
            if sg == 0:
                active.append(i)
        if r1 is None:
            r1 = x.rho
            if first_only:
                return tuple(x.u), r1
        surely = {basis[k] for k, wi in enumerate(x.w) if wi}   # y_j > 0: tight at every optimum
        tight = set(surely)
        if len(surely) < len(active):
            tight |= _implicit_active(A, active, surely, d)
        if M is None:
            p = list(x.u)
        else:
            p = [pi + _dot(row, x.u) for pi, row in zip(p, M)]
        work.trace.append((x.rho, tuple(sorted(free[i] for i in tight))))
        N = nullspace([A[i] for i in sorted(tight)], d)
        if not N:
            return tuple(p), r1
        if M is None:
            M = [[v[i] for v in N] for i in range(n)]
        else:
            M = q_matmul(M, list(zip(*N)))
        free = [j for i, j in enumerate(free) if i not in tight]
        if not free:  # cannot happen for a bounded piece (the optimal set would be unbounded)
            raise NoCertificate


def _implicit_active(A, active: Sequence[int], surely: set[int], d: int) -> set[int]:
    """The rows of ``active`` not in ``surely`` that are implicit equalities of the cone
    {x : a_i . x = 0 (i in surely), a_i . x >= 0 (the others)} (cddlib.implicit_equalities).

    With x = N z over a basis N of the null space of the surely rows the cone is
    {z : alpha_i . z >= 0}, alpha_i = a_i N, and a row is an implicit equality iff some
    nonnegative combination of the alphas with a positive weight on it is 0 (Gordan). Two
    cases are decided here, exactly: z of one dimension (a row is implicit iff alpha_i = 0 or
    alphas of both signs exist), and at most two rows (alpha_i = 0, or two alphas pointing
    opposite ways); cddlib decides the rest."""
    N = nullspace([A[i] for i in sorted(surely)], d) if surely else [
        [Fraction(int(i == k)) for i in range(d)] for k in range(d)]
    if not N:
        return set()  # x = 0 only: nothing is left free (no row is added, as before)
    others = [i for i in active if i not in surely]
    alpha = {i: tuple(sum((a * v for a, v in zip(A[i], col) if a and v), Fraction(0))
                      for col in N) for i in others}
    zero = {i for i in others if not any(alpha[i])}
    live = [i for i in others if i not in zero]
    if len(N) == 1:
        signs = {alpha[i][0] > 0 for i in live}
        return zero | (set(live) if len(signs) == 2 else set())
    if len(live) <= 1:
        return zero
    if len(live) == 2:
        a, b = alpha[live[0]], alpha[live[1]]
        k = len(a)
        opposite = (all(a[i] * b[j] == a[j] * b[i] for i in range(k) for j in range(i + 1, k))
                    and sum(x * y for x, y in zip(a, b)) < 0)
        return zero | (set(live) if opposite else set())
    rows = [A[i] for i in active]
    lin = {k for k, i in enumerate(active) if i in surely}
    return {active[k] for k in implicit_equalities(rows, lin)} - set(surely)


class _ArbFilter:
    """Certified ball enclosures (python-flint ``arb``) of exact values, to decide most signs
    of slacks without exact arithmetic: a ball that excludes 0 decides; one that contains 0
    hands the sign to the exact value (computed only then). A filter, never a guess."""

    PREC = 128

    def __call__(self, x) -> "flint.arb":
        old = flint.ctx.prec
        flint.ctx.prec = self.PREC
        try:
            return (x if isinstance(x, Radical) else Radical(x)).enclosure()
        finally:
            flint.ctx.prec = old

    def affine(self, c, c0, xa) -> "flint.arb":
        """An enclosure of c0 + c . x (rational c0, c) from enclosures xa of x."""
        old = flint.ctx.prec
        flint.ctx.prec = self.PREC
        try:
            v = flint.arb(flint.fmpq(c0.numerator, c0.denominator))
            for ci, xi in zip(c, xa):
                if ci:
                    v += flint.arb(flint.fmpq(ci.numerator, ci.denominator)) * xi
            return v
        finally:
            flint.ctx.prec = old

    def sign(self, a, b, nu, ua, ra, exact) -> int:
        """Sign of a . u + b - nu rho from the enclosures b (an arb), ua and ra, or else from
        exact()."""
        old = flint.ctx.prec
        flint.ctx.prec = self.PREC
        try:
            v = b - self(nu) * ra
            for ak, uk in zip(a, ua):
                if ak:
                    v += flint.arb(flint.fmpq(ak.numerator, ak.denominator)) * uk
            if v > 0:
                return 1
            if v < 0:
                return -1
        finally:
            flint.ctx.prec = old
        return exact().sign()


# -- (a) enumeration ---------------------------------------------------------------------------

def stage_solutions(piece: Piece, nus: Sequence[Radical], rows: Sequence[int],
                    fixed: dict[int, Radical], counts: EnumerationCounts | None = None,
                    work: Work | None = None, negative: bool = False) -> list[tuple]:
    """Feasible basic solutions (s, rho, subset) of one enumerated stage: max rho over the
    constraints ``rows``, the ``fixed`` ones at their radius, the others at distance >= rho
    (every basis enumerated: the paper's (n+1)-subsets, eqs. 47-51, when nothing is fixed).
    ``nus`` is the column of norms (nu_j for balls, icr.l1_column for cubes). A negative rho
    (no ball, no cube) is left out unless ``negative``: an LP's optimum may be below 0 (icr's
    separation LPs, whose rows no cube of half-width >= 0 satisfies), and it is still exact.

    Args:
        piece: the region (a :class:`~exactgrasp.core.regions.Piece`).
        nus: the column of norms, one per constraint of the piece.
        rows: the indices of the constraints that take part.
        fixed: constraint index -> the radius it is held at (earlier stages).
        counts: an :class:`EnumerationCounts` to count the subsets in, or None.
        work: a :class:`Work` to count the solves in, or None.
        negative: keep solutions with rho < 0.

    Returns:
        A list of (s, rho, subset): each feasible basic solution, its radius and the
        constraint indices of its subset, in the order of the subsets.

    Example:
        Over the facets of V^2_12 (candidate (1, 2, 4) of the paper's object), 10 bases are
        feasible and the best radius is that of the Stable GFPR:

        >>> from exactgrasp.core.balls import stage_solutions
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> nus = [sqrt(con.nu2) for con in piece.constraints]
        >>> sols = stage_solutions(piece, nus, piece.facets, {})
        >>> print(len(sols), max(rho for _, rho, _ in sols))
        10 5*sqrt(2)/4
    """
    cons = piece.constraints
    n = len(piece.lengths2)
    free = [j for j in rows if j not in fixed]
    E: list[int] = []
    for e in sorted(fixed):
        if rank([list(cons[x].c) for x in E + [e]]) > len(E):
            E.append(e)
    need = n + 1 - len(E)
    out = []
    for S in itertools.combinations(free, need):
        if counts is not None:
            counts.tried += 1
        if work is not None:
            work.solves += 1
        C = [cons[e].c for e in E] + [cons[j].c for j in S]
        nu_col = [Radical(0)] * len(E) + [nus[j] for j in S]
        rhs = [nus[e] * fixed[e] - cons[e].c0 for e in E] + [Radical(-cons[j].c0) for j in S]
        x = _solve_basic(C, nu_col, rhs)
        if x is None:
            continue
        if counts is not None:
            counts.solvable += 1
        s, rho = x.u, x.rho
        if rho < 0 and not negative:
            continue
        if not all(cons[j].slack(s) - nus[j] * rho >= 0 for j in free):
            continue
        if not all(cons[e].slack(s) == nus[e] * fixed[e] for e in fixed):
            continue
        if counts is not None:
            counts.inscribed += 1
        out.append((s, rho, tuple(S)))
    return out


def enumeration_centre(piece: Piece, nus: Sequence[Radical] | None = None,
                       work: Work | None = None, negative: bool = False):
    """The lexicographic max-min centre (module doc) by enumerating every basis of every stage,
    on the irredundant H-representation: (s, r_1). The independent check of the LP stages.
    With ``negative`` the optimum may be below 0 (see stage_solutions).

    Each stage's optimal set is the convex hull of its optimal basic solutions, so "at distance
    r_k from every optimal centre" is "tight at every optimal basic solution".

    Args:
        piece: a full-dimensional piece (:class:`~exactgrasp.core.regions.Piece`).
        nus: the column of norms (None: nu_j = sqrt(nu2_j), the ball's).
        work: a :class:`Work` to count the solves and stages in, or None.
        negative: allow an optimum below 0.

    Returns:
        (s, r_1): the centre in s-coordinates and the largest radius.

    Example:
        The same centre as the LP stages give (:func:`lp_stages`):

        >>> from exactgrasp.core.balls import enumeration_centre
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> s, r = enumeration_centre(piece)
        >>> print(r, [str(x) for x in s])
        5*sqrt(2)/4 ['1/2', '3/11', '1/2']
    """
    nus = _nus(piece) if nus is None else nus
    rows = list(piece.facets)
    fixed: dict[int, Radical] = {}
    r1 = None
    while True:
        sols = stage_solutions(piece, nus, rows, fixed, work=work, negative=negative)
        if work is not None:
            work.stages += 1
        rho = max(b[1] for b in sols)
        r1 = rho if r1 is None else r1
        points = list({b[0] for b in sols if b[1] == rho})
        if len(points) == 1:
            return points[0], r1
        tight = [j for j in rows if j not in fixed
                 and all(piece.constraints[j].slack(p) == nus[j] * rho for p in points)]
        if not tight:  # cannot happen for a bounded piece (the optimal face is proper)
            raise AssertionError("optimal face without tight constraints")
        for j in tight:
            fixed[j] = rho


def _ball(piece: Piece, s, rho, method, work: Work | None = None) -> Ball:
    Ls = [sqrt(L2) for L2 in piece.lengths2]
    w = work or Work()
    return Ball(rho, tuple(s), tuple(L * x for L, x in zip(Ls, s)), method, w.solves, w.stages,
                tuple(w.trace))


def paper_ball(piece: Piece) -> tuple[Ball | None, EnumerationCounts]:
    """Method (a): the paper's (n+1)-hyperplane enumeration over all J hyperplanes of the piece,
    eqs. (47)-(52), for the radius (and the counts); the canonical centre by enumeration on the
    irredundant H-representation.

    Args:
        piece: a piece V^s_qr (:class:`~exactgrasp.core.regions.Piece`).

    Returns:
        (ball, counts): the :class:`Ball` (method "enumeration"), None for a piece that is not
        full-dimensional, and the :class:`EnumerationCounts`.

    Example:
        >>> from exactgrasp.core.balls import paper_ball
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> ball, counts = paper_ball(piece)
        >>> print(ball.radius, [str(x) for x in ball.center_l], ball.method, counts.tried)
        5*sqrt(2)/4 ['5/2', '3', '3'] enumeration 70
    """
    counts = EnumerationCounts()
    if not piece.full_dimensional:
        return None, counts
    nus = _nus(piece)
    work = Work()
    sols = stage_solutions(piece, nus, range(len(piece.constraints)), {}, counts, work)
    if not sols:
        raise AssertionError(f"{piece.name}: no inscribed ball found for a full-dimensional piece")
    radius = max(b[1] for b in sols)
    centre, r1 = enumeration_centre(piece, nus, work)
    if r1 != radius:  # redundant constraints cannot change the largest radius
        raise AssertionError(f"{piece.name}: radius {radius} over all hyperplanes, {r1} on facets")
    return _ball(piece, centre, radius, "enumeration", work), counts


def lp_ball(piece: Piece) -> Ball | None:
    """Method (b): certified LP stages; the enumeration decides where a certificate fails.

    Args:
        piece: a piece V^s_qr (:class:`~exactgrasp.core.regions.Piece`).

    Returns:
        The :class:`Ball` (method "lp", or "lp-fallback" where the enumeration decided), or
        None for a piece that is not full-dimensional.

    Example:
        >>> from exactgrasp.core.balls import lp_ball
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> ball = lp_ball(piece)
        >>> print(ball.radius, [str(x) for x in ball.center_l], ball.method)
        5*sqrt(2)/4 ['5/2', '3', '3'] lp
    """
    if not piece.full_dimensional:
        return None
    nus = _nus(piece)
    work = Work()
    try:
        centre, radius = lp_stages(piece, nus, work)
        method = "lp"
    except NoCertificate:
        work.trace.clear()  # the stages certified before the rejected proposal
        centre, radius = enumeration_centre(piece, nus, work)
        method = "lp-fallback"
    return _ball(piece, centre, radius, method, work)


def inscribed_ball(piece: Piece, method: str = "lp") -> Ball | None:
    """The largest inscribed ball with the canonical centre, by ``method`` "lp" or "paper".

    Args:
        piece: a piece V^s_qr (:class:`~exactgrasp.core.regions.Piece`).
        method: ``"lp"`` (:func:`lp_ball`) or ``"paper"`` (:func:`paper_ball`, eqs. 47-52).

    Returns:
        The :class:`Ball`, or None for a piece that is not full-dimensional.

    Example:
        Both methods give the same ball of V^2_12; the empty piece V^1_12 has none:

        >>> from exactgrasp.core.balls import inscribed_ball
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = make_pieces(c.hyperplanes)[1]  # V^2_12
        >>> a, b = inscribed_ball(piece), inscribed_ball(piece, "paper")
        >>> (a.radius, a.center_s) == (b.radius, b.center_s), str(a.radius)
        (True, '5*sqrt(2)/4')
        >>> inscribed_ball(make_pieces(c.hyperplanes)[0]) is None
        True
    """
    if method == "paper":
        return paper_ball(piece)[0]
    return lp_ball(piece)

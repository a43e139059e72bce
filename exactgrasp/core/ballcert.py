"""The exact certificate that a ball lies in the true GFPR (not only in one piece).

The GFPR of a candidate with m >= 2 boundary hyperplanes (eq. 31) is

    GFPR = box \\ (C+ ∪ C-),   C+ = {l : g_j(l) > 0 for all j},   C- = {l : g_j(l) < 0 for all j},

because l ∈ GFPR  <=>  l ∈ box and min_j g_j(l) <= 0 <= max_j g_j(l)  (regions.py), and the
negation of "min_j g_j <= 0" is "g_j > 0 for all j". C+ and C- are open convex polyhedra; when
nonempty their closures are K+ = {g_j >= 0 all j} and K- = {g_j <= 0 all j}
(regions.SignRegion).

Certificate (exact). A closed ball B(c, r), r >= 0, lies in the GFPR iff
  (i)   B ⊂ box: r <= l_i and r <= L_i - l_i for every i, and
  (ii)  C+ is empty or dist(c, K+) >= r, and
  (iii) C- is empty or dist(c, K-) >= r,
since a closed ball misses an open convex set C iff the distance from its centre to cl C is
>= r. The squared distance to K is the convex QP  min |x - c|^2, x ∈ K,  solved exactly in the
rational s-coordinates (l_i = L_i s_i, so |x - c|^2 = sum_i L_i^2 (x_i - c_i)^2 with M =
diag(L_i^2)): for an active set S the candidate is x = c + M^-1 G_S^T mu with
(G_S M^-1 G_S^T) mu = -(G_S c + g0_S); it is the nearest point iff mu >= 0 and x ∈ K (KKT,
checked exactly). Whether C± is empty is an exact LP (regions.SignRegion.nonempty).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.linalg import solve
from exactgrasp.core.regions import Piece, SignRegion, sign_regions

__all__ = ["Projection", "BallCertificate", "project", "certify_ball", "ball_in_piece",
           "sqrt_lower", "sqrt_upper", "SQRT_DENOMINATOR"]

#: Resolution of the rational square-root bounds (1/2^40 ~ 1e-12).
SQRT_DENOMINATOR = 2 ** 40


@dataclass(frozen=True)
class Projection:
    """The nearest point ``point`` of K to a point v (s-coordinates, metric diag(L_i^2)).

    ``active`` rows are tight with multipliers ``multipliers`` >= 0 (the KKT certificate);
    ``dist2`` = |point - v|^2 in arc length, exact.

    Example:
        >>> from fractions import Fraction
        >>> p = Projection((Fraction(1, 2),), (0,), (Fraction(1, 4),), Fraction(9, 4))
        >>> p.active, p.dist2
        ((0,), Fraction(9, 4))
    """

    point: tuple
    active: tuple[int, ...]
    multipliers: tuple
    dist2: object


def _candidate(K: SignRegion, L2: Sequence[Fraction], v: Sequence, S: Sequence[int]):
    """x = v + M^-1 G_S^T mu on the flat {rows S tight}; (x, mu, dist2) or None if singular."""
    n = len(L2)
    if not S:
        return tuple(v), (), Fraction(0)
    G = [K.c[j] for j in S]
    gram = [[sum((a[i] * b[i] / L2[i] for i in range(n)), Fraction(0)) for b in G] for a in G]
    rhs = [-K.value(j, v) for j in S]
    mu = solve(gram, rhs)
    if mu is None:
        return None
    x = tuple(v[i] + sum((mu[k] * G[k][i] for k in range(len(S))), Fraction(0)) / L2[i]
              for i in range(n))
    d2 = Fraction(0)
    for i in range(n):
        d2 = d2 + L2[i] * (x[i] - v[i]) * (x[i] - v[i])
    return x, tuple(mu), d2


def project(K: SignRegion, L2: Sequence[Fraction], v: Sequence,
            guess: Sequence[int] | None = None) -> Projection:
    """The exact nearest point of K to v (KKT verified); ``guess`` is an active set to try first.

    v may have Fraction or Radical coordinates. Raises AssertionError if K is empty (the
    obstacles used here are nonempty whenever this is called).

    Args:
        K: a nonempty closed sign region (K+ or K- of regions.sign_regions).
        L2: the squared edge lengths L_i^2 (the metric diag(L_i^2) of the s-coordinates).
        v: the point to project, in s-coordinates (l_i = L_i s_i).
        guess: an active set (row indices of K) to try before all the others, or None.

    Returns:
        The Projection: nearest point, active rows, their multipliers mu >= 0 and the exact
        squared arc-length distance.

    Example:
        >>> from exactgrasp.core.regions import sign_regions
        >>> from fractions import Fraction
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> hs = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> Kp, Km = sign_regions(hs)
        >>> p = project(Km, hs[0].lengths2, [Fraction(1, 2), Fraction(3, 11), Fraction(1, 2)])
        >>> p.point, p.active, p.dist2
        ((Fraction(1, 2), Fraction(7, 44), Fraction(7, 24)), (1,), Fraction(25, 8))
    """
    if K.contains(v):
        return Projection(tuple(v), (), (), Fraction(0))
    order = [] if guess is None else [tuple(sorted(guess))]
    for k in range(1, len(L2) + 1):
        order.extend(itertools.combinations(range(len(K.c0)), k))
    tried = set()
    for S in order:
        if S in tried:
            continue
        tried.add(S)
        cand = _candidate(K, L2, v, S)
        if cand is None:
            continue
        x, mu, d2 = cand
        if all(u >= 0 for u in mu) and K.contains(x):
            return Projection(x, S, mu, d2)
    raise AssertionError("no KKT point found: the obstacle is empty")


def sqrt_lower(q, D: int = SQRT_DENOMINATOR) -> Fraction:
    """A rational a/D <= sqrt(q) (q >= 0 rational), within 1/D.

    Args:
        q: a nonnegative rational (int, Fraction or a string such as "2/9").
        D: the denominator of the bound (default SQRT_DENOMINATOR = 2^40).

    Returns:
        The Fraction floor(sqrt(q) * D) / D.

    Example:
        >>> sqrt_lower(2, 1000), sqrt_lower(4), sqrt_lower("1/4", 10)
        (Fraction(707, 500), Fraction(2, 1), Fraction(1, 2))
    """
    q = Fraction(q)
    N = (q.numerator * D * D) // q.denominator
    return Fraction(math.isqrt(N), D)


def sqrt_upper(q, D: int = SQRT_DENOMINATOR) -> Fraction:
    """A rational a/D >= sqrt(q) (q >= 0 rational), within 1/D.

    Args:
        q: a nonnegative rational (int, Fraction or a string such as "2/9").
        D: the denominator of the bound (default SQRT_DENOMINATOR = 2^40).

    Returns:
        The Fraction ceil(sqrt(q) * D) / D.

    Example:
        >>> sqrt_upper(2, 1000), sqrt_upper(4), sqrt_upper("1/4", 10)
        (Fraction(283, 200), Fraction(2, 1), Fraction(1, 2))
    """
    q = Fraction(q)
    N = -((-q.numerator * D * D) // q.denominator)
    a = math.isqrt(N)
    if a * a < N:
        a += 1
    return Fraction(a, D)


@dataclass(frozen=True)
class BallCertificate:
    """Why B(center, radius) ⊂ GFPR (or not): exact squared distances in arc length.

    ``box2`` are the squared distances to the faces l_1 = 0, l_1 = L_1, l_2 = 0, ...;
    ``plus`` / ``minus`` the projections onto K+ / K- (None when C+ / C- is empty).

    Example:
        >>> from fractions import Fraction
        >>> b = BallCertificate(Fraction(1, 10), (Fraction(1, 4), Fraction(1, 4)), None, None,
        ...                     True)
        >>> b.inside, b.radius
        (True, Fraction(1, 10))
    """

    radius: object
    box2: tuple
    plus: Projection | None
    minus: Projection | None
    inside: bool


def certify_ball(hyperplanes: Sequence[Hyperplane], center_s: Sequence, radius,
                 obst: tuple[SignRegion, SignRegion] | None = None,
                 guesses: tuple | None = None) -> BallCertificate:
    """Exact test of B(center, radius) ⊂ GFPR by (i)-(iii) of the module docstring;
    ``obst`` are regions.sign_regions(hyperplanes) when already known, ``guesses`` active sets
    to try first for the projections onto K+ and K-.

    Args:
        hyperplanes: a candidate's boundary hyperplanes (``Candidate.hyperplanes``, m >= 1).
        center_s: the ball's centre in s-coordinates (l_i = L_i s_i), exact.
        radius: the ball's radius in arc length, exact (Fraction or Radical).
        obst: (K+, K-) from regions.sign_regions(hyperplanes), or None to compute them.
        guesses: a pair of active sets to try first for the projections, or None.

    Returns:
        The BallCertificate; its ``inside`` says whether B(center, radius) lies in the GFPR.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> hs = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> centre = [Fraction(1, 2), Fraction(3, 11), Fraction(1, 2)]
        >>> cert = certify_ball(hs, centre, Fraction(1, 10))
        >>> cert.inside, cert.plus.dist2, certify_ball(hs, [Fraction(1, 2)] * 3, centre[1]).inside
        (True, Fraction(25, 8), False)
    """
    L2 = hyperplanes[0].lengths2
    Kp, Km = obst if obst is not None else sign_regions(hyperplanes)
    r = radius
    r2 = r * r
    ok = r >= 0
    box2 = []
    for si, L2i in zip(center_s, L2):
        for side in (si, 1 - si):
            box2.append(L2i * side * side)
            ok = ok and side >= 0 and L2i * side * side >= r2
    projs = []
    for K, g in zip((Kp, Km), guesses or (None, None)):
        if not K.nonempty:
            projs.append(None)
            continue
        p = project(K, L2, center_s, g)
        projs.append(p)
        ok = ok and p.dist2 >= r2
    return BallCertificate(r, tuple(box2), projs[0], projs[1], bool(ok))


def ball_in_piece(piece: Piece, center_s: Sequence, radius) -> bool:
    """Exact test of B(center, radius) ⊂ piece: every constraint has slack >= nu * radius.

    Args:
        piece: one piece of a candidate's GFPR (regions.make_pieces).
        center_s: the ball's centre in s-coordinates, exact.
        radius: the ball's radius in arc length, exact.

    Returns:
        Whether the closed ball lies in the piece; False for an empty piece.

    Example:
        >>> from exactgrasp.core.regions import make_pieces
        >>> from fractions import Fraction
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> hs = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> centre = [Fraction(1, 2), Fraction(3, 11), Fraction(1, 2)]
        >>> [i for i, P in enumerate(make_pieces(hs)) if ball_in_piece(P, centre, Fraction(1, 10))]
        [1, 5, 6, 11]
    """
    if piece.empty:
        return False
    return all(con.slack(center_s) >= con.nu * radius for con in piece.constraints)

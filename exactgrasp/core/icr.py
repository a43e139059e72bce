"""Independent contact regions (ICR): the largest axis-aligned cube of finger positions.

A robot's fingers land anywhere in an interval of their edges, each independently of the
others. The finger intervals that hold the object whatever each finger does are an
axis-aligned box in the paper's arc-length coordinates l = (l_1, ..., l_n) (eq. 9); with an
equal half-width w for every finger it is the cube

    Q(c, w) = {l : |l_i - c_i| <= w, i = 1..n},

and finger i may land anywhere in [c_i - w, c_i + w] on its edge. (This is the answer of the
ICR literature: Ponce and Faverjon's maximal object segments -- the paper's reference [4] --
and the largest axis-aligned hypercube of valid grasps.) The stable ball B(c, r) of section
4.3 does *not* give each finger ±r: it allows joint moves with |Δl| <= r, and the largest cube
inside it has w = r / sqrt(n) (:func:`ball_cube`).

Cube of a piece. A cube lies in the half-space a . l + b >= 0 iff a . c + b - w |a|_1 >= 0
(the corner that minimises a . l is c - w sign(a)). In the rational s-coordinates of
regions.py (l_i = L_i s_i) a piece constraint is c_j . s + c0_j >= 0 and the cube is a box
with half-widths w / L_i, so the condition is

    c_j . s + c0_j - m_j w >= 0,    m_j = sum_i |c_ji| / L_i   (the l1 norm of a_j in l),

the inscribed-ball LP of balls.py with the column nu_j = |a_j|_2 replaced by m_j: one
irrational column, the same certified LP stages, and the same canonical centre rule (the
lexicographic max-min centre on the irredundant H-representation, with "distance" the
largest cube half-width, slack / m_j). :func:`piece_cube` uses the LP stages and falls back on
the enumeration of bases; :func:`piece_cube_enumerated` is the enumeration alone, the
independent check.

Cube of the whole GFPR (non-convex: box minus the open convex sets C+ and C-, trueball.py):
see :func:`gfpr_cube`. It is exact, not bounded: the largest cube is the best of finitely many
LPs of the same kind, computed without the pieces. For every grasp it equals the best piece's
cube (proved in proofs/icr_claim.py: the moments g_j are monotone in every l_i, all in one
direction, so a cube in the GFPR lies in one piece; unlike the largest ball), so for a grasp it
is an independent check of the piece cubes; for hyperplane arrangements that no grasp gives it
can be larger (proofs/icr_claim.NONGRASP).

Best piece. Per candidate, the piece whose cube is largest (exact comparison), ties broken by
the larger volume, then the smaller (q, r, side): the rule of the Stable GFPR (stable.py) with
w in place of r.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.balls import (NoCertificate, Work, enumeration_centre, lp_stages,
                                   stage_solutions)
from exactgrasp.core.cddlib import matrix_vertices
from exactgrasp.core.cone import canonical_ray
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import Constraint, Piece, SignRegion, box_constraints, sign_regions
from exactgrasp.core.stable import PieceResult, contact_points

__all__ = ["Cube", "GFPRCube", "l1_column", "piece_cube", "piece_cube_enumerated",
           "ball_cube", "best_piece", "cube_in_piece", "cube_corners_l", "linf_distance",
           "separating_directions", "gfpr_cube", "finger_intervals"]


@dataclass(frozen=True)
class Cube:
    """The cube Q(c, w): half-width ``half_width`` (arc length, the same for every finger) and
    centre c in s- and arc-length coordinates. ``method`` says how it was found: "lp",
    "lp-fallback" (the enumeration decided), "enumeration", "ball" (the cube inside a ball) or
    "gfpr" (gfpr_cube).

    Example:
        The best piece's cube of candidate (1, 2, 4) of the paper's object: each finger may
        land anywhere within 5/4 of (5/2, 3, 3):

        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> cube = c.icr.cube
        >>> print(cube.half_width, [str(x) for x in cube.center_l], cube.method)
        5/4 ['5/2', '3', '3'] lp
    """

    half_width: Radical
    center_s: tuple[Radical, ...]
    center_l: tuple[Radical, ...]
    method: str = ""
    #: per LP stage of the canonical centre (method "lp"): its optimum and the facets it fixes
    #: (balls.Work.trace)
    trace: tuple = field(default=(), compare=False, repr=False)


def _inverse_lengths(lengths2: Sequence[Fraction]) -> list[Radical]:
    # 1 / L_i = sqrt(L2_i) / L2_i, exact; numbers.sqrt caches, so the pieces share them
    return [sqrt(L2) / L2 for L2 in lengths2]


def l1_column(constraints: Sequence[Constraint], lengths2: Sequence[Fraction]) -> list[Radical]:
    """m_j = sum_i |c_ji| / L_i for every constraint: the l1 norm of its arc-length normal.

    Args:
        constraints: the constraints c_j . s + c0_j >= 0 (``Piece.constraints``).
        lengths2: the squared edge lengths L_i^2 (``Piece.lengths2``).

    Returns:
        The m_j, exact, in the order of ``constraints``.

    Example:
        The box sides of V^2_12 (candidate (1, 2, 4), edges of lengths 5, 11, 6) give 1/L_i:

        >>> from exactgrasp.core.icr import l1_column
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> p = c.pieces[1].piece
        >>> [str(m) for m in l1_column(p.constraints, p.lengths2)]
        ['132', '132', '1/5', '1/5', '1/11', '1/11', '1/6', '1/6']
    """
    return [_l1_norm(con, lengths2) for con in constraints]


#: m_j by the identity of the constraint and the lengths (id pair -> (objects, m_j)): the
#: pieces of a candidate share their box sides' and hyperplanes' Constraint objects and
#: lengths (regions.BoxCuts), so each m_j is made once per candidate
_L1_NORMS: dict[tuple[int, int], tuple] = {}


def _l1_norm(con: Constraint, lengths2: Sequence[Fraction]) -> Radical:
    key = (id(con), id(lengths2))
    hit = _L1_NORMS.get(key)
    if hit is not None and hit[0] is con and hit[1] is lengths2:
        return hit[2]
    m = Radical(0)
    for ci, Li in zip(con.c, _inverse_lengths(lengths2)):
        if ci:
            m = m + abs(ci) * Li
    if len(_L1_NORMS) >= 1 << 12:
        _L1_NORMS.clear()
    _L1_NORMS[key] = (con, lengths2, m)  # both kept: their ids stay their own
    return m


def _cube(lengths2, s, w, method) -> Cube:
    Ls = [sqrt(L2) for L2 in lengths2]
    return Cube(w, tuple(s), tuple(L * x for L, x in zip(Ls, s)), method)


def piece_cube(piece: Piece) -> Cube | None:
    """The largest cube of a full-dimensional piece, with the canonical centre (module doc);
    None for an empty or lower-dimensional piece (its cubes have w = 0).

    Args:
        piece: a piece V^s_qr (``PieceResult.piece``).

    Returns:
        The Cube (``half_width`` w, ``center_l`` and ``center_s``), or None.

    Example:
        >>> from exactgrasp.core.icr import piece_cube
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> cube = piece_cube(c.stable.piece)
        >>> print(cube.half_width, [str(x) for x in cube.center_l])
        5/4 ['5/2', '3', '3']
    """
    if not piece.full_dimensional:
        return None
    ms = l1_column(piece.constraints, piece.lengths2)
    work = Work()
    try:
        s, w = lp_stages(piece, ms, work)
        method = "lp"
    except NoCertificate:
        work.trace.clear()
        s, w = enumeration_centre(piece, ms)
        method = "lp-fallback"
    return dataclasses.replace(_cube(piece.lengths2, s, w, method), trace=tuple(work.trace))


def piece_cube_enumerated(piece: Piece) -> Cube | None:
    """The same cube by enumerating every basis of all J constraints (the half-width, as the
    paper enumerates balls, eqs. 47-52) and of every stage (the centre): the independent check
    of :func:`piece_cube`.

    Args:
        piece: a piece V^s_qr (``PieceResult.piece``).

    Returns:
        The Cube (method "enumeration"), or None for a piece that is not full-dimensional.

    Example:
        >>> from exactgrasp.core.icr import piece_cube_enumerated
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> cube = piece_cube_enumerated(c.stable.piece)
        >>> print(cube.half_width, [str(x) for x in cube.center_l], cube.method)
        5/4 ['5/2', '3', '3'] enumeration
    """
    if not piece.full_dimensional:
        return None
    ms = l1_column(piece.constraints, piece.lengths2)
    sols = stage_solutions(piece, ms, range(len(piece.constraints)), {})
    w = max(b[1] for b in sols)
    s, w1 = enumeration_centre(piece, ms)
    if w1 != w:  # redundant constraints cannot change the largest cube
        raise AssertionError(f"{piece.name}: cube {w} over all constraints, {w1} on facets")
    return _cube(piece.lengths2, s, w, "enumeration")


def ball_cube(center_s: Sequence[Radical], radius: Radical,
              lengths2: Sequence[Fraction]) -> Cube:
    """The largest cube inside the ball B(c, r) of n dimensions: the same centre,
    w = r / sqrt(n) (its corners c ± w(1, ..., 1) are at distance w sqrt(n) = r). This is all
    that the stable ball guarantees each finger independently.

    Args:
        center_s: the ball's centre in s-coordinates.
        radius: its radius r (arc length).
        lengths2: the squared edge lengths L_i^2.

    Returns:
        The Cube (method "ball") of half-width r / sqrt(n).

    Example:
        The stable ball of candidate (1, 2, 4) of the paper's object, r = 5 sqrt(2) / 4,
        n = 3, guarantees each finger less than the best piece's cube (5/4):

        >>> from exactgrasp.core.icr import ball_cube
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> b = c.stable.ball
        >>> print(ball_cube(b.center_s, b.radius, c.stable.piece.lengths2).half_width)
        5*sqrt(6)/12
    """
    n = len(lengths2)
    return _cube(lengths2, center_s, radius * sqrt(Fraction(1, n)), "ball")


def cube_in_piece(piece: Piece, center_s: Sequence, w) -> bool:
    """Exact test of Q(c, w) ⊂ piece: every constraint has slack >= m_j w.

    Args:
        piece: a piece V^s_qr.
        center_s: the cube's centre c in s-coordinates.
        w: its half-width (arc length).

    Returns:
        True iff the closed cube lies in the piece (False for an empty piece).

    Example:
        The largest cube of V^2_12 (candidate (1, 2, 4) of the paper's object) fits, one of
        twice its half-width does not:

        >>> from exactgrasp.core.icr import cube_in_piece
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> cube = c.stable.cube
        >>> [cube_in_piece(c.stable.piece, cube.center_s, k * cube.half_width) for k in (1, 2)]
        [True, False]
    """
    if piece.empty:
        return False
    ms = l1_column(piece.constraints, piece.lengths2)
    return all(con.slack(center_s) - m * w >= 0 for con, m in zip(piece.constraints, ms))


def cube_corners_l(cube: Cube) -> list[tuple[Radical, ...]]:
    """The 2^n corners of the cube in arc length, c_i ± w, in lexicographic sign order.

    Args:
        cube: the cube Q(c, w).

    Returns:
        The 2^n corners, each a tuple of n exact arc lengths; the signs of w run through
        (-1, ..., -1), (-1, ..., -1, 1), ..., (1, ..., 1).

    Example:
        >>> from exactgrasp.core.icr import cube_corners_l
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> corners = cube_corners_l(c.icr.cube)
        >>> len(corners), [str(x) for x in corners[0]], [str(x) for x in corners[-1]]
        (8, ['5/4', '7/4', '7/4'], ['15/4', '17/4', '17/4'])
    """
    w = cube.half_width
    return [tuple(c + sg * w for c, sg in zip(cube.center_l, signs))
            for signs in itertools.product((-1, 1), repeat=len(cube.center_l))]


def finger_intervals(edges, cube: Cube) -> list[dict]:
    """Per finger the interval [c_i - w, c_i + w] of arc length on its edge and its two end
    points as contact points r_0i + l t_i (eq. 9): what each finger may do independently.

    Args:
        edges: the candidate's edges (``Candidate.edges``).
        cube: a cube of finger positions (e.g. ``Candidate.icr.cube``).

    Returns:
        One dict per finger: ``label``, ``from`` and ``to`` (arc lengths), ``from_point`` and
        ``to_point`` (contact points).

    Example:
        >>> from exactgrasp.core.icr import finger_intervals
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> first = finger_intervals(c.edges, c.icr.cube)[0]
        >>> first["label"], str(first["from"]), str(first["to"])
        (1, '5/4', '15/4')
    """
    lengths = [e.length for e in edges]
    lo = [c - cube.half_width for c in cube.center_l]
    hi = [c + cube.half_width for c in cube.center_l]
    s_lo = [x / L for x, L in zip(lo, lengths)]
    s_hi = [x / L for x, L in zip(hi, lengths)]
    p_lo = contact_points(edges, s_lo)
    p_hi = contact_points(edges, s_hi)
    return [{"label": e.label, "from": a, "to": b, "from_point": pa, "to_point": pb}
            for e, a, b, pa, pb in zip(edges, lo, hi, p_lo, p_hi)]


# -- the best piece ---------------------------------------------------------------------------

def _cmp(a, b) -> int:
    return (a > b) - (a < b)


def _compare(x: PieceResult, y: PieceResult) -> int:
    c = _cmp(y.cube.half_width, x.cube.half_width) or _cmp(y.volume, x.volume)
    return c or _cmp(x.piece.key, y.piece.key)


def best_piece(pieces: Sequence[PieceResult]) -> PieceResult | None:
    """The piece with the largest cube (then larger volume, then smaller (q, r, side)).

    Args:
        pieces: the PieceResults of one candidate (``Candidate.pieces``).

    Returns:
        The best PieceResult, or None when no piece has a cube.

    Example:
        >>> from exactgrasp.core.icr import best_piece
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> best = best_piece(c.pieces)
        >>> best.piece.name, str(best.cube.half_width), best_piece([]) is None
        ('V^2_12', '5/4', True)
    """
    full = [p for p in pieces if p.cube is not None]
    if not full:
        return None
    return sorted(full, key=functools.cmp_to_key(_compare))[0]


# -- the whole GFPR ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Direction:
    """A separating direction of an obstacle K = {G s + g0 >= 0} (regions.SignRegion): a ray
    rho >= 0 of one of the cones C_sigma (gfpr_cube's doc), with the affine function
    alpha(s) = -(rho . (G s + g0)) = a . s + a0 and the l1 norm N = sum_i |(G^T rho)_i| / L_i,
    so that the cube Q(c, w) misses the open set C whenever a . c + a0 - N w >= 0."""

    rho: tuple[Fraction, ...]
    a: tuple[Fraction, ...]
    a0: Fraction
    N: Radical


def separating_directions(K: SignRegion, lengths2: Sequence[Fraction]) -> list[Direction]:
    """Every extreme ray of every cone C_sigma = {rho >= 0 : sigma_i (G^T rho)_i >= 0}, sigma
    in {-1, 1}^n, with N > 0 (cddlib's exact double description), without repeats, in order.

    Args:
        K: the closure of C+ or C- (regions.sign_regions).
        lengths2: the squared edge lengths L_i^2.

    Returns:
        The Directions in the order of their canonical rays rho.

    Example:
        The obstacle C+ of candidate (1, 2, 4) of the paper's object has four, one ray per
        hyperplane P_j:

        >>> from exactgrasp.core.icr import separating_directions
        >>> from exactgrasp.core.regions import sign_regions
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> ds = separating_directions(sign_regions(c.hyperplanes)[0], c.hyperplanes[0].lengths2)
        >>> [tuple(map(int, d.rho)) for d in ds], [str(d.N) for d in ds]
        ([(0, 0, 0, 1), (0, 0, 1, 0), (0, 1, 0, 0), (1, 0, 0, 0)], ['1320', '3960', '132', '132'])
    """
    m = len(K.c0)
    n = len(lengths2)
    inv = _inverse_lengths(lengths2)
    found: dict[tuple[Fraction, ...], None] = {}
    for sigma in itertools.product((1, -1), repeat=n):
        rows = [[Fraction(0)] + [Fraction(int(j == k)) for k in range(m)] for j in range(m)]
        rows += [[Fraction(0)] + [sg * K.c[j][i] for j in range(m)]
                 for i, sg in enumerate(sigma)]
        _, rays, _ = matrix_vertices(rows)
        for r in rays:
            found.setdefault(canonical_ray(r), None)
    out = []
    for rho in sorted(found):
        u = [sum((rho[j] * K.c[j][i] for j in range(m)), Fraction(0)) for i in range(n)]
        if not any(u):
            continue  # rho . (G s + g0) is constant: it separates nothing from K nonempty
        N = Radical(0)
        for ui, Li in zip(u, inv):
            if ui:
                N = N + abs(ui) * Li
        a0 = -sum((rj * g for rj, g in zip(rho, K.c0)), Fraction(0))
        out.append(Direction(rho, tuple(-x for x in u), a0, N))
    return out


def linf_distance(directions: Sequence[Direction], s: Sequence) -> Radical:
    """d_inf(c, K) = max(0, max_rho (a . c + a0) / N): the l_inf (arc-length) distance from
    c to the obstacle K, exact (the dual of min ||x - c||_inf over x in K; gfpr_cube's doc).

    Args:
        directions: the obstacle's separating directions (:func:`separating_directions`).
        s: the point c in s-coordinates.

    Returns:
        The distance, exact; 0 for a point of K.

    Example:
        The centre of the best cube of candidate (1, 2, 4) of the paper's object is at
        distance 5/4, its half-width, from C+:

        >>> from exactgrasp.core.icr import linf_distance, separating_directions
        >>> from exactgrasp.core.regions import sign_regions
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> ds = separating_directions(sign_regions(c.hyperplanes)[0], c.hyperplanes[0].lengths2)
        >>> print(linf_distance(ds, c.icr.cube.center_s), linf_distance(ds, [0, 0, 0]))
        5/4 17/4
    """
    best = Radical(0)
    for d in directions:
        v = d.a0
        for ai, si in zip(d.a, s):
            if ai:
                v = v + ai * si
        if v > 0:
            q = v / d.N
            if q > best:
                best = q
    return best


@dataclass(frozen=True)
class _Rows:
    """An LP region for balls.lp_stages: constraints, the rows that take part, dimension."""

    constraints: tuple[Constraint, ...]
    facets: tuple[int, ...]
    lengths2: tuple[Fraction, ...]


@dataclass(frozen=True)
class GFPRCube:
    """The largest cube of the whole GFPR of a candidate, exact.

    ``cube`` is the largest cube (exact half-width and a canonical centre, module doc of
    gfpr_cube); ``piece`` the first piece (q, r, side) that holds it whole, or None when it
    crosses pieces; ``best_piece_half_width`` the best piece's cube; ``plus`` / ``minus`` the
    separating directions (indices into ``directions_plus`` / ``directions_minus``) that
    certify the cube misses C+ / C- (None when that set is empty); ``lps`` counts the LPs
    solved and ``pairs`` the pairs of directions there were.

    Example:
        For candidate (1, 2, 4) of the paper's object the largest cube of the GFPR is the
        best piece's (V^2_12, key (1, 2, 2)), as for every grasp:

        >>> from exactgrasp.core.icr import gfpr_cube
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> g = gfpr_cube(c.hyperplanes, c.pieces)
        >>> print(g.cube.half_width, g.piece, g.exceeds_pieces, g.certify(c.hyperplanes))
        5/4 (1, 2, 2) False True
    """

    cube: Cube
    piece: tuple[int, int, int] | None
    best_piece_half_width: Radical
    plus: int | None
    minus: int | None
    directions_plus: tuple[Direction, ...]
    directions_minus: tuple[Direction, ...]
    lps: int = 0
    pairs: int = 0

    @property
    def in_single_piece(self) -> bool:
        return self.piece is not None

    @property
    def exceeds_pieces(self) -> bool:
        """True when the GFPR holds a cube larger than every piece's cube."""
        return self.cube.half_width > self.best_piece_half_width

    def certify(self, hyperplanes: Sequence[Hyperplane]) -> bool:
        """Exact check that the cube lies in the GFPR: inside the box, and its separating
        directions (recomputed from the hyperplanes) keep it off C+ and C-."""
        L2 = hyperplanes[0].lengths2
        c, w = self.cube.center_s, self.cube.half_width
        inv = _inverse_lengths(L2)
        if not all(si - w * Li >= 0 and 1 - si - w * Li >= 0 for si, Li in zip(c, inv)):
            return False
        for K in sign_regions(hyperplanes):
            if K.nonempty and linf_distance(separating_directions(K, L2), c) < w:
                return False
        return True


def _pair_rows(box, dp, dm, k, kk) -> list:
    rows = list(box)
    if k is not None:
        rows.append(_direction_row(dp[k]))
    if kk is not None:
        rows.append(_direction_row(dm[kk]))
    return rows


def _direction_row(d: Direction) -> tuple[Constraint, Radical]:
    return Constraint("sep", d.a, d.a0, Fraction(0)), d.N


def _solve(rows: Sequence[tuple[Constraint, Radical]], lengths2, full: bool):
    """max w s.t. c . s + c0 - m w >= 0 over rows: (s, w) by certified LP stages (the optimum
    value alone, at an optimal vertex, unless ``full``: then the canonical centre)."""
    region = _Rows(tuple(r[0] for r in rows), tuple(range(len(rows))), tuple(lengths2))
    col = [r[1] for r in rows]
    try:
        return lp_stages(region, col, first_only=not full)
    except NoCertificate:
        # the LP is always feasible (w below every bound) and its optimum may be negative:
        # rows that no cube of half-width >= 0 satisfies (a corner of the box that both
        # obstacles cut off, say); the exact value still orders and prunes the pairs
        return enumeration_centre(region, col, negative=True)


def gfpr_cube(hyperplanes: Sequence[Hyperplane], pieces: Sequence[PieceResult]) -> GFPRCube | None:
    """The largest cube of the GFPR = box minus (C+ ∪ C-) of a candidate, exact.

    Why it is a finite maximum of LPs. A closed cube Q(c, w) misses the open convex set C
    (nonempty, closure K = {G s + g0 >= 0}) iff d_inf(c, K) >= w, the l_inf distance in arc
    length (a point of Q in int K could be moved towards c, inside K, to l_inf distance < w).
    By LP duality, d_inf(c, K) = max over rho >= 0 with |G^T rho|_* <= 1 of -rho . (G c + g0),
    where |u|_* = sum_i |u_i| / L_i is the dual norm; on each orthant cone C_sigma of u = G^T rho
    the norm is linear, so the maximum of the linear-fractional -rho . (G c + g0) / |G^T rho|_*
    is taken at an extreme ray of C_sigma (a ray with G^T rho = 0 only lowers it, as K is
    nonempty). Hence d_inf(c, K) = max(0, max_k alpha_k(c) / N_k) over the finitely many
    ``separating_directions``, and the largest cube of the GFPR is

        max over pairs (k, k') of  max w  s.t.  box (w <= l_i, w <= L_i - l_i),
                                              alpha+_k(c) - N+_k w >= 0,  alpha-_k'(c) - N-_k' w >= 0,

    each an LP with one irrational column, solved exactly by the certified LP stages. Pairs are
    taken in the order of an exact upper bound (the LP with one of the two rows), and the search
    stops when no remaining bound exceeds the best value: the result is the exact maximum.

    The centre: the best piece's cube when it is as large as the maximum (then the cube lies in
    that piece); otherwise the lexicographic max-min centre of the first pair (in the order of
    the bounds, ties in the order of the directions) whose LP attains the maximum.

    Args:
        hyperplanes: the candidate's boundary hyperplanes (``Candidate.hyperplanes``).
        pieces: its pieces with their cubes (``Candidate.pieces``).

    Returns:
        The GFPRCube (``cube``: half-width and centre; ``piece``: the key of the piece that
        holds it, when one does), or None when the GFPR holds no cube of positive width.

    Example:
        >>> from exactgrasp.core.icr import gfpr_cube
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> g = gfpr_cube(c.hyperplanes, c.pieces)
        >>> print(g.cube.half_width, g.best_piece_half_width)
        5/4 5/4
    """
    if len(hyperplanes) < 2:
        return None
    best = best_piece(pieces)
    if best is None and not any(not p.piece.empty for p in pieces):
        return None
    L2 = tuple(hyperplanes[0].lengths2)
    box = [(con, m) for con, m in zip(box_constraints(L2), l1_column(box_constraints(L2), L2))]
    Kp, Km = sign_regions(hyperplanes)
    dp = separating_directions(Kp, L2) if Kp.nonempty else []
    dm = separating_directions(Km, L2) if Km.nonempty else []
    pairs, lps = _bounded_pairs(box, L2, dp, dm)
    floor = best.cube.half_width if best is not None else Radical(0)
    top, first = floor, None
    for k, kk, bound in pairs:
        if bound is not None and bound <= top:
            break  # no pair left can beat the best cube found (the best piece's at first)
        rows = _pair_rows(box, dp, dm, k, kk)
        _, w = _solve(rows, L2, False)
        lps += 1
        if w > top:
            top, first = w, rows
    found = (tuple(dp), tuple(dm), lps, len(pairs))
    if first is None:
        # no cube larger than the best piece's: that cube is the answer (it lies in its piece)
        return _piece_answer(L2, pieces, best, found)
    s, w = _solve(first, L2, True)
    if w != top:
        raise AssertionError("the pair's LP lost its optimum")
    cube = _cube(L2, s, w, "gfpr")
    holder = next((p.piece.key for p in pieces if p.cube is not None
                   and cube_in_piece(p.piece, s, w)), None)
    return GFPRCube(cube, holder, floor, _certifier(dp, s, w), _certifier(dm, s, w),
                    tuple(dp), tuple(dm), lps + 1, len(pairs))


def _bounded_pairs(box, L2, dp, dm) -> tuple[list, int]:
    """The pairs (k, k', bound) of directions for C+ and C-, best bound first, and the LPs
    solved for the bounds. A pair's bound is the smaller of its two single-direction LPs (the
    box and one row), each of which bounds every pair that contains it."""
    lps = 0
    sides = []
    for ds in (dp, dm):
        vals = []
        for d in ds:
            _, w = _solve(box + [_direction_row(d)], L2, False)
            lps += 1
            vals.append(w)
        sides.append(vals)
    if dp and dm:
        pairs = [(k, kk, sides[0][k] if sides[0][k] < sides[1][kk] else sides[1][kk])
                 for k in range(len(dp)) for kk in range(len(dm))]
    elif dp:
        pairs = [(k, None, sides[0][k]) for k in range(len(dp))]
    elif dm:
        pairs = [(None, kk, sides[1][kk]) for kk in range(len(dm))]
    else:  # C+ and C- are empty: the GFPR is the box
        pairs = [(None, None, None)]
    # best bound first (exact comparisons; sorted() is stable, so ties keep direction order)
    pairs.sort(key=functools.cmp_to_key(lambda x, y: 0 if x[2] is None else _cmp(y[2], x[2])))
    return pairs, lps


def _piece_answer(L2, pieces: Sequence[PieceResult], best: PieceResult | None,
                  found: tuple) -> GFPRCube:
    """The GFPR cube when no pair beats the best piece's cube: that cube (certified by the
    directions ``found`` = (dp, dm, lps, pairs)), or a point cube when no piece is
    full-dimensional (the GFPR has no interior)."""
    dp, dm, lps, npairs = found
    if best is None:
        p = next(p.piece for p in pieces if not p.piece.empty)
        cube = _cube(L2, p.vertices_s[0], Radical(0), "gfpr")
        return GFPRCube(cube, p.key, Radical(0), None, None, dp, dm, lps, npairs)
    cube = Cube(best.cube.half_width, best.cube.center_s, best.cube.center_l, "gfpr")
    return GFPRCube(cube, best.piece.key, best.cube.half_width,
                    _certifier(dp, cube.center_s, cube.half_width),
                    _certifier(dm, cube.center_s, cube.half_width), dp, dm, lps, npairs)


def _certifier(directions: Sequence[Direction], s, w) -> int | None:
    """The first direction that keeps Q(s, w) off its obstacle (None if there are none)."""
    if not directions:
        return None
    for i, d in enumerate(directions):
        v = d.a0
        for ai, si in zip(d.a, s):
            if ai:
                v = v + ai * si
        if v - d.N * w >= 0:
            return i
    raise AssertionError("no separating direction certifies the cube")

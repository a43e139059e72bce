"""The convex pieces V^1_qr, V^2_qr of the GFPR and GFPR membership (eqs. 22-31).

For boundary hyperplanes P_q, P_r with q < r (docs/design.md):

    V^1_qr = P_q^+ ∩ P_r^- ∩ box,     V^2_qr = P_q^- ∩ P_r^+ ∩ box,     box = {0 <= l <= L},

and the GFPR is their union over all pairs (eq. 31). Pieces are computed in the rational
s-coordinates s_i = l_i / L_i (the box is the unit cube), where cddlib's exact module gives the
vertices and an irredundant H-representation; vertices are mapped to arc length l_i = L_i s_i.

Membership (proof). Let m >= 2 and l in the box. If l is in a piece, some g_q(l) >= 0 and some
g_r(l) <= 0 with q != r, so min_j g_j(l) <= 0 <= max_j g_j(l). Conversely, if
min_j g_j(l) <= 0 <= max_j g_j(l), take q with g_q(l) = max >= 0 and r with g_r(l) = min <= 0;
if q = r then max = min = 0, so every g_j(l) = 0 and any pair q' != r' contains l; else l lies in
V^1_qr (q < r) or V^2_rq (q > r). Hence, for m >= 2,

    l ∈ GFPR  <=>  0 <= l <= L  and  min_j g_j(l) <= 0 <= max_j g_j(l).

(For m = 1 the union of eq. (31) is empty, although every l on P_1 balances the object.)
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from numbers import Rational
from functools import cached_property
from typing import Sequence

import flint

from exactgrasp.core.cddlib import canonical_hrep, cdd_lp_feasible, matrix_vertices
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.linalg import rank
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.errors import InputError, InputTypeError, shown
from exactgrasp.structure import PieceLabel

__all__ = ["Constraint", "Polytope", "Piece", "SignRegion", "BoxCuts", "make_piece",
           "make_piece_cdd", "make_pieces", "make_polytope", "half_space", "sign_regions",
           "in_gfpr", "box_constraints", "affine_dimension", "vertex_masks", "facet_vertices",
           "section", "gfpr_boundary"]


@dataclass(frozen=True)
class Constraint:
    """The half-space c . s + c0 >= 0 (s-coordinates), named as in the paper.

    ``nu2`` is the squared norm of its normal in arc-length coordinates, so that the distance
    in l-space from a point to the hyperplane is (c . s + c0) / sqrt(nu2) (eq. 46).

    Args:
        name: how reports name it (``P1+``, ``l2>=0``, ``l2<=L2``).
        c: the normal in s-coordinates.
        c0: the constant term.
        nu2: the squared l-norm of the normal, sum_i c_i^2 / L_i^2.

    Example:
        >>> from fractions import Fraction
        >>> con = Constraint("x", (Fraction(1), Fraction(-1)), Fraction(0), Fraction(2))
        >>> con.slack([3, 1]), con.nu, con.row()
        (Fraction(2, 1), Radical('sqrt(2)'), (Fraction(0, 1), Fraction(1, 1), Fraction(-1, 1)))
    """

    name: str
    c: tuple[Fraction, ...]
    c0: Fraction
    nu2: Fraction

    @property
    def nu(self) -> Radical:
        return sqrt(self.nu2)

    def slack(self, s: Sequence):
        v = self.c0
        for ci, si in zip(self.c, s):
            if ci:
                v = v + ci * si
        return v

    def row(self) -> tuple[Fraction, ...]:
        """cddlib row [c0, c]."""
        return (self.c0,) + self.c


def box_constraints(lengths2: Sequence[Fraction],
                    labels: Sequence[int] = ()) -> list[Constraint]:
    """l_i >= 0 and l_i <= L_i (eq. 38) as s_i >= 0 and 1 - s_i >= 0; normals have |.| = 1/L_i.

    Named by the edge labels when given (the finger on edge 4 has l4 >= 0, l4 <= L4), else
    by position.

    Args:
        lengths2: the squared edge lengths L_i^2.
        labels: the fingers' edge labels, one per length (else the names use 1, 2, ...).

    Returns:
        The 2n constraints l_1 >= 0, l_1 <= L_1, l_2 >= 0, ... in this order.

    Example:
        >>> from fractions import Fraction
        >>> [con.name for con in box_constraints([Fraction(25), Fraction(121)], (1, 4))]
        ['l1>=0', 'l1<=L1', 'l4>=0', 'l4<=L4']
    """
    n = len(lengths2)
    names = list(labels) if len(labels) == n else list(range(1, n + 1))
    out = []
    for i, L2 in enumerate(lengths2):
        e = tuple(Fraction(int(j == i)) for j in range(n))
        k = names[i]
        out.append(Constraint(f"l{k}>=0", e, Fraction(0), 1 / L2))
        out.append(Constraint(f"l{k}<=L{k}", tuple(-x for x in e), Fraction(1), 1 / L2))
    return out


def half_space(h: Hyperplane, sign: int) -> Constraint:
    """P_j^+ (sign +1: g_j >= 0) or P_j^- (sign -1: g_j <= 0) as a Constraint (eqs. 20-21).

    Args:
        h: the boundary hyperplane P_j.
        sign: +1 for P_j^+, -1 for P_j^-.

    Returns:
        The half-space, named ``P<label>+`` or ``P<label>-``.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> half_space(hs[0], 1).name, half_space(hs[0], -1).c0
        ('P1+', Fraction(561, 1))
    """
    c = h.c if sign > 0 else tuple(-x for x in h.c)
    c0 = h.c0 if sign > 0 else -h.c0
    return Constraint(f"P{h.label}{'+' if sign > 0 else '-'}", c, c0, h.norm2_l)


@dataclass(frozen=True)
class Polytope:
    """A bounded polytope {s : c . s + c0 >= 0 for every constraint} (s-coordinates), exact.

    ``vertices_s`` are sorted lexicographically; ``dimension`` is -1 for an empty polytope.
    ``facets`` and ``equalities`` index ``constraints``: an irredundant H-representation
    (cddlib's canonical form).

    Args:
        constraints: the half-spaces c . s + c0 >= 0.
        lengths2: the squared edge lengths L_i^2 (s_i = l_i / L_i).
        vertices_s: the vertices in s-coordinates, sorted.
        dimension: the affine dimension (-1: empty).
        facets: indices of the constraints that are facets.
        equalities: indices of the constraints that hold with equality on the polytope.

    Example:
        >>> from fractions import Fraction
        >>> L2 = [Fraction(4), Fraction(9)]
        >>> P = make_polytope(box_constraints(L2), L2)
        >>> P.dimension, P.full_dimensional, P.vertices_l[3], P.contains_s([Fraction(1, 2), 2])
        (2, True, (Radical('2'), Radical('3')), False)
    """

    constraints: tuple[Constraint, ...]
    lengths2: tuple[Fraction, ...]
    vertices_s: tuple[tuple[Fraction, ...], ...]
    dimension: int
    facets: tuple[int, ...]
    equalities: tuple[int, ...]
    #: per constraint, the bit mask of the vertices (indices into vertices_s) where it is tight,
    #: when known (see vertex_masks; a derived value: not part of ``==``)
    tight_masks: tuple[int, ...] = field(default=(), compare=False, repr=False)
    #: the vertices as primitive integer rows (D, x_1, ..., x_n), s = x / D, D > 0, when known
    #: (volume.py's determinants in integers; derived, not part of ``==``)
    vertices_h: tuple[tuple[int, ...], ...] = field(default=(), compare=False, repr=False)

    #: what error messages call it
    name = "polytope"

    @property
    def empty(self) -> bool:
        return self.dimension < 0

    @property
    def full_dimensional(self) -> bool:
        return self.dimension == len(self.lengths2)

    @property
    def vertices_l(self) -> tuple[tuple[Radical, ...], ...]:
        """Vertices in arc length, l_i = L_i s_i."""
        Ls = [sqrt(L2) for L2 in self.lengths2]
        return tuple(tuple(L * x for L, x in zip(Ls, v)) for v in self.vertices_s)

    def contains_s(self, s: Sequence) -> bool:
        """Exact membership of a point given in s-coordinates."""
        return all(con.slack(s) >= 0 for con in self.constraints)


@dataclass(frozen=True)
class Piece(PieceLabel, Polytope):
    """One convex piece V^side_qr, exact (a Polytope with its label (q, r, side)).

    ``constraints`` are the J = 2n + 2 half-spaces of eqs. (37)-(38): the two boundary
    half-spaces first, then l_1 >= 0, l_1 <= L_1, l_2 >= 0, ...

    Args:
        q: the label of the first hyperplane P_q.
        r: the label of the second hyperplane P_r (q < r).
        side: 1 for V^1_qr = P_q^+ ∩ P_r^-, 2 for V^2_qr = P_q^- ∩ P_r^+.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> p = make_piece(hs[0], hs[1], 2)
        >>> (p.q, p.r, p.side), p.dimension, len(p.vertices_s), p.constraints[p.facets[0]].name
        ((1, 2, 2), 3, 10, 'P1-')
    """

    q: int = field(kw_only=True)
    r: int = field(kw_only=True)
    side: int = field(kw_only=True)


@dataclass(frozen=True)
class SignRegion:
    """K+ = {s : g_j(s) >= 0 for all j} (sign +1) or K- = {s : g_j(s) <= 0 for all j} (sign -1),
    s-coordinates: the closure of the open sign region C± = {sign g_j > 0 for all j} when C± is
    nonempty. The GFPR (m >= 2) is the box minus C+ ∪ C- (module docstring).

    ``halves`` are the m half-spaces sign g_j >= 0 (P_j^+ or P_j^-) in the hyperplanes' order,
    ``box`` the box constraints. K± itself is not clipped to the box; ``in_box`` is K± ∩ box.

    Args:
        sign: +1 for K+, -1 for K-.
        halves: the half-spaces sign g_j >= 0, one per hyperplane.
        box: the box constraints (eq. 38).
        lengths2: the squared edge lengths L_i^2.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> Kp, Km = sign_regions(hs)
        >>> Kp.contains([1, 1, 1]), Km.contains([1, 1, 1]), Kp.nonempty, Kp.in_box.dimension
        (True, False, True, 3)
    """

    sign: int
    halves: tuple[Constraint, ...]
    box: tuple[Constraint, ...]
    lengths2: tuple[Fraction, ...]

    @cached_property
    def c(self) -> tuple[tuple[Fraction, ...], ...]:
        """The rows c_j of the half-spaces c_j . s + c0_j >= 0."""
        return tuple(h.c for h in self.halves)

    @cached_property
    def c0(self) -> tuple[Fraction, ...]:
        return tuple(h.c0 for h in self.halves)

    @cached_property
    def nu2(self) -> tuple[Fraction, ...]:
        """Squared l-norms of the row normals, sum_i c_ji^2 / L_i^2."""
        return tuple(h.nu2 for h in self.halves)

    @cached_property
    def nonempty(self) -> bool:
        """Is the open set C± nonempty? (If not, it constrains no ball.)  Exact LP."""
        return _open_nonempty(self.c, self.c0)

    @cached_property
    def in_box(self) -> Polytope:
        """K± ∩ box, exact V- and H-representation."""
        return make_polytope(self.halves + self.box, self.lengths2)

    def value(self, j: int, s: Sequence):
        """c_j . s + c0_j (exact)."""
        return self.halves[j].slack(s)

    def contains(self, s: Sequence) -> bool:
        """Exact membership of s in K± (not clipped to the box)."""
        return all(h.slack(s) >= 0 for h in self.halves)


def _open_nonempty(c: Sequence[Sequence[Fraction]], c0: Sequence[Fraction]) -> bool:
    """Is {s : c_j . s + c0_j > 0 for all j} nonempty?  Exact.

    Homogenise (s = y / tau, tau > 0): the strict system is scale invariant, so it is solvable
    iff {(tau, y) : c_j . y + c0_j tau >= 1, tau >= 1} is nonempty (an exact LP).
    """
    n = len(c[0])
    rows = [[Fraction(-1), c0j] + list(cj) for cj, c0j in zip(c, c0)]
    rows.append([Fraction(-1), Fraction(1)] + [Fraction(0)] * n)
    return cdd_lp_feasible(rows)


def affine_dimension(points: Sequence[Sequence[Fraction]]) -> int:
    """Dimension of the affine hull of the points (-1 for none).

    Args:
        points: exact points, all of one dimension.

    Returns:
        The affine dimension, exact (a rank of differences).

    Example:
        >>> affine_dimension([(0, 0), (1, 1), (2, 2)]), affine_dimension([(0, 0), (1, 0), (0, 1)])
        (1, 2)
    """
    if not points:
        return -1
    p0 = points[0]
    diffs = [[a - b for a, b in zip(p, p0)] for p in points[1:]]
    return rank(diffs) if diffs else 0


def vertex_masks(piece: Polytope) -> tuple[int, ...]:
    """Per constraint, the bit mask of the vertices (indices into ``vertices_s``) where it is
    tight: the face lattice of the polytope (exact; BoxCuts leaves it ready, else slacks decide).

    Args:
        piece: a Polytope (or Piece).

    Returns:
        One int per constraint; bit i is set when vertex i lies on it.

    Example:
        >>> from fractions import Fraction
        >>> L2 = [Fraction(1), Fraction(1)]
        >>> vertex_masks(make_polytope(box_constraints(L2), L2))
        (3, 12, 5, 10)
    """
    if piece.tight_masks:
        return piece.tight_masks
    verts = piece.vertices_s
    return tuple(sum(1 << i for i, v in enumerate(verts) if con.slack(v) == 0)
                 for con in piece.constraints)


def facet_vertices(piece: Polytope) -> tuple[tuple[int, ...], ...]:
    """Per facet (in the order of ``piece.facets``), the indices of the vertices on it.

    Args:
        piece: a Polytope (or Piece).

    Returns:
        Tuples of indices into ``piece.vertices_s``, increasing.

    Example:
        >>> from fractions import Fraction
        >>> L2 = [Fraction(1), Fraction(1)]
        >>> facet_vertices(make_polytope(box_constraints(L2), L2))
        ((0, 1), (2, 3), (0, 2), (1, 3))
    """
    masks = vertex_masks(piece)
    return tuple(tuple(i for i in range(len(piece.vertices_s)) if masks[f] >> i & 1)
                 for f in piece.facets)


def section(h: Hyperplane) -> tuple[tuple[Radical, ...], ...]:
    """Vertices (arc length, exact, in the lexicographic order of s) of the section P_j ∩ box
    (eqs. 20-21 with the box of eq. 38); none when P_j has a zero normal.

    Args:
        h: the hyperplane P_j.

    Returns:
        The vertices of P_j ∩ box in arc length (Radicals).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> len(section(hs[0])), section(hs[0])[1]
        (4, (Radical('0'), Radical('17/2'), Radical('0')))
    """
    if all(x == 0 for x in h.c):
        return ()
    rows = [con.row() for con in box_constraints(h.lengths2)] + [(h.c0,) + h.c]
    verts, _, _ = matrix_vertices(rows, eq_rows=[len(rows) - 1])
    Ls = [sqrt(L2) for L2 in h.lengths2]
    return tuple(tuple(L * x for L, x in zip(Ls, v)) for v in sorted(set(verts)))


def make_piece(hq: Hyperplane, hr: Hyperplane, side: int) -> Piece:
    """V^1_qr (side 1: P_q^+ ∩ P_r^-) or V^2_qr (side 2: P_q^- ∩ P_r^+), with the box.

    The convex pieces of eqs. (22)-(30), with the constraints of eqs. (37)-(38).

    Args:
        hq: the hyperplane P_q.
        hr: the hyperplane P_r (q < r).
        side: 1 or 2.

    Returns:
        The exact Piece, labelled (q, r, side); empty (dimension -1) when the cut misses the box.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> pieces = [make_piece(hs[0], hs[1], side) for side in (1, 2)]
        >>> [(p.dimension, len(p.vertices_s)) for p in pieces]
        [(-1, 0), (3, 10)]
    """
    return BoxCuts([hq, hr]).piece(0, 1, side, (hq.label, hr.label, side))


def make_piece_cdd(hq: Hyperplane, hr: Hyperplane, side: int) -> Piece:
    """The same piece by cddlib's double description (the independent method of the tests).

    Args:
        hq: the hyperplane P_q.
        hr: the hyperplane P_r (q < r).
        side: 1 (V^1_qr) or 2 (V^2_qr).

    Returns:
        The exact Piece, equal to ``make_piece(hq, hr, side)``.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> p = make_piece_cdd(hs[0], hs[2], 1)
        >>> p == make_piece(hs[0], hs[2], 1), p.dimension, p.vertices_s[0]
        (True, 3, (Fraction(0, 1), Fraction(5, 22), Fraction(1, 1)))
    """
    sq, sr = (1, -1) if side == 1 else (-1, 1)
    cons = ([half_space(hq, sq), half_space(hr, sr)]
            + box_constraints(hq.lengths2, hq.edge_labels))
    return make_polytope(cons, hq.lengths2, (hq.label, hr.label, side))


def make_polytope(cons: Sequence[Constraint], lengths2: Sequence[Fraction],
                  key: tuple[int, int, int] | None = None) -> Polytope:
    """The bounded polytope {c . s + c0 >= 0 for every constraint} (exact V- and irredundant
    H-representation); a Piece labelled ``key`` = (q, r, side) when given.

    Args:
        cons: the half-spaces c . s + c0 >= 0; they must bound the polytope (include the box).
        lengths2: the squared edge lengths L_i^2.
        key: the label (q, r, side) of a piece, or None for a plain Polytope.

    Returns:
        The Polytope (or Piece), its vertices sorted, facets and equalities indexing ``cons``.

    Example:
        >>> from fractions import Fraction
        >>> L2 = [Fraction(1), Fraction(1)]
        >>> cut = Constraint("x+y<=1", (Fraction(-1), Fraction(-1)), Fraction(1), Fraction(2))
        >>> P = make_polytope([cut] + box_constraints(L2), L2)
        >>> [tuple(str(x) for x in v) for v in P.vertices_s], P.facets
        ([('0', '0'), ('0', '1'), ('1', '0')], (0, 1, 3))
    """
    rows = [con.row() for con in cons]
    verts, rays, lines = matrix_vertices(rows)
    if rays or lines:
        raise AssertionError("a piece inside the box must be bounded")
    verts = tuple(sorted(set(verts)))
    dim = affine_dimension(verts)
    facets: tuple[int, ...] = ()
    eqs: tuple[int, ...] = ()
    if verts:
        _, lin, kept = canonical_hrep(rows)
        eqs = tuple(sorted(i for i in kept if _lin_of(i, kept, lin)))
        facets = tuple(sorted(i for i in kept if i not in eqs))
    made = (tuple(cons), tuple(lengths2), verts, dim, facets, eqs)
    return Polytope(*made) if key is None else Piece(*made, **_label(key))


def _label(key: tuple[int, int, int]) -> dict:
    return dict(zip(("q", "r", "side"), key))


def sign_regions(hyperplanes: Sequence[Hyperplane]) -> tuple[SignRegion, SignRegion]:
    """K+ (all g_j >= 0) and K- (all g_j <= 0) of the hyperplanes P_j: the GFPR (m >= 2) is the
    box minus the interiors-relative-to-the-box of K± ∩ box, by the membership criterion above.

    Args:
        hyperplanes: a candidate's boundary hyperplanes P_j (at least one).

    Returns:
        (K+, K-), SignRegions sharing the box constraints.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> [(K.sign, len(K.in_box.vertices_s)) for K in sign_regions(hs)]
        [(1, 9), (-1, 7)]
    """
    h0 = hyperplanes[0]
    box = tuple(box_constraints(h0.lengths2, h0.edge_labels))
    return tuple(SignRegion(sign, tuple(half_space(h, sign) for h in hyperplanes), box,
                            tuple(h0.lengths2)) for sign in (1, -1))


def _lin_of(i: int, kept: list[int], lin: set[int]) -> bool:
    # canonical_hrep reports linearity by new row position
    return kept.index(i) in lin


def make_pieces(hyperplanes: Sequence[Hyperplane]) -> list[Piece]:
    """Every piece V^1_qr, V^2_qr for q < r, ordered by (q, r, side) (eqs. 22-31).

    Args:
        hyperplanes: a candidate's boundary hyperplanes P_j.

    Returns:
        The m (m - 1) pieces, empty ones included.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> ps = make_pieces(hs)
        >>> len(ps), [(p.q, p.r, p.side) for p in ps if p.empty]
        (12, [(1, 2, 1)])
    """
    cuts = BoxCuts(hyperplanes)
    out = []
    for a in range(len(hyperplanes)):
        for b in range(a + 1, len(hyperplanes)):
            for side in (1, 2):
                out.append(cuts.piece(a, b, side))
    return out


class BoxCuts:
    """The pieces of one candidate as cuts of the unit cube by two half-spaces, in integers.

    A vertex of V = cube ∩ {σ_q g_q >= 0} ∩ {σ_r g_r >= 0} has n independent tight constraints,
    k of them cube facets. k = n: a cube vertex satisfying both signs. k = n - 1: a point of a
    cube edge on P_q (or P_r) satisfying the other sign (P_q crosses the edge where g_q changes
    sign strictly; a cube vertex with g_q = 0 is a case k = n). k = n - 2: the point of a 2-face
    where P_q and P_r meet, when their restrictions to the face are independent. So the vertex
    set is the union of these, filtered by sign, and it is computed once per candidate: the
    integer values of every g_j at the 2^n cube vertices, the crossings of every P_j with the
    n 2^(n-1) edges, and per pair the meets on the C(n, 2) 2^(n-2) 2-faces. Points are kept
    homogeneous, (D, x_1, ..., x_n) with integers D > 0, s = x / D, so that every sign is an
    integer sign. A full-dimensional piece's facets are the inclusion-maximal sets of tight
    vertices (every proper face lies in a facet, and a facet is the tight set of some
    constraint). Where two constraints share a facet, and for flat pieces (both rare), the
    H-representation is cddlib's, so that it is the same whichever way a piece is built.

    Args:
        hyperplanes: a candidate's boundary hyperplanes P_j (``Candidate.hyperplanes``).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> p = BoxCuts(hs).piece(0, 1, 2)
        >>> p == make_piece_cdd(hs[0], hs[1], 2), len(p.vertices_s), len(p.facets)
        (True, 10, 7)
    """

    def __init__(self, hyperplanes: Sequence[Hyperplane]):
        self.hyperplanes = list(hyperplanes)
        h0 = self.hyperplanes[0]
        self.n = n = len(h0.c)
        self.lengths2 = tuple(h0.lengths2)
        self.box = box_constraints(h0.lengths2, h0.edge_labels)
        self.halves = [(half_space(h, 1), half_space(h, -1)) for h in self.hyperplanes]
        # g_j(s) = (a0_j + a_j . x) / D at a point (D, x): integer rows, positive scale
        self.rows = [_int_row(h.c0, h.c) for h in self.hyperplanes]
        # values at the cube vertices, vertex mask v (bit i set: s_i = 1)
        self.val = [[a0 + sum(a[i] for i in range(n) if v >> i & 1) for v in range(1 << n)]
                    for a0, a in self.rows]
        self._edges = [self._crossings(j) for j in range(len(self.hyperplanes))]
        self._meet_cache: tuple = (None, None)
        # each point's s-coordinates, made once: a cube vertex or a crossing of P_j is a vertex
        # of many pieces (which then share the tuple)
        self._fractions: dict[tuple[int, ...], tuple[Fraction, ...]] = {}

    def _crossings(self, j: int) -> list[tuple[int, ...]]:
        """Points where P_j crosses a cube edge strictly inside it (homogeneous)."""
        n, val = self.n, self.val[j]
        out = []
        for k in range(n):
            bit = 1 << k
            for v in range(1 << n):
                if v & bit:
                    continue
                g0, g1 = val[v], val[v | bit]
                if (g0 > 0 > g1) or (g0 < 0 < g1):
                    D = g0 - g1
                    xk = g0
                    if D < 0:
                        D, xk = -D, -xk
                    out.append(_norm((D,) + tuple(xk if i == k else (D if v >> i & 1 else 0)
                                                   for i in range(n))))
        return out

    def _g(self, j: int, pt: tuple[int, ...]) -> int:
        a0, a = self.rows[j]
        v = a0 * pt[0]
        for ai, xi in zip(a, pt[1:]):
            if ai and xi:
                v += ai * xi
        return v

    def _meets(self, q: int, r: int) -> list[tuple[int, ...]]:
        """Points where P_q and P_r meet inside a 2-face of the cube (homogeneous)."""
        n = self.n
        aq, ar = self.rows[q][1], self.rows[r][1]
        vq, vr = self.val[q], self.val[r]
        out = []
        for k1, k2 in itertools.combinations(range(n), 2):
            det = aq[k1] * ar[k2] - aq[k2] * ar[k1]
            if not det:
                continue
            mask = (1 << k1) | (1 << k2)
            for v in range(1 << n):
                if v & mask:
                    continue
                # aq1 x + aq2 y = -vq[v], ar1 x + ar2 y = -vr[v]  (x = s_k1, y = s_k2)
                bq, br = -vq[v], -vr[v]
                x = bq * ar[k2] - br * aq[k2]
                y = aq[k1] * br - ar[k1] * bq
                D = det
                if D < 0:
                    D, x, y = -D, -x, -y
                if not (0 <= x <= D and 0 <= y <= D):
                    continue
                pt = tuple(x if i == k1 else y if i == k2 else (D if v >> i & 1 else 0)
                           for i in range(n))
                out.append(_norm((D,) + pt))
        return out

    def _points(self, a: int, b: int, sq: int, sr: int) -> set[tuple[int, ...]]:
        """The vertices (homogeneous) of cube ∩ {sq g_a >= 0} ∩ {sr g_b >= 0}: cube vertices,
        edge crossings and 2-face meets with the right signs (class docstring)."""
        vq, vr = self.val[a], self.val[b]
        pts = {(1,) + tuple(v >> i & 1 for i in range(self.n)) for v in range(1 << self.n)
               if sq * vq[v] >= 0 and sr * vr[v] >= 0}
        pts.update(pt for pt in self._edges[a] if sr * self._g(b, pt) >= 0)
        pts.update(pt for pt in self._edges[b] if sq * self._g(a, pt) >= 0)
        if self._meet_cache[0] != (a, b):  # both sides of a pair share the meets
            self._meet_cache = ((a, b), self._meets(a, b))
        pts.update(self._meet_cache[1])
        return pts

    def _masks(self, a: int, b: int, order: Sequence[tuple[int, ...]]) -> list[int]:
        """Per constraint (P_q, P_r, then s_i >= 0, 1 - s_i >= 0), the bit mask of the points
        of ``order`` where it is tight (integer signs)."""
        n = self.n
        masks = [0] * (2 + 2 * n)
        for idx, p in enumerate(order):
            bit = 1 << idx
            if self._g(a, p) == 0:
                masks[0] |= bit
            if self._g(b, p) == 0:
                masks[1] |= bit
            for i in range(n):
                if p[1 + i] == 0:
                    masks[2 + 2 * i] |= bit
                elif p[1 + i] == p[0]:
                    masks[3 + 2 * i] |= bit
        return masks

    def piece(self, a: int, b: int, side: int, key: tuple[int, int, int] | None = None) -> Piece:
        """V^side of hyperplanes a < b (indices), with the constraints in the documented order."""
        hq, hr = self.hyperplanes[a], self.hyperplanes[b]
        sq, sr = (1, -1) if side == 1 else (-1, 1)
        cons = (self.halves[a][0 if sq > 0 else 1], self.halves[b][0 if sr > 0 else 1],
                *self.box)
        key = key or (hq.label, hr.label, side)
        pts = self._points(a, b, sq, sr)
        if not pts:
            return Piece(cons, self.lengths2, (), -1, (), (), **_label(key))
        fr = self._fractions
        pairs = sorted((fr[p] if p in fr else fr.setdefault(p, _as_fractions(p)), p)
                       for p in pts)
        verts = tuple(v for v, _ in pairs)
        order = [p for _, p in pairs]
        dim = flint.fmpz_mat([list(p) for p in order]).rank() - 1
        if dim < self.n:  # flat: cddlib's canonical form for the facets and implicit equalities
            return make_polytope(cons, self.lengths2, key)
        masks = self._masks(a, b, order)
        facets = _maximal(masks)
        if facets is None:
            _, lin, kept = canonical_hrep([con.row() for con in cons])
            facets = tuple(sorted(kept))
        return Piece(cons, self.lengths2, verts, dim, facets, (), tuple(masks), tuple(order),
                     **_label(key))


def _int_row(c0: Fraction, c: Sequence[Fraction]) -> tuple[int, tuple[int, ...]]:
    den = math.lcm(c0.denominator, *(x.denominator for x in c))
    return int(c0 * den), tuple(int(x * den) for x in c)


def _norm(pt: tuple[int, ...]) -> tuple[int, ...]:
    g = math.gcd(*pt)
    return pt if g == 1 else tuple(x // g for x in pt)


def _as_fractions(pt: tuple[int, ...]) -> tuple[Fraction, ...]:
    D = pt[0]
    return tuple(Fraction(x, D) for x in pt[1:])


def _maximal(masks: Sequence[int]) -> tuple[int, ...] | None:
    """Indices of the inclusion-maximal nonzero masks, or None when two constraints share one
    (two copies of a facet: which copy cddlib keeps depends on its LPs, so it decides)."""
    out = []
    for j, m in enumerate(masks):
        if not m:
            continue
        if any(o != m and o & m == m for o in masks):
            continue
        if any(masks[i] == m for i in out):
            return None
        out.append(j)
    return tuple(out)


def in_gfpr(hyperplanes: Sequence[Hyperplane], l: Sequence) -> bool:
    """Exact GFPR membership of the arc-length point l (eq. 31; the module docstring proves it).

    l is in the GFPR when it lies in the box 0 <= l_i <= L_i and the moments g_j(l) of the
    hyperplanes P_j do not all have one strict sign: min_j g_j(l) <= 0 <= max_j g_j(l).

    Args:
        hyperplanes: a candidate's boundary hyperplanes (``Candidate.hyperplanes``).
        l: one exact arc length per finger (ints, Fractions or Radicals).

    Returns:
        Whether l lies in the GFPR (its boundary included); False for fewer than two
        hyperplanes.

    Raises:
        InputError: ``hyperplanes`` is not a list of Hyperplanes, or ``l`` is not a list of
            their dimension.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import analyze_candidate, friction_coefficients, in_gfpr, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> in_gfpr(c.hyperplanes, [Fraction(5, 2), 3, 3]), in_gfpr(c.hyperplanes, [0, 0, 0])
        (True, False)
    """
    _check_point(hyperplanes, l)
    if len(hyperplanes) < 2:
        return False
    # Strings ("5/2", the printed form) become numbers once, for the box and the moments alike.
    l = [li if isinstance(li, Radical) else Radical(li) for li in l]
    L2s = hyperplanes[0].lengths2
    for li, L2 in zip(l, L2s):
        if li < 0 or li * li > L2:
            return False
    vals = [h.g_l(l) for h in hyperplanes]
    return min(vals) <= 0 <= max(vals)


def _check_point(hyperplanes: object, l: object) -> None:
    """in_gfpr's arguments: Hyperplanes of one candidate and an exact point of its dimension."""
    if not isinstance(hyperplanes, (list, tuple)) or not all(
            isinstance(h, Hyperplane) for h in hyperplanes):
        raise InputTypeError(f"hyperplanes: {shown(hyperplanes)} is not a list of Hyperplanes "
                             f"(Candidate.hyperplanes)")
    if not isinstance(l, (list, tuple)):
        raise InputTypeError(f"l: {shown(l)} is not a list of one arc length per finger")
    if hyperplanes and len(l) != len(hyperplanes[0].lengths2):
        raise InputError(f"l: {len(l)} arc lengths given for {len(hyperplanes[0].lengths2)} "
                         f"fingers")
    for i, x in enumerate(l, 1):
        if isinstance(x, str):
            Radical(x)  # the printed form or an exact number, else InputError
        elif isinstance(x, bool) or not isinstance(x, (Radical, Rational)):
            raise InputTypeError(f"l, finger {i}: {shown(x)} is not an exact number")


# ---------------------------------------------------------------- the GFPR's boundary (3 fingers)

Polygon3 = tuple[tuple[Fraction, ...], ...]


def gfpr_boundary(hyperplanes: Sequence[Hyperplane]) -> list[Polygon3]:
    """The boundary of the GFPR (eq. 31) of three fingers as convex polygons in s, exact, each
    with its vertices in cyclic order.

    By sign_regions the GFPR (m >= 2) is the box less the interiors of K+ ∩ box and K- ∩ box.
    So its boundary is made of the facets of a full-dimensional K± ∩ box that lie on a P_j, and
    of the box's faces less K+ and K- (a convex polygon less a convex set: the parts outside
    its half-spaces one after another). Up to sets of area 0 (where two polygons meet), the
    union of the polygons is the boundary; a picture of the union's boundary, with no interior
    face of two pieces in it.

    Args:
        hyperplanes: a candidate's boundary hyperplanes P_j.

    Returns:
        The polygons (tuples of s-points); none for fewer than two hyperplanes or other than
        three fingers.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> hs = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                        friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> polygons = gfpr_boundary(hs)
        >>> len(polygons), polygons[0][0]
        (14, (Fraction(1, 1), Fraction(5, 22), Fraction(1, 1)))
    """
    if len(hyperplanes) < 2 or len(hyperplanes[0].c) != 3:
        return []
    regions = [R for R in sign_regions(hyperplanes) if R.in_box.full_dimensional]
    out: list[Polygon3] = []
    for R in regions:  # the facets of K± ∩ box on a P_j
        P = R.in_box
        for f, ids in zip(P.facets, facet_vertices(P)):
            if P.constraints[f].name.startswith("P") and len(ids) >= 3:
                out.append(_cyclic([P.vertices_s[i] for i in ids], P.constraints[f].c))
    for i in range(3):  # the box's faces s_i = 0 and s_i = 1 less K+ and K-
        for v in (Fraction(0), Fraction(1)):
            parts = [_box_face(i, v)]
            for R in regions:
                parts = [q for part in parts for q in _less(part, R.halves)]
            out.extend(parts)
    return out


def _box_face(i: int, v: Fraction) -> Polygon3:
    """The square s_i = v of the unit cube, its corners in cyclic order."""
    j, k = [a for a in range(3) if a != i]
    out = []
    for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
        p = [Fraction(0)] * 3
        p[i], p[j], p[k] = v, Fraction(a), Fraction(b)
        out.append(tuple(p))
    return tuple(out)


def _clip(poly: Polygon3, c: Sequence[Fraction], c0: Fraction, sign: int) -> Polygon3:
    """The part of a convex polygon where sign * (c . s + c0) >= 0 (Sutherland-Hodgman, exact;
    the cyclic order is kept)."""
    def val(p):
        return sign * (c0 + sum(ci * pi for ci, pi in zip(c, p)))

    out: list[tuple[Fraction, ...]] = []
    for a, b in zip(poly, poly[1:] + poly[:1]):
        va, vb = val(a), val(b)
        if va >= 0:
            out.append(a)
        if (va > 0 > vb) or (va < 0 < vb):
            t = va / (va - vb)
            out.append(tuple(x + t * (y - x) for x, y in zip(a, b)))
    return tuple(out)


def _less(poly: Polygon3, halves: Sequence[Constraint]) -> list[Polygon3]:
    """A convex polygon less the convex set {every half >= 0}: the convex parts where the first
    k - 1 halves hold and the k-th fails, k = 1, ..., m; parts of area 0 left out."""
    out = []
    rest = poly
    for h in halves:
        part = _clip(rest, h.c, h.c0, -1)
        if _has_area(part):
            out.append(part)
        rest = _clip(rest, h.c, h.c0, 1)
        if not _has_area(rest):
            break
    return out


def _has_area(poly: Polygon3) -> bool:
    """Whether the polygon's vertices span a plane (three of them not on one line), exactly."""
    if len(poly) < 3:
        return False
    a = poly[0]
    for b in poly[1:]:
        for c in poly[1:]:
            u = [x - y for x, y in zip(b, a)]
            w = [x - y for x, y in zip(c, a)]
            if (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                    u[0] * w[1] - u[1] * w[0]) != (0, 0, 0):
                return True
    return False


def _cyclic(points: Sequence[tuple[Fraction, ...]], normal: Sequence[Fraction]) -> Polygon3:
    """The vertices of a convex polygon on a plane with this normal in cyclic order, by exact
    comparisons: projected onto the two coordinates the normal's largest one leaves, sorted by
    angle around an interior point (the mean of the vertices)."""
    from functools import cmp_to_key

    drop = max(range(3), key=lambda k: abs(normal[k]))
    x, y = [k for k in range(3) if k != drop]
    cx = sum(p[x] for p in points) / len(points)
    cy = sum(p[y] for p in points) / len(points)

    def half(p):  # 0 for angles in [0, pi), 1 for [pi, 2 pi)
        dx, dy = p[x] - cx, p[y] - cy
        return 0 if dy > 0 or (dy == 0 and dx > 0) else 1

    def cmp(p, q):
        hp, hq = half(p), half(q)
        if hp != hq:
            return hp - hq
        cross = (p[x] - cx) * (q[y] - cy) - (p[y] - cy) * (q[x] - cx)
        return -1 if cross > 0 else (1 if cross < 0 else 0)

    return tuple(sorted(points, key=cmp_to_key(cmp)))

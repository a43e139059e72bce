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

from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from exactgrasp.cone import canonical_hrep, matrix_vertices
from exactgrasp.hyperplanes import Hyperplane
from exactgrasp.linalg import rank
from exactgrasp.numbers import Radical, sqrt

__all__ = ["Constraint", "Piece", "make_piece", "make_pieces", "make_polytope", "sign_regions",
           "in_gfpr", "box_constraints"]


@dataclass(frozen=True)
class Constraint:
    """The half-space c . s + c0 >= 0 (s-coordinates), named as in the paper.

    ``nu2`` is the squared norm of its normal in arc-length coordinates, so that the distance
    in l-space from a point to the hyperplane is (c . s + c0) / sqrt(nu2) (eq. 46).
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


def _half(h: Hyperplane, sign: int) -> Constraint:
    c = h.c if sign > 0 else tuple(-x for x in h.c)
    c0 = h.c0 if sign > 0 else -h.c0
    return Constraint(f"P{h.label}{'+' if sign > 0 else '-'}", c, c0, h.norm2_l)


@dataclass(frozen=True)
class Piece:
    """One convex piece V^side_qr, exact.

    ``constraints`` are the J = 2n + 2 half-spaces of eqs. (37)-(38): the two boundary
    half-spaces first, then l_1 >= 0, l_1 <= L_1, l_2 >= 0, ... ``vertices_s`` are sorted
    lexicographically; ``dimension`` is -1 for an empty piece. ``facets`` and ``equalities``
    index ``constraints``: an irredundant H-representation (cddlib's canonical form).
    """

    q: int
    r: int
    side: int
    constraints: tuple[Constraint, ...]
    lengths2: tuple[Fraction, ...]
    vertices_s: tuple[tuple[Fraction, ...], ...]
    dimension: int
    facets: tuple[int, ...]
    equalities: tuple[int, ...]

    @property
    def empty(self) -> bool:
        return self.dimension < 0

    @property
    def full_dimensional(self) -> bool:
        return self.dimension == len(self.lengths2)

    @property
    def name(self) -> str:
        return f"V^{self.side}_{self.q}{self.r}"

    @property
    def key(self) -> tuple[int, int, int]:
        return (self.q, self.r, self.side)

    @property
    def vertices_l(self) -> tuple[tuple[Radical, ...], ...]:
        """Vertices in arc length, l_i = L_i s_i."""
        Ls = [sqrt(L2) for L2 in self.lengths2]
        return tuple(tuple(L * x for L, x in zip(Ls, v)) for v in self.vertices_s)

    def contains_s(self, s: Sequence) -> bool:
        """Exact membership of a point given in s-coordinates."""
        return all(con.slack(s) >= 0 for con in self.constraints)


def affine_dimension(points: Sequence[Sequence[Fraction]]) -> int:
    """Dimension of the affine hull of the points (-1 for none)."""
    if not points:
        return -1
    p0 = points[0]
    diffs = [[a - b for a, b in zip(p, p0)] for p in points[1:]]
    return rank(diffs) if diffs else 0


def make_piece(hq: Hyperplane, hr: Hyperplane, side: int) -> Piece:
    """V^1_qr (side 1: P_q^+ ∩ P_r^-) or V^2_qr (side 2: P_q^- ∩ P_r^+), with the box."""
    sq, sr = (1, -1) if side == 1 else (-1, 1)
    cons = [_half(hq, sq), _half(hr, sr)] + box_constraints(hq.lengths2, hq.edge_labels)
    return make_polytope(cons, hq.lengths2, (hq.label, hr.label, side))


def make_polytope(cons: Sequence[Constraint], lengths2: Sequence[Fraction],
                  key: tuple[int, int, int] = (0, 0, 0)) -> Piece:
    """The bounded polytope {c . s + c0 >= 0 for every constraint} as a Piece (exact V- and
    irredundant H-representation); ``key`` is its (q, r, side) label."""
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
    return Piece(*key, tuple(cons), tuple(lengths2), verts, dim, facets, eqs)


def sign_regions(hyperplanes: Sequence[Hyperplane]) -> tuple[Piece, Piece]:
    """box ∩ {g_j >= 0 for all j} and box ∩ {g_j <= 0 for all j}: the GFPR (m >= 2) is the box
    minus the interiors-relative-to-the-box of these two, by the membership criterion above."""
    h0 = hyperplanes[0]
    box = box_constraints(h0.lengths2, h0.edge_labels)
    pos = make_polytope([_half(h, 1) for h in hyperplanes] + box, h0.lengths2)
    neg = make_polytope([_half(h, -1) for h in hyperplanes] + box, h0.lengths2)
    return pos, neg


def _lin_of(i: int, kept: list[int], lin: set[int]) -> bool:
    # canonical_hrep reports linearity by new row position
    return kept.index(i) in lin


def make_pieces(hyperplanes: Sequence[Hyperplane]) -> list[Piece]:
    """Every piece V^1_qr, V^2_qr for q < r, ordered by (q, r, side)."""
    out = []
    for a in range(len(hyperplanes)):
        for b in range(a + 1, len(hyperplanes)):
            for side in (1, 2):
                out.append(make_piece(hyperplanes[a], hyperplanes[b], side))
    return out


def in_gfpr(hyperplanes: Sequence[Hyperplane], l: Sequence) -> bool:
    """Exact GFPR membership of arc-length point l (see the module docstring for the proof)."""
    if len(hyperplanes) < 2:
        return False
    L2s = hyperplanes[0].lengths2
    for li, L2 in zip(l, L2s):
        li = Radical(li) if not isinstance(li, Radical) else li
        if li < 0 or li * li > L2:
            return False
    vals = [h.g_l(l) for h in hyperplanes]
    return min(vals) <= 0 <= max(vals)

"""Exact volumes of pieces (eqs. 54-55).

A full-dimensional piece is triangulated by recursive pulling: pick the lexicographically
smallest vertex v0 (the apex), triangulate every facet not containing v0 the same way, and cone
each of its simplices from v0. Every face of a piece is cut out by some of its constraints, so
the faces of a face G are the vertex sets G ∩ {constraint tight} of affine dimension dim G - 1.
Each simplex contributes |det[1 ...; v_1 ... v_(n+1)]| / n! (eq. 54); the volume is the sum
(eq. 55). This is done in the rational s-coordinates; since l_i = L_i s_i, the volume in arc
length is vol_s * prod L_i = vol_s * sqrt(prod L_i^2).
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import lru_cache
from typing import Sequence

import flint

from exactgrasp.core.linalg import det
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.regions import Polytope, sign_regions, vertex_masks

__all__ = ["triangulate", "face_triangulator", "volume_s", "volume_l", "simplex_volume", "gfpr_volume"]


def simplex_volume(points: Sequence[Sequence[Fraction]]) -> Fraction:
    """|det[1 ... 1; v_1 ... v_(n+1)]| / n! for n+1 points of R^n (eq. 54).

    Args:
        points: the n+1 vertices of a simplex in R^n, exact rationals.

    Returns:
        Its volume, a Fraction (0 for a degenerate simplex).

    Example:
        >>> from exactgrasp.core.volume import simplex_volume
        >>> simplex_volume([(0, 0), (1, 0), (0, 1)]), simplex_volume([(0, 0), (2, 0), (0, 3)])
        (Fraction(1, 2), Fraction(3, 1))
    """
    n = len(points) - 1
    M = [[Fraction(1)] * (n + 1)] + [[p[i] for p in points] for i in range(n)]
    return abs(det(M)) / math.factorial(n)


def triangulate(piece: Polytope) -> list[tuple[int, ...]]:
    """Simplices (tuples of indices into piece.vertices_s) of a pulling triangulation.

    Faces are vertex bit masks. The facets of a face F are the inclusion-maximal proper
    nonempty sets F ∩ T_j (T_j: the vertices where constraint j is tight): every proper face of
    F lies in a facet of F, and each facet of F is F ∩ T_j for a constraint j tight on it and
    not on F. So the face lattice needs no rank computation.

    Args:
        piece: a bounded polytope in s-coordinates.

    Returns:
        The simplices, each a tuple of dimension + 1 vertex indices; [] unless the piece is
        full-dimensional.

    Example:
        The unit box of two fingers (edges of length 2 and 3), cut into two triangles:

        >>> from exactgrasp.core.regions import box_constraints, make_polytope
        >>> from exactgrasp.core.volume import triangulate
        >>> box = make_polytope(box_constraints([4, 9]), [4, 9])
        >>> box.vertices_s[3], triangulate(box)
        ((Fraction(1, 1), Fraction(1, 1)), [(0, 1, 3), (0, 2, 3)])
    """
    if not piece.full_dimensional:
        return []
    tri = face_triangulator(vertex_masks(piece))
    return list(tri((1 << len(piece.vertices_s)) - 1, piece.dimension))


def face_triangulator(masks: Sequence[int]):
    """The pulling triangulation of the faces of a polytope, given per constraint the bit mask
    of the points where it is tight: ``tri(face, dim)`` is the tuple of simplices (tuples of
    dim + 1 point indices) of the face ``face`` (a mask) of dimension ``dim``. A face's
    triangulation depends on the face alone (its apex is its lowest index), so faces that
    share a sub-face triangulate it alike.

    Args:
        masks: per constraint, the bit mask of the point indices where it is tight.

    Returns:
        The function ``tri(face, dim)`` (cached).

    Example:
        The square with corners 0: (0, 0), 1: (1, 0), 2: (1, 1), 3: (0, 1) and its four sides
        x = 0 (points 0, 3), x = 1 (1, 2), y = 0 (0, 1), y = 1 (2, 3):

        >>> from exactgrasp.core.volume import face_triangulator
        >>> tri = face_triangulator([0b1001, 0b0110, 0b0011, 0b1100])
        >>> tri(0b1111, 2), tri(0b0110, 1)
        (((0, 1, 2), (0, 2, 3)), ((1, 2),))
    """
    tight = [t for t in set(masks) if t]

    @lru_cache(maxsize=None)
    def tri(face: int, dim: int) -> tuple[tuple[int, ...], ...]:
        apex = (face & -face).bit_length() - 1  # lowest index = lexicographically least vertex
        if dim == 0:
            return ((apex,),)
        subs = {face & t for t in tight}
        subs.discard(face)
        subs.discard(0)
        facets = [f for f in subs if not any(g != f and g & f == f for g in subs)]
        out = []
        for f in sorted(f for f in facets if not f >> apex & 1):  # any fixed order will do
            out.extend((apex,) + s for s in tri(f, dim - 1))
        return tuple(out)

    return tri


def volume_s(piece: Polytope) -> Fraction:
    """Volume of the piece in s-coordinates (rational); 0 unless full-dimensional.

    The sum of the simplex volumes (eqs. 54-55) of its :func:`triangulate` simplices.

    Args:
        piece: a bounded polytope in s-coordinates.

    Returns:
        The exact volume, a Fraction.

    Example:
        >>> from exactgrasp.core.regions import box_constraints, make_polytope
        >>> from exactgrasp.core.volume import volume_s
        >>> volume_s(make_polytope(box_constraints([4, 9]), [4, 9]))
        Fraction(1, 1)
    """
    simplices = triangulate(piece)
    if not simplices:
        return Fraction(0)
    n = len(piece.lengths2)
    # det[1 ...; v_1 ... v_(n+1)] = det[D_i; x_i] / prod D_i with integer rows (D_i, x_i)
    rows = list(piece.vertices_h) or [_homogeneous(v) for v in piece.vertices_s]
    total = flint.fmpq(0)
    for S in simplices:
        d = flint.fmpz_mat([rows[i] for i in S]).det()
        den = 1
        for i in S:
            den *= rows[i][0]
        total += flint.fmpq(abs(int(d)), den)
    total /= math.factorial(n)
    return Fraction(int(total.p), int(total.q))


def _homogeneous(v: Sequence[Fraction]) -> list[int]:
    D = math.lcm(*(x.denominator for x in v))
    return [D] + [int(x * D) for x in v]


def volume_l(piece: Polytope) -> Radical:
    """Volume in arc-length coordinates: vol_s * prod L_i (exact).

    Args:
        piece: a bounded polytope in s-coordinates.

    Returns:
        The exact volume in arc length (eq. 55), a Radical.

    Example:
        The box of edges of length 2 and 3, and the paper's Stable GFPR piece:

        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import box_constraints, make_polytope
        >>> from exactgrasp.core.volume import volume_l
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> box = make_polytope(box_constraints([4, 9]), [4, 9])
        >>> str(volume_l(box)), str(volume_l(c.stable.piece))
        ('6', '1075/8')
    """

    return volume_s(piece) * sqrt(math.prod(piece.lengths2))


def gfpr_volume(hyperplanes: Sequence[Hyperplane]) -> Radical:
    """Exact volume (arc length) of the GFPR, the union of all pieces (eq. 31).

    The pieces overlap, so their volumes do not add up. For m >= 2 the GFPR is the box minus
    {all g_j > 0} and {all g_j < 0} (regions.py), two disjoint convex sets whose closures have
    the same volumes, so vol(GFPR) = vol(box) - vol(all g_j >= 0) - vol(all g_j <= 0).
    For m = 1 the union of eq. (31) is empty: 0.

    Args:
        hyperplanes: the candidate's boundary hyperplanes.

    Returns:
        The exact volume, in arc-length coordinates.

    Example:
        >>> from exactgrasp.core.volume import gfpr_volume
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> print(gfpr_volume(c.hyperplanes))
        141649/960
    """
    if len(hyperplanes) < 2:
        return Radical(0)
    pos, neg = sign_regions(hyperplanes)
    vs = Fraction(1) - volume_s(pos.in_box) - volume_s(neg.in_box)
    return vs * sqrt(math.prod(hyperplanes[0].lengths2))

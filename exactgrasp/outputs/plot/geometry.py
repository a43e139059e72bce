"""What is drawn, as float coordinates of exact results (the figures' and the html page's).

Which vertices lie on a facet and where a hyperplane cuts the box are decided exactly; the
coordinates are converted to float only to be drawn, and floats only sort a face's vertices by
angle (and place labels).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Sequence

from exactgrasp.core import regions
from exactgrasp.core.analysis import Candidate
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.numbers import Radical
from exactgrasp.core.regions import Piece

__all__ = ["lengths", "section", "sort_planar", "vertices_l", "facet_polygons", "faces", "inside",
           "scaled_floats"]


def lengths(c: Candidate) -> list[float]:
    """The fingers' edge lengths L_i (floats: the box 0 <= l_i <= L_i drawn).

    Args:
        c: The candidate.

    Returns:
        L_i of each finger's edge, in finger order.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.geometry import lengths
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> lengths(analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)))
        [5.0, 11.0, 6.0]
    """
    return [float(e.length) for e in c.edges]


def section(h: Hyperplane) -> list[tuple[float, ...]]:
    """Vertices (arc length, floats) of P_j ∩ box; exact (regions.section), then converted.

    Args:
        h: The boundary hyperplane P_j (eqs. 58-61).

    Returns:
        The vertices of its section of the box 0 <= l_i <= L_i; fewer than n when it does not cut
        the box's interior.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.geometry import section
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> section(c.hyperplanes[0])
        [(0.0, 2.5, 6.0), (0.0, 8.5, 0.0), (5.0, 2.5, 6.0), (5.0, 8.5, 0.0)]
    """
    return [tuple(float(x) for x in v) for v in regions.section(h)]


def sort_planar(points: Sequence[Sequence[float]], normal: Sequence[float] | None = None):
    """Points of a convex polygon (in 2D or on a plane in 3D) in angular order around their mean.

    Args:
        points: The polygon's vertices (floats), in any order.
        normal: In 3D, the normal of the polygon's plane (None: fitted to the points).

    Returns:
        The points as tuples in angular order (counter-clockwise in 2D); fewer than 3 points, or
        points that coincide as floats, as they come.

    Example:
        >>> from exactgrasp.outputs.plot.geometry import sort_planar
        >>> square = sort_planar([(1, 1), (0, 0), (1, 0), (0, 1)])
        >>> [(float(x), float(y)) for x, y in square]
        [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    """
    import numpy as np

    P = np.asarray(points, dtype=float)
    if len(P) < 3:
        return [tuple(p) for p in P]
    m = P.mean(axis=0)
    D = P - m
    if P.shape[1] == 2:
        ang = np.arctan2(D[:, 1], D[:, 0])
    else:
        if normal is None:
            _, _, vt = np.linalg.svd(D)
            normal = vt[2]
        nrm = np.asarray(normal, dtype=float)
        u = D[np.argmax(np.linalg.norm(D, axis=1))]
        if not np.linalg.norm(u) > 0:
            # the face is too small for floats (mu = 1e-150: its vertices differ by 1e-150
            # beside values near 5, so they coincide once converted): drawn as it comes
            return [tuple(p) for p in P]
        u = u / np.linalg.norm(u)
        w = np.cross(nrm, u)
        if not np.linalg.norm(w) > 0:  # likewise: no direction left across u
            return [tuple(p) for p in P]
        w = w / np.linalg.norm(w)
        ang = np.arctan2(D @ w, D @ u)
    return [tuple(P[i]) for i in np.argsort(ang, kind="stable")]


def vertices_l(p: Piece) -> list[tuple[float, ...]]:
    """The piece's vertices in arc length l, as floats.

    Args:
        p: The piece.

    Returns:
        Its vertices (the exact ``p.vertices_l``) converted to float.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.geometry import vertices_l
        >>> poly = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/3", 4), (1, 3))
        >>> [tuple(round(x, 6) for x in v) for v in vertices_l(c.stable.piece)]
        [(0.0, 0.666667), (0.0, 1.0), (0.333333, 1.0), (0.666667, 0.0), (1.0, 0.0), (1.0, 0.333333)]
    """
    return [tuple(float(x) for x in v) for v in p.vertices_l]


def facet_polygons(p: Piece) -> list[list[tuple[float, ...]] | None]:
    """Per facet of a full-dimensional 3D piece (in the order of p.facets) its polygon (vertex
    set exact, order by angle), None where the facet has fewer than 3 vertices.

    Args:
        p: A full-dimensional piece of a 3-finger candidate.

    Returns:
        One entry per facet: its polygon's vertices (floats), or None.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.geometry import facet_polygons
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> [len(f) for f in facet_polygons(c.stable.piece)]
        [4, 4, 5, 5, 4, 4, 4]
    """
    Ls = [math.sqrt(float(L2)) for L2 in p.lengths2]
    vl = vertices_l(p)
    out: list[list[tuple[float, ...]] | None] = []
    for f, ids in zip(p.facets, regions.facet_vertices(p)):
        if len(ids) < 3:
            out.append(None)
            continue
        normal = [x / L for x, L in zip(scaled_floats(p.constraints[f].c), Ls)]
        out.append(sort_planar([vl[i] for i in ids], normal))
    return out


def faces(p: Piece) -> list[list[tuple[float, ...]]]:
    """The facets of a full-dimensional 3D piece as polygons (vertex sets exact, order by angle).

    Args:
        p: A full-dimensional piece of a 3-finger candidate.

    Returns:
        The polygons of :func:`facet_polygons` that are not None.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.geometry import faces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> [len(f) for f in faces(c.stable.piece)]
        [4, 4, 5, 5, 4, 4, 4]
    """
    return [f for f in facet_polygons(p) if f is not None]


def scaled_floats(values: Sequence) -> list[float]:
    """The floats of exact ``values`` (Fractions or Radicals) times one power of two that brings
    the largest near 1: a direction, safe from overflow (the normals reach 1e301 for
    mu = 1e-150, and a float norm squares them). A power of two keeps the floats' digits:
    where nothing overflows, the direction's bits are those of the unscaled floats.

    Args:
        values: The exact values (zeros allowed).

    Returns:
        The scaled floats, in the order of ``values``.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.plot.geometry import scaled_floats
        >>> scaled_floats([Fraction(3), Fraction(5)]), scaled_floats([Fraction(2) ** 1100, 0])
        ([0.75, 1.25], [1.0, 0.0])
    """
    k = max((_log2(v) for v in values if v), default=0)
    scale = Fraction(2) ** k
    return [float(v / scale) for v in values]


def _log2(v) -> int:
    """About log2 |v| (within a few units: enough to scale by)."""
    if isinstance(v, Radical):
        return max(_log2(c) + m.bit_length() // 2 for m, c in v.terms())
    v = Fraction(v)
    return abs(v.numerator).bit_length() - v.denominator.bit_length()


def inside(p: Piece, l: Sequence[float]) -> bool:
    """Float membership of a point (arc length) in a piece: only to place a label.

    Args:
        p: The piece.
        l: The point, in arc length, as floats.

    Returns:
        True when the point satisfies every constraint of the piece in floats.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.geometry import inside
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> inside(c.stable.piece, [2.5, 3.0, 3.0]), inside(c.stable.piece, [0.0, 0.0, 0.0])
        (True, False)
    """
    s = [x / math.sqrt(float(L2)) for x, L2 in zip(l, p.lengths2)]
    return all(float(con.c0) + sum(float(c) * x for c, x in zip(con.c, s)) >= 0
               for con in p.constraints)

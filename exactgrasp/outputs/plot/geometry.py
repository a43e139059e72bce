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
    """The fingers' edge lengths L_i (floats: the box 0 <= l_i <= L_i drawn)."""
    return [float(e.length) for e in c.edges]


def section(h: Hyperplane) -> list[tuple[float, ...]]:
    """Vertices (arc length, floats) of P_j ∩ box; exact (regions.section), then converted."""
    return [tuple(float(x) for x in v) for v in regions.section(h)]


def sort_planar(points: Sequence[Sequence[float]], normal: Sequence[float] | None = None):
    """Points of a convex polygon (in 2D or on a plane in 3D) in angular order around their mean."""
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
    """The piece's vertices in arc length l, as floats."""
    return [tuple(float(x) for x in v) for v in p.vertices_l]


def facet_polygons(p: Piece) -> list[list[tuple[float, ...]] | None]:
    """Per facet of a full-dimensional 3D piece (in the order of p.facets) its polygon (vertex
    set exact, order by angle), None where the facet has fewer than 3 vertices."""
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
    """The facets of a full-dimensional 3D piece as polygons (vertex sets exact, order by angle)."""
    return [f for f in facet_polygons(p) if f is not None]


def scaled_floats(values: Sequence) -> list[float]:
    """The floats of exact ``values`` (Fractions or Radicals) times one power of two that brings
    the largest near 1: a direction, safe from overflow (the normals reach 1e301 for
    mu = 1e-150, and a float norm squares them). A power of two keeps the floats' digits:
    where nothing overflows, the direction's bits are those of the unscaled floats."""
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
    """Float membership of a point (arc length) in a piece: only to place a label."""
    s = [x / math.sqrt(float(L2)) for x, L2 in zip(l, p.lengths2)]
    return all(float(con.c0) + sum(float(c) * x for c, x in zip(con.c, s)) >= 0
               for con in p.constraints)

"""Hypothesis strategies for exact random polygons and friction coefficients (shared by tests).

Every polygon is built from exact rationals, and its validity (simple, nonzero area) follows
from how it is constructed, not from the code under test:

* :func:`convex_polygons` -- the exact convex hull (monotone chain, collinear points dropped) of
  random rational points, optionally with a midpoint inserted on one edge (two collinear
  consecutive edges, which give two equal columns in E1);
* :func:`star_polygons` -- random rational points around the origin, sorted exactly by angle,
  with every consecutive pair turning strictly counter-clockwise about the origin (so the
  polygon is a fan of positive triangles around 0: simple and star-shaped, usually non-convex);
* :func:`parallel_polygons` -- rectangles and trapezoids (pairs of parallel edges);
* :func:`polygons` -- any of these, rotated to a random first vertex and reversed (clockwise)
  at random. Each comes with an interior point ``centre`` that sees every edge: for every edge i,
  the inward normal satisfies n_i . (centre - midpoint_i) > 0.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from fractions import Fraction

from hypothesis import assume
from hypothesis import strategies as st

__all__ = ["rationals", "points", "convex_polygons", "star_polygons", "parallel_polygons",
           "polygons", "mu_values", "mu_lists", "TestPolygon", "hull", "angle_sorted"]

F = Fraction
Vec = tuple[Fraction, Fraction]


@dataclass(frozen=True)
class TestPolygon:
    """Vertices in input order, and a point that sees every edge from its inner side."""

    __test__ = False  # not a pytest test class

    vertices: tuple[Vec, ...]
    centre: Vec
    kind: str
    clockwise: bool


def rationals(lo: int = -12, hi: int = 12, max_den: int = 4):
    """Rationals p/d in [lo, hi] with 1 <= d <= max_den, as Fractions."""
    return st.integers(1, max_den).flatmap(
        lambda d: st.integers(lo * d, hi * d).map(lambda n: F(n, d)))


def points(lo: int = -12, hi: int = 12, max_den: int = 4):
    return st.tuples(rationals(lo, hi, max_den), rationals(lo, hi, max_den))


def _cross(o: Vec, a: Vec, b: Vec) -> Fraction:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def hull(pts) -> list[Vec]:
    """Exact convex hull, counter-clockwise, without collinear points (Andrew's monotone chain)."""
    P = sorted(set(pts))
    if len(P) < 3:
        return P

    def half(seq):
        out: list[Vec] = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(P), half(reversed(P))
    return lower[:-1] + upper[:-1]


def _half_plane(p: Vec) -> int:
    return 0 if (p[1] > 0 or (p[1] == 0 and p[0] > 0)) else 1


def _angle_cmp(a: Vec, b: Vec) -> int:
    ha, hb = _half_plane(a), _half_plane(b)
    if ha != hb:
        return ha - hb
    c = a[0] * b[1] - a[1] * b[0]
    return -1 if c > 0 else (1 if c < 0 else 0)


def angle_sorted(pts) -> list[Vec]:
    """Points sorted exactly by their angle about the origin, in [0, 2 pi)."""
    return sorted(pts, key=functools.cmp_to_key(_angle_cmp))


def _vertex_centroid(vs) -> Vec:
    n = len(vs)
    return (sum((v[0] for v in vs), F(0)) / n, sum((v[1] for v in vs), F(0)) / n)


@st.composite
def convex_polygons(draw, max_points: int = 7):
    pts = draw(st.lists(points(), min_size=3, max_size=max_points, unique=True))
    h = hull(pts)
    assume(len(h) >= 3)
    centre = _vertex_centroid(h)
    if draw(st.booleans()) and len(h) < 6:
        # a midpoint vertex: two collinear consecutive edges in the same direction
        i = draw(st.integers(0, len(h) - 1))
        a, b = h[i], h[(i + 1) % len(h)]
        w = draw(st.sampled_from([F(1, 2), F(1, 3), F(3, 4)]))
        h = h[:i + 1] + [(a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]))] + h[i + 1:]
    return TestPolygon(tuple(h), centre, "convex", False)


@st.composite
def star_polygons(draw, max_points: int = 6):
    c = draw(points(-3, 3, 2))
    rel = draw(st.lists(points(-10, 10, 3), min_size=3, max_size=max_points, unique=True))
    assume(all(p != (0, 0) for p in rel))
    rel = angle_sorted(rel)
    n = len(rel)
    # distinct directions, each consecutive turn strictly counter-clockwise (< pi) about 0
    assume(all(rel[i][0] * rel[(i + 1) % n][1] - rel[i][1] * rel[(i + 1) % n][0] > 0
               for i in range(n)))
    vs = tuple((c[0] + p[0], c[1] + p[1]) for p in rel)
    return TestPolygon(vs, c, "star", False)


@st.composite
def parallel_polygons(draw):
    x0, y0 = draw(points(-5, 5, 2))
    w = draw(rationals(1, 10, 3).filter(lambda q: q > 0))
    h = draw(rationals(1, 10, 3).filter(lambda q: q > 0))
    if draw(st.booleans()):
        vs = ((x0, y0), (x0 + w, y0), (x0 + w, y0 + h), (x0, y0 + h))
        return TestPolygon(vs, (x0 + w / 2, y0 + h / 2), "rectangle", False)
    # trapezoid: bottom [x0, x0 + w], top [x0 + a, x0 + b] at height h, a < b
    a = draw(rationals(-5, 5, 2))
    b = draw(rationals(-5, 15, 2))
    assume(a < b)
    vs = ((x0, y0), (x0 + w, y0), (x0 + b, y0 + h), (x0 + a, y0 + h))
    return TestPolygon(vs, _vertex_centroid(vs), "trapezoid", False)


@st.composite
def polygons(draw):
    """A random valid polygon: convex, star-shaped or with parallel edges; any start, any turn."""
    kind = draw(st.sampled_from(["convex", "star", "convex", "star", "parallel"]))
    p = draw({"convex": convex_polygons(), "star": star_polygons(),
              "parallel": parallel_polygons()}[kind])
    vs = list(p.vertices)
    k = draw(st.integers(0, len(vs) - 1))
    vs = vs[k:] + vs[:k]
    cw = draw(st.booleans())
    if cw:
        vs.reverse()
    return TestPolygon(tuple(vs), p.centre, p.kind, cw)


#: Friction values the tests favour (0 = frictionless edge), plus small random rationals.
mu_values = st.one_of(st.sampled_from([F(0), F(1, 3), F(1, 2), F(1), F(2)]),
                      st.fractions(min_value=0, max_value=3, max_denominator=7))


def mu_lists(n: int):
    """One mu per edge (often several zeros)."""
    return st.lists(mu_values, min_size=n, max_size=n)

"""Hypothesis strategies for exact numbers and geometry, shared by the tests.

Everything drawn is exact (ints and Fractions). Orderings used to *build* inputs are decided
exactly (cross products), so a drawn polygon is what the strategy says it is, whatever the code
under test does. Two families of polygons:

* :class:`TestPolygon` values, each with an interior point ``centre`` that sees every edge (for
  every edge i, the inward normal satisfies n_i . (centre - midpoint_i) > 0):

  - :func:`convex_polygons` -- the exact convex hull of random rational points, optionally with
    a midpoint inserted on one edge (two collinear consecutive edges: two equal columns in E1);
  - :func:`star_polygons` -- random rational points around a centre, sorted exactly by angle,
    every consecutive pair turning strictly counter-clockwise about it (a fan of positive
    triangles: simple and star-shaped, usually non-convex);
  - :func:`parallel_polygons` -- rectangles and trapezoids (pairs of parallel edges);
  - :func:`polygons` -- any of these, rotated to a random first vertex and reversed (clockwise)
    at random;

* plain vertex lists, :func:`vertex_lists` (convex, non-convex star-shaped, or either, with
  bounds on the number of vertices), and :func:`candidates` built on them: a polygon, its mus
  and a grasp candidate with at least two span vectors.

Friction: :data:`mu_values` / :func:`mu_lists` (Fractions, one per edge) and :func:`mus`
(friction_coefficients tuples). Pieces straight from random hyperplanes: :func:`hyperplane_pairs`,
:func:`random_pieces`. Independent reference computations (floats, lrs) are in ``oracles.py``.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass
from fractions import Fraction

from hypothesis import assume
from hypothesis import strategies as st

from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.polygon import make_polygon
from exactgrasp.core.regions import make_piece
from exactgrasp.errors import DegenerateError

__all__ = ["rationals", "points", "TestPolygon", "cross", "convex_hull", "is_convex",
           "angle_sorted", "convex_polygons", "star_polygons", "parallel_polygons", "polygons",
           "vertex_lists", "mu_values", "mu_lists", "MUS", "mus", "candidates", "lengths2_st",
           "hyperplane_pairs", "random_pieces"]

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


def cross(o: Vec, a: Vec, b: Vec) -> Fraction:
    """(a - o) x (b - o), exact."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_hull(pts) -> list[Vec]:
    """Exact convex hull, counter-clockwise, without collinear points (Andrew's monotone chain)."""
    P = sorted(set(pts))
    if len(P) < 3:
        return P

    def half(seq):
        out: list[Vec] = []
        for p in seq:
            while len(out) >= 2 and cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(P), half(reversed(P))
    return lower[:-1] + upper[:-1]


def is_convex(vertices) -> bool:
    """No reflex vertex (turns all of one sign or zero)."""
    n = len(vertices)
    turns = {(c > 0) - (c < 0) for c in (cross(vertices[i - 1], vertices[i], vertices[(i + 1) % n])
                                         for i in range(n))}
    return not ({1, -1} <= turns)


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


# -- TestPolygon strategies ------------------------------------------------------------------

def _vertex_centroid(vs) -> Vec:
    n = len(vs)
    return (sum((v[0] for v in vs), F(0)) / n, sum((v[1] for v in vs), F(0)) / n)


@st.composite
def convex_polygons(draw, max_points: int = 7):
    pts = draw(st.lists(points(), min_size=3, max_size=max_points, unique=True))
    h = convex_hull(pts)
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


# -- vertex lists and grasp candidates -----------------------------------------------------------

#: friction coefficients used by the random instances (0 gives one cone column per edge)
MUS = [Fraction(0), Fraction(1, 4), Fraction(1, 3), Fraction(1, 2), Fraction(3, 4), Fraction(1)]


_coord = st.builds(Fraction, st.integers(-12, 12), st.sampled_from([1, 2, 3]))


@st.composite
def _orient_and_rotate(draw, verts):
    """Same polygon, random start vertex and random orientation (labels move with it)."""
    k = draw(st.integers(0, len(verts) - 1))
    verts = verts[k:] + verts[:k]
    if draw(st.booleans()):
        verts = verts[::-1]
    return verts


@st.composite
def _convex_vertex_lists(draw, min_vertices: int = 3, max_vertices: int = 7):
    pts = draw(st.lists(st.tuples(_coord, _coord), min_size=min_vertices, max_size=12,
                        unique=True))
    h = convex_hull(pts)
    assume(min_vertices <= len(h) <= max_vertices)
    return draw(_orient_and_rotate(h))


# primitive integer directions, sorted once by angle
_DIRS = angle_sorted([(x, y) for x in range(-3, 4) for y in range(-3, 4)
                       if (x, y) != (0, 0) and math.gcd(x, y) == 1])


@st.composite
def _star_vertex_lists(draw, min_vertices: int = 4, max_vertices: int = 8):
    """A non-convex polygon, star-shaped about the origin: vertices r_k * dir_k, dirs by angle."""
    idx = draw(st.lists(st.integers(0, len(_DIRS) - 1), min_size=min_vertices,
                        max_size=max_vertices, unique=True))
    dirs = [_DIRS[i] for i in sorted(idx)]
    radii = draw(st.lists(st.sampled_from([Fraction(1), Fraction(3, 2), Fraction(2), Fraction(3),
                                           Fraction(4)]),
                          min_size=len(dirs), max_size=len(dirs)))
    verts = [(r * d[0], r * d[1]) for r, d in zip(radii, dirs)]
    assume(not is_convex(verts))
    verts = draw(_orient_and_rotate(verts))
    try:
        make_polygon(verts)
    except DegenerateError:
        assume(False)
    return verts


def vertex_lists(convex: bool | None = None, min_vertices: int = 3, max_vertices: int = 7):
    """Convex (True), non-convex (False) or either (None) rational polygons, as vertex lists."""
    if convex is True:
        return _convex_vertex_lists(min_vertices, max_vertices)
    if convex is False:
        return _star_vertex_lists(max(min_vertices, 4), max(max_vertices, 4))
    return st.one_of(_convex_vertex_lists(min_vertices, max_vertices),
                     _star_vertex_lists(max(min_vertices, 4), max(max_vertices, 4)))


def mus(n_edges: int):
    """One mu for all edges, or one per edge."""
    return st.one_of(st.sampled_from(MUS[1:]).map(lambda m: friction_coefficients(m, n_edges)),
                     st.lists(st.sampled_from(MUS), min_size=n_edges, max_size=n_edges)
                     .map(lambda ms: friction_coefficients(ms, n_edges)))


@st.composite
def candidates(draw, fingers: int, convex: bool | None = None, pieces: bool = False,
               max_vertices: int = 6):
    """(polygon, mus, Candidate): a combination of ``fingers`` edges with at least 2 span vectors
    (searched from a drawn start, so hypothesis rarely has to reject). The candidate has its
    hyperplanes; its pieces, balls and volumes only with ``pieces`` (slow for 3 fingers)."""
    verts = draw(vertex_lists(convex, max(3, fingers), max_vertices))
    poly = make_polygon(verts)
    ms = draw(mus(len(poly.edges)))
    combos = list(itertools.combinations(range(1, len(poly.edges) + 1), fingers))
    start = draw(st.integers(0, len(combos) - 1))
    for labels in combos[start:] + combos[:start]:
        cand = analyze_candidate(poly, ms, labels, pieces=False)
        if len(cand.rays) >= 2:
            break
    else:
        assume(False)
    if pieces:
        cand = analyze_candidate(poly, ms, labels)
    return poly, ms, cand


# -- pieces straight from random hyperplanes (any rational c, c0, any box) ---------------------
lengths2_st = st.sampled_from([Fraction(1), Fraction(2), Fraction(3), Fraction(4), Fraction(5),
                               Fraction(25), Fraction(9, 4), Fraction(13), Fraction(50),
                               Fraction(121)])


@st.composite
def hyperplane_pairs(draw, n: int):
    """Two hyperplanes over the same box in R^n; sometimes parallel or aligned with the box."""
    L2 = tuple(draw(st.lists(lengths2_st, min_size=n, max_size=n)))
    small = st.integers(-4, 4)
    cq = draw(st.lists(small, min_size=n, max_size=n))
    assume(any(cq))
    kind = draw(st.sampled_from(["generic", "parallel", "axis"]))
    if kind == "parallel":
        lam = draw(st.sampled_from([Fraction(1), Fraction(2), Fraction(-1), Fraction(1, 2)]))
        cr = [lam * x for x in cq]
    elif kind == "axis":
        i = draw(st.integers(0, n - 1))
        cr = [Fraction(int(j == i)) * draw(st.sampled_from([1, -1, 2])) for j in range(n)]
    else:
        cr = draw(st.lists(small, min_size=n, max_size=n))
        assume(any(cr))
    # offsets put the hyperplane through a random point of the box, so pieces are rarely empty
    def through(c):
        p = [Fraction(draw(st.integers(0, 6)), 6) for _ in range(n)]
        return -sum((Fraction(a) * b for a, b in zip(c, p)), Fraction(0))
    hq = Hyperplane(1, tuple(Fraction(x) for x in cq), through(cq), L2)
    hr = Hyperplane(2, tuple(Fraction(x) for x in cr), through(cr), L2)
    return hq, hr


@st.composite
def random_pieces(draw, n: int, full: bool = True):
    """A piece V^side_12 of two random hyperplanes in R^n (full-dimensional if ``full``)."""
    hq, hr = draw(hyperplane_pairs(n))
    side = draw(st.sampled_from([1, 2]))
    piece = make_piece(hq, hr, side)
    if full:
        assume(piece.full_dimensional)
    return piece

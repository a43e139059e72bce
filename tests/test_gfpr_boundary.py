"""regions.gfpr_boundary: the boundary of the GFPR of three fingers as exact convex polygons,
checked against the pieces by a second method: a facet of a piece lies on the boundary exactly
when the point just beyond its centre (2^-20 along its outward normal, in s) is outside the
GFPR (the membership test of regions.in_gfpr), and then its centre lies in a boundary polygon;
every boundary polygon has the GFPR on one side and not on the other."""

from __future__ import annotations

from fractions import Fraction

import pytest

import paper_data
from exactgrasp import friction_coefficients, make_polygon
from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.regions import facet_vertices, gfpr_boundary

STEP = Fraction(1, 1 << 20)
HEXAGON = [[0, 0], [4, 0], [6, 3], [4, 6], [0, 6], [-2, 3]]


def _sub(u, v):
    return [x - y for x, y in zip(u, v)]


def _cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _dot(u, v):
    return sum(x * y for x, y in zip(u, v))


def _normal(poly):
    for q in poly[2:]:
        n = _cross(_sub(poly[1], poly[0]), _sub(q, poly[0]))
        if n != (0, 0, 0):
            return n
    raise AssertionError("a polygon of area 0")


def _in_polygon(poly, p) -> bool:
    """p on the polygon's plane and inside it (closed), exactly."""
    n = _normal(poly)
    if _dot(n, _sub(p, poly[0])) != 0:
        return False
    signs = {_dot(n, _cross(_sub(v, u), _sub(p, u))) > 0
             for u, v in zip(poly, poly[1:] + poly[:1])
             if _dot(n, _cross(_sub(v, u), _sub(p, u))) != 0}
    return len(signs) <= 1


def _in_gfpr(c, s) -> bool:
    gs = [h.g_s(s) for h in c.hyperplanes]
    return all(0 <= x <= 1 for x in s) and min(gs) <= 0 <= max(gs)


def _candidates():
    for labels in [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]:
        yield f"paper {labels}", paper_data.candidate(labels)
    poly = make_polygon(HEXAGON)
    mus = friction_coefficients("2/5", len(poly.edges))
    for labels in [(1, 3, 5), (1, 2, 4)]:
        yield f"hexagon {labels}", analyze_candidate(poly, mus, labels)


CANDIDATES = dict(_candidates())


@pytest.mark.parametrize("name", sorted(CANDIDATES))
def test_boundary_polygons_are_the_pieces_facets_on_the_boundary(name):
    c = CANDIDATES[name]
    polys = gfpr_boundary(c.hyperplanes)
    assert polys
    checked = on_boundary = 0
    for pr in c.pieces:
        p = pr.piece
        if not p.full_dimensional:
            continue
        for f, ids in zip(p.facets, facet_vertices(p)):
            con = p.constraints[f]
            mid = tuple(sum(p.vertices_s[i][k] for i in ids) / len(ids) for k in range(3))
            beyond = [x - STEP * ci for x, ci in zip(mid, con.c)]  # c . s + c0 >= 0 inside
            outside = not _in_gfpr(c, beyond)
            assert outside == any(_in_polygon(q, mid) for q in polys), (name, p.name, con.name)
            checked += 1
            on_boundary += outside
    assert checked > on_boundary > 0


@pytest.mark.parametrize("name", sorted(CANDIDATES))
def test_every_boundary_polygon_separates_the_gfpr_from_the_rest(name):
    c = CANDIDATES[name]
    for q in gfpr_boundary(c.hyperplanes):
        m = [sum(v[k] for v in q) / len(q) for k in range(3)]
        n = _normal(q)
        plus = [x + STEP * y for x, y in zip(m, n)]
        minus = [x - STEP * y for x, y in zip(m, n)]
        assert _in_gfpr(c, plus) != _in_gfpr(c, minus), (name, q)


def test_other_than_three_fingers_have_no_polygons():
    poly = make_polygon(HEXAGON)
    mus = friction_coefficients("2/5", len(poly.edges))
    for labels in [(1, 4), (1, 2, 4, 5)]:
        c = analyze_candidate(poly, mus, labels, pieces=False)
        assert len(c.hyperplanes) >= 2 and gfpr_boundary(c.hyperplanes) == []

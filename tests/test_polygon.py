"""Tests of exactgrasp.core.polygon: edges, exact lengths, unit directions, inward normals, refusals.

Oracles: the paper's section 5 (vertices, t_i, L_i), hand-derived exact values, and for random
polygons facts that follow from how tests/strategies.py builds them (a point that sees every
edge from its inner side, the orientation of the construction, the shoelace area).
"""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given, settings

import paper_data
from exactgrasp.errors import DegenerateError, InputError
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.limits import Limits
from exactgrasp.core.polygon import MAX_VERTICES, make_polygon

from strategies import polygons

F = Fraction
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
R2 = sqrt(2)


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def _check_inward(poly, centre):
    for e in poly.edges:
        mid = ((e.start[0] + e.end[0]) / 2, (e.start[1] + e.end[1]) / 2)
        towards = (centre[0] - mid[0], centre[1] - mid[1])
        assert _dot(e.n, towards) > 0, f"edge {e.label}: normal {e.n} points outward"
        assert _dot(e.inward, towards) > 0


# ------------------------------------------------------------------------------ the paper

def test_paper_edges():
    poly = make_polygon(PAPER)
    assert poly.orientation == 1
    assert poly.area == F(85, 2)
    assert [e.label for e in poly.edges] == [1, 2, 3, 4]
    assert [e.start for e in poly.edges] == [(2, 7), (2, 2), (13, 2), (8, 7)]
    assert [e.end for e in poly.edges] == [(2, 2), (13, 2), (8, 7), (2, 7)]
    assert [e.d for e in poly.edges] == [(0, -5), (11, 0), (-5, 5), (-6, 0)]
    assert [e.length2 for e in poly.edges] == [25, 121, 50, 36]
    # section 5: L = 5, 11, 7.071, 6 and t_1..t_4
    assert [e.length for e in poly.edges] == [Radical(5), Radical(11), 5 * R2, Radical(6)]
    assert [e.t for e in poly.edges] == [(0, -1), (1, 0), (-R2 / 2, R2 / 2), (-1, 0)]
    # inward normals: the polygon lies to the left of each edge (counter-clockwise)
    assert [e.n for e in poly.edges] == [(1, 0), (0, 1), (-R2 / 2, -R2 / 2), (0, -1)]
    assert [e.inward for e in poly.edges] == [(5, 0), (0, 11), (-5, -5), (0, -6)]
    _check_inward(poly, (F(25, 4), F(9, 2)))


def test_paper_edge3_length_is_5_sqrt2():
    L3 = make_polygon(PAPER).edge(3).length
    assert L3 == 5 * sqrt(2)
    assert L3 * L3 == 50
    assert str(L3) == "5*sqrt(2)"
    assert abs(float(L3) - 7.0710678118654755) < 1e-15
    assert str(make_polygon(PAPER).edge(1).length) == "5"


def test_paper_clockwise_labels_follow_input():
    cw = list(reversed(PAPER))  # (8,7), (13,2), (2,2), (2,7)
    poly = make_polygon(cw)
    assert poly.orientation == -1
    assert poly.area == F(85, 2)
    assert poly.vertices == tuple((F(x), F(y)) for x, y in cw)
    assert [(e.start, e.end) for e in poly.edges] == [
        ((8, 7), (13, 2)), ((13, 2), (2, 2)), ((2, 2), (2, 7)), ((2, 7), (8, 7))]
    assert [e.length for e in poly.edges] == [5 * R2, Radical(11), Radical(5), Radical(6)]
    assert [e.t for e in poly.edges] == [(R2 / 2, -R2 / 2), (-1, 0), (0, 1), (1, 0)]
    # the same segments as CCW edges 3, 2, 1, 4: the inward normals must be the same vectors
    assert [e.n for e in poly.edges] == [(-R2 / 2, -R2 / 2), (0, 1), (1, 0), (0, -1)]
    _check_inward(poly, (F(25, 4), F(9, 2)))


def test_unit_vectors_exact():
    poly = make_polygon([(0, 0), (3, 1), (1, 4)])
    for e in poly.edges:
        assert _dot(e.t, e.t) == 1
        assert _dot(e.n, e.n) == 1
        assert _dot(e.t, e.n) == 0
        assert (e.t[0] * e.length, e.t[1] * e.length) == e.d
    assert poly.edge(1).length == sqrt(10)
    assert poly.edge(2).length == sqrt(13)
    assert poly.edge(3).length == sqrt(17)
    assert poly.area == F(11, 2)


def test_rational_and_string_coordinates():
    poly = make_polygon([("1/2", "0.25"), (F(7, 2), 0), ("1.5", 3)])
    assert poly.vertices == ((F(1, 2), F(1, 4)), (F(7, 2), F(0)), (F(3, 2), F(3)))


def test_collinear_consecutive_edges_allowed():
    # a square with a midpoint vertex on its bottom edge: edges 1 and 2 lie on one line
    poly = make_polygon([(0, 0), (1, 0), (2, 0), (2, 2), (0, 2)])
    assert len(poly.edges) == 5
    assert poly.area == 4
    e1, e2 = poly.edge(1), poly.edge(2)
    assert e1.t == e2.t == (1, 0)
    assert e1.n == e2.n == (0, 1)
    assert e1.length == e2.length == 1
    _check_inward(poly, (F(1), F(1)))
    # the same, clockwise, with three collinear vertices on the top edge
    poly = make_polygon([(0, 0), (0, 2), (1, 2), (F(3, 2), 2), (2, 2), (2, 0)])
    assert poly.orientation == -1
    assert [poly.edge(i).n for i in (2, 3, 4)] == [(0, -1)] * 3
    _check_inward(poly, (F(1), F(1)))


def test_non_convex_polygon():
    # an L shape, clockwise; the reflex vertex is (1, 1)
    vs = [(0, 0), (0, 2), (1, 2), (1, 1), (2, 1), (2, 0)]
    poly = make_polygon(vs)
    assert poly.orientation == -1
    assert poly.area == 3
    assert poly.edge(3).n == (-1, 0)   # (1,2)->(1,1): the inside is to the left (x < 1)
    assert poly.edge(4).n == (0, -1)   # (1,1)->(2,1): the inside is below
    poly = make_polygon(list(reversed(vs)))
    assert poly.orientation == 1
    assert poly.edge(3).start == (1, 1) and poly.edge(3).n == (-1, 0)
    assert poly.edge(2).n == (0, -1)


# ------------------------------------------------------------------------------ refusals

@pytest.mark.parametrize("vertices", [[], [(0, 0)], [(0, 0), (1, 0)]])
def test_fewer_than_three_vertices(vertices):
    with pytest.raises(InputError, match=f"at least 3 vertices, got {len(vertices)}"):
        make_polygon(vertices)


def test_not_a_list():
    with pytest.raises(InputError, match="'vertices' must be a list"):
        make_polygon("0,0 1,0 0,1")
    with pytest.raises(InputError, match="vertex 2 must be a pair"):
        make_polygon([(0, 0), (1, 0, 0), (0, 1)])
    with pytest.raises(InputError, match="vertex 3 must be a pair"):
        make_polygon([(0, 0), (1, 0), 5])


def test_bad_coordinates_named():
    with pytest.raises(InputError, match=r"vertex 2, x: 1\.0 is a float"):
        make_polygon([(0, 0), (1.0, 0), (0, 1)])
    with pytest.raises(InputError, match="vertex 3, y: True is a boolean"):
        make_polygon([(0, 0), (1, 0), (0, True)])
    with pytest.raises(InputError, match="vertex 1, y: 'abc' is not a number"):
        make_polygon([(0, "abc"), (1, 0), (0, 1)])
    with pytest.raises(InputError, match="myfile.json: vertex 1, x"):
        make_polygon([(None, 0), (1, 0), (0, 1)], source="myfile.json")


def test_too_many_vertices():
    n = MAX_VERTICES + 1
    # a convex polygon with n vertices on the parabola y = x^2 (closed by the top chord)
    vs = [(i, i * i) for i in range(n)]
    with pytest.raises(InputError, match=f"{n} vertices exceed the limit of {MAX_VERTICES}"):
        make_polygon(vs)
    assert len(make_polygon(vs, limits=Limits(max_vertices=n)).edges) == n


def test_repeated_consecutive_vertex():
    with pytest.raises(DegenerateError, match=r"edge 2 has zero length \(vertex 2 repeats as vertex 3\)"):
        make_polygon([(0, 0), (1, 0), (1, 0), (0, 1)])
    # the closing edge: the last vertex equals the first
    with pytest.raises(DegenerateError, match=r"edge 4 has zero length \(vertex 4 repeats as vertex 1\)"):
        make_polygon([(0, 0), (1, 0), (0, 1), (0, 0)])


def test_repeated_non_consecutive_vertex():
    # (1, 1) is vertex 3 and vertex 6: the boundary touches itself there
    with pytest.raises(DegenerateError, match=r"vertex 6 repeats vertex 3 \(\(1, 1\)\)"):
        make_polygon([(0, 0), (2, 0), (1, 1), (2, 2), (0, 2), (1, 1)])


def test_self_intersection_bow_tie():
    with pytest.raises(DegenerateError, match="edges 1 and 3 intersect"):
        make_polygon([(0, 0), (2, 2), (2, 0), (0, 2)])
    # a pentagram: edges 1 and 3 are the first crossing pair found
    with pytest.raises(DegenerateError, match="edges 1 and 3 intersect"):
        make_polygon([(0, 10), (6, -8), (-10, 3), (10, 3), (-6, -8)])


def test_vertex_touching_another_edge():
    # vertex 4 (2, 0) lies inside edge 1
    with pytest.raises(DegenerateError, match="edges 1 and 3 intersect"):
        make_polygon([(0, 0), (4, 0), (4, 4), (2, 0), (0, 4)])


def test_zero_area_collinear():
    with pytest.raises(DegenerateError, match=r"zero area \(all 3 vertices lie on one line\)"):
        make_polygon([(0, 0), (1, 0), (2, 0)])
    with pytest.raises(DegenerateError, match="zero area"):
        make_polygon([(0, 0), (1, 1), (3, 3), (2, 2)])


def test_edge_folding_back():
    # edge 2 runs back along edge 1
    with pytest.raises(DegenerateError, match=r"edges 1 and 2 fold back on each other at vertex \(2, 0\)"):
        make_polygon([(0, 0), (2, 0), (1, 0), (1, 1)])
    # the closing edge folds back on edge 1 at vertex 1
    with pytest.raises(DegenerateError, match=r"edges 1 and 4 fold back on each other at vertex \(0, 0\)"):
        make_polygon([(0, 0), (2, 0), (1, 1), (3, 0)])


def test_degenerate_error_is_input_error():
    assert issubclass(DegenerateError, InputError)


# ------------------------------------------------------------------------------ random polygons

@settings(max_examples=150, deadline=None)
@given(polygons())
def test_random_polygons(tp):
    poly = make_polygon(tp.vertices)
    n = len(tp.vertices)
    assert poly.vertices == tp.vertices
    assert poly.orientation == (-1 if tp.clockwise else 1)
    shoelace = sum((tp.vertices[i][0] * tp.vertices[(i + 1) % n][1]
                    - tp.vertices[(i + 1) % n][0] * tp.vertices[i][1] for i in range(n)), F(0))
    assert poly.area == abs(shoelace) / 2 > 0
    for i, e in enumerate(poly.edges):
        assert e.label == i + 1
        assert e.start == tp.vertices[i] and e.end == tp.vertices[(i + 1) % n]
        assert e.d == (e.end[0] - e.start[0], e.end[1] - e.start[1])
        assert e.length * e.length == e.length2 == _dot(e.d, e.d)
        assert e.length > 0
        assert _dot(e.t, e.t) == 1 and _dot(e.n, e.n) == 1 and _dot(e.t, e.n) == 0
    _check_inward(poly, tp.centre)
    # reversing the input flips the orientation and keeps every inward normal (as a set)
    rev = make_polygon(list(reversed(tp.vertices)))
    assert rev.orientation == -poly.orientation and rev.area == poly.area
    _check_inward(rev, tp.centre)


def test_large_coordinates_regression():
    # Regression: Radical.sqrt ran L_i^2 through the *input* size limit of exact(), so a valid
    # input with 151-digit coordinates failed with "value: 2000... has more than 200 digits".
    B = 10 ** 150
    poly = make_polygon([(0, 0), (B, 0), (0, B)])
    assert poly.edge(2).length2 == 2 * B * B          # 301 digits
    assert poly.edge(2).length == B * sqrt(2)
    assert poly.edge(2).t == (-R2 / 2, R2 / 2)


# ------------------------------------------------------------------------------ the sweep

from hypothesis import strategies as st  # noqa: E402

from exactgrasp.core import polygon as P  # noqa: E402

#: Small integer grids make collinear edges, vertices on other edges and overlaps common.
_grid_polylines = st.integers(2, 5).flatmap(lambda g: st.lists(
    st.tuples(st.integers(0, g).map(F), st.integers(0, g).map(F)),
    min_size=3, max_size=9, unique=True))


def _segs(pts):
    return [(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]


@settings(max_examples=600, deadline=None)
@given(_grid_polylines)
def test_sweep_agrees_with_every_pair_compared(pts):
    segs = _segs(pts)
    oracle = P.first_conflict_quadratic(segs)
    swept = P._sweep(segs)
    assert (swept is None) == (oracle is None)
    if swept is not None:
        assert P._conflict(segs, *swept) is not None  # the sweep's pair really conflicts
        assert P.first_conflict(segs) == oracle  # and the name is the first pair, as before


@settings(max_examples=200, deadline=None)
@given(_grid_polylines, st.integers(0, 3))
def test_sweep_agrees_on_rotated_and_sheared_copies(pts, turn):
    # vertical edges and equal x-coordinates, turned into general directions and back
    maps = [lambda x, y: (x, y), lambda x, y: (y, x), lambda x, y: (x + y / 3, y),
            lambda x, y: (-y, x - y / 7)]
    segs = _segs([maps[turn](x, y) for x, y in pts])
    assert (P._sweep(segs) is None) == (P.first_conflict_quadratic(segs) is None)




def test_large_polygons_validated_by_the_sweep():
    import math
    n = 3000
    circle = []
    for k in range(n):
        t = F(math.tan(math.pi * k / n - math.pi / 2 + 1e-9)).limit_denominator(10 ** 6)
        circle.append(((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)))
    circle = sorted(set(circle), key=lambda p: math.atan2(p[1], p[0]))
    poly = make_polygon(circle, limits=Limits(max_vertices=n))
    assert len(poly.edges) == len(circle) > 2900
    # two far vertices swapped: edges cross, named by the sweep (beyond NAME_BUDGET)
    bad = list(circle)
    bad[1000], bad[2000] = bad[2000], bad[1000]
    with pytest.raises(DegenerateError, match="intersect") as e:
        make_polygon(bad, limits=Limits(max_vertices=n))
    i, j = (int(w) for w in str(e.value).split("edges ")[1].split(" intersect")[0].split(" and "))
    assert P._conflict(_segs(bad), i - 1, j - 1) is not None

"""Tests of exactgrasp.core.friction: exact friction coefficients and the cone edges e_ic (eq. 1).

Oracles: section 5's printed e_ij (3 decimals, compared exactly: |e - printed| <= 0.0005),
hand-derived exact unit vectors, and the docs/design.md formula e_i1/2 = (n_i -/+ mu t_i)/sqrt(1+mu^2)
evaluated from the polygon's own unit vectors (a different path from the rational ê).
"""

from __future__ import annotations

from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import paper_data
from exactgrasp.errors import InputError
from exactgrasp.core.friction import cone_columns, cone_edges, friction_coefficients
from exactgrasp.core.numbers import sqrt
from exactgrasp.core.polygon import make_polygon

from strategies import mu_values, polygons

F = Fraction
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
HALF_MILLI = F(5, 10000)


def close3(x, printed: str) -> bool:
    """|x - printed| <= 0.0005, decided exactly."""
    return abs(x - F(printed)) <= HALF_MILLI


# ------------------------------------------------------------------------------ coefficients

def test_one_value_for_every_edge():
    assert friction_coefficients("1/2", 4) == (F(1, 2),) * 4
    assert friction_coefficients("0.5", 3) == (F(1, 2),) * 3
    assert friction_coefficients(0, 3) == (F(0),) * 3
    assert friction_coefficients(F(2, 3), 5) == (F(2, 3),) * 5


def test_one_value_per_edge():
    assert friction_coefficients(["0", 1, "1/3", "0.25"], 4) == (F(0), F(1), F(1, 3), F(1, 4))
    assert friction_coefficients((F(1, 2), 0, 2), 3) == (F(1, 2), F(0), F(2))


def test_negative_refused():
    with pytest.raises(InputError, match="mu: the friction coefficient -1 is negative"):
        friction_coefficients(-1, 4)
    with pytest.raises(InputError, match="mu, edge 3: the friction coefficient -1/2 is negative"):
        friction_coefficients([1, 0, "-1/2", 1], 4)
    with pytest.raises(InputError, match="f.json: mu, edge 2"):
        friction_coefficients([0, "-0.1", 0], 3, source="f.json: mu")


def test_wrong_list_length_refused():
    with pytest.raises(InputError, match=r"one value per edge \(4\), got 3"):
        friction_coefficients([1, 1, 1], 4)
    with pytest.raises(InputError, match=r"one value per edge \(3\), got 0"):
        friction_coefficients([], 3)


def test_float_and_junk_refused():
    with pytest.raises(InputError, match=r"mu: 0\.5 is a float"):
        friction_coefficients(0.5, 4)
    with pytest.raises(InputError, match=r"mu, edge 2: 0\.5 is a float"):
        friction_coefficients([0, 0.5, 0], 3)
    with pytest.raises(InputError, match="mu: True is a boolean"):
        friction_coefficients(True, 3)
    with pytest.raises(InputError, match="mu, edge 1: 'x' is not a number"):
        friction_coefficients(["x", 1, 1], 3)


# ------------------------------------------------------------------------------ cone edges

def test_paper_cone_edges_match_section5():
    poly = make_polygon(PAPER)
    printed = {
        "k11": ("0.894", "0.447"), "k12": ("0.894", "-0.447"),
        "k21": ("-0.447", "0.894"), "k22": ("0.447", "0.894"),
        "k31": ("-0.316", "-0.949"), "k32": ("-0.949", "-0.316"),
        "k41": ("0.447", "-0.894"), "k42": ("-0.447", "-0.894"),
    }
    cols = cone_columns(poly.edges, friction_coefficients("1/2", 4))
    assert [c.name for c in cols] == list(printed)
    for c in cols:
        px, py = printed[c.name]
        ex, ey = c.unit
        assert close3(ex, px) and close3(ey, py), (c.name, str(ex), str(ey))
    # the exact values: 1/sqrt(5) and 1/sqrt(10) multiples
    r5, r10 = sqrt(5) / 5, sqrt(10) / 10
    exact = {"k11": (2 * r5, r5), "k12": (2 * r5, -r5), "k21": (-r5, 2 * r5),
             "k22": (r5, 2 * r5), "k31": (-r10, -3 * r10), "k32": (-3 * r10, -r10),
             "k41": (r5, -2 * r5), "k42": (-r5, -2 * r5)}
    assert {c.name: c.unit for c in cols} == exact
    # the rational directions ê = inward -/+ mu d and their squared lengths L^2 (1 + mu^2)
    assert [c.v for c in cols] == [(5, F(5, 2)), (5, F(-5, 2)), (F(-11, 2), 11), (F(11, 2), 11),
                                   (F(-5, 2), F(-15, 2)), (F(-15, 2), F(-5, 2)),
                                   (3, -6), (-3, -6)]
    assert [c.length2 for c in cols] == [F(125, 4)] * 2 + [F(605, 4)] * 2 + [F(125, 2)] * 2 + [45] * 2


def test_mu_zero_gives_the_inward_normal():
    poly = make_polygon(PAPER)
    for e in poly.edges:
        (c,) = cone_edges(e, F(0))
        assert c.unit == e.n
        assert c.v == e.inward
        assert c.name == f"k{e.label}1" and c.c == 1 and c.mu == 0
    cols = cone_columns([poly.edge(1), poly.edge(2), poly.edge(4)], (F(1, 2), F(0), F(1), F(1, 2)))
    assert [c.name for c in cols] == ["k11", "k12", "k21", "k41", "k42"]
    assert cols[2].unit == (0, 1)


def test_names_for_clockwise_input():
    poly = make_polygon(list(reversed(PAPER)))
    cols = cone_columns(poly.edges, friction_coefficients("1/2", 4))
    # edge 1 of the clockwise input is the paper's edge 3: same cone, the two edges swapped
    # (t is reversed, so n - mu t and n + mu t change places)
    r10 = sqrt(10) / 10
    assert cols[0].unit == (-3 * r10, -r10) and cols[1].unit == (-r10, -3 * r10)


@settings(max_examples=60, deadline=None)
@given(polygons(), st.data())
def test_cone_edges_formula(tp, data):
    poly = make_polygon(tp.vertices)
    for e in poly.edges:
        mu = data.draw(mu_values)
        cs = cone_edges(e, mu)
        s = sqrt(1 + mu * mu)
        if mu == 0:
            assert len(cs) == 1 and cs[0].unit == e.n
            continue
        c1, c2 = cs
        assert c1.unit == ((e.n[0] - mu * e.t[0]) / s, (e.n[1] - mu * e.t[1]) / s)
        assert c2.unit == ((e.n[0] + mu * e.t[0]) / s, (e.n[1] + mu * e.t[1]) / s)
        for c in cs:
            assert c.length2 == e.length2 * (1 + mu * mu)
            assert c.v[0] ** 2 + c.v[1] ** 2 == c.length2
            # the half-angle of the cone is atan(mu): cos = 1/sqrt(1+mu^2) about the normal
            assert c.unit[0] * e.n[0] + c.unit[1] * e.n[1] == 1 / s

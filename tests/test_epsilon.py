"""The Ferrari–Canny epsilon (exactgrasp/core/epsilon.py): hand-checked grasps, the paper's
stable grasp pinned, exact versus scipy's qhull (the float facade) on random grasps, exact
versus the independent force-closure LP (proofs/force_closure.py), and degenerate hulls where
the float hull misjudges."""

from __future__ import annotations

import itertools
import math
import random
import sys
from fractions import Fraction as F
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import paper_data
from exactgrasp.floating import facade
from exactgrasp.core.analysis import analyze
from exactgrasp.core.epsilon import (Wrench, best_epsilon, centroid, grasp_epsilon, hull_epsilon,
                                sqrt_bounds, torque_scale)
from exactgrasp.errors import InputError
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.polygon import make_polygon

ROOT = str(Path(__file__).resolve().parent.parent)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from proofs import common  # noqa: E402
from proofs import force_closure as fc  # noqa: E402

SQUARE = [[0, 0], [2, 0], [2, 2], [0, 2]]
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json


def test_square_two_opposite_fingers_mu_1():
    """Square [0, 2]^2 (counter-clockwise), mu = 1, fingers at the midpoints of edges 1 (y = 0)
    and 3 (y = 2): contacts (1, 0) and (1, 2), centroid c = (1, 1), rho = |c - vertex| = sqrt 2.

    Edge 1: n = (0, 1), unit cone edges (+-1, 1)/sqrt 2, arm r - c = (0, -1), torque
    (r - c) (x) f = 0 f_y - (-1) f_x = f_x. Edge 3: n = (0, -1), edges (+-1, -1)/sqrt 2, arm
    (0, 1), torque -f_x. With s = 1/sqrt 2 and z = torque / rho the four wrenches are

        (s, s, 1/2), (-s, s, -1/2), (s, -s, -1/2), (-s, -s, 1/2),

    a tetrahedron with centroid 0 whose symmetries (x, y, z) -> (-x, y, -z), (x, -y, -z) are
    transitive on its vertices, so all four facets are equally far. Facet {b, c, d}:
    N = (c - b) x (d - b) = (2s, -2s, 0) x (0, -2s, 1) = (-2s, -2s, -2), |N|^2 = 8,
    N . b = 2s^2 - 2s^2 + 1 = 1, so epsilon = 1/sqrt 8 = sqrt(2)/4, epsilon^2 = 1/8.
    With rho = 1 (Dex-Net's torque_scaling 1) z = +-s: the regular tetrahedron s(+-1, +-1, +-1)
    with an even number of minus signs, facet distance s/sqrt 3, epsilon^2 = 1/6.
    """
    sq = make_polygon(SQUARE)
    mus = friction_coefficients(1, 4)
    half = (F(1, 2), F(1, 2))
    e = grasp_epsilon(sq, mus, (1, 3), half)
    assert e.status == "force closure" and e.force_closure
    assert e.epsilon2 == F(1, 8)
    assert e.epsilon == sqrt(2) / 4
    assert e.facets == 4
    assert e.rho == sqrt(2)
    lo, hi = e.bounds()
    assert (lo, hi) == (F(353553390, 10 ** 9), F(353553391, 10 ** 9))
    e1 = grasp_epsilon(sq, mus, (1, 3), half, scale=1)
    assert e1.epsilon2 == F(1, 6) and e1.epsilon == sqrt(6) / 6 and e1.facets == 4


def _equilateral_wrenches(mu_edges):
    """The symmetric three-finger grasp of the equilateral triangle (0, 0), (2, 0), (1, sqrt 3):
    fingers at the midpoints, unit cone edges given by ``mu_edges(n, t)`` -> two unit vectors;
    torques about the centroid c = (1, sqrt(3)/3) over rho = circumradius = 2/sqrt 3."""
    r3 = sqrt(3)
    V = [(Radical(0), Radical(0)), (Radical(2), Radical(0)), (Radical(1), r3)]
    c = (Radical(1), r3 / 3)
    rho = 2 / r3
    out = []
    for k in range(3):
        a, b = V[k], V[(k + 1) % 3]
        t = ((b[0] - a[0]) / 2, (b[1] - a[1]) / 2)            # unit: the sides have length 2
        n = (-t[1], t[0])                                       # inward (counter-clockwise)
        m = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
        arm = (m[0] - c[0], m[1] - c[1])
        for j, e in enumerate(mu_edges(n, t), 1):
            out.append(Wrench(f"k{k + 1}{j}", (e[0], e[1], (arm[0] * e[1] - arm[1] * e[0]) / rho)))
    return out


def test_equilateral_triangle_symmetric_three_fingers():
    """Equilateral triangle of side 2, a finger at each midpoint, mu = 1. The arm r - c is
    -r_in n (inradius r_in = 1/sqrt 3) and n (x) t = -1, so the unit cone edges
    e_1,2 = (n -+ t)/sqrt 2 have torque (r - c) (x) e = -r_in n (x) (n -+ t)/sqrt 2 = -+ r_in/sqrt 2,
    and over rho = R = 2 r_in: z = -+ 1/(2 sqrt 2) = -+ h. The six wrenches are unit force
    directions at the normal's angle alpha + 45 deg (z = -h) and alpha - 45 deg (z = +h), for
    alpha = 90, 210, 330 deg: two triangles in the planes z = +-h, turned by 30 deg. Their hull
    has 8 facets: the two triangles at distance h and six side triangles, e.g. through the top
    points at 45, 165 deg and the bottom point at 135 deg, at distance^2 3/16 + 5 sqrt(3)/48
    (0.6066^2, computed with its normal (T165 - T45) x (B135 - T45)). So epsilon = h = sqrt(2)/4:
    the grasp is weakest against a pure torque, and epsilon^2 = 1/8.

    With mu = sqrt 3 (cone half-angle 60 deg; unit edges (n -+ sqrt(3) t)/2) the two edges of
    neighbouring fingers point the same way: the forces are three directions at 120 deg, each
    with torques z = -+ r_in sqrt(3)/2 / R = -+ sqrt(3)/4: a triangular prism whose three side
    facets each hold four coplanar wrenches at distance 1/2 (the inradius of the unit
    triangle), and whose ends are at sqrt(3)/4 < 1/2: epsilon^2 = 3/16, 5 facets.
    """
    r2 = sqrt(2)
    W = _equilateral_wrenches(lambda n, t: [((n[0] - t[0]) / r2, (n[1] - t[1]) / r2),
                                            ((n[0] + t[0]) / r2, (n[1] + t[1]) / r2)])
    e = hull_epsilon(W)
    assert e.status == "force closure"
    assert e.epsilon2 == F(1, 8) and e.epsilon == r2 / 4
    assert e.facets == 8
    assert set(e.facet) in ({"k12", "k22", "k32"}, {"k11", "k21", "k31"})
    r3 = sqrt(3)
    W = _equilateral_wrenches(lambda n, t: [((n[0] - r3 * t[0]) / 2, (n[1] - r3 * t[1]) / 2),
                                            ((n[0] + r3 * t[0]) / 2, (n[1] + r3 * t[1]) / 2)])
    e = hull_epsilon(W)
    assert e.status == "force closure"
    assert e.epsilon2 == F(3, 16) and e.epsilon == r3 / 4
    assert e.facets == 5


def test_paper_stable_grasp_124_pinned():
    """The paper's object, candidate 1-2-4 at its stable centre l = (5/2, 3, 3) (contacts
    (2, 9/2), (5, 2), (5, 7)), mu = 1/2: torques about the centroid (325/51, 217/51) (a 6 x 5
    rectangle and a triangle: (30 (5, 9/2) + 25/2 (29/3, 11/3)) / (85/2)) over
    rho = sqrt(127469)/51 (to vertex (13, 2)). The nearest facet is spanned by k21, k41, k42."""
    poly = make_polygon(PAPER)
    mus = friction_coefficients("1/2", 4)
    assert centroid(poly) == (F(325, 51), F(217, 51))
    e = grasp_epsilon(poly, mus, (1, 2, 4), (F(1, 2), F(3, 11), F(1, 2)))
    assert e.rho == sqrt(F(127469, 51 ** 2))
    assert e.status == "force closure"
    assert e.epsilon2 == F(52020, 2639329)
    assert e.epsilon == 102 * sqrt(13196645) / 2639329
    assert e.facet == ("k21", "k41", "k42") and e.facets == 8
    # the analysis reports the same at its stable centre
    a = analyze(poly, mus, 3, (1, 2, 4))
    assert a.candidates[0].epsilon == e


def test_sqrt_bounds_are_exact_brackets():
    for x in [F(1, 8), F(2), F(10 ** 6), F(1, 10 ** 12), F(49, 100), sqrt(2) + 1, 3 - sqrt(5)]:
        lo, hi = sqrt_bounds(Radical(x), 9)
        assert lo * lo <= x <= hi * hi
        assert hi - lo in (0, F(1, 10 ** 9))
    assert sqrt_bounds(Radical(F(49, 100))) == (F(7, 10), F(7, 10))


def test_torque_scale_conventions():
    sq = make_polygon(SQUARE)
    assert torque_scale(sq) == sqrt(2)
    assert torque_scale(sq, "3/2") == F(3, 2)
    with pytest.raises(InputError, match="not positive"):
        torque_scale(sq, 0)


# ------------------------------------------------------------------------------ against qhull


def _random_grasps(count: int, seed: int):
    """(polygon vertices, mu, labels, s) of random grasps: convex and non-convex polygons,
    2-4 fingers, rational positions in (0, 1)."""
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        kind = rng.choice(["convex", "nonconvex"])
        k = rng.randint(4, 6)
        pts, poly = common.random_polygon(rng, kind, k)
        mu = rng.choice(["1/4", "1/2", "3/4", "1"])
        n = rng.randint(2, min(4, k))
        labels = tuple(sorted(rng.sample(range(1, k + 1), n)))
        s = tuple(F(rng.randint(1, 15), 16) for _ in labels)
        out.append((pts, mu, labels, s))
    return out


@pytest.mark.float_rounding
def test_exact_agrees_with_qhull_on_200_random_grasps():
    """Where qhull's answer is well-conditioned (its smallest facet offset at least 1e-6 away
    from 0) it agrees with the exact one on force closure and on epsilon to 1e-9."""
    compared = fc_count = 0
    for pts, mu, labels, s in _random_grasps(220, seed=14):
        poly = make_polygon(pts)
        mus = friction_coefficients(mu, len(poly.edges))
        e = grasp_epsilon(poly, mus, labels, s)
        fp = facade.float_polygon(pts)
        l = [float(x) * fp.edge(i).length for i, x in zip(labels, s)]
        W = facade.float_wrenches(fp, [float(F(mu))] * len(poly.edges), labels, l)
        status, feps = facade.float_epsilon(W, tol=1e-6)
        if status == "boundary":
            continue  # ill-conditioned: within 1e-6 of the boundary
        compared += 1
        assert (status == "force closure") == e.force_closure, (pts, mu, labels, s)
        if e.force_closure:
            fc_count += 1
            assert abs(feps - float(e)) <= 1e-9
    assert compared >= 200 and fc_count >= 40


def test_epsilon_positive_iff_force_closure_lp():
    """epsilon > 0 exactly when the independent exact LP of proofs/force_closure.py (rank 3 and
    an internal force strictly inside every cone, torques about the origin, no scaling) says
    force closure: the torque reference and scale do not change force closure."""
    agree = positive = 0
    for pts, mu, labels, s in _random_grasps(60, seed=5):
        poly = make_polygon(pts)
        mus = friction_coefficients(mu, len(poly.edges))
        edges = tuple(poly.edge(i) for i in labels)
        e = grasp_epsilon(poly, mus, labels, s)
        assert e.force_closure == fc.force_closure(edges, mus, s), (pts, mu, labels, s)
        agree += 1
        positive += e.force_closure
    assert agree == 60 and 10 <= positive < 60


_ROT = st.sampled_from([(F(1), F(0)), (F(3, 5), F(4, 5)), (F(-5, 13), F(12, 13)),
                        (F(0), F(-1)), (F(-8, 17), F(-15, 17))])


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 10 ** 6), _ROT, st.fractions(F(1, 3), 3),
       st.tuples(st.integers(-5, 5), st.integers(-5, 5)))
def test_epsilon_invariant_under_similarity(seed, rot, k, shift):
    """With rho = the largest centroid-to-vertex distance, epsilon is the same for the polygon
    rotated (by an exact rational rotation), scaled by k > 0 and moved: c and rho move with it
    and every wrench keeps its value. Exact equality of epsilon^2 and of the facet."""
    pts, mu, labels, s = _random_grasps(1, seed)[0]
    cs, sn = rot
    moved = [[k * (cs * x - sn * y) + shift[0], k * (sn * x + cs * y) + shift[1]] for x, y in pts]
    a, b = make_polygon(pts), make_polygon(moved)
    ea = grasp_epsilon(a, friction_coefficients(mu, len(pts)), labels, s)
    eb = grasp_epsilon(b, friction_coefficients(mu, len(pts)), labels, s)
    assert (ea.status, ea.epsilon2, ea.facets) == (eb.status, eb.epsilon2, eb.facets)


# ------------------------------------------------------------------------------ degenerate hulls


def _boundary_grasps():
    """Two fingers on the long sides of a w x h rectangle whose contact line makes exactly the
    friction angle with the normals (horizontal offset mu h): the internal force lies on the
    cone edges, not inside, so 0 lies on a facet of the wrench hull (not force closure)."""
    for w, h, mu in itertools.product([7, 10], [3, 5, 7], [F(1, 5), F(1, 7), F(1, 9), F(2, 9)]):
        for x1 in [F(1, 3), F(2, 3)]:
            x2 = x1 + mu * h
            yield [[0, 0], [w, 0], [w, h], [0, h]], mu, (x1, w - x2)


@pytest.mark.float_rounding
def test_float_hull_misjudges_force_closure_on_the_boundary():
    """GraspIt! calls a grasp force closure when qhull's smallest facet offset is positive;
    on these exact boundary grasps the rounding makes it positive for some, while the exact
    hull finds 0 on a facet (status 'boundary', epsilon 0)."""
    misjudged = 0
    for pts, mu, l in _boundary_grasps():
        poly = make_polygon(pts)
        w = F(pts[1][0])
        e = grasp_epsilon(poly, friction_coefficients(mu, 4), (1, 3), (l[0] / w, l[1] / w))
        assert e.status == "boundary" and e.epsilon2 == 0 and e.epsilon == 0
        W = facade.float_wrenches(facade.float_polygon(pts), [float(mu)] * 4, (1, 3),
                                  [float(x) for x in l])
        status, feps = facade.float_epsilon(W, tol=0.0)
        misjudged += status == "force closure"
    assert misjudged >= 1


@pytest.mark.float_rounding
def test_exact_sees_a_tiny_epsilon_qhull_does_not():
    """Moving one finger of a boundary grasp by 10^-15 (inwards) makes it force closure with
    epsilon of order 1e-16: exact says so (certified, epsilon^2 > 0); qhull's offsets are
    rounding noise of that size, and Dex-Net's 1e-3 threshold would call it no grasp."""
    pts = [[0, 0], [10, 0], [10, 5], [0, 5]]
    mu = F(1, 5)
    x1, x2 = F(2, 3), F(2, 3) + mu * 5 - F(1, 10 ** 15)
    poly = make_polygon(pts)
    e = grasp_epsilon(poly, friction_coefficients(mu, 4), (1, 3), (x1 / 10, (10 - x2) / 10))
    assert e.status == "force closure" and e.epsilon2 > 0
    lo, hi = e.bounds(24)
    assert 0 < lo and hi < F(1, 10 ** 14)
    W = facade.float_wrenches(facade.float_polygon(pts), [0.2] * 4, (1, 3),
                              [float(x1), float(10 - x2)])
    assert facade.float_epsilon(W, tol=1e-3) == ("boundary", 0.0)


@pytest.mark.float_rounding
def test_contact_at_a_vertex_and_flat_hulls():
    """Two fingers at the shared vertex (2, 0) of the square (edges 1 and 2) give wrenches of
    one contact point: with the third finger at the middle of edge 4 the hull is still exact.
    Two frictionless fingers give two wrenches: no 3-D hull ('flat', epsilon 0)."""
    sq = make_polygon(SQUARE)
    mus = friction_coefficients(1, 4)
    e = grasp_epsilon(sq, mus, (1, 2, 4), (F(1), F(0), F(1, 2)))
    # four coplanar wrenches (both of the vertex finger on edge 2, one of each other) on the
    # nearest facet
    assert e.status == "force closure" and e.epsilon2 == F(1, 42)
    assert e.facet == ("k11", "k21", "k22", "k42") and e.facets == 6
    assert e.force_closure == fc.force_closure(tuple(sq.edge(i) for i in (1, 2, 4)), mus,
                                               (F(1), F(0), F(1, 2)))
    fl = facade.float_epsilon(facade.float_wrenches(facade.float_polygon(SQUARE), [1.0] * 4,
                                                    (1, 2, 4), [2.0, 0.0, 1.0]), tol=1e-9)
    assert fl[0] == e.status
    if e.force_closure:
        assert abs(fl[1] - float(e)) < 1e-9
    e0 = grasp_epsilon(sq, friction_coefficients(0, 4), (1, 3), (F(1, 2), F(1, 2)))
    assert e0.status == "flat" and e0.epsilon2 == 0 and e0.facets == 0
    assert facade.float_epsilon(facade.float_wrenches(
        facade.float_polygon(SQUARE), [0.0] * 4, (1, 3), [1.0, 1.0]), tol=1e-9)[0] == "flat"


def test_coplanar_wrenches_on_one_plane_are_flat():
    """Four wrenches with z = 0 (torque-free): conv is 2-dimensional, never force closure."""
    W = [Wrench(f"w{i}", (Radical(x), Radical(y), Radical(0)))
         for i, (x, y) in enumerate([(1, 0), (0, 1), (-1, 0), (0, -1)])]
    assert hull_epsilon(W).status == "flat"
    # lifted one point: a pyramid with 0 on its base facet
    W[0] = Wrench("w0", (Radical(1), Radical(0), Radical(1)))
    W.append(Wrench("w4", (Radical(0), Radical(0), Radical(-1))))
    e = hull_epsilon(W)
    assert e.status == "force closure"


# ------------------------------------------------------------------------------ the GFPR search


def test_best_epsilon_over_the_gfpr_paper_124():
    """The search never reports less than the stable centre (it is evaluated too) and its point
    lies exactly in the piece it names; for 1-2-4 it finds a better grasp than the centre."""
    poly = make_polygon(PAPER)
    mus = friction_coefficients("1/2", 4)
    a = analyze(poly, mus, 3, (1, 2, 4), epsilon_search=True)
    c = a.candidates[0]
    b = c.epsilon_best
    assert b.epsilon.epsilon2 >= c.epsilon.epsilon2
    assert b.epsilon.epsilon2 > c.epsilon.epsilon2     # the centre is not the best by epsilon
    assert all(sum(ci * x for ci, x in zip(con.c, b.s)) + con.c0 >= 0
               for con in b.piece.constraints)
    again = best_epsilon(poly, mus, (1, 2, 4), c.pieces, start=c.stable.ball.center_s)
    assert again == b   # deterministic
    assert math.isclose(float(b.epsilon), float(grasp_epsilon(poly, mus, (1, 2, 4), b.s)))


def test_proofs_epsilon_claim_paper_rows():
    """proofs/epsilon_claim.py on the paper's object: for each of the 4 candidates a GFPR point
    beats the stable centre's epsilon exactly, by a certified positive gap."""
    from proofs import epsilon_claim

    rows = epsilon_claim.paper_rows()
    assert [x["labels"] for x in rows] == [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]
    for x in rows:
        assert x["beaten"] and x["gap_bounds"][0] > 0
        assert 0.7 < x["ratio"] < 0.85


def test_cli_epsilon_options(capsys):
    """analyze --torque-scale and --epsilon-search through the command line; a bad torque
    scale is one line and exit status 2."""
    from exactgrasp import cli

    paper = str(Path(ROOT) / "examples" / "paper.json")
    assert cli.main(["analyze", paper, "--edges", "1,2,4", "--format", "json",
                     "--detail", "summary", "--torque-scale", "1"]) == 0
    import json

    doc = json.loads(capsys.readouterr().out)
    eps = doc["candidates"][0]["stable"]["epsilon"]
    assert eps["torque_scale"]["exact"] == "1" and eps["status"] == "force closure"
    assert eps["epsilon"]["exact"] == "102*sqrt(3207205)/641441"
    assert "epsilon_best" not in doc["candidates"][0]
    assert cli.main(["analyze", paper, "--edges", "1,2,4", "--epsilon-search"]) == 0
    out = capsys.readouterr().out
    assert "epsilon (Ferrari-Canny)  [0.140390722, 0.140390723]" in out
    assert "the stable centre is not the best by epsilon: gap in [" in out
    assert cli.main(["analyze", paper, "--torque-scale", "-2"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"exactgrasp: {paper}: torque scale: -2 is not positive (give 'radius' or "
                   f"a number > 0)"]


# ------------------------------------------------------------------------------ cddlib, exactly

#: polygons whose edges all have rational length (axis-aligned or 3-4-5 directions)
_RATIONAL_POLYGONS = [
    [[0, 0], [6, 0], [6, 4], [0, 4]],
    [[0, 0], [6, 0], [0, 8]],
    [[0, 0], [5, 0], [8, 4], [3, 4]],
    [[0, 0], [4, 0], [4, 2], [2, 2], [2, 4], [0, 4]],
    [[0, 0], [9, 0], [9, 12], [3, 4]],
]


def _cdd_epsilon2(W):
    """epsilon^2 of conv(W) for rational wrenches by cddlib's exact V-to-H conversion (an
    independent hull): rows b + a . x >= 0; 0 strictly inside iff every b > 0; then
    epsilon^2 = min b^2 / |a|^2. None when 0 is not strictly inside or the hull is flat."""
    import cdd.gmp as cddg

    mat = cddg.matrix_from_array([[F(1)] + list(w) for w in W],
                                 rep_type=cddg.RepType.GENERATOR)
    H = cddg.copy_inequalities(cddg.polyhedron_from_matrix(mat))
    if H.lin_set:
        return None
    rows = [[F(x) for x in r] for r in H.array]
    if any(r[0] <= 0 for r in rows):
        return None
    return min(r[0] ** 2 / sum(x * x for x in r[1:]) for r in rows)


def test_exact_hull_against_cddlib_on_rational_wrenches():
    """With rational edge lengths, mu in {0, 3/4, 4/3, 5/12} (sqrt(1 + mu^2) rational) and
    rho = 1 every wrench is rational, so cddlib's exact hull is a second, independent exact
    method: epsilon^2 and force closure agree exactly on every grasp."""
    rng = random.Random(7)
    checked = fc_count = 0
    for pts in _RATIONAL_POLYGONS:
        poly = make_polygon(pts)
        k = len(pts)
        for n in (2, 3):
            for labels in itertools.combinations(range(1, k + 1), n):
                mu = rng.choice(["0", "3/4", "4/3", "5/12"])
                mus = friction_coefficients(mu, k)
                s = tuple(F(rng.randint(0, 8), 8) for _ in labels)
                e = grasp_epsilon(poly, mus, labels, s, scale=1)
                W = [tuple(x.as_fraction() for x in w.w) for w in _wrenches(poly, mus, labels, s)]
                ref = _cdd_epsilon2(W)
                assert e.force_closure == (ref is not None), (pts, mu, labels, s)
                if ref is not None:
                    assert e.epsilon2 == ref
                    fc_count += 1
                checked += 1
    assert checked >= 40 and fc_count >= 8


def _wrenches(poly, mus, labels, s):
    from exactgrasp.core.epsilon import grasp_wrenches
    from exactgrasp.core.friction import cone_columns

    edges = tuple(poly.edge(i) for i in labels)
    return grasp_wrenches(edges, cone_columns(edges, mus), s, centroid(poly), Radical(1))


def test_sqrt_bounds_many_places():
    """30 places of sqrt(1/8) and of a tiny value: exact brackets, found by bisection."""
    for x in [Radical(F(1, 8)), Radical(F(2, 10 ** 40)), sqrt(2) / 7]:
        lo, hi = sqrt_bounds(x, 30)
        assert lo * lo <= x <= hi * hi and hi - lo == F(1, 10 ** 30)


def test_rank_by_epsilon_and_epsilon_at_the_cube_centre():
    """analyze(rank_by="epsilon") orders the paper's candidates by epsilon at the stable centre,
    compared exactly (2-3-4, 1-2-3, 1-2-4, 1-3-4: the paper's 1-2-4 is third); the best piece's
    cube carries epsilon at its centre (for 1-2-4 the cube and the ball share the centre
    (5/2, 3, 3), so the two epsilons are equal)."""
    poly = make_polygon(PAPER)
    mus = friction_coefficients("1/2", 4)
    a = analyze(poly, mus, 3, rank_by="epsilon")
    order = [c.labels for c in a.ranking]
    assert order == [(2, 3, 4), (1, 2, 3), (1, 2, 4), (1, 3, 4)]
    eps = [c.epsilon.epsilon2 for c in a.ranking]
    assert all(x > y for x, y in zip(eps, eps[1:]))
    assert a.best.labels == (2, 3, 4)
    c124 = next(c for c in a.candidates if c.labels == (1, 2, 4))
    assert c124.icr.cube.center_l == c124.stable.ball.center_l
    assert c124.epsilon_icr == c124.epsilon
    for c in a.candidates:
        if c.icr is not None:
            assert c.epsilon_icr == grasp_epsilon(poly, mus, c.labels, c.icr.cube.center_s)
    with pytest.raises(InputError, match="rank-by"):
        analyze(poly, mus, 3, rank_by="quality")


def test_epsilon_search_same_with_worker_processes():
    """The search is seeded and exact in what it reports: the same result in 2 workers."""
    poly = make_polygon(PAPER)
    mus = friction_coefficients("1/2", 4)
    one = analyze(poly, mus, 2, epsilon_search=True)      # 6 two-finger candidates: quick
    two = analyze(poly, mus, 2, epsilon_search=True, jobs=2)
    assert sum(c.epsilon_best is not None for c in one.candidates) >= 2
    assert [c.epsilon_best for c in one.candidates] == [c.epsilon_best for c in two.candidates]
    assert [c.epsilon for c in one.candidates] == [c.epsilon for c in two.candidates]


def test_best_epsilon_breaks_exact_ties_exactly(monkeypatch):
    """Where points tie exactly, the choice is exact too: the start wins, else the
    lexicographically smaller point, whatever order the float scores tried them in. Forced
    here: every exact epsilon made equal, the climb switched off (min_step above the first
    step), every seed tried (keep), and the float scores once as they are and once negated."""
    from exactgrasp.core import epsilon as E

    c = paper_data.candidate((1, 2, 4))
    poly, mus = paper_data.polygon(), paper_data.mus()
    real = E.hull_epsilon(E.grasp_wrenches(c.edges, c.columns, c.stable.ball.center_s,
                                           E.centroid(poly), E.torque_scale(poly)),
                          E.torque_scale(poly))
    monkeypatch.setattr(E, "hull_epsilon", lambda W, rho: real)
    picks = []
    for sign in (1, -1):
        score = E.float_epsilon
        monkeypatch.setattr(E, "float_epsilon", lambda w, score=score, sign=sign: sign * score(w))
        b = best_epsilon(poly, mus, (1, 2, 4), c.pieces, budget=40, keep=10 ** 6, min_step=1)
        monkeypatch.setattr(E, "float_epsilon", score)
        picks.append(b.s)
    assert picks[0] == picks[1] and all(isinstance(x, F) for x in picks[0])
    b = best_epsilon(poly, mus, (1, 2, 4), c.pieces, budget=40, keep=10 ** 6, min_step=1,
                     start=c.stable.ball.center_s)
    assert b.s == tuple(c.stable.ball.center_s)

"""The Ferrari–Canny epsilon of a grasp, exact: the radius of the largest ball around the origin
inside the L1 grasp wrench space (Ferrari & Canny 1992; GraspIt!'s ``QualEpsilon``, Dex-Net's
``ferrari_canny_L1``).

A finger on edge i at arc length l_i (s_i = l_i / L_i) touches r_i = r_0i + s_i d_i (eq. 9) and
pushes along its friction cone, spanned by the paper's unit cone edges e_ic (eq. 1). Each cone
edge gives one primitive wrench in the plane,

    w_ic = (e_ic,  ((r_i - c) (x) e_ic) / rho)  in R^3,

with (x) the paper's cross product (eqs. 17-18), c the torque reference and rho the torque
scale (below). The L1 grasp wrench space is W = conv{w_ic} (total contact force at most 1), and

    epsilon = max{r : B(0, r) ⊂ W} = min over the facets F of W of dist(0, aff F)

when 0 is strictly inside W (force closure), and 0 otherwise. epsilon^2 = h_F^2 / |N_F|^2 for
the nearest facet with outward normal N_F and offset h_F = N_F . w (w on F): a number of the
square-root field (numbers.Radical). epsilon itself is exact when epsilon^2 or |N_F|^2 is
rational, and otherwise given by certified decimal bounds (and exactly as sqrt(epsilon^2)).

Conventions (docs/design.md, "Grasp quality: epsilon"):

* forces: the unit cone edges e_ic, as the paper normalises them (Ferrari–Canny's L1 bound on
  the sum of force magnitudes). GraspIt! and Dex-Net scale each cone edge to normal component 1
  (length sqrt(1 + mu^2)); with one mu on every edge their epsilon is sqrt(1 + mu^2) times ours.
* torque reference c: the polygon's centroid (its centre of mass at uniform density), as both
  libraries take the object's centre of mass;
* torque scale rho (:func:`torque_scale`): by default GraspIt!'s, the object's largest distance
  from c to a vertex ("maxRadius"), which makes epsilon independent of the polygon's size; or an
  explicit rational rho, e.g. rho = 1, Dex-Net's ``torque_scaling = 1/rho`` (its default 1).

Every decision (which triples span a facet, force closure, the origin on a facet, the nearest
facet) is exact: certified ball arithmetic (python-flint ``arb``) settles the signs it can
separate from 0 and exact Radical arithmetic the rest. The hull is found by brute force over the
triples of the m = 2n (at most 2 per finger) primitive wrenches, O(m^4), which for m <= 12 is
cheaper than a robust incremental hull and handles coplanar wrenches (four points on one
facet) and repeated wrenches (a finger at a vertex of the polygon) without special cases.

:func:`best_epsilon` looks for the finger positions with the largest epsilon over the GFPR: a
float search proposes points (rational convex combinations of each piece's exact vertices, so
they lie in the piece exactly), the exact evaluation decides what is reported.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import random
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

import flint

from exactgrasp.errors import InputError
from exactgrasp.core.friction import ConeEdge, cone_columns
from exactgrasp.core.linalg import cross
from exactgrasp.core.numbers import Radical, exact, largest_integer, sqrt
from exactgrasp.core.polygon import Edge, Polygon

__all__ = ["Epsilon", "Wrench", "hull_facets", "centroid", "torque_scale", "grasp_wrenches", "hull_epsilon",
           "grasp_epsilon", "BestEpsilon", "best_epsilon", "TORQUE_SCALES", "float_epsilon"]

#: The named torque scales (--torque-scale); any positive rational is accepted too.
TORQUE_SCALES = ("radius",)

#: Working precision (bits) of the ball-arithmetic filter; a ball that contains 0 falls through
#: to exact arithmetic, so this only affects speed.
_PREC = 128

#: Decimal places of the certified bounds.
PLACES = 9

#: Slack of the float *proposals* only (float_epsilon's "one side" test, the search's float
#: guess of which piece a point is in); nothing reported depends on them.
_PROPOSAL_SLACK = 1e-12
_PIECE_SLACK = 1e-9


@dataclass(frozen=True)
class Wrench:
    """Primitive wrench w_ic = (e_ic, (r_i - c) (x) e_ic / rho) of cone edge ``name`` (k_ic).

    Example:
        >>> from exactgrasp.core.numbers import Radical
        >>> w = Wrench("k11", (Radical(1), Radical(0), Radical("1/2")))
        >>> w.name, [str(x) for x in w.w]
        ('k11', ['1', '0', '1/2'])
    """

    name: str
    w: tuple[Radical, Radical, Radical]


@dataclass(frozen=True)
class Epsilon:
    """The Ferrari–Canny epsilon of one grasp.

    ``status``: "force closure" (0 strictly inside the wrench hull), "boundary" (0 on a facet
    plane of the hull: in it but not inside), "outside" (0 not in the hull), or "flat" (the
    wrenches span no 3-dimensional hull). ``epsilon2`` is epsilon^2 (0 unless force closure);
    ``facet`` names the wrenches on the nearest facet (the first in the order of sorted names
    when several are equally near); ``facets`` counts the hull's facets (0 when flat);
    ``rho`` is the torque scale used.

    Example:
        >>> from exactgrasp.core.numbers import Radical
        >>> cube = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
        >>> ws = [Wrench(f"w{i}", tuple(map(Radical, p))) for i, p in enumerate(cube)]
        >>> e = hull_epsilon(ws)  # the cube [-1, 1]^3: every facet at distance 1
        >>> e.status, e.epsilon, e.facets, e.force_closure
        ('force closure', Radical('1'), 6, True)
    """

    status: str
    epsilon2: Radical
    facet: tuple[str, ...]
    facets: int
    rho: Radical
    #: |N_F|^2 of the nearest facet's outward normal and its offset h_F (for an exact epsilon)
    _norm2: Radical | None = field(default=None, compare=False, repr=False)
    _offset: Radical | None = field(default=None, compare=False, repr=False)
    #: the primitive wrenches and the torque reference c they were made with (grasp_epsilon;
    #: certify.py writes them in the certificate)
    wrenches: tuple[Wrench, ...] = field(default=(), compare=False, repr=False)
    reference: tuple | None = field(default=None, compare=False, repr=False)

    @property
    def force_closure(self) -> bool:
        return self.status == "force closure"

    @property
    def epsilon(self) -> Radical | None:
        """epsilon exactly, when it lies in the square-root field by the cheap tests:
        epsilon^2 rational (then sqrt of it), or |N_F|^2 rational (then h_F / sqrt(|N_F|^2));
        else None (then :meth:`bounds` and sqrt(epsilon2) give it)."""
        if not self.force_closure:
            return Radical(0)
        if self.epsilon2.is_rational():
            return sqrt(self.epsilon2.as_fraction())
        if self._norm2 is not None and self._norm2.is_rational():
            return self._offset * sqrt(1 / self._norm2.as_fraction())
        return None

    @property
    def exact_text(self) -> str:
        """epsilon as an exact sympy-parsable expression (``sqrt(...)`` of epsilon^2 if needed)."""
        e = self.epsilon
        return str(e) if e is not None else f"sqrt({self.epsilon2})"

    def bounds(self, places: int = PLACES) -> tuple[Fraction, Fraction]:
        """Rationals lo <= epsilon <= hi with hi - lo = 10^-places (lo = hi when epsilon has at
        most ``places`` decimals), decided by exact comparisons of epsilon^2 with squares."""
        return sqrt_bounds(self.epsilon2, places)

    def __float__(self) -> float:
        return math.sqrt(float(self.epsilon2))


def sqrt_bounds(x: Radical, places: int = PLACES) -> tuple[Fraction, Fraction]:
    """lo = n / 10^places, n = floor(sqrt(x) 10^places) (exact: n^2 <= x 10^2p < (n+1)^2), and
    hi = lo when x 10^2p = n^2, else lo + 10^-places."""
    scale = 10 ** places
    x = Radical(x)
    if x.sign() <= 0:
        return Fraction(0), Fraction(0)
    target = x * (scale * scale)
    # a float proposes n; exact comparisons decide n^2 <= target < (n + 1)^2
    f = math.sqrt(float(x)) * scale
    g = int(f) if math.isfinite(f) else 0
    lo = largest_integer(lambda k: k <= 0 or k * k <= target, g, (g >> 40) + 1)
    n = Fraction(lo, scale)
    return (n, n) if target == lo * lo else (n, n + Fraction(1, scale))


# ------------------------------------------------------------------------------ conventions


def centroid(polygon: Polygon) -> tuple[Fraction, Fraction]:
    """The area centroid of the polygon (shoelace formula), exact: the torque reference c
    (Polygon.centroid, computed once per polygon).

    Args:
        polygon: the object.

    Returns:
        The centroid (x, y) as Fractions.

    Example:
        >>> from exactgrasp import make_polygon
        >>> centroid(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]))
        (Fraction(325, 51), Fraction(217, 51))
    """
    return polygon.centroid


def torque_scale(polygon: Polygon, scale: object = "radius") -> Radical:
    """rho: "radius" (GraspIt!'s maxRadius: the largest distance from the centroid to a vertex,
    Polygon.radius) or a positive exact rational (rho = 1 is Dex-Net's default
    torque_scaling = 1/rho = 1).

    Args:
        polygon: the object.
        scale: ``"radius"`` or a positive exact number.

    Returns:
        rho, exact.

    Raises:
        InputError: a scale that is neither ``"radius"`` nor a positive exact number.

    Example:
        >>> from exactgrasp.core.epsilon import torque_scale
        >>> from exactgrasp import make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> print(torque_scale(poly), torque_scale(poly, 1))
        sqrt(127469)/51 1
    """
    if scale in TORQUE_SCALES:  # "radius"
        return polygon.radius
    v = exact(scale, "torque scale")
    if v <= 0:
        raise InputError(f"torque scale: {v} is not positive (give 'radius' or a number > 0)")
    return Radical(v)


def grasp_wrenches(edges: Sequence[Edge], columns: Sequence[ConeEdge], s: Sequence,
                   c: Sequence, rho: Radical) -> list[Wrench]:
    """The primitive wrenches of the grasp with fingers at s (fractions of the edges): one per
    cone edge (column of E1, eq. 5), in the order of ``columns``.

    Args:
        edges: the candidate's edges, one per finger.
        columns: the columns of E1 (friction.cone_columns of ``edges``).
        s: each finger's position as a fraction of its edge (exact).
        c: the torque reference point (:func:`centroid`).
        rho: the torque scale (:func:`torque_scale`).

    Returns:
        One Wrench per column, exact.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.friction import cone_columns
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> edges = [poly.edges[i - 1] for i in (1, 2, 4)]
        >>> cols = cone_columns(edges, friction_coefficients("1/2", 4))
        >>> s = [Fraction(1, 2), Fraction(3, 11), Fraction(1, 2)]
        >>> ws = grasp_wrenches(edges, cols, s, centroid(poly), 1)
        >>> len(ws), ws[0].name, [str(x) for x in ws[0].w]
        (6, 'k11', ['2*sqrt(5)/5', 'sqrt(5)/5', '-248*sqrt(5)/255'])
    """
    pos = {e.label: e.point(x) for e, x in zip(edges, s)}
    inv_rho = 1 / Radical(rho)
    out = []
    for col in columns:
        r = pos[col.edge]
        inv = sqrt(1 / col.length2)  # e_ic = ê_ic / |ê_ic|, |ê_ic|^2 = L_i^2 (1 + mu_i^2)
        arm = (r[0] - c[0], r[1] - c[1])
        out.append(Wrench(col.name, (col.v[0] * inv, col.v[1] * inv,
                                     cross(arm, col.v) * inv * inv_rho)))
    return out


# ------------------------------------------------------------------------------ exact hull


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross3(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _ball_sign(x) -> int | None:
    """The sign of an arb ball when it excludes 0, else None (exact arithmetic decides)."""
    if x > 0:
        return 1
    if x < 0:
        return -1
    return None


def hull_facets(P: Sequence[tuple[Radical, ...]]):
    """The facets of conv P in R^3 as :func:`_facets` finds them: (point indices on it, outward
    normal N, the index of a point on it) each, or None when conv P is flat.

    Args:
        P: points of R^3 with exact coordinates (Radicals).

    Returns:
        The list of facets, or None when the points span no 3-dimensional hull.

    Example:
        >>> from exactgrasp.core.numbers import Radical
        >>> cube = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
        >>> facets = hull_facets([tuple(map(Radical, p)) for p in cube])
        >>> len(facets), sorted(on for on, _, _ in facets)[0]
        (6, (0, 1, 2, 3))
        >>> hull_facets([tuple(map(Radical, p)) for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0)]])
    """
    return _facets(P)


def _facets(P: Sequence[tuple[Radical, ...]]):
    """The facets of conv P in R^3, exactly: a list of (sorted point indices on the facet,
    outward normal N, a point index on it), or None when conv P is not 3-dimensional.

    A triple of affinely independent points spans a facet plane iff every point lies on one
    side of it (closed); the points on the plane are the facet's. Signs come from balls that
    enclose the exact values where they exclude 0, from Radical arithmetic otherwise.
    """
    m = len(P)
    if m < 4:
        return None
    old = flint.ctx.prec
    flint.ctx.prec = _PREC
    try:
        B = [tuple(x.enclosure() for x in p) for p in P]
        found: dict[tuple[int, ...], tuple] = {}
        for i, j, k in itertools.combinations(range(m), 3):
            if any(i in f and j in f and k in f for f in found):
                continue  # a triple of a facet already found
            nb = _cross3(_sub(B[j], B[i]), _sub(B[k], B[i]))
            ball = [None if t in (i, j, k) else _ball_sign(_dot3(nb, _sub(B[t], B[i])))
                    for t in range(m)]
            if 1 in ball and -1 in ball:
                continue  # certainly points on both sides
            N = _cross3(_sub(P[j], P[i]), _sub(P[k], P[i]))
            if all(x.is_zero() for x in N):
                continue  # collinear
            signs = []
            for t in range(m):
                if t in (i, j, k):
                    signs.append(0)
                elif ball[t] is not None:
                    signs.append(ball[t])
                else:
                    signs.append(_dot3(N, _sub(P[t], P[i])).sign())
            if 1 in signs and -1 in signs:
                continue
            if not any(signs):
                return None  # every point on one plane: a flat hull
            if 1 in signs:
                N = (-N[0], -N[1], -N[2])  # outward: every point on the side N . x <= h
            on = tuple(t for t in range(m) if signs[t] == 0)
            found[on] = (on, N, i)
        return list(found.values()) if found else None
    finally:
        flint.ctx.prec = old


def hull_epsilon(wrenches: Sequence[Wrench], rho: Radical = Radical(1)) -> Epsilon:
    """epsilon of the wrench hull conv{w} (module docstring), every decision exact.

    Args:
        wrenches: the primitive wrenches (:func:`grasp_wrenches`).
        rho: the torque scale they were made with (recorded in the result).

    Returns:
        The Epsilon (its status, epsilon^2, nearest facet and facet count).

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.friction import cone_columns
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> edges = [poly.edges[i - 1] for i in (1, 2, 4)]
        >>> cols = cone_columns(edges, friction_coefficients("1/2", 4))
        >>> s = [Fraction(1, 2), Fraction(3, 11), Fraction(1, 2)]
        >>> e = hull_epsilon(grasp_wrenches(edges, cols, s, centroid(poly), 1))
        >>> e.status, e.facet, round(float(e), 6), e.bounds(6)[0]
        ('force closure', ('k21', 'k41', 'k42'), 0.284778, Fraction(142389, 500000))
    """
    P = [w.w for w in wrenches]
    names = [w.name for w in wrenches]
    facets = _facets(P)
    if facets is None:
        return Epsilon("flat", Radical(0), (), 0, Radical(rho))
    rows = []
    for on, N, i in facets:
        h = _dot3(N, P[i])  # 0 is on the inner side iff h > 0
        rows.append((tuple(sorted(names[t] for t in on)), N, h))
    rows.sort(key=lambda r: r[0])
    signs = [h.sign() for _, _, h in rows]
    count = len(rows)
    if -1 in signs:
        return Epsilon("outside", Radical(0), (), count, Radical(rho))
    if 0 in signs:
        return Epsilon("boundary", Radical(0), rows[signs.index(0)][0], count, Radical(rho))
    # the nearest facet: smallest h^2 / |N|^2, compared without division (h^2 |N'|^2 < ...)
    best = None
    for key, N, h in rows:
        n2 = _dot3(N, N)
        if best is None or h * h * best[1] < best[2] * best[2] * n2:
            best = (key, n2, h)
    key, n2, h = best
    return Epsilon("force closure", h * h / n2, key, count, Radical(rho), n2, h)


def grasp_epsilon(polygon: Polygon, mus: Sequence[Fraction], labels: Sequence[int],
                  s: Sequence, *, scale: object = "radius") -> Epsilon:
    """epsilon of fingers on the edges ``labels`` at fractions ``s`` (l_i = s_i L_i).

    Args:
        polygon: the object.
        mus: one exact friction coefficient per edge.
        labels: the edges that carry a finger.
        s: each finger's position as a fraction of its edge, 0 <= s_i <= 1 (exact).
        scale: the torque scale rho (:func:`torque_scale`).

    Returns:
        The Epsilon: ``status`` (``force closure``, ``boundary``, ``outside`` or ``flat``),
        ``epsilon2`` exactly, ``epsilon`` when it lies in the square-root field, certified
        ``bounds``, and the nearest facet.

    Raises:
        InputError: a bad argument, e.g. a fraction outside [0, 1].

    Example:
        >>> from exactgrasp.core.epsilon import grasp_epsilon
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> e = grasp_epsilon(poly, mus, (1, 2, 4), c.stable.ball.center_s)
        >>> e.status, str(e.epsilon)
        ('force closure', '102*sqrt(13196645)/2639329')
    """
    edges = tuple(polygon.edge(i) for i in labels)
    cols = cone_columns(edges, mus)
    rho = torque_scale(polygon, scale)
    c = centroid(polygon)
    ws = grasp_wrenches(edges, cols, s, c, rho)
    return dataclasses.replace(hull_epsilon(ws, rho), wrenches=tuple(ws), reference=tuple(c))


# ------------------------------------------------------------------------------ float proposals


def float_epsilon(points: Sequence[Sequence[float]]) -> float:
    """epsilon of conv(points) in floats by the same brute force (0 when the origin is not
    clearly inside): only to *propose* search points, never to report a value.

    Args:
        points: points of R^3 as floats (the wrenches' float copies).

    Returns:
        The float distance from the origin to the nearest facet plane, or 0.0.

    Example:
        >>> cube = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
        >>> float_epsilon(cube), float_epsilon([(x + 2, y, z) for x, y, z in cube])
        (1.0, 0.0)
    """
    m = len(points)
    best = math.inf
    any_facet = False
    for i, j, k in itertools.combinations(range(m), 3):
        a, b, c = points[i], points[j], points[k]
        u = (b[0] - a[0], b[1] - a[1], b[2] - a[2])
        v = (c[0] - a[0], c[1] - a[1], c[2] - a[2])
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        nn = math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
        if nn == 0.0:
            continue
        n = (n[0] / nn, n[1] / nn, n[2] / nn)
        h = n[0] * a[0] + n[1] * a[1] + n[2] * a[2]
        pos = neg = False
        for t in range(m):
            d = n[0] * points[t][0] + n[1] * points[t][1] + n[2] * points[t][2] - h
            pos = pos or d > _PROPOSAL_SLACK
            neg = neg or d < -_PROPOSAL_SLACK
        if pos and neg:
            continue
        any_facet = True
        dist = -h if pos else h
        best = min(best, dist)
    if not any_facet or best <= 0:
        return 0.0
    return best


@dataclass(frozen=True)
class BestEpsilon:
    """The largest epsilon found over the GFPR: at ``s`` (fractions of the edges), in ``piece``
    (the first full-dimensional piece containing s), decided exactly among ``proposals``
    float-proposed points (``evaluations`` float ones) and the start point.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> b = best_epsilon(poly, mus, (1, 2, 4), c.pieces, budget=20, keep=1)
        >>> b.epsilon.status, b.piece.full_dimensional, len(b.s)
        ('force closure', True, 3)
    """

    epsilon: Epsilon
    piece: object
    s: tuple[Fraction, ...]
    proposals: int
    evaluations: int


def _float_wrench_fn(edges, columns, c, rho: float):
    """Float copies of the wrench map s -> points, for proposals."""
    cf = (float(c[0]), float(c[1]))
    by_edge = {e.label: e for e in edges}
    data = []
    for col in columns:
        e = by_edge[col.edge]
        nrm = math.sqrt(float(col.length2))
        data.append((e, float(col.v[0]) / nrm, float(col.v[1]) / nrm))
    idx = {e.label: i for i, e in enumerate(edges)}

    def points(s):
        out = []
        for e, fx, fy in data:
            x = float(e.start[0]) + s[idx[e.label]] * float(e.d[0]) - cf[0]
            y = float(e.start[1]) + s[idx[e.label]] * float(e.d[1]) - cf[1]
            out.append((fx, fy, (x * fy - y * fx) / rho))
        return out

    return points


def _combo(vertices, weights) -> tuple[Fraction, ...]:
    tot = sum(weights)
    n = len(vertices[0])
    return tuple(sum(Fraction(w, tot) * v[i] for w, v in zip(weights, vertices))
                 for i in range(n))


def _inside(piece, s) -> bool:
    """s in the closed piece, exactly: every defining half-space c . s + c0 >= 0 (eqs. 37-38)."""
    return all(sum(ci * x for ci, x in zip(con.c, s)) + con.c0 >= 0 for con in piece.constraints)


def _directions(n: int) -> list[tuple[int, ...]]:
    """The compass directions of the local search: +-e_i and +-e_i +- e_j."""
    out = []
    for i in range(n):
        for sg in (1, -1):
            out.append(tuple(sg if k == i else 0 for k in range(n)))
    for i, j in itertools.combinations(range(n), 2):
        for si in (1, -1):
            for sj in (1, -1):
                out.append(tuple(si if k == i else sj if k == j else 0 for k in range(n)))
    return out


def best_epsilon(polygon: Polygon, mus: Sequence[Fraction], labels: Sequence[int], pieces,
                 *, scale: object = "radius", budget: int = 600, keep: int = 5,
                 seed: int = 0, min_step: Fraction = Fraction(1, 1 << 16),
                 start: Sequence | None = None) -> BestEpsilon | None:
    """The finger positions with the largest epsilon found over the GFPR (the union of the
    full-dimensional ``pieces``, PieceResults or Pieces), in fractions s of the edges.

    Floats propose, exact arithmetic decides. Seeds: in each piece, points
    s = sum w_v v / sum w_v with positive integer weights on its exact vertices v (so they lie
    in the piece exactly), about ``budget`` in all, scored by :func:`float_epsilon`. From the
    ``keep`` best, a compass search (steps +-e_i, +-e_i +- e_j of dyadic length, halved down to
    ``min_step``) moves to rational points that are in some piece (decided exactly) and score
    higher in floats. The refined points and the best seeds are evaluated exactly and the
    exactly largest epsilon is returned (an exact tie: the lexicographically smaller point).
    A lower bound on the supremum over the GFPR, not a certified maximum. Deterministic for a given ``seed``. ``start`` (e.g. the
    stable centre, fractions s, possibly irrational) is evaluated exactly too and wins ties, so
    the result is never below it.

    Args:
        polygon: the object.
        mus: one exact friction coefficient per edge.
        labels: the edges that carry a finger.
        pieces: the candidate's pieces (``Candidate.pieces``); only full-dimensional ones count.
        scale: the torque scale rho (:func:`torque_scale`).
        budget: about how many seeds to score in all.
        keep: how many of the best seeds the compass search refines.
        seed: the seed of the random weights (the result is deterministic for it).
        min_step: the smallest compass step.
        start: a point (fractions s) evaluated exactly too, which wins ties; or None.

    Returns:
        The BestEpsilon, or None when no piece is full-dimensional.

    Raises:
        InputError: a ``scale`` that is neither ``"radius"`` nor a positive exact number.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> centre = c.stable.ball.center_s
        >>> b = best_epsilon(poly, mus, (1, 2, 4), c.pieces, budget=20, keep=1, start=centre)
        >>> b.epsilon.epsilon2 >= grasp_epsilon(poly, mus, (1, 2, 4), centre).epsilon2
        True
    """
    full = [getattr(p, "piece", p) for p in pieces]
    full = [p for p in full if p.full_dimensional]
    if not full:
        return None
    edges = tuple(polygon.edge(i) for i in labels)
    cols = cone_columns(edges, mus)
    c = centroid(polygon)
    rho = torque_scale(polygon, scale)
    fpoints = _float_wrench_fn(edges, cols, c, float(rho))
    evals = 0

    def score(s):
        nonlocal evals
        evals += 1
        return float_epsilon(fpoints([float(x) for x in s]))

    seeds = _seeds(full, max(4, budget // len(full)), random.Random(seed), score)
    walk = _Compass(full, _directions(len(edges)), score, min_step)
    refined = [(*walk.climb(f, s, home), o) for f, o, s, home in seeds[:keep]]
    tried = [(s, o) for f, s, o in sorted(refined, key=lambda t: (-t[0], t[2]))]
    tried += [(s, o) for f, o, s, _ in seeds[:keep]]

    def exact(s):
        return hull_epsilon(grasp_wrenches(edges, cols, s, c, rho), rho)

    start = None if start is None else tuple(start)
    best = None if start is None else (exact(start), start)
    seen = set()
    for s, _ in tried:
        if s in seen:
            continue
        seen.add(s)
        eps = exact(s)
        # the larger epsilon exactly; an exact tie goes to ``start``, else to the smaller point
        # in lexicographic order (exact too: the float scores only ordered the tries)
        if best is None or eps.epsilon2 > best[0].epsilon2 or (
                eps.epsilon2 == best[0].epsilon2 and best[1] != start and s < best[1]):
            best = (eps, s)
    eps, s = best
    piece = next(p for p in full if _inside(p, s))  # every point tried lies in some piece
    return BestEpsilon(eps, piece, s, len(seen), evals)


def _seeds(full, per: int, rng: random.Random, score) -> list[tuple[float, int, tuple, object]]:
    """(float epsilon, order, s, piece) of ``per`` points in each piece, best first: positive
    integer combinations of its exact vertices (so they lie in it exactly), every third one
    near a vertex (epsilon often peaks on the boundary)."""
    seeds: list[tuple[float, int, tuple, object]] = []
    for piece in full:
        V = piece.vertices_s
        for k in range(per):
            w = [1] * len(V) if k == 0 else [rng.randint(1, 12) for _ in V]
            if k > 1 and k % 3 == 0:
                w[rng.randrange(len(V))] += 60
            s = _combo(V, w)
            seeds.append((score(s), len(seeds), s, piece))
    seeds.sort(key=lambda t: (-t[0], t[1]))
    return seeds


class _Compass:
    """The compass search of best_epsilon: steps +-e_i, +-e_i +- e_j of dyadic length to
    rational points in some piece (floats propose which piece, exact arithmetic decides) that
    score higher in floats, the step halved down to ``min_step``."""

    def __init__(self, full, dirs, score, min_step: Fraction):
        self.full, self.dirs, self.score, self.min_step = full, dirs, score, min_step
        self.fcons = [(p, [([float(x) for x in con.c], float(con.c0)) for con in p.constraints])
                      for p in full]

    def _near(self, t) -> list:
        tf = [float(x) for x in t]
        return [p for p, cs in self.fcons
                if all(sum(a * x for a, x in zip(cv, tf)) + c0 > -_PIECE_SLACK for cv, c0 in cs)]

    def _where(self, home, t):
        # the current piece first: a step mostly stays in it
        if _inside(home, t):
            return home
        return next((p for p in self._near(t) if p is not home and _inside(p, t)), None)

    def climb(self, f: float, s: tuple, home) -> tuple[float, tuple]:
        """(float score, point) where the search from s (in piece ``home``) stops."""
        step = Fraction(1, 8)
        while step >= self.min_step:
            moved = False
            for d in self.dirs:
                t = tuple(x + step * k for x, k in zip(s, d))
                where = self._where(home, t)
                if where is None:
                    continue
                g = self.score(t)
                if g > f:
                    f, s, home, moved = g, t, where, True
                    break
            if not moved:
                step /= 2
        return f, s

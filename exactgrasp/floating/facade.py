"""The whole pipeline in floats (numpy/scipy), for comparison with the exact reference.

This is what a careful float implementation of the paper looks like: the paper's unit cone
edges e_ic (eq. 1), span vectors h_1j by enumerating supports of size 2 and 3 of E1 (eqs. 4-8)
with an SVD null space, boundary hyperplanes g_j(l) = (l^T A + b) h_1j in arc length l
(eqs. 13-21), the pieces V^1_qr, V^2_qr (eqs. 25-26), the largest inscribed ball by the
Chebyshev LP (eqs. 39-52) solved with HiGHS, and the Stable GFPR (eq. 53 and the volume
tie-break). A piece is full-dimensional when its Chebyshev radius exceeds ``tol``; then qhull
gives its vertices (half-space intersection around the centre) and volume (eq. 54). Otherwise
its vertices come from enumerating n-subsets of its constraints, it is empty when there are
none, and its dimension is the numerical rank of the vertex differences.

It shares no number code with the exact path: every value is a Python/numpy float, and every
decision (rank, sign, emptiness, dimension, "same vertex", tie) is a comparison with the one
explicit tolerance ``tol``. ``tol`` is *absolute*: in arc-length units for distances, radii
and coordinates, dimensionless for the unit-vector quantities (cone edges, span vectors,
singular values of E1 and of unit normals, LP duals) and in volume units for the volume
tie-break. No other tolerance is written in this module (scipy's own solvers keep their
internal defaults), but one floor: a vertex is tight on a row within max(tol, 64 machine
epsilons), never closer than the rounding of the vertices themselves (``_facet_rows``). That is deliberate: the float answers depend on ``tol``, and
``exactgrasp compare`` shows where.

The public shape mirrors the exact API (analysis.py): :func:`float_analyze` returns a
:class:`FloatAnalysis` with ``candidates`` (labels, graspable, rays, supports, hyperplanes with
``unit_form()``, pieces with q, r, side, empty, dimension, vertices_l, volume, radius,
center_l), ``stable`` per candidate, ``ranking`` and ``best``. Orders are the exact path's:
span vectors by support size then support (so labels match), pieces by (q, r, side) with
q < r and side 1, 2, piece vertices lexicographically (in l).

Canonical centre: the same lexicographic max-min centre as balls.py, by successive HiGHS LPs:
maximise the smallest distance t to the free constraints; constraints with a dual value above
``tol`` are at distance t from every optimal centre (complementary slackness), so they are
fixed at t; repeat until the fixed normals have rank n.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

from exactgrasp.errors import InputError
from exactgrasp.structure import CandidateStructure, PieceLabel, edge_combinations

__all__ = ["FloatEdge", "FloatPolygon", "FloatColumn", "FloatHyperplane", "FloatPiece",
           "FloatCandidate", "FloatAnalysis", "float_polygon", "float_columns",
           "float_span_vectors", "float_analyze", "float_analyze_candidate", "FLOAT_FAILURES",
           "float_centroid", "float_torque_scale", "float_wrenches", "float_epsilon"]

#: What the float pipeline may raise on a valid input: its own input checks (a polygon that
#: rounding made degenerate), overflow in float(), numpy's LinAlgError (a ValueError) and
#: scipy's QhullError (a RuntimeError).
FLOAT_FAILURES = (InputError, ArithmeticError, ValueError, RuntimeError)


def _to_float(x: object, what: str) -> float:
    """A finite float from a float, int, Fraction or a string such as "1/3" or "0.1"."""
    if isinstance(x, bool):
        raise InputError(f"{what}: {x!r} is not a number")
    try:
        v = float(Fraction(x)) if isinstance(x, str) else float(x)
    except (TypeError, ValueError, ZeroDivisionError, OverflowError):
        raise InputError(f"{what}: {x!r} is not a number") from None
    if not math.isfinite(v):
        raise InputError(f"{what}: {x!r} is not a finite number")
    return v


def _cross(a, b) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


# ------------------------------------------------------------------------------ polygon


@dataclass(frozen=True)
class FloatEdge:
    """Edge ``label`` from r_0i = ``start``: unit direction t, inward unit normal n, length L.

    Example:
        >>> from exactgrasp.floating.facade import float_polygon
        >>> e = float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]).edge(1)
        >>> e.label, e.length, e.t.tolist(), e.n.tolist()
        (1, 5.0, [0.0, -1.0], [1.0, 0.0])
    """

    label: int
    start: np.ndarray
    end: np.ndarray
    length: float
    t: np.ndarray
    n: np.ndarray


@dataclass(frozen=True)
class FloatPolygon:
    """The polygon in floats: vertices, edges, orientation (the facade's :class:`Polygon`).

    Example:
        >>> from exactgrasp.floating.facade import float_polygon
        >>> p = float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> p.orientation, p.area, len(p.edges), p.edge(2).length
        (1, 42.5, 4, 11.0)
    """

    vertices: tuple[tuple[float, float], ...]
    edges: tuple[FloatEdge, ...]
    orientation: int
    area: float

    def edge(self, label: int) -> FloatEdge:
        """The edge labelled ``label`` (1-based, as in the paper)."""
        return self.edges[label - 1]


def float_polygon(vertices: Sequence[Sequence[object]]) -> FloatPolygon:
    """Edges of the polygon in the order given (edge i from vertex i to vertex i+1, eq. 9).

    Args:
        vertices: at least three [x, y] pairs (floats, ints, Fractions or strings such as
            "1/3"), in either orientation.

    Returns:
        The :class:`FloatPolygon` with its edges, orientation (1 counter-clockwise, -1
        clockwise) and area.

    Raises:
        InputError: fewer than three vertices, a vertex that is not a pair of finite numbers,
            zero area or an edge of zero length.

    Example:
        >>> p = float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> p.vertices[0], p.orientation, p.area
        ((2.0, 7.0), 1, 42.5)
    """
    if not isinstance(vertices, (list, tuple)) or len(vertices) < 3:
        raise InputError("polygon: a polygon needs at least 3 vertices")
    pts = []
    for i, v in enumerate(vertices, 1):
        if not isinstance(v, (list, tuple)) or len(v) != 2:
            raise InputError(f"polygon: vertex {i} must be a pair [x, y]")
        pts.append(np.array([_to_float(v[0], f"vertex {i}, x"), _to_float(v[1], f"vertex {i}, y")]))
    N = len(pts)
    twice_area = sum(_cross(pts[i], pts[(i + 1) % N]) for i in range(N))
    if not twice_area:
        raise InputError("polygon: zero area")
    orient = 1 if twice_area > 0 else -1
    edges = []
    for i in range(N):
        a, b = pts[i], pts[(i + 1) % N]
        d = b - a
        L = float(np.hypot(d[0], d[1]))
        if not L:
            raise InputError(f"polygon: edge {i + 1} has zero length")
        t = d / L
        n = np.array([-t[1], t[0]]) if orient > 0 else np.array([t[1], -t[0]])
        edges.append(FloatEdge(i + 1, a, b, L, t, n))
    return FloatPolygon(tuple((float(p[0]), float(p[1])) for p in pts), tuple(edges), orient,
                        abs(twice_area) / 2)


# ------------------------------------------------------------------------------ cones, rays


@dataclass(frozen=True)
class FloatColumn:
    """Unit cone edge e_ic of edge ``edge`` (eq. 1): (n -/+ mu t) / sqrt(1 + mu^2).

    Example:
        >>> from exactgrasp.floating.facade import float_columns, float_polygon
        >>> col = float_columns([float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]).edge(1)], [0.5])[0]
        >>> col.name, col.e.round(6).tolist()
        ('k11', [0.894427, 0.447214])
    """

    edge: int
    c: int
    e: np.ndarray

    @property
    def name(self) -> str:
        """The column's name k_ic, e.g. "k12" for edge 1, c = 2."""
        return f"k{self.edge}{self.c}"


def float_columns(edges: Sequence[FloatEdge], mus: Sequence[float]) -> list[FloatColumn]:
    """Columns of E1 (eq. 5), finger by finger; a frictionless edge gives only its normal.

    Args:
        edges: the candidate's edges (:class:`FloatEdge`), one per finger.
        mus: one friction coefficient per edge of the polygon, indexed by edge label - 1.

    Returns:
        The :class:`FloatColumn` list: e_i1, e_i2 for each edge in turn (eq. 1), or its
        normal alone when its mu is 0.

    Example:
        >>> from exactgrasp.floating.facade import float_polygon
        >>> p = float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> [c.name for c in float_columns([p.edge(1), p.edge(2)], [0.5, 0, 0.5, 0.5])]
        ['k11', 'k12', 'k21']
    """
    cols = []
    for e in edges:
        mu = mus[e.label - 1]
        if mu == 0:
            cols.append(FloatColumn(e.label, 1, e.n.copy()))
            continue
        s = math.sqrt(1 + mu * mu)
        cols.append(FloatColumn(e.label, 1, (e.n - mu * e.t) / s))
        cols.append(FloatColumn(e.label, 2, (e.n + mu * e.t) / s))
    return cols


def float_span_vectors(E1: np.ndarray, tol: float) -> list[tuple[tuple[int, ...], np.ndarray]]:
    """Extreme rays of {k >= 0 : E1 k = 0} as (support, unit k), by supports of size 2 and 3.

    A support S is kept when E1_S has a one-dimensional null space (singular values above tol
    count as rank) spanned by a vector whose entries all exceed tol in absolute value and share
    one sign. Order: support size, then support (the exact path's canonical order).

    Args:
        E1: the 2 x m matrix of unit cone edges (eq. 5), one column per :class:`FloatColumn`.
        tol: the absolute tolerance for rank and for the sign of entries.

    Returns:
        (support, k) pairs: the column indices of the support and the unit span vector h_1j.

    Example:
        >>> import numpy as np
        >>> E1 = np.array([[1.0, -1.0, 0.0], [0.0, 0.0, 1.0]])
        >>> [(S, k.round(6).tolist()) for S, k in float_span_vectors(E1, 1e-9)]
        [((0, 1), [0.707107, 0.707107, 0.0])]
    """
    ncols = E1.shape[1]
    out = []
    for size in (2, 3):
        for S in itertools.combinations(range(ncols), size):
            sub = E1[:, S]
            _, sv, vt = np.linalg.svd(sub)
            rank = int(np.sum(sv > tol))
            if size - rank != 1:
                continue
            v = vt[-1]
            if np.all(v < 0):
                v = -v
            if not np.all(v > tol):
                continue
            k = np.zeros(ncols)
            k[list(S)] = v
            out.append((S, k / np.linalg.norm(k)))
    return out


# ------------------------------------------------------------------------------ hyperplanes


@dataclass(frozen=True)
class FloatHyperplane:
    """P_j = {l : normal . l + offset = 0}, normal = A h_1j and offset = b h_1j (eqs. 13-19).

    Example:
        >>> from exactgrasp.floating.facade import float_analyze_candidate, float_polygon
        >>> c = float_analyze_candidate(float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]), [0.5] * 4, (1, 2, 4), 1e-9)
        >>> h = c.hyperplanes[0]
        >>> h.label, h.normal.round(6).tolist(), round(h.offset, 6)
        (1, [0.0, 0.632456, 0.632456], -5.375872)
    """

    label: int
    normal: np.ndarray
    offset: float

    def unit_form(self) -> tuple[tuple[float, ...], float]:
        """(unit normal, offset) as eqs. (58)-(61)."""
        nrm = float(np.linalg.norm(self.normal))
        return tuple(float(x) / nrm for x in self.normal), self.offset / nrm


def _hyperplane(label: int, edges: Sequence[FloatEdge], cols: Sequence[FloatColumn],
                k: np.ndarray) -> FloatHyperplane:
    A = np.zeros((len(edges), len(cols)))
    b = np.zeros(len(cols))
    for i, e in enumerate(edges):
        for c, col in enumerate(cols):
            if col.edge == e.label:
                A[i, c] = _cross(e.t, col.e)
                b[c] = _cross(e.start, col.e)
    return FloatHyperplane(label, A @ k, float(b @ k))


# ------------------------------------------------------------------------------ pieces


@dataclass
class FloatPiece(PieceLabel):
    """V^side_qr in floats: {l : a_j . l + b_j >= 0} with unit a_j (P_q, P_r, then the box).

    ``dimension`` is -1 when empty; ``radius`` and ``center_l`` are the canonical largest
    inscribed ball (0.0 and None unless full-dimensional); ``volume`` 0.0 unless
    full-dimensional.

    Example:
        >>> from exactgrasp.floating.facade import float_analyze_candidate, float_polygon
        >>> c = float_analyze_candidate(float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]), [0.5] * 4, (1, 2, 4), 1e-9)
        >>> p = c.stable
        >>> p.key, p.dimension, round(p.radius, 6), [round(x, 6) for x in p.center_l]
        ((1, 2, 2), 3, 1.767767, [2.5, 3.0, 3.0])
    """

    q: int
    r: int
    side: int
    a: np.ndarray
    b: np.ndarray
    vertices_l: tuple[tuple[float, ...], ...]
    dimension: int
    volume: float = 0.0
    radius: float = 0.0
    center_l: tuple[float, ...] | None = None

    @property
    def empty(self) -> bool:
        """Whether the piece has no point (``dimension`` -1)."""
        return self.dimension < 0

    @property
    def full_dimensional(self) -> bool:
        """Whether the piece has the dimension of the arc-length space (one per finger)."""
        return self.dimension == self.a.shape[1]


def _lp(a: np.ndarray, b: np.ndarray, fixed: dict[int, float]):
    """max t s.t. a_j.l + b_j >= t (free j), a_j.l + b_j >= fixed[j]; HiGHS. (t, l, duals, free).

    A fixed row j sits at distance fixed[j] from every optimal centre of the previous stage,
    and the feasible set is that stage's optimal set, so ">=" here is the "=" of balls.py.
    """
    J, n = a.shape
    free = [j for j in range(J) if j not in fixed]
    idx = sorted(fixed)
    cost = np.zeros(n + 1)
    cost[n] = -1.0
    A_ub = np.vstack([np.hstack([-a[free], np.ones((len(free), 1))]),
                      np.hstack([-a[idx], np.zeros((len(idx), 1))])])
    b_ub = np.concatenate([b[free], np.array([b[j] - fixed[j] for j in idx])])
    res = linprog(cost, A_ub=A_ub, b_ub=b_ub, bounds=[(None, None)] * (n + 1), method="highs")
    if res.status != 0:
        return None
    return float(-res.fun), res.x[:n], -res.ineqlin.marginals[:len(free)], free


def _canonical_ball(a: np.ndarray, b: np.ndarray, tol: float):
    """(radius, centre) by the lexicographic max-min stages (module docstring), or None."""
    n = a.shape[1]
    first = _lp(a, b, {})
    if first is None:
        return None
    radius, x, duals, free = first
    if radius <= tol:
        return radius, None
    fixed: dict[int, float] = {}
    t = radius
    while True:
        for j, y in zip(free, duals):
            if y > tol:
                fixed[j] = t
        if len(fixed) == a.shape[0] or np.linalg.matrix_rank(a[sorted(fixed)], tol=tol) == n:
            return radius, x
        nxt = _lp(a, b, fixed)
        if nxt is None:  # rounding made the optimal face infeasible: keep the last centre
            return radius, x
        t, x, duals, free = nxt
        if not np.any(duals > tol):
            return radius, x


def _merge(points: Sequence[np.ndarray], tol: float) -> list[np.ndarray]:
    """Points within tol (max-norm) of an earlier one are dropped."""
    out: list[np.ndarray] = []
    for x in points:
        if not any(np.max(np.abs(x - p)) <= tol for p in out):
            out.append(np.asarray(x, dtype=float))
    return out


def _sorted(points: Sequence[np.ndarray]) -> tuple[tuple[float, ...], ...]:
    return tuple(sorted(tuple(float(x) for x in p) for p in points))


def _vertices(a: np.ndarray, b: np.ndarray, tol: float) -> list[np.ndarray]:
    """Vertices of {a l + b >= 0}: n-subsets of rows with smallest singular value above tol
    whose solution violates no row by more than tol; points within tol (max-norm) merged."""
    J, n = a.shape
    pts: list[np.ndarray] = []
    for S in itertools.combinations(range(J), n):
        M = a[list(S)]
        if np.linalg.svd(M, compute_uv=False)[-1] <= tol:
            continue
        try:
            x = np.linalg.solve(M, -b[list(S)])
        except np.linalg.LinAlgError:
            continue
        if np.min(a @ x + b) < -tol:
            continue
        pts.append(x)
    return _merge(pts, tol)


def _affine_rank(pts: Sequence[np.ndarray], tol: float) -> int:
    if not pts:
        return -1
    if len(pts) == 1:
        return 0
    D = np.array([p - pts[0] for p in pts[1:]])
    return int(np.sum(np.linalg.svd(D, compute_uv=False) > tol))


def _facet_rows(a: np.ndarray, b: np.ndarray, pts: Sequence[np.ndarray], tol: float) -> list[int]:
    """Rows whose tight vertices (within tol) span a facet (affine rank n - 1): the irredundant
    H-representation up to repeated rows (repeats do not move the canonical centre)."""
    n = a.shape[1]
    eps = max(tol, 64 * np.finfo(float).eps)  # no tighter than the rounding of the vertices
    out = []
    for j in range(a.shape[0]):
        on = [p for p in pts if abs(float(a[j] @ p) + b[j])
              <= eps * max(1.0, abs(b[j]), float(np.abs(a[j]) @ np.abs(p)))]
        if len(on) >= n and _affine_rank(on, tol) == n - 1:
            out.append(j)
    return out


def _piece(hq: FloatHyperplane, hr: FloatHyperplane, side: int, lengths: Sequence[float],
           tol: float) -> FloatPiece:
    """V^1_qr = P_q^+ ∩ P_r^- ∩ box or V^2_qr = P_q^- ∩ P_r^+ ∩ box (eqs. 25-26)."""
    n = len(lengths)
    sq, sr = (1.0, -1.0) if side == 1 else (-1.0, 1.0)
    (nq, oq), (nr, orr) = hq.unit_form(), hr.unit_form()
    rows = [sq * np.array(nq), sr * np.array(nr)]
    offs = [sq * oq, sr * orr]
    for i, L in enumerate(lengths):
        e = np.zeros(n)
        e[i] = 1.0
        rows += [e, -e]
        offs += [0.0, L]
    a, b = np.array(rows), np.array(offs)
    first = _lp(a, b, {})
    if first is not None and first[0] > tol:
        try:
            # qhull: the vertices are the dual hull of the half-spaces around an interior point
            hs = HalfspaceIntersection(np.hstack([-a, -b[:, None]]), first[1])
            pts = _merge(list(hs.intersections), tol)
            volume = float(ConvexHull(np.array(pts)).volume)
        except (QhullError, ValueError, IndexError):
            pts, volume = _vertices(a, b, tol), 0.0
        # the canonical centre is defined on the irredundant H-representation (balls.py)
        facets = _facet_rows(a, b, pts, tol)
        if len(facets) <= n:  # a bounded piece has n + 1 facets at least: not resolved
            facets = list(range(a.shape[0]))
        ball = _canonical_ball(a[facets], b[facets], tol)
        if ball is not None and ball[1] is not None:
            radius, center = first[0], ball[1]  # the radius does not depend on redundant rows
            return FloatPiece(hq.label, hr.label, side, a, b, _sorted(pts), n, volume, radius,
                              tuple(float(x) for x in center))
    pts = _vertices(a, b, tol)
    dim = min(_affine_rank(pts, tol), n - 1)
    return FloatPiece(hq.label, hr.label, side, a, b, _sorted(pts), dim)


# ------------------------------------------------------------------------------ stable, analysis


def _choose(items: Sequence, radius, volume, key, tol: float):
    """Largest radius; radii within tol of it tie and go by volume (within tol tie), then key.

    Returns (chosen, number of items tied on radius).
    """
    if not items:
        return None, 0
    rmax = max(radius(x) for x in items)
    tied = [x for x in items if rmax - radius(x) <= tol]
    vmax = max(volume(x) for x in tied)
    tied2 = [x for x in tied if vmax - volume(x) <= tol]
    return min(tied2, key=key), len(tied)


@dataclass
class FloatCandidate(CandidateStructure):
    """One combination of edges and what the facade computed for it, in floats.

    Example:
        >>> from exactgrasp.floating.facade import float_analyze_candidate, float_polygon
        >>> c = float_analyze_candidate(float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]), [0.5] * 4, (1, 2, 4), 1e-9)
        >>> c.labels, c.supports, len(c.pieces), c.tie
        ((1, 2, 4), [(2, 4), (3, 5), (0, 2, 5), (1, 2, 5)], 12, False)
        >>> c.contact_points(), c.epsilon[0]
        ([(2.0, 4.5), (5.0, 2.0), (5.0, 7.0)], 'force closure')
    """

    edges: tuple[FloatEdge, ...]
    columns: list[FloatColumn]
    supports: list[tuple[int, ...]]
    rays: list[np.ndarray]
    hyperplanes: list[FloatHyperplane] = field(default_factory=list)
    pieces: list[FloatPiece] = field(default_factory=list)
    stable: FloatPiece | None = None
    tied: int = 0  # full-dimensional pieces whose radius is within tol of the stable radius
    #: (status, value) of the Ferrari–Canny epsilon at the stable centre (float_epsilon)
    epsilon: tuple[str, float] | None = None

    @property
    def tie(self) -> bool:
        return self.tied > 1

    def contact_points(self):
        """r_i = r_0i + l_i t_i at the stable centre (eq. 9); None without a Stable GFPR."""
        if self.stable is None:
            return None
        return [tuple(float(x) for x in e.start + l * e.t)
                for e, l in zip(self.edges, self.stable.center_l)]


@dataclass
class FloatAnalysis:
    """Every candidate of one polygon as the facade computed it, in floats.

    Example:
        >>> from exactgrasp.floating.facade import float_analyze
        >>> a = float_analyze([[2, 7], [2, 2], [13, 2], [8, 7]], "1/2", 2)
        >>> a.best.labels, [c.labels for c in a.ranking]
        ((2, 4), [(2, 4), (1, 3), (2, 3)])
    """

    polygon: FloatPolygon
    mus: tuple[float, ...]
    fingers: int
    tol: float
    candidates: list[FloatCandidate]

    @property
    def ranking(self) -> list[FloatCandidate]:
        """Candidates with a Stable GFPR: larger radius first (ties within tol by volume)."""
        rest = [c for c in self.candidates if c.stable is not None]
        out = []
        while rest:
            c, _ = _choose(rest, lambda c: c.stable.radius, lambda c: c.stable.volume,
                           lambda c: c.labels, self.tol)
            out.append(c)
            rest.remove(c)
        return out

    @property
    def best(self) -> FloatCandidate | None:
        """The first of :attr:`ranking`, or None when no candidate has a Stable GFPR."""
        have = [c for c in self.candidates if c.stable is not None]
        return _choose(have, lambda c: c.stable.radius, lambda c: c.stable.volume,
                       lambda c: c.labels, self.tol)[0]


def float_analyze_candidate(polygon: FloatPolygon, mus: Sequence[float], labels: Sequence[int],
                            tol: float) -> FloatCandidate:
    """Everything for one combination of edge labels, in floats.

    Span vectors (eqs. 4-8), hyperplanes (eqs. 13-21), pieces V^1_qr, V^2_qr (eqs. 25-26),
    the Stable GFPR (eq. 53) and the epsilon quality at its centre.

    Args:
        polygon: the polygon (:func:`float_polygon`).
        mus: one friction coefficient per edge of the polygon.
        labels: the candidate's edge labels, one per finger.
        tol: the one absolute tolerance (module docstring).

    Returns:
        The :class:`FloatCandidate`; without span vectors it has no hyperplanes or pieces.

    Example:
        >>> p = float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = float_analyze_candidate(p, [0.5] * 4, (1, 2, 4), 1e-9)
        >>> c.stable.key, round(c.stable.radius, 6)
        ((1, 2, 2), 1.767767)
    """
    edges = tuple(polygon.edge(i) for i in labels)
    cols = float_columns(edges, mus)
    E1 = np.array([[c.e[0] for c in cols], [c.e[1] for c in cols]])
    found = float_span_vectors(E1, tol)
    cand = FloatCandidate(edges, cols, [s for s, _ in found], [k for _, k in found])
    if not cand.rays:
        return cand
    cand.hyperplanes = [_hyperplane(j, edges, cols, k) for j, k in enumerate(cand.rays, 1)]
    lengths = [e.length for e in edges]
    H = cand.hyperplanes
    cand.pieces = [_piece(H[i], H[j], side, lengths, tol)
                   for i in range(len(H)) for j in range(i + 1, len(H)) for side in (1, 2)]
    full = [p for p in cand.pieces if p.full_dimensional]
    cand.stable, cand.tied = _choose(full, lambda p: p.radius, lambda p: p.volume,
                                     lambda p: p.key, tol)
    if cand.stable is not None:
        cand.epsilon = float_epsilon(float_wrenches(polygon, mus, labels, cand.stable.center_l),
                                     tol)
    return cand


def float_analyze(vertices: Sequence[Sequence[object]], mu: object, fingers: int,
                  edges: Sequence[int] | None = None, tol: float = 1e-9) -> FloatAnalysis:
    """The whole pipeline in floats on every combination of ``fingers`` edges (or ``edges``).

    ``mu`` is one friction coefficient or a list with one per edge; ``tol`` is the one
    absolute tolerance (module docstring).

    Args:
        vertices: the polygon's [x, y] vertices (:func:`float_polygon`).
        mu: one friction coefficient for every edge, or a list with one per edge (numbers or
            strings such as "1/2").
        fingers: how many edges each candidate combines.
        edges: only this combination of edge labels, if given.
        tol: the absolute tolerance, not negative.

    Returns:
        The :class:`FloatAnalysis` of every candidate.

    Raises:
        InputError: a bad polygon, ``mu`` of the wrong length or negative, ``tol`` negative
            or not a number, or ``fingers`` / ``edges`` that name no valid combination.

    Example:
        >>> a = float_analyze([[2, 7], [2, 2], [13, 2], [8, 7]], "1/2", 3, edges=[1, 2, 4])
        >>> [c.labels for c in a.candidates], round(a.best.stable.radius, 6)
        ([(1, 2, 4)], 1.767767)
    """
    tol = _to_float(tol, "tol")
    if tol < 0:
        raise InputError(f"tol: {tol} is negative")
    poly = float_polygon(vertices)
    N = len(poly.edges)
    if isinstance(mu, (list, tuple)):
        if len(mu) != N:
            raise InputError(f"mu: need one value per edge ({N}), got {len(mu)}")
        mus = tuple(_to_float(m, f"mu, edge {i}") for i, m in enumerate(mu, 1))
    else:
        mus = (_to_float(mu, "mu"),) * N
    if any(m < 0 for m in mus):
        raise InputError("mu: a friction coefficient is negative")
    combos = edge_combinations(N, fingers, edges)
    cands = [float_analyze_candidate(poly, mus, c, tol) for c in combos]
    return FloatAnalysis(poly, mus, fingers, tol, cands)


# ------------------------------------------------------------------------------ epsilon


def float_centroid(polygon: FloatPolygon) -> np.ndarray:
    """The area centroid (shoelace formula): the torque reference of epsilon.

    Args:
        polygon: the polygon (:func:`float_polygon`).

    Returns:
        The centroid as a numpy array [x, y].

    Example:
        >>> from exactgrasp.floating.facade import float_polygon
        >>> float_centroid(float_polygon([[0, 0], [2, 0], [2, 2], [0, 2]])).tolist()
        [1.0, 1.0]
    """
    v = np.array(polygon.vertices)
    w = np.roll(v, -1, axis=0)
    k = v[:, 0] * w[:, 1] - w[:, 0] * v[:, 1]
    return np.array([((v[:, 0] + w[:, 0]) * k).sum(), ((v[:, 1] + w[:, 1]) * k).sum()]) / (
        3 * k.sum())


def float_torque_scale(polygon: FloatPolygon, scale: object = "radius") -> float:
    """rho: "radius" (the largest distance from the centroid to a vertex, GraspIt!'s maxRadius)
    or a positive number (Dex-Net's torque_scaling is 1/rho).

    Args:
        polygon: the polygon (:func:`float_polygon`).
        scale: "radius" or a positive number (or a string such as "1/2").

    Returns:
        rho, the length that divides torques in :func:`float_wrenches`.

    Raises:
        InputError: ``scale`` is not "radius" and not a positive number.

    Example:
        >>> from exactgrasp.floating.facade import float_polygon
        >>> square = float_polygon([[0, 0], [2, 0], [2, 2], [0, 2]])
        >>> round(float_torque_scale(square), 6), float_torque_scale(square, "1/2")
        (1.414214, 0.5)
    """
    if scale == "radius":
        c = float_centroid(polygon)
        return float(max(math.hypot(x - c[0], y - c[1]) for x, y in polygon.vertices))
    rho = _to_float(scale, "torque scale")
    if rho <= 0:
        raise InputError(f"torque scale: {rho} is not positive")
    return rho


def float_wrenches(polygon: FloatPolygon, mus: Sequence[float], labels: Sequence[int],
                   l: Sequence[float], scale: object = "radius") -> np.ndarray:
    """The primitive wrenches (e_ic, (r_i - c) x e_ic / rho), one row per unit cone edge, for
    fingers at arc lengths l (eq. 9).

    Args:
        polygon: the polygon (:func:`float_polygon`).
        mus: one friction coefficient per edge of the polygon.
        labels: the candidate's edge labels, one per finger.
        l: one arc length per finger.
        scale: the torque scale (:func:`float_torque_scale`).

    Returns:
        A numpy array with one row (f_x, f_y, torque) per unit cone edge.

    Raises:
        InputError: a bad ``scale``.

    Example:
        >>> from exactgrasp.floating.facade import float_polygon
        >>> p = float_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> float_wrenches(p, [0.5] * 4, (1, 2, 4), [2.5, 3.0, 3.0]).shape
        (6, 3)
    """
    edges = tuple(polygon.edge(i) for i in labels)
    c = float_centroid(polygon)
    rho = float_torque_scale(polygon, scale)
    pos = {e.label: e.start + li * e.t for e, li in zip(edges, l)}
    rows = []
    for col in float_columns(edges, mus):
        arm = pos[col.edge] - c
        rows.append([col.e[0], col.e[1], _cross(arm, col.e) / rho])
    return np.array(rows)


def float_epsilon(wrenches: np.ndarray, tol: float) -> tuple[str, float]:
    """(status, epsilon) of conv(wrenches) with scipy's qhull, as GraspIt! and Dex-Net do it:
    each facet's equation n . x + d <= 0 (n unit, outward) puts the origin at distance -d; the
    grasp is force closure when the smallest -d exceeds ``tol``. A hull qhull cannot build
    (coplanar wrenches) is "flat"; -d within ``tol`` of 0 is "boundary".

    Args:
        wrenches: the primitive wrenches, one per row (:func:`float_wrenches`).
        tol: the absolute tolerance on the distance.

    Returns:
        ("force closure", epsilon) or ("boundary" | "outside" | "flat", 0.0).

    Example:
        >>> import numpy as np
        >>> cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
        >>> float_epsilon(cube, 1e-9), float_epsilon(cube + 1.0, 1e-9)
        (('force closure', 1.0), ('boundary', 0.0))
    """
    try:
        hull = ConvexHull(wrenches)
    except (QhullError, ValueError):
        return "flat", 0.0
    eps = float(np.min(-hull.equations[:, 3]))
    if eps > tol:
        return "force closure", eps
    if eps >= -tol:
        return "boundary", 0.0
    return "outside", 0.0


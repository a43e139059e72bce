"""Polygons and their edges (paper section 3.1, eq. 9).

Edge i (1-based, as in the paper) runs from vertex i to vertex i+1 in the order given; the last
edge closes the polygon. With d_i = r_0(i+1) - r_0i (rational), the unit direction is
t_i = d_i / L_i with L_i = sqrt(d_i . d_i), and the inward unit normal n_i is d_i rotated by
+90 degrees (counter-clockwise polygon) or -90 degrees (clockwise), divided by L_i. The vertex
order is never changed, so edge labels always match the user's input.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
import math
from fractions import Fraction
from typing import Sequence

from exactgrasp.errors import DegenerateError, InputError, InputTypeError, shown
from exactgrasp.core.limits import DEFAULT_LIMITS, MAX_VERTICES, Limits
from exactgrasp.core.linalg import cross
from exactgrasp.core.numbers import Radical, exact, sqrt

__all__ = ["Edge", "Polygon", "make_polygon", "area_centroid", "first_conflict",
           "first_conflict_quadratic", "MAX_VERTICES"]

# MAX_VERTICES (limits.py) is the default of Limits.max_vertices.

Vec = tuple[Fraction, Fraction]


@dataclass(frozen=True)
class Edge:
    """Edge ``label`` from ``start`` (r_0i) to ``end``.

    ``d`` = end - start = L_i t_i and ``inward`` = L_i n_i are rational; ``length2`` = L_i^2.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import make_polygon
        >>> e = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]).edge(3)
        >>> str(e.length), [str(x) for x in e.n], e.point(Fraction(1, 2))
        ('5*sqrt(2)', ['-sqrt(2)/2', '-sqrt(2)/2'], (Fraction(21, 2), Fraction(9, 2)))
    """

    label: int
    start: Vec
    end: Vec
    d: Vec
    inward: Vec
    length2: Fraction

    @property
    def length(self) -> Radical:
        """L_i, exact (e.g. 5*sqrt(2))."""
        return sqrt(self.length2)

    @property
    def t(self) -> tuple[Radical, Radical]:
        """Unit direction t_i (eq. 9)."""
        L = self.length
        return (self.d[0] / L, self.d[1] / L)

    @property
    def n(self) -> tuple[Radical, Radical]:
        """Inward unit normal n_i."""
        L = self.length
        return (self.inward[0] / L, self.inward[1] / L)

    def point(self, s) -> tuple:
        """r_0i + s d_i: the point at fraction s of the edge (s = l_i / L_i)."""
        return (self.start[0] + s * self.d[0], self.start[1] + s * self.d[1])


@dataclass(frozen=True)
class Polygon:
    """A simple polygon with nonzero area; build it with :func:`make_polygon`.

    Example:
        >>> from exactgrasp import make_polygon
        >>> poly = make_polygon([[0, 0], [0, 1], [1, 0]])   # clockwise
        >>> poly.orientation, poly.area, poly.edges[1].length2
        (-1, Fraction(1, 2), Fraction(2, 1))
    """

    vertices: tuple[Vec, ...]
    edges: tuple[Edge, ...]
    orientation: int  # +1 counter-clockwise, -1 clockwise
    area: Fraction

    def edge(self, label: int) -> Edge:
        return self.edges[label - 1]

    # Polygon-wide quantities, computed once per polygon (cached in the instance, so a worker
    # process gets them with the polygon): every candidate's epsilon uses them, and computing
    # them per candidate made its cost grow with the number of vertices.
    @functools.cached_property
    def centroid(self) -> Vec:
        """The area centroid (shoelace formula), exact: epsilon's torque reference c."""
        return area_centroid(self.vertices)

    @functools.cached_property
    def radius(self) -> Radical:
        """The largest distance from the centroid to a vertex, exact (GraspIt!'s maxRadius,
        epsilon's default torque scale)."""
        cx, cy = self.centroid
        return sqrt(max((x - cx) ** 2 + (y - cy) ** 2 for x, y in self.vertices))


def area_centroid(vs: Sequence[Vec]) -> Vec:
    """The area centroid of the closed polygon through ``vs`` (shoelace formula), exact.

    Args:
        vs: the vertices (x, y) of a polygon with nonzero area, in either orientation.

    Returns:
        The centroid (c_x, c_y) as Fractions.

    Example:
        >>> from exactgrasp.core.polygon import area_centroid
        >>> area_centroid([(2, 7), (2, 2), (13, 2), (8, 7)])
        (Fraction(325, 51), Fraction(217, 51))
    """
    vs = tuple(vs)
    ks = [(x0 * y1 - x1 * y0, x0 + x1, y0 + y1)
          for (x0, y0), (x1, y1) in zip(vs, vs[1:] + vs[:1])]
    a6 = 3 * _tree_sum([k for k, _, _ in ks])
    return (_tree_sum([k * sx for k, sx, _ in ks]) / a6,
            _tree_sum([k * sy for k, _, sy in ks]) / a6)


def _tree_sum(values: list[Fraction]) -> Fraction:
    """The exact sum, added in pairs (a balanced tree): adding n fractions one by one to a
    running total whose denominator keeps growing costs about n times the final size; in
    pairs, about log n times (a polygon of thousands of vertices with distinct denominators).
    """
    if not values:
        return Fraction(0)
    while len(values) > 1:
        values = [values[i] + values[i + 1] if i + 1 < len(values) else values[i]
                  for i in range(0, len(values), 2)]
    return Fraction(values[0])


def _orient(a: Vec, b: Vec, c: Vec) -> int:
    v = cross((b[0] - a[0], b[1] - a[1]), (c[0] - a[0], c[1] - a[1]))
    return (v > 0) - (v < 0)


def _on_segment(a: Vec, b: Vec, p: Vec) -> bool:
    return (min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def _segments_meet(a: Vec, b: Vec, c: Vec, d: Vec) -> bool:
    o1, o2, o3, o4 = _orient(a, b, c), _orient(a, b, d), _orient(c, d, a), _orient(c, d, b)
    if o1 != o2 and o3 != o4 and 0 not in (o1, o2, o3, o4):
        return True
    return ((o1 == 0 and _on_segment(a, b, c)) or (o2 == 0 and _on_segment(a, b, d))
            or (o3 == 0 and _on_segment(c, d, a)) or (o4 == 0 and _on_segment(c, d, b)))


def make_polygon(vertices: Sequence[Sequence[object]], *, limits: Limits = DEFAULT_LIMITS,
                 source: str = "polygon") -> Polygon:
    """Validate exact vertices and build the :class:`Polygon`.

    Edge i runs from vertex i to vertex i+1 (labels 1..n, as given); clockwise and
    counter-clockwise both work. Collinear consecutive edges pointing the same way are allowed.

    Args:
        vertices: at least 3 points ``[x, y]``, each coordinate an exact number (numbers.exact:
            an int, a Fraction or text; a float is refused).
        limits: at most ``limits.max_vertices`` vertices, each coordinate within the number
            limits.
        source: what the polygon is called in error messages.

    Returns:
        The frozen Polygon, with its edges, orientation and area.

    Raises:
        InputError: fewer than 3 vertices or more than ``limits.max_vertices``, or a
            non-numeric or float coordinate, or one beyond the number limits.
        DegenerateError: a repeated vertex (a zero-length edge), a self-intersection (an edge
            folding back on its neighbour included) or zero area; the message names the vertex
            or the edges.

    Example:
        >>> from exactgrasp import make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> poly.area, [e.label for e in poly.edges]
        (Fraction(85, 2), [1, 2, 3, 4])
        >>> make_polygon([[0, 0], [1, 1], [1, 0], [0, 1]])  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        exactgrasp.errors.DegenerateError: polygon: edges 1 and 3 intersect; ...
    """
    if not isinstance(limits, Limits):
        raise InputTypeError(f"limits: {shown(limits)} is not a Limits")
    if not isinstance(source, str):
        raise InputTypeError(f"source: {shown(source)} is not a string")
    if not isinstance(vertices, (list, tuple)):
        raise InputError(f"{source}: 'vertices' must be a list of [x, y] pairs")
    N = len(vertices)
    if N < 3:
        raise InputError(f"{source}: a polygon needs at least 3 vertices, got {N}")
    if N > limits.max_vertices:
        raise InputError(f"{source}: {N} vertices exceed the limit of {limits.max_vertices} "
                         f"(raise it with --max-vertices)")
    pts: list[Vec] = []
    for i, v in enumerate(vertices, 1):
        if not isinstance(v, (list, tuple)) or len(v) != 2:
            raise InputError(f"{source}: vertex {i} must be a pair [x, y], got {shown(v)}")
        pts.append((exact(v[0], f"{source}: vertex {i}, x", limits=limits),
                    exact(v[1], f"{source}: vertex {i}, y", limits=limits)))
    for i in range(N):
        j = (i + 1) % N
        if pts[i] == pts[j]:
            raise DegenerateError(f"{source}: edge {i + 1} has zero length "
                                  f"(vertex {i + 1} repeats as vertex {j + 1})")
    seen: dict[Vec, int] = {}
    for i, p in enumerate(pts, 1):
        if p in seen:
            raise DegenerateError(f"{source}: vertex {i} repeats vertex {seen[p]} "
                                  f"({_fmt(p)}); the polygon touches itself")
        seen[p] = i
    # Checked before the edge pairs: every such polygon also folds back somewhere, but "zero
    # area" is the clearer message (a simple polygon never has zero area).
    if all(_orient(pts[0], pts[1], p) == 0 for p in pts[2:]):
        raise DegenerateError(f"{source}: the polygon has zero area (all {N} vertices lie on "
                              f"one line)")
    twice_area = _tree_sum([cross(pts[i], pts[(i + 1) % N]) for i in range(N)])
    segs = [(pts[i], pts[(i + 1) % N]) for i in range(N)]
    found = first_conflict(segs)
    if found is not None:
        raise DegenerateError(f"{source}: {_conflict(segs, *found)}")
    if twice_area == 0:
        raise DegenerateError(f"{source}: the polygon has zero area")
    orientation = 1 if twice_area > 0 else -1
    edges = []
    for i in range(N):
        a, b = segs[i]
        d = (b[0] - a[0], b[1] - a[1])
        inward = (-d[1], d[0]) if orientation > 0 else (d[1], -d[0])
        edges.append(Edge(i + 1, a, b, d, inward, d[0] * d[0] + d[1] * d[1]))
    return Polygon(tuple(pts), tuple(edges), orientation, abs(twice_area) / 2)


def _dot_sub(p: Vec, o: Vec, q: Vec) -> Fraction:
    # (p - o) . (q - o): positive when p and q lie on the same side of o
    return (p[0] - o[0]) * (q[0] - o[0]) + (p[1] - o[1]) * (q[1] - o[1])


def _conflict(segs: Sequence[tuple[Vec, Vec]], i: int, j: int) -> str | None:
    """Why edges i < j (0-based) make the closed polyline not simple, or None: neighbours
    (which share one vertex) may not overlap beyond it; other edges may not meet at all.
    The vertices are distinct (checked before)."""
    N = len(segs)
    a, b = segs[i]
    c, d = segs[j]
    if j == i + 1 or (i == 0 and j == N - 1):
        shared, other_i, other_j = (b, a, d) if j == i + 1 else (a, b, c)
        if _orient(other_i, shared, other_j) == 0 and _dot_sub(other_i, shared, other_j) > 0:
            return (f"edges {i + 1} and {j + 1} fold back on each other at vertex "
                    f"{_fmt(shared)}")
        return None
    if _segments_meet(a, b, c, d):
        return f"edges {i + 1} and {j + 1} intersect; the polygon must be simple"
    return None


def first_conflict_quadratic(segs: Sequence[tuple[Vec, Vec]],
                             rows: int | None = None) -> tuple[int, int] | None:
    """The first pair of edges (i < j, 0-based, in that order) in conflict (_conflict), every
    pair compared: O(n^2). Only the first ``rows`` values of i when given.

    Args:
        segs: the edges of the closed polyline, each a pair (start, end) of exact points.
        rows: when given, only i < rows is tried.

    Returns:
        The pair (i, j), or None when no pair conflicts.

    Example:
        >>> from exactgrasp.core.polygon import first_conflict_quadratic
        >>> bow = [(0, 0), (1, 1), (1, 0), (0, 1)]          # a bow tie: edges 0 and 2 cross
        >>> first_conflict_quadratic(list(zip(bow, bow[1:] + bow[:1])))
        (0, 2)
    """
    N = len(segs)
    for i in range(N if rows is None else min(rows, N)):
        for j in range(i + 1, N):
            if _conflict(segs, i, j) is not None:
                return i, j
    return None


#: Pairs of edges compared one by one to name the first conflicting pair in label order once
#: the sweep has found one (so small polygons get the same message as by comparing every
#: pair); beyond it the sweep's own pair is named.
NAME_BUDGET = 50_000


def first_conflict(segs: Sequence[tuple[Vec, Vec]]) -> tuple[int, int] | None:
    """A pair of edges (i < j, 0-based) in conflict (_conflict), or None when the closed
    polyline is simple: a Shamos-Hoey sweep, O(n log n) exact predicates. The pair is the
    first in label order (as :func:`first_conflict_quadratic` finds) when that takes at most
    NAME_BUDGET comparisons, else the first pair the sweep meets.

    Args:
        segs: the edges of the closed polyline, each a pair (start, end) of exact points.

    Returns:
        The pair (i, j), or None when the polyline is simple.

    Example:
        >>> from exactgrasp.core.polygon import first_conflict
        >>> bow = [(0, 0), (1, 1), (1, 0), (0, 1)]
        >>> square = [(0, 0), (1, 0), (1, 1), (0, 1)]
        >>> [first_conflict(list(zip(v, v[1:] + v[:1]))) for v in (bow, square)]
        [(0, 2), None]
    """

    segs = _integral(segs)
    found = _sweep(segs)
    if found is None:
        return None
    i = min(found)
    if i * len(segs) <= NAME_BUDGET:
        return first_conflict_quadratic(segs, i + 1)
    return found


def _integral(segs: Sequence[tuple[Vec, Vec]]) -> Sequence[tuple[Vec, Vec]]:
    """The edges with every coordinate times the common denominator D of them all, as Python
    integers, when D is at most 2^256 (else the edges as given). Every predicate of the sweep
    is a sign of a form homogeneous in the coordinates, so the positive factor D changes no
    answer, and integer arithmetic is several times faster than Fractions."""
    D = 1
    for a, _ in segs:
        for x in a:
            D = math.lcm(D, Fraction(x).denominator)
            if D > 1 << 256:
                return segs
    if D == 1 and all(type(x) is int for a, _ in segs for x in a):
        return segs
    return [tuple(tuple(int(Fraction(x) * D) for x in v) for v in seg) for seg in segs]


def _sweep(segs: Sequence[tuple[Vec, Vec]]) -> tuple[int, int] | None:
    """Shamos-Hoey: sweep the points in (x, y) order, keep the edges that cross the sweep
    line ordered from below; a conflicting pair is adjacent in that order at some event
    before (or at) the leftmost conflict point, so checking each pair that becomes adjacent
    finds one. At one point, edges ending there leave before edges starting there enter (a
    vertex's two edges touch legitimately). Exact rationals throughout."""
    ends = [(min(a, b), max(a, b)) for a, b in segs]
    events = sorted([(lo, 1, k) for k, (lo, _) in enumerate(ends)]
                    + [(hi, 0, k) for k, (_, hi) in enumerate(ends)])
    status: list[int] = []

    def check(k: int, m: int):
        pair = (min(k, m), max(k, m))
        return pair if _conflict(segs, *pair) is not None else None

    for p, enter, k in events:
        if enter:
            pos = _position(ends, status, k, p)
            status.insert(pos, k)
            for m in status[max(0, pos - 1):pos] + status[pos + 1:pos + 2]:
                if (hit := check(k, m)) is not None:
                    return hit
        else:
            pos = status.index(k)
            del status[pos]
            if 0 < pos < len(status) and (hit := check(status[pos - 1], status[pos])):
                return hit
    return None


def _position(ends, status: list[int], k: int, p: Vec) -> int:
    """Where edge k (entering at its left end p) goes in the sweep order: after every edge
    below p, or through p with a smaller slope (binary search)."""
    lo, hi = 0, len(status)
    while lo < hi:
        mid = (lo + hi) // 2
        if _below(ends[status[mid]], ends[k], p):
            lo = mid + 1
        else:
            hi = mid
    return lo


def _below(t: tuple[Vec, Vec], s: tuple[Vec, Vec], p: Vec) -> bool:
    """Whether edge t lies below edge s (which starts at p) on the sweep line through p: t's
    height at x = p_x (a vertical t: p_y clamped to it) below p_y, or equal and t's slope
    smaller (vertical: the largest)."""
    (tx0, ty0), (tx1, ty1) = t
    if tx0 == tx1:
        y = min(max(p[1], ty0), ty1)
        if y != p[1]:
            return y < p[1]
    else:
        # the sign of t's height at x = p_x less p_y, times tx1 - tx0 > 0: no division, so
        # integer coordinates stay integers
        h = (ty0 - p[1]) * (tx1 - tx0) + (p[0] - tx0) * (ty1 - ty0)
        if h != 0:
            return h < 0
    (sx0, sy0), (sx1, sy1) = s
    # slopes compared without division: dy_t / dx_t < dy_s / dx_s, dx >= 0 (0: vertical)
    dxt, dyt, dxs, dys = tx1 - tx0, ty1 - ty0, sx1 - sx0, sy1 - sy0
    if dxt == 0 or dxs == 0:
        return dxt != 0 and dxs == 0
    return dyt * dxs < dys * dxt


def _fmt(p: Vec) -> str:
    return f"({p[0]}, {p[1]})"

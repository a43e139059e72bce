"""Hypothesis strategies for random exact geometry: rational polygons (convex and not), friction
coefficients, grasp candidates, and random pieces built straight from random hyperplanes.

Everything drawn is exact (ints and Fractions). Orderings used to *build* inputs are decided
exactly (cross products), so a drawn polygon is what the strategy says it is.
"""

from __future__ import annotations

import functools
import itertools
import math
from fractions import Fraction

from hypothesis import assume
from hypothesis import strategies as st

from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.errors import DegenerateError
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.polygon import make_polygon
from exactgrasp.core.regions import make_piece

__all__ = ["cross", "convex_hull", "is_convex", "convex_polygons", "star_polygons", "polygons",
           "MUS", "mus", "candidates", "lengths2_st", "hyperplane_pairs", "random_pieces"]

#: friction coefficients used by the random instances (0 gives one cone column per edge)
MUS = [Fraction(0), Fraction(1, 4), Fraction(1, 3), Fraction(1, 2), Fraction(3, 4), Fraction(1)]


def cross(o, a, b) -> Fraction:
    """(a - o) x (b - o), exact."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_hull(points):
    """Strictly convex hull (no collinear vertices), counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def is_convex(vertices) -> bool:
    """No reflex vertex (turns all of one sign or zero)."""
    n = len(vertices)
    turns = {(c > 0) - (c < 0) for c in (cross(vertices[i - 1], vertices[i], vertices[(i + 1) % n])
                                         for i in range(n))}
    return not ({1, -1} <= turns)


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
def convex_polygons(draw, min_vertices: int = 3, max_vertices: int = 7):
    pts = draw(st.lists(st.tuples(_coord, _coord), min_size=min_vertices, max_size=12,
                        unique=True))
    hull = convex_hull(pts)
    assume(min_vertices <= len(hull) <= max_vertices)
    return draw(_orient_and_rotate(hull))


# primitive integer directions, sorted once by angle (exactly: half-plane, then cross product)
def _angle_sorted(vs):
    def cmp(a, b):
        ha = 0 if (a[1] > 0 or (a[1] == 0 and a[0] > 0)) else 1
        hb = 0 if (b[1] > 0 or (b[1] == 0 and b[0] > 0)) else 1
        if ha != hb:
            return ha - hb
        c = a[0] * b[1] - a[1] * b[0]
        return -1 if c > 0 else (1 if c < 0 else 0)
    return sorted(vs, key=functools.cmp_to_key(cmp))


_DIRS = _angle_sorted([(x, y) for x in range(-3, 4) for y in range(-3, 4)
                       if (x, y) != (0, 0) and math.gcd(x, y) == 1])


@st.composite
def star_polygons(draw, min_vertices: int = 4, max_vertices: int = 8):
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


def polygons(convex: bool | None = None, min_vertices: int = 3, max_vertices: int = 7):
    """Convex (True), non-convex (False) or either (None) rational polygons, as vertex lists."""
    if convex is True:
        return convex_polygons(min_vertices, max_vertices)
    if convex is False:
        return star_polygons(max(min_vertices, 4), max(max_vertices, 4))
    return st.one_of(convex_polygons(min_vertices, max_vertices),
                     star_polygons(max(min_vertices, 4), max(max_vertices, 4)))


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
    verts = draw(polygons(convex, max(3, fingers), max_vertices))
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


# -- independent reference computations (floats, lrs, sympy), shared by the tests ------------
# They rebuild each piece from its two hyperplanes and the box, not from Piece.constraints.

@functools.lru_cache(maxsize=None)
def paper_object():
    """The exact analysis of the paper's object, 3 fingers, all candidates (computed once)."""
    from exactgrasp.outputs.paper import paper_analysis
    return paper_analysis()


def paper_candidate(labels):
    return next(c for c in paper_object().candidates if c.labels == tuple(labels))


def halfspaces_s(hq: Hyperplane, hr: Hyperplane, side: int):
    """Rows (c, c0) meaning c . s + c0 >= 0 of V^side_qr, rebuilt from eqs. (25)-(26), (38)."""
    sq, sr = (1, -1) if side == 1 else (-1, 1)
    rows = [(tuple(sq * x for x in hq.c), sq * hq.c0), (tuple(sr * x for x in hr.c), sr * hr.c0)]
    n = len(hq.c)
    for i in range(n):
        e = tuple(Fraction(int(j == i)) for j in range(n))
        rows.append((e, Fraction(0)))
        rows.append((tuple(-x for x in e), Fraction(1)))
    return rows


def halfspaces_l_float(hq: Hyperplane, hr: Hyperplane, side: int):
    """The same piece as A l <= b in arc length (floats), with the row norms |A_j|."""
    import numpy as np
    L = np.sqrt([float(x) for x in hq.lengths2])
    A, b = [], []
    for c, c0 in halfspaces_s(hq, hr, side):
        a = np.array([float(x) for x in c]) / L  # c . s = (c / L) . l
        A.append(-a)
        b.append(float(c0))
    return np.array(A), np.array(b)


def chebyshev_float(hq: Hyperplane, hr: Hyperplane, side: int):
    """Largest inscribed ball in l-coordinates by scipy's LP: (radius, centre) or None."""
    import numpy as np
    from scipy.optimize import linprog
    A, b = halfspaces_l_float(hq, hr, side)
    nrm = np.linalg.norm(A, axis=1)
    n = A.shape[1]
    res = linprog(np.r_[np.zeros(n), -1.0], A_ub=np.c_[A, nrm], b_ub=b,
                  bounds=[(None, None)] * n + [(None, None)], method="highs")
    if res.status != 0:
        return None
    return float(res.x[-1]), res.x[:n]


def lexicographic_centre_float(hq: Hyperplane, hr: Hyperplane, side: int, tol: float = 1e-7,
                               rows=None):
    """The lexicographic max-min centre (balls.py) recomputed with scipy LPs, in l-coordinates,
    over the constraints ``rows`` (indices in the order of halfspaces_l_float; the piece's
    irredundant ones, ``Piece.facets``, for the canonical centre; default all).

    Stage k: maximise t subject to the fixed rows at their distances and the free rows at
    distance >= t; a free row is fixed at t_k when its distance cannot exceed t_k on the optimal
    set (one LP per row). Returns (list of stage radii, centre).
    """
    import numpy as np
    from scipy.optimize import linprog
    A, b = halfspaces_l_float(hq, hr, side)
    if rows is not None:
        A, b = A[list(rows)], b[list(rows)]
    nrm = np.linalg.norm(A, axis=1)
    J, n = A.shape
    fixed: dict[int, float] = {}
    radii = []
    while True:
        free = [j for j in range(J) if j not in fixed]
        A_eq = [np.r_[A[j] / nrm[j], 0.0] for j in fixed] or None
        b_eq = [b[j] / nrm[j] - fixed[j] for j in fixed] or None
        A_ub = np.array([np.r_[A[j] / nrm[j], 1.0] for j in free])
        b_ub = np.array([b[j] / nrm[j] for j in free])
        res = linprog(np.r_[np.zeros(n), -1.0], A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq,
                      bounds=[(None, None)] * (n + 1), method="highs")
        assert res.status == 0, res.message
        t = float(res.x[-1])
        radii.append(t)
        # rows that cannot move away from t on the optimal set {free distances >= t}
        A2 = np.array([A[j] / nrm[j] for j in free])
        b2 = np.array([b[j] / nrm[j] - t + tol * 0.01 for j in free])
        Ae = np.array([A[j] / nrm[j] for j in fixed]) if fixed else None
        be = np.array([b[j] / nrm[j] - fixed[j] for j in fixed]) if fixed else None
        newly = []
        for k, j in enumerate(free):
            # maximise the distance of row j: (b_j - A_j l)/|A_j|
            r = linprog(A[j] / nrm[j], A_ub=A2, b_ub=b2, A_eq=Ae, b_eq=be,
                        bounds=[(None, None)] * n, method="highs")
            assert r.status == 0, r.message
            if b[j] / nrm[j] - r.fun <= t + tol:
                newly.append(j)
        assert newly
        for j in newly:
            fixed[j] = t
        M = np.array([A[j] / nrm[j] for j in fixed])
        if np.linalg.matrix_rank(M, tol=1e-9) == n:
            x, *_ = np.linalg.lstsq(M, np.array([b[j] / nrm[j] - fixed[j] for j in fixed]),
                                    rcond=None)
            return radii, x


def lrs_available() -> bool:
    import shutil
    return shutil.which("lrs") is not None


def _run_lrs(text: str) -> str:
    import subprocess
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".ine", delete=False) as f:
        f.write(text)
        path = f.name
    try:
        out = subprocess.run(["lrs", path], capture_output=True, text=True, timeout=60, check=True)
    finally:
        import os
        os.unlink(path)
    return out.stdout


def _lrs_num(tok: str) -> Fraction:
    return Fraction(tok)


def lrs_h_input(rows) -> str:
    """lrs H-representation: each row "b a_1 ... a_n" means b + a . x >= 0."""
    n = len(rows[0][0])
    body = "\n".join(" ".join(str(v) for v in (c0,) + tuple(c)) for c, c0 in rows)
    return f"piece\nH-representation\nbegin\n{len(rows)} {n + 1} rational\n{body}\nend\n"


def _last_block(out: str) -> list[str]:
    """The data lines of the last begin ... end block. lrs 7.1 uses 64-bit arithmetic first and,
    on overflow, restarts in 128 bits (then GMP), printing the header again: the last block is
    the complete one. Comment lines start with '*'."""
    body = out.rsplit("begin", 1)[1].split("end", 1)[0]
    return [ln for ln in body.strip().splitlines() if ln.strip() and not ln.startswith("*")]


def lrs_vertices(rows):
    """Vertices of {c . s + c0 >= 0} by lrs (exact), sorted; asserts there are no rays."""
    out = _run_lrs(lrs_h_input(rows))
    verts = []
    for line in _last_block(out.split("V-representation", 1)[1]):
        tok = line.split()
        assert tok[0] == "1", f"lrs reported a ray or line: {line}"
        verts.append(tuple(_lrs_num(t) for t in tok[1:]))
    return sorted(set(verts))


def lrs_v_volume(verts) -> Fraction:
    """lrs's exact volume of conv(verts): V-representation ("1 x_1 ... x_n" rows) + 'volume'."""
    n = len(verts[0])
    body = "\n".join("1 " + " ".join(str(x) for x in v) for v in verts)
    out = _run_lrs(f"piece\nV-representation\nbegin\n{len(verts)} {n + 1} rational\n{body}\n"
                   f"end\nvolume\n")
    vol = [line for line in out.splitlines() if line.startswith("*Volume=")]
    assert vol, out
    return Fraction(vol[-1].split("=", 1)[1].strip())  # the last run's (see _last_block)


def lrs_misprint(lrs_value: Fraction, exact: Fraction) -> bool:
    """True when lrs's printed value is ``exact`` with zeros dropped from its digits. lrslib 7.1
    (Debian's 0.71b) prints a number of its 128-bit mode as 10^18-digit chunks without their
    leading zeros: 16077716049085255800 came out as 1677716049085255800."""
    def dropped(a: int, b: int) -> bool:
        sa, sb = str(a), str(b)
        if len(sa) >= len(sb) or sb.replace("0", "") != sa.replace("0", ""):
            return False
        it = iter(sb)
        return all(ch in it for ch in sa)  # sa is a subsequence of sb
    n_ok = lrs_value.numerator == exact.numerator or dropped(lrs_value.numerator, exact.numerator)
    d_ok = lrs_value.denominator == exact.denominator or dropped(lrs_value.denominator,
                                                                exact.denominator)
    return lrs_value != exact and n_ok and d_ok


def lrs_volume(rows) -> Fraction:
    """Exact volume of the H-polytope {c . s + c0 >= 0}: lrs H -> V, then lrs's volume."""
    return lrs_v_volume(lrs_vertices(rows))

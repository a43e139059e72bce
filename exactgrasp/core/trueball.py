"""The largest ball of the true GFPR (not only of one piece), certified exactly.

The GFPR of a candidate with m >= 2 boundary hyperplanes (eq. 31) is

    GFPR = box \\ (C+ ∪ C-),   C+ = {l : g_j(l) > 0 for all j},   C- = {l : g_j(l) < 0 for all j},

because l ∈ GFPR  <=>  l ∈ box and min_j g_j(l) <= 0 <= max_j g_j(l)  (regions.py), and the
negation of "min_j g_j <= 0" is "g_j > 0 for all j". C+ and C- are open convex polyhedra; when
nonempty their closures are K+ = {g_j >= 0 all j} and K- = {g_j <= 0 all j}.

Certificate (exact). A closed ball B(c, r), r >= 0, lies in the GFPR iff
  (i)   B ⊂ box: r <= l_i and r <= L_i - l_i for every i, and
  (ii)  C+ is empty or dist(c, K+) >= r, and
  (iii) C- is empty or dist(c, K-) >= r,
since a closed ball misses an open convex set C iff the distance from its centre to cl C is
>= r. The squared distance to K is the convex QP  min |x - c|^2, x ∈ K,  solved exactly in the
rational s-coordinates (l_i = L_i s_i, so |x - c|^2 = sum_i L_i^2 (x_i - c_i)^2 with M =
diag(L_i^2)): for an active set S the candidate is x = c + M^-1 G_S^T mu with
(G_S M^-1 G_S^T) mu = -(G_S c + g0_S); it is the nearest point iff mu >= 0 and x ∈ K (KKT,
checked exactly). Whether C± is empty is an exact LP (cddlib.cdd_lp_feasible).

Lower bound: the better of the largest piece ball (balls.py, exact) and a ball found by a float
local search (successive linearisation from many starts) whose rational centre and rational
radius are then certified by (i)-(iii).

Upper bound (rigorous). Let LB be the lower bound and R* the true largest radius. A centre of a
ball of radius > LB satisfies LB/L_i < s_i < 1 - LB/L_i; cover that box of centres by cells Z
(boxes in s with exact corners, bisected best-first: the cell with the largest bound is split
next, up to ``max_cells``). On Z the radius function r(c) = min(box_k(c), d+(c), d-(c)) has
affine box_k and convex d± = dist(., K±). For any two of these functions phi, psi and any
t ∈ [0, 1], t*phi + (1-t)*psi is convex and >= r, so its maximum over Z, attained at a corner,
bounds r on Z. Corner values are exact (box functions, distances to a facet) or exact rational
upper bounds (distances to lower-dimensional faces of K±), and t is computed exactly. Hence
R* <= max(LB, max over cells of the cell bounds); when every cell bound is <= LB exactly, the
lower bound is the true maximum (so for the paper's object the largest piece ball is proved to
be the largest GFPR ball). The floats only choose which cells to split and which (phi, psi, t)
to use; any choice gives a valid bound. A bound that differs from LB is rounded up to a
multiple of 1e-12 for readability.
"""

from __future__ import annotations

import heapq
import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.cddlib import cdd_lp_feasible
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.linalg import solve
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import Piece

__all__ = ["Obstacle", "Projection", "BallCertificate", "TrueBall", "obstacles", "project",
           "certify_ball", "ball_in_piece", "true_ball", "sqrt_lower", "sqrt_upper",
           "candidate_true_ball"]

#: Resolution of the rational square-root bounds (1/2^40 ~ 1e-12).
SQRT_DENOMINATOR = 2 ** 40
#: Largest denominator of a searched centre (s-coordinates) before certification.
CENTER_DENOMINATOR = 10 ** 6
#: Default relative gap below which a cell of the upper-bound search is not split.
REL_TOL = Fraction(1, 10 ** 9)
#: Default largest number of cells evaluated by the upper-bound search.
MAX_CELLS = 3000


# --------------------------------------------------------------------------- exact geometry

@dataclass(frozen=True)
class Obstacle:
    """K = {s : c_j . s + c0_j >= 0, j = 1..m}: the closure of C+ (sign +1) or C- (sign -1).

    ``nonempty`` says whether the open set C itself is nonempty (if not, it constrains
    nothing). ``nu2`` are the squared l-norms of the row normals, sum_i c_ji^2 / L_i^2.
    """

    sign: int
    c: tuple[tuple[Fraction, ...], ...]
    c0: tuple[Fraction, ...]
    nu2: tuple[Fraction, ...]
    nonempty: bool

    def value(self, j: int, s: Sequence):
        v = self.c0[j]
        for ci, si in zip(self.c[j], s):
            if ci:
                v = v + ci * si
        return v

    def contains(self, s: Sequence) -> bool:
        return all(self.value(j, s) >= 0 for j in range(len(self.c0)))


def _open_nonempty(c: Sequence[Sequence[Fraction]], c0: Sequence[Fraction]) -> bool:
    """Is {s : c_j . s + c0_j > 0 for all j} nonempty?  Exact.

    Homogenise (s = y / tau, tau > 0): the strict system is scale invariant, so it is solvable
    iff {(tau, y) : c_j . y + c0_j tau >= 1, tau >= 1} is nonempty (an exact LP).
    """
    n = len(c[0])
    rows = [[Fraction(-1), c0j] + list(cj) for cj, c0j in zip(c, c0)]
    rows.append([Fraction(-1), Fraction(1)] + [Fraction(0)] * n)
    return cdd_lp_feasible(rows)


def obstacles(hyperplanes: Sequence[Hyperplane]) -> tuple[Obstacle, Obstacle]:
    """K+ = {g_j >= 0 all j} and K- = {g_j <= 0 all j} in s-coordinates, with emptiness of C±."""
    out = []
    for sign in (1, -1):
        c = tuple(tuple(sign * x for x in h.c) for h in hyperplanes)
        c0 = tuple(sign * h.c0 for h in hyperplanes)
        nu2 = tuple(h.norm2_l for h in hyperplanes)
        out.append(Obstacle(sign, c, c0, nu2, _open_nonempty(c, c0)))
    return out[0], out[1]


@dataclass(frozen=True)
class Projection:
    """The nearest point ``point`` of K to a point v (s-coordinates, metric diag(L_i^2)).

    ``active`` rows are tight with multipliers ``multipliers`` >= 0 (the KKT certificate);
    ``dist2`` = |point - v|^2 in arc length, exact.
    """

    point: tuple
    active: tuple[int, ...]
    multipliers: tuple
    dist2: object


def _candidate(K: Obstacle, L2: Sequence[Fraction], v: Sequence, S: Sequence[int]):
    """x = v + M^-1 G_S^T mu on the flat {rows S tight}; (x, mu, dist2) or None if singular."""
    n = len(L2)
    if not S:
        return tuple(v), (), Fraction(0)
    G = [K.c[j] for j in S]
    gram = [[sum((a[i] * b[i] / L2[i] for i in range(n)), Fraction(0)) for b in G] for a in G]
    rhs = [-K.value(j, v) for j in S]
    mu = solve(gram, rhs)
    if mu is None:
        return None
    x = tuple(v[i] + sum((mu[k] * G[k][i] for k in range(len(S))), Fraction(0)) / L2[i]
              for i in range(n))
    d2 = Fraction(0)
    for i in range(n):
        d2 = d2 + L2[i] * (x[i] - v[i]) * (x[i] - v[i])
    return x, tuple(mu), d2


def project(K: Obstacle, L2: Sequence[Fraction], v: Sequence,
            guess: Sequence[int] | None = None) -> Projection:
    """The exact nearest point of K to v (KKT verified); ``guess`` is an active set to try first.

    v may have Fraction or Radical coordinates. Raises AssertionError if K is empty (the
    obstacles used here are nonempty whenever this is called).
    """
    if K.contains(v):
        return Projection(tuple(v), (), (), Fraction(0))
    n = len(L2)
    m = len(K.c0)
    tried = set()
    order = []
    if guess is not None:
        order.append(tuple(sorted(guess)))
    for k in range(1, n + 1):
        order.extend(itertools.combinations(range(m), k))
    for S in order:
        if S in tried:
            continue
        tried.add(S)
        cand = _candidate(K, L2, v, S)
        if cand is None:
            continue
        x, mu, d2 = cand
        if all(u >= 0 for u in mu) and K.contains(x):
            return Projection(x, S, mu, d2)
    raise AssertionError("no KKT point found: the obstacle is empty")


def _rational_above(x) -> Fraction:
    """A rational q >= x (x a Fraction or Radical), within about 1e-15 relative."""
    if not isinstance(x, Radical) or x.is_rational():
        return Fraction(x) if not isinstance(x, Radical) else x.as_fraction()
    q = Fraction(float(x)) * (1 + Fraction(1, 10 ** 12)) + Fraction(1, 10 ** 30)
    while q < x:
        q = 2 * q + 1
    return q


def _round_up(x, D: int = 10 ** 12) -> Fraction:
    """The smallest multiple of 1/D that is >= x (exact), for a readable upper bound."""
    q = Fraction(math.floor(float(x) * D), D)
    while q < x:
        q += Fraction(1, D)
    while q - Fraction(1, D) >= x:
        q -= Fraction(1, D)
    return q


def sqrt_lower(q, D: int = SQRT_DENOMINATOR) -> Fraction:
    """A rational a/D <= sqrt(q) (q >= 0 rational), within 1/D."""
    q = Fraction(q)
    N = (q.numerator * D * D) // q.denominator
    return Fraction(math.isqrt(N), D)


def sqrt_upper(q, D: int = SQRT_DENOMINATOR) -> Fraction:
    """A rational a/D >= sqrt(q) (q >= 0 rational), within 1/D."""
    q = Fraction(q)
    N = -((-q.numerator * D * D) // q.denominator)
    a = math.isqrt(N)
    if a * a < N:
        a += 1
    return Fraction(a, D)


@dataclass(frozen=True)
class BallCertificate:
    """Why B(center, radius) ⊂ GFPR (or not): exact squared distances in arc length.

    ``box2`` are the squared distances to the faces l_1 = 0, l_1 = L_1, l_2 = 0, ...;
    ``plus`` / ``minus`` the projections onto K+ / K- (None when C+ / C- is empty).
    """

    radius: object
    box2: tuple
    plus: Projection | None
    minus: Projection | None
    inside: bool


def certify_ball(hyperplanes: Sequence[Hyperplane], center_s: Sequence, radius,
                 obst: tuple[Obstacle, Obstacle] | None = None,
                 guesses: tuple | None = None) -> BallCertificate:
    """Exact test of B(center, radius) ⊂ GFPR by (i)-(iii) of the module docstring."""
    L2 = hyperplanes[0].lengths2
    Kp, Km = obst if obst is not None else obstacles(hyperplanes)
    r = radius
    r2 = r * r
    ok = r >= 0
    box2 = []
    for si, L2i in zip(center_s, L2):
        for side in (si, 1 - si):
            box2.append(L2i * side * side)
            ok = ok and side >= 0 and L2i * side * side >= r2
    projs = []
    for K, g in zip((Kp, Km), guesses or (None, None)):
        if not K.nonempty:
            projs.append(None)
            continue
        p = project(K, L2, center_s, g)
        projs.append(p)
        ok = ok and p.dist2 >= r2
    return BallCertificate(r, tuple(box2), projs[0], projs[1], bool(ok))


def ball_in_piece(piece: Piece, center_s: Sequence, radius) -> bool:
    """Exact test of B(center, radius) ⊂ piece: every constraint has slack >= nu * radius."""
    if piece.empty:
        return False
    return all(con.slack(center_s) >= con.nu * radius for con in piece.constraints)


# --------------------------------------------------------------------------- float guesses

class _FloatModel:
    """Float copies of the box and K± in arc length, for proposing (never deciding)."""

    def __init__(self, hyperplanes: Sequence[Hyperplane], obst: tuple[Obstacle, Obstacle]):
        import numpy as np

        self.np = np
        L2 = hyperplanes[0].lengths2
        self.n = len(L2)
        self.L = np.array([math.sqrt(float(x)) for x in L2])
        self.K = []
        for K in obst:
            if not K.nonempty:
                self.K.append(None)
                continue
            A = np.array([[float(ci) / Li for ci, Li in zip(row, self.L)] for row in K.c])
            b = np.array([float(x) for x in K.c0])
            self.K.append(self._projector(A, b))

    def _projector(self, A, b):
        np = self.np
        groups = []
        m = len(b)
        for k in range(1, self.n + 1):
            sets, AS_, bS_, Gi_ = [], [], [], []
            for S in itertools.combinations(range(m), k):
                AS = A[list(S)]
                G = AS @ AS.T
                if np.linalg.matrix_rank(G) < k:
                    continue
                sets.append(S)
                AS_.append(AS)
                bS_.append(b[list(S)])
                Gi_.append(np.linalg.inv(G))
            if sets:
                groups.append((sets, np.array(AS_), np.array(bS_), np.array(Gi_)))
        return A, b, groups

    def dist(self, which: int, X):
        """Distances of the rows of X (arc length) to K+ (0) or K- (1), nearest points, sets."""
        np = self.np
        A, b, groups = self.K[which]
        X = np.atleast_2d(np.asarray(X, dtype=float))
        N = len(X)
        best = np.full(N, np.inf)
        bestp = np.array(X)
        bestS: list = [()] * N
        tol = 1e-9 * (1 + np.abs(b).max())
        for sets, AS, bS, Gi in groups:
            # lam[p, s] = -Gi[s] (AS[s] x_p + bS[s]);  P[p, s] = x_p + AS[s]^T lam[p, s]
            res = np.einsum("pn,skn->psk", X, AS) + bS[None, :, :]
            lam = -np.einsum("sjk,psk->psj", Gi, res)
            P = X[:, None, :] + np.einsum("psk,skn->psn", lam, AS)
            ok = (lam >= -1e-12).all(axis=2) & ((np.einsum("psn,mn->psm", P, A) + b) >= -tol).all(axis=2)
            d = np.linalg.norm(P - X[:, None, :], axis=2)
            d = np.where(ok, d, np.inf)
            j = d.argmin(axis=1)
            dj = d[np.arange(N), j]
            better = dj < best
            best = np.where(better, dj, best)
            bestp[better] = P[np.arange(N), j][better]
            for i in np.nonzero(better)[0]:
                bestS[i] = sets[j[i]]
        inside = ((X @ A.T + b) >= 0).all(axis=1)
        best[inside] = 0
        bestp[inside] = X[inside]
        for i in np.nonzero(inside)[0]:
            bestS[i] = ()
        return best, bestp, bestS

    def radius(self, X):
        np = self.np
        X = np.atleast_2d(X)
        r = np.minimum(X.min(axis=1), (self.L - X).min(axis=1))
        for w in (0, 1):
            if self.K[w] is not None:
                r = np.minimum(r, self.dist(w, X)[0])
        return r

    def _lp_max_ball(self, A_ub, b_ub):
        """max x[-1] s.t. A_ub x <= b_ub (tiny, bounded): best feasible basic solution."""
        np = self.np
        k = A_ub.shape[1]
        best, arg = -np.inf, None
        combos = np.array(list(itertools.combinations(range(len(b_ub)), k)))
        M = A_ub[combos]
        rhs = b_ub[combos]
        det = np.linalg.det(M)
        good = np.abs(det) > 1e-12
        if not good.any():
            return None
        xs = np.linalg.solve(M[good], rhs[good][..., None])[..., 0]
        feas = ((xs @ A_ub.T) <= b_ub + 1e-9 * (1 + np.abs(b_ub).max())).all(axis=1)
        if not feas.any():
            return None
        xs = xs[feas]
        i = int(np.argmax(xs[:, -1]))
        return xs[i]

    def improve(self, c, iters: int = 100):
        """Successive linearisation: replace K± by the half-spaces supporting them at the
        nearest points and solve the largest-ball LP; each step keeps a ball inside the GFPR."""
        np = self.np
        n = self.n
        c = np.asarray(c, dtype=float)
        rc = float(self.radius(c)[0])
        base_A, base_b = [], []
        for i in range(n):
            e = np.zeros(n)
            e[i] = 1
            base_A.append(np.r_[-e, 1.0])
            base_b.append(0.0)
            base_A.append(np.r_[e, 1.0])
            base_b.append(self.L[i])
        for _ in range(iters):
            A_ub, b_ub = list(base_A), list(base_b)
            for w in (0, 1):
                if self.K[w] is None:
                    continue
                d, p, _ = self.dist(w, c)
                if d[0] <= 1e-12:
                    return c, rc
                u = (c - p[0]) / d[0]
                A_ub.append(np.r_[-u, 1.0])
                b_ub.append(float(-u @ p[0]))
            x = self._lp_max_ball(np.array(A_ub), np.array(b_ub))
            if x is None:
                break
            cn = x[:n]
            rn = float(self.radius(cn)[0])
            if rn <= rc * (1 + 1e-14) + 1e-15:
                break
            c, rc = cn, rn
        return c, rc

    def search(self, starts, grid: int = 6, top: int = 6, seed: int = 0):
        """Best centre found from the given starts plus the best points of a grid."""
        np = self.np
        axes = [np.linspace(0, L, grid + 2)[1:-1] for L in self.L]
        X = np.array(list(itertools.product(*axes)))
        rng = np.random.default_rng(seed)
        X = np.r_[X, rng.random((100, self.n)) * self.L]
        rv = self.radius(X)
        pts = [X[i] for i in np.argsort(-rv)[:top]] + [np.array(s, dtype=float) for s in starts]
        best = (-1.0, None)
        for s in pts:
            c, rc = self.improve(s)
            if rc > best[0]:
                best = (rc, c)
        return best


# --------------------------------------------------------------------------- upper bound

class _Corners:
    """Exact (or exact upper-bound) values of the bounding functions at rational corners.

    Function k: 2i -> L_i s_i, 2i+1 -> L_i (1 - s_i) (distances to the box faces), then
    2n -> d+(s), 2n+1 -> d-(s) (present only when C± is nonempty).
    """

    def __init__(self, L2, obst, fm):
        self.L2 = L2
        self.L = [sqrt(x) for x in L2]
        self.obst = obst
        self.fm = fm
        self.cache: dict = {}
        self.nu = {}

    def value(self, k: int, v: tuple):
        key = (k, v)
        if key in self.cache:
            return self.cache[key]
        n = len(self.L2)
        if k < 2 * n:
            i, side = divmod(k, 2)
            val = self.L[i] * (v[i] if side == 0 else 1 - v[i])
        else:
            w = k - 2 * n
            K = self.obst[w]
            fl = self.fm.np.array([float(L) * float(x) for L, x in zip(self.L, v)])
            _, _, S = self.fm.dist(w, fl)
            p = project(K, self.L2, v, S[0])
            if not p.active:
                val = Radical(0)
            elif len(p.active) == 1:
                j = p.active[0]
                if j not in self.nu:
                    self.nu[j] = sqrt(K.nu2[j])
                val = -K.value(j, v) / self.nu[j]   # = |g_j(v)| / nu_j: v violates row j
            else:
                val = sqrt_upper(_rational_above(p.dist2))
        self.cache[key] = val
        return val


def _float_cell_bound(np, Phi):
    """min over single rows and pairs of rows (with the best mixing) of the max over corners.

    Returns (bound, choice): choice ("one", a) or ("two", a, b, i, j) -- the mixing weight t is
    where the corner lines i and j cross.
    """
    K, V = Phi.shape
    single = Phi.max(axis=1)
    a = int(np.argmin(single))
    best, choice = float(single[a]), ("one", a)
    if V < 2 or K < 2:
        return best, choice
    pa, pb = np.triu_indices(K, 1)
    vi, vj = np.triu_indices(V, 1)
    X, Y = Phi[pa], Phi[pb]                       # P x V
    D = X - Y
    den = D[:, vi] - D[:, vj]                     # P x Q
    num = Y[:, vj] - Y[:, vi]
    with np.errstate(divide="ignore", invalid="ignore"):
        T = np.where(den != 0, num / np.where(den != 0, den, 1.0), -1.0)
    valid = (T > 0) & (T < 1)
    if not valid.any():
        return best, choice
    T = np.where(valid, T, 0.0)
    vals = (T[:, :, None] * X[:, None, :] + (1 - T[:, :, None]) * Y[:, None, :]).max(axis=2)
    vals = np.where(valid, vals, np.inf)
    p, q = np.unravel_index(int(np.argmin(vals)), vals.shape)
    if vals[p, q] < best:
        best, choice = float(vals[p, q]), ("two", int(pa[p]), int(pb[p]), int(vi[q]), int(vj[q]))
    return best, choice


def _exact_cell_bound(corners: _Corners, funcs, verts, choice):
    if choice[0] == "one":
        k = funcs[choice[1]]
        return max(corners.value(k, v) for v in verts)
    _, a, b, i, j = choice
    ka, kb = funcs[a], funcs[b]
    x = [corners.value(ka, v) for v in verts]
    y = [corners.value(kb, v) for v in verts]
    den = (x[i] - y[i]) - (x[j] - y[j])
    t = None
    if den != 0:
        t = (y[j] - y[i]) / den
        if not (0 <= t <= 1):
            t = None
    if t is None:  # fall back to the better end (a single function): still a valid bound
        return min(max(x), max(y))
    return max(t * xv + (1 - t) * yv for xv, yv in zip(x, y))


def _upper_bound(hyperplanes, obst, fm, LB, rel_tol, max_cells):
    """Rigorous upper bound on the largest GFPR radius (module docstring); (bound, cells)."""
    np = fm.np
    L2 = hyperplanes[0].lengths2
    n = len(L2)
    corners = _Corners(L2, obst, fm)
    funcs = list(range(2 * n)) + [2 * n + w for w in (0, 1) if obst[w].nonempty]
    # the box of centres {LB/L_i <= s_i <= 1 - LB/L_i}, exact (corners may be Radicals)
    lo = [Radical(LB) / L for L in corners.L]
    hi = [1 - a for a in lo]
    LBf = float(LB)
    stop = LBf * (1 + float(rel_tol)) + 1e-15

    def evaluate(clo, chi):
        verts = [tuple(p) for p in itertools.product(*zip(clo, chi))]
        V = np.array([[float(L) * float(x) for L, x in zip(corners.L, v)] for v in verts])
        rows = [V[:, i] if k % 2 == 0 else fm.L[i] - V[:, i]
                for i in range(n) for k in (0, 1)]
        for w in (0, 1):
            if obst[w].nonempty:
                rows.append(fm.dist(w, V)[0])
        fb, choice = _float_cell_bound(np, np.array(rows))
        return (-fb, next(tick), clo, chi, verts, choice)

    # best first: always split the cell with the largest (float) bound
    tick = itertools.count()
    heap = [evaluate(tuple(lo), tuple(hi))]
    cells = 1
    while heap and -heap[0][0] > stop and cells < max_cells:
        _, _, clo, chi, _, _ = heapq.heappop(heap)
        widths = [float(corners.L[i]) * float(chi[i] - clo[i]) for i in range(n)]
        k = int(np.argmax(widths))
        mid = (clo[k] + chi[k]) / 2
        h1 = list(chi)
        h1[k] = mid
        l2 = list(clo)
        l2[k] = mid
        heapq.heappush(heap, evaluate(clo, tuple(h1)))
        heapq.heappush(heap, evaluate(tuple(l2), chi))
        cells += 2
    leaves = [(item[4], item[5]) for item in heap]
    bound = LB
    for verts, choice in leaves:
        b = _exact_cell_bound(corners, funcs, verts, choice)
        if b > bound:
            bound = b
    return bound, cells


# --------------------------------------------------------------------------- the result

@dataclass(frozen=True)
class TrueBall:
    """The largest ball of the true GFPR of one candidate, with exact bounds.

    ``radius_lower`` is the radius of the ball B(center, radius_lower), proved inside the GFPR
    (``certificate``); the true largest radius lies in [radius_lower, radius_upper].
    ``in_single_piece``: that ball lies in one piece (``piece``, the first such (q, r, side));
    ``best_piece_radius`` is the paper's answer (eq. 53). ``source`` is "piece" when the ball is
    the largest piece ball, "search" when the search found a strictly larger one.
    """

    radius_lower: object
    radius_upper: object
    center_s: tuple
    center_l: tuple
    in_single_piece: bool
    piece: tuple[int, int, int] | None
    best_piece_radius: object
    source: str
    certificate: BallCertificate | None = None
    cells: int = 0
    float_search_radius: float = 0.0
    notes: list = field(default_factory=list)

    @property
    def exceeds_pieces(self) -> bool:
        """True when the GFPR provably holds a ball larger than every piece's ball."""
        return self.radius_lower > self.best_piece_radius


def _rational_center(fm, c_l) -> tuple[Fraction, ...]:
    out = []
    for x, L in zip(c_l, fm.L):
        s = Fraction(float(x) / float(L)).limit_denominator(CENTER_DENOMINATOR)
        out.append(min(max(s, Fraction(0)), Fraction(1)))
    return tuple(out)


def true_ball(hyperplanes: Sequence[Hyperplane], pieces: Sequence, *, rel_tol=REL_TOL,
              max_cells: int = MAX_CELLS, search: bool = True) -> TrueBall | None:
    """The certified largest ball of the GFPR of a candidate (None when the GFPR is empty).

    ``pieces`` are the candidate's PieceResults (stable.py: piece, ball). The result's
    radius_lower is certified exactly; radius_upper is a rigorous bound (module docstring).
    """
    if len(hyperplanes) < 2:
        return None
    nonempty = [p for p in pieces if not p.piece.empty]
    if not nonempty:
        return None
    L2 = hyperplanes[0].lengths2
    Ls = [sqrt(x) for x in L2]
    full = [p for p in pieces if p.ball is not None]
    if not full:
        # a finite union of lower-dimensional pieces holds no ball of positive radius
        p = nonempty[0].piece
        v = p.vertices_s[0]
        return TrueBall(Radical(0), Radical(0), tuple(v), tuple(L * x for L, x in zip(Ls, v)),
                        True, p.key, Radical(0), "piece")
    best = full[0]
    for p in full[1:]:
        if p.radius > best.radius:
            best = p
    obst = obstacles(hyperplanes)
    fm = _FloatModel(hyperplanes, obst)
    lb, center_s, source, piece_key, cert = best.radius, tuple(best.ball.center_s), "piece", \
        best.piece.key, None
    fr = 0.0
    if search:
        ranked = sorted(full, key=lambda p: -float(p.radius))[:8]
        starts = [[float(x) for x in p.ball.center_l] for p in ranked]
        fr, fc = fm.search(starts)
        if fc is not None and fr > float(lb) * (1 + 1e-12):
            cs = _rational_center(fm, fc)
            c2 = certify_ball(hyperplanes, cs, Fraction(0), obst)
            q = min(list(c2.box2) + [p.dist2 for p in (c2.plus, c2.minus) if p is not None])
            r = sqrt_lower(q, 10 ** 12)
            if r > lb:
                c3 = certify_ball(hyperplanes, cs, r, obst)
                if c3.inside:
                    lb, center_s, source, cert = r, cs, "search", c3
                    piece_key = None
    if cert is None:
        fl = [float(L) * float(x) for L, x in zip(Ls, center_s)]
        guesses = tuple(fm.dist(w, fl)[2][0] if fm.K[w] is not None else None for w in (0, 1))
        cert = certify_ball(hyperplanes, center_s, lb, obst, guesses)
    if not cert.inside:
        raise AssertionError("the reported ball failed its exact certificate")
    if source == "search":
        inside = [p.piece.key for p in full if ball_in_piece(p.piece, center_s, lb)]
        piece_key = inside[0] if inside else None
    ub, cells = _upper_bound(hyperplanes, obst, fm, lb, rel_tol, max_cells)
    if ub != lb:
        ub = _round_up(ub)
    center_l = tuple(L * x for L, x in zip(Ls, center_s))
    return TrueBall(lb, ub, tuple(center_s), center_l, piece_key is not None, piece_key,
                    best.radius, source, cert, cells, fr)


def candidate_true_ball(candidate, **kw) -> TrueBall | None:
    """:func:`true_ball` for an analysis.Candidate (with its pieces)."""
    if not candidate.graspable or not candidate.pieces:
        return None
    return true_ball(candidate.hyperplanes, candidate.pieces, **kw)

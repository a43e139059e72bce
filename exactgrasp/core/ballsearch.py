"""Float proposals for the largest GFPR ball (trueball.py): the one core module with numpy.

Nothing here decides anything. :class:`FloatModel` holds float copies of the box and of K± (the
closures of the sign regions C±, regions.SignRegion) in arc length and proposes

* a ball centre, by a local search (successive linearisation from many starts), whose rational
  centre and radius ballcert.certify_ball then accepts or rejects exactly;
* active sets of the projections onto K±, which ballcert.project tries first and verifies by
  KKT, exactly, falling back to every active set;
* for a cell of the upper-bound search, which bounding function (or which pair and which
  mixing weight) to evaluate exactly; any choice gives a valid bound, the float only makes it
  tight.

The search tolerances, all of them (below), are float slacks of these proposals: a tolerance
that is too loose or too tight makes a proposal worse, never a result wrong, because the exact
step after it checks or bounds whatever is proposed.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction
from typing import Sequence

import numpy as np

from exactgrasp.core.regions import SignRegion

__all__ = ["FloatModel", "FEASIBLE_TOL", "MULTIPLIER_TOL", "SINGULAR_TOL", "TOUCH_TOL",
           "GAIN_REL", "GAIN_ABS", "BETTER_REL", "REL_TOL", "STOP_ABS", "ABOVE_REL", "ABOVE_ABS",
           "CENTER_DENOMINATOR"]

# --------------------------------------------------------------------------- search tolerances

#: Relative slack (times 1 + the largest |offset|) of the float feasibility tests: a projected
#: point onto K± and a vertex of the largest-ball LP count as feasible within it. Too loose a
#: slack proposes a wrong active set or centre, which the exact KKT check or certificate rejects.
FEASIBLE_TOL = 1e-9
#: KKT multipliers >= -MULTIPLIER_TOL count as nonnegative in the float projection (an active
#: set proposed this way is re-checked with exact multipliers by ballcert.project).
MULTIPLIER_TOL = 1e-12
#: A basis of the largest-ball LP with |det| below this is skipped as singular (a skipped basis
#: only makes the proposed centre worse; the centre is certified exactly).
SINGULAR_TOL = 1e-12
#: The local search stops when the centre is within this distance of K± (a ball of radius 0:
#: nothing to linearise; the best ball so far is what gets certified).
TOUCH_TOL = 1e-12
#: A step of the local search must raise the radius by more than GAIN_REL relative plus
#: GAIN_ABS, else the search stops (it only ends a float iteration).
GAIN_REL = 1e-14
GAIN_ABS = 1e-15
#: The searched ball is certified only when its float radius beats the best piece ball by this
#: relative margin (below it the exact piece ball is kept; certifying would gain nothing).
BETTER_REL = 1e-12
#: Default relative gap (trueball.true_ball's rel_tol) and absolute slack of the
#: branch-and-bound's float stopping test: a cell whose float bound is within them of the lower
#: bound is not split. Every cell left is bounded exactly, so stopping early only loosens the
#: upper bound.
REL_TOL = Fraction(1, 10 ** 9)
STOP_ABS = 1e-15
#: The first guess of a rational above an exact value x: float(x) raised by this relative and
#: absolute margin (exact rationals); an exact loop then doubles it until it is >= x.
ABOVE_REL = Fraction(1, 10 ** 12)
ABOVE_ABS = Fraction(1, 10 ** 30)
#: Largest denominator of a searched centre (s-coordinates) before certification.
CENTER_DENOMINATOR = 10 ** 6


class FloatModel:
    """Float copies of the box and K± in arc length, for proposing (never deciding).

    Args:
        hyperplanes: a candidate's boundary hyperplanes (``Candidate.hyperplanes``).
        obst: (K+, K-), the closed sign regions from regions.sign_regions(hyperplanes).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.regions import sign_regions
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> hs = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)).hyperplanes
        >>> model = FloatModel(hs, sign_regions(hs))
        >>> round(float(model.radius([[2.5, 3.0, 3.0]])[0]), 6), model.active_set(1, [2.5, 3, 3])
        (1.767767, (1,))
    """

    def __init__(self, hyperplanes, obst: tuple[SignRegion, SignRegion]):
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
        """Per active-set size k, the sets S of k rows with an invertible Gram matrix, their
        rows, offsets and inverse Gram matrices (the projections onto the flats, vectorised)."""
        groups = []
        for k in range(1, self.n + 1):
            sets, AS_, bS_, Gi_ = [], [], [], []
            for S in itertools.combinations(range(len(b)), k):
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
        A, b, groups = self.K[which]
        X = np.atleast_2d(np.asarray(X, dtype=float))
        N = len(X)
        best = np.full(N, np.inf)
        bestp = np.array(X)
        bestS: list = [()] * N
        tol = FEASIBLE_TOL * (1 + np.abs(b).max())
        for sets, AS, bS, Gi in groups:
            # lam[p, s] = -Gi[s] (AS[s] x_p + bS[s]);  P[p, s] = x_p + AS[s]^T lam[p, s]
            res = np.einsum("pn,skn->psk", X, AS) + bS[None, :, :]
            lam = -np.einsum("sjk,psk->psj", Gi, res)
            P = X[:, None, :] + np.einsum("psk,skn->psn", lam, AS)
            ok = ((lam >= -MULTIPLIER_TOL).all(axis=2)
                  & ((np.einsum("psn,mn->psm", P, A) + b) >= -tol).all(axis=2))
            d = np.where(ok, np.linalg.norm(P - X[:, None, :], axis=2), np.inf)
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

    def active_set(self, which: int, x: Sequence[float]) -> tuple[int, ...] | None:
        """The proposed active set of the projection of x (arc length) onto K+ (0) or K- (1);
        None when C± is empty."""
        if self.K[which] is None:
            return None
        return self.dist(which, x)[2][0]

    def radius(self, X):
        X = np.atleast_2d(X)
        r = np.minimum(X.min(axis=1), (self.L - X).min(axis=1))
        for w in (0, 1):
            if self.K[w] is not None:
                r = np.minimum(r, self.dist(w, X)[0])
        return r

    @staticmethod
    def _lp_max_ball(A_ub, b_ub):
        """max x[-1] s.t. A_ub x <= b_ub (tiny, bounded): best feasible basic solution."""
        k = A_ub.shape[1]
        combos = np.array(list(itertools.combinations(range(len(b_ub)), k)))
        M = A_ub[combos]
        rhs = b_ub[combos]
        good = np.abs(np.linalg.det(M)) > SINGULAR_TOL
        if not good.any():
            return None
        xs = np.linalg.solve(M[good], rhs[good][..., None])[..., 0]
        feas = ((xs @ A_ub.T) <= b_ub + FEASIBLE_TOL * (1 + np.abs(b_ub).max())).all(axis=1)
        if not feas.any():
            return None
        xs = xs[feas]
        return xs[int(np.argmax(xs[:, -1]))]

    def _box_rows(self):
        """The box as rows of the largest-ball LP in (c, r): r - c_i <= 0, r + c_i <= L_i."""
        A, b = [], []
        for i in range(self.n):
            e = np.zeros(self.n)
            e[i] = 1
            A.append(np.r_[-e, 1.0])
            b.append(0.0)
            A.append(np.r_[e, 1.0])
            b.append(self.L[i])
        return A, b

    def improve(self, c, iters: int = 100):
        """Successive linearisation: replace K± by the half-spaces supporting them at the
        nearest points and solve the largest-ball LP; each step keeps a ball inside the GFPR."""
        c = np.asarray(c, dtype=float)
        rc = float(self.radius(c)[0])
        base_A, base_b = self._box_rows()
        for _ in range(iters):
            A_ub, b_ub = list(base_A), list(base_b)
            for w in (0, 1):
                if self.K[w] is None:
                    continue
                d, p, _ = self.dist(w, c)
                if d[0] <= TOUCH_TOL:
                    return c, rc
                u = (c - p[0]) / d[0]
                A_ub.append(np.r_[-u, 1.0])
                b_ub.append(float(-u @ p[0]))
            x = self._lp_max_ball(np.array(A_ub), np.array(b_ub))
            if x is None:
                break
            cn = x[:self.n]
            rn = float(self.radius(cn)[0])
            if rn <= rc * (1 + GAIN_REL) + GAIN_ABS:
                break
            c, rc = cn, rn
        return c, rc

    def search(self, starts, grid: int = 6, top: int = 6, seed: int = 0):
        """Best centre found from the given starts plus the best points of a grid."""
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

    def rational_center(self, c_l) -> tuple[Fraction, ...]:
        """A rational centre (s-coordinates, in the unit cube) near the float centre c_l."""
        out = []
        for x, L in zip(c_l, self.L):
            s = Fraction(float(x) / float(L)).limit_denominator(CENTER_DENOMINATOR)
            out.append(min(max(s, Fraction(0)), Fraction(1)))
        return tuple(out)

    def cell_bound(self, V) -> tuple[float, tuple]:
        """The float bound of a cell with corners V (rows: arc length) and the choice of
        bounding functions that gives it (see :func:`_mixed_bound`)."""
        V = np.array(V)
        rows = [V[:, i] if k % 2 == 0 else self.L[i] - V[:, i]
                for i in range(self.n) for k in (0, 1)]
        for w in (0, 1):
            if self.K[w] is not None:
                rows.append(self.dist(w, V)[0])
        return _mixed_bound(np.array(rows))


def _mixed_bound(Phi):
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

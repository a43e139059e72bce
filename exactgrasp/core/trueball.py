"""The largest ball of the true GFPR (not only of one piece), certified exactly.

The GFPR is the box minus the open sign regions C+ and C- (regions.SignRegion); whether a ball
lies in it is decided by the exact certificate of ballcert.py. This module finds the ball and
bounds the answer.

Lower bound: the better of the largest piece ball (balls.py, exact) and a ball found by a float
local search (ballsearch.py: successive linearisation from many starts) whose rational centre
and rational radius are then certified exactly (ballcert.certify_ball).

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
be the largest GFPR ball). The floats (ballsearch.py) only choose which cells to split and which
(phi, psi, t) to use; any choice gives a valid bound. A bound that differs from LB is rounded
up to a multiple of 1/BOUND_DENOMINATOR for readability.
"""

from __future__ import annotations

import heapq
import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.ballcert import (BallCertificate, ball_in_piece, certify_ball, project,
                                      sqrt_lower, sqrt_upper)
from exactgrasp.core.ballsearch import (ABOVE_ABS, ABOVE_REL, BETTER_REL, REL_TOL, STOP_ABS,
                                        FloatModel)
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.numbers import Radical, largest_integer, sqrt
from exactgrasp.core.regions import sign_regions
from exactgrasp.core.stable import choose_stable

__all__ = ["TrueBall", "true_ball", "candidate_true_ball", "MAX_CELLS", "BOUND_DENOMINATOR"]

#: Default largest number of cells evaluated by the upper-bound search.
MAX_CELLS = 3000
#: Resolution of the searched radius (rounded down) and of the upper bound (rounded up).
BOUND_DENOMINATOR = 10 ** 12


def _rational_above(x) -> Fraction:
    """A rational q >= x (x a Fraction or Radical), within about 1e-12 relative."""
    if not isinstance(x, Radical) or x.is_rational():
        return Fraction(x) if not isinstance(x, Radical) else x.as_fraction()
    q = Fraction(float(x)) * (1 + ABOVE_REL) + ABOVE_ABS
    while q < x:
        q = 2 * q + 1
    return q


def _round_up(x, D: int = BOUND_DENOMINATOR) -> Fraction:
    """The smallest multiple of 1/D that is >= x (exact), for a readable upper bound: one more
    than the largest k with k/D < x, found by exact comparisons from a float's guess (which
    only starts the search: its error grows with x, and beyond the double range it is 0)."""
    try:
        guess = math.floor(float(x) * D)
    except (OverflowError, ValueError):
        guess = 0
    return Fraction(largest_integer(lambda k: Fraction(k, D) < x, guess) + 1, D)


# --------------------------------------------------------------------------- upper bound

class _Corners:
    """Exact (or exact upper-bound) values of the bounding functions at rational corners.

    Function k: 2i -> L_i s_i, 2i+1 -> L_i (1 - s_i) (distances to the box faces), then
    2n -> d+(s), 2n+1 -> d-(s) (present only when C± is nonempty).
    """

    def __init__(self, L2, obst, fm: FloatModel):
        self.L2 = L2
        self.L = [sqrt(x) for x in L2]
        self.Lf = [float(L) for L in self.L]
        self.obst = obst
        self.fm = fm
        self.cache: dict = {}
        self.nu: dict = {}

    def value(self, k: int, v: tuple):
        key = (k, v)
        if key not in self.cache:
            n = len(self.L2)
            if k < 2 * n:
                i, side = divmod(k, 2)
                self.cache[key] = self.L[i] * (v[i] if side == 0 else 1 - v[i])
            else:
                self.cache[key] = self._distance(k - 2 * n, v)
        return self.cache[key]

    def _distance(self, w: int, v: tuple):
        """An exact upper bound on dist(v, K±) (exact when the nearest point is on a facet)."""
        K = self.obst[w]
        guess = self.fm.active_set(w, [L * float(x) for L, x in zip(self.Lf, v)])
        p = project(K, self.L2, v, guess)
        if not p.active:
            return Radical(0)
        if len(p.active) == 1:
            j = p.active[0]
            if j not in self.nu:
                self.nu[j] = sqrt(K.nu2[j])
            return -K.value(j, v) / self.nu[j]   # = |g_j(v)| / nu_j: v violates row j
        return sqrt_upper(_rational_above(p.dist2))


def _exact_cell_bound(corners: _Corners, funcs, verts, choice):
    """The exact bound of a cell for the float's choice: one function's max over the corners,
    or the max of t*phi + (1-t)*psi with t where the corner lines i and j cross."""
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


def _bisect(clo, chi, widths):
    """The two halves of the cell [clo, chi] across its widest side (exact midpoint)."""
    k = max(range(len(widths)), key=widths.__getitem__)
    mid = (clo[k] + chi[k]) / 2
    h1 = list(chi)
    h1[k] = mid
    l2 = list(clo)
    l2[k] = mid
    return (clo, tuple(h1)), (tuple(l2), chi)


def _upper_bound(hyperplanes, obst, fm, LB, rel_tol, max_cells):
    """Rigorous upper bound on the largest GFPR radius (module docstring); (bound, cells)."""
    L2 = hyperplanes[0].lengths2
    n = len(L2)
    corners = _Corners(L2, obst, fm)
    funcs = list(range(2 * n)) + [2 * n + w for w in (0, 1) if obst[w].nonempty]
    # the box of centres {LB/L_i <= s_i <= 1 - LB/L_i}, exact (corners may be Radicals)
    lo = [Radical(LB) / L for L in corners.L]
    hi = [1 - a for a in lo]
    stop = float(LB) * (1 + float(rel_tol)) + STOP_ABS
    tick = itertools.count()

    def evaluate(clo, chi):
        verts = [tuple(p) for p in itertools.product(*zip(clo, chi))]
        fb, choice = fm.cell_bound([[L * float(x) for L, x in zip(corners.Lf, v)]
                                    for v in verts])
        return (-fb, next(tick), clo, chi, verts, choice)

    # best first: always split the cell with the largest (float) bound
    heap = [evaluate(tuple(lo), tuple(hi))]
    cells = 1
    while heap and -heap[0][0] > stop and cells < max_cells:
        _, _, clo, chi, _, _ = heapq.heappop(heap)
        widths = [L * float(chi[i] - clo[i]) for i, L in enumerate(corners.Lf)]
        for half in _bisect(clo, chi, widths):
            heapq.heappush(heap, evaluate(*half))
        cells += 2
    bound = LB
    for item in heap:
        b = _exact_cell_bound(corners, funcs, item[4], item[5])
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

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.trueball import candidate_true_ball
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> tb = candidate_true_ball(c)
        >>> str(tb.radius_lower), str(tb.radius_upper), tb.piece, tb.exceeds_pieces
        ('5*sqrt(2)/4', '5*sqrt(2)/4', (1, 2, 2), False)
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


def _searched_ball(hyperplanes, obst, fm: FloatModel, full, lb):
    """The float search's ball, certified exactly: (float radius, (radius, centre_s,
    certificate) or None when it is not certified larger than ``lb``)."""
    ranked = sorted(full, key=lambda p: -float(p.radius))[:8]
    fr, fc = fm.search([[float(x) for x in p.ball.center_l] for p in ranked])
    if fc is None or not fr > float(lb) * (1 + BETTER_REL):
        return fr, None
    cs = fm.rational_center(fc)
    c2 = certify_ball(hyperplanes, cs, Fraction(0), obst)
    q = min(list(c2.box2) + [p.dist2 for p in (c2.plus, c2.minus) if p is not None])
    r = sqrt_lower(q, BOUND_DENOMINATOR)
    if r > lb:
        c3 = certify_ball(hyperplanes, cs, r, obst)
        if c3.inside:
            return fr, (r, cs, c3)
    return fr, None


def _flat_ball(nonempty, Ls) -> TrueBall:
    """A finite union of lower-dimensional pieces holds no ball of positive radius."""
    p = nonempty[0].piece
    v = p.vertices_s[0]
    return TrueBall(Radical(0), Radical(0), tuple(v), tuple(L * x for L, x in zip(Ls, v)),
                    True, p.key, Radical(0), "piece")


def true_ball(hyperplanes: Sequence[Hyperplane], pieces: Sequence, *, rel_tol=REL_TOL,
              max_cells: int = MAX_CELLS, search: bool = True) -> TrueBall | None:
    """The certified largest ball of the GFPR of a candidate (None when the GFPR is empty).

    ``pieces`` are the candidate's PieceResults (stable.py: piece, ball). The result's
    radius_lower is certified exactly; radius_upper is a rigorous bound (module docstring).

    Args:
        hyperplanes: the candidate's hyperplanes (eqs. 41-44), at least two.
        pieces: the candidate's PieceResults.
        rel_tol: the relative gap above the lower bound at which the cell search stops.
        max_cells: the largest number of cells the upper-bound search evaluates.
        search: whether a float local search looks for a ball larger than the best piece's
            (its ball is certified exactly before it is used).

    Returns:
        The :class:`TrueBall`, or None when the GFPR is empty.

    Example:
        For the paper's candidate the largest piece ball (eq. 53) is proved the largest ball
        of the whole GFPR (the upper bound meets it):

        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.trueball import true_ball
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> tb = true_ball(c.hyperplanes, c.pieces, search=False)
        >>> tb.radius_upper == tb.radius_lower == c.stable.radius, tb.source
        (True, 'piece')
    """
    nonempty = [p for p in pieces if not p.piece.empty]
    if len(hyperplanes) < 2 or not nonempty:
        return None
    Ls = [sqrt(x) for x in hyperplanes[0].lengths2]
    full = [p for p in pieces if p.ball is not None]
    if not full:
        return _flat_ball(nonempty, Ls)
    best = choose_stable(full)  # the Stable GFPR (radius, then volume, then key), eq. 53
    obst = sign_regions(hyperplanes)
    fm = FloatModel(hyperplanes, obst)
    fr, found = _searched_ball(hyperplanes, obst, fm, full, best.radius) if search else (0.0, None)
    if found is None:
        lb, center_s = best.radius, tuple(best.ball.center_s)
        fl = [float(L) * float(x) for L, x in zip(Ls, center_s)]
        cert = certify_ball(hyperplanes, center_s, lb, obst,
                            tuple(fm.active_set(w, fl) for w in (0, 1)))
        piece_key = best.piece.key
    else:
        lb, center_s, cert = found
        inside = [p.piece.key for p in full if ball_in_piece(p.piece, center_s, lb)]
        piece_key = inside[0] if inside else None
    if not cert.inside:
        raise AssertionError("the reported ball failed its exact certificate")
    ub, cells = _upper_bound(hyperplanes, obst, fm, lb, rel_tol, max_cells)
    if ub != lb:
        ub = _round_up(ub)
    center_l = tuple(L * x for L, x in zip(Ls, center_s))
    return TrueBall(lb, ub, tuple(center_s), center_l, piece_key is not None, piece_key,
                    best.radius, "piece" if found is None else "search", cert, cells, fr)


def candidate_true_ball(candidate, **kw) -> TrueBall | None:
    """:func:`true_ball` for an analysis.Candidate (with its pieces).

    Args:
        candidate: an analysis.Candidate that kept its pieces.
        **kw: passed on to :func:`true_ball` (rel_tol, max_cells, search).

    Returns:
        The :class:`TrueBall`, or None when the candidate is not graspable or has no pieces.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.trueball import candidate_true_ball
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> str(candidate_true_ball(analyze_candidate(poly, mus, (1, 2, 4))).radius_lower)
        '5*sqrt(2)/4'
    """

    if not candidate.graspable or not candidate.pieces:
        return None
    return true_ball(candidate.hyperplanes, candidate.pieces, **kw)

"""Certificates of the claims of an analysis: the data that proves them (docs/certificates.md).

Each function returns plain data -- dicts and lists of exact numbers (Fraction, Radical) and
0-based indices (int) -- in the shape docs/certificates.md fixes; outputs/report.py writes the
numbers as JSON number objects. Nothing here decides a claim: the certificates are built from
what the analysis found, and a checker verifies them with its own exact arithmetic.

* Piece class (eqs. 22-23, 37-38): a Farkas vector y >= 0 (sum y_j c_j = 0, sum y_j c0_j < 0)
  for an empty piece; else the vertex centroid, which is in the relative interior, with the
  constraints tight there (the implicit equalities) and one combination y >= 0, positive on
  each of them, with sum y_j (c_j, c0_j) = 0.
* Vertices: n linearly independent tight constraints each; facets of a full-dimensional
  piece: n affinely independent vertices each; completeness and volume (eqs. 54-55): every
  facet triangulated by volume.py's pulling triangulation (faces triangulate alike from both
  sides, so each ridge lies in two simplices), each simplex oriented positively as seen from
  the interior point. A flat piece's H-representation: each dropped defining constraint as a
  combination of the listed rows, and a witness point per listed row (exact LPs).
* Canonical centre (eqs. 39-52; balls.py): stage k's value r_k and the facets F_k it fixes,
  as the certified LP stages recorded them (balls.Work.trace), or else read from the centre
  itself (r_k the k-th smallest distinct distance slack_j / col_j of a facet, F_k the facets
  at that distance); its certificate is a rational combination, positive on F_k, of the rows
  of F_1 ∪ ... ∪ F_k summing to 0 (the strictly complementary optimal dual of stage k, found
  by an exact LP when the combination is not unique).
* Epsilon (epsilon.py): the wrenches and their hull's boundary triangulated (force closure),
  or a normal with every wrench on one closed side of the origin (epsilon = 0).
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Sequence

import flint

from exactgrasp.core.cddlib import lp_point
from exactgrasp.core.epsilon import hull_facets
from exactgrasp.core.icr import l1_column
from exactgrasp.core.linalg import det, nullspace
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import Polytope
from exactgrasp.core.volume import face_triangulator

__all__ = ["FORMAT", "candidate_certificate", "piece_certificate", "stage_certificate",
           "epsilon_certificate", "not_certified", "independent", "greedy_rows", "primitive"]


# ------------------------------------------------------------------------------ helpers

def primitive(v: Sequence[Fraction]) -> list[Fraction]:
    """v scaled by a positive factor to coprime integers (a certificate's multipliers keep their
    meaning under positive scaling; integers are shorter to write and to check).

    Args:
        v: exact rationals (ints, Fractions or strings such as "3/4").

    Returns:
        The list of Fractions with integer values, coprime, each a positive multiple of v's
        entry (v itself when every entry is 0).

    Example:
        >>> [str(x) for x in primitive(["1/2", "-3/4", 0])]
        ['2', '-3', '0']
    """
    v = [Fraction(x) for x in v]
    den = math.lcm(*(x.denominator for x in v)) if v else 1
    ints = [int(x * den) for x in v]
    g = math.gcd(*ints) if any(ints) else 1
    return [Fraction(i // g) for i in ints]


def independent(vectors: Sequence[tuple[int, Sequence]], want: int) -> list[int]:
    """The first ``want`` of the labelled rational vectors that are linearly independent,
    greedily in the order given (their labels); fewer when they span less.

    Args:
        vectors: (label, vector) pairs of exact rational vectors.
        want: how many independent vectors to pick.

    Returns:
        The labels of the chosen vectors, in the order given.

    Example:
        >>> independent([("a", [1, 0]), ("b", [2, 0]), ("c", [0, 1])], 2)
        ['a', 'c']
    """
    vectors = list(vectors)
    if len(vectors) == want and (want == 0 or _rank([v for _, v in vectors]) == want):
        return [label for label, _ in vectors]  # the usual case: exactly as many as needed
    chosen: list = []
    rows: list = []
    for label, v in vectors:
        if len(chosen) == want:
            break
        if _rank(rows + [list(v)]) > len(rows):
            rows.append(list(v))
            chosen.append(label)
    return chosen


def greedy_rows(rows: Sequence[Sequence[int]], want: int, *, trusted: bool = False) -> list[int]:
    """Indices of the first ``want`` integer rows that are linearly independent, greedily in
    their order: the pivot columns of the reduced row echelon form of the transpose.
    ``trusted``: the rows are known to have rank ``want`` when there are no more of them
    (a vertex's n tight constraints, a facet's n vertices): then they are taken as they are,
    and the checker tests their independence.

    Args:
        rows: integer rows, all of one length.
        want: how many independent rows to pick.
        trusted: take the rows as they are when there are no more than ``want`` of them.

    Returns:
        The indices of the chosen rows, increasing.

    Example:
        >>> greedy_rows([[1, 0], [2, 0], [0, 1]], 2)
        [0, 2]
        >>> greedy_rows([[1, 0], [2, 0]], 2, trusted=True)  # taken as they are
        [0, 1]
    """
    if not rows:
        return []
    if trusted and len(rows) <= want:
        return list(range(len(rows)))
    R, _, rk = flint.fmpz_mat([list(r) for r in rows]).transpose().rref()
    out = []
    for i in range(rk):
        out.append(next(j for j in range(R.ncols()) if R[i, j] != 0))
        if len(out) == want:
            break
    return out


def _homogeneous(v: Sequence[Fraction]) -> list[int]:
    """(D, D v) with D > 0 the common denominator: a rational point as integers."""
    D = math.lcm(*(x.denominator for x in v))
    return [D] + [x.numerator * (D // x.denominator) for x in v]


def _rank(rows) -> int:
    return flint.fmpq_mat([[flint.fmpq(x.numerator, x.denominator) for x in r]
                           for r in rows]).rank() if rows else 0


def _int_rows(p: Polytope) -> tuple[list, list]:
    """The constraints as integer rows (c0, c) and the vertices as homogeneous integer rows
    (D, x), s = x / D, D > 0: a constraint is tight at a vertex iff their product is 0."""
    cons = [_homogeneous((con.c0,) + tuple(con.c))[1:] for con in p.constraints]
    verts = list(p.vertices_h) or [_homogeneous(v) for v in p.vertices_s]
    return cons, verts


def _masks(cons: Sequence[Sequence[int]], verts: Sequence[Sequence[int]]) -> tuple[int, ...]:
    """Per constraint the bit mask of the vertices where it is tight (integer rows of
    _int_rows)."""
    return tuple(sum(1 << i for i, v in enumerate(verts)
                     if not sum(a * b for a, b in zip(row, v))) for row in cons)


def _positive_combination(rows: Sequence[Sequence[Fraction]], positive: Sequence[int],
                          free: Sequence[int] = ()) -> dict[int, Fraction] | None:
    """Rational y with y_j > 0 for j in ``positive``, y_j of any sign for j in ``free`` and
    sum_j y_j rows_j = 0 (primitive integers), or None when there is none.

    In integers (each row scaled by a positive factor, undone at the end): the positive part
    is a y with sum_{positive} y_j rows_j in the span of the free rows, i.e. y^T (P N) = 0 for
    a basis N of the free rows' null space -- read off when that leaves a line, else found by
    an exact LP over the positive part alone; the free part then solves a linear system."""
    scale = {}
    ints = {}
    for j in list(positive) + list(free):
        h = _homogeneous(list(rows[j]) + [Fraction(1)])  # D rows_j in integers, D > 0
        scale[j], ints[j] = h[0], h[1:-1]
    m = len(ints[positive[0]])
    P = flint.fmpz_mat([ints[j] for j in positive])
    if free:
        N, nul = flint.fmpz_mat([ints[j] for j in free]).nullspace()
        cols = [[int(N[i, c]) for i in range(m)] for c in range(nul)]
    else:
        cols = [[int(i == c) for i in range(m)] for c in range(m)]
    if cols:
        A = P * flint.fmpz_mat([list(x) for x in zip(*cols)])
        y = _positive_left_null(A)
    else:
        y = [1] * len(positive)
    if y is None:
        return None
    mu = _solve_in_span([ints[j] for j in free], y, P) if free else []
    if mu is None:
        return None
    out = [Fraction(v) * scale[j] for v, j in zip(list(y) + list(mu), list(positive) + list(free))]
    return dict(zip(list(positive) + list(free), primitive(out)))


def _positive_left_null(A: "flint.fmpz_mat") -> list | None:
    """Integers y > 0 with y^T A = 0, or None."""
    k, d = A.nrows(), A.ncols()
    L, nul = A.transpose().nullspace()
    if nul == 1:
        v = [int(L[i, 0]) for i in range(k)]
        if all(x < 0 for x in v):
            v = [-x for x in v]
        if all(x > 0 for x in v):
            return v
    if nul == 0:
        return None
    lp_rows = [[Fraction(-1)] + [Fraction(int(a == b)) for b in range(k)] for a in range(k)]
    eqs = list(range(k, k + d))
    lp_rows += [[Fraction(0)] + [Fraction(int(A[j, i])) for j in range(k)] for i in range(d)]
    y = lp_point(lp_rows, eqs)
    return None if y is None else list(y)


def _solve_in_span(free_rows, y, P: "flint.fmpz_mat"):
    """mu with sum_j mu_j free_rows_j = -y^T P (exact; zero off a greedy basis of the free
    rows), or None when that is not in their span."""
    t = flint.fmpq_mat([[-x for x in (flint.fmpq_mat([[flint.fmpq(v.numerator, v.denominator)
                                                       if isinstance(v, Fraction) else v
                                                       for v in y]]) * P).entries()]])
    basis = greedy_rows(free_rows, len(free_rows[0]))
    B = flint.fmpq_mat([free_rows[j] for j in basis])
    sol = (B * B.transpose()).solve(B * t.transpose())
    if B.transpose() * sol != t.transpose():
        return None
    mu = [Fraction(0)] * len(free_rows)
    for k, j in enumerate(basis):
        x = sol[k, 0]
        mu[j] = Fraction(int(x.p), int(x.q))
    return mu


# ------------------------------------------------------------------------------ candidates

def candidate_certificate(c) -> dict:
    """A candidate's certificate: the Gordan vector of a candidate without internal force, else
    its hyperplanes P_j in s-coordinates (an analysis.Candidate).

    Args:
        c: the analysed candidate (analysis.analyze_candidate).

    Returns:
        ``{"no_internal_force": {"y": [...]}}`` with y . e_ic >= 1 on every cone edge (a Gordan
        vector, in coprime integers), or ``{"hyperplanes_s": [{"label", "c", "c0"}, ...]}``.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> h = candidate_certificate(c)["hyperplanes_s"][0]
        >>> h["label"], [str(x) for x in h["c"]], str(h["c0"])
        (1, ['0', '726', '396'], '-561')
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> two = analyze_candidate(square, friction_coefficients("1/2", 4), (1, 2))
        >>> candidate_certificate(two)
        {'no_internal_force': {'y': [Fraction(-1, 1), Fraction(1, 1)]}}
    """
    if not c.graspable:
        # y . ê_ic >= 1 for every cone edge (rational directions: positive multiples of e_ic)
        rows = [[Fraction(-1), col.v[0], col.v[1]] for col in c.columns]
        y = lp_point(rows)
        if y is None:
            raise AssertionError("a candidate without span vectors has a Gordan vector")
        return {"no_internal_force": {"y": primitive(y)}}
    return {"hyperplanes_s": [{"label": h.label, "c": list(h.c), "c0": h.c0}
                              for h in c.hyperplanes]}


# ------------------------------------------------------------------------------ pieces

def _farkas(cons) -> list[Fraction]:
    """y >= 0 with sum y_j c_j = 0 and sum y_j c0_j = -1: the defining system is infeasible."""
    J, n = len(cons), len(cons[0].c)
    rows = [[Fraction(0)] + [Fraction(int(a == b)) for b in range(J)] for a in range(J)]
    eqs = list(range(J, J + n + 1))
    rows += [[Fraction(0)] + [con.c[i] for con in cons] for i in range(n)]
    rows.append([Fraction(1)] + [con.c0 for con in cons])
    y = lp_point(rows, eqs)
    if y is None:
        raise AssertionError("an empty piece has a Farkas certificate")
    return list(y)


def _implicit_multipliers(cons, implicit: Sequence[int]) -> list[Fraction]:
    """One y >= 0, positive on every implicit equality, with sum y_j (c_j, c0_j) = 0."""
    rows = [tuple(con.c) + (con.c0,) for con in cons]
    y = _positive_combination(rows, implicit)
    if y is None:
        raise AssertionError("implicit equalities have positive multipliers")
    return [y.get(j, Fraction(0)) for j in range(len(cons))]


def _affinely_independent(H, on: Sequence[int], d: int) -> list[int]:
    """d affinely independent vertices among ``on`` (indices into the homogeneous integer
    vertex rows H, every D > 0): points are affinely independent iff their rows (D, x) are
    linearly independent."""
    return [on[k] for k in greedy_rows([H[i] for i in on], d, trusted=True)]


def _tight_basis(C, masks, i: int, n: int) -> list[int]:
    """n constraints tight at vertex i with linearly independent normals (integer rows)."""
    tight = [j for j in range(len(C)) if masks[j] >> i & 1]
    return [tight[k] for k in greedy_rows([C[j][1:] for j in tight], n, trusted=True)]


def _projection(V, d: int, n: int) -> list[int]:
    """d coordinates onto which the affine hull of V projects injectively."""
    if d == n:
        return list(range(n))
    v0 = V[0]
    diffs = [[a - b for a, b in zip(v, v0)] for v in V[1:]]
    basis = [diffs[i] for i in independent(list(enumerate(diffs)), d)]
    return independent([(k, [b[k] for b in basis]) for k in range(n)], d)


def _is_facet(H, mask: int, d: int) -> bool:
    """Do the vertices of ``mask`` span a (d - 1)-dimensional face?"""
    on = [i for i in range(len(H)) if mask >> i & 1]
    return bool(on) and flint.fmpz_mat([H[i] for i in on]).rank() == d


def _flat_hrep(p: Polytope) -> dict:
    """The H-representation certificate of a lower-dimensional piece (docs/certificates.md):
    each defining constraint left out implied by the listed rows, each listed row needed."""
    cons = p.constraints
    listed = list(p.facets) + list(p.equalities)
    implied = []
    for j in range(len(cons)):
        if j in listed:
            continue
        y = _implication(cons, p.facets, p.equalities, j)
        implied.append({"constraint": j, "inequalities": y[:len(p.facets)],
                        "equalities": y[len(p.facets):]})
    witnesses = [_witness(cons, p.facets, p.equalities, j) for j in listed]
    return {"implied": implied, "witnesses": witnesses}


def _implication(cons, ineq: Sequence[int], eq: Sequence[int], j: int) -> list[Fraction]:
    """lambda >= 0 (on ``ineq``), mu (on ``eq``) with c_j = sum lambda c + sum mu c and
    c0_j >= sum lambda c0 + sum mu c0: row j >= 0 wherever the listed rows hold."""
    idx = list(ineq) + list(eq)
    n = len(cons[0].c)
    rows = [[Fraction(0)] + [Fraction(int(a == b)) for b in range(len(idx))]
            for a in range(len(ineq))]
    first_eq = len(rows)
    rows += [[-cons[j].c[i]] + [cons[k].c[i] for k in idx] for i in range(n)]
    rows.append([cons[j].c0] + [-cons[k].c0 for k in idx])
    y = lp_point(rows, range(first_eq, first_eq + n))
    if y is None:
        raise AssertionError(f"{p_name(cons)}: constraint {j} is not implied by the listed rows")
    return list(y)


def _witness(cons, ineq: Sequence[int], eq: Sequence[int], j: int) -> list[Fraction]:
    """A point satisfying every listed row but row j, where row j fails (< 0 for an
    inequality, != 0 for an equality): row j is needed."""
    def rows_without(extra):
        rows, eqs = [], []
        for k in list(ineq) + list(eq):
            if k == j:
                continue
            if k in eq:
                eqs.append(len(rows))
            rows.append([cons[k].c0] + list(cons[k].c))
        return rows + [extra], eqs

    c, c0 = cons[j].c, cons[j].c0
    # row j <= -1 if the others allow it, else the smallest row j over the others (bounded)
    for sign in ((1, -1) if j in eq else (1,)):
        row = [sign * c0] + [sign * x for x in c]
        rows, eqs = rows_without([-row[0] - 1] + [-x for x in row[1:]])
        x = lp_point(rows, eqs)
        if x is None:
            rows, eqs = rows_without(None)
            x = lp_point(rows[:-1], eqs, minimize=row)
        if x is not None and row[0] + sum(a * b for a, b in zip(row[1:], x)) < 0:
            return list(x)
    raise AssertionError(f"{p_name(cons)}: listed row {j} is redundant")


def p_name(cons) -> str:
    return "piece with " + ", ".join(con.name for con in cons[:2])


def _boundary(p: Polytope, apex, masks, H) -> dict:
    """The oriented boundary triangulation of docs/certificates.md ("boundary"); H the
    homogeneous integer vertex rows."""
    d, V = p.dimension, p.vertices_s
    K = _projection(V, d, len(p.lengths2))
    simplices = []
    if d >= 1:
        # sign det[v_i - apex] = sign det[(D, x)_apex; (D, x)_i] on the coordinates K
        # (homogeneous integer rows, every D > 0)
        HK = H if d == len(p.lengths2) else [_homogeneous([v[c] for c in K]) for v in V]
        a = _homogeneous([apex[c] for c in K])
        tri = face_triangulator(masks)
        full = (1 << len(V)) - 1
        for k, f in enumerate(p.facets):
            if d < len(p.lengths2) and (masks[f] == full or not _is_facet(H, masks[f], d)):
                continue  # an implicit equality listed as an inequality (flat pieces only)
            on = []
            for S in tri(masks[f], d - 1):
                S = list(S)
                if d >= 2 and flint.fmpz_mat([a] + [HK[i] for i in S]).det() < 0:
                    S[0], S[1] = S[1], S[0]
                on.append(S)
            simplices.append({"facet": k, "simplices": on})
    return {"apex_s": list(apex), "coordinates": K, "facets": simplices}


def piece_certificate(pr) -> dict:
    """A piece's certificate (a stable.PieceResult): its class, vertices, facets,
    boundary triangulation, and the stages of its ball's and its cube's canonical centres.

    Args:
        pr: the analysed piece (a stable.PieceResult, one of ``Candidate.pieces``).

    Returns:
        The piece's certificate dict in the shape docs/certificates.md fixes: ``farkas`` for
        an empty piece, else ``point_s``, ``implicit``, ``vertex_tight``, ``boundary``,
        ``facet_vertices`` (or the flat H-representation) and the centres' stages.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> cert = piece_certificate(c.pieces[1])
        >>> cert["point_s"], len(cert["inscribed_ball"]["stages"])
        ([Fraction(1, 2), Fraction(29, 110), Fraction(31, 60)], 3)
        >>> piece_certificate(c.pieces[0])["farkas"] != []  # an empty piece
        True
    """
    p = pr.piece
    cons = p.constraints
    # the defining constraints are not written: they follow from the candidate's
    # hyperplanes_s and the box in the documented order (regions.Piece)
    out: dict = {"facets": list(p.facets), "equalities": list(p.equalities)}
    if p.empty:
        out["farkas"] = _farkas(cons)
        return out
    V, n = p.vertices_s, len(p.lengths2)
    point = tuple(sum((v[i] for v in V), Fraction(0)) / len(V) for i in range(n))
    C, H = _int_rows(p)
    hp = _homogeneous(point)
    implicit = [j for j, row in enumerate(C) if not sum(a * b for a, b in zip(row, hp))]
    masks = p.tight_masks or _masks(C, H)
    out.update({
        "point_s": list(point), "implicit": implicit,
        "implicit_multipliers": _implicit_multipliers(cons, implicit) if implicit else None,
        "vertex_tight": [_tight_basis(C, masks, i, n) for i in range(len(V))],
        "boundary": _boundary(p, point, masks, H)})
    if p.full_dimensional:
        out["facet_vertices"] = [_affinely_independent(
            H, [i for i in range(len(V)) if masks[f] >> i & 1], n) for f in p.facets]
    else:
        out.update(_flat_hrep(p))
    if pr.ball is not None:
        nus = [sqrt(con.nu2) for con in cons]
        out["inscribed_ball"] = stage_certificate(p, pr.ball.center_s, nus, pr.ball.trace)
    if pr.cube is not None:
        out["icr"] = stage_certificate(p, pr.cube.center_s, l1_column(cons, p.lengths2),
                                       pr.cube.trace)
    return out


# ------------------------------------------------------------------------------ centres

def _nearest(slack: dict, col: Sequence, among: Sequence[int]) -> list[int]:
    """The facets of ``among`` with the smallest slack_j / col_j (col > 0), compared without
    division."""
    best = [among[0]]
    for j in among[1:]:
        b = best[0]
        lhs, rhs = slack[j] * col[b], slack[b] * col[j]
        if lhs < rhs:
            best = [j]
        elif lhs == rhs:
            best.append(j)
    return best


def stage_certificate(p: Polytope, center: Sequence, col: Sequence, trace: Sequence = ()) -> dict:
    """The stages of the lexicographic max-min centre ``center`` of ``p`` for the column ``col``
    (nu_j for the ball, m_j for the cube; balls.py): per stage its value, the facets it fixes
    and a combination proving both (module docstring). ``trace`` is the stages' (value, facets)
    as the certified LP stages found them (balls.Work.trace); without it they are read from
    the centre.

    Args:
        p: a nonempty piece (regions.Polytope).
        center: its canonical centre in s-coordinates (exact).
        col: the column per constraint (nu_j = sqrt(nu2_j) for the ball, m_j for the cube).
        trace: the (value, facets) of the certified LP stages, or empty to read them off.

    Returns:
        ``{"stages": [{"value", "tight", "multipliers"}, ...]}``, one entry per stage.

    Example:
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> pr = c.pieces[1]
        >>> nus = [sqrt(con.nu2) for con in pr.piece.constraints]
        >>> stages = stage_certificate(pr.piece, pr.ball.center_s, nus)["stages"]
        >>> [(st["value"], st["tight"]) for st in stages]
        [(Radical('5*sqrt(2)/4'), [0, 1]), (Radical('5/2'), [2, 3]), (Radical('3'), [4, 6, 7])]
    """
    cons = p.constraints
    rows = [con.c for con in cons]
    fixed: list = []
    stages = []
    for value, F in trace or _stages_at(p, center, col):
        y = _positive_combination(rows, F, fixed)
        if y is None:
            raise AssertionError(f"{p.name}: stage {len(stages) + 1} of the centre has no "
                                 f"certificate")
        stages.append({"value": value, "tight": list(F),
                       "multipliers": [{"constraint": j, "y": y[j]} for j in sorted(y) if y[j]]})
        fixed += F
    return {"stages": stages}


def _stages_at(p: Polytope, center: Sequence, col: Sequence) -> list[tuple]:
    """(r_k, F_k) per stage, read from the centre: r_k the k-th smallest distinct distance
    slack_j / col_j of a facet, F_k the facets at that distance, until the fixed facets' rows
    have rank n (module docstring)."""
    cons = p.constraints
    n = len(p.lengths2)
    slack = {j: cons[j].slack(center) for j in p.facets}
    free, fixed, out = list(p.facets), [], []
    while True:
        F = sorted(_nearest(slack, col, free))
        out.append((slack[F[0]] / col[F[0]], tuple(F)))
        fixed += F
        free = [j for j in free if j not in F]
        if len(independent([(j, cons[j].c) for j in fixed], n)) == n:
            return out
        if not free:
            raise AssertionError(f"{p.name}: the centre's stages do not end in a point")


# ------------------------------------------------------------------------------ epsilon

def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross3(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _flat_normal(P) -> tuple:
    """N != 0 with N . w <= 0 for every w of P, when P lies in one plane (a flat hull)."""
    units = ((Fraction(1), Fraction(0), Fraction(0)), (Fraction(0), Fraction(1), Fraction(0)),
             (Fraction(0), Fraction(0), Fraction(1)))
    diffs = [_sub(w, P[0]) for w in P[1:]]
    dirs = [d for d in diffs if any(not x.is_zero() for x in map(Radical, d))]
    N = None
    for a in dirs:
        for b in dirs + list(units):
            cand = _cross3(a, b)
            if any(not Radical(x).is_zero() for x in cand):
                if all(Radical(_dot3(cand, d)).is_zero() for d in dirs):
                    N = cand
                    break
        if N is not None:
            break
    if N is None:  # every point equal: the direction towards the origin
        N = tuple(-x for x in P[0]) if any(not Radical(x).is_zero() for x in P[0]) else units[0]
    if Radical(_dot3(N, P[0])).sign() > 0:
        N = tuple(-x for x in N)
    return tuple(Radical(x) for x in N)


def _hull_triangles(P, facets) -> list[list[int]]:
    """The boundary of conv P (facets as epsilon.hull_facets gives them) triangulated, each
    triangle oriented det[w_i, w_j, w_k] > 0 (the origin strictly inside)."""
    masks = [sum(1 << t for t in on) for on, _, _ in facets]
    tri = face_triangulator(masks)
    out = []
    for m in sorted(masks):
        for T in tri(m, 2):
            T = list(T)
            if Radical(det([list(P[i]) for i in T])).sign() < 0:
                T[0], T[1] = T[1], T[0]
            out.append(T)
    return out


def epsilon_certificate(e) -> dict:
    """The certificate of a Ferrari–Canny epsilon (epsilon.Epsilon made by grasp_epsilon):
    the wrenches, and the boundary triangles of their hull with the nearest one (force
    closure), or a normal N with N . w <= 0 for every wrench (epsilon = 0).

    Args:
        e: the grasp's epsilon (an epsilon.Epsilon, such as ``Candidate.epsilon``).

    Returns:
        A dict with ``reference`` and ``wrenches``, and ``triangles`` and ``nearest`` (force
        closure) or ``normal`` (epsilon = 0).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> cert = epsilon_certificate(c.epsilon)
        >>> cert["reference"], len(cert["wrenches"]), len(cert["triangles"]), cert["nearest"]
        ([Fraction(325, 51), Fraction(217, 51)], 6, 8, 7)
    """
    P = [w.w for w in e.wrenches]
    out: dict = {"reference": list(e.reference), "wrenches": [list(p) for p in P]}
    facets = hull_facets(P) if len(P) >= 4 else None
    if e.force_closure:
        tris = _hull_triangles(P, facets)
        names = [w.name for w in e.wrenches]
        on = next(f for f, _, _ in facets if tuple(sorted(names[t] for t in f)) == e.facet)
        out["triangles"] = tris
        out["nearest"] = next(k for k, T in enumerate(tris) if set(T) <= set(on))
        return out
    if facets is None:
        out["normal"] = list(_flat_normal(P))
        return out
    rows = sorted((tuple(sorted(e.wrenches[t].name for t in f)), N, i) for f, N, i in facets)
    N = next(N for _, N, i in rows if Radical(_dot3(N, P[i])).sign() <= 0)
    out["normal"] = [Radical(x) for x in N]
    return out


# ------------------------------------------------------------------------------ the document

#: The format of the certificates (docs/certificates.md).
FORMAT = "exactgrasp.certificates/1"


def not_certified() -> list[tuple[str, str]]:
    """The claims an analysis document may make that carry no certificate, as (JSON path
    pattern, reason), in a fixed order (the same list whichever options made the document, so
    that it cannot depend on what a worker process kept).

    Returns:
        The list of (pattern, reason) pairs.

    Example:
        >>> not_certified()[0][0], len(not_certified())
        ('*.float', 6)
    """
    return [
        ("*.float", "a float is a convenience copy of the exact value beside it, not a claim"),
        ("candidates[*].stable.epsilon.status, candidates[*].icr.best_piece.epsilon.status",
         "for a grasp without force closure only epsilon = 0 is certified (a normal with every "
         "wrench on one closed side of the origin), not which of outside, boundary or flat "
         "the hull is"),
        ("candidates[*].gfpr_ball", "where present (--true-ball): the largest ball of the "
         "whole GFPR is a branch-and-bound search whose bounds carry no certificate"),
        ("candidates[*].icr.gfpr", "where present (--true-icr): the largest cube of the whole "
         "GFPR carries no certificate"),
        ("candidates[*].epsilon_best", "where present (--epsilon-search): a search result, "
         "not an optimum"),
        ("candidates[*].pieces[*].enumeration", "where present (--method paper): work counts, "
         "not claims about the piece"),
    ]

"""Certificate checks of one piece V^side_qr (eqs. 25-28): its class, vertices, facets and volume.

All of a piece's certificate lives in the rational s-coordinates s_i = l_i / L_i, where the
defining constraints are rational rows c . s + c0 >= 0; only the conversion to the document's
arc-length values (l_i = L_i s_i, normal_i = c_i / L_i, volume times L_1...L_n) meets square
roots. What each check proves is in its docstring; together they establish every number of the
piece except the centres (:mod:`gfprcheck.centres`).
"""
from __future__ import annotations

from fractions import Fraction
from itertools import combinations
from math import factorial, lcm

from .linalg import det, has_rank, sub
from .numbers import Num
from .report import Ctx, Malformed, get, num, vec


def rat(obj, where: str) -> Fraction:
    """A number object that the format requires to be rational."""
    x = num(obj, where)
    if len(x.t) == 1 and 1 in x.t:
        return x.t[1]
    if not x.is_rational():
        raise Malformed(f"{where}: expected a rational number")
    return x.rational()


def rats(objs, where: str, size: int | None = None) -> list[Fraction]:
    """A list of rationals (of the given length, when given)."""
    if not isinstance(objs, list) or size is not None and len(objs) != size:
        raise Malformed(f"{where}: expected a list of {size or ''} numbers")
    return [rat(o, f"{where}[{i}]") for i, o in enumerate(objs)]


def indices(v, where: str, size: int) -> list[int]:
    """A list of 0-based indices below size."""
    if not isinstance(v, list) or not all(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < size
                                          for i in v):
        raise Malformed(f"{where}: expected a list of indices below {size}")
    return v


def slack(row, s):
    """c . s + c0 of a constraint row (c, c0) at the point s."""
    v = row[1]
    for c, x in zip(row[0], s):
        if c:  # box rows have a single nonzero coefficient
            v = c * x + v
    return v


def side_signs(rows, s) -> list[int]:
    """The sign of c . s + c0 for every row at a rational point s, on integers: with s = S / D
    and a row times the positive lcm e of its denominators, e D (c . s + c0) = (e c) . S + e c0 D
    has the same sign, and no Fraction is made (the vertex tests' inner loop)."""
    D = lcm(*(x.denominator for x in s))
    S = [x.numerator * (D // x.denominator) for x in s]
    out = []
    for C, C0 in _integer_rows(rows):
        v = C0 * D
        for c, x in zip(C, S):
            if c:
                v += c * x
        out.append((v > 0) - (v < 0))
    return out


def _integer_rows(rows) -> list:
    key = id(rows)
    if _ROWS_CACHE.get(key, (None,))[0] is not rows:
        e = [lcm(*(x.denominator for x in c), c0.denominator) for c, c0 in rows]
        ints = [([x.numerator * (k // x.denominator) for x in c], c0.numerator * (k // c0.denominator))
                for (c, c0), k in zip(rows, e)]
        _ROWS_CACHE.clear()  # one piece's rows at a time
        _ROWS_CACHE[key] = (rows, ints)
    return _ROWS_CACHE[key][1]


_ROWS_CACHE: dict = {}


def combination(rows, y):
    """(sum_j y_j c_j, sum_j y_j c0_j) of a list of rows and multipliers."""
    c, c0 = [0] * len(rows[0][0]), 0
    for yj, (cj, c0j) in zip(y, rows):
        if yj:  # most multipliers are 0 and most box coefficients too
            for i, x in enumerate(cj):
                if x:
                    c[i] += yj * x
            c0 += yj * c0j
    return c, c0


def defining_rows(hs, q: int, r: int, side: int, labels) -> list:
    """The defining half-spaces of V^side_qr in the format's order (eqs. 25-26, 37-38):
    [(name, c, c0)], P_q and P_r with the sides of the piece, then s_i >= 0, 1 - s_i >= 0."""
    n = len(labels)
    sq, sr = (1, -1) if side == 1 else (-1, 1)
    out = []
    for j, sj in ((q, sq), (r, sr)):
        c, c0 = hs[j - 1]
        out.append((f"P{j}{'+' if sj > 0 else '-'}", [sj * x for x in c], sj * c0))
    for i, lab in enumerate(labels):
        e = [Fraction(int(k == i)) for k in range(n)]
        out.append((f"l{lab}>=0", e, Fraction(0)))
        out.append((f"l{lab}<=L{lab}", [-x for x in e], Fraction(1)))
    return out


def check_constraints(ctx: Ctx, piece, cert, hs, labels, lens) -> list:
    """Claims `inequalities`, `equalities`: the document's H-representation is the defining rows
    (built here from the checked `hyperplanes_s` and the box) `facets` / `equalities` in arc
    length (normal_i * L_i = c_i, offset = c0, same name and coordinate). Returns [(c, c0)]."""
    got = defining_rows(hs, piece["q"], piece["r"], piece["side"], labels)
    out = [(c, c0) for _, c, c0 in got]
    for key in ("inequalities", "equalities"):
        listed = piece.get(key, [])
        idx = indices(get(cert, "facets" if key == "inequalities" else key, "certificate"),
                      f"certificate.{key}", len(got))
        good = len(idx) == len(listed)
        for h, ci in zip(listed, idx):
            normal, offset = vec(get(h, "normal", key), key), num(get(h, "offset", key), key)
            name, c, c0 = got[ci]
            coord = None if name.startswith("P") else 1 + next(i for i, x in enumerate(c) if x)
            good = good and h.get("name") == name and h.get("coordinate") == coord and \
                len(normal) == len(c) and all(a * L == b for a, L, b in zip(normal, lens, c)) and offset == c0
        ctx.ok(good, key, f"the document's {key} are not the certificate's constraint rows")
    return out


def check_empty(ctx: Ctx, cert, rows) -> None:
    """Claim `empty` (the piece is the empty set), by Farkas: y >= 0 with sum y_j c_j = 0 and
    sum y_j c0_j < 0; a point s of the piece would give 0 <= sum y_j (c_j . s + c0_j) < 0."""
    y = rats(get(cert, "farkas", "certificate"), "farkas")
    c, c0 = combination(rows, y) if len(y) == len(rows) else ([1], 0)
    ctx.ok(all(v >= 0 for v in y) and all(x == 0 for x in c) and c0 < 0, "empty",
           "the Farkas multipliers do not prove the piece empty")


def check_class(ctx: Ctx, piece, cert, rows, n: int) -> tuple[list, int]:
    """Claims `nonempty`, `implicit_equalities`, `dimension`: the piece is not empty and has the
    listed dimension.

    point_s satisfies every row, strictly all but the listed implicit ones, which it satisfies
    with equality. Multipliers y >= 0, positive on the implicit rows, with sum y_j c_j = 0 and
    sum y_j c0_j = 0 force each implicit row to equality on the whole piece (a sum of
    nonnegative terms that is 0). So the piece's affine hull is {implicit rows = 0} and, as
    point_s is relatively interior, its dimension is n - rank(implicit rows). Full-dimensional
    means dimension n (an interior point, no implicit row). Returns (implicit, dimension).
    """
    p = rats(get(cert, "point_s", "certificate"), "point_s", n)
    imp = indices(get(cert, "implicit", "certificate"), "implicit", len(rows))
    good = len(p) == n and all((g == 0) if j in imp else (g > 0) for j, g in enumerate(side_signs(rows, p)))
    ctx.ok(good, "nonempty", "point_s is not a (relatively) interior point of the piece")
    if imp:
        y = rats(get(cert, "implicit_multipliers", "certificate"), "implicit_multipliers")
        c, c0 = combination(rows, y) if len(y) == len(rows) else ([1], 1)
        good = all(v >= 0 for v in y) and all(y[j] > 0 for j in imp) and all(x == 0 for x in c) and c0 == 0
        ctx.ok(good, "implicit_equalities", "the multipliers do not force the implicit rows to equality")
    rank = next(k for k in range(n, -1, -1) if has_rank([rows[j][0] for j in imp], k))
    dim = n - rank
    ctx.ok(piece.get("dimension") == dim and piece.get("full_dimensional") == (dim == n),
           "dimension", f"the certificate gives dimension {dim}")
    idx = indices(get(cert, "equalities", "certificate"), "equalities", len(rows))
    ctx.ok(set(idx) <= set(imp), "equalities", "a listed equality is not an implicit row")
    return imp, dim


def check_vertices(ctx: Ctx, piece, cert, rows, lens, n: int) -> list:
    """Claim `vertices` (each one, eq. 28): a point of the piece with n tight rows whose
    normals are linearly independent, hence a vertex (the only solution of those equations).
    In s-coordinates the document's vertex v is s_i = vertices[v][i] / L_i, which must be
    rational. Completeness is the boundary check's. Returns the vertices in s."""
    tight = get(cert, "vertex_tight", "certificate", list)
    doc = get(piece, "vertices", "piece", list)
    ctx.ok(len(doc) == len(tight), "vertices", "vertex lists of different lengths")
    out = []
    for v, (dv, tv) in enumerate(zip(doc, tight)):
        lv = vec(dv, f"vertices[{v}]")
        tv = indices(tv, f"vertex_tight[{v}]", len(rows))
        try:
            s = [x.over(L).rational() for x, L in zip(lv, lens)]
        except ValueError:
            s = None
        g = side_signs(rows, s) if s is not None and len(s) == n else None
        good = g is not None and len(lv) == n and all(x >= 0 for x in g) and len(tv) == n and \
            all(g[j] == 0 for j in tv) and det([rows[j][0] for j in tv]) != 0
        ctx.ok(good, "vertices", f"vertex {v} is not a vertex of the piece (feasible, n independent tight rows)")
        out.append(s if s is not None else [Fraction(0)] * n)
    # listed once each, in lexicographic order (in l as in s, since every L_i > 0)
    ctx.ok(all(a < b for a, b in zip(out, out[1:])), "vertices", "vertices repeated or not in lexicographic order")
    return out


def affine_rank_is(points, k: int) -> bool:
    """Whether the points span an affine space of dimension exactly k."""
    diffs = [sub(p, points[0]) for p in points[1:]]
    return has_rank(diffs, k) and not has_rank(diffs, k + 1) if k >= 0 else not points


def check_facets(ctx: Ctx, piece, cert, rows, verts, facets, eqs, dim: int, n: int) -> None:
    """Claim `facets` (the irredundant H-representation).

    Full-dimensional piece: each listed inequality is tight at n affinely independent vertices,
    so its plane meets the piece in a facet, and no two are tight at the same vertex set (no
    facet listed twice); that every facet is listed follows from the boundary triangulation,
    whose simplices cover the boundary and lie on listed facets. Dimension d < n: each dropped
    defining row j is implied, c_j = sum lambda_k c_k + sum mu_e c_e over the listed
    inequalities (lambda >= 0) and equalities (mu free) with c0_j >= the same combination of
    offsets, so it holds wherever the listed rows do; each listed row has a witness point that
    satisfies every other listed row and violates it, so none can be dropped.
    """
    if dim == n:
        fv = get(cert, "facet_vertices", "certificate", list)
        ctx.ok(len(fv) == len(facets), "facets", "facet_vertices does not match the inequalities")
        seen, sg = set(), [side_signs(rows, s) for s in verts]
        for k, (vi, ci) in enumerate(zip(fv, facets)):
            vi = indices(vi, f"facet_vertices[{k}]", len(verts))
            on = frozenset(v for v, g in enumerate(sg) if g[ci] == 0)
            good = len(vi) == n and set(vi) <= on and affine_rank_is([verts[v] for v in vi], n - 1) \
                and on not in seen
            seen.add(on)
            ctx.ok(good, "facets", f"inequality {k} is not a facet of the piece")
        return
    listed = list(facets) + list(eqs)
    ok = len(set(listed)) == len(listed)
    implied = get(cert, "implied", "certificate", list)
    covered = set()
    for k, im in enumerate(implied):
        w = f"implied[{k}]"
        j = indices([get(im, "constraint", w, int)], w, len(rows))[0]
        lam, mu = rats(get(im, "inequalities", w), w), rats(get(im, "equalities", w), w)
        if len(lam) != len(facets) or len(mu) != len(eqs):
            ok = False
            continue
        c, c0 = combination([rows[i] for i in listed], lam + mu)
        ok = ok and all(x >= 0 for x in lam) and c == rows[j][0] and rows[j][1] >= c0
        covered.add(j)
    ok = ok and covered == set(range(len(rows))) - set(listed)
    wit = get(cert, "witnesses", "certificate", list)
    ok = ok and len(wit) == len(listed)
    for k, (pt, ci) in enumerate(zip(wit, listed)):
        s = rats(pt, f"witnesses[{k}]", n)
        g = side_signs(rows, s)
        ok = ok and len(s) == n and all((g[i] >= 0) if m < len(facets) else (g[i] == 0)
                                        for m, i in enumerate(listed) if i != ci)
        ok = ok and ((g[ci] < 0) if k < len(facets) else (g[ci] != 0))
    ctx.ok(ok, "facets", "the implied rows and witnesses do not certify an irredundant H-representation")


def _ridges(simplex, sign: int):
    """The oriented boundary of an oriented simplex: (sorted vertex tuple, +-1) per ridge."""
    for i in range(len(simplex)):
        rest = simplex[:i] + simplex[i + 1:]
        srt = sorted(rest)
        inv = sum(1 for a, b in combinations(rest, 2) if a > b)
        yield tuple(srt), sign * (-1) ** i * (-1) ** inv


def check_boundary(ctx: Ctx, piece, cert, rows, verts, facets, imp, dim: int, lens, n: int) -> None:
    """Claims `boundary`, `vertices_complete`, `volume` (eqs. 54-55).

    The simplices lie on listed facets (their vertices tight there), each is non-degenerate
    and positively oriented seen from the apex (a relatively interior point), and every ridge
    lies in exactly two simplices with opposite induced orientations: an oriented cycle in the
    boundary whose cones from the apex are all positive. Its winding number about the apex is
    then some D >= 1, so every ray from the apex meets a simplex: the simplices cover the
    whole boundary, every vertex of the piece (a point of the boundary that is a vertex of a
    simplex it lies in) is listed, and every facet is listed. D = 1 because the centroid of the
    first simplex lies in no other simplex (with D >= 2 points near it would be covered
    twice). Hence the volume is sum det[v_1 - apex, ...] / n! in s, times L_1 ... L_n in l.
    """
    b = get(cert, "boundary", "certificate", dict)
    apex = rats(get(b, "apex_s", "boundary"), "apex_s", n)
    K = indices(get(b, "coordinates", "boundary"), "coordinates", n)
    simp = [{"facet": get(g, "facet", "boundary.facets", int), "vertices": vi}
            for g in get(b, "facets", "boundary", list) for vi in get(g, "simplices", "boundary.facets", list)]
    if len(K) != dim:
        raise Malformed(f"boundary.coordinates: expected {dim} coordinate indices")
    comp = [i for i in range(n) if i not in K]
    ok = apex == rats(cert["point_s"], "point_s") and len(K) == dim == len(set(K)) and \
        has_rank([[rows[j][0][i] for i in comp] for j in imp], n - dim)
    # integer coordinates (times the common denominator D) for the determinants: det scales by
    # D^dim > 0, so signs, containment and (after dividing by D^dim) the volume are unchanged
    D = lcm(*(x.denominator for p in verts + [apex] for x in p))
    proj = [[int(p[i] * D) for i in K] for p in verts]
    a = [int(apex[i] * D) for i in K]
    sg = [side_signs(rows, s) for s in verts]
    ridges: dict = {}
    total = 0
    dets = []
    for t, s in enumerate(simp):
        w = f"simplices[{t}]"
        fi = get(s, "facet", w, int)
        vi = indices(get(s, "vertices", w), w + ".vertices", len(verts))
        if not (0 <= fi < len(facets)) or len(vi) != dim:
            ok = False
            continue
        d = det([[proj[v][k] - a[k] for v in vi] for k in range(dim)])
        dets.append((vi, d))
        sign = 1 if d > 0 else -1
        ok = ok and d != 0 and (d > 0 or dim == 1) and facets[fi] not in imp and \
            all(sg[v][facets[fi]] == 0 for v in vi)
        total += d
        for r, o in _ridges(list(vi), sign):
            ridges.setdefault(r, []).append(o)
    closed = all(len(o) == 2 and sum(o) == 0 for o in ridges.values())
    ok = ok and closed and (simp or dim == 0) and (dim != 0 or verts == [apex])
    if ok and dim >= 2:
        vi0 = dets[0][0]
        p = [sum(proj[v][k] for v in vi0) - dim * a[k] for k in range(dim)]  # dim * (centroid - apex)
        mid = [sum(verts[v][i] for v in vi0) / dim for i in range(n)]
        for (vi, d), s in zip(dets[1:], simp[1:]):
            if side_signs(rows, mid)[facets[s["facet"]]] != 0:
                continue  # not on that simplex's facet plane, so not in the simplex
            cols = [[proj[v][k] - a[k] for k in range(dim)] for v in vi]
            inside = all(det([list(r) for r in zip(*(cols[:i] + [p] + cols[i + 1:]))]) >= 0 for i in range(dim))
            ok = ok and not inside
    ctx.ok(ok, "boundary", "the simplices are not a closed, positively oriented, once-covering "
           "triangulation of the boundary on listed facets")
    vol = num(get(piece, "volume", "piece"), "volume")
    if dim == n:
        want = Num.of(Fraction(total, factorial(n) * D ** n))
        for L in lens:
            want = want * L
    else:
        want = Num()
    ctx.ok(vol == want, "volume", f"the triangulation gives volume {float(want):.6g}, not {float(vol):.6g}")

"""The tests' consistency check of certificates (docs/certificates.md), in exactgrasp's own exact
arithmetic (Fraction, numbers.Radical): every certificate of an analysis document proves the
claim beside it. ``check_document(doc)`` returns the failures as "where: what" strings (empty:
every certificate holds). This is the tests' oracle for the certificate writer, not a checker
independent of exactgrasp.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

from exactgrasp.core.friction import cone_columns
from exactgrasp.core.linalg import det, rank
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.polygon import make_polygon


def _dot(a, b):
    return sum((x * y for x, y in zip(a, b)), Fraction(0))


def _row_value(row, s):
    return row["c0"] + _dot(row["c"], s)


def _rows_combination(rows, y: dict):
    """sum_j y_j c_j (n-vector) and sum_j y_j c0_j."""
    n = len(next(iter(rows))["c"])
    v = [Fraction(0)] * n
    v0 = Fraction(0)
    for j, yj in y.items():
        v = [a + yj * b for a, b in zip(v, rows[j]["c"])]
        v0 += yj * rows[j]["c0"]
    return v, v0


class Failures(list):
    def need(self, ok: bool, where: str, what: str) -> None:
        if not ok:
            self.append(f"{where}: {what}")


def check_document(doc: dict) -> list[str]:
    """Every certificate of ``doc`` (schema.parse_analysis output, numbers exact)."""
    out = Failures()
    out.need(doc.get("certificates", {}).get("format") == "exactgrasp.certificates/1",
             "document", "no certificates format")
    poly = make_polygon([tuple(v) for v in doc["input"]["vertices"]])
    mus = doc["input"]["mu"]
    for c in doc["candidates"]:
        where = "candidate " + "-".join(map(str, c["edges"]))
        cert = c.get("certificate")
        out.need(cert is not None, where, "no certificate")
        if cert is None:
            continue
        if not c["graspable"]:
            _check_gordan(out, where, poly, mus, c["edges"], cert)
            continue
        _check_candidate(out, where, c)
        _check_epsilons(out, where, c, doc["edges"])
    return out


def _check_epsilons(out, where, c, edges) -> None:
    by_label = {e["label"]: e for e in edges}
    places = []
    if c["stable"] is not None and "epsilon" in c["stable"]:
        places.append((c["stable"]["epsilon"], c["stable"]["center"]))
    if c["icr"] is not None and "epsilon" in c["icr"]["best_piece"]:
        places.append((c["icr"]["best_piece"]["epsilon"], c["icr"]["best_piece"]["center"]))
    for eps, center in places:
        contact = {}
        for lab, li, Li in zip(c["edges"], center, c["lengths"]):
            e = by_label[lab]
            s = li / Li
            contact[str(lab)] = [a + s * (b - a) for a, b in zip(e["start"], e["end"])]
        out.extend(f"{where}: {f}" for f in check_epsilon(eps, contact, c["cone_edges"]))


def _check_gordan(out, where, poly, mus, labels, cert) -> None:
    y = cert["no_internal_force"]["y"]
    edges = [poly.edge(i) for i in labels]
    for col in cone_columns(edges, mus):
        out.need(y[0] * col.v[0] + y[1] * col.v[1] > 0, where, f"Gordan y fails on {col.name}")


def _check_candidate(out, where, c) -> None:
    L = c["lengths"]
    L2 = [Radical(x * x).as_fraction() for x in L]
    hs = {h["label"]: h for h in c["certificate"]["hyperplanes_s"]}
    for h in c["hyperplanes"]:
        row = hs[h["label"]]
        # unit form = t (c / L, c0), t > 0
        nl = [ci / Li for ci, Li in zip(row["c"], L)]
        k = next(i for i, x in enumerate(nl) if x != 0)
        t = h["normal"][k] / nl[k]
        out.need(t > 0 and all(a == t * b for a, b in zip(h["normal"], nl))
                 and h["offset"] == t * row["c0"], where, f"P{h['label']} not its s-form")
    for p in c["pieces"]:
        pw = f"{where} piece V^{p['side']}_{p['q']}{p['r']}"
        try:
            _check_piece(out, pw, p, hs, L, L2)
        except (IndexError, KeyError, TypeError, ZeroDivisionError) as e:
            out.append(f"{pw}: malformed certificate ({type(e).__name__}: {e})")


def _check_piece(out, where, p, hs, L, L2) -> None:
    cert = p["certificate"]
    rows = defining_rows(p, hs, len(L))
    n = len(L)
    if p["empty"]:
        y = cert["farkas"]
        v, v0 = _rows_combination(rows, dict(enumerate(y)))
        out.need(all(x >= 0 for x in y) and not any(v) and v0 < 0, where, "Farkas fails")
        return
    for key, idx in (("inequalities", cert["facets"]), ("equalities", cert["equalities"])):
        out.need(len(p[key]) == len(idx), where, f"{key} count")
        for h, j in zip(p[key], idx):
            out.need(h["offset"] == rows[j]["c0"]
                     and all(a == ci / Li for a, ci, Li in zip(h["normal"], rows[j]["c"], L)),
                     where, f"{key} entry is not constraint {j}")
    _check_class(out, where, p, cert, rows, n)
    _check_vertices(out, where, p, cert, rows, n, L)
    _check_boundary(out, where, p, cert, rows, n, L)
    for key, col in (("inscribed_ball", _nu), ("icr", _l1)):
        if key in p:
            _check_stages(out, f"{where} {key}", p, cert[key], rows, n, L, L2, col)


def defining_rows(p, hs, n) -> list[dict]:
    """The J = 2n + 2 defining constraints of piece V^side_qr in their documented order:
    ±P_q, ±P_r (side 1: P_q^+, P_r^-), then s_1 >= 0, 1 - s_1 >= 0, s_2 >= 0, ..."""
    sq, sr = (1, -1) if p["side"] == 1 else (-1, 1)
    rows = [{"c": [sg * x for x in hs[lab]["c"]], "c0": sg * hs[lab]["c0"]}
            for lab, sg in ((p["q"], sq), (p["r"], sr))]
    for i in range(n):
        e = [Fraction(int(j == i)) for j in range(n)]
        rows += [{"c": e, "c0": Fraction(0)}, {"c": [-x for x in e], "c0": Fraction(1)}]
    return rows


def _check_class(out, where, p, cert, rows, n) -> None:
    x = cert["point_s"]
    imp = set(cert["implicit"])
    for j, r in enumerate(rows):
        v = _row_value(r, x)
        out.need(v == 0 if j in imp else v > 0, where, f"point slack of constraint {j}")
    if imp:
        y = cert["implicit_multipliers"]
        v, v0 = _rows_combination(rows, dict(enumerate(y)))
        out.need(all(t >= 0 for t in y) and all(y[j] > 0 for j in imp) and not any(v)
                 and v0 == 0, where, "implicit multipliers fail")
    dim = n - (rank([rows[j]["c"] for j in sorted(imp)]) if imp else 0)
    out.need(dim == p["dimension"] and p["full_dimensional"] == (dim == n), where, "dimension")
    out.need(set(cert["equalities"]) <= imp, where, "equalities")
    if dim < n:
        _check_flat_hrep(out, where, cert, rows)


def _check_flat_hrep(out, where, cert, rows) -> None:
    """Dropped rows implied by the listed ones; each listed row needed (a witness point)."""
    ineq, eq = cert["facets"], cert["equalities"]
    listed = list(ineq) + list(eq)
    dropped = [m["constraint"] for m in cert["implied"]]
    out.need(sorted(dropped + listed) == list(range(len(rows))), where, "implied list")
    for m in cert["implied"]:
        y = dict(zip(ineq, m["inequalities"])) | dict(zip(eq, m["equalities"]))
        v, v0 = _rows_combination(rows, y)
        j = m["constraint"]
        out.need(all(x >= 0 for x in m["inequalities"]) and v == rows[j]["c"]
                 and rows[j]["c0"] >= v0, where, f"constraint {j} not implied")
    for j, x in zip(listed, cert["witnesses"]):
        others = all((_row_value(rows[k], x) == 0) if k in eq else (_row_value(rows[k], x) >= 0)
                     for k in listed if k != j)
        v = _row_value(rows[j], x)
        out.need(others and (v != 0 if j in eq else v < 0), where, f"row {j} witness")


def to_s(point_l, L) -> list:
    """s_i = l_i / L_i (rational when it is, as a Fraction)."""
    out = []
    for li, Li in zip(point_l, L):
        x = Radical(li) / Radical(Li)
        out.append(x.as_fraction() if x.is_rational() else x)
    return out


def _check_vertices(out, where, p, cert, rows, n, L) -> None:
    V = [to_s(v, L) for v in p["vertices"]]
    cert["_vertices_s"] = V  # for the boundary check
    out.need(len(V) == len(cert["vertex_tight"]), where, "vertex count")
    out.need(all(isinstance(x, Fraction) for v in V for x in v), where, "vertex not rational")
    for v, T in zip(V, cert["vertex_tight"]):
        out.need(all(_row_value(r, v) >= 0 for r in rows), where, "vertex infeasible")
        out.need(len(T) == n and all(_row_value(rows[j], v) == 0 for j in T)
                 and rank([rows[j]["c"] for j in T]) == n, where, "vertex tight set")
    d = p["dimension"]
    out.need(("facet_vertices" in cert) == p["full_dimensional"], where, "facet_vertices")
    for k, vs in enumerate(cert.get("facet_vertices", [])):
        j = cert["facets"][k]
        out.need(len(vs) == d and all(_row_value(rows[j], V[i]) == 0 for i in vs), where,
                 f"facet {k} vertices")
        if d > 1:
            diffs = [[a - b for a, b in zip(V[i], V[vs[0]])] for i in vs[1:]]
            out.need(rank(diffs) == d - 1, where, f"facet {k} vertices dependent")


def _check_boundary(out, where, p, cert, rows, n, L) -> None:
    b = cert["boundary"]
    V, apex, K, d = cert["_vertices_s"], b["apex_s"], b["coordinates"], p["dimension"]
    out.need(apex == cert["point_s"] and len(K) == d, where, "boundary apex / coordinates")
    S = [{"facet": g["facet"], "vertices": vs} for g in b["facets"] for vs in g["simplices"]]
    if d == 0:
        out.need(not S and len(V) == 1 and V[0] == apex, where, "a point piece")
        return
    vol = Fraction(0)
    signs = []
    for s in S:
        j = cert["facets"][s["facet"]]
        out.need(len(s["vertices"]) == d and j not in cert["implicit"]
                 and all(_row_value(rows[j], V[i]) == 0 for i in s["vertices"]), where,
                 "simplex off its facet")
        D = det([[V[i][k] - apex[k] for k in K] for i in s["vertices"]])
        signs.append(D)
        if d >= 2:
            out.need(D > 0, where, "simplex not positively oriented")
        vol += D
    if d == 1:
        out.need(len(S) == 2 and signs[0] * signs[1] < 0, where, "segment ends")
        return
    ridges: dict = {}
    for s in S:
        vs = s["vertices"]
        for drop in range(d):
            r = vs[:drop] + vs[drop + 1:]
            key = tuple(sorted(r))
            parity = _perm_parity(r, key) * (-1) ** drop
            ridges.setdefault(key, []).append(parity)
    out.need(all(sorted(v) == [-1, 1] for v in ridges.values()), where, "not a closed cycle")
    out.need(len({tuple(sorted(s["vertices"])) for s in S}) == len(S), where, "repeated simplex")
    if d == n:
        out.need(vol / math.factorial(n) * math.prod(L) == p["volume"], where, "volume")
    else:
        out.need(p["volume"] == 0, where, "volume of a flat piece")


def _perm_parity(seq, key) -> int:
    perm = [key.index(x) for x in seq]
    sign = 1
    for i, j in itertools.combinations(range(len(perm)), 2):
        if perm[i] > perm[j]:
            sign = -sign
    return sign


def _nu(row, L2):
    return sqrt(sum((c * c / l2 for c, l2 in zip(row["c"], L2)), Fraction(0)))


def _l1(row, L2):
    return sum((abs(c) * sqrt(1 / l2) for c, l2 in zip(row["c"], L2)), Radical(0))


def _check_stages(out, where, p, st, rows, n, L, L2, colf) -> None:
    doc = p[where.rsplit(" ", 1)[1]]
    c = to_s(doc["center"], L)
    value_key = "radius" if "radius" in doc else "half_width"
    out.need(st["stages"][0]["value"] == doc[value_key], where, "stage 1 value")
    facets = p["certificate"]["facets"]
    col = {j: colf(rows[j], L2) for j in facets}
    fixed: list = []
    last = None
    for k, s in enumerate(st["stages"]):
        r = s["value"]
        out.need(last is None or r > last, where, f"stage {k + 1} value not increasing")
        y = {m["constraint"]: m["y"] for m in s["multipliers"]}
        v, _ = _rows_combination(rows, y)
        out.need(not any(v) and all(y.get(j, 0) > 0 for j in s["tight"])
                 and set(y) <= set(s["tight"]) | set(fixed), where, f"stage {k + 1} multipliers")
        for j in s["tight"]:
            out.need(j in facets and j not in fixed and _row_value(rows[j], c) == col[j] * r,
                     where, f"stage {k + 1} facet {j} not at distance")
        fixed += s["tight"]
        final = k == len(st["stages"]) - 1  # after it nothing is left to fix: feasible only
        for j in facets:
            if j not in fixed:
                v = _row_value(rows[j], c)
                out.need(v >= col[j] * r if final else v > col[j] * r, where,
                         f"stage {k + 1} facet {j} not slack")
        last = r
    out.need(rank([rows[j]["c"] for j in fixed]) == n, where, "centre not a point")


def check_epsilon(eps: dict, contact, cone_edges) -> list[str]:
    """The epsilon certificate of one epsilon object (force closure or not)."""
    out = Failures()
    cert = eps["certificate"]
    W = cert["wrenches"]
    rho = eps["torque_scale"]
    ref = cert["reference"]
    for w, ce in zip(W, cone_edges):
        r = contact[ce["name"][1:-1]]
        e = ce["e"]
        tau = ((r[0] - ref[0]) * e[1] - (r[1] - ref[1]) * e[0]) / rho
        out.need(list(w) == [e[0], e[1], tau], ce["name"], "wrench formula")
    if eps["status"] != "force closure":
        N = cert["normal"]
        out.need(any(N) and all(_dot3(N, w) <= 0 for w in W) and eps["epsilon2"] == 0,
                 "epsilon", "normal fails")
        return out
    T = cert["triangles"]
    planes = []
    edges: dict = {}
    for t in T:
        a, b, cc = (W[i] for i in t)
        out.need(Radical(det([list(a), list(b), list(cc)])) > 0, "epsilon", "orientation")
        N = _cross3(_sub3(b, a), _sub3(cc, a))
        h = _dot3(N, a)
        out.need(all(_dot3(N, w) <= h for w in W), "epsilon", "triangle not supporting")
        planes.append((N, h))
        for x, y in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            edges.setdefault((min(x, y), max(x, y)), []).append(1 if x < y else -1)
    out.need(all(sorted(v) == [-1, 1] for v in edges.values()), "epsilon", "not closed")
    e2 = [h * h / _dot3(N, N) for N, h in planes]
    N, h = planes[cert["nearest"]]
    out.need(eps["epsilon2"] == min(e2) == h * h / _dot3(N, N), "epsilon", "nearest facet")
    return out


def _sub3(a, b):
    return [x - y for x, y in zip(a, b)]


def _cross3(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]

"""Direct checks of the polygon, the edges, the friction cones, the span vectors and the hyperplanes.

None of these needs a certificate: each claim is re-established from the input by a test that
is not the algorithm that produced it (simplicity by testing every pair of edges, extreme rays
by enumerating every support of at most three columns, hyperplanes by the paper's formula).
Everything is exact (:mod:`gfprcheck.numbers`); nothing is divided.
"""
from __future__ import annotations

from itertools import combinations

from .linalg import cross2, dot, parallel_positive, sgn, sub
from .numbers import Num
from .report import Ctx, get, num, vec


def _orient(a, b, c) -> int:
    return sgn(cross2(sub(b, a), sub(c, a)))


def _on_segment(a, b, p) -> bool:
    """p (collinear with a, b) lies on the closed segment ab."""
    return sgn(dot(sub(p, a), sub(p, b))) <= 0


def _segments_meet(a, b, c, d) -> bool:
    """Whether the closed segments ab and cd have a common point."""
    o1, o2, o3, o4 = _orient(a, b, c), _orient(a, b, d), _orient(c, d, a), _orient(c, d, b)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return (o1 == 0 and _on_segment(a, b, c)) or (o2 == 0 and _on_segment(a, b, d)) or \
        (o3 == 0 and _on_segment(c, d, a)) or (o4 == 0 and _on_segment(c, d, b))


def check_polygon(ctx: Ctx, verts) -> int:
    """Claim `polygon`: the input polygon is simple; returns its orientation (+1 ccw, -1 cw).

    Tested directly: at least 3 vertices, no two equal, two edges that are not neighbours have no
    common point, two neighbours meet only at their common vertex (they do not fold back onto
    each other). The orientation is the sign of the shoelace sum 2*area = sum v_i ⊗ v_{i+1},
    nonzero for a simple polygon. (The paper's edge directions t_i and the inward normals of the
    cone edges, eqs. 1 and 9, follow from it.)
    """
    n = len(verts)
    ok = n >= 3
    why = "fewer than 3 vertices"
    seg = [(verts[i], verts[(i + 1) % n]) for i in range(n)]
    for i, j in combinations(range(n), 2) if ok else []:
        if all(sgn(x - y) == 0 for x, y in zip(verts[i], verts[j])):
            ok, why = False, f"vertices {i + 1} and {j + 1} are equal"
            break
        if j == i + 1 or (i == 0 and j == n - 1):
            a, b, c = (seg[i][0], seg[i][1], seg[j][1]) if j == i + 1 else (seg[j][0], seg[0][0], seg[0][1])
            if _orient(a, b, c) == 0 and sgn(dot(sub(a, b), sub(c, b))) > 0:
                ok, why = False, f"edges {i + 1} and {j + 1} overlap"
                break
        elif _segments_meet(*seg[i], *seg[j]):
            ok, why = False, f"edges {i + 1} and {j + 1} intersect"
            break
    area2 = Num()
    for a, b in seg:
        area2 = area2 + cross2(a, b)
    ctx.ok(ok and sgn(area2) != 0, "polygon", why if not ok else "zero area")
    return 1 if sgn(area2) >= 0 else -1


def check_edges(ctx: Ctx, doc, verts) -> list:
    """Claim `edges`: edge i runs from vertex i to vertex i+1 with length L_i = |r_0(i+1) - r_0i|.

    Checked directly: labels 1..N in order, start and end the input vertices, L_i >= 0 and
    L_i^2 equal to the squared distance (eqs. 9-12). Returns the edges as (start, direction d, L)
    with d = end - start (so t_i = d / L_i).
    """
    edges = get(doc, "edges", "document", list)
    n = len(verts)
    ctx.ok(len(edges) == n, "edges", f"{len(edges)} edges for {n} vertices")
    out = []
    for i, e in enumerate(edges[:n]):
        where = f"edges[{i}]"
        s, t, L = vec(get(e, "start", where), where), vec(get(e, "end", where), where), \
            num(get(e, "length", where), where + ".length")
        a, b = verts[i], verts[(i + 1) % n]
        d = sub(b, a)
        good = get(e, "label", where, int) == i + 1 and s == a and t == b and \
            sgn(L) > 0 and L * L == dot(d, d)
        ctx.ok(good, "edges", f"edge {i + 1}: label, end points or length wrong")
        out.append((a, d, L))
    return out


def cone_directions(d, mu, orient: int) -> list:
    """The unnormalised friction cone edges n - mu t and n + mu t (one, n, when mu = 0), where
    n is the inward normal of an edge with direction d (scaled by L: positive factors only)."""
    n = [-d[1], d[0]] if orient > 0 else [d[1], -d[0]]
    if sgn(mu) == 0:
        return [n]
    return [[n[0] - mu * d[0], n[1] - mu * d[1]], [n[0] + mu * d[0], n[1] + mu * d[1]]]


def check_cone_edges(ctx: Ctx, cand, labels, edges, mus, orient) -> list:
    """Claim `cone_edges`: the columns of E1 (eqs. 1, 5), e_i1 ∝ n_i - mu_i t_i, e_i2 ∝ n_i + mu_i t_i.

    Each listed e is a unit vector and a positive multiple of the direction the convention
    gives (inward normal n_i of edge i from the orientation, the friction coefficient mu_i of
    that edge; a frictionless edge has the single edge n_i); names k<label><c> in finger order.
    Returns [(finger index, name, e)].
    """
    listed = get(cand, "cone_edges", "candidate", list)
    want = []
    for f, lab in enumerate(labels):
        for c, v in enumerate(cone_directions(edges[lab - 1][1], mus[lab - 1], orient)):
            want.append((f, f"k{lab}{c + 1}", v))
    ctx.ok(len(listed) == len(want), "cone_edges", f"{len(listed)} cone edges, expected {len(want)}")
    out = []
    for i, (ce, (f, name, v)) in enumerate(zip(listed, want)):
        e = vec(get(ce, "e", f"cone_edges[{i}]"), f"cone_edges[{i}].e")
        good = ce.get("name") == name and len(e) == 2 and dot(e, e) == 1 and parallel_positive(e, v)
        ctx.ok(good, "cone_edges", f"{ce.get('name')}: not the unit cone edge {name} of the convention")
        out.append((f, name, e))
    return out


def minimal_supports(cols) -> list:
    """Every minimal support of {k >= 0 : E1 k = 0} with its kernel vector, sorted by size then
    column indices. rank E1 <= 2, so a minimal support has at most 3 columns: two antiparallel
    columns, or three pairwise independent columns whose kernel vector (the 2x2 minors,
    Cramer) has one strict sign."""
    out = []
    for a, b in combinations(range(len(cols)), 2):
        ea, eb = cols[a], cols[b]
        if sgn(cross2(ea, eb)) == 0 and sgn(dot(ea, eb)) < 0:
            out.append(((a, b), [dot(eb, eb), -dot(ea, eb)]))
    for a, b, c in combinations(range(len(cols)), 3):
        v = [cross2(cols[b], cols[c]), cross2(cols[c], cols[a]), cross2(cols[a], cols[b])]
        s = [sgn(x) for x in v]
        if s in ([1, 1, 1], [-1, -1, -1]):
            out.append(((a, b, c), v if s[0] > 0 else [-x for x in v]))
    return out


def check_span_vectors(ctx: Ctx, cand, cones) -> list:
    """Claim `span_vectors`: the h_1j of eq. (7) are exactly the extreme rays of the cone of eq. (4).

    The checker enumerates the minimal supports itself (:func:`minimal_supports`) and requires
    the listed vectors to be those, in the convention's order (support size, then column
    indices), each of unit length, zero off its support and a positive multiple of the kernel
    vector there (so E1 h = 0, h >= 0, eqs. 4-8). Returns the listed vectors as lists of Nums.
    """
    listed = get(cand, "span_vectors", "candidate", list)
    names = [nm for _, nm, _ in cones]
    want = minimal_supports([e for _, _, e in cones])
    ctx.ok(len(listed) == len(want), "span_vectors",
           f"{len(listed)} span vectors listed, the cone has {len(want)} extreme rays")
    out = []
    for j, sv in enumerate(listed):
        where = f"span_vectors[{j}]"
        k = vec(get(sv, "k", where), where + ".k")
        out.append(k)
        if j >= len(want):
            continue
        sup, v = want[j]
        good = get(sv, "label", where, int) == j + 1 and sv.get("support") == [names[i] for i in sup] \
            and len(k) == len(names) and all(sgn(k[i]) == 0 for i in range(len(k)) if i not in sup) \
            and parallel_positive([k[i] for i in sup], v) and dot(k, k) == 1
        ctx.ok(good, "span_vectors", f"h_1{j + 1} (support {sv.get('support')}) is not the extreme ray "
               f"with support {[names[i] for i in sup]}")
    return out


def check_hyperplanes(ctx: Ctx, cand, labels, edges, cones, spans) -> list:
    """Claim `hyperplanes`: P_j = {l : (l^T A + b) h_1j = 0} (eqs. 13-19), normal the unit positive
    multiple of A h_1j and offset b h_1j over the same factor, so normal.l + offset >= 0 is P_j^+.

    Recomputed from the listed span vectors by the formula: with f_i = sum_c k_ic e_ic,
    (A h)_i = t_i ⊗ f_i and b h = sum_i r_0i ⊗ f_i (eqs. 14-18). t_i = d_i / L_i, so the check
    uses the positive multiple prod_j L_j of both (no division): the listed normal must be a
    unit positive multiple of it and offset * (normal . A'h) = b'h. Returns [(normal, offset)].
    """
    listed = get(cand, "hyperplanes", "candidate", list)
    ctx.ok(len(listed) == len(spans), "hyperplanes", f"{len(listed)} hyperplanes for {len(spans)} span vectors")
    lens = [edges[lab - 1][2] for lab in labels]
    out = []
    for j, hp in enumerate(listed):
        where = f"hyperplanes[{j}]"
        normal, offset = vec(get(hp, "normal", where), where + ".normal"), num(get(hp, "offset", where), where)
        out.append((normal, offset))
        if j >= len(spans):
            continue
        f = [[Num(), Num()] for _ in labels]
        for (i, _, e), kc in zip(cones, spans[j]):
            f[i] = [f[i][0] + kc * e[0], f[i][1] + kc * e[1]]
        a, b = [], Num()
        for i, lab in enumerate(labels):
            start, d, _ = edges[lab - 1]
            others = Num.of(1)
            for i2, L in enumerate(lens):
                others = others * L if i2 != i else others
            a.append(cross2(d, f[i]) * others)
            b = b + cross2(start, f[i])
        total = Num.of(1)
        for L in lens:
            total = total * L
        b = b * total
        nonzero = any(sgn(x) != 0 for x in a)
        good = hp.get("label") == j + 1 and len(normal) == len(labels) and nonzero and \
            dot(normal, normal) == 1 and parallel_positive(normal, a) and offset * dot(normal, a) == b
        ctx.ok(good, "hyperplanes", f"P_{j + 1} is not (l^T A + b) h_1{j + 1} = 0 scaled to a unit normal")
    return out

"""Certificate check of the Ferrari-Canny epsilon at a centre (docs/design.md, "Grasp quality").

epsilon is the distance from the origin to the boundary of W = conv{w_ic}, w_ic =
(e_ic, ((r_i - c) ⊗ e_ic) / rho), r_i the contact points at the centre (eq. 9), c the polygon's
area centroid, rho the torque scale. The checker recomputes c, rho (by default the largest
distance from c to a vertex) and every wrench from the already checked cone edges and centre,
then checks the certificate: a boundary triangulation of W (force closure) or a half-space
through the origin that holds W (epsilon = 0).
"""
from __future__ import annotations

from fractions import Fraction

from .linalg import cross2, dot, has_rank, sgn, sub
from .pieces import indices, rat, rats
from .report import Ctx, Malformed, get, num, vec

EPS_BOUND = Fraction(1, 10 ** 9)


def cross3(a, b) -> list:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def centroid_and_scale(verts) -> tuple:
    """The area centroid c of the polygon (sum (v_i + v_(i+1)) (v_i ⊗ v_(i+1)) / (3 * 2A)) and
    rho^2 = max |v - c|^2 (GraspIt!'s maxRadius). Rational inputs, so both are rational."""
    n = len(verts)
    a2, cx, cy = Fraction(0), Fraction(0), Fraction(0)
    for i in range(n):
        p, q = [x.rational() for x in verts[i]], [x.rational() for x in verts[(i + 1) % n]]
        w = p[0] * q[1] - p[1] * q[0]
        a2, cx, cy = a2 + w, cx + (p[0] + q[0]) * w, cy + (p[1] + q[1]) * w
    if a2 == 0:  # not a simple polygon (the polygon claim fails): no centroid
        return None, None
    c = [cx / (3 * a2), cy / (3 * a2)]
    rho2 = max((x.rational() - c[0]) ** 2 + (y.rational() - c[1]) ** 2 for x, y in verts)
    return c, rho2


def check_epsilon(ctx: Ctx, claim: str, eps, cones, contacts, ref) -> None:
    """Claims `<claim>` (the epsilon block), `<claim>_wrenches`, `<claim>_hull`.

    Wrenches: each is (e, tau) with tau * rho = (r_i - c) ⊗ e, rho^2 the default torque scale.
    Force closure: each triangle (i, j, k) has N = (w_j - w_i) x (w_k - w_i), h = N . w_i > 0
    and N . w <= h for every wrench (its plane supports W, the origin strictly inside), and every
    edge lies in exactly two triangles with opposite orientations. The triangles form an oriented
    cycle on the boundary with positive cones from the origin, so (as for the pieces' boundary)
    they cover the whole boundary: every facet plane of W is a triangle's plane. Hence
    epsilon^2 = min h^2 / |N|^2 over the triangles, attained by `nearest` (compared by cross
    multiplication), `facet` names wrenches spanning that plane, `facets` counts the distinct
    planes. Otherwise: N != 0 with N . w <= 0 for every wrench, so the origin is not interior and
    epsilon = 0. `bounds` lo <= epsilon <= hi with hi - lo <= 10^-9 are checked by squaring.
    """
    cert = get(eps, "certificate", claim, dict)
    c, rho2 = ref
    rho = num(get(eps, "torque_scale", claim), claim)
    ws = get(cert, "wrenches", claim, list)
    refc = rats(get(cert, "reference", claim), claim + ".reference")
    wr = [vec(w, f"{claim}.wrenches") for w in ws]
    ok = c is not None and refc == c and sgn(rho) > 0 and rho * rho == rho2 and len(wr) == len(cones)
    for w, (f, _, e) in zip(wr, cones) if ok else ():
        arm = sub(contacts[f], c)
        ok = ok and len(w) == 3 and w[0] == e[0] and w[1] == e[1] and w[2] * rho == cross2(arm, e)
    if not ctx.ok(ok, claim + "_wrenches", "the reference, torque scale or wrenches are not the convention's"):
        return
    # rho * w = (rho e, (r_i - c) ⊗ e): the same hull scaled by rho, so distances scale by rho
    w = [[rho * e[0], rho * e[1], cross2(sub(contacts[f], c), e)] for f, _, e in cones]
    e2 = num(get(eps, "epsilon2", claim), claim)
    status = get(eps, "status", claim, str)
    if status == "force closure":
        ok = _hull(ctx, claim, eps, cert, w, e2, rho2, [nm for _, nm, _ in cones])
    else:
        nv = vec(get(cert, "normal", claim), claim)
        ok = len(nv) == 3 and any(sgn(x) for x in nv) and all(sgn(dot(nv, v)) <= 0 for v in w) and e2 == 0
        ctx.ok(ok, claim + "_hull", "the normal does not hold the wrenches in a half-space through 0")
    lo, hi = (rat(b, claim + ".bounds") for b in get(eps, "bounds", claim, list)[:2])
    ok = 0 <= lo <= hi and hi - lo <= EPS_BOUND and lo * lo <= e2 <= hi * hi
    if "epsilon" in eps:
        ev = num(eps["epsilon"], claim)
        ok = ok and sgn(ev) >= 0 and ev * ev == e2 and eps.get("expression") == eps["epsilon"]["exact"]
    else:
        ok = ok and eps.get("expression") == f"sqrt({eps['epsilon2']['exact']})"
    ctx.ok(ok, claim, "bounds, epsilon or expression do not match epsilon^2")


def _hull(ctx, claim, eps, cert, w, e2, rho2, names) -> bool:
    tris = [indices(t, claim + ".triangles", len(w)) for t in get(cert, "triangles", claim, list)]
    near = get(cert, "nearest", claim, int)
    planes, edges, ok = [], {}, bool(tris) and 0 <= near < len(tris)
    for t in tris:
        if len(t) != 3:
            raise Malformed(f"{claim}.triangles: a triangle needs 3 indices")
        i, j, k = t
        N = cross3(sub(w[j], w[i]), sub(w[k], w[i]))
        h = dot(N, w[i])
        side = [sgn(dot(N, v) - h) for v in w] if ok else [1]
        ok = ok and sgn(h) > 0 and all(g <= 0 for g in side)
        planes.append((N, h, frozenset(m for m, g in enumerate(side) if g == 0)))  # the wrenches on it
        for a, b in ((i, j), (j, k), (k, i)):
            edges.setdefault((min(a, b), max(a, b)), []).append(1 if a < b else -1)
    ok = ok and all(len(o) == 2 and sum(o) == 0 for o in edges.values())
    if not ctx.ok(ok, claim + "_hull", "the triangles are not a closed supporting boundary of the hull"):
        return False
    Nn, hn, on_near = planes[near]
    nn2 = dot(Nn, Nn)
    ok = all(hn * hn * dot(N, N) <= h * h * nn2 for N, h, _ in planes)  # (h/|N|)^2 minimal
    ok = ok and e2 * nn2 * rho2 == hn * hn  # w was scaled by rho: distances too
    on = {names[m] for m in on_near}
    fac = get(eps, "facet", claim, list)
    idx = [names.index(x) for x in fac if x in names]
    ok = ok and set(fac) <= on and len(idx) == len(fac) and \
        has_rank([sub(w[m], w[idx[0]]) for m in idx[1:]], 2)
    distinct = []  # two triangles' planes are one when each triangle lies on the other's plane
    for t, (N, h, on_t) in zip(tris, planes):
        if not any(on2.issuperset(t) for on2 in distinct):
            distinct.append(on_t)
    ok = ok and get(eps, "facets", claim, int) == len(distinct)
    return ctx.ok(ok, claim + "_nearest", "epsilon^2 is not the squared distance to the nearest facet plane")

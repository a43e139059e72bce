"""The Stable GFPR, the candidate ranking and the contact regions (eq. 53 and its tie-breaks).

These claims are exact comparisons of values the other checks certify (radii, half-widths,
volumes), so the checker makes the comparisons itself: no certificate is needed.
Tie-breaks (docs/design.md): larger radius, then larger volume, then the smaller (q, r, side)
for pieces and the smaller tuple of edge labels for candidates. A recorded tie is every other
entry whose radius is below the chosen one by at most 10^-6 of it, with its exact gap, in
ranking order.
"""
from __future__ import annotations

from fractions import Fraction
from functools import cmp_to_key

from .linalg import sgn
from .report import Ctx, get, num, vec

TIE = Fraction(1, 10 ** 6)


def _rank(entries):
    """entries [(key tuple, value, volume)] sorted best first (exact comparisons)."""
    def cmp(a, b):
        return sgn(b[1] - a[1]) or sgn(b[2] - a[2]) or (-1 if a[0] < b[0] else 1 if a[0] > b[0] else 0)
    return sorted(entries, key=cmp_to_key(cmp))


def check_ties(ctx: Ctx, claim: str, listed, ranked, names) -> None:
    """Claim `<claim>`: the recorded ties are exactly the runners-up within 10^-6 of the
    winner's value, in ranking order, each with its exact gap."""
    best = ranked[0][1]
    want = [(e[0], best - e[1]) for e in ranked[1:] if best - e[1] <= best * TIE]
    got = [(tuple(get(t, k, claim) for k in names) if len(names) > 1 else tuple(get(t, names[0], claim)),
            num(get(t, "radius_gap", claim), claim)) for t in listed]
    ok = len(got) == len(want) and all(a[0] == b[0] and a[1] == b[1] for a, b in zip(got, want))
    ctx.ok(ok, claim, f"the recorded ties are not the {len(want)} entries within 10^-6")


def check_stable(ctx: Ctx, cand, full, lens, edges, labels) -> tuple | None:
    """Claims `stable`, `stable_ties`, `contact_points`: the Stable GFPR is the full-dimensional
    piece with the largest certified radius (eq. 53), ties broken by the larger volume, then
    the smaller (q, r, side); its radius, volume and centre are that piece's; the contact
    points r_i = r_0i + l_i t_i (eq. 9) at its centre. `full` maps (q, r, side) to
    (radius, volume, center). Returns (radius, volume, key) of the stable piece or None."""
    st = cand.get("stable")
    if not full:
        ctx.ok(st is None, "stable", "a Stable GFPR is named but no piece is full-dimensional")
        return None
    ranked = _rank([(k, v[0], v[1]) for k, v in full.items()])
    key = ranked[0][0]
    if not ctx.ok(isinstance(st, dict) and (st.get("q"), st.get("r"), st.get("side")) == key, "stable",
                  f"the largest ball is in piece {key}"):
        return ranked[0][1], ranked[0][2], key
    r, vol, c = full[key]
    ctx.ok(num(get(st, "radius", "stable"), "stable") == r and num(get(st, "volume", "stable"), "stable") == vol
           and vec(get(st, "center", "stable"), "stable") == c, "stable", "radius, volume or centre not the piece's")
    check_ties(ctx, "stable_ties", get(st, "ties", "stable", list), ranked, ("q", "r", "side"))
    cps = get(st, "contact_points", "stable", list)
    ctx.ok(len(cps) == len(labels) and all(on_edge(vec(p, "contact_points"), edges[lab - 1], li, L)
                                           for p, lab, li, L in zip(cps, labels, c, lens)),
           "contact_points", "not r_0i + l_i t_i at the stable centre")
    return r, vol, key


def on_edge(point, edge, l, L) -> bool:
    """point == r_0 + l t with t = d / L, checked as L (point - r_0) == l d."""
    start, d, _ = edge
    return len(point) == 2 and all(L * (p - s) == l * di for p, s, di in zip(point, start, d))


def check_icr(ctx: Ctx, cand, cubes, stable, lens, edges, labels) -> None:
    """Claims `icr_best_piece`, `icr_stable_ball`, `icr_intervals`: the best piece's cube is the
    largest certified cube (ties: larger volume, then smaller (q, r, side)); the cube inside the
    stable ball has w = r / sqrt(n) (w >= 0, n w^2 = r^2) and the ball's centre; each finger's
    interval is [c_i - w, c_i + w] with end points r_0i + l t_i. `cubes` maps (q, r, side) to
    (half_width, volume, center)."""
    icr = cand.get("icr")
    if not cubes:
        ctx.ok(icr is None, "icr_best_piece", "a cube is named but no piece is full-dimensional")
        return
    ranked = _rank([(k, v[0], v[1]) for k, v in cubes.items()])
    bp = get(icr, "best_piece", "icr", dict)
    key = (bp.get("q"), bp.get("r"), bp.get("side"))
    w, vol, c = cubes.get(key, (None, None, None))
    ctx.ok(key == ranked[0][0] and num(get(bp, "half_width", "icr"), "icr") == w and
           num(get(bp, "volume", "icr"), "icr") == vol and vec(get(bp, "center", "icr"), "icr") == c,
           "icr_best_piece", f"the largest cube is in piece {ranked[0][0]}")
    _intervals(ctx, bp, w, c, lens, edges, labels)
    if stable is None:
        return
    sb = get(icr, "stable_ball", "icr", dict)
    ws, cs = num(get(sb, "half_width", "stable_ball"), "stable_ball"), vec(get(sb, "center", "stable_ball"), "stable_ball")
    r, center = stable
    ctx.ok(sgn(ws) >= 0 and ws * ws * len(labels) == r * r and cs == center, "icr_stable_ball",
           "the cube is not the largest one inside the stable ball (w = r / sqrt(n))")
    _intervals(ctx, sb, ws, cs, lens, edges, labels)


def _intervals(ctx, block, w, c, lens, edges, labels) -> None:
    ivs = get(block, "intervals", "icr", list)
    ok = len(ivs) == len(labels) and w is not None
    for iv, lab, ci, L in zip(ivs, labels, c or [], lens):
        a, b = num(get(iv, "from", "interval"), "interval"), num(get(iv, "to", "interval"), "interval")
        ok = ok and iv.get("label") == lab and a == ci - w and b == ci + w and \
            on_edge(vec(get(iv, "from_point", "interval"), "interval"), edges[lab - 1], a, L) and \
            on_edge(vec(get(iv, "to_point", "interval"), "interval"), edges[lab - 1], b, L)
    ctx.ok(ok, "icr_intervals", "an interval is not [c_i - w, c_i + w] on its edge")


def check_best(ctx: Ctx, doc, stables) -> None:
    """Claims `best`, `best_ties`: `best` is the candidate ranked first by stable radius, then
    stable volume, then the smaller tuple of edge labels, with that candidate's radius, cube
    half-width and epsilon^2. `stables` maps an edge tuple to (radius, volume, cand)."""
    best = doc.get("best")
    if not stables:
        ctx.ok(best is None, "best", "a best candidate is named but none has a Stable GFPR")
        return
    rank_by = best.get("rank_by") if isinstance(best, dict) else None
    if not ctx.ok(rank_by == "ball", "best", f"ranking by {rank_by!r} is not checked (only 'ball')"):
        return
    ranked = _rank([(k, v[0], v[1]) for k, v in stables.items()])
    key = ranked[0][0]
    cand = stables[key][2]
    st = cand["stable"]
    ok = tuple(best.get("edges", ())) == key and (best.get("q"), best.get("r"), best.get("side")) == \
        (st["q"], st["r"], st["side"]) and num(get(best, "radius", "best"), "best") == stables[key][0] and \
        num(get(best, "icr_half_width", "best"), "best") == num(cand["icr"]["best_piece"]["half_width"], "icr")
    if "epsilon2" in best and st.get("epsilon"):
        ok = ok and num(best["epsilon2"], "best") == num(st["epsilon"]["epsilon2"], "epsilon")
    ctx.ok(ok, "best", f"the first candidate of the ranking is {'-'.join(map(str, key))}")
    ties = [dict(t, edges=tuple(t.get("edges", ()))) for t in get(best, "ties", "best", list)]
    check_ties(ctx, "best_ties", ties, ranked, ("edges",))

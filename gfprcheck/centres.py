"""Certificate checks of a piece's inscribed ball (eqs. 39-52) and its cube, stage by stage.

Both are the canonical lexicographic max-min centre over the piece's facets j (rows
c_j . s + c0_j >= 0 in s, a_j = c_j / L_i in arc length): maximise t subject to
c_j . s + c0_j >= t * w_j, where w_j = nu_j = |a_j| (the ball: arc-length distance, eq. 46) or
w_j = m_j = sum_i |a_ji| (the cube {|l_i - c_i| <= t}: its worst corner); then, among the optimal
centres, fix the facets tight at all of them and maximise the same over the others; repeat
until the centre is unique.

Stage k certificate: value r_k, the facets F_k it fixes, and multipliers y over
F_1 u ... u F_k with y > 0 on F_k and sum y_j c_j = 0. For every centre s kept by the earlier
stages the facets of F_1..F_(k-1) have fixed slacks, so sum_{F_k} y_j (c_j . s + c0_j) is a
constant C; the certificate's centre makes it r_k sum_{F_k} y_j w_j, and any s with all
remaining slacks >= t w_j gives C >= t sum_{F_k} y_j w_j: so t <= r_k (the LP duality bound),
with equality only when every facet of F_k is tight. The centre attains r_k with F_k tight and
every later facet strictly slacker, and r_1 < r_2 < ..., so F_k is exactly the set tight at
every optimum (a facet tight at all of them, left out, would cap the next stage at r_k). The
rows of F_1..F_last have rank n: the last stage has one point, the centre.
"""
from __future__ import annotations

from fractions import Fraction

from .linalg import has_rank
from .numbers import Num
from .pieces import combination, indices, rat, slack
from .report import Ctx, get, num, vec


def ball_weights(rows, lens2) -> list:
    """nu_j = |a_j| = sqrt(sum_i c_ji^2 / L_i^2), exact (L_i^2 is rational)."""
    return [Num.sqrt_frac(sum((x * x / L2 for x, L2 in zip(c, lens2)), Fraction(0))) for c, _ in rows]


def cube_weights(rows, lens, lens2) -> list:
    """m_j = sum_i |c_ji| / L_i = sum_i |c_ji| L_i / L_i^2."""
    out = []
    for c, _ in rows:
        m = Num()
        for x, L, L2 in zip(c, lens, lens2):
            m = m + L * (abs(x) / L2)
        out.append(m)
    return out


def check_stages(ctx: Ctx, claim: str, block, cert, rows, facets, weights, lens, n: int) -> list:
    """Claim `<claim>` (`inscribed_ball` or `icr`): the document's value (radius r_c of eq. 52,
    resp. cube half-width) is the optimum and its centre the canonical centre (module
    docstring). `block` is the document's {"radius"|"half_width", "center"}. Returns the centre
    in s-coordinates."""
    key = "radius" if claim == "inscribed_ball" else "half_width"
    value, center = num(get(block, key, claim), claim), vec(get(block, "center", claim), claim)
    stages = get(cert, "stages", claim, list)
    try:  # the centre in s-coordinates: c_i / L_i (it may hold square roots)
        cs = [x.over(L) for x, L in zip(center, lens)]
    except ValueError:
        cs = [Num() for _ in center]
        ok = False
    else:
        ok = True
    ok = ok and len(cs) == n == len(center) and bool(stages)
    fixed: list[int] = []
    vals = []
    slacks = {j: slack(rows[j], cs) for j in facets}
    for k, st in enumerate(stages):
        w = f"{claim}.stages[{k}]"
        r = num(get(st, "value", w), w)
        F = indices(get(st, "tight", w), w + ".tight", len(rows))
        ys = get(st, "multipliers", w, list)
        y = [Fraction(0)] * len(rows)
        for m in ys:
            y[indices([get(m, "constraint", w, int)], w, len(rows))[0]] += rat(get(m, "y", w), w)
        used = [j for j in range(len(rows)) if y[j] != 0]
        c, _ = combination(rows, y)
        ok = ok and F and set(F) <= set(facets) and not set(F) & set(fixed) and \
            set(used) <= set(fixed) | set(F) and all(y[j] > 0 for j in F) and all(x == 0 for x in c) and \
            all(slacks[j] == r * weights[j] for j in F) and (not vals or vals[-1] < r)
        fixed += F
        vals.append(r)
    ok = ok and vals[0] == value and has_rank([rows[j][0] for j in fixed], n) and \
        all(slacks[j] >= vals[-1] * weights[j] for j in facets if j not in fixed) if vals else False
    ctx.ok(ok, claim, f"the stages do not certify {key} {float(value):.6g} and its canonical centre")
    return cs

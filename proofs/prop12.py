"""Propositions 1 and 2 (eqs. 22-24, 29-31) and the shape of the GFPR.

Human proof (every m >= 2). Fix l and write g_j = g_j(l) = (l^T A + b) h_1j. Eq. (29) asks for
alpha >= 0, not all zero, with sum_j alpha_j g_j = 0; scaling, sum alpha = 1. So l ∈ W_l iff 0
is a convex combination of g_1..g_m, iff min_j g_j <= 0 <= max_j g_j. If that holds take q
with g_q = max >= 0 and r with g_r = min <= 0; if q = r then all g_j = 0 and any pair works;
so l ∈ P_q^+ ∩ P_r^- = U^1_qr for some q != r. Conversely l ∈ U^1_qr gives g_q >= 0 >= g_r
and alpha_q = -g_r, alpha_r = g_q (or alpha_q = 1 if both vanish) is a witness. With m = 2
this is Proposition 1; intersecting with the box gives eq. (31), since ∩ distributes over ∪.
The negation of "min g <= 0" is "all g_j > 0", so

    GFPR = box \\ (C+ ∪ C-),   C± = {l : ±g_j(l) > 0 for all j}   (two open convex polyhedra).

Without "alpha not all zero" (as eq. 29 is printed) alpha = 0 makes W_l = R^n; for m = 1 the
union (30) is empty while W_l = P_1.

Machine checks: z3 on the quantified statements over the reals (direct for small m; for every
m up to 8 split into the universal direction and explicit witnesses), and an exact
instance-level check that membership in the union of the pieces equals an exact LP in alpha.
"""

from __future__ import annotations

import random
import time

from proofs.common import Result, alpha_lp, paper_candidate, random_instances, sample_points

__all__ = ["z3_prop1", "z3_prop2_direct", "z3_prop2_split", "z3_without_nonzero",
           "z3_minmax", "instance_check", "run"]


def _z3():
    import z3

    return z3


def z3_prop1() -> tuple[str, float]:
    """Prop. 1 as one quantified formula over the reals; returns (z3 answer to the negation, s)."""
    z3 = _z3()
    gq, gr, aq, ar = z3.Reals("g_q g_r alpha_q alpha_r")
    lhs = z3.Exists([aq, ar], z3.And(aq >= 0, ar >= 0, z3.Or(aq > 0, ar > 0),
                                     aq * gq + ar * gr == 0))
    rhs = z3.Or(z3.And(gq >= 0, gr <= 0), z3.And(gq <= 0, gr >= 0))
    s = z3.Solver()
    s.add(z3.Not(z3.ForAll([gq, gr], lhs == rhs)))
    t = time.perf_counter()
    ans = s.check()
    return str(ans), time.perf_counter() - t


def _parts(m: int):
    z3 = _z3()
    g = [z3.Real(f"g{j}") for j in range(1, m + 1)]
    a = [z3.Real(f"alpha{j}") for j in range(1, m + 1)]

    def body(al):
        return z3.And(*[x >= 0 for x in al], z3.Or(*[x > 0 for x in al]),
                      z3.Sum([x * y for x, y in zip(al, g)]) == 0)

    union = z3.Or(*[z3.And(g[q] >= 0, g[r] <= 0) for q in range(m) for r in range(m) if q != r])
    return z3, g, a, body, union


def z3_prop2_direct(m: int, timeout_ms: int = 60000) -> tuple[str, float]:
    """Prop. 2 for m hyperplanes as one quantified formula (the negation should be unsat)."""
    z3, g, a, body, union = _parts(m)
    s = z3.Solver()
    s.set(timeout=timeout_ms)
    s.add(z3.Not(z3.ForAll(g, z3.Exists(a, body(a)) == union)))
    t = time.perf_counter()
    ans = s.check()
    return str(ans), time.perf_counter() - t


def z3_prop2_split(m: int) -> tuple[str, str, float]:
    """Prop. 2 for m hyperplanes in two parts (both negations should be unsat).

    (=>) forall g, alpha: body(alpha) -> union(g): a universal statement, so its negation is
         existential and decided by z3's nonlinear real arithmetic.
    (<=) for every ordered pair q != r: g_q >= 0 >= g_r -> body(w_qr(g)) with the explicit
         witness alpha_q = -g_r (1 if g_q = g_r = 0), alpha_r = g_q, other alpha_j = 0; this
         proves forall g: union(g) -> exists alpha body(alpha).
    """
    z3, g, a, body, union = _parts(m)
    t = time.perf_counter()
    s = z3.Solver()
    s.add(body(a), z3.Not(union))
    fwd = str(s.check())
    back = "unsat"
    for q in range(m):
        for r in range(m):
            if q == r:
                continue
            both0 = z3.And(g[q] == 0, g[r] == 0)
            wit = [z3.If(both0, z3.RealVal(1), -g[r]) if j == q else
                   (g[q] if j == r else z3.RealVal(0)) for j in range(m)]
            s = z3.Solver()
            s.add(g[q] >= 0, g[r] <= 0, z3.Not(body(wit)))
            ans = str(s.check())
            if ans != "unsat":
                back = ans
    return fwd, back, time.perf_counter() - t


def z3_without_nonzero(m: int):
    """Without "alpha not all zero" eq. (29) holds for every g: z3 finds g outside the union."""
    z3, g, a, body, union = _parts(m)
    s = z3.Solver()
    s.add(z3.And(*[x >= 0 for x in a]), z3.Sum([x * y for x, y in zip(a, g)]) == 0,
          z3.Not(union))
    ans = s.check()
    model = s.model() if ans == z3.sat else None
    gs = [model.eval(x, model_completion=True) for x in g] if model is not None else None
    return str(ans), gs


def z3_minmax(m: int) -> str:
    """union over q != r of {g_q >= 0, g_r <= 0}  <=>  min g <= 0 <= max g  (m >= 2)."""
    z3, g, a, body, union = _parts(m)
    mm = z3.And(z3.Or(*[x <= 0 for x in g]), z3.Or(*[x >= 0 for x in g]))
    s = z3.Solver()
    s.add(z3.Not(union == mm))
    return str(s.check())


def _in_union(cand, s) -> bool:
    return any(pr.piece.contains_s(s) for pr in cand.pieces)


def instance_check(cand, rng: random.Random, count: int) -> dict:
    """On ``count`` sampled rational points: union of pieces (regions.py) == box and exact
    alpha-LP (eq. 29) == box minus C+ and C- (min/max). Returns counts; raises on a mismatch."""
    out = {"points": 0, "in_gfpr": 0, "boundary": 0}
    for s in sample_points(cand, rng, count):
        g = [h.g_s(s) for h in cand.hyperplanes]
        in_box = all(0 <= x <= 1 for x in s)
        union = _in_union(cand, s)
        lp = in_box and alpha_lp(g)
        two_sets = in_box and not all(x > 0 for x in g) and not all(x < 0 for x in g)
        if not (union == lp == two_sets):
            raise AssertionError(f"mismatch at s = {s}: union {union}, LP {lp}, "
                                 f"box minus C+- {two_sets}")
        out["points"] += 1
        out["in_gfpr"] += union
        out["boundary"] += union and any(x == 0 for x in g)
    return out


def run(quick: bool = False, keys=None) -> list[Result]:
    parts = (("prop1", _run_prop1), ("prop2", _run_prop2), ("eq31", _run_eq31))
    return [f(quick) for k, f in parts if keys is None or k in keys]


def _run_prop1(quick: bool) -> Result:
    ans, t = z3_prop1()
    r1 = Result("prop1", "W_qr = U^1_qr ∪ U^2_qr for two span vectors (alpha not both 0)",
                "Prop. 1, eqs. (22)-(24)",
                "proved (z3, quantified over the reals) + general proof" if ans == "unsat"
                else f"NOT PROVED (z3: {ans})")
    r1.details.append(f"z3: not(forall g_q, g_r: (exists alpha_q, alpha_r >= 0, not both 0, "
                      f"alpha_q g_q + alpha_r g_r = 0) <=> U^1 ∪ U^2) is {ans}  ({t:.3f} s)")
    r1.seconds = t
    return r1


def _run_prop2(quick: bool) -> Result:
    t0 = time.perf_counter()
    ms = range(2, 6 if quick else 9)
    r2 = Result("prop2", "W_l = union over q != r of U_qr (alpha >= 0, not all 0), any m >= 2",
                "Prop. 2, eq. (30)", "")
    ok = True
    for m in ms:
        fwd, back, t = z3_prop2_split(m)
        ok = ok and fwd == back == "unsat"
        mm = z3_minmax(m)
        ok = ok and mm == "unsat"
        r2.details.append(f"m = {m}: (=>) {fwd}, (<=) {back} by witnesses, "
                          f"union <=> min g <= 0 <= max g: {mm}  ({t:.3f} s)")
    for m in ((2, 3) if quick else (2, 3, 4, 5, 6)):   # m = 7 times out (120 s)
        ans, t = z3_prop2_direct(m)
        ok = ok and ans == "unsat"
        r2.details.append(f"m = {m}: one quantified formula (forall g: exists alpha ... <=> "
                          f"union), negation {ans}  ({t:.3f} s)")
    ans, gs = z3_without_nonzero(3)
    r2.details.append(f"without 'alpha not all 0' (eq. 29 as printed) the equivalence fails: "
                      f"z3 {ans}, e.g. g = {gs} (alpha = 0 balances everything)")
    r2.details.append("m = 1: the union (30) is empty but W_l = P_1 (the proposition needs m >= 2)")
    r2.status = (f"proved (z3 for m = 2..{max(ms)}) + general proof for every m >= 2"
                 if ok else "NOT PROVED")
    r2.seconds = time.perf_counter() - t0
    return r2


def _run_eq31(quick: bool) -> Result:
    """eq. (31) and 'box minus two convex sets', exact, at instance level."""
    t0 = time.perf_counter()
    rng = random.Random(31)
    tot = {"points": 0, "in_gfpr": 0, "boundary": 0}
    ninst = 0
    paper = [paper_candidate(c) for c in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4))]
    insts = [("paper " + "-".join(map(str, c.labels)), c) for c in paper]
    for kind, fingers, count in (("convex", 3, 3 if quick else 12),
                                 ("nonconvex", 3, 2 if quick else 10),
                                 ("convex", 2, 2 if quick else 8)):
        for pts, mu, cand in random_instances(100 + fingers, count, kind, fingers):
            insts.append((f"{kind} {pts} mu={mu} {cand.labels}", cand))
    for name, cand in insts:
        c = instance_check(cand, rng, 20 if quick else 60)
        ninst += 1
        for k in tot:
            tot[k] += c[k]
    r3 = Result("eq31", "GFPR = union of V^1_qr, V^2_qr = box minus C+ and C- "
                "(C± = {±g_j > 0 all j}, open convex)", "eq. (31); sections 3.2-3.3",
                "proved + machine-checked (exact LP in alpha vs pieces)")
    r3.details.append(f"{ninst} candidates (4 of the paper's object, random convex/non-convex "
                      f"2- and 3-finger instances), {tot['points']} rational points "
                      f"({tot['in_gfpr']} in the GFPR, {tot['boundary']} of them on some P_j): "
                      f"union of pieces == exact alpha-LP == box minus C± at every point")
    r3.seconds = time.perf_counter() - t0
    return r3

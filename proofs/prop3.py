"""Proposition 3 (eqs. 32-36) and the non-parallel assumption in its proof.

(32)-(36) say P_q^+ ∩ P_r^- ∩ P_s^± ⊂ P_q^+ ∩ P_r^- (and the same with the signs of q, r
swapped): the intersection of a set with one more half-space is a subset of it. This is true for
any sets whatsoever; in particular it needs no assumption on P_s being parallel or not to P_q or
P_r, and the same holds for any number of extra half-spaces ("by the same way ... plural
hyperplanes"). The z3 check below states it for real values g_q, g_r, g_s (pointwise, so for
every l) and for up to 6 extra half-spaces of either sign.

What "P_s not parallel to P_q or P_r" buys in the paper is only that P_s really cuts U^1_qr into
two nonempty parts; with P_s ∥ P_q one of U^11_qr, U^12_qr may equal U^1_qr and the other be
empty. The paper's own example has P_1 ∥ P_2 (g_1 and g_2 are positive multiples of
l_2 + l_4 - 17/2 and l_2 + l_4 - 7/2): V^1_12 = P_1^+ ∩ P_2^- is empty (eq. 62), V^2_12 is the slab
7/2 <= l_2 + l_4 <= 17/2 in the box, and e.g. V^1_13 ∩ P_2^+ = V^1_13 while
V^1_13 ∩ P_2^- is empty; the inclusions hold all the same. Parallelism matters elsewhere: the
slab makes the Chebyshev centre of V^2_12 non-unique (section 4.3 check), some (n+1)-subsets of
the paper's enumeration are singular, and P_2 is redundant in K+ = {all g_j >= 0} (P_1 in K-).
"""

from __future__ import annotations

import time

from exactgrasp.core.linalg import rank
from exactgrasp.core.regions import box_constraints, half_space, make_polytope
from proofs.common import Result, paper_candidate

__all__ = ["z3_subsets", "parallel_facts", "run"]


def z3_subsets(extra: int = 6) -> tuple[str, float]:
    """(32)-(36) and the 'plural hyperplanes' extension, as validity checks over the reals."""
    import z3

    gq, gr = z3.Reals("g_q g_r")
    gs = [z3.Real(f"g_s{k}") for k in range(extra)]
    sg = [z3.Bool(f"plus_{k}") for k in range(extra)]   # which side of P_s_k
    claims = []
    for side_q, side_r in ((1, -1), (-1, 1)):
        base = z3.And(side_q * gq >= 0, side_r * gr >= 0)
        for s_sign in (1, -1):       # eqs. (32)-(35): one extra hyperplane P_s
            claims.append(z3.Implies(z3.And(base, s_sign * gs[0] >= 0), base))
        more = z3.And(base, *[z3.If(b, g >= 0, g <= 0) for b, g in zip(sg, gs)])
        claims.append(z3.Implies(more, base))
        # the two parts cover U^1_qr (P_s^+ ∪ P_s^- = R^n)
        claims.append(z3.Implies(base, z3.Or(z3.And(base, gs[0] >= 0), z3.And(base, gs[0] <= 0))))
    s = z3.Solver()
    s.add(z3.Not(z3.And(*claims)))
    t = time.perf_counter()
    ans = str(s.check())
    return ans, time.perf_counter() - t


def _polytope_dim(halfspaces, lengths2):
    """Affine dimension (-1: empty) and vertices of the half-spaces ∩ unit box (regions)."""
    p = make_polytope(list(halfspaces) + box_constraints(lengths2), lengths2)
    return p.dimension, p.vertices_s


def parallel_facts() -> dict:
    """Exact facts about P_1 ∥ P_2 in the paper's candidate 1-2-4."""
    cand = paper_candidate((1, 2, 4))
    h = {x.label: x for x in cand.hyperplanes}
    h1, h2, h3 = h[1], h[2], h[3]
    par = rank([list(h1.c), list(h2.c)]) == 1
    lam = next(a / b for a, b in zip(h1.c, h2.c) if b != 0)   # c1 = lam * c2
    # g1 = lam*g2 + (c0_1 - lam*c0_2)
    shift = h1.c0 - lam * h2.c0
    L2 = h1.lengths2
    pieces = {pr.piece.key: pr.piece for pr in cand.pieces}
    half = half_space
    d_v1_13_p2p, v_a = _polytope_dim([half(h1, 1), half(h3, -1), half(h2, 1)], L2)
    d_v1_13_p2m, _ = _polytope_dim([half(h1, 1), half(h3, -1), half(h2, -1)], L2)
    v1_13 = pieces[(1, 3, 1)]
    same = tuple(v_a) == tuple(v1_13.vertices_s)
    # the offsets in l: g_j / |normal| = n . l + offset  with unit normal (0, 1/sqrt2, 1/sqrt2)
    return {"parallel": par, "lambda": lam, "shift": shift,
            "V1_12_empty": pieces[(1, 2, 1)].empty,
            "V2_12_dim": pieces[(1, 2, 2)].dimension,
            "V1_13_and_P2plus_equals_V1_13": same, "V1_13_and_P2plus_dim": d_v1_13_p2p,
            "V1_13_and_P2minus_dim": d_v1_13_p2m,
            "normal_1": h1.c, "offset_1": h1.c0, "normal_2": h2.c, "offset_2": h2.c0}


def run(quick: bool = False, keys=None) -> list[Result]:
    ans, t = z3_subsets(3 if quick else 6)
    r = Result("prop3", "P_q^+ ∩ P_r^- ∩ (more half-spaces) ⊂ U^1_qr, likewise U^2_qr",
               "Prop. 3, eqs. (32)-(36)",
               "proved (trivial set inclusion; z3) — needs no non-parallel assumption"
               if ans == "unsat" else f"NOT PROVED ({ans})")
    r.details.append(f"z3: negation of (32)-(36), of the version with up to "
                     f"{3 if quick else 6} extra half-spaces and of 'the two parts cover "
                     f"U^1_qr' is {ans}  ({t:.3f} s)")
    r.seconds = t
    t0 = time.perf_counter()
    f = parallel_facts()
    p = Result("parallel", "proof of Prop. 3 assumes P_s not parallel to P_q, P_r; the paper's "
               "example has P_1 ∥ P_2", "proof of Prop. 3; eqs. (58)-(59), (62)",
               "assumption unnecessary for (32)-(36); violated by the paper's own example")
    ok = (f["parallel"] and f["lambda"] > 0 and f["V1_12_empty"] and f["V2_12_dim"] == 3
          and f["V1_13_and_P2plus_equals_V1_13"] and f["V1_13_and_P2minus_dim"] == -1)
    if not ok:
        p.status = "CHECK FAILED"
    p.details.append(f"candidate 1-2-4: g_1 = {f['lambda']} g_2 + ({f['shift']}) exactly "
                     f"(s-coordinates): P_1 ∥ P_2, same orientation, disjoint")
    p.details.append(f"V^1_12 = P_1^+ ∩ P_2^- empty: {f['V1_12_empty']} (eq. 62); V^2_12 is the "
                     f"slab 7/2 <= l_2 + l_4 <= 17/2 in the box (dimension {f['V2_12_dim']})")
    p.details.append(f"s = 2 parallel to q = 1: V^1_13 ∩ P_2^+ = V^1_13: "
                     f"{f['V1_13_and_P2plus_equals_V1_13']}; V^1_13 ∩ P_2^- has dimension "
                     f"{f['V1_13_and_P2minus_dim']} (empty): one of the 'two convex sets' of (32)-(33) "
                     f"is empty, the inclusions still hold")
    p.details.append("consequences elsewhere: non-unique Chebyshev centre of V^2_12 (claim "
                     "'n+1 hyperplanes'), singular (n+1)-subsets in eqs. (48)-(50), P_2 "
                     "redundant in K+ and P_1 in K-")
    p.seconds = time.perf_counter() - t0
    return [r, p]

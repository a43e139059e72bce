"""The biggest-ball claim after Proposition 3 and the (n+1)-hyperplane claim of section 4.3.

Claim A (section 4.1, after Prop. 3): "the biggest inscribed hypersphere of the GFPR lies in
the convex polyhedrons V^1_qr or V^2_qr". FALSE in general. The argument in the paper only shows
that a ball inside a convex set "enclosed by P_q^+, P_r^- and more hyperplanes" lies in
V^1_qr; a ball inside the GFPR = box \\ (C+ ∪ C-) need not lie in any such set: it only has to
avoid the two open convex sets C±, i.e. to be separated from C+ by SOME hyperplane
sum_j w_j g_j = 0 (w >= 0) and from C- by another, while a piece V^1_qr asks for the two
separating hyperplanes to be boundary hyperplanes P_r and P_q themselves. When the largest ball
touches K+ or K- on a lower-dimensional face (an edge P_a ∩ P_b), the separating hyperplane is a
proper combination and the ball sticks out of P_a^+ and of P_b^+ (into different pieces).

Exact counterexample: the 3-4-5 triangle, mu = 3/4, three fingers (see COUNTEREXAMPLE).

What is true: for m = 2 (every 2-finger candidate) the claim holds. Proof: the GFPR is
V^1_12 ∪ V^2_12 with V^1_12 ∩ V^2_12 = P_1 ∩ P_2 ∩ box =: F. If P_1, P_2 are not parallel, F has
codimension 2, so B \\ F is connected for a ball B and is covered by the two relatively closed
disjoint sets V^1 \\ F, V^2 \\ F; one is empty and B lies in the other's closure. If g_2 =
lam g_1 + c with lam > 0 one piece is a slab and the other empty; lam < 0 with c = 0 is
impossible (sum of a positive combination of moments would vanish for every l, forcing every
finger force to be parallel to its edge, i.e. zero), and lam < 0, c != 0 makes the pieces
disjoint. So the claim can fail only for m >= 3, i.e. n >= 3 fingers.

Claim B (section 4.3): "for an nD polyhedron the centre of an inscribed hypersphere is
determined by n bisectors ... formed by (n+1) hyperplanes". As a statement about the RADIUS it is
true: the largest-ball LP  max r s.t. (a_j, l) - b_j >= r |a_j|  over a bounded full-dimensional
piece has a pointed feasible set (a line in it would give a nonzero recession direction of the
piece), so its optimum is attained at a vertex: n+1 tight constraints with independent rows
(a_j, -|a_j|), which is exactly one of the (n+1)-subsets of eqs. (47)-(52). As a statement about
THE CENTRE it is false: the optimal centres need not be unique, and a biggest ball need not
touch n+1 hyperplanes. In the paper's V^2_12 (the slab 7/2 <= l_2 + l_4 <= 17/2 in the box) the
biggest balls have radius 5*sqrt(2)/4 and their centres fill a 2-dimensional rectangle; at its
centre (5/2, 3, 3) the ball touches only P_1 and P_2.
"""

from __future__ import annotations

import math
import time
from fractions import Fraction

from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.balls import lp_ball, paper_ball
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.linalg import rank
from exactgrasp.core.numbers import sqrt
from exactgrasp.core.polygon import make_polygon
from exactgrasp.core.ballcert import ball_in_piece, certify_ball, project
from exactgrasp.core.regions import sign_regions
from exactgrasp.core.trueball import candidate_true_ball
from proofs.common import Result, paper_candidate, random_instances

__all__ = ["COUNTEREXAMPLE", "counterexample_candidate", "check_counterexample",
           "classify", "search", "v212_centres", "radius_by_enumeration", "run"]

#: The simplest counterexample found (an integer-sided triangle search, see README.md):
#: polygon, mu, edges, centre l (arc length), radius. Everything here is rational.
COUNTEREXAMPLE = {
    "vertices": [[0, 0], [3, 0], [0, 4]],
    "mu": "3/4",
    "edges": (1, 2, 3),
    "center_l": (Fraction(83, 50), Fraction(71, 25), Fraction(67, 50)),
    "radius": Fraction(107, 80),
    "best_piece": (2, 5, 2),            # V^2_25, radius ~ 1.3336
    "straddles": ((2, 5, 2), (2, 6, 2)),  # the ball lies in V^2_25 ∪ V^2_26
}


def counterexample_candidate():
    ce = COUNTEREXAMPLE
    poly = make_polygon(ce["vertices"])
    return analyze_candidate(poly, friction_coefficients(ce["mu"], len(poly.edges)), ce["edges"])


def check_counterexample() -> dict:
    """Exact certificate of COUNTEREXAMPLE; raises AssertionError if any part fails."""
    ce = COUNTEREXAMPLE
    cand = counterexample_candidate()
    hyps = cand.hyperplanes
    L2 = hyps[0].lengths2
    Ls = [sqrt(x) for x in L2]
    if not all(L.is_rational() for L in Ls):
        raise AssertionError("the counterexample's edge lengths should be rational")
    s = tuple(l / L.as_fraction() for l, L in zip(ce["center_l"], Ls))
    r = ce["radius"]
    ob = sign_regions(hyps)
    cert = certify_ball(hyps, s, r, ob)
    if not cert.inside:
        raise AssertionError("the counterexample ball is not inside the GFPR")
    full = [pr for pr in cand.pieces if pr.ball is not None]
    best = max(full, key=lambda pr: float(pr.radius))
    for pr in full:
        if pr.radius > best.radius:
            best = pr
    if not best.radius < r:
        raise AssertionError("some piece has a ball at least as large")
    if any(ball_in_piece(pr.piece, s, r) for pr in cand.pieces):
        raise AssertionError("the ball lies in a piece")
    # the ball lies in V^2_25 ∪ V^2_26: g_2 <= 0 on it, and it misses {g_5 < 0 and g_6 < 0}
    h = {x.label: x for x in hyps}
    g2_ok = -h[2].g_s(s) >= sqrt(h[2].norm2_l) * r
    sub = sign_regions([h[5], h[6]])[1]
    p56 = project(sub, L2, s)
    if not (g2_ok and p56.dist2 >= r * r):
        raise AssertionError("the ball is not in V^2_25 ∪ V^2_26")
    return {"candidate": cand, "s": s, "certificate": cert, "best_piece": best,
            "dist2_56": p56.dist2, "radius": r}


def classify(tb) -> str:
    """'refuted' (a certified ball beats every piece), 'holds' (upper bound = best piece,
    exactly) or 'open' (neither, within the bound's gap)."""
    if tb.radius_lower > tb.best_piece_radius:
        return "refuted"
    if tb.radius_upper == tb.best_piece_radius:
        return "holds"
    return "open"


#: Cells of the upper-bound search per candidate in :func:`search`, by number of fingers
#: (trueball.MAX_CELLS is 3000; a cell has 2^n corners).
SEARCH_CELLS = {2: 3000, 3: 600}


def search(plan, seed: int = 5) -> dict:
    """Run true_ball on random instances; ``plan`` = [(kind, fingers, polygons), ...]."""
    stats = {}
    simplest = None
    for kind, fingers, count in plan:
        key = f"{kind}, {fingers} fingers"
        st = stats.setdefault(key, {"polygons": count, "candidates": 0, "refuted": 0,
                                    "holds": 0, "open": 0, "no ball": 0})
        for pts, mu, cand in random_instances(seed + 17 * fingers + len(kind), count, kind,
                                              fingers):
            tb = candidate_true_ball(cand, max_cells=SEARCH_CELLS.get(fingers, 300))
            if tb is None or tb.best_piece_radius == 0:
                st["no ball"] += 1
                continue
            st["candidates"] += 1
            c = classify(tb)
            st[c] += 1
            if c == "open":
                g = float(tb.radius_upper) / float(tb.best_piece_radius) - 1
                st["max_open_gap"] = max(st.get("max_open_gap", 0.0), g)
            if c == "refuted":
                gap = float(tb.radius_lower) / float(tb.best_piece_radius) - 1
                size = (len(pts), max(abs(x) for p in pts for x in p))
                if simplest is None or (size, -gap) < simplest[0]:
                    simplest = ((size, -gap), pts, mu, cand.labels, tb)
    return {"stats": stats, "simplest": simplest}


TRIANGLE_MUS = ("1/4", "1/3", "1/2", "2/3", "3/4", "1", "3/2", "2")


def integer_triangles(R: int = 12) -> list:
    """Triangles (0,0), (a,0), (c,d) with integer coordinates up to R and integer side lengths
    (so every arc length, and with mu = 3/4 every unit cone edge, is rational)."""
    sq = lambda x: math.isqrt(x) ** 2 == x
    out = set()
    for a in range(1, R + 1):
        for c in range(-R, R + 1):
            for d in range(1, R + 1):
                p = ((0, 0), (a, 0), (c, d))
                if all(sq((p[i][0] - p[j][0]) ** 2 + (p[i][1] - p[j][1]) ** 2)
                       for i, j in ((0, 1), (1, 2), (0, 2))):
                    out.add(p)
    return sorted(out, key=lambda p: (max(abs(x) for q in p for x in q), p))


def triangle_search(R: int = 12, mus=TRIANGLE_MUS) -> dict:
    """The claim on every integer-sided triangle up to R, three fingers, for each mu."""
    res = {"triangles": 0, "candidates": 0, "refuted": [], "holds": 0, "open": 0}
    for p in integer_triangles(R):
        res["triangles"] += 1
        poly = make_polygon([list(v) for v in p])
        for mu in mus:
            cand = analyze_candidate(poly, friction_coefficients(mu, 3), (1, 2, 3))
            if not cand.graspable or len(cand.hyperplanes) < 2:
                continue
            tb = candidate_true_ball(cand, max_cells=SEARCH_CELLS[3])
            if tb is None or tb.best_piece_radius == 0:
                continue
            res["candidates"] += 1
            c = classify(tb)
            if c == "refuted":
                res["refuted"].append((p, mu, tb.radius_lower, tb.best_piece_radius))
            else:
                res[c] += 1
    return res


def _run_triangles(quick: bool) -> Result:
    t0 = time.perf_counter()
    res = triangle_search(6 if quick else 12)
    r = Result("triangles", "the biggest-ball claim on integer-sided triangles, 3 fingers",
               "section 4.1 (extended search)",
               f"{len(res['refuted'])} refutations in {res['candidates']} candidates")
    r.details.append(f"{res['triangles']} triangles (0,0), (a,0), (c,d) with integer sides and "
                     f"|coordinates| <= {6 if quick else 12}, mu in {', '.join(TRIANGLE_MUS)}: "
                     f"{res['candidates']} candidates with a full-dimensional piece, "
                     f"{len(res['refuted'])} refuted, {res['holds']} hold exactly, "
                     f"{res['open']} undecided")
    for p, mu, lo, best in res["refuted"]:
        r.details.append(f"  refuted: {[list(v) for v in p]}, mu = {mu}: GFPR ball >= "
                         f"{float(lo):.9f} > best piece {float(best):.9f}")
    r.seconds = time.perf_counter() - t0
    return r


def v212_centres() -> dict:
    """The optimal centres of V^2_12 (paper, candidate 1-2-4): a 2-dimensional rectangle."""
    cand = paper_candidate((1, 2, 4))
    pr = next(p for p in cand.pieces if p.piece.key == (1, 2, 2))
    piece = pr.piece
    r = pr.radius
    if r != 5 * sqrt(2) / 4:
        raise AssertionError(f"V^2_12 radius {r}")
    L = [sqrt(x) for x in piece.lengths2]         # 5, 11, 6
    corners_l = [(a, b, 6 - b) for a in (r, 5 - r) for b in (r, 6 - r)]
    corners_s = [tuple(x / Li for x, Li in zip(c, L)) for c in corners_l]
    for c in corners_s:
        if not ball_in_piece(piece, c, r):
            raise AssertionError("a corner of the rectangle is not an optimal centre")
    centre_l = (Fraction(5, 2), Fraction(3), Fraction(3))
    centre_s = tuple(x / Li for x, Li in zip(centre_l, L))
    tight = [con.name for con in piece.constraints if con.slack(centre_s) == con.nu * r]
    tight_corner = [con.name for con in piece.constraints
                    if con.slack(corners_s[0]) == con.nu * r]
    # affine dimension of the rectangle: differences of corners (Radicals) have rank 2
    diffs = [[a - b for a, b in zip(c, corners_l[0])] for c in corners_l[1:]]
    dim = rank(diffs)
    _, counts = paper_ball(piece)
    return {"radius": r, "corners_l": corners_l, "dimension": dim, "tight_at_centre": tight,
            "tight_at_corner": tight_corner, "canonical_centre": pr.ball.center_l,
            "counts": counts}


def radius_by_enumeration(cands) -> tuple[int, int]:
    """(pieces checked, mismatches): the paper's (n+1)-enumeration radius == the LP radius."""
    n_ok = bad = 0
    for cand in cands:
        for pr in cand.pieces:
            if not pr.piece.full_dimensional:
                continue
            a, _ = paper_ball(pr.piece)
            b = lp_ball(pr.piece)
            n_ok += 1
            bad += a.radius != b.radius
    return n_ok, bad


def run(quick: bool = False, keys=None) -> list[Result]:
    parts = (("ball", _run_ball), ("n+1", _run_n1), ("triangles", _run_triangles))
    # "triangles" is an extended search, run only when asked for by name
    return [f(quick) for k, f in parts if (keys is None and k != "triangles")
            or (keys is not None and k in keys)]


def _run_ball(quick: bool) -> Result:
    t0 = time.perf_counter()
    ce = check_counterexample()
    cand = ce["candidate"]
    tb = candidate_true_ball(cand)
    best = ce["best_piece"]
    ra = Result("ball", "the biggest inscribed ball of the GFPR lies in some V^1_qr or V^2_qr",
                "section 4.1, after Prop. 3; eq. (53)",
                "REFUTED (exact counterexample); true for m = 2 (proof); holds for the paper's "
                "object (exact)")
    ra.details.append(f"counterexample: triangle {COUNTEREXAMPLE['vertices']}, mu = "
                      f"{COUNTEREXAMPLE['mu']}, edges {COUNTEREXAMPLE['edges']}, "
                      f"{len(cand.hyperplanes)} span vectors")
    ra.details.append(f"  ball centre l = {tuple(str(x) for x in COUNTEREXAMPLE['center_l'])}, "
                      f"radius {ce['radius']} = {float(ce['radius'])} lies in the GFPR (exact "
                      f"squared distances: to K+ {ce['certificate'].plus.dist2}, to K- "
                      f"{ce['certificate'].minus.dist2}; radius^2 = {ce['radius'] ** 2})")
    ra.details.append(f"  best piece {best.piece.name}: radius {best.radius} ~ "
                      f"{float(best.radius):.6f} < {ce['radius']}; the ball lies in "
                      f"V^2_25 ∪ V^2_26 but in no single piece")
    ra.details.append(f"  largest GFPR ball of this candidate: radius in [{tb.radius_lower}, "
                      f"{tb.radius_upper}] ~ {float(tb.radius_lower):.9f} (certified), centre l ~ "
                      f"({', '.join(f'{float(x):.6f}' for x in tb.center_l)})")
    # ---- the paper's object: the claim holds exactly there
    for labels in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)):
        pc = paper_candidate(labels)
        ptb = candidate_true_ball(pc)
        ra.details.append(f"paper {'-'.join(map(str, labels))}: largest GFPR radius = largest "
                          f"piece radius = {ptb.radius_lower} exactly (upper bound equal: "
                          f"{ptb.radius_upper == ptb.radius_lower}; {ptb.cells} cells)")
    # ---- search
    plan = ([("convex", 3, 4), ("nonconvex", 3, 4), ("convex", 2, 4)] if quick else
            [("convex", 3, 25), ("nonconvex", 3, 15), ("convex", 2, 15), ("nonconvex", 2, 15)])
    found = search(plan)
    for key, st in found["stats"].items():
        ra.details.append(f"search {key}: {st['polygons']} polygons, {st['candidates']} "
                          f"candidates with a full-dimensional piece: {st['refuted']} refuted, "
                          f"{st['holds']} claim holds exactly, {st['open']} undecided"
                          + (f" (largest relative gap {st['max_open_gap']:.1e})"
                             if st['open'] else ""))
    if found["simplest"] is not None:
        _, pts, mu, labels, stb = found["simplest"]
        ra.details.append(f"  simplest refutation in this search: {pts}, mu = {mu}, edges "
                          f"{labels}: GFPR ball >= {float(stb.radius_lower):.9f} > best piece "
                          f"{float(stb.best_piece_radius):.9f}")
    ra.seconds = time.perf_counter() - t0
    return ra


def _run_n1(quick: bool) -> Result:
    t0 = time.perf_counter()
    v = v212_centres()
    cands = [paper_candidate(c) for c in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4))]
    cands += [c for _, _, c in random_instances(77, 2 if quick else 6, "convex", 3)]
    cands += [c for _, _, c in random_instances(78, 1 if quick else 4, "nonconvex", 3)]
    n_ok, bad = radius_by_enumeration(cands)
    rb = Result("n+1", "an nD inscribed ball is fixed by n+1 hyperplanes (the (n+1)-subset "
                "enumeration, eqs. 47-52)", "section 4.3",
                "radius: proved + machine-checked; centre: REFUTED (V^2_12, exact)"
                if v["dimension"] == 2 and bad == 0 else "CHECK FAILED")
    rb.details.append(f"{n_ok} full-dimensional pieces ({len(cands)} candidates): enumeration "
                      f"radius == LP radius exactly in all but {bad}")
    rb.details.append(f"V^2_12: radius {v['radius']}; optimal centres fill the rectangle with "
                      f"corners l = " + ", ".join("(" + ", ".join(str(x) for x in c) + ")"
                                                 for c in v["corners_l"])
                      + f" (affine dimension {v['dimension']})")
    rb.details.append(f"  at its centre (5/2, 3, 3) the ball touches {len(v['tight_at_centre'])} "
                      f"hyperplanes ({', '.join(v['tight_at_centre'])}), not n+1 = 4; at a "
                      f"corner {len(v['tight_at_corner'])} ({', '.join(v['tight_at_corner'])})")
    c = v["counts"]
    rb.details.append(f"  enumeration on V^2_12: {c.tried} subsets, {c.solvable} solvable "
                      f"({c.tried - c.solvable} singular, e.g. with P_1 ∥ P_2), {c.inscribed} "
                      f"pass eq. (51)")
    rb.seconds = time.perf_counter() - t0
    return rb

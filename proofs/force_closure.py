"""Force closure versus the GFPR (section 2.1; docs/design.md, "Where the paper needs care").

Force closure (Murray, Li & Sastry 1994, ch. 5; Mishra, Schwartz & Sharir 1987): with the
friction cones spanned by the edges e_ic (exact polyhedral cones in the plane), a grasp is
force closure iff the contact wrenches w_ic = (e_ic, r_i (x) e_ic) positively span R^3, i.e.

    (FC1) rank [w_ic] = 3   and   (FC2) there is k with every k_ic > 0 and sum k_ic w_ic = 0,

an internal force strictly inside every friction cone (k_ic >= 1 after scaling). (FC1) is the
paper's condition (1) (two different contact points) when every mu_i > 0. The paper's condition
(2) asks only for k >= 0, k != 0: closed cones. :func:`force_closure` decides FC1 by exact rank
and FC2 by cddlib's exact LP, directly from the contact points and cone edges (it does not use
hyperplanes.py or regions.py).

Theorem (proved below, for candidates with every mu_i > 0 and m >= 2 span vectors).
 (a) int GFPR = int box ∩ {min_j g_j < 0 < max_j g_j}.
 (b) If the cone edges positively span R^2 (some k > 0 has E1 k = 0; equivalently every column
     k_ic appears in some span vector), every interior point of the GFPR is force closure.
 (c) Otherwise no finger placement at all is force closure: all cone edges lie in a closed
     half-plane {x : y . x >= 0}, so the fingers cannot push the object along -y.
 (d) In general, at l ∈ box: l is force closure iff FC1 holds and either some g_j(l) > 0 and
     some g_j(l) < 0 and every column is used by some span vector, or the span vectors with
     g_j(l) = 0 together use every column.
Proof. Lemma: no nonzero combination sum w_j g_j, w >= 0, is constant 0 in l: its linear part
is A k with k = sum w_j h_1j != 0, k >= 0, and A k = 0 means t_i (x) f_i = 0 for every finger,
i.e. f_i parallel to t_i, impossible inside a friction cone unless f_i = 0. (a) If l ∈ int GFPR
and all g_j(l) >= 0, let Z = {j : g_j(l) = 0} (nonempty since min g <= 0). Points near l stay in
the GFPR, so no direction d has a_j . d > 0 for all j ∈ Z; by Gordan's theorem some w >= 0,
w != 0 on Z has sum w_j a_j = 0, and sum w_j g_j vanishes at l: it is constant 0, contradicting
the lemma. Symmetrically not all g_j(l) <= 0; the converse inclusion is clear (the set is open).
(d) The internal forces balancing l are k = H_1 alpha, alpha >= 0 with sum alpha_j g_j(l) = 0;
if both signs occur some such alpha has every alpha_j > 0 (so supp k = union of all supports),
otherwise alpha lives on Z. (b) follows from (a), (d) and FC1 (at interior points the contact
points are distinct interior points of distinct edges). (c): if some column is unused, Farkas
gives y with y . e >= 0 for every cone edge e and y . e > 0 for that column.

So "every interior point of the GFPR is force closure" is FALSE in general (exact example:
:data:`STEP`), and TRUE for the paper's object (its graspable candidates use every column).
Points of the GFPR that are not force closure always exist on its boundary (examples below).
"""

from __future__ import annotations

import itertools
import random
import time
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.cddlib import cdd_lp_feasible
from exactgrasp.core.friction import cone_columns, friction_coefficients
from exactgrasp.core.linalg import cross, rank
from exactgrasp.core.polygon import make_polygon
from proofs.common import Result, paper_candidate, random_instances, sample_points

__all__ = ["wrenches", "force_closure", "paper_force_closure", "predicted", "STEP", "examples",
           "check_random", "run"]

#: A non-convex "step" polygon; fingers on edges 1, 3 (inward normal +y) and 4 (inward -x),
#: mu = 1. All six cone edges lie in {y - x >= 0}: only forces along (1, 1) and (-1, -1) are
#: ever used, yet the GFPR is 3-dimensional.
STEP = {"vertices": [[0, 0], [3, 0], [3, 1], [6, 1], [6, 4], [0, 4]], "mu": "1",
        "edges": (1, 3, 4), "point_l": (Fraction(1), Fraction(5, 2), Fraction(1))}


def wrenches(edges, mus, s: Sequence[Fraction]):
    """Columns (e_x, e_y, r_i (x) e) of the contact wrenches at fractions s (rational)."""
    cols = cone_columns(edges, mus)
    by = {e.label: (e, si) for e, si in zip(edges, s)}
    out = []
    for col in cols:
        e, si = by[col.edge]
        r = e.point(si)
        out.append((col.v[0], col.v[1], cross(r, col.v)))
    return out


def force_closure(edges, mus, s: Sequence[Fraction]) -> bool:
    """Exact force-closure test at fractions s (FC1 by rank, FC2 by exact LP, module doc)."""
    W = wrenches(edges, mus, s)
    if rank([list(w) for w in W]) < 3:
        return False
    N = len(W)
    rows = [[Fraction(-1)] + [Fraction(int(i == j)) for i in range(N)] for j in range(N)]
    eqs = []
    for comp in range(3):
        eqs.append(len(rows))
        rows.append([Fraction(0)] + [w[comp] for w in W])
    return cdd_lp_feasible(rows, eq_rows=eqs)


def paper_force_closure(edges, mus, s: Sequence[Fraction]) -> bool:
    """The paper's conditions (1)-(2): two different contact points and a nonzero k >= 0."""
    pts = {e.point(si) for e, si in zip(edges, s)}
    if len(pts) < 2:
        return False
    W = wrenches(edges, mus, s)
    N = len(W)
    rows = [[Fraction(0)] + [Fraction(int(i == j)) for i in range(N)] for j in range(N)]
    eqs = [N]
    rows.append([Fraction(-1)] + [Fraction(1)] * N)
    for comp in range(3):
        eqs.append(len(rows))
        rows.append([Fraction(0)] + [w[comp] for w in W])
    return cdd_lp_feasible(rows, eq_rows=eqs)


def _used_columns(cand, js) -> set:
    return {i for j in js for i, x in enumerate(cand.rays[j]) if x != 0}


def predicted(cand, s) -> bool:
    """Force closure at s as predicted by part (d) of the theorem (needs FC1 separately)."""
    g = [h.g_s(s) for h in cand.hyperplanes]
    ncol = len(cand.columns)
    if any(x > 0 for x in g) and any(x < 0 for x in g):
        return len(_used_columns(cand, range(len(g)))) == ncol
    Z = [j for j, x in enumerate(g) if x == 0]
    return len(_used_columns(cand, Z)) == ncol


def _fc1(cand, s) -> bool:
    return rank([list(w) for w in wrenches(cand.edges, cand.mus, s)]) == 3


def step_candidate():
    poly = make_polygon(STEP["vertices"])
    return analyze_candidate(poly, friction_coefficients(STEP["mu"], len(poly.edges)),
                             STEP["edges"])


def examples() -> dict:
    """Exact examples of GFPR points that are not force closure (and of force closure)."""
    out = {}
    # (1) paper 1-2-4, a point on P_2 with every other g_j < 0: only alpha = e_2 balances it,
    #     k = h_2 uses k22 and k42 only: finger 1 pushes with zero force.
    c = paper_candidate((1, 2, 4))
    s = (Fraction(1, 5), Fraction(2, 11), Fraction(1, 4))        # l = (1, 2, 3/2)
    g = [h.g_s(s) for h in c.hyperplanes]
    out["zero finger force"] = dict(candidate="paper 1-2-4", l=(1, 2, Fraction(3, 2)), s=s,
                                    g_signs=[(x > 0) - (x < 0) for x in g],
                                    in_gfpr=any(pr.piece.contains_s(s) for pr in c.pieces),
                                    fc=force_closure(c.edges, c.mus, s),
                                    paper_fc=paper_force_closure(c.edges, c.mus, s))
    # (2) paper 1-2-4 on P_3 alone (others > 0 or < 0 with one sign): k = h_3 = (k11, k21, k42),
    #     every finger force on a friction-cone edge
    h3 = c.hyperplanes[2]
    s3 = None
    for a in itertools.product([Fraction(i, 10) for i in range(1, 10)], repeat=2):
        # solve g_3 = 0 for s_3 given s_1, s_2
        if h3.c[2] == 0:
            break
        z = -(h3.c0 + h3.c[0] * a[0] + h3.c[1] * a[1]) / h3.c[2]
        if 0 < z < 1:
            t = (a[0], a[1], z)
            gv = [h.g_s(t) for h in c.hyperplanes]
            others = [x for j, x in enumerate(gv) if j != 2]
            if all(x > 0 for x in others) or all(x < 0 for x in others):
                s3 = t
                break
    if s3 is not None:
        out["cone edges only"] = dict(candidate="paper 1-2-4", s=s3,
                                      in_gfpr=any(pr.piece.contains_s(s3) for pr in c.pieces),
                                      fc=force_closure(c.edges, c.mus, s3),
                                      paper_fc=paper_force_closure(c.edges, c.mus, s3))
    # (3) paper object, 2 fingers on edges 2 and 3 at their shared vertex (13, 2)
    c23 = paper_candidate((2, 3))
    s23 = (Fraction(1), Fraction(0))
    out["coincident contacts"] = dict(candidate="paper 2-3 (two fingers)", s=s23,
                                      point=c23.edges[0].point(1),
                                      in_gfpr=any(pr.piece.contains_s(s23) for pr in c23.pieces),
                                      fc=force_closure(c23.edges, c23.mus, s23),
                                      paper_fc=paper_force_closure(c23.edges, c23.mus, s23))
    # (4) interior point of the GFPR of STEP: not force closure
    st = step_candidate()
    L = [e.length.as_fraction() for e in st.edges]
    sp = tuple(l / Li for l, Li in zip(STEP["point_l"], L))
    gs = [h.g_s(sp) for h in st.hyperplanes]
    out["interior, not force closure"] = dict(
        candidate="STEP 1-3-4", l=STEP["point_l"], s=sp, g=gs,
        interior=all(0 < x < 1 for x in sp) and min(gs) < 0 < max(gs),
        in_gfpr=any(pr.piece.contains_s(sp) for pr in st.pieces),
        full_dim=any(pr.piece.full_dimensional for pr in st.pieces),
        m=len(st.hyperplanes), used=len(_used_columns(st, range(len(st.rays)))),
        columns=len(st.columns),
        fc=force_closure(st.edges, st.mus, sp),
        paper_fc=paper_force_closure(st.edges, st.mus, sp))
    # (5) the paper's Stable GFPR centre (5/2, 3, 3) of 1-2-4 is force closure
    sc = (Fraction(1, 2), Fraction(3, 11), Fraction(1, 2))
    out["paper stable centre"] = dict(candidate="paper 1-2-4", s=sc,
                                      fc=force_closure(c.edges, c.mus, sc))
    return out


def check_random(cands, rng: random.Random, per: int) -> dict:
    """On sampled rational points: the exact LP test equals the theorem's prediction (d) with
    FC1, and every interior GFPR point of a candidate using every column is force closure."""
    st = {"points": 0, "fc": 0, "gfpr": 0, "interior": 0, "interior_fc": 0,
          "interior_unused": 0, "interior_unused_fc": 0, "gfpr_not_fc": 0,
          "paper_fc_not_fc": 0}
    for cand in cands:
        mus = cand.mus
        all_used = len(_used_columns(cand, range(len(cand.rays)))) == len(cand.columns)
        for s in sample_points(cand, rng, per):
            fc = force_closure(cand.edges, mus, s)
            pred = _fc1(cand, s) and predicted(cand, s)
            if fc != pred:
                raise AssertionError(f"force closure LP {fc} != prediction {pred} at {s}")
            g = [h.g_s(s) for h in cand.hyperplanes]
            ing = any(pr.piece.contains_s(s) for pr in cand.pieces)
            interior = all(0 < x < 1 for x in s) and min(g) < 0 < max(g)
            pfc = paper_force_closure(cand.edges, mus, s)
            if pfc != (ing and len({e.point(x) for e, x in zip(cand.edges, s)}) >= 2):
                raise AssertionError(f"paper's conditions (1)-(2) != GFPR membership at {s}")
            if fc and not ing:
                raise AssertionError(f"force closure outside the GFPR at {s}")
            if interior and all_used and not fc:
                raise AssertionError(f"interior GFPR point not force closure at {s}")
            st["points"] += 1
            st["fc"] += fc
            st["gfpr"] += ing
            st["interior"] += interior and all_used
            st["interior_fc"] += interior and all_used and fc
            st["interior_unused"] += interior and not all_used
            st["interior_unused_fc"] += interior and not all_used and fc
            st["gfpr_not_fc"] += ing and not fc
            st["paper_fc_not_fc"] += pfc and not fc
    return st


def run(quick: bool = False, keys=None) -> list[Result]:
    t0 = time.perf_counter()
    ex = examples()
    r = Result("fc", "every interior point of the GFPR is force closure (internal force "
               "strictly inside every cone)", "section 2.1 conditions (1)-(2); eqs. (1)-(3), (31)",
               "")
    e4 = ex["interior, not force closure"]
    ok = (e4["interior"] and e4["in_gfpr"] and e4["full_dim"] and not e4["fc"]
          and e4["paper_fc"])
    for name in ("zero finger force", "cone edges only", "coincident contacts"):
        if name in ex:
            e = ex[name]
            ok = ok and e["in_gfpr"] and not e["fc"]
            r.details.append(f"GFPR point, not force closure ({name}): {e['candidate']}, "
                             f"s = {tuple(str(x) for x in e['s'])}; paper's (1)-(2): "
                             f"{e['paper_fc']}")
    r.details.append(f"interior GFPR point, not force closure: STEP {STEP['vertices']}, mu = 1, "
                     f"edges {STEP['edges']}, l = {tuple(str(x) for x in STEP['point_l'])}: "
                     f"{e4['m']} span vectors use {e4['used']} of {e4['columns']} cone edges; "
                     f"g = {[str(x) for x in e4['g']]}; the paper's (1)-(2) hold")
    ok = ok and ex["paper stable centre"]["fc"]
    cands = [paper_candidate(c) for c in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4))]
    cands.append(step_candidate())
    for kind, fingers, count in (("convex", 3, 2 if quick else 8),
                                 ("nonconvex", 3, 2 if quick else 8),
                                 ("convex", 2, 2 if quick else 6),
                                 ("nonconvex", 2, 1 if quick else 6)):
        cands += [c for _, _, c in random_instances(200 + fingers + len(kind), count, kind,
                                                    fingers)
                  if all(col.mu > 0 for col in c.columns)]
    st = check_random(cands, random.Random(5), 15 if quick else 40)
    r.details.append(f"{len(cands)} candidates, {st['points']} rational points: exact LP == "
                     f"theorem (d) at every point; interior GFPR points: {st['interior']} of "
                     f"candidates using every cone edge ({st['interior_fc']} force closure), "
                     f"{st['interior_unused']} of the others ({st['interior_unused_fc']} force "
                     f"closure); {st['gfpr_not_fc']} GFPR points not force closure; the paper's "
                     f"(1)-(2) == GFPR membership with two distinct contacts at every point")
    r.status = ("REFUTED in general (exact example); proved iff the cone edges positively span "
                "R^2 (true for the paper's object); machine-checked" if ok else "CHECK FAILED")
    r.seconds = time.perf_counter() - t0
    return [r]

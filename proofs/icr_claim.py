"""The largest cube of finger positions (independent contact regions) lies in a single piece.

Claim (``cube``). For every candidate with m >= 2 span vectors, the largest axis-aligned cube
Q(c, w) = {l : |l_i - c_i| <= w} inside the GFPR lies in one piece V^1_qr or V^2_qr; so the
best piece's cube (icr.best_piece) is the largest cube of the whole GFPR. Unlike the ball claim
(balls_claim.py: refuted by the 3-4-5 triangle), this one is TRUE.

Lemma (monotone moments). Every g_j is nondecreasing in every l_i when the polygon runs
counter-clockwise, and nonincreasing when it runs clockwise. The coefficient of s_i in g_j is
d_i x F_ij (hyperplanes.py), with F_ij = sum_c k_ic ê_ic, k >= 0, and every cone edge ê_ic =
n_i ± mu_i t_i (friction.py) has d_i x ê_ic = d_i x n_i, which is |d_i| |n_i| > 0 for the inward
normal of a counter-clockwise polygon and < 0 for a clockwise one (the t_i part is parallel to
d_i). So every coefficient has the sign of the orientation, or is 0.

Proof of the claim (counter-clockwise; mirror for clockwise). Let Q ⊂ GFPR with w > 0, and T =
c + w(1, ..., 1), B = c - w(1, ..., 1) its top and bottom corners. T and B are in the GFPR, so
min_j g_j(T) <= 0 <= max_j g_j(B) (eq. 31, proofs/prop12.py): take q with g_q(T) <= 0 and r with
g_r(B) >= 0. By the lemma g_q attains its maximum over Q at T and g_r its minimum at B, so
g_q <= 0 and g_r >= 0 on all of Q: Q ⊂ P_q^- ∩ P_r^+ ∩ box, which is V^2_qr if q < r and V^1_rq
if r < q. And q != r: otherwise g_q = 0 on the open cube, so g_q would be the zero function, i.e.
every finger force F_qi parallel to its edge, impossible for a nonzero positive combination of
inward cone edges. (The same argument fails for balls: the point of a ball where g_q is largest
depends on the direction of P_q's normal, so different points of the ball may need different q.)

The sign property is what makes it true: for hyperplane arrangements that do not come from a
grasp (normals in different orthants) the largest cube of box \\ (C+ ∪ C-) often lies in no
single piece; NONGRASP is one, exact.

Checks (exact): the lemma on every candidate of the paper's object and of random convex and
non-convex polygons; on each, icr.gfpr_cube (the exact largest cube of the GFPR by separating
directions, independent of the pieces) equals the best piece's cube; and on NONGRASP the GFPR
cube is certified larger than every piece's.
"""

from __future__ import annotations

import time
from fractions import Fraction

from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.icr import best_piece, cube_in_piece, gfpr_cube
from exactgrasp.core.linalg import cross
from exactgrasp.core.stable import PieceResult
from proofs.common import Result, paper_candidate, random_instances

__all__ = ["NONGRASP", "monotone", "nongrasp", "run"]

#: Three hyperplanes g_j(s) = c . s + c0 over the box with L^2 = (25, 25, 4), whose normals lie
#: in different orthants (no grasp gives this): its GFPR holds a cube of half-width 1 that lies
#: in no single piece, while the best piece's cube has w = 205/222 ~ 0.923 (nongrasp()).
NONGRASP = {
    "lengths2": (25, 25, 4),
    "hyperplanes": [((1, 3, -3), Fraction(2, 3)), ((0, 4, -1), Fraction(-11, 6)),
                    ((4, 3, 2), Fraction(-3))],
}


def monotone(candidate) -> bool:
    """The lemma for one candidate, exact: every coefficient of every g_j has the sign of
    d_i x n_i (the polygon's orientation: the same for every edge), or is 0."""
    e = candidate.edges[0]
    sign = 1 if cross(e.d, e.inward) > 0 else -1
    return all(ci * sign >= 0 for h in candidate.hyperplanes for ci in h.c)


def nongrasp():
    """(hyperplanes, piece results, GFPRCube) of NONGRASP."""
    from exactgrasp.core.analysis import piece_result
    from exactgrasp.core.regions import make_pieces

    L2 = tuple(Fraction(x) for x in NONGRASP["lengths2"])
    hs = [Hyperplane(j, tuple(Fraction(x) for x in c), Fraction(c0), L2)
          for j, (c, c0) in enumerate(NONGRASP["hyperplanes"], 1)]
    prs: list[PieceResult] = [piece_result(p, "lp") for p in make_pieces(hs)]
    return hs, prs, gfpr_cube(hs, prs)


def run(quick: bool = False, keys=None) -> list[Result]:
    t0 = time.perf_counter()
    res = Result("cube", "the largest cube of finger positions in the GFPR lies in some "
                 "V^1_qr or V^2_qr (independent contact regions)", "not in the paper; cf. the "
                 "ball claim after Prop. 3", "")
    checked = bad_lemma = bad_cube = exceeded = 0
    cands = [paper_candidate(c) for c in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4))]
    plan = ([("convex", 3, 3), ("nonconvex", 3, 3), ("convex", 2, 3)] if quick else
            [("convex", 3, 20), ("nonconvex", 3, 15), ("convex", 2, 10), ("nonconvex", 2, 10),
             ("convex", 4, 3)])
    for seed, (kind, fingers, count) in enumerate(plan, 31):
        cands += [c for _, _, c in random_instances(seed, count, kind, fingers)]
    for c in cands:
        if not monotone(c):
            bad_lemma += 1
        g = gfpr_cube(c.hyperplanes, c.pieces)
        b = best_piece(c.pieces)
        if g is None or b is None:
            continue
        checked += 1
        if not g.certify(c.hyperplanes):
            bad_cube += 1
        if g.cube.half_width != b.cube.half_width:
            bad_cube += 1
        if g.exceeds_pieces:
            exceeded += 1
    res.details.append(f"lemma (every coefficient of every g_j has the orientation's sign or is "
                       f"0): {len(cands)} candidates "
                       f"(the paper's 4 and random 2-, 3- and 4-finger polygons), "
                       f"{bad_lemma} violations")
    res.details.append(f"exact largest GFPR cube (separating directions, certified) = best piece's "
                       f"cube on {checked - bad_cube} of {checked} candidates with a "
                       f"full-dimensional piece; larger on {exceeded}")
    hs, prs, g = nongrasp()
    b = best_piece(prs)
    in_none = not any(cube_in_piece(p.piece, g.cube.center_s, g.cube.half_width)
                      for p in prs if p.cube is not None)
    res.details.append(f"without the sign property (NONGRASP, not a grasp): GFPR cube w = "
                       f"{g.cube.half_width} (certified: {g.certify(hs)}), best piece "
                       f"{b.piece.name} w = {b.cube.half_width} ~ {float(b.cube.half_width):.4f}; "
                       f"in no single piece: {in_none}")
    ok = (bad_lemma == 0 and bad_cube == 0 and exceeded == 0 and checked > 0
          and g.exceeds_pieces and in_none and g.certify(hs))
    res.status = ("proved (proof below) + machine-checked" if ok else
                  "FAILED: a check disagrees with the proof")
    res.seconds = time.perf_counter() - t0
    return [res]

"""Is the Stable GFPR's centre also a good grasp by the Ferrari–Canny epsilon?

The paper chooses the finger positions as the centre of the largest ball inscribed in a piece
of the GFPR (eq. 53): the positions that tolerate the largest displacement of the fingers. It
does not ask how that grasp scores on the field's standard quality measure, the Ferrari–Canny
epsilon (exactgrasp/core/epsilon.py: the radius of the largest ball around 0 in the hull of the unit
cone-edge wrenches, torques about the centroid over the largest centroid-to-vertex distance).

Claim checked: "the stable centre maximises epsilon over the GFPR". For each candidate with a
Stable GFPR, epsilon.best_epsilon searches the GFPR (float proposals at rational points that lie
in a piece exactly; the stable centre itself among them) and the exact evaluation decides. A
found point with epsilon exactly larger than the centre's refutes the claim for that candidate
with a certificate: the point is rational, in a piece (checked exactly), and both epsilons are
exact (epsilon^2 compared in the square-root field). The best found is a lower bound on the
supremum, so the reported gap is a lower bound on the true gap.

Also recorded: how often the stable centre is not force closure at all (epsilon = 0; possible
when the cone edges do not positively span the plane, proofs/force_closure.py), and the ratio
epsilon(centre) / epsilon(best found).
"""

from __future__ import annotations

import statistics
import time

from exactgrasp.core.epsilon import best_epsilon
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.polygon import make_polygon
from proofs.common import PAPER_MU, Result, paper_candidate, paper_polygon, random_instances

__all__ = ["compare_candidate", "paper_rows", "family", "run"]


def compare_candidate(polygon, mus, cand) -> dict:
    """epsilon at the stable centre beside the best found over the GFPR, exact."""
    b = best_epsilon(polygon, mus, cand.labels, cand.pieces, start=cand.stable.ball.center_s)
    e = cand.epsilon
    lo_s, hi_s = e.bounds()
    lo_b, hi_b = b.epsilon.bounds()
    return {"labels": cand.labels, "stable": e, "best": b,
            "beaten": b.epsilon.epsilon2 > e.epsilon2,
            "ratio": float(e) / float(b.epsilon) if float(b.epsilon) else 1.0,
            "stable_bounds": (lo_s, hi_s), "best_bounds": (lo_b, hi_b),
            "gap_bounds": (lo_b - hi_s, hi_b - lo_s)}


def paper_rows() -> list[dict]:
    poly = paper_polygon()
    mus = friction_coefficients(PAPER_MU, len(poly.edges))
    rows = []
    for labels in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)):
        c = paper_candidate(labels)
        if c.stable is not None:
            rows.append(compare_candidate(poly, mus, c))
    return rows


def family(count: int, seed: int = 1414) -> dict:
    """Random convex and non-convex polygons, 3 fingers: how the stable centre scores."""
    rows = []
    for kind in ("convex", "nonconvex"):
        for pts, mu, cand in random_instances(seed + len(kind), count, kind, 3):
            if cand.stable is None:
                continue
            poly = make_polygon(pts)
            mus = friction_coefficients(mu, len(poly.edges))
            rows.append((kind, compare_candidate(poly, mus, cand)))
    fc = [r for _, r in rows if r["stable"].force_closure]
    ratios = [r["ratio"] for r in fc]
    return {"candidates": len(rows), "kinds": {k: sum(1 for kk, _ in rows if kk == k)
                                               for k in ("convex", "nonconvex")},
            "beaten": sum(r["beaten"] for _, r in rows),
            "not_fc": len(rows) - len(fc),
            "best_near_end": sum(1 for _, r in rows if r["beaten"] and any(
                min(v, 1 - v) < _NEAR for v in r["best"].s)),
            "not_fc_but_best_fc": sum(1 for _, r in rows if not r["stable"].force_closure
                                      and r["best"].epsilon.force_closure),
            "median_ratio": statistics.median(ratios) if ratios else None,
            "min_ratio": min(ratios) if ratios else None,
            "max_ratio": max(ratios) if ratios else None,
            "rows": rows}


#: "a finger near an end of its edge": s within this of 0 or 1
_NEAR = 0.01


def _fmt(x) -> str:
    return f"{float(x):.6f}"


def run(quick: bool = False, keys=None) -> list[Result]:
    t0 = time.perf_counter()
    r = Result("epsilon", "the Stable GFPR's centre maximises the Ferrari-Canny epsilon over "
               "the GFPR (a question the paper leaves open)", "section 4.3, eq. (53); not in "
               "the paper", "")
    rows = paper_rows()
    for x in rows:
        lab = "-".join(map(str, x["labels"]))
        b = x["best"]
        r.details.append(
            f"paper {lab}: epsilon(stable centre) in [{_fmt(x['stable_bounds'][0])}, "
            f"{_fmt(x['stable_bounds'][1])}], best found {_fmt(x['best_bounds'][0])} in "
            f"{b.piece.name} at s = ({', '.join(f'{float(v):.4f}' for v in b.s)}); gap >= "
            f"{_fmt(x['gap_bounds'][0])}, ratio {x['ratio']:.3f}")
    paper_beaten = sum(x["beaten"] for x in rows)
    fam = family(2 if quick else 6)
    r.details.append(
        f"random family ({fam['kinds']['convex']} convex, {fam['kinds']['nonconvex']} "
        f"non-convex candidates, 3 fingers, seeded): the best found beats the stable centre "
        f"exactly in {fam['beaten']} of {fam['candidates']}; the centre is not force closure in "
        f"{fam['not_fc']} ({fam['not_fc_but_best_fc']} of them have a force-closure point in "
        f"the GFPR); epsilon(centre)/epsilon(best found) where the centre is force closure: "
        f"median {fam['median_ratio']:.3f}, min {fam['min_ratio']:.3f}, "
        f"max {fam['max_ratio']:.3f}; the best found has a finger within 1% of an end of its "
        f"edge in {fam['best_near_end']} of the {fam['beaten']}")
    ok = paper_beaten == len(rows) == 4 and fam["beaten"] >= 1
    r.status = ("REFUTED (exact: a GFPR point with larger epsilon for each of the paper's 4 "
                f"candidates and {fam['beaten']} of {fam['candidates']} random ones)"
                if ok else "CHECK FAILED" if paper_beaten < len(rows) else
                "not refuted on these instances")
    r.seconds = time.perf_counter() - t0
    return [r]

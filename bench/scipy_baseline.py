"""A plain float pipeline with scipy alone: the baseline the exact pipeline is measured against.

    .venv/bin/python bench/scipy_baseline.py NAME        (a workload of bench/scale.py)

Not part of the package and not a test. Per graspable candidate and per ordered pair (q, r),
q != r, of its boundary hyperplanes, the piece P_q^+ ∩ P_r^- ∩ box (V^1_qr for q < r, V^2_rq
for q > r: every piece of eq. (31) once) gets

* one Chebyshev LP, max rho s.t. c_j . s + c0_j - nu_j rho >= 0 (eqs. 39-47 in s-coordinates,
  nu_j the normal's length in arc length), solved by HiGHS (``scipy.optimize.linprog``);
* when rho > 0 (a full-dimensional piece), its volume: ``HalfspaceIntersection`` from the
  Chebyshev centre, then ``ConvexHull`` of the intersection points, times prod L_i (again with
  joggled input, qhull's ``QJ``, when qhull gives up on a nearly degenerate hull).

Nothing else: no canonical centre, no vertices kept, no ICR, no epsilon, no JSON. The
hyperplanes P_j themselves come from the exact package (span vectors, eqs. 4-21) and are
converted to floats before the clock starts; only the LPs and the volumes are timed.
"""

from __future__ import annotations

import itertools
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, HalfspaceIntersection, QhullError

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))


def float_candidates(polygon, mus, fingers: int) -> list[tuple[np.ndarray, np.ndarray,
                                                                 np.ndarray]]:
    """Per graspable combination of ``fingers`` edges: (c, c0, L) as float arrays, rows
    g_j(s) = c_j . s + c0_j of its hyperplanes P_j and the edge lengths L_i (exact, then
    rounded once)."""
    from exactgrasp.core.cone import extreme_rays_cdd
    from exactgrasp.core.friction import cone_columns
    from exactgrasp.core.hyperplanes import boundary_hyperplane

    out = []
    for labels in itertools.combinations(range(1, len(polygon.edges) + 1), fingers):
        edges = [polygon.edge(i) for i in labels]
        cols = cone_columns(edges, mus)
        rays = extreme_rays_cdd([[c.v[0] for c in cols], [c.v[1] for c in cols]])
        if not rays:
            continue
        hyps = [boundary_hyperplane(j, edges, cols, r) for j, r in enumerate(rays, 1)]
        c = np.array([[float(x) for x in h.c] for h in hyps])
        c0 = np.array([float(h.c0) for h in hyps])
        L = np.array([math.sqrt(float(L2)) for L2 in hyps[0].lengths2])
        out.append((c, c0, L))
    return out


def piece(c: np.ndarray, c0: np.ndarray, L: np.ndarray, q: int, r: int) -> float | None:
    """The volume (arc length) of P_q^+ ∩ P_r^- ∩ box when it is full-dimensional, else None
    (one HiGHS LP; HalfspaceIntersection + ConvexHull for a full-dimensional piece)."""
    n = len(L)
    eye = np.eye(n)
    # rows a . s + b >= 0: P_q^+, P_r^-, s_i >= 0, 1 - s_i >= 0
    A = np.vstack([c[q], -c[r], eye, -eye])
    b = np.concatenate([[c0[q], -c0[r]], np.zeros(n), np.ones(n)])
    nu = np.linalg.norm(A / L, axis=1)  # |normal| in l = L s
    # max rho: -a . s + nu rho <= b
    res = linprog(np.r_[np.zeros(n), -1.0], A_ub=np.hstack([-A, nu[:, None]]), b_ub=b,
                  bounds=[(None, None)] * n + [(0, None)], method="highs")
    if res.status != 0 or res.x[-1] <= 1e-12:
        return None
    centre = res.x[:n]
    hs = HalfspaceIntersection(np.hstack([-A, -b[:, None]]), centre)  # -a . s - b <= 0
    try:
        hull = ConvexHull(hs.intersections)
    except QhullError:  # a nearly degenerate hull (qhull's "wide merge"): joggled input, as a
        hull = ConvexHull(hs.intersections, qhull_options="QJ")  # float user would retry
    return hull.volume * float(np.prod(L))


def run(polygon, mus, fingers: int) -> dict:
    """The baseline on every graspable candidate: CPU seconds of the timed part (the LPs and
    the volumes), pieces, full-dimensional pieces and the summed volume."""
    cands = float_candidates(polygon, mus, fingers)
    c0_ = time.process_time()
    pieces = full = 0
    total = 0.0
    for c, c0, L in cands:
        for q, r in itertools.permutations(range(len(c)), 2):
            pieces += 1
            v = piece(c, c0, L, q, r)
            if v is not None:
                full += 1
                total += v
    cpu = time.process_time() - c0_
    return {"cpu": cpu, "candidates": len(cands), "pieces": pieces, "full": full,
            "volume": total}


def main(argv=None) -> int:
    from scale import WORKLOADS, _text

    from exactgrasp.outputs.inputs import parse_problem

    names = (argv if argv is not None else sys.argv[1:]) or ["12-gon/3"]
    for name in names:
        source, fingers, _ = WORKLOADS[name]
        prob = parse_problem(_text(source))
        print(json.dumps({"workload": name, **run(prob.polygon, prob.mus, fingers)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())

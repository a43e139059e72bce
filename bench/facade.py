"""Time the float facade beside the exact pipeline.

    .venv/bin/python bench/facade.py [--repeat N] [--only paper|12-gon]

Objects: the paper's trapezoid (mu = 1/2) and a 12-gon with rational vertices on the circle of
radius 10 (mu = 1/2), both at 3 fingers, every combination of edges. Each pipeline runs the
whole analysis (span vectors, hyperplanes, pieces, balls, volumes, Stable GFPR, best); the
exact one with the default certified-LP balls. Times are CPU seconds of this process
(time.process_time, so other load on the machine matters less), best of N runs.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from exactgrasp import analyze, friction_coefficients, make_polygon  # noqa: E402
from exactgrasp.floating.facade import float_analyze  # noqa: E402
from exactgrasp.outputs.paper import PAPER_VERTICES as PAPER  # noqa: E402


def twelve_gon(radius: int = 10) -> list[list[Fraction]]:
    """12 rational points on a circle: ((1 - t^2)/(1 + t^2), 2t/(1 + t^2)) * radius with
    t = tan(theta/2) rounded to a fraction with denominator <= 12, theta = 0, 30, ... 330 deg."""
    pts = []
    for k in range(12):
        theta = math.radians(30 * k)
        if k == 6:
            pts.append([Fraction(-radius), Fraction(0)])
            continue
        t = Fraction(math.tan(theta / 2)).limit_denominator(12)
        d = 1 + t * t
        pts.append([radius * (1 - t * t) / d, radius * 2 * t / d])
    return pts


def best_of(fn, repeat: int) -> tuple[float, object]:
    best, out = math.inf, None
    for _ in range(repeat):
        t0 = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t0)
    return best, out


def run(name: str, vertices, repeat: int, exact_repeat: int) -> list[str]:
    poly = make_polygon(vertices)
    mus = friction_coefficients("1/2", len(poly.edges))
    fverts = [[float(x), float(y)] for x, y in poly.vertices]
    te, ex = best_of(lambda: analyze(poly, mus, 3), exact_repeat)
    tf, fl = best_of(lambda: float_analyze(fverts, 0.5, 3), repeat)
    pieces = sum(len(c.pieces) for c in ex.candidates)
    grasp = sum(1 for c in ex.candidates if c.graspable)
    eb, fb = ex.best, fl.best
    same = (eb is None and fb is None) or (eb is not None and fb is not None
                                           and eb.labels == fb.labels)
    return [name, str(len(ex.candidates)), str(grasp), str(pieces), f"{te:.3f}", f"{tf:.3f}",
            f"{te / tf:.1f}", "yes" if same else "NO"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="float runs (best of)")
    ap.add_argument("--exact-repeat", type=int, default=1, help="exact runs (best of)")
    ap.add_argument("--only", choices=["paper", "12-gon"], default=None)
    args = ap.parse_args(argv)
    rows = []
    if args.only in (None, "paper"):
        rows.append(run("paper (4 edges)", PAPER, args.repeat, args.exact_repeat))
    if args.only in (None, "12-gon"):
        rows.append(run("12-gon (rational)", twelve_gon(), args.repeat, args.exact_repeat))
    head = ["object, 3 fingers", "candidates", "graspable", "pieces", "exact cpu s", "float cpu s",
            "exact/float", "same best"]
    widths = [max(len(r[i]) for r in rows + [head]) for i in range(len(head))]
    for r in [head] + rows:
        print("  ".join(x.ljust(w) for x, w in zip(r, widths)).rstrip())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""The work estimate against measurement (``make bench``; not a test).

    .venv/bin/python bench/estimate.py [--quick] [--only NAME[,NAME...]]

For each workload, a fresh process parses the input, takes the estimate the analysis refuses
jobs by (analysis.estimate_work: CPU seconds and peak memory) and runs the exact analysis with
one process, measuring its CPU seconds (time.process_time) and the process's peak resident
memory (ru_maxrss). The table prints estimate, measurement and their ratio; the estimate
is meant to stay within 0.5x-2x of the measured CPU on every row.

Workloads: examples/hexagon.json at 3 to 6 fingers, examples/octagon-rational.json at 3 and 4,
bench/run.py's 12-gon at 3; 2 fingers on rational polygons of 10, 40, 200 and 1000 vertices
(points on a circle, :func:`ngon_text`); the hexagon with 20, 50, 100 and 151-digit
coordinates at 4 fingers (:func:`long_hexagon_text`). On the 1000-vertex polygon (499500
combinations, about an hour) a deterministic sample of the combinations is measured (evenly
spaced in lexicographic order, each analysed with ``edges``) and scaled to all of them; the
table says so. ``--quick`` leaves out the slowest rows.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import resource
import subprocess
import sys
import time
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

#: name: (input, fingers, sampled combinations or None for all, slow)
WORKLOADS = {
    "hexagon/3": ("examples/hexagon.json", 3, None, False),
    "hexagon/4": ("examples/hexagon.json", 4, None, False),
    "hexagon/5": ("examples/hexagon.json", 5, None, False),
    "hexagon/6": ("examples/hexagon.json", 6, None, False),
    "8-gon/3": ("examples/octagon-rational.json", 3, None, False),
    "8-gon/4": ("examples/octagon-rational.json", 4, None, False),
    "12-gon/3": ("12-gon", 3, None, False),
    "10-gon/2": ("ngon:10", 2, None, False),
    "40-gon/2": ("ngon:40", 2, None, False),
    "200-gon/2": ("ngon:200", 2, None, True),
    "1000-gon/2": ("ngon:1000", 2, 400, True),
    "hexagon-20d/4": ("long:20", 4, None, False),
    "hexagon-50d/4": ("long:50", 4, None, False),
    "hexagon-100d/4": ("long:100", 4, None, True),
    "hexagon-151d/4": ("long:151", 4, None, True),
}


def ngon_text(n: int, radius: int = 10) -> str:
    """n rational points on the circle of the radius, counter-clockwise: angles 2 pi k / n with
    t = tan(theta / 2) rounded to a denominator of at most 4n (((1-t^2), 2t) / (1+t^2))."""
    pts = []
    for k in range(n):
        th = 2 * math.pi * k / n
        if 2 * k == n:
            pts.append((Fraction(-radius), Fraction(0)))
            continue
        t = Fraction(math.tan(th / 2)).limit_denominator(max(8, 4 * n))
        pts.append(((1 - t * t) / (1 + t * t) * radius, 2 * t / (1 + t * t) * radius))
    assert len(set(pts)) == n
    return json.dumps({"vertices": [[str(x), str(y)] for x, y in pts], "mu": "1/2"})


def long_hexagon_text(digits: int) -> str:
    """examples/hexagon.json with each coordinate moved by less than 10^-3 to a fraction whose
    denominator is 10^(digits - 1) (numerators of about ``digits`` digits too)."""
    data = json.loads((ROOT / "examples/hexagon.json").read_text())
    den = 10 ** (digits - 1)
    out = []
    for i, v in enumerate(data["vertices"]):
        # a fixed pseudo-random odd offset per coordinate, so the fractions do not reduce
        out.append([str(Fraction(c) + Fraction(pow(7, 13 * i + j + 5, den) | 1, den * 1000))
                    for j, c in enumerate(v)])
    data["vertices"] = out
    return json.dumps(data)


def _text(source: str) -> str:
    if source == "12-gon":
        from run import twelve_gon_text

        return twelve_gon_text()
    if source.startswith("ngon:"):
        return ngon_text(int(source[5:]))
    if source.startswith("long:"):
        return long_hexagon_text(int(source[5:]))
    return (ROOT / source).read_text()


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _child(name: str) -> dict:
    """One measurement in this (fresh) process."""
    from exactgrasp.core import analysis, workload
    from exactgrasp.core.limits import Limits
    from exactgrasp.outputs.inputs import parse_problem

    source, fingers, sample, _ = WORKLOADS[name]
    limits = Limits(max_vertices=100_000, max_fingers=8, max_combinations=10**9,
                    max_memory=10**9)
    prob = parse_problem(_text(source), limits=limits)
    N = len(prob.polygon.edges)
    est = workload.estimate_work(prob.polygon, prob.mus, fingers)
    combos = list(itertools.combinations(range(1, N + 1), fingers))
    if sample is not None and sample < len(combos):
        step = len(combos) / sample
        chosen = [combos[int(i * step)] for i in range(sample)]
    else:
        chosen = None
    c0 = time.process_time()
    if chosen is None:
        res = analysis.analyze(prob.polygon, prob.mus, fingers, limits=limits)
        pieces = sum(c.piece_count for c in res.candidates)
        graspable = sum(bool(c.rays) for c in res.candidates)
        scale = 1.0
    else:
        pieces = graspable = 0
        for c in chosen:
            cand = analysis.analyze_candidate(prob.polygon, prob.mus, c)
            pieces += cand.piece_count
            graspable += bool(cand.rays)
        scale = len(combos) / len(chosen)
    cpu = (time.process_time() - c0) * scale
    return dict(combinations=len(combos), measured=len(chosen or combos), vertices=N,
                bits=workload.number_bits(prob.polygon, prob.mus), est_cpu=est.seconds,
                est_mb=est.megabytes, cpu=cpu, mb=_peak_mb(), pieces=pieces * scale,
                est_pieces=est.pieces, graspable=graspable * scale,
                est_graspable=est.graspable)


def _run(name: str) -> dict:
    out = subprocess.run([sys.executable, __file__, "--child", name], capture_output=True,
                         text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="leave out the slowest workloads")
    ap.add_argument("--only", help="comma-separated workload names")
    ap.add_argument("--child", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        print(json.dumps(_child(args.child)))
        return 0
    names = args.only.split(",") if args.only else [
        n for n, w in WORKLOADS.items() if not (args.quick and w[3])]
    print(f"{'workload':16} {'comb.':>7} {'bits':>5} {'pieces':>9} {'est. pcs':>9} "
          f"{'est. CPU':>9} {'CPU':>9} {'ratio':>6} {'est. MB':>8} {'MB':>7}")
    worst = []
    for name in names:
        r = _run(name)
        ratio = r["est_cpu"] / r["cpu"] if r["cpu"] > 0 else math.inf
        worst.append(ratio)
        note = "" if r["measured"] == r["combinations"] else \
            f"  (CPU and pieces: {r['measured']} combinations measured, scaled)"
        # a sample analysed one by one keeps no pieces: its memory is not the job's
        mb = f"{r['mb']:.0f}" if r["measured"] == r["combinations"] else "-"
        print(f"{name:16} {r['combinations']:>7} {r['bits']:>5} {r['pieces']:>9.0f} "
              f"{r['est_pieces']:>9.0f} {r['est_cpu']:>8.1f}s {r['cpu']:>8.1f}s {ratio:>6.2f} "
              f"{r['est_mb']:>8.0f} {mb:>7}{note}", flush=True)
    if worst:
        print(f"estimate / measured CPU: {min(worst):.2f} to {max(worst):.2f} "
              f"(the aim: 0.5 to 2)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

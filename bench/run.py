"""Benchmark of the exact pipeline, stage by stage (``make bench``; not a test).

Workloads:

* ``paper``   -- the object of section 5 (4 edges, mu = 1/2, 3 fingers: 4 combinations);
* ``12-gon/3`` and ``12-gon/4`` -- a convex 12-gon with rational vertices on the circle of radius
  10 (points ((1-t^2)/(1+t^2), 2t/(1+t^2)) * 10), mu = 1/2, 3 fingers (220 combinations) and
  4 fingers (495 combinations).

Stages, each timed separately (wall-clock and process CPU seconds):

  parse        JSON text -> validated Problem (inputs.parse_problem), repeated and averaged
  cones        E1 and its extreme rays with cddlib (cone.extreme_rays_cdd), every combination
  cones-supp   the same rays by the independent support enumeration (cross-check method)
  hyperplanes  P_j of every graspable combination (hyperplanes.boundary_hyperplane)
  pieces       V^1_qr, V^2_qr with exact H/V-representations (regions.make_pieces)
  volumes      exact volumes of the nonempty pieces (volume.volume_l)
  balls-lp     inscribed balls, certified LP (balls.lp_ball)
  balls-paper  inscribed balls, the paper's (n+1)-enumeration (balls.paper_ball)
  end-to-end   analysis.analyze (lp / paper method) + the JSON report

On the 12-gons the piece stages run on a deterministic sample of the graspable combinations
(evenly spaced in lexicographic order; ``--sample3``/``--sample4``), so that the stages (and
above all the paper's enumeration, ``balls-paper``) stay quick; the table says how many
combinations each figure covers and gives the linear extrapolation to all graspable
combinations ("est. all"). ``--quick`` shrinks samples. Whole workloads at 3 to 6 fingers, with
the float facade beside them, are bench/scale.py's.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import platform
import sys
import time
from fractions import Fraction
from pathlib import Path

from exactgrasp.core import analysis
from exactgrasp.outputs import report
from exactgrasp.core.balls import lp_ball, paper_ball
from exactgrasp.core.cone import extreme_rays_cdd, extreme_rays_supports
from exactgrasp.core.friction import cone_columns
from exactgrasp.core.hyperplanes import boundary_hyperplane
from exactgrasp.outputs.inputs import parse_problem
from exactgrasp.core.regions import make_pieces
from exactgrasp.core.volume import volume_l

ROOT = Path(__file__).resolve().parent.parent
F = Fraction


def twelve_gon_text() -> str:
    """A convex 12-gon with rational vertices on the circle of radius 10, counter-clockwise."""
    ts = [F(0), F(1, 5), F(2, 5), F(3, 5), F(1), F(3, 2), F(3), F(-3), F(-3, 2), F(-1),
          F(-3, 5), F(-1, 5)]
    pts = [((1 - t * t) / (1 + t * t) * 10, 2 * t / (1 + t * t) * 10) for t in ts]
    pts.sort(key=lambda p: math.atan2(p[1], p[0]))  # distinct, well-separated angles
    return json.dumps({"vertices": [[str(x), str(y)] for x, y in pts], "mu": "1/2"})


class Table:
    def __init__(self, quiet: bool = False):
        self.rows: list[list[str]] = []
        self.quiet = quiet

    def add(self, workload: str, stage: str, items: str, times: tuple[float, float],
            per: int | None = None, scale: float | None = None):
        """One figure: (wall, cpu) seconds; ``per`` items; ``scale`` = all / sampled."""
        wall, cpu = times
        per_txt = ""
        if per:
            x = cpu / per
            per_txt = f"{x * 1e3:.3f} ms" if x < 1 else f"{x:.2f} s"
        est = f"{cpu * scale:.0f}" if scale and scale != 1 else ""
        self.rows.append([workload, stage, items, f"{wall:.4f}", f"{cpu:.4f}", per_txt, est])
        if not self.quiet:
            print(f"  {workload:9} {stage:12} {cpu:9.4f} s cpu  {items}", file=sys.stderr,
                  flush=True)

    def render(self) -> str:
        return report.format_table(["workload", "stage", "items", "wall s", "cpu s",
                                    "cpu/item", "est. all cpu s"], self.rows, indent="")


class Clock:
    """Wall-clock and CPU (this process) seconds since construction."""

    def __init__(self):
        self.w, self.c = time.perf_counter(), time.process_time()

    def __call__(self) -> tuple[float, float]:
        return time.perf_counter() - self.w, time.process_time() - self.c


def timed(fn, *args, **kw):
    clk = Clock()
    out = fn(*args, **kw)
    return out, clk()


def bench_parse(table: Table, workload: str, text: str, repeat: int):
    clk = Clock()
    for _ in range(repeat):
        prob = parse_problem(text, workload)
    w, c = clk()
    table.add(workload, "parse", f"1 file (mean of {repeat})", (w / repeat, c / repeat))
    return prob


def bench_cones(table: Table, workload: str, prob, fingers: int):
    poly, mus = prob.polygon, prob.mus
    combos = list(itertools.combinations(range(1, len(poly.edges) + 1), fingers))
    clk = Clock()
    cands = []
    for labels in combos:
        edges = [poly.edge(i) for i in labels]
        cols = cone_columns(edges, mus)
        E1 = [[c.v[0] for c in cols], [c.v[1] for c in cols]]
        cands.append((labels, edges, cols, E1, extreme_rays_cdd(E1)))
    dt = clk()
    graspable = [c for c in cands if c[4]]
    nrays = sum(len(c[4]) for c in graspable)
    table.add(workload, "cones", f"{len(combos)} combos, {len(graspable)} graspable, "
              f"{nrays} span vectors", dt, len(combos))
    clk = Clock()
    for c in cands:
        if extreme_rays_supports(c[3]) != c[4]:
            raise AssertionError(f"{workload} {c[0]}: cddlib and support enumeration disagree")
    table.add(workload, "cones-supp", f"{len(combos)} combos (agree with cddlib)",
              clk(), len(combos))
    clk = Clock()
    hyps = {c[0]: [boundary_hyperplane(j, c[1], c[2], r) for j, r in enumerate(c[4], 1)]
            for c in graspable}
    table.add(workload, "hyperplanes", f"{nrays} hyperplanes", clk(), nrays)
    return graspable, hyps


def sample(seq, k):
    if k >= len(seq):
        return list(seq)
    return [seq[(i * len(seq)) // k] for i in range(k)]


def bench_pieces(table: Table, workload: str, graspable, hyps, k: int, balls: bool = True):
    chosen = sample(graspable, k)
    scale = len(graspable) / len(chosen) if chosen else 0
    what = (f"{len(chosen)} of {len(graspable)} graspable" if len(chosen) < len(graspable)
            else f"all {len(graspable)} graspable")
    clk = Clock()
    pieces = [p for c in chosen for p in make_pieces(hyps[c[0]])]
    dt = clk()
    nonempty = [p for p in pieces if not p.empty]
    full = [p for p in nonempty if p.full_dimensional]
    table.add(workload, "pieces", f"{what}: {len(pieces)} pieces, {len(nonempty)} nonempty, "
              f"{len(full)} full-dim", dt, len(pieces), scale)
    _, dt = timed(lambda: [volume_l(p) for p in nonempty])
    table.add(workload, "volumes", f"{len(nonempty)} nonempty pieces", dt, len(nonempty), scale)
    if not balls:
        return chosen
    lp, dt = timed(lambda: [lp_ball(p) for p in full])
    table.add(workload, "balls-lp", f"{len(full)} full-dim pieces", dt, len(full), scale)
    en, dt = timed(lambda: [paper_ball(p)[0] for p in full])
    table.add(workload, "balls-paper", f"{len(full)} full-dim pieces", dt, len(full), scale)
    for a, b, p in zip(lp, en, full):
        if a.radius != b.radius or a.center_s != b.center_s:
            raise AssertionError(f"{workload} {p.name}: LP and enumeration balls differ")
    return chosen


def bench_end_to_end(table: Table, workload: str, prob, fingers: int, combos, method: str,
                     n_graspable: int | None = None):
    def run():
        res = analysis.analyze(prob.polygon, prob.mus, fingers, method=method) if combos is None \
            else analysis.Analysis(prob.polygon, prob.mus, fingers, tuple(
                analysis.analyze_candidate(prob.polygon, prob.mus, c, method=method)
                for c in combos))
        return report.analysis_json(res)

    _, dt = timed(run)
    if combos is None:
        table.add(workload, f"e2e-{method}", "all combinations, JSON report", dt)
    else:
        scale = (n_graspable or len(combos)) / len(combos)
        table.add(workload, f"e2e-{method}", f"{len(combos)} graspable combo(s), JSON report", dt,
                  len(combos), scale)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="small samples (a smoke run)")
    ap.add_argument("--sample3", type=int, default=8,
                    help="graspable combinations of the 12-gon at 3 fingers for pieces/balls")
    ap.add_argument("--sample4", type=int, default=2,
                    help="graspable combinations of the 12-gon at 4 fingers for pieces/balls")
    ap.add_argument("--repeat", type=int, default=3,
                    help="paper stages: repetitions, the fastest (cpu) kept; capped at ~30 s")
    args = ap.parse_args(argv)
    if args.quick:
        args.sample3, args.sample4, args.repeat = 2, 1, 1

    table = Table()
    t_all = time.perf_counter()
    print("exactgrasp benchmark (progress on stderr)", file=sys.stderr)

    # ---- the paper's object: every stage, best of --repeat runs
    text = (ROOT / "examples" / "paper.json").read_text()
    prob = bench_parse(table, "paper", text, 200)
    best: dict[str, list[str]] = {}
    runs = 0
    t0 = time.perf_counter()
    while runs < args.repeat and (runs == 0 or time.perf_counter() - t0 < 30):
        sub = Table(quiet=True)
        graspable, hyps = bench_cones(sub, "paper", prob, 3)
        bench_pieces(sub, "paper", graspable, hyps, len(graspable))
        runs += 1
        for row in sub.rows:
            if row[1] not in best or float(row[4]) < float(best[row[1]][4]):
                best[row[1]] = row
    for row in best.values():  # insertion order = stage order
        row[2] += f" (best of {runs})"
        table.rows.append(row)
        print(f"  paper     {row[1]:12} {float(row[4]):9.4f} s cpu  {row[2]}", file=sys.stderr)
    for method in ("lp", "paper"):
        bench_end_to_end(table, "paper", prob, 3, None, method)

    # ---- the 12-gon
    text = twelve_gon_text()
    prob = bench_parse(table, "12-gon", text, 20)
    for fingers, k in ((3, args.sample3), (4, args.sample4)):
        w = f"12-gon/{fingers}"
        graspable, hyps = bench_cones(table, w, prob, fingers)
        chosen = bench_pieces(table, w, graspable, hyps, k)
        bench_end_to_end(table, w, prob, fingers, [c[0] for c in chosen], "lp", len(graspable))
        if fingers == 3:
            bench_end_to_end(table, w, prob, fingers, [c[0] for c in chosen], "paper",
                             len(graspable))

    total = time.perf_counter() - t_all
    print()
    print(f"exactgrasp benchmark -- Python {platform.python_version()}, {platform.machine()}; "
          f"seconds: wall clock and CPU of this process (CPU is the steadier figure on a busy "
          f"machine)")
    print("12-gon: vertices 10*((1-t^2)/(1+t^2), 2t/(1+t^2)), t in {0, +-1/5, +-2/5, +-3/5, "
          "+-1, +-3/2, +-3}; mu = 1/2")
    print("est. all: the sampled CPU time scaled linearly to every graspable combination "
          "(an estimate, not a measurement)")
    print()
    print(table.render())
    print()
    print(f"total benchmark time {total:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

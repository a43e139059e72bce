"""Exact at scale: the exact pipeline against the float facade, 3 to 6 fingers (``make bench``).

    .venv/bin/python bench/scale.py [--quick] [--only NAME[,NAME...]] [--no-jobs2]

Not a test: it prints its figures. Each workload runs in fresh processes (so peak memory is
the workload's own): the exact analysis with one process (CPU and wall seconds, peak memory,
pieces, exact basic solves per full-dimensional piece, LP stages, fallbacks to the basis
enumeration, JSON sizes at each ``--detail``), the same with ``--jobs 2`` (wall, and CPU of all
processes), and the float facade on the same work (CPU seconds; the ratio exact / float is
what exactness costs a user). Each workload's target CPU time is printed
beside its figures.

Workloads: the paper's object (3 fingers), bench/run.py's rational 12-gon (3 and 4 fingers),
examples/octagon-rational.json (4 and 5 fingers), examples/hexagon.json (5 and 6 fingers).
``--quick`` leaves out the 12-gon at 4 fingers (minutes).
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

#: name: (input, fingers, target CPU seconds of the exact analysis)
WORKLOADS = {
    "paper/3": ("examples/paper.json", 3, 0.5),
    "12-gon/3": ("12-gon", 3, 5.0),
    "8-gon/4": ("examples/octagon-rational.json", 4, 30.0),
    "12-gon/4": ("12-gon", 4, 300.0),
    "hexagon/5": ("examples/hexagon.json", 5, 120.0),
    "hexagon/6": ("examples/hexagon.json", 6, 120.0),
    "8-gon/5": ("examples/octagon-rational.json", 5, 120.0),
}


def _text(source: str) -> str:
    if source == "12-gon":
        from run import twelve_gon_text

        return twelve_gon_text()
    return (ROOT / source).read_text()


def _child(name: str, mode: str) -> dict:
    """One measurement in this (fresh) process: mode exact, exact2 (--jobs 2) or float."""
    from exactgrasp.core import analysis
    from exactgrasp.core.limits import Limits
    from exactgrasp.outputs import report
    from exactgrasp.outputs.inputs import parse_problem

    source, fingers, _ = WORKLOADS[name]
    prob = parse_problem(_text(source))
    out: dict = {}
    c0, w0 = time.process_time(), time.perf_counter()
    if mode == "float":
        from exactgrasp.floating.facade import float_analyze

        fa = float_analyze([[float(x), float(y)] for x, y in prob.polygon.vertices],
                           [float(m) for m in prob.mus], fingers)
        out["pieces"] = sum(len(c.pieces) for c in fa.candidates)
    else:
        jobs = 2 if mode == "exact2" else 1
        kw: dict = {}
        sizes = [0]
        if jobs > 1:  # as analyze --jobs: each candidate's JSON made in its worker
            import functools

            kw = dict(render=functools.partial(report.candidate_json),
                      sink=lambda i, text: sizes.__setitem__(0, sizes[0] + len(text or '') + 4 * (i > 0)),
                      keep_pieces=False)
        res = analysis.analyze(prob.polygon, prob.mus, fingers,
                               limits=Limits(max_fingers=6, max_combinations=10**6),
                               jobs=jobs, **kw)
        out["analysis_cpu"] = time.process_time() - c0
        # the JSON as analyze writes it (in chunks), its size counted, not kept
        if jobs > 1:
            size = sum(len(t) for t in report.analysis_json_chunks(res, candidates_text=[]))
            size += sizes[0] + 2
        else:
            size = sum(len(t) for t in report.analysis_json_chunks(res))
        out["wall"] = time.perf_counter() - w0
        out["cpu"] = time.process_time() - c0
        if mode == "exact":
            out["bytes"] = {"full": size}
            for d in ("pieces", "summary"):
                out["bytes"][d] = sum(len(t) for t in report.analysis_json_chunks(res, detail=d))
            balls = [pr.ball for c in res.candidates for pr in c.pieces if pr.ball is not None]
            out["pieces"] = sum(len(c.pieces) for c in res.candidates)
            out["full"] = len(balls)
            out["solves"] = sum(b.solves for b in balls)
            out["stages"] = sum(b.stages for b in balls)
            out["fallbacks"] = sum(b.method == "lp-fallback" for b in balls)
            out["candidates"] = len(res.candidates)
    if mode == "float":
        out["wall"] = time.perf_counter() - w0
        out["cpu"] = time.process_time() - c0
    ch = resource.getrusage(resource.RUSAGE_CHILDREN)
    out["cpu_children"] = ch.ru_utime + ch.ru_stime
    out["peak_mb"] = max(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss,
                         ch.ru_maxrss) / 1024
    return out


def _run(name: str, mode: str) -> dict:
    r = subprocess.run([sys.executable, __file__, "--child", name, mode], capture_output=True,
                       text=True, cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"bench: {name} {mode} failed:\n{r.stderr}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", default=None)
    ap.add_argument("--no-jobs2", action="store_true")
    ap.add_argument("--child", nargs=2, metavar=("NAME", "MODE"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(_child(*args.child)))
        return 0
    names = list(WORKLOADS)
    if args.only:
        names = [n for n in args.only.split(",") if n]
    elif args.quick:
        names.remove("12-gon/4")
    print(f"exact at scale on {platform.node()} ({platform.machine()}, "
          f"{len(__import__('os').sched_getaffinity(0))} cores), Python {platform.python_version()}")
    head = ["workload", "cand", "pieces", "full", "exact cpu", "(analysis)", "wall", "jobs2 wall",
            "jobs2 cpu",
            "float cpu", "ratio", "target", "peak MB", "solves/piece", "stages/piece",
            "fallbacks", "JSON full/pieces/summary"]
    rows = []
    for name in names:
        ex = _run(name, "exact")
        j2 = None if args.no_jobs2 else _run(name, "exact2")
        fl = _run(name, "float")
        target = WORKLOADS[name][2]
        full = max(ex["full"], 1)
        sizes = "/".join(f"{ex['bytes'][d] / 1e6:.2f}" for d in ("full", "pieces", "summary"))
        rows.append([name, ex["candidates"], ex["pieces"], ex["full"], f"{ex['cpu']:.2f}",
                     f"{ex['analysis_cpu']:.2f}", f"{ex['wall']:.2f}",
                     "-" if j2 is None else f"{j2['wall']:.2f}",
                     "-" if j2 is None else f"{j2['cpu'] + j2['cpu_children']:.2f}",
                     f"{fl['cpu']:.2f}", f"{ex['cpu'] / max(fl['cpu'], 1e-9):.2f}",
                     f"<= {target:g} s" + (" ok" if ex["cpu"] <= target else " MISSED"),
                     f"{max(ex['peak_mb'], fl['peak_mb']):.0f}",
                     f"{ex['solves'] / full:.2f}", f"{ex['stages'] / full:.2f}",
                     ex["fallbacks"], sizes + " MB"])
        print("  " + "  ".join(str(x) for x in rows[-1]), flush=True)
    widths = [max(len(str(x)) for x in col) for col in zip(head, *rows)]
    print()
    for row in [head, *rows]:
        print("  ".join(str(x).ljust(w) for x, w in zip(row, widths)).rstrip())
    print("\nexact cpu: the analysis and its full JSON (as `analyze --format json`), process "
          "time of the one process; (analysis): without the JSON; jobs2: of all its processes. ratio: "
          "exact cpu / float cpu on the same work (target <= 1). solves/piece: exact basic "
          "solves per full-dimensional piece (LP stages + any fallback enumeration).")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Exact at scale: the exact pipeline beside the float facade and a scipy baseline, 3 to 6
fingers (``make bench``).

    .venv/bin/python bench/scale.py [--quick] [--only NAME[,NAME...]] [--no-jobs2]
                                    [--no-facade NAME[,NAME...]] [--parallel N]

Not a test: it prints its figures. Each workload runs in fresh processes (so peak memory,
ru_maxrss, is the workload's own): the exact analysis and its full JSON as ``analyze --format
json --jobs 1`` makes them (CPU seconds of the one process, the part of it spent on JSON,
pieces, exact basic solves per full-dimensional piece, LP stages, fallbacks to the basis
enumeration), the same with ``--jobs 2`` (wall, and CPU of all processes), the float facade on
the same work, and bench/scipy_baseline.py (the float pipeline of scipy alone). Per row: the
ratios exact / scipy and exact / facade, the goals (exact <= scipy; a CPU ceiling on the
largest rows; peak memory), the CPU per full-dimensional piece, by dimension, and how far the
row is from its floors (the scipy baseline; json.dumps of the same document).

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

#: name: (input, fingers)
WORKLOADS = {
    "paper/3": ("examples/paper.json", 3),
    "12-gon/3": ("12-gon", 3),
    "8-gon/4": ("examples/octagon-rational.json", 4),
    "12-gon/4": ("12-gon", 4),
    "hexagon/5": ("examples/hexagon.json", 5),
    "hexagon/6": ("examples/hexagon.json", 6),
    "8-gon/5": ("examples/octagon-rational.json", 5),
}
#: rows where the exact pipeline (analysis + full JSON) should cost no more CPU than the scipy
#: baseline, and rows with a CPU-second ceiling; every row: peak memory at most PEAK_MB
AT_MOST_SCIPY = ("12-gon/3", "8-gon/4", "hexagon/5", "hexagon/6", "8-gon/5")
CEILING_S = {"12-gon/4": 60.0, "8-gon/5": 60.0}
PEAK_MB = 500


def _text(source: str) -> str:
    if source == "12-gon":
        from run import twelve_gon_text

        return twelve_gon_text()
    return (ROOT / source).read_text()


def _output(name: str) -> Path:
    """Where the exact child leaves the document for the floor child (removed after it)."""
    import tempfile

    return Path(tempfile.gettempdir()) / f"exactgrasp-bench-{name.replace('/', '-')}.json"


def _exact(name: str, prob, fingers: int, jobs: int) -> dict:
    """The exact analysis and its full JSON as ``analyze --format json`` makes it: each
    candidate's text made as soon as the candidate is (its pieces then dropped), the texts
    collected in a temporary file, the document written to another; sizes counted."""
    import functools
    import tempfile

    from exactgrasp.core import analysis
    from exactgrasp.core.limits import Limits
    from exactgrasp.outputs import report

    stats = {"pieces": 0, "full": 0, "solves": 0, "stages": 0, "fallbacks": 0}

    counted: set = set()

    def count(c):  # the work figures, read off each candidate before its pieces go
        if c.labels in counted:  # rendered in vain, then again at the end
            return
        counted.add(c.labels)
        balls = [pr.ball for pr in c.pieces if pr.ball is not None]
        stats["pieces"] += len(c.pieces)
        stats["full"] += len(balls)
        stats["solves"] += sum(b.solves for b in balls)
        stats["stages"] += sum(b.stages for b in balls)
        stats["fallbacks"] += sum(b.method == "lp-fallback" for b in balls)

    def timed_json(c):  # the candidate's text, its CPU time counted apart
        count(c)
        t0 = time.process_time()
        text = report.candidate_json(c)
        stats["json_cpu"] += time.process_time() - t0
        return text

    stats["json_cpu"] = 0.0
    render = report.candidate_json if jobs > 1 else timed_json
    texts = tempfile.TemporaryFile("w+", encoding="utf-8", newline="")
    pending: list = []  # as the CLI: from the first text not made at once, made at the end

    def sink(i, text):
        if text is None or pending:
            pending.append((i, text))
        else:
            texts.write(("  " if i == 0 else ",\n  ") + text)

    res = analysis.analyze(prob.polygon, prob.mus, fingers,
                           limits=Limits(max_fingers=6, max_combinations=10**6), jobs=jobs,
                           render=functools.partial(render), sink=sink, keep_pieces=False)
    t0 = time.process_time()
    for i, text in pending:
        if text is None:  # not rendered (or in vain), so maybe not counted yet
            if jobs == 1:
                count(res.candidates[i])
            text = report.candidate_json(res.candidates[i])
        texts.write(("  " if i == 0 else ",\n  ") + text)
    stats["json_cpu"] += time.process_time() - t0
    texts.seek(0)
    size, t0 = 0, time.process_time()
    with open(_output(name), "w", encoding="utf-8", newline="") as out:
        for chunk in report.analysis_json_chunks(res, candidates_text=iter(
                lambda: texts.read(1 << 20), "")):
            out.write(chunk)
            size += len(chunk)
    stats["json_cpu"] += time.process_time() - t0
    stats["at_once"] = len(res.candidates) - len(pending)  # texts made as their candidate
    return {"bytes": size, "candidates": len(res.candidates), **stats}


def _json_floor(name: str) -> float:
    """CPU seconds of json.dumps (the C encoder, no indent) of the exact child's document, read
    back: what writing that much JSON costs at the least."""
    path = _output(name)
    doc = json.loads(path.read_text(encoding="utf-8"))
    path.unlink()
    c0 = time.process_time()
    json.dumps(doc)
    return time.process_time() - c0


def _child(name: str, mode: str) -> dict:
    """One measurement in this (fresh) process: mode exact, exact2 (--jobs 2), float (the
    facade), scipy (bench/scipy_baseline.py) or floor (the JSON encoding floor)."""
    from exactgrasp.outputs.inputs import parse_problem

    source, fingers = WORKLOADS[name]
    prob = parse_problem(_text(source)) if mode != "floor" else None
    out: dict = {}
    c0, w0 = time.process_time(), time.perf_counter()
    if mode == "float":
        from exactgrasp.floating.facade import float_analyze

        fa = float_analyze([[float(x), float(y)] for x, y in prob.polygon.vertices],
                           [float(m) for m in prob.mus], fingers)
        out["pieces"] = sum(len(c.pieces) for c in fa.candidates)
    elif mode == "scipy":
        from scipy_baseline import run

        out = run(prob.polygon, prob.mus, fingers)
    elif mode == "floor":
        out["json_floor"] = _json_floor(name)
    else:
        out = _exact(name, prob, fingers, 2 if mode == "exact2" else 1)
    out["wall"] = time.perf_counter() - w0
    out.setdefault("cpu", time.process_time() - c0)
    ch = resource.getrusage(resource.RUSAGE_CHILDREN)
    out["cpu_children"] = ch.ru_utime + ch.ru_stime
    out["peak_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    out["peak_children_mb"] = ch.ru_maxrss / 1024
    return out


def _run(name: str, mode: str) -> dict:
    r = subprocess.run([sys.executable, __file__, "--child", name, mode], capture_output=True,
                       text=True, cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"bench: {name} {mode} failed:\n{r.stderr}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def _ms(cpu: float, n: int) -> str:
    return f"{cpu / n * 1e3:.2f}" if n else "-"


def _goals(name: str, ex: dict, sp: dict) -> str:
    out = []
    if name in AT_MOST_SCIPY:
        out.append("<= scipy " + ("ok" if ex["cpu"] <= sp["cpu"] else "MISSED"))
    if name in CEILING_S:
        out.append(f"<= {CEILING_S[name]:g} s " + ("ok" if ex["cpu"] <= CEILING_S[name]
                                                     else "MISSED"))
    out.append(f"<= {PEAK_MB} MB " + ("ok" if ex["peak_mb"] <= PEAK_MB else "MISSED"))
    return ", ".join(out)


def _row(name: str, ex: dict, j2: dict | None, fl: dict, sp: dict) -> list:
    return [name, ex["candidates"], ex["pieces"], ex["full"], f"{ex['cpu']:.2f}",
            f"{ex['json_cpu']:.2f}", "-" if j2 is None else f"{j2['wall']:.2f}",
            "-" if j2 is None else f"{j2['cpu'] + j2['cpu_children']:.2f}",
            f"{fl['cpu']:.2f}", f"{sp['cpu']:.2f}", f"{ex['cpu'] / max(sp['cpu'], 1e-9):.2f}",
            f"{ex['cpu'] / max(fl['cpu'], 1e-9):.2f}",
            f"{ex['peak_mb']:.0f}/{fl['peak_mb']:.0f}/{sp['peak_mb']:.0f}",
            _ms(ex["cpu"], ex["full"]), _ms(sp["cpu"], sp["full"]),
            f"{ex['solves'] / max(ex['full'], 1):.2f}", f"{ex['stages'] / max(ex['full'], 1):.2f}",
            ex["fallbacks"], f"{ex['bytes'] / 1e6:.2f}", f"{ex['at_once']}/{ex['candidates']}",
            _goals(name, ex, sp)]


HEAD = ["workload", "cand", "pieces", "full", "exact cpu", "(its JSON)", "jobs2 wall",
        "jobs2 cpu", "facade cpu", "scipy cpu", "exact/scipy", "exact/facade",
        "peak MB ex/fa/sp", "exact ms/full", "scipy ms/full", "solves/piece", "stages/piece",
        "fallbacks", "JSON MB", "texts at once", "goals"]


def _print_table(rows: list) -> None:
    widths = [max(len(str(x)) for x in col) for col in zip(HEAD, *rows)]
    print()
    for row in [HEAD, *rows]:
        print("  ".join(str(x).ljust(w) for x, w in zip(row, widths)).rstrip())


def _print_dimensions(runs: dict) -> None:
    """CPU per full-dimensional piece, by dimension (the number of fingers)."""
    print("\nCPU per full-dimensional piece, by dimension (all rows of that many fingers):")
    for d in range(3, 7):
        rs = [r for n, r in runs.items() if WORKLOADS[n][1] == d]
        if not rs:
            continue
        full = sum(r[0]["full"] for r in rs)
        ex, sp = sum(r[0]["cpu"] for r in rs), sum(r[1]["cpu"] for r in rs)
        print(f"  {d}-D: {full} pieces; exact {_ms(ex, full)} ms, scipy {_ms(sp, full)} ms "
              f"({', '.join(n for n in runs if WORKLOADS[n][1] == d)})")


def _print_floors(runs: dict) -> None:
    print("\nFloors (CPU seconds): the scipy baseline's LPs and volumes, and json.dumps (C "
          "encoder) of the same document read back:")
    for name, (ex, sp, fl) in runs.items():
        print(f"  {name}: exact {ex['cpu']:.2f} s = {ex['cpu'] / max(sp['cpu'], 1e-9):.2f} x "
              f"scipy ({sp['cpu']:.2f} s); its JSON {ex['json_cpu']:.2f} s = "
              f"{ex['json_cpu'] / max(fl['json_floor'], 1e-9):.1f} x the JSON floor "
              f"({fl['json_floor']:.2f} s for {ex['bytes'] / 1e6:.1f} MB); exact less scipy "
              f"less JSON floor: {ex['cpu'] - sp['cpu'] - fl['json_floor']:+.2f} s")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", default=None)
    ap.add_argument("--no-jobs2", action="store_true")
    ap.add_argument("--no-facade", default=None, metavar="NAME[,NAME...]",
                    help="rows without the float facade (its CPU printed as nan)")
    ap.add_argument("--parallel", type=int, default=1, metavar="N",
                    help="measure N rows at once (each child's CPU and memory are its own)")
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
    no_facade = set(filter(None, (args.no_facade or "").split(",")))

    def measure(name):  # one row's children, one after another
        ex = _run(name, "exact")
        j2 = None if args.no_jobs2 else _run(name, "exact2")
        fl = {"cpu": float("nan"), "peak_mb": float("nan")} if name in no_facade else \
            _run(name, "float")
        sp = _run(name, "scipy")
        row = _row(name, ex, j2, fl, sp)
        print("  " + "  ".join(str(x) for x in row), flush=True)
        return row, (ex, sp, _run(name, "floor"))

    from concurrent.futures import ThreadPoolExecutor

    # rows side by side (--parallel): each child's CPU is its own, whatever runs beside it
    with ThreadPoolExecutor(max(1, args.parallel)) as pool:
        done = list(pool.map(measure, names))
    rows = [row for row, _ in done]
    runs = {name: r for name, (_, r) in zip(names, done)}
    _print_table(rows)
    _print_dimensions({n: r[:2] for n, r in runs.items()})
    _print_floors(runs)
    print("\nexact cpu: the analysis and its full JSON as `analyze --format json --jobs 1` makes "
          "them (each candidate's text made when it is, its pieces then dropped), process time "
          "of the one process; (its JSON): the part of it spent writing JSON; jobs2: --jobs 2, "
          "of all its processes. facade: the float facade (exactgrasp.floating). scipy: "
          "bench/scipy_baseline.py (per ordered pair one HiGHS Chebyshev LP, HalfspaceIntersection "
          "+ ConvexHull for the volume of a full-dimensional piece). peak MB: ru_maxrss of each "
          "child process. solves/piece: exact basic solves per full-dimensional piece (LP "
          "stages + any fallback enumeration). texts at once: candidates whose JSON was made as soon as "
          "the candidate was (the others, from the first radicand of 2^64 or more left unsplit "
          "on, are made at the end, their pieces kept until then: "
          "numbers.printing_is_canonical). CPU of a shared machine varies between runs; "
          "the ratios within one run are what count.")
    return 0


if __name__ == "__main__":
    sys.exit(main())

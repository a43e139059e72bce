"""Cost of the certificates (not a test): golden's CPU time with and without ``--certificates``.

Workloads: the paper's trapezoid at 3 fingers (examples/paper.json), bench/run.py's convex
12-gon at 3 fingers (220 combinations) and examples/octagon-rational.json at 4 fingers (70
combinations). Each row is one golden file computed and written to text (golden.golden_text,
one process, --jobs 1), timed in process CPU seconds, without and then with certificates;
"ratio" is the second over the first (the aim: at most 2). ``--only NAME`` runs one workload.

    python bench/certificates.py [--only paper/3|12-gon/3|8-gon/4]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))

WORKLOADS = {"paper/3": ("examples/paper.json", 3), "12-gon/3": ("12-gon", 3),
             "8-gon/4": ("examples/octagon-rational.json", 4)}


def _problem(source: str):
    from exactgrasp.outputs.inputs import load_problem, parse_problem

    if source == "12-gon":
        from run import twelve_gon_text

        return parse_problem(twelve_gon_text(), "12-gon")
    return load_problem(str(ROOT / source))


def _cpu(fn) -> tuple[float, object]:
    t = time.process_time()
    out = fn()
    return time.process_time() - t, out


def run(name: str) -> str:
    from exactgrasp.outputs.golden import golden_text

    source, fingers = WORKLOADS[name]
    prob = _problem(source)
    plain, a = _cpu(lambda: golden_text(prob, fingers))
    cert, b = _cpu(lambda: golden_text(prob, fingers, certificates=True))
    return (f"{name:<10} {plain:9.2f} {cert:9.2f} {cert / plain:6.2f}  "
            f"{len(a) / 1e6:7.1f} {len(b) / 1e6:7.1f}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=sorted(WORKLOADS), default=None)
    args = ap.parse_args(argv)
    print(f"{'workload':<10} {'golden s':>9} {'+certs s':>9} {'ratio':>6}  "
          f"{'MB':>7} {'+certs MB':>7}", flush=True)
    for name in [args.only] if args.only else WORKLOADS:
        print(run(name), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

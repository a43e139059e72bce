"""Cost of the certificates (not a test): golden's CPU time with and without ``--certificates``,
and the checker's on the certified file.

Workloads: the paper's trapezoid at 3 fingers (examples/paper.json), bench/run.py's convex
12-gon at 3 fingers (220 combinations) and examples/octagon-rational.json at 4 fingers (70
combinations). Each row is one golden file computed and written to text (golden.golden_text,
one process, --jobs 1), timed in process CPU seconds, without and then with certificates;
"ratio" is the second over the first (the aim: at most 2). The certified text is then written
to a temporary file and checked by a child process ``python -m gfprcheck -q FILE`` (this
checkout's gfprcheck); "checker" is that child's CPU seconds (user + system, from
resource.getrusage(RUSAGE_CHILDREN) before and after, so interpreter start-up is included),
printed over golden without and with certificates (the aim: checker/+certs at most 1).
``--only NAME`` runs one workload; ``--keep DIR`` leaves the certified files in DIR.

    python bench/certificates.py [--only paper/3|12-gon/3|8-gon/4] [--keep DIR]
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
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


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def check_cpu(path: str) -> float:
    """CPU seconds of `python -m gfprcheck -q path` in a child process; it must certify the file."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT)] + sys.path))
    t = _children_cpu()
    done = subprocess.run([sys.executable, "-m", "gfprcheck", "-q", path], env=env,
                          capture_output=True, text=True)
    cpu = _children_cpu() - t
    if done.returncode != 0:
        raise SystemExit(f"gfprcheck failed on {path}: {done.stdout}{done.stderr}")
    return cpu


def run(name: str, keep: str | None) -> str:
    from exactgrasp.outputs.golden import golden_text

    source, fingers = WORKLOADS[name]
    prob = _problem(source)
    plain, a = _cpu(lambda: golden_text(prob, fingers))
    cert, b = _cpu(lambda: golden_text(prob, fingers, certificates=True))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(keep or tmp, name.replace("/", "-") + ".json")
        with open(path, "w", encoding="utf-8") as f:
            f.write(b)
        check = check_cpu(path)
    return (f"{name:<10} {plain:9.2f} {cert:9.2f} {cert / plain:6.2f} {check:9.2f} "
            f"{check / plain:7.2f} {check / cert:7.2f}  {len(a) / 1e6:7.1f} {len(b) / 1e6:7.1f}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=sorted(WORKLOADS), default=None)
    ap.add_argument("--keep", metavar="DIR", default=None, help="leave the certified files in DIR")
    args = ap.parse_args(argv)
    print(f"{'workload':<10} {'golden s':>9} {'+certs s':>9} {'ratio':>6} {'check s':>9} "
          f"{'chk/gld':>7} {'chk/+c':>7}  {'MB':>7} {'+certs MB':>7}", flush=True)
    for name in [args.only] if args.only else WORKLOADS:
        print(run(name, args.keep), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

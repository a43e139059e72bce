"""What the Ferrari–Canny epsilon adds to an analysis (not a test).

    .venv/bin/python bench/epsilon.py [--quick]

For each workload: CPU seconds of the whole analysis (analysis.analyze, which computes epsilon
at every stable centre), of the epsilon evaluations alone (epsilon.grasp_epsilon at the same
centres, repeated), and of the opt-in GFPR search (--epsilon-search, epsilon.best_epsilon) per
candidate on a sample of candidates.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from exactgrasp.core.analysis import analyze  # noqa: E402
from exactgrasp.core.epsilon import best_epsilon, grasp_epsilon  # noqa: E402
from exactgrasp.outputs.inputs import load_problem  # noqa: E402


def _cpu(fn):
    t = time.process_time()
    out = fn()
    return time.process_time() - t, out


def run(name: str, fingers: int, search_sample: int) -> str:
    prob = load_problem(str(ROOT / "examples" / f"{name}.json"))
    total, a = _cpu(lambda: analyze(prob.polygon, prob.mus, fingers))
    stable = [c for c in a.candidates if c.stable is not None]
    eps, _ = _cpu(lambda: [grasp_epsilon(prob.polygon, prob.mus, c.labels,
                                         c.stable.ball.center_s) for c in stable])
    sample = stable[:: max(1, len(stable) // search_sample)][:search_sample]
    srch, _ = _cpu(lambda: [best_epsilon(prob.polygon, prob.mus, c.labels, c.pieces,
                                         start=c.stable.ball.center_s) for c in sample])
    per = srch / len(sample) if sample else 0.0
    return (f"{name:18} {fingers}f  {len(stable):4} stable  analysis {total:7.2f} s  "
            f"epsilon {eps:6.3f} s ({100 * eps / total:4.1f} %)  "
            f"search {per:5.2f} s/candidate ({len(sample)} sampled)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the paper's object only")
    args = ap.parse_args()
    print(run("paper", 3, 4))
    if not args.quick:
        print(run("octagon-rational", 4, 4))


if __name__ == "__main__":
    main()

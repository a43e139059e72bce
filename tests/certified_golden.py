"""The certified golden files tests/golden_certified/: golden files written with certificates.

``tests/golden`` stays as ``exactgrasp golden`` writes it without ``--certificates`` (other
implementations compare against those bytes); this directory holds a few of the same files
with every claim's certificate (docs/certificates.md), and ``paper.json``, the output of
``exactgrasp analyze examples/paper.json --format json --certificates``. Removing every
``certificate`` object and the top-level ``certificates`` from one gives the tests/golden
file byte for byte (tests/test_certificates.py checks it). To regenerate, from the repository:

    python tests/certified_golden.py
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "tests" / "golden_certified"

#: (input stem, finger counts): the paper's trapezoid, flat and empty pieces (rectangle-mu0),
#: a frictionless edge, redundant defining constraints and a candidate that is not graspable
#: (the triangle at 2 fingers).
CERTIFIED: tuple[tuple[str, tuple[int, ...]], ...] = (
    ("paper", (2,)),
    ("triangle", (2,)),
    ("square", (3,)),
    ("frictionless", (3, 4)),
    ("rectangle-mu0", (2, 3, 4)),
    ("redundant-facets", (2,)),
)


def analyze_text(stem: str = "paper") -> str:
    """``exactgrasp analyze examples/<stem>.json --format json --certificates``."""
    from exactgrasp.core import analysis
    from exactgrasp.outputs import inputs, report

    req = inputs.load_request(str(ROOT / "examples" / f"{stem}.json"))
    res = analysis.analyze(req.problem.polygon, req.mus, req.fingers, req.edges)
    return report.analysis_json(res, certificates=True)


def texts():
    """(file name, text) of every certified golden file, as written."""
    from exactgrasp.outputs import golden, inputs

    yield "paper.json", analyze_text("paper")
    for stem, fingers in CERTIFIED:
        prob = inputs.load_problem(str(ROOT / "examples" / f"{stem}.json"))
        for n in fingers:
            yield f"{stem}-{n}f.json", golden.golden_text(prob, n, certificates=True)


def main() -> int:
    OUT.mkdir(exist_ok=True)
    for name, text in texts():
        (OUT / name).write_text(text, encoding="utf-8")
        print(f"wrote {OUT / name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

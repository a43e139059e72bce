"""The paper's object (section 5), read once from examples/paper.json: the one place the tests
take it from.

The trapezoid r_01 = (2, 7), r_02 = (2, 2), r_03 = (13, 2), r_04 = (8, 7) with mu = 1/2 on every
edge and 3 fingers. ``test_paper_data.py`` checks that the package's copy
(``exactgrasp.outputs.paper``) and the proofs' copy (``proofs.common``) are the same values.
"""

from __future__ import annotations

import functools
import json
from fractions import Fraction
from pathlib import Path

from exactgrasp.core.analysis import analyze
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.polygon import make_polygon

__all__ = ["PATH", "VERTICES", "MU", "FINGERS", "polygon", "mus", "analysis", "candidate"]

#: The input file of the paper's example.
PATH = Path(__file__).resolve().parent.parent / "examples" / "paper.json"
_DOC = json.loads(PATH.read_text(encoding="utf-8"))
#: The vertices, in the paper's order (edge i runs from vertex i to vertex i + 1); tuples, so no
#: test can change them for the next one.
VERTICES: tuple[tuple[int, int], ...] = tuple(tuple(v) for v in _DOC["vertices"])
#: mu on every edge, exact.
MU: Fraction = Fraction(_DOC["mu"])
FINGERS: int = _DOC["fingers"]


def polygon():
    """The paper's trapezoid as a Polygon."""
    return make_polygon(VERTICES)


def mus():
    """mu = 1/2 for each of the four edges."""
    return friction_coefficients(MU, len(VERTICES))


@functools.lru_cache(maxsize=None)
def analysis():
    """The exact analysis of the paper's object, 3 fingers, all candidates (computed once)."""
    return analyze(polygon(), mus(), FINGERS)


def candidate(labels):
    """The candidate of edges ``labels`` (e.g. (1, 2, 4)) from :func:`analysis`."""
    return next(c for c in analysis().candidates if c.labels == tuple(labels))

"""Shared pieces of the proofs: the result record, the paper's object, random instances and the
exact LPs that are independent of the pieces' code.

Every random instance is drawn from a seeded ``random.Random``, so a run is reproducible and the
counts printed by ``python -m proofs`` are the same on every machine.
"""

from __future__ import annotations

import itertools
import math
import random
import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Iterator, Sequence

from exactgrasp.core.analysis import Candidate, analyze_candidate
from exactgrasp.core.cddlib import cdd_lp_feasible
from exactgrasp.errors import GraspError
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.polygon import Polygon, make_polygon

__all__ = ["Result", "timed", "PAPER_VERTICES", "PAPER_MU", "paper_polygon", "paper_candidate",
           "random_polygon", "random_instances", "alpha_lp", "sample_points", "is_convex"]

# The paper's object (section 5), as examples/paper.json gives it; proofs may not import
# exactgrasp.outputs (where the paper report keeps its copy): tests/test_paper_data.py checks
# that the three agree.
PAPER_VERTICES = [[2, 7], [2, 2], [13, 2], [8, 7]]
PAPER_MU = "1/2"
MUS = ("1/4", "1/2", "3/4", "1", "3/2")


@dataclass
class Result:
    """One row of the status table."""

    key: str
    claim: str
    paper: str
    status: str
    details: list[str] = field(default_factory=list)
    seconds: float = 0.0

    @property
    def command(self) -> str:
        return f"python -m proofs {self.key}"


def timed(fn: Callable, *args, **kw):
    """(result, seconds) of fn(*args, **kw)."""
    t = time.perf_counter()
    out = fn(*args, **kw)
    return out, time.perf_counter() - t


def paper_polygon() -> Polygon:
    return make_polygon(PAPER_VERTICES)


def paper_candidate(labels: Sequence[int] = (1, 2, 4)) -> Candidate:
    """A candidate of the paper's object (section 5), mu = 1/2."""
    poly = paper_polygon()
    return analyze_candidate(poly, friction_coefficients(PAPER_MU, 4), tuple(labels))


def is_convex(pts: Sequence[Sequence[int]]) -> bool:
    n = len(pts)
    signs = set()
    for i in range(n):
        a, b, c = pts[i], pts[(i + 1) % n], pts[(i + 2) % n]
        z = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
        if z == 0:
            return False
        signs.add(z > 0)
    return len(signs) == 1


def random_polygon(rng: random.Random, kind: str, k: int, R: int = 6) -> tuple[list, Polygon]:
    """A random simple polygon with k integer vertices in [-R, R]^2.

    ``kind`` "convex": vertices at sorted random angles on a circle of radius R, rounded, and
    kept only if strictly convex; "nonconvex": a star-shaped polygon with random radii in
    [0.3 R, R], kept only if it is simple and not convex.
    """
    while True:
        angs = sorted(rng.uniform(0, 2 * math.pi) for _ in range(k))
        pts = []
        for a in angs:
            rr = R if kind == "convex" else rng.uniform(0.3, 1.0) * R
            pts.append([round(rr * math.cos(a)), round(rr * math.sin(a))])
        if is_convex(pts) != (kind == "convex"):
            continue
        try:
            return pts, make_polygon(pts)
        except GraspError:
            continue


def random_instances(seed: int, count: int, kind: str, fingers: int, kmin: int = 3,
                     kmax: int = 5, R: int = 6, mus: Sequence[str] = MUS
                     ) -> Iterator[tuple[list, str, Candidate]]:
    """``count`` random polygons; yields (vertices, mu, candidate) for every graspable
    combination of ``fingers`` edges that has at least two span vectors."""
    rng = random.Random(seed)
    for _ in range(count):
        lo = max(kmin, fingers, 4 if kind == "nonconvex" else 3)   # triangles are convex
        k = rng.randint(lo, max(kmax, lo))
        pts, poly = random_polygon(rng, kind, k, R)
        mu = rng.choice(list(mus))
        mu_t = friction_coefficients(mu, len(poly.edges))
        for labels in itertools.combinations(range(1, len(poly.edges) + 1), fingers):
            cand = analyze_candidate(poly, mu_t, labels)
            if cand.graspable and len(cand.hyperplanes) >= 2:
                yield pts, mu, cand


def alpha_lp(values: Sequence[Fraction]) -> bool:
    """Exact LP: is there alpha >= 0 with sum alpha = 1 and sum alpha_j values_j = 0?

    (cddlib's exact LP via cddlib.cdd_lp_feasible; rows [b, A] mean b + A alpha >= 0.)
    This is eq. (29) with the paper's implicit "alpha not all zero", normalised.
    """
    m = len(values)
    rows = [[Fraction(0)] + [Fraction(int(i == j)) for i in range(m)] for j in range(m)]
    rows.append([Fraction(-1)] + [Fraction(1)] * m)
    rows.append([Fraction(0)] + [Fraction(v) for v in values])
    return cdd_lp_feasible(rows, eq_rows=(m, m + 1))


def sample_points(cand: Candidate, rng: random.Random, count: int) -> list[tuple[Fraction, ...]]:
    """Rational points of the unit box in s-coordinates, biased towards special positions.

    A third are random with denominators up to 8 (so many lie on box faces), a third are moved
    onto a random boundary hyperplane P_j (one coordinate solved exactly), and the rest are
    vertices of pieces and of the box (where several hyperplanes meet).
    """
    n = len(cand.edges)
    hyps = cand.hyperplanes
    pts = []
    verts = sorted({v for pr in cand.pieces for v in pr.piece.vertices_s}) if cand.pieces else []
    while len(pts) < count:
        kind = rng.randrange(3)
        if kind == 0 or (kind == 2 and not verts):
            d = rng.randint(1, 8)
            pts.append(tuple(Fraction(rng.randint(0, d), d) for _ in range(n)))
        elif kind == 1:
            h = rng.choice(hyps)
            nz = [i for i, c in enumerate(h.c) if c != 0]
            if not nz:
                continue
            i = rng.choice(nz)
            s = [Fraction(rng.randint(0, 12), 12) for _ in range(n)]
            rest = h.c0 + sum((h.c[k] * s[k] for k in range(n) if k != i), Fraction(0))
            s[i] = -rest / h.c[i]
            if 0 <= s[i] <= 1:
                pts.append(tuple(s))
        else:
            pts.append(rng.choice(verts))
    return pts

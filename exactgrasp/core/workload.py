"""How much CPU time and memory an analysis will take, estimated before it starts, so that a
job of hours or of more memory than the machine has is refused with the estimate instead of
running silently (analysis.check_work).

The model (fitted by ``bench/estimate.py``, which prints estimate beside measurement):

* every combination costs its friction cone and span vectors, CONE_SECONDS[n] at n fingers;
* every graspable one (a span vector exists) its hyperplanes, Stable GFPR and epsilons,
  CANDIDATE_SECONDS[n];
* every piece (two per pair of span vectors, V^1_qr and V^2_qr: J(J-1) for J span vectors)
  PIECE_SECONDS[n];
* all of it times :func:`size_factor` of the input numbers' bit length: exact arithmetic on
  long numerators and denominators costs more per operation (151-digit coordinates make a
  hexagon at 4 fingers several times slower than small ones);
* memory: the pieces are kept with their candidates, PIECE_BYTES[n] each, scaled by the bit
  length too, above the process's own BASE_MEGABYTES.

The graspable share and the pieces per candidate are not guessed: the span vectors of up to
SAMPLE combinations (all of them when there are no more; else an evenly spaced sample in label
order) are computed exactly, at a few milliseconds each, and scaled to all combinations.
Floats here only estimate; nothing exact depends on them.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.cone import extreme_rays_cdd
from exactgrasp.core.friction import cone_columns
from exactgrasp.core.polygon import Polygon

__all__ = ["WorkEstimate", "estimate_work", "number_bits", "size_factor", "estimate",
           "SAMPLE"]

#: Combinations whose span vectors are computed to estimate the rest.
SAMPLE = 48

#: CPU seconds per combination (cone and span vectors), per graspable candidate and per piece,
#: at n fingers, for small input numbers (bench/estimate.py on a 2-core machine). Beyond 6
#: fingers each finger multiplies the last by FINGER_GROWTH.
CONE_SECONDS = {2: 0.0006, 3: 0.0008, 4: 0.0010, 5: 0.0014, 6: 0.002}
CANDIDATE_SECONDS = {2: 0.010, 3: 0.015, 4: 0.03, 5: 0.06, 6: 0.12}
PIECE_SECONDS = {2: 0.002, 3: 0.004, 4: 0.008, 5: 0.016, 6: 0.03}
FINGER_GROWTH = 2.0
#: Bytes kept per piece at n fingers (small numbers), and the process before any candidate.
PIECE_BYTES = {2: 4_000, 3: 10_000, 4: 25_000, 5: 60_000, 6: 150_000}
BASE_MEGABYTES = 120
#: Input bits below which the size of the numbers does not matter (machine words).
SMALL_BITS = 64
#: How fast the cost grows with the bit length beyond SMALL_BITS (a power law).
SIZE_EXPONENT = 1.0


@dataclass(frozen=True)
class WorkEstimate:
    """The estimate for one analysis: ``combinations``, the expected ``graspable`` candidates
    and ``pieces``, the largest input number's ``bits``, CPU ``seconds`` and peak
    ``megabytes``."""

    combinations: int
    graspable: float
    pieces: float
    bits: int
    seconds: float
    megabytes: float


def _table(table: dict, n: int) -> float:
    k = min(max(n, 2), 6)
    return table[k] * FINGER_GROWTH ** max(0, n - 6)


def number_bits(polygon: Polygon, mus: Sequence[Fraction]) -> int:
    """The largest bit length of a numerator or denominator of the vertices and the mus."""
    nums = [c for v in polygon.vertices for c in v] + [Fraction(m) for m in mus]
    return max(max(abs(q.numerator).bit_length(), q.denominator.bit_length()) for q in nums)


def size_factor(bits: int) -> float:
    """How much more an operation costs on numbers of ``bits`` bits than on small ones."""
    return max(1.0, bits / SMALL_BITS) ** SIZE_EXPONENT


def _unrank(index: int, N: int, k: int) -> tuple[int, ...]:
    """The combination of k of the labels 1..N at ``index`` in lexicographic order."""
    out, x = [], 1
    while k:
        c = math.comb(N - x, k - 1)  # combinations that start with x
        if index < c:
            out.append(x)
            k -= 1
        else:
            index -= c
        x += 1
    return tuple(out)


def _sample(N: int, fingers: int, count: int) -> list[tuple[int, ...]]:
    if count <= SAMPLE:
        return list(itertools.combinations(range(1, N + 1), fingers))
    return [_unrank(i * count // SAMPLE, N, fingers) for i in range(SAMPLE)]


#: Typical span vectors of a graspable candidate at n fingers (bench inputs), for estimate()
#: without a polygon.
TYPICAL_SPAN_VECTORS = {2: 2, 3: 4, 4: 11, 5: 21, 6: 40}


def estimate(fingers: int, combinations: int, graspable: float | None = None,
             pieces: float | None = None, bits: int = 0) -> WorkEstimate:
    """The estimate from counts: ``graspable`` candidates and ``pieces`` in all (default: every
    combination graspable with the typical span vectors), input numbers of ``bits`` bits."""
    if graspable is None:
        graspable = float(combinations)
    if pieces is None:
        j = TYPICAL_SPAN_VECTORS[min(max(fingers, 2), 6)] + max(0, fingers - 6) * 10
        pieces = graspable * j * (j - 1)
    factor = size_factor(bits)
    seconds = (combinations * _table(CONE_SECONDS, fingers)
               + graspable * _table(CANDIDATE_SECONDS, fingers)
               + pieces * _table(PIECE_SECONDS, fingers)) * factor
    megabytes = BASE_MEGABYTES + pieces * _table(PIECE_BYTES, fingers) * factor / 1e6
    return WorkEstimate(combinations, graspable, pieces, bits, seconds, megabytes)


def estimate_work(polygon: Polygon, mus: Sequence[Fraction], fingers: int,
                  edges: Sequence[int] | None = None) -> WorkEstimate:
    """The estimate for every combination of ``fingers`` edges of the polygon (or only
    ``edges``), from the span vectors of a sample of them."""
    N = len(polygon.edges)
    if edges is not None:
        count, sample = 1, [tuple(edges)]
    else:
        count = math.comb(N, fingers)
        sample = _sample(N, fingers, count)
    js = [len(extreme_rays_cdd(_e1(polygon, mus, c))) for c in sample]
    graspable = count * sum(j > 0 for j in js) / len(js)
    pieces = count * sum(j * (j - 1) for j in js) / len(js)
    return estimate(fingers, count, graspable, pieces, number_bits(polygon, mus))


def _e1(polygon: Polygon, mus: Sequence[Fraction], labels) -> list[list[Fraction]]:
    cols = cone_columns([polygon.edge(i) for i in labels], mus)
    return [[c.v[0] for c in cols], [c.v[1] for c in cols]]

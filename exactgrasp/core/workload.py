"""How much CPU time and memory an analysis will take, estimated before it starts, so that a
job of hours or of more memory than the machine has is refused with the estimate instead of
running silently (analysis.check_work).

The model (fitted by ``bench/estimate.py``, which prints estimate beside measurement):

* every combination costs its friction cone and span vectors, CONE_SECONDS[n] at n fingers;
* every graspable one (a span vector exists) its hyperplanes, Stable GFPR and epsilons,
  CANDIDATE_SECONDS[n], and for the epsilons' torques about the centroid CENTROID_SECONDS per
  (kilobit of the centroid's numbers) ** CENTROID_EXPONENT: the exact centroid of a polygon
  has a common denominator of its vertices, thousands of bits for a thousand vertices, so
  that on 2 fingers the epsilons of a 1000-vertex polygon cost 50 times those of a 10-gon;
* every piece (two per pair of span vectors, V^1_qr and V^2_qr: J(J-1) for J span vectors)
  PIECE_SECONDS[n];
* the candidates and pieces times :func:`size_factor` of the size of the numbers, measured
  by the bit length of the irrational squared edge lengths (the radicands of the square roots
  every piece computes with): the input numbers' size, which is what makes them long, and
  their kind (a hexagon with 20-digit coordinates costs 15 times more per piece at 4 fingers
  than examples/hexagon.json);
* memory: the pieces are kept with their candidates, PIECE_BYTES[n] each, scaled by the bit
  length too, above the process's own BASE_MEGABYTES. The pieces are what grows: a 7-gon at
  7 fingers has 112 span vectors and so 12,432 pieces, each in 7 dimensions.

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
           "centroid_bits", "radicand_bits", "SAMPLE"]

#: Combinations whose span vectors are computed to estimate the rest.
SAMPLE = 48

#: CPU seconds per combination (cone and span vectors), per graspable candidate and per piece,
#: at n fingers, for small input numbers (fitted by bench/estimate.py on a 2-core machine, to
#: the hexagon, octagon and 12-gon at 3 to 6 fingers and 2 fingers on 10 to 1000 vertices).
#: Beyond 6 fingers each finger multiplies the last by FINGER_GROWTH (the hexagon's growth
#: from 4 to 6 fingers).
CONE_SECONDS = {2: 0.0006, 3: 0.0008, 4: 0.001, 5: 0.0014, 6: 0.002}
CANDIDATE_SECONDS = {2: 0.0025, 3: 0.005, 4: 0.01, 5: 0.02, 6: 0.04}
PIECE_SECONDS = {2: 0.0007, 3: 0.0013, 4: 0.0032, 5: 0.007, 6: 0.0185}
FINGER_GROWTH = 2.5
#: The epsilons of a graspable candidate use the polygon's centroid and radius, whose
#: denominators grow with the polygon (a common denominator of every vertex: thousands of bits
#: for a thousand vertices): CPU seconds per graspable candidate per (kilobit of the centroid)
#: ** CENTROID_EXPONENT (fitted on 40 to 1000 vertices).
CENTROID_SECONDS = 0.005
CENTROID_EXPONENT = 1.4
#: Bytes kept per piece at n fingers (small numbers; each piece keeps its H- and
#: V-representations, up to 2^n vertices); beyond 6 fingers doubled per finger.
PIECE_BYTES = {2: 15_000, 3: 12_000, 4: 15_000, 5: 25_000, 6: 85_000}
#: Peak resident megabytes of the process before any candidate (Python, flint, cddlib).
BASE_MEGABYTES = 50
#: The size of the numbers: the bit length r of the largest irrational squared edge length
#: L_i^2 (a radicand of the square roots every piece computes with). Below SIZE_FLOOR bits it
#: does not matter; beyond, the pieces cost 1 + ((r - SIZE_FLOOR) / SIZE_BITS) ** SIZE_EXPONENT
#: times more (fitted at 4 fingers: the hexagon, the octagon and the hexagon with 20-digit to
#: 151-digit coordinates; 2.5x per finger less at 3 fingers, not at all at 2, where a number
#: of the square-root field has at most 4 terms), memory MEMORY_EXPONENT instead.
SIZE_FLOOR = 12
SIZE_BITS = 12.2
SIZE_EXPONENT = 1.1
MEMORY_EXPONENT = 0.85


@dataclass(frozen=True)
class WorkEstimate:
    """The estimate for one analysis: ``combinations``, the expected ``graspable`` candidates
    and ``pieces``, the largest input number's ``bits``, CPU ``seconds`` and peak
    ``megabytes``.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.workload import estimate_work
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> w = estimate_work(poly, friction_coefficients("1/2", 4), 3)
        >>> w.combinations, w.graspable, w.pieces, round(w.megabytes, 6)
        (4, 4.0, 100.0, 51.2)
    """

    combinations: int
    graspable: float
    pieces: float
    bits: int
    seconds: float
    megabytes: float
    #: the largest irrational squared edge length's bit length (size_factor)
    radicand_bits: int = 0


def _table(table: dict, n: int, growth: float = FINGER_GROWTH) -> float:
    k = min(max(n, 2), 6)
    return table[k] * growth ** max(0, n - 6)


def number_bits(polygon: Polygon, mus: Sequence[Fraction]) -> int:
    """The largest bit length of a numerator or denominator of the vertices and the mus.

    Args:
        polygon: the polygon.
        mus: the friction coefficients.

    Returns:
        The bit length (13 = 0b1101 has 4 bits).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.workload import number_bits
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> number_bits(poly, friction_coefficients("1/2", 4))
        4
    """
    nums = [c for v in polygon.vertices for c in v] + [Fraction(m) for m in mus]
    return max(max(abs(q.numerator).bit_length(), q.denominator.bit_length()) for q in nums)


def size_factor(radicand_bits: int, fingers: int, exponent: float = SIZE_EXPONENT) -> float:
    """How much more a piece costs with squared edge lengths of ``radicand_bits`` bits than
    with small ones, at ``fingers`` fingers (see SIZE_FLOOR).

    Args:
        radicand_bits: the bit length of the largest irrational L_i^2 (:func:`radicand_bits`).
        fingers: the number of fingers.
        exponent: the growth exponent (SIZE_EXPONENT for time, MEMORY_EXPONENT for memory).

    Returns:
        A factor >= 1.0 (exactly 1.0 at 2 fingers and up to SIZE_FLOOR bits).

    Example:
        >>> from exactgrasp.core.workload import size_factor
        >>> size_factor(12, 4), size_factor(36, 2), round(size_factor(36, 4), 6)
        (1.0, 1.0, 3.104925)
    """
    grow = ((max(0, radicand_bits - SIZE_FLOOR) / SIZE_BITS) ** exponent
            * {2: 0.0, 3: 0.4}.get(fingers, 1.0))
    return 1.0 + grow


def radicand_bits(polygon: Polygon) -> int:
    """The largest bit length of the numerator or denominator of an irrational L_i^2 (0 when
    every edge length is rational).

    Args:
        polygon: the polygon.

    Returns:
        The bit length.

    Example:
        The trapezoid's squared edge lengths are 25, 121, 50 and 36; only 50 is not a square:

        >>> from exactgrasp import make_polygon
        >>> from exactgrasp.core.workload import radicand_bits
        >>> radicand_bits(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]))
        6
        >>> radicand_bits(make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]]))
        0
    """
    def square(q: Fraction) -> bool:
        return all(math.isqrt(v) ** 2 == v for v in (q.numerator, q.denominator))

    return max((max(e.length2.numerator.bit_length(), e.length2.denominator.bit_length())
                for e in polygon.edges if not square(e.length2)), default=0)


def centroid_bits(polygon: Polygon) -> int:
    """The largest bit length of a numerator or denominator of the polygon's centroid.

    Args:
        polygon: the polygon.

    Returns:
        The bit length.

    Example:
        The trapezoid's centroid is (325/51, 217/51):

        >>> from exactgrasp import make_polygon
        >>> from exactgrasp.core.workload import centroid_bits
        >>> centroid_bits(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]))
        9
    """
    return max(max(abs(q.numerator).bit_length(), q.denominator.bit_length())
               for q in polygon.centroid)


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
             pieces: float | None = None, bits: int = 0, centroid: int = 0,
             radicand: int = 0) -> WorkEstimate:
    """The estimate from counts: ``graspable`` candidates and ``pieces`` in all (default: every
    combination graspable with the typical span vectors), input numbers of ``bits`` bits (for
    the record), a centroid of ``centroid`` bits and squared edge lengths of ``radicand``
    bits (radicand_bits).

    Args:
        fingers: the number of fingers.
        combinations: the number of edge combinations analysed.
        graspable: the expected graspable candidates (default: all of them).
        pieces: the expected pieces in all (default: TYPICAL_SPAN_VECTORS per candidate).
        bits: the largest input number's bit length, recorded only.
        centroid: the centroid's bit length (:func:`centroid_bits`).
        radicand: the largest irrational L_i^2's bit length (:func:`radicand_bits`).

    Returns:
        The :class:`WorkEstimate` (floats: an estimate only).

    Example:
        Fifteen combinations at 4 fingers, 11 span vectors each, so 110 pieces each:

        >>> from exactgrasp.core.workload import estimate
        >>> e = estimate(4, 15)
        >>> e.pieces, round(e.seconds, 6), round(e.megabytes, 6)
        (1650.0, 5.445, 74.75)
    """
    if graspable is None:
        graspable = float(combinations)
    if pieces is None:
        j = TYPICAL_SPAN_VECTORS[min(max(fingers, 2), 6)] + max(0, fingers - 6) * 10
        pieces = graspable * j * (j - 1)
    factor = size_factor(radicand, fingers)
    per_candidate = (_table(CANDIDATE_SECONDS, fingers) * factor
                     + CENTROID_SECONDS * (centroid / 1000) ** CENTROID_EXPONENT)
    seconds = (combinations * _table(CONE_SECONDS, fingers) + graspable * per_candidate
               + pieces * _table(PIECE_SECONDS, fingers) * factor)
    megabytes = BASE_MEGABYTES + pieces * _table(PIECE_BYTES, fingers, 2.0) * size_factor(
        radicand, fingers, MEMORY_EXPONENT) / 1e6
    return WorkEstimate(combinations, graspable, pieces, bits, seconds, megabytes, radicand)


def estimate_work(polygon: Polygon, mus: Sequence[Fraction], fingers: int,
                  edges: Sequence[int] | None = None) -> WorkEstimate:
    """The estimate for every combination of ``fingers`` edges of the polygon (or only
    ``edges``), from the span vectors of a sample of them.

    Args:
        polygon: the polygon.
        mus: the friction coefficients, one per edge.
        fingers: the number of fingers.
        edges: one combination of edge labels to estimate alone.

    Returns:
        The :class:`WorkEstimate`.

    Example:
        Candidate (1, 2, 4) has 4 span vectors, so 4 * 3 = 12 pieces:

        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.workload import estimate_work
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> w = estimate_work(poly, friction_coefficients("1/2", 4), 3, (1, 2, 4))
        >>> w.combinations, w.graspable, w.pieces, w.radicand_bits
        (1, 1.0, 12.0, 6)
    """

    N = len(polygon.edges)
    if edges is not None:
        count, sample = 1, [tuple(edges)]
    else:
        count = math.comb(N, fingers)
        sample = _sample(N, fingers, count)
    js = [len(extreme_rays_cdd(_e1(polygon, mus, c))) for c in sample]
    graspable = count * sum(j > 0 for j in js) / len(js)
    pieces = count * sum(j * (j - 1) for j in js) / len(js)
    return estimate(fingers, count, graspable, pieces, number_bits(polygon, mus),
                    centroid_bits(polygon), radicand_bits(polygon))


def _e1(polygon: Polygon, mus: Sequence[Fraction], labels) -> list[list[Fraction]]:
    cols = cone_columns([polygon.edge(i) for i in labels], mus)
    return [[c.v[0] for c in cols], [c.v[1] for c in cols]]

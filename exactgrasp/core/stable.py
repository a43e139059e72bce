"""The Stable GFPR (section 4.3, eq. 53, and the volume tie-break) and the ranking of candidates.

Per candidate, the Stable GFPR is the piece whose largest inscribed ball has the largest radius
(exact comparison). Pieces whose radii are exactly equal are compared by volume, the larger
winning (section 4.3); if radius and volume are both exactly equal, the piece with the smallest
(q, r, side) is taken, so the choice is deterministic. The recommended finger positions are the
canonical centre of that ball (balls.py), and the contact points r_i = r_0i + l_i t_i (eq. 9).

Across candidates the same order ranks them: larger stable radius first, then larger stable
volume, then the smaller tuple of edge labels. "best" is the first of that ranking.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Sequence

from exactgrasp.core.balls import Ball, EnumerationCounts
from exactgrasp.core.numbers import Radical
from exactgrasp.core.polygon import Edge
from exactgrasp.core.regions import Piece

__all__ = ["PieceResult", "choose_stable", "contact_points", "rank_key_compare", "tie_ranked"]


@dataclass(frozen=True)
class PieceResult:
    """A piece with its exact volume (arc length), largest inscribed ball and largest cube
    (icr.Cube: the independent contact regions), both None if the piece is flat.

    ``radius`` is the ball's radius (eq. 53), 0 for a flat piece.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> best = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)).stable
        >>> best.piece.key, str(best.radius), str(best.volume)
        ((1, 2, 2), '5*sqrt(2)/4', '1075/8')
    """

    piece: Piece
    volume: Radical
    ball: Ball | None
    counts: EnumerationCounts | None = None
    cube: object = None

    @property
    def radius(self) -> Radical:
        return self.ball.radius if self.ball is not None else Radical(0)


def _cmp(a, b) -> int:
    return (a > b) - (a < b)


def _compare(x: PieceResult, y: PieceResult) -> int:
    """Negative when x is the more stable piece (radius, then volume, then (q, r, side))."""
    c = _cmp(y.radius, x.radius)
    if c:
        return c
    c = _cmp(y.volume, x.volume)
    if c:
        return c
    return _cmp(x.piece.key, y.piece.key)


def choose_stable(pieces: Sequence[PieceResult]) -> PieceResult | None:
    """The Stable GFPR among the pieces, or None when no piece is full-dimensional.

    The largest inscribed radius wins (eq. 53), then the larger volume, then the smaller
    (q, r, side).

    Args:
        pieces: a candidate's pieces with their balls and volumes.

    Returns:
        The most stable full-dimensional piece, or None.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.stable import choose_stable
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> choose_stable(c.pieces).piece.key, choose_stable([]) is None
        ((1, 2, 2), True)
    """
    full = [p for p in pieces if p.ball is not None]
    if not full:
        return None
    return sorted(full, key=functools.cmp_to_key(_compare))[0]


def tie_ranked(pieces: Sequence[PieceResult]) -> list[PieceResult]:
    """Full-dimensional pieces from most to least stable (the order of the table).

    Args:
        pieces: a candidate's pieces with their balls and volumes.

    Returns:
        The full-dimensional pieces, sorted as :func:`choose_stable` ranks them.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.stable import tie_ranked
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> [p.piece.key for p in tie_ranked(c.pieces)][:3], len(c.pieces)
        ([(1, 2, 2), (1, 4, 2), (2, 3, 1)], 12)
    """
    return sorted((p for p in pieces if p.ball is not None), key=functools.cmp_to_key(_compare))


def contact_points(edges: Sequence[Edge], center_s: Sequence[Radical]) -> list[tuple[Radical, Radical]]:
    """r_i = r_0i + l_i t_i = r_0i + s_i d_i for the recommended positions (eq. 9).

    Args:
        edges: the candidate's edges.
        center_s: the finger positions as fractions s_i of the edges (e.g. a ball's
            ``center_s``).

    Returns:
        One exact contact point (x, y) per finger.

    Example:
        >>> from exactgrasp.core.stable import contact_points
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> c = analyze_candidate(poly, mus, (1, 2, 4))
        >>> [tuple(map(str, p)) for p in contact_points(c.edges, c.stable.ball.center_s)]
        [('2', '9/2'), ('5', '2'), ('5', '7')]
    """
    return [(Radical(e.start[0]) + s * e.d[0], Radical(e.start[1]) + s * e.d[1])
            for e, s in zip(edges, center_s)]


def rank_key_compare(a: tuple, b: tuple, metric=lambda p: p.radius) -> int:
    """Compare (stable PieceResult or None, edges) pairs for the ranking of candidates: the
    larger ``metric`` (the radius; icr ranks by the cube's half-width), then the larger volume,
    then the smaller edge labels.

    Args:
        a: a pair (stable PieceResult or None, edge labels).
        b: a pair (stable PieceResult or None, edge labels).
        metric: the quantity compared first, larger first (default: the radius).

    Returns:
        Negative when ``a`` ranks first, positive when ``b`` does, 0 for equal pairs; a
        candidate with no stable piece ranks after every one that has one.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.stable import rank_key_compare
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> s = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)).stable
        >>> rank_key_compare((s, (1, 2, 4)), (None, (1, 2, 3)))
        -1
        >>> rank_key_compare((None, (1, 2, 4)), (None, (1, 2, 3)))
        1
    """

    (pa, ea), (pb, eb) = a, b
    if pa is None or pb is None:
        if pa is None and pb is None:
            return _cmp(ea, eb)
        return 1 if pa is None else -1
    c = _cmp(metric(pb), metric(pa)) or _cmp(pb.volume, pa.volume)
    return c or _cmp(ea, eb)

"""Span vectors h_1j of the internal-force cone {k >= 0 : E1 k = 0} (eqs. 4-8).

Two independent methods compute the extreme rays:

* :func:`extreme_rays_cdd`: cddlib's exact double description (cddlib.py) on the
  H-representation E1 k = 0 (linearity), k >= 0;
* :func:`extreme_rays_supports`: E1 has 2 rows, so an extreme ray's support S has
  rank(E1_S) = |S| - 1 <= 2, i.e. |S| <= 3. A ray of the pointed cone is extreme iff the
  columns of its support have a one-dimensional null space. So: for every support S of size
  2 or 3, compute the null space of E1_S exactly; keep it when it is one-dimensional and
  spanned by a strictly positive vector.

Canonical form (both methods): each ray scaled to the primitive integer vector in the rational
basis ê_ic (see friction.py), rays ordered by support size, then by the support's column indices
lexicographically. For the paper's candidate 1-2-4 this is the paper's own order of eq. (56).
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.cddlib import matrix_vertices
from exactgrasp.core.linalg import nullspace

__all__ = ["extreme_rays_cdd", "extreme_rays_supports", "canonical_ray", "support"]

Ray = tuple[Fraction, ...]


def canonical_ray(k: Sequence[Fraction]) -> Ray:
    """Scale a nonnegative nonzero vector to the primitive integer vector (gcd 1).

    Args:
        k: exact rationals (ints, Fractions or strings such as "3/4"), not all zero.

    Returns:
        The positive multiple of k with coprime integer entries, as a tuple of Fractions.

    Example:
        >>> [str(x) for x in canonical_ray(["1/2", 0, "3/4"])]
        ['2', '0', '3']
    """
    qs = [Fraction(x) for x in k]
    den = math.lcm(*(q.denominator for q in qs))
    ints = [int(q * den) for q in qs]
    g = math.gcd(*ints)
    return tuple(Fraction(i // g) for i in ints)


def support(k: Sequence[Fraction]) -> tuple[int, ...]:
    """The indices (0-based) of the nonzero entries of ``k``: the cone edges a span vector uses.

    Example:
        >>> from exactgrasp.core.cone import support
        >>> support([0, 3, 0, 1])
        (1, 3)
    """
    return tuple(i for i, x in enumerate(k) if x != 0)


def _order(rays: Sequence[Ray]) -> list[Ray]:
    return sorted(rays, key=lambda r: (len(support(r)), support(r)))


def extreme_rays_cdd(E1: Sequence[Sequence[Fraction]]) -> list[Ray]:
    """Extreme rays of {k >= 0 : E1 k = 0} with cddlib's exact double description.

    Args:
        E1: the 2 x n matrix of the cone edges' directions ê_ic (its columns), exact rationals.

    Returns:
        The span vectors h_1j (eqs. 4-8) in canonical form and order (module docstring).

    Example:
        >>> [[str(x) for x in r] for r in extreme_rays_cdd([[1, -1, 0, 0], [1, 0, -1, -1]])]
        [['1', '1', '1', '0'], ['1', '1', '0', '1']]
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> E1 = [[col.v[0] for col in c.columns], [col.v[1] for col in c.columns]]
        >>> [[str(x) for x in r] for r in extreme_rays_cdd(E1)][2]  # eq. (56)
        ['264', '0', '90', '0', '0', '275']
    """
    ncols = len(E1[0])
    rows = [[0] + list(r) for r in E1]
    rows += [[0] + [int(i == j) for i in range(ncols)] for j in range(ncols)]
    _, rays, lines = matrix_vertices(rows, eq_rows=range(len(E1)))
    if lines:
        raise AssertionError("the force cone k >= 0 is pointed; cddlib reported a line")
    return _order({canonical_ray(r) for r in rays if any(r)})


def extreme_rays_supports(E1: Sequence[Sequence[Fraction]]) -> list[Ray]:
    """Extreme rays by enumerating supports of size 2 and 3 (independent of cddlib).

    Args:
        E1: the 2 x n matrix of the cone edges' directions ê_ic (its columns), exact rationals.

    Returns:
        The span vectors h_1j (eqs. 4-8) in canonical form and order, as
        :func:`extreme_rays_cdd` gives them.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> E1 = [[col.v[0] for col in c.columns], [col.v[1] for col in c.columns]]
        >>> rays = extreme_rays_supports(E1)
        >>> len(rays), [support(r) for r in rays], rays == extreme_rays_cdd(E1)
        (4, [(2, 4), (3, 5), (0, 2, 5), (1, 2, 5)], True)
    """
    ncols = len(E1[0])
    found = set()
    for size in (2, 3):
        for S in itertools.combinations(range(ncols), size):
            sub = [[row[c] for c in S] for row in E1]
            ns = nullspace(sub)
            if len(ns) != 1:
                continue
            v = ns[0]
            if all(x > 0 for x in v):
                pass
            elif all(x < 0 for x in v):
                v = [-x for x in v]
            else:
                continue
            k = [Fraction(0)] * ncols
            for c, x in zip(S, v):
                k[c] = x
            found.add(canonical_ray(k))
    return _order(found)

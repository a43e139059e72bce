"""Boundary hyperplanes P_j of the GFPR (eqs. 13-21).

For span vector h_1j the moment of the internal force about the origin, as a function of the
finger positions, is g_j(l) = (l^T A + b) h_1j (eq. 13). In the fractions s_i = l_i / L_i of the
edges it is rational:

    g_j(s) = sum_i s_i (d_i (x) F_ij) + sum_i r_0i (x) F_ij,     F_ij = sum_c k_ic ê_ic,

where F_ij is the force of finger i in the internal force h_1j (ê are the rational cone edges of
friction.py and k the canonical rational ray of cone.py), d_i = L_i t_i and (x) the cross
product. In arc length, l_i = L_i s_i, so the coefficient of l_i is (d_i (x) F_ij) / L_i: this is
A h_1j up to the positive factor relating our ray scale to the paper's. P_j^+ is g_j >= 0 and
P_j^- is g_j <= 0 (eqs. 20-21); all rescalings here are by positive factors, so sides are kept.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.friction import ConeEdge
from exactgrasp.core.linalg import cross
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.polygon import Edge

__all__ = ["Hyperplane", "boundary_hyperplane", "paper_k", "moment_matrices"]


@dataclass(frozen=True)
class Hyperplane:
    """P_j = {g_j = 0} with g_j(s) = c . s + c0 (rational, s-coordinates).

    ``lengths2`` are the L_i^2 of the candidate's edges, giving the arc-length form.

    Example:
        >>> from fractions import Fraction
        >>> h = Hyperplane(1, (Fraction(2), Fraction(-1)), Fraction(-1), (Fraction(4), 1))
        >>> h.g_s([1, 1]), h.g_l([2, 1]), h.norm2_l, h.is_degenerate()
        (Fraction(0, 1), Radical('0'), Fraction(2, 1), False)
    """

    label: int
    c: tuple[Fraction, ...]
    c0: Fraction
    lengths2: tuple[Fraction, ...]
    #: the candidate's edge labels (names l_i by edge, as the paper does: l_4 for edge 4)
    edge_labels: tuple[int, ...] = ()

    def g_s(self, s: Sequence) -> object:
        """g_j at fractions s (exact)."""
        v = self.c0
        for ci, si in zip(self.c, s):
            v = v + ci * si
        return v

    def g_l(self, l: Sequence) -> object:
        """g_j at arc lengths l (exact; l may hold Radicals)."""
        v = Radical(self.c0)
        for ci, li, L2 in zip(self.c, l, self.lengths2):
            v = v + ci * li / sqrt(L2)
        return v

    @property
    def normal_l(self) -> tuple[Radical, ...]:
        """Coefficients of l: c_i / L_i, a positive multiple of A h_1j."""
        return tuple(ci / sqrt(L2) for ci, L2 in zip(self.c, self.lengths2))

    @property
    def norm2_l(self) -> Fraction:
        """|normal_l|^2 = sum c_i^2 / L_i^2 (rational)."""
        return sum((ci * ci / L2 for ci, L2 in zip(self.c, self.lengths2)), Fraction(0))

    @property
    def norm_l(self) -> Radical:
        return sqrt(self.norm2_l)

    def unit_form(self) -> tuple[tuple[Radical, ...], Radical]:
        """(unit normal, offset) with P_j = {l : normal . l + offset = 0}, as eqs. (58)-(61)."""
        nrm = self.norm_l
        return tuple(a / nrm for a in self.normal_l), self.c0 / nrm

    def is_degenerate(self) -> bool:
        """True when g_j does not depend on l (a constant: P_j is empty or everything)."""
        return all(ci == 0 for ci in self.c)


def boundary_hyperplane(label: int, edges: Sequence[Edge], cols: Sequence[ConeEdge],
                        ray: Sequence[Fraction]) -> Hyperplane:
    """P_label for the ray ``ray`` over columns ``cols`` (eq. 19), in s-coordinates.

    Args:
        label: the index j of the span vector h_1j (the hyperplane's label).
        edges: the candidate's edges, one per finger.
        cols: the columns of E1 (friction.cone_columns of ``edges``).
        ray: the span vector in the rational basis ê_ic (cone.py), one entry per column.

    Returns:
        The Hyperplane g_j(s) = c . s + c0 (eqs. 13, 19).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> from exactgrasp.core.friction import cone_columns
        >>> edges = [poly.edges[i - 1] for i in (1, 2, 4)]
        >>> cols = cone_columns(edges, mus)
        >>> ray = (264, 0, 90, 0, 0, 275)  # h_13 of candidate 1-2-4 (cone.py)
        >>> h = boundary_hyperplane(3, edges, cols, ray)
        >>> [str(x) for x in h.c], str(h.c0), h.unit_form()[1]
        (['6600', '10890', '9900'], '-12375', Radical('-15*sqrt(2)/4'))
    """
    c, c0 = [], Fraction(0)
    for e in edges:
        fx = sum((k * col.v[0] for k, col in zip(ray, cols) if col.edge == e.label), Fraction(0))
        fy = sum((k * col.v[1] for k, col in zip(ray, cols) if col.edge == e.label), Fraction(0))
        c.append(cross(e.d, (fx, fy)))
        c0 += cross(e.start, (fx, fy))
    return Hyperplane(label, tuple(c), c0, tuple(e.length2 for e in edges),
                      tuple(e.label for e in edges))


def paper_k(ray: Sequence[Fraction], cols: Sequence[ConeEdge]) -> tuple[Radical, ...]:
    """The ray in the paper's basis (unit cone edges e_ic), scaled to unit length (eq. 56).

    Args:
        ray: the span vector in the rational basis ê_ic (cone.py).
        cols: the columns of E1 it is expressed over (friction.cone_columns).

    Returns:
        The unit vector k of the paper, exact (Radicals).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> from exactgrasp.core.friction import cone_columns
        >>> edges = [poly.edges[i - 1] for i in (1, 2, 4)]
        >>> cols = cone_columns(edges, mus)
        >>> ray = (264, 0, 90, 0, 0, 275)  # h_13 of candidate 1-2-4 (cone.py)
        >>> [str(x) for x in paper_k(ray, cols)]
        ['2*sqrt(2)/5', '0', '3*sqrt(2)/10', '0', '0', 'sqrt(2)/2']
    """
    k = [r * col.norm for r, col in zip(ray, cols)]
    n2 = sum((r * r * col.length2 for r, col in zip(ray, cols)), Fraction(0))
    nrm = sqrt(n2)
    return tuple(x / nrm for x in k)


def moment_matrices(edges: Sequence[Edge], cols: Sequence[ConeEdge]):
    """A (n x 2n, eq. 14) and b (1 x 2n, eq. 16) in the paper's unit basis, exact.

    Columns follow ``cols``; row i of A holds [t_i (x)] e_ic in the columns of finger i.

    Args:
        edges: the candidate's edges, one per finger.
        cols: the columns of E1 (friction.cone_columns of ``edges``).

    Returns:
        (A, b): A as a list of n rows of 2n Radicals, b as a list of 2n Radicals.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> from exactgrasp.core.friction import cone_columns
        >>> edges = [poly.edges[i - 1] for i in (1, 2, 4)]
        >>> cols = cone_columns(edges, mus)
        >>> A, b = moment_matrices(edges, cols)
        >>> [str(x) for x in A[0]]
        ['2*sqrt(5)/5', '2*sqrt(5)/5', '0', '0', '0', '0']
        >>> [str(x) for x in b[:2]]
        ['-12*sqrt(5)/5', '-16*sqrt(5)/5']
    """
    A = []
    for e in edges:
        t = e.t
        A.append([cross(t, col.unit) if col.edge == e.label else Radical(0) for col in cols])
    by_label = {e.label: e for e in edges}
    b = [cross(by_label[col.edge].start, col.unit) for col in cols]
    return A, b

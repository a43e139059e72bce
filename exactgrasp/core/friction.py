"""Coulomb friction cones at point contacts (eq. 1).

The friction cone of edge i is spanned by e_i1 ∝ n_i - mu_i t_i and e_i2 ∝ n_i + mu_i t_i
(docs/design.md; this reproduces the paper's e values of section 5). Internally we use the
unnormalised rational vectors  ê_i1 = L_i (n_i - mu_i t_i) = inward_i - mu_i d_i  and
ê_i2 = inward_i + mu_i d_i: scaling a cone edge by a positive factor does not change the set of
forces. Their length is |ê_ic| = L_i sqrt(1 + mu_i^2), so the paper's unit e_ic = ê_ic / |ê_ic|.

A frictionless edge (mu_i = 0) has a one-ray cone, the inward normal: it contributes a single
column to E1 (two equal columns would only duplicate every span vector).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from exactgrasp.errors import InputError, InputTypeError, shown
from exactgrasp.core.limits import DEFAULT_LIMITS, Limits
from exactgrasp.core.numbers import Radical, exact, sqrt
from exactgrasp.core.polygon import Edge

__all__ = ["ConeEdge", "friction_coefficients", "cone_edges", "cone_columns", "MAX_EDGES"]

#: The most edges friction_coefficients takes: far beyond any polygon the vertex limit lets
#: through, but a bound, so that a junk count is an InputError rather than a tuple of its size.
MAX_EDGES = 1 << 20


@dataclass(frozen=True)
class ConeEdge:
    """Cone edge e_ic of edge ``edge`` (c = 1 or 2): rational direction ``v`` = ê_ic.

    Example:
        >>> from exactgrasp import cone_edges, make_polygon
        >>> e11 = cone_edges(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]).edges[0], "1/2")[0]
        >>> e11.name, e11.v, e11.norm
        ('k11', (Fraction(5, 1), Fraction(5, 2)), Radical('5*sqrt(5)/2'))
        >>> e11.unit  # the paper's e_11 of section 5
        (Radical('2*sqrt(5)/5'), Radical('sqrt(5)/5'))
    """

    edge: int
    c: int
    v: tuple[Fraction, Fraction]
    mu: Fraction
    length2: Fraction  # |ê_ic|^2 = L_i^2 (1 + mu^2)

    @property
    def norm(self) -> Radical:
        return sqrt(self.length2)

    @property
    def unit(self) -> tuple[Radical, Radical]:
        """The paper's unit cone edge e_ic."""
        r = self.norm
        return (self.v[0] / r, self.v[1] / r)

    @property
    def name(self) -> str:
        return f"k{self.edge}{self.c}"


def friction_coefficients(mu: object, n_edges: int, source: str = "mu", *,
                          limits: Limits = DEFAULT_LIMITS) -> tuple[Fraction, ...]:
    """Per-edge exact friction coefficients from one value or a list of one value per edge.

    Args:
        mu: one value for every edge, or a list of ``n_edges`` values; each an exact number
            (an int, a Fraction, or text such as ``"1/2"`` or ``"0.5"``; numbers.exact), none
            negative (0 is a frictionless edge).
        n_edges: the number of edges of the polygon.
        source: what the coefficients are called in error messages.
        limits: the number limits each value is read within.

    Returns:
        One Fraction per edge, in edge order.

    Raises:
        InputError: a negative value, a Python float, or a list of the wrong length.

    Example:
        >>> from exactgrasp import friction_coefficients
        >>> friction_coefficients("1/2", 3)
        (Fraction(1, 2), Fraction(1, 2), Fraction(1, 2))
        >>> friction_coefficients(["0.3", 0, "1/4"], 3)
        (Fraction(3, 10), Fraction(0, 1), Fraction(1, 4))
    """
    if not isinstance(source, str):
        raise InputTypeError(f"source: {shown(source)} is not a string")
    if not isinstance(limits, Limits):
        raise InputTypeError(f"limits: {shown(limits)} is not a Limits")
    if isinstance(n_edges, bool) or not isinstance(n_edges, int) or not (
            1 <= n_edges <= MAX_EDGES):
        raise InputError(f"n_edges: {shown(n_edges)} is not a number of edges (1 to "
                         f"{MAX_EDGES})")
    if isinstance(mu, (list, tuple)):
        if len(mu) != n_edges:
            raise InputError(f"{source}: a list of friction coefficients needs one value per "
                             f"edge ({n_edges}), got {len(mu)}")
        vals = tuple(exact(m, f"{source}, edge {i}", limits=limits) for i, m in enumerate(mu, 1))
        labels = [f"edge {i}" for i in range(1, n_edges + 1)]
    else:
        v = exact(mu, source, limits=limits)
        vals = (v,) * n_edges
        labels = ["" for _ in range(n_edges)]
    for v, lab in zip(vals, labels):
        if v < 0:
            where = f", {lab}" if lab else ""
            raise InputError(f"{source}{where}: the friction coefficient {v} is negative")
    return vals


def cone_edges(edge: Edge, mu: object) -> tuple[ConeEdge, ...]:
    """The rational cone edges ê_i1, ê_i2 of ``edge`` (eq. 1): n_i − mu t_i and n_i + mu t_i
    up to a positive factor, with n_i the inward normal and t_i the edge's direction.

    Args:
        edge: one edge of a polygon (``Polygon.edges``).
        mu: the edge's friction coefficient, an exact nonnegative number (numbers.exact).

    Returns:
        The two cone edges (ConeEdge, with the direction ``v`` and its squared length), or one,
        the normal, when mu = 0.

    Raises:
        InputError: ``edge`` is no Edge, or ``mu`` is negative or not exact.

    Example:
        >>> from exactgrasp import cone_edges, make_polygon
        >>> edge = make_polygon([[0, 0], [1, 0], [0, 1]]).edges[0]
        >>> [e.v for e in cone_edges(edge, "1/2")]
        [(Fraction(-1, 2), Fraction(1, 1)), (Fraction(1, 2), Fraction(1, 1))]
        >>> len(cone_edges(edge, 0))
        1
    """
    if not isinstance(edge, Edge):
        raise InputTypeError(f"edge: {shown(edge)} is not an Edge (take one from "
                             f"Polygon.edges)")
    mu = exact(mu, "mu")
    if mu < 0:
        raise InputError(f"mu: the friction coefficient {mu} is negative")
    return _cone_edges(edge, mu)


def _cone_edges(edge: Edge, mu: Fraction) -> tuple[ConeEdge, ...]:
    nx, ny = edge.inward
    dx, dy = edge.d
    l2 = edge.length2 * (1 + mu * mu)
    if mu == 0:
        return (ConeEdge(edge.label, 1, (nx, ny), mu, l2),)
    return (ConeEdge(edge.label, 1, (nx - mu * dx, ny - mu * dy), mu, l2),
            ConeEdge(edge.label, 2, (nx + mu * dx, ny + mu * dy), mu, l2))


def cone_columns(edges: Sequence[Edge], mus: Sequence[Fraction]) -> list[ConeEdge]:
    """The columns of E1 (eq. 5) for a candidate: e_11, e_12, e_21, ... in finger order.

    Args:
        edges: the candidate's edges, one per finger (``Polygon.edges``).
        mus: the friction coefficient of every edge of the polygon (friction_coefficients),
            indexed by edge label - 1.

    Returns:
        The ConeEdges, two per finger (one for a frictionless edge).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> mus = friction_coefficients("1/2", 4)
        >>> cols = cone_columns([poly.edges[i - 1] for i in (1, 2, 4)], mus)
        >>> [col.name for col in cols], cols[2].v
        (['k11', 'k12', 'k21', 'k22', 'k41', 'k42'], (Fraction(-11, 2), Fraction(11, 1)))
    """
    cols: list[ConeEdge] = []
    for e in edges:
        cols.extend(_cone_edges(e, mus[e.label - 1]))
    return cols

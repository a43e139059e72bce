"""Span vectors h_1j of the internal-force cone {k >= 0 : E1 k = 0} (eqs. 4-8).

This is the only module that imports cddlib (``cdd.gmp``, exact rationals). Two independent
methods compute the extreme rays:

* :func:`extreme_rays_cdd`: cddlib's double description on the H-representation
  E1 k = 0 (linearity), k >= 0;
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

import contextlib
import itertools
import math
import os
import sys
from fractions import Fraction
from typing import Sequence

import cdd.gmp as cddg

from exactgrasp.core.linalg import nullspace

__all__ = ["extreme_rays_cdd", "extreme_rays_supports", "canonical_ray", "support",
           "matrix_vertices", "cdd_lp_feasible", "canonical_hrep", "lp_basis_float",
           "implicit_equalities"]

Ray = tuple[Fraction, ...]


def canonical_ray(k: Sequence[Fraction]) -> Ray:
    """Scale a nonnegative nonzero vector to the primitive integer vector (gcd 1)."""
    qs = [Fraction(x) for x in k]
    den = math.lcm(*(q.denominator for q in qs))
    ints = [int(q * den) for q in qs]
    g = math.gcd(*ints)
    return tuple(Fraction(i // g) for i in ints)


def support(k: Sequence[Fraction]) -> tuple[int, ...]:
    return tuple(i for i, x in enumerate(k) if x != 0)


def _order(rays: Sequence[Ray]) -> list[Ray]:
    return sorted(rays, key=lambda r: (len(support(r)), support(r)))


def extreme_rays_cdd(E1: Sequence[Sequence[Fraction]]) -> list[Ray]:
    """Extreme rays of {k >= 0 : E1 k = 0} with cddlib's exact double description."""
    ncols = len(E1[0])
    rows = [[0] + list(r) for r in E1]
    rows += [[0] + [int(i == j) for i in range(ncols)] for j in range(ncols)]
    mat = cddg.matrix_from_array(rows, lin_set=set(range(len(E1))),
                                 rep_type=cddg.RepType.INEQUALITY)
    gens = cddg.copy_generators(cddg.polyhedron_from_matrix(mat))
    if gens.lin_set:
        raise AssertionError("the force cone k >= 0 is pointed; cddlib reported a line")
    rays = [canonical_ray(g[1:]) for g in gens.array if g[0] == 0 and any(g[1:])]
    return _order(set(rays))


def extreme_rays_supports(E1: Sequence[Sequence[Fraction]]) -> list[Ray]:
    """Extreme rays by enumerating supports of size 2 and 3 (independent of cddlib)."""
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


def matrix_vertices(ineq: Sequence[Sequence[Fraction]], eq_rows: Sequence[int] = ()):
    """V-representation of {x : b + A x >= 0} (rows [b, A]); equality rows in ``eq_rows``.

    Returns (vertices, rays, lines) as tuples of Fractions, exact (cddlib gmp).
    """
    mat = cddg.matrix_from_array([list(r) for r in ineq], lin_set=set(eq_rows),
                                 rep_type=cddg.RepType.INEQUALITY)
    gens = cddg.copy_generators(cddg.polyhedron_from_matrix(mat))
    verts, rays, lines = [], [], []
    for i, g in enumerate(gens.array):
        if i in gens.lin_set:
            lines.append(tuple(Fraction(x) for x in g[1:]))
        elif g[0] == 0:
            rays.append(tuple(Fraction(x) for x in g[1:]))
        else:
            verts.append(tuple(Fraction(x) / Fraction(g[0]) for x in g[1:]))
    return verts, rays, lines


def canonical_hrep(ineq: Sequence[Sequence[Fraction]]):
    """Irredundant H-representation: (rows, implicit equality row indices, kept row indices)."""
    mat = cddg.matrix_from_array([list(r) for r in ineq], rep_type=cddg.RepType.INEQUALITY)
    lin, removed, newpos = cddg.matrix_canonicalize(mat)
    rows = [tuple(Fraction(x) for x in r) for r in mat.array]
    kept = [i for i, p in enumerate(newpos) if p is not None]
    kept.sort(key=lambda i: newpos[i])
    return rows, set(mat.lin_set), kept


def cdd_lp_feasible(ineq: Sequence[Sequence[Fraction]], eq_rows: Sequence[int] = ()) -> bool:
    """Is {x : b + A x >= 0, equality rows = 0} nonempty? (cddlib's exact LP)."""
    rows = [list(r) for r in ineq]
    ncols = len(rows[0])
    mat = cddg.matrix_from_array(rows, lin_set=set(eq_rows), rep_type=cddg.RepType.INEQUALITY,
                                 obj_type=cddg.LPObjType.MAX,
                                 obj_func=[0] * ncols)
    lp = cddg.linprog_from_matrix(mat)
    cddg.linprog_solve(lp)
    return lp.status == cddg.LPStatusType.OPTIMAL


_DEVNULL: list[int] = []


@contextlib.contextmanager
def _quiet_stderr():
    """File descriptor 2 to /dev/null for the duration (C libraries write there directly)."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no stderr to protect
        yield
        return
    if not _DEVNULL:
        _DEVNULL.append(os.open(os.devnull, os.O_WRONLY))
    try:
        os.dup2(_DEVNULL[0], 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def lp_basis_float(ineq: Sequence[Sequence[float]], objective: Sequence[float]):
    """A *guess* of an optimal basis of max c.x s.t. b + A x >= 0, from cddlib's float LP.

    Returns the indices of the rows active in cddlib's optimal dual solution, or None. Callers
    must certify the guess exactly; a float never decides anything here.
    """
    import cdd  # the float build, used only for this guess

    rows = [[float(x) for x in r] for r in ineq] + [[0.0] + [float(x) for x in objective]]
    lp = cdd.linprog_from_array(rows, cdd.LPObjType.MAX)
    try:
        with _quiet_stderr():  # cddlib's C code may print pivoting notes on stderr
            cdd.linprog_solve(lp)
    except RuntimeError:  # "Possibly an LP cycling occurs" (float pivoting): no guess, callers
        return None       # fall back to the exact enumeration (criss-cross only prints noise)
    if lp.status != cdd.LPStatusType.OPTIMAL:
        return None
    return sorted(i for i, _ in lp.dual_solution)


def implicit_equalities(rows: Sequence[Sequence[Fraction]], lin: set[int] = frozenset()) -> set[int]:
    """Implicit equalities of the rational cone {d : a_j . d >= 0 (j not in lin), a_j . d = 0
    (j in lin)}: the rows j not in ``lin`` with a_j . d = 0 for every d of the cone (exact,
    cddlib's ``implicit_linearity_rows``). A zero row is always one."""
    zero = {j for j, a in enumerate(rows) if j not in lin and not any(a)}
    keep = [j for j in range(len(rows)) if j not in zero]
    if not keep:
        return zero
    mat = cddg.matrix_from_array([[0] + list(rows[j]) for j in keep],
                                 lin_set={k for k, j in enumerate(keep) if j in lin},
                                 rep_type=cddg.RepType.INEQUALITY)
    return zero | {keep[k] for k in cddg.implicit_linearity_rows(mat)}

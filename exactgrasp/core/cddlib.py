"""The one cddlib adaptor: every call of pycddlib goes through here (eqs. 4-8, 22-31, 39-52).

cddlib's exact module ``cdd.gmp`` works on rational matrices [b, A], a row meaning
b + A x >= 0 (or = 0 for the rows of the linearity set); the adaptor hands Fractions in and
returns Fractions, so no other module sees a cdd type. The float build ``cdd`` is used only by
:func:`lp_basis_float`, whose answer is a guess that the callers certify exactly.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
from fractions import Fraction
from typing import Iterable, Sequence

import cdd.gmp as cddg

__all__ = ["matrix_vertices", "canonical_hrep", "cdd_lp_feasible", "lp_basis_float",
           "implicit_equalities", "lp_point"]


_DEVNULL: list[int] = []
_QUIET_LOCK = threading.RLock()


@contextlib.contextmanager
def _quiet_stderr():
    """File descriptor 2 to /dev/null for the duration of a cddlib call.

    cddlib's C code writes its notes with ``fprintf(stderr, ...)`` (unbuffered; outside its
    debug switches it writes nothing on stdout), which no ``sys.stderr`` redirect catches. Its
    exact LP solver first runs cddlib's float solver and re-solves in GMP when that fails or its
    basis does not check exactly, so the float pass's "max number 5000 of pivots performed by
    the criss-cross method" is noise about a guess that was discarded, never about the answer.
    The file descriptor is the process's: a lock keeps two threads from interleaving their
    saves and restores (worker processes each have their own).
    """
    with _QUIET_LOCK:
        with contextlib.suppress(AttributeError, OSError, ValueError):  # None or closed
            sys.stderr.flush()  # what Python still holds goes out before fd 2 is swapped
        try:
            saved = os.dup(2)
        except OSError:  # fd 2 closed: cddlib's writes fail harmlessly
            saved = None
        if saved is None:
            yield
            return
        try:
            if not _DEVNULL:
                _DEVNULL.append(os.open(os.devnull, os.O_WRONLY))
            os.dup2(_DEVNULL[0], 2)
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def matrix_vertices(ineq: Sequence[Sequence[Fraction]], eq_rows: Iterable[int] = ()):
    """V-representation of {x : b + A x >= 0} (rows [b, A]); equality rows in ``eq_rows``.

    Returns (vertices, rays, lines) as tuples of Fractions, exact (cddlib gmp).

    Args:
        ineq: rows [b, a_1, ..., a_n] of exact rationals, each meaning b + a . x >= 0.
        eq_rows: indices of the rows that hold with equality (b + a . x = 0).

    Returns:
        (vertices, rays, lines): three lists of tuples of Fractions, in cddlib's order.

    Example:
        >>> square = [[0, 1, 0], [0, 0, 1], [1, -1, 0], [1, 0, -1]]  # 0 <= x, y <= 1
        >>> verts, rays, lines = matrix_vertices(square)
        >>> sorted(tuple(map(str, v)) for v in verts), rays, lines
        ([('0', '0'), ('0', '1'), ('1', '0'), ('1', '1')], [], [])
        >>> sorted(tuple(map(str, v)) for v in matrix_vertices(square, eq_rows=[0])[0])  # x = 0
        [('0', '0'), ('0', '1')]
    """
    mat = cddg.matrix_from_array([list(r) for r in ineq], lin_set=set(eq_rows),
                                 rep_type=cddg.RepType.INEQUALITY)
    with _quiet_stderr():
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
    """Irredundant H-representation: (rows, implicit equality row indices, kept row indices).

    Args:
        ineq: rows [b, a_1, ..., a_n] of exact rationals, each meaning b + a . x >= 0.

    Returns:
        (rows, lin, kept): the irredundant rows (tuples of Fractions), the indices among them
        that are implicit equalities, and for each of them the index of the input row it came
        from.

    Example:
        >>> rows, lin, kept = canonical_hrep([[0, 1, 0], [0, -1, 0], [0, 0, 1], [1, 0, 1]])
        >>> [tuple(map(str, r)) for r in rows], lin, kept  # x >= 0 and -x >= 0 make x = 0
        ([('0', '1', '0'), ('0', '0', '1')], {0}, [0, 2])
    """
    mat = cddg.matrix_from_array([list(r) for r in ineq], rep_type=cddg.RepType.INEQUALITY)
    with _quiet_stderr():  # the float pre-pass of cddlib's exact LPs may print, see there
        lin, removed, newpos = cddg.matrix_canonicalize(mat)
    rows = [tuple(Fraction(x) for x in r) for r in mat.array]
    kept = [i for i, p in enumerate(newpos) if p is not None]
    kept.sort(key=lambda i: newpos[i])
    return rows, set(mat.lin_set), kept


def cdd_lp_feasible(ineq: Sequence[Sequence[Fraction]], eq_rows: Sequence[int] = ()) -> bool:
    """Is {x : b + A x >= 0, equality rows = 0} nonempty? (cddlib's exact LP).

    Args:
        ineq: rows [b, a_1, ..., a_n] of exact rationals, each meaning b + a . x >= 0.
        eq_rows: indices of the rows that hold with equality.

    Returns:
        Whether the polyhedron has a point (decided exactly).

    Example:
        >>> square = [[0, 1, 0], [0, 0, 1], [1, -1, 0], [1, 0, -1]]  # 0 <= x, y <= 1
        >>> cdd_lp_feasible(square), cdd_lp_feasible(square + [[-2, 1, 0]])  # x >= 2 too
        (True, False)
    """
    rows = [list(r) for r in ineq]
    ncols = len(rows[0])
    mat = cddg.matrix_from_array(rows, lin_set=set(eq_rows), rep_type=cddg.RepType.INEQUALITY,
                                 obj_type=cddg.LPObjType.MAX,
                                 obj_func=[0] * ncols)
    lp = cddg.linprog_from_matrix(mat)
    with _quiet_stderr():
        cddg.linprog_solve(lp)
    return lp.status == cddg.LPStatusType.OPTIMAL


def lp_point(ineq: Sequence[Sequence[Fraction]], eq_rows: Sequence[int] = (),
             minimize: Sequence[Fraction] | None = None):
    """A point (Fractions) of {x : b + A x >= 0, equality rows = 0} from cddlib's exact LP, or
    None when the set is empty; with ``minimize`` = (f0, f) a point minimising f0 + f . x
    (None also when that is unbounded below). The point is exact; callers check what they use
    it for.

    Args:
        ineq: rows [b, a_1, ..., a_n] of exact rationals, each meaning b + a . x >= 0.
        eq_rows: indices of the rows that hold with equality.
        minimize: the objective (f0, f_1, ..., f_n), or None for any feasible point.

    Returns:
        A tuple of Fractions, or None (empty set, or objective unbounded below).

    Example:
        >>> square = [[0, 1, 0], [0, 0, 1], [1, -1, 0], [1, 0, -1]]  # 0 <= x, y <= 1
        >>> [str(x) for x in lp_point(square, minimize=[0, -1, -2])]  # min -x - 2y
        ['1', '1']
        >>> lp_point(square + [[-2, 1, 0]]) is None
        True
    """
    rows = [list(r) for r in ineq]
    ncols = len(rows[0])
    obj = [0] * ncols if minimize is None else list(minimize)
    mat = cddg.matrix_from_array(rows, lin_set=set(eq_rows), rep_type=cddg.RepType.INEQUALITY,
                                 obj_type=cddg.LPObjType.MIN, obj_func=obj)
    lp = cddg.linprog_from_matrix(mat)
    with _quiet_stderr():
        cddg.linprog_solve(lp)
    if lp.status != cddg.LPStatusType.OPTIMAL:
        return None
    return tuple(Fraction(x) for x in lp.primal_solution)


def lp_basis_float(ineq: Sequence[Sequence[float]], objective: Sequence[float]):
    """A *guess* of an optimal basis of max c.x s.t. b + A x >= 0, from cddlib's float LP.

    Returns the indices of the rows active in cddlib's optimal dual solution, or None. Callers
    must certify the guess exactly; a float never decides anything here.

    Args:
        ineq: rows [b, a_1, ..., a_n], each meaning b + a . x >= 0 (converted to floats).
        objective: the vector c of the objective to maximise.

    Returns:
        The sorted list of row indices of the guessed optimal basis, or None when cddlib's
        float LP finds no optimum (or cycles).

    Example:
        >>> square = [[0, 1, 0], [0, 0, 1], [1, -1, 0], [1, 0, -1]]  # 0 <= x, y <= 1
        >>> lp_basis_float(square, [1, 2])  # max x + 2y: the rows x <= 1 and y <= 1
        [2, 3]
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
    cddlib's ``implicit_linearity_rows``). A zero row is always one.

    Args:
        rows: the rows a_j (exact rationals, no offset column).
        lin: indices of the rows given as equalities already (never returned).

    Returns:
        The set of indices j not in ``lin`` whose inequality holds with equality on the cone.

    Example:
        >>> implicit_equalities([[1, 0], [-1, 0], [0, 1]]), implicit_equalities([[1, 0], [0, 0]])
        ({0, 1}, {1})
    """
    zero = {j for j, a in enumerate(rows) if j not in lin and not any(a)}
    keep = [j for j in range(len(rows)) if j not in zero]
    if not keep:
        return zero
    mat = cddg.matrix_from_array([[0] + list(rows[j]) for j in keep],
                                 lin_set={k for k, j in enumerate(keep) if j in lin},
                                 rep_type=cddg.RepType.INEQUALITY)
    with _quiet_stderr():
        implicit = cddg.implicit_linearity_rows(mat)
    return zero | {keep[k] for k in implicit}

"""What the exact core and the float facade share: structure, never numbers.

Which edges carry fingers and how a piece is named are integers and strings; both pipelines
take them from here, so that the facade needs no number code of the core (pycddlib's habit:
its exact and float modules share the structure of a matrix, not its arithmetic).
"""

from __future__ import annotations

import itertools
from typing import Sequence

from exactgrasp.errors import InputError, shown

__all__ = ["check_fingers", "check_edges", "label_order", "edge_combinations", "piece_name",
           "PieceLabel", "CandidateStructure", "plural"]


def plural(n: int, word: str, many: str | None = None) -> str:
    """'1 file', '2 files': the count and the word in its number (``many``: the plural where
    it is not the word and an s). For every message that counts something.

    Args:
        n: the count.
        word: the singular.
        many: the plural, when it is not ``word`` + "s".

    Returns:
        The count and the word.

    Example:
        >>> from exactgrasp.structure import plural
        >>> plural(1, "file"), plural(2, "file"), plural(3, "vertex", "vertices")
        ('1 file', '2 files', '3 vertices')
    """
    return f"{n} {word if n == 1 else (many or word + 's')}"


def check_fingers(fingers: object, n_edges: int) -> int:
    """``fingers`` as a count from 2 (force closure needs two) to the number of edges (one
    finger per edge), else InputError naming the value.

    Args:
        fingers: the number of fingers asked for.
        n_edges: the number of edges of the polygon.

    Returns:
        ``fingers``, checked.

    Raises:
        InputError: ``fingers`` is not a whole number, is below 2 or exceeds ``n_edges``.

    Example:
        >>> from exactgrasp import InputError
        >>> from exactgrasp.structure import check_fingers
        >>> check_fingers(3, 4)
        3
        >>> try:
        ...     check_fingers(1, 4)
        ... except InputError as e:
        ...     print(e)
        fingers: 1 is too few; force closure needs at least 2
    """
    if isinstance(fingers, bool) or not isinstance(fingers, int):
        raise InputError(f"fingers: {shown(fingers)} is not a whole number")
    if fingers < 2:
        raise InputError(f"fingers: {shown(fingers)} is too few; force closure needs at least 2")
    if fingers > n_edges:
        raise InputError(f"fingers: {shown(fingers)} is more than the {n_edges} edges "
                         f"(one finger per edge)")
    return fingers


def check_edges(edges: Sequence[object], fingers: int, n_edges: int) -> tuple[int, ...]:
    """``edges`` as ``fingers`` distinct 1-based edge labels in label order, else InputError.

    Label order (sorted) whatever order they were given in: a candidate is a set of edges, and
    its name, the order of its fingers and so the choice between exactly tied pieces
    (stable.py's tie-break) must not depend on how the user typed it.

    Args:
        edges: the edge labels given (any order).
        fingers: the number of fingers; one label per finger.
        n_edges: the number of edges of the polygon.

    Returns:
        The labels, sorted.

    Raises:
        InputError: ``edges`` is not a list, has the wrong length, holds a value that is not
            a label 1..n_edges, or names an edge twice.

    Example:
        >>> from exactgrasp import InputError
        >>> from exactgrasp.structure import check_edges
        >>> check_edges([4, 1, 2], 3, 4)
        (1, 2, 4)
        >>> try:
        ...     check_edges([1, 1, 2], 3, 4)
        ... except InputError as e:
        ...     print(e)
        edges: 1,1,2 names edge 1 twice (one finger per edge)
    """
    if isinstance(edges, (str, bytes, dict)) or not hasattr(edges, "__iter__"):
        raise InputError(f"edges: {shown(edges)} is not a list of edge labels")
    labels = list(edges)
    if len(labels) != fingers:
        raise InputError(f"edges: {plural(len(labels), 'edge')} given for {fingers} fingers")
    for e in labels:
        if isinstance(e, bool) or not isinstance(e, int) or not 1 <= e <= n_edges:
            raise InputError(f"edges: {shown(e)} is not an edge label (1..{n_edges})")
    seen = set()
    for e in labels:
        if e in seen:
            raise InputError(f"edges: {','.join(map(str, labels))} names edge {e} twice "
                             f"(one finger per edge)")
        seen.add(e)
    return tuple(sorted(labels))


def label_order(edges: Sequence[object]) -> tuple:
    """Edge labels sorted, when they are all whole numbers (anything else is left as given,
    for :func:`check_edges` to refuse with its message).

    Args:
        edges: the edge labels as given.

    Returns:
        The labels sorted as a tuple, or ``edges`` unchanged (a tuple when iterable).

    Example:
        >>> from exactgrasp.structure import label_order
        >>> label_order([4, 1, 2]), label_order(["a", 1])
        ((1, 2, 4), ('a', 1))
    """
    if isinstance(edges, (str, bytes, dict)) or not hasattr(edges, "__iter__"):
        return edges
    labels = tuple(edges)
    if all(isinstance(e, int) and not isinstance(e, bool) for e in labels):
        return tuple(sorted(labels))
    return labels


def edge_combinations(n_edges: int, fingers: int,
                      edges: Sequence[object] | None = None) -> list[tuple[int, ...]]:
    """The candidates of section 2.2: every combination of ``fingers`` of the edge labels
    1..n_edges in lexicographic order, or the one combination ``edges`` (checked).

    Args:
        n_edges: the number of edges of the polygon.
        fingers: the number of fingers.
        edges: one combination of edge labels, in any order, to take alone.

    Returns:
        The combinations, each a sorted tuple of labels.

    Raises:
        InputError: bad ``fingers`` (:func:`check_fingers`) or ``edges``
            (:func:`check_edges`).

    Example:
        >>> from exactgrasp.structure import edge_combinations
        >>> edge_combinations(4, 3)
        [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]
        >>> edge_combinations(4, 3, [4, 2, 1])
        [(1, 2, 4)]
    """
    check_fingers(fingers, n_edges)
    if edges is not None:
        return [check_edges(edges, fingers, n_edges)]
    return list(itertools.combinations(range(1, n_edges + 1), fingers))


def piece_name(side: int, q: int, r: int) -> str:
    """The paper's name of a piece: V^1_qr = P_q^+ ∩ P_r^- ∩ box, V^2_qr = P_q^- ∩ P_r^+ ∩ box
    (eqs. 25-26), hyperplanes q < r numbered from 1.

    Args:
        side: 1 or 2 (which of the two pieces of the pair).
        q: the first hyperplane's number.
        r: the second hyperplane's number (q < r).

    Returns:
        The name, e.g. "V^2_13".

    Example:
        >>> from exactgrasp.structure import piece_name
        >>> piece_name(2, 1, 3)
        'V^2_13'
    """
    return f"V^{side}_{q}{r}"


class PieceLabel:
    """The label of a piece V^side_qr with attributes q, r, side: its name and key, the same in
    the exact core (regions.Piece) and the float facade (facade.FloatPiece).

    Example:
        The paper's Stable GFPR is V^2_12:

        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece = c.stable.piece
        >>> piece.name, piece.key
        ('V^2_12', (1, 2, 2))
    """

    __slots__ = ()

    @property
    def name(self) -> str:
        return piece_name(self.side, self.q, self.r)

    @property
    def key(self) -> tuple[int, int, int]:
        return (self.q, self.r, self.side)


class CandidateStructure:
    """What a candidate of either pipeline says about its structure: the labels of its edges
    (``edges``, each with a ``label``) and whether it is graspable, i.e. has a span vector
    (``rays``; section 2.2). Mixed into analysis.Candidate and facade.FloatCandidate.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (4, 1, 2))
        >>> c.labels, c.graspable
        ((1, 2, 4), True)
    """


    __slots__ = ()

    @property
    def labels(self) -> tuple[int, ...]:
        return tuple(e.label for e in self.edges)

    @property
    def graspable(self) -> bool:
        return bool(self.rays)

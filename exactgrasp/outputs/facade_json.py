"""The float facade's results as another implementation's file (``exactgrasp analyze --engine
float``).

The document is ``exactgrasp.implementation/2`` (JSON Schema ``schemas/implementation-2.json``,
docs/implementers.md): the shape of ``exactgrasp.analysis/2`` (docs/design.md) with every
number an object ``{"float": x}`` instead of ``{"exact": ..., "float": ...}``, the form in which
another (float) implementation hands its results to ``exactgrasp verify``. Fields the facade
does not compute are left out and declared so in ``omitted`` (:data:`OMITTED`): the pieces'
H-representations, the independent contact regions, epsilon, the GFPR's ball and the ties (a
golden file's record, not an implementation's answer). Lists are in the exact path's order
(facade.py keeps it), so two runs give the same bytes.

Every value here is a float made by facade.py; this module converts nothing exact (the input's
exact numbers become floats once, as ``exactgrasp compare`` gives them to the facade).
"""

from __future__ import annotations

import math
from typing import Sequence

from exactgrasp.errors import GraspError, InputError
from exactgrasp.floating.facade import FLOAT_FAILURES, FloatAnalysis, FloatCandidate, FloatPiece, \
    float_analyze
from exactgrasp.outputs.report import DETAILS, IMPLEMENTATION_SCHEMA, dumps, piece_fields

__all__ = ["float_analysis_dict", "float_analysis_json", "float_analyze_exact",
           "float_analyze_request", "OMITTED"]

#: The fields the facade does not compute, in the words of the schema's "omitted".
OMITTED = ("epsilon", "gfpr_ball", "icr", "inequalities", "ties")


def _f(x) -> dict:
    v = float(x)
    if not math.isfinite(v):
        # JSON has no NaN or infinity; a float pipeline that makes one has failed
        raise InputError(f"the float engine produced {v!r}, which JSON cannot hold")
    return {"float": v}


def _vec(xs) -> list[dict]:
    return [_f(x) for x in xs]


def _piece(p: FloatPiece, detail: str) -> dict:
    d = piece_fields(p, p.volume, detail, _f)
    if p.center_l is not None:
        d["inscribed_ball"] = {"radius": _f(p.radius), "center": _vec(p.center_l)}
    return d


def _candidate(c: FloatCandidate, detail: str) -> dict:
    d: dict = {"edges": list(c.labels), "graspable": c.graspable}
    if not c.graspable:
        return d
    d["lengths"] = [_f(e.length) for e in c.edges]
    d["cone_edges"] = [{"name": col.name, "e": _vec(col.e)} for col in c.columns]
    d["span_vectors"] = [{"label": j, "support": [c.columns[i].name for i in S], "k": _vec(k)}
                         for j, (S, k) in enumerate(zip(c.supports, c.rays), 1)]
    d["hyperplanes"] = []
    for h in c.hyperplanes:
        normal, offset = h.unit_form()
        d["hyperplanes"].append({"label": h.label, "normal": _vec(normal), "offset": _f(offset)})
    if detail != "summary":
        d["pieces"] = [_piece(p, detail) for p in c.pieces]
    s = c.stable
    d["stable"] = None if s is None else {
        "q": s.q, "r": s.r, "side": s.side, "radius": _f(s.radius), "volume": _f(s.volume),
        "center": _vec(s.center_l), "contact_points": [_vec(pt) for pt in c.contact_points()]}
    return d


def float_analysis_dict(a: FloatAnalysis, detail: str = "full") -> dict:
    """The facade's analysis as an ``exactgrasp.implementation/2`` document of
    ``{"float": x}`` numbers.

    Args:
        a: the facade's analysis (:func:`~exactgrasp.floating.facade.float_analyze`).
        detail: "full", or a shorter level of the exact analysis files (``--detail``);
            "summary" leaves the pieces out.

    Returns:
        The document as a dict of lists, ints, bools and ``{"float": x}`` objects.

    Raises:
        ValueError: ``detail`` is not a known level.
        InputError: the facade produced a NaN or an infinity.

    Example:
        >>> from exactgrasp.outputs.facade_json import float_analyze_exact
        >>> a = float_analyze_exact([[0, 0], [1, 0], [1, 1], [0, 1]], [0.5] * 4, 2, None, 1e-9)
        >>> d = float_analysis_dict(a, "summary")
        >>> d["schema"], d["best"]["edges"], round(d["best"]["radius"]["float"], 6)
        ('exactgrasp.implementation/2', [1, 3], 0.353553)
    """
    if detail not in DETAILS:
        raise ValueError(f"detail: {detail!r} is not one of {DETAILS}")
    poly = a.polygon
    out = {
        "schema": IMPLEMENTATION_SCHEMA,
        "omitted": list(OMITTED),
        "input": {"vertices": [_vec(v) for v in poly.vertices], "mu": _vec(a.mus),
                  "fingers": a.fingers},
        "edges": [{"label": e.label, "start": _vec(e.start), "end": _vec(e.end),
                   "length": _f(e.length)} for e in poly.edges],
        "candidates": [_candidate(c, detail) for c in a.candidates],
    }
    if detail != "full":
        out["detail"] = detail
    b = a.best
    out["best"] = None if b is None else {
        "edges": list(b.labels), "q": b.stable.q, "r": b.stable.r, "side": b.stable.side,
        "radius": _f(b.stable.radius)}
    return out


def float_analysis_json(a: FloatAnalysis, detail: str = "full") -> str:
    """The text of :func:`float_analysis_dict`, laid out as the exact analysis files are.

    Args:
        a: the facade's analysis.
        detail: the level of detail (:func:`float_analysis_dict`).

    Returns:
        The JSON text, ending in a newline.

    Raises:
        ValueError: ``detail`` is not a known level.
        InputError: the facade produced a NaN or an infinity.

    Example:
        >>> from exactgrasp.outputs.facade_json import float_analyze_exact
        >>> a = float_analyze_exact([[0, 0], [1, 0], [1, 1], [0, 1]], [0.5] * 4, 2, None, 1e-9)
        >>> float_analysis_json(a).splitlines()[1]
        ' "schema": "exactgrasp.implementation/2",'
    """
    return dumps(float_analysis_dict(a, detail)) + "\n"


def float_analyze_exact(vertices: Sequence, mus: Sequence, fingers: int,
                        edges: Sequence[int] | None, tol: float) -> FloatAnalysis:
    """The facade on exact inputs: vertices and mu converted to float once, here (the one
    place where exact inputs become the facade's floats; compare and --engine float use it).

    Args:
        vertices: the polygon's exact [x, y] vertices (ints, Fractions, Radicals).
        mus: one exact friction coefficient per edge.
        fingers: how many edges each candidate combines.
        edges: only this combination of edge labels, or None for all.
        tol: the facade's absolute tolerance.

    Returns:
        The :class:`~exactgrasp.floating.facade.FloatAnalysis`.

    Raises:
        InputError: as :func:`~exactgrasp.floating.facade.float_analyze`.

    Example:
        >>> from fractions import Fraction
        >>> square, half = [[0, 0], [1, 0], [1, 1], [0, 1]], [Fraction(1, 2)] * 4
        >>> a = float_analyze_exact(square, half, 2, None, 1e-9)
        >>> a.best.labels, round(a.best.stable.radius, 6)
        ((1, 3), 0.353553)
    """
    return float_analyze([[float(x), float(y)] for x, y in vertices],
                         [float(m) for m in mus], fingers, edges, tol=tol)


def float_analyze_request(vertices: Sequence, mus: Sequence, fingers: int,
                          edges: Sequence[int] | None, tol: float) -> FloatAnalysis:
    """:func:`float_analyze_exact`; a failure of the float pipeline on a valid input is an
    InputError saying so (the CLI's one line).

    Args:
        vertices: the polygon's exact [x, y] vertices.
        mus: one exact friction coefficient per edge.
        fingers: how many edges each candidate combines.
        edges: only this combination of edge labels, or None for all.
        tol: the facade's absolute tolerance.

    Returns:
        The :class:`~exactgrasp.floating.facade.FloatAnalysis`.

    Raises:
        InputError: the float pipeline failed (the message says how).

    Example:
        >>> from fractions import Fraction
        >>> square, half = [[0, 0], [1, 0], [1, 1], [0, 1]], [Fraction(1, 2)] * 4
        >>> float_analyze_request(square, half, 2, None, 1e-9).best.labels
        (1, 3)
        >>> try:
        ...     float_analyze_request(square, half, 5, None, 1e-9)
        ... except Exception as e:
        ...     print(type(e).__name__, str(e).split(" (")[0])
        InputError the float engine failed
    """
    try:
        return float_analyze_exact(vertices, mus, fingers, edges, tol)
    except FLOAT_FAILURES as e:
        why = str(e) if isinstance(e, GraspError) else f"{type(e).__name__}: {e}"
        raise InputError(f"the float engine failed ({why})") from None

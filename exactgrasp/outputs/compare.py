"""Exact versus float: run the exact pipeline and the float facade on one problem and report
how far the float numbers are from the exact ones and every decision the floats get wrong.

Errors, per kind of quantity, with the exact value converted to float (``float(Radical)``):

* ``span_vectors``: the unit span vectors k in the paper's basis (eq. 56);
* ``hyperplanes``: unit normal and offset of each P_j (eqs. 58-61), as one vector;
* ``vertices``: piece vertices in l, matched one to one (least total max-norm distance);
* ``radii``, ``volumes``: of pieces full-dimensional on both sides;
* ``centres``: canonical centres of the largest inscribed balls (both full-dimensional);
* ``epsilon``: the Ferrari–Canny epsilon at the stable centre, where both sides chose the same
  stable piece and both call it force closure (the float side: scipy's qhull,
  facade.float_epsilon).

For a vector, the absolute error is the largest coordinate difference and the relative error
that divided by the largest exact coordinate (norm-wise, so exact zeros do not divide); for a
scalar, |float - exact| and that over |exact|. A kind with nothing comparable reports nulls.

Disagreements (``what``), each with the exact and the float answer: ``graspable``, ``span
vectors`` (their number), ``span vector supports`` (same number, other supports), ``piece
empty``, ``piece dimension``, ``piece vertices`` (their number), ``tie`` (the stable radius is
shared by another piece), ``stable piece``, ``force closure`` (at the stable centre, by
epsilon > 0; compared when the stable pieces agree) and ``best candidate`` (``"candidate": null``: it
concerns the whole analysis). Piece entries also name the
piece (``"piece": "V^1_16"``). When the span vectors differ, hyperplane labels cannot be matched:
that candidate's hyperplanes and pieces are not compared (the disagreement says why). Lower
entries follow from upper ones only as stated: dimension is compared only when both pieces are
non-empty, the number of vertices only when the dimensions agree.

A float pipeline that fails on a valid input (its own checks refuse a polygon that rounding made
degenerate, or numpy/scipy raise) is a disagreement too: ``"what": "float pipeline failed"``,
``"candidate": null``, ``"exact": "analysed"`` and the float side's error message; the exact
analysis is kept whole (``Comparison.float`` is then None, nothing is compared).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from exactgrasp.core.analysis import Analysis, Candidate, analyze
from exactgrasp.core.cone import support
from exactgrasp.errors import GraspError
from exactgrasp.floating.facade import FLOAT_FAILURES, FloatAnalysis, FloatCandidate
from exactgrasp.core.hyperplanes import paper_k
from exactgrasp.core.limits import DEFAULT_LIMITS, Limits
from exactgrasp.core.polygon import Polygon
from exactgrasp.outputs.facade_json import float_analyze_exact
from exactgrasp.structure import plural

__all__ = ["KINDS", "ErrorStat", "Comparison", "compare", "compare_file", "comparison_dict",
           "comparison_json", "comparison_table", "DEFAULT_TOL", "SCHEMA"]

#: Kinds of quantity, in report order.
KINDS = ("span_vectors", "hyperplanes", "vertices", "radii", "volumes", "centres", "epsilon")
#: The schema of comparison_json (JSON Schema schemas/compare-1.json).
SCHEMA = "exactgrasp.compare/1"
#: The facade's tolerance when none is given (the facade's own default).
DEFAULT_TOL = 1e-9


@dataclass
class _Err:
    """The largest absolute and relative error of one kind of quantity (ErrorStat), and where.

    Example:
        >>> e = ErrorStat()
        >>> e.add([1.0, 2.0], [1.0, 2.5], "1-3 h1")
        >>> e.max_abs, e.max_rel, e.count, e.worst
        (0.5, 0.25, 1, '1-3 h1')
    """

    max_abs: float | None = None
    max_rel: float | None = None
    count: int = 0
    worst: str = ""

    def add(self, exact: Sequence[float], flt: Sequence[float], where: str) -> None:
        """One more vector error: largest coordinate difference over largest exact coordinate."""
        e, f = np.asarray(exact, dtype=float), np.asarray(flt, dtype=float)
        self.record(float(np.max(np.abs(f - e))), float(np.max(np.abs(e))), where)

    def record(self, ab: float, scale: float, where: str) -> None:
        """One more error: ``ab`` absolute, ``ab / scale`` relative (none when scale is 0)."""
        self.count += 1
        if self.max_abs is None or ab > self.max_abs:
            self.max_abs, self.worst = ab, where
        if scale:
            rel = ab / scale
            if self.max_rel is None or rel > self.max_rel:
                self.max_rel = rel


#: The largest error of one kind (also exactgrasp verify's).
ErrorStat = _Err


@dataclass
class Comparison:
    """Both analyses, the errors per kind and the list of disagreements (``float`` is None when
    the float pipeline failed).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = compare(square, friction_coefficients("1/2", 4), 2)
        >>> c.agree, c.errors["radii"].count, c.float.best.labels
        (True, 2, (1, 3))
    """

    exact: Analysis
    float: FloatAnalysis | None
    errors: dict[str, _Err] = field(default_factory=lambda: {k: _Err() for k in KINDS})
    disagreements: list[dict] = field(default_factory=list)
    tol: float = DEFAULT_TOL

    @property
    def agree(self) -> bool:
        """Whether exact and float make every decision alike (no disagreement)."""
        return not self.disagreements

    def _dis(self, cand, what, exact, flt, piece=None):
        d = {"candidate": None if cand is None else list(cand), "what": what}
        if piece is not None:
            d["piece"] = piece
        d["exact"], d["float"] = exact, flt
        self.disagreements.append(d)


def _labels(c) -> tuple[int, ...]:
    return tuple(c.labels)


def _exact_supports(c: Candidate) -> list[str]:
    return [" ".join(c.columns[i].name for i in support(r)) for r in c.rays]


def _float_supports(c: FloatCandidate) -> list[str]:
    return [" ".join(c.columns[i].name for i in S) for S in c.supports]


def _exact_tie(c: Candidate) -> bool:
    s = c.stable
    return s is not None and sum(1 for p in c.pieces
                                 if p.ball is not None and p.radius == s.radius) > 1


def _vec(vs) -> list[float]:
    return [float(v) for v in vs]


def _match_vertices(ev: list[list[float]], fv: list[list[float]]):
    """Pairs (exact, float) of vertices with the least total max-norm distance."""
    E, F = np.array(ev), np.array(fv)
    cost = np.max(np.abs(E[:, None, :] - F[None, :, :]), axis=2)
    rows, cols = linear_sum_assignment(cost)
    return [(E[i], F[j]) for i, j in zip(rows, cols)]


def _compare_candidate(cmp: Comparison, ec: Candidate, fc: FloatCandidate) -> None:
    lab = _labels(ec)
    name = "-".join(str(x) for x in lab)
    if ec.graspable != fc.graspable:
        cmp._dis(lab, "graspable", ec.graspable, fc.graspable)
        return
    if not ec.graspable:
        return
    if len(ec.rays) != len(fc.rays):
        cmp._dis(lab, "span vectors", len(ec.rays), len(fc.rays))
        return
    es, fs = _exact_supports(ec), _float_supports(fc)
    if es != fs:
        cmp._dis(lab, "span vector supports", es, fs)
        return
    err = cmp.errors
    for j, (r, fk) in enumerate(zip(ec.rays, fc.rays), 1):
        err["span_vectors"].add(_vec(paper_k(r, ec.columns)), fk, f"{name} h{j}")
    for eh, (en, eo), fh in zip(ec.hyperplanes, ec.unit_hyperplanes, fc.hyperplanes):
        fn, fo = fh.unit_form()
        err["hyperplanes"].add(_vec(en) + [float(eo)], list(fn) + [fo], f"{name} P{eh.label}")
    for ep, fp in zip(ec.pieces, fc.pieces):
        p = ep.piece
        where = f"{name} {p.name}"
        if p.empty != fp.empty:
            cmp._dis(lab, "piece empty", p.empty, fp.empty, p.name)
            continue
        if p.empty:
            continue
        if p.dimension != fp.dimension:
            cmp._dis(lab, "piece dimension", p.dimension, fp.dimension, p.name)
            continue
        if len(p.vertices_s) != len(fp.vertices_l):
            cmp._dis(lab, "piece vertices", len(p.vertices_s), len(fp.vertices_l), p.name)
        else:
            for e, f in _match_vertices([_vec(v) for v in p.vertices_l],
                                        [list(v) for v in fp.vertices_l]):
                err["vertices"].add(e, f, where)
        if ep.ball is not None and fp.center_l is not None:
            err["radii"].add([float(ep.radius)], [fp.radius], where)
            err["volumes"].add([float(ep.volume)], [fp.volume], where)
            err["centres"].add(_vec(ep.ball.center_l), fp.center_l, where)
    et, ft = _exact_tie(ec), fc.tie
    if et != ft:
        cmp._dis(lab, "tie", et, ft)
    esn = None if ec.stable is None else ec.stable.piece.name
    fsn = None if fc.stable is None else fc.stable.name
    if esn != fsn:
        cmp._dis(lab, "stable piece", esn, fsn)
    elif ec.epsilon is not None and fc.epsilon is not None:
        efc, ffc = ec.epsilon.force_closure, fc.epsilon[0] == "force closure"
        if efc != ffc:
            cmp._dis(lab, "force closure", ec.epsilon.status, fc.epsilon[0], esn)
        elif efc:
            err["epsilon"].add([float(ec.epsilon)], [fc.epsilon[1]], f"{name} {esn}")


#: What the float pipeline may raise on a valid input (facade.FLOAT_FAILURES), and any other
#: GraspError of its own.
_FLOAT_FAILURES = (GraspError,) + FLOAT_FAILURES


def compare(polygon: Polygon, mus: Sequence[Fraction], fingers: int,
            edges: Sequence[int] | None = None, *, tol: float = DEFAULT_TOL,
            limits: Limits = DEFAULT_LIMITS, exact: Analysis | None = None,
            jobs: int = 1, executor=None) -> Comparison:
    """Run the exact pipeline (within ``limits``) and the float facade (inputs converted to
    float) and compare.

    ``exact`` is an exact analysis of the same problem to reuse (e.g. for a sweep over tol).
    ``jobs`` and ``executor`` (a Dask cluster: exactgrasp.outputs.dask_analysis) run the
    exact candidates, as in analyze.

    Args:
        polygon: the exact polygon (:func:`exactgrasp.make_polygon`).
        mus: one exact friction coefficient per edge.
        fingers: how many edges each candidate combines.
        edges: only this combination of edge labels, or None for all.
        tol: the float facade's absolute tolerance.
        limits: the exact pipeline's work limits.
        exact: an exact analysis of the same problem to reuse, or None.
        jobs: worker processes for the exact candidates.
        executor: a Dask executor for the exact candidates, or None.

    Returns:
        The :class:`Comparison`; a float pipeline that fails is one of its disagreements.

    Raises:
        InputError: ``fingers`` or ``edges`` name no valid combination.
        LimitError: a work limit is exceeded.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = compare(square, friction_coefficients("1/2", 4), 2)
        >>> c.agree, all(c.errors[k].max_abs < 1e-12 for k in KINDS)
        (True, True)
    """
    ex = exact
    if ex is None:
        ex = analyze(polygon, mus, fingers, edges, limits=limits, jobs=jobs, executor=executor)
    try:
        fl = float_analyze_exact(polygon.vertices, mus, fingers, edges, tol)
    except _FLOAT_FAILURES as e:
        cmp = Comparison(ex, None, tol=tol)
        why = str(e) if isinstance(e, GraspError) else f"{type(e).__name__}: {e}"
        cmp._dis(None, "float pipeline failed", "analysed", why)
        return cmp
    cmp = Comparison(ex, fl, tol=tol)
    for ec, fc in zip(ex.candidates, fl.candidates):
        if _labels(ec) != _labels(fc):
            raise AssertionError("exact and float candidates are not in the same order")
        _compare_candidate(cmp, ec, fc)
    eb, fb = ex.best, fl.best
    eb = None if eb is None else list(eb.labels)
    fb = None if fb is None else list(fb.labels)
    if eb != fb:
        cmp._dis(None, "best candidate", eb, fb)
    return cmp


def compare_file(path: str, *, fingers=None, edges=None, mu=None, tol: float = DEFAULT_TOL,
                 limits: Limits = DEFAULT_LIMITS, jobs: int = 1, executor=None) -> Comparison:
    """:func:`compare` on an input file (``-``: standard input); ``fingers``, ``edges`` (text
    "1,2,4" or labels) and ``mu`` override it as in ``analyze`` (:func:`inputs.load_request`).

    Args:
        path: the input file, or ``-`` for standard input.
        fingers: the finger count, overriding the file's.
        edges: one combination of edge labels, overriding the file's.
        mu: the friction coefficient(s), overriding the file's.
        tol: the float facade's absolute tolerance.
        limits: the work limits.
        jobs: worker processes for the exact candidates.
        executor: a Dask executor for the exact candidates, or None.

    Returns:
        The :class:`Comparison`.

    Raises:
        InputError: a bad input file or override (the message names the file).
        LimitError: a work limit is exceeded.

    Example:
        >>> import tempfile
        >>> from pathlib import Path
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     f = Path(tmp, "square.json")
        ...     _ = f.write_text('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/2"}')
        ...     c = compare_file(str(f), fingers=2, edges="1,3")
        >>> c.agree, c.exact.fingers, [x.labels for x in c.exact.candidates]
        (True, 2, [(1, 3)])
    """
    from exactgrasp.outputs import inputs

    req = inputs.load_request(path, fingers=fingers, edges=edges, mu=mu, limits=limits)
    with inputs.naming(req.source):
        return compare(req.problem.polygon, req.mus, req.fingers, req.edges, tol=tol,
                       limits=limits, jobs=jobs, executor=executor)


# --------------------------------------------------------------------------- output


def comparison_dict(c: Comparison) -> dict:
    """``{"schema": "exactgrasp.compare/1", "errors": {kind: {"max_abs", "max_rel"}},
    "disagreements": [...]}`` (JSON Schema ``schemas/compare-1.json``).

    Args:
        c: the comparison.

    Returns:
        The dict; an error of a kind with nothing compared is None.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = compare(square, friction_coefficients("1/2", 4), 2)
        >>> d = comparison_dict(c)
        >>> d["schema"], list(d["errors"])[:2], d["disagreements"]
        ('exactgrasp.compare/1', ['span_vectors', 'hyperplanes'], [])
    """
    return {"schema": SCHEMA,
            "errors": {k: {"max_abs": c.errors[k].max_abs, "max_rel": c.errors[k].max_rel}
                       for k in KINDS},
            "disagreements": list(c.disagreements)}


def comparison_json(c: Comparison) -> str:
    """:func:`comparison_dict` as JSON text: one line per kind and per disagreement.

    Args:
        c: the comparison.

    Returns:
        The JSON text, ending in a newline.

    Raises:
        ValueError: an error is NaN or infinite (JSON cannot hold it).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = compare(square, friction_coefficients("1/2", 4), 2)
        >>> comparison_json(c).splitlines()[-2:]
        [' "disagreements": []', '}']
    """
    d = comparison_dict(c)
    lines = ["{", f' "schema": {json.dumps(d["schema"])},', ' "errors": {']
    lines.append(",\n".join(f"  {json.dumps(k)}: {json.dumps(v, allow_nan=False)}"
                            for k, v in d["errors"].items()))
    lines.append(" },")
    if d["disagreements"]:
        lines.append(' "disagreements": [')
        lines.append(",\n".join("  " + json.dumps(x, allow_nan=False)
                                for x in d["disagreements"]))
        lines.append(" ]")
    else:
        lines.append(' "disagreements": []')
    lines.append("}")
    return "\n".join(lines) + "\n"


def _g(x: float | None) -> str:
    return "-" if x is None else f"{x:.3g}"


def _show(v) -> str:
    if isinstance(v, list) and all(isinstance(x, int) for x in v):
        return "-".join(str(x) for x in v)
    if isinstance(v, list):
        return "[" + ", ".join(str(x) for x in v) + "]"
    return "none" if v is None else str(v)


def comparison_table(c: Comparison, source: str = "") -> str:
    """The text of ``exactgrasp compare``: errors per kind and the disagreements of ``c``.

    Args:
        c: the comparison.
        source: the input's name for the heading, or "".

    Returns:
        The text, ending in a newline.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = compare(square, friction_coefficients("1/2", 4), 2)
        >>> comparison_table(c, "square").splitlines()[0]
        'exactgrasp compare: square, 2 fingers, 6 candidates, float tol = 1e-09'
    """
    from exactgrasp.outputs.report import format_table, shorten

    fl = c.float
    head = "exactgrasp compare" + (f": {source}" if source else "")
    nc = len(c.exact.candidates)
    out = [f"{head}, {c.exact.fingers} fingers, {plural(nc, 'candidate')}, "
           f"float tol = {c.tol:g}",
           "", "Float facade minus exact (exact values converted to float)"]
    out.append(format_table(
        ["quantity", "compared", "max abs", "max rel", "largest abs at"],
        [[k.replace("_", " "), str(c.errors[k].count), _g(c.errors[k].max_abs),
          _g(c.errors[k].max_rel), c.errors[k].worst or "-"] for k in KINDS]))
    out.append("")
    if c.agree:
        out.append("Combinatorics: exact and float agree (graspable, span vectors, piece empty/"
                   "dimension/vertices, ties, stable pieces, force closure, best candidate)")
    else:
        out.append(f"Disagreements: {len(c.disagreements)}")
        out.append(format_table(
            ["candidate", "what", "piece", "exact", "float"],
            [[_show(d["candidate"]) if d["candidate"] else "-", d["what"], d.get("piece", ""),
              shorten(_show(d["exact"]), 50), shorten(_show(d["float"]), 50)]
             for d in c.disagreements]))
    eb, fb = c.exact.best, None if fl is None else fl.best
    out.append("")
    out.append("Best: exact " + ("none" if eb is None else
                                 f"{_show(list(eb.labels))} {eb.stable.piece.name} radius "
                                 f"{shorten(str(eb.stable.radius), 60)} ~ "
                                 f"{float(eb.stable.radius)!r}"))
    out.append("      float " + ("failed" if fl is None else "none" if fb is None else
                                 f"{_show(list(fb.labels))} {fb.stable.name} radius "
                                 f"{fb.stable.radius!r}"))
    text = "\n".join(out) + "\n"
    if "…" in text:
        text += "(… : shortened here; --format json has every value whole)\n"
    return text

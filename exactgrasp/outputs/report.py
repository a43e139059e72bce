"""Output: the JSON document ``exactgrasp.analysis/2`` (docs/design.md) and the human tables.

Every number in JSON is ``{"exact": "<sympy-parsable>", "float": <number>}``. Lists are in a
fixed order: edges by label; candidates in lexicographic order of their edge labels; span
vectors and hyperplanes by their label j (cone.py's canonical order); pieces by (q, r, side);
vertices of a piece lexicographically. Two runs therefore give byte-identical output.
"""

from __future__ import annotations

import functools
import json
import math
from fractions import Fraction
from typing import Iterable, Sequence

from exactgrasp.core import certify
from exactgrasp.core.analysis import Analysis, Candidate
from exactgrasp.errors import LimitError
from exactgrasp.core.hyperplanes import paper_k
from exactgrasp.core.icr import finger_intervals
from exactgrasp.core.numbers import largest_integer, printing_is_canonical, sqrt
from exactgrasp.core.stable import PieceResult, tie_ranked
from exactgrasp.structure import piece_name

__all__ = ["num", "dumps", "analysis_json", "SCHEMAS", "NEAR_TIE", "piece_fields", "analysis_json_chunks", "candidate_json",
           "analysis_dict", "analysis_table", "dec", "dec_directed",
           "format_table", "shorten", "hyperplane_rows", "piece_rows", "stable_rows", "icr_cube",
           "icr_rows", "icr_interval_rows", "SCHEMA", "IMPLEMENTATION_SCHEMA", "WIDTH", "CUT", "CUT_NOTE"]

SCHEMA = "exactgrasp.analysis/2"
#: Every schema version :func:`exactgrasp.load_analysis` reads (version 2: a graspable candidate
#: always has ``pieces`` and ``stable``, pieces say ``full_dimensional``, candidates repeat their
#: box ``lengths``, piece half-spaces name the ``coordinate`` they bound, ties are recorded).
SCHEMAS = ("exactgrasp.analysis/1", SCHEMA)
#: The schema of another (float) implementation's results, as ``exactgrasp verify`` reads them
#: and ``analyze --engine float`` writes them: the fields of version 2 with any number a bare
#: JSON number, ``{"float": x}`` or an exact object, and only the answers required
#: (JSON Schema ``schemas/implementation-2.json``, docs/implementers.md).
IMPLEMENTATION_SCHEMA = "exactgrasp.implementation/2"
#: A piece (a candidate) is recorded in ``stable.ties`` (``best.ties``) when its radius is below
#: the chosen one by at most this fraction of the chosen radius (decided exactly); a gap of 0 is
#: an exact tie, decided by volume and then by the (q, r, side) or edge order.
NEAR_TIE = Fraction(1, 10 ** 6)


def num(v) -> dict:
    """The JSON number object {"exact": ..., "float": ...} of an exact value.

    Cached by value (vertices, normals and radii recur across the pieces of a candidate); the
    returned dict is shared, so callers must not change it. Not cached once a printed form may
    depend on what the process met before (numbers.printing_is_canonical): a cached text would
    keep an older form.

    Args:
        v: an exact value (int, Fraction or Radical).

    Returns:
        The dict with the exact text and its float copy.

    Raises:
        TypeError: ``v`` is a float (the exact report takes exact values only).
        LimitError: the float copy is beyond the range of a double.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import sqrt
        >>> num(Fraction(1, 2)), num(sqrt(8))["exact"]
        ({'exact': '1/2', 'float': 0.5}, '2*sqrt(2)')
    """
    if isinstance(v, float):
        raise TypeError("a float reached the exact report")
    if not printing_is_canonical():
        return _Num(exact=str(v), float=_float(v))
    try:
        return _num_cached(v)
    except TypeError:  # unhashable
        return _Num(exact=str(v), float=_float(v))


class _Num(dict):
    """A number object {"exact": ..., "float": ...}; it also keeps its JSON text (dumps)."""

    __slots__ = ("_text",)

    def json(self) -> str:
        t = getattr(self, "_text", None)
        if t is None:
            t = self._text = json.dumps(self, ensure_ascii=True)
        return t


@functools.lru_cache(maxsize=1 << 16)
def _num_cached(v) -> dict:
    return _Num(exact=str(v), float=_float(v))


def _float(v) -> float:
    """The float copy of an exact value; beyond the double range it cannot be written (JSON has
    no infinity), which is a LimitError rather than an OverflowError traceback."""
    try:
        f = float(v)
    except OverflowError:
        f = math.inf
    if math.isinf(f):
        raise LimitError(f"a result ({str(v)[:40]}...) is beyond the range of a double, so its "
                         f"float copy cannot be written; scale the polygon down")
    return f


def _vec(vs: Iterable) -> list[dict]:
    return [num(v) for v in vs]


#: JSON detail levels (``analyze --detail``): every piece whole; pieces without their vertices
#: and H-representations; candidates, stable pieces, balls and the ranking only.
DETAILS = ("full", "pieces", "summary")


def piece_fields(p, volume, detail: str, number, vertices=None) -> dict:
    """The fields every piece writer shares: q, r, side, empty, full_dimensional and, when not
    empty, dimension, vertices (at detail full) and volume. ``p`` is an exact regions.Piece or
    a facade.FloatPiece; ``number`` makes a JSON number of one value (the only converter);
    ``vertices`` (optional) makes the list of vertices of ``p`` at once.

    Args:
        p: the piece (regions.Piece or facade.FloatPiece).
        volume: its volume.
        detail: ``full``, ``pieces`` or ``summary`` (vertices only at ``full``).
        number: makes the JSON number of one value (:func:`num` in the exact report).
        vertices: makes the list of vertices at once, or None for ``number`` per coordinate.

    Returns:
        The dict of the shared fields, in the schema's key order.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> pr = c.pieces[1]
        >>> d = piece_fields(pr.piece, pr.volume, "pieces", num)
        >>> d["side"], d["dimension"], d["volume"]["exact"], "vertices" in d
        (2, 3, '1075/8', False)
    """
    d: dict = {"q": p.q, "r": p.r, "side": p.side, "empty": p.empty,
               "full_dimensional": p.full_dimensional}
    if p.empty:
        return d
    d["dimension"] = p.dimension
    if detail == "full":
        d["vertices"] = (vertices(p) if vertices is not None
                         else [[number(x) for x in v] for v in p.vertices_l])
    d["volume"] = number(volume)
    return d


class _Shared:
    """What the pieces of one candidate share in JSON: the box and the hyperplanes (the same
    Constraint objects in every piece, regions.BoxCuts) and the vertex coordinates (a cube
    vertex or a crossing of P_j is a vertex of many pieces), each number object made once."""

    def __init__(self):
        self.Ls: dict = {}
        self.coords: dict = {}
        self.rows: dict = {}
        self.halves: dict = {}

    def _L(self, L2):
        L = self.Ls.get(L2)
        if L is None:
            L = self.Ls[L2] = sqrt(L2)
        return L

    def vertices(self, p) -> list[list[dict]]:
        """[[num(l_i) for i] for each vertex], l_i = L_i s_i (Polytope.vertices_l)."""
        Ls = [self._L(L2) for L2 in p.lengths2]
        coords, rows = self.coords, self.rows
        out = []
        for v in p.vertices_s:
            hit = rows.get(id(v))  # the pieces' vertex tuples are shared (regions.BoxCuts)
            if hit is not None and hit[0] is v:
                out.append(hit[1])
                continue
            row = []
            for i, x in enumerate(v):
                key = (i, x)
                n = coords.get(key)
                if n is None:
                    n = coords[key] = num(Ls[i] * x)
                row.append(n)
            rows[id(v)] = (v, row)  # v kept: its id stays its own
            out.append(row)
        return out

    def half(self, p, i: int) -> dict:
        # constraints: P_q, P_r, then l_1 >= 0, l_1 <= L_1, l_2 >= 0, ... (regions.Piece); a
        # box side's name carries the edge label, "coordinate" its place in the candidate
        con = p.constraints[i]
        key = (id(con), i)
        hit = self.halves.get(key)
        if hit is not None and hit[0] is con:
            return hit[1]
        Ls = [self._L(L2) for L2 in p.lengths2]
        d = {"name": con.name, "coordinate": None if i < 2 else (i - 2) // 2 + 1,
             "normal": _vec(ci / L for ci, L in zip(con.c, Ls)), "offset": num(con.c0)}
        self.halves[key] = (con, d)  # con kept: its id stays its own
        return d


def _piece_dict(pr: PieceResult, detail: str = "full", shared: _Shared | None = None,
                certificates: bool = False) -> dict:
    p = pr.piece
    shared = _Shared() if shared is None else shared
    d = piece_fields(p, pr.volume, detail, num, shared.vertices)
    if p.empty:
        if certificates:
            d["certificate"] = certificate_json(certify.piece_certificate(pr))
        return d
    # exact irredundant H-representation in l: normal . l + offset >= 0 (or = 0)
    if detail == "full":
        d["inequalities"] = [shared.half(p, i) for i in p.facets]
        d["equalities"] = [shared.half(p, i) for i in p.equalities]
    if pr.ball is not None:
        d["inscribed_ball"] = {"radius": num(pr.ball.radius), "center": _vec(pr.ball.center_l)}
    if pr.cube is not None:
        d["icr"] = {"half_width": num(pr.cube.half_width), "center": _vec(pr.cube.center_l)}
    if pr.counts is not None:
        d["enumeration"] = {"tried": pr.counts.tried, "solvable": pr.counts.solvable,
                            "inscribed": pr.counts.inscribed}
    if certificates:
        d["certificate"] = certificate_json(certify.piece_certificate(pr))
    return d


def candidate_dict(c: Candidate, detail: str = "full", certificates: bool = False) -> dict:
    """One candidate's JSON object; with ``certificates`` (detail "full" only) each claim gets
    its additive ``certificate`` object (core/certify.py, docs/certificates.md)."""
    d: dict = {"edges": list(c.labels), "graspable": c.graspable}
    if certificates and detail != "full":
        raise ValueError("certificates: only with detail 'full' (they index the vertices and "
                         "the H-representation)")
    if not c.graspable:
        if certificates:
            d["certificate"] = certificate_json(certify.candidate_certificate(c))
        return d
    d["lengths"] = [num(e.length) for e in c.edges]
    d["cone_edges"] = [{"name": col.name, "e": _vec(col.unit)} for col in c.columns]
    d["span_vectors"] = [{"label": j, "support": [c.columns[i].name for i, x in enumerate(r) if x],
                          "k": _vec(paper_k(r, c.columns))}
                         for j, r in enumerate(c.rays, 1)]
    d["hyperplanes"] = [{"label": h.label, "normal": _vec(normal), "offset": num(offset)}
                        for h, (normal, offset) in zip(c.hyperplanes, c.unit_hyperplanes)]
    # schema 2: always both, also for a single span vector (no pair q < r, so no piece): a
    # missing key would read as "not computed"
    if detail != "summary":
        shared = _Shared()
        d["pieces"] = [_piece_dict(p, detail, shared, certificates) for p in c.pieces]
    s = c.stable
    if s is not None:
        d["stable"] = {"q": s.piece.q, "r": s.piece.r, "side": s.piece.side,
                       "radius": num(s.radius), "volume": num(s.volume),
                       "center": _vec(s.ball.center_l),
                       "contact_points": [_vec(pt) for pt in c.contact_points()],
                       "ties": _piece_ties(c)}
        if c.epsilon is not None:
            d["stable"]["epsilon"] = epsilon_dict(c.epsilon, certificates)
    else:
        d["stable"] = None
    d["icr"] = _icr_dict(c, certificates)  # null without a full-dimensional piece (schema 2: always there)
    if c.epsilon_best is not None:
        d["epsilon_best"] = _epsilon_best_dict(c)
    if c.gfpr_ball_searched:  # analyze --true-ball (trueball.py); null: an empty GFPR
        d["gfpr_ball"] = _gfpr_ball_dict(c.gfpr_ball)
    if certificates:
        d["certificate"] = certificate_json(certify.candidate_certificate(c))
    return d


def certificate_json(obj):
    """A certificate (core/certify.py's plain data) for JSON: every exact number (Fraction,
    Radical) as its number object, indices (int), names and flags as they are."""
    if isinstance(obj, dict):
        return {k: certificate_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        if all(type(v) is int for v in obj):  # indices (most of a certificate): as they are
            return list(obj)
        return [certificate_json(v) for v in obj]
    if obj is None or isinstance(obj, (bool, int, str)):
        return obj
    return num(obj)


def _near(gap, radius) -> bool:
    """gap <= NEAR_TIE * radius, exactly."""
    return gap <= NEAR_TIE * radius


def _piece_ties(c: Candidate) -> list[dict]:
    """The other full-dimensional pieces whose radius is within NEAR_TIE of the stable one, most
    stable first, each with its exact radius gap (0: an exact tie, decided by volume)."""
    s = c.stable
    # filter first (one exact comparison a piece), then rank the few that are near
    near = [p for p in c.pieces
            if p.ball is not None and p is not s and _near(s.radius - p.radius, s.radius)]
    return [{"q": p.piece.q, "r": p.piece.r, "side": p.piece.side,
             "radius_gap": num(s.radius - p.radius)} for p in tie_ranked(near)]


def _best_ties(a: Analysis) -> list[dict]:
    """The other ranked candidates whose stable radius is within NEAR_TIE of the best one's."""
    ranking = a.ranking
    b = ranking[0].stable
    out = []
    for c in ranking[1:]:
        gap = b.radius - c.stable.radius
        if not _near(gap, b.radius):
            break
        out.append({"edges": list(c.labels), "q": c.stable.piece.q, "r": c.stable.piece.r,
                    "side": c.stable.piece.side, "radius_gap": num(gap)})
    return out


def epsilon_dict(e, certificates: bool = False) -> dict:
    """The Ferrari–Canny epsilon (epsilon.Epsilon): status, epsilon^2 exact, epsilon exact when
    it lies in the square-root field, ``expression`` (exact, sympy-parsable: sqrt(epsilon^2) if
    needed), certified bounds lo <= epsilon <= hi, the nearest facet's wrenches, the number of
    hull facets and the torque scale rho."""
    d: dict = {"status": e.status, "epsilon2": num(e.epsilon2)}
    exact_eps = e.epsilon
    if exact_eps is not None:
        d["epsilon"] = num(exact_eps)
    d["expression"] = e.exact_text
    d["bounds"] = _vec(e.bounds())
    d["facet"] = list(e.facet)
    d["facets"] = e.facets
    d["torque_scale"] = num(e.rho)
    if certificates:
        d["certificate"] = certificate_json(certify.epsilon_certificate(e))
    return d


def _epsilon_best_dict(c: Candidate) -> dict:
    """The largest epsilon found over the GFPR (analyze --epsilon-search) beside the stable
    centre's: where (piece, l) and the gap epsilon_best - epsilon_stable (certified bounds)."""
    b = c.epsilon_best
    p = b.piece
    Ls = [e.length for e in c.edges]
    d = {"q": p.q, "r": p.r, "side": p.side, "center": _vec(L * x for L, x in zip(Ls, b.s)),
         "epsilon": epsilon_dict(b.epsilon), "proposals": b.proposals,
         "evaluations": b.evaluations}
    if c.epsilon is not None:
        lo_b, hi_b = b.epsilon.bounds()
        lo_s, hi_s = c.epsilon.bounds()
        d["gap_bounds"] = _vec((lo_b - hi_s, hi_b - lo_s))
        d["stable_is_best"] = not (b.epsilon.epsilon2 > c.epsilon.epsilon2)
    return d


def _cube_dict(edges, cube) -> dict:
    """A cube Q(c, w) (icr.Cube) with each finger's interval [c_i - w, c_i + w] on its edge."""
    return {"half_width": num(cube.half_width), "center": _vec(cube.center_l),
            "intervals": [{"label": r["label"], "from": num(r["from"]), "to": num(r["to"]),
                           "from_point": _vec(r["from_point"]), "to_point": _vec(r["to_point"])}
                          for r in finger_intervals(edges, cube)]}


def _icr_dict(c: Candidate, certificates: bool = False) -> dict | None:
    """The independent contact regions of a candidate (icr.py): the best piece's cube, the cube
    inside the stable ball, and (analyze --true-icr) the cube of the whole GFPR."""
    if c.icr is None:
        return None
    b = c.icr
    d = {"best_piece": {"q": b.piece.q, "r": b.piece.r, "side": b.piece.side,
                        "volume": num(b.volume), **_cube_dict(c.edges, b.cube)},
         "stable_ball": _cube_dict(c.edges, c.ball_cube)}
    if c.epsilon_icr is not None:  # the Ferrari–Canny epsilon at the best cube's centre
        d["best_piece"]["epsilon"] = epsilon_dict(c.epsilon_icr, certificates)
    g = c.gfpr_icr
    if g is not None:
        d["gfpr"] = {**_cube_dict(c.edges, g.cube),
                     "in_single_piece": g.in_single_piece,
                     "piece": None if g.piece is None else dict(zip(("q", "r", "side"), g.piece)),
                     "exceeds_pieces": g.exceeds_pieces,
                     "separating": [None if k is None else [int(x) for x in ds[k].rho]
                                    for k, ds in ((g.plus, g.directions_plus),
                                                  (g.minus, g.directions_minus))]}
    return d


def _gfpr_ball_dict(tb) -> dict | None:
    """The certified largest ball of the whole GFPR (trueball.TrueBall), or None (empty GFPR)."""
    if tb is None:
        return None
    return {"radius_lower": num(tb.radius_lower), "radius_upper": num(tb.radius_upper),
            "center": _vec(tb.center_l), "in_single_piece": tb.in_single_piece}


def analysis_dict(a: Analysis, *, pieces: bool = True, detail: str = "full",
                  _candidates: bool = True, certificates: bool = False) -> dict:
    """The analysis ``a`` as the JSON tree of schema ``exactgrasp.analysis/2`` (dicts and
    lists); ``certificates`` adds the certificate of every claim (docs/certificates.md).

    Args:
        a: the analysis (:func:`exactgrasp.analyze`).
        pieces: False leaves out the pieces and the best candidate.
        detail: ``full``, ``pieces`` or ``summary``.
        certificates: add the certificate of every claim (only with ``detail`` full and the
            pieces).
        _candidates: False leaves the candidates out (the caller writes their texts itself,
            as analysis_json_chunks does).

    Returns:
        The JSON tree; numbers are :func:`num` objects.

    Raises:
        ValueError: an unknown ``detail``, or certificates without the full detail.

    Example:
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> a = analyze(square, friction_coefficients("1/3", 4), 2)
        >>> d = analysis_dict(a, detail="summary")
        >>> list(d), d["best"]["edges"], d["best"]["icr_half_width"]["exact"]
        (['schema', 'input', 'edges', 'candidates', 'detail', 'best'], [1, 3], '1/6')
    """
    if detail not in DETAILS:
        raise ValueError(f"detail: {detail!r} is not one of {DETAILS}")
    if certificates and (detail != "full" or not pieces):
        raise ValueError("certificates: only with detail 'full' and the pieces")
    poly = a.polygon
    mu_list = list(a.mus)
    out = {
        "schema": SCHEMA,
        "input": {"vertices": [_vec(v) for v in poly.vertices], "mu": _vec(mu_list),
                  "fingers": a.fingers},
        "edges": [{"label": e.label, "start": _vec(e.start), "end": _vec(e.end),
                   "length": num(e.length)} for e in poly.edges],
        "candidates": ([candidate_dict(c, detail, certificates) for c in a.candidates]
                       if _candidates else None),
    }
    if detail != "full":  # additive: a file without "detail" is a full one
        out["detail"] = detail
    if pieces:
        b = a.best
        out["best"] = None if b is None else {
            "edges": list(b.labels), "q": b.stable.piece.q, "r": b.stable.piece.r,
            "side": b.stable.piece.side, "radius": num(b.stable.radius),
            "icr_half_width": num(b.icr.cube.half_width), "rank_by": a.rank_by}
        if b is not None and a.rank_by == "ball":  # ties of the paper's rule, by radius
            out["best"]["ties"] = _best_ties(a)
        if b is not None and b.epsilon is not None:
            out["best"]["epsilon2"] = num(b.epsilon.epsilon2)  # at its stable centre
    if certificates:
        out["certificates"] = {"format": certify.FORMAT,
                               "not_certified": [{"claim": k, "reason": why}
                                                 for k, why in certify.not_certified()]}
    return out


def _is_leaf(v) -> bool:
    if isinstance(v, dict):  # a number object; {"float": x} alone in the float engine's files
        return set(v) == {"exact", "float"} or set(v) == {"float"}
    if isinstance(v, list):
        return all(_is_leaf(x) or not isinstance(x, (dict, list)) for x in v)
    return True


def _leaf(obj) -> str:
    """json.dumps(obj, ensure_ascii=True) of a leaf, reusing the number objects' texts."""
    if type(obj) is _Num:
        return obj.json()
    if type(obj) is int:  # json.dumps's text of an int (indices: most of a certificate)
        return str(obj)
    if isinstance(obj, list):
        return "[" + ", ".join(_leaf(x) for x in obj) + "]"
    return _scalar(obj)


#: json.dumps of the strings met (keys and names recur in every piece); bounded
_STRINGS: dict[str, str] = {}


def _scalar(obj) -> str:
    """json.dumps(obj, ensure_ascii=True) of a value that is neither a list nor a dict of the
    layout (the common scalars without the encoder's set-up)."""
    t = type(obj)
    if t is str:
        text = _STRINGS.get(obj)
        if text is None:
            text = json.dumps(obj, ensure_ascii=True)
            if len(_STRINGS) < 1 << 14:
                _STRINGS[obj] = text
        return text
    if t is bool:
        return "true" if obj else "false"
    if t is int:
        return int.__repr__(obj)
    if obj is None:
        return "null"
    return json.dumps(obj, ensure_ascii=True)


def _encode(obj, indent: int) -> tuple[str, bool]:
    """(the text of :func:`dumps`, whether it is a leaf): one pass, each value visited once."""
    t = type(obj)
    if t is _Num:
        return obj.json(), True
    if isinstance(obj, dict):
        if _is_leaf(obj):
            return _leaf(obj), True
        pad = " " * (indent + 1)
        items = [f"{pad}{_scalar(k)}: {_encode(v, indent + 1)[0]}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + " " * indent + "}", False
    if isinstance(obj, list):
        parts = [_encode(v, indent + 1) for v in obj]
        if all(leaf for _, leaf in parts):
            return "[" + ", ".join(text for text, _ in parts) + "]", True
        pad = " " * (indent + 1)
        return ("[\n" + ",\n".join(pad + text for text, _ in parts) + "\n" + " " * indent
                + "]"), False
    return _scalar(obj), True


def dumps(obj, indent: int = 0) -> str:
    """Deterministic JSON: objects one key a line, numbers and short vectors on one line.

    Args:
        obj: the JSON tree (dicts, lists, strings, numbers, None, number objects).
        indent: the depth at which the text stands (spaces before the closing brace).

    Returns:
        The JSON text, the same bytes run to run.

    Example:
        >>> print(dumps({"a": [1, 2], "b": {"c": None}}))
        {
         "a": [1, 2],
         "b": {
          "c": null
         }
        }
    """
    return _encode(obj, indent)[0]


def analysis_json(a: Analysis, *, pieces: bool = True, detail: str = "full",
                  certificates: bool = False) -> str:
    """The JSON text (schema ``exactgrasp.analysis/2``) of the analysis ``a``, as
    ``analyze --format json`` writes it; ``detail`` is ``full``, ``pieces`` or ``summary``.

    Args:
        a: the analysis (:func:`exactgrasp.analyze`).
        pieces: False leaves out the pieces (an analysis made without them).
        detail: ``full``, ``pieces`` or ``summary``.
        certificates: add the certificate of every claim (docs/certificates.md; only with
            ``detail`` full and the pieces).

    Returns:
        The text, the same bytes run to run.

    Raises:
        ValueError: an unknown ``detail``, or certificates without the full detail.

    Example:
        >>> from exactgrasp.outputs.report import analysis_json
        >>> import json
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> doc = json.loads(analysis_json(analyze(square, friction_coefficients("1/3", 4), 2)))
        >>> doc["schema"], doc["candidates"][1]["stable"]["radius"]
        ('exactgrasp.analysis/2', {'exact': 'sqrt(2)/6', 'float': 0.23570226039551584})
    """
    return "".join(analysis_json_chunks(a, pieces=pieces, detail=detail,
                                        certificates=certificates))


def candidate_json(c: Candidate, detail: str = "full", certificates: bool = False) -> str:
    """One candidate's JSON text as it stands in the document (analyze --jobs renders it in the
    worker that made the candidate).

    Args:
        c: the candidate (:func:`exactgrasp.analyze_candidate` or ``Analysis.candidates``).
        detail: ``full``, ``pieces`` or ``summary``.
        certificates: add the certificate of every claim (only with ``detail`` full).

    Returns:
        The candidate's JSON object as text, indented as in the document.

    Raises:
        ValueError: certificates without the full detail.

    Example:
        >>> import json
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> doc = json.loads(candidate_json(c))
        >>> doc["edges"], doc["stable"]["radius"]["exact"]
        ([1, 2, 4], '5*sqrt(2)/4')
    """
    return dumps(candidate_dict(c, detail, certificates), 2)


def analysis_json_chunks(a: Analysis, *, pieces: bool = True, detail: str = "full",
                         candidates_text=None, certificates: bool = False):
    """The text of :func:`analysis_json` in pieces, one candidate at a time, so that a large
    analysis is written without holding its whole JSON tree (or text) in memory.
    ``candidates_text``: the candidates' part already rendered (texts of candidate_json joined
    by ",\n  ", in pieces), as analyze --jobs makes it.

    Args:
        a: the analysis (:func:`exactgrasp.analyze`).
        pieces: False leaves out the pieces (an analysis made without them).
        detail: ``full``, ``pieces`` or ``summary``.
        candidates_text: the candidates' texts already rendered, or None to render them here.
        certificates: add the certificate of every claim (only with ``detail`` full).

    Returns:
        An iterator of texts; joined, they are :func:`analysis_json`.

    Raises:
        ValueError: an unknown ``detail``, or certificates without the full detail.

    Example:
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> a = analyze(square, friction_coefficients("1/3", 4), 2)
        >>> chunks = list(analysis_json_chunks(a))
        >>> chunks[1], "".join(chunks) == analysis_json(a)
        (' "schema": "exactgrasp.analysis/2"', True)
    """
    top = analysis_dict(a, pieces=pieces, detail=detail, _candidates=False,
                        certificates=certificates)
    yield "{\n"
    for k, (key, v) in enumerate(top.items()):
        if k:
            yield ",\n"
        if key != "candidates":
            yield f" {json.dumps(key)}: {dumps(v, 1)}"
            continue
        yield ' "candidates": [\n'
        if candidates_text is not None:
            yield from candidates_text
        else:
            for i, c in enumerate(a.candidates):
                yield ("  " if i == 0 else ",\n  ") + candidate_json(c, detail, certificates)
        yield "\n ]"
    yield "\n}\n"


# --------------------------------------------------------------------------- human tables
#
# Layout: in every table the decimal columns come first, padded and aligned; the exact columns
# come last. An exact value that would make a line wider than WIDTH characters is shortened and
# ends with CUT; the JSON (``--format json``) always has it whole.

#: Widest line of a human table (characters).
WIDTH = 160
#: Marks an exact value shortened to fit a line.
CUT = "…"
#: Fewest characters an exact cell keeps when it is shortened.
MIN_EXACT = 16
#: Decimals of magnitude at least this print in scientific notation (bounded width).
_SCIENTIFIC_ABOVE = 1e15
CUT_NOTE = (f"({CUT} marks an exact value shortened to fit a line of {WIDTH} characters; "
            f"--format json has every value whole)")


def dec(v, places: int = 3) -> str:
    """A decimal copy for people: fixed 3 places, or scientific for tiny or huge magnitudes.

    Args:
        v: an exact value.
        places: the decimal places (digits after the point in scientific notation).

    Returns:
        The text of the value's float copy, rounded to ``places``.

    Raises:
        LimitError: the value is beyond the range of a double.

    Example:
        >>> from fractions import Fraction
        >>> dec(Fraction(1, 3)), dec(Fraction(1, 10 ** 6)), dec(Fraction(5, 4), 1)
        ('0.333', '1.000e-06', '1.2')
    """
    f = _float(v)
    if f != 0 and (abs(f) < 10 ** -places or abs(f) >= _SCIENTIFIC_ABOVE):
        return f"{f:.{places}e}"
    return f"{f:.{places}f}"


def _floor_div(v, scale: Fraction) -> int:
    """floor(v / scale) for an exact v (int, Fraction or Radical) and a rational scale > 0, decided
    by exact comparisons (a float only proposes where to look)."""
    if isinstance(v, (int, Fraction)):
        return math.floor(Fraction(v) / scale)
    if v.is_rational():
        return math.floor(v.as_fraction() / scale)
    guess = _float(v) / float(scale)
    if not math.isfinite(guess):
        raise LimitError(f"a result ({str(v)[:40]}...) is beyond the range of a double")
    return largest_integer(lambda n: n * scale <= v, math.floor(guess),
                           int(abs(guess) * 2.0 ** -40) + 2)


def _decimal_text(n: int, e: int) -> str:
    """n * 10^e as decimal text with -e places (e <= 0)."""
    sign, digits = ("-" if n < 0 else ""), str(abs(n)).rjust(1 - e, "0")
    if e == 0:
        return sign + digits
    return f"{sign}{digits[:e]}.{digits[e:]}"


def _exponent10(v) -> int:
    """floor(log10 |v|) of an exact nonzero v, exactly."""
    a = abs(v)
    k = math.floor(math.log10(_float(a))) if _float(a) > 0 else 0
    while a < Fraction(10) ** k:
        k -= 1
    while a >= Fraction(10) ** (k + 1):
        k += 1
    return k


def dec_directed(v, places: int = 3, *, up: bool, scientific: bool | None = None) -> str:
    """A decimal of ``places`` places (scientific with ``places`` digits after the point for tiny
    or huge magnitudes, as :func:`dec`, or when ``scientific`` says so) rounded exactly towards
    -inf (``up=False``: the printed number is <= v) or +inf (``up=True``: >= v). For printing
    certified lower and upper bounds.

    Args:
        v: an exact value.
        places: the decimal places.
        up: round towards +inf (True) or -inf (False).
        scientific: force scientific notation (True) or fixed (False); None: as :func:`dec`.

    Returns:
        The text, a decimal that bounds ``v`` on the side ``up`` names (equal when exact).

    Raises:
        LimitError: the value is beyond the range of a double.

    Example:
        >>> from fractions import Fraction
        >>> dec_directed(Fraction(2, 3), up=False), dec_directed(Fraction(2, 3), up=True)
        ('0.666', '0.667')
        >>> dec_directed(Fraction(1, 7 * 10 ** 6), up=True)
        '1.429e-07'
    """
    if v == 0:
        return f"{0:.{places}f}"
    f = _float(v)
    if scientific is None:
        scientific = abs(f) < 10 ** -places or abs(f) >= _SCIENTIFIC_ABOVE
    e = (_exponent10(v) - places) if scientific else -places
    scale = Fraction(10) ** e
    n = _floor_div(v, scale)
    if up and not n * scale == v:
        n += 1
    if not scientific:
        return _decimal_text(n, e)
    digits = str(abs(n))
    exp = e + len(digits) - 1
    mant = digits[0] + "." + digits[1:places + 1]  # an extra digit (9.99.. -> 10.0..) is a 0
    return f"{'-' if n < 0 else ''}{mant}e{'-' if exp < 0 else '+'}{abs(exp):02d}"


def _bound(v, up: bool) -> str:
    """A certified bound to 9 places, or 10 significant digits below 1e-3, rounded outwards."""
    f = abs(_float(v))
    return dec_directed(v, 9, up=up, scientific=0 < f < 1e-3)


def shorten(text: str, width: int) -> str:
    """``text`` itself when it has at most ``width`` characters, else its first characters and
    CUT, ``width`` characters in all.

    Args:
        text: the text.
        width: the most characters to keep (at least 1 of ``text`` is kept).

    Returns:
        The text, shortened when it is longer than ``width``.

    Example:
        >>> shorten("sqrt(2)/6", 20), shorten("1234567890/3", 5)
        ('sqrt(2)/6', '1234…')
    """
    if len(text) <= width:
        return text
    return text[:max(width - 1, 1)].rstrip() + CUT


def _fit(natural: Sequence[int], budget: int) -> list[int]:
    """Widths for the exact columns: each its natural width if all fit in ``budget``, else the
    narrow ones whole and the rest sharing what is left equally (at least MIN_EXACT each)."""
    caps = [0] * len(natural)
    left = budget
    order = sorted(range(len(natural)), key=lambda i: natural[i])
    for k, i in enumerate(order):
        share = max(left // (len(natural) - k), MIN_EXACT)
        caps[i] = min(natural[i], share)
        left -= caps[i]
    return caps


def format_table(header: Sequence[str] | None, rows: Sequence[Sequence[str]], indent: str = "  ",
                 *, exact: int = 0, width: int = WIDTH) -> str:
    """Left-aligned text columns padded to the widest cell.

    The last ``exact`` columns hold exact values: when a row would be wider than ``width``
    characters, they are shortened (:func:`shorten`) to share what the other columns leave.
    ``header`` None prints no header row.

    Args:
        header: the column titles, or None.
        rows: the rows of cells (converted with ``str``).
        indent: the text before every line.
        exact: how many of the last columns hold exact values that may be shortened.
        width: the widest line when ``exact`` columns are shortened.

    Returns:
        The lines joined by newlines (no trailing spaces); empty for no rows and no header.

    Example:
        >>> print(format_table(["edge", "length"], [["1", "5"], ["12", "sqrt(61)"]]))
          edge  length
          1     5
          12    sqrt(61)
    """
    table = [list(map(str, r)) for r in ([header] if header is not None else []) + list(rows)]
    if not table:
        return ""
    ncol = len(table[0])
    widths = [max(len(r[i]) for r in table) for i in range(ncol)]
    if exact:
        first = ncol - exact
        budget = width - len(indent) - sum(widths[:first]) - 2 * (ncol - 1)
        caps = _fit(widths[first:], budget)
        for r in table[1 if header is not None else 0:]:
            for i in range(first, ncol):
                r[i] = shorten(r[i], caps[i - first])
        widths = [max(len(r[i]) for r in table) for i in range(ncol)]
    lines = [indent + "  ".join(x.ljust(w) for x, w in zip(r, widths)).rstrip() for r in table]
    return "\n".join(lines)


def _line(prefix: str, exact_text: str, width: int = WIDTH) -> str:
    """``prefix`` followed by an exact value, shortened to keep the line within ``width``."""
    return prefix + shorten(exact_text, max(width - len(prefix), MIN_EXACT))


def _wrap(prefix: str, items: Sequence[str], indent: str, width: int = WIDTH) -> list[str]:
    """``prefix`` and the comma-separated ``items``, broken into lines of at most ``width``."""
    lines, cur = [], prefix
    for k, item in enumerate(items):
        piece = item + ("," if k < len(items) - 1 else "")
        if cur.strip() and len(cur) + 1 + len(piece) > width:
            lines.append(cur)
            cur = indent + piece
        else:
            cur = f"{cur} {piece}" if cur.strip() else cur + piece
    return lines + [cur]


def _printable(text: str) -> str:
    """Text from the input file as one line (control characters escaped)."""
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                   for c in text)


def _tuple(vs) -> str:
    return "(" + ", ".join(str(v) for v in vs) + ")"


def _dtuple(vs) -> str:
    return "(" + ", ".join(dec(v) for v in vs) + ")"


def _dlist(vs) -> str:
    return "[" + " ".join(dec(v) for v in vs) + "]"


def _elist(vs) -> str:
    return "[" + ", ".join(str(v) for v in vs) + "]"


def _labels(c: Candidate) -> str:
    return "-".join(str(x) for x in c.labels)


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def _mu_text(mus: Sequence) -> str:
    """'mu = 1/2', 'mu ~ 1.000e-150 (exact 1/1000…)' or the list of per-edge values."""
    if len(set(mus)) == 1:
        s = str(mus[0])
        return f"mu = {s}" if len(s) <= 12 else f"mu ~ {dec(mus[0])} (exact {shorten(s, 40)})"
    return "mu = " + shorten(_elist(mus), 100)


def hyperplane_rows(c: Candidate) -> list[list[str]]:
    """Per boundary hyperplane P_j in unit normal form (eqs. 58-61): [P, normal ~, offset ~,
    normal, offset], decimals first (the text table and the html page share these cells).

    Args:
        c: a graspable candidate.

    Returns:
        One row of five cells per hyperplane, in the order of their labels.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> hyperplane_rows(c)[0]
        ['P1', '[0.000 0.707 0.707]', '-6.010', '[0, sqrt(2)/2, sqrt(2)/2]', '-17*sqrt(2)/4']
    """
    return [[f"P{h.label}", _dlist(normal), dec(offset), _elist(normal), str(offset)]
            for h, (normal, offset) in zip(c.hyperplanes, c.unit_hyperplanes)]


def piece_rows(ranked: Sequence[PieceResult]) -> list[list[str]]:
    """Per full-dimensional piece (in the order given, e.g. tie_ranked): [piece, vertices,
    radius ~, cube w ~, volume ~, centre l ~, radius, volume] (w: the half-width of its
    largest cube, icr.py).

    Args:
        ranked: the pieces with their balls, cubes and volumes (full-dimensional ones).

    Returns:
        One row of eight cells per piece, in the order given.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> from exactgrasp.core.stable import tie_ranked
        >>> piece_rows(tie_ranked(c.pieces))[0][:4], piece_rows(tie_ranked(c.pieces))[0][6:]
        (['V^2_12', '10', '1.768', '1.250'], ['5*sqrt(2)/4', '1075/8'])
    """
    return [[p.piece.name, str(len(p.piece.vertices_s)), dec(p.radius), dec(p.cube.half_width),
             dec(p.volume), _dtuple(p.ball.center_l), str(p.radius), str(p.volume)]
            for p in ranked]


def stable_rows(c: Candidate) -> list[list[str]]:
    """The Stable GFPR of a candidate that has one: [quantity, ~, exact] for its radius, volume,
    finger positions (the ball's centre), contact points (eq. 9) and, when computed, the
    epsilon quality there.

    Args:
        c: a candidate with a Stable GFPR (``c.stable`` not None).

    Returns:
        The rows: radius, volume, finger positions, one contact point per finger, then epsilon
        when computed.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> rows = stable_rows(c)
        >>> len(rows), rows[0], rows[2][0], rows[2][2]
        (7, ['radius', '1.768', '5*sqrt(2)/4'], 'finger positions l', '(5/2, 3, 3)')
    """
    s = c.stable
    rows = [["radius", dec(s.radius), str(s.radius)], ["volume", dec(s.volume), str(s.volume)],
            ["finger positions l", _dtuple(s.ball.center_l), _tuple(s.ball.center_l)]]
    rows += [[f"contact on edge {e.label}", _dtuple(pt), _tuple(pt)]
             for e, pt in zip(c.edges, c.contact_points())]
    if c.epsilon is not None:
        rows.append(["epsilon (Ferrari-Canny)", _epsilon_text(c.epsilon), c.epsilon.exact_text])
    return rows


def _candidate_table(c: Candidate, pieces: bool) -> list[str]:
    """One candidate's block of the table: span vectors, hyperplanes and, with ``pieces``, the
    pieces, the GFPR's volume, the Stable GFPR, epsilon, the ICR and the true ball."""
    if not c.graspable:
        return [f"Candidate {_labels(c)}: not graspable (no nonzero k >= 0 with E1 k = 0)"]
    out = _span_and_hyperplane_lines(c)
    if not pieces:
        return out
    if not c.pieces:
        return out + _no_pieces_lines(c)
    out += _piece_lines(c)
    gv = c.gfpr_volume  # analysed with gfpr_volume=True (the analyze command's table asks)
    if gv is not None:
        out.append(_line(f"  GFPR (the union of the pieces, eq. 31): volume ~ {dec(gv)} = ",
                         str(gv)))
    out += _stable_lines(c) + _best_epsilon_lines(c) + _icr_table(c) + _true_ball_lines(c)
    return out


def _span_and_hyperplane_lines(c: Candidate) -> list[str]:
    """The span vectors h_1j (eq. 56) and the hyperplanes P_j in unit form (eqs. 58-61)."""
    out = [f"Candidate {_labels(c)}: graspable, {_plural(len(c.rays), 'span vector')}"]
    out.append("  span vectors h_1j (unit length in the basis "
               + " ".join(col.name for col in c.columns) + ")")
    out.append(format_table(
        ["j", "support", "k ~", "k"],
        [[f"h{j}", " ".join(c.columns[i].name for i, x in enumerate(r) if x),
          _dlist(paper_k(r, c.columns)), _elist(paper_k(r, c.columns))]
         for j, r in enumerate(c.rays, 1)], indent="    ", exact=1))
    out.append("  boundary hyperplanes P_j = {l : normal . l + offset = 0}, unit normal; "
               "P_j^+ is >= 0")
    out.append(format_table(["P", "normal ~", "offset ~", "normal", "offset"],
                            hyperplane_rows(c), indent="    ", exact=2))
    return out


def _no_pieces_lines(c: Candidate) -> list[str]:
    h = c.hyperplanes[0].label if c.hyperplanes else 1
    return ["  no pieces: with one span vector there is no pair q < r, so eq. (31) gives "
            "no piece V^s_qr and the GFPR is empty;",
            f"    the positions on P{h} balance the object, with h{h} as the only "
            f"internal force",
            "  Stable GFPR: none (no pieces)"]


def _piece_lines(c: Candidate) -> list[str]:
    """The pieces, most stable first, with the paper's enumeration counts when it ran."""
    ranked = tie_ranked(c.pieces)
    empty = [p.piece.name for p in c.pieces if p.piece.empty]
    flat = [f"{p.piece.name} (dim {p.piece.dimension})" for p in c.pieces
            if not p.piece.empty and p.ball is None]
    counted = any(p.counts is not None for p in ranked)
    out = ["  pieces, most stable first (radius, then volume)"]
    if counted:
        out.append("    the paper's enumeration (eqs. 39-52): tried = sets of n+1 constraints "
                   "tried, solvable = with a unique solution, inscribed = giving a ball in the piece")
    head = ["piece", "vertices", "radius ~", "cube w ~", "volume ~", "centre l ~"]
    if counted:
        head += ["tried", "solvable", "inscribed"]
    body = []
    for p, row in zip(ranked, piece_rows(ranked)):
        if counted:
            k = p.counts
            row[6:6] = ["", "", ""] if k is None else [str(k.tried), str(k.solvable),
                                                       str(k.inscribed)]
        body.append(row)
    out.append(format_table(head + ["radius", "volume"], body, indent="    ", exact=2))
    if flat:
        out += _wrap("    lower-dimensional (radius 0):", flat, "      ")
    if empty:
        out += _wrap("    empty:", empty, "      ")
    return out


def _stable_lines(c: Candidate) -> list[str]:
    s = c.stable
    if s is None:
        return ["  Stable GFPR: none (no full-dimensional piece)"]
    out = [f"  Stable GFPR: {s.piece.name}",
           format_table(["", "~", "exact"], stable_rows(c), indent="    ", exact=1)]
    if c.epsilon is not None:
        out.append(_epsilon_note(c.epsilon))
    return out


def _best_epsilon_lines(c: Candidate) -> list[str]:
    """analyze --epsilon-search: the best epsilon found, and its gap to the stable centre's."""
    b = c.epsilon_best
    if b is None:
        return []
    Ls = [e.length for e in c.edges]
    out = [f"  best epsilon found over the GFPR ({b.evaluations} float evaluations, the "
           f"{b.proposals} best exact): {_epsilon_text(b.epsilon)} in {b.piece.name}"]
    out += _wrap("    at l ~", [dec(L * x) for L, x in zip(Ls, b.s)], "      ")
    out.append(_line("    exact: ", b.epsilon.exact_text))
    if c.epsilon is not None:
        if b.epsilon.epsilon2 > c.epsilon.epsilon2:
            lo_b, hi_b = b.epsilon.bounds()
            lo_s, hi_s = c.epsilon.bounds()
            out.append(f"    the stable centre is not the best by epsilon: gap in "
                       f"[{dec_directed(lo_b - hi_s, 9, up=False)}, "
                       f"{dec_directed(hi_b - lo_s, 9, up=True)}]")
        else:
            out.append("    no proposal beats the stable centre's epsilon")
    return out


def _true_ball_lines(c: Candidate) -> list[str]:
    """analyze --true-ball (trueball.py): the certified bounds of the largest GFPR ball."""
    tb = c.gfpr_ball
    if tb is None:
        return []
    where = "in one piece" if tb.in_single_piece else "in no single piece"
    return [f"  largest GFPR ball ({where}): radius in [{_bound(tb.radius_lower, False)}, "
            f"{_bound(tb.radius_upper, True)}] (certified bounds, rounded outwards)",
            _line("    exact bounds: ", f"[{tb.radius_lower}, {tb.radius_upper}]"),
            f"    centre l ~ {_dtuple(tb.center_l)}"]


def _epsilon_text(e) -> str:
    """epsilon for people: its certified bounds to 9 places, or 0 and why."""
    if not e.force_closure:
        return f"0 ({_EPS_WHY[e.status]})"
    lo, hi = e.bounds()
    if lo == hi:
        return dec_directed(lo, 9, up=False)
    return f"[{dec_directed(lo, 9, up=False)}, {dec_directed(hi, 9, up=True)}]"


_EPS_WHY = {"boundary": "not force closure: 0 on a facet of the wrench hull",
            "outside": "not force closure: 0 outside the wrench hull",
            "flat": "not force closure: the wrenches span no 3-D hull"}


def _epsilon_note(e) -> str:
    facet = " ".join(e.facet) if e.facet else "-"
    return (f"    epsilon: unit cone edges, torques about the centroid over rho ~ {dec(e.rho)}; "
            f"{e.facets} hull facets, nearest {facet}")


def _icr_table(c: Candidate) -> list[str]:
    """The independent contact regions (icr.py) of a candidate, for people."""
    if c.icr is None:
        return []
    out = ["  Independent contact regions: each finger anywhere in its interval, whatever the "
           "others do (cube |l_i - c_i| <= w)"]
    out.append(format_table(["cube", "w ~", "centre l ~", "w"], icr_rows(c), indent="    ",
                            exact=1))
    if c.epsilon_icr is not None:
        out.append(_line(f"    epsilon at the best cube's centre: {_epsilon_text(c.epsilon_icr)} = ",
                         c.epsilon_icr.exact_text))
    g = c.gfpr_icr
    out.append(f"    finger intervals of {'the whole GFPR' if g is not None else c.icr.piece.name}"
               f"'s cube (arc length l_i on edge i, and its end points):")
    out.append(format_table(["", "l ~", "from ~", "to ~", "l"], icr_interval_rows(c),
                            indent="      ", exact=1))
    return out


def icr_cube(c: Candidate):
    """The cube whose intervals a candidate's independent contact regions are: the whole GFPR's
    (analyze --true-icr) when computed, else the best piece's (icr.py).

    Args:
        c: a candidate with an ICR (a full-dimensional piece).

    Returns:
        The cube (its ``center_l`` and ``half_width`` w, exact).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> cube = icr_cube(c)
        >>> cube.half_width, cube.center_l
        (Radical('5/4'), (Radical('5/2'), Radical('3'), Radical('3')))
    """
    return c.gfpr_icr.cube if c.gfpr_icr is not None else c.icr.cube


def icr_rows(c: Candidate) -> list[list[str]]:
    """[cube, w ~, centre l ~, w] of a candidate with an ICR: its best piece's cube, the cube in
    the stable ball (r/sqrt(n)) and, with analyze --true-icr, the whole GFPR's.

    Args:
        c: a candidate with an ICR.

    Returns:
        Two rows of four cells, three with the whole GFPR's cube.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> icr_rows(c)[0]
        ['best piece V^2_12', '1.250', '(2.500, 3.000, 3.000)', '5/4']
    """
    n = len(c.edges)
    b = c.icr
    rows = [[f"best piece {b.piece.name}", dec(b.cube.half_width), _dtuple(b.cube.center_l),
             str(b.cube.half_width)],
            [f"in the stable ball (r/sqrt({n}))", dec(c.ball_cube.half_width),
             _dtuple(c.ball_cube.center_l), str(c.ball_cube.half_width)]]
    g = c.gfpr_icr
    if g is not None:
        where = f"in {_piece_name(g.piece)}" if g.piece is not None else "across pieces"
        rows.append([f"whole GFPR ({where})", dec(g.cube.half_width), _dtuple(g.cube.center_l),
                     str(g.cube.half_width)])
    return rows


def icr_interval_rows(c: Candidate) -> list[list[str]]:
    """Per finger [edge, l ~, from ~, to ~, l]: the interval of :func:`icr_cube` on its edge
    and its end points as contact points (eq. 9).

    Args:
        c: a candidate with an ICR.

    Returns:
        One row of five cells per finger, in the order of its edges.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> c = analyze_candidate(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                       friction_coefficients("1/2", 4), (1, 2, 4))
        >>> icr_interval_rows(c)[0]
        ['edge 1', '[1.250, 3.750]', '(2.000, 5.750)', '(2.000, 3.250)', '[5/4, 15/4]']
    """
    return [[f"edge {r['label']}", f"[{dec(r['from'])}, {dec(r['to'])}]",
             _dtuple(r["from_point"]), _dtuple(r["to_point"]), f"[{r['from']}, {r['to']}]"]
            for r in finger_intervals(c.edges, icr_cube(c))]


def _piece_name(key) -> str:
    q, r, side = key
    return piece_name(side, q, r)


def analysis_table(a: Analysis, *, pieces: bool = True, name: str | None = None) -> str:
    """The analysis for people: one section per candidate, decimal columns first and exact
    values last (shortened with CUT when a line would pass WIDTH; see the note it then ends
    with). ``name`` is the input file's ``name`` field, shown in the header.

    Args:
        a: the analysis (:func:`exactgrasp.analyze`).
        pieces: False leaves out the pieces, the Stable GFPR and the best candidate.
        name: the input's name, or None.

    Returns:
        The text, as ``analyze`` prints it, ending with a newline.

    Example:
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> a = analyze(square, friction_coefficients("1/3", 4), 2)
        >>> lines = analysis_table(a, name="unit square").splitlines()
        >>> print(lines[0])
        exactgrasp analysis: 4 vertices (counter-clockwise), mu = 1/3, 2 fingers
        >>> lines[1]
        'name: unit square'
    """
    poly = a.polygon
    out = [f"exactgrasp analysis: {len(poly.vertices)} vertices "
           f"({'counter-clockwise' if poly.orientation > 0 else 'clockwise'}), "
           f"{_mu_text(a.mus)}, {a.fingers} fingers"]
    if name:
        out.append(_line("name: ", _printable(name)))
    out += ["", "Edges"]
    out.append(format_table(["edge", "start ~", "end ~", "length ~", "start", "end", "length"],
                            [[str(e.label), _dtuple(e.start), _dtuple(e.end), dec(e.length),
                              _tuple(e.start), _tuple(e.end), str(e.length)]
                             for e in poly.edges], exact=3))
    for c in a.candidates:
        out.append("")
        out += _candidate_table(c, pieces)
    if pieces:
        out.append("")
        b = a.best
        if b is None:
            out.append("Best: no candidate has a full-dimensional GFPR piece")
        else:
            if a.rank_by == "icr":
                out.append(_line(f"Best (by the largest cube): edges {_labels(b)}, "
                                 f"{b.icr.piece.name}, w ~ {dec(b.icr.cube.half_width)} = ",
                                 str(b.icr.cube.half_width)))
                out += _wrap("Ranking:", [f"{_labels(c)} ({dec(c.icr.cube.half_width)})"
                                          for c in a.ranking], "  ")
            elif a.rank_by == "epsilon":
                out.append(_line(f"Best (by epsilon at the stable centre): edges {_labels(b)}, "
                                 f"{b.stable.piece.name}, epsilon {_epsilon_text(b.epsilon)} = ",
                                 b.epsilon.exact_text))
                out += _wrap("Ranking:", [f"{_labels(c)} ({dec(float(c.epsilon))})"
                                          for c in a.ranking], "  ")
            else:
                out.append(_line(f"Best: edges {_labels(b)}, {b.stable.piece.name}, radius ~ "
                                 f"{dec(b.stable.radius)} = ", str(b.stable.radius)))
                out += _wrap("Ranking:", [f"{_labels(c)} ({dec(c.stable.radius)})"
                                          for c in a.ranking], "  ")
    text = "\n".join(out) + "\n"
    if CUT in text:
        text += "\n" + CUT_NOTE + "\n"
    return text

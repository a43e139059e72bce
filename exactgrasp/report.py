"""Output: the JSON document ``exactgrasp.analysis/1`` (DESIGN.md) and the human tables.

Every number in JSON is ``{"exact": "<sympy-parsable>", "float": <number>}``. Lists are in a
fixed order: edges by label; candidates in lexicographic order of their edge labels; span
vectors and hyperplanes by their label j (cone.py's canonical order); pieces by (q, r, side);
vertices of a piece lexicographically. Two runs therefore give byte-identical output.
"""

from __future__ import annotations

import functools
import json
import math
from typing import Iterable, Sequence

from exactgrasp.analysis import Analysis, Candidate
from exactgrasp.errors import LimitError
from exactgrasp.hyperplanes import paper_k
from exactgrasp.numbers import sqrt
from exactgrasp.stable import PieceResult, tie_ranked
from exactgrasp.volume import gfpr_volume

__all__ = ["num", "dumps", "analysis_json", "analysis_dict", "analysis_table", "dec", "format_table",
           "SCHEMA"]

SCHEMA = "exactgrasp.analysis/1"


def num(v) -> dict:
    """The JSON number object {"exact": ..., "float": ...} of an exact value.

    Cached by value (vertices, normals and radii recur across the pieces of a candidate); the
    returned dict is shared, so callers must not change it.
    """
    if isinstance(v, float):
        raise TypeError("a float reached the exact report")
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


def _piece_dict(pr: PieceResult, candidate: Candidate, detail: str = "full") -> dict:
    p = pr.piece
    d: dict = {"q": p.q, "r": p.r, "side": p.side, "empty": p.empty}
    if p.empty:
        return d
    d["dimension"] = p.dimension
    if detail == "full":
        d["vertices"] = [_vec(v) for v in p.vertices_l]
    d["volume"] = num(pr.volume)
    Ls = [sqrt(L2) for L2 in p.lengths2]

    def half(i):
        con = p.constraints[i]
        return {"name": con.name, "normal": _vec(ci / L for ci, L in zip(con.c, Ls)),
                "offset": num(con.c0)}

    # exact irredundant H-representation in l: normal . l + offset >= 0 (or = 0)
    if detail == "full":
        d["inequalities"] = [half(i) for i in p.facets]
        d["equalities"] = [half(i) for i in p.equalities]
    if pr.ball is not None:
        d["inscribed_ball"] = {"radius": num(pr.ball.radius), "center": _vec(pr.ball.center_l)}
    if pr.counts is not None:
        d["enumeration"] = {"tried": pr.counts.tried, "solvable": pr.counts.solvable,
                            "inscribed": pr.counts.inscribed}
    return d


def candidate_dict(c: Candidate, detail: str = "full") -> dict:
    d: dict = {"edges": list(c.labels), "graspable": c.graspable}
    if not c.graspable:
        return d
    d["cone_edges"] = [{"name": col.name, "e": _vec(col.unit)} for col in c.columns]
    d["span_vectors"] = [{"label": j, "support": [c.columns[i].name for i, x in enumerate(r) if x],
                          "k": _vec(paper_k(r, c.columns))}
                         for j, r in enumerate(c.rays, 1)]
    hyps = []
    for h in c.hyperplanes:
        normal, offset = h.unit_form()
        hyps.append({"label": h.label, "normal": _vec(normal), "offset": num(offset)})
    d["hyperplanes"] = hyps
    if c.pieces:
        if detail != "summary":
            d["pieces"] = [_piece_dict(p, c, detail) for p in c.pieces]
        s = c.stable
        if s is not None:
            d["stable"] = {"q": s.piece.q, "r": s.piece.r, "side": s.piece.side,
                           "radius": num(s.radius), "volume": num(s.volume),
                           "center": _vec(s.ball.center_l),
                           "contact_points": [_vec(pt) for pt in c.contact_points()]}
        else:
            d["stable"] = None
    if hasattr(c, "gfpr_ball"):  # set by `analyze --true-ball` (trueball.py)
        d["gfpr_ball"] = _gfpr_ball_dict(c.gfpr_ball)
    return d


def _gfpr_ball_dict(tb) -> dict | None:
    """The certified largest ball of the whole GFPR (trueball.TrueBall), or None (empty GFPR)."""
    if tb is None:
        return None
    return {"radius_lower": num(tb.radius_lower), "radius_upper": num(tb.radius_upper),
            "center": _vec(tb.center_l), "in_single_piece": tb.in_single_piece}


def analysis_dict(a: Analysis, *, pieces: bool = True, detail: str = "full") -> dict:
    if detail not in DETAILS:
        raise ValueError(f"detail: {detail!r} is not one of {DETAILS}")
    poly = a.polygon
    mu_list = list(a.mus)
    out = {
        "schema": SCHEMA,
        "input": {"vertices": [_vec(v) for v in poly.vertices], "mu": _vec(mu_list),
                  "fingers": a.fingers},
        "edges": [{"label": e.label, "start": _vec(e.start), "end": _vec(e.end),
                   "length": num(e.length)} for e in poly.edges],
        "candidates": [candidate_dict(c, detail) for c in a.candidates],
    }
    if detail != "full":  # additive: a file without "detail" is a full one
        out["detail"] = detail
    if pieces:
        b = a.best
        out["best"] = None if b is None else {
            "edges": list(b.labels), "q": b.stable.piece.q, "r": b.stable.piece.r,
            "side": b.stable.piece.side, "radius": num(b.stable.radius)}
    return out


def _is_leaf(v) -> bool:
    if isinstance(v, dict):
        return set(v) == {"exact", "float"}
    if isinstance(v, list):
        return all(_is_leaf(x) or not isinstance(x, (dict, list)) for x in v)
    return True


def _leaf(obj) -> str:
    """json.dumps(obj, ensure_ascii=True) of a leaf, reusing the number objects' texts."""
    if type(obj) is _Num:
        return obj.json()
    if isinstance(obj, list):
        return "[" + ", ".join(_leaf(x) for x in obj) + "]"
    return json.dumps(obj, ensure_ascii=True)


def dumps(obj, indent: int = 0) -> str:
    """Deterministic JSON: objects one key a line, numbers and short vectors on one line."""
    pad = " " * (indent + 1)
    if _is_leaf(obj):
        return _leaf(obj)
    if isinstance(obj, dict):
        items = [f"{pad}{json.dumps(k)}: {dumps(v, indent + 1)}" for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + " " * indent + "}"
    items = [pad + dumps(v, indent + 1) for v in obj]
    return "[\n" + ",\n".join(items) + "\n" + " " * indent + "]"


def analysis_json(a: Analysis, *, pieces: bool = True, detail: str = "full") -> str:
    return dumps(analysis_dict(a, pieces=pieces, detail=detail)) + "\n"


# --------------------------------------------------------------------------- human tables

def dec(v, places: int = 3) -> str:
    """A decimal copy for people: fixed 3 places, or scientific for tiny magnitudes."""
    f = _float(v)
    if f != 0 and abs(f) < 10 ** -places:
        return f"{f:.{places}e}"
    return f"{f:.{places}f}"


def format_table(header: Sequence[str], rows: Sequence[Sequence[str]], indent: str = "  ") -> str:
    """Left-aligned text columns padded to the widest cell."""
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    lines = []
    for row in [header, *rows]:
        lines.append(indent + "  ".join(str(x).ljust(w) for x, w in zip(row, widths)).rstrip())
    return "\n".join(lines)


def _tuple(vs) -> str:
    return "(" + ", ".join(str(v) for v in vs) + ")"


def _dtuple(vs) -> str:
    return "(" + ", ".join(dec(v) for v in vs) + ")"


def _labels(c: Candidate) -> str:
    return "-".join(str(x) for x in c.labels)


def analysis_table(a: Analysis, *, pieces: bool = True) -> str:
    poly = a.polygon
    mus = sorted(set(a.mus))
    mu_txt = str(mus[0]) if len(mus) == 1 else "[" + ", ".join(str(m) for m in a.mus) + "]"
    out = [f"exactgrasp analysis: {len(poly.vertices)} vertices "
           f"({'counter-clockwise' if poly.orientation > 0 else 'clockwise'}), mu = {mu_txt}, "
           f"{a.fingers} fingers", "", "Edges"]
    out.append(format_table(["edge", "start", "end", "length", "~"],
                            [[str(e.label), _tuple(e.start), _tuple(e.end), str(e.length),
                              dec(e.length)] for e in poly.edges]))
    for c in a.candidates:
        out.append("")
        if not c.graspable:
            out.append(f"Candidate {_labels(c)}: not graspable (no nonzero k >= 0 with E1 k = 0)")
            continue
        out.append(f"Candidate {_labels(c)}: graspable, {len(c.rays)} span vectors")
        out.append("  span vectors h_1j (unit length in the basis "
                   + " ".join(col.name for col in c.columns) + ")")
        out.append(format_table(
            ["j", "support", "k (exact)", "k ~"],
            [[f"h{j}", " ".join(c.columns[i].name for i, x in enumerate(r) if x),
              "[" + ", ".join(str(x) for x in paper_k(r, c.columns)) + "]",
              "[" + " ".join(dec(x) for x in paper_k(r, c.columns)) + "]"]
             for j, r in enumerate(c.rays, 1)], indent="    "))
        out.append("  boundary hyperplanes P_j = {l : normal . l + offset = 0}, unit normal; "
                   "P_j^+ is >= 0")
        rows = []
        for h in c.hyperplanes:
            normal, offset = h.unit_form()
            rows.append([f"P{h.label}", "[" + ", ".join(str(x) for x in normal) + "]", str(offset),
                         "[" + " ".join(dec(x) for x in normal) + "]", dec(offset)])
        out.append(format_table(["P", "normal", "offset", "normal ~", "offset ~"], rows,
                                indent="    "))
        if not pieces or not c.pieces:
            continue
        ranked = tie_ranked(c.pieces)
        empty = [p.piece.name for p in c.pieces if p.piece.empty]
        flat = [f"{p.piece.name} (dim {p.piece.dimension})" for p in c.pieces
                if not p.piece.empty and p.ball is None]
        out.append("  pieces, most stable first (radius, then volume)")
        out.append(format_table(
            ["piece", "vertices", "radius ~", "volume ~", "centre l ~", "radius", "volume"],
            [[p.piece.name, str(len(p.piece.vertices_s)), dec(p.radius), dec(p.volume),
              _dtuple(p.ball.center_l), str(p.radius), str(p.volume)] for p in ranked],
            indent="    "))
        if flat:
            out.append("    lower-dimensional (radius 0): " + ", ".join(flat))
        if empty:
            out.append("    empty: " + ", ".join(empty))
        gv = gfpr_volume(c.hyperplanes)
        out.append(f"  GFPR (the union of the pieces, eq. 31): volume {gv} ~ {dec(gv)}")
        s = c.stable
        if s is not None:
            out.append(f"  Stable GFPR: {s.piece.name}, radius {s.radius} ~ {dec(s.radius)}, "
                       f"volume {s.volume} ~ {dec(s.volume)}")
            out.append(f"    finger positions l = {_tuple(s.ball.center_l)}")
            out.append(f"                     ~ {_dtuple(s.ball.center_l)}")
            for e, pt in zip(c.edges, c.contact_points()):
                out.append(f"    contact on edge {e.label}: {_tuple(pt)} ~ {_dtuple(pt)}")
        else:
            out.append("  Stable GFPR: none (no full-dimensional piece)")
        if hasattr(c, "gfpr_ball") and c.gfpr_ball is not None:
            tb = c.gfpr_ball
            where = "in one piece" if tb.in_single_piece else "in no single piece"
            out.append(f"  largest GFPR ball ({where}): radius in [{tb.radius_lower}, "
                       f"{tb.radius_upper}] ~ [{dec(tb.radius_lower, 9)}, {dec(tb.radius_upper, 9)}]")
            out.append(f"    centre l ~ {_dtuple(tb.center_l)}")
    if pieces:
        out.append("")
        b = a.best
        if b is None:
            out.append("Best: no candidate has a full-dimensional GFPR piece")
        else:
            out.append(f"Best: edges {_labels(b)}, {b.stable.piece.name}, radius "
                       f"{b.stable.radius} ~ {dec(b.stable.radius)}")
            rk = a.ranking
            out.append("Ranking: " + ", ".join(
                f"{_labels(c)} ({dec(c.stable.radius)})" for c in rk))
    return "\n".join(out) + "\n"


"""``exactgrasp verify GOLDEN THEIRS``: another implementation's results against golden files.

THEIRS is an analysis document (schema ``exactgrasp.analysis/1`` or ``/2``) whose numbers are
plain JSON numbers, ``{"float": x}`` objects or ``{"exact": ..., "float": ...}`` objects; GOLDEN
is an exactgrasp analysis (``exactgrasp golden`` / ``analyze --format json``). Every number of
THEIRS is read exactly from its decimal text, and every comparison below is decided exactly
(Fractions against the golden Radicals): the tolerance is the only slack, and rounding in the
checker never moves a verdict. A float only *proposes* which vertex of THEIRS to pair with
which golden vertex; the exact test then accepts or rejects each pair.

Rules (docs/design.md, "exactgrasp verify"):

* combinatorial answers must match exactly: the candidates and which are graspable, the number
  of span vectors, the hyperplanes as a set (matched up to order; the matching renames the
  piece labels q, r of THEIRS), each piece empty / lower-dimensional / full-dimensional, its
  dimension and number of vertices, the stable piece (q, r, side) and the best candidate;
* a metric value x against the exact g passes when |x - g| <= atol + rtol * |g| (for a vector,
  per coordinate, |g| the largest coordinate of g); the largest error per kind is reported;
* a centre passes when it is *an* optimal centre: at distance >= r - tol from every facet of the
  golden piece (its irredundant H-representation), r the golden radius; the canonical centre is
  reported beside it (kind ``canonical centres``, for reference, never required); a contact
  point passes when it is r_0i + l_i t_i of THEIR centre's l_i, within the tolerance;
* where the golden stable piece (best candidate) has recorded ties (``stable.ties``,
  ``best.ties``) whose radius gap is within the tolerance, either choice passes and the report
  says "tie".

Which fields are compared is the tables PIECE_CHECKS, CANDIDATE_CHECKS, STABLE_CHECKS and
BEST_CHECKS below: a field that the tables do not name is ignored (additive fields of later
versions pass through), so a new metric is one line in a table; an optional row (the
independent contact regions' half-widths) is compared only when THEIRS has the field.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from exactgrasp.outputs.compare import ErrorStat
from exactgrasp.errors import InputError
from exactgrasp.outputs.expression import parse_exact
from exactgrasp.outputs.inputs import read_source, source_name
from exactgrasp.core.limits import Limits
from exactgrasp.core.numbers import MAX_DIGITS, Radical, exact, sqrt
from exactgrasp.outputs.report import IMPLEMENTATION_SCHEMA, NEAR_TIE, SCHEMAS
from exactgrasp.outputs.schema import parse_analysis, upgrade
from exactgrasp.structure import piece_name, plural

__all__ = ["Tolerance", "KindError", "FileResult", "Verification", "verify_paths",
           "verify_documents", "read_theirs", "read_golden", "KINDS", "DEFAULT_RTOL",
           "DEFAULT_ATOL", "MAX_FILE_BYTES", "PIECE_CHECKS", "CANDIDATE_CHECKS", "STABLE_CHECKS",
           "BEST_CHECKS"]

#: Default tolerances (text, as on the command line): |x - g| <= atol + rtol * |g|.
DEFAULT_RTOL = "1e-9"
DEFAULT_ATOL = "1e-12"
#: Largest analysis file read (bytes); analyses are larger than inputs (--max-file-bytes).
MAX_FILE_BYTES = 64_000_000

#: Kinds of metric value, in report order.
KINDS = ("input", "lengths", "normals", "offsets", "vertices", "volumes", "radii", "centres",
         "contact points", "icr", "canonical centres")
#: Kinds reported for reference only (never a failure).
REFERENCE = ("canonical centres",)


@dataclass(frozen=True)
class Tolerance:
    """The tolerance of metric values: x passes against g when |x - g| <= atol + rtol * |g|
    (exact rationals)."""

    rtol: Fraction
    atol: Fraction

    def bound(self, scale) -> object:
        """atol + rtol * |scale| (exact)."""
        return self.atol + self.rtol * abs(scale)

    def close(self, x, g, scale=None) -> bool:
        """|x - g| <= atol + rtol * |scale| (scale: g), decided exactly."""
        return abs(x - g) <= self.bound(g if scale is None else scale)


#: The largest error of one kind: absolute, relative (to |g|) and where the absolute one is
#: (``record(abs, scale, where)``; shared with exactgrasp compare).
KindError = ErrorStat


@dataclass
class FileResult:
    """One golden file against one file of THEIRS: failures, ties, notes and errors per kind."""

    golden: str
    theirs: str
    failures: list[dict] = field(default_factory=list)
    ties: list[dict] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    errors: dict[str, KindError] = field(default_factory=lambda: {k: KindError() for k in KINDS})
    candidates: int = 0
    checks: int = 0
    #: the golden candidates' edge labels, in file order
    labels: list[tuple[int, ...]] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return not self.failures

    def fail(self, cand, what: str, expected, got, piece: str | None = None) -> None:
        d = {"candidate": None if cand is None else list(cand), "what": what}
        if piece is not None:
            d["piece"] = piece
        d["expected"], d["got"] = _text(expected, golden=True), _text(got)
        self.failures.append(d)


@dataclass
class Verification:
    """The result of ``exactgrasp verify``: the tolerance and one FileResult per golden file."""

    tolerance: Tolerance
    files: list[FileResult]

    @property
    def passed(self) -> bool:
        return all(f.passed for f in self.files)


def _text(v, golden: bool = False) -> str:
    """A value in a report: labels 1-2-4; THEIR numbers (Fractions read from decimal text) as
    the decimal they were; exact golden values with a decimal copy."""
    if golden and isinstance(v, Fraction) and v.denominator != 1:
        return f"{v} ~ {float(v)!r}"
    if v is None:
        return "none"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)) and all(isinstance(x, int) for x in v):
        return "-".join(str(x) for x in v)
    if isinstance(v, Fraction) and v.denominator != 1:
        return repr(float(v))
    if isinstance(v, Radical):
        return f"{v} ~ {float(v)!r}"
    return str(v)


# ------------------------------------------------------------------------------ reading


class _Decimal(str):
    """A JSON number's text, kept until it is read exactly."""


#: The numbers of THEIRS are another program's output, not input files: every double must be
#: readable (exponents down to 5e-324 and up to 1.8e308, e.g. an epsilon^2 of 1e-301 for
#: mu = 1e-150, whose exact value has a denominator of 317 digits), so the exponent and digit
#: limits are a double's, beyond the input files' 200.
THEIR_NUMBERS = Limits(max_digits=400, max_exponent=400)


def _loads(raw: bytes, name: str):
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise InputError(f"{name}: not UTF-8 text (byte {e.start})") from None

    def bad_constant(c):
        raise InputError(f"{name}: {c} is not a number")

    def integer(digits: str) -> int:
        # checked before int(): the command line lifts Python's int <-> str guard
        if len(digits.lstrip("-")) > MAX_DIGITS:
            raise InputError(f"{name}: an integer of more than {MAX_DIGITS} digits")
        return int(digits)

    try:
        return json.loads(text, parse_float=_Decimal, parse_int=integer,
                          parse_constant=bad_constant)
    except InputError:
        raise
    except RecursionError:
        raise InputError(f"{name}: the JSON is nested too deeply") from None
    except ValueError as e:
        raise InputError(f"{name}: invalid JSON ({e})") from None


def _number(o, name: str, where: str):
    """The exact value of a number of THEIRS: a JSON number, {"float": x} or {"exact", "float"}."""
    if isinstance(o, dict):
        if "exact" in o:
            try:
                return parse_exact(o["exact"])
            except ValueError as e:
                raise InputError(f"{name}: {where}: {e}") from None
        o = o.get("float")
    if isinstance(o, bool) or not isinstance(o, (int, _Decimal)):
        raise InputError(f"{name}: {where}: {str(o)[:40]!r} is not a number")
    if isinstance(o, int):
        return o  # at most MAX_DIGITS digits (_loads)
    return exact(str(o), f"{name}: {where}", limits=THEIR_NUMBERS)


def _is_number(o) -> bool:
    return isinstance(o, dict) and set(o) in ({"float"}, {"exact", "float"})


def _exactify(o, name: str, where: str = "", cache: dict | None = None):
    """THEIRS with every number object and decimal read exactly (integers stay ints: labels).
    ``cache``: values by text (the same number recurs across pieces)."""
    cache = {} if cache is None else cache
    if _is_number(o) or isinstance(o, _Decimal):
        key = o.get("exact", o.get("float")) if isinstance(o, dict) else o
        key = (type(key), key) if isinstance(key, str) else None
        if key is None:
            return _number(o, name, where)
        if key not in cache:
            cache[key] = _number(o, name, where)
        return cache[key]
    if isinstance(o, dict):
        return {k: _exactify(v, name, f"{where}/{k}", cache) for k, v in o.items()}
    if isinstance(o, list):
        return [_exactify(v, name, f"{where}/{i}", cache) for i, v in enumerate(o)]
    return o


def _check_schema(doc, name: str) -> None:
    names = (IMPLEMENTATION_SCHEMA,) + SCHEMAS
    if not isinstance(doc, dict) or doc.get("schema") not in names:
        raise InputError(f"{name}: not an analysis document (its 'schema' must be one of "
                         f"{', '.join(names)})")
    if not isinstance(doc.get("candidates"), list):
        raise InputError(f"{name}: 'candidates' must be a list")


def read_theirs(path, limit: int | None = None) -> dict:
    """THEIRS: an analysis document of plain numbers or number objects, read exactly."""
    name = source_name(path)
    doc = _loads(read_source(path, limit or MAX_FILE_BYTES), name)
    _check_schema(doc, name)
    try:
        return upgrade(_exactify(doc, name))
    except (KeyError, TypeError, AttributeError) as e:
        raise InputError(f"{name}: malformed analysis ({type(e).__name__}: {e})") from None


def read_golden(path, limit: int | None = None) -> dict:
    """A golden file (every number {"exact", "float"}), read exactly (schema.parse_analysis)."""
    name = source_name(path)
    raw = read_source(path, limit or MAX_FILE_BYTES)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise InputError(f"{name}: not UTF-8 text (byte {e.start})") from None
    doc = parse_analysis(text, source=name)
    inexact = _first_inexact(doc)
    if inexact is not None:
        raise InputError(f"{name}: not a golden file: the number at {inexact or '/'} has no "
                         f"exact value (golden files are exactgrasp analyses)")
    try:
        return upgrade(doc)
    except (KeyError, TypeError, AttributeError, IndexError, ValueError) as e:
        raise InputError(f"{name}: not a golden file: malformed analysis "
                         f"({type(e).__name__}: {e})") from None


def _first_inexact(o, where: str = "") -> str | None:
    """Where a parsed golden document still has a number that is not exact (a JSON float, or a
    number object without "exact"), else None."""
    if isinstance(o, float) or (isinstance(o, dict) and "float" in o and "exact" not in o):
        return where
    if isinstance(o, dict):
        items = o.items()
    elif isinstance(o, list):
        items = enumerate(o)
    else:
        return None
    for k, v in items:
        found = _first_inexact(v, f"{where}/{k}")
        if found is not None:
            return found
    return None


# ------------------------------------------------------------------------------ metric checks


def _scale(gs: Sequence) -> object:
    return max((abs(g) for g in gs), default=0)


def _vector_close(res: FileResult, tol: Tolerance, kind: str, xs, gs, where: str) -> bool:
    """Coordinates of xs within tolerance of gs, |g| the largest golden coordinate; the error
    is recorded under ``kind``."""
    if not isinstance(xs, list) or len(xs) != len(gs):
        return False
    scale = _scale(gs)
    diff = max((abs(x - g) for x, g in zip(xs, gs)), default=0)
    res.errors[kind].record(float(diff), float(scale), where)
    res.checks += 1
    return diff <= tol.bound(scale)


def _scalar_close(res, tol, kind, x, g, where) -> bool:
    return _vector_close(res, tol, kind, [x], [g], where)


def _get(d, path: Sequence[str]):
    for k in path:
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


#: Metric fields of a piece: (name in reports, kind, path in the piece, required). Compared
#: where the golden piece has them; a required field missing from THEIRS is a failure unless
#: THEIRS' detail level leaves it out, an optional one (a feature their planner may not have,
#: such as the independent contact regions) is compared only when given.
PIECE_CHECKS: tuple[tuple[str, str, tuple[str, ...], bool], ...] = (
    ("volume", "volumes", ("volume",), True),
    ("inscribed radius", "radii", ("inscribed_ball", "radius"), True),
    ("icr half-width", "icr", ("icr", "half_width"), False),
)
#: Metric fields of a candidate (the same rules).
CANDIDATE_CHECKS: tuple[tuple[str, str, tuple[str, ...], bool], ...] = (
    ("icr best half-width", "icr", ("icr", "best_piece", "half_width"), False),
    ("icr stable-ball half-width", "icr", ("icr", "stable_ball", "half_width"), False),
)
#: Metric fields of the stable piece, compared with the golden piece THEIRS chose.
STABLE_CHECKS: tuple[tuple[str, str, tuple[str, ...], bool], ...] = (
    ("stable radius", "radii", ("radius",), True),
    ("stable volume", "volumes", ("volume",), True),
)
#: Metric fields of the best candidate.
BEST_CHECKS: tuple[tuple[str, str, tuple[str, ...], bool], ...] = (
    ("best radius", "radii", ("radius",), True),
)


def _fields(res, tol, lab, table, gd, td, where, piece=None) -> None:
    """The rows of one check table: each golden value against THEIRS."""
    for what, kind, path, required in table:
        g, t = _get(gd, path), _get(td, path)
        if g is None:
            continue
        if t is None:
            if required:
                res.fail(lab, what, g, "none given", piece=piece)
        elif not _scalar_close(res, tol, kind, t, g, where):
            res.fail(lab, what, g, t, piece=piece)


# ------------------------------------------------------------------------------ the centre


def _at_least(A, B, n2) -> bool:
    """A >= B * sqrt(n2) for n2 > 0, exactly: with the exact square root when n2 is rational
    (Radical's certified comparison), else by squaring."""
    if isinstance(n2, Fraction):
        return A >= B * sqrt(n2)
    if B <= 0:
        return A >= 0 or A * A <= B * B * n2
    return A >= 0 and A * A >= B * B * n2


def _rational(v):
    """v as a Fraction when it is rational (a Radical with no square root), else v."""
    if isinstance(v, (int, Fraction)):
        return Fraction(v)
    return v.as_fraction() if v.is_rational() else v


def _optimal_centre(res: FileResult, tol: Tolerance, x, gpiece: dict, radius, where: str) -> bool:
    """x is *an* optimal centre of the golden piece: at distance >= radius - tol from each facet
    (normal . l + offset >= 0, normals not unit), and on each implicit equality within tol."""
    if not isinstance(x, list) or len(x) != len(gpiece["inscribed_ball"]["center"]):
        return False
    need = radius - tol.bound(radius)
    shortfall = 0.0
    ok = True
    for h in gpiece["inequalities"]:
        n2 = _rational(sum(c * c for c in h["normal"]))
        A = sum((c * xi for c, xi in zip(h["normal"], x)), h["offset"])
        if not _at_least(A, need, n2):
            ok = False
        # the reported shortfall radius - distance, exact before it is rounded (a float
        # distance would show rounding noise for the canonical centre itself)
        gap = (radius - A / sqrt(n2)) if isinstance(n2, Fraction) else (
            float(radius) - float(A) / math.sqrt(float(n2)))
        shortfall = max(shortfall, float(gap))
    for h in gpiece.get("equalities", []):
        n2 = _rational(sum(c * c for c in h["normal"]))
        A = sum((c * xi for c, xi in zip(h["normal"], x)), h["offset"])
        bound = tol.bound(radius)
        if not (_at_least(A, -bound, n2) and _at_least(-A, -bound, n2)):
            ok = False
    res.errors["centres"].record(max(shortfall, 0.0), float(radius), where)
    res.checks += 1
    return ok


def _canonical(res: FileResult, x, g, where: str) -> None:
    """Distance of THEIR centre from the canonical one: for reference only."""
    if isinstance(x, list) and len(x) == len(g):
        res.errors["canonical centres"].record(float(max(abs(a - b) for a, b in zip(x, g))),
                                            float(_scale(g)), where)


# ------------------------------------------------------------------------------ candidates


def _name(key) -> str:
    q, r, side = key
    return piece_name(side, q, r)


def _key(p: dict):
    return (p.get("q"), p.get("r"), p.get("side"))


def _label_map(res, tol, lab, gh: list, th: list, where: str) -> dict | None:
    """golden hyperplane label -> THEIR label, matching the two lists as sets: float costs
    propose the pairing, and each pair is then checked exactly (a pair outside the tolerance is
    a failure, but the pairing still names the pieces). None when the numbers differ."""
    if not isinstance(th, list) or len(th) != len(gh):
        res.fail(lab, "hyperplanes", plural(len(gh), "hyperplane"),
                 plural(len(th), "hyperplane") if isinstance(th, list) else "no hyperplanes")
        return None
    G = np.array([[float(v) for v in h["normal"]] + [float(h["offset"])] for h in gh])
    T = np.array([[float(v) for v in h["normal"]] + [float(h["offset"])] for h in th])
    if G.shape != T.shape:
        res.fail(lab, "hyperplanes", f"normals of {G.shape[1] - 1} coordinates",
                 f"normals of {T.shape[1] - 1 if T.ndim == 2 else 'other'} coordinates")
        return None
    rows, cols = linear_sum_assignment(np.max(np.abs(G[:, None, :] - T[None, :, :]), axis=2))
    out = {}
    for i, j in zip(rows, cols):
        g, t = gh[i], th[j]
        w = f"{where} P{g['label']}"
        good = _vector_close(res, tol, "normals", t["normal"], g["normal"], w)
        good = _scalar_close(res, tol, "offsets", t["offset"], g["offset"], w) and good
        if not good:
            res.fail(lab, "hyperplane", f"P{g['label']}: normal {_point(g['normal'])}, offset "
                     f"{float(g['offset']):.12g}", f"their P{t['label']}: normal "
                     f"{_point(t['normal'])}, offset {float(t['offset']):.12g}")
        out[g["label"]] = t["label"]
    return out


def _mapped(key, m: dict):
    """A golden piece key (q, r, side) in THEIR labels (V^1_qr = V^2_rq)."""
    q, r, side = key
    q2, r2 = m[q], m[r]
    return (q2, r2, side) if q2 < r2 else (r2, q2, 3 - side)


def _vertices(res, tol, lab, gp, tp, where) -> None:
    gv, tv = gp["vertices"], tp["vertices"]
    name = _name(_key(gp))
    if not isinstance(tv, list) or len(tv) != len(gv):
        res.fail(lab, "vertex count", len(gv), len(tv) if isinstance(tv, list) else "none",
                 piece=name)
        return
    if not gv:
        return
    try:
        G = np.array([[float(c) for c in v] for v in gv])
        T = np.array([[float(c) for c in v] for v in tv])
        rows, cols = linear_sum_assignment(np.max(np.abs(G[:, None, :] - T[None, :, :]), axis=2))
    except (TypeError, ValueError):
        res.fail(lab, "vertices", "points of the piece's dimension", "malformed", piece=name)
        return
    for i, j in zip(rows, cols):
        if not _vector_close(res, tol, "vertices", tv[j], gv[i], where):
            res.fail(lab, "vertex", _point(gv[i]), _point(tv[j]), piece=name)


def _point(v) -> str:
    return "(" + ", ".join(f"{float(c):.12g}" for c in v) + ")"


def _leaves_out(theirs_doc: dict, level: str) -> bool:
    """THEIRS says (``detail``) that it leaves this level of detail out."""
    order = {"summary": 0, "pieces": 1, "full": 2}
    return order[theirs_doc.get("detail", "full")] < order[level]


def _class(p: dict, n: int) -> str:
    if p.get("empty"):
        return "empty"
    return "full-dimensional" if p.get("dimension") == n else "lower-dimensional"


def _piece(res, tol, lab, gp, tp, n, theirs_doc, where) -> None:
    name = _name(_key(gp))
    gc, tc = _class(gp, n), _class(tp, n)
    if gc != tc:
        res.fail(lab, "piece", gc, tc, piece=name)
        return
    if "full_dimensional" in tp and tp["full_dimensional"] is not (gc == "full-dimensional"):
        res.fail(lab, "full_dimensional", gc == "full-dimensional", tp["full_dimensional"],
                 piece=name)
    if gc == "empty":
        return
    if tp.get("dimension") != gp["dimension"]:
        res.fail(lab, "dimension", gp["dimension"], tp.get("dimension"), piece=name)
        return
    if "vertices" in gp:
        if "vertices" in tp:
            _vertices(res, tol, lab, gp, tp, where)
        elif not _leaves_out(theirs_doc, "full"):
            res.fail(lab, "vertices", plural(len(gp["vertices"]), "vertex", "vertices"),
                     "none given", piece=name)
    _fields(res, tol, lab, PIECE_CHECKS, gp, tp, where, piece=name)
    if "inscribed_ball" in gp:
        x = _get(tp, ("inscribed_ball", "center"))
        if x is None:
            res.fail(lab, "centre", "an optimal centre", "none given", piece=name)
        else:
            _centre(res, tol, lab, gp, x, where, name)


def _centre(res, tol, lab, gp, x, where, name) -> None:
    gball = gp["inscribed_ball"]
    _canonical(res, x, gball["center"], where)
    if "inequalities" not in gp:
        res.notes.append(f"{_text(lab)} {name}: centre not checked (the golden file has no "
                         f"H-representation at its detail level)")
        return
    if not _optimal_centre(res, tol, x, gp, gball["radius"], where):
        res.fail(lab, "centre", f"an optimal centre (canonical: {_point(gball['center'])})",
                 _point(x) if isinstance(x, list) else x, piece=name)


def _pieces(res, tol, lab, gc, tc, m, n, theirs_doc, where) -> dict:
    """Compare the pieces; returns golden key -> golden piece (for the stable check)."""
    gps = {_key(p): p for p in gc.get("pieces") or []}
    if "pieces" not in gc:
        return gps
    if "pieces" not in tc:
        if not _leaves_out(theirs_doc, "pieces"):
            res.fail(lab, "pieces", plural(len(gps), "piece"), "none given")
        return gps
    tps = {}
    for p in tc["pieces"] or []:
        if not isinstance(p, dict):
            raise InputError(f"{res.theirs}: candidate {_text(lab)}: a piece is not an object")
        tps[_key(p)] = p
    seen = set()
    for key, gp in gps.items():
        tk = _mapped(key, m)
        tp = tps.get(tk)
        if tp is None:
            res.fail(lab, "missing piece", _name(key), "none", piece=_name(key))
            continue
        seen.add(tk)
        _piece(res, tol, lab, gp, tp, n, theirs_doc, f"{where} {_name(key)}")
    for tk in sorted(set(tps) - seen, key=str):
        res.fail(lab, "unexpected piece", "none", _name(tk))
    return gps


def _choice(res, tol, lab, what, mine, gold, ties, radius, name_of):
    """THEIR choice (stable piece or best candidate) against the golden one and its recorded
    ties: None when it is the golden choice, the tie (a dict of ``ties``) when it is a recorded
    tie within the tolerance, False (a failure recorded) otherwise. Every recorded tie within
    the tolerance is reported, whichever side they chose."""
    if ties is None:
        ties = []
        if not any(n.startswith("the golden file records no ties") for n in res.notes):
            res.notes.append("the golden file records no ties (schema version 1): only the "
                             "golden choices pass; 'exactgrasp golden' writes version 2")
    close = [t for t in ties if t["radius_gap"] <= tol.bound(radius)]
    if tol.bound(radius) > NEAR_TIE * radius and not _wide_noted(res):
        res.notes.append(f"the tolerance is wider than the ties golden files record (a radius "
                         f"gap up to {float(NEAR_TIE):g} of the radius): a wider near-tie "
                         f"counts as a failure")
    if close:
        res.ties.append({"candidate": None if lab is None else list(lab), "what": what,
                         "golden": name_of(gold),
                         "tied": [name_of(t) for t in close],
                         "gap": float(max(t["radius_gap"] for t in close)),
                         "theirs": name_of(mine)})
    if mine == gold:
        return None
    for t in close:
        if name_of(t) == name_of(mine):
            return t
    res.fail(lab, what, name_of(gold), name_of(mine))
    return False


def _wide_noted(res) -> bool:
    return any(n.startswith("the tolerance is wider") for n in res.notes)


def _stable(res, tol, lab, gc, tc, m, gps, edges, where) -> None:
    gs, ts = gc.get("stable"), tc.get("stable")
    if gs is None or ts is None:
        if (gs is None) != (ts is None):
            res.fail(lab, "stable piece", None if gs is None else _name(_key(gs)),
                     None if ts is None else "given")
        return
    inv = {v: k for k, v in m.items()}
    try:
        tq, tr = inv[ts["q"]], inv[ts["r"]]
    except (KeyError, TypeError):
        res.fail(lab, "stable piece", _name(_key(gs)), f"labels {ts.get('q')}, {ts.get('r')}")
        return
    mine = (tq, tr, ts["side"]) if tq < tr else (tr, tq, 3 - ts["side"])
    gold = _key(gs)
    tied = _choice(res, tol, lab, "stable piece", {"key": mine}, {"key": gold},
                   None if "ties" not in gs else
                   [{"key": _key(t), "radius_gap": t["radius_gap"]} for t in gs["ties"]],
                   gs["radius"], lambda d: _name(d["key"]))
    if tied is False:
        return
    chosen = gps.get(mine)
    ref = gs if tied is None else {
        "radius": gs["radius"] - tied["radius_gap"],
        "volume": None if chosen is None else chosen["volume"]}
    _fields(res, tol, lab, STABLE_CHECKS, ref, ts, where)
    x = ts.get("center")
    if chosen is not None and "inscribed_ball" in chosen and x is not None:
        _centre(res, tol, lab, chosen, x, f"{where} stable", "stable " + _name(mine))
    elif x is None:
        res.fail(lab, "stable centre", "an optimal centre", "none given")
    else:
        res.notes.append(f"{where}: stable centre not checked (the golden file has no pieces)")
    pts = ts.get("contact_points")
    if isinstance(x, list) and isinstance(pts, list):
        _contacts(res, tol, lab, pts, x, edges, where)
    elif "contact_points" in gs:
        res.fail(lab, "contact points", f"{len(gs['contact_points'])} points", "none given")


def _contacts(res, tol, lab, pts, x, edges, where) -> None:
    """Each contact point is r_0i + l_i t_i at THEIR centre's l_i (eq. 9), within tolerance."""
    if len(pts) != len(edges) or len(x) != len(edges):
        res.fail(lab, "contact points", f"{len(edges)} points", f"{len(pts)} points")
        return
    for e, p, li in zip(edges, pts, x):
        start, end, L = e["start"], e["end"], e["length"]
        want = [s + li * (f - s) / L for s, f in zip(start, end)]
        if not _vector_close(res, tol, "contact points", p, want, f"{where} edge {e['label']}"):
            res.fail(lab, "contact point", f"edge {e['label']} at l = {float(li):.12g}: "
                     f"{_point(want)}", _point(p) if isinstance(p, list) else p)


def _candidate(res, tol, gc, tc, gdoc, tdoc) -> None:
    lab = tuple(gc["edges"])
    where = _text(lab)
    if bool(tc.get("graspable")) != bool(gc["graspable"]):
        res.fail(lab, "graspable", gc["graspable"], tc.get("graspable"))
        return
    if not gc["graspable"]:
        return
    gsv, tsv = gc["span_vectors"], tc.get("span_vectors")
    if not isinstance(tsv, list) or len(tsv) != len(gsv):
        res.fail(lab, "span vectors", len(gsv), len(tsv) if isinstance(tsv, list) else "none")
        return
    if "lengths" in tc:
        if not _vector_close(res, tol, "lengths", tc["lengths"], gc["lengths"], where):
            res.fail(lab, "lengths", [str(x) for x in gc["lengths"]], tc["lengths"])
    m = _label_map(res, tol, lab, gc["hyperplanes"], tc.get("hyperplanes"), where)
    if m is None:
        res.notes.append(f"{where}: pieces and stable piece not compared (the numbers of "
                         f"hyperplanes differ)")
        return
    _fields(res, tol, lab, CANDIDATE_CHECKS, gc, tc, where)
    edges = [gdoc["edges"][i - 1] for i in gc["edges"]]
    gps = _pieces(res, tol, lab, gc, tc, m, len(lab), tdoc, where)
    _stable(res, tol, lab, gc, tc, m, gps, edges, where)


def _best(res, tol, gdoc, tdoc) -> None:
    if "best" not in gdoc:
        return
    gb, tb = gdoc["best"], tdoc.get("best")
    if gb is None or tb is None:
        if (gb is None) != (tb is None):
            res.fail(None, "best candidate", None if gb is None else gb["edges"],
                     None if tb is None else tb.get("edges"))
        return

    def name_of(d):
        return f"{_text(d['edges'])} {_name(_key(d))}"

    mine = {"edges": tb.get("edges"), "q": tb.get("q"), "r": tb.get("r"), "side": tb.get("side")}
    # the best's piece is compared as the stable piece of that candidate; here, the candidate
    gold = {k: gb[k] for k in ("edges", "q", "r", "side")}
    tied = _choice(res, tol, None, "best candidate", {"edges": mine["edges"]},
                   {"edges": gold["edges"]},
                   None if "ties" not in gb else
                   [{"edges": t["edges"], "radius_gap": t["radius_gap"]} for t in gb["ties"]],
                   gb["radius"], lambda d: _text(d["edges"]))
    if tied is False:
        return
    ref = gb if tied is None else {"radius": gb["radius"] - tied["radius_gap"]}
    _fields(res, tol, None, BEST_CHECKS, ref, tb, "best")


def _input(res, tol, gdoc, tdoc) -> bool:
    gi, ti = gdoc["input"], tdoc.get("input")
    if not isinstance(ti, dict):
        res.fail(None, "input", "the golden input", "none given")
        return False
    if ti.get("fingers") != gi["fingers"]:
        res.fail(None, "fingers", gi["fingers"], ti.get("fingers"))
        return False
    tv, gv = ti.get("vertices"), gi["vertices"]
    if not isinstance(tv, list) or len(tv) != len(gv) or not all(
            _vector_close(res, tol, "input", t, g, "input vertices") for t, g in zip(tv, gv)):
        res.fail(None, "input vertices", f"{len(gv)} vertices as golden", "other vertices")
        return False
    if not _vector_close(res, tol, "input", ti.get("mu"), gi["mu"], "input mu"):
        res.fail(None, "input mu", [str(x) for x in gi["mu"]], ti.get("mu"))
        return False
    return True


def verify_documents(gdoc: dict, tdoc: dict, tol: Tolerance, *, golden: str = "golden",
                     theirs: str = "theirs") -> FileResult:
    """One golden document (exact, upgraded) against one of THEIRS (read exactly, upgraded).
    A document whose parts are not what the schema says (a number object with other keys, a
    list where a label belongs, a vector of words) is an InputError naming THEIRS, never a
    traceback: only the golden side has been validated as an analysis before."""
    try:
        return _verify_documents(gdoc, tdoc, tol, golden, theirs)
    except (KeyError, TypeError, AttributeError, IndexError, ValueError) as e:
        raise InputError(f"{theirs}: malformed analysis ({type(e).__name__}: {e})") from None


def _verify_documents(gdoc: dict, tdoc: dict, tol: Tolerance, golden: str,
                      theirs: str) -> FileResult:
    res = FileResult(golden, theirs)
    if not _input(res, tol, gdoc, tdoc):
        return res  # another problem: nothing else is comparable
    tcs = {}
    for c in tdoc["candidates"]:
        if not isinstance(c, dict) or not isinstance(c.get("edges"), list):
            raise InputError(f"{theirs}: a candidate without 'edges'")
        tcs[tuple(c["edges"])] = c
    gkeys = set()
    for gc in gdoc["candidates"]:
        key = tuple(gc["edges"])
        gkeys.add(key)
        res.candidates += 1
        res.labels.append(key)
        tc = tcs.get(key)
        if tc is None:
            res.fail(key, "missing candidate", "analysed", "none")
            continue
        try:
            _candidate(res, tol, gc, tc, gdoc, tdoc)
        except (KeyError, TypeError, AttributeError, IndexError, ValueError) as e:
            raise InputError(f"{theirs}: candidate {_text(key)}: malformed ({type(e).__name__}: "
                             f"{e})") from None
    for key in sorted(set(tcs) - gkeys):
        res.fail(key, "unexpected candidate", "none", "analysed")
    if gdoc.get("detail") == "summary":
        res.notes.append("the golden file has no pieces (detail summary): pieces not compared")
    _best(res, tol, gdoc, tdoc)
    return res


# ------------------------------------------------------------------------------ files


def _pairs(golden, theirs) -> list[tuple[Path, Path | None]]:
    g, t = Path(golden), Path(theirs)
    if g.is_dir():
        if not t.is_dir():
            raise InputError(f"{theirs}: GOLDEN is a directory, so THEIRS must be one too")
        from exactgrasp.outputs.cluster import MANIFEST

        # a corpus directory (exactgrasp corpus, golden --scheduler) holds its run record too
        files = sorted(p for p in g.glob("*.json") if p.name != MANIFEST)
        if not files:
            raise InputError(f"{golden}: no .json file in the directory")
        return [(p, t / p.name if (t / p.name).exists() else None) for p in files]
    if str(golden) != "-" and not g.exists():
        raise InputError(f"{golden}: no such file")
    if t.is_dir():
        return [(g, t / g.name if (t / g.name).exists() else None)]
    return [(g, t)]


def parse_tolerance(rtol: str | None, atol: str | None) -> Tolerance:
    """--rtol / --atol as exact non-negative rationals (decimal text: "1e-9" is 1/10^9)."""
    out = []
    for opt, text, default in (("--rtol", rtol, DEFAULT_RTOL), ("--atol", atol, DEFAULT_ATOL)):
        v = exact(default if text is None else text, opt)
        if v < 0:
            raise InputError(f"{opt}: {text} is negative")
        out.append(v)
    return Tolerance(*out)


def verify_paths(golden, theirs, tol: Tolerance, *, limit: int | None = None,
                 progress: Callable[[FileResult], None] | None = None) -> Verification:
    """Every golden file (a file, or the .json files of a directory) against THEIR file of the
    same name; a missing file of THEIRS is a failure of that golden file."""
    results = []
    many = Path(golden).is_dir()
    for g, t in _pairs(golden, theirs):
        if t is None:
            res = FileResult(str(g), str(Path(theirs) / g.name))
            res.fail(None, "missing file", g.name, "none")
        else:
            gdoc = read_golden(g, limit)  # a bad golden file stops the run (exit 2)
            try:
                tdoc = read_theirs(t, limit)
                res = verify_documents(gdoc, tdoc, tol, golden=str(g), theirs=source_name(t))
            except InputError as e:
                if not many:
                    raise  # one file: its error is the answer (exit 2, one line)
                # in a directory a file of THEIRS that cannot be read fails alone, as a missing
                # one does, and the others are still verified
                res = FileResult(str(g), source_name(t))
                res.fail(None, "unreadable file", "an analysis", str(e))
        results.append(res)
        if progress is not None:
            progress(res)
    return Verification(tol, results)

"""``exactgrasp verify GOLDEN THEIRS``: another implementation's results against golden files.

THEIRS is an analysis document (schema ``exactgrasp.analysis/1`` or ``/2``) whose numbers are
plain JSON numbers, ``{"float": x}`` objects or ``{"exact": ..., "float": ...}`` objects; GOLDEN
is an exactgrasp analysis (``exactgrasp golden`` / ``analyze --format json``). Every number of
THEIRS is read exactly from its decimal text, and every comparison below is decided exactly
(Fractions against the golden Radicals): the tolerance is the only slack, and rounding in the
checker never moves a verdict. A float only *proposes* which vertex of THEIRS to pair with
which golden vertex; the exact test then accepts or rejects each pair.

Rules (docs/design.md, "exactgrasp verify"):

* combinatorial answers must match exactly: the candidates and which are graspable (a JSON
  boolean), the number of span vectors, the hyperplanes as a set (matched up to order and
  sign; the matching renames the piece labels q, r of THEIRS, V^1_qr being V^2_rq; a plane of
  THEIRS that is a golden one negated is one failure, and the differences it causes in the
  pieces bounded by it are counted, not listed), each piece empty / lower-dimensional /
  full-dimensional, its dimension and number of vertices, the stable piece (q, r, side), the
  best candidate and its piece, the epsilon's status; a candidate or piece listed twice fails;
* a metric value x against the exact g passes when |x - g| <= atol + rtol * |g| (for a vector,
  per coordinate, |g| the largest coordinate of g); the largest error per kind is reported.
  The edges table, lengths, cone edges, hyperplanes, vertices (as a set), volumes, radii, the
  independent contact regions' half-widths, epsilon^2 and the torque scale so; span vectors' k
  and the pieces' facets (``inequalities``) up to a positive factor, ``equalities`` up to any
  nonzero factor (the same test after scaling THEIRS onto the golden vector);
* a centre passes when it is *an* optimal centre: at distance >= r - tol from every facet of the
  golden piece (its irredundant H-representation), r the golden radius; the canonical centre is
  reported beside it (kind ``canonical centres``, for reference, never required); a contact
  point passes when it is r_0i + l_i t_i of THEIR centre's l_i, within the tolerance; an
  epsilon that differs from the golden one (at the canonical centre) passes when it is, within
  the tolerance, the exact epsilon at THEIR centre (core.epsilon evaluates it);
* where the golden stable piece (best candidate) has recorded ties (``stable.ties``,
  ``best.ties``) whose radius gap is within the tolerance, either choice passes and the report
  says "tie"; THEIR own ``ties`` are compared as a set, seen from THEIR choice.

Which fields are compared is the tables PIECE_CHECKS, CANDIDATE_CHECKS, STABLE_CHECKS and
BEST_CHECKS and the checks named in CHECKED; IGNORED lists, with the reason, the fields of the
schema verify does not compare (a test walks schemas/analysis-2.json: every field is in one
of them). A field the golden file has and THEIRS lacks fails, unless THEIRS' ``detail`` leaves
that level out or its ``omitted`` list names the field (OMITTABLE; the report prints the
list). Fields the schema does not know pass through (additive fields of later versions).
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from exactgrasp.outputs.compare import ErrorStat
from exactgrasp.errors import InputError
from exactgrasp.outputs.expression import parse_exact
from exactgrasp.outputs.inputs import STDIN, read_source, source_name
from exactgrasp.core.epsilon import centroid, grasp_wrenches, hull_epsilon
from exactgrasp.core.friction import cone_columns
from exactgrasp.core.limits import Limits
from exactgrasp.core.numbers import MAX_DIGITS, Radical, exact, sqrt
from exactgrasp.core.polygon import make_polygon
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
KINDS = ("input", "edges", "lengths", "cone edges", "span vectors", "normals", "offsets",
         "vertices", "facets", "volumes", "radii", "centres", "contact points", "icr", "epsilon",
         "canonical centres")
#: Kinds reported for reference only (never a failure).
REFERENCE = ("canonical centres",)


@dataclass(frozen=True)
class Tolerance:
    """The tolerance of metric values: x passes against g when |x - g| <= atol + rtol * |g|
    (exact rationals).

    ``rtol`` is the relative tolerance (``--rtol``, default 1e-9) and ``atol`` the absolute
    one (``--atol``, default 1e-12), both Fractions.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp.outputs.verify import Tolerance
        >>> tol = Tolerance(Fraction(1, 10**9), Fraction(1, 10**12))
        >>> tol.bound(2), tol.close(Fraction(2357, 10000), sqrt(2) / 6)
        (Fraction(2001, 1000000000000), False)
    """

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
    """One golden file against one file of THEIRS: failures, ties, notes and errors per kind.

    ``golden`` and ``theirs`` are the two files' names; ``failures`` holds one dict per failed
    check (``candidate``, ``what``, ``piece`` where there is one, ``expected``, ``got``),
    ``ties`` the choices that pass because the golden file records a tie within the
    tolerance, ``notes`` the remarks the report prints, ``errors`` the largest error per kind
    (KINDS); ``candidates`` counts the golden candidates and ``checks`` the comparisons made.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.verify import FileResult
        >>> res = FileResult("golden/square.json", "theirs/square.json")
        >>> _ = res.fail((1, 3), "stable radius", Fraction(1, 4), Fraction(1, 5))
        >>> res.passed, res.failures[0]["candidate"], res.failures[0]["what"]
        (False, [1, 3], 'stable radius')
    """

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
    #: THEIR ``omitted`` list (OMITTABLE words)
    omitted: list[str] = field(default_factory=list)
    #: per candidate (golden edge labels): golden hyperplane label -> THEIR label
    maps: dict = field(default_factory=dict)
    #: per candidate: epsilon^2 at THEIR stable centre, where it was evaluated exactly
    epsilon_at_theirs: dict = field(default_factory=dict)
    #: the golden polygon (for epsilon at THEIR points), made when first needed
    polygon: object = None
    #: differences that follow from a plane THEIRS negated (counted, not listed)
    consequences: int = 0

    @property
    def passed(self) -> bool:
        return not self.failures

    def fail(self, cand, what: str, expected, got, piece: str | None = None) -> dict:
        d = {"candidate": None if cand is None else list(cand), "what": what}
        if piece is not None:
            d["piece"] = piece
        d["expected"], d["got"] = _texts(expected, got)
        self.failures.append(d)
        return d

    def done(self) -> None:
        """(A comparison into this result is complete: nothing to count, see _Scratch.)"""

    def omits(self, word: str | None) -> bool:
        """THEIRS declares (``omitted``) that it does not compute this field."""
        return word is not None and word in self.omitted


@dataclass
class Verification:
    """The result of ``exactgrasp verify``: the tolerance and one FileResult per golden file.

    ``tolerance`` is the :class:`Tolerance` of the run, ``files`` one :class:`FileResult` per
    golden file in the order verified; ``passed``: no file has a failure.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.verify import FileResult, Tolerance, Verification
        >>> tol = Tolerance(Fraction(1, 10**9), Fraction(1, 10**12))
        >>> Verification(tol, [FileResult("g.json", "t.json")]).passed  # nothing failed
        True
    """

    tolerance: Tolerance
    files: list[FileResult]

    @property
    def passed(self) -> bool:
        return all(f.passed for f in self.files)


class Vec(tuple):
    """A vector of numbers in a report: its coordinates, each to 17 significant digits."""


class Parts(tuple):
    """A report text of several parts (strings and values); the golden and THEIR texts are
    formatted side by side, so the digits where a number of THEIRS departs are marked."""


def _is_value(x) -> bool:
    return isinstance(x, (int, Fraction, Radical)) and not isinstance(x, bool)


def _digits(x) -> str:
    return f"{float(x):.17g}"


def _mark(a: str, b: str) -> tuple[str, str]:
    """Two decimal texts with the first differing digit onwards in brackets."""
    i = next((k for k, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
    if a == b:
        return a, b
    return a[:i] + "[" + a[i:] + "]", b[:i] + "[" + b[i:] + "]"


def _with_exact(x, digits: str) -> str:
    """An exact value (golden, or given exactly by THEIRS) as its exact form ~ its digits."""
    if isinstance(x, Fraction) and x.denominator != 1 or isinstance(x, Radical) \
            and str(x) != digits:
        return f"{x} ~ {digits}"
    return digits


def _pair(e, g, golden_exact: bool = True) -> tuple[str, str]:
    """One golden part and THEIR part, as texts."""
    if _is_value(e) and _is_value(g) and not (type(e) is int and type(g) is int):
        de, dg = _mark(_digits(e), _digits(g))
        return (_with_exact(e, de) if golden_exact else de,
                _with_exact(g, dg) if isinstance(g, Radical) else dg)
    if isinstance(e, Vec) and isinstance(g, Vec) and len(e) == len(g) and all(
            _is_value(x) for x in e + g):
        marked = [_mark(_digits(x), _digits(y)) for x, y in zip(e, g)]
        return ("(" + ", ".join(m[0] for m in marked) + ")",
                "(" + ", ".join(m[1] for m in marked) + ")")
    return _text(e, golden=True), _text(g)


def _texts(expected, got) -> tuple[str, str]:
    """The expected and got texts of a failure."""
    E = expected if isinstance(expected, Parts) else Parts([expected])
    G = got if isinstance(got, Parts) else Parts([got])
    if len(E) != len(G):
        return "".join(_text(x, golden=True) for x in E), "".join(_text(x) for x in G)
    pairs = [(x, y) if isinstance(x, str) and isinstance(y, str) else _pair(x, y)
             for x, y in zip(E, G)]
    return "".join(p[0] for p in pairs), "".join(p[1] for p in pairs)


def _text(v, golden: bool = False) -> str:
    """A value in a report: labels 1-2-4; THEIR numbers (Fractions read from decimal text) to
    17 significant digits; exact values (golden, or given exactly) with their exact form."""
    if v is None:
        return "none"
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, Vec):
        return "(" + ", ".join(_text(x) for x in v) + ")"
    if isinstance(v, (list, tuple)) and v and all(isinstance(x, int) and not isinstance(x, bool)
                                                  for x in v):
        return "-".join(str(x) for x in v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_text(x, golden) for x in v) + "]"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, (Fraction, Radical)):
        d = _digits(v)
        return _with_exact(v, d) if golden or isinstance(v, Radical) else d
    if isinstance(v, dict):
        return "an object"
    return json.dumps(v) if isinstance(v, float) else str(v)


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


#: The words THEIRS may list in ``omitted``: each names a field THEIRS does not compute,
#: wherever it appears; verify then neither compares it nor fails on its absence, and the
#: report prints the list. Nothing else may be listed.
OMITTABLE: dict[str, str] = {
    "lengths": "candidate `lengths` (the box lengths L_i)",
    "cone_edges": "candidate `cone_edges` (the unit friction-cone edges e_ic)",
    "span_vectors": "candidate `span_vectors` (their `k`; their number when they are given)",
    "hyperplanes": "candidate `hyperplanes` (THEIR piece labels are then taken as the golden "
                   "ones)",
    "inequalities": "piece `inequalities` and `equalities` (the H-representation)",
    "vertices": "piece `vertices`",
    "centres": "piece `inscribed_ball.center` and `stable.center` (radius still compared)",
    "contact_points": "`stable.contact_points`",
    "icr": "every `icr` field (piece, candidate, best)",
    "epsilon": "every `epsilon` / `epsilon_best` field",
    "gfpr_ball": "candidate `gfpr_ball`",
    "ties": "`stable.ties`, `best.ties`",
}

#: Fields of THEIRS that hold one number, and fields that hold a list of numbers (a point,
#: a vector) or a list of points: checked when read, so a malformed number is named by its
#: JSON path rather than met later in arithmetic.
_SCALARS = frozenset({"length", "offset", "volume", "radius", "half_width", "epsilon2",
                      "torque_scale", "radius_gap", "icr_half_width", "from", "to",
                      "radius_lower", "radius_upper"})
_VECTORS = frozenset({"start", "end", "e", "k", "normal", "center", "lengths", "mu",
                      "from_point", "to_point", "bounds", "gap_bounds"})
_POINT_LISTS = frozenset({"vertices", "contact_points"})


def _path_text(path: tuple) -> str:
    """A JSON path as candidates[3].stable.radius."""
    out = ""
    for k in path:
        out += f"[{k}]" if isinstance(k, int) else (f".{k}" if out else str(k))
    return out or "the document"


def _not_number(o) -> str:
    if isinstance(o, dict):
        shown = "{}" if not o else "{" + ", ".join(f'"{k}"' for k in list(o)[:3]) + "}"
        return f'{shown} has neither "exact" nor "float"' if not set(o) & {"exact", "float"} \
            else f"{shown}: a number object has only \"exact\" and \"float\""
    if isinstance(o, list):
        return "a list where a number belongs"
    if isinstance(o, str) and not isinstance(o, _Decimal):
        return f"the string {json.dumps(o[:40])} (write the number itself, or {{\"exact\": ...}})"
    return f"{json.dumps(o) if o is None or isinstance(o, bool) else str(o)[:40]}"


def _number(o, name: str, path: tuple):
    """The exact value of a number of THEIRS: a JSON number, {"float": x}, {"exact": text} or
    {"exact": text, "float": x} (the exact text is used when given)."""
    where = _path_text(path)
    if isinstance(o, dict) and _is_number(o):
        if "exact" in o:
            try:
                return parse_exact(o["exact"])
            except ValueError as e:
                raise InputError(f"{name}: {where}: {e}") from None
        o = o["float"]
    if isinstance(o, bool) or not isinstance(o, (int, _Decimal)):
        raise InputError(f"{name}: {where}: not a number ({_not_number(o)})")
    if isinstance(o, int):
        return o  # at most MAX_DIGITS digits (_loads)
    return exact(str(o), f"{name}: {where}", limits=THEIR_NUMBERS)


def _is_number(o) -> bool:
    return isinstance(o, dict) and bool(o) and set(o) <= {"exact", "float"}


def _exactify(o, name: str, path: tuple = (), cache: dict | None = None):
    """THEIRS with every number object and decimal read exactly (integers stay ints: labels).
    ``cache``: values by text (the same number recurs across pieces). A field that holds
    numbers (_SCALARS, _VECTORS, _POINT_LISTS) holding something else is an InputError naming
    its JSON path."""
    cache = {} if cache is None else cache
    if _is_number(o) or isinstance(o, _Decimal):
        key = o.get("exact", o.get("float")) if isinstance(o, dict) else o
        key = (type(key), key) if isinstance(key, str) else None
        if key is None:
            return _number(o, name, path)
        if key not in cache:
            cache[key] = _number(o, name, path)
        return cache[key]
    if isinstance(o, dict):
        return {k: _field(v, k, name, path + (k,), cache, o) for k, v in o.items()}
    if isinstance(o, list):
        return [_exactify(v, name, path + (i,), cache) for i, v in enumerate(o)]
    return o


def _plain(x) -> bool:
    """A number of THEIRS before it is read: a JSON number or a number object."""
    return _is_number(x) or (isinstance(x, (int, _Decimal)) and not isinstance(x, bool))


def _field(v, key, name, path, cache, parent: dict):
    """One field of an object of THEIRS, read by what its key says it holds (null stands for
    absent: the checks name it)."""
    if v is None:
        return v
    if key in _SCALARS or (key == "epsilon" and "status" in parent):
        if not _plain(v):
            raise InputError(f"{name}: {_path_text(path)}: not a number ({_not_number(v)})")
    elif key in _VECTORS or key in _POINT_LISTS:
        if not isinstance(v, list):
            raise InputError(f"{name}: {_path_text(path)}: not a list of numbers "
                             f"({'an object' if isinstance(v, dict) else _not_number(v)})")
        for i, x in enumerate(v):
            if key in _POINT_LISTS and not isinstance(x, list):
                raise InputError(f"{name}: {_path_text(path + (i,))}: not a point (a list of "
                                 f"numbers)")
            for j, y in enumerate(x if key in _POINT_LISTS else [x]):
                if not _plain(y):
                    at = path + ((i, j) if key in _POINT_LISTS else (i,))
                    raise InputError(f"{name}: {_path_text(at)}: not a number ({_not_number(y)})")
    return _exactify(v, name, path, cache)


def _omitted(doc, name: str) -> list[str]:
    """THEIR ``omitted`` list, checked against OMITTABLE."""
    words = doc.get("omitted", [])
    if not isinstance(words, list):
        raise InputError(f"{name}: omitted: not a list of words (one of {', '.join(OMITTABLE)})")
    for i, w in enumerate(words):
        if w not in OMITTABLE:
            raise InputError(f"{name}: omitted[{i}]: {json.dumps(w)[:40]} is not one of "
                             f"{', '.join(OMITTABLE)}")
    return words


#: The schema names THEIRS may carry: an analysis (as exactgrasp writes it) or the
#: implementation schema of a float implementation's file (``analyze --engine float``).
THEIR_SCHEMAS = SCHEMAS + (IMPLEMENTATION_SCHEMA,)


def _check_schema(doc, name: str) -> None:
    if not isinstance(doc, dict) or doc.get("schema") not in THEIR_SCHEMAS:
        raise InputError(f"{name}: not an analysis document (its 'schema' must be one of "
                         f"{', '.join(THEIR_SCHEMAS)})")
    if doc["schema"] == IMPLEMENTATION_SCHEMA:
        doc["schema"] = SCHEMAS[-1]  # the same fields as analysis/2, numbers in any form
    if not isinstance(doc.get("candidates"), list):
        raise InputError(f"{name}: 'candidates' must be a list")


def read_theirs(path, limit: int | None = None) -> dict:
    """THEIRS: an analysis document of plain numbers or number objects, read exactly.

    Every number is read exactly from its decimal text (``0.1`` is 1/10): a plain JSON number,
    ``{"float": x}`` or ``{"exact": s, "float": x}`` (then ``s``). A version-1 document is
    upgraded (:func:`~exactgrasp.outputs.schema.upgrade`).

    Args:
        path: the file's name (``-``: standard input).
        limit: the largest size read, in bytes (default MAX_FILE_BYTES).

    Returns:
        The document as nested dicts and lists, numbers as Fractions or Radicals.

    Raises:
        InputError: the file cannot be read, is too large, is not JSON, not an analysis
            document, or a number is not a number; the message names the file and the place.

    Example:
        >>> import os, tempfile
        >>> from exactgrasp.outputs.verify import read_theirs
        >>> path = os.path.join(tempfile.mkdtemp(), "theirs.json")
        >>> with open(path, "w") as f:
        ...     _ = f.write('{"schema": "exactgrasp.analysis/2", "candidates": [], "r": '
        ...                 '[0.5, {"float": 0.1}, {"exact": "sqrt(8)", "float": 2.83}]}')
        >>> read_theirs(path)["r"]
        [Fraction(1, 2), Fraction(1, 10), Radical('2*sqrt(2)')]
    """
    name = source_name(path)
    doc = _loads(read_source(path, limit or MAX_FILE_BYTES), name)
    _check_schema(doc, name)
    _omitted(doc, name)
    try:
        return upgrade(_exactify(doc, name))
    except (KeyError, TypeError, AttributeError) as e:
        raise InputError(f"{name}: malformed analysis ({type(e).__name__}: {e})") from None


def read_golden(path, limit: int | None = None) -> dict:
    """A golden file (every number {"exact", "float"}), read exactly (schema.parse_analysis).

    Args:
        path: the file's name (``-``: standard input).
        limit: the largest size read, in bytes (default MAX_FILE_BYTES).

    Returns:
        The document (upgraded to version 2), every number a Fraction or a Radical.

    Raises:
        InputError: the file cannot be read, is not UTF-8 or not an analysis, or a number has
            no exact value (a file of THEIRS given as GOLDEN); the message names the file.

    Example:
        >>> import os, tempfile
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.report import analysis_json
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> golden = os.path.join(tempfile.mkdtemp(), "square.json")
        >>> with open(golden, "w") as f:
        ...     _ = f.write(analysis_json(analyze(square, friction_coefficients("1/3", 4), 2)))
        >>> from exactgrasp.outputs.verify import read_golden
        >>> read_golden(golden)["candidates"][1]["stable"]["radius"]
        Radical('sqrt(2)/6')
    """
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


#: Metric fields of a piece: (name in reports, kind, path in the piece, OMITTABLE word or
#: None). Compared where the golden piece has them; a field missing from THEIRS is a failure
#: unless THEIRS' detail level leaves it out or THEIRS lists the word in ``omitted`` (a feature
#: their planner does not have, such as the independent contact regions).
Row = tuple[str, str, tuple[str, ...], "str | None"]
PIECE_CHECKS: tuple[Row, ...] = (
    ("volume", "volumes", ("volume",), None),
    ("inscribed radius", "radii", ("inscribed_ball", "radius"), None),
    ("icr half-width", "icr", ("icr", "half_width"), "icr"),
)
#: Metric fields of a candidate (the same rules).
CANDIDATE_CHECKS: tuple[Row, ...] = (
    ("icr best half-width", "icr", ("icr", "best_piece", "half_width"), "icr"),
    ("icr stable-ball half-width", "icr", ("icr", "stable_ball", "half_width"), "icr"),
    ("icr gfpr half-width", "icr", ("icr", "gfpr", "half_width"), "icr"),
)
#: Metric fields of the stable piece, compared with the golden piece THEIRS chose.
STABLE_CHECKS: tuple[Row, ...] = (
    ("stable radius", "radii", ("radius",), None),
    ("stable volume", "volumes", ("volume",), None),
)
#: Metric fields of the best candidate.
BEST_CHECKS: tuple[Row, ...] = (
    ("best radius", "radii", ("radius",), None),
    ("best icr half-width", "icr", ("icr_half_width",), "icr"),
)


def _epsilon_fields(at: str) -> tuple[dict, dict]:
    """The fields of an epsilon object at ``at``: (checked, ignored with the reason)."""
    return ({at: "_epsilon: the torque scale first, then status and epsilon2 at the golden "
                 "point or at THEIR point",
             f"{at}.status": "_epsilon (exactly)", f"{at}.epsilon2": "_epsilon (tolerance)",
             f"{at}.torque_scale": "_epsilon (tolerance)",
             f"{at}.epsilon": "_epsilon (tolerance, when THEIRS gives it)"},
            {f"{at}.expression": "epsilon exactly as text: epsilon2 carries the value",
             f"{at}.bounds": "certified decimal bounds of the golden epsilon: epsilon2 carries "
                             "the value",
             f"{at}.facet": "which facet of the wrench hull is nearest is not unique when "
                            "several are equally near; epsilon2 is",
             f"{at}.facets": "the number of hull facets depends on how coplanar wrenches are "
                             "triangulated, not on the grasp"})


#: Every field of schemas/analysis-2.json (dotted, [] for list items) that verify compares,
#: with the check that does (tests/test_verify_planted.py walks the schema: a field must be
#: here or under an entry of IGNORED).
CHECKED: dict[str, str] = {
    "schema": "read_theirs (an analysis or implementation schema name)",
    "detail": "_leaves_out (what THEIRS may leave out)",
    "input": "_input", "input.vertices": "_input", "input.mu": "_input",
    "input.fingers": "_input (exactly)",
    "edges": "_edges", "edges[].label": "_edges (exactly)", "edges[].start": "_edges",
    "edges[].end": "_edges", "edges[].length": "_edges",
    "candidates": "_verify_documents (as a set; a candidate listed twice fails)",
    "candidates[].edges": "_verify_documents (the candidate's key)",
    "candidates[].graspable": "_graspable (a JSON boolean, exactly)",
    "candidates[].lengths": "_lengths",
    "candidates[].cone_edges": "_cone_edges", "candidates[].cone_edges[].name": "_cone_edges",
    "candidates[].cone_edges[].e": "_cone_edges",
    "candidates[].span_vectors": "_span_vectors (their number, then as a set)",
    "candidates[].span_vectors[].k": "_span_vectors (up to a positive factor)",
    "candidates[].hyperplanes": "_label_map (as a set, up to sign: a negated plane is named)",
    "candidates[].hyperplanes[].label": "_label_map (renames THEIR pieces)",
    "candidates[].hyperplanes[].normal": "_label_map", "candidates[].hyperplanes[].offset":
        "_label_map",
    "candidates[].pieces": "_pieces (as a set; a piece listed twice fails)",
    "candidates[].pieces[].q": "_pieces (the key, in golden labels)",
    "candidates[].pieces[].r": "_pieces", "candidates[].pieces[].side": "_pieces",
    "candidates[].pieces[].empty": "_piece (the class)",
    "candidates[].pieces[].full_dimensional": "_piece (the class)",
    "candidates[].pieces[].dimension": "_piece (exactly)",
    "candidates[].pieces[].vertices": "_vertices (as a set)",
    "candidates[].pieces[].volume": "PIECE_CHECKS",
    "candidates[].pieces[].inequalities": "_halfspaces (as a set of planes, each up to a "
                                          "positive factor)",
    "candidates[].pieces[].inequalities[].normal": "_halfspaces",
    "candidates[].pieces[].inequalities[].offset": "_halfspaces",
    "candidates[].pieces[].equalities": "_halfspaces (up to any nonzero factor)",
    "candidates[].pieces[].equalities[].normal": "_halfspaces",
    "candidates[].pieces[].equalities[].offset": "_halfspaces",
    "candidates[].pieces[].inscribed_ball": "PIECE_CHECKS and _centre",
    "candidates[].pieces[].inscribed_ball.radius": "PIECE_CHECKS",
    "candidates[].pieces[].inscribed_ball.center": "_centre (an optimal centre)",
    "candidates[].pieces[].icr": "PIECE_CHECKS",
    "candidates[].pieces[].icr.half_width": "PIECE_CHECKS",
    "candidates[].stable": "_stable (the golden piece or a recorded tie)",
    "candidates[].stable.q": "_stable", "candidates[].stable.r": "_stable",
    "candidates[].stable.side": "_stable",
    "candidates[].stable.radius": "STABLE_CHECKS", "candidates[].stable.volume": "STABLE_CHECKS",
    "candidates[].stable.center": "_stable_fields (an optimal centre)",
    "candidates[].stable.contact_points": "_contacts (at THEIR centre)",
    "candidates[].stable.ties": "_ties (as a set, seen from THEIR choice)",
    "candidates[].stable.ties[].q": "_ties", "candidates[].stable.ties[].r": "_ties",
    "candidates[].stable.ties[].side": "_ties", "candidates[].stable.ties[].radius_gap": "_ties",
    "candidates[].gfpr_ball": "_gfpr_ball",
    "candidates[].gfpr_ball.radius_lower": "_gfpr_ball (the two ranges meet)",
    "candidates[].gfpr_ball.radius_upper": "_gfpr_ball (the two ranges meet)",
    "candidates[].icr": "CANDIDATE_CHECKS", "candidates[].icr.best_piece": "_icr_best",
    "candidates[].icr.best_piece.q": "_icr_best (a piece of as large a cube)",
    "candidates[].icr.best_piece.r": "_icr_best", "candidates[].icr.best_piece.side":
        "_icr_best",
    "candidates[].icr.best_piece.volume": "_icr_best",
    "candidates[].icr.best_piece.half_width": "CANDIDATE_CHECKS",
    "candidates[].icr.stable_ball": "CANDIDATE_CHECKS",
    "candidates[].icr.stable_ball.half_width": "CANDIDATE_CHECKS",
    "candidates[].icr.gfpr": "CANDIDATE_CHECKS",
    "candidates[].icr.gfpr.half_width": "CANDIDATE_CHECKS",
    "best": "_best (the golden candidate or a recorded tie)", "best.edges": "_best",
    "best.q": "_best_piece", "best.r": "_best_piece", "best.side": "_best_piece",
    "best.radius": "BEST_CHECKS", "best.icr_half_width": "BEST_CHECKS",
    "best.rank_by": "_best (exactly; absent in THEIRS: ball)",
    "best.epsilon2": "_best_epsilon",
    "best.ties": "_ties (as a set of candidates, seen from THEIR choice)",
    "best.ties[].edges": "_ties", "best.ties[].radius_gap": "_ties",
}
#: Fields verify does not compare, each with the reason; a field under one is not compared
#: either.
#: Why verify leaves certificates alone (their fields are in IGNORED).
_CERTIFICATE = ("the proof of a claim (docs/certificates.md), checked by python -m gfprcheck; "
                "an implementation has none to give")
IGNORED: dict[str, str] = {
    "certificates": _CERTIFICATE,
    "candidates[].certificate": _CERTIFICATE,
    "candidates[].pieces[].certificate": _CERTIFICATE,
    "candidates[].stable.epsilon.certificate": _CERTIFICATE,
    "candidates[].icr.best_piece.epsilon.certificate": _CERTIFICATE,
    "candidates[].span_vectors[].label": "THEIR numbering: span vectors are paired by k",
    "candidates[].span_vectors[].support": "the nonzero coordinates of k, which is compared "
                                           "(a float k may keep a coordinate of 1e-17)",
    "candidates[].pieces[].inequalities[].name": "follows from the planes compared (and "
                                                 "THEIR labels)",
    "candidates[].pieces[].inequalities[].coordinate": "follows from the planes compared",
    "candidates[].pieces[].equalities[].name": "follows from the planes compared",
    "candidates[].pieces[].equalities[].coordinate": "follows from the planes compared",
    "candidates[].pieces[].enumeration": "counts of the paper's enumeration method (analyze "
                                         "--method paper), a property of the method",
    "candidates[].pieces[].icr.center": "a largest cube's centre is not unique; its "
                                        "half-width is compared",
    "candidates[].gfpr_ball.center": "the largest ball of the GFPR need not be unique; its "
                                     "radius is compared",
    "candidates[].gfpr_ball.in_single_piece": "decided at the certified radius bounds, which "
                                              "an implementation meets to its own precision",
    "candidates[].icr.best_piece.center": "a largest cube's centre is not unique (its epsilon "
                                          "is evaluated at THEIR centre when it differs)",
    "candidates[].icr.best_piece.intervals": "follow from the cube's centre and half-width",
    "candidates[].icr.stable_ball.center": "the stable centre, compared there",
    "candidates[].icr.stable_ball.intervals": "follow from the stable centre and half-width",
    "candidates[].icr.gfpr.center": "a largest cube's centre is not unique",
    "candidates[].icr.gfpr.intervals": "follow from the cube's centre and half-width",
    "candidates[].icr.gfpr.in_single_piece": "analyze --true-icr's record of where the cube "
                                             "lies, not a value of the grasp",
    "candidates[].icr.gfpr.piece": "analyze --true-icr's record of where the cube lies",
    "candidates[].icr.gfpr.exceeds_pieces": "analyze --true-icr's record of where the cube lies",
    "candidates[].icr.gfpr.separating": "analyze --true-icr's record of where the cube lies",
    "candidates[].epsilon_best": "analyze --epsilon-search's result is a search's best point "
                                 "(a lower bound, not a defined value): another search finds "
                                 "other points",
    "best.ties[].q": "each tied candidate's stable piece, compared in that candidate",
    "best.ties[].r": "each tied candidate's stable piece, compared in that candidate",
    "best.ties[].side": "each tied candidate's stable piece, compared in that candidate",
}
for _at in ("candidates[].stable.epsilon", "candidates[].icr.best_piece.epsilon"):
    CHECKED.update(_epsilon_fields(_at)[0])
    IGNORED.update(_epsilon_fields(_at)[1])


def _gfpr_ball(res, tol, lab, gc, tc, where) -> None:
    """The largest ball of the whole GFPR (analyze --true-ball): THEIR radius range
    [radius_lower, radius_upper] meets the golden one, widened by the tolerance."""
    g, t = gc.get("gfpr_ball"), tc.get("gfpr_ball")
    if "gfpr_ball" not in gc or res.omits("gfpr_ball"):
        return
    if (g is None) != (t is None) or not isinstance(t, (dict, type(None))):
        res.fail(lab, "gfpr ball", "none" if g is None else "a ball",
                 "none given" if t is None else "a ball" if isinstance(t, dict) else t)
        return
    if g is None:
        return
    lo, hi = t.get("radius_lower"), t.get("radius_upper", t.get("radius_lower"))
    if lo is None:
        res.fail(lab, "gfpr ball radius", g["radius_lower"], "none given")
        return
    res.checks += 1
    bound = tol.bound(g["radius_upper"])
    if lo > g["radius_upper"] + bound or hi < g["radius_lower"] - bound:
        res.fail(lab, "gfpr ball radius", Parts(["[", g["radius_lower"], ", ",
                                                 g["radius_upper"], "]"]),
                 Parts(["[", lo, ", ", hi, "]"]))


def _fields(res, tol, lab, table, gd, td, where, piece=None) -> None:
    """The rows of one check table: each golden value against THEIRS."""
    for what, kind, path, word in table:
        g, t = _get(gd, path), _get(td, path)
        if g is None or res.omits(word):
            continue
        if t is None:
            res.fail(lab, what, g, "none given", piece=piece)
        elif not _scalar_close(res, tol, kind, t, g, where):
            res.fail(lab, what, g, t, piece=piece)


def _parallel(res, tol, kind, t, g, where, positive: bool = True) -> bool:
    """t = c g for some c > 0 (any c != 0 when not ``positive``) within the tolerance, in g's
    scale: |t_i / c - g_i| <= atol + rtol * max|g|, with c = t_p / g_p at g's largest coordinate
    p (a float proposes p), i.e. |t_i g_p - t_p g_i| <= |t_p| (atol + rtol * max|g|), exactly."""
    if not isinstance(t, list) or len(t) != len(g) or not g:
        return False
    p = max(range(len(g)), key=lambda i: abs(float(g[i])))
    gp, tp = g[p], t[p]
    if gp == 0:
        return all(x == 0 for x in t)
    res.checks += 1
    if tp == 0 or (positive and (tp > 0) != (gp > 0)):
        res.errors[kind].record(float(_scale(g)), float(_scale(g)), where)
        return False
    diff = max(abs(x * gp - tp * y) for x, y in zip(t, g))
    scale = _scale(g)
    res.errors[kind].record(float(diff) / abs(float(tp)), float(scale), where)
    return diff <= abs(tp) * tol.bound(scale)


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
    if not isinstance(key, tuple) or len(key) != 3:
        return "a piece of other labels"
    q, r, side = key
    return piece_name(side, q, r)


def _key(p: dict):
    return (p.get("q"), p.get("r"), p.get("side"))


def _their_key(p: dict):
    """THEIR piece key with q < r (V^1_qr = V^2_rq, as THEIRS may name it either way)."""
    q, r, side = _key(p)
    if isinstance(q, int) and isinstance(r, int) and side in (1, 2) and q > r:
        return (r, q, 3 - side)
    return (q, r, side)


def _plane(h, prefix: str = "") -> Parts:
    return Parts([f"{prefix}P{h['label']}: normal ", Vec(h["normal"]), ", offset ", h["offset"]])


def _label_map(res, tol, lab, gh: list, th: list, where: str):
    """golden hyperplane label -> THEIR label, matching the two lists as sets up to sign: float
    costs propose the pairing, and each pair is then checked exactly (a pair outside the
    tolerance is a failure, but the pairing still names the pieces). A plane of THEIRS that is
    a golden one negated (normal and offset) is one failure; its golden label is in the set
    returned beside the map. None when the numbers differ."""
    if not isinstance(th, list) or len(th) != len(gh):
        res.fail(lab, "hyperplanes", plural(len(gh), "hyperplane"),
                 plural(len(th), "hyperplane") if isinstance(th, list) else "none given")
        return None
    G = np.array([[float(v) for v in h["normal"]] + [float(h["offset"])] for h in gh])
    T = np.array([[float(v) for v in h["normal"]] + [float(h["offset"])] for h in th])
    if G.shape != T.shape:
        res.fail(lab, "hyperplanes", f"normals of {G.shape[1] - 1} coordinates",
                 f"normals of {T.shape[1] - 1 if T.ndim == 2 else 'other'} coordinates")
        return None
    same = np.max(np.abs(G[:, None, :] - T[None, :, :]), axis=2)
    opposite = np.max(np.abs(G[:, None, :] + T[None, :, :]), axis=2)
    rows, cols = linear_sum_assignment(np.minimum(same, opposite))
    out, negated = {}, {}
    for i, j in zip(rows, cols):
        g, t = gh[i], th[j]
        w = f"{where} P{g['label']}"
        flip = opposite[i, j] < same[i, j]
        sign = -1 if flip else 1
        good = _vector_close(res, tol, "normals", [sign * x for x in t["normal"]], g["normal"], w)
        good = _scalar_close(res, tol, "offsets", sign * t["offset"], g["offset"], w) and good
        if good and flip:
            negated[g["label"]] = res.fail(
                lab, "hyperplane", _plane(g), f"their P{t['label']}: normal and offset negated; "
                f"sides swapped: V^1 <-> V^2")
        elif not good:
            res.fail(lab, "hyperplane", _plane(g), _plane(t, "their "))
        out[g["label"]] = t["label"]
    return out, negated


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
            res.fail(lab, "vertex", Vec(gv[i]), Vec(tv[j]), piece=name)


def _halfspaces(res, tol, lab, gp, tp, where, name) -> None:
    """The H-representation: ``inequalities`` as a set of planes each up to a positive factor,
    ``equalities`` up to any nonzero factor (a float proposes the pairing, the exact test of
    :func:`_parallel` decides each pair)."""
    for key, positive in (("inequalities", True), ("equalities", False)):
        gh, th = gp.get(key), tp.get(key)
        if gh is None:
            continue
        what = "facet" if positive else "equality"
        if not isinstance(th, list) or len(th) != len(gh):
            res.fail(lab, key, plural(len(gh), what, what.replace("y", "ie") + "s"),
                     "none given" if not isinstance(th, list) else
                     plural(len(th), what, what.replace("y", "ie") + "s"), piece=name)
            continue
        for g, t in _pair_planes(gh, th, positive):
            gv, tv = list(g["normal"]) + [g["offset"]], list(t["normal"]) + [t["offset"]]
            if not _parallel(res, tol, "facets", tv, gv, f"{where} {g.get('name')}", positive):
                res.fail(lab, what, Parts([f"{g.get('name')}: normal ", Vec(g["normal"]),
                                           ", offset ", g["offset"]]),
                         Parts([f"{t.get('name')}: normal ", Vec(t["normal"]), ", offset ",
                                t["offset"]]), piece=name)


def _pair_planes(gh, th, positive: bool):
    """Golden and THEIR half-spaces paired by their float directions (each scaled to length 1;
    both signs for an equality)."""
    if not gh:
        return []

    def unit(h):
        v = np.array([float(x) for x in list(h["normal"]) + [h["offset"]]])
        n = np.linalg.norm(v)
        return v / n if n > 0 else v

    try:
        G, T = np.array([unit(h) for h in gh]), np.array([unit(h) for h in th])
        cost = np.max(np.abs(G[:, None, :] - T[None, :, :]), axis=2)
        if not positive:
            cost = np.minimum(cost, np.max(np.abs(G[:, None, :] + T[None, :, :]), axis=2))
    except (TypeError, ValueError):
        return list(zip(gh, th))  # other dimensions: every pair fails exactly
    rows, cols = linear_sum_assignment(cost)
    return [(gh[i], th[j]) for i, j in zip(rows, cols)]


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
    full = not _leaves_out(theirs_doc, "full")
    if "vertices" in gp and not res.omits("vertices"):
        if "vertices" in tp:
            _vertices(res, tol, lab, gp, tp, where)
        elif full:
            res.fail(lab, "vertices", plural(len(gp["vertices"]), "vertex", "vertices"),
                     "none given", piece=name)
    if "inequalities" in gp and not res.omits("inequalities") and (
            full or "inequalities" in tp):
        _halfspaces(res, tol, lab, gp, tp, where, name)
    _fields(res, tol, lab, PIECE_CHECKS, gp, tp, where, piece=name)
    if "inscribed_ball" in gp and not res.omits("centres"):
        x = _get(tp, ("inscribed_ball", "center"))
        if x is None:
            res.fail(lab, "centre", "an optimal centre", "none given", piece=name)
        else:
            _centre(res, tol, lab, gp, x, where, name)


def _centre(res, tol, lab, gp, x, where, name) -> None:
    gball = gp["inscribed_ball"]
    n = len(gball["center"])
    if not isinstance(x, list) or len(x) != n:
        res.fail(lab, "centre", plural(n, "coordinate"),
                 plural(len(x), "coordinate") if isinstance(x, list) else x, piece=name)
        return
    _canonical(res, x, gball["center"], where)
    if "inequalities" not in gp:
        res.notes.append(f"{_text(lab)} {name}: centre not checked (the golden file has no "
                         f"H-representation at its detail level)")
        return
    if not _optimal_centre(res, tol, x, gp, gball["radius"], where):
        res.fail(lab, "centre", Parts(["an optimal centre (canonical: ", Vec(gball["center"]),
                                       ")"]), Parts(["", Vec(x), ""]), piece=name)


def _listed_once(res, lab, items, key_of, what: str, name_of) -> tuple[dict, set]:
    """THEIR items by key; a key listed more than once is one failure ("listed twice") and is
    left out of the comparison (which copy is meant is unknown)."""
    by, count = {}, {}
    for it in items:
        k = key_of(it)
        by[k] = it
        count[k] = count.get(k, 0) + 1
    for k, c in count.items():
        if c > 1:
            times = "twice" if c == 2 else f"{c} times"
            res.fail(lab if lab is not None else (k if what == "candidate" else None),
                     f"{what} {name_of(k)} listed {times}", "listed once", f"listed {times}")
            del by[k]
    return by, {k for k, c in count.items() if c > 1}


def _pieces(res, tol, lab, gc, tc, m, n, theirs_doc, where, negated=()) -> dict:
    """Compare the pieces; returns golden key -> golden piece (for the stable check). Pieces
    bounded by a plane THEIRS negated are compared apart: their differences are that plane's
    consequences, counted in ``res.consequences``."""
    gps = {_key(p): p for p in gc.get("pieces") or []}
    if "pieces" not in gc:
        return gps
    if "pieces" not in tc:
        if not _leaves_out(theirs_doc, "pieces"):
            res.fail(lab, "pieces", plural(len(gps), "piece"), "none given")
        return gps
    for p in tc["pieces"] or []:
        if not isinstance(p, dict):
            raise InputError(f"{res.theirs}: candidate {_text(lab)}: a piece is not an object")
    tps, twice = _listed_once(res, lab, tc["pieces"] or [], _their_key, "piece", _name)
    seen = set(twice)
    for key, gp in gps.items():
        tk = _mapped(key, m)
        if tk in twice:
            continue
        out = _Scratch(res) if set(key[:2]) & set(negated) else res
        tp = tps.get(tk)
        if tp is None:
            out.fail(lab, "missing piece", _name(key), "none", piece=_name(key))
        else:
            seen.add(tk)
            _piece(out, tol, lab, gp, tp, n, theirs_doc, f"{where} {_name(key)}")
        out.done()
    for tk in sorted(set(tps) - seen, key=str):
        res.fail(lab, "unexpected piece", "none", _name(tk))
    return gps


class _Scratch:
    """A FileResult stand-in whose failures are counted into ``res.consequences`` instead of
    listed (the differences a negated plane causes); its metric errors are not reported."""

    def __init__(self, res: FileResult):
        self.res = res
        self.tmp = FileResult(res.golden, res.theirs, omitted=res.omitted, polygon=res.polygon)

    def __getattr__(self, name):
        return getattr(self.tmp, name)

    def done(self) -> None:
        self.res.consequences += len(self.tmp.failures)
        self.res.checks += self.tmp.checks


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


def _unmapped(tkey, inv: dict):
    """THEIR piece key in golden labels (V^1_qr = V^2_rq), None when a label is not theirs."""
    q, r, side = tkey
    try:
        q2, r2 = inv[q], inv[r]
    except (KeyError, TypeError):
        return None
    return (q2, r2, side) if q2 < r2 else (r2, q2, 3 - side)


def _stable(res, tol, lab, gc, tc, m, gps, edges, where, negated=()):
    """THEIR stable piece against the golden one (or a recorded tie); returns THEIR choice in
    golden labels, or None when it was not accepted."""
    gs, ts = gc.get("stable"), tc.get("stable")
    if gs is None or ts is None:
        if (gs is None) != (ts is None):
            res.fail(lab, "stable piece", None if gs is None else _name(_key(gs)),
                     None if ts is None else "given")
        return None
    if not isinstance(ts, dict):
        raise InputError(f"{res.theirs}: candidate {_text(lab)}: 'stable' is not an object")
    mine = _unmapped(_key(ts), {v: k for k, v in m.items()})
    if mine is None or mine[2] not in (1, 2):
        res.fail(lab, "stable piece", _name(_key(gs)), f"labels {ts.get('q')}, {ts.get('r')}")
        return None
    gold = _key(gs)
    if set(mine[:2] + gold[:2]) & set(negated):
        res = _Scratch(res)  # a consequence of a negated plane
    tied = _choice(res, tol, lab, "stable piece", {"key": mine}, {"key": gold},
                   None if "ties" not in gs else
                   [{"key": _key(t), "radius_gap": t["radius_gap"]} for t in gs["ties"]],
                   gs["radius"], lambda d: _name(d["key"]))
    if tied is not False:
        _stable_fields(res, tol, lab, gs, ts, gps.get(mine), tied, edges, where, mine)
        _ties(res, tol, lab, "stable ties", gs, ts, mine, gps, lambda t: _unmapped(
            _key(t), {v: k for k, v in m.items()}), _name)
    if isinstance(res, _Scratch):
        res.done()
    return None if tied is False else mine


def _stable_fields(res, tol, lab, gs, ts, chosen, tied, edges, where, mine) -> None:
    ref = gs if tied is None else {
        "radius": gs["radius"] - tied["radius_gap"],
        "volume": None if chosen is None else chosen["volume"]}
    _fields(res, tol, lab, STABLE_CHECKS, ref, ts, where)
    x = ts.get("center")
    if res.omits("centres"):
        x = gs["center"]  # contact points are then those of the canonical centre
    elif chosen is not None and "inscribed_ball" in chosen and x is not None:
        _centre(res, tol, lab, chosen, x, f"{where} stable", "stable " + _name(mine))
    elif x is None:
        res.fail(lab, "stable centre", "an optimal centre", "none given")
    else:
        res.notes.append(f"{where}: stable centre not checked (the golden file has no pieces)")
    pts = ts.get("contact_points")
    if res.omits("contact_points") or "contact_points" not in gs:
        return
    if pts is None:
        res.fail(lab, "contact points", plural(len(gs["contact_points"]), "point"), "none given")
    elif isinstance(x, list) and len(x) == len(edges):
        _contacts(res, tol, lab, pts, x, edges, where)


def _contacts(res, tol, lab, pts, x, edges, where) -> None:
    """Each contact point is r_0i + l_i t_i at THEIR centre's l_i (eq. 9), within tolerance."""
    if not isinstance(pts, list) or len(pts) != len(edges):
        res.fail(lab, "contact points", plural(len(edges), "point"),
                 plural(len(pts), "point") if isinstance(pts, list) else pts)
        return
    for e, p, li in zip(edges, pts, x):
        start, end, L = e["start"], e["end"], e["length"]
        want = [s + li * (f - s) / L for s, f in zip(start, end)]
        if not _vector_close(res, tol, "contact points", p, want, f"{where} edge {e['label']}"):
            res.fail(lab, "contact point", Parts([f"edge {e['label']} at l = ", li, ": ",
                                                  Vec(want)]),
                     Parts([f"edge {e['label']} at l = ", li, ": ", Vec(p)]))


def _ties(res, tol, lab, what, gd, td, mine, gold_of, key_of, name_of) -> None:
    """THEIR recorded ties (``ties``: the choices within NEAR_TIE of the chosen radius) against
    the golden ones, as a set: the golden choice and its ties, less THEIR choice, each with
    its gap to THEIR choice within the tolerance (of the radius). A golden near-tie whose gap
    is within the tolerance of NEAR_TIE's bound may be listed or not. ``gold_of``: golden
    choices by key (their radius decides the bound for a choice the golden file does not
    list); ``key_of``: a tie of THEIRS -> its golden key."""
    gt = gd.get("ties")
    if gt is None or res.omits("ties"):
        return
    tt = td.get("ties")
    if not isinstance(tt, list):
        res.fail(lab, what, plural(len(gt), "tie"), "none given")
        return
    radius = gd["radius"]
    best = "edges" in gd  # the best candidate's ties: candidates, by their edges

    def gkey(t):
        return tuple(t["edges"]) if best else _key(t)

    gaps = {gkey(gd): 0}
    gaps.update({gkey(t): t["radius_gap"] for t in gt})
    base = gaps.get(mine, 0)
    want = {k: g - base for k, g in gaps.items() if k != mine}
    got = {}
    for t in tt:
        if not isinstance(t, dict) or t.get("radius_gap") is None:
            raise InputError(f"{res.theirs}: {what}: a tie without 'radius_gap'")
        got[key_of(t)] = t["radius_gap"]

    def border(k) -> bool:
        r = _get(gold_of.get(k), ("stable", "radius") if best else ("inscribed_ball", "radius"))
        return r is not None and abs(radius - r - NEAR_TIE * radius) <= tol.bound(radius)

    names = [name_of(k) for k in want if k not in got and not border(k)]
    extra = [name_of(k) for k in got if k not in want and not border(k)]
    if names or extra:
        res.fail(lab, what, ", ".join(name_of(k) for k in want) or "none",
                 ", ".join(name_of(k) for k in got) or "none")
    for k in set(want) & set(got):
        res.checks += 1
        res.errors["radii"].record(float(abs(got[k] - want[k])), float(radius), what)
        if abs(got[k] - want[k]) > tol.bound(radius):
            res.fail(lab, f"{what} gap", Parts([f"{name_of(k)}: ", want[k]]),
                     Parts([f"{name_of(k)}: ", got[k]]))


# ------------------------------------------------------------------------------ epsilon


def _epsilon_at(res, gdoc, labels, point, rho):
    """The exact Ferrari-Canny epsilon (core.epsilon) with fingers on the edges ``labels`` at
    THEIR arc lengths ``point``, torque scale ``rho`` (the golden one); None when ``point`` is
    not a point of the candidate's coordinates."""
    if not isinstance(point, list) or len(point) != len(labels):
        return None
    if res.polygon is None:
        res.polygon = make_polygon([[_rational(x) for x in v] for v in gdoc["input"]["vertices"]])
    poly = res.polygon
    mus = [_rational(m) for m in gdoc["input"]["mu"]]
    edges = tuple(poly.edge(i) for i in labels)
    s = [x / e.length for x, e in zip(point, edges)]
    rho = rho if isinstance(rho, Radical) else Radical(rho)
    return hull_epsilon(grasp_wrenches(edges, cone_columns(edges, mus), s, centroid(poly), rho),
                        rho)


def _epsilon(res, tol, lab, ge, te, at, what: str, where: str):
    """THEIR epsilon (status, epsilon2, torque scale, and the exact epsilon when given) against
    the golden one at the golden point, else against the exact epsilon at THEIR point (``at()``:
    a right answer at another optimal centre passes). The torque scale first: another one
    changes every value, so it is the one failure named. Returns the epsilon^2 accepted."""
    if not isinstance(ge, dict) or res.omits("epsilon"):
        return None
    if not isinstance(te, dict):
        res.fail(lab, what, Parts([f"{ge['status']}, epsilon2 ", ge["epsilon2"]]),
                 "none given" if te is None else _text(te))
        return None
    rho = te.get("torque_scale")
    if rho is None or not _scalar_close(res, tol, "epsilon", rho, ge["torque_scale"], where):
        res.fail(lab, f"{what} torque scale", ge["torque_scale"],
                 "none given" if rho is None else rho)
        return None
    status, e2 = te.get("status"), te.get("epsilon2")
    if e2 is None:
        res.fail(lab, f"{what} epsilon2", ge["epsilon2"], "none given")
        return None
    ref = ge
    if status != ge["status"] or not tol.close(e2, ge["epsilon2"]):
        alt = at()
        if alt is not None and alt.status == status and tol.close(e2, alt.epsilon2):
            ref = {"status": alt.status, "epsilon2": alt.epsilon2, "epsilon": alt.epsilon}
    if status != ref["status"]:
        res.fail(lab, f"{what} status", ref["status"], status)
        return None
    if not _scalar_close(res, tol, "epsilon", e2, ref["epsilon2"], where):
        res.fail(lab, f"{what} epsilon2", ref["epsilon2"], e2)
        return None
    if te.get("epsilon") is not None and ref.get("epsilon") is not None and not _scalar_close(
            res, tol, "epsilon", te["epsilon"], ref["epsilon"], where):
        res.fail(lab, f"{what} value", ref["epsilon"], te["epsilon"])
    return ref["epsilon2"]


# ------------------------------------------------------------------------------ a candidate


def _graspable(res, lab, gc, tc) -> bool:
    """``graspable`` (a JSON boolean) as the golden one; True when the rest is to compare."""
    g = tc.get("graspable")
    if not isinstance(g, bool):
        res.fail(lab, "graspable", "a boolean (true or false)",
                 "none given" if g is None else json.dumps(g if isinstance(g, (str, int))
                                                           else _text(g)))
        return False
    if g != gc["graspable"]:
        res.fail(lab, "graspable", gc["graspable"], g)
        return False
    return g


def _span_vectors(res, tol, lab, gc, tc, where) -> bool:
    """The span vectors h_1j as a set: their number, each golden one paired with THEIR nearest
    in direction, and k up to a positive factor. False when the numbers differ."""
    gsv, tsv = gc["span_vectors"], tc.get("span_vectors")
    if tsv is None and res.omits("span_vectors"):
        return True
    if not isinstance(tsv, list) or len(tsv) != len(gsv):
        res.fail(lab, "span vectors", len(gsv), len(tsv) if isinstance(tsv, list) else "none")
        return False
    if res.omits("span_vectors"):
        return True
    for t in tsv:
        if not isinstance(t, dict) or not isinstance(t.get("k"), list):
            raise InputError(f"{res.theirs}: candidate {where}: a span vector without 'k'")
    for g, t in _pair_rays(gsv, tsv):
        if not _parallel(res, tol, "span vectors", t["k"], g["k"], f"{where} h{g['label']}"):
            res.fail(lab, "span vector", Parts([f"h{g['label']}: k = ", Vec(g["k"])]),
                     Parts([f"their h{t.get('label')}: k = ", Vec(t["k"])]))
    return True


def _pair_rays(gsv, tsv):
    """Golden and THEIR span vectors paired by their float directions (k scaled to length 1):
    the support is not used, as a float implementation may keep a coordinate of 1e-17."""
    def unit(k):
        v = np.array([float(x) for x in k])
        n = np.linalg.norm(v)
        return v / n if n > 0 else v

    try:
        G = np.array([unit(g["k"]) for g in gsv])
        T = np.array([unit(t["k"]) for t in tsv])
        rows, cols = linear_sum_assignment(np.max(np.abs(G[:, None, :] - T[None, :, :]), axis=2))
    except (TypeError, ValueError):
        return list(zip(gsv, tsv))  # k of other lengths: each pair fails exactly
    return [(gsv[i], tsv[j]) for i, j in zip(rows, cols)]


def _cone_edges(res, tol, lab, gc, tc, where) -> None:
    """The unit cone edges e_ic, by name (k_ic), each within the tolerance."""
    ge, te = gc.get("cone_edges"), tc.get("cone_edges")
    if ge is None or res.omits("cone_edges"):
        return
    if not isinstance(te, list):
        res.fail(lab, "cone edges", plural(len(ge), "cone edge"), "none given")
        return
    names = [t.get("name") if isinstance(t, dict) else None for t in te]
    want = [g["name"] for g in ge]
    if sorted(names, key=str) != sorted(want):
        res.fail(lab, "cone edges", " ".join(want), " ".join(str(n) for n in names))
        return
    by = dict(zip(names, te))
    for g in ge:
        e = by[g["name"]].get("e")
        if not _vector_close(res, tol, "cone edges", e, g["e"], f"{where} {g['name']}"):
            res.fail(lab, "cone edge", Parts([f"{g['name']}: ", Vec(g["e"])]),
                     Parts([f"{g['name']}: ", Vec(e) if isinstance(e, list) else e]))


def _lengths(res, tol, lab, gc, tc, where) -> None:
    if "lengths" not in gc or res.omits("lengths"):
        return
    tl = tc.get("lengths")
    if tl is None:
        res.fail(lab, "lengths", Vec(gc["lengths"]), "none given")
    elif not _vector_close(res, tol, "lengths", tl, gc["lengths"], where):
        res.fail(lab, "lengths", Vec(gc["lengths"]), Vec(tl) if isinstance(tl, list) else tl)


def _icr_best(res, tol, lab, gc, tc, m, gps, gdoc, where) -> None:
    """The piece of the largest cube (any piece whose golden cube is as large, within the
    tolerance), its volume, and the epsilon at THEIR cube's centre."""
    gb, tb = _get(gc, ("icr", "best_piece")), _get(tc, ("icr", "best_piece"))
    if gb is None or not isinstance(tb, dict) or res.omits("icr"):
        return  # a missing cube is the half-width row's failure
    mine = _unmapped(_key(tb), {v: k for k, v in m.items()})
    gold = _key(gb)
    if mine != gold:
        w = _get(gps.get(mine), ("icr", "half_width"))
        if w is None or not tol.close(w, gb["half_width"], gb["half_width"]):
            res.fail(lab, "icr best piece", _name(gold), _name(mine) if mine else
                     f"labels {tb.get('q')}, {tb.get('r')}")
            return
    vol = gb["volume"] if mine == gold else gps[mine]["volume"]
    _fields(res, tol, lab, (("icr best-piece volume", "volumes", ("volume",), None),),
            {"volume": vol}, tb, where)
    _epsilon(res, tol, lab, gb.get("epsilon"), tb.get("epsilon"), lambda: _epsilon_at(
        res, gdoc, lab, tb.get("center"), gb["epsilon"]["torque_scale"]),
        "icr epsilon", f"{where} icr")


def _candidate(res, tol, gc, tc, gdoc, tdoc) -> None:
    lab = tuple(gc["edges"])
    where = _text(lab)
    if not _graspable(res, lab, gc, tc) or not _span_vectors(res, tol, lab, gc, tc, where):
        return
    _lengths(res, tol, lab, gc, tc, where)
    _cone_edges(res, tol, lab, gc, tc, where)
    if res.omits("hyperplanes"):
        m, negated = {h["label"]: h["label"] for h in gc["hyperplanes"]}, {}
    else:
        pair = _label_map(res, tol, lab, gc["hyperplanes"], tc.get("hyperplanes"), where)
        if pair is None:
            res.notes.append(f"{where}: pieces and stable piece not compared (the numbers of "
                             f"hyperplanes differ)")
            return
        m, negated = pair
    res.maps[lab] = m
    _fields(res, tol, lab, CANDIDATE_CHECKS, gc, tc, where)
    _gfpr_ball(res, tol, lab, gc, tc, where)
    edges = [gdoc["edges"][i - 1] for i in gc["edges"]]
    before = res.consequences
    gps = _pieces(res, tol, lab, gc, tc, m, len(lab), tdoc, where, negated)
    _icr_best(res, tol, lab, gc, tc, m, gps, gdoc, where)
    mine = _stable(res, tol, lab, gc, tc, m, gps, edges, where, negated)
    if mine is not None and not set(mine[:2]) & set(negated):
        _stable_epsilon(res, tol, lab, gc, tc, gdoc, where)
    n = res.consequences - before
    if negated and n:
        d = next(iter(negated.values()))
        d["got"] += (f" ({plural(n, 'difference')} in the pieces follow from "
                     f"{'it' if len(negated) == 1 else 'the negated planes'}, not listed)")


def _stable_epsilon(res, tol, lab, gc, tc, gdoc, where) -> None:
    ge, ts = _get(gc, ("stable", "epsilon")), tc.get("stable")
    if ge is None:
        return
    x = ts.get("center")
    got = _epsilon(res, tol, lab, ge, ts.get("epsilon"), lambda: _epsilon_at(
        res, gdoc, lab, x, ge["torque_scale"]), "stable epsilon", f"{where} stable")
    if got is not None:
        res.epsilon_at_theirs[lab] = got


# ------------------------------------------------------------------------------ the file


def _best(res, tol, gdoc, tdoc) -> None:
    if "best" not in gdoc:
        return
    gb, tb = gdoc["best"], tdoc.get("best")
    if gb is None or tb is None:
        if (gb is None) != (tb is None):
            res.fail(None, "best candidate", None if gb is None else gb["edges"],
                     None if tb is None else tb.get("edges"))
        return
    if not isinstance(tb, dict):
        raise InputError(f"{res.theirs}: 'best' is not an object")
    tied = _choice(res, tol, None, "best candidate", {"edges": tb.get("edges")},
                   {"edges": gb["edges"]},
                   None if "ties" not in gb else
                   [{"edges": t["edges"], "radius_gap": t["radius_gap"]} for t in gb["ties"]],
                   gb["radius"], lambda d: _text(d["edges"]))
    if tied is False:
        return
    chosen = tuple(gb["edges"] if tied is None else tied["edges"])
    gcs = {tuple(c["edges"]): c for c in gdoc["candidates"]}
    gc = gcs.get(chosen) or {}
    _best_piece(res, tol, gc, tb, chosen)
    if gb.get("rank_by") is not None and tb.get("rank_by", "ball") != gb["rank_by"]:
        res.fail(None, "best rank_by", gb["rank_by"], tb.get("rank_by", "ball"))
    ref = gb if tied is None else {
        "radius": gb["radius"] - tied["radius_gap"],
        "icr_half_width": _get(gc, ("icr", "best_piece", "half_width"))}
    _fields(res, tol, None, BEST_CHECKS, ref, tb, "best")
    _best_epsilon(res, tol, gb, tb, gc, chosen, tied is None)
    _ties(res, tol, None, "best ties", gb, tb, chosen, gcs, lambda t: tuple(t.get("edges") or ()),
          _text)


def _best_piece(res, tol, gc, tb, chosen) -> None:
    """The best candidate's (q, r, side): its stable piece, or a recorded tie of it."""
    m, gs = res.maps.get(chosen), gc.get("stable")
    if m is None or not isinstance(gs, dict):
        return  # that candidate's pieces were not compared (its failure is named there)
    mine = _unmapped((tb.get("q"), tb.get("r"), tb.get("side")), {v: k for k, v in m.items()})
    allowed = {_key(gs)} | {_key(t) for t in gs.get("ties") or []
                            if t["radius_gap"] <= tol.bound(gs["radius"])}
    if mine not in allowed:
        res.fail(None, "best piece", _name(_key(gs)),
                 _name(mine) if mine else f"labels {tb.get('q')}, {tb.get('r')}")


def _best_epsilon(res, tol, gb, tb, gc, chosen, golden_choice: bool) -> None:
    """best.epsilon2: epsilon^2 at the best candidate's stable centre, golden or THEIRS'."""
    g = gb.get("epsilon2") if golden_choice else _get(gc, ("stable", "epsilon", "epsilon2"))
    if g is None or res.omits("epsilon"):
        return
    t = tb.get("epsilon2")
    if t is None:
        res.fail(None, "best epsilon2", g, "none given")
        return
    alt = res.epsilon_at_theirs.get(chosen)
    if alt is not None and alt != g and tol.close(t, alt):
        g = alt  # the exact value at THEIR stable centre, accepted there
    if not _scalar_close(res, tol, "epsilon", t, g, "best"):
        res.fail(None, "best epsilon2", g, t)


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
        mu = ti.get("mu")
        res.fail(None, "input mu", Vec(gi["mu"]), Vec(mu) if isinstance(mu, list) else mu)
        return False
    return True


def _edge_parts(e) -> Parts:
    def v(x):
        return Vec(x) if isinstance(x, list) else x

    return Parts([f"{e.get('label')}: ", v(e.get("start")), " to ", v(e.get("end")),
                  ", length ", e.get("length")])


def _edges(res, tol, gdoc, tdoc) -> None:
    """The top-level edges table, edge by edge: label, start, end and length."""
    ge, te = gdoc.get("edges"), tdoc.get("edges")
    if ge is None:
        return
    if not isinstance(te, list) or len(te) != len(ge):
        res.fail(None, "edges", plural(len(ge), "edge"),
                 plural(len(te), "edge") if isinstance(te, list) else "none given")
        return
    for g, t in zip(ge, te):
        if not isinstance(t, dict):
            raise InputError(f"{res.theirs}: edges: an edge is not an object")
        w = f"edge {g['label']}"
        ok = t.get("label") == g["label"]
        ok = _vector_close(res, tol, "edges", t.get("start"), g["start"], w) and ok
        ok = _vector_close(res, tol, "edges", t.get("end"), g["end"], w) and ok
        ok = t.get("length") is not None and _scalar_close(
            res, tol, "edges", t["length"], g["length"], w) and ok
        if not ok:
            res.fail(None, "edge", _edge_parts(g), _edge_parts(t))


def verify_documents(gdoc: dict, tdoc: dict, tol: Tolerance, *, golden: str = "golden",
                     theirs: str = "theirs") -> FileResult:
    """One golden document (exact, upgraded) against one of THEIRS (read exactly, upgraded).
    A document whose parts are not what the schema says (a number object with other keys, a
    list where a label belongs, a vector of words) is an InputError naming THEIRS, never a
    traceback: only the golden side has been validated as an analysis before.

    Args:
        gdoc: the golden document (:func:`read_golden`).
        tdoc: THEIR document (:func:`read_theirs`).
        tol: the tolerance of metric values.
        golden: the golden file's name, for the report.
        theirs: THEIR file's name, for the report and the error messages.

    Returns:
        The :class:`FileResult`: failures, ties, notes and the largest error per kind.

    Raises:
        InputError: THEIR document is malformed (the message names ``theirs``).

    Example:
        >>> import os, tempfile
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.report import analysis_json
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> golden = os.path.join(tempfile.mkdtemp(), "square.json")
        >>> with open(golden, "w") as f:
        ...     _ = f.write(analysis_json(analyze(square, friction_coefficients("1/3", 4), 2)))
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.verify import Tolerance, read_golden, verify_documents
        >>> tol = Tolerance(Fraction(1, 10**9), Fraction(1, 10**12))  # the defaults
        >>> gdoc = read_golden(golden)
        >>> res = verify_documents(gdoc, gdoc, tol)  # the golden file against itself
        >>> res.passed, res.candidates, res.checks
        (True, 6, 103)
    """
    try:
        return _verify_documents(gdoc, tdoc, tol, golden, theirs)
    except (KeyError, TypeError, AttributeError, IndexError, ValueError) as e:
        raise InputError(f"{theirs}: malformed analysis ({type(e).__name__}: {e})") from None


def _verify_documents(gdoc: dict, tdoc: dict, tol: Tolerance, golden: str,
                      theirs: str) -> FileResult:
    res = FileResult(golden, theirs, omitted=list(_omitted(tdoc, theirs)))
    if res.omitted:
        res.notes.append(f"omitted by THEIRS: {', '.join(res.omitted)}")
    if not _input(res, tol, gdoc, tdoc):
        return res  # another problem: nothing else is comparable
    _edges(res, tol, gdoc, tdoc)
    for c in tdoc["candidates"]:
        if not isinstance(c, dict) or not isinstance(c.get("edges"), list):
            raise InputError(f"{theirs}: a candidate without 'edges'")
    tcs, twice = _listed_once(res, None, tdoc["candidates"], lambda c: tuple(c["edges"]),
                              "candidate", _text)
    gkeys = set()
    for gc in gdoc["candidates"]:
        key = tuple(gc["edges"])
        gkeys.add(key)
        res.candidates += 1
        res.labels.append(key)
        tc = tcs.get(key)
        if key in twice:
            continue
        if tc is None:
            res.fail(key, "missing candidate", "analysed", "none")
            continue
        try:
            _candidate(res, tol, gc, tc, gdoc, tdoc)
        except (KeyError, TypeError, AttributeError, IndexError, ValueError) as e:
            raise InputError(f"{theirs}: candidate {_text(key)}: malformed ({type(e).__name__}: "
                             f"{e})") from None
    for key in sorted((set(tcs) | twice) - gkeys):
        res.fail(key, "unexpected candidate", "none", "analysed")
    if gdoc.get("detail") == "summary":
        res.notes.append("the golden file has no pieces (detail summary): pieces not compared")
    _best(res, tol, gdoc, tdoc)
    return res


# ------------------------------------------------------------------------------ files


def _pairs(golden, theirs) -> list[tuple[Path, Path | None]]:
    """(golden file, THEIR file or None when THEIRS has none of that name). A name that exists
    but cannot be read (a symlink loop, no permission) is paired, so reading it names it."""
    if str(golden) == STDIN and str(theirs) == STDIN:
        raise InputError("GOLDEN and THEIRS are both '-': standard input can be read only once "
                         "(give one of them as a file)")
    g, t = Path(golden), Path(theirs)
    if str(theirs) != STDIN and not os.path.lexists(t):
        raise InputError(f"{theirs}: no such file or directory (THEIRS does not exist)")
    if g.is_dir():
        if not t.is_dir():
            raise InputError(f"{theirs}: GOLDEN is a directory, so THEIRS must be one too")
        from exactgrasp.outputs.cluster import MANIFEST

        # a corpus directory (exactgrasp corpus, golden --scheduler) holds its run record too
        files = sorted(p for p in g.glob("*.json") if p.name != MANIFEST)
        if not files:
            raise InputError(f"{golden}: no .json file in the directory")
        return [(p, t / p.name if os.path.lexists(t / p.name) else None) for p in files]
    if str(golden) != STDIN and not os.path.lexists(g):
        raise InputError(f"{golden}: no such file")
    if t.is_dir():
        return [(g, t / g.name if os.path.lexists(t / g.name) else None)]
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
    same name; a missing file of THEIRS is a failure of that golden file.

    Args:
        golden: the golden file, or a directory of them.
        theirs: THEIR file, or a directory (then THEIR file of the golden file's name).
        tol: the tolerance of metric values.
        limit: the largest file read, in bytes (default MAX_FILE_BYTES).
        progress: called with each FileResult as it is made.

    Returns:
        The :class:`Verification`, one FileResult per golden file.

    Raises:
        InputError: a golden file cannot be read or is not a golden file; GOLDEN or THEIRS
            does not exist; with one golden file, THEIR file cannot be read (in a directory,
            that file fails alone).

    Example:
        >>> import os, tempfile
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.report import analysis_json
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> golden = os.path.join(tempfile.mkdtemp(), "square.json")
        >>> with open(golden, "w") as f:
        ...     _ = f.write(analysis_json(analyze(square, friction_coefficients("1/3", 4), 2)))
        >>> import json
        >>> with open(golden) as f:
        ...     doc = json.load(f)
        >>> doc["candidates"][1]["stable"]["radius"] = 0.2357  # a plain float, 4 digits
        >>> theirs = os.path.join(tempfile.mkdtemp(), "square.json")
        >>> with open(theirs, "w") as f:
        ...     json.dump(doc, f)
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.verify import Tolerance, verify_paths
        >>> tol = Tolerance(Fraction(1, 10**9), Fraction(1, 10**12))  # the defaults
        >>> v = verify_paths(golden, theirs, tol)
        >>> v.passed, [(d["candidate"], d["what"]) for d in v.files[0].failures]
        (False, [([1, 3], 'stable radius')])
    """
    results = []
    many = Path(golden).is_dir()
    for g, t in _pairs(golden, theirs):
        gdoc = read_golden(g, limit)  # a bad or unreadable golden file stops the run (exit 2)
        if t is None:
            res = FileResult(str(g), str(Path(theirs) / g.name))
            res.fail(None, "missing file", g.name, "none")
        else:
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

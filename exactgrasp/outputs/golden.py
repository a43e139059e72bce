"""Golden-value corpus: analysis files for testing other implementations, and their exact loader.

A golden file is exactly the output of ``exactgrasp analyze FILE --fingers n --format json``
(schema ``exactgrasp.analysis/2``, JSON Schema ``schemas/analysis-2.json``) for every
combination of ``n`` edges of the input; it is named ``<input stem>-<n>f.json``. Writing is
deterministic, so regenerating a corpus gives byte-identical files.

:func:`load_analysis` reads such a file back with every number object ``{"exact", "float"}``
replaced by its exact value: a :class:`fractions.Fraction` when it is rational, a
:class:`~exactgrasp.core.numbers.Radical` otherwise (the two compare exactly with each other). The
"exact" strings are the ones :class:`Radical` prints (``"-3*sqrt(2)/4 + 1/2"``, ``"5/8"``); a
small parser reads them without sympy. Files of schema version 1 are read too (and
:func:`upgrade` gives them the fields of version 2). Other arithmetic spellings of such numbers
(``"sqrt(1/2)"``, ``"(1 + sqrt(2))/3"``, ``"2**(1/2)"``) go through a small expression parser,
still without sympy and without eval.
"""

from __future__ import annotations

import json
import math
import re
import time
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path
from typing import Iterable, Sequence

from exactgrasp.errors import InputError
from exactgrasp.core.limits import DEFAULT_LIMITS, Limits
from exactgrasp.core.numbers import Radical, exact, sqrt

__all__ = ["golden_name", "golden_text", "write_golden", "plan_golden", "write_atomic",
           "GoldenResult", "load_analysis", "parse_analysis", "parse_exact", "upgrade",
           "DEFAULT_FINGERS", "CORPUS"]

#: Finger counts written when none are given.
DEFAULT_FINGERS = (2, 3, 4)

#: The shipped corpus (examples/<stem>.json -> tests/golden/<stem>-<n>f.json). "redundant-facets"
#: has pieces whose defining constraints include redundant ones that used to move the
#: canonical centre (issue 9).
CORPUS: tuple[tuple[str, tuple[int, ...]], ...] = (
    ("triangle", (2, 3)),
    ("square", (2, 3, 4)),
    ("rectangle", (2, 3)),
    ("paper", (2, 3, 4)),
    ("hexagon", (2, 3)),
    ("l-shape", (2, 3)),
    ("sliver", (2, 3)),
    ("parallelogram", (2, 3)),
    ("frictionless", (2, 3, 4)),
    ("rectangle-mu0", (2, 3, 4)),
    ("coords-1e9", (2, 3)),
    ("coords-1e-9", (2, 3)),
    ("redundant-facets", (2, 3)),
)


# ------------------------------------------------------------------------------ writing

def golden_name(input_path: str | Path, fingers: int) -> str:
    """The golden file name of ``input_path`` at ``fingers`` fingers: ``<stem>-<n>f.json``
    (``stdin-<n>f.json`` for ``-``, standard input)."""
    from exactgrasp.outputs.inputs import source_stem

    return f"{source_stem(input_path)}-{fingers}f.json"


def golden_text(problem, fingers: int, *, method: str = "lp", limits: Limits = DEFAULT_LIMITS,
                jobs: int = 1) -> str:
    """The analysis JSON of every combination of ``fingers`` edges of ``problem`` (within
    ``limits``).

    ``problem`` is an :class:`~exactgrasp.outputs.inputs.Problem`; its own ``fingers`` and ``edges`` are
    ignored (a golden file covers all combinations).
    """
    from exactgrasp.core import analysis
    from exactgrasp.outputs import report

    res = analysis.analyze(problem.polygon, problem.mus, fingers, None, method=method,
                           limits=limits, jobs=jobs)
    return report.analysis_json(res)


@dataclass(frozen=True)
class GoldenResult:
    """One (input, finger count): the file written, or why it was skipped, and the time taken."""

    input: str
    fingers: int
    path: Path | None
    seconds: float
    skipped: str | None = None


def plan_golden(inputs: Iterable[str | Path], fingers: Sequence[int] | None = None, *,
                limits: Limits = DEFAULT_LIMITS):
    """Read and check every input, and list the (input, problem, finger count) to compute.

    Returns ``(problems, plan, limits)``: ``problems`` the ``(input, Problem)`` pairs in order,
    ``plan`` the ``(input, Problem, n)`` triples with ``n`` at most the input's number of
    edges, and ``limits`` (the limits.Limits used). Raises InputError (naming the input) for a bad input,
    two inputs with the same stem, a finger count above every input's edges, or a work limit
    exceeded: all before anything is computed.
    """
    from exactgrasp.core import analysis
    from exactgrasp.outputs import inputs as _inputs

    inputs = [str(p) for p in inputs]
    stems: dict[str, str] = {}
    for p in inputs:
        stem = _inputs.source_stem(p)
        if stem in stems and stems[stem] != p:
            raise InputError(f"{_inputs.source_name(p)}: same file name stem as "
                             f"{_inputs.source_name(stems[stem])}; the golden files would "
                             f"overwrite each other")
        stems[stem] = p
    problems = [(p, _inputs.load_problem(p, limits=limits)) for p in inputs]
    most = max(len(prob.polygon.edges) for _, prob in problems)
    given, fingers = fingers is not None, DEFAULT_FINGERS if fingers is None else fingers
    for n in fingers:
        if given and n > most:
            raise InputError(f"--fingers: {n} is more than the edges of every input "
                             f"(at most {most})")
    plan = [(p, prob, n) for p, prob in problems for n in fingers
            if n <= len(prob.polygon.edges)]
    for p, prob, n in plan:  # fail fast: finger counts and work limits, before any analysis
        with _inputs.naming(_inputs.source_name(p)):
            analysis.analyze(prob.polygon, prob.mus, n, None, pieces=False, limits=limits)
            # the CPU-time estimate too, which analyze without pieces does not apply
            analysis.check_work(len(prob.polygon.edges), n, limits)
    return problems, plan, limits


def write_golden(inputs: Iterable[str | Path], out_dir: str | Path,
                 fingers: Sequence[int] | None = None, *, method: str = "lp",
                 limits: Limits = DEFAULT_LIMITS, jobs: int = 1) -> list[GoldenResult]:
    """Write ``out_dir/<stem>-<n>f.json`` for every input and finger count (default
    DEFAULT_FINGERS).

    A finger count above the number of edges of an input is skipped for that input (reported in
    the result, no file); a count given in ``fingers`` that is above the number of edges of
    every input is an InputError (the default 2, 3, 4 is only skipped on triangles). Any
    other problem (bad input, a work limit exceeded) raises, naming the input. Every input is
    read and checked before anything is computed, and every file is computed (under a
    temporary name in ``out_dir``) before the first one takes its name: an error or an
    interruption leaves no partial output.
    """
    from exactgrasp.outputs import inputs as _inputs

    problems, plan, limits = plan_golden(inputs, fingers, limits=limits)
    fingers = DEFAULT_FINGERS if fingers is None else fingers
    out = _inputs.output_dir(out_dir)  # before the long part: a bad --out fails at once
    staged: dict[tuple[str, int], tuple[Path, float]] = {}
    try:
        for p, prob, n in plan:  # each file under a temporary name: memory stays bounded
            t0 = time.perf_counter()
            with _inputs.naming(_inputs.source_name(p)):
                text = golden_text(prob, n, method=method, jobs=jobs, limits=limits)
            part = out / f".{golden_name(p, n)}.partial"
            _write(part, text, out / golden_name(p, n))
            staged[p, n] = part, time.perf_counter() - t0
        results = []
        for p, prob in problems:
            for n in fingers:
                if (p, n) not in staged:
                    results.append(GoldenResult(p, n, None, 0.0,
                                                f"{n} fingers > {len(prob.polygon.edges)} "
                                                f"edges"))
                    continue
                part, seconds = staged[p, n]
                target = out / golden_name(p, n)
                try:
                    part.replace(target)
                except OSError as e:
                    raise InputError(f"--out: cannot write {target} ({e.strerror or e})") from None
                results.append(GoldenResult(p, n, target, seconds))
    finally:  # an error or Ctrl-C on the way leaves no partial output
        for part, _ in staged.values():
            part.unlink(missing_ok=True)
    return results


def _write(path: Path, text: str | bytes, target: Path) -> None:
    try:
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text, encoding="utf-8", newline="\n")
    except OSError as e:
        path.unlink(missing_ok=True)
        raise InputError(f"--out: cannot write {target} ({e.strerror or e})") from None


def write_atomic(target: str | Path, data: str | bytes) -> Path:
    """Write ``data`` to ``target`` under a temporary name in the same directory, then rename
    it: a reader (or a run interrupted at any point) sees the old file or the whole new one,
    never a part. Text is written as UTF-8 with ``\\n`` line ends."""
    target = Path(target)
    part = target.with_name(f".{target.name}.partial")
    _write(part, data, target)
    try:
        part.replace(target)
    except OSError as e:
        part.unlink(missing_ok=True)
        raise InputError(f"--out: cannot write {target} ({e.strerror or e})") from None
    return target


# ------------------------------------------------------------------------------ exact parsing

_NAT = r"(?:0|[1-9][0-9]*)"
_POS = r"[1-9][0-9]*"
# one term of Radical.__str__ (or of str(Fraction)): "p", "p/q", "sqrt(m)", "c*sqrt(m)/q"
_TERM = re.compile(rf"(?:(?:({_POS})\*)?sqrt\(({_POS})\)|({_NAT}))(?:/({_POS}))?")
_SEP = re.compile(r" ([+-]) ")


def _parse_fast(text: str):
    """The value of a Radical/Fraction string, or None when it is not in that exact form."""
    pos, sign, n = 0, 1, len(text)
    if text.startswith("-"):
        pos, sign = 1, -1
    terms: dict[int, Fraction] = {}
    while True:
        m = _TERM.match(text, pos)
        if m is None:
            return None
        coeff, radicand, whole, den = m.groups()
        d = int(den) if den else 1
        if radicand is None:
            c, root = Fraction(sign * int(whole), d), 1
        else:
            c = Fraction(sign * (int(coeff) if coeff else 1), d)
            r = sqrt(int(radicand))  # normalises a radicand that is not square-free
            (root, k), = r.terms()
            c *= k
        terms[root] = terms.get(root, 0) + c
        pos = m.end()
        if pos == n:
            break
        s = _SEP.match(text, pos)
        if s is None:
            return None
        sign = 1 if s.group(1) == "+" else -1
        pos = s.end()
    terms = {r: c for r, c in terms.items() if c}
    if all(r == 1 for r in terms):
        return terms.get(1, Fraction(0))
    return sum((c * sqrt(r) if r != 1 else Radical(c) for r, c in terms.items()), Radical(0))


_TOKEN = re.compile(r"\s*(?:(\d+(?:\.\d*)?(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)"
                    r"|(\*\*|[-+*/()])|(sqrt))")
_MAX_POWER = 64


class _Expr:
    """Recursive descent over + - * / ** ( ) sqrt(...) and decimal numbers, in Radical arithmetic.

    No eval (unlike sympy.sympify), so a file cannot run code; exponents are limited to
    integers and halves of absolute value <= 64.
    """

    def __init__(self, text: str):
        self.toks: list[tuple[str, str]] = []
        pos = 0
        text = text.rstrip()
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if m is None or m.end() == pos:
                raise ValueError(f"{text!r:.60}: unexpected {text[pos:pos + 10]!r}")
            num, op, fn = m.groups()
            self.toks.append(("n", num) if num else ("o", op) if op else ("f", fn))
            pos = m.end()
        self.i = 0

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else ("e", "")

    def take(self, kind=None, value=None):
        t = self.peek()
        if t[0] == "e" or (kind and t[0] != kind) or (value and t[1] != value):
            raise ValueError(f"expected {value or kind or 'more'}, got {t[1] or 'the end'!r}")
        self.i += 1
        return t

    def parse(self):
        v = self.expr()
        if self.peek()[0] != "e":
            raise ValueError(f"unexpected {self.peek()[1]!r}")
        return v

    def expr(self):
        v = self.term()
        while self.peek() in (("o", "+"), ("o", "-")):
            op = self.take()[1]
            w = self.term()
            v = v + w if op == "+" else v - w
        return v

    def term(self):
        v = self.unary()
        while self.peek() in (("o", "*"), ("o", "/")):
            op = self.take()[1]
            w = self.unary()
            if op == "*":
                v = v * w
            elif w == 0:
                raise ValueError("division by zero")
            else:
                v = Radical(v) / w
        return v

    def unary(self):
        if self.peek() in (("o", "+"), ("o", "-")):
            op = self.take()[1]
            v = self.unary()
            return -v if op == "-" else v
        return self.power()

    def power(self):
        base = self.atom()
        if self.peek() != ("o", "**"):
            return base
        self.take()
        e = _rational(self.unary(), "an exponent")
        if e.denominator not in (1, 2) or abs(e.numerator) > _MAX_POWER:
            raise ValueError(f"exponent {e} is not an integer or a half of at most {_MAX_POWER}")
        if e.denominator == 2:
            base = sqrt(_rational(base, "a square root"))
        if base == 0 and e < 0:
            raise ValueError("division by zero")
        return Radical(base) ** e.numerator

    def atom(self):
        kind, value = self.take()
        if kind == "n":
            return exact(value)
        if kind == "f":
            self.take("o", "(")
            v = _rational(self.expr(), "a square root")
            self.take("o", ")")
            return sqrt(v)
        if value == "(":
            v = self.expr()
            self.take("o", ")")
            return v
        raise ValueError(f"unexpected {value!r}")


def _rational(v, what: str) -> Fraction:
    if isinstance(v, Radical):
        if not v.is_rational():
            raise ValueError(f"{v} under {what} is irrational")
        v = v.as_fraction()
    if what == "a square root" and v < 0:
        raise ValueError(f"square root of a negative number ({v})")
    return Fraction(v)


def parse_exact(text: str):
    """The exact value of an "exact" string: a Fraction when rational, else a Radical.

    Radical's own format ("-3*sqrt(2)/4 + 1/2") is read by a fast path; anything else must be
    an arithmetic expression in decimal numbers, + - * / ** ( ) and sqrt of rationals (what
    sympy prints for such numbers, e.g. "(1 + sqrt(2))/3", "2**(1/2)"), read without sympy
    and without eval. Raises ValueError otherwise.
    """
    if not isinstance(text, str):
        raise ValueError(f"{text!r} is not a string")
    v = _parse_fast(text)
    if v is None:
        if len(text) > 100_000:
            raise ValueError(f"{text[:40]}... is too long to parse")
        try:
            v = _Expr(text).parse()
        except RecursionError:
            raise ValueError(f"{text[:40]!r}... is nested too deeply") from None
        except ValueError as e:
            raise ValueError(f"{text!r:.60} is not an exact number ({e})") from None
    if isinstance(v, Radical):
        return v.as_fraction() if v.is_rational() else v
    return Fraction(v)


# ------------------------------------------------------------------------------ loading

def _close(x, f: float) -> bool:
    return math.isclose(float(x), f, rel_tol=1e-12, abs_tol=0.0) or float(x) == f


def parse_analysis(doc, *, source: str = "analysis", check_floats: bool = False):
    """An ``exactgrasp.analysis/1`` or ``/2`` document (dict or JSON text) with exact numbers.

    Every ``{"exact": s, "float": f}`` becomes the exact value of ``s``; everything else is kept
    as it is. With ``check_floats``, each ``f`` must agree with the exact value to 1e-12
    (relative), else InputError.
    """
    if isinstance(doc, (str, bytes)):
        try:
            doc = json.loads(doc)
        except (ValueError, RecursionError) as e:
            raise InputError(f"{source}: invalid JSON ({e})") from None
    from exactgrasp.outputs.report import SCHEMAS

    if not isinstance(doc, dict) or doc.get("schema") not in SCHEMAS:
        raise InputError(f"{source}: not an exactgrasp.analysis/1 or /2 document (no matching "
                         f"'schema' field)")
    cache: dict[str, object] = {}

    def conv(o, where: str):
        if isinstance(o, dict):
            if set(o) == {"exact", "float"}:
                s = o["exact"]
                v = cache.get(s) if isinstance(s, str) else None
                if v is None:
                    try:
                        v = parse_exact(s)
                    except ValueError as e:
                        raise InputError(f"{source}: {where}: {e}") from None
                    cache[s] = v
                if check_floats and not (isinstance(o["float"], (int, float))
                                         and _close(v, o["float"])):
                    raise InputError(f"{source}: {where}: float {o['float']!r} is not the "
                                     f"value of {s}")
                return v
            return {k: conv(v, f"{where}/{k}") for k, v in o.items()}
        if isinstance(o, list):
            return [conv(v, f"{where}/{i}") for i, v in enumerate(o)]
        return o

    return conv(doc, "")


def upgrade(doc: dict) -> dict:
    """A version-1 document (as :func:`parse_analysis` returns it) with the fields version 2
    adds, in place; a version-2 document unchanged. Version 1 left out ``pieces`` and ``stable``
    of a graspable candidate with one span vector, said nothing of ``full_dimensional``, of the
    candidate's ``lengths`` or of the ``coordinate`` a box side bounds, and recorded no ties
    (``ties`` stays absent: version 1 does not know them)."""
    from exactgrasp.outputs.report import SCHEMA

    if doc.get("schema") == SCHEMA:
        return doc
    lengths = {e["label"]: e["length"] for e in doc.get("edges") or []}
    summary = doc.get("detail") == "summary"
    for c in doc.get("candidates") or []:
        if not c.get("graspable"):
            continue
        c.setdefault("lengths", [lengths.get(i) for i in c["edges"]])
        if not summary:
            c.setdefault("pieces", [])
        c.setdefault("stable", None)
        n = len(c["edges"])
        for p in c.get("pieces", []):
            p.setdefault("full_dimensional", not p["empty"] and p.get("dimension") == n)
            for key in ("inequalities", "equalities"):
                for h in p.get(key, []):
                    h.setdefault("coordinate", _box_coordinate(h.get("name", ""), c["edges"]))
    doc["schema"] = SCHEMA
    return doc


def _box_coordinate(name: str, edges) -> int | None:
    """The coordinate a box side "l4>=0" / "l4<=L4" bounds (1-based in ``edges``), else None."""
    m = re.fullmatch(r"l([0-9]+)(?:>=0|<=L\1)", name)
    if m is None or int(m.group(1)) not in edges:
        return None
    return list(edges).index(int(m.group(1))) + 1


def load_analysis(path: str | Path, *, check_floats: bool = False) -> dict:
    """Read an analysis JSON file (e.g. a golden file) with every number exact.

    Returns the document as nested dicts and lists, in which each number object
    ``{"exact": ..., "float": ...}`` is replaced by its exact value (Fraction or Radical)::

        doc = load_analysis("tests/golden/paper-3f.json")
        c = next(c for c in doc["candidates"] if c["edges"] == [1, 2, 4])
        c["stable"]["radius"]            # Radical('5*sqrt(2)/4'), the paper's V^2_12
        c["stable"]["volume"]            # Fraction(1075, 8)
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: cannot read ({e})") from None
    return parse_analysis(text, source=str(path), check_floats=check_floats)

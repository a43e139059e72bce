"""Reading a golden document and reporting failed claims.

:class:`Malformed` (exit status 2) is raised for a document that cannot be read as an analysis:
not JSON, a missing or mistyped field, an exact string not in the printed form. A claim that
reads fine but is false is not an exception: it is recorded in a :class:`Report` (exit status 1)
and checking goes on, so one run names every failing claim.
"""
from __future__ import annotations

from .numbers import Num, parse


class Malformed(Exception):
    """The document (or a part of it) is not readable as a golden analysis."""


def get(obj, key, where: str, kind=None):
    """obj[key], Malformed naming `where` when obj is not a dict, the key is absent or mistyped."""
    if not isinstance(obj, dict) or key not in obj:
        raise Malformed(f"{where}: missing field {key!r}")
    v = obj[key]
    if kind is not None and not isinstance(v, kind) or isinstance(v, bool) and kind is int:
        raise Malformed(f"{where}.{key}: expected {getattr(kind, '__name__', kind)}")
    return v


def num(obj, where: str) -> Num:
    """The exact value of a number object {"exact": "...", "float": ...}."""
    text = get(obj, "exact", where, str)
    try:
        return parse(text)
    except ValueError as e:
        raise Malformed(f"{where}: {e}") from None


def vec(objs, where: str) -> list[Num]:
    """A list of number objects as a list of Nums."""
    if not isinstance(objs, list):
        raise Malformed(f"{where}: expected a list of numbers")
    return [num(o, f"{where}[{i}]") for i, o in enumerate(objs)]


class Report:
    """The failed claims of one run, one line each: file, candidate, piece, claim, why."""

    def __init__(self):
        self.lines: list[str] = []
        self.checked = 0

    def claim(self, ok: bool, file: str, cand: str | None, piece: str | None, claim: str,
              why: str) -> bool:
        """Count one checked claim; record it as failing unless ok. Returns ok."""
        self.checked += 1
        if not ok:
            parts = [file] + ([f"candidate {cand}"] if cand else []) + \
                ([f"piece {piece}"] if piece else []) + [f"claim {claim}: {why}"]
            self.lines.append(": ".join(parts))
        return ok


class Ctx:
    """Where a check is: the report, the file, and optionally the candidate and the piece."""

    def __init__(self, report: Report, file: str, cand: str | None = None,
                 piece: str | None = None):
        self.report, self.file, self.cand, self.piece = report, file, cand, piece

    def at(self, cand=None, piece=None) -> "Ctx":
        return Ctx(self.report, self.file, cand or self.cand, piece)

    def ok(self, cond: bool, claim: str, why: str) -> bool:
        return self.report.claim(bool(cond), self.file, self.cand, self.piece, claim, why)

"""Reading analysis documents back exactly: :func:`load_analysis`, :func:`parse_analysis`, :func:`upgrade`.

An analysis document (``exactgrasp analyze --format json``, a golden file; schema
``exactgrasp.analysis/2``, JSON Schema ``schemas/analysis-2.json``) is read with every number
object ``{"exact", "float"}`` replaced by its exact value: a :class:`fractions.Fraction` when it
is rational, a :class:`~exactgrasp.core.numbers.Radical` otherwise (the two compare exactly with
each other). The "exact" strings are read by
:func:`~exactgrasp.outputs.expression.parse_exact` (Radical's printed form, or an arithmetic
expression), without sympy. Files of schema version 1 are read too, and :func:`upgrade` gives
them the fields of version 2.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

from exactgrasp.errors import InputError, InputTypeError, shown
from exactgrasp.outputs.expression import parse_exact

__all__ = ["load_analysis", "parse_analysis", "upgrade"]


def _close(x, f: float) -> bool:
    return math.isclose(float(x), f, rel_tol=1e-12, abs_tol=0.0) or float(x) == f


def parse_analysis(doc, *, source: str = "analysis", check_floats: bool = False):
    """An ``exactgrasp.analysis/1`` or ``/2`` document (dict or JSON text) with exact numbers.

    Every ``{"exact": s, "float": f}`` becomes the exact value of ``s``; everything else is kept
    as it is. With ``check_floats``, each ``f`` must agree with the exact value to 1e-12
    (relative), else InputError.

    Args:
        doc: the document, a dict or its JSON text (str or bytes).
        source: the name the error messages give the document (e.g. its file name).
        check_floats: also check that every float copy agrees with its exact value.

    Returns:
        The document as nested dicts and lists, each number object replaced by a
        :class:`fractions.Fraction` or a :class:`~exactgrasp.core.numbers.Radical`.

    Raises:
        InputError: invalid JSON, no ``schema`` of an analysis document, an exact text that is
            not a number, or (with ``check_floats``) a float that is not its exact value; the
            message names ``source`` and the number's place.

    Example:
        >>> from exactgrasp.outputs.schema import parse_analysis
        >>> doc = parse_analysis('{"schema": "exactgrasp.analysis/2", '
        ...                      '"mu": {"exact": "1/2", "float": 0.5}, '
        ...                      '"r": {"exact": "sqrt(8)/4", "float": 0.7071067811865476}}')
        >>> doc["mu"], doc["r"]
        (Fraction(1, 2), Radical('sqrt(2)/2'))
        >>> parse_analysis('{"schema": "x"}', source="a.json")
        Traceback (most recent call last):
        ...
        exactgrasp.errors.InputError: a.json: not an exactgrasp.analysis/1 or /2 document (no matching 'schema' field)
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
    (``ties`` stays absent: version 1 does not know them). A document of another
    implementation (``exactgrasp.implementation/2``) has version 2's fields already, or leaves
    them out on purpose: it is unchanged too.

    Args:
        doc: the document, as :func:`parse_analysis` returns it; changed in place.

    Returns:
        ``doc`` itself, its ``schema`` now ``exactgrasp.analysis/2`` (or the implementation
        schema it had).

    Example:
        >>> from exactgrasp.outputs.schema import upgrade
        >>> doc = {"schema": "exactgrasp.analysis/1",
        ...        "edges": [{"label": 1, "length": 1}, {"label": 3, "length": 1}],
        ...        "candidates": [{"edges": [1, 3], "graspable": True, "pieces": [
        ...            {"empty": False, "dimension": 2, "inequalities": [{"name": "l1>=0"}]}]}]}
        >>> c = upgrade(doc)["candidates"][0]
        >>> doc["schema"], c["lengths"], c["stable"], c["pieces"][0]["full_dimensional"]
        ('exactgrasp.analysis/2', [1, 1], None, True)
        >>> c["pieces"][0]["inequalities"]
        [{'name': 'l1>=0', 'coordinate': 1}]
    """
    from exactgrasp.outputs.report import IMPLEMENTATION_SCHEMA, SCHEMA

    if doc.get("schema") in (SCHEMA, IMPLEMENTATION_SCHEMA):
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

    Every number object ``{"exact": ..., "float": ...}`` is replaced by its exact value (a
    Fraction or a Radical); schema versions 1 and 2 are read (a version-1 file is upgraded).

    Args:
        path: the file's name.
        check_floats: also check that every float copy agrees with its exact value.

    Returns:
        The document as nested dicts and lists.

    Raises:
        InputError: the file cannot be read, is not an analysis, or a number's exact text is
            not a sum of rational multiples of square roots (the message names its place).

    Example:
        >>> import os, tempfile
        >>> from exactgrasp import analyze, friction_coefficients, load_analysis, make_polygon
        >>> from exactgrasp.outputs.report import analysis_json
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> path = os.path.join(tempfile.mkdtemp(), "square-2f.json")
        >>> with open(path, "w") as f:
        ...     _ = f.write(analysis_json(analyze(square, friction_coefficients("1/3", 4), 2)))
        >>> doc = load_analysis(path)
        >>> c = doc["candidates"][1]
        >>> c["edges"], c["stable"]["radius"]
        ([1, 3], Radical('sqrt(2)/6'))
    """
    if not isinstance(path, (str, Path)):
        raise InputTypeError(f"path: {shown(path)} is not a file name")
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: cannot read ({e})") from None
    return parse_analysis(text, source=str(path), check_floats=check_floats)

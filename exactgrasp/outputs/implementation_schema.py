"""``exactgrasp verify --schema-only THEIRS``: another implementation's files against their
JSON Schema, each error explained in one line with its JSON path.

A file that says ``"schema": "exactgrasp.implementation/2"`` (what a float implementation
writes, and ``analyze --engine float``) is validated against ``schemas/implementation-2.json``;
one that says ``exactgrasp.analysis/2`` or ``/1`` (an exact file) against
``schemas/analysis-2.json`` or ``analysis-1.json``; any other file against
implementation-2, which then names the ``schema`` field as the first error. The schema checks
the form of the file, without a golden file: the fields verify needs (unless ``detail`` or
``omitted`` says they are left out), their types, the numbers (a bare JSON number,
``{"float": x}`` or an exact object, whose ``exact`` text must parse) and the words of
``omitted``. Whether the values are right is for ``exactgrasp verify GOLDEN THEIRS``.

Lines look like ``theirs.json: candidates[2].graspable: "yes" is not a boolean``.
"""

from __future__ import annotations

import functools
import json
import re
from decimal import Decimal, InvalidOperation
from pathlib import Path

from exactgrasp.errors import InputError
from exactgrasp.outputs.expression import parse_exact
from exactgrasp.outputs.inputs import read_source, source_name
from exactgrasp.outputs.report import IMPLEMENTATION_SCHEMA

__all__ = ["SCHEMA_FILES", "SCHEMA_DIR", "MAX_LINES", "load_schema", "omittable_words",
           "document_errors", "check_paths"]

#: The JSON Schema of each document name a file may claim.
SCHEMA_FILES = {IMPLEMENTATION_SCHEMA: "implementation-2.json",
                "exactgrasp.analysis/2": "analysis-2.json",
                "exactgrasp.analysis/1": "analysis-1.json"}
#: Where the JSON Schemas are: package data (exactgrasp/schemas; the source tree's schemas/
#: is a link to it), so an installed exactgrasp has them too.
SCHEMA_DIR = Path(__file__).resolve().parents[1] / "schemas"
#: Error lines printed per file (the rest are counted).
MAX_LINES = 100
#: Largest file read (bytes), as verify.
MAX_FILE_BYTES = 64_000_000
#: Longest integer read (digits): a label or count, never more.
MAX_INT_DIGITS = 400

#: The field names of a candidate that is not graspable (the schema's propertyNames).
NOT_GRASPABLE = "^(edges|graspable|x-.*)$"
#: How to declare a missing field instead of giving it (the hint of a "missing" line).
_DECLARE = {
    "pieces": 'or say "detail": "summary"',
    "vertices": 'or say "detail": "pieces", or list "vertices" in "omitted"',
    "inequalities": 'or say "detail": "pieces", or list "inequalities" in "omitted"',
    "equalities": 'or say "detail": "pieces", or list "inequalities" in "omitted"',
    "center": 'or list "centres" in "omitted"',
    "icr_half_width": 'or list "icr" in "omitted"',
    "epsilon2": 'or list "epsilon" in "omitted"',
    "k": 'or list "span_vectors" in "omitted"',
}
_OMITTABLE_FIELDS = ("lengths", "cone_edges", "hyperplanes", "icr", "epsilon", "contact_points")
_TYPES = {"boolean": "a boolean", "integer": "an integer", "number": "a number",
          "string": "a string", "array": "a list", "object": "an object", "null": "null"}


@functools.lru_cache(maxsize=None)
def load_schema(name: str) -> dict:
    """The JSON Schema of a document name of SCHEMA_FILES (read once).

    Args:
        name: a key of SCHEMA_FILES, e.g. ``exactgrasp.implementation/2``.

    Returns:
        The JSON Schema, as a dict (shared between calls: do not change it).

    Raises:
        InputError: the schema file cannot be read (an incomplete installation).

    Example:
        >>> from exactgrasp.outputs.implementation_schema import load_schema
        >>> load_schema("exactgrasp.analysis/2")["type"]
        'object'
    """
    path = SCHEMA_DIR / SCHEMA_FILES[name]
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except OSError as e:
        raise InputError(f"{path}: cannot read the JSON Schema ({e.strerror or e}); "
                         f"the installation of exactgrasp is incomplete") from None


def omittable_words() -> list[str]:
    """The words 'omitted' may list (the schema's enum), in its order.

    Returns:
        The words of ``schemas/implementation-2.json`` (``omitted``'s items), a new list.

    Example:
        >>> from exactgrasp.outputs.implementation_schema import omittable_words
        >>> omittable_words()[:4]
        ['lengths', 'cone_edges', 'span_vectors', 'hyperplanes']
    """
    return list(load_schema(IMPLEMENTATION_SCHEMA)["properties"]["omitted"]["items"]["enum"])


@functools.lru_cache(maxsize=None)
def _validator(name: str):
    try:
        import jsonschema
    except ImportError:
        raise InputError("--schema-only needs the jsonschema package "
                         "(pip install jsonschema)") from None
    checker = jsonschema.FormatChecker()
    checker.checks("exactgrasp-exact", raises=ValueError)(_is_exact)
    return jsonschema.Draft202012Validator(load_schema(name), format_checker=checker)


def _is_exact(text) -> bool:
    if isinstance(text, str):
        parse_exact(text)  # ValueError: not an exact number
    return True


# ------------------------------------------------------------------------------ reading


def _load(raw: bytes, name: str):
    """JSON with its decimals as exact Decimals (no float overflow to infinity, no NaN)."""
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise InputError(f"{name}: not UTF-8 text (byte {e.start})") from None

    def constant(c):
        raise InputError(f"{name}: {c} is not a number (JSON has no NaN or infinity)")

    def integer(digits: str) -> int:
        if len(digits.lstrip("-")) > MAX_INT_DIGITS:
            raise InputError(f"{name}: an integer of more than {MAX_INT_DIGITS} digits")
        return int(digits)

    try:
        return json.loads(text, parse_float=Decimal, parse_int=integer, parse_constant=constant)
    except InputError:
        raise
    except RecursionError:
        raise InputError(f"{name}: the JSON is nested too deeply") from None
    except (ValueError, InvalidOperation) as e:
        raise InputError(f"{name}: invalid JSON ({e})") from None


# ------------------------------------------------------------------------------ messages


def _show(v) -> str:
    """A value of the file as JSON text, cut at 40 characters."""
    try:
        text = json.dumps(_plain(v), ensure_ascii=False)
    except (TypeError, ValueError, RecursionError):
        text = "a value"
    return text if len(text) <= 40 else text[:37] + "..."


def _plain(v):
    """v with its Decimals as floats (for showing only)."""
    if isinstance(v, Decimal):
        return float(v)
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_plain(x) for x in v]
    return v


def _path(parts) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _number_message(v) -> str:
    """Why v is not a number of the schema."""
    if not isinstance(v, dict):
        kind = _TYPES.get({str: "string", list: "array", bool: "boolean"}.get(type(v), ""))
        return f"not a number ({_show(v)}{' is ' + kind if kind else ''})"
    if "exact" not in v and "float" not in v:
        return f'not a number ({_show(v)} has neither "exact" nor "float")'
    extra = sorted(set(v) - {"exact", "float"})
    if extra:
        return f'not a number (unknown key "{extra[0]}" beside "exact" / "float")'
    if "exact" in v:
        if not isinstance(v["exact"], str):
            return f'not a number ("exact" is {_show(v["exact"])}, not a string)'
        try:
            parse_exact(v["exact"])
        except ValueError as e:
            return f'not a number ("exact": {e})'
    f = v.get("float", 0)
    if isinstance(f, bool) or not isinstance(f, (int, Decimal)):
        return f'not a number ("float" is {_show(f)}, not a JSON number)'
    return f"not a number ({_show(v)})"


def _messages(e) -> list[tuple[list, str]]:
    """(JSON path, message) lines for one jsonschema error."""
    path, v, kind = list(e.absolute_path), e.instance, e.validator
    if kind == "anyOf" and e.schema.get("$comment") == "number":
        return [(path, _number_message(v))]
    if kind == "oneOf":
        return _one_of(e)
    if kind == "type":
        want = e.validator_value if isinstance(e.validator_value, list) else [e.validator_value]
        return [(path, f"{_show(v)} is not {' or '.join(_TYPES.get(t, t) for t in want)}")]
    if kind == "required":
        m = re.fullmatch(r"'(.+)' is a required property", e.message)
        field = m.group(1) if m else str(e.validator_value)
        hint = _DECLARE.get(field) or (f'or list "{field}" in "omitted"'
                                      if field in _OMITTABLE_FIELDS else "")
        return [(path, f'"{field}" is missing' + (f" ({hint})" if hint else ""))]
    if kind == "additionalProperties":
        known = e.schema.get("properties", {})
        return [(path + [k], "unknown field (a field of your own is named x-...)")
                for k in v if k not in known and not k.startswith("x-")]
    if kind == "maxProperties" and len(path) == 2 and path[0] == "candidates":
        extra = ", ".join(f'"{k}"' for k in v if k not in ("edges", "graspable"))
        return [(path, f'a candidate that is not graspable has only "edges" and "graspable" '
                       f"(here also {extra})")]
    if kind == "not" and e.validator_value == {"required": ["pieces"]}:
        return [(path, '"pieces" given, but "detail" is "summary" (which leaves them out)')]
    return [(path, _other(e))]


def _other(e) -> str:
    v, kind, want = e.instance, e.validator, e.validator_value
    if kind == "enum":
        return f"{_show(v)} is not one of {', '.join(json.dumps(w) for w in want)}"
    if kind == "const":
        return f"{_show(v)} is not {json.dumps(want)}" + (
            f" (or {', '.join(json.dumps(n) for n in SCHEMA_FILES if n != want)})"
            if want == IMPLEMENTATION_SCHEMA else "")
    if kind in ("minItems", "maxItems"):
        return f"{len(v)} items, {'at least' if kind == 'minItems' else 'at most'} {want} wanted"
    if kind == "maxProperties":
        return f"{len(v)} fields, at most {want} here ({', '.join(json.dumps(k) for k in v)})"
    if kind == "minimum":
        return f"{_show(v)} is below {want}"
    if kind == "uniqueItems":
        return "an item is given twice"
    if kind == "pattern" and want == NOT_GRASPABLE:
        return f'a candidate that is not graspable has only "edges" and "graspable" (here also ' \
               f'{_show(v)})'
    if kind == "pattern":
        return f"{_show(v)} is not a cone-edge name k<edge label><1 or 2>" \
            if want.startswith("^k") else f"{_show(v)} does not match {want}"
    return re.sub(r"\s+", " ", e.message)[:200]


def _one_of(e) -> list[tuple[list, str]]:
    """A null-or-object field (stable, best, icr, ...): the errors of the branch whose type
    the value has, else that it is neither."""
    branches: dict[int, list] = {}
    for sub in e.context:
        branches.setdefault(sub.schema_path[0], []).append(sub)
    typed = [errs for errs in branches.values()
             if not any(s.validator == "type" and not s.path for s in errs)]
    if len(typed) == 1 and len(branches) == len(e.validator_value):
        return [m for sub in typed[0] for m in _messages(sub)]
    types = [t for sub in e.context if sub.validator == "type" and not sub.path
             for t in (sub.validator_value if isinstance(sub.validator_value, list)
                       else [sub.validator_value])]
    if types:
        return [(list(e.absolute_path), f"{_show(e.instance)} is not "
                                        f"{' or '.join(dict.fromkeys(_TYPES.get(t, t) for t in types))}")]
    why = re.sub(r"\s+", " ", e.message)[:120]
    return [(list(e.absolute_path), f"{_show(e.instance)} is not valid here: {why}")]


def _sort_key(item):
    path, msg = item
    return [(0, p, "") if isinstance(p, int) else (1, 0, str(p)) for p in path], msg


def document_errors(doc) -> list[str]:
    """The errors of a parsed document, each 'path: message', in path order.

    The document is checked against the JSON Schema its ``schema`` names (SCHEMA_FILES), or
    against implementation-2 when it names none of them.

    Args:
        doc: the document as parsed from JSON (dict, list or a plain value).

    Returns:
        One line per error (its JSON path, then the message); empty: the document is valid.

    Example:
        >>> from exactgrasp.outputs.implementation_schema import document_errors
        >>> doc = {"schema": "exactgrasp.implementation/2",
        ...        "candidates": [{"edges": [1, 2], "graspable": "yes"}]}
        >>> document_errors(doc)[-2:]
        ['candidates[0]: "stable" is missing', 'candidates[0].graspable: "yes" is not a boolean']
    """
    name = doc.get("schema") if isinstance(doc, dict) else None
    validator = _validator(name if name in SCHEMA_FILES else IMPLEMENTATION_SCHEMA)
    found = [m for err in validator.iter_errors(doc) for m in _messages(err)]
    out = []
    for path, msg in sorted(set((tuple(p), m) for p, m in found), key=_sort_key):
        out.append(f"{_path(path)}: {msg}" if path else msg)
    return out


# ------------------------------------------------------------------------------ files


def _file_lines(path, limit) -> tuple[list[str], bool]:
    """The lines of one file and whether it is valid (InputError: it cannot be read)."""
    name = source_name(path)
    doc = _load(read_source(path, limit or MAX_FILE_BYTES), name)
    errors = document_errors(doc)
    claimed = doc.get("schema") if isinstance(doc, dict) else None
    if not errors:
        return [f"{name}: valid ({claimed})"], True
    lines = [f"{name}: {e}" for e in errors[:MAX_LINES]]
    if len(errors) > MAX_LINES:
        lines.append(f"{name}: ... and {len(errors) - MAX_LINES} more errors")
    if claimed != IMPLEMENTATION_SCHEMA and claimed in SCHEMA_FILES \
            and not document_errors({**doc, "schema": IMPLEMENTATION_SCHEMA}):
        lines.append(f'{name}: {claimed} is the exact files\' schema (every number '
                     f'{{"exact", "float"}}); as "schema": "{IMPLEMENTATION_SCHEMA}" this '
                     f"file is valid")
    return lines, False


def check_paths(theirs, limit: int | None = None) -> tuple[str, int]:
    """The report of ``verify --schema-only THEIRS`` (a file, ``-`` or a directory of .json
    files) and its exit status: 0 every file valid, 1 some invalid, 2 some unreadable (one
    file that cannot be read is an InputError: one line, exit 2).

    Args:
        theirs: a file's name, ``-`` (standard input) or a directory.
        limit: the largest file read, in bytes (None: MAX_FILE_BYTES).

    Returns:
        The report's text (each line starts with the file's name; for a directory, a last line
        counts the valid files) and the exit status.

    Raises:
        InputError: one file that cannot be read or is not JSON, or a directory without a
            .json file.

    Example:
        >>> import os, tempfile
        >>> from exactgrasp.outputs.implementation_schema import check_paths
        >>> folder = tempfile.mkdtemp()
        >>> with open(os.path.join(folder, "square.json"), "w") as f:
        ...     _ = f.write('{"schema": "exactgrasp.implementation/2", "candidates": []}')
        >>> text, status = check_paths(folder)
        >>> text.splitlines()[-2].split(": ", 1)[1], text.splitlines()[-1], status
        ('candidates: 0 items, at least 1 wanted', '0 of 1 files valid', 1)
    """
    p = Path(theirs)
    if str(theirs) == "-" or not p.is_dir():
        lines, ok = _file_lines(theirs, limit)
        return "\n".join(lines) + "\n", 0 if ok else 1
    from exactgrasp.outputs.cluster import MANIFEST

    files = sorted(f for f in p.glob("*.json") if f.name != MANIFEST)
    if not files:
        raise InputError(f"{theirs}: no .json file in the directory")
    out, valid, unreadable = [], 0, 0
    for f in files:
        try:
            lines, ok = _file_lines(f, limit)
        except InputError as e:
            lines, ok = [f"unreadable: {e}"], False
            unreadable += 1
        out += lines
        valid += ok
    out.append(f"{valid} of {len(files)} files valid" +
               (f", {unreadable} unreadable" if unreadable else ""))
    return "\n".join(out) + "\n", 2 if unreadable else (0 if valid == len(files) else 1)

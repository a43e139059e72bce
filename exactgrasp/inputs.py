"""Reading input files (DESIGN.md: ``{"vertices": [[x, y], ...], "mu": M, "fingers": n}``).

JSON numbers are read exactly from their decimal text (0.1 is 1/10); NaN, Infinity, duplicate
keys, unknown or missing fields, non-UTF-8 bytes and oversized files are refused with an
InputError naming the file and the field.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from exactgrasp.errors import InputError
from exactgrasp.friction import friction_coefficients
from exactgrasp import numbers as _numbers
from exactgrasp.numbers import exact
from exactgrasp.polygon import MAX_VERTICES, Polygon, make_polygon

__all__ = ["Problem", "load_problem", "parse_problem", "output_dir", "MAX_FILE_BYTES"]

#: Largest input file accepted, in bytes.
MAX_FILE_BYTES = 1_000_000

_FIELDS = {"vertices", "mu", "fingers", "edges", "name"}


@dataclass(frozen=True)
class Problem:
    polygon: Polygon
    mus: tuple[Fraction, ...]
    fingers: int | None
    edges: tuple[int, ...] | None
    mu_raw: object
    name: str | None = None


class _Decimal(str):
    """A JSON number's text, kept exact until it is parsed by :func:`exact`."""


def _reject_constant(name: str):
    raise InputError(f"{name} is not an exact number")


def _pairs(pairs):
    out = {}
    for k, v in pairs:
        if k in out:
            raise InputError(f"key {k!r} appears twice")
        out[k] = v
    return out


def _int_text(s: str):
    # checked before int(): Python's own int-str limit would raise ValueError at 4300 digits
    if len(s.lstrip("-")) > _numbers.MAX_DIGITS:
        raise InputError(f"the integer {s[:30]}... has more than {_numbers.MAX_DIGITS} digits")
    return int(s)


def parse_problem(text: str, source: str = "input", *, max_vertices: int = MAX_VERTICES) -> Problem:
    """Parse the JSON text of an input file (``source`` names it in errors)."""
    try:
        data = json.loads(text, parse_float=_Decimal, parse_int=_int_text,
                          parse_constant=_reject_constant, object_pairs_hook=_pairs)
    except InputError as e:
        raise InputError(f"{source}: {e}") from None
    except RecursionError:
        raise InputError(f"{source}: the JSON is nested too deeply") from None
    except (json.JSONDecodeError, ValueError) as e:
        raise InputError(f"{source}: invalid JSON ({e})") from None
    if not isinstance(data, dict):
        raise InputError(f"{source}: the top level must be a JSON object with 'vertices' and 'mu'")
    extra = sorted(set(data) - _FIELDS)
    if extra:
        raise InputError(f"{source}: unknown field {extra[0]!r} (known: vertices, mu, fingers, "
                         f"edges, name)")
    for key in ("vertices", "mu"):
        if key not in data:
            raise InputError(f"{source}: missing field {key!r}")
    polygon = make_polygon(data["vertices"], max_vertices=max_vertices, source=source)
    mu = data["mu"]
    if isinstance(mu, (dict, type(None))):
        raise InputError(f"{source}: 'mu' must be a number or a list of numbers")
    mus = friction_coefficients(mu, len(polygon.edges), source=f"{source}: mu")
    fingers = data.get("fingers")
    if fingers is not None:
        fingers = _whole(fingers, f"{source}: fingers")
    edges = data.get("edges")
    if edges is not None:
        if not isinstance(edges, list):
            raise InputError(f"{source}: 'edges' must be a list of edge labels")
        edges = tuple(_whole(e, f"{source}: edges") for e in edges)
    name = data.get("name")
    if name is not None and not isinstance(name, str):
        raise InputError(f"{source}: 'name' must be a string")
    return Problem(polygon, mus, fingers, edges, mu, name)


def _whole(v, what: str) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, str)):
        raise InputError(f"{what}: {v!r} is not a whole number")
    q = exact(v, what)
    if q.denominator != 1:
        raise InputError(f"{what}: {v} is not a whole number")
    return int(q)


def load_problem(path: str, *, max_vertices: int = MAX_VERTICES) -> Problem:
    """Read and validate an input file."""
    p = Path(path)
    try:
        size = p.stat().st_size
        if size > MAX_FILE_BYTES:
            raise InputError(f"{path}: the file has {size} bytes, more than {MAX_FILE_BYTES}")
        raw = p.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a directory, not an input file") from None
    except PermissionError:
        raise InputError(f"{path}: permission denied") from None
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror or e})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text (byte {e.start})") from None
    if not text.strip():
        raise InputError(f"{path}: the file is empty")
    return parse_problem(text, path, max_vertices=max_vertices)


def output_dir(path) -> Path:
    """The directory ``path`` for written files (``--out``), created if needed."""
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out: {out} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise InputError(f"--out: cannot create {out} ({e.strerror or e})") from None
    return out

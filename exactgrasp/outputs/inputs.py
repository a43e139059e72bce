"""Reading input files (docs/design.md: ``{"vertices": [[x, y], ...], "mu": M, "fingers": n}``)
and applying the command line to them (:func:`resolve`).

JSON numbers are read exactly from their decimal text (0.1 is 1/10); NaN, Infinity, duplicate
keys, unknown or missing fields, non-UTF-8 bytes and oversized files are refused with an
InputError naming the file and the field. A file is any readable path (a regular file, a device,
a pipe) or ``-`` for standard input; at most ``limits.max_file_bytes`` + 1 bytes are ever read
from it. A UTF-8 byte-order mark at the start is skipped. Every size limit comes from one
limits.Limits value, passed in (the defaults: ``Limits()``).
"""

from __future__ import annotations

import contextlib
import functools
import json
import os
import re
import stat
import sys
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

from exactgrasp.errors import InputError, InputTypeError, shown
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.limits import DEFAULT_LIMITS, MAX_FILE_BYTES, Limits
from exactgrasp.core.numbers import exact
from exactgrasp.core.polygon import Polygon, make_polygon
from exactgrasp.structure import label_order, plural

__all__ = ["Problem", "Request", "load_problem", "load_request", "parse_problem", "read_source",
           "resolve", "naming", "parse_edges", "parse_whole", "ALL_EDGES", "source_name",
           "source_stem", "output_dir",
           "MAX_FILE_BYTES", "DEFAULT_FINGERS", "STDIN"]

# MAX_FILE_BYTES (limits.py) is the default of Limits.max_file_bytes.
#: Number of fingers when neither the file nor the command line gives fingers or edges (the
#: paper's example holds its object with 3; every polygon has at least 3 edges).
DEFAULT_FINGERS = 3
#: The file name that means standard input.
STDIN = "-"
#: ``--edges all``: every combination, whatever the file's ``edges`` say.
ALL_EDGES = "all"

_FIELDS = {"vertices", "mu", "fingers", "edges", "name"}


@dataclass(frozen=True)
class Problem:
    """An input file, read: the polygon, one mu per edge, and the file's fingers, edges and name
    (None where it has none).

    ``polygon`` is the :class:`~exactgrasp.core.polygon.Polygon`, ``mus`` one exact friction
    coefficient per edge, ``fingers`` and ``edges`` what the file says (the command line may
    override them: :func:`resolve`), ``name`` the file's ``name`` field.

    Example:
        >>> from exactgrasp.outputs.inputs import parse_problem
        >>> p = parse_problem('{"vertices": [[2, 7], [2, 2], [13, 2], [8, 7]], "mu": 0.5, '
        ...                   '"edges": [1, 2, 4]}', "paper.json")
        >>> p.mus[0], p.fingers, p.edges, p.name
        (Fraction(1, 2), None, (1, 2, 4), None)
    """

    polygon: Polygon
    mus: tuple[Fraction, ...]
    fingers: int | None
    edges: tuple[int, ...] | None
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


def _int_text(s: str, max_digits: int):
    # checked before int(): Python's own int-str limit would raise ValueError at 4300 digits
    if len(s.lstrip("-")) > max_digits:
        raise InputError(f"the integer {s[:30]}... has more than {plural(max_digits, 'digit')}")
    return int(s)


def parse_problem(text: str, source: str = "input", *,
                  limits: Limits = DEFAULT_LIMITS) -> Problem:
    """Parse the JSON text of an input file, every number and the polygon's size within ``limits``.

    Args:
        text: the file's text: an object with ``vertices``, ``mu`` and optionally ``fingers``,
            ``edges`` and ``name``; numbers are read exactly from their text (``0.1`` is 1/10).
        source: what the text is called in error messages (the file name).
        limits: the size limits.

    Returns:
        A Problem: ``polygon``, ``mus`` (one per edge), ``fingers``, ``edges`` and ``name``
        (None where the file has none).

    Raises:
        InputError: bad JSON, a missing or unknown field, a bad polygon or value, or one
            beyond ``limits`` (the message names ``source`` and the field).

    Example:
        >>> from exactgrasp import parse_problem
        >>> p = parse_problem('{"vertices": [[0, 0], [1, 0], [0, 1]], "mu": 0.25, "fingers": 2}')
        >>> p.mus, p.fingers, len(p.polygon.edges)
        ((Fraction(1, 4), Fraction(1, 4), Fraction(1, 4)), 2, 3)
    """
    if not isinstance(source, str):
        raise InputTypeError(f"source: {shown(source)} is not a string")
    if not isinstance(text, (str, bytes, bytearray)):
        raise InputTypeError(f"{source}: the text {shown(text)} is not a string")
    if not isinstance(limits, Limits):
        raise InputTypeError(f"limits: {shown(limits)} is not a Limits")
    try:
        data = json.loads(text, parse_float=_Decimal,
                          parse_int=functools.partial(_int_text, max_digits=limits.max_digits),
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
    polygon = make_polygon(data["vertices"], limits=limits, source=source)
    mu = data["mu"]
    if isinstance(mu, (dict, type(None))):
        raise InputError(f"{source}: 'mu' must be a number or a list of numbers")
    mus = friction_coefficients(mu, len(polygon.edges), source=f"{source}: mu", limits=limits)
    fingers = data.get("fingers")
    if fingers is not None:
        fingers = _whole(fingers, f"{source}: fingers", limits)
    edges = data.get("edges")
    if edges is not None:
        if not isinstance(edges, list):
            raise InputError(f"{source}: 'edges' must be a list of edge labels")
        if not edges:
            raise InputError(f"{source}: edges: the list names no edge (leave 'edges' out to "
                             f"analyse every combination)")
        edges = label_order(_whole(e, f"{source}: edges", limits) for e in edges)
    name = data.get("name")
    if name is not None and not isinstance(name, str):
        raise InputError(f"{source}: 'name' must be a string")
    return Problem(polygon, mus, fingers, edges, name)


def _whole(v, what: str, limits: Limits) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, str)):
        raise InputError(f"{what}: {shown(v)} is not a whole number")
    q = exact(v, what, limits=limits)
    if q.denominator != 1:
        raise InputError(f"{what}: {shown(v, as_str=True)} is not a whole number")
    return int(q)


def source_name(path) -> str:
    """How an input is named in messages: its path, or ``<stdin>`` for ``-``.

    Args:
        path: the input's name as given (a str or a Path).

    Returns:
        The name, a str.

    Example:
        >>> from exactgrasp.outputs.inputs import source_name
        >>> source_name("-"), source_name("examples/paper.json")
        ('<stdin>', 'examples/paper.json')
    """
    return "<stdin>" if str(path) == STDIN else str(path)


def source_stem(path) -> str:
    """The stem of an input for names of written files: ``stdin`` for ``-``.

    Args:
        path: the input's name as given (a str or a Path).

    Returns:
        The file name without its folder and suffix.

    Example:
        >>> from exactgrasp.outputs.inputs import source_stem
        >>> source_stem("-"), source_stem("examples/paper.json")
        ('stdin', 'paper')
    """
    return "stdin" if str(path) == STDIN else Path(path).stem


def read_source(path, limit: int | None = None) -> bytes:
    """The bytes of ``path`` (``-``: standard input), refused beyond ``limit`` (MAX_FILE_BYTES).

    At most ``limit + 1`` bytes are read from any source, so a device such as /dev/zero or an
    endless pipe costs no more than a file at the limit.

    Args:
        path: the file's name (``-``: standard input).
        limit: the largest size read, in bytes (None: MAX_FILE_BYTES).

    Returns:
        The bytes.

    Raises:
        InputError: no such file, a directory, no permission, another read error, or more
            than ``limit`` bytes; the message names the file.

    Example:
        >>> import os, tempfile
        >>> path = os.path.join(tempfile.mkdtemp(), "square.json")
        >>> with open(path, "w") as f:
        ...     _ = f.write('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/3"}')
        >>> from exactgrasp.outputs.inputs import read_source
        >>> read_source(path)[:14]
        b'{"vertices": ['
    """
    limit = MAX_FILE_BYTES if limit is None else limit
    name = source_name(path)
    raise_it = "(raise the limit with --max-file-bytes)"
    try:
        if str(path) == STDIN:
            if sys.stdin is None:
                raise InputError(f"{name}: standard input is closed")
            raw = sys.stdin.buffer.read(limit + 1)
        else:
            with open(path, "rb") as f:
                st = os.fstat(f.fileno())
                if stat.S_ISREG(st.st_mode) and st.st_size > limit:
                    raise InputError(f"{name}: the file has {plural(st.st_size, 'byte')}, more "
                                     f"than {limit} {raise_it}")
                raw = f.read(limit + 1)
    except FileNotFoundError:
        raise InputError(f"{name}: no such file") from None
    except IsADirectoryError:
        raise InputError(f"{name}: is a directory, not an input file") from None
    except PermissionError:
        raise InputError(f"{name}: permission denied") from None
    except OSError as e:
        raise InputError(f"{name}: cannot read ({e.strerror or e})") from None
    if len(raw) > limit:
        raise InputError(f"{name}: more than {plural(limit, 'byte')} {raise_it}")
    return raw


def load_problem(path: str, *, limits: Limits = DEFAULT_LIMITS) -> Problem:
    """Read and validate an input file within ``limits``.

    Args:
        path: the file's name; ``-`` reads standard input. No more than
            ``limits.max_file_bytes`` bytes plus one are read.
        limits: the size limits.

    Returns:
        The Problem, as :func:`parse_problem` gives it.

    Raises:
        InputError: the file cannot be read, is larger than ``limits.max_file_bytes``, or
            its content is not a valid input (the message names the file).

    Example:
        >>> import os, tempfile
        >>> from exactgrasp import load_problem
        >>> path = os.path.join(tempfile.mkdtemp(), "square.json")
        >>> with open(path, "w") as f:
        ...     _ = f.write('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/3"}')
        >>> load_problem(path).polygon.area
        Fraction(1, 1)
    """
    if not isinstance(path, (str, os.PathLike)):
        raise InputTypeError(f"path: {shown(path)} is not a file name")
    if not isinstance(limits, Limits):
        raise InputTypeError(f"limits: {shown(limits)} is not a Limits")
    name = source_name(path)
    raw = read_source(path, limits.max_file_bytes)
    try:
        text = raw.decode("utf-8-sig")  # skips one byte-order mark at the start
    except UnicodeDecodeError as e:
        raise InputError(f"{name}: not UTF-8 text (byte {e.start})") from None
    if not text.strip():
        raise InputError(f"{name}: the file is empty")
    return parse_problem(text, name, limits=limits)


# ------------------------------------------------------------------ the command line over the file

@dataclass(frozen=True)
class Request:
    """What to analyse: a problem with the command line applied (see :func:`resolve`).

    ``problem`` is the file as read, ``source`` its name in messages, ``mus`` the friction
    coefficients (``--mu`` or the file's), ``fingers`` the number of fingers, and ``edges``
    the one combination to analyse in label order (None: every combination of ``fingers``
    edges).

    Example:
        >>> from exactgrasp.outputs.inputs import parse_problem
        >>> p = parse_problem('{"vertices": [[2, 7], [2, 2], [13, 2], [8, 7]], "mu": 0.5, '
        ...                   '"edges": [1, 2, 4]}', "paper.json")
        >>> from exactgrasp.outputs.inputs import resolve
        >>> r = resolve(p, "paper.json")
        >>> r.fingers, r.edges, r.source
        (3, (1, 2, 4), 'paper.json')
    """

    problem: Problem
    source: str
    mus: tuple[Fraction, ...]
    fingers: int
    edges: tuple[int, ...] | None


# re.ASCII: the digits 0-9 only, as in the input files (int() also reads "1_0" as 10 and
# Arabic-Indic or full-width digits)
_WHOLE = re.compile(r"[+-]?[0-9]+", re.ASCII)


def parse_whole(text: str, what: str = "value") -> int:
    """The whole number written in ``text`` (an option's value): an optional sign and the
    ASCII digits 0-9, blanks around it allowed; else InputError (a ValueError) naming ``what``.
    At most 4000 digits, below Python's own int-str limit.

    Args:
        text: the text typed.
        what: what the text is called in the message (the option, e.g. ``--fingers``).

    Returns:
        The int.

    Raises:
        InputError: not a whole number of ASCII digits, or more than 4000 of them.

    Example:
        >>> from exactgrasp.outputs.inputs import parse_whole
        >>> parse_whole(" +42 ", "--fingers")
        42
        >>> parse_whole("1_0", "--fingers")
        Traceback (most recent call last):
        ...
        exactgrasp.errors.InputError: --fingers: '1_0' is not a whole number (digits 0-9)
    """
    s = text.strip() if isinstance(text, str) else None
    if s is None or not _WHOLE.fullmatch(s) or len(s.lstrip("+-").lstrip("0")) > 4000:
        raise InputError(f"{what}: {shown(text)} is not a whole number (digits 0-9)")
    return int(s)


def parse_edges(text: str) -> tuple[int, ...]:
    """The labels of ``--edges 1,2,4`` as typed (resolve puts them in label order; range and
    repetition are checked by the analysis).

    Args:
        text: the option's value, labels separated by commas (blanks allowed).

    Returns:
        The labels, in the order typed.

    Raises:
        InputError: no label, or a part that is not a whole number (the message names
            ``--edges``).

    Example:
        >>> from exactgrasp.outputs.inputs import parse_edges
        >>> parse_edges("4, 2,1")
        (4, 2, 1)
    """
    parts = [p.strip() for p in text.split(",")]
    if not any(parts):
        raise InputError(f"--edges: {text!r} names no edge (e.g. --edges 1,2,4)")
    try:
        return tuple(parse_whole(p) for p in parts)
    except InputError:
        raise InputError(f"--edges: {text!r} is not a comma-separated list of edge labels "
                         f"(e.g. --edges 1,2,4, or --edges {ALL_EDGES})") from None


def resolve(problem: Problem, source: str, *, fingers=None, edges=None, mu=None,
            limits: Limits = DEFAULT_LIMITS) -> Request:
    """Apply the command line's ``--fingers``, ``--edges`` and ``--mu`` to ``problem``.

    The command line overrides the file:

    * ``--mu`` replaces the file's ``mu``;
    * ``--edges`` chooses the one combination and so the number of fingers (``--fingers``, if
      also given, must agree);
    * ``--fingers N`` alone analyses N fingers; the file's ``edges`` are kept when they name N
      edges and dropped otherwise (every combination of N edges);
    * with neither, the file decides: ``fingers`` and ``edges`` (which must then agree), or
      ``edges`` alone (their number is the number of fingers), or ``fingers`` alone (every
      combination); with none of them, DEFAULT_FINGERS (3) fingers on every combination.

    * ``--edges all`` analyses every combination again: of ``--fingers`` N if given, else of
      the file's ``fingers`` or of as many edges as the file's ``edges`` name.

    Edge labels are taken in label order (``4,2,1`` is the combination 1-2-4), so the answer
    does not depend on the order they were typed in.
    ``edges`` is text (``"1,2,4"``, ``"all"``) or a sequence of labels; ``fingers`` and ``mu``
    are exact
    numbers or their text (within ``limits``). Labels and finger counts are range-checked by
    the analysis; run it inside :func:`naming` so that its errors name the file.

    Args:
        problem: the input file, read (:func:`parse_problem`, :func:`load_problem`).
        source: the file's name, for the messages and the Request.
        fingers: ``--fingers`` (None: not given).
        edges: ``--edges`` (None: not given).
        mu: ``--mu`` (None: not given), one coefficient for every edge.
        limits: the size limits.

    Returns:
        The :class:`Request`.

    Raises:
        InputError: a value that is not a whole number or an exact mu, or ``--edges`` and
            ``--fingers`` (or the file's ``edges`` and ``fingers``) that disagree; the message
            names ``source``.

    Example:
        >>> from exactgrasp.outputs.inputs import parse_problem
        >>> p = parse_problem('{"vertices": [[2, 7], [2, 2], [13, 2], [8, 7]], "mu": 0.5, '
        ...                   '"edges": [1, 2, 4]}', "paper.json")
        >>> from exactgrasp.outputs.inputs import resolve
        >>> r = resolve(p, "paper.json", edges="4,2,1", mu="1/3")
        >>> r.fingers, r.edges, r.mus[0]
        (3, (1, 2, 4), Fraction(1, 3))
        >>> resolve(p, "paper.json", fingers=3, edges="all").edges is None  # every combination
        True
    """
    with naming(source):
        return _resolve(problem, source, fingers, edges, mu, limits)


def load_request(path, *, fingers=None, edges=None, mu=None,
                 limits: Limits = DEFAULT_LIMITS) -> Request:
    """The input file ``path`` (``-``: standard input) with the command line's ``fingers``,
    ``edges`` and ``mu`` applied: :func:`load_problem`, then :func:`resolve`. The one way a
    command (analyze, compare, plot, html) turns its input and options into a Request.

    Args:
        path: the input file's name (``-``: standard input).
        fingers: ``--fingers`` (None: not given).
        edges: ``--edges`` (None: not given).
        mu: ``--mu`` (None: not given).
        limits: the size limits.

    Returns:
        The :class:`Request`, its ``source`` the file's name.

    Raises:
        InputError: the file cannot be read or is not a valid input, or the options do not
            fit it (the message names the file).

    Example:
        >>> import os, tempfile
        >>> path = os.path.join(tempfile.mkdtemp(), "square.json")
        >>> with open(path, "w") as f:
        ...     _ = f.write('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/3"}')
        >>> from exactgrasp.outputs.inputs import load_request
        >>> r = load_request(path, edges="3,1")
        >>> r.fingers, r.edges, r.mus[0]
        (2, (1, 3), Fraction(1, 3))
    """
    problem = load_problem(path, limits=limits)
    return resolve(problem, source_name(path), fingers=fingers, edges=edges, mu=mu,
                   limits=limits)


def _resolve(problem: Problem, source: str, fingers, edges, mu, limits: Limits) -> Request:
    mus = problem.mus
    if mu is not None:
        mus = friction_coefficients(mu, len(problem.polygon.edges), source="--mu",
                                    limits=limits)
    n = None if fingers is None else _whole(fingers, "--fingers", limits)
    file_edges = problem.edges
    if isinstance(edges, str) and edges.strip() == ALL_EDGES:
        # every combination: of --fingers, else of the file's count (its 'fingers' or edges)
        if n is None:
            n = problem.fingers if problem.fingers is not None else (
                len(file_edges) if file_edges is not None else DEFAULT_FINGERS)
        return Request(problem, source, mus, n, None)
    if edges is not None:
        labels = parse_edges(edges) if isinstance(edges, str) else label_order(edges)
        if not isinstance(labels, tuple):
            raise InputError(f"--edges: {shown(edges)} is not a list of edge labels")
        if n is not None and n != len(labels):
            typed = ",".join(str(e) for e in labels)
            raise InputError(f"--edges {typed} names {plural(len(labels), 'edge')} but --fingers "
                             f"is {n}")
        return Request(problem, source, mus, len(labels), label_order(labels))
    if n is not None:
        keep = file_edges is not None and len(file_edges) == n
        return Request(problem, source, mus, n, file_edges if keep else None)
    n, labels = problem.fingers, file_edges
    if labels is not None and n is not None and n != len(labels):
        raise InputError(f"'edges' names {plural(len(labels), 'edge')} but 'fingers' is {n}")
    if n is None:
        n = len(labels) if labels is not None else DEFAULT_FINGERS
    return Request(problem, source, mus, n, labels)


@contextlib.contextmanager
def naming(source: str):
    """Let every InputError raised inside name ``source`` (prefixed unless it already does).

    Args:
        source: the name to put in front of the message (a file name).

    Returns:
        A context manager.

    Raises:
        InputError: the one raised inside, of the same class, its message naming ``source``.

    Example:
        >>> from exactgrasp.outputs.inputs import naming, parse_whole
        >>> with naming("paper.json"):
        ...     parse_whole("x", "--fingers")
        Traceback (most recent call last):
        ...
        exactgrasp.errors.InputError: paper.json: --fingers: 'x' is not a whole number (digits 0-9)
    """
    try:
        yield
    except InputError as e:
        if str(e).startswith(f"{source}: "):
            raise
        raise type(e)(f"{source}: {e}") from None


def output_dir(path) -> Path:
    """The directory ``path`` for written files (``--out``), created if needed.

    Args:
        path: the directory's name; missing parents are created too.

    Returns:
        The directory as a :class:`~pathlib.Path`.

    Raises:
        InputError: ``path`` exists and is not a directory, or cannot be created (the
            message names ``--out``).

    Example:
        >>> import os, tempfile
        >>> from exactgrasp.outputs.inputs import output_dir
        >>> out = output_dir(os.path.join(tempfile.mkdtemp(), "plots", "square"))
        >>> out.name, out.is_dir()
        ('square', True)
    """
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out: {out} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise InputError(f"--out: cannot create {out} ({e.strerror or e})") from None
    return out

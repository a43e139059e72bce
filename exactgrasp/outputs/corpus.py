"""A deterministic generator of exact input polygons for golden corpora (``exactgrasp corpus``).

Input ``i`` of a corpus with seed ``S`` is drawn from its own random stream,
``random.Random("exactgrasp-corpus/S/i")`` (seeded through SHA-512 of that text, the same on
every platform and Python version), and only integer draws are made from it (``randrange``,
``choice``): no float is ever computed, so the same seed gives the same bytes everywhere. Its
kind is ``kinds[i % len(kinds)]`` (by default every kind, many-fingers only when ``fingers``
has a count of 4 to 6: :func:`corpus_kinds`); its finger count is drawn from ``fingers`` (2
and 3 fingers for every kind but many-fingers, all of them when there is none, 4 to 6 for
many-fingers, see :func:`_fingers`) with the
weights given, by default falling by 4 per finger (cost and file size grow about tenfold per
finger: section "Scale" of the README). Every coordinate and friction coefficient is exact: a JSON integer or a string
("2000000007/2", "3e-9", "1/10000000000"), read exactly by :mod:`exactgrasp.outputs.inputs`.

Each drawn input is checked as a user's file would be (:func:`exactgrasp.outputs.inputs.parse_problem`:
simple polygon, nonzero area, valid mu) and against the work limits of the analysis
(:func:`exactgrasp.core.analysis.analyze` without pieces refuses what ``estimated_seconds`` puts
beyond its limits); with ``max_pieces``, an input with a candidate of more pieces than that
(2·C(m, 2) pieces V^1_qr, V^2_qr for m span vectors, eqs. 25-26) is refused too: the size of a
golden file grows with its pieces (about 16 kB a piece at 4 fingers). A refused polygon is
followed by the next draw from the same stream (the finger count has a stream of its own and
stays), so the result stays deterministic.

Kinds (:data:`KINDS`): random convex polygons, star-shaped non-convex ones, near-ties (a
mirror-symmetric polygon, whose mirror pieces tie exactly, with one vertex moved by 10^-k,
drawn again until two inscribed radii differ by less than 10^-6 and are not equal, decided
exactly),
parallel boundary edges (zonogons: opposite edges parallel, so the paper's parallel
hyperplanes P_q ∥ P_r appear), frictionless edges (mu = 0 on some edges), coordinates near 10^9
and near 10^-9 (as exact decimal and fraction strings), nearly parallel edges (a zonogon with
one vertex moved by 10^-k) and 4 to 6 fingers on small polygons.
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.limits import DEFAULT_LIMITS, Limits
from exactgrasp.errors import GraspError, InputError

__all__ = ["KINDS", "CorpusInput", "generate", "corpus_kinds", "finger_weights", "write_inputs",
           "remove_stale", "INPUTS", "DEFAULT_FINGERS", "MAX_ATTEMPTS"]

#: The kinds of input, in the order they take turns.
KINDS = ("convex", "star", "near-tie", "parallel", "frictionless", "coords-1e9",
         "coords-1e-9", "nearly-parallel", "many-fingers")

#: Finger counts drawn from when none are given.
DEFAULT_FINGERS = (2, 3, 4)

#: The folder of the output directory that holds the generated inputs.
INPUTS = "inputs"

#: Draws per input before the generator gives up (none of the kinds comes close: a draw is
#: refused only for a rare degenerate polygon or for ``max_pieces``).
MAX_ATTEMPTS = 2000

_DESCRIPTION = {
    "convex": "random convex polygon",
    "star": "star-shaped non-convex polygon",
    "near-tie": "mirror-symmetric polygon with one vertex moved by 10^-{k}: two radii "
                "closer than 10^-6",
    "parallel": "zonogon: opposite edges parallel",
    "frictionless": "convex polygon with frictionless edges (mu = 0)",
    "coords-1e9": "convex polygon with coordinates near 10^9",
    "coords-1e-9": "convex polygon with coordinates near 10^-9",
    "nearly-parallel": "zonogon with one vertex moved across an edge by about 10^-{k}: nearly "
                       "parallel edges",
    "many-fingers": "small convex polygon, one finger per edge",
}

# Primitive integer directions sorted by angle from 0 to 2 pi (star-shaped polygons).
_DIRECTIONS = ((1, 0), (3, 1), (2, 1), (1, 1), (1, 2), (1, 3), (0, 1), (-1, 3), (-1, 2),
               (-1, 1), (-2, 1), (-3, 1), (-1, 0), (-3, -1), (-2, -1), (-1, -1), (-1, -2),
               (-1, -3), (0, -1), (1, -3), (1, -2), (1, -1), (2, -1), (3, -1))
_MUS = ("1/4", "1/3", "1/2", "2/3", "1", "3/10")


@dataclass(frozen=True)
class CorpusInput:
    """One generated input: its file stem, kind, finger count and the exact JSON text.

    Example:
        >>> c = generate(1, 7, [2])[0]
        >>> c.stem, c.kind, c.fingers, c.golden_name
        ('s7-0000-convex', 'convex', 2, 's7-0000-convex-2f.json')
    """

    stem: str
    kind: str
    fingers: int
    text: str

    @property
    def golden_name(self) -> str:
        """The name of its golden file, ``<stem>-<n>f.json``."""
        return f"{self.stem}-{self.fingers}f.json"


def generate(count: int, seed: int, fingers=None, kinds: Sequence[str] | None = None, *,
             max_pieces: int | None = None, limits: Limits = DEFAULT_LIMITS
             ) -> list[CorpusInput]:
    """The first ``count`` inputs of the corpus with ``seed`` (see the module docstring).

    ``fingers``: finger counts (``[2, 3, 4]``, weights 4 times smaller per finger) or
    ``(count, weight)`` pairs (``[(2, 8), (3, 1)]``: 2 fingers 8 times as often as 3).
    Input ``i`` depends only on ``seed``, ``i``, its kind and ``fingers``: a corpus of 200
    starts with the corpus of 100 when both have the same kinds and finger counts. Each input
    is checked against ``limits``, as ``analyze`` would.

    Args:
        count: how many inputs, at least 1.
        seed: the corpus's seed, a whole number >= 0.
        fingers: finger counts or ``(count, weight)`` pairs; None for DEFAULT_FINGERS.
        kinds: the kinds that take turns (:data:`KINDS`); None for :func:`corpus_kinds`'s
            default.
        max_pieces: refuse inputs with a candidate of more pieces than this, if given.
        limits: the work limits each input must keep.

    Returns:
        The :class:`CorpusInput` list, input 0 first.

    Raises:
        InputError: a bad ``count``, ``seed``, ``fingers`` or ``kinds``, or no valid draw
            in MAX_ATTEMPTS for an input.

    Example:
        >>> inputs = generate(2, 7, [2])
        >>> [(c.stem, c.fingers) for c in inputs]
        [('s7-0000-convex', 2), ('s7-0001-star', 2)]
        >>> json.loads(inputs[0].text)["vertices"]
        [[9, 10], [10, 0], [0, 11], [5, 12]]
    """
    weights = finger_weights(DEFAULT_FINGERS if fingers is None else fingers,
                             limits.max_fingers)
    if isinstance(count, bool) or not isinstance(count, int) or count < 1:
        raise InputError(f"--count: {count!r} is not a positive number of inputs")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InputError(f"--seed: {seed!r} is not a whole number >= 0")
    kinds = corpus_kinds(kinds, weights)
    width = max(4, len(str(count - 1)))
    return [_input(seed, i, kinds[i % len(kinds)], weights, width, max_pieces=max_pieces,
                   limits=limits)
            for i in range(count)]


def corpus_kinds(kinds: Sequence[str] | None, fingers: tuple[tuple[int, int], ...]
                 ) -> tuple[str, ...]:
    """The kinds that take turns: ``kinds``, or when None every kind, many-fingers only when
    ``fingers`` (:func:`finger_weights` pairs) has a count of 4 or more. many-fingers given in
    ``kinds`` without such a count is an InputError: it has 4 to 6 fingers, one per edge.

    Args:
        kinds: the kinds asked for, or None.
        fingers: the ``(count, weight)`` pairs of :func:`finger_weights`.

    Returns:
        The kinds as a tuple, in their order.

    Raises:
        InputError: no kind, an unknown kind, or many-fingers without a count of 4 or more.

    Example:
        >>> corpus_kinds(["star", "convex"], ((2, 1),))
        ('star', 'convex')
        >>> ["many-fingers" in corpus_kinds(None, ((n, 1),)) for n in (2, 4)]
        [False, True]
    """
    many = any(n >= 4 for n, _ in fingers)
    if kinds is None:
        return tuple(k for k in KINDS if many or k != "many-fingers")
    kinds = tuple(kinds)
    if not kinds:
        raise InputError("--kinds: no kind given")
    for k in kinds:
        if k not in KINDS:
            raise InputError(f"--kinds: unknown kind {k!r} (known: {', '.join(KINDS)})")
    if "many-fingers" in kinds and not many:
        given = ",".join(str(n) for n, _ in fingers)
        raise InputError(f"--kinds: many-fingers has 4 to 6 fingers and --fingers ({given}) "
                         f"has none of them; add one to --fingers or leave many-fingers out "
                         f"of --kinds")
    return kinds


def finger_weights(fingers, top: int) -> tuple[tuple[int, int], ...]:
    """``(count, weight)`` pairs of finger counts given as counts or as pairs (see
    :func:`generate`); weights of plain counts fall by 4 per finger (4^(largest - n)).

    Args:
        fingers: finger counts, ``(count, weight)`` pairs, or both.
        top: the largest finger count allowed (the limits' ``max_fingers``).

    Returns:
        The ``(count, weight)`` pairs in the order given.

    Raises:
        InputError: none given, a count outside 2..top or given twice, or a weight that is
            not a positive whole number.

    Example:
        >>> finger_weights([2, 3, 4], 6), finger_weights([(2, 8), (3, 1)], 6)
        (((2, 16), (3, 4), (4, 1)), ((2, 8), (3, 1)))
    """
    items = list(fingers)
    if not items:
        raise InputError("--fingers: no finger count given")
    pairs = [tuple(x) if isinstance(x, (tuple, list)) else (x, None) for x in items]
    plain = [n for n, w in pairs if w is None]
    high = max((n for n in plain if isinstance(n, int)), default=0)
    out = []
    for n, w in pairs:
        if isinstance(n, bool) or not isinstance(n, int) or not 2 <= n <= top:
            raise InputError(f"--fingers: {n!r} is not a finger count from 2 to {top} "
                             f"(raise the limit with --max-fingers)")
        if w is None:
            w = 4 ** (high - n)
        if isinstance(w, bool) or not isinstance(w, int) or w < 1:
            raise InputError(f"--fingers: weight {w!r} of {n} fingers is not a positive "
                             f"whole number")
        if n in dict(out):
            raise InputError(f"--fingers: {n} is given twice")
        out.append((n, w))
    return tuple(out)


def _input(seed: int, i: int, kind: str, fingers: tuple[tuple[int, int], ...], width: int, *,
           max_pieces: int | None, limits: Limits) -> CorpusInput:
    from exactgrasp.core import analysis
    from exactgrasp.outputs.inputs import parse_problem

    # the finger count from a stream of its own: a refused polygon does not change it
    n = _fingers(random.Random(f"exactgrasp-corpus/{seed}/{i}/fingers"), kind, fingers)
    rng = random.Random(f"exactgrasp-corpus/{seed}/{i}")
    stem = f"s{seed}-{i:0{width}d}-{kind}"
    for _ in range(MAX_ATTEMPTS):
        vertices, mu, desc = _draw(rng, kind, n)
        doc = {"name": f"{desc} ({kind}, seed {seed}, input {i})", "vertices": vertices,
               "mu": mu, "fingers": n}
        text = json.dumps(doc) + "\n"
        try:
            prob = parse_problem(text, stem, limits=limits)
            # the limits a user's `analyze` meets, with the CPU-time estimate (which analyze
            # without pieces does not apply)
            analysis.check_work(len(prob.polygon.edges), n, limits)
            cands = analysis.analyze(prob.polygon, prob.mus, n, pieces=False,
                                     limits=limits).candidates
        except GraspError:
            continue  # a degenerate draw or one beyond the limits: draw again
        if max_pieces is not None and any(len(c.rays) * (len(c.rays) - 1) > max_pieces
                                          for c in cands):
            continue
        if kind == "near-tie" and not _has_near_tie(prob, n, limits):
            continue
        return CorpusInput(stem, kind, n, text)
    raise InputError(f"corpus: input {i} ({kind}): no valid input in {MAX_ATTEMPTS} draws "
                     f"(is --max-pieces too small?)")


#: A near-tie: two inscribed radii of one golden file that differ, by less than this.
NEAR_TIE = Fraction(1, 10 ** 6)


def _has_near_tie(prob, n: int, limits: Limits) -> bool:
    """Whether two full-dimensional pieces of the analysis have radii r != r' with
    |r - r'| < NEAR_TIE. Floats only propose the pairs (neighbours in float order); the
    comparison that decides is exact."""
    from exactgrasp.core import analysis

    res = analysis.analyze(prob.polygon, prob.mus, n, limits=limits)
    radii = sorted({p.radius for c in res.candidates for p in c.pieces if p.ball is not None},
                   key=float)
    return any(a != b and abs(b - a) < NEAR_TIE for a, b in zip(radii, radii[1:]))


def _fingers(rng: random.Random, kind: str, fingers: tuple[tuple[int, int], ...]) -> int:
    """many-fingers takes the counts of 4 to 6 (corpus_kinds makes sure there is one); every
    other kind the
    counts of 2 and 3 (all of them when there is none): with friction on every edge a candidate
    has 130 to 400 pieces at 4 fingers and 550 to 1600 at 5 (12 to 20 and 24 to 40 span
    vectors), megabytes each, while many-fingers' frictionless edges keep them few."""
    if kind == "many-fingers":
        return _weighted(rng, tuple((n, w) for n, w in fingers if n >= 4))
    return _weighted(rng, tuple((n, w) for n, w in fingers if n <= 3) or fingers)


def _weighted(rng: random.Random, choices: tuple[tuple[int, int], ...]) -> int:
    k = rng.randrange(sum(w for _, w in choices))  # an integer draw: no float anywhere
    for n, w in choices:
        if k < w:
            return n
        k -= w
    raise AssertionError("unreachable: k < the sum of the weights")


# ------------------------------------------------------------------------------ the kinds

def _draw(rng: random.Random, kind: str, n: int):
    """(vertices, mu, description) of one draw of ``kind`` for ``n`` fingers."""
    v = _vertex_count(rng, kind, n)
    mu = rng.choice(_MUS)
    desc = _DESCRIPTION[kind]
    if kind == "convex":
        return _convex(rng, v), mu, desc
    if kind == "star":
        return _star(rng, v), mu, desc
    if kind == "near-tie":
        k = rng.randrange(6, 13)
        pts = _symmetric(rng, v)
        j = rng.randrange(len(pts))
        pts[j] = (pts[j][0] - Fraction(1, 10 ** k), pts[j][1])
        return [[_text(x), _text(y)] for x, y in pts], mu, desc.format(k=k)
    if kind == "parallel":
        return [[_text(x), _text(y)] for x, y in _zonogon(rng, v)], mu, desc
    if kind == "frictionless":
        mus = [rng.choice(("0", "0") + _MUS) for _ in range(v)]
        mus[rng.randrange(v)] = "0"
        return _convex(rng, v), mus, desc
    if kind == "coords-1e9":
        den = rng.choice((1, 2, 4, 5))
        pts = [(10 ** 9 + Fraction(x, den), 10 ** 9 + Fraction(y, den))
               for x, y in _convex_points(rng, v)]
        return [[_big(rng, c) for c in p] for p in pts], mu, desc
    if kind == "coords-1e-9":
        return [[_tiny(rng, c) for c in p] for p in _convex_points(rng, v)], mu, desc
    if kind == "nearly-parallel":
        k = rng.randrange(8, 13)
        pts = _zonogon(rng, v)
        j = rng.randrange(len(pts))
        # across the next edge, so that it tilts whatever its direction (a vertical move of a
        # vertex between two vertical edges left them exactly parallel)
        a, b = pts[j], pts[(j + 1) % len(pts)]
        dx, dy = b[0] - a[0], b[1] - a[1]
        step = Fraction(1, 10 ** k) / max(abs(dx), abs(dy))
        pts[j] = (a[0] - dy * step, a[1] + dx * step)
        return [[_text(x), _text(y)] for x, y in pts], mu, desc.format(k=k)
    if kind == "many-fingers":
        mus = [rng.choice(("0", "0", "1/4", "1/2")) for _ in range(v)]
        return _convex(rng, v), mus, desc
    raise InputError(f"--kinds: unknown kind {kind!r}")


def _vertex_count(rng: random.Random, kind: str, n: int) -> int:
    """Small polygons: the fewest vertices the kind allows (3, or 4 for star, parallel and
    nearly-parallel), at least n; one more half of the time at 2 fingers. A golden file has
    every combination of n edges, and at 3 fingers each one has about 25 pieces (some
    100 kB of JSON), at 4 fingers 100 to 400."""
    low = max(n, 4 if kind in ("star", "parallel", "nearly-parallel") else 3)
    if n == 2 and kind != "many-fingers":
        return rng.choice((low, low + 1))
    return low


def _text(q: Fraction):
    """An exact JSON value: an integer, else the fraction's string."""
    return int(q) if q.denominator == 1 else str(q)


def _big(rng: random.Random, q: Fraction) -> str:
    # near 10^9: a plain decimal ("1000000001.25") or a fraction ("4000000005/4")
    if rng.randrange(2) and 10 ** 4 % q.denominator == 0:
        whole, frac = divmod(q, 1)
        if frac == 0:
            return str(whole)
        digits = str(int(frac * 10 ** 4)).rjust(4, "0").rstrip("0")
        return f"{whole}.{digits}"
    return str(q)


def _tiny(rng: random.Random, c: int) -> str:
    # c * 10^-9 as "3e-9", "3/1000000000" or "0.000000003"
    style = rng.randrange(3)
    if c == 0:
        return "0"
    if style == 0:
        return f"{c}e-9"
    if style == 1:
        return f"{c}/1000000000"
    return "0." + str(c).rjust(9, "0")


def _convex(rng: random.Random, v: int):
    return [list(p) for p in _convex_points(rng, v)]


def _convex_points(rng: random.Random, v: int) -> list[tuple[int, int]]:
    """A strictly convex polygon with ``v`` integer vertices in [0, 12]^2, counter-clockwise
    from a random start (the hull of ``v`` random points, drawn until it has ``v`` vertices)."""
    size = 12
    while True:
        pts = {(rng.randrange(size + 1), rng.randrange(size + 1)) for _ in range(v)}
        hull = _hull(sorted(pts))
        if len(hull) == v:
            k = rng.randrange(v)
            out = hull[k:] + hull[:k]
            return out[::-1] if rng.randrange(2) else out  # either orientation


def _hull(pts: list[tuple[int, int]]) -> list[tuple[int, int]]:
    """Andrew's monotone chain, strict: collinear points are dropped (exact integers)."""
    if len(pts) < 3:
        return list(pts)

    def half(seq):
        out: list[tuple[int, int]] = []
        for p in seq:
            while len(out) >= 2 and _turn(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(pts[::-1])
    return lower[:-1] + upper[:-1]


def _turn(o, a, b) -> int:
    v = (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    return (v > 0) - (v < 0)


def _star(rng: random.Random, v: int):
    """Star-shaped around the origin and not convex: ``v`` directions in increasing angle, no
    gap of half a turn or more (so the origin is inside), each scaled by 1 to 5."""
    while True:
        idx = sorted(rng.sample(range(len(_DIRECTIONS)), v))
        dirs = [_DIRECTIONS[j] for j in idx]
        if any(_cross(dirs[j], dirs[(j + 1) % v]) <= 0 for j in range(v)):
            continue  # a gap of half a turn or more
        pts = [(d[0] * s, d[1] * s) for d, s in zip(dirs, (rng.randrange(1, 6) for _ in dirs))]
        turns = {_turn(pts[j - 1], pts[j], pts[(j + 1) % v]) for j in range(v)}
        if 1 in turns and -1 in turns:
            return [list(p) for p in pts]


def _cross(a, b) -> int:
    return a[0] * b[1] - a[1] * b[0]


def _symmetric(rng: random.Random, v: int) -> list[tuple[Fraction, Fraction]]:
    """A polygon symmetric about the line x = w: its mirror pieces tie exactly."""
    w, h = rng.randrange(1, 7), rng.randrange(2, 9)
    a, t = rng.randrange(1, w + 1), rng.randrange(1, 5)
    shapes = {
        3: [(0, 0), (2 * w, 0), (w, h)],
        4: [(0, 0), (2 * w, 0), (2 * w - a, h), (a, h)] if rng.randrange(2)
        else [(0, 0), (2 * w, 0), (2 * w, h), (0, h)],
        5: [(0, 0), (2 * w, 0), (2 * w, h), (w, h + t), (0, h)],
        6: [(0, 0), (2 * w, 0), (2 * w + t, h), (2 * w, 2 * h), (0, 2 * h), (-t, h)],
    }
    return [(Fraction(x), Fraction(y)) for x, y in shapes[min(v, 6)]]


def _zonogon(rng: random.Random, v: int) -> list[tuple[Fraction, Fraction]]:
    """A centrally symmetric convex polygon: edge vectors e_1..e_k, -e_1..-e_k in increasing
    angle (k = v // 2), so edge j and edge j + k are parallel; for odd ``v`` one edge is split
    at a rational point (two collinear edges)."""
    k = max(2, v // 2)
    upper = [d for d in _DIRECTIONS if d[1] > 0 or (d[1] == 0 and d[0] > 0)]
    idx = sorted(rng.sample(range(len(upper)), k))
    vecs = [(upper[j][0] * s, upper[j][1] * s)
            for j, s in zip(idx, (rng.randrange(1, 5) for _ in idx))]
    vecs += [(-x, -y) for x, y in vecs]
    pts, p = [], (Fraction(0), Fraction(0))
    for x, y in vecs:
        pts.append(p)
        p = (p[0] + x, p[1] + y)
    if v % 2:
        j = rng.randrange(len(pts))
        a, b = pts[j], pts[(j + 1) % len(pts)]
        s = Fraction(rng.randrange(1, 4), 4)
        pts.insert(j + 1, (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])))
    return pts



def write_inputs(inputs: Sequence[CorpusInput], out_dir, options: Sequence[str] = ()):
    """Write each input to ``out_dir/inputs/<stem>.json`` (atomically) and return the tasks
    (:class:`exactgrasp.outputs.cluster.Task`) of their golden files ``out_dir/<stem>-<n>f.json``.

    Args:
        inputs: the generated inputs (:func:`generate`).
        out_dir: the output directory (created if missing).
        options: extra options of ``exactgrasp golden`` for every task.

    Returns:
        One Task per input; an input whose file already holds its text is not rewritten.

    Raises:
        InputError: ``out_dir`` or a file in it cannot be written.

    Example:
        >>> import os, tempfile
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     tasks = write_inputs(generate(1, 7, [2]), tmp)
        ...     print(tasks[0].output, tasks[0].input, os.listdir(os.path.join(tmp, INPUTS)))
        s7-0000-convex-2f.json inputs/s7-0000-convex.json ['s7-0000-convex.json']
    """
    from exactgrasp.outputs.cluster import Task
    from exactgrasp.outputs.files import write_atomic
    from exactgrasp.outputs.inputs import output_dir

    folder = output_dir(output_dir(out_dir) / INPUTS)  # --out itself named in its error
    tasks = []
    for c in inputs:
        path = folder / f"{c.stem}.json"
        try:
            same = path.read_text(encoding="utf-8") == c.text
        except (OSError, UnicodeDecodeError):
            same = False
        if not same:  # an unchanged input keeps its file (and its time stamp)
            write_atomic(path, c.text)
        tasks.append(Task(c.golden_name, f"{INPUTS}/{c.stem}.json", c.text, c.fingers,
                          tuple(options)))
    return tasks


def _written_by(manifest: dict) -> list[str]:
    """The files in the output directory that an earlier ``exactgrasp corpus`` run listed in
    its manifest (golden files and ``inputs/<stem>.json``); names that are not such a file
    (another folder, ``..``) are not the run's and are left out."""
    from pathlib import PurePosixPath

    from exactgrasp.outputs.cluster import MANIFEST

    def plain(name) -> bool:
        return (isinstance(name, str) and name.endswith(".json") and name != MANIFEST
                and "\\" not in name and PurePosixPath(name).name == name
                and not name.startswith("."))

    out = []
    for e in manifest.get("tasks", []):
        if not isinstance(e, dict):
            continue
        if plain(e.get("output")):
            out.append(e["output"])
        folder, _, name = str(e.get("input")).partition("/")
        if folder == INPUTS and plain(name):
            out.append(f"{INPUTS}/{name}")
    return out


def remove_stale(inputs: Sequence[CorpusInput], out_dir) -> int:
    """Remove from ``out_dir`` the files an earlier corpus run there listed in its manifest
    (inputs and golden files) that ``inputs`` does not list: a run with other parameters (a
    smaller count, other kinds or seed) leaves only its own files beside its manifest. Files
    the old manifest does not list are not touched; a run with the same parameters removes
    nothing (it completes what is missing). Returns the number of files removed.

    Args:
        inputs: the inputs of this run.
        out_dir: the output directory, with the earlier run's ``manifest.json`` if any.

    Returns:
        The number of files removed (0 without a corpus manifest).

    Raises:
        InputError: a file of the earlier run cannot be removed.

    Example:
        >>> import json, tempfile
        >>> from pathlib import Path
        >>> from exactgrasp.outputs.cluster import MANIFEST, MANIFEST_SCHEMA
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     old = {"schema": MANIFEST_SCHEMA, "command": "corpus",
        ...            "tasks": [{"output": "old-2f.json", "input": "inputs/old.json"}]}
        ...     _ = Path(tmp, MANIFEST).write_text(json.dumps(old))
        ...     _ = Path(tmp, "old-2f.json").write_text("{}")
        ...     print(remove_stale(generate(1, 7, [2]), tmp), Path(tmp, "old-2f.json").exists())
        1 False
    """
    from pathlib import Path

    from exactgrasp.outputs.cluster import MANIFEST, MANIFEST_SCHEMA

    out = Path(out_dir)
    try:
        old = json.loads((out / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return 0  # none, or not one: nothing is known to be ours
    if not isinstance(old, dict) or old.get("schema") != MANIFEST_SCHEMA or \
            old.get("command") != "corpus":
        return 0
    keep = {c.golden_name for c in inputs} | {f"{INPUTS}/{c.stem}.json" for c in inputs}
    removed = 0
    for name in dict.fromkeys(_written_by(old)):
        if name in keep:
            continue
        try:
            (out / name).unlink()
        except FileNotFoundError:
            continue
        except OSError as e:
            raise InputError(f"--out: cannot remove {out / name}, a file of an earlier run "
                             f"({e.strerror or e})") from None
        removed += 1
    return removed


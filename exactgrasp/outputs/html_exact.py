"""The teaching page's exact side: the three-valued verdict at a point, the anchors, and the
exact numbers the page's script computes with (``exactgrasp html``; the script's arithmetic is
html_exact.js).

The verdict at finger positions l (arc lengths, exact), as the page shows it:

* ``not-held``: l is not in the GFPR (regions.in_gfpr: outside the box 0 <= l <= L, or every
  g_j(l) > 0, or every g_j(l) < 0): no internal force in the closed friction cones balances
  the object there.
* ``held`` (held with a margin): every finger strictly inside its edge (0 < l_i < L_i), some
  g_q(l) > 0 > g_r(l) (l in the interior of the union of the pieces, away from every P_j that
  bounds the GFPR), and force closure (epsilon.grasp_epsilon's status "force closure": the
  origin strictly inside the grasp wrench hull, epsilon > 0). Each condition is open, so a
  whole neighbourhood of l is held: the grasp has a margin.
* ``boundary``: in the GFPR but not held; the reasons say why the margin is zero:
  ``end:LABEL`` (the finger on edge LABEL at an end of its edge, a vertex of the object),
  ``plane:j`` (g_j(l) = 0 and no g has the other sign: P_j bounds the GFPR at l),
  ``epsilon:0`` (no force closure: the balancing internal forces leave some cone edge unused,
  or the wrenches are flat).

The page's script decides the same verdict exactly (rationals on BigInt and the terms of
numbers.Radical; force closure from the span vectors' supports and the rank of the wrenches),
and tests/test_html_browser.py checks that it equals :func:`verdict` at every anchor and at
random rational points.

Numbers go to the page as *terms*: ``[[m, "p/q"], ...]`` meaning sum p/q sqrt(m), m a product of
distinct elements of the coprime base of numbers.Radical (written as a decimal string). The
representation is unique, so a sum is zero iff every coefficient is zero after grouping by m;
every number of one page is exported by :func:`exact_data` in one pass, so all share one base.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.epsilon import grasp_epsilon
from exactgrasp.core.icr import cube_corners_l
from exactgrasp.core.numbers import Radical, to_exact
from exactgrasp.core.polygon import Polygon
from exactgrasp.core.regions import in_gfpr
from exactgrasp.outputs.report import icr_cube

__all__ = ["Verdict", "verdict", "anchors", "exact_data", "terms", "VERDICTS"]

VERDICTS = ("held", "boundary", "not-held")


@dataclass(frozen=True)
class Verdict:
    """The verdict at one point (module docstring): ``kind`` one of VERDICTS, ``reasons`` the
    codes of a zero margin (boundary) or of a failure (not-held: ``box``, ``all:+``,
    ``all:-``), ``pieces`` the names of the nonempty pieces containing l in the pipeline's
    order, ``signs`` the sign of every g_j(l).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> trapezoid = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(trapezoid, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> from exactgrasp.outputs.html_exact import verdict
        >>> v = verdict(trapezoid, c, ["0", "3", "3"])  # finger 1 at the vertex (2, 7)
        >>> v.kind, v.reasons, v.signs, v.epsilon_status
        ('boundary', ('end:1',), (-1, 1, -1, -1), 'force closure')
    """

    kind: str
    reasons: tuple[str, ...]
    pieces: tuple[str, ...]
    signs: tuple[int, ...]
    #: the exact epsilon status at l (epsilon.Epsilon.status), None outside the GFPR
    epsilon_status: str | None = None


def _in_box(l: Sequence[Radical], lengths2: Sequence[Fraction]) -> bool:
    return all(x >= 0 and x * x <= L2 for x, L2 in zip(l, lengths2))


def verdict(polygon: Polygon, c: Candidate, l: Sequence) -> Verdict:
    """The three-valued verdict at arc lengths ``l`` (exact numbers), every decision exact.

    In the GFPR (eqs. 22-23, regions.in_gfpr), strictly inside the box, off every bounding
    P_j (eqs. 13-21) and in force closure: ``held``; in the GFPR otherwise: ``boundary``;
    outside it: ``not-held`` (module docstring).

    Args:
        polygon: the object.
        c: the candidate (:func:`~exactgrasp.core.analysis.analyze_candidate`), with pieces.
        l: one arc length per finger, exact numbers or their text.

    Returns:
        The :class:`Verdict`.

    Raises:
        ValueError: ``l`` has not one coordinate per finger.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> trapezoid = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(trapezoid, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> from exactgrasp.outputs.html_exact import verdict
        >>> [verdict(trapezoid, c, l).kind for l in (["5/2", 3, 3], [0, 0, 0], [20, 0, 0])]
        ['held', 'not-held', 'not-held']
        >>> verdict(trapezoid, c, [0, 0, 0]).reasons, verdict(trapezoid, c, [20, 0, 0]).reasons
        (('all:-',), ('box',))
    """
    l = tuple(to_exact(x) for x in l)
    L2s = [e.length2 for e in c.edges]
    if len(l) != len(L2s):
        raise ValueError(f"l has {len(l)} coordinates; the candidate has {len(L2s)} fingers")
    if not _in_box(l, L2s):
        return Verdict("not-held", ("box",), (), ())
    signs = tuple(h.g_l(l).sign() for h in c.hyperplanes)
    s = [x / e.length for x, e in zip(l, c.edges)]
    pieces = tuple(pr.piece.name for pr in c.pieces
                   if not pr.piece.empty and pr.piece.contains_s(s))
    if not in_gfpr(c.hyperplanes, l):
        return Verdict("not-held", ("all:+",) if 1 in signs else ("all:-",), pieces, signs)
    reasons = [f"end:{e.label}" for x, e in zip(l, c.edges) if x == 0 or x * x == e.length2]
    if 1 not in signs or -1 not in signs:
        reasons += [f"plane:{h.label}" for h, sg in zip(c.hyperplanes, signs) if sg == 0]
    status = grasp_epsilon(polygon, c.mus, c.labels, s).status
    if status != "force closure":
        reasons.append("epsilon:0")
    return Verdict("boundary" if reasons else "held", tuple(reasons), pieces, signs, status)


def _signs_text(signs: Sequence[int]) -> str:
    return "(" + ", ".join("+" if x > 0 else "\u2212" for x in signs) + ")"


def anchors(c: Candidate) -> list[tuple[str, str, tuple[Radical, ...]]]:
    """The exact points the page's buttons snap to, as (key, text, l): the stable centre c,
    each corner of the ICR cube (report.icr_cube), the ball's extreme points c +- r e_i along
    each axis, each corner of the cube inside the ball (c_i +- r/sqrt(n), icr.ball_cube) and
    each corner of the box c_i +- r (every finger moved by r at once: outside the ball, at
    distance r sqrt(n)). Without a Stable GFPR: the middle of every edge.

    Args:
        c: the candidate, with pieces.

    Returns:
        (key, text, l) per anchor: 1 + 2^n + 2n + 2^n + 2^n of them for n fingers with a
        Stable GFPR.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> trapezoid = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(trapezoid, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> from exactgrasp.outputs.html_exact import anchors
        >>> points = anchors(c)
        >>> len(points), points[0][:2], [str(x) for x in points[0][2]]  # eq. (66)'s centre
        (31, ('centre', 'the stable centre c'), ['5/2', '3', '3'])
    """
    n = len(c.edges)
    if c.stable is None:
        return [("middle", "the middle of every edge", tuple(e.length / 2 for e in c.edges))]
    ctr, r = c.stable.ball.center_l, c.stable.radius
    out = [("centre", "the stable centre c", tuple(ctr))]
    signs = list(itertools.product((-1, 1), repeat=n))
    for sg, l in zip(signs, cube_corners_l(icr_cube(c))):
        out.append(("icr" + _key(sg), "ICR corner " + _signs_text(sg), l))
    for i, e in enumerate(c.edges):
        for sg in (-1, 1):
            l = tuple(x + (sg * r if k == i else 0) for k, x in enumerate(ctr))
            out.append((f"axis{e.label}{'+' if sg > 0 else '-'}",
                        f"c {'+' if sg > 0 else chr(0x2212)} r along l{e.label}", l))
    for sg, l in zip(signs, cube_corners_l(c.ball_cube)):
        out.append(("ballcube" + _key(sg), "corner of the cube in the ball " + _signs_text(sg),
                    l))
    for sg in signs:
        out.append(("cr" + _key(sg), "c \u00b1 r corner " + _signs_text(sg),
                    tuple(x + s * r for x, s in zip(ctr, sg))))
    return out


def _key(signs: Sequence[int]) -> str:
    return "".join("p" if x > 0 else "m" for x in signs)


# ---------------------------------------------------------------------------- export

def terms(x) -> list[list[str]]:
    """An exact number as the page's terms [[m, "p/q"], ...] (module docstring).

    Args:
        x: an exact number (int, Fraction, Radical, or their text).

    Returns:
        One ``[m, "p/q"]`` per term p/q sqrt(m) (m written as a decimal string); ``[]`` is 0.

    Example:
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp.outputs.html_exact import terms
        >>> terms(3 + sqrt(8) / 2), terms("1/3"), terms(0)
        ([['1', '3/1'], ['2', '1/1']], [['1', '1/3']], [])
    """
    return [[str(m), f"{q.numerator}/{q.denominator}"] for m, q in to_exact(x).terms()]


def _anchor_entry(polygon: Polygon, c: Candidate, key: str, text: str, l) -> dict:
    v = verdict(polygon, c, l)
    entry = {"key": key, "text": text, "l": list(l), "verdict": v.kind,
             "reasons": list(v.reasons), "pieces": list(v.pieces), "exact": [str(x) for x in l]}
    if v.epsilon_status is not None:
        s = [x / e.length for x, e in zip(l, c.edges)]
        eps = grasp_epsilon(polygon, c.mus, c.labels, s)
        lo, hi = eps.bounds(6)
        entry["epsilon"] = {"status": eps.status, "exact": eps.exact_text,
                            "approx": f"{float(lo):.6f}" if lo == hi or eps.epsilon2 == 0
                            else f"{float(lo):.6f}\u2026"}
    return entry


def exact_data(polygon: Polygon, c: Candidate) -> dict:
    """What the page's exact script needs, every number as terms (computed first, then all
    converted in one pass, so that they share one version of the coprime base).

    Args:
        polygon: the object.
        c: the candidate, with pieces.

    Returns:
        A dict: ``fingers`` (each edge's length, start and direction), ``columns`` (the cone
        edges, eqs. 4-8), ``hyperplanes`` (P_j, eqs. 13-21, with the span vector's support),
        ``pieces``, ``anchors`` (each with its :func:`verdict`) and ``stable`` (the centre,
        the squared radius and the ICR cube; None without a Stable GFPR).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> from exactgrasp.outputs.html_exact import exact_data
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = analyze_candidate(square, friction_coefficients("1/3", 4), (1, 3))
        >>> data = exact_data(square, c)
        >>> data["stable"]["radius2"], data["anchors"][0]["verdict"]  # r = sqrt(2)/6
        ([['1', '1/18']], 'held')
    """
    edges = c.edges
    fingers = [{"label": e.label, "length": e.length, "inv_length": 1 / e.length,
                "length2": e.length2, "start": list(e.start), "d": list(e.d)} for e in edges]
    by_edge = {e.label: i for i, e in enumerate(edges)}
    columns = [{"finger": by_edge[col.edge], "v": list(col.v)} for col in c.columns]
    hyps = [{"label": h.label, "normal": list(h.normal_l), "offset": h.c0,
             "support": [i for i, k in enumerate(ray) if k != 0]}
            for h, ray in zip(c.hyperplanes, c.rays)]
    pieces = [{"name": pr.piece.name, "q": pr.piece.q, "r": pr.piece.r, "side": pr.piece.side,
               "dim": pr.piece.dimension} for pr in c.pieces if not pr.piece.empty]
    anchor_list = [_anchor_entry(polygon, c, *a) for a in anchors(c)]
    raw = {"fingers": fingers, "columns": columns, "hyperplanes": hyps, "pieces": pieces,
           "anchors": anchor_list, "stable": None}
    if c.stable is not None:
        cube = icr_cube(c)
        raw["stable"] = {"centre": list(c.stable.ball.center_l),
                         "radius2": c.stable.radius * c.stable.radius,
                         "icr": [[x - cube.half_width, x + cube.half_width]
                                 for x in cube.center_l]}
    return _convert(raw, ("length", "inv_length", "length2", "start", "d", "v", "normal",
                          "offset", "l", "centre", "radius2", "icr"))


def _convert(obj, keys: tuple[str, ...], convert: bool = False):
    """The tree with the values under ``keys`` (numbers, or lists of them) as terms."""
    if isinstance(obj, dict):
        return {k: _convert(v, keys, k in keys) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_convert(v, keys, convert) for v in obj]
    if convert:
        return terms(obj)
    return obj

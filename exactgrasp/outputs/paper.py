"""The paper's numerical example (section 5) and every number it prints, beside the exact ones.

The object: vertices (2,7), (2,2), (13,2), (8,7); mu = 1/2; three fingers. Each printed number
(3 decimals) is compared with the exact value: the verdict is "agrees" when
|exact - printed| <= 0.0005 (half a unit of the last printed digit, decided exactly), else
"differs" with the difference. Vectors agree when every component does.

Numbering. The paper's hyperplanes P_1..P_4 are matched to ours by value (the hyperplane whose
exact unit normal and offset are nearest to the printed ones in the max norm, compared
exactly); the match is the identity, because cone.py orders span vectors by support size and
then support, which is the paper's order in eq. (56). Pieces V^s_qr follow the hyperplanes.

The two vertex lists were mangled in print and are read as follows:
* eq. (63), V^2_12: the paper says beta_1..beta_10 (10 vertices) but prints 5 columns. The 5
  columns are 5 of the 10 vertices; the other 5 were lost. We compare the 5 printed columns with
  the exact vertices and the count 10 with the exact count.
* eq. (64), V^2_34: the paper says beta_1..beta_8 but prints a 6 x 4 matrix. Rows 1-3 are
  (l_1, l_2, l_4) of vertices 1-4 and rows 4-6 those of vertices 5-8: the 3 x 8 vertex matrix
  folded in two. Read so, all 8 printed vertices lie within 0.002 of the 8 exact vertices, and
  no other reading gives points of the piece.
"""

from __future__ import annotations

import textwrap
from fractions import Fraction
from typing import Sequence

from exactgrasp.core.analysis import Candidate, analyze
from exactgrasp.core.friction import cone_edges, friction_coefficients
from exactgrasp.core.hyperplanes import paper_k
from exactgrasp.core.numbers import Radical, exact
from exactgrasp.core.polygon import make_polygon
from exactgrasp.outputs.report import CUT, CUT_NOTE, dumps, format_table
from exactgrasp.structure import piece_name

__all__ = ["PAPER_VERTICES", "PAPER_MU", "paper_rows", "paper_table", "paper_json",
           "paper_analysis", "TOLERANCE_PRINTED"]

PAPER_VERTICES = [[2, 7], [2, 2], [13, 2], [8, 7]]
PAPER_MU = Fraction(1, 2)
#: Half a unit in the third decimal: the printed numbers are rounded to 3 places.
TOLERANCE_PRINTED = Fraction(5, 10000)

# -- the numbers as printed in section 5 ------------------------------------------------------
_T = {1: ("0.000", "-1.000"), 2: ("1.000", "0.000"), 3: ("-0.707", "0.707"), 4: ("-1.000", "0.000")}
_L = {1: "5.000", 2: "11.000", 3: "7.071", 4: "6.000"}
_E = {(1, 1): ("0.894", "0.447"), (1, 2): ("0.894", "-0.447"), (2, 1): ("-0.447", "0.894"),
      (2, 2): ("0.447", "0.894"), (3, 1): ("-0.316", "-0.949"), (3, 2): ("-0.949", "-0.316"),
      (4, 1): ("0.447", "-0.894"), (4, 2): ("-0.447", "-0.894")}
# eq. (56): rows k11 k12 k21 k22 k41 k42, columns h_11..h_14
_K = [["0.000", "0.000", "0.566", "0.000"],
      ["0.000", "0.000", "0.000", "0.566"],
      ["0.707", "0.000", "0.424", "0.707"],
      ["0.000", "0.707", "0.000", "0.000"],
      ["0.707", "0.000", "0.000", "0.000"],
      ["0.000", "0.707", "0.707", "0.424"]]
# eqs. (58)-(61): P_j = {l | normal l + offset = 0}
_P = {1: (("0.000", "0.707", "0.707"), "-6.010"), 2: (("0.000", "0.707", "0.707"), "-2.475"),
      3: (("0.566", "0.424", "0.707"), "-5.303"), 4: (("0.506", "0.707", "0.424"), "-4.313")}
# eq. (63): 5 printed columns of V^2_12 (10 vertices announced)
_V12 = [("0.000", "3.500", "0.000"), ("0.000", "8.500", "0.000"), ("5.000", "8.500", "0.000"),
        ("0.000", "2.500", "6.000"), ("5.000", "2.500", "6.000")]
# eq. (64) as printed, a 6 x 4 matrix; unfolded below into 8 vertices of V^2_34
_V34_PRINTED = [["0.000", "5.000", "1.125", "0.000"],
                ["2.500", "0.000", "11.000", "6.098"],
                ["6.000", "3.500", "0.000", "0.000"],
                ["5.000", "5.000", "0.000", "0.000"],
                ["2.099", "5.833", "11.000", "11.000"],
                ["0.000", "0.000", "0.900", "0.000"]]
# eqs. (66)-(68): (piece key (q, r, side), radius, volume, equation)
_BALLS = [((1, 2, 2), "1.768", "134.375", "66"), ((1, 4, 2), "1.589", "94.833", "67"),
          ((2, 3, 1), "1.559", "99.532", "68")]


def _unfold64() -> list[tuple[str, str, str]]:
    M = _V34_PRINTED
    top = [(M[0][c], M[1][c], M[2][c]) for c in range(4)]
    bottom = [(M[3][c], M[4][c], M[5][c]) for c in range(4)]
    return top + bottom


def paper_analysis():
    """The exact analysis of the paper's object with 3 fingers (all 4 candidates).

    The object of section 5: vertices (2,7), (2,2), (13,2), (8,7), mu = 1/2 on every edge.

    Returns:
        The :class:`~exactgrasp.core.analysis.Analysis` (:func:`exactgrasp.analyze`), with the
        pieces, every candidate of 3 edges.

    Example:
        >>> from exactgrasp.outputs.paper import paper_analysis
        >>> a = paper_analysis()
        >>> [c.labels for c in a.candidates]
        [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]
        >>> print(a.candidates[1].stable.radius)  # eq. (66): 1.768
        5*sqrt(2)/4
    """
    poly = make_polygon(PAPER_VERTICES)
    return analyze(poly, friction_coefficients(PAPER_MU, 4), 3)


def _diff(exact_vals: Sequence, printed: Sequence[str]) -> Radical:
    """max_i |exact_i - printed_i|, exact."""
    return max(abs(Radical(e) - exact(p)) for e, p in zip(exact_vals, printed))


def _row(quantity: str, eq: str, printed, exact_vals, note: str = "") -> dict:
    vector = isinstance(printed, (list, tuple))
    pv = list(printed) if vector else [printed]
    ev = list(exact_vals) if vector else [exact_vals]
    d = _diff(ev, pv)
    agrees = d <= TOLERANCE_PRINTED
    row = {"quantity": quantity, "equation": eq,
           "paper": "[" + ", ".join(pv) + "]" if vector else pv[0],
           "exact": "[" + ", ".join(str(x) for x in ev) + "]" if vector else str(ev[0]),
           "float": [float(x) for x in ev] if vector else float(ev[0]),
           "verdict": "agrees" if agrees else "differs"}
    if not agrees:
        signed = [Radical(e) - exact(p) for e, p in zip(ev, pv)]
        worst = max(signed, key=lambda x: abs(x))  # exact comparisons
        row["difference"] = f"{float(worst):+.4f}"
    if note:
        row["note"] = note
    return row


def _match_hyperplanes(c: Candidate) -> dict[int, int]:
    """paper label -> our label, nearest by value (exact max-norm comparison)."""
    out = {}
    for j, (normal, offset) in _P.items():
        best, best_d = None, None
        for h, (n, o) in zip(c.hyperplanes, c.unit_hyperplanes):
            d = _diff(list(n) + [o], list(normal) + [offset])
            if best_d is None or d < best_d:
                best, best_d = h.label, d
        out[j] = best
    return out


def _map_piece(key, hmap):
    q, r, side = key
    a, b = hmap[q], hmap[r]
    return (a, b, side) if a < b else (b, a, 3 - side)


def _vertex_rows(pr, printed, eq, label, announced: int) -> list[dict]:
    rows = [_row(f"{label}: number of vertices", eq, str(announced),
                 Fraction(len(pr.piece.vertices_s)))]
    # the count is an integer; print it as such
    rows[0]["paper"] = str(announced)
    verts = pr.piece.vertices_l
    for pv in printed:
        nearest = min(verts, key=lambda v: _diff(v, pv))
        rows.append(_row(f"{label}: vertex", eq, pv, nearest))
    return rows


def paper_rows() -> list[dict]:
    """One row for every number section 5 prints (see the module docstring).

    Returns:
        One dict per number: ``quantity``, ``equation``, ``paper`` (as printed), ``exact``,
        ``float`` and ``verdict`` (``agrees`` or ``differs``).

    Example:
        >>> from exactgrasp.outputs.paper import paper_rows
        >>> rows = paper_rows()
        >>> len(rows), sum(r["verdict"] == "differs" for r in rows)
        (57, 5)
    """
    a = paper_analysis()
    poly = a.polygon
    rows: list[dict] = []
    for i, v in enumerate(PAPER_VERTICES, 1):
        rows.append(_row(f"r_0{i}", "sec. 5", [f"{x}.000" for x in v], poly.vertices[i - 1]))
    for i in range(1, 5):
        rows.append(_row(f"t_{i}", "sec. 5", _T[i], poly.edge(i).t))
    for i in range(1, 5):
        rows.append(_row(f"L_{i}", "sec. 5", _L[i], poly.edge(i).length))
    for (i, c), pv in _E.items():
        rows.append(_row(f"e_{i}{c}", "sec. 5", pv, cone_edges(poly.edge(i), PAPER_MU)[c - 1].unit))
    rows.append(_row("graspable candidates of 3 edges", "sec. 5.1", "4",
                     Fraction(sum(c.graspable for c in a.candidates))))
    c124 = next(c for c in a.candidates if c.labels == (1, 2, 4))
    rows.append(_row("span vectors of 1-2-4", "56", "4", Fraction(len(c124.rays))))
    hmap = _match_hyperplanes(c124)
    for j in range(1, 5):
        ours = c124.rays[hmap[j] - 1]
        rows.append(_row(f"h_1{j} (column {j} of k)", "56", [r[j - 1] for r in _K],
                         paper_k(ours, c124.columns),
                         note=f"support {' '.join(c124.columns[i].name for i, x in enumerate(ours) if x)}"))
    for j, (normal, offset) in _P.items():
        n, o = c124.unit_hyperplanes[hmap[j] - 1]
        eq = str(57 + j)
        rows.append(_row(f"P_{j} normal", eq, normal, n, note=f"matched to exactgrasp P{hmap[j]}"))
        rows.append(_row(f"P_{j} offset", eq, offset, o))
    pieces = {p.piece.key: p for p in c124.pieces}
    k12_1 = pieces[_map_piece((1, 2, 1), hmap)]
    rows.append({"quantity": "V^1_12 is empty", "equation": "62", "paper": "empty",
                 "exact": "empty" if k12_1.piece.empty else f"dimension {k12_1.piece.dimension}",
                 "float": None, "verdict": "agrees" if k12_1.piece.empty else "differs"})
    rows += _vertex_rows(pieces[_map_piece((1, 2, 2), hmap)], _V12, "63", "V^2_12", 10)
    rows += _vertex_rows(pieces[_map_piece((3, 4, 2), hmap)], _unfold64(), "64", "V^2_34", 8)
    for key, radius, volume, eq in _BALLS:
        pr = pieces[_map_piece(key, hmap)]
        name = piece_name(key[2], key[0], key[1])
        rows.append(_row(f"{name}: inscribed radius", eq, radius, pr.radius))
        rows.append(_row(f"{name}: volume", eq, volume, pr.volume))
    s = c124.stable.piece
    ours = piece_name(s.side, s.q, s.r)
    rows.append({"quantity": "Stable GFPR of 1-2-4", "equation": "sec. 5.2", "paper": "V^2_12",
                 "exact": ours, "float": None,
                 "verdict": "agrees" if _map_piece((1, 2, 2), hmap) == s.key else "differs"})
    return rows


def paper_json() -> str:
    """The JSON text of ``exactgrasp paper --format json``: every row of the paper's comparison.

    Returns:
        The text of ``{"rows": [...]}``, the rows of :func:`paper_rows`, ending in a newline.

    Example:
        >>> from exactgrasp.outputs.paper import paper_json
        >>> import json
        >>> rows = json.loads(paper_json())["rows"]
        >>> rows[-1]["quantity"], rows[-1]["exact"], rows[-1]["verdict"]
        ('Stable GFPR of 1-2-4', 'V^2_12', 'agrees')
    """
    return dumps({"rows": paper_rows()}) + "\n"


#: Sections of the side-by-side table: (title, equations of its rows).
_SECTIONS = [("the object and the friction cones (sec. 5)", {"sec. 5"}),
             ("graspable candidates and the span vectors of 1-2-4 (sec. 5.1, eq. 56)",
              {"sec. 5.1", "56"}),
             ("boundary hyperplanes (eqs. 58-61)", {"58", "59", "60", "61"}),
             ("pieces (eqs. 62-64)", {"62", "63", "64"}),
             ("inscribed balls, volumes and the Stable GFPR (eqs. 66-68, sec. 5.2)",
              {"66", "67", "68", "sec. 5.2"})]


def _approx(r: dict) -> str:
    """The exact value to 3 decimals, or "same" where that is how the paper prints it."""
    if r["float"] is None:
        return ""
    mine = r["exact"] if "." not in r["paper"] else dec_list(r["float"])
    return "same" if mine == r["paper"].replace(", ", " ") else mine


def paper_table() -> str:
    """The side-by-side report for people: one table per step of section 5, decimal columns
    first (the paper's number, ours), the verdict, then the exact value (shortened with the
    report's CUT only if a line would pass report.WIDTH).

    Returns:
        The text of ``exactgrasp paper`` (eqs. 56-68 and section 5.2), ending in a count of
        the numbers compared and of those that differ.

    Example:
        >>> from exactgrasp.outputs.paper import paper_table
        >>> paper_table().splitlines()[-1]
        '57 numbers compared, 5 differ.'
    """
    rows = paper_rows()
    n_diff = sum(r["verdict"] == "differs" for r in rows)
    mapping = ", ".join(f"paper {r['quantity'].split()[0]} = exactgrasp {r['note'].split()[-1]}"
                        for r in rows if r.get("note", "").startswith("matched to"))
    head = [
        "The paper's section 5 beside the exact values (object (2,7) (2,2) (13,2) (8,7), "
        "mu = 1/2, 3 fingers, candidate 1-2-4)",
        "agrees = within 0.0005 of the printed 3-decimal number (decided exactly); exact ~ = the "
        "exact value to 3 decimals, \"same\" where it prints as the paper's number",
        *textwrap.wrap(f"hyperplanes matched by value: {mapping}; the pieces V^s_qr follow them",
                       120),
        "eq. (63) prints 5 of its 10 vertices; eq. (64) is the 3 x 8 vertex matrix folded in "
        "two (rows 1-3: vertices 1-4, rows 4-6: vertices 5-8)"]
    out = ["\n".join(head)]
    for title, eqs in _SECTIONS:
        body = [[r["quantity"], r["equation"], r["paper"].replace(", ", " "), _approx(r),
                 r["verdict"] + (f" ({r['difference']})" if "difference" in r else ""),
                 r["exact"]]
                for r in rows if r["equation"] in eqs]
        out.append(title + "\n" + format_table(
            ["quantity", "eq.", "paper", "exact ~", "verdict", "exact"], body, "  ", exact=1))
    text = "\n\n".join(out) + f"\n\n{len(rows)} numbers compared, {n_diff} differ.\n"
    return text + (f"\n{CUT_NOTE}\n" if CUT in text else "")


def dec_list(v) -> str:
    if v is None:
        return ""
    if isinstance(v, list):
        return "[" + " ".join(f"{x:.3f}" for x in v) + "]"
    return f"{v:.3f}"


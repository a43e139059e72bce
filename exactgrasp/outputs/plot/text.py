"""Text on the figures: exact values with their decimals, names of pieces and hyperplanes.

Figures show an exact value whole where it is short and as a decimal where it is not (the table
and the JSON have every value whole); the paper's names (V^s_qr, P_j, l_i) are written as
matplotlib mathtext.
"""

from __future__ import annotations

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.regions import Piece
from exactgrasp.outputs.report import dec
from exactgrasp.structure import piece_name

__all__ = ["show", "equals", "short", "title_name", "candidate_label", "lname", "tex_name",
           "piece_tex", "dimension_word", "equation", "align"]


def show(v, width: int = 48, indent: str = "    ") -> str:
    """An exact value as text with its decimal (none for an integer) where the exact text fits in
    ``width`` characters (on the same line, or the decimal on a second line); a longer value as
    its decimal only: figures show decimals, the table and the JSON have every value whole.

    Args:
        v: The exact value (int, Fraction or Radical).
        width: The longest exact text shown, in characters.
        indent: What starts the decimal's line when it goes on a second line.

    Returns:
        The text: the exact value, with its decimal where it is not an integer.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.plot.text import show
        >>> show(7), show(Fraction(1, 3)), show(Fraction(1, 3), width=3)
        ('7', '1/3 ≈ 0.333', '1/3\\n    ≈ 0.333')
    """
    s = str(v)
    if s.lstrip("-").isdigit() and len(s) <= width:
        return s
    approx = f"≈ {dec(v)}"
    if len(s) + 1 + len(approx) <= width:
        return f"{s} {approx}"
    if len(s) <= width:
        return f"{s}\n{indent}{approx}"
    return approx


def equals(label: str, v, width: int = 48, indent: str = "    ") -> str:
    """'label = <exact> ≈ <decimal>' (:func:`show`), or 'label ≈ <decimal>' for a long value.

    Args:
        label: The name shown before the value.
        v: The exact value.
        width: The longest exact text shown (:func:`show`).
        indent: What starts the decimal's second line (:func:`show`).

    Returns:
        The labelled text.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.plot.text import equals
        >>> equals("r", Fraction(1, 3)), equals("w", Fraction(1, 3), width=2)
        ('r = 1/3 ≈ 0.333', 'w ≈ 0.333')
    """
    shown = show(v, width, indent)
    return f"{label} {shown}" if shown.startswith("≈") else f"{label} = {shown}"


def short(v, limit: int = 12) -> str:
    """The exact value when it is short, else its decimal (for coordinates in legends).

    Args:
        v: The exact value.
        limit: The longest exact text shown, in characters.

    Returns:
        The exact text, or '≈' and the decimal.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.outputs.plot.text import short
        >>> short(Fraction(1, 3)), short(Fraction(1, 300000000000))
        ('1/3', '≈3.333e-12')
    """
    s = str(v)
    return s if len(s) <= limit else f"≈{dec(v)}"


def title_name(name: str | None, width: int = 64) -> str:
    """The input's ``name`` as the first line of a title ("" when there is none).

    Args:
        name: The input's name, or None.
        width: The longest line kept; a longer name is cut and ends in '…'.

    Returns:
        The name (unprintable characters as spaces) and a newline, or "".

    Example:
        >>> from exactgrasp.outputs.plot.text import title_name
        >>> title_name("trapezoid"), title_name(None), len(title_name("x" * 70))
        ('trapezoid\\n', '', 65)
    """
    if not name:
        return ""
    text = "".join(c if c.isprintable() else " " for c in name)
    return (text if len(text) <= width else text[:width - 1].rstrip() + "…") + "\n"


def candidate_label(c: Candidate) -> str:
    """'1-2-4': the candidate's edge labels.

    Args:
        c: The candidate.

    Returns:
        The edge labels joined by '-'.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.text import candidate_label
        >>> poly = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> candidate_label(analyze_candidate(poly, friction_coefficients("1/3", 4), (1, 3)))
        '1-3'
    """
    return "-".join(str(x) for x in c.labels)


def lname(label: int) -> str:
    """The finger position l_i on edge ``label`` (mathtext).

    Args:
        label: The edge's label.

    Returns:
        The mathtext ``$l_{label}$``.

    Example:
        >>> from exactgrasp.outputs.plot.text import lname
        >>> lname(12)
        '$l_{12}$'
    """
    return f"$l_{{{label}}}$"


def tex_name(name: str) -> str:
    """A piece name of structure.piece_name ('V^1_12') as mathtext ('$V^{1}_{12}$').

    Args:
        name: The piece's name, 'V^<side>_<q><r>'.

    Returns:
        The name as mathtext.

    Example:
        >>> from exactgrasp.outputs.plot.text import tex_name
        >>> tex_name("V^1_12")
        '$V^{1}_{12}$'
    """
    head, rest = name.split("^", 1)
    side, qr = rest.split("_", 1)
    return f"${head}^{{{side}}}_{{{qr}}}$"


def piece_tex(p: Piece) -> str:
    """The piece's name V^s_qr (eqs. 25-26) as mathtext.

    Args:
        p: The piece.

    Returns:
        Its name V^s_qr as mathtext (:func:`tex_name`).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.text import piece_tex
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> piece_tex(c.stable.piece)
        '$V^{2}_{12}$'
    """
    return tex_name(piece_name(p.side, p.q, p.r))


def dimension_word(d: int) -> str:
    """A piece's dimension ``d`` in words, for figure notes.

    Example:
        >>> from exactgrasp.outputs.plot.text import dimension_word
        >>> dimension_word(1), dimension_word(4)
        ('a segment', 'dimension 4')
    """
    return {0: "a point", 1: "a segment", 2: "a polygon"}.get(d, f"dimension {d}")


def equation(h: Hyperplane, width: int = 60) -> str:
    """'[n_1, n_2]·l - c = 0': P_j in the unit normal form of eqs. (58)-(61); in decimals
    ('≈ [0.707, 0.707]·l - 3.536 = 0') when the exact form is longer than ``width``.

    Args:
        h: The boundary hyperplane P_j.
        width: The longest exact text; a longer one is given in decimals.

    Returns:
        The equation as text.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.text import equation
        >>> poly = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> h = analyze_candidate(poly, friction_coefficients("1/3", 4), (1, 3)).hyperplanes[0]
        >>> equation(h), equation(h, width=20)
        ('[sqrt(2)/2, sqrt(2)/2]·l - 2*sqrt(2)/3 = 0', '≈ [0.707, 0.707]·l - 0.943 = 0')
    """
    nrm, off = h.unit_form()
    s = str(off)
    if off == 0:
        tail = ""
    elif s.startswith("-") and "+" not in s[1:] and "-" not in s[1:]:
        tail = f" - {s[1:]}"
    elif "+" in s or "-" in s[1:]:
        tail = f" + ({s})"
    else:
        tail = f" + {s}"
    text = f"[{', '.join(str(x) for x in nrm)}]·l{tail} = 0"
    if len(text) <= width:
        return text
    d = dec(off)
    tail = "" if off == 0 else f" - {d[1:]}" if d.startswith("-") else f" + {d}"
    return f"≈ [{', '.join(dec(x) for x in nrm)}]·l{tail} = 0"


def align(ox: float, oy: float) -> dict:
    """Text alignment that puts a label on the side (ox, oy) of its anchor point.

    Args:
        ox: The label's side along x (negative: left of the anchor).
        oy: The label's side along y (negative: below the anchor).

    Returns:
        matplotlib's ``ha`` and ``va`` keywords.

    Example:
        >>> from exactgrasp.outputs.plot.text import align
        >>> align(-1.0, 0.0), align(0.5, -0.5)
        ({'ha': 'right', 'va': 'center'}, {'ha': 'left', 'va': 'top'})
    """
    return {"ha": "right" if ox < -0.35 else "left" if ox > 0.35 else "center",
            "va": "top" if oy < -0.35 else "bottom" if oy > 0.35 else "center"}

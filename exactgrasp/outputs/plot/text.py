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
    its decimal only: figures show decimals, the table and the JSON have every value whole."""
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
    """'label = <exact> ≈ <decimal>' (:func:`show`), or 'label ≈ <decimal>' for a long value."""
    shown = show(v, width, indent)
    return f"{label} {shown}" if shown.startswith("≈") else f"{label} = {shown}"


def short(v, limit: int = 12) -> str:
    """The exact value when it is short, else its decimal (for coordinates in legends)."""
    s = str(v)
    return s if len(s) <= limit else f"≈{dec(v)}"


def title_name(name: str | None, width: int = 64) -> str:
    """The input's ``name`` as the first line of a title ("" when there is none)."""
    if not name:
        return ""
    text = "".join(c if c.isprintable() else " " for c in name)
    return (text if len(text) <= width else text[:width - 1].rstrip() + "…") + "\n"


def candidate_label(c: Candidate) -> str:
    """'1-2-4': the candidate's edge labels."""
    return "-".join(str(x) for x in c.labels)


def lname(label: int) -> str:
    """The finger position l_i on edge ``label`` (mathtext)."""
    return f"$l_{{{label}}}$"


def tex_name(name: str) -> str:
    """A piece name of structure.piece_name ('V^1_12') as mathtext ('$V^{1}_{12}$')."""
    head, rest = name.split("^", 1)
    side, qr = rest.split("_", 1)
    return f"${head}^{{{side}}}_{{{qr}}}$"


def piece_tex(p: Piece) -> str:
    """The piece's name V^s_qr (eqs. 25-26) as mathtext."""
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
    ('≈ [0.707, 0.707]·l - 3.536 = 0') when the exact form is longer than ``width``."""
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
    """Text alignment that puts a label on the side (ox, oy) of its anchor point."""
    return {"ha": "right" if ox < -0.35 else "left" if ox > 0.35 else "center",
            "va": "top" if oy < -0.35 else "bottom" if oy > 0.35 else "center"}

"""The 3-finger figures in the box of finger positions: the boundary hyperplanes (Fig. 8), the
pieces and their union (Fig. 9), the largest inscribed balls (Fig. 10)."""

from __future__ import annotations

import textwrap

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.stable import PieceResult, tie_ranked
from exactgrasp.errors import InputError
from exactgrasp.outputs.plot.geometry import (lengths, scaled_floats, section, sort_planar,
                                              vertices_l)
from exactgrasp.outputs.plot.solids import box3d, draw_piece3d, sphere
from exactgrasp.outputs.plot.style import (BALL_COLOUR, GFPR_COLOUR, MAX_PANELS, PANEL_EXACT,
                                           PLANE_COLOURS, new_figure, pieces_grid,
                                           piece_colours, require)
from exactgrasp.outputs.plot.text import (candidate_label, dimension_word, equals, equation,
                                          lname, piece_tex, show)
from exactgrasp.outputs.report import dec

__all__ = ["hyperplanes_figure", "pieces_figure", "balls_figure"]


# ---------------------------------------------------------------------------- hyperplanes

def hyperplanes_figure(candidate: Candidate):
    """The box 0 <= l_i <= L_i and each boundary plane P_j clipped to it (Fig. 8).

    Args:
        candidate: A graspable 3-finger candidate.

    Returns:
        The matplotlib Figure (on an Agg canvas, no pyplot), with one 3-D axes.

    Raises:
        InputError: the candidate does not have 3 fingers or is not graspable.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.box_views import hyperplanes_figure
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> fig = hyperplanes_figure(c)
        >>> len(fig.axes), fig.legends[0].get_texts()[0].get_text()
        (1, '$P_{1}$: [0, sqrt(2)/2, sqrt(2)/2]·l - 17*sqrt(2)/4 = 0')
        >>> fig.clear()  # no pyplot: nothing else holds the figure
    """
    from matplotlib.patches import Patch

    require(candidate, 3, "hyperplanes")
    fig = new_figure("hyperplanes")
    ax = fig.add_subplot(projection="3d")
    box3d(ax, candidate)
    handles = []
    placed: list[tuple[float, ...]] = []
    L = lengths(candidate)
    for k, h in enumerate(candidate.hyperplanes):
        handles.append(_draw_plane(ax, h, PLANE_COLOURS[k % len(PLANE_COLOURS)], L, placed))
    shown = [show(e.length, 24) for e in candidate.edges]
    # one line while it fits the figure (about 80 characters shown), else a bound a line
    sep = ", " if sum(len(v) + 12 for v in shown) <= 80 else ",\n"
    box = sep.join(f"$0 \\leq {lname(e.label)[1:-1]} \\leq$ {v}"
                   for e, v in zip(candidate.edges, shown))
    handles.append(Patch(facecolor="none", edgecolor="0.55", label=f"edge bounds: {box}"))
    ax.set_title(f"Boundary hyperplanes of candidate {candidate_label(candidate)} in the box of "
                 f"finger positions\n(unit normal form; $P_j^+$ is the side where normal·l + "
                 f"offset ≥ 0)")
    fig.legend(handles=handles, loc="outside lower center", ncols=2, frameon=False)
    return fig


def _draw_plane(ax, h: Hyperplane, col, L, placed: list):
    """P_j ∩ box as a translucent polygon with its label (placed away from the labels already
    ``placed``, which it joins); its legend handle."""
    from matplotlib.patches import Patch
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    sec = section(h)
    eq = equation(h)
    if len(sec) < 3:
        return Patch(facecolor="none", edgecolor=col,
                     label=f"$P_{{{h.label}}}$: {eq} (does not cut the box)")
    poly = sort_planar(sec, scaled_floats(h.normal_l))
    ax.add_collection3d(Poly3DCollection([poly], facecolor=col, edgecolor=col,
                                         linewidths=1.2, alpha=0.35))
    spot = _label_spot(poly, L, placed)
    placed.append(spot)
    gx, gy, gz = spot
    ax.text(gx, gy, gz, f"$P_{{{h.label}}}$", color=col, fontsize=14,
            fontweight="bold", ha="center", va="center", zorder=10,
            bbox=dict(boxstyle="round,pad=0.15", facecolor="white", alpha=0.75,
                      edgecolor="none"))
    return Patch(facecolor=col, alpha=0.35, edgecolor=col, label=f"$P_{{{h.label}}}$: {eq}")


def _label_spot(poly, L, placed) -> tuple[float, ...]:
    """Of the spots halfway from the polygon's mean to each vertex, the one farthest (in box
    units) from the labels ``placed`` before."""
    g = [sum(p[i] for p in poly) / len(poly) for i in range(3)]
    spots = [tuple(g[i] + 0.5 * (v[i] - g[i]) for i in range(3)) for v in poly]
    return max(spots, key=lambda q: min(
        (sum(((q[i] - o[i]) / L[i]) ** 2 for i in range(3)) for o in placed), default=0.0))


# ---------------------------------------------------------------------------- pieces

#: What the pieces figure says where no piece is full-dimensional.
NO_INTERIOR = "no full-dimensional piece:\nthe GFPR has no interior"


def pieces_figure(candidate: Candidate):
    """Every full-dimensional piece in its own panel, and all of them together: the GFPR (Fig. 9).

    Each piece is drawn by its facets: the vertices on a facet are those where the facet's
    constraint is tight (exact). Lower-dimensional pieces are drawn in the union panel only.

    Args:
        candidate: A graspable 3-finger candidate, analysed with its pieces.

    Returns:
        The matplotlib Figure (on an Agg canvas, no pyplot): the union's 3-D axes, then one per
        piece drawn on its own.

    Raises:
        InputError: the candidate does not have 3 fingers or is not graspable.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.box_views import pieces_figure
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> fig = pieces_figure(analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)))
        >>> len(fig.axes), fig.axes[0].get_title().splitlines()[0]
        (10, 'GFPR of candidate 1-2-4: the union of the 9 full-dimensional')
        >>> fig.clear()  # no pyplot: nothing else holds the figure
    """
    from matplotlib.patches import Patch

    require(candidate, 3, "pieces")
    fig = new_figure("pieces", candidate)
    # room for the 3D z labels, which overhang their axes (the last column's at the right edge)
    fig.get_layout_engine().set(w_pad=0.15, rect=(0, 0, 0.985, 1))
    full = [pr for pr in candidate.pieces if pr.piece.full_dimensional]
    nrows, ncols = pieces_grid(len(full))
    left, right = fig.subfigures(1, 2, width_ratios=[6.5, 2.1 * max(ncols, 2)])
    panels = _panels(full)
    _union_panel(left, candidate, full, cut=len(panels) < len(full))
    colours = piece_colours(candidate)
    for i, pr in enumerate(panels):
        _piece_panel(right.add_subplot(nrows, ncols, i + 1, projection="3d"), candidate, pr,
                     colours[pr.piece.key])
    if not full:  # the right side would be blank: say why
        right.text(0.5, 0.5, NO_INTERIOR, ha="center", va="center", fontsize=13,
                   color="0.25", wrap=True)
    handles = [Patch(facecolor=GFPR_COLOUR, alpha=0.35, edgecolor="#1b7837",
                     label="left: every piece drawn translucent, so overlaps look darker; "
                           "right: each full-dimensional piece with its volume (exact where it fits)")]
    fig.legend(handles=handles, loc="outside lower center", frameon=False)
    fig.suptitle(f"Pieces $V^1_{{qr}}$ = $P_q^+ \\cap P_r^- \\cap$ box, "
                 f"$V^2_{{qr}}$ = $P_q^- \\cap P_r^+ \\cap$ box (q < r) and their union, the GFPR",
                 fontsize=11)
    return fig


def _panels(full: list[PieceResult]) -> list[PieceResult]:
    """The pieces drawn one by one, in (q, r, side) order: all, or the MAX_PANELS most stable."""
    if len(full) <= MAX_PANELS:
        return full
    keep = {pr.piece.key for pr in tie_ranked(full)[:MAX_PANELS]}
    return [pr for pr in full if pr.piece.key in keep]


def _union_panel(left, candidate: Candidate, full: list[PieceResult], cut: bool) -> None:
    """The union of the pieces (the GFPR) in the left subfigure, the lower-dimensional pieces
    named; ``cut``: not every piece has a panel of its own."""
    flat = [pr for pr in candidate.pieces if not pr.piece.empty and not pr.piece.full_dimensional]
    empty = [pr for pr in candidate.pieces if pr.piece.empty]
    ax = left.add_subplot(projection="3d")
    box3d(ax, candidate, zoom=0.9)
    for pr in full:
        draw_piece3d(ax, pr, GFPR_COLOUR, alpha=0.2, edge="#1b7837", lw=0.5)
    for pr in flat:
        draw_piece3d(ax, pr, "black", alpha=0.6)
        vl = vertices_l(pr.piece)
        gx, gy, gz = (sum(v[i] for v in vl) / len(vl) for i in range(3))
        ax.text(gx, gy, gz, "  " + piece_tex(pr.piece), fontsize=10, ha="left", va="bottom",
                zorder=10)
    notes = _union_notes(candidate, flat, empty)
    if cut:
        notes.append(f"right: the {MAX_PANELS} with the largest inscribed balls")
    if len(candidate.hyperplanes) < 2:
        notes.append("one span vector: no pieces, the union of eq. (31) is empty; the positions "
                     "on $P_1$ balance the object")
    ax.set_title("\n".join(textwrap.wrap(
        f"GFPR of candidate {candidate_label(candidate)}: the union of the {len(full)} "
        f"full-dimensional pieces" + ("; " + "; ".join(notes) if notes else ""), 62)))


def _union_notes(candidate: Candidate, flat: list[PieceResult],
                 empty: list[PieceResult]) -> list[str]:
    """The title's notes on the lower-dimensional and the empty pieces."""
    notes = []
    if flat:
        notes.append("lower-dimensional: " + _listing(
            flat, lambda pr: f" ({dimension_word(pr.piece.dimension)})"))
    if empty:
        notes.append("empty: " + _listing(empty, lambda pr: ""))
    return notes


def _listing(prs: list[PieceResult], word) -> str:
    """The first six pieces' names, each followed by ``word(pr)``, and how many more."""
    items = [piece_tex(pr.piece) + word(pr) for pr in prs[:6]]
    return ", ".join(items) + (f" and {len(prs) - 6} more" if len(prs) > 6 else "")


def _piece_panel(sub, candidate: Candidate, pr: PieceResult, colour) -> None:
    """One full-dimensional piece in a small panel, titled with its volume."""
    box3d(sub, candidate, full_labels=False, zoom=0.92)
    draw_piece3d(sub, pr, colour, alpha=0.55)
    # a panel is about 24 characters wide: the decimal, then the exact value if it fits
    exact_v = str(pr.volume)
    sub.set_title(f"{piece_tex(pr.piece)}\nvolume ≈ {dec(pr.volume)}"
                  + (f"\n= {exact_v}" if len(exact_v) <= PANEL_EXACT else ""), fontsize=8.5)


# ---------------------------------------------------------------------------- balls

def balls_figure(candidate: Candidate, count: int = 3):
    """The largest inscribed balls of the ``count`` most stable pieces, inside them (Fig. 10).

    Pieces are ranked as in stable.py (radius, then volume, then (q, r, side)); the first is the
    Stable GFPR.

    Args:
        candidate: A graspable 3-finger candidate, analysed with its pieces.
        count: How many pieces to draw, at most (one 3-D axes each).

    Returns:
        The matplotlib Figure (on an Agg canvas, no pyplot).

    Raises:
        InputError: the candidate does not have 3 fingers, is not graspable or has no
            full-dimensional piece.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.box_views import balls_figure
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> fig = balls_figure(analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)))
        >>> len(fig.axes), fig.axes[0].get_title().splitlines()[:2]
        (3, ['$V^{2}_{12}$ (Stable GFPR)', 'r = 5*sqrt(2)/4 ≈ 1.768'])
        >>> fig.clear()  # no pyplot: nothing else holds the figure
    """
    require(candidate, 3, "balls")
    ranked = tie_ranked(candidate.pieces)[:count]
    if not ranked:
        raise InputError(f"candidate {candidate_label(candidate)} has no full-dimensional piece: "
                         f"no inscribed ball to draw")
    fig = new_figure("balls")
    colours = piece_colours(candidate)
    for i, pr in enumerate(ranked):
        # orthographic, same box and view in every panel: drawn sizes compare like the radii
        ax = fig.add_subplot(1, len(ranked), i + 1, projection="3d", proj_type="ortho",
                             computed_zorder=False)  # the ball over its translucent piece
        box3d(ax, candidate)
        draw_piece3d(ax, pr, colours[pr.piece.key], alpha=0.16, edge="0.25", lw=0.8)
        centre = [float(x) for x in pr.ball.center_l]
        sphere(ax, centre, float(pr.radius), BALL_COLOUR)
        ax.scatter(*[[c] for c in centre], color="black", s=8, depthshade=False)
        role = "Stable GFPR" if i == 0 else f"rank {i + 1}"
        cs = ", ".join(dec(x) for x in centre)
        ax.set_title(f"{piece_tex(pr.piece)} ({role})\n{equals('r', pr.radius, 46, '')}\n"
                     f"volume {show(pr.volume, 46, '')}\ncentre ≈ ({cs})", fontsize=9.5)
    fig.suptitle(f"Largest inscribed balls of the {len(ranked)} pieces with the largest radii, "
                 f"candidate {candidate_label(candidate)} (red: ball; translucent: its piece)",
                 fontsize=11)
    return fig

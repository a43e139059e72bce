"""The 2-finger region figure: the GFPR in the (l_1, l_2) rectangle [0, L_1] x [0, L_2]."""

from __future__ import annotations

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.stable import PieceResult
from exactgrasp.outputs.plot.geometry import inside, lengths, section, sort_planar, vertices_l
from exactgrasp.outputs.plot.style import (CUBE_COLOUR, DISC_COLOUR, GFPR_COLOUR, PLANE_COLOURS,
                                           new_figure, piece_colours, require)
from exactgrasp.outputs.plot.text import (candidate_label, dimension_word, equals, equation,
                                          lname, piece_tex, short, show)

__all__ = ["region_figure"]


def region_figure(candidate: Candidate):
    """The 2-finger GFPR in the (l_1, l_2) rectangle [0, L_1] x [0, L_2].

    The axes are exactly the rectangle. The GFPR (union of the pieces) is filled with the flat
    colour GFPR_COLOUR without antialiasing; with two fingers there are at most two span vectors
    (E1 is 2 x 4 of rank 2), so the pieces are V^1_12 and V^2_12, which meet only on
    P_1 ∩ P_2: their outlines are the outline of the GFPR. Each boundary line P_j carries an arrow
    into P_j^+; the circle is the largest inscribed disc of the Stable GFPR, the square the
    largest square of a piece (icr.best_piece: both fingers anywhere within ± w, independently).

    Args:
        candidate: A graspable 2-finger candidate, analysed with its pieces.

    Returns:
        The matplotlib Figure (on an Agg canvas, no pyplot), with one axes.

    Raises:
        InputError: the candidate does not have 2 fingers or is not graspable.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.region_view import region_figure
        >>> sq = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> fig = region_figure(analyze_candidate(sq, friction_coefficients("1/3", 4), (1, 3)))
        >>> len(fig.axes), fig.legends[0].get_texts()[1].get_text()
        (1, 'piece $V^{2}_{12}$: area 5/9 ≈ 0.556')
        >>> fig.clear()  # no pyplot: nothing else holds the figure
    """
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    require(candidate, 2, "region")
    fig = new_figure("region")
    ax = fig.add_subplot()
    L = lengths(candidate)
    full = [pr for pr in candidate.pieces if pr.piece.full_dimensional]
    _fill_gfpr(ax, full)
    handles = [Patch(facecolor=GFPR_COLOUR, label="GFPR (union of the pieces)")]
    handles += _draw_pieces(ax, candidate)
    handles.append(Line2D([], [], color="black", lw=2.2, label="outline of the GFPR"))
    for k, h in enumerate(candidate.hyperplanes):
        handles.append(_draw_line(ax, h, PLANE_COLOURS[k % len(PLANE_COLOURS)], L, full))
    handles.append(Line2D([], [], color="0.3", marker=">", lw=1.4,
                          label="arrow: the side $P_j^+$ ($g_j \\geq 0$)"))
    if candidate.stable is not None:
        handles += _draw_disc_and_square(ax, candidate)
    _rectangle_axes(ax, candidate, L)
    fig.legend(handles=handles, loc="outside right upper", frameon=False, labelspacing=0.9)
    return fig


def _fill_gfpr(ax, full: list[PieceResult]) -> None:
    """The full-dimensional pieces in the GFPR's one flat colour (no antialiasing: tests count
    its pixels)."""
    from matplotlib.patches import Polygon as MplPolygon

    for pr in full:
        ax.add_patch(MplPolygon(sort_planar(vertices_l(pr.piece)), closed=True,
                                facecolor=GFPR_COLOUR, edgecolor="none", lw=0,
                                antialiased=False, zorder=1))


def _draw_pieces(ax, candidate: Candidate) -> list:
    """Every nonempty piece: outline and name, or point / segment; legend handles."""
    colours = piece_colours(candidate)
    handles = []
    for pr in candidate.pieces:
        if pr.piece.empty:
            continue
        col = colours[pr.piece.key]
        if pr.piece.full_dimensional:
            handles.append(_draw_full_piece(ax, pr, col))
        else:
            handles.append(_draw_flat_piece(ax, pr, col))
    return handles


def _draw_full_piece(ax, pr: PieceResult, col):
    """A full-dimensional piece: its outline (black under dashes of its colour) and its name,
    placed halfway to the vertex farthest from its disc's centre."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Polygon as MplPolygon

    p = pr.piece
    vl = vertices_l(p)
    poly = sort_planar(vl)
    ax.add_patch(MplPolygon(poly, closed=True, fill=False, edgecolor="black", lw=2.2, zorder=3))
    ax.add_patch(MplPolygon(poly, closed=True, fill=False, edgecolor=col, lw=1.4,
                            ls=(0, (4, 3)), zorder=4))
    gx = sum(v[0] for v in vl) / len(vl)
    gy = sum(v[1] for v in vl) / len(vl)
    if pr.ball is not None:
        bx, by = (float(x) for x in pr.ball.center_l)
        fx, fy = max(vl, key=lambda v: (v[0] - bx) ** 2 + (v[1] - by) ** 2)
        gx, gy = (gx + fx) / 2, (gy + fy) / 2
    ax.text(gx, gy, piece_tex(p), color="black", fontsize=14, ha="center", va="center",
            zorder=6)
    return Line2D([], [], color=col, lw=1.4, ls=(0, (4, 3)),
                  label=f"piece {piece_tex(p)}: area {show(pr.volume, 36)}")


def _draw_flat_piece(ax, pr: PieceResult, col):
    """A point or segment piece, drawn over the frame (it may lie on the box's side)."""
    from matplotlib.lines import Line2D

    p = pr.piece
    vl = vertices_l(p)
    if p.dimension == 0:
        ax.plot(*zip(*vl), "s", color=col, ms=7, zorder=5, clip_on=False)
    else:
        ax.plot(*zip(*vl), color=col, lw=3, zorder=5, clip_on=False)
    return Line2D([], [], color=col, lw=3, marker="s" if p.dimension == 0 else "",
                  label=f"piece {piece_tex(p)}: {dimension_word(p.dimension)}")


def _draw_line(ax, h: Hyperplane, col, L, full: list[PieceResult]):
    """The boundary line P_j in the box, an arrow into P_j^+ and its label; its legend handle."""
    from matplotlib.lines import Line2D

    nrm, _ = h.unit_form()
    eq = equation(h)
    sec = section(h)
    if len(sec) != 2:
        return Line2D([], [], color=col, lw=1.8,
                      label=f"$P_{{{h.label}}}$: {eq} (misses the open box)")
    (x0, y0), (x1, y1) = sec
    ax.plot([x0, x1], [y0, y1], color=col, lw=1.8, zorder=5, clip_on=False)
    mx, my = (x0 + x1) / 2, (y0 + y1) / 2
    ux, uy = float(nrm[0]), float(nrm[1])
    ext = max(L)
    ax.annotate("", xy=(mx + 0.07 * ext * ux, my + 0.07 * ext * uy), xytext=(mx, my),
                arrowprops=dict(arrowstyle="-|>", color=col, lw=1.4), zorder=6)
    # the label goes beside the line, preferably in the box but outside the GFPR
    spots = [(x0 + t * (x1 - x0) + side * 0.05 * ext * ux,
              y0 + t * (y1 - y0) + side * 0.05 * ext * uy)
             for t in (0.2, 0.8) for side in (1, -1)]
    tx, ty = min(spots, key=lambda q: (not (0 <= q[0] <= L[0] and 0 <= q[1] <= L[1]),
                                       any(inside(pr.piece, q) for pr in full)))
    ax.text(tx, ty, f"$P_{{{h.label}}}$", color=col, fontsize=12, fontweight="bold",
            ha="center", va="center", zorder=6)
    return Line2D([], [], color=col, lw=1.8, label=f"$P_{{{h.label}}}$: {eq}")


def _draw_disc_and_square(ax, candidate: Candidate) -> list:
    """The largest inscribed disc of the Stable GFPR and the largest square of a piece
    (icr.best_piece); legend handles."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle, Rectangle

    st = candidate.stable
    cx, cy = (float(x) for x in st.ball.center_l)
    r = float(st.radius)
    ax.add_patch(Circle((cx, cy), r, fill=False, edgecolor=DISC_COLOUR, lw=2.0, zorder=7))
    ax.plot([cx, cx + r], [cy, cy], color=DISC_COLOUR, lw=1.2, zorder=7)
    ax.plot([cx], [cy], "x", color=DISC_COLOUR, ms=8, mew=2, zorder=7)
    centre = ", ".join(short(x) for x in st.ball.center_l)
    disc = Line2D([], [], color=DISC_COLOUR, lw=2.0, label=(
        f"largest inscribed disc, in {piece_tex(st.piece)}:\n  {equals('r', st.radius, 36)}\n"
        f"  centre ({centre})"))
    b = candidate.icr
    w = float(b.cube.half_width)
    qx, qy = (float(x) for x in b.cube.center_l)
    ax.add_patch(Rectangle((qx - w, qy - w), 2 * w, 2 * w, fill=False, edgecolor=CUBE_COLOUR,
                           lw=2.0, zorder=7))
    ax.plot([qx], [qy], "+", color=CUBE_COLOUR, ms=9, mew=2, zorder=7)
    centre = ", ".join(short(x) for x in b.cube.center_l)
    return [disc, Line2D([], [], color=CUBE_COLOUR, lw=2.0, label=(
        f"largest square, in {piece_tex(b.piece)}: each finger\n  anywhere within ± w "
        f"of ({centre}),\n  independently: {equals('w', b.cube.half_width, 30, '')}"))]


def _rectangle_axes(ax, candidate: Candidate, L) -> None:
    """The axes are exactly the rectangle; labels with the edge lengths; the title."""
    la, lb = candidate.labels
    ax.set_xlim(0, L[0])
    ax.set_ylim(0, L[1])
    ax.set_aspect("equal")
    ax.set_xlabel(f"{lname(la)} (arc length on edge {la}, 0 to "
                  f"{equals(f'$L_{{{la}}}$', candidate.edges[0].length, 28)})")
    ax.set_ylabel(f"{lname(lb)} (arc length on edge {lb}, 0 to "
                  f"{equals(f'$L_{{{lb}}}$', candidate.edges[1].length, 28)})")
    st = candidate.stable
    what = f"Stable GFPR {piece_tex(st.piece)}" if st is not None else "no full-dimensional piece"
    if len(candidate.hyperplanes) < 2:  # e.g. frictionless: eq. (31) needs two span vectors
        what += ("\n(one span vector: no pieces, the union of eq. (31) is empty; "
                 "the positions on $P_1$ balance the object)")
    ax.set_title(f"GFPR of candidate {candidate_label(candidate)} (2 fingers): boundary lines, "
                 f"pieces, {what}")

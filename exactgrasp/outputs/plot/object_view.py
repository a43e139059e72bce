"""The object figure (the paper's Fig. 7, for any polygon): the polygon, its edges and the
candidate's fingers."""

from __future__ import annotations

import math

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.polygon import Polygon
from exactgrasp.outputs.plot.style import FINGER_COLOURS, new_figure
from exactgrasp.outputs.plot.text import (align, candidate_label, equals, lname, piece_tex, short,
                                          title_name)
from exactgrasp.outputs.report import dec

__all__ = ["object_figure"]

#: Fill and outline of the friction cones.
_CONE_FILL, _CONE_EDGE = "#fdb462", "#b35806"


def object_figure(polygon: Polygon, candidate: Candidate | None = None, name: str | None = None):
    """The polygon, edge labels and directions, and the candidate's fingers (Fig. 7).

    For each finger of the candidate's Stable GFPR: the contact point r_0i + l_i t_i (eq. 9) with
    the friction cone spanned by the unit cone edges e_i1, e_i2 (eq. 1); on its edge, as a thick
    bar, the interval [c_i - w, c_i + w] of the largest piece cube (icr.best_piece: every finger
    anywhere in its bar, independently, and the object is held), and as a thin line inside the
    stable ball's cube [l_i - r/sqrt(n), l_i + r/sqrt(n)] (all the ball guarantees each finger
    on its own). ``name`` (the input's name field) heads the title.

    Args:
        polygon: The object.
        candidate: The candidate whose fingers are drawn, or None (the object alone).
        name: The input's name, heading the title, or None.

    Returns:
        The matplotlib Figure (on an Agg canvas, no pyplot), with one axes.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.object_view import object_figure
        >>> sq = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> fig = object_figure(sq, analyze_candidate(sq, friction_coefficients("1/3", 4), (1, 3)))
        >>> len(fig.axes), fig.axes[0].get_title().splitlines()[1]
        (1, 'Stable GFPR $V^{2}_{12}$, radius r = sqrt(2)/6 ≈ 0.236')
        >>> fig.clear()  # no pyplot: nothing else holds the figure
    """
    fig = new_figure("object")
    # the layout leaves the y label no margin when the equal aspect narrows the axes' height
    fig.get_layout_engine().set(rect=(0.012, 0, 0.988, 1))
    ax = fig.add_subplot()
    xs = [float(v[0]) for v in polygon.vertices]
    ys = [float(v[1]) for v in polygon.vertices]
    size = max(max(xs) - min(xs), max(ys) - min(ys))
    handles = _draw_polygon(ax, polygon, xs, ys, size)
    title = title_name(name) + _object_title(polygon)
    if candidate is not None:
        title += _candidate_title(candidate)
        if candidate.graspable and candidate.stable is not None:
            handles += _draw_fingers(ax, candidate, size)
    ax.set_title(title)
    ax.set_xlim(min(xs) - 0.25 * size, max(xs) + 0.25 * size)
    ax.set_ylim(min(ys) - 0.16 * size, max(ys) + 0.16 * size)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    fig.legend(handles=handles, loc="outside right upper", frameon=False, labelspacing=0.9)
    return fig


def _object_title(polygon: Polygon) -> str:
    turn = "counter-clockwise" if polygon.orientation > 0 else "clockwise"
    return f"Object ({len(polygon.edges)} edges, {turn})"


def _candidate_title(candidate: Candidate) -> str:
    """The title's tail: the candidate, and what its fingers show."""
    title = f", candidate {candidate_label(candidate)}"
    st = candidate.stable
    if not candidate.graspable:
        return title + ": not graspable"
    if st is None:
        return title + ": no full-dimensional piece, no recommended contacts"
    return title + (f"\nStable GFPR {piece_tex(st.piece)}, "
                    f"{equals('radius r', st.radius, 60, '')}\n"
                    f"recommended contacts; independent finger intervals "
                    f"(largest cube, in {piece_tex(candidate.icr.piece)})")


def _draw_polygon(ax, polygon: Polygon, xs, ys, size: float) -> list:
    """The object, its edges' labels and directions t_i and its vertices r_0i; legend handles."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from matplotlib.patches import Polygon as MplPolygon

    ax.add_patch(MplPolygon(list(zip(xs, ys)), closed=True, facecolor="0.93", edgecolor="black",
                            lw=1.6, zorder=1))
    for e in polygon.edges:
        _edge_arrow(ax, e, size)
    for i, v in enumerate(polygon.vertices):
        _vertex_label(ax, polygon, i, v, size)
    return [Patch(facecolor="0.93", edgecolor="black", label="object"),
            Line2D([], [], color="0.35", marker=">", lw=1.2,
                   label="edge direction $t_i$ ($l_i = 0$ at $r_{0i}$)")]


def _edge_arrow(ax, e, size: float) -> None:
    """The edge's direction t_i as an arrow just outside its middle, and its label beyond."""
    (sx, sy), (ex, ey) = [float(x) for x in e.start], [float(x) for x in e.end]
    L = math.hypot(ex - sx, ey - sy)
    tx, ty = (ex - sx) / L, (ey - sy) / L
    nx, ny = float(e.inward[0]) / L, float(e.inward[1]) / L
    mx, my = (sx + ex) / 2, (sy + ey) / 2
    half = min(0.18 * L, 0.08 * size)
    off = 0.035 * size
    ax.annotate("", xy=(mx + half * tx - off * nx, my + half * ty - off * ny),
                xytext=(mx - half * tx - off * nx, my - half * ty - off * ny),
                arrowprops=dict(arrowstyle="-|>", color="0.35", lw=1.2), zorder=3)
    lab = 0.07 * size
    ax.text(mx - lab * nx, my - lab * ny, f"edge {e.label}", fontsize=10, fontweight="bold",
            zorder=4, **align(-nx, -ny))


def _vertex_label(ax, polygon: Polygon, i: int, v, size: float) -> None:
    """Vertex r_0i (the start of edge i) and its coordinates, outside the corner."""
    prev, cur = polygon.edges[i - 1], polygon.edges[i]
    ox = -(float(prev.inward[0]) / float(prev.length) + float(cur.inward[0]) / float(cur.length))
    oy = -(float(prev.inward[1]) / float(prev.length) + float(cur.inward[1]) / float(cur.length))
    norm = math.hypot(ox, oy) or 1.0
    ox, oy = ox / norm, oy / norm
    px, py = float(v[0]) + 0.025 * size * ox, float(v[1]) + 0.025 * size * oy
    ax.plot([float(v[0])], [float(v[1])], "o", color="black", ms=3, zorder=4)
    ax.text(px, py, f"$r_{{0{i + 1}}}$ ({short(v[0])}, {short(v[1])})", fontsize=8.5,
            color="0.2", zorder=4, **align(ox, oy))


def _draw_fingers(ax, candidate: Candidate, size: float) -> list:
    """Every finger of the Stable GFPR (:func:`_draw_finger`); legend handles."""
    st, cube = candidate.stable, candidate.icr.cube
    wb = float(candidate.ball_cube.half_width)
    w = float(cube.half_width)
    cols = {}
    for col in candidate.columns:
        cols.setdefault(col.edge, []).append(col)
    handles = []
    for k, (e, lc, cc, pt) in enumerate(zip(candidate.edges, st.ball.center_l, cube.center_l,
                                            candidate.contact_points())):
        colour = FINGER_COLOURS[k % len(FINGER_COLOURS)]
        units = [ce.unit for ce in cols[e.label]]
        handles.append(_draw_finger(ax, e, lc, float(cc), pt, (w, wb), units, 0.16 * size,
                                    colour))
    return handles + _finger_legend(candidate, cube, wb)


def _draw_finger(ax, e, lc, cc: float, pt, widths, units, cone_len: float, colour):
    """One finger on edge e at l_i = lc: its cube interval [cc - w, cc + w] as a thick bar, the
    stable ball's [lc - wb, lc + wb] as a thin line, its contact point and friction cone."""
    from matplotlib.lines import Line2D

    w, wb = widths
    L = float(e.length)
    l = float(lc)
    a, b = cc - w, cc + w     # inside [0, L]: the cube is in the box
    sx, sy = float(e.start[0]), float(e.start[1])
    tx, ty = float(e.d[0]) / L, float(e.d[1]) / L
    ax.plot([sx + a * tx, sx + b * tx], [sy + a * ty, sy + b * ty], color=colour,
            lw=7, alpha=0.75, solid_capstyle="butt", zorder=2)
    ax.plot([sx + (l - wb) * tx, sx + (l + wb) * tx],
            [sy + (l - wb) * ty, sy + (l + wb) * ty], color="black", lw=1.6,
            solid_capstyle="butt", zorder=2.5)
    _draw_cone(ax, float(pt[0]), float(pt[1]), units, cone_len)
    return Line2D([], [], color=colour, lw=7, alpha=0.75, label=(
        f"finger on edge {e.label}: {equals(lname(e.label), lc, 34)}\n"
        f"  contact ({short(pt[0])}, {short(pt[1])})\n"
        f"  lands anywhere in [{dec(a)}, {dec(b)}]"))


def _draw_cone(ax, px: float, py: float, units, cone_len: float) -> None:
    """The friction cone at the contact (px, py) (a wedge, or one arrow for mu = 0), and the
    contact point."""
    from matplotlib.patches import Polygon as MplPolygon

    wedge = [(px, py)] + [(px + cone_len * float(u[0]), py + cone_len * float(u[1]))
                          for u in units]
    if len(wedge) == 3:
        ax.add_patch(MplPolygon(wedge, closed=True, facecolor=_CONE_FILL, alpha=0.6,
                                edgecolor=_CONE_EDGE, lw=1.0, zorder=3))
    else:
        ax.annotate("", xy=wedge[1], xytext=wedge[0], zorder=3,
                    arrowprops=dict(arrowstyle="-|>", color=_CONE_EDGE, lw=1.2))
    ax.plot([px], [py], "o", color="black", mec="white", ms=7, zorder=5)


def _finger_legend(candidate: Candidate, cube, wb: float) -> list:
    """Legend handles of the cones, the contacts, the bars and the thin lines."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    # a long mu (1e-150 has 151 digits) as its decimal: the legend would push the axes out
    mus = sorted({short(col.mu, 24) for col in candidate.columns})
    return [Patch(facecolor=_CONE_FILL, alpha=0.6, edgecolor=_CONE_EDGE,
                  label=f"friction cone (mu = {', '.join(mus)})"),
            Line2D([], [], color="black", marker="o", mec="white", ms=7, lw=0,
                   label="recommended contact point"),
            Line2D([], [], color="0.5", lw=7, alpha=0.75, label=(
                f"thick bar: each finger anywhere in its bar,\n  whatever the others do "
                f"(cube {equals('w', cube.half_width, 24, '')})")),
            Line2D([], [], color="black", lw=1.6, label=(
                f"thin line: what the stable ball alone\n  guarantees each finger "
                f"(w = r/√{len(candidate.edges)} ≈ {dec(wb)})"))]

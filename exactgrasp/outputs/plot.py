"""Figures of the method, drawn from the exact pipeline (the paper's Figs. 7-10, for any polygon).

Every coordinate drawn comes from the exact results of analysis.py -- piece vertices, facets,
hyperplane sections of the box, ball centres and radii, contact points -- converted to float only
to be drawn. Nothing here decides anything: which vertices lie on a facet, where a hyperplane
cuts the box and which pieces are the largest are exact; floats only sort a face's vertices by
angle for drawing.

Figures of one candidate (edges i_1, ..., i_n; coordinates l = (l_i1, ..., l_in), arc length):

- ``object``: the polygon with its edge labels and directions t_i (l_i = 0 at r_0i), the friction
  cones at the recommended contact points and, on each finger's edge, the independent contact
  region: the interval [c_i - w, c_i + w] of the largest piece cube (icr.py), within which that
  finger may land whatever the others do, and inside it the smaller interval that the stable ball
  alone guarantees, [l_i - r/sqrt(n), l_i + r/sqrt(n)] (the ball allows joint moves |Δl| <= r,
  not ±r per finger) (the paper's Fig. 7);
- 2 fingers, ``region``: the rectangle [0, L_1] x [0, L_2] with the boundary lines P_j, the pieces,
  the GFPR (their union, one flat colour), the largest inscribed disc and the largest square;
- 3 fingers, ``hyperplanes``: the box and the planes P_j clipped to it (Fig. 8); ``pieces``: every
  full-dimensional piece and their union (Fig. 9); ``balls``: the inscribed balls of the three
  pieces with the largest radii inside their pieces (Fig. 10); ``cube``: the largest cube of
  finger positions inside its piece, beside the stable ball with the cube it contains.

matplotlib is imported only inside the functions, and only its object-oriented API with the Agg
canvas is used (no pyplot, no global backend switch). Output is deterministic: fixed size and
dpi, no dates in the files.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path
from typing import Sequence

from exactgrasp.core.analysis import Candidate
from exactgrasp.errors import InputError
from exactgrasp.outputs.inputs import output_dir
from exactgrasp.core.hyperplanes import Hyperplane
from exactgrasp.core.polygon import Polygon
from exactgrasp.core.regions import Piece, facet_vertices, section
from exactgrasp.outputs.report import dec
from exactgrasp.core.stable import PieceResult, tie_ranked

__all__ = ["figures", "write_figures", "object_figure", "region_figure", "hyperplanes_figure",
           "pieces_figure", "balls_figure", "cube_figure", "file_stem", "figure_size",
           "GFPR_COLOUR", "BALL_COLOUR", "CUBE_COLOUR", "DPI",
           "FORMATS", "FIGURE_SIZES"]

#: Flat fill of the GFPR in the 2-finger figure (drawn without antialiasing: tests count it).
GFPR_COLOUR = "#66c2a5"
#: Most pieces drawn one by one in the pieces figure (the most stable ones; the union shows all).
MAX_PANELS = 15
#: Longest exact volume written in a small panel of the pieces figure (characters).
PANEL_EXACT = 22
#: Resolution of the written files (dots per inch).
DPI = 100
FORMATS = ("png", "svg")
#: Figure sizes in inches, by figure name (pixels = inches * DPI).
FIGURE_SIZES = {"object": (10.0, 5.6), "region": (10.5, 6.0), "hyperplanes": (10.0, 7.0),
                "pieces": (17.0, 7.5),
                "balls": (16.0, 5.4), "cube": (12.0, 5.6)}
#: What each figure shows (the CLI prints it beside the file name).
DESCRIPTIONS = {
    "object": "the object, friction cones at the recommended contacts, independent finger "
              "intervals (Fig. 7)",
    "region": "the (l_1, l_2) rectangle: boundary lines, pieces, GFPR, largest disc and square",
    "hyperplanes": "the boundary hyperplanes clipped to the box of finger positions (Fig. 8)",
    "pieces": "the full-dimensional pieces and their union, the GFPR (Fig. 9)",
    "balls": "the inscribed balls of the pieces with the three largest radii (Fig. 10)",
    "cube": "the largest cube of finger positions in its piece, beside the stable ball's cube",
}

_RC = {"svg.hashsalt": "exactgrasp", "font.size": 10, "axes.titlesize": 10,
       "legend.fontsize": 9, "path.simplify": False}
_PLANE_COLOURS = ("#e41a1c", "#377eb8", "#984ea3", "#ff7f00", "#a65628", "#f781bf", "#4daf4a",
                  "#999999")
_DISC = "#c51b7d"
#: Colour of the inscribed balls in the 3-finger figure (no piece has it).
BALL_COLOUR = "#d62728"
#: Colour of the independent-contact-region cubes and squares (no piece has it).
CUBE_COLOUR = "#2166ac"
_FINGER_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e")


# ---------------------------------------------------------------------------- helpers

def _mpl():
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    return matplotlib, Figure, FigureCanvasAgg


def _pieces_grid(k: int) -> tuple[int, int]:
    """(rows, columns) of the small panels of the pieces figure for k full-dimensional pieces."""
    shown = min(k, MAX_PANELS)
    rows = 2 if shown <= 10 else 3
    return rows, max(1, math.ceil(shown / rows))


def figure_size(name: str, candidate: Candidate | None = None) -> tuple[float, float]:
    """Size in inches of figure ``name`` (pixels = inches * DPI); the pieces figure grows with
    the number of full-dimensional pieces."""
    if name == "pieces" and candidate is not None:
        rows, cols = _pieces_grid(sum(pr.piece.full_dimensional for pr in candidate.pieces))
        return (6.5 + 2.1 * max(cols, 2), 7.5 if rows == 2 else 10.0)
    return FIGURE_SIZES[name]


def _new_figure(name: str, candidate: Candidate | None = None):
    _, Figure, FigureCanvasAgg = _mpl()
    fig = Figure(figsize=figure_size(name, candidate), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def _show(v, width: int = 48, indent: str = "    ") -> str:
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


def _equals(label: str, v, width: int = 48, indent: str = "    ") -> str:
    """'label = <exact> ≈ <decimal>' (:func:`_show`), or 'label ≈ <decimal>' for a long value."""
    shown = _show(v, width, indent)
    return f"{label} {shown}" if shown.startswith("≈") else f"{label} = {shown}"


def _short(v, limit: int = 12) -> str:
    """The exact value when it is short, else its decimal (for coordinates in legends)."""
    s = str(v)
    return s if len(s) <= limit else f"≈{dec(v)}"


def _title_name(name: str | None, width: int = 64) -> str:
    """The input's ``name`` as the first line of a title ("" when there is none)."""
    if not name:
        return ""
    text = "".join(c if c.isprintable() else " " for c in name)
    return (text if len(text) <= width else text[:width - 1].rstrip() + "…") + "\n"


def _labels(c: Candidate) -> str:
    return "-".join(str(x) for x in c.labels)


def _lname(label: int) -> str:
    return f"$l_{{{label}}}$"


def _piece_tex(p: Piece) -> str:
    return f"$V^{{{p.side}}}_{{{p.q}{p.r}}}$"


def _lengths(c: Candidate) -> list[float]:
    return [float(e.length) for e in c.edges]


def _piece_colours(c: Candidate) -> dict:
    """One colour per full-dimensional piece in (q, r, side) order, the same in every figure;
    lower-dimensional pieces are black."""
    from matplotlib import colormaps

    tab20 = colormaps["tab20"].colors
    palette = [tab20[i] for i in range(0, 20, 2) if i != 6] + [tab20[i] for i in range(1, 20, 2)
                                                             if i != 7]  # no red: balls are red
    keys = [pr.piece.key for pr in c.pieces if pr.piece.full_dimensional]
    out = {k: palette[i % len(palette)] for i, k in enumerate(keys)}
    out.update({pr.piece.key: "black" for pr in c.pieces
                if not pr.piece.empty and not pr.piece.full_dimensional})
    return out


def _section(h: Hyperplane) -> list[tuple[float, ...]]:
    """Vertices (arc length, floats) of P_j ∩ box; exact (regions.section), then converted."""
    return [tuple(float(x) for x in v) for v in section(h)]


def _sort_planar(points: Sequence[Sequence[float]], normal: Sequence[float] | None = None):
    """Points of a convex polygon (in 2D or on a plane in 3D) in angular order around their mean."""
    import numpy as np

    P = np.asarray(points, dtype=float)
    if len(P) < 3:
        return [tuple(p) for p in P]
    m = P.mean(axis=0)
    D = P - m
    if P.shape[1] == 2:
        ang = np.arctan2(D[:, 1], D[:, 0])
    else:
        if normal is None:
            _, _, vt = np.linalg.svd(D)
            normal = vt[2]
        nrm = np.asarray(normal, dtype=float)
        u = D[np.argmax(np.linalg.norm(D, axis=1))]
        u = u / np.linalg.norm(u)
        w = np.cross(nrm, u)
        w = w / np.linalg.norm(w)
        ang = np.arctan2(D @ w, D @ u)
    return [tuple(P[i]) for i in np.argsort(ang, kind="stable")]


def _vertices_l(p: Piece) -> list[tuple[float, ...]]:
    return [tuple(float(x) for x in v) for v in p.vertices_l]


def _faces(p: Piece) -> list[list[tuple[float, ...]]]:
    """The facets of a full-dimensional 3D piece as polygons (vertex sets exact, order by angle)."""
    Ls = [math.sqrt(float(L2)) for L2 in p.lengths2]
    vl = _vertices_l(p)
    faces = []
    for f, ids in zip(p.facets, facet_vertices(p)):
        con = p.constraints[f]
        on = [vl[i] for i in ids]
        if len(on) >= 3:
            normal = [float(ci) / L for ci, L in zip(con.c, Ls)]
            faces.append(_sort_planar(on, normal))
    return faces


def _inside(p: Piece, l: Sequence[float]) -> bool:
    """Float membership of a point (arc length) in a piece: only to place a label."""
    s = [x / math.sqrt(float(L2)) for x, L2 in zip(l, p.lengths2)]
    return all(float(con.c0) + sum(float(c) * x for c, x in zip(con.c, s)) >= 0
               for con in p.constraints)


def _box3d(ax, c: Candidate, *, full_labels: bool = True, zoom: float = 0.95) -> None:
    import itertools

    L = _lengths(c)
    corners = list(itertools.product(*[(0.0, x) for x in L]))
    for a, b in itertools.combinations(corners, 2):
        if sum(x != y for x, y in zip(a, b)) == 1:
            ax.plot(*zip(a, b), color="0.55", lw=0.7)
    ax.set_xlim(0, L[0])
    ax.set_ylim(0, L[1])
    ax.set_zlim(0, L[2])
    ax.set_box_aspect(L, zoom=zoom)
    labs = c.labels
    if full_labels:
        from matplotlib.ticker import MaxNLocator

        ax.set_xlabel(f"{_lname(labs[0])} (arc length)")
        ax.set_ylabel(f"{_lname(labs[1])} (arc length)")
        ax.set_zlabel(f"{_lname(labs[2])} (arc length)")
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # few ticks: labels of 3D axes collide
            axis.set_major_locator(MaxNLocator(nbins=7, steps=[1, 2, 5, 10]))
    else:
        # the far end of each axis only: "0" of one axis sits at the end of the next
        ax.set_xlabel(_lname(labs[0]), labelpad=-8)
        ax.set_ylabel(_lname(labs[1]), labelpad=-8)
        ax.set_zlabel(_lname(labs[2]), labelpad=-8)
        ax.set_xticks([0, L[0]], ["", f"{L[0]:.4g}"])
        ax.set_yticks([0, L[1]], ["", f"{L[1]:.4g}"])
        ax.set_zticks([0, L[2]], ["", f"{L[2]:.4g}"])
        ax.tick_params(labelsize=7, pad=-2)
    ax.view_init(elev=22, azim=-58)


def _draw_piece3d(ax, pr: PieceResult, colour, *, alpha: float, edge="0.15", lw=0.6) -> None:
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    p = pr.piece
    if p.full_dimensional:
        ax.add_collection3d(Poly3DCollection(_faces(p), facecolor=colour, edgecolor=edge,
                                             linewidths=lw, alpha=alpha))
        return
    vl = _vertices_l(p)
    if p.dimension == 0:
        ax.scatter(*zip(*vl), color=colour, s=30, edgecolor="black", depthshade=False)
    elif p.dimension == 1:
        ax.plot(*zip(*vl), color=colour, lw=2.5)
    else:
        ax.add_collection3d(Poly3DCollection([_sort_planar(vl)], facecolor=colour,
                                             edgecolor=edge, linewidths=lw, alpha=alpha))


def _require(c: Candidate, n: int, what: str) -> None:
    if len(c.edges) != n:
        raise InputError(f"the {what} figure needs {n} fingers; candidate {_labels(c)} has "
                         f"{len(c.edges)}")
    if not c.graspable:
        raise InputError(f"candidate {_labels(c)} is not graspable: it has no GFPR to draw")


def _align(ox: float, oy: float) -> dict:
    """Text alignment that puts a label on the side (ox, oy) of its anchor point."""
    return {"ha": "right" if ox < -0.35 else "left" if ox > 0.35 else "center",
            "va": "top" if oy < -0.35 else "bottom" if oy > 0.35 else "center"}


def _equation(h: Hyperplane, width: int = 60) -> str:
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


def _dimension_word(d: int) -> str:
    return {0: "a point", 1: "a segment", 2: "a polygon"}.get(d, f"dimension {d}")


# ---------------------------------------------------------------------------- the object

def object_figure(polygon: Polygon, candidate: Candidate | None = None, name: str | None = None):
    """The polygon, edge labels and directions, and the candidate's fingers (Fig. 7).

    For each finger of the candidate's Stable GFPR: the contact point r_0i + l_i t_i (eq. 9) with
    the friction cone spanned by the unit cone edges e_i1, e_i2 (eq. 1); on its edge, as a thick
    bar, the interval [c_i - w, c_i + w] of the largest piece cube (icr.best_piece: every finger
    anywhere in its bar, independently, and the object is held), and as a thin line inside the
    stable ball's cube [l_i - r/sqrt(n), l_i + r/sqrt(n)] (all the ball guarantees each finger
    on its own). ``name`` (the input's name field) heads the title.
    """
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from matplotlib.patches import Polygon as MplPolygon

    fig = _new_figure("object")
    # the layout leaves the y label no margin when the equal aspect narrows the axes' height
    fig.get_layout_engine().set(rect=(0.012, 0, 0.988, 1))
    ax = fig.add_subplot()
    xs = [float(v[0]) for v in polygon.vertices]
    ys = [float(v[1]) for v in polygon.vertices]
    size = max(max(xs) - min(xs), max(ys) - min(ys))
    ax.add_patch(MplPolygon(list(zip(xs, ys)), closed=True, facecolor="0.93", edgecolor="black",
                            lw=1.6, zorder=1))
    handles = [Patch(facecolor="0.93", edgecolor="black", label="object")]
    N = len(polygon.edges)
    for e in polygon.edges:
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
                zorder=4, **_align(-nx, -ny))
    for i, v in enumerate(polygon.vertices):
        prev, cur = polygon.edges[i - 1], polygon.edges[i]
        ox = -(float(prev.inward[0]) / float(prev.length) + float(cur.inward[0]) / float(cur.length))
        oy = -(float(prev.inward[1]) / float(prev.length) + float(cur.inward[1]) / float(cur.length))
        norm = math.hypot(ox, oy) or 1.0
        ox, oy = ox / norm, oy / norm
        px, py = float(v[0]) + 0.025 * size * ox, float(v[1]) + 0.025 * size * oy
        ax.plot([float(v[0])], [float(v[1])], "o", color="black", ms=3, zorder=4)
        ax.text(px, py, f"$r_{{0{i + 1}}}$ ({_short(v[0])}, {_short(v[1])})", fontsize=8.5, color="0.2",
                zorder=4, **_align(ox, oy))
    handles.append(Line2D([], [], color="0.35", marker=">", lw=1.2,
                          label="edge direction $t_i$ ($l_i = 0$ at $r_{0i}$)"))
    title = _title_name(name) + f"Object ({N} edges, {'counter-clockwise' if polygon.orientation > 0 else 'clockwise'})"
    if candidate is not None:
        title += f", candidate {_labels(candidate)}"
        st = candidate.stable
        if not candidate.graspable:
            title += ": not graspable"
        elif st is None:
            title += ": no full-dimensional piece, no recommended contacts"
        else:
            cube = candidate.icr.cube
            title += (f"\nStable GFPR {_piece_tex(st.piece)}, "
                      f"{_equals('radius r', st.radius, 60, '')}\n"
                      f"recommended contacts; independent finger intervals "
                      f"(largest cube, in {_piece_tex(candidate.icr.piece)})")
            wb = float(candidate.ball_cube.half_width)
            w = float(cube.half_width)
            pts = candidate.contact_points()
            cone_len = 0.16 * size
            cols = {}
            for col in candidate.columns:
                cols.setdefault(col.edge, []).append(col)
            for k, (e, lc, cc, pt) in enumerate(zip(candidate.edges, st.ball.center_l,
                                                    cube.center_l, pts)):
                colour = _FINGER_COLOURS[k % len(_FINGER_COLOURS)]
                L = float(e.length)
                l = float(lc)
                a, b = float(cc) - w, float(cc) + w     # inside [0, L]: the cube is in the box
                sx, sy = float(e.start[0]), float(e.start[1])
                tx, ty = float(e.d[0]) / L, float(e.d[1]) / L
                ax.plot([sx + a * tx, sx + b * tx], [sy + a * ty, sy + b * ty], color=colour,
                        lw=7, alpha=0.75, solid_capstyle="butt", zorder=2)
                ax.plot([sx + (l - wb) * tx, sx + (l + wb) * tx],
                        [sy + (l - wb) * ty, sy + (l + wb) * ty], color="black", lw=1.6,
                        solid_capstyle="butt", zorder=2.5)
                px, py = float(pt[0]), float(pt[1])
                wedge = [(px, py)] + [(px + cone_len * float(u[0]), py + cone_len * float(u[1]))
                                      for u in (ce.unit for ce in cols[e.label])]
                if len(wedge) == 3:
                    ax.add_patch(MplPolygon(wedge, closed=True, facecolor="#fdb462", alpha=0.6,
                                            edgecolor="#b35806", lw=1.0, zorder=3))
                else:
                    ax.annotate("", xy=wedge[1], xytext=wedge[0], zorder=3,
                                arrowprops=dict(arrowstyle="-|>", color="#b35806", lw=1.2))
                ax.plot([px], [py], "o", color="black", mec="white", ms=7, zorder=5)
                handles.append(Line2D([], [], color=colour, lw=7, alpha=0.75, label=(
                    f"finger on edge {e.label}: {_equals(_lname(e.label), lc, 34)}\n"
                    f"  contact ({_short(pt[0])}, {_short(pt[1])})\n"
                    f"  lands anywhere in [{a:.3f}, {b:.3f}]")))
            mus = sorted({str(col.mu) for col in candidate.columns})
            handles.append(Patch(facecolor="#fdb462", alpha=0.6, edgecolor="#b35806",
                                 label=f"friction cone (mu = {', '.join(mus)})"))
            handles.append(Line2D([], [], color="black", marker="o", mec="white", ms=7, lw=0,
                                  label="recommended contact point"))
            handles.append(Line2D([], [], color="0.5", lw=7, alpha=0.75, label=(
                f"thick bar: each finger anywhere in its bar,\n  whatever the others do "
                f"(cube {_equals('w', cube.half_width, 24, '')})")))
            handles.append(Line2D([], [], color="black", lw=1.6, label=(
                f"thin line: what the stable ball alone\n  guarantees each finger "
                f"(w = r/√{len(candidate.edges)} ≈ {wb:.3f})")))
    ax.set_title(title)
    ax.set_xlim(min(xs) - 0.25 * size, max(xs) + 0.25 * size)
    ax.set_ylim(min(ys) - 0.16 * size, max(ys) + 0.16 * size)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    fig.legend(handles=handles, loc="outside right upper", frameon=False, labelspacing=0.9)
    return fig


# ---------------------------------------------------------------------------- 2 fingers

def region_figure(candidate: Candidate):
    """The 2-finger GFPR in the (l_1, l_2) rectangle [0, L_1] x [0, L_2].

    The axes are exactly the rectangle. The GFPR (union of the pieces) is filled with the flat
    colour GFPR_COLOUR without antialiasing; with two fingers there are at most two span vectors
    (E1 is 2 x 4 of rank 2), so the pieces are V^1_12 and V^2_12, which meet only on
    P_1 ∩ P_2: their outlines are the outline of the GFPR. Each boundary line P_j carries an arrow
    into P_j^+; the circle is the largest inscribed disc of the Stable GFPR, the square the
    largest square of a piece (icr.best_piece: both fingers anywhere within ± w, independently).
    """
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle, Patch, Rectangle
    from matplotlib.patches import Polygon as MplPolygon

    _require(candidate, 2, "region")
    fig = _new_figure("region")
    ax = fig.add_subplot()
    L = _lengths(candidate)
    la, lb = candidate.labels
    colours = _piece_colours(candidate)
    handles = [Patch(facecolor=GFPR_COLOUR, label="GFPR (union of the pieces)")]
    full = [pr for pr in candidate.pieces if pr.piece.full_dimensional]
    for pr in full:
        ax.add_patch(MplPolygon(_sort_planar(_vertices_l(pr.piece)), closed=True,
                                facecolor=GFPR_COLOUR, edgecolor="none", lw=0,
                                antialiased=False, zorder=1))
    for pr in candidate.pieces:
        p = pr.piece
        if p.empty:
            continue
        vl = _vertices_l(p)
        col = colours[p.key]
        if p.full_dimensional:
            poly = _sort_planar(vl)
            ax.add_patch(MplPolygon(poly, closed=True, fill=False, edgecolor="black", lw=2.2,
                                    zorder=3))
            ax.add_patch(MplPolygon(poly, closed=True, fill=False, edgecolor=col, lw=1.4,
                                    ls=(0, (4, 3)), zorder=4))
            gx = sum(v[0] for v in vl) / len(vl)
            gy = sum(v[1] for v in vl) / len(vl)
            if pr.ball is not None:  # halfway to the vertex farthest from the disc's centre
                bx, by = (float(x) for x in pr.ball.center_l)
                fx, fy = max(vl, key=lambda v: (v[0] - bx) ** 2 + (v[1] - by) ** 2)
                gx, gy = (gx + fx) / 2, (gy + fy) / 2
            ax.text(gx, gy, _piece_tex(p), color="black", fontsize=14, ha="center",
                    va="center", zorder=6)
            handles.append(Line2D([], [], color=col, lw=1.4, ls=(0, (4, 3)),
                                  label=f"piece {_piece_tex(p)}: area {_show(pr.volume, 36)}"))
        else:
            if p.dimension == 0:
                ax.plot(*zip(*vl), "s", color=col, ms=7, zorder=5, clip_on=False)
            else:
                ax.plot(*zip(*vl), color=col, lw=3, zorder=5, clip_on=False)
            handles.append(Line2D([], [], color=col, lw=3, marker="s" if p.dimension == 0 else "",
                                  label=f"piece {_piece_tex(p)}: {_dimension_word(p.dimension)}"))
    handles.append(Line2D([], [], color="black", lw=2.2, label="outline of the GFPR"))
    ext = max(L)
    for k, h in enumerate(candidate.hyperplanes):
        col = _PLANE_COLOURS[k % len(_PLANE_COLOURS)]
        nrm, _ = h.unit_form()
        eq = _equation(h)
        sec = _section(h)
        if len(sec) == 2:
            (x0, y0), (x1, y1) = sec
            ax.plot([x0, x1], [y0, y1], color=col, lw=1.8, zorder=5, clip_on=False)
            mx, my = (x0 + x1) / 2, (y0 + y1) / 2
            ux, uy = float(nrm[0]), float(nrm[1])
            ax.annotate("", xy=(mx + 0.07 * ext * ux, my + 0.07 * ext * uy), xytext=(mx, my),
                        arrowprops=dict(arrowstyle="-|>", color=col, lw=1.4), zorder=6)
            # the label goes beside the line, preferably in the box but outside the GFPR
            spots = [(x0 + t * (x1 - x0) + side * 0.05 * ext * ux,
                      y0 + t * (y1 - y0) + side * 0.05 * ext * uy)
                     for t in (0.2, 0.8) for side in (1, -1)]
            tx, ty = min(spots, key=lambda q: (not (0 <= q[0] <= L[0] and 0 <= q[1] <= L[1]),
                                               any(_inside(pr.piece, q) for pr in full)))
            ax.text(tx, ty, f"$P_{{{h.label}}}$", color=col, fontsize=12, fontweight="bold",
                    ha="center", va="center", zorder=6)
            handles.append(Line2D([], [], color=col, lw=1.8, label=f"$P_{{{h.label}}}$: {eq}"))
        else:
            handles.append(Line2D([], [], color=col, lw=1.8,
                                  label=f"$P_{{{h.label}}}$: {eq} (misses the open box)"))
    handles.append(Line2D([], [], color="0.3", marker=">", lw=1.4,
                          label="arrow: the side $P_j^+$ ($g_j \\geq 0$)"))
    st = candidate.stable
    if st is not None:
        cx, cy = (float(x) for x in st.ball.center_l)
        r = float(st.radius)
        ax.add_patch(Circle((cx, cy), r, fill=False, edgecolor=_DISC, lw=2.0, zorder=7))
        ax.plot([cx, cx + r], [cy, cy], color=_DISC, lw=1.2, zorder=7)
        ax.plot([cx], [cy], "x", color=_DISC, ms=8, mew=2, zorder=7)
        centre = ", ".join(_short(x) for x in st.ball.center_l)
        handles.append(Line2D([], [], color=_DISC, lw=2.0, label=(
            f"largest inscribed disc, in {_piece_tex(st.piece)}:\n  {_equals('r', st.radius, 36)}\n"
            f"  centre ({centre})")))
        b = candidate.icr
        w = float(b.cube.half_width)
        qx, qy = (float(x) for x in b.cube.center_l)
        ax.add_patch(Rectangle((qx - w, qy - w), 2 * w, 2 * w, fill=False, edgecolor=CUBE_COLOUR,
                               lw=2.0, zorder=7))
        ax.plot([qx], [qy], "+", color=CUBE_COLOUR, ms=9, mew=2, zorder=7)
        centre = ", ".join(_short(x) for x in b.cube.center_l)
        handles.append(Line2D([], [], color=CUBE_COLOUR, lw=2.0, label=(
            f"largest square, in {_piece_tex(b.piece)}: each finger\n  anywhere within ± w "
            f"of ({centre}),\n  independently: {_equals('w', b.cube.half_width, 30, '')}")))
    ax.set_xlim(0, L[0])
    ax.set_ylim(0, L[1])
    ax.set_aspect("equal")
    ax.set_xlabel(f"{_lname(la)} (arc length on edge {la}, 0 to "
                  f"{_equals(f'$L_{{{la}}}$', candidate.edges[0].length, 28)})")
    ax.set_ylabel(f"{_lname(lb)} (arc length on edge {lb}, 0 to "
                  f"{_equals(f'$L_{{{lb}}}$', candidate.edges[1].length, 28)})")
    what = f"Stable GFPR {_piece_tex(st.piece)}" if st is not None else "no full-dimensional piece"
    if len(candidate.hyperplanes) < 2:  # e.g. frictionless: eq. (31) needs two span vectors
        what += ("\n(one span vector: no pieces, the union of eq. (31) is empty; "
                 "the positions on $P_1$ balance the object)")
    ax.set_title(f"GFPR of candidate {_labels(candidate)} (2 fingers): boundary lines, pieces, "
                 f"{what}")
    fig.legend(handles=handles, loc="outside right upper", frameon=False, labelspacing=0.9)
    return fig


# ---------------------------------------------------------------------------- 3 fingers

def hyperplanes_figure(candidate: Candidate):
    """The box 0 <= l_i <= L_i and each boundary plane P_j clipped to it (Fig. 8)."""
    from matplotlib.patches import Patch
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    _require(candidate, 3, "hyperplanes")
    fig = _new_figure("hyperplanes")
    ax = fig.add_subplot(projection="3d")
    _box3d(ax, candidate)
    handles = []
    placed: list[tuple[float, ...]] = []
    L = _lengths(candidate)
    for k, h in enumerate(candidate.hyperplanes):
        col = _PLANE_COLOURS[k % len(_PLANE_COLOURS)]
        sec = _section(h)
        eq = _equation(h)
        if len(sec) >= 3:
            poly = _sort_planar(sec, [float(x) for x in h.normal_l])
            ax.add_collection3d(Poly3DCollection([poly], facecolor=col, edgecolor=col,
                                                 linewidths=1.2, alpha=0.35))
            g = [sum(p[i] for p in poly) / len(poly) for i in range(3)]
            # label spots halfway to each vertex; take the one farthest from earlier labels
            spots = [tuple(g[i] + 0.5 * (v[i] - g[i]) for i in range(3)) for v in poly]
            spot = max(spots, key=lambda q: min(
                (sum(((q[i] - o[i]) / L[i]) ** 2 for i in range(3)) for o in placed),
                default=0.0))
            placed.append(spot)
            gx, gy, gz = spot
            ax.text(gx, gy, gz, f"$P_{{{h.label}}}$", color=col, fontsize=14,
                    fontweight="bold", ha="center", va="center", zorder=10,
                    bbox=dict(boxstyle="round,pad=0.15", facecolor="white", alpha=0.75,
                              edgecolor="none"))
            handles.append(Patch(facecolor=col, alpha=0.35, edgecolor=col,
                                 label=f"$P_{{{h.label}}}$: {eq}"))
        else:
            handles.append(Patch(facecolor="none", edgecolor=col,
                                 label=f"$P_{{{h.label}}}$: {eq} (does not cut the box)"))
    box = ", ".join(f"$0 \\leq {_lname(e.label)[1:-1]} \\leq$ {_show(e.length, 24)}"
                    for e in candidate.edges)
    handles.append(Patch(facecolor="none", edgecolor="0.55", label=f"edge bounds: {box}"))
    ax.set_title(f"Boundary hyperplanes of candidate {_labels(candidate)} in the box of finger "
                 f"positions\n(unit normal form; $P_j^+$ is the side where normal·l + offset ≥ 0)")
    fig.legend(handles=handles, loc="outside lower center", ncols=2, frameon=False)
    return fig


def pieces_figure(candidate: Candidate):
    """Every full-dimensional piece in its own panel, and all of them together: the GFPR (Fig. 9).

    Each piece is drawn by its facets: the vertices on a facet are those where the facet's
    constraint is tight (exact). Lower-dimensional pieces are drawn in the union panel only.
    """
    from matplotlib.patches import Patch

    _require(candidate, 3, "pieces")
    fig = _new_figure("pieces", candidate)
    # room for the 3D z labels, which overhang their axes (the last column's at the right edge)
    fig.get_layout_engine().set(w_pad=0.15, rect=(0, 0, 0.985, 1))
    colours = _piece_colours(candidate)
    full = [pr for pr in candidate.pieces if pr.piece.full_dimensional]
    flat = [pr for pr in candidate.pieces if not pr.piece.empty and not pr.piece.full_dimensional]
    empty = [pr for pr in candidate.pieces if pr.piece.empty]
    k = len(full)
    nrows, ncols = _pieces_grid(k)
    left, right = fig.subfigures(1, 2, width_ratios=[6.5, 2.1 * max(ncols, 2)])
    ax = left.add_subplot(projection="3d")
    _box3d(ax, candidate, zoom=0.9)
    for pr in full:
        _draw_piece3d(ax, pr, GFPR_COLOUR, alpha=0.2, edge="#1b7837", lw=0.5)
    for pr in flat:
        _draw_piece3d(ax, pr, "black", alpha=0.6)
        vl = _vertices_l(pr.piece)
        gx, gy, gz = (sum(v[i] for v in vl) / len(vl) for i in range(3))
        ax.text(gx, gy, gz, "  " + _piece_tex(pr.piece), fontsize=10, ha="left", va="bottom",
                zorder=10)
    def listing(prs, word):
        items = [_piece_tex(pr.piece) + word(pr) for pr in prs[:6]]
        return ", ".join(items) + (f" and {len(prs) - 6} more" if len(prs) > 6 else "")

    notes = []
    if flat:
        notes.append("lower-dimensional: " + listing(
            flat, lambda pr: f" ({_dimension_word(pr.piece.dimension)})"))
    if empty:
        notes.append("empty: " + listing(empty, lambda pr: ""))
    panels = full
    if k > MAX_PANELS:
        keep = {pr.piece.key for pr in tie_ranked(full)[:MAX_PANELS]}
        panels = [pr for pr in full if pr.piece.key in keep]
        notes.append(f"right: the {MAX_PANELS} with the largest inscribed balls")
    if len(candidate.hyperplanes) < 2:
        notes.append("one span vector: no pieces, the union of eq. (31) is empty; the positions "
                     "on $P_1$ balance the object")
    ax.set_title("\n".join(textwrap.wrap(
        f"GFPR of candidate {_labels(candidate)}: the union of the {k} full-dimensional pieces"
        + ("; " + "; ".join(notes) if notes else ""), 62)))
    for i, pr in enumerate(panels):
        sub = right.add_subplot(nrows, ncols, i + 1, projection="3d")
        _box3d(sub, candidate, full_labels=False, zoom=0.92)
        _draw_piece3d(sub, pr, colours[pr.piece.key], alpha=0.55)
        # a panel is about 24 characters wide: the decimal, then the exact value if it fits
        exact_v = str(pr.volume)
        sub.set_title(f"{_piece_tex(pr.piece)}\nvolume ≈ {dec(pr.volume)}"
                      + (f"\n= {exact_v}" if len(exact_v) <= PANEL_EXACT else ""), fontsize=8.5)
    handles = [Patch(facecolor=GFPR_COLOUR, alpha=0.35, edgecolor="#1b7837",
                     label="left: every piece drawn translucent, so overlaps look darker; "
                           "right: each full-dimensional piece with its volume (exact where it fits)")]
    fig.legend(handles=handles, loc="outside lower center", frameon=False)
    fig.suptitle(f"Pieces $V^1_{{qr}}$ = $P_q^+ \\cap P_r^- \\cap$ box, "
                 f"$V^2_{{qr}}$ = $P_q^- \\cap P_r^+ \\cap$ box (q < r) and their union, the GFPR",
                 fontsize=11)
    return fig


def _sphere(ax, centre: Sequence[float], r: float, colour) -> None:
    import numpy as np

    u = np.linspace(0.0, 2.0 * np.pi, 41)
    v = np.linspace(0.0, np.pi, 21)
    x = centre[0] + r * np.outer(np.cos(u), np.sin(v))
    y = centre[1] + r * np.outer(np.sin(u), np.sin(v))
    z = centre[2] + r * np.outer(np.ones_like(u), np.cos(v))
    ax.plot_surface(x, y, z, color=colour, alpha=0.85, linewidth=0, antialiased=True,
                    shade=True)


def balls_figure(candidate: Candidate, count: int = 3):
    """The largest inscribed balls of the ``count`` most stable pieces, inside them (Fig. 10).

    Pieces are ranked as in stable.py (radius, then volume, then (q, r, side)); the first is the
    Stable GFPR.
    """
    _require(candidate, 3, "balls")
    ranked = tie_ranked(candidate.pieces)[:count]
    if not ranked:
        raise InputError(f"candidate {_labels(candidate)} has no full-dimensional piece: "
                         f"no inscribed ball to draw")
    fig = _new_figure("balls")
    colours = _piece_colours(candidate)
    for i, pr in enumerate(ranked):
        # orthographic, same box and view in every panel: drawn sizes compare like the radii
        ax = fig.add_subplot(1, len(ranked), i + 1, projection="3d", proj_type="ortho",
                             computed_zorder=False)  # the ball over its translucent piece
        _box3d(ax, candidate)
        _draw_piece3d(ax, pr, colours[pr.piece.key], alpha=0.16, edge="0.25", lw=0.8)
        centre = [float(x) for x in pr.ball.center_l]
        _sphere(ax, centre, float(pr.radius), BALL_COLOUR)
        ax.scatter(*[[c] for c in centre], color="black", s=8, depthshade=False)
        role = "Stable GFPR" if i == 0 else f"rank {i + 1}"
        cs = ", ".join(f"{x:.3f}" for x in centre)
        ax.set_title(f"{_piece_tex(pr.piece)} ({role})\n{_equals('r', pr.radius, 46, '')}\n"
                     f"volume {_show(pr.volume, 46, '')}\ncentre ≈ ({cs})", fontsize=9.5)
    fig.suptitle(f"Largest inscribed balls of the {len(ranked)} pieces with the largest radii, "
                 f"candidate {_labels(candidate)} (red: ball; translucent: its piece)",
                 fontsize=11)
    return fig


def _draw_cube3d(ax, centre: Sequence[float], w: float, colour, alpha: float = 0.8) -> None:
    """The solid cube |l_i - c_i| <= w: its 6 faces."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    faces = []
    for axis in range(3):
        for sg in (-1, 1):
            quad = []
            for a, b in ((-1, -1), (-1, 1), (1, 1), (1, -1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = centre[axis] + sg * w
                o1, o2 = [i for i in range(3) if i != axis]
                p[o1], p[o2] = centre[o1] + a * w, centre[o2] + b * w
                quad.append(tuple(p))
            faces.append(quad)
    ax.add_collection3d(Poly3DCollection(faces, facecolor=colour, edgecolor="black", lw=0.6,
                                         alpha=alpha))


def cube_figure(candidate: Candidate):
    """The largest cube of finger positions (icr.best_piece) inside its piece, and beside it the
    stable ball with the cube it contains (w = r / sqrt(3)), in the same box and view.

    The cube is the independent contact regions: each finger anywhere in [c_i - w, c_i + w] of
    its edge, whatever the others do. Orthographic views of the same box: drawn sizes compare.
    """
    _require(candidate, 3, "cube")
    b, st = candidate.icr, candidate.stable
    if b is None:
        raise InputError(f"candidate {_labels(candidate)} has no full-dimensional piece: "
                         f"no cube to draw")
    fig = _new_figure("cube")
    colours = _piece_colours(candidate)
    bc = candidate.ball_cube
    panels = [(b, b.cube, None, f"largest cube, in {_piece_tex(b.piece)}"),
              (st, bc, st, f"the stable ball's cube, in {_piece_tex(st.piece)}")]
    for i, (pr, cube, ball, what) in enumerate(panels):
        ax = fig.add_subplot(1, 2, i + 1, projection="3d", proj_type="ortho",
                             computed_zorder=False)
        _box3d(ax, candidate)
        _draw_piece3d(ax, pr, colours[pr.piece.key], alpha=0.14, edge="0.25", lw=0.8)
        centre = [float(x) for x in cube.center_l]
        if ball is not None:
            _sphere(ax, centre, float(ball.radius), BALL_COLOUR)
            ax.collections[-1].set_alpha(0.25)
        _draw_cube3d(ax, centre, float(cube.half_width), CUBE_COLOUR)
        cs = ", ".join(f"{x:.3f}" for x in centre)
        extra = (f"\n(w = r/√3, {_equals('r', ball.radius, 30, '')})" if ball is not None else "")
        ax.set_title(f"{what}\n{_equals('w', cube.half_width, 46, '')}{extra}\n"
                     f"centre ≈ ({cs})", fontsize=9.5)
    fig.suptitle(f"Independent contact regions of candidate {_labels(candidate)}:\nevery "
                 f"finger anywhere in [c_i - w, c_i + w], whatever the others do\n(blue: the "
                 f"cube; red: the stable ball; translucent: the piece)", fontsize=10.5)
    return fig


# ---------------------------------------------------------------------------- all of them

def figures(polygon: Polygon, candidate: Candidate,
            name: str | None = None) -> list[tuple[str, object]]:
    """(name, Figure) for every figure that can be drawn for the candidate.

    The object always; with 2 fingers the region; with 3 fingers hyperplanes, pieces, balls and
    cube (balls and cube only when some piece is full-dimensional). More fingers: the object
    only.
    """
    out = [("object", object_figure(polygon, candidate, name))]
    if not candidate.graspable:
        return out
    n = len(candidate.edges)
    if n == 2:
        out.append(("region", region_figure(candidate)))
    elif n == 3:
        out.append(("hyperplanes", hyperplanes_figure(candidate)))
        out.append(("pieces", pieces_figure(candidate)))
        if candidate.stable is not None:
            out.append(("balls", balls_figure(candidate)))
            out.append(("cube", cube_figure(candidate)))
    return out


def file_stem(source: str | Path, candidate: Candidate) -> str:
    """'paper_1-2-4' for examples/paper.json and candidate 1-2-4."""
    return f"{Path(source).stem}_{_labels(candidate)}"


def write_figures(polygon: Polygon, candidate: Candidate, out_dir: str | Path, stem: str,
                  fmt: str = "png", name: str | None = None) -> list[tuple[Path, str]]:
    """Draw :func:`figures` and write them as ``out_dir/<stem>_<name>.<fmt>``.

    Returns (path, description) per file, in drawing order. Creates ``out_dir`` if needed.
    """
    if fmt not in FORMATS:
        raise InputError(f"--format: {fmt!r} is not one of {', '.join(FORMATS)}")
    matplotlib, _, _ = _mpl()
    out = output_dir(out_dir)
    meta = {"Software": None} if fmt == "png" else {"Date": None, "Creator": None}
    written = []
    with matplotlib.rc_context(_RC):
        for what, fig in figures(polygon, candidate, name):
            path = out / f"{stem}_{what}.{fmt}"
            try:
                fig.savefig(path, format=fmt, dpi=DPI, metadata=meta)
            except OSError as e:
                raise InputError(f"--out: cannot write {path} ({e.strerror or e})") from None
            written.append((path, DESCRIPTIONS[what]))
    return written

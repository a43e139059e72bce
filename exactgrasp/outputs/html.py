"""The interactive teaching page of one candidate (``exactgrasp html``): move the fingers, watch
the grasp hold or fail.

One self-contained HTML file per candidate: plotly's JavaScript is inlined, so the page opens
with no network. Everything it shows comes from the exact results of analysis.py (the
``Candidate`` and its ``PieceResult`` objects): the tables are the cells of the text report
(report.hyperplane_rows, piece_rows, stable_rows: exact and decimal), and the pictures are the
exact vertices, facets, hyperplane sections, balls and contact points converted to float only
to be drawn (as in plot.py).

- the object: its edges, the friction cone at each finger's current contact, the recommended
  contacts (the centre c of the stable ball, eq. 9) and on each finger's edge its independent
  contact region (ICR, icr.py): the interval [c_i - w, c_i + w] of the largest cube of finger
  positions (the best piece's, or the whole GFPR's with analyze's --true-icr), within which
  every finger may move at once and on its own. The stable ball allows *joint* moves,
  |l - c| <= r (the Euclidean norm of the vector of all the fingers' moves), not r per finger
  at once: the largest cube inside it has w = r/sqrt(n) (icr.ball_cube), drawn beside the ICR.
- one slider per finger (arc length l_i on its edge, 0 <= l_i <= L_i): the contacts move and a
  verdict says whether l is in the GFPR, by the test of regions.in_gfpr, min_j g_j(l) <= 0 <=
  max_j g_j(l) with g_j(l) = normal_j . l + offset_j (the hyperplanes' unit form), evaluated in
  the browser in floating point (labelled so on the page: near a boundary a float may err; the
  exact tables decide), and which full-dimensional pieces V^s_qr contain it (g_q >= 0 >= g_r for
  V^1_qr, eq. 25; g_q <= 0 <= g_r for V^2_qr, eq. 26);
- 3 fingers: the box with the pieces, the hyperplanes, the stable ball, the ICR cube and the
  ball's cube, rotatable,
  with the current point; 2 fingers: the (l_1, l_2) rectangle; more: 2-D sections of the GFPR
  through the current point (the same float test on a grid, in the browser).

Nothing from the input file reaches the page unescaped: text goes through html.escape, the
page's data through JSON with <, >, & and the line separators written as \\u escapes.
The output is deterministic (no ids, dates or random numbers): the same input gives the same
bytes.
"""

from __future__ import annotations

import html as _html
import itertools
import json
import math
from fractions import Fraction
from pathlib import Path
from typing import Sequence

from exactgrasp import __version__
from exactgrasp.core.analysis import Candidate
from exactgrasp.errors import GraspError, InputError
from exactgrasp.core.icr import finger_intervals
from exactgrasp.core.epsilon import centroid, torque_scale
from exactgrasp.outputs.files import write_atomic
from exactgrasp.outputs.html_exact import exact_data
from exactgrasp.outputs.html_story import GLOSSARY, group_of, steps, story_html
from exactgrasp.core.numbers import Radical
from exactgrasp.outputs.inputs import output_dir
from exactgrasp.outputs.plot.geometry import faces, scaled_floats, section, sort_planar, vertices_l
from exactgrasp.outputs.plot.style import (BALL_COLOUR, CUBE_COLOUR, FINGER_COLOURS, GFPR_COLOUR,
                                           piece_colours)
from exactgrasp.core.polygon import Polygon
from exactgrasp.core.regions import gfpr_boundary
from exactgrasp.outputs.report import (dec, hyperplane_rows, icr_cube, icr_interval_rows, icr_rows, num,
                               piece_rows, stable_rows)
from exactgrasp.core.stable import tie_ranked

__all__ = ["page_data", "page", "write_page", "icr_name", "GRID", "SECTION_PAIRS"]

#: Cells per side of the grid on which a 2-D section (more than 3 fingers) is tested.
GRID = 61
#: Most 2-D sections drawn for more than 3 fingers (all pairs of fingers up to this many, else
#: the pairs of consecutive fingers).
SECTION_PAIRS = 6
_POINT = "#111111"
_CONE_FILL = "rgba(140,140,140,0.35)"
_CONE_LINE = "#555555"
_FORCE = "#111111"  # the mechanics at the current point: black, as the current point
#: the P_j on the page: no red (the ball), blue (the ICR) or green (the GFPR)
_PLANES = ("#ff7f00", "#984ea3", "#a65628", "#f781bf", "#737373", "#e6ab02", "#c51b7d",
           "#01665e", "#8c6bb1", "#fdae6b", "#4d4d4d", "#b15928")


def _plotly():
    try:
        import plotly.graph_objects as go
        import plotly.io as pio
        from plotly.offline import get_plotlyjs
    except ImportError:
        raise GraspError("the html page needs plotly: pip install 'exactgrasp[html]'") from None
    return go, pio, get_plotlyjs


def _f(v) -> float:
    """The float copy of an exact value, as the JSON report writes it (report.num)."""
    return num(v)["float"]


def _fs(vs) -> list[float]:
    return [_f(v) for v in vs]


def _hex(colour) -> str:
    from matplotlib.colors import to_hex

    return to_hex(colour)


# ---------------------------------------------------------------------------- the data

def icr_name(c: Candidate) -> str:
    """What the ICR intervals drawn on the page are: the cube of report.icr_cube.

    Args:
        c: the candidate, with its ICR.

    Returns:
        The words the page shows: the whole GFPR's cube (analyze's --true-icr) or the cube of
        the piece named.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = analyze_candidate(square, friction_coefficients("1/3", 4), (1, 3))
        >>> from exactgrasp.outputs.html import icr_name
        >>> icr_name(c)
        'the largest cube of a piece (V^2_12)'
    """
    if c.gfpr_icr is not None:
        return "the largest cube of the whole GFPR"
    return f"the largest cube of a piece ({c.icr.piece.name})"


def _cube_data(c: Candidate, cube) -> dict:
    return {"half_width": _f(cube.half_width), "centre": _fs(cube.center_l),
            "intervals": [[_f(r["from"]), _f(r["to"])] for r in finger_intervals(c.edges, cube)]}


def page_data(polygon: Polygon, c: Candidate, name: str | None = None) -> dict:
    """What the page's script needs, every number the float copy of an exact result.

    Args:
        polygon: the object.
        c: the candidate, with pieces.
        name: the input's ``name`` (None: none), shown on the page.

    Returns:
        A dict of the polygon, the fingers (edge, cone edges, stable centre), the unit
        hyperplanes (eqs. 58-61's form), the full-dimensional pieces, the stable ball, the ICR
        and the ball's cube, and the mechanics of the balancing forces.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = analyze_candidate(square, friction_coefficients("1/3", 4), (1, 3))
        >>> from exactgrasp.outputs.html import page_data
        >>> data = page_data(square, c, "square")
        >>> data["edges"], data["stable"]["name"], round(data["stable"]["radius"], 6)
        ([1, 3], 'V^2_12', 0.235702)
        >>> [[round(x, 6) for x in i] for i in data["icr"]["intervals"]]
        [[0.333333, 0.666667], [0.333333, 0.666667]]
    """
    cols: dict[int, list] = {}
    for col in c.columns:
        cols.setdefault(col.edge, []).append(col)
    st = c.stable
    fingers = []
    for k, e in enumerate(c.edges):
        fingers.append({
            "label": e.label, "start": _fs(e.start), "t": _fs(e.t), "length": _f(e.length),
            "cone": [_fs(col.unit) for col in cols.get(e.label, [])],
            "centre": None if st is None else _f(st.ball.center_l[k]),
        })
    hyps = []
    for h, (normal, offset) in zip(c.hyperplanes, c.unit_hyperplanes):
        hyps.append({"label": h.label, "normal": _fs(normal), "offset": _f(offset)})
    pieces = []
    for pr in c.pieces:
        p = pr.piece
        if not p.full_dimensional:
            continue
        plus, minus = (p.q, p.r) if p.side == 1 else (p.r, p.q)
        pieces.append({"name": p.name, "plus": plus, "minus": minus})
    return {
        "name": name, "edges": list(c.labels),
        "polygon": [_fs(v) for v in polygon.vertices],
        "fingers": fingers, "hyperplanes": hyps, "pieces": pieces,
        "stable": None if st is None else {"name": st.piece.name, "radius": _f(st.radius),
                                           "centre": _fs(st.ball.center_l)},
        # the independent contact regions and the cube inside the stable ball (icr.py)
        "icr": None if c.icr is None else {"name": icr_name(c), **_cube_data(c, icr_cube(c))},
        "ball_cube": None if c.icr is None else _cube_data(c, c.ball_cube),
        "mechanics": _mechanics_data(polygon, c),
    }


def _mechanics_data(polygon: Polygon, c: Candidate) -> dict:
    """Float copies for drawing the balancing forces and the float epsilon at the current
    point: the cone edges (ê and the unit e, by finger), the span vectors h_j in the ê basis,
    the torque reference (the centroid) and scale rho of epsilon.py."""
    by_edge = {e.label: i for i, e in enumerate(c.edges)}
    return {"columns": [{"finger": by_edge[col.edge], "v": _fs(col.v), "unit": _fs(col.unit)}
                        for col in c.columns],
            "rays": [_fs(r) for r in c.rays],
            "centroid": _fs(centroid(polygon)), "rho": _f(torque_scale(polygon))}


# ---------------------------------------------------------------------------- the figures

def _object_figure(go, polygon: Polygon, c: Candidate, data: dict):
    """The object, its edge labels, the ICR intervals, the recommended contacts, and the traces
    the script moves: the friction cones, the current contacts and the mechanics at l."""
    fig = go.Figure()
    xs = [float(v[0]) for v in polygon.vertices]
    ys = [float(v[1]) for v in polygon.vertices]
    fig.add_scatter(x=xs + xs[:1], y=ys + ys[:1], mode="lines", fill="toself",
                    fillcolor="#f2f2f2", line=dict(color="black", width=2), name="object",
                    hoverinfo="skip", showlegend=False)
    size = max(max(xs) - min(xs), max(ys) - min(ys))
    _add_edge_labels(fig, polygon, size)
    if data["icr"] is not None:
        _add_icr_bars(fig, data)
    # where each finger's arc length starts, and which way it grows: l_i = 0 at r_0i, along t_i
    for k, f in enumerate(data["fingers"]):
        (sx, sy), (tx, ty) = f["start"], f["t"]
        fig.add_annotation(x=sx + 0.12 * size * tx, y=sy + 0.12 * size * ty, ax=sx, ay=sy,
                           xref="x", yref="y", axref="x", ayref="y", showarrow=True,
                           arrowhead=2, arrowsize=1, arrowwidth=1.5,
                           arrowcolor=FINGER_COLOURS[k % len(FINGER_COLOURS)], text="")
    fig.add_scatter(x=[f["start"][0] for f in data["fingers"]],
                    y=[f["start"][1] for f in data["fingers"]],
                    text=[f"l{_sub(f['label'])} = 0" for f in data["fingers"]],
                    mode="markers+text", textposition="top right",
                    marker=dict(size=6, color="#555555"),
                    name="l\u1d62 = 0, growing along the arrow", hoverinfo="skip")
    if c.stable is not None:
        pts = c.contact_points()
        fig.add_scatter(x=[float(p[0]) for p in pts], y=[float(p[1]) for p in pts],
                        mode="markers", marker=dict(size=15, color="rgba(0,0,0,0)",
                                                    line=dict(color=BALL_COLOUR, width=2)),
                        name="recommended contacts (the stable centre c)")
    traces = {"cones": len(fig.data)}
    fig.add_scatter(x=[], y=[], mode="lines", fill="toself", fillcolor=_CONE_FILL,
                    line=dict(color=_CONE_LINE, width=1), name="friction cones",
                    hoverinfo="skip")
    traces["action"] = len(fig.data)
    fig.add_scatter(x=[], y=[], mode="lines", line=dict(color=_FORCE, width=1, dash="dot"),
                    name="lines of action", hoverinfo="skip")
    traces["forces"] = len(fig.data)
    fig.add_scatter(x=[], y=[], mode="lines+markers", line=dict(color=_FORCE, width=3),
                    marker=dict(symbol="arrow", angleref="previous", size=[], color=_FORCE),
                    name="finger forces of a balancing internal force", hoverinfo="skip")
    traces["contacts"] = len(fig.data)
    fig.add_scatter(x=[], y=[], mode="markers", name="current contacts",
                    marker=dict(size=12, color=[FINGER_COLOURS[k % len(FINGER_COLOURS)]
                                                for k in range(len(data["fingers"]))],
                                line=dict(color=_POINT, width=2)))
    fig.update_layout(title=dict(text="The object: the fingers and their friction cones",
                                 font=dict(size=14)),
                      xaxis=dict(title="x", scaleanchor="y", scaleratio=1,
                                 range=[min(xs) - 0.25 * size, max(xs) + 0.25 * size]),
                      yaxis=dict(title="y", range=[min(ys) - 0.2 * size, max(ys) + 0.2 * size]),
                      legend=dict(orientation="h", y=-0.12, font=dict(size=11)),
                      margin=dict(l=40, r=10, t=40, b=10), plot_bgcolor="white", autosize=True)
    return fig, traces


def _add_edge_labels(fig, polygon: Polygon, size: float) -> None:
    """'edge i' outside the middle of every edge."""
    lx, ly, lt = [], [], []
    for e in polygon.edges:
        (sx, sy), (ex, ey) = [float(x) for x in e.start], [float(x) for x in e.end]
        L = math.hypot(ex - sx, ey - sy)
        nx, ny = float(e.inward[0]) / L, float(e.inward[1]) / L
        lx.append((sx + ex) / 2 - 0.1 * size * nx)
        ly.append((sy + ey) / 2 - 0.1 * size * ny)
        lt.append(f"edge {e.label}")
    fig.add_scatter(x=lx, y=ly, text=lt, mode="text", showlegend=False, hoverinfo="skip",
                    textfont=dict(size=13))


def _add_icr_bars(fig, data: dict) -> None:
    """Each finger's ICR interval [c_i - w, c_i + w] as a thick bar on its edge (one colour,
    one legend entry for all)."""
    for k, f in enumerate(data["fingers"]):
        (a, b), (sx, sy), (tx, ty) = data["icr"]["intervals"][k], f["start"], f["t"]
        fig.add_scatter(x=[sx + a * tx, sx + b * tx], y=[sy + a * ty, sy + b * ty],
                        mode="lines", line=dict(color=CUBE_COLOUR, width=9), opacity=0.45,
                        name=f"ICR ({data['icr']['name']}): each finger anywhere in its "
                             f"interval", legendgroup="icr",
                        showlegend=k == 0, hoverinfo="name")


def _fan(face: Sequence[Sequence[float]], offset: int):
    """Triangles (i, j, k) of a convex polygon's vertices in order, numbered from ``offset``."""
    return [(offset, offset + a, offset + a + 1) for a in range(1, len(face) - 1)]


def _mesh(go, polygons, **kw):
    """A Mesh3d of convex planar faces (each a list of points in order)."""
    x, y, z, tri = [], [], [], []
    for face in polygons:
        tri += _fan(face, len(x))
        for p in face:
            x.append(p[0])
            y.append(p[1])
            z.append(p[2])
    i, j, k = (list(t) for t in zip(*tri)) if tri else ([], [], [])
    return go.Mesh3d(x=x, y=y, z=z, i=i, j=j, k=k, flatshading=True, **kw)


def _sphere(go, centre, r, **kw):
    """A Mesh3d sphere (latitude-longitude grid, for drawing only)."""
    nu, nv = 14, 24
    x, y, z = [], [], []
    for a in range(nu + 1):
        th = math.pi * a / nu
        for b in range(nv):
            ph = 2 * math.pi * b / nv
            x.append(centre[0] + r * math.sin(th) * math.cos(ph))
            y.append(centre[1] + r * math.sin(th) * math.sin(ph))
            z.append(centre[2] + r * math.cos(th))
    i, j, k = [], [], []
    for a in range(nu):
        for b in range(nv):
            p, q = a * nv + b, a * nv + (b + 1) % nv
            i += [p, q]
            j += [p + nv, p + nv]
            k += [q, q + nv]
    return go.Mesh3d(x=x, y=y, z=z, i=i, j=j, k=k, **kw)


def _box_faces(lo, hi):
    """The six faces of the box [lo, hi] (3-D), each a list of corners in order."""
    faces = []
    for d in range(3):
        u, v = [a for a in range(3) if a != d]
        for side in (lo[d], hi[d]):
            face = []
            for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = [0.0, 0.0, 0.0]
                p[d], p[u], p[v] = side, (lo[u], hi[u])[a], (lo[v], hi[v])[b]
                face.append(p)
            faces.append(face)
    return faces


def _box_lines(L):
    x, y, z = [], [], []
    corners = list(itertools.product(*[(0.0, v) for v in L]))
    for a, b in itertools.combinations(corners, 2):
        if sum(p != q for p, q in zip(a, b)) == 1:
            for p in (a, b, (None, None, None)):
                x.append(p[0])
                y.append(p[1])
                z.append(p[2])
    return x, y, z


def _region3_figure(go, c: Candidate, data: dict):
    """3 fingers: the box with the hyperplanes, the pieces, the stable ball and its cube."""
    fig = go.Figure()
    L = [f["length"] for f in data["fingers"]]
    bx, by, bz = _box_lines(L)
    fig.add_scatter3d(x=bx, y=by, z=bz, mode="lines", line=dict(color="#888888", width=2),
                      name="box 0 \u2264 l \u2264 L", hoverinfo="skip", showlegend=False)
    _add_planes(go, fig, c)
    _add_pieces3(go, fig, c)
    if c.stable is not None:
        _add_ball_and_cubes(go, fig, c, data)
    traces = {"point": len(fig.data)}
    # the current point: a large marker, and three lines through it across the box, so that it
    # stays visible inside the ball
    fig.add_scatter3d(x=[], y=[], z=[], mode="markers",
                      marker=dict(size=9, color=_POINT, symbol="diamond",
                                  line=dict(color="white", width=2)),
                      name="current finger positions l")
    traces["cross"] = len(fig.data)
    fig.add_scatter3d(x=[], y=[], z=[], mode="lines", line=dict(color=_POINT, width=3),
                      name="lines through l", showlegend=False, hoverinfo="skip")
    la = c.labels
    # the l1 and l3 axes' zero ticks meet at the box's corner nearest the viewer: 0 is
    # labelled on l1 (and l2, at another corner) only
    axis = lambda k: dict(title=f"l{_sub(la[k])} (edge {la[k]})",
                          range=[-0.02 * L[k], 1.02 * L[k]], **axis_ticks(L[k], k != 2))
    fig.update_layout(
        title=dict(text="Finger positions l: the GFPR's pieces and the stable ball (drag to turn)",
                   font=dict(size=14)),
        scene=dict(xaxis=axis(0), yaxis=axis(1), zaxis=axis(2), aspectmode="data",
                   camera=dict(eye=dict(x=1.7, y=-1.7, z=1.1))),
        legend=dict(orientation="h", y=0.0, font=dict(size=11), groupclick="togglegroup"),
        margin=dict(l=0, r=0, t=40, b=0), autosize=True)
    return fig, traces


def axis_ticks(length: float, zero: bool) -> dict:
    """Ticks at multiples of a round step (1, 2 or 5 times a power of ten, about five of them)
    from 0 to ``length``, 0 labelled only when ``zero``: two axes meeting at the origin label it
    once (plotly's automatic ticks print both zeros there, read as "00")."""
    raw = length / 5
    power = 10.0 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    vals = [k * step for k in range(int(length / step + 1e-9) + 1)]
    vals = [round(v, 12) for v in vals if zero or v > 0]
    return dict(tickmode="array", tickvals=vals, ticktext=[f"{v:g}" for v in vals])


def _add_planes(go, fig, c: Candidate) -> None:
    """Each boundary plane P_j clipped to the box, in its own colour, labelled at its middle
    with an arrow to its + side (g_j > 0); shown at first when there are at most four."""
    shown = True if len(c.hyperplanes) <= 4 else "legendonly"
    for k, (h, (unit, _)) in enumerate(zip(c.hyperplanes, c.unit_hyperplanes)):
        sec = section(h)
        if len(sec) < 3:
            continue
        colour = _PLANES[k % len(_PLANES)]
        name = f"P{_sub(h.label)}"
        nrm = scaled_floats(h.normal_l)
        fig.add_trace(_mesh(go, [sort_planar(sec, nrm)], name=name, opacity=0.22, color=colour,
                            visible=shown, showlegend=True, hoverinfo="name",
                            legendgroup=f"P{h.label}"))
        mid = [sum(float(p[i]) for p in sec) / len(sec) for i in range(3)]
        u = [float(x) for x in unit]
        size = 0.12 * max(float(e.length) for e in c.edges)
        tip = [m + size * x for m, x in zip(mid, u)]
        fig.add_scatter3d(x=[mid[0], tip[0]], y=[mid[1], tip[1]], z=[mid[2], tip[2]],
                          mode="lines+text", text=[name, name + "\u207a"],
                          textfont=dict(color=colour, size=13), line=dict(color=colour, width=5),
                          visible=shown, showlegend=False, legendgroup=f"P{h.label}",
                          hoverinfo="skip", name=f"{name}: the + side")


def _add_pieces3(go, fig, c: Candidate) -> None:
    """The Stable GFPR shown, the other pieces in one legend entry (on demand), the
    lower-dimensional pieces in another, then the GFPR."""
    colours = piece_colours(c)
    st = c.stable
    first = {"full": True, "flat": True}
    for pr in c.pieces:
        p = pr.piece
        if p.empty:
            continue
        stable = st is not None and p.key == st.piece.key
        if p.full_dimensional and stable:
            fig.add_trace(_mesh(go, faces(p), name=f"{piece_text(p.name)}: the Stable GFPR",
                                color=GFPR_COLOUR, opacity=0.45, hoverinfo="name",
                                showlegend=True))
        elif p.full_dimensional:
            fig.add_trace(_mesh(go, faces(p), name="every piece V\u02e2_qr (click)",
                                hovertext=piece_text(p.name), hoverinfo="text",
                                color=_hex(colours[p.key]), opacity=0.18,
                                legendgroup="pieces", showlegend=first["full"],
                                visible="legendonly"))
            first["full"] = False
        else:
            vl = vertices_l(p)
            fig.add_scatter3d(x=[v[0] for v in vl], y=[v[1] for v in vl],
                              z=[v[2] for v in vl], mode="markers+lines" if len(vl) > 1
                              else "markers", marker=dict(size=3, color="#777777",
                                                          symbol="square"),
                              line=dict(color="#777777"), hovertext=piece_text(p.name),
                              hoverinfo="text", name="lower-dimensional pieces",
                              legendgroup="flat", showlegend=first["flat"],
                              visible="legendonly")
            first["flat"] = False
    outer = _union_boundary_faces(c)
    if outer:  # the GFPR: the union of the pieces (eq. 31), drawn by its boundary
        fig.add_trace(_mesh(go, outer, name="GFPR (the union of the pieces)",
                            color=GFPR_COLOUR, opacity=0.12, showlegend=True, hoverinfo="name"))


def _union_boundary_faces(c: Candidate) -> list:
    """The GFPR drawn by its boundary (regions.gfpr_boundary: exact polygons in s, the union's
    boundary with no face two pieces share inside it), in arc length l as floats to be drawn."""
    Ls = [float(e.length) for e in c.edges]
    return [[tuple(float(x) * L for x, L in zip(v, Ls)) for v in poly]
            for poly in gfpr_boundary(c.hyperplanes)]


def _add_ball_and_cubes(go, fig, c: Candidate, data: dict) -> None:
    """The stable ball, the ICR cube, the cube inside the ball and the stable centre."""
    ctr, r = data["stable"]["centre"], data["stable"]["radius"]
    fig.add_trace(_sphere(go, ctr, r, name=f"stable ball (r \u2248 {dec(c.stable.radius)})",
                          color=BALL_COLOUR, opacity=0.3, showlegend=True, hoverinfo="name"))
    for cube, label, colour, shown in ((data["icr"], "ICR cube", CUBE_COLOUR, True),
                                       (data["ball_cube"], "cube in the stable ball",
                                        BALL_COLOUR, "legendonly")):
        lo, hi = zip(*cube["intervals"])
        x, y, z = _box_lines([b - a for a, b in zip(lo, hi)])
        fig.add_scatter3d(x=[None if v is None else v + lo[0] for v in x],
                          y=[None if v is None else v + lo[1] for v in y],
                          z=[None if v is None else v + lo[2] for v in z], mode="lines",
                          line=dict(color=colour, width=4, dash="solid" if shown is True
                                    else "dash"),
                          name=f"{label} (w \u2248 {dec(cube['half_width'])})", visible=shown,
                          hoverinfo="name")
    fig.add_scatter3d(x=[ctr[0]], y=[ctr[1]], z=[ctr[2]], mode="markers",
                      marker=dict(size=4, color=BALL_COLOUR), name="stable centre c")


def _region2_figure(go, c: Candidate, data: dict):
    """2 fingers: the (l_1, l_2) rectangle with the boundary lines, pieces, disc and square."""
    fig = go.Figure()
    L = [f["length"] for f in data["fingers"]]
    fig.add_scatter(x=[0, L[0], L[0], 0, 0], y=[0, 0, L[1], L[1], 0], mode="lines",
                    line=dict(color="#888888"), name="box 0 \u2264 l \u2264 L",
                    hoverinfo="skip", showlegend=False)
    colours = piece_colours(c)
    st = c.stable
    for pr in c.pieces:
        p = pr.piece
        if p.empty:
            continue
        stable = st is not None and p.key == st.piece.key
        vl = sort_planar(vertices_l(p))
        colour = GFPR_COLOUR if stable else _hex(colours[p.key]) if p.full_dimensional \
            else "#777777"
        fig.add_scatter(x=[v[0] for v in vl] + [vl[0][0]], y=[v[1] for v in vl] + [vl[0][1]],
                        mode="lines+markers" if not p.full_dimensional else "lines",
                        fill="toself" if p.full_dimensional else None,
                        fillcolor=colour if p.full_dimensional else None,
                        opacity=0.55, line=dict(color="#333333", width=1),
                        name=piece_text(p.name) + (": the Stable GFPR" if stable else ""))
    _add_lines2(fig, c, L)
    if st is not None:
        (cx, cy), r = data["stable"]["centre"], data["stable"]["radius"]
        t = [2 * math.pi * a / 96 for a in range(97)]
        fig.add_scatter(x=[cx + r * math.cos(a) for a in t], y=[cy + r * math.sin(a) for a in t],
                        mode="lines", line=dict(color=BALL_COLOUR, width=2),
                        name=f"stable disc (r \u2248 {dec(st.radius)})")
        for cube, label, colour, dash in ((data["icr"], "ICR square", CUBE_COLOUR, "solid"),
                                          (data["ball_cube"], "square in the stable disc",
                                           BALL_COLOUR, "dot")):
            (a0, b0), (a1, b1) = cube["intervals"]
            fig.add_scatter(x=[a0, b0, b0, a0, a0], y=[a1, a1, b1, b1, a1], mode="lines",
                            line=dict(color=colour, width=2, dash=dash),
                            name=f"{label} (w \u2248 {dec(cube['half_width'])})")
    traces = {"point": len(fig.data)}
    fig.add_scatter(x=[], y=[], mode="markers",
                    marker=dict(size=14, color=_POINT, symbol="diamond",
                                line=dict(color="white", width=2)),
                    name="current finger positions l")
    la = c.labels
    fig.update_layout(title=dict(text="Finger positions l: the GFPR in the rectangle",
                                 font=dict(size=14)),
                      xaxis=dict(title=f"l{la[0]} (edge {la[0]})", scaleanchor="y",
                                 scaleratio=1, range=[-0.05 * L[0], 1.05 * L[0]],
                                 **axis_ticks(L[0], True)),
                      yaxis=dict(title=f"l{la[1]} (edge {la[1]})",
                                 range=[-0.05 * L[1], 1.05 * L[1]], **axis_ticks(L[1], False)),
                      legend=dict(font=dict(size=11)), dragmode=False,
                      margin=dict(l=50, r=10, t=40, b=40), plot_bgcolor="white", autosize=True)
    return fig, traces


def _add_lines2(fig, c: Candidate, L) -> None:
    """2 fingers: each P_j a dashed line in its colour, an arrow from its middle to its + side."""
    for k, (h, (unit, _)) in enumerate(zip(c.hyperplanes, c.unit_hyperplanes)):
        sec = section(h)
        if len(sec) == 2:
            colour = _PLANES[k % len(_PLANES)]
            (x0, y0), (x1, y1) = [[float(a) for a in p] for p in sec]
            mx, my = (x0 + x1) / 2, (y0 + y1) / 2
            u = [float(a) for a in unit]
            d = 0.08 * max(L)
            fig.add_scatter(x=[x0, x1], y=[y0, y1], mode="lines",
                            line=dict(dash="dash", width=2, color=colour),
                            name=f"P{_sub(h.label)}", legendgroup=f"P{h.label}")
            fig.add_scatter(x=[mx, mx + d * u[0]], y=[my, my + d * u[1]], mode="lines+text",
                            text=["", f"P{_sub(h.label)}\u207a"], textposition="top center",
                            textfont=dict(color=colour), line=dict(color=colour, width=2),
                            showlegend=False, legendgroup=f"P{h.label}", hoverinfo="skip")


def _section_pairs(n: int) -> list[tuple[int, int]]:
    pairs = list(itertools.combinations(range(n), 2))
    return pairs if len(pairs) <= SECTION_PAIRS else [(i, i + 1) for i in range(n - 1)]


def _section_figure(go, c: Candidate, data: dict, i: int, j: int, title: str | None = None):
    """More than 3 fingers, or the slice of 3: the section of the GFPR through the current
    point in (l_i, l_j), the others fixed; the script fills the heatmap (the float test on a GRID x GRID grid, a
    picture) and draws the sections of the P_j, of the stable ball and of the ICR cube."""
    fig = go.Figure()
    Li, Lj = data["fingers"][i]["length"], data["fingers"][j]["length"]
    fig.add_heatmap(x=[Li * a / (GRID - 1) for a in range(GRID)],
                    y=[Lj * a / (GRID - 1) for a in range(GRID)], z=[],
                    zmin=0, zmax=1, colorscale=[[0, "#ffffff"], [1, "#b3e2cd"]],
                    showscale=False, hoverinfo="skip", name="GFPR (section)")
    fig.add_scatter(x=[], y=[], mode="markers",
                    marker=dict(size=12, color=_POINT, symbol="diamond",
                                line=dict(color="white", width=2)),
                    name="current point", showlegend=False)
    fig.add_scatter(x=[], y=[], mode="lines", line=dict(color=BALL_COLOUR, width=2),
                    name="stable ball (section)", showlegend=False, hoverinfo="skip")
    fig.add_scatter(x=[], y=[], mode="lines", line=dict(color=CUBE_COLOUR, width=2),
                    name="ICR cube (section)", showlegend=False, hoverinfo="skip")
    planes = []
    for k, h in enumerate(c.hyperplanes):
        planes.append(len(fig.data))
        colour = _PLANES[k % len(_PLANES)]
        fig.add_scatter(x=[], y=[], mode="lines+text", text=[], textposition="top center",
                        textfont=dict(color=colour, size=10),
                        line=dict(color=colour, width=1, dash="dash"), showlegend=False,
                        name=f"P{_sub(h.label)}", hoverinfo="name")
    la = c.labels
    title = title or f"section in (l{_sub(la[i])}, l{_sub(la[j])}) through l"
    fig.update_layout(title=dict(text=title,
                                 font=dict(size=12)),
                      xaxis=dict(title=f"l{_sub(la[i])}", range=[0, Li], scaleanchor="y",
                                 scaleratio=1, constrain="domain", **axis_ticks(Li, True)),
                      yaxis=dict(title=f"l{_sub(la[j])}", range=[0, Lj], constrain="domain",
                                 **axis_ticks(Lj, False)),
                      margin=dict(l=40, r=6, t=28, b=34), height=270, width=290,
                      dragmode=False)
    return fig, {"grid": 0, "point": 1, "ball": 2, "icr": 3, "planes": planes, "pair": [i, j]}


# ---------------------------------------------------------------------------- the tables

def _cells(row: Sequence[str], exact_from: int, tag: str = "td") -> str:
    return "".join(f'<{tag} class="{"exact" if k >= exact_from else "dec"}">'
                   f"{_html.escape(x)}</{tag}>" for k, x in enumerate(row))


def _table(header: Sequence[str], rows: Sequence[Sequence[str]], exact_from: int,
           caption: str, keys: Sequence[str] | None = None) -> str:
    """A table; with ``keys``, each row carries data-piece="KEY" (the script marks the rows
    of the pieces containing the current point)."""
    head = "".join(f"<th>{_html.escape(h)}</th>" for h in header)
    attrs = [f' data-piece="{_html.escape(k)}"' for k in keys] if keys else [""] * len(rows)
    body = "\n".join(f"<tr{a}>{_cells(r, exact_from)}</tr>" for a, r in zip(attrs, rows))
    return (f"<table><caption>{_html.escape(caption)}</caption>\n<thead><tr>{head}</tr></thead>"
            f"\n<tbody>\n{body}\n</tbody></table>")


def _tables(c: Candidate) -> str:
    """The exact tables of the candidate, cell for cell those of the text report."""
    parts = [_table(["edge", "length ~", "length"],
                    [[str(e.label), dec(e.length), str(e.length)] for e in c.edges], 2,
                    "the fingers' edges (l_i runs from 0 to L_i)"),
             _table(["P", "normal ~", "offset ~", "normal", "offset"], hyperplane_rows(c), 3,
                    "boundary hyperplanes P_j = {l : normal . l + offset = 0}, unit normal; "
                    "P_j^+ is >= 0 (eqs. 19-21)")]
    ranked = tie_ranked(c.pieces)
    if ranked:
        table = _table(["piece", "vertices", "radius ~", "cube w ~", "volume ~", "centre l ~",
                        "radius", "volume"], piece_rows(ranked), 6,
                       "full-dimensional pieces, most stable first (radius, then volume; "
                       "eqs. 25-26, 39-55); marked: those containing the current point",
                       [pr.piece.name for pr in ranked])
        # a long list scrolls in its own box, so that the tables after it stay in sight
        parts.append(table if len(ranked) <= 25 else f'<div class="scroll">{table}</div>')
    flat = [f"{pr.piece.name} (dim {pr.piece.dimension})" for pr in c.pieces
            if not pr.piece.empty and pr.ball is None]
    empty = [pr.piece.name for pr in c.pieces if pr.piece.empty]
    notes = []
    if flat:
        notes.append("lower-dimensional (radius 0): " + ", ".join(flat))
    if empty:
        notes.append("empty: " + ", ".join(empty))
    gv = c.gfpr_volume  # analysed with gfpr_volume=True (the html command asks for it)
    if gv is not None:
        notes.append(f"GFPR (the union of the pieces, eq. 31): volume ~ {dec(gv)} = {gv}")
    parts += [f'<p class="exact">{_html.escape(t)}</p>' for t in notes]
    if c.stable is not None:
        parts.append(_table(["", "~", "exact"], stable_rows(c), 2,
                            f"Stable GFPR: {c.stable.piece.name} (eq. 53, volume tie-break)"))
    else:
        parts.append("<p>Stable GFPR: none (no full-dimensional piece)</p>")
    if c.icr is not None:
        parts.append(_table(["cube", "w ~", "centre l ~", "w"], icr_rows(c), 3,
                            "independent contact regions: cubes |l_i - c_i| <= w of finger "
                            "positions (icr.py)"))
        parts.append(_table(["", "l ~", "from ~", "to ~", "l"], icr_interval_rows(c), 4,
                            f"ICR intervals of {icr_name(c)}: each finger anywhere in its "
                            f"interval, whatever the others do"))
    return "\n".join(parts)


# ---------------------------------------------------------------------------- the page

def _json_for_html(obj) -> str:
    """JSON text safe inside a <script> element: <, >, & and the JavaScript line separators as
    \\u escapes (they only ever stand inside JSON strings, where the escapes mean the same)."""
    text = json.dumps(obj, ensure_ascii=False, separators=(",", ":"), allow_nan=False)
    for ch, esc in (("<", "\\u003c"), (">", "\\u003e"), ("&", "\\u0026"),
                    ("\u2028", "\\u2028"), ("\u2029", "\\u2029")):
        text = text.replace(ch, esc)
    return text


def _figure_json(pio, fig) -> dict:
    return json.loads(pio.to_json(fig, validate=True, pretty=False, engine="json"))


def _script() -> str:
    """The page's script: the exact arithmetic (html_exact.js), the glossary's tooltips
    (html_gloss.js), then the page (html_page.js),
    package files read as text."""
    here = Path(__file__).resolve().parent
    return "\n".join((here / name).read_text(encoding="utf-8")
                     for name in ("html_exact.js", "html_gloss.js", "html_page.js"))


_STYLE = """
body { font-family: sans-serif; margin: 0.6em 1.2em; color: #222; }
header h1 { font-size: 1.3em; margin: 0.2em 0; } h1 .name { font-weight: normal; }
header p { margin: 0.2em 0; font-size: 0.92em; max-width: 110em; }
#story { display: flex; flex-wrap: wrap; gap: 0.25em; margin: 0.2em 0; }
#story button { font-size: 0.85em; } #story button[aria-pressed=true] { background: #cde; }
.step { min-height: 2.6em; margin-bottom: 0.4em; font-size: 0.92em; }
.predict summary { cursor: pointer; color: #084; }
abbr[title] { text-decoration: underline dotted; cursor: help; }
.layout { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
.controls { flex: 0 0 21em; position: sticky; top: 0.5em; max-height: calc(100vh - 1em);
  overflow-y: auto; font-size: 0.9em; background: #fafafa; border: 1px solid #ddd;
  padding: 0.5em 0.7em; box-sizing: border-box; }
.controls h2 { font-size: 1.05em; margin: 0.2em 0 0.4em; }
.views { flex: 1 1 40em; min-width: 0; display: flex; flex-wrap: wrap; gap: 0.5em; }
#object-view { flex: 1 1 26em; min-width: 20em; height: 36em; }
#region-view { flex: 1.3 1 30em; min-width: 22em; height: 40em; }
.sections { flex: 1.3 1 30em; display: flex; flex-wrap: wrap; }
.slice { flex: 0 1 19em; font-size: 0.9em; } .slice .note { max-width: 19em; }
.finger { display: grid; grid-template-columns: 4.2em 1fr 4.5em; gap: 0.1em 0.4em;
  align-items: center; margin-bottom: 0.35em; }
.finger input[type=text] { width: 100%; box-sizing: border-box; font-family: monospace; }
.finger input[type=range] { grid-column: 1 / 4; width: 100%; margin: 0; }
.finger .of { color: #555; font-size: 0.85em; }
input[aria-invalid=true] { outline: 2px solid #c00; }
#input-error { color: #b00; min-height: 1em; margin: 0.2em 0; }
.anchors { display: flex; flex-wrap: wrap; gap: 0.3em; margin: 0.3em 0; }
.anchors select { max-width: 100%; }
.verdict { font-size: 1.2em; font-weight: bold; padding: 0.2em 0.4em; margin: 0.4em 0 0.2em; }
.v-held { background: #b8e6b8; } .v-boundary { background: #ffe08a; }
.v-not-held { background: #f4b6b6; }
.controls p { margin: 0.25em 0; }
.note { color: #555; font-size: 0.88em; }
details.tables { margin-top: 1em; } details.tables summary { font-weight: bold; cursor: pointer; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.85em; }
caption { text-align: left; font-weight: bold; padding-bottom: 0.3em; }
td, th { border: 1px solid #ccc; padding: 0.15em 0.4em; vertical-align: top; }
td.exact, p.exact { font-family: monospace; word-break: break-all; }
tr.here td { background: #fff2b3; }
.scroll { max-height: 36em; overflow: auto; border: 1px solid #ddd; }
@media (max-width: 60em) { .controls { position: static; flex: 1 1 100%; max-height: none; } }
"""


def page(polygon: Polygon, c: Candidate, name: str | None = None) -> str:
    """The page of one graspable candidate, as HTML text (self-contained, deterministic).

    Args:
        polygon: the object.
        c: the candidate, with pieces.
        name: the input's ``name`` (None: none), in the title (escaped).

    Returns:
        The HTML text, plotly's JavaScript inlined; the same bytes for the same input.

    Raises:
        InputError: the candidate is not graspable (there is no GFPR to show).

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = analyze_candidate(square, friction_coefficients("1/3", 4), (1, 3))
        >>> import re
        >>> from exactgrasp.outputs.html import page
        >>> re.search("<title>.*</title>", page(square, c, "square")).group(0)
        '<title>exactgrasp: candidate 1-3 (square)</title>'
    """
    if not c.graspable:
        raise InputError(f"candidate {'-'.join(map(str, c.labels))} is not graspable: it has no "
                         f"GFPR to show")
    go, pio, get_plotlyjs = _plotly()
    name = _encodable(name)
    data = page_data(polygon, c, name)
    figs = _page_figures(go, pio, polygon, c, data)
    data["grid"] = GRID
    data["glossary"] = [{"term": k, **v} for k, v in GLOSSARY.items()]
    xs = [v[0] for v in data["polygon"]]
    ys = [v[1] for v in data["polygon"]]
    data["size"] = max(max(xs) - min(xs), max(ys) - min(ys))
    for f, e in zip(data["fingers"], c.edges):
        f["length_text"] = str(e.length)
    # last: every exact number of the page exported in one pass (one version of the base)
    data["exact"] = exact_data(polygon, c)
    return _document(c, name, data, figs, get_plotlyjs())


def _encodable(name: str | None) -> str | None:
    """The name with each lone surrogate (valid in JSON, ``"\\ud800"``, but not in UTF-8)
    spelt as its escape ``\\ud800``, as analyze's JSON spells it: the page stays UTF-8."""
    return None if name is None else name.encode("utf-8", "backslashreplace").decode("utf-8")


def _page_figures(go, pio, polygon: Polygon, c: Candidate, data: dict) -> dict:
    """The figures as plotly JSON: the object, and the region (2 or 3 fingers) or the sections
    (more); the traces the script moves go into ``data["traces"]``."""
    n = len(c.edges)
    obj, obj_traces = _object_figure(go, polygon, c, data)
    figs = {"object": _figure_json(pio, obj), "region": None, "sections": [], "slices": []}
    data["traces"] = {"object": obj_traces, "region": None, "sections": [], "slices": []}
    if n in (2, 3):
        fig, tr = (_region2_figure if n == 2 else _region3_figure)(go, c, data)
        figs["region"], data["traces"]["region"] = _figure_json(pio, fig), tr
    if n == 3:  # beside the 3-D view, a slice through l with one finger fixed (chosen on the page)
        for k, (i, j) in enumerate(((1, 2), (0, 2), (0, 1))):
            fig, tr = _section_figure(go, c, data, i, j, f"slice through l, l{_sub(c.labels[k])} "
                                                        f"fixed")
            figs["slices"].append(_figure_json(pio, fig))
            data["traces"]["slices"].append(tr)
    elif n > 3:
        for i, j in _section_pairs(n):
            fig, tr = _section_figure(go, c, data, i, j)
            figs["sections"].append(_figure_json(pio, fig))
            data["traces"]["sections"].append(tr)
    for fig in [figs["object"], figs["region"], *figs["sections"], *figs["slices"]]:
        for t in (fig or {"data": []})["data"]:
            t["meta"] = group_of(t.get("name", ""))  # what the story's steps show or hide
    data["story"] = [{"key": s["key"], "groups": s["groups"], "panel": s["panel"]}
                     for s in steps(c)]
    return figs


def _slider_max(length) -> str:
    """floor(1000 L)/1000 as a decimal: the slider's last step, never beyond the edge."""
    k = _floor1000(Radical(length) if not isinstance(length, Radical) else length)
    return f"{k // 1000}.{k % 1000:03d}"


def _floor1000(x: Radical) -> int:
    k = math.floor(float(x) * 1000)
    while Radical(k + 1) <= x * 1000:  # the float guess corrected exactly
        k += 1
    while Radical(k) > x * 1000:
        k -= 1
    return k


def _controls(c: Candidate, data: dict) -> str:
    """Per finger a text box (data-finger: a decimal or a fraction, applied on change) and a
    slider (multiples of 1/1000), then the anchors the buttons snap to."""
    rows = []
    for i, (f, e) in enumerate(zip(data["fingers"], c.edges)):
        lab = f["label"]
        sub = _sub(lab)
        rows.append(
            f'<div class="finger"><label for="l-{lab}">l{sub} on edge {lab}</label>'
            f'<input type="text" id="l-{lab}" data-finger="{lab}" spellcheck="false" '
            f'autocomplete="off" inputmode="decimal">'
            f'<span class="of">of {_html.escape(str(e.length))}</span>'
            f'<input type="range" data-slider="{lab}" min="0" max="{_slider_max(e.length)}" '
            f'step="0.001" aria-label="l{sub} slider"></div>')
    anchors = data["exact"]["anchors"]
    groups: dict[str, list] = {}
    for a in anchors[1:]:
        groups.setdefault(_GROUPS[a["key"].rstrip("pm+-0123456789") or a["key"]], []).append(a)
    opts = "".join(
        f'<optgroup label="{_html.escape(g)}">' + "".join(
            f'<option value="{_html.escape(a["key"])}">{_html.escape(a["text"])}</option>'
            for a in items) + "</optgroup>" for g, items in groups.items())
    first = anchors[0]
    return ("\n".join(rows) + '\n<p id="input-error" role="alert"></p>\n'
            f'<div class="anchors"><button type="button" data-anchor="{first["key"]}">'
            f'{_html.escape(first["text"])}</button>'
            f'<select id="anchor-select" aria-label="snap to an exact point">'
            f'<option value="">snap to an exact point\u2026</option>{opts}</select></div>')


_GROUPS = {"icr": "ICR cube corners", "axis": "the ball along each axis",
           "ballcube": "corners of the cube in the ball",
           "cr": "c \u00b1 r corners (outside the ball)"}


def piece_text(name: str) -> str:
    """A piece's name typeset: V^2_12 as V\u00b2\u2081\u2082."""
    sup = {"1": "\u00b9", "2": "\u00b2"}
    if name.startswith("V^") and "_" in name:
        side, qr = name[2:].split("_", 1)
        return "V" + sup.get(side, side) + _sub(qr)
    return name


def _sub(label) -> str:
    return "".join(chr(0x2080 + int(ch)) for ch in str(label))


def _slice_html(labels) -> str:
    """3 fingers: the slice's place, the choice of its fixed finger, and its key."""
    opts = "".join(f'<option value="{k}">l{_sub(lab)} (edge {lab})</option>'
                   for k, lab in enumerate(labels))
    return ('<div class="slice" id="slice"><label>fixed finger: <select id="slice-fixed">'
            f'{opts}</select></label><div id="slice-view"></div>'
            '<p class="note key">The slice through the current point with the chosen finger '
            'where it is (click in it to move there). Green: the GFPR (a float test on a grid: '
            'a picture; the verdict is exact); dashed: the P<sub>j</sub>; red: the stable ball; '
            'blue: the ICR cube; the diamond: l.</p></div>\n')


def _views(n: int, sections: int, labels=()) -> str:
    """The plots' places: the object, and the region or the ``sections`` sections."""
    views = '<div id="object-view"></div>\n'
    if n == 2:
        return views + '<div id="region-view"></div>\n'
    if n == 3:
        return views + '<div id="region-view"></div>\n' + _slice_html(labels)
    return views + '<div class="sections" id="sections">' + "".join(
        f'<div id="section-{k}"></div>' for k in range(sections)) + (
        '<p class="note key">Sections through the current point, the other fingers where '
        'they are (click one to move there). Green: the GFPR (drawn by a float test on a '
        'grid: a picture; the verdict is exact); dashed: the P<sub>j</sub>; red: the stable '
        'ball; blue: the ICR cube; the diamond: l.</p></div>\n')


def _intro(c: Candidate) -> str:
    """What the page shows, in words: the fingers, the GFPR, the stable ball and the ICR."""
    mu = sorted({str(col.mu) for col in c.columns})
    return (f"Fingers on edges {', '.join(map(str, c.labels))} (friction mu = "
            f"{', '.join(mu)}). Each slider sets a finger's arc length l_i on its edge. "
            f"The Graspable Finger Position Region (GFPR) is where an internal force in the "
            f"friction cones balances the object (closed cones: its boundary counts). "
            f"The stable ball (radius r, centre c) allows any joint move of the fingers with "
            f"|l - c| <= r (the length of the vector of all the moves), not r for every finger "
            f"at once; within the independent contact regions (ICR: an interval on each "
            f"finger's edge) every finger may move at once and on its own.")


def _document(c: Candidate, name: str | None, data: dict, figs: dict, plotlyjs: str) -> str:
    """The HTML text: head (style, plotly), the controls beside the views, the exact tables
    folded below, the data."""
    st = c.stable
    labels = "-".join(map(str, c.labels))
    esc = _html.escape
    views = _views(len(c.edges), len(figs["sections"]), c.labels)
    name_html = f' <span class="name">{esc(name)}</span>' if name else ""
    title = f"exactgrasp: candidate {labels}" + (f" ({name})" if name else "")
    stable_line = "" if st is None else '<p id="ball"></p>'
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="exactgrasp {esc(__version__)}">
<title>{esc(title)}</title>
<style>{_STYLE}</style>
<script>{plotlyjs}</script>
</head>
<body>
<header>
<h1>Candidate {labels}{name_html}</h1>
{story_html(c, esc(_intro(c)))}
</header>
<div class="layout">
<aside class="controls" id="controls">
<h2>Move the fingers</h2>
{_controls(c, data)}
<div id="verdict" class="verdict" data-verdict=""></div>
<p id="reasons" data-reasons=""></p>
<p id="pieces" data-pieces=""></p>
{stable_line}
<p id="anchor-check" class="note" data-anchor="" data-python=""></p>
<p id="balance"></p>
<p id="epsilon"></p>
<svg id="g-bars" width="280" height="90" role="img" aria-label="g_j at the current point"></svg>
<p class="note">The verdict is exact: the finger positions are rationals (or an exact point's
square roots) and every sign is decided in exact arithmetic in this browser.</p>
</aside>
<main class="views" id="views">
{views}</main>
</div>
<details class="tables" id="tables"><summary>Exact results (tables)</summary>
{_tables(c)}
<p class="note">Made by exactgrasp {esc(__version__)} from the exact analysis; decimal
columns (~) are rounded copies of the exact values beside them.</p>
</details>
<script type="application/json" id="exactgrasp-data">{_json_for_html(data)}</script>
<script type="application/json" id="exactgrasp-figures">{_json_for_html(figs)}</script>
<script>{_script()}</script>
</body>
</html>
"""


def write_page(polygon: Polygon, c: Candidate, out_dir: str | Path, stem: str,
               name: str | None = None) -> Path:
    """Write :func:`page` as ``out_dir/<stem>.html`` (``out_dir`` created if needed).

    The file is written whole or not at all (a temporary file renamed).

    Args:
        polygon: the object.
        c: the candidate, with pieces.
        out_dir: the directory (``--out``).
        stem: the file's name without ``.html``.
        name: the input's ``name`` (None: none).

    Returns:
        The path of the file written.

    Raises:
        InputError: the candidate is not graspable, or ``out_dir`` cannot be made or the
            file written.

    Example:
        >>> from exactgrasp import friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import analyze_candidate
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = analyze_candidate(square, friction_coefficients("1/3", 4), (1, 3))
        >>> import os, tempfile
        >>> from exactgrasp.outputs.html import write_page
        >>> path = write_page(square, c, os.path.join(tempfile.mkdtemp(), "pages"), "square-1-3")
        >>> path.name, path.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
        ('square-1-3.html', True)
    """
    text = page(polygon, c, name)
    return write_atomic(output_dir(out_dir) / f"{stem}.html", text)

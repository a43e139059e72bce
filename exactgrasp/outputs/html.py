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
from pathlib import Path
from typing import Sequence

from exactgrasp import __version__
from exactgrasp.core.analysis import Candidate
from exactgrasp.errors import GraspError, InputError
from exactgrasp.core.icr import finger_intervals
from exactgrasp.outputs.files import write_atomic
from exactgrasp.outputs.inputs import output_dir
from exactgrasp.outputs.plot.geometry import faces, scaled_floats, section, sort_planar, vertices_l
from exactgrasp.outputs.plot.style import BALL_COLOUR, FINGER_COLOURS, GFPR_COLOUR, piece_colours
from exactgrasp.core.polygon import Polygon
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
    """What the ICR intervals drawn on the page are: the cube of report.icr_cube."""
    if c.gfpr_icr is not None:
        return "the largest cube of the whole GFPR"
    return f"the largest cube of a piece ({c.icr.piece.name})"


def _cube_data(c: Candidate, cube) -> dict:
    return {"half_width": _f(cube.half_width), "centre": _fs(cube.center_l),
            "intervals": [[_f(r["from"]), _f(r["to"])] for r in finger_intervals(c.edges, cube)]}


def page_data(polygon: Polygon, c: Candidate, name: str | None = None) -> dict:
    """What the page's script needs, every number the float copy of an exact result."""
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
    }


# ---------------------------------------------------------------------------- the figures

def _object_figure(go, polygon: Polygon, c: Candidate, data: dict):
    """The object, its edge labels, the ICR intervals, the recommended contacts, and two
    traces the script moves: the current contacts and their friction cones."""
    fig = go.Figure()
    xs = [float(v[0]) for v in polygon.vertices]
    ys = [float(v[1]) for v in polygon.vertices]
    fig.add_scatter(x=xs + xs[:1], y=ys + ys[:1], mode="lines", fill="toself",
                    fillcolor="#eeeeee", line=dict(color="black", width=2), name="object",
                    hoverinfo="skip")
    size = max(max(xs) - min(xs), max(ys) - min(ys))
    _add_edge_labels(fig, polygon, size)
    if data["icr"] is not None:
        _add_icr_bars(fig, data)
    # where each finger's arc length starts: l_i = 0 at r_0i, growing along t_i
    fig.add_scatter(x=[f["start"][0] for f in data["fingers"]],
                    y=[f["start"][1] for f in data["fingers"]],
                    text=[f"l{f['label']} = 0" for f in data["fingers"]], mode="markers+text",
                    textposition="top right", marker=dict(size=6, color="#555555"),
                    name="l_i = 0 (the edge's first vertex r_0i)", hoverinfo="skip")
    if c.stable is not None:
        pts = c.contact_points()
        fig.add_scatter(x=[float(p[0]) for p in pts], y=[float(p[1]) for p in pts],
                        mode="markers", marker=dict(size=13, color="white",
                                                    line=dict(color="black", width=2)),
                        name="recommended contacts (stable centre)")
    traces = {"cones": len(fig.data)}
    fig.add_scatter(x=[], y=[], mode="lines", fill="toself", fillcolor="rgba(253,180,98,0.6)",
                    line=dict(color="#b35806", width=1), name="friction cones (at the contacts)",
                    hoverinfo="skip")
    traces["contacts"] = len(fig.data)
    fig.add_scatter(x=[], y=[], mode="markers", name="current contacts",
                    marker=dict(size=10, color=_POINT))
    fig.update_layout(title="The object: contacts move with the sliders",
                      xaxis=dict(title="x", scaleanchor="y", scaleratio=1,
                                 range=[min(xs) - 0.25 * size, max(xs) + 0.25 * size]),
                      yaxis=dict(title="y", range=[min(ys) - 0.2 * size, max(ys) + 0.2 * size]),
                      legend=dict(orientation="h", y=-0.15), margin=dict(l=50, r=20, t=50, b=20),
                      height=520, plot_bgcolor="white")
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
    """Each finger's ICR interval [c_i - w, c_i + w] as a thick bar on its edge."""
    for k, f in enumerate(data["fingers"]):
        colour = FINGER_COLOURS[k % len(FINGER_COLOURS)]
        (a, b), (sx, sy), (tx, ty) = data["icr"]["intervals"][k], f["start"], f["t"]
        fig.add_scatter(x=[sx + a * tx, sx + b * tx], y=[sy + a * ty, sy + b * ty],
                        mode="lines", line=dict(color=colour, width=9), opacity=0.7,
                        name=f"ICR on edge {f['label']} (independent contact region)",
                        hoverinfo="name")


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
                      name="box 0 <= l <= L", hoverinfo="skip")
    _add_planes(go, fig, c)
    _add_pieces3(go, fig, c)
    if c.stable is not None:
        _add_ball_and_cubes(go, fig, c, data)
    traces = {"point": len(fig.data)}
    fig.add_scatter3d(x=[], y=[], z=[], mode="markers", marker=dict(size=6, color=_POINT),
                      name="current finger positions l")
    la = c.labels
    fig.update_layout(
        title="Finger positions l: the box, the pieces and the stable ball (drag to turn)",
        scene=dict(xaxis_title=f"l{la[0]} (edge {la[0]})", yaxis_title=f"l{la[1]} (edge {la[1]})",
                   zaxis_title=f"l{la[2]} (edge {la[2]})", aspectmode="data",
                   camera=dict(eye=dict(x=1.9, y=-1.9, z=1.2))),
        legend=dict(orientation="h", y=0), margin=dict(l=0, r=0, t=50, b=0), height=760)
    return fig, traces


def _add_planes(go, fig, c: Candidate) -> None:
    """Each boundary plane P_j clipped to the box (hidden until chosen in the legend)."""
    for h in c.hyperplanes:
        sec = section(h)
        if len(sec) >= 3:
            nrm = scaled_floats(h.normal_l)
            fig.add_trace(_mesh(go, [sort_planar(sec, nrm)], name=f"P{h.label}", opacity=0.35,
                                color="#999999", visible="legendonly", showlegend=True,
                                hoverinfo="name"))


def _add_pieces3(go, fig, c: Candidate) -> None:
    """Every nonempty piece (the Stable GFPR shown, the others in the legend), then the GFPR."""
    colours = piece_colours(c)
    st = c.stable
    for pr in c.pieces:
        p = pr.piece
        if p.empty:
            continue
        stable = st is not None and p.key == st.piece.key
        label = p.name + (" (Stable GFPR)" if stable else "")
        if p.full_dimensional:
            fig.add_trace(_mesh(go, faces(p), name=label, color=_hex(colours[p.key]),
                                opacity=0.45 if stable else 0.18, showlegend=True,
                                hoverinfo="name",
                                visible=True if stable else "legendonly"))
        else:
            vl = vertices_l(p)
            fig.add_scatter3d(x=[v[0] for v in vl], y=[v[1] for v in vl],
                              z=[v[2] for v in vl], mode="markers+lines" if len(vl) > 1
                              else "markers", marker=dict(size=3, color="black"),
                              name=f"{p.name} (dim {p.dimension})", visible="legendonly")
    full = [pr for pr in c.pieces if pr.piece.full_dimensional]
    if full:  # the GFPR: the union of the pieces (eq. 31), drawn as the pieces together
        fig.add_trace(_mesh(go, [f for pr in full for f in faces(pr.piece)],
                            name="GFPR (union of the pieces)", color=GFPR_COLOUR, opacity=0.12,
                            showlegend=True, hoverinfo="name"))


def _add_ball_and_cubes(go, fig, c: Candidate, data: dict) -> None:
    """The stable ball, the ICR cube, the cube inside the ball and the stable centre."""
    ctr, r = data["stable"]["centre"], data["stable"]["radius"]
    fig.add_trace(_sphere(go, ctr, r, name=f"stable ball (r ~ {dec(c.stable.radius)})",
                          color=BALL_COLOUR, opacity=0.55, showlegend=True, hoverinfo="name"))
    for cube, label, colour, shown in ((data["icr"], "ICR cube", "#ffd92f", True),
                                       (data["ball_cube"], "cube in the stable ball",
                                        "#ff7f00", "legendonly")):
        lo, hi = zip(*cube["intervals"])
        fig.add_trace(_mesh(go, _box_faces(lo, hi),
                            name=f"{label} (w ~ {dec(cube['half_width'])})", color=colour,
                            opacity=0.3, showlegend=True, hoverinfo="name", visible=shown))
    fig.add_scatter3d(x=[ctr[0]], y=[ctr[1]], z=[ctr[2]], mode="markers",
                      marker=dict(size=4, color="white", line=dict(color="black", width=1)),
                      name="stable centre")


def _region2_figure(go, c: Candidate, data: dict):
    """2 fingers: the (l_1, l_2) rectangle with the boundary lines, pieces, disc and square."""
    fig = go.Figure()
    L = [f["length"] for f in data["fingers"]]
    fig.add_scatter(x=[0, L[0], L[0], 0, 0], y=[0, 0, L[1], L[1], 0], mode="lines",
                    line=dict(color="#888888"), name="box 0 <= l <= L", hoverinfo="skip")
    colours = piece_colours(c)
    for pr in c.pieces:
        p = pr.piece
        if p.empty:
            continue
        vl = sort_planar(vertices_l(p))
        fig.add_scatter(x=[v[0] for v in vl] + [vl[0][0]], y=[v[1] for v in vl] + [vl[0][1]],
                        mode="lines+markers" if not p.full_dimensional else "lines",
                        fill="toself" if p.full_dimensional else None,
                        fillcolor=_hex(colours[p.key]) if p.full_dimensional else None,
                        opacity=0.6, line=dict(color="black", width=1), name=p.name)
    for h in c.hyperplanes:
        sec = section(h)
        if len(sec) == 2:
            fig.add_scatter(x=[p[0] for p in sec], y=[p[1] for p in sec], mode="lines",
                            line=dict(dash="dash", width=1.5), name=f"P{h.label}")
    st = c.stable
    if st is not None:
        (cx, cy), r = data["stable"]["centre"], data["stable"]["radius"]
        t = [2 * math.pi * a / 96 for a in range(97)]
        fig.add_scatter(x=[cx + r * math.cos(a) for a in t], y=[cy + r * math.sin(a) for a in t],
                        mode="lines", line=dict(color=BALL_COLOUR, width=2),
                        name=f"stable disc (r ~ {dec(st.radius)})")
        for cube, label, colour in ((data["icr"], "ICR square", "#e6ab02"),
                                    (data["ball_cube"], "square in the stable disc", "#ff7f00")):
            (a0, b0), (a1, b1) = cube["intervals"]
            fig.add_scatter(x=[a0, b0, b0, a0, a0], y=[a1, a1, b1, b1, a1], mode="lines",
                            line=dict(color=colour, width=2),
                            name=f"{label} (w ~ {dec(cube['half_width'])})")
    traces = {"point": len(fig.data)}
    fig.add_scatter(x=[], y=[], mode="markers", marker=dict(size=11, color=_POINT),
                    name="current finger positions l")
    la = c.labels
    fig.update_layout(title="Finger positions l: the GFPR in the rectangle",
                      xaxis=dict(title=f"l{la[0]} (edge {la[0]})", scaleanchor="y",
                                 scaleratio=1, range=[-0.05 * L[0], 1.05 * L[0]]),
                      yaxis=dict(title=f"l{la[1]} (edge {la[1]})",
                                 range=[-0.05 * L[1], 1.05 * L[1]]),
                      margin=dict(l=50, r=20, t=50, b=40), height=560, plot_bgcolor="white")
    return fig, traces


def _section_pairs(n: int) -> list[tuple[int, int]]:
    pairs = list(itertools.combinations(range(n), 2))
    return pairs if len(pairs) <= SECTION_PAIRS else [(i, i + 1) for i in range(n - 1)]


def _section_figure(go, c: Candidate, data: dict, i: int, j: int):
    """More than 3 fingers: the section of the GFPR through the current point in (l_i, l_j);
    the script fills the heatmap (the float test on a GRID x GRID grid)."""
    fig = go.Figure()
    Li, Lj = data["fingers"][i]["length"], data["fingers"][j]["length"]
    fig.add_heatmap(x=[Li * a / (GRID - 1) for a in range(GRID)],
                    y=[Lj * a / (GRID - 1) for a in range(GRID)], z=[],
                    zmin=0, zmax=1, colorscale=[[0, "#ffffff"], [1, GFPR_COLOUR]],
                    showscale=False, hoverinfo="skip", name="GFPR section")
    fig.add_scatter(x=[], y=[], mode="markers", marker=dict(size=10, color=_POINT),
                    name="current point", showlegend=False)
    la = c.labels
    fig.update_layout(title=f"GFPR section in (l{la[i]}, l{la[j]}), the others fixed",
                      xaxis=dict(title=f"l{la[i]}"), yaxis=dict(title=f"l{la[j]}"),
                      margin=dict(l=50, r=10, t=40, b=40), height=330, width=380)
    return fig, {"grid": 0, "point": 1, "pair": [i, j]}


# ---------------------------------------------------------------------------- the tables

def _cells(row: Sequence[str], exact_from: int, tag: str = "td") -> str:
    return "".join(f'<{tag} class="{"exact" if k >= exact_from else "dec"}">'
                   f"{_html.escape(x)}</{tag}>" for k, x in enumerate(row))


def _table(header: Sequence[str], rows: Sequence[Sequence[str]], exact_from: int,
           caption: str) -> str:
    head = "".join(f"<th>{_html.escape(h)}</th>" for h in header)
    body = "\n".join(f"<tr>{_cells(r, exact_from)}</tr>" for r in rows)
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
                       "eqs. 25-26, 39-55)")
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


_SCRIPT = r"""
"use strict";
const D = JSON.parse(document.getElementById("exactgrasp-data").textContent);
const n = D.fingers.length;
const CONFIG = {displaylogo: false, responsive: true};
const SHOWN = 12;  // pieces named under the verdict (the Stable GFPR first)

// g_j(l) = normal_j . l + offset_j: P_j^+ is g_j >= 0 (unit normal form, floats of exact values)
function g(h, l) {
  let v = h.offset;
  for (let i = 0; i < n; i++) v += h.normal[i] * l[i];
  return v;
}

// The GFPR test of regions.in_gfpr, IN FLOATING POINT: l in the box and min g_j <= 0 <= max g_j;
// and the full-dimensional pieces containing l (V^1_qr: g_q >= 0 >= g_r; V^2_qr: g_q <= 0 <= g_r).
function verdict(l) {
  const inBox = l.every((x, i) => x >= 0 && x <= D.fingers[i].length);
  const gs = D.hyperplanes.map(h => g(h, l));
  const held = inBox && gs.length >= 2 && Math.min(...gs) <= 0 && 0 <= Math.max(...gs);
  const pieces = inBox ? D.pieces.filter(p => gs[p.plus - 1] >= 0 && gs[p.minus - 1] <= 0)
                               .map(p => p.name) : [];
  return {held: held, inBox: inBox, gs: gs, pieces: pieces};
}

function contact(f, x) { return [f.start[0] + x * f.t[0], f.start[1] + x * f.t[1]]; }

// The current contacts r_0i + l_i t_i (eq. 9) and their friction cones, drawn to scale
function objectTraces(l) {
  const extent = k => Math.max(...D.polygon.map(v => v[k])) - Math.min(...D.polygon.map(v => v[k]));
  const size = Math.max(extent(0), extent(1));
  const cx = [], cy = [], px = [], py = [];
  D.fingers.forEach((f, i) => {
    const p = contact(f, l[i]);
    px.push(p[0]); py.push(p[1]);
    cx.push(p[0]); cy.push(p[1]);
    f.cone.forEach(u => { cx.push(p[0] + 0.15 * size * u[0]); cy.push(p[1] + 0.15 * size * u[1]); });
    cx.push(p[0], null); cy.push(p[1], null);
  });
  return {cones: [cx, cy], contacts: [px, py]};
}

const fmt = x => x.toFixed(3);

function update() {
  const l = D.fingers.map((f, i) => Number(document.getElementById("l" + i).value));
  D.fingers.forEach((f, i) => { document.getElementById("l" + i + "-num").value = fmt(l[i]); });
  const v = verdict(l);
  const out = document.getElementById("verdict");
  out.textContent = v.held ? "held" : "not held";
  out.className = v.held ? "held" : "not-held";
  const gmin = Math.min(...v.gs), gmax = Math.max(...v.gs);
  document.getElementById("why").textContent = !v.inBox ? "l is outside the box 0 <= l <= L" :
    "min_j g_j(l) = " + fmt(gmin) + ", max_j g_j(l) = " + fmt(gmax) +
    (v.held ? ": min <= 0 <= max" : ": 0 is not between them");
  const st = D.stable, isStable = p => st !== null && p === st.name;
  const named = v.pieces.filter(isStable).concat(v.pieces.filter(p => !isStable(p)));
  document.getElementById("pieces").textContent = named.length === 0 ? "in no piece" :
    "in " + named.slice(0, SHOWN).map(p => isStable(p) ? p + " (the Stable GFPR)" : p)
      .join(", ") + (named.length > SHOWN ? " and " + (named.length - SHOWN) + " more" : "");
  if (st) {
    const d = Math.hypot(...l.map((x, i) => x - st.centre[i]));
    const iv = D.icr.intervals;
    const inCube = l.every((x, i) => x >= iv[i][0] && x <= iv[i][1]);
    document.getElementById("ball").textContent =
      "distance from the stable centre |l - c| = " + fmt(d) + (d <= st.radius ? " <= " : " > ") +
      "r = " + fmt(st.radius) + (d <= st.radius ? ": inside the stable ball" : ": outside it") +
      "; every finger in its ICR interval: " + (inCube ? "yes" : "no");
  }
  const o = objectTraces(l);
  Plotly.restyle("object-view", {x: [o.cones[0], o.contacts[0]], y: [o.cones[1], o.contacts[1]]},
                 [D.traces.object.cones, D.traces.object.contacts]);
  if (D.traces.region) {
    const upd = {x: [[l[0]]], y: [[l[1]]]};
    if (n === 3) upd.z = [[l[2]]];
    Plotly.restyle("region-view", upd, [D.traces.region.point]);
  }
  D.traces.sections.forEach((s, k) => updateSection("section-" + k, s, l));
}

// A 2-D section through l: the float test on a grid in (l_i, l_j), the other positions fixed.
function updateSection(id, s, l) {
  const [i, j] = s.pair, z = [], N = D.grid;
  for (let b = 0; b < N; b++) {
    const row = [];
    for (let a = 0; a < N; a++) {
      const m = l.slice();
      m[i] = D.fingers[i].length * a / (N - 1);
      m[j] = D.fingers[j].length * b / (N - 1);
      row.push(verdict(m).held ? 1 : 0);
    }
    z.push(row);
  }
  Plotly.restyle(id, {z: [z]}, [s.grid]);
  Plotly.restyle(id, {x: [[l[i]]], y: [[l[j]]]}, [s.point]);
}

function setAll(l) {
  D.fingers.forEach((f, i) => { document.getElementById("l" + i).value = l[i]; });
  update();
}

const figs = JSON.parse(document.getElementById("exactgrasp-figures").textContent);
Plotly.newPlot("object-view", figs.object.data, figs.object.layout, CONFIG);
if (figs.region) Plotly.newPlot("region-view", figs.region.data, figs.region.layout, CONFIG);
figs.sections.forEach((f, k) => Plotly.newPlot("section-" + k, f.data, f.layout, CONFIG));
D.fingers.forEach((f, i) => {
  document.getElementById("l" + i).addEventListener("input", update);
  document.getElementById("l" + i + "-num").addEventListener("change", e => {
    document.getElementById("l" + i).value = e.target.value;
    update();
  });
});
document.getElementById("to-centre").addEventListener("click", () => setAll(D.start));
setAll(D.start);
document.body.dataset.ready = "yes";
"""

_STYLE = """
body { font-family: sans-serif; margin: 1em 2em; color: #222; }
h1 { font-size: 1.4em; } h1 .name { font-weight: normal; }
.columns { display: flex; flex-wrap: wrap; gap: 2em; align-items: flex-start; }
.pictures { flex: 1 1 640px; min-width: 520px; } .tables { flex: 1 1 520px; min-width: 420px; }
.slider { display: grid; grid-template-columns: 9em 1fr 6em; gap: 0.6em; align-items: center; }
.slider input[type=range] { width: 100%; }
#verdict { font-size: 1.3em; padding: 0 0.3em; } .held { background: #b8e6b8; }
.not-held { background: #f4b6b6; }
.float-note { color: #555; font-size: 0.9em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.85em; }
caption { text-align: left; font-weight: bold; padding-bottom: 0.3em; }
td, th { border: 1px solid #ccc; padding: 0.15em 0.4em; vertical-align: top; }
td.exact, p.exact { font-family: monospace; word-break: break-all; }
.sections { display: flex; flex-wrap: wrap; }
.scroll { max-height: 36em; overflow: auto; border: 1px solid #ddd; }
"""


def page(polygon: Polygon, c: Candidate, name: str | None = None) -> str:
    """The page of one graspable candidate, as HTML text (self-contained, deterministic)."""
    if not c.graspable:
        raise InputError(f"candidate {'-'.join(map(str, c.labels))} is not graspable: it has no "
                         f"GFPR to show")
    go, pio, get_plotlyjs = _plotly()
    name = _encodable(name)
    data = page_data(polygon, c, name)
    figs = _page_figures(go, pio, polygon, c, data)
    data["grid"] = GRID
    data["start"] = (data["stable"]["centre"] if c.stable is not None
                     else [f["length"] / 2 for f in data["fingers"]])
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
    figs = {"object": _figure_json(pio, obj), "region": None, "sections": []}
    data["traces"] = {"object": obj_traces, "region": None, "sections": []}
    if n in (2, 3):
        fig, tr = (_region2_figure if n == 2 else _region3_figure)(go, c, data)
        figs["region"], data["traces"]["region"] = _figure_json(pio, fig), tr
    else:
        for i, j in _section_pairs(n):
            fig, tr = _section_figure(go, c, data, i, j)
            figs["sections"].append(_figure_json(pio, fig))
            data["traces"]["sections"].append(tr)
    return figs


def _sliders(data: dict) -> str:
    """A range slider and a number field per finger (arc length 0 to L_i)."""
    return "\n".join(
        f'<div class="slider"><label for="l{i}">l{f["label"]} on edge {f["label"]}</label>'
        f'<input type="range" id="l{i}" min="0" max="{f["length"]!r}" step="any">'
        f'<input type="number" id="l{i}-num" min="0" max="{f["length"]!r}" step="any" '
        f'aria-label="l{f["label"]}"></div>'
        for i, f in enumerate(data["fingers"]))


def _views(n: int, sections: int) -> str:
    """The plots' places: the object, and the region or the ``sections`` sections."""
    views = '<div id="object-view"></div>\n'
    if n in (2, 3):
        return views + '<div id="region-view"></div>\n'
    return views + '<div class="sections">' + "".join(
        f'<div id="section-{k}"></div>' for k in range(sections)) + "</div>\n"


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
    """The HTML text: head (style, plotly), sliders and views, the exact tables, the data."""
    st = c.stable
    labels = "-".join(map(str, c.labels))
    esc = _html.escape
    sliders = _sliders(data)
    views = _views(len(c.edges), len(figs["sections"]))
    name_html = f' <span class="name">{esc(name)}</span>' if name else ""
    title = f"exactgrasp: candidate {labels}" + (f" ({name})" if name else "")
    intro = _intro(c)
    stable_line = "" if st is None else '<p id="ball"></p>'
    button = "back to the recommended contacts" if st is not None else "back to the middle"
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="generator" content="exactgrasp {esc(__version__)}">
<title>{esc(title)}</title>
<style>{_STYLE}</style>
<script>{plotlyjs}</script>
</head>
<body>
<h1>Candidate {labels}{name_html}</h1>
<p>{esc(intro)}</p>
<div class="columns">
<div class="pictures">
<h2>Move the fingers</h2>
{sliders}
<p><button id="to-centre" type="button">{button}</button></p>
<p>Object: <strong id="verdict"></strong> <span id="why"></span></p>
<p class="float-note">(the GFPR test min_j g_j(l) &lt;= 0 &lt;= max_j g_j(l) on the hyperplanes
P_j, evaluated in this browser in floating point: near a boundary it may err; the exact tables
decide)</p>
<p id="pieces"></p>
{stable_line}
{views}</div>
<div class="tables">
<h2>Exact results</h2>
{_tables(c)}
<p class="float-note">Made by exactgrasp {esc(__version__)} from the exact analysis; decimal
columns (~) are rounded copies of the exact values beside them.</p>
</div>
</div>
<script type="application/json" id="exactgrasp-data">{_json_for_html(data)}</script>
<script type="application/json" id="exactgrasp-figures">{_json_for_html(figs)}</script>
<script>{_SCRIPT}</script>
</body>
</html>
"""


def write_page(polygon: Polygon, c: Candidate, out_dir: str | Path, stem: str,
               name: str | None = None) -> Path:
    """Write :func:`page` as ``out_dir/<stem>.html`` (``out_dir`` created if needed)."""
    text = page(polygon, c, name)
    return write_atomic(output_dir(out_dir) / f"{stem}.html", text)

"""3-D drawing of the 3-finger figures: the box of finger positions, pieces, balls and cubes."""

from __future__ import annotations

import itertools
from typing import Sequence

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.stable import PieceResult
from exactgrasp.outputs.plot.geometry import faces, lengths, sort_planar, vertices_l
from exactgrasp.outputs.plot.text import lname

__all__ = ["box3d", "draw_piece3d", "sphere", "draw_cube3d"]


def box3d(ax, c: Candidate, *, full_labels: bool = True, zoom: float = 0.95) -> None:
    """The box 0 <= l_i <= L_i as the 3-D axes' frame: its edges, limits, labels and view."""
    L = lengths(c)
    corners = list(itertools.product(*[(0.0, x) for x in L]))
    for a, b in itertools.combinations(corners, 2):
        if sum(x != y for x, y in zip(a, b)) == 1:
            ax.plot(*zip(a, b), color="0.55", lw=0.7)
    ax.set_xlim(0, L[0])
    ax.set_ylim(0, L[1])
    ax.set_zlim(0, L[2])
    ax.set_box_aspect(L, zoom=zoom)
    if full_labels:
        _full_labels(ax, c.labels)
    else:
        _end_labels(ax, c.labels, L)
    ax.view_init(elev=22, azim=-58)


def _full_labels(ax, labs: Sequence[int]) -> None:
    from matplotlib.ticker import MaxNLocator

    ax.set_xlabel(f"{lname(labs[0])} (arc length)")
    ax.set_ylabel(f"{lname(labs[1])} (arc length)")
    ax.set_zlabel(f"{lname(labs[2])} (arc length)")
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # few ticks: labels of 3D axes collide
        axis.set_major_locator(MaxNLocator(nbins=7, steps=[1, 2, 5, 10]))


def _end_labels(ax, labs: Sequence[int], L: Sequence[float]) -> None:
    # the far end of each axis only: "0" of one axis sits at the end of the next
    ax.set_xlabel(lname(labs[0]), labelpad=-8)
    ax.set_ylabel(lname(labs[1]), labelpad=-8)
    ax.set_zlabel(lname(labs[2]), labelpad=-8)
    ax.set_xticks([0, L[0]], ["", f"{L[0]:.4g}"])
    ax.set_yticks([0, L[1]], ["", f"{L[1]:.4g}"])
    ax.set_zticks([0, L[2]], ["", f"{L[2]:.4g}"])
    ax.tick_params(labelsize=7, pad=-2)


def draw_piece3d(ax, pr: PieceResult, colour, *, alpha: float, edge="0.15", lw=0.6) -> None:
    """A piece in 3-D: its facets when full-dimensional, else its point, segment or polygon."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    p = pr.piece
    if p.full_dimensional:
        ax.add_collection3d(Poly3DCollection(faces(p), facecolor=colour, edgecolor=edge,
                                             linewidths=lw, alpha=alpha))
        return
    vl = vertices_l(p)
    if p.dimension == 0:
        ax.scatter(*zip(*vl), color=colour, s=30, edgecolor="black", depthshade=False)
    elif p.dimension == 1:
        ax.plot(*zip(*vl), color=colour, lw=2.5)
    else:
        ax.add_collection3d(Poly3DCollection([sort_planar(vl)], facecolor=colour,
                                             edgecolor=edge, linewidths=lw, alpha=alpha))


def sphere(ax, centre: Sequence[float], r: float, colour) -> None:
    """The ball of radius r at ``centre``, as a shaded surface."""
    import numpy as np

    u = np.linspace(0.0, 2.0 * np.pi, 41)
    v = np.linspace(0.0, np.pi, 21)
    x = centre[0] + r * np.outer(np.cos(u), np.sin(v))
    y = centre[1] + r * np.outer(np.sin(u), np.sin(v))
    z = centre[2] + r * np.outer(np.ones_like(u), np.cos(v))
    ax.plot_surface(x, y, z, color=colour, alpha=0.85, linewidth=0, antialiased=True,
                    shade=True)


def draw_cube3d(ax, centre: Sequence[float], w: float, colour, alpha: float = 0.8) -> None:
    """The solid cube |l_i - c_i| <= w: its 6 faces."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    quads = []
    for axis in range(3):
        for sg in (-1, 1):
            quad = []
            for a, b in ((-1, -1), (-1, 1), (1, 1), (1, -1)):
                p = [0.0, 0.0, 0.0]
                p[axis] = centre[axis] + sg * w
                o1, o2 = [i for i in range(3) if i != axis]
                p[o1], p[o2] = centre[o1] + a * w, centre[o2] + b * w
                quad.append(tuple(p))
            quads.append(quad)
    ax.add_collection3d(Poly3DCollection(quads, facecolor=colour, edgecolor="black", lw=0.6,
                                         alpha=alpha))

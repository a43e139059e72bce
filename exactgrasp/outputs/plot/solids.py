"""3-D drawing of the 3-finger figures: the box of finger positions, pieces, balls and cubes."""

from __future__ import annotations

import itertools
import math
from typing import Sequence

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.stable import PieceResult
from exactgrasp.outputs.plot.geometry import faces, lengths, sort_planar, vertices_l
from exactgrasp.outputs.plot.text import lname

__all__ = ["box3d", "draw_piece3d", "sphere", "draw_cube3d"]


def box3d(ax, c: Candidate, *, full_labels: bool = True, zoom: float = 0.95) -> None:
    """The box 0 <= l_i <= L_i as the 3-D axes' frame: its edges, limits, labels and view.

    Args:
        ax: A 3-D matplotlib axes.
        c: The 3-finger candidate (its edge labels and lengths L_i).
        full_labels: Axis labels with their unit and ticks (else only each axis's far end, for the
            small panels).
        zoom: The axes' box zoom (matplotlib's ``set_box_aspect``).

    Returns:
        None; ``ax`` holds the box's 12 edges.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.solids import box3d
        >>> from exactgrasp.outputs.plot.style import new_figure
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> ax = new_figure("cube").add_subplot(projection="3d")
        >>> box3d(ax, analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)))
        >>> len(ax.lines), ax.get_xlabel(), ax.get_zlabel()
        (12, '$l_{1}$ (arc length)', '$l_{4}$ (arc length)')
    """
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
        _full_labels(ax, c.labels, L)
    else:
        _end_labels(ax, c.labels, L)
    ax.view_init(elev=22, azim=-58)


def _full_labels(ax, labs: Sequence[int], L: Sequence[float]) -> None:
    from matplotlib.ticker import FuncFormatter, MaxNLocator

    # at extreme scales the power of ten joins the axis label: matplotlib's offset text of a
    # 3-D axis is drawn over the label
    k = _power_of_ten(max(L))
    unit = "arc length" if k == 0 else f"arc length, ×$10^{{{k}}}$"
    ax.set_xlabel(f"{lname(labs[0])} ({unit})")
    ax.set_ylabel(f"{lname(labs[1])} ({unit})")
    ax.set_zlabel(f"{lname(labs[2])} ({unit})")
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # few ticks: labels of 3D axes collide
        axis.set_major_locator(MaxNLocator(nbins=7, steps=[1, 2, 5, 10]))
        if k:
            axis.set_major_formatter(FuncFormatter(lambda x, _pos, k=k: f"{x / 10 ** k:g}"))


def _power_of_ten(top: float) -> int:
    """0 for a box whose longest edge is between 0.01 and 10^4 (ticks print as they are), else
    the power of ten of the longest edge."""
    if 1e-2 <= top < 1e4:
        return 0
    return math.floor(math.log10(top))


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
    """A piece in 3-D: its facets when full-dimensional, else its point, segment or polygon.

    Args:
        ax: A 3-D matplotlib axes.
        pr: The piece's result (its piece's vertices and facets are drawn).
        colour: The fill colour.
        alpha: The fill's opacity.
        edge: The colour of the facets' edges.
        lw: The width of the facets' edges.

    Returns:
        None; ``ax`` holds one more collection (or line, for a segment).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.solids import draw_piece3d
        >>> from exactgrasp.outputs.plot.style import new_figure
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> ax = new_figure("cube").add_subplot(projection="3d")
        >>> draw_piece3d(ax, c.stable, "green", alpha=0.3)
        >>> [type(a).__name__ for a in ax.collections]
        ['Poly3DCollection']
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    p = pr.piece
    if p.full_dimensional:
        ax.add_collection3d(Poly3DCollection(_padded(faces(p)), facecolor=colour,
                                             edgecolor=edge, linewidths=lw, alpha=alpha))
        return
    vl = vertices_l(p)
    if p.dimension == 0:
        ax.scatter(*zip(*vl), color=colour, s=30, edgecolor="black", depthshade=False)
    elif p.dimension == 1:
        ax.plot(*zip(*vl), color=colour, lw=2.5)
    else:
        ax.add_collection3d(Poly3DCollection([sort_planar(vl)], facecolor=colour,
                                             edgecolor=edge, linewidths=lw, alpha=alpha))


def _padded(polygons):
    """Polygons of different lengths as one masked array, padded with each one's first vertex.

    Given a ragged list, mplot3d pads it with uninitialised memory (masked, but projected all
    the same): a garbage value of 1e300 made numpy warn of an overflow now and then."""
    import numpy as np

    n = max(len(f) for f in polygons)
    data = np.array([list(f) + [f[0]] * (n - len(f)) for f in polygons], dtype=float)
    mask = np.zeros(data.shape, dtype=bool)
    for i, f in enumerate(polygons):
        mask[i, len(f):] = True
    return np.ma.MaskedArray(data, mask=mask)


def sphere(ax, centre: Sequence[float], r: float, colour) -> None:
    """The ball of radius r at ``centre``, as a shaded surface; a dot when it is too small to
    be seen at the axes' scale (mu = 1e-150 makes balls of radius 1e-150 in a box of 10).

    Args:
        ax: A 3-D matplotlib axes, its limits set (:func:`box3d`).
        centre: The ball's centre, in arc length.
        r: The ball's radius.
        colour: Its colour.

    Returns:
        None; ``ax`` holds one more collection: a surface, or a dot.

    Example:
        >>> from exactgrasp.outputs.plot.solids import sphere
        >>> from exactgrasp.outputs.plot.style import new_figure
        >>> ax = new_figure("cube").add_subplot(projection="3d")  # limits 0 to 1
        >>> sphere(ax, [0.5, 0.5, 0.5], 0.25, "red"); sphere(ax, [0.5, 0.5, 0.5], 1e-9, "red")
        >>> [type(a).__name__ for a in ax.collections]
        ['Poly3DCollection', 'Path3DCollection']
    """
    import numpy as np

    span = min(hi - lo for lo, hi in (ax.get_xlim(), ax.get_ylim(), ax.get_zlim()))
    if not r >= span * 1e-4:  # far below a pixel
        ax.scatter(*[[c] for c in centre], color=colour, s=40, edgecolor="black", lw=0.5,
                   depthshade=False)
        return
    u = np.linspace(0.0, 2.0 * np.pi, 41)
    v = np.linspace(0.0, np.pi, 21)
    x = centre[0] + r * np.outer(np.cos(u), np.sin(v))
    y = centre[1] + r * np.outer(np.sin(u), np.sin(v))
    z = centre[2] + r * np.outer(np.ones_like(u), np.cos(v))
    if r >= 1e-100:
        ax.plot_surface(x, y, z, color=colour, alpha=0.85, linewidth=0, antialiased=True,
                        shade=True)
        return
    # matplotlib shades by the normals of the drawn quads, whose squares underflow here: the
    # same shading from the unit sphere's normals at the quads' corners
    ax.plot_surface(x, y, z, facecolors=_shaded(colour, (x - centre[0]) / r,
                                                (y - centre[1]) / r, (z - centre[2]) / r),
                    alpha=0.85, linewidth=0, antialiased=True, shade=False)


def _shaded(colour, nx, ny, nz):
    """RGBA per grid point: ``colour`` lit as mplot3d lights a surface (light from azimuth
    225 degrees, altitude 19.4712; the shade n . light maps [-1, 1] to [0.3, 1])."""
    import numpy as np
    from matplotlib.colors import LightSource, to_rgba

    light = LightSource(azdeg=225, altdeg=19.4712).direction
    shade = 0.3 + 0.7 * (nx * light[0] + ny * light[1] + nz * light[2] + 1) / 2
    rgba = np.empty(nx.shape + (4,))
    rgba[..., :3] = shade[..., None] * np.asarray(to_rgba(colour)[:3])
    rgba[..., 3] = to_rgba(colour)[3]
    return rgba


def draw_cube3d(ax, centre: Sequence[float], w: float, colour, alpha: float = 0.8) -> None:
    """The solid cube |l_i - c_i| <= w: its 6 faces.

    Args:
        ax: A 3-D matplotlib axes.
        centre: The cube's centre c, in arc length.
        w: Its half width.
        colour: The faces' colour.
        alpha: The faces' opacity.

    Returns:
        None; ``ax`` holds one more collection, of 6 quadrilaterals.

    Example:
        >>> from exactgrasp.outputs.plot.solids import draw_cube3d
        >>> from exactgrasp.outputs.plot.style import new_figure
        >>> fig = new_figure("cube")
        >>> ax = fig.add_subplot(projection="3d")
        >>> draw_cube3d(ax, [0.5, 0.5, 0.5], 0.25, "blue"); fig.canvas.draw()
        >>> [len(p.vertices) for p in ax.collections[0].get_paths()]
        [5, 5, 5, 5, 5, 5]
    """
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

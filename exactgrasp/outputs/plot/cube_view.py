"""The cube figure (3 fingers): the largest cube of finger positions inside its piece, beside
the stable ball with the cube it contains -- the independent contact regions (icr.py)."""

from __future__ import annotations

from exactgrasp.core.analysis import Candidate
from exactgrasp.errors import InputError
from exactgrasp.outputs.plot.solids import box3d, draw_cube3d, draw_piece3d, sphere
from exactgrasp.outputs.plot.style import BALL_COLOUR, CUBE_COLOUR, new_figure, piece_colours, require
from exactgrasp.outputs.plot.text import candidate_label, equals, piece_tex
from exactgrasp.outputs.report import dec

__all__ = ["cube_figure"]


def cube_figure(candidate: Candidate):
    """The largest cube of finger positions (icr.best_piece) inside its piece, and beside it the
    stable ball with the cube it contains (w = r / sqrt(3)), in the same box and view.

    The cube is the independent contact regions: each finger anywhere in [c_i - w, c_i + w] of
    its edge, whatever the others do. Orthographic views of the same box: drawn sizes compare.

    Args:
        candidate: A graspable 3-finger candidate, analysed with its pieces.

    Returns:
        The matplotlib Figure (on an Agg canvas, no pyplot), with two 3-D axes.

    Raises:
        InputError: the candidate does not have 3 fingers, is not graspable or has no
            full-dimensional piece.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.cube_view import cube_figure
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> fig = cube_figure(analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4)))
        >>> len(fig.axes), fig.axes[0].get_title().splitlines()[:2]
        (2, ['largest cube, in $V^{2}_{12}$', 'w = 5/4 ≈ 1.250'])
        >>> fig.clear()  # no pyplot: nothing else holds the figure
    """
    require(candidate, 3, "cube")
    b, st = candidate.icr, candidate.stable
    if b is None:
        raise InputError(f"candidate {candidate_label(candidate)} has no full-dimensional piece: "
                         f"no cube to draw")
    fig = new_figure("cube")
    colours = piece_colours(candidate)
    bc = candidate.ball_cube
    panels = [(b, b.cube, None, f"largest cube, in {piece_tex(b.piece)}"),
              (st, bc, st, f"the stable ball's cube, in {piece_tex(st.piece)}")]
    for i, (pr, cube, ball, what) in enumerate(panels):
        ax = fig.add_subplot(1, 2, i + 1, projection="3d", proj_type="ortho",
                             computed_zorder=False)
        box3d(ax, candidate)
        draw_piece3d(ax, pr, colours[pr.piece.key], alpha=0.14, edge="0.25", lw=0.8)
        centre = [float(x) for x in cube.center_l]
        if ball is not None:
            sphere(ax, centre, float(ball.radius), BALL_COLOUR)
            ax.collections[-1].set_alpha(0.25)
        draw_cube3d(ax, centre, float(cube.half_width), CUBE_COLOUR)
        cs = ", ".join(dec(x) for x in centre)
        extra = (f"\n(w = r/√3, {equals('r', ball.radius, 30, '')})" if ball is not None else "")
        ax.set_title(f"{what}\n{equals('w', cube.half_width, 46, '')}{extra}\n"
                     f"centre ≈ ({cs})", fontsize=9.5)
    fig.suptitle(f"Independent contact regions of candidate {candidate_label(candidate)}:\nevery "
                 f"finger anywhere in [c_i - w, c_i + w], whatever the others do\n(blue: the "
                 f"cube; red: the stable ball; translucent: the piece)", fontsize=10.5)
    return fig

"""The common style of the figures: sizes, colours, fonts, and the canvas they are drawn on.

matplotlib is imported only inside the functions, and only its object-oriented API with the Agg
canvas is used (no pyplot, no global backend switch). Sizes and dpi are fixed, so that the same
input gives the same files.
"""

from __future__ import annotations

import math

from exactgrasp.core.analysis import Candidate
from exactgrasp.errors import InputError
from exactgrasp.outputs.plot.text import candidate_label

__all__ = ["GFPR_COLOUR", "BALL_COLOUR", "CUBE_COLOUR", "DISC_COLOUR", "PLANE_COLOURS",
           "FINGER_COLOURS", "MAX_PANELS", "PANEL_EXACT", "DPI", "FORMATS", "FIGURE_SIZES",
           "DESCRIPTIONS", "RC", "mpl", "pieces_grid", "figure_size", "new_figure",
           "piece_colours", "require"]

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

#: matplotlib settings of every written file (a fixed svg hash salt: the same ids every run).
RC = {"svg.hashsalt": "exactgrasp", "font.size": 10, "axes.titlesize": 10,
      "legend.fontsize": 9, "path.simplify": False}
#: Colours of the boundary hyperplanes P_j, in label order.
PLANE_COLOURS = ("#e41a1c", "#377eb8", "#984ea3", "#ff7f00", "#a65628", "#f781bf", "#4daf4a",
                 "#999999")
#: Colour of the inscribed disc in the 2-finger figure.
DISC_COLOUR = "#c51b7d"
#: Colour of the inscribed balls in the 3-finger figure (no piece has it).
BALL_COLOUR = "#d62728"
#: Colour of the independent-contact-region cubes and squares (no piece has it).
CUBE_COLOUR = "#2166ac"
#: Colours of the fingers (the object figure and the page), in edge order: six, one a finger.
FINGER_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02")


def mpl():
    """(matplotlib, Figure, FigureCanvasAgg), imported on first use.

    Returns:
        The matplotlib module, its Figure class and its Agg canvas class.

    Example:
        >>> from exactgrasp.outputs.plot.style import mpl
        >>> matplotlib, Figure, FigureCanvasAgg = mpl()
        >>> Figure.__name__, FigureCanvasAgg.__name__
        ('Figure', 'FigureCanvasAgg')
    """
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    return matplotlib, Figure, FigureCanvasAgg


def pieces_grid(k: int) -> tuple[int, int]:
    """(rows, columns) of the small panels of the pieces figure for k full-dimensional pieces.

    Args:
        k: How many full-dimensional pieces the candidate has (at most MAX_PANELS get a panel).

    Returns:
        The rows (2, or 3 above 10 panels) and the columns of the grid.

    Example:
        >>> from exactgrasp.outputs.plot.style import pieces_grid
        >>> pieces_grid(9), pieces_grid(12), pieces_grid(40)
        ((2, 5), (3, 4), (3, 5))
    """
    shown = min(k, MAX_PANELS)
    rows = 2 if shown <= 10 else 3
    return rows, max(1, math.ceil(shown / rows))


def figure_size(name: str, candidate: Candidate | None = None) -> tuple[float, float]:
    """Size in inches of figure ``name`` (pixels = inches * DPI); the pieces figure grows with
    the number of full-dimensional pieces.

    Args:
        name: The figure's name, a key of FIGURE_SIZES.
        candidate: The candidate drawn (only the pieces figure's size depends on it), or None.

    Returns:
        (width, height) in inches.

    Raises:
        KeyError: ``name`` is not a figure's name.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.style import figure_size
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> figure_size("object"), figure_size("pieces", c)
        ((10.0, 5.6), (17.0, 7.5))
    """
    if name == "pieces" and candidate is not None:
        rows, cols = pieces_grid(sum(pr.piece.full_dimensional for pr in candidate.pieces))
        return (6.5 + 2.1 * max(cols, 2), 7.5 if rows == 2 else 10.0)
    return FIGURE_SIZES[name]


def new_figure(name: str, candidate: Candidate | None = None):
    """An empty Figure of figure ``name``'s size on an Agg canvas, with the constrained layout.

    Args:
        name: The figure's name (:func:`figure_size`).
        candidate: The candidate drawn, for the pieces figure's size, or None.

    Returns:
        The matplotlib Figure, at DPI dots per inch.

    Example:
        >>> from exactgrasp.outputs.plot.style import new_figure
        >>> fig = new_figure("object")
        >>> fig.get_size_inches().tolist(), fig.dpi, type(fig.canvas).__name__
        ([10.0, 5.6], 100, 'FigureCanvasAgg')
        >>> fig.clear()  # no pyplot: nothing else holds the figure
    """
    _, Figure, FigureCanvasAgg = mpl()
    fig = Figure(figsize=figure_size(name, candidate), dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def piece_colours(c: Candidate) -> dict:
    """One colour per full-dimensional piece in (q, r, side) order, the same in every figure;
    lower-dimensional pieces are black.

    Args:
        c: The candidate (its pieces, analysed).

    Returns:
        A dict from piece key to matplotlib colour, for every nonempty piece.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.style import piece_colours
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> colours = piece_colours(c)
        >>> len(colours), sum(colour == "black" for colour in colours.values())
        (11, 2)
    """
    from matplotlib import colormaps

    tab20 = colormaps["tab20"].colors
    palette = [tab20[i] for i in range(0, 20, 2) if i != 6] + [tab20[i] for i in range(1, 20, 2)
                                                             if i != 7]  # no red: balls are red
    keys = [pr.piece.key for pr in c.pieces if pr.piece.full_dimensional]
    out = {k: palette[i % len(palette)] for i, k in enumerate(keys)}
    out.update({pr.piece.key: "black" for pr in c.pieces
                if not pr.piece.empty and not pr.piece.full_dimensional})
    return out


def require(c: Candidate, n: int, what: str) -> None:
    """InputError unless the candidate has ``n`` fingers and is graspable (figure ``what``).

    Args:
        c: The candidate.
        n: The number of fingers the figure needs.
        what: The figure's name, for the message.

    Returns:
        None.

    Raises:
        InputError: the candidate has another number of fingers, or is not graspable.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.style import require
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> require(c, 2, "region")
        Traceback (most recent call last):
        ...
        exactgrasp.errors.InputError: the region figure needs 2 fingers; candidate 1-2-4 has 3
    """
    if len(c.edges) != n:
        raise InputError(f"the {what} figure needs {n} fingers; candidate {candidate_label(c)} "
                         f"has {len(c.edges)}")
    if not c.graspable:
        raise InputError(f"candidate {candidate_label(c)} is not graspable: it has no GFPR to "
                         f"draw")

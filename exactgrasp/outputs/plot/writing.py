"""All the figures of a candidate, and their files."""

from __future__ import annotations

from pathlib import Path

from exactgrasp.core.analysis import Candidate
from exactgrasp.core.polygon import Polygon
from exactgrasp.errors import InputError
from exactgrasp.outputs.files import write_atomic
from exactgrasp.outputs.inputs import output_dir
from exactgrasp.outputs.plot.box_views import balls_figure, hyperplanes_figure, pieces_figure
from exactgrasp.outputs.plot.cube_view import cube_figure
from exactgrasp.outputs.plot.object_view import object_figure
from exactgrasp.outputs.plot.region_view import region_figure
from exactgrasp.outputs.plot.style import DESCRIPTIONS, DPI, FORMATS, RC, mpl
from exactgrasp.outputs.plot.text import candidate_label

__all__ = ["figures", "file_stem", "write_figures"]


def figures(polygon: Polygon, candidate: Candidate,
            name: str | None = None) -> list[tuple[str, object]]:
    """(name, Figure) for every figure that can be drawn for the candidate.

    The object always; with 2 fingers the region; with 3 fingers hyperplanes, pieces, balls and
    cube (balls and cube only when some piece is full-dimensional). More fingers: the object
    only.

    Args:
        polygon: The object.
        candidate: The candidate of ``polygon`` to draw.
        name: The input's name, heading the object figure's title, or None.

    Returns:
        (figure name, matplotlib Figure) pairs, in drawing order.

    Raises:
        InputError: a figure cannot be drawn for this candidate (raised by the figure's function).

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.writing import figures
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> c = analyze_candidate(square, friction_coefficients("1/3", 4), (1, 3))
        >>> drawn = figures(square, c, "square")
        >>> [(what, len(fig.axes)) for what, fig in drawn]
        [('object', 1), ('region', 1)]
        >>> for _, fig in drawn: fig.clear()  # no pyplot: nothing else holds the figures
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
    """'paper_1-2-4' for examples/paper.json and candidate 1-2-4.

    Args:
        source: The input file's path.
        candidate: The candidate drawn.

    Returns:
        The input's stem, '_' and the candidate's label.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.writing import file_stem
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> file_stem("examples/paper.json", c)
        'paper_1-2-4'
    """
    return f"{Path(source).stem}_{candidate_label(candidate)}"


def write_figures(polygon: Polygon, candidate: Candidate, out_dir: str | Path, stem: str,
                  fmt: str = "png", name: str | None = None) -> list[tuple[Path, str]]:
    """Draw :func:`figures` and write them as ``out_dir/<stem>_<name>.<fmt>``.

    Returns (path, description) per file, in drawing order. Creates ``out_dir`` if needed.

    Args:
        polygon: The object.
        candidate: The candidate of ``polygon`` to draw.
        out_dir: The directory the files go to.
        stem: The start of every file name (:func:`file_stem`).
        fmt: The file format, one of FORMATS ('png' or 'svg').
        name: The input's name, heading the object figure's title, or None.

    Returns:
        (path written, what the figure shows) per file.

    Raises:
        InputError: ``fmt`` is not one of FORMATS, ``out_dir`` cannot be a directory, or a figure
            cannot be drawn for this candidate.

    Example:
        >>> import tempfile
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.outputs.plot.writing import write_figures
        >>> sq = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> with tempfile.TemporaryDirectory() as d:
        ...     c = analyze_candidate(sq, friction_coefficients("1/3", 4), (1, 2))  # not graspable
        ...     [(p.name, c.graspable) for p, _ in write_figures(sq, c, d, "square", "svg")]
        [('square_object.svg', False)]
    """
    if fmt not in FORMATS:
        raise InputError(f"--format: {fmt!r} is not one of {', '.join(FORMATS)}")
    matplotlib, _, _ = mpl()
    out = output_dir(out_dir)
    # no software name or date in the files: the same input gives the same bytes
    meta = {"Software": None} if fmt == "png" else {"Date": None, "Creator": None}
    written = []
    with matplotlib.rc_context(RC):
        for what, fig in figures(polygon, candidate, name):
            path = write_atomic(out / f"{stem}_{what}.{fmt}",
                                lambda f, fig=fig: fig.savefig(f, format=fmt, dpi=DPI,
                                                               metadata=meta))
            written.append((path, DESCRIPTIONS[what]))
    return written

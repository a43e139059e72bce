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
    return f"{Path(source).stem}_{candidate_label(candidate)}"


def write_figures(polygon: Polygon, candidate: Candidate, out_dir: str | Path, stem: str,
                  fmt: str = "png", name: str | None = None) -> list[tuple[Path, str]]:
    """Draw :func:`figures` and write them as ``out_dir/<stem>_<name>.<fmt>``.

    Returns (path, description) per file, in drawing order. Creates ``out_dir`` if needed.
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

"""Figures (exactgrasp/outputs/plot/, `exactgrasp plot`): files, sizes, and pixel checks of what is drawn.

The pixel checks read the written PNG back and compare it with exact results: the share of the
2-finger rectangle covered by the GFPR colour against the region's exact area, the inscribed disc
against the GFPR, and the drawn sizes of the three balls against the exact radii.
"""

from __future__ import annotations

import io
import math
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import paper_data
from exactgrasp import make_polygon, friction_coefficients
from exactgrasp.outputs import plot
from exactgrasp.outputs.plot import geometry, style, text
from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.cli import main
from exactgrasp.core.cddlib import matrix_vertices
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.regions import affine_dimension
from exactgrasp.core.stable import tie_ranked

matplotlib = pytest.importorskip("matplotlib")
from matplotlib import image as mpimg  # noqa: E402
from matplotlib.colors import rgb_to_hsv, to_rgb  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]


def _candidate(vertices, mu, labels):
    poly = make_polygon(vertices)
    return poly, analyze_candidate(poly, friction_coefficients(mu, len(poly.edges)), labels)


def _render(fig):
    """The figure as written by write_figures (same dpi, rc settings), read back as RGB floats."""
    buf = io.BytesIO()
    with matplotlib.rc_context(style.RC):
        fig.savefig(buf, format="png", dpi=plot.DPI)
    buf.seek(0)
    return mpimg.imread(buf)[..., :3]


def _pixel_box(fig, ax, img):
    """Rows and columns of the image strictly inside the axes (PNG rows run downwards)."""
    bb = ax.get_window_extent()
    H = img.shape[0]
    return (slice(H - math.floor(bb.y1) + 2, H - math.ceil(bb.y0) - 2),
            slice(math.ceil(bb.x0) + 2, math.floor(bb.x1) - 2))


def _to_pixel(ax, img, x, y):
    X, Y = ax.transData.transform((x, y))
    return img.shape[0] - 1 - int(round(Y - 0.5)), int(round(X - 0.5))


def _hue_counts(fig, select) -> list[int]:
    """Per axes of the rendered figure, the number of pixels whose (hue, saturation, value)
    ``select`` accepts."""
    img = _render(fig)
    hsv = rgb_to_hsv(img)
    H = img.shape[0]
    counts = []
    for ax in fig.axes:
        bb = ax.get_window_extent()
        crop = hsv[H - int(bb.y1):H - int(bb.y0), int(bb.x0):int(bb.x1)]
        counts.append(int(select(crop[..., 0], crop[..., 1], crop[..., 2]).sum()))
    return counts


def _is_colour(pixels, colour):
    target = np.array([round(255 * c) for c in to_rgb(colour)])
    return (np.abs(np.rint(pixels * 255).astype(int) - target).sum(axis=-1) == 0)


# ------------------------------------------------------------------ files: the paper's object

@pytest.fixture(scope="module")
def paper_files(tmp_path_factory):
    poly, cand = _candidate(PAPER, "1/2", (1, 2, 4))
    out = tmp_path_factory.mktemp("figs")
    return out, plot.write_figures(poly, cand, out, "paper_1-2-4")


def test_paper_figures_written_with_expected_names_and_sizes(paper_files):
    out, written = paper_files
    names = [p.name for p, _ in written]
    assert names == ["paper_1-2-4_object.png", "paper_1-2-4_hyperplanes.png",
                     "paper_1-2-4_pieces.png", "paper_1-2-4_balls.png", "paper_1-2-4_cube.png"]
    expected = {"object": (1000, 560), "hyperplanes": (1000, 700), "pieces": (1700, 750),
                "balls": (1600, 540), "cube": (1200, 560)}
    for path, what in written:
        assert what
        img = mpimg.imread(path)
        name = path.stem.rsplit("_", 1)[1]
        assert (img.shape[1], img.shape[0]) == expected[name], name
        rgb = img[..., :3]
        # not blank: a good part of the image is drawn, with many distinct colours
        assert (rgb < 0.97).any(axis=-1).mean() > 0.08, name
        packed = np.rint(rgb * 255).astype(np.int64) @ np.array([65536, 256, 1])
        assert len(np.unique(packed)) > 200, name


def test_written_png_is_deterministic(tmp_path):
    poly, cand = _candidate(SQUARE, "1/3", (1, 3))
    a = plot.write_figures(poly, cand, tmp_path / "a", "sq")
    b = plot.write_figures(poly, cand, tmp_path / "b", "sq")
    for (pa, _), (pb, _) in zip(a, b):
        assert pa.read_bytes() == pb.read_bytes()


def test_svg_output(tmp_path):
    poly, cand = _candidate(SQUARE, "1/2", (1, 3))
    written = plot.write_figures(poly, cand, tmp_path, "sq", "svg")
    assert [p.name for p, _ in written] == ["sq_object.svg", "sq_region.svg"]
    a = written[1][0].read_text()
    assert a.lstrip().startswith("<?xml") and "<svg" in a
    # no date, and stable ids: a second run gives the same file
    again = plot.write_figures(poly, cand, tmp_path / "again", "sq", "svg")
    assert again[1][0].read_text() == a


def test_importing_plot_or_cli_does_not_import_matplotlib():
    code = ("import sys, exactgrasp, exactgrasp.outputs.plot, exactgrasp.cli; "
            "sys.exit(1 if 'matplotlib' in sys.modules else 0)")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


# ------------------------------------------------------------------ 2 fingers: pixel checks

def _pieces_meet_in_lower_dimension(cand) -> bool:
    """V^1_12 ∩ V^2_12 (exact, by cddlib) has dimension < 2."""
    p1, p2 = (pr.piece for pr in cand.pieces)
    rows = [c.row() for c in p1.constraints + p2.constraints]
    verts, _, _ = matrix_vertices(rows)
    return affine_dimension(sorted(set(verts))) < 2


@pytest.mark.parametrize("vertices, mu, labels, area_fraction", [
    # the unit square by hand: region area 1 - (1 - mu)^2, the rectangle has area 1
    (SQUARE, "1/3", (1, 3), 1 - (1 - Fraction(1, 3)) ** 2),
    (SQUARE, "1/2", (1, 3), 1 - (1 - Fraction(1, 2)) ** 2),
    # the paper's object, fingers on the parallel edges 2 and 4: from the exact pipeline below
    (PAPER, "1/2", (2, 4), None),
])
def test_region_figure_gfpr_colour_covers_the_region_area(vertices, mu, labels, area_fraction):
    poly, cand = _candidate(vertices, mu, labels)
    assert len(cand.pieces) == 2 and _pieces_meet_in_lower_dimension(cand)
    L1, L2 = (e.length for e in cand.edges)
    union = sum((pr.volume for pr in cand.pieces), Radical(0))  # pieces do not overlap (above)
    if area_fraction is not None:
        assert union / (L1 * L2) == area_fraction
    expected = float(union / (L1 * L2))
    fig = plot.region_figure(cand)
    img = _render(fig)
    ax = fig.axes[0]
    assert img.shape[:2] == (600, 1050)
    inner = img[_pixel_box(fig, ax, img)]
    gfpr = _is_colour(inner, plot.GFPR_COLOUR)
    white = _is_colour(inner, "white")
    drawn_over = 1 - (gfpr | white).mean()  # lines, labels, the disc
    assert drawn_over < 0.06
    # share of the rectangle not covered by lines or labels that is GFPR-coloured
    assert gfpr.sum() / (gfpr.sum() + white.sum()) == pytest.approx(expected, abs=0.012)
    assert gfpr.mean() == pytest.approx(expected, abs=0.05)


def test_region_figure_disc_lies_inside_the_gfpr_and_touches_its_boundary():
    poly, cand = _candidate(SQUARE, "1/3", (1, 3))
    st = cand.stable
    assert st.radius == sqrt(Fraction(1, 18))  # mu / sqrt(2) for mu = 1/3
    fig = plot.region_figure(cand)
    img = _render(fig)
    ax = fig.axes[0]
    cx, cy = (float(x) for x in st.ball.center_l)
    r = float(st.radius)
    white_inside = white_outside = 0
    for k in range(72):
        t = 2 * math.pi * k / 72
        for f in (0.85, 1.2):
            row, col = _to_pixel(ax, img, cx + f * r * math.cos(t), cy + f * r * math.sin(t))
            w = bool(_is_colour(img[row, col], "white"))
            if f < 1:
                white_inside += w
            else:
                white_outside += w
    assert white_inside == 0  # nothing of the disc is outside the GFPR
    assert white_outside >= 6  # it is the largest: just outside it, the GFPR ends (P_1, P_2)


# ------------------------------------------------------------------ 3 fingers: the balls

def test_balls_figure_draws_the_three_largest_balls_at_their_exact_sizes():
    poly, cand = _candidate(PAPER, "1/2", (1, 2, 4))
    ranked = tie_ranked(cand.pieces)[:3]
    assert [pr.piece.name for pr in ranked] == ["V^2_12", "V^2_14", "V^1_23"]
    counts = _hue_counts(plot.balls_figure(cand), lambda h, s, v: ((h < 0.03) | (h > 0.97))
                         & (s > 0.5) & (v > 0.1))
    assert min(counts) > 3000
    # orthographic views of the same box: drawn areas are in the ratio of the squared radii
    for c, pr in zip(counts[1:], ranked[1:]):
        assert counts[0] / c == pytest.approx(float(ranked[0].radius / pr.radius) ** 2, rel=0.03)


def test_hyperplanes_figure_sections_are_exact_and_inside_the_box():
    poly, cand = _candidate(PAPER, "1/2", (1, 2, 4))
    L = [float(e.length) for e in cand.edges]
    for h in cand.hyperplanes:
        sec = geometry.section(h)
        assert len(sec) >= 3
        for v in sec:
            assert all(-1e-12 <= x <= Li + 1e-12 for x, Li in zip(v, L))
    # P_1: l_2 + l_4 = 17/2 meets the box in a rectangle with l_2 from 5/2 to 11 ... (eq. 58)
    p1 = sorted(geometry.section(cand.hyperplanes[0]))
    assert p1 == [(0.0, 2.5, 6.0), (0.0, 8.5, 0.0), (5.0, 2.5, 6.0), (5.0, 8.5, 0.0)]


def test_figures_for_four_fingers_is_the_object_only():
    poly = make_polygon(PAPER)
    cand = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 3, 4), pieces=False)
    assert cand.graspable
    assert [name for name, _ in plot.figures(poly, cand)] == ["object"]


# ------------------------------------------------------------------ the command

def test_cli_plot_writes_and_reports_files(tmp_path, capsys):
    rc = main(["plot", str(ROOT / "examples" / "paper.json"), "--edges", "1,3",
               "--out", str(tmp_path / "o")])
    out = capsys.readouterr().out.splitlines()
    assert rc == 0
    assert out[0] == "candidate 1-3 (the chosen edges)"
    assert [line.split(":")[0] for line in out[1:]] == [
        f"wrote {tmp_path / 'o' / 'paper_1-3_object.png'}",
        f"wrote {tmp_path / 'o' / 'paper_1-3_region.png'}"]
    assert (tmp_path / "o" / "paper_1-3_region.png").stat().st_size > 10_000


def test_cli_plot_mu_option_and_best_candidate(tmp_path, capsys):
    f = tmp_path / "sq.json"
    f.write_text('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/2", "fingers": 2}')
    assert main(["plot", str(f), "--mu", "1/3", "--out", str(tmp_path), "--format", "svg"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("candidate 1-3 (the best candidate)\n")
    assert (tmp_path / "sq_1-3_region.svg").exists()


@pytest.mark.parametrize("args, message", [
    (["--format", "pdf"], "usage: argument --format"),
    (["--edges", "1,x"], "--edges"),
])
def test_cli_plot_bad_arguments(tmp_path, capsys, args, message):
    rc = main(["plot", str(ROOT / "examples" / "paper.json"), "--out", str(tmp_path)] + args)
    err = capsys.readouterr().err
    assert rc == 2 and message in err and err.count("\n") == 1


def test_cli_plot_out_is_a_file(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    rc = main(["plot", str(ROOT / "examples" / "paper.json"), "--edges", "1,3", "--out", str(f)])
    err = capsys.readouterr().err
    assert rc == 2 and "is not a directory" in err


def test_cli_plot_requires_out(capsys):
    assert main(["plot", str(ROOT / "examples" / "paper.json")]) == 2
    assert "--out" in capsys.readouterr().err


# ------------------------------------------------------------------ readable text

def _long_expression_figures(name: str, labels):
    """The figures of a shipped example whose exact values are long, built as write_figures
    builds them (same rc settings), and drawn."""
    from exactgrasp.outputs.inputs import load_problem

    prob = load_problem(ROOT / "examples" / f"{name}.json")
    cand = analyze_candidate(prob.polygon, prob.mus, labels)
    with matplotlib.rc_context(style.RC):
        figs = plot.figures(prob.polygon, cand, prob.name)
        for _, fig in figs:
            fig.canvas.draw()
    return figs


def _text_boxes(fig):
    """(Text, window extent) of the texts whose extent is known before a 3D projection: titles,
    legends, axis labels, tick labels within the view limits, 2D annotations."""
    r = fig.canvas.get_renderer()
    texts = [t for t in [fig._suptitle] if t is not None]
    texts += [t for leg in fig.legends for t in leg.get_texts()]
    for ax in fig.get_axes():
        texts.append(ax.title)
        axes = [ax.xaxis, ax.yaxis] + ([ax.zaxis] if hasattr(ax, "zaxis") else [])
        for axis in axes:
            lo, hi = sorted(axis.get_view_interval())
            texts.append(axis.label)
            texts += [t.label1 for t in axis.get_major_ticks()
                      if lo - 1e-9 <= t.get_loc() <= hi + 1e-9 and t.label1.get_visible()]
        if not hasattr(ax, "zaxis"):
            texts += ax.texts
    return [(t, t.get_window_extent(r)) for t in texts if t.get_visible() and t.get_text().strip()]


def _overlap(a, b, slack: float = 1.0) -> bool:
    return (min(a.x1, b.x1) - max(a.x0, b.x0) > slack) and (min(a.y1, b.y1) - max(a.y0, b.y0) > slack)


@pytest.fixture(scope="module", params=[("float-nearly-parallel", (1, 3, 4)),
                                        ("hexagon", (1, 3, 5))], ids=lambda p: p[0])
def long_figures(request):
    return _long_expression_figures(*request.param)


def test_long_expressions_give_short_text_inside_the_figure(long_figures):
    """Before: legends of 150-character expressions filled the figure and ran off its edges."""
    for what, fig in long_figures:
        W, H = fig.canvas.get_width_height()
        for t, bb in _text_boxes(fig):
            assert bb.width <= 0.6 * W and bb.height <= 0.3 * H, (what, t.get_text())
            assert bb.x0 >= -2 and bb.y0 >= -2 and bb.x1 <= W + 2 and bb.y1 <= H + 2, (
                what, t.get_text(), bb)


def test_titles_and_tick_labels_do_not_collide(long_figures):
    """Before: the pieces figure's panel titles overlapped, and 3D tick labels met at the
    corners ('1.8030')."""
    for what, fig in long_figures:
        r = fig.canvas.get_renderer()
        titles = [ax.title for ax in fig.get_axes() if ax.title.get_text()]
        boxes = [t.get_window_extent(r) for t in titles]
        for i in range(len(boxes)):
            for j in range(i + 1, len(boxes)):
                assert not _overlap(boxes[i], boxes[j]), (what, titles[i].get_text(),
                                                          titles[j].get_text())
        for ax in fig.get_axes():
            axes = [ax.xaxis, ax.yaxis] + ([ax.zaxis] if hasattr(ax, "zaxis") else [])
            ticks = []
            for axis in axes:
                lo, hi = sorted(axis.get_view_interval())
                ticks += [t.label1.get_window_extent(r) for t in axis.get_major_ticks()
                          if lo - 1e-9 <= t.get_loc() <= hi + 1e-9 and t.label1.get_visible()
                          and t.label1.get_text()]
            for i in range(len(ticks)):
                for j in range(i + 1, len(ticks)):
                    assert not _overlap(ticks[i], ticks[j], 0.5), (what, ax.get_title())


def test_object_figure_is_not_a_thumbnail(long_figures):
    what, fig = long_figures[0]
    assert what == "object"
    ax = fig.get_axes()[0]
    W, H = fig.canvas.get_width_height()
    bb = ax.get_window_extent()
    assert bb.width >= 0.4 * W and bb.height >= 0.6 * H
    # decimals where the exact values are long, exact ones where they fit; the input's name
    title = ax.get_title()
    assert "≈" in title and "sqrt(" not in title or len(title.splitlines()[2]) <= 60
    legend = " ".join(t.get_text() for t in fig.legends[0].get_texts())
    assert "≈" in legend


def test_input_name_heads_the_object_title():
    figs = _long_expression_figures("frictionless", (1, 3))
    title = figs[0][1].get_axes()[0].get_title()
    assert title.splitlines()[0] == "quadrilateral with a frictionless edge 2 (mu = 0)"
    poly, cand = _candidate(PAPER, "1/2", (1, 2, 4))
    assert plot.object_figure(poly, cand).get_axes()[0].get_title().startswith("Object")


def test_show_gives_decimals_for_long_values():
    assert text.show(sqrt(2) * Fraction(5, 4)) == "5*sqrt(2)/4 ≈ 1.768"
    assert text.show(Radical(7)) == "7"
    long = sqrt(10 ** 22 + 1) / 10 ** 11
    assert text.show(long, 24) == "≈ 1.000" and text.equals("r", long, 24) == "r ≈ 1.000"
    assert text.equals("r", sqrt(2), 24) == "r = sqrt(2) ≈ 1.414"


def test_piece_names_in_figures_are_the_one_spelling_as_mathtext():
    # structure.piece_name spells V^s_qr everywhere; the figures' mathtext is derived from it
    poly, cand = _candidate(PAPER, "1/2", (1, 2, 4))
    for pr in cand.pieces:
        p = pr.piece
        assert text.piece_tex(p) == f"$V^{{{p.side}}}_{{{p.q}{p.r}}}$"
        assert text.piece_tex(p) == text.tex_name(p.name)
    assert text.tex_name("V^2_1011") == "$V^{2}_{1011}$"


# ------------------------------------------------------------------ independent contact regions

def test_region_figure_square_lies_in_the_gfpr_at_its_exact_size():
    poly, cand = _candidate(SQUARE, "1/3", (1, 3))
    cube = cand.icr.cube
    assert cube.half_width == Fraction(1, 6)          # min(mu/2, 1/2), mu = 1/3
    fig = plot.region_figure(cand)
    img = _render(fig)
    ax = fig.axes[0]
    cx, cy = (float(x) for x in cube.center_l)
    w = float(cube.half_width)
    # the drawn outline is where the exact square is: its pixels' extent is the square's
    blue = _is_colour(img, plot.CUBE_COLOUR)
    bb = ax.get_window_extent()
    blue[:, math.ceil(bb.x1) + 2:] = False            # not the legend's sample line
    rows, cols = np.nonzero(blue)
    r0, c0 = _to_pixel(ax, img, cx - w, cy + w)       # top left
    r1, c1 = _to_pixel(ax, img, cx + w, cy - w)       # bottom right
    assert abs(rows.min() - r0) <= 2 and abs(rows.max() - r1) <= 2
    assert abs(cols.min() - c0) <= 2 and abs(cols.max() - c1) <= 2
    # inside the GFPR: just inside the square's outline every sampled pixel is GFPR-coloured
    # (or the disc's / the square's own lines), never the white outside of the GFPR
    for k in range(40):
        t = k / 39
        for x, y in ((cx - 0.97 * w + 1.94 * w * t, cy - 0.97 * w),
                     (cx - 0.97 * w + 1.94 * w * t, cy + 0.97 * w),
                     (cx - 0.97 * w, cy - 0.97 * w + 1.94 * w * t),
                     (cx + 0.97 * w, cy - 0.97 * w + 1.94 * w * t)):
            row, col = _to_pixel(ax, img, x, y)
            assert not _is_colour(img[row, col], "white")


def test_cube_figure_draws_the_two_cubes_at_their_exact_sizes():
    poly, cand = _candidate(PAPER, "1/2", (1, 2, 4))
    counts = _hue_counts(plot.cube_figure(cand), lambda h, s, v: (h > 0.55) & (h < 0.65)
                         & (s > 0.6))
    assert min(counts) > 2000
    # orthographic views of the same box: drawn areas are in the ratio of the squared widths
    w_piece, w_ball = cand.icr.cube.half_width, cand.ball_cube.half_width
    assert w_piece / w_ball == sqrt(3) / sqrt(2) * Fraction(1)   # 5/4 over 5*sqrt(6)/12
    assert counts[0] / counts[1] == pytest.approx(float(w_piece / w_ball) ** 2, rel=0.04)


def test_object_figure_draws_the_independent_intervals_not_plus_minus_r():
    poly, cand = _candidate(PAPER, "1/2", (1, 2, 4))
    fig = plot.object_figure(poly, cand)
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    joined = "\n".join(texts)
    assert "± r" not in joined and "may move" not in joined
    assert "lands anywhere in [1.250, 3.750]" in joined      # finger on edge 1: 5/2 ± 5/4
    assert "lands anywhere in [1.750, 4.250]" in joined      # edges 2 and 4: 3 ± 5/4
    assert "r/√3 ≈ 1.021" in joined
    img = _render(fig)
    ax = fig.axes[0]
    colour = style.FINGER_COLOURS[0]
    # edge 1 runs from (2, 7) down to (2, 2): l_1 = 7 - y; the bar covers l_1 in [5/4, 15/4]
    target = np.array(to_rgb(colour))
    def bar_at(y):
        row, col = _to_pixel(ax, img, 2.0, y)
        px = img[row, col - 4:col + 5]
        # the bar is drawn with alpha 0.75 over the white background: a tint of the colour
        tint = 0.75 * target + 0.25
        return bool((np.abs(px - tint).sum(axis=-1) < 0.08).any())
    assert bar_at(7 - 1.35) and bar_at(7 - 3.65)
    assert not bar_at(7 - 1.12) and not bar_at(7 - 3.9)

"""What the command says besides its result: no library chatter on stderr, refusals of options
that would be ignored, worker counts, plural forms, and figures that say why they are empty.

The command runs in a subprocess where what reaches the file descriptors matters (a C library
writes on fd 2 directly), in-process elsewhere.
"""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys
from pathlib import Path

import pytest

from exactgrasp import analyze, cli, load_problem
from exactgrasp.core import cddlib, regions

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
MU_TINY = EXAMPLES / "mu-1e-150.json"
BIN = Path(sys.executable).parent / "exactgrasp"
CMD = [str(BIN)] if BIN.exists() else [sys.executable, "-m", "exactgrasp"]


def run(*args, timeout=300):
    return subprocess.run(CMD + [str(a) for a in args], capture_output=True, timeout=timeout,
                          cwd=ROOT)


def run_in_process(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


# ------------------------------------------------------------------ cddlib's notes on fd 2

def test_analyze_mu_tiny_writes_nothing_on_stderr():
    # cddlib's float pre-pass cycles on the nearly parallel rows of mu = 1e-150 and said so
    r = run("analyze", MU_TINY)
    assert r.returncode == 0, r.stderr[-500:]
    assert r.stderr == b""
    rc, out, err = run_in_process("analyze", MU_TINY)
    assert (rc, err) == (0, "")
    assert r.stdout.decode() == out  # the quiet stderr takes nothing from stdout
    assert out.startswith("exactgrasp analysis: 4 vertices")


def _facets_from_vertices(rows, verts):
    """Independent of cddlib, for a full-dimensional polytope: each facet is a set of vertices
    of affine dimension dim - 1 on which a row vanishes; ``tight``: each row's zero set."""
    dim = regions.affine_dimension(verts)
    value = [[r[0] + sum(a * x for a, x in zip(r[1:], v)) for v in verts] for r in rows]
    assert all(x >= 0 for vals in value for x in vals)
    tight = {i: frozenset(k for k, x in enumerate(vals) if x == 0)
             for i, vals in enumerate(value)}
    facets = {t for t in tight.values()
              if regions.affine_dimension([verts[k] for k in t]) == dim - 1}
    return facets, tight


def test_canonical_hrep_is_silent_and_exact_where_cddlib_float_pass_cycles(monkeypatch, capfd):
    # candidate 2-3-4's GFPR (its volume, as the table prints it): cddlib's float pre-pass of
    # the exact LPs reaches its pivot limit on two of these systems; the GMP pass decides
    seen = []

    def recording(rows):
        out = cddlib.canonical_hrep(rows)
        seen.append((rows, out))
        return out

    monkeypatch.setattr(regions, "canonical_hrep", recording)
    problem = load_problem(str(MU_TINY))
    analyze(problem.polygon, problem.mus, 3, edges=[2, 3, 4], gfpr_volume=True)
    assert capfd.readouterr().err == ""
    full = []
    for rows, (_, lin, kept) in seen:
        verts, _, _ = cddlib.matrix_vertices(rows)
        if regions.affine_dimension(verts) == len(rows[0]) - 1:
            full.append((rows, lin, kept, verts))
    assert len(full) == 2
    for rows, lin, kept, verts in full:
        assert lin == set()
        facets, tight = _facets_from_vertices(rows, verts)
        # one kept row per facet, and every facet represented
        assert {tight[i] for i in kept} == facets
        assert len(kept) == len(facets)


# ------------------------------------------------------------------ figures at extreme scales

EXTREME = ["mu-1e-150", "float-huge", "float-tiny", "coords-1e9", "coords-1e-9", "paper"]


def _best(stem: str, fingers: int | None = None):
    problem = load_problem(str(EXAMPLES / f"{stem}.json"))
    res = analyze(problem.polygon, problem.mus, fingers or problem.fingers or 3)
    return problem, res.best


@pytest.mark.parametrize("fingers", [3, 2])
@pytest.mark.parametrize("stem", EXTREME)
def test_figures_draw_without_warnings_and_keep_the_legend_in(stem, fingers):
    import warnings

    from exactgrasp.outputs.plot.style import DPI, RC, mpl
    from exactgrasp.outputs.plot.writing import figures

    problem, cand = _best(stem, fingers)
    matplotlib, _, _ = mpl()
    with warnings.catch_warnings(), matplotlib.rc_context(RC):
        warnings.simplefilter("error")  # numpy's overflow, matplotlib's collapsed layout
        for what, fig in figures(problem.polygon, cand, problem.name):
            fig.savefig(io.BytesIO(), format="png", dpi=DPI)
            box = fig.bbox
            for legend in fig.legends:
                ext = legend.get_window_extent()
                assert ext.x0 >= box.x0 - 1 and ext.x1 <= box.x1 + 1, (what, ext, box)
            if what == "object":  # the axes keep a readable share of the figure
                assert fig.axes[0].get_position().width > 0.2, what


def test_html_of_mu_tiny_writes_nothing_on_stderr(tmp_path):
    r = run("html", MU_TINY, "--out", tmp_path)
    assert r.returncode == 0, r.stderr[-500:]
    assert r.stderr == b""


@pytest.mark.parametrize("command", ["plot", "html"])
def test_a_candidate_whose_faces_are_too_small_for_floats_draws_without_warnings(command,
                                                                                  tmp_path):
    """mu = 1e-150, 1-2-3: faces whose vertices coincide once converted to floats."""
    r = run(command, MU_TINY, "--edges", "1,2,3", "--out", tmp_path)
    assert r.returncode == 0, r.stderr[-500:]
    assert r.stderr == b""


def test_plot_of_mu_tiny_writes_nothing_on_stderr(tmp_path):
    r = run("plot", MU_TINY, "--out", tmp_path)
    assert r.returncode == 0, r.stderr[-500:]
    assert r.stderr == b""
    assert len(list(tmp_path.glob("*.png"))) == 5


def test_tiny_box_puts_the_power_of_ten_in_the_axis_labels():
    from exactgrasp.outputs.plot.box_views import balls_figure

    _, cand = _best("coords-1e-9")
    ax = balls_figure(cand).axes[0]
    # the box is about 3e-9 long: ticks 0 ... 3 and the power in the label, not an offset
    # text drawn over it
    assert ax.get_xlabel().endswith("(arc length, ×$10^{-9}$)")
    ax.figure.canvas.draw()
    assert ax.xaxis.get_offset_text().get_text() == ""
    ticks = [t.get_text() for t in ax.get_xticklabels() if t.get_text()]
    assert "3" in ticks and all(len(t) <= 4 for t in ticks)


def test_long_mu_is_a_decimal_in_the_object_legend():
    from exactgrasp.outputs.plot.object_view import object_figure

    problem, cand = _best("mu-1e-150")
    texts = [t.get_text() for t in object_figure(problem.polygon, cand).legends[0].get_texts()]
    assert "friction cone (mu = ≈1.000e-150)" in texts
    assert max(map(len, texts)) < 120


# ------------------------------------------------------------------ plural forms

@pytest.mark.parametrize("count, head", [(1, "1 file: 1 done"), (2, "2 files: 2 done")])
def test_corpus_counts_its_files_in_the_right_number(tmp_path, count, head):
    rc, out, err = run_in_process("corpus", "--count", count, "--seed", 3, "--fingers", "2",
                                  "--kinds", "convex", "--jobs", 1, "--out", tmp_path / "c")
    assert (rc, err) == (0, "")
    assert out.splitlines()[-1].startswith(f"{head} (0 by an earlier run), 0 failed")


@pytest.mark.parametrize("edges, word", [("1", "1 edge"), ("1,2", "2 edges")])
def test_edges_and_fingers_disagree_counts_edges_in_the_right_number(edges, word):
    rc, out, err = run_in_process("analyze", EXAMPLES / "square.json", "--edges", edges,
                                  "--fingers", "3")
    assert (rc, out) == (2, "")
    assert err.endswith(f"square.json: --edges {edges} names {word} but --fingers is 3\n")


def test_limit_of_one_digit_is_singular():
    rc, out, err = run_in_process("analyze", EXAMPLES / "paper.json", "--max-digits", "1")
    assert rc == 2
    assert "more than 1 digit" in err and "digits" not in err, err


def test_plural_helper():
    from exactgrasp.structure import plural

    assert [plural(n, "file") for n in (0, 1, 2)] == ["0 files", "1 file", "2 files"]
    assert plural(1, "vertex", "vertices") == "1 vertex"
    assert plural(3, "vertex", "vertices") == "3 vertices"


# ------------------------------------------------------------------ --detail with a table

def test_detail_with_the_table_is_refused():
    rc, out, err = run_in_process("analyze", EXAMPLES / "paper.json", "--detail", "summary")
    assert (rc, out) == (2, "")
    assert err == "exactgrasp: --detail applies to --format json\n"


def test_detail_with_json_is_honoured():
    rc, full, _ = run_in_process("analyze", EXAMPLES / "square.json", "--format", "json",
                                 "--jobs", 1)
    rc2, default, _ = run_in_process("analyze", EXAMPLES / "square.json", "--format", "json",
                                     "--jobs", 1, "--detail", "full")
    rc3, summary, _ = run_in_process("analyze", EXAMPLES / "square.json", "--format", "json",
                                     "--jobs", 1, "--detail", "summary")
    assert (rc, rc2, rc3) == (0, 0, 0)
    assert full == default and len(summary) < len(full)


def test_table_without_detail_is_unchanged():
    rc, out, err = run_in_process("analyze", EXAMPLES / "square.json", "--jobs", 1)
    assert (rc, err) == (0, "")
    assert out.startswith("exactgrasp analysis: 4 vertices")


# ------------------------------------------------------------------ worker processes

@pytest.mark.parametrize("jobs, tasks, over, expected", [
    (None, None, False, 2), (None, 100, False, 2), (1, 100, False, 1), (1000, 56, False, 2),
    (1000, 56, True, 56), (3, None, True, 3), (1000, 1, False, 1), (None, 1, False, 1)])
def test_worker_count_is_capped_at_the_cores(monkeypatch, jobs, tasks, over, expected):
    from exactgrasp.core import analysis

    monkeypatch.setattr(analysis, "default_jobs", lambda: 2)
    assert analysis.worker_count(jobs, tasks, oversubscribe=over) == expected


@pytest.mark.parametrize("extra, expected", [((), 2), (("--oversubscribe",), 20)])
def test_jobs_1000_starts_no_more_workers_than_cores(monkeypatch, extra, expected):
    from exactgrasp.core import analysis

    started = []

    def serial_pool(shared, combos, processes, take):  # records, then works in this process
        started.append(processes)
        for i, labels in enumerate(combos):
            take(i, analysis._candidate_job(labels, shared))

    monkeypatch.setattr(analysis, "default_jobs", lambda: 2)
    monkeypatch.setattr(analysis, "_run_pool", serial_pool)
    # the hexagon's 20 combinations of 3 fingers
    rc, out, err = run_in_process("analyze", EXAMPLES / "hexagon.json", "--jobs", 1000, *extra)
    assert (rc, err) == (0, "")
    assert started == [expected]


@pytest.mark.parametrize("command", ["analyze", "golden", "corpus", "compare"])
def test_help_says_jobs_are_capped(command):
    r = run(command, "--help")
    text = " ".join(r.stdout.decode().split())
    assert "(default and at most: the number of cores, unless --oversubscribe)" in text
    assert "--oversubscribe let --jobs start more worker processes than there are cores" in text


# ------------------------------------------------------------------ Fig. 9 without a piece

def _figure_texts(fig) -> list[str]:
    found = [t.get_text() for t in fig.texts]
    for sub in getattr(fig, "subfigs", []):
        found += _figure_texts(sub)
    return found


def test_pieces_figure_says_when_no_piece_is_full_dimensional():
    from exactgrasp.outputs.plot.box_views import pieces_figure

    problem = load_problem(str(EXAMPLES / "frictionless.json"))
    cand = analyze(problem.polygon, problem.mus, 3, edges=[2, 3, 4]).candidates[0]
    assert cand.graspable and not any(pr.piece.full_dimensional for pr in cand.pieces)
    texts = _figure_texts(pieces_figure(cand))
    assert "no full-dimensional piece:\nthe GFPR has no interior" in texts


def test_pieces_figure_with_pieces_has_no_such_text():
    from exactgrasp.outputs.plot.box_views import pieces_figure

    _, cand = _best("paper")
    assert not any("no full-dimensional" in t for t in _figure_texts(pieces_figure(cand)))

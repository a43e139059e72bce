"""Human tables (report.py, paper.py): readable widths, directed rounding of certified bounds,
and every fact the JSON has that a reader needs.

Widths are counted in characters (the shortening marker report.CUT is one character).
"""

from __future__ import annotations

import contextlib
import io
import json
import re
from fractions import Fraction
from pathlib import Path

import pytest

import paper_data

from exactgrasp.outputs import report
from exactgrasp.cli import main
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.outputs.report import CUT, CUT_NOTE, WIDTH, dec_directed, format_table, shorten

ROOT = Path(__file__).resolve().parent.parent


def run(*argv: str) -> str:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(list(argv))
    assert rc == 0 and err.getvalue() == "", err.getvalue()
    return out.getvalue()


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def widest(text: str) -> int:
    return max(len(line) for line in text.splitlines())


# ------------------------------------------------------------------ widths

@pytest.fixture(scope="module")
def paper_analysis_table():
    with contextlib.chdir(ROOT):
        return run("analyze", "examples/paper.json")


def test_make_demo_lines_fit_160(paper_analysis_table, tmp_path, monkeypatch):
    """`make demo`: exactgrasp paper, analyze examples/paper.json, plot ... (326 wide before)."""
    paper_report = run("paper")
    monkeypatch.chdir(tmp_path)  # the plot command of `make demo` writes to out/
    plot_lines = run("plot", str(ROOT / "examples" / "paper.json"), "--edges", "1,2,4",
                     "--out", "out")
    for text in (paper_report, paper_analysis_table, plot_lines):
        assert widest(text) <= WIDTH, [line for line in text.splitlines() if len(line) > WIDTH]
    # the paper's candidate 1-2-4 needs no shortening: its exact values are there whole
    c124 = paper_analysis_table.split("Candidate 1-2-4")[1].split("Candidate 1-3-4")[0]
    assert CUT not in c124 and CUT not in paper_report
    assert "-81/46 + 54*sqrt(2)/23" in c124
    assert "189/32 - 27*sqrt(17)/32" in paper_analysis_table  # a radius of candidate 1-2-3
    # candidate 1-2-3 has longer radii: shortened, and the note says where they are whole
    assert (CUT in paper_analysis_table) == paper_analysis_table.rstrip().endswith(CUT_NOTE)


@pytest.mark.parametrize("argv, before", [
    (("analyze", "examples/float-nearly-parallel.json", "--fingers", "3"), 3450),
    (("analyze", "examples/hexagon.json", "--fingers", "3"), 748),
])
def test_long_expressions_are_shortened_and_whole_in_json(argv, before):
    text = run(*argv)
    assert widest(text) <= WIDTH < before
    assert text.rstrip().endswith(CUT_NOTE)
    doc = json.loads(run(*argv, "--format", "json"))
    exacts = set()

    def walk(x):
        if isinstance(x, dict):
            if set(x) == {"exact", "float"}:
                exacts.add(x["exact"])
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)
    walk(doc)
    # every shortened scalar in the pieces tables is the beginning of a whole exact value
    pieces = re.compile(r"^    V\^\d_\d+ ")
    cut = [c for line in text.splitlines() if pieces.match(line)
           for c in re.split(r"  +", line.strip())[-2:] if c.endswith(CUT)]
    assert cut
    for c in cut:
        assert any(e.startswith(c[:-1]) for e in exacts), c


def test_decimal_columns_first_and_aligned():
    text = run("analyze", "examples/float-nearly-parallel.json", "--edges", "1,2,3")
    lines = text.splitlines()
    head = next(i for i, line in enumerate(lines) if line.lstrip().startswith("piece "))
    header = lines[head]
    assert header.split() == ["piece", "vertices", "radius", "~", "cube", "w", "~", "volume", "~",
                              "centre", "l", "~", "radius", "volume"]
    rows = lines[head + 1:head + 10]
    col = header.index("radius ~")
    for row in rows:
        assert re.match(r"\d+\.\d{3}  ", row[col:]), row  # the decimal radius, aligned
    exact_col = header.index("radius", col + 1)
    assert all(row[exact_col - 2:exact_col] == "  " and row[exact_col] != " " for row in rows)


def test_edges_table_has_decimals_first_and_exact_length_last():
    lines = run("analyze", "examples/paper.json", "--edges", "1,2,4").splitlines()
    header = next(line for line in lines if line.strip().startswith("edge"))
    edge3 = next(line for line in lines if line.split()[:1] == ["3"])
    assert header.split() == ["edge", "start", "~", "end", "~", "length", "~", "start", "end",
                              "length"]
    assert edge3[header.index("length ~"):].startswith("7.071")
    assert edge3[header.rindex("length"):] == "5*sqrt(2)"


def test_format_table_shortens_only_exact_columns():
    rows = [["a", "1.000", "x" * 300, "y" * 10], ["bb", "2.000", "short", "z" * 400]]
    text = format_table(["k", "~", "e1", "e2"], rows, exact=2, width=80)
    lines = text.splitlines()
    assert widest(text) <= 80
    assert lines[1].startswith("  a   1.000  xxx") and lines[1].count(CUT) == 1
    assert "short" in lines[2] and lines[2].endswith(CUT)
    assert "y" * 10 in lines[1]  # short exact values are kept whole
    # without exact columns nothing is shortened (compare.py, bench use this)
    assert "x" * 300 in format_table(["k", "~", "e1", "e2"], rows)
    assert shorten("abcdef", 6) == "abcdef" and shorten("abcdefg", 6) == "abcde" + CUT


# ------------------------------------------------------------------ directed rounding

@pytest.mark.parametrize("v, places, down, up", [
    (sqrt(2), 3, "1.414", "1.415"),
    (-sqrt(2), 3, "-1.415", "-1.414"),
    (Fraction(1, 3), 9, "0.333333333", "0.333333334"),
    (Fraction(5, 4), 3, "1.250", "1.250"),  # exact decimals are printed as they are
    (Fraction(-5, 4), 3, "-1.250", "-1.250"),
    (Fraction(7), 0, "7", "7"),
    (Fraction(99996, 10000), 3, "9.999", "10.000"),
    (Fraction(-1, 1000), 3, "-0.001", "-0.001"),
    (Fraction(1, 3 * 10 ** 9), 3, "3.333e-10", "3.334e-10"),
    (Fraction(-1, 3 * 10 ** 9), 3, "-3.334e-10", "-3.333e-10"),
    (Fraction(99999, 10 ** 13), 3, "9.999e-09", "1.000e-08"),
    (Radical(0), 3, "0.000", "0.000"),
    (5 * sqrt(2) / 4, 9, "1.767766952", "1.767766953"),
    (sqrt(2) * 10 ** 20, 3, "1.414e+20", "1.415e+20"),
])
def test_dec_directed(v, places, down, up):
    assert dec_directed(v, places, up=False) == down
    assert dec_directed(v, places, up=True) == up


def _as_fraction(text: str) -> Fraction:
    return Fraction(text)  # Fraction reads "1.414", "-3.334e-10" exactly


def test_dec_directed_brackets_exactly():
    vals = [sqrt(3) / 7, -sqrt(5) * 1000, Fraction(2, 3), sqrt(2) - Fraction(14142, 10000),
            (sqrt(2) + sqrt(3)) * Fraction(1, 10 ** 12), Fraction(10 ** 30 + 1, 3)]
    for v in vals:
        for places in (0, 3, 9):
            lo, hi = dec_directed(v, places, up=False), dec_directed(v, places, up=True)
            assert _as_fraction(lo) <= v <= _as_fraction(hi), (v, places, lo, hi)
            assert lo != hi  # none of these is a decimal of that length


def test_true_ball_bounds_printed_outwards(tmp_path):
    f = tmp_path / "tri.json"
    f.write_text('{"vertices": [[0, 0], [3, 0], [0, 4]], "mu": "3/4", "fingers": 3}')
    text = run("analyze", str(f), "--true-ball")
    doc = json.loads(run("analyze", str(f), "--true-ball", "--format", "json"))
    gb = doc["candidates"][0]["gfpr_ball"]
    lower, upper = Fraction(gb["radius_lower"]["exact"]), Fraction(gb["radius_upper"]["exact"])
    m = re.search(r"largest GFPR ball \(in no single piece\): radius in \[([\d.]+), ([\d.]+)\]",
                  text)
    assert m, text
    # before: [1.340034189, 1.340034189], the lower bound 1.34003418853 rounded up
    assert m.groups() == ("1.340034188", "1.340034189")
    assert Fraction(m.group(1)) <= lower and Fraction(m.group(2)) >= upper
    assert f"[{gb['radius_lower']['exact']}, {gb['radius_upper']['exact']}]" in text


def test_true_ball_tiny_bounds_keep_their_digits():
    # the paper's object scaled by 10^-9: 9 fixed places printed the lower bound as 0.000000001
    argv = ("analyze", "examples/float-tiny.json", "--edges", "1,2,4", "--true-ball")
    text = run(*argv)
    gb = json.loads(run(*argv, "--format", "json"))["candidates"][0]["gfpr_ball"]
    m = re.search(r"radius in \[(\S+), (\S+)\]", text)
    assert m.group(1) == "1.767766952e-09"  # the lower bound 5*sqrt(2)/4 * 10^-9, rounded down
    assert gb["radius_lower"]["exact"] == "sqrt(2)/800000000"
    assert Fraction(m.group(1)) <= sqrt(2) / 800000000
    assert Fraction(m.group(2)) >= Fraction(gb["radius_upper"]["exact"])
    assert re.fullmatch(r"\d\.\d{9}e-09", m.group(2))
    assert dec_directed(Fraction(1, 400000000), 9, up=False, scientific=True) == "2.500000000e-09"


def test_true_ball_equal_bounds():
    text = run("analyze", "examples/paper.json", "--edges", "1,2,4", "--true-ball")
    assert "largest GFPR ball (in one piece): radius in [1.767766952, 1.767766953]" in text
    assert "exact bounds: [5*sqrt(2)/4, 5*sqrt(2)/4]" in text


# ------------------------------------------------------------------ what the table says

def test_single_span_vector_says_why_there_are_no_pieces():
    text = run("analyze", "examples/frictionless.json", "--edges", "2,4")
    assert "Candidate 2-4: graspable, 1 span vector\n" in text
    assert "span vectors" not in text.split("Candidate 2-4")[1].splitlines()[0]
    assert "no pair q < r" in text and "eq. (31)" in text
    assert "Stable GFPR: none (no pieces)" in text
    assert "graspable, 2 span vectors" in run("analyze", "examples/frictionless.json",
                                              "--edges", "1,3")


def test_method_paper_shows_the_enumeration_counts():
    argv = ("analyze", "examples/paper.json", "--edges", "1,2,4", "--method", "paper")
    text = run(*argv)
    doc = json.loads(run(*argv, "--format", "json"))
    lines = text.splitlines()
    header = next(line for line in lines if line.lstrip().startswith("piece "))
    assert ["tried", "solvable", "inscribed"] == header.split()[12:15]
    assert "the paper's enumeration (eqs. 39-52)" in text
    for p in doc["candidates"][0]["pieces"]:
        if "inscribed_ball" not in p:
            continue
        name = f"V^{p['side']}_{p['q']}{p['r']}"
        row = next(line for line in lines if line.split()[:1] == [name])
        e = p["enumeration"]
        assert row.split()[8:11] == [str(e["tried"]), str(e["solvable"]), str(e["inscribed"])]
    assert "tried" not in run("analyze", "examples/paper.json", "--edges", "1,2,4")


def test_input_name_in_the_header():
    text = run("analyze", "examples/frictionless.json", "--fingers", "2")
    assert text.splitlines()[1] == "name: quadrilateral with a frictionless edge 2 (mu = 0)"
    assert "name:" not in run("analyze", "examples/paper.json", "--edges", "1,2,4")


def test_name_with_control_characters_stays_one_line(tmp_path):
    f = tmp_path / "x.json"
    f.write_text(json.dumps({"name": "a\nb" + "c" * 500, "vertices": [[0, 0], [1, 0], [0, 1]],
                             "mu": "1/2", "fingers": 2}))
    lines = run("analyze", str(f)).splitlines()
    assert lines[1].startswith("name: a\\nbccc") and len(lines[1]) <= WIDTH


def test_long_lists_are_wrapped():
    text = run("analyze", "examples/hexagon.json", "--fingers", "3")
    assert widest(text) <= WIDTH
    ranking = text[text.index("Ranking:"):].split("\n\n")[0]
    assert len(ranking.splitlines()) >= 2 and ranking.count("(") == 14  # 14 ranked candidates


def test_paper_report_keeps_exact_values_whole(paper_analysis_table):
    text = run("paper")
    assert widest(text) <= WIDTH and CUT not in text
    assert "[2*sqrt(2)/5, 0, 3*sqrt(2)/10, 0, 0, sqrt(2)/2]" in text
    row = next(line for line in text.splitlines() if line.strip().startswith("P_4 normal"))
    assert row.split()[3:10] == ["[0.506", "0.707", "0.424]", "[0.566", "0.707", "0.424]",
                                "differs"]
    assert text.rstrip().endswith("57 numbers compared, 5 differ.")
    assert report.WIDTH == 160


# ------------------------------------------------------------------ results built once

@pytest.fixture(scope="module")
def paper_frozen():
    from exactgrasp import analyze

    poly, mus = paper_data.polygon(), paper_data.mus()
    return mus, analyze(poly, mus, 3, gfpr_volume=True, true_ball=True, true_icr=True)


def test_analyze_returns_complete_frozen_results(paper_frozen):
    import dataclasses

    from exactgrasp.core import trueball
    from exactgrasp.core.volume import gfpr_volume

    mus, a = paper_frozen
    assert isinstance(a.candidates, tuple) and isinstance(a.ranking, tuple)
    for c in a.candidates:
        with pytest.raises(dataclasses.FrozenInstanceError):
            c.pieces = ()
        assert c.mus == mus
        if not c.graspable:
            assert c.hyperplanes == () and c.gfpr_volume is None and not c.gfpr_ball_searched
            continue
        assert all(isinstance(x, tuple) for x in (c.columns, c.rays, c.hyperplanes, c.pieces))
        assert c.unit_hyperplanes == tuple(h.unit_form() for h in c.hyperplanes)
        assert c.piece_count == len(c.pieces)
        assert c.gfpr_volume == gfpr_volume(c.hyperplanes)
        assert c.gfpr_ball_searched and c.gfpr_ball == trueball.candidate_true_ball(c)
        assert c.gfpr_icr is not None
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.rank_by = "icr"


def test_outputs_only_format(paper_frozen, monkeypatch):
    """The table and the JSON of an analysis compute no volume, ball or cube of their own
    (before: report.analysis_table ran volume.gfpr_volume, cli set gfpr_ball on candidates)."""
    from exactgrasp.core import icr, trueball, volume

    _, a = paper_frozen
    for mod, name in ((volume, "gfpr_volume"), (volume, "volume_s"), (trueball, "true_ball"),
                      (icr, "gfpr_cube"), (icr, "piece_cube")):
        monkeypatch.setattr(mod, name, lambda *a, **k: pytest.fail("computed while printing"))
    text = report.analysis_table(a)
    assert "GFPR (the union of the pieces, eq. 31): volume ~ 147.551 = 141649/960" in text
    assert "largest GFPR ball" in text
    doc = json.loads(report.analysis_json(a))
    assert all("gfpr_ball" in c for c in doc["candidates"] if c["graspable"])


def test_gfpr_volume_is_asked_for_and_changes_no_json():
    """analyze(gfpr_volume=True) is what the table asks for; JSON has no field for it, so the
    JSON path does not pay for it and its bytes are the same either way."""
    from exactgrasp import analyze

    poly, mus = paper_data.polygon(), paper_data.mus()
    plain, full = analyze(poly, mus, 3), analyze(poly, mus, 3, gfpr_volume=True)
    assert all(c.gfpr_volume is None for c in plain.candidates)
    assert report.analysis_json(plain) == report.analysis_json(full)
    assert "GFPR (the union" not in report.analysis_table(plain)


def test_keep_pieces_false_replaces_not_mutates():
    """analyze(keep_pieces=False) with a render: the candidates come back without their pieces
    (dataclasses.replace), their number kept in piece_count, the stable piece kept."""
    import functools

    from exactgrasp import analyze
    from exactgrasp.core.numbers import printing_is_canonical

    poly, mus = paper_data.polygon(), paper_data.mus()
    full = analyze(poly, mus, 3)
    texts = {}
    lean = analyze(poly, mus, 3, render=functools.partial(report.candidate_json),
                   sink=texts.__setitem__, keep_pieces=False)
    # once this process met an unsplit radicand, a worker's text could depend on its history:
    # then none is made there and the candidates keep their pieces (the caller renders them)
    canonical = printing_is_canonical()
    for c, f in zip(lean.candidates, full.candidates):
        assert c.pieces == (() if canonical else f.pieces)
        assert c.piece_count == len(f.pieces) and c.stable == f.stable
    assert [texts[i] for i in range(len(full.candidates))] == [
        report.candidate_json(c) if canonical else None for c in full.candidates]

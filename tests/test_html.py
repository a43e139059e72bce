"""The interactive page (exactgrasp/outputs/html.py, `exactgrasp html`), the Python side: the page's
embedded data and tables against the exact results (and against the analysis JSON, a second
route to the same numbers), the ICR cubes checked exactly in their pieces, escaping of hostile
input, deterministic bytes, and the command's errors. The page in a real browser is
tests/test_html_browser.py."""

from __future__ import annotations

import html as _html
import itertools
import json
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import strategies as sg

pytest.importorskip("plotly")

from exactgrasp.outputs import html, report  # noqa: E402
from exactgrasp.outputs.plot.geometry import facet_polygons  # noqa: E402
from exactgrasp.cli import main  # noqa: E402
from exactgrasp.errors import GraspError, InputError  # noqa: E402
from exactgrasp.core.numbers import Radical, sqrt  # noqa: E402

from html_pages import (HOSTILE, PAPER, SQUARE, candidate, embedded,  # noqa: E402
                        exact_cells, margin_point, on_hyperplane, random_points)
from exactgrasp.outputs import html_exact  # noqa: E402


@pytest.fixture(scope="module")
def paper():
    poly, c = candidate(PAPER, "1/2", (1, 2, 4))
    return poly, c, html.page(poly, c, "the paper's trapezoid")


def _floats(xs):
    return [x["float"] for x in xs]


def test_data_is_the_analysis_json(paper):
    """Every number the script uses is the float the analysis JSON writes for the same exact
    value (report.candidate_dict: `analyze --format json`)."""
    poly, c, text = paper
    d, cd = embedded(text), report.candidate_dict(c)
    assert d["edges"] == cd["edges"] == [1, 2, 4]
    assert [h["label"] for h in d["hyperplanes"]] == [h["label"] for h in cd["hyperplanes"]]
    for mine, theirs in zip(d["hyperplanes"], cd["hyperplanes"]):
        assert mine["normal"] == _floats(theirs["normal"])
        assert mine["offset"] == theirs["offset"]["float"]
    st = cd["stable"]
    assert d["stable"] == {"name": "V^2_12", "radius": st["radius"]["float"],
                           "centre": _floats(st["center"])}
    assert d["stable"]["centre"] == [2.5, 3.0, 3.0]
    full = [f"V^{p['side']}_{p['q']}{p['r']}" for p in cd["pieces"]
            if not p["empty"] and p["dimension"] == 3]
    assert [p["name"] for p in d["pieces"]] == full and len(full) == 9
    for p in d["pieces"]:  # V^1_qr: P_q^+ and P_r^-; V^2_qr: P_q^- and P_r^+ (eqs. 25-26)
        side, q, r = int(p["name"][2]), int(p["name"][4]), int(p["name"][5])
        assert (p["plus"], p["minus"]) == ((q, r) if side == 1 else (r, q))
    assert [f["length"] for f in d["fingers"]] == [5.0, 11.0, 6.0]
    assert [f["start"] for f in d["fingers"]] == [[2.0, 7.0], [2.0, 2.0], [8.0, 7.0]]
    contacts = [[f["start"][0] + f["centre"] * f["t"][0], f["start"][1] + f["centre"] * f["t"][1]]
                for f in d["fingers"]]
    assert contacts == [_floats(p) for p in st["contact_points"]]
    assert d["polygon"] == [[float(x), float(y)] for x, y in PAPER]
    first = d["exact"]["anchors"][0]  # the page opens at the stable centre, exactly
    assert (first["key"], first["exact"], first["verdict"]) == ("centre", ["5/2", "3", "3"],
                                                                 "held")


def test_icr_intervals_are_the_analysis_json(paper):
    """The ICR drawn on the edges and in the 3-D view are the analysis JSON's cubes (icr.py): the
    best piece's (no --true-icr here) and the one inside the stable ball, w = r/sqrt(n); every
    corner of each lies in its piece, checked here exactly on the H-representation."""
    poly, c, text = paper
    d, cd = embedded(text), report.candidate_dict(c)
    best, ball = cd["icr"]["best_piece"], cd["icr"]["stable_ball"]
    for mine, theirs in ((d["icr"], best), (d["ball_cube"], ball)):
        assert mine["half_width"] == theirs["half_width"]["float"]
        assert mine["centre"] == _floats(theirs["center"])
        assert mine["intervals"] == [[r["from"]["float"], r["to"]["float"]]
                                     for r in theirs["intervals"]]
    assert d["icr"]["name"] == "the largest cube of a piece (V^2_12)"
    assert d["icr"]["intervals"] == [[1.25, 3.75], [1.75, 4.25], [1.75, 4.25]]  # w = 5/4
    assert c.ball_cube.half_width * sqrt(3) == c.stable.radius
    Ls = [e.length for e in c.edges]
    for cube, piece in ((c.icr.cube, c.icr.piece), (c.ball_cube, c.stable.piece)):
        ivs = [(x - cube.half_width, x + cube.half_width) for x in cube.center_l]
        for corner in itertools.product(*ivs):
            s = [x / L for x, L in zip(corner, Ls)]
            assert all(con.slack(s) >= 0 for con in piece.constraints)


def test_tables_show_every_exact_value(paper):
    """The tables' exact cells are the analysis JSON's exact texts (report's formatting)."""
    poly, c, text = paper
    cells, cd = exact_cells(text), report.candidate_dict(c)
    for h in cd["hyperplanes"]:
        assert "[" + ", ".join(x["exact"] for x in h["normal"]) + "]" in cells
        assert h["offset"]["exact"] in cells
    for p in cd["pieces"]:
        if not p["empty"] and p["dimension"] == 3:
            assert p["inscribed_ball"]["radius"]["exact"] in cells
            assert p["volume"]["exact"] in cells
    assert "5*sqrt(2)/4" in cells and "1075/8" in cells and "(5/2, 3, 3)" in cells
    assert "(2, 9/2)" in cells and "(5, 2)" in cells and "(5, 7)" in cells
    assert "5*sqrt(6)/12" in cells and "5/4" in cells  # w of the ball's cube, of the ICR
    assert "[5/4, 15/4]" in cells and cells.count("[7/4, 17/4]") == 2  # the ICR intervals
    plain = _html.unescape(text)
    assert "GFPR (the union of the pieces, eq. 31): volume ~ 147.551 = 141649/960" in plain
    assert "empty: V^1_12" in plain and "V^1_14 (dim 0), V^2_23 (dim 0)" in plain


def test_page_is_self_contained_and_deterministic(paper):
    poly, c, text = paper
    from plotly.offline import get_plotlyjs

    assert get_plotlyjs() in text  # inlined, no <script src=...>
    rest = text.replace(get_plotlyjs(), "")
    assert "src=" not in rest and "http://" not in rest and "https://" not in rest
    assert html.page(poly, c, "the paper's trapezoid") == text
    figs = embedded(text, "figures")
    assert figs["region"] is not None and figs["sections"] == []
    kinds = [t["type"] for t in figs["region"]["data"]]
    assert kinds.count("mesh3d") >= 9 + 1 + 1 + 1  # pieces, GFPR, ball, cube (+ planes)


def test_hostile_name_is_escaped():
    poly, c = candidate(PAPER, "1/2", (1, 2, 4))
    text = html.page(poly, c, HOSTILE)
    from plotly.offline import get_plotlyjs

    rest = text.replace(get_plotlyjs(), "")
    for raw in ("<script>alert", "<img", "onerror=\"", "<b>bold", "<!--"):
        assert raw not in rest, raw
    data = rest[rest.index('id="exactgrasp-data">'):]
    assert "\u2028" not in data  # a line separator ends a JavaScript string in old engines
    assert rest.count("<script") == 4  # plotly, the data, the figures, the page's script
    assert rest.count("</script>") == 4
    assert _html.escape(HOSTILE) in rest
    assert embedded(text)["name"] == HOSTILE


def test_two_and_four_fingers():
    poly, c = candidate(SQUARE, "1/3", (1, 3))
    text = html.page(poly, c)
    d, figs = embedded(text), embedded(text, "figures")
    assert figs["region"]["layout"]["xaxis"]["title"]["text"] == "l1 (edge 1)"
    assert d["traces"]["region"]["point"] == len(figs["region"]["data"]) - 1
    assert [f["length"] for f in d["fingers"]] == [1.0, 1.0]
    r = c.stable.radius  # the square's region is |x1 - x2| <= mu: r = min(mu/sqrt(2), 1/2)
    assert r == Radical.sqrt(2) / 6 and d["stable"]["radius"] == float(r)
    poly, c = candidate(PAPER, "1/2", (1, 2, 3, 4))
    text = html.page(poly, c)
    d, figs = embedded(text), embedded(text, "figures")
    assert figs["region"] is None and len(figs["sections"]) == 6
    assert [tuple(s["pair"]) for s in d["traces"]["sections"]] == list(itertools.combinations(
        range(4), 2))
    assert html.GRID == len(figs["sections"][0]["data"][0]["x"])
    assert '<div class="scroll"><table>' in text  # its 56 pieces scroll in their own box
    # five or more fingers: the consecutive pairs only
    assert html._section_pairs(5) == [(0, 1), (1, 2), (2, 3), (3, 4)]


def test_margin_points_are_decided_exactly():
    """The points the browser test moves the sliders to: the exact pipeline's answers."""
    from exactgrasp.core.regions import in_gfpr

    poly, c = candidate(PAPER, "1/2", (1, 2, 4))
    out, inside = margin_point(c, held=False), margin_point(c, held=True)
    assert not in_gfpr(c.hyperplanes, out) and in_gfpr(c.hyperplanes, inside)
    assert in_gfpr(c.hyperplanes, c.stable.ball.center_l)


def test_not_graspable_is_an_error():
    poly, c = candidate(SQUARE, 0, (1, 2))
    assert not c.graspable
    with pytest.raises(InputError, match="not graspable"):
        html.page(poly, c)


def test_without_plotly_one_clear_error(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "plotly", None)
    monkeypatch.setitem(sys.modules, "plotly.graph_objects", None)
    poly, c = candidate(PAPER, "1/2", (1, 2, 4))
    with pytest.raises(GraspError, match=r"pip install 'exactgrasp\[html\]'"):
        html.page(poly, c)


def test_cli_writes_one_page(tmp_path, capsys):
    src = tmp_path / "in.json"
    src.write_text(json.dumps({"vertices": PAPER, "mu": "1/2", "name": HOSTILE}))
    assert main(["html", str(src), "--edges", "1,2,4", "--out", str(tmp_path / "o")]) == 0
    out = capsys.readouterr().out.splitlines()
    page = tmp_path / "o" / "in_1-2-4.html"
    assert out == ["candidate 1-2-4 (the chosen edges)",
                   f"wrote {page}: the interactive page (open it in a browser; it needs no "
                   f"network)"]
    first = page.read_bytes()
    assert main(["html", str(src), "--edges", "1,2,4", "--out", str(tmp_path / "o")]) == 0
    assert page.read_bytes() == first
    assert embedded(first.decode())["name"] == HOSTILE
    assert main(["html", str(src), "--edges", "1,2,4", "--true-icr", "--out",
                 str(tmp_path / "t")]) == 0
    d = embedded((tmp_path / "t" / "in_1-2-4.html").read_text(encoding="utf-8"))
    assert d["icr"]["name"] == "the largest cube of the whole GFPR"
    assert d["icr"]["half_width"] == 1.25  # 5/4, in V^2_12 (README: the same as the piece's)
    assert "whole GFPR (in V^2_12)" in (tmp_path / "t" / "in_1-2-4.html").read_text()
    legend = [t.get("name", "") for t in embedded((tmp_path / "t" / "in_1-2-4.html").read_text(
        encoding="utf-8"), "figures")["object"]["data"]]
    assert ("ICR (the largest cube of the whole GFPR): each finger anywhere in its interval"
            in legend)
    assert main(["html", str(src), "--fingers", "3", "--out", str(tmp_path / "b")]) == 0
    assert "candidate 2-3-4 (the best candidate)" in capsys.readouterr().out
    assert (tmp_path / "b" / "in_2-3-4.html").exists()


@pytest.mark.parametrize("args, message", [
    (["--edges", "1,2"], "not graspable"),
    (["--edges", "1,9"], "edges: 9 is not an edge label"),
])
def test_cli_bad_input(tmp_path, capsys, args, message):
    src = tmp_path / "sq.json"
    src.write_text(json.dumps({"vertices": SQUARE, "mu": 0}))
    assert main(["html", str(src), *args, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and str(src) in err


def test_cli_out_is_a_file(tmp_path, capsys):
    src = tmp_path / "p.json"
    src.write_text(json.dumps({"vertices": PAPER, "mu": "1/2"}))
    (tmp_path / "f").write_text("")
    assert main(["html", str(src), "--edges", "1,2,4", "--out", str(tmp_path / "f")]) == 2
    assert "exists and is not a directory" in capsys.readouterr().err


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_random_candidates_data_and_cube(data):
    """On random exact instances (2 and 3 fingers): the page's numbers are the analysis JSON's,
    every corner of the ICR cube lies in its piece (exact), and the tables hold every piece's
    exact radius."""
    fingers = data.draw(st.sampled_from([2, 3]))
    poly, ms, c = data.draw(sg.candidates(fingers, pieces=True, max_vertices=5))
    d, cd = html.page_data(poly, c), report.candidate_dict(c)
    for mine, theirs in zip(d["hyperplanes"], cd["hyperplanes"], strict=True):
        assert mine["normal"] == _floats(theirs["normal"])
    cells = exact_cells(html._tables(c))
    for pr in c.pieces:
        if pr.ball is not None:
            assert str(pr.radius) in cells
    if c.stable is None:
        assert d["stable"] is None and d["icr"] is None and d["ball_cube"] is None
        return
    assert d["stable"]["radius"] == cd["stable"]["radius"]["float"]
    w, centre = c.icr.cube.half_width, c.icr.cube.center_l
    assert d["icr"]["half_width"] == float(w) and d["icr"]["centre"] == [float(x) for x in centre]
    Ls = [e.length for e in c.edges]
    for corner in itertools.product(*[(x - w, x + w) for x in centre]):
        s = [x / L for x, L in zip(corner, Ls)]
        assert all(con.slack(s) >= 0 for con in c.icr.piece.constraints)


# ---------------------------------------------------------------------------- the exact verdict

def _balances(gs) -> bool:
    """Direct test on the forces: some alpha >= 0, not all 0, with sum alpha_j g_j(l) = 0 (an
    internal force of the span vectors with zero moment), by enumeration: one g_j = 0, or a
    pair g_q > 0 > g_r (alpha_q = -g_r, alpha_r = g_q)."""
    return any(g == 0 for g in gs) or any(p > 0 > q for p in gs for q in gs)


def _strictly_positive_balance(c, gs) -> bool:
    """Some balancing internal force uses every cone edge (the support of its k is all)."""
    used = set()
    pairs = any(p > 0 > q for p in gs for q in gs)
    for ray, g in zip(c.rays, gs):
        if g == 0 or pairs:
            used |= {i for i, k in enumerate(ray) if k != 0}
    return len(used) == len(c.columns)


@pytest.mark.parametrize("labels", [(1, 2, 4), (1, 2, 3)])
def test_verdict_against_the_forces(labels):
    """html_exact.verdict at random rational points (half on a P_j or a box face) and at every
    anchor: not-held exactly where no internal force in the cones has zero moment, the pieces
    those whose half-spaces hold, held exactly where every finger is inside its edge, the point
    is away from every bounding P_j and epsilon's status is force closure, which happens only
    where a balancing force uses every cone edge."""
    import random

    from exactgrasp.core.epsilon import grasp_epsilon

    poly, c = candidate(PAPER, "1/2", labels)
    pts, _ = random_points(c, random.Random(5), 80)
    pts += [a[2] for a in html_exact.anchors(c)]
    seen = set()
    for l in pts:
        v = html_exact.verdict(poly, c, l)
        gs = [h.g_l(l) for h in c.hyperplanes]
        assert (v.kind == "not-held") == (not _balances(gs))
        s = [x / e.length for x, e in zip(l, c.edges)]
        want = [pr.piece.name for pr in c.pieces if not pr.piece.empty and
                all(con.slack(s) >= 0 for con in pr.piece.constraints)]
        assert list(v.pieces) == want
        if v.kind == "not-held":
            continue
        fc = grasp_epsilon(poly, c.mus, c.labels, s).status == "force closure"
        assert fc <= _strictly_positive_balance(c, gs)
        inside = all(0 < x and x * x < e.length2 for x, e in zip(l, c.edges))
        assert (v.kind == "held") == (inside and min(gs) < 0 < max(gs) and fc)
        seen.add(v.kind)
    assert seen == {"held", "boundary"}


def test_verdict_reasons_at_the_paper_corners():
    """1-2-4: the ICR cube corner (15/4, 17/4, 17/4) lies exactly on P1, which bounds the GFPR
    there (every other g_j > 0): zero margin and epsilon = 0, never "not held"; its mirror
    corner (5/4, 7/4, 7/4) on P2 likewise; the stable centre is held with a margin."""
    poly, c = candidate(PAPER, "1/2", (1, 2, 4))
    F = Fraction
    v = html_exact.verdict(poly, c, [F(15, 4), F(17, 4), F(17, 4)])
    assert (v.kind, v.reasons, v.signs) == ("boundary", ("plane:1", "epsilon:0"), (0, 1, 1, 1))
    v = html_exact.verdict(poly, c, [F(5, 4), F(7, 4), F(7, 4)])
    assert (v.kind, v.reasons) == ("boundary", ("plane:2", "epsilon:0"))
    v = html_exact.verdict(poly, c, [F(5, 2), F(3), F(3)])
    assert (v.kind, v.reasons, v.pieces) == ("held", (), ("V^2_12", "V^2_14", "V^1_23",
                                                          "V^2_34"))
    v = html_exact.verdict(poly, c, [F(0), F(3), F(3)])  # finger 1 at a vertex of the object
    assert v.kind == "boundary" and "end:1" in v.reasons
    assert html_exact.verdict(poly, c, [F(6), F(3), F(3)]).reasons == ("box",)
    assert html_exact.verdict(poly, c, [F(5, 2), F(0), F(1, 2)]).kind == "not-held"


def test_terms_are_the_exact_numbers():
    """The page's terms [[m, "p/q"], ...] sum back to the exact number, radicands distinct and
    increasing; the anchors' exact coordinates are those of html_exact.anchors."""
    from exactgrasp.core.numbers import parse_radical

    for x in (Radical(0), Radical(Fraction(-3, 7)), 5 * sqrt(2) / 4 + Fraction(1, 3),
              sqrt(6) - sqrt(2) * sqrt(3) + sqrt(10)):
        t = html_exact.terms(x)
        back = sum((Fraction(q) * sqrt(int(m)) for m, q in t), Radical(0))
        assert back == x
        assert [int(m) for m, _ in t] == sorted({int(m) for m, _ in t})
    poly, c = candidate(PAPER, "1/2", (1, 2, 3))
    d = html_exact.exact_data(poly, c)
    for entry, (key, _, l) in zip(d["anchors"], html_exact.anchors(c)):
        assert entry["key"] == key
        assert [parse_radical(x) for x in entry["exact"]] == list(l)
        assert [sum((Fraction(q) * sqrt(int(m)) for m, q in t), Radical(0))
                for t in entry["l"]] == list(l)
    assert len(d["anchors"]) == 1 + 8 + 6 + 8 + 8


def test_points_on_hyperplanes_are_in_the_gfpr():
    """The constructed rational points on P_j lie on it exactly and are never not-held."""
    import random

    poly, c = candidate(PAPER, "1/2", (1, 2, 3))
    rng = random.Random(2)
    n = 0
    for j in range(len(c.hyperplanes)):
        l = on_hyperplane(c, j, rng)
        if l is None:
            continue
        assert c.hyperplanes[j].g_l(l) == 0
        assert html_exact.verdict(poly, c, l).kind != "not-held"
        n += 1
    assert n >= 4


def test_gfpr_is_drawn_by_its_boundary():
    """The 3-D GFPR is drawn by the exact boundary of the union (regions.gfpr_boundary), in l:
    not the facets two pieces share inside it; for 1-2-4 fewer polygons than the pieces have
    facets (tests/test_gfpr_boundary.py checks the polygons themselves)."""
    from exactgrasp.core.regions import gfpr_boundary

    poly, c = candidate(PAPER, "1/2", (1, 2, 4))
    outer = html._union_boundary_faces(c)
    exact = gfpr_boundary(c.hyperplanes)
    every = [f for pr in c.pieces if pr.piece.full_dimensional
             for f in facet_polygons(pr.piece) if f is not None]
    assert 0 < len(outer) == len(exact) < len(every)
    Ls = [float(e.length) for e in c.edges]
    for drawn, ex in zip(outer, exact):
        assert drawn == [tuple(float(x) * L for x, L in zip(v, Ls)) for v in ex]


def test_two_processes_write_the_same_bytes(tmp_path):
    """The page is the same bytes from two separate processes (each with its own coprime base
    of square roots: the exported terms do not depend on what a process met before)."""
    import subprocess
    import sys

    src = tmp_path / "p.json"
    src.write_text(json.dumps({"vertices": PAPER, "mu": "1/2"}))
    pages = []
    for k in range(2):
        out = tmp_path / f"o{k}"
        subprocess.run([sys.executable, "-m", "exactgrasp", "html", str(src), "--edges",
                        "1,2,3", "--out", str(out)], check=True, capture_output=True)
        pages.append((out / "p_1-2-3.html").read_bytes())
    assert pages[0] == pages[1]
    assert b'data-finger="3"' in pages[0]


def _shown_ticks(axis: dict) -> list[float]:
    """The tick values an axis of the page's figure labels (an array of ticks, as plotly
    draws them when tickmode is "array")."""
    assert axis["tickmode"] == "array"
    assert len(axis["ticktext"]) == len(axis["tickvals"])
    return axis["tickvals"]


@pytest.mark.parametrize("vertices, mu, labels", [(PAPER, "1/2", (1, 2, 4)),
                                                  (SQUARE, "1/3", (1, 3)),
                                                  (PAPER, "1/2", (1, 2, 3, 4))])
def test_zero_is_labelled_once_where_axes_meet(vertices, mu, labels):
    """Where two axes meet at the origin only one of them labels 0 (plotly's own ticks print
    both there, read as "00"): in the 3-D view l1 and l2 label 0, the third axis starts at its
    first tick above 0; in the rectangle and the sections the horizontal axis labels 0, the
    vertical one does not. Every tick lies on its edge, 0 <= tick <= L."""
    poly, c = candidate(vertices, mu, labels)
    figs = embedded(html.page(poly, c), "figures")
    Ls = [float(e.length) for e in c.edges]
    if len(labels) == 3:
        scene = figs["region"]["layout"]["scene"]
        axes = [(scene[a], Ls[k]) for k, a in enumerate(("xaxis", "yaxis", "zaxis"))]
        zero = [True, True, False]
    else:
        lays = [figs["region"]["layout"]] if figs["region"] else [
            f["layout"] for f in figs["sections"]]
        axes, zero = [], []
        for lay, (i, j) in zip(lays, [(0, 1)] if figs["region"] else html._section_pairs(4)):
            axes += [(lay["xaxis"], Ls[i]), (lay["yaxis"], Ls[j])]
            zero += [True, False]
    for (axis, L), z in zip(axes, zero):
        ticks = _shown_ticks(axis)
        assert (0 in ticks) == z and len(ticks) >= 2
        assert all(0 <= t <= L for t in ticks)


def test_glossary_is_one_dict_the_page_embeds(paper):
    """The page's glossary (its tooltips' text and the patterns the script wraps in <abbr>) is
    html_story.GLOSSARY, in its order; each pattern compiles, has no capturing group (the
    script finds the term by its group's index) and matches the notation as the page writes
    it, not inside a word."""
    import re

    from exactgrasp.outputs.html_story import GLOSSARY

    poly, c, text = paper
    assert embedded(text)["glossary"] == [{"term": k, **v} for k, v in GLOSSARY.items()]
    written = {"P_j^+/-": "P\u2081\u207a", "P_j": "P\u2083", "h_j": "h\u2c7c", "g_j": "g\u2082",
               "piece": "V\u00b2\u2081\u2082", "alpha weights": "\u03b1\u2081",
               "arc length": "l\u2084", "epsilon": "\u03b5", "ICR": "ICR",
               "inscribed ball": "stable ball", "Stable GFPR": "Stable GFPR"}
    for term, v in GLOSSARY.items():
        pattern = re.compile(v["forms"])
        assert pattern.groups == 0, term
        assert pattern.search(f"({written.get(term, term)})"), term
    assert not re.search(GLOSSARY["h_j"]["forms"], "with\u2081")
    assert not re.search(GLOSSARY["arc length"]["forms"], "all\u2081")

"""Exact at scale: the canonical centre by certified LP stages against the exact
enumeration on the irredundant H-representation, the integer box-cut pieces against cddlib,
identical pieces with identical centres, worker processes with byte-identical output, JSON
detail levels, progress only on a terminal, and the limits' time estimate."""

from __future__ import annotations

import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import strategies as sg
from exactgrasp.core import analysis, balls
from exactgrasp.outputs import report
from exactgrasp.cli import main
from exactgrasp.errors import LimitError
from exactgrasp.outputs.inputs import parse_problem
from exactgrasp.core.regions import (Constraint, box_constraints, make_piece, make_piece_cdd,
                                make_pieces, make_polytope)

ROOT = Path(__file__).resolve().parent.parent
EXE = [sys.executable, "-m", "exactgrasp"]
SCHEMA = json.loads((ROOT / "schemas" / "analysis-2.json").read_text())

#: the issue's example: candidate 3-5-6's stable piece V^1_23 is the whole box
SIX = {"vertices": [[3, 9], [-10, 2], [0, -7], [6, -10], [7, -8], [8, 9]], "mu": "3/4"}


def _same(a, b) -> bool:
    return a.radius == b.radius and a.center_s == b.center_s and a.center_l == b.center_l


def _check_piece(piece) -> str:
    """LP stages == enumeration on the irredundant H-rep; returns the LP method used."""
    b = balls.lp_ball(piece)
    if not piece.full_dimensional:
        assert b is None
        return "flat"
    s, r = balls.enumeration_centre(piece)
    assert b.radius == r and b.center_s == s, piece.name
    # the paper's method (all J hyperplanes for the radius) agrees as well
    assert _same(balls.paper_ball(piece)[0], b)
    return b.method


# -- the canonical centre -----------------------------------------------------------------------

def test_centre_of_the_whole_box_is_the_box_centre():
    """The issue's example: 3-5-6's V^1_23 is the box (P_2^+ and P_3^- redundant), radius 5/2;
    the centre is L_i / 2 on every edge (l_5 = L_5/2 = 8.515..., no longer 8.189 balanced
    against the redundant P_3^-)."""
    prob = parse_problem(json.dumps(SIX))
    res = analysis.analyze(prob.polygon, prob.mus, 3, edges=[3, 5, 6])
    st_ = res.candidates[0].stable
    assert st_.piece.name == "V^1_23" and st_.radius == Fraction(5, 2)
    names = [st_.piece.constraints[i].name for i in st_.piece.facets]
    assert names == ["l3>=0", "l3<=L3", "l5>=0", "l5<=L5", "l6>=0", "l6<=L6"]
    assert st_.ball.center_s == (Fraction(1, 2),) * 3
    L5 = res.candidates[0].edges[1].length
    assert st_.ball.center_l[1] == L5 / 2
    assert abs(float(st_.ball.center_l[1]) - 8.514693182963201) < 1e-12


def test_identical_pieces_identical_centres():
    """The same point set with other (redundant) defining constraints: the same centre."""
    L2 = (Fraction(25), Fraction(4), Fraction(9))
    box = box_constraints(L2)
    plain = make_polytope(box, L2)
    want = balls.lp_ball(plain)
    assert want.center_s == (Fraction(1, 2),) * 3 and want.radius == 1
    for c, c0 in [((1, 0, 0), Fraction(1, 10)), ((1, 1, -1), Fraction(2)),
                  ((0, 0, -1), Fraction(3, 2)), ((0, 1, 0), Fraction(0))]:
        c = tuple(Fraction(x) for x in c)
        nu2 = sum(ci * ci / L for ci, L in zip(c, L2))
        extra = Constraint("P9+", c, c0, nu2)
        for cons in ([extra] + box, box + [extra]):
            piece = make_polytope(cons, L2)
            assert _same(balls.lp_ball(piece), want)
            assert _same(balls.paper_ball(piece)[0], want)


def _redundant(piece, data) -> Constraint:
    """A random constraint that holds on every vertex of the piece with slack >= 0."""
    n = len(piece.lengths2)
    c = tuple(Fraction(x) for x in data.draw(st.lists(st.integers(-3, 3), min_size=n,
                                                      max_size=n)))
    worst = min(sum((ci * vi for ci, vi in zip(c, v)), Fraction(0)) for v in piece.vertices_s)
    c0 = -worst + data.draw(st.sampled_from([Fraction(0), Fraction(1, 7), Fraction(2)]))
    return Constraint("P9+", c, c0, sum((ci * ci / L for ci, L in zip(c, piece.lengths2)),
                                         Fraction(0)))


#: pieces checked by the property tests below, by kind (at least 300 in all, 2 to 5 fingers)
SEEN: dict[str, int] = {}


@settings(max_examples=110, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from([2, 3, 4]).flatmap(sg.hyperplane_pairs), st.sampled_from([1, 2]),
       st.data())
def test_lp_centre_equals_enumeration_random_hyperplanes(hh, side, data):
    """Random hyperplane pairs (generic, parallel, box-aligned: slabs, ties, degenerate
    vertices), with and without an added redundant constraint."""
    hq, hr = hh
    piece = make_piece(hq, hr, side)
    assert piece == make_piece_cdd(hq, hr, side)
    kind = _check_piece(piece)
    SEEN[kind] = SEEN.get(kind, 0) + 1
    if piece.full_dimensional and any(any(c.c) for c in piece.constraints):
        extra = _redundant(piece, data)
        if any(extra.c):
            twin = make_polytope(list(piece.constraints) + [extra], piece.lengths2, piece.key)
            assert twin.vertices_s == piece.vertices_s
            assert _same(balls.lp_ball(twin), balls.lp_ball(piece))


@pytest.mark.parametrize("fingers,convex,examples", [(2, True, 25), (2, False, 25),
                                                      (3, True, 20), (3, False, 20),
                                                      (4, None, 12), (5, None, 5)])
def test_lp_centre_equals_enumeration_random_polygons(fingers, convex, examples):
    """Pieces of candidates of random convex and non-convex polygons, 2 to 5 fingers; every
    piece's BoxCuts construction equals cddlib's."""

    @settings(max_examples=examples, deadline=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
    @given(sg.candidates(fingers, convex=convex, max_vertices=max(6, fingers + 1)), st.data())
    def check(pmc, data):
        _, _, cand = pmc
        H = cand.hyperplanes
        pieces = make_pieces(H)
        keys = list(range(len(pieces)))
        # at least three pieces an example (when it has them), so that the count below does
        # not depend on the draw
        pick = data.draw(st.lists(st.sampled_from(keys), min_size=min(3, len(keys)),
                                  max_size=4, unique=True))
        for k in pick:
            p = pieces[k]
            assert p == make_piece_cdd(H[p.q - 1], H[p.r - 1], p.side)
            kind = _check_piece(p)
            SEEN[kind] = SEEN.get(kind, 0) + 1

    check()


def test_enough_pieces_were_checked():
    """Runs after the property tests above (file order): at least 300 pieces, most through
    the certified LP (the goal is no fallback at all)."""
    total = sum(SEEN.values())
    if total == 0:
        pytest.skip("run together with the property tests of this file")
    assert total >= 300, SEEN
    assert SEEN.get("lp", 0) >= 0.9 * (total - SEEN.get("flat", 0)), SEEN


def test_no_fallback_on_the_paper_object():
    for c in analysis.analyze(*_paper(), 3).candidates:
        for pr in c.pieces:
            if pr.ball is not None:
                assert pr.ball.method == "lp" and pr.ball.stages >= 1
                assert pr.ball.solves == pr.ball.stages  # one exact basic solve per stage


def _paper():
    prob = parse_problem((ROOT / "examples" / "paper.json").read_text())
    return prob.polygon, prob.mus


# -- worker processes, detail, progress, limits ---------------------------------------------------

def test_jobs_give_byte_identical_output(capsys):
    """--jobs 2 makes each candidate's JSON in its worker (every detail level): same bytes."""
    for detail in ("summary", "pieces", "full"):
        outs = []
        for jobs in ("1", "2"):
            assert main(["analyze", str(ROOT / "examples" / "hexagon.json"), "--fingers", "3",
                         "--format", "json", "--jobs", jobs, "--oversubscribe", "--detail",
                         detail]) == 0
            outs.append(capsys.readouterr().out)
        assert outs[0] == outs[1] and len(outs[0]) > 10_000
    assert len(outs[0]) > 100_000
    prob = parse_problem((ROOT / "examples" / "hexagon.json").read_text())
    a1 = analysis.analyze(prob.polygon, prob.mus, 3, jobs=1)
    a2 = analysis.analyze(prob.polygon, prob.mus, 3, jobs=2)
    assert report.analysis_json(a1) == report.analysis_json(a2) == outs[0]


def test_jobs_with_another_thread_running_use_a_forkserver_and_give_the_same_output(capsys):
    """A process with a second thread (a dask client's event loop, say) must not fork its
    workers (a child can block on a lock the other thread held): analyze then takes the
    forkserver context, with the same results and the CLI's lifted int <-> str limit."""
    import threading

    prob = parse_problem((ROOT / "examples" / "paper.json").read_text())
    # fork while this process has one thread (earlier tests may have left dask's running,
    # then only the forkserver half below is tested)
    if threading.active_count() == 1:
        assert analysis._pool_context().get_start_method() == "fork"
    one = report.analysis_json(analysis.analyze(prob.polygon, prob.mus, 3, jobs=1))
    stop = threading.Event()
    t = threading.Thread(target=stop.wait, daemon=True)
    t.start()
    try:
        assert analysis._pool_context().get_start_method() == "forkserver"
        two = report.analysis_json(analysis.analyze(prob.polygon, prob.mus, 3, jobs=2))
        assert main(["analyze", str(ROOT / "examples" / "paper.json"), "--format", "json",
                     "--jobs", "2", "--oversubscribe"]) == 0
        cli_two = capsys.readouterr().out
    finally:
        stop.set()
        t.join()
    assert one == two == cli_two


def test_golden_and_compare_take_jobs(tmp_path, capsys):
    src = str(ROOT / "examples" / "square.json")
    compared = []
    for jobs in ("1", "2"):
        assert main(["golden", src, "--out", str(tmp_path / jobs), "--fingers", "2",
                     "--jobs", jobs]) == 0
        capsys.readouterr()
        assert main(["compare", src, "--fingers", "2", "--format", "json", "--jobs", jobs]) == 0
        compared.append(json.loads(capsys.readouterr().out))
    assert (tmp_path / "1" / "square-2f.json").read_bytes() == \
        (tmp_path / "2" / "square-2f.json").read_bytes() == \
        (ROOT / "tests" / "golden" / "square-2f.json").read_bytes()
    # the same exact analysis either way: the same errors (to the bit) and no disagreement
    assert compared[0] == compared[1]
    assert compared[0]["disagreements"] == [] and compared[0]["errors"]["radii"]["max_rel"] < 1e-12
    assert main(["analyze", src, "--fingers", "2", "--jobs", "0"]) == 2
    assert "--jobs: 0" in capsys.readouterr().err


@pytest.mark.parametrize("detail", ["summary", "pieces", "full"])
def test_detail_levels(detail, capsys):
    args = ["analyze", str(ROOT / "examples" / "paper.json"), "--fingers", "3", "--format",
            "json"]
    assert main(args + ["--detail", detail]) == 0
    doc = json.loads(capsys.readouterr().out)
    jsonschema.validate(doc, SCHEMA)
    assert doc.get("detail", "full") == detail
    c = next(c for c in doc["candidates"] if c["edges"] == [1, 2, 4])
    assert c["stable"]["radius"]["exact"] == "5*sqrt(2)/4"
    assert doc["best"]["edges"] and doc["best"]["radius"]
    if detail == "summary":
        assert "pieces" not in c
    else:
        p = next(p for p in c["pieces"] if (p["q"], p["r"], p["side"]) == (1, 2, 2))
        assert p["volume"]["exact"] == "1075/8"
        assert p["inscribed_ball"]["radius"]["exact"] == "5*sqrt(2)/4"
        assert ("vertices" in p) == (detail == "full") == ("inequalities" in p)
    if detail == "full":
        assert main(args) == 0
        assert json.loads(capsys.readouterr().out) == doc


def test_a_full_file_must_have_vertices():
    doc = json.loads(report.analysis_json(analysis.analyze(*_paper(), 3), detail="pieces"))
    del doc["detail"]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(doc, SCHEMA)


def test_no_progress_when_stderr_is_not_a_terminal():
    r = subprocess.run(EXE + ["analyze", str(ROOT / "examples" / "hexagon.json"), "--fingers",
                              "3", "--format", "json"], capture_output=True, text=True,
                       cwd=ROOT)
    assert r.returncode == 0 and r.stderr == ""


def test_progress_on_a_terminal():
    """Under a pseudo-terminal, stderr shows the candidates counter (tqdm)."""
    import os
    import pty

    pid, fd = pty.fork()
    if pid == 0:  # child: stdout to /dev/null, stderr stays the terminal
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.chdir(ROOT)
        os.execv(sys.executable, [sys.executable, "-m", "exactgrasp", "analyze",
                                  "examples/hexagon.json", "--fingers", "3", "--jobs", "1"])
    chunks = []
    while True:
        try:
            b = os.read(fd, 4096)
        except OSError:
            break
        if not b:
            break
        chunks.append(b)
    _, status = os.waitpid(pid, 0)
    text = b"".join(chunks).decode(errors="replace")
    assert os.waitstatus_to_exitcode(status) == 0
    assert "candidates" in text and "/20" in text  # C(6, 3) = 20 candidates


def test_limits_refuse_hours_and_say_how_long():
    prob = parse_problem(json.dumps({"vertices": sg_circle(16), "mu": "1/2"}))
    with pytest.raises(LimitError) as e:  # C(16, 6) = 8008 combinations
        analysis.analyze(prob.polygon, prob.mus, 6)
    msg = str(e.value)
    assert "8008 combinations" in msg and "would take about" in msg and " h " in msg
    with pytest.raises(LimitError, match=r"exceeds the limit of 6"):
        analysis.analyze(prob.polygon, prob.mus, 7)
    # below the combination limit but estimated beyond half an hour: refused too
    assert analysis.estimated_seconds(6, 400) > analysis.MAX_ESTIMATED_SECONDS
    with pytest.raises(LimitError, match="would take about"):
        analysis.analyze(prob.polygon, prob.mus, 5)  # C(16, 5) = 4368 > 500
    assert analysis.MAX_FINGERS == 6


def sg_circle(k: int):
    """k rational points on the unit circle, counter-clockwise (t = tan(theta/2) rational)."""
    import math
    pts = []
    for i in range(k):
        t = Fraction(math.tan(math.pi * (i + 0.5) / k - math.pi / 2)).limit_denominator(50)
        d = 1 + t * t
        pts.append(((1 - t * t) / d, 2 * t / d))
    pts.sort(key=lambda p: math.atan2(p[1], p[0]))
    return [[str(x), str(y)] for x, y in pts]

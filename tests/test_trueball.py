"""Tests of exactgrasp/core/trueball.py: the certified largest ball of the whole GFPR."""

from __future__ import annotations

import ast
import itertools
import json
import random
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import jsonschema
import pytest

import paper_data
from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
from exactgrasp.core.numbers import sqrt
from exactgrasp.core.regions import in_gfpr
from exactgrasp.core.ballcert import (_candidate, ball_in_piece, certify_ball, project, sqrt_lower,
                                      sqrt_upper)
from exactgrasp.core.regions import sign_regions as obstacles
from exactgrasp.core.trueball import candidate_true_ball

ROOT = Path(__file__).resolve().parent.parent
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
TRI345 = [[0, 0], [3, 0], [0, 4]]


def cand(vertices, mu, labels):
    poly = make_polygon(vertices)
    return analyze_candidate(poly, friction_coefficients(mu, len(poly.edges)), labels)


@pytest.fixture(scope="module")
def paper_balls():
    out = {}
    for labels in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)):
        c = cand(PAPER, "1/2", labels)
        out[labels] = (c, candidate_true_ball(c))
    return out


@pytest.fixture(scope="module")
def tri():
    c = cand(TRI345, "3/4", (1, 2, 3))
    return c, candidate_true_ball(c)


# ------------------------------------------------------------------ exact building blocks

def test_sqrt_bounds_bracket_and_are_tight():
    for q in (Fraction(2), Fraction(1, 3), Fraction(10 ** 20 + 1, 7), Fraction(0), Fraction(9, 4)):
        lo, hi = sqrt_lower(q), sqrt_upper(q)
        assert lo * lo <= q <= hi * hi
        assert hi - lo <= Fraction(2, 2 ** 40)
    assert sqrt_lower(Fraction(9, 4)) == sqrt_upper(Fraction(9, 4)) == Fraction(3, 2)


def test_obstacles_emptiness_is_exact():
    c = cand(PAPER, "1/2", (1, 2, 4))
    kp, km = obstacles(c.hyperplanes)
    # g_1 = g_2 - 330 (s-coordinates): C+ = {g_1 > 0, g_3 > 0, g_4 > 0} is a nonempty open set
    assert kp.nonempty and km.nonempty
    assert kp.sign == 1 and km.sign == -1
    assert kp.c0 == tuple(h.c0 for h in c.hyperplanes)
    assert km.c0 == tuple(-h.c0 for h in c.hyperplanes)


def _brute_dist2(K, L2, v):
    """Minimum over every active set whose KKT point is feasible (multipliers ignored): the
    nearest point of K is among these candidates, and each candidate is a point of K."""
    best = None
    m, n = len(K.c0), len(L2)
    if K.contains(v):
        return Fraction(0)
    for k in range(1, n + 1):
        for S in itertools.combinations(range(m), k):
            r = _candidate(K, L2, v, S)
            if r is not None and K.contains(r[0]):
                best = r[2] if best is None or r[2] < best else best
    return best


def test_projection_is_the_nearest_point(tri):
    c, _ = tri
    L2 = c.hyperplanes[0].lengths2
    kp, km = obstacles(c.hyperplanes)
    rng = random.Random(3)
    for _ in range(25):
        v = tuple(Fraction(rng.randint(-2, 14), 12) for _ in range(3))
        for K in (kp, km):
            p = project(K, L2, v)
            assert K.contains(p.point)
            assert all(u >= 0 for u in p.multipliers)
            assert p.dist2 == _brute_dist2(K, L2, v)
            # the squared distance in arc length from the point itself
            assert p.dist2 == sum(a * (x - y) ** 2 for a, x, y in zip(L2, p.point, v))


def test_certify_ball_accepts_the_piece_balls_and_rejects_larger(paper_balls):
    c, _ = paper_balls[(1, 2, 4)]
    for pr in c.pieces:
        if pr.ball is None:
            continue
        assert certify_ball(c.hyperplanes, pr.ball.center_s, pr.radius).inside
        assert ball_in_piece(pr.piece, pr.ball.center_s, pr.radius)
    pr = c.stable
    bigger = pr.radius + Fraction(1, 10 ** 6)
    assert not certify_ball(c.hyperplanes, pr.ball.center_s, bigger).inside
    assert not certify_ball(c.hyperplanes, pr.ball.center_s, Fraction(-1)).inside


# ------------------------------------------------------------------ the paper's object

def test_paper_true_ball_is_the_stable_piece_ball_exactly(paper_balls):
    for labels, (c, tb) in paper_balls.items():
        assert tb.radius_lower == tb.radius_upper == tb.best_piece_radius == c.stable.radius
        assert tb.in_single_piece and tb.source == "piece"
        assert tb.certificate.inside
    assert paper_balls[(1, 2, 4)][1].radius_upper == 5 * sqrt(2) / 4
    assert paper_balls[(1, 2, 3)][1].radius_upper == Fraction(5, 2)
    assert paper_balls[(1, 2, 4)][1].center_l == (Fraction(5, 2), 3, 3)


# ------------------------------------------------------------------ the counterexample

def test_345_triangle_holds_a_ball_larger_than_every_piece(tri):
    c, tb = tri
    best = max(float(pr.radius) for pr in c.pieces)
    assert tb.exceeds_pieces and not tb.in_single_piece and tb.piece is None
    assert tb.source == "search" and tb.certificate.inside
    assert tb.best_piece_radius == max((pr.radius for pr in c.pieces), key=float)
    assert abs(best - 1.3335982126017127) < 1e-12
    assert tb.radius_lower <= tb.radius_upper
    assert 1.340034188 < float(tb.radius_lower) and float(tb.radius_upper) < 1.3400341890
    assert not any(ball_in_piece(pr.piece, tb.center_s, tb.radius_lower) for pr in c.pieces)


def test_certified_ball_points_are_in_the_gfpr(tri):
    """Independent of the distance certificate: rational points of the ball (centre plus a
    rational direction of l-length <= radius) pass regions.in_gfpr."""
    c, tb = tri
    rng = random.Random(7)
    L = [sqrt(x).as_fraction() for x in c.hyperplanes[0].lengths2]
    centre = [Fraction(x) for x in (L[i] * tb.center_s[i] for i in range(3))]
    r = Fraction(tb.radius_lower)
    for _ in range(200):
        u = [Fraction(rng.randint(-100, 100), 100) for _ in range(3)]
        n2 = sum(x * x for x in u)
        if n2 == 0:
            continue
        # scale u to length <= 1 with a rational factor: 1 / ceil-ish(sqrt(n2))
        f = 1 / sqrt_upper(n2, 1000)
        pt = [ci + r * f * x for ci, x in zip(centre, u)]
        assert in_gfpr(c.hyperplanes, pt)


def test_upper_bound_dominates_sampled_centres(tri, paper_balls):
    """radius_upper >= the exact largest radius at every sampled centre."""
    rng = random.Random(11)
    for c, tb in [tri] + [paper_balls[(1, 3, 4)]]:
        n = len(c.edges)
        for _ in range(40):
            s = tuple(Fraction(rng.randint(1, 39), 40) for _ in range(n))
            cert = certify_ball(c.hyperplanes, s, Fraction(0))
            q = min(list(cert.box2) + [p.dist2 for p in (cert.plus, cert.minus) if p])
            assert q <= tb.radius_upper * tb.radius_upper


def test_two_fingers_true_ball_is_a_piece_ball():
    # m <= 2 for two fingers: the claim holds (proofs/balls_claim.py); the bound proves it here
    c = cand(PAPER, "1/2", (2, 4))
    tb = candidate_true_ball(c)
    assert tb is not None and tb.radius_upper == tb.radius_lower == c.stable.radius
    assert tb.in_single_piece


def test_one_span_vector_has_no_gfpr_ball():
    # frictionless fingers on opposite sides of a rectangle: one span vector, so the union (31)
    # of pieces is empty (proofs/prop12.py: Prop. 2 needs m >= 2)
    c = cand([[0, 0], [4, 0], [4, 3], [0, 3]], "0", (1, 3))
    assert c.graspable and len(c.hyperplanes) == 1
    assert candidate_true_ball(c) is None


# ------------------------------------------------------------------ the command line

def _cli(*args):
    exe = Path(sys.executable).parent / "exactgrasp"
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "exactgrasp"]
    return subprocess.run(cmd + list(args), capture_output=True, text=True, cwd=ROOT, timeout=300)


def test_cli_true_ball_json_field(tmp_path):
    r = _cli("analyze", "examples/paper.json", "--true-ball", "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    for cd in doc["candidates"]:
        if not cd["graspable"]:
            assert "gfpr_ball" not in cd
            continue
        gb = cd["gfpr_ball"]
        assert set(gb) == {"radius_lower", "radius_upper", "center", "in_single_piece"}
        assert gb["radius_lower"] == gb["radius_upper"] == cd["stable"]["radius"]
        assert gb["in_single_piece"] is True
        assert len(gb["center"]) == 3
    f = tmp_path / "tri.json"
    f.write_text('{"vertices": [[0, 0], [3, 0], [0, 4]], "mu": "3/4", "fingers": 3}')
    doc = json.loads(_cli("analyze", str(f), "--true-ball", "--format", "json").stdout)
    gb = doc["candidates"][0]["gfpr_ball"]
    assert gb["in_single_piece"] is False
    assert gb["radius_lower"]["float"] > doc["candidates"][0]["stable"]["radius"]["float"]
    jsonschema.validate(doc, json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))
    # without the option the field is absent
    doc = json.loads(_cli("analyze", str(f), "--format", "json").stdout)
    assert "gfpr_ball" not in doc["candidates"][0]


def test_cli_true_ball_table_line():
    r = _cli("analyze", "examples/paper.json", "--edges", "1,2,4", "--true-ball")
    assert r.returncode == 0, r.stderr
    # decimal bounds rounded outwards (test_report.py), then the exact ones
    assert "largest GFPR ball (in one piece): radius in [1.767766952, 1.767766953]" in r.stdout
    assert "exact bounds: [5*sqrt(2)/4, 5*sqrt(2)/4]" in r.stdout


def _float_literals(path: Path, *, module_level: bool):
    """(line, value) of the float constants of a module, at module level or inside functions
    (a unary minus counts with its operand)."""
    tree = ast.parse(path.read_text())
    top = {id(n) for stmt in tree.body if not isinstance(stmt, (ast.FunctionDef, ast.ClassDef))
           for n in ast.walk(stmt)}
    return [(n.lineno, n.value) for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, float)
            and (id(n) in top) == module_level]


def test_search_tolerances_are_named_in_one_place():
    """Every float tolerance of the true-ball search is a named constant of ballsearch.py: the
    code of ballsearch, ballcert and trueball has no float literal but 0.0 and 1.0."""
    core = ROOT / "exactgrasp" / "core"
    for name in ("ballsearch.py", "ballcert.py", "trueball.py"):
        assert {v for _, v in _float_literals(core / name, module_level=False)} <= {0.0, 1.0}
    assert not _float_literals(core / "ballcert.py", module_level=True)
    assert not _float_literals(core / "trueball.py", module_level=True)
    named = {v for _, v in _float_literals(core / "ballsearch.py", module_level=True)}
    assert named == {1e-9, 1e-12, 1e-14, 1e-15}


def test_a_true_ball_no_larger_than_the_pieces_is_the_stable_ball():
    """Where the search finds nothing larger, the true ball starts from the Stable GFPR's ball,
    chosen by the paper's rule (radius, then volume: eq. 53), not the first largest radius:
    on the paper's 1-2-3, V^2_25, V^2_26, V^2_35 and V^2_36 tie at radius 5/2 and V^2_26 has
    the largest volume, so V^2_26, not V^2_25, is the starting ball."""
    for labels in [(1, 2, 3), (1, 2, 4)]:
        c = analyze_candidate(paper_data.polygon(), paper_data.mus(), labels)
        tb = candidate_true_ball(c)
        assert tb.source == "piece" and tb.radius_lower == c.stable.radius
        assert tb.piece == c.stable.piece.key and tb.center_s == c.stable.ball.center_s
    assert c.stable.piece.name == "V^2_12"
    c = analyze_candidate(paper_data.polygon(), paper_data.mus(), (1, 2, 3))
    assert c.stable.piece.name == "V^2_26"


def test_round_up_is_the_smallest_multiple_above_at_any_size():
    """trueball._round_up (the readable upper bound): the smallest k/D >= x, exactly, also
    where a float's guess is far off (10^9) or impossible (beyond the double range)."""
    from exactgrasp.core.numbers import Radical
    from exactgrasp.core.trueball import _round_up

    D = 10 ** 12
    for x in [Fraction(1, 3), sqrt(2), Fraction(5, 2), sqrt(2) * 10 ** 9,
              sqrt(2) * Radical(10) ** 320, Fraction(0), Fraction(-7, 3)]:
        q = _round_up(x, D)
        assert q.denominator in (1,) or D % q.denominator == 0
        assert q >= x and q - Fraction(1, D) < x, x
    assert _round_up(Fraction(5, 2), D) == Fraction(5, 2)
    assert _round_up(sqrt(2), D) == Fraction(1414213562374, D)  # sqrt 2 = 1.41421356237309...

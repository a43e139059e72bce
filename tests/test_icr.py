"""Independent contact regions (icr.py): the largest cube of finger positions, exact.

Checked against: the paper's numbers worked by hand (1-2-4: the slab 7/2 <= l_2 + l_4 <= 17/2
of V^2_12 is 5 wide in l_2 + l_4, so w = 5/4), scipy's float LP on every full-dimensional
piece of 200 random instances, the exact enumeration of bases, exact GFPR membership of every
corner, and a float LP on each cube (max over the cube of min_j g_j <= 0 means it misses C+).
"""

from __future__ import annotations

import itertools
import json
import math
import random
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import jsonschema

import numpy as np
import pytest
from scipy.optimize import linprog

import paper_data
from exactgrasp import load_analysis
from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.friction import friction_coefficients
from exactgrasp.core.icr import (ball_cube, cube_corners_l, cube_in_piece, finger_intervals,
                            gfpr_cube, linf_distance, piece_cube, piece_cube_enumerated,
                            separating_directions)
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.core.polygon import make_polygon
from exactgrasp.core.regions import in_gfpr
from exactgrasp.core.regions import sign_regions as obstacles

from strategies import convex_hull

ROOT = Path(__file__).resolve().parent.parent
PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json


def cand(vertices, mu, labels, true_icr=False):
    poly = make_polygon(vertices)
    return analyze_candidate(poly, friction_coefficients(mu, len(poly.edges)), labels,
                             true_icr=true_icr)


@pytest.fixture(scope="module")
def c124():
    return cand(PAPER, "1/2", (1, 2, 4), true_icr=True)


# ------------------------------------------------------------------ the paper's object

def test_paper_124_best_piece_cube_is_five_quarters_in_V2_12(c124):
    assert c124.icr.piece.name == "V^2_12"
    cube = c124.icr.cube
    assert cube.half_width == Fraction(5, 4)
    assert cube.center_l == (Fraction(5, 2), 3, 3)
    # the slab: l_2 + l_4 runs from 7/2 to 17/2 over the piece, |(0, 1, 1)|_1 = 2
    lo = cube.center_l[1] + cube.center_l[2] - 2 * cube.half_width
    hi = cube.center_l[1] + cube.center_l[2] + 2 * cube.half_width
    assert (lo, hi) == (Fraction(7, 2), Fraction(17, 2))


def test_paper_124_stable_ball_guarantees_r_over_sqrt3_per_finger(c124):
    r = c124.stable.radius
    assert r == 5 * sqrt(2) / 4
    bc = c124.ball_cube
    assert bc.half_width == r / sqrt(3) == 5 * sqrt(6) / 12
    assert abs(float(bc.half_width) - 1.0206207261596576) < 1e-15
    assert bc.center_l == c124.stable.ball.center_l
    # every corner of the cube inside the ball is at distance r from the centre: in the ball
    for corner in cube_corners_l(bc):
        d2 = sum(((x - c) * (x - c) for x, c in zip(corner, bc.center_l)), Radical(0))
        assert d2 == r * r


def test_old_plus_minus_r_box_of_124_has_four_corners_outside(c124):
    """The old figure's claim "each finger may move in [l_i - r, l_i + r]" was false."""
    r = c124.stable.radius
    centre = c124.stable.ball.center_l
    outside = []
    for signs in itertools.product((-1, 1), repeat=3):
        corner = tuple(c + sg * r for c, sg in zip(centre, signs))
        if not in_gfpr(c124.hyperplanes, corner):
            outside.append(signs)
    assert len(outside) == 4
    assert (-1, -1, -1) in outside          # l ~ (0.732, 1.232, 1.232): every g_j of one sign
    corner = tuple(c - r for c in centre)
    vals = [h.g_l(corner) for h in c124.hyperplanes]
    assert all(v > 0 for v in vals) or all(v < 0 for v in vals)


def test_every_reported_cube_of_the_paper_has_its_corners_in_the_gfpr():
    for labels in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)):
        c = cand(PAPER, "1/2", labels, true_icr=True)
        cubes = [p.cube for p in c.pieces if p.cube is not None]
        cubes += [c.ball_cube, c.gfpr_icr.cube]
        for cube in cubes:
            for corner in cube_corners_l(cube):
                assert in_gfpr(c.hyperplanes, corner), (labels, cube)
        for p in c.pieces:
            if p.cube is not None:
                assert cube_in_piece(p.piece, p.cube.center_s, p.cube.half_width)
                bigger = p.cube.half_width + Fraction(1, 10 ** 9)
                assert not cube_in_piece(p.piece, p.cube.center_s, bigger)


def test_paper_gfpr_cube_is_the_best_piece_cube(c124):
    g = c124.gfpr_icr
    assert g.cube.half_width == g.best_piece_half_width == Fraction(5, 4)
    assert g.in_single_piece and g.piece == (1, 2, 2) and not g.exceeds_pieces
    assert g.certify(c124.hyperplanes)


def test_finger_intervals_are_exact_contact_points(c124):
    rows = finger_intervals(c124.edges, c124.icr.cube)
    assert [r["label"] for r in rows] == [1, 2, 4]
    assert [(r["from"], r["to"]) for r in rows] == [
        (Fraction(5, 4), Fraction(15, 4)), (Fraction(7, 4), Fraction(17, 4)),
        (Fraction(7, 4), Fraction(17, 4))]
    for e, r in zip(c124.edges, rows):
        for l, pt in ((r["from"], r["from_point"]), (r["to"], r["to_point"])):
            want = tuple(Radical(a) + l / e.length * d for a, d in zip(e.start, e.d))
            assert tuple(pt) == want


# ------------------------------------------------------------------ the tutorial's square

@pytest.mark.parametrize("mu", ["1/4", "1/2", "3/4", "1", "3/2", "2"])
def test_unit_square_two_opposite_fingers_cube_is_min_mu_over_2_and_one_half(mu):
    """GFPR |x1 - x2| <= mu in the unit square: the cube |x_i - c_i| <= w fits iff
    |c1 - c2| + 2w <= mu and w <= c_i <= 1 - w; best c1 = c2 = 1/2, w = min(mu/2, 1/2)."""
    c = cand([[0, 0], [1, 0], [1, 1], [0, 1]], mu, (1, 3), true_icr=True)
    w = min(Fraction(mu) / 2, Fraction(1, 2))
    assert c.icr.cube.half_width == w
    assert c.gfpr_icr.cube.half_width == w
    # both fingers at the middle of their edges (arc length 1/2 on each)
    assert c.icr.cube.center_l == (Fraction(1, 2), Fraction(1, 2))


# ------------------------------------------------------------------ random instances

def _random_polygon(rng: random.Random):
    if rng.random() < 0.5:
        while True:
            pts = {(rng.randint(-9, 9), rng.randint(-9, 9)) for _ in range(rng.randint(4, 9))}
            hull = convex_hull([tuple(map(Fraction, p)) for p in pts])
            if len(hull) >= 4:
                return [[int(x), int(y)] for x, y in hull], True
    k = rng.randint(5, 7)
    angs = sorted(rng.sample(range(0, 360, 15), k))
    verts = [[round(r * math.cos(math.radians(a))), round(r * math.sin(math.radians(a)))]
             for a, r in zip(angs, (rng.randint(3, 10) for _ in range(k)))]
    return verts, False


def _random_candidates(count: int, seed: int):
    """(candidate, convex) pairs with >= 2 span vectors: 2 to 4 fingers, convex and not."""
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        verts, convex = _random_polygon(rng)
        try:
            poly = make_polygon(verts)
        except Exception:
            continue
        fingers = 4 if len(out) % 20 == 19 else (2 if len(out) % 2 == 0 else 3)
        if fingers > len(poly.edges):
            continue
        ms = friction_coefficients(rng.choice(["1/4", "1/2", "3/4", "1"]), len(poly.edges))
        combos = list(itertools.combinations(range(1, len(poly.edges) + 1), fingers))
        rng.shuffle(combos)
        for labels in combos:
            c = analyze_candidate(poly, ms, labels, pieces=False)
            if len(c.rays) >= 2:
                out.append((analyze_candidate(poly, ms, labels), convex))
                break
    return out


def _float_cube(piece):
    """max w s.t. the cube of half-width w about l lies in the piece (scipy, arc length)."""
    L = np.sqrt([float(x) for x in piece.lengths2])
    A, b, m = [], [], []
    for j in piece.facets:
        con = piece.constraints[j]
        a = np.array([float(x) for x in con.c]) / L     # c . s = (c / L) . l
        A.append(-a)
        b.append(float(con.c0))
        m.append(np.abs(a).sum())
    n = len(L)
    res = linprog(np.r_[np.zeros(n), -1.0], A_ub=np.c_[np.array(A), np.array(m)],
                  b_ub=np.array(b), bounds=[(None, None)] * (n + 1), method="highs")
    assert res.status == 0
    return float(res.x[-1])


@pytest.fixture(scope="module")
def random_candidates():
    return _random_candidates(200, seed=20261216)


def test_piece_cubes_equal_scipy_on_200_random_instances(random_candidates):
    kinds = {(len(c.edges), convex) for c, convex in random_candidates}
    assert {2, 3, 4} == {k for k, _ in kinds} and {True, False} == {v for _, v in kinds}
    checked = 0
    for c, _ in random_candidates:
        for p in c.pieces:
            if not p.piece.full_dimensional:
                assert p.cube is None
                continue
            w = float(p.cube.half_width)
            assert w > 0
            assert abs(w - _float_cube(p.piece)) <= 1e-9 * max(1.0, w)
            checked += 1
    assert checked >= 1000


def test_piece_cubes_equal_the_exact_enumeration_of_bases(random_candidates):
    checked = 0
    for c, _ in random_candidates:
        if len(c.edges) > 3:
            continue
        for p in c.pieces:
            if p.cube is None:
                continue
            e = piece_cube_enumerated(p.piece)
            assert (e.half_width, e.center_s) == (p.cube.half_width, p.cube.center_s)
            checked += 1
        if checked > 150:
            break
    assert checked > 150


def test_ball_cube_lies_in_the_ball_and_never_beats_the_best_piece(random_candidates):
    for c, _ in random_candidates:
        if c.stable is None:
            continue
        # every corner of the reported cubes is in the GFPR (exact membership)
        for cube in (c.icr.cube, c.ball_cube):
            for corner in cube_corners_l(cube):
                assert in_gfpr(c.hyperplanes, corner)
        bc = c.ball_cube
        n = len(c.edges)
        assert bc.half_width * bc.half_width * n == c.stable.radius * c.stable.radius
        assert bc.half_width <= c.icr.cube.half_width
        assert cube_in_piece(c.stable.piece, bc.center_s, bc.half_width)


# ------------------------------------------------------------------ the whole GFPR

def _float_misses(c, cube) -> bool:
    """Independent float check that the cube misses C+ and C-: max over the cube of
    min_j (+-g_j) is <= a small tolerance (scipy LP in arc length)."""
    L = np.sqrt([float(x) for x in c.hyperplanes[0].lengths2])
    n = len(L)
    ctr = np.array([float(x) for x in cube.center_l])
    w = float(cube.half_width)
    for sign in (1, -1):
        A = np.array([[sign * float(x) / Li for x, Li in zip(h.c, L)] for h in c.hyperplanes])
        g0 = np.array([sign * float(h.c0) for h in c.hyperplanes])
        scale = np.abs(A).sum(axis=1)
        # max t s.t. A l + g0 >= t * scale, |l - ctr| <= w
        res = linprog(np.r_[np.zeros(n), -1.0], A_ub=np.c_[-A, scale], b_ub=g0,
                      bounds=[(x - w, x + w) for x in ctr] + [(None, None)], method="highs")
        assert res.status == 0
        if -res.fun > 1e-9:
            return False
    return True


def test_gfpr_cube_certified_and_maximal_on_random_instances(random_candidates):
    rng = random.Random(3)
    for c, _ in random_candidates[:30]:
        g = gfpr_cube(c.hyperplanes, c.pieces)
        if g is None:
            continue
        assert g.certify(c.hyperplanes)
        # proofs/icr_claim.py: for a grasp the largest GFPR cube is the best piece's cube
        assert g.cube.half_width == g.best_piece_half_width == c.icr.cube.half_width
        assert not g.exceeds_pieces and g.in_single_piece
        assert _float_misses(c, g.cube)
        for corner in cube_corners_l(g.cube):
            assert in_gfpr(c.hyperplanes, corner)
        if g.in_single_piece:
            p = next(p for p in c.pieces if p.piece.key == g.piece)
            assert cube_in_piece(p.piece, g.cube.center_s, g.cube.half_width)
        # the exact l_inf distances bound every cube at sampled centres: none beats w
        L2 = c.hyperplanes[0].lengths2
        Ls = [sqrt(x) for x in L2]
        dirs = [separating_directions(K, L2) if K.nonempty else None
                for K in obstacles(c.hyperplanes)]
        for _ in range(20):
            s = tuple(Fraction(rng.randint(1, 49), 50) for _ in L2)
            w = min(min(L * x, L * (1 - x)) for L, x in zip(Ls, s))
            for d in dirs:
                if d is not None:
                    dist = linf_distance(d, s)
                    w = dist if dist < w else w
            assert w <= g.cube.half_width


def test_linf_distance_matches_a_float_lp():
    c = cand(PAPER, "1/2", (1, 3, 4))
    L2 = c.hyperplanes[0].lengths2
    L = np.sqrt([float(x) for x in L2])
    rng = random.Random(5)
    for K in obstacles(c.hyperplanes):
        if not K.nonempty:
            continue
        dirs = separating_directions(K, L2)
        A = np.array([[float(x) / Li for x, Li in zip(row, L)] for row in K.c])
        b = np.array([float(x) for x in K.c0])
        for _ in range(15):
            s = tuple(Fraction(rng.randint(0, 20), 20) for _ in L2)
            v = np.array([float(x) for x in s]) * L
            n = len(L)
            # min t s.t. A x + b >= 0, |x - v| <= t
            A_ub = np.r_[np.c_[-A, np.zeros(len(b))],
                         np.c_[np.eye(n), -np.ones(n)], np.c_[-np.eye(n), -np.ones(n)]]
            b_ub = np.r_[b, v, -v]
            res = linprog(np.r_[np.zeros(n), 1.0], A_ub=A_ub, b_ub=b_ub,
                          bounds=[(None, None)] * (n + 1), method="highs")
            assert res.status == 0
            assert abs(float(linf_distance(dirs, s)) - res.fun) < 1e-9


# ------------------------------------------------------------------ output

def _cli(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "exactgrasp", *args], capture_output=True,
                          text=True, cwd=ROOT, input=stdin)


def test_cli_json_icr_fields_validate_and_load_exactly(tmp_path):
    r = _cli("analyze", "examples/paper.json", "--true-icr", "--format", "json")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    jsonschema.validate(doc, json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))
    path = tmp_path / "paper.json"
    path.write_text(r.stdout)
    loaded = load_analysis(path)
    c = next(c for c in loaded["candidates"] if c["edges"] == [1, 2, 4])
    icr = c["icr"]
    assert (icr["best_piece"]["q"], icr["best_piece"]["r"], icr["best_piece"]["side"]) == (1, 2, 2)
    assert icr["best_piece"]["half_width"] == Fraction(5, 4)
    assert icr["stable_ball"]["half_width"] == 5 * sqrt(6) / 12
    assert icr["gfpr"]["half_width"] == Fraction(5, 4)
    assert icr["gfpr"]["piece"] == {"q": 1, "r": 2, "side": 2}
    assert icr["gfpr"]["exceeds_pieces"] is False and icr["gfpr"]["in_single_piece"] is True
    assert [iv["label"] for iv in icr["best_piece"]["intervals"]] == [1, 2, 4]
    assert icr["best_piece"]["intervals"][0]["from"] == Fraction(5, 4)
    assert icr["best_piece"]["intervals"][0]["to_point"] == [2, Fraction(13, 4)]
    v212 = next(p for p in c["pieces"] if (p["q"], p["r"], p["side"]) == (1, 2, 2))
    assert v212["icr"]["half_width"] == Fraction(5, 4)
    assert all("icr" not in p for p in c["pieces"] if p["empty"] or p["dimension"] < 3)
    assert loaded["best"]["rank_by"] == "ball" and loaded["best"]["edges"] == [2, 3, 4]
    # the certificate: the separating direction for C+ keeps the cube's centre off it
    sep = icr["gfpr"]["separating"]
    assert len(sep) == 2 and all(x is None or min(x) >= 0 for x in sep)
    # without --true-icr there is no gfpr entry, everything else is the same
    plain = json.loads(_cli("analyze", "examples/paper.json", "--format", "json").stdout)
    for a, b in zip(plain["candidates"], doc["candidates"]):
        if "icr" in b and b["icr"] is not None:
            b["icr"].pop("gfpr")
        assert a == b


def test_cli_jobs_2_gives_the_same_icr_bytes():
    one = _cli("analyze", "examples/paper.json", "--true-icr", "--format", "json", "--jobs", "1")
    two = _cli("analyze", "examples/paper.json", "--true-icr", "--format", "json", "--jobs", "2",
               "--oversubscribe")
    assert one.returncode == two.returncode == 0
    assert one.stdout == two.stdout and '"gfpr"' in one.stdout


def test_cli_rank_by_icr_and_the_table_lines():
    r = _cli("analyze", "examples/paper.json", "--rank-by", "icr")
    assert r.returncode == 0, r.stderr
    assert "Best (by the largest cube): edges 2-3-4, V^1_23, w ~ 2.294 = 243/56 - 81*sqrt(2)/56" \
        in r.stdout
    assert "Ranking: 2-3-4 (2.294), 1-2-3 (1.935), 1-2-4 (1.250), 1-3-4 (0.391)" in r.stdout
    doc = json.loads(_cli("analyze", "examples/paper.json", "--rank-by", "icr", "--format",
                          "json").stdout)
    assert doc["best"]["rank_by"] == "icr" and doc["best"]["icr_half_width"]["exact"] == \
        "243/56 - 81*sqrt(2)/56"
    r = _cli("analyze", "examples/paper.json", "--edges", "1,2,4", "--true-icr")
    assert "    best piece V^2_12               1.250  (2.500, 3.000, 3.000)  5/4" in r.stdout
    assert "    in the stable ball (r/sqrt(3))  1.021  (2.500, 3.000, 3.000)  5*sqrt(6)/12" \
        in r.stdout
    assert "    whole GFPR (in V^2_12)          1.250  (2.500, 3.000, 3.000)  5/4" in r.stdout
    assert "      edge 1  [1.250, 3.750]  (2.000, 5.750)  (2.000, 3.250)  [5/4, 15/4]" in r.stdout


def test_cli_rank_by_bad_value_is_a_usage_error():
    r = _cli("analyze", "examples/paper.json", "--rank-by", "volume")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "--rank-by" in r.stderr and "volume" in r.stderr


# ------------------------------------------------------------------ the claim (proofs/icr_claim)

def test_grasp_moments_are_monotone_in_every_finger_position(random_candidates):
    """The lemma of proofs/icr_claim.py, on 200 random candidates, clockwise ones included."""
    from proofs.icr_claim import monotone

    assert all(monotone(c) for c, _ in random_candidates)
    cw = cand(list(reversed(PAPER)), "1/2", (1, 2, 3))
    assert monotone(cw) and all(ci <= 0 for h in cw.hyperplanes for ci in h.c)
    assert all(ci >= 0 for h in cand(PAPER, "1/2", (1, 2, 4)).hyperplanes for ci in h.c)


def test_without_monotone_moments_the_gfpr_cube_beats_every_piece():
    """A hyperplane arrangement no grasp gives (normals in different orthants): the exact
    GFPR cube is larger than every piece's and lies in none; checked independently."""
    from proofs.icr_claim import nongrasp

    hs, prs, g = nongrasp()
    assert g.cube.half_width == 1 and g.best_piece_half_width == Fraction(205, 222)
    # the best piece's 205/222 by scipy's LP over every full-dimensional piece (independent)
    assert abs(max(_float_cube(p.piece) for p in prs if p.cube is not None) - 205 / 222) < 1e-9
    assert g.exceeds_pieces and not g.in_single_piece and g.piece is None
    assert g.certify(hs)
    assert not any(cube_in_piece(p.piece, g.cube.center_s, g.cube.half_width)
                   for p in prs if p.cube is not None)
    for corner in cube_corners_l(g.cube):
        assert in_gfpr(hs, corner)

    class _C:
        hyperplanes = hs
    assert _float_misses(_C, g.cube)
    # a little larger and it no longer fits: the exact l_inf distances say so at its centre
    L2 = hs[0].lengths2
    dists = [linf_distance(separating_directions(K, L2), g.cube.center_s)
             for K in obstacles(hs) if K.nonempty]
    Ls = [sqrt(x) for x in L2]
    box = min(min(L * x, L * (1 - x)) for L, x in zip(Ls, g.cube.center_s))
    assert min(dists + [box]) == 1


@pytest.mark.parametrize("stem, fingers", [("float-tiny", 2), ("float-tiny", 3),
                                           ("mu-1e-150", 3)])
def test_gfpr_cube_where_the_lp_certificate_fails(stem, fingers, monkeypatch):
    """Inputs whose cddlib float LP gives no certificate, so every separation LP falls back to
    the enumeration of bases; some of those LPs have a negative optimum (no cube of half-width
    >= 0 meets their rows), which the enumeration once left out and then took the max of
    nothing (a ValueError). The answer, independently of the LPs: the largest GFPR cube lies in
    one piece (proofs/icr_claim.py), so it equals the best piece's cube, and it is certified."""
    from exactgrasp import analyze
    from exactgrasp.outputs.inputs import load_problem

    from exactgrasp.core import icr

    fallbacks = []
    enumerate_ = icr.enumeration_centre

    def counted(region, col, **kw):  # the separation LPs' fallback: these inputs must take it
        fallbacks.append(kw.get("negative"))
        return enumerate_(region, col, **kw)

    monkeypatch.setattr(icr, "enumeration_centre", counted)
    prob = load_problem(str(Path(__file__).parents[1] / "examples" / f"{stem}.json"))
    res = analyze(prob.polygon, prob.mus, fingers, true_icr=True)
    assert True in fallbacks
    checked = 0
    for c in res.candidates:
        if c.gfpr_icr is None or c.icr is None:
            continue
        g = c.gfpr_icr
        assert g.certify(c.hyperplanes)
        assert g.cube.half_width == c.icr.cube.half_width
        assert not g.exceeds_pieces and g.piece is not None
        checked += 1
    assert checked >= 1

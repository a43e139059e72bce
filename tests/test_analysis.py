"""Tests of exactgrasp.core.analysis through its public API: ``analyze``, ``Analysis.ranking`` /
``best``, the ``Candidate`` fields, ``check_work`` and ``estimated_seconds``.

* work limits: the number of combinations C(N, n) (math.comb here) against max_combinations,
  and at the default limit the CPU-time estimate, both refused before any work; explicit
  ``edges`` skip the combination limit;
* candidate order: every combination of n edges, lexicographic in the labels (itertools here),
  or the one combination given;
* ranking: recomputed here from each candidate's exact values -- by the stable ball (radius,
  then volume, then labels: section 4.3 and eq. 53 with the volume tie-break), by the best
  piece's cube (half-width, then volume, then labels) or by epsilon^2 at the stable centre
  (then the ball's rule); exact ties (the square's congruent candidates) fall to the labels;
* jobs=1 and jobs=2 give equal candidates; keep_pieces=False with a renderer drops the piece
  list but keeps the stable piece and the count;
* errors: InputError / LimitError naming what is wrong.
"""

from __future__ import annotations

import functools
import itertools
import math

import pytest

import paper_data
from exactgrasp import analyze
from exactgrasp.core.analysis import (MAX_COMBINATIONS, MAX_ESTIMATED_SECONDS, MAX_FINGERS,
                                      RANK_BY, Analysis, check_work, estimated_seconds)
from exactgrasp.core.limits import Limits
from exactgrasp.errors import InputError, LimitError
from exactgrasp.outputs.inputs import load_problem
from exactgrasp.structure import piece_name

EXAMPLES = paper_data.PATH.parent


def problem(stem):
    return load_problem(str(EXAMPLES / f"{stem}.json"))


# ------------------------------------------------------------------------------ work limits

def test_estimate_is_linear_in_combinations_and_grows_with_fingers():
    for n in range(2, 9):
        one = estimated_seconds(n, 1)
        assert one > 0 and estimated_seconds(n, 7) == pytest.approx(7 * one)
        assert estimated_seconds(n + 1, 1) > one
    # above 6 fingers each finger multiplies the work per piece by FINGER_GROWTH (no table
    # beyond 6), and the typical pieces grow too
    from exactgrasp.core.workload import FINGER_GROWTH
    assert estimated_seconds(8, 1) > FINGER_GROWTH ** 2 * estimated_seconds(6, 1)


def _first_refused_by_time(fingers):
    """The smallest number of edges whose C(N, fingers) is within the combination limit but
    whose estimate is beyond MAX_ESTIMATED_SECONDS (None if there is none)."""
    for N in range(fingers, 60):
        count = math.comb(N, fingers)
        if count > MAX_COMBINATIONS:
            return None
        if estimated_seconds(fingers, count) > MAX_ESTIMATED_SECONDS:
            return N
    return None


def test_check_work_limits():
    check_work(4, 3)  # the paper: 4 combinations
    N = max(k for k in range(2, 200) if math.comb(k, 2) <= MAX_COMBINATIONS)
    check_work(N, 2, pieces=False)
    with pytest.raises(LimitError, match=f"{math.comb(N + 1, 2)} combinations"):
        check_work(N + 1, 2)
    with pytest.raises(LimitError, match="--max-combinations"):
        check_work(5, 3, Limits(max_combinations=math.comb(5, 3) - 1))
    check_work(5, 3, Limits(max_combinations=math.comb(5, 3)))
    N6 = _first_refused_by_time(6)
    assert N6 is not None
    with pytest.raises(LimitError, match="CPU"):
        check_work(N6, 6)  # within the combination limit, beyond the time estimate
    check_work(N6 - 1, 6, Limits(max_memory=10**6))  # (the typical pieces need GBs)
    check_work(N6, 6, pieces=False)  # no pieces: no estimate
    # an explicit limit lifts the time estimate, not the memory estimate
    with pytest.raises(LimitError, match="--max-memory"):
        check_work(N6, 6, Limits(max_combinations=MAX_COMBINATIONS))
    check_work(N6, 6, Limits(max_combinations=MAX_COMBINATIONS, max_memory=10**6))


def test_analyze_applies_the_limits_before_any_work():
    prob = problem("hexagon")
    seen = []
    with pytest.raises(LimitError):
        analyze(prob.polygon, prob.mus, 3, limits=Limits(max_combinations=math.comb(6, 3) - 1),
                progress=seen.append)
    assert seen == []
    with pytest.raises(LimitError, match="max-fingers"):
        analyze(prob.polygon, prob.mus, 3, limits=Limits(max_fingers=2))
    # explicit edges are one combination: the combination limit does not apply
    one = Limits(max_combinations=1)
    with pytest.raises(LimitError, match="20 combinations"):
        analyze(prob.polygon, prob.mus, 3, limits=one)
    a = analyze(prob.polygon, prob.mus, 3, (1, 3, 5), limits=one)
    assert [c.labels for c in a.candidates] == [(1, 3, 5)]
    assert MAX_FINGERS >= 4


@pytest.mark.parametrize("kwargs, error, needle", [
    (dict(fingers=5), InputError, "fingers"),
    (dict(fingers=1), InputError, "fingers"),
    (dict(fingers=3, edges=(1, 1, 2)), InputError, "edges"),
    (dict(fingers=3, edges=(1, 2)), InputError, "edges"),
    (dict(fingers=3, edges=(1, 2, 9)), InputError, "edges"),
    (dict(fingers=3, rank_by="volume"), InputError, "rank-by"),
    (dict(fingers=3, torque_scale="-1"), InputError, "torque scale"),
])
def test_errors(kwargs, error, needle):
    with pytest.raises(error, match=needle):
        analyze(paper_data.polygon(), paper_data.mus(), **kwargs)


# ------------------------------------------------------------------------------ candidates

@pytest.mark.parametrize("stem, n", [("paper", 2), ("paper", 3), ("hexagon", 3), ("l-shape", 2)])
def test_candidates_are_every_combination_in_order(stem, n):
    prob = problem(stem)
    a = analyze(prob.polygon, prob.mus, n, pieces=False)
    N = len(prob.polygon.edges)
    assert [c.labels for c in a.candidates] == list(itertools.combinations(range(1, N + 1), n))
    assert a.fingers == n and a.mus == tuple(prob.mus) and a.polygon is prob.polygon
    for c in a.candidates:
        assert c.graspable == bool(c.rays) and len(c.hyperplanes) == len(c.rays)
        assert c.pieces == () and c.stable is None  # pieces=False


def test_the_papers_candidate_1_2_4():
    """Section 5: V^2_12 is the stable piece of 1-2-4, radius 5 sqrt(2)/4 (eq. 66)."""
    c = paper_data.candidate((1, 2, 4))
    assert c.graspable and len(c.rays) == 4  # h_11 ... h_14 (eq. 56)
    assert piece_name(c.stable.piece.key[2], *c.stable.piece.key[:2]) == "V^2_12"
    r = c.stable.radius
    assert r * r * 8 == 25 and r > 0  # (5 sqrt 2 / 4)^2 = 25/8
    # pieces are every V^side_qr with q < r, side 1 then 2
    m = len(c.rays)
    assert [p.piece.key for p in c.pieces] == [(q, r_, s) for q in range(1, m + 1)
                                              for r_ in range(q + 1, m + 1) for s in (1, 2)]


# ------------------------------------------------------------------------------ ranking

def _cmp(a, b):
    return (a > b) - (a < b)


def _ball_rule(a, b):
    return (_cmp(b.stable.radius, a.stable.radius) or _cmp(b.stable.volume, a.stable.volume)
            or _cmp(a.labels, b.labels))


def _icr_rule(a, b):
    return (_cmp(b.icr.cube.half_width, a.icr.cube.half_width)
            or _cmp(b.icr.volume, a.icr.volume) or _cmp(a.labels, b.labels))


def _epsilon_rule(a, b):
    return _cmp(b.epsilon.epsilon2, a.epsilon.epsilon2) or _ball_rule(a, b)


RULES = {"ball": _ball_rule, "icr": _icr_rule, "epsilon": _epsilon_rule}


@pytest.mark.parametrize("stem, n", [("paper", 3), ("hexagon", 2), ("parallelogram", 2),
                                     ("redundant-facets", 2), ("square", 3), ("l-shape", 3)])
def test_ranking_follows_its_rule(stem, n):
    prob = problem(stem)
    orders = {}
    for rank_by in RANK_BY:
        a = analyze(prob.polygon, prob.mus, n, rank_by=rank_by)
        have = [c for c in a.candidates if c.stable is not None]
        expected = sorted(have, key=functools.cmp_to_key(RULES[rank_by]))
        assert [c.labels for c in a.ranking] == [c.labels for c in expected]
        assert a.best is (a.ranking[0] if a.ranking else None)
        orders[rank_by] = [c.labels for c in a.ranking]
    if stem in ("hexagon", "parallelogram", "redundant-facets"):
        assert len(set(map(tuple, orders.values()))) > 1  # the rules do differ here


def test_exact_ties_fall_to_the_labels():
    """The square's four 3-edge candidates are congruent: equal radius and volume, exactly."""
    prob = problem("square")
    a = analyze(prob.polygon, prob.mus, 3)
    radii = {c.stable.radius for c in a.candidates}
    volumes = {c.stable.volume for c in a.candidates}
    assert len(radii) == 1 and len(volumes) == 1
    assert [c.labels for c in a.ranking] == [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]
    assert a.best.labels == (1, 2, 3)
    # the labels decide, not the order the candidates come in (a stable sort on radius and
    # volume alone would keep the reversed order)
    backwards = Analysis(a.polygon, a.mus, a.fingers, tuple(reversed(a.candidates)))
    assert [c.labels for c in backwards.ranking] == [c.labels for c in a.ranking]


def test_ranking_leaves_out_candidates_without_a_stable_gfpr():
    prob = problem("rectangle-mu0")  # mu = 0: one span vector at most, no pieces
    a = analyze(prob.polygon, prob.mus, 3)
    assert all(c.stable is None for c in a.candidates)
    assert a.ranking == () and a.best is None


# ------------------------------------------------------------------------------ jobs, pieces

def test_jobs_do_not_change_the_result():
    prob = problem("hexagon")
    one = analyze(prob.polygon, prob.mus, 3, jobs=1)
    two = analyze(prob.polygon, prob.mus, 3, jobs=2)
    assert [c.labels for c in one.candidates] == [c.labels for c in two.candidates]
    assert one.candidates == two.candidates
    assert [c.labels for c in one.ranking] == [c.labels for c in two.ranking]


def _render(c):
    return f"{c.labels}"


def test_keep_pieces_false_drops_the_piece_list_after_rendering():
    from exactgrasp.core.numbers import printing_is_canonical

    got = {}
    full = paper_data.analysis()
    a = analyze(paper_data.polygon(), paper_data.mus(), 3, render=_render, keep_pieces=False,
                sink=got.__setitem__)
    # once this process met an unsplit radicand (a test of numbers may feed one), a text could
    # depend on the process's history: then none is made and the candidates keep their pieces
    canonical = printing_is_canonical()
    assert got == {i: str(c.labels) if canonical else None
                   for i, c in enumerate(full.candidates)}
    for lean, c in zip(a.candidates, full.candidates):
        assert lean.pieces == (() if canonical else c.pieces)
        assert lean.piece_count == len(c.pieces) > 0
        assert lean.stable == c.stable and lean.labels == c.labels
    assert a.best.labels == full.best.labels
    kept = analyze(paper_data.polygon(), paper_data.mus(), 3, (1, 2, 4), render=_render,
                   sink=lambda i, out: None)
    assert kept.candidates[0].pieces == paper_data.candidate((1, 2, 4)).pieces


def test_progress_sees_every_candidate_in_order():
    seen = []
    a = analyze(paper_data.polygon(), paper_data.mus(), 3, pieces=False, progress=seen.append)
    assert [c.labels for c in seen] == [c.labels for c in a.candidates]

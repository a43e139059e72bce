"""The fast subset of ``python -m proofs``: each claim's check at small bounds.

``make proofs`` runs everything at the bounds stated in proofs/README.md.
"""

from __future__ import annotations

import random
import sys
from fractions import Fraction
from pathlib import Path

import pytest

ROOT = str(Path(__file__).resolve().parent.parent)
if ROOT not in sys.path:          # `proofs` is a top-level package of the repository
    sys.path.insert(0, ROOT)

from exactgrasp.core.numbers import sqrt  # noqa: E402
from proofs import MODULES, balls_claim, common, prop3, prop12  # noqa: E402


# ------------------------------------------------------------------ Propositions 1 and 2

def test_prop1_z3():
    ans, _ = prop12.z3_prop1()
    assert ans == "unsat"


@pytest.mark.parametrize("m", [2, 3, 4, 5])
def test_prop2_z3_split(m):
    fwd, back, _ = prop12.z3_prop2_split(m)
    assert (fwd, back) == ("unsat", "unsat")
    assert prop12.z3_minmax(m) == "unsat"


@pytest.mark.parametrize("m", [2, 3])
def test_prop2_z3_direct(m):
    assert prop12.z3_prop2_direct(m)[0] == "unsat"


def test_prop2_needs_alpha_nonzero():
    ans, g = prop12.z3_without_nonzero(3)
    assert ans == "sat"
    vals = [Fraction(str(x)) for x in g]
    # a counter-model: all g_j of one strict sign (outside every U_qr), balanced by alpha = 0
    assert all(v > 0 for v in vals) or all(v < 0 for v in vals)


def test_alpha_lp():
    assert common.alpha_lp([Fraction(1), Fraction(-2), Fraction(5)])
    assert common.alpha_lp([Fraction(0), Fraction(3)])
    assert not common.alpha_lp([Fraction(1), Fraction(2)])
    assert not common.alpha_lp([Fraction(-1), Fraction(-1, 3)])


def test_union_of_pieces_equals_alpha_lp_paper_and_random():
    rng = random.Random(1)
    for labels in ((1, 2, 3), (1, 2, 4)):
        c = prop12.instance_check(common.paper_candidate(labels), rng, 25)
        assert c["points"] == 25 and 0 < c["in_gfpr"] <= 25
    for _, _, cand in common.random_instances(9, 1, "nonconvex", 3):
        prop12.instance_check(cand, rng, 10)


# ------------------------------------------------------------------ Proposition 3

def test_prop3_z3():
    assert prop3.z3_subsets(3)[0] == "unsat"


def test_parallel_p1_p2_in_the_paper():
    f = prop3.parallel_facts()
    assert f["parallel"] and f["lambda"] == 1 and f["shift"] == -330
    assert f["V1_12_empty"] and f["V2_12_dim"] == 3
    assert f["V1_13_and_P2plus_equals_V1_13"] and f["V1_13_and_P2minus_dim"] == -1


# ------------------------------------------------------------------ the biggest-ball claim

def test_counterexample_is_pinned():
    ce = balls_claim.check_counterexample()
    assert ce["radius"] == Fraction(107, 80)
    assert ce["certificate"].plus.dist2 == Fraction(223729, 125000)
    assert ce["certificate"].minus.dist2 == Fraction(4618209, 2562500)
    best = ce["best_piece"]
    assert best.piece.key == (2, 5, 2)
    assert str(best.radius) == ("152675/74882 + 42875*sqrt(2)/74882 + 12875*sqrt(61)/74882"
                                " - 19375*sqrt(122)/74882")
    assert best.radius < Fraction(107, 80)
    # the ball's box distances: l_i and L_i - l_i with l = (83/50, 71/25, 67/50), L = (3, 5, 4)
    assert min(ce["certificate"].box2) == Fraction(67, 50) ** 2


def test_v212_optimal_centres_form_a_rectangle():
    v = balls_claim.v212_centres()
    assert v["dimension"] == 2
    assert v["tight_at_centre"] == ["P1-", "P2+"]
    assert len(v["tight_at_corner"]) == 5
    assert v["radius"] == 5 * sqrt(2) / 4
    assert v["canonical_centre"] == (Fraction(5, 2), 3, 3)
    c = v["counts"]
    assert (c.tried, c.solvable) == (70, 52)


def test_enumeration_radius_equals_lp_radius_on_the_paper():
    cands = [common.paper_candidate(c) for c in ((1, 2, 4), (2, 3, 4))]
    n, bad = balls_claim.radius_by_enumeration(cands)
    assert n > 0 and bad == 0


def test_classify():
    class TB:
        pass
    t = TB()
    t.radius_lower, t.radius_upper, t.best_piece_radius = Fraction(2), Fraction(3), Fraction(1)
    assert balls_claim.classify(t) == "refuted"
    t.radius_lower, t.radius_upper, t.best_piece_radius = Fraction(1), Fraction(1), Fraction(1)
    assert balls_claim.classify(t) == "holds"
    t.radius_upper = Fraction(3, 2)
    assert balls_claim.classify(t) == "open"


def test_small_search_finds_only_consistent_results():
    found = balls_claim.search([("convex", 2, 2), ("nonconvex", 3, 1)], seed=3)
    st = found["stats"]
    assert st["convex, 2 fingers"]["refuted"] == 0     # proved impossible for m = 2
    for v in st.values():
        assert v["refuted"] + v["holds"] + v["open"] == v["candidates"]


def test_main_lists_every_claim():
    assert set(MODULES) == {"prop1", "prop2", "eq31", "prop3", "parallel", "ball", "n+1", "fc",
                            "cube", "epsilon"}
    from proofs.__main__ import main
    assert main(["prop1", "prop3", "--quick"]) == 0

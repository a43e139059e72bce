"""Force closure versus the GFPR (proofs/force_closure.py): exact examples and the
theorem, checked on random points with the independent exact LP."""

from __future__ import annotations

import random
import sys
from fractions import Fraction
from pathlib import Path

ROOT = str(Path(__file__).resolve().parent.parent)
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from proofs import common  # noqa: E402
from proofs import force_closure as fc  # noqa: E402


def test_examples():
    ex = fc.examples()
    e = ex["zero finger force"]
    assert e["in_gfpr"] and not e["fc"] and e["paper_fc"]
    assert e["g_signs"] == [-1, 0, -1, -1]          # on P_2 only: k = h_2 uses k22, k42
    e = ex["cone edges only"]
    assert e["in_gfpr"] and not e["fc"] and e["paper_fc"]
    e = ex["coincident contacts"]
    assert e["in_gfpr"] and not e["fc"] and not e["paper_fc"]
    assert e["point"] == (13, 2)
    e = ex["interior, not force closure"]
    assert e["interior"] and e["in_gfpr"] and e["full_dim"]
    assert not e["fc"] and e["paper_fc"]
    assert (e["m"], e["used"], e["columns"]) == (2, 3, 6)
    assert e["g"] == [Fraction(-9), Fraction(3, 2)]
    assert ex["paper stable centre"]["fc"]


def test_force_closure_lp_on_known_points():
    c = common.paper_candidate((1, 2, 4))
    mus = c.mus
    # the stable centre l = (5/2, 3, 3) is force closure; a box corner far outside is not
    assert fc.force_closure(c.edges, mus, (Fraction(1, 2), Fraction(3, 11), Fraction(1, 2)))
    assert not fc.force_closure(c.edges, mus, (Fraction(1), Fraction(1), Fraction(1)))


def test_step_interior_points_are_never_force_closure():
    st = fc.step_candidate()
    mus = st.mus
    rng = random.Random(2)
    interior = 0
    for _ in range(60):
        s = tuple(Fraction(rng.randint(1, 29), 30) for _ in range(3))
        g = [h.g_s(s) for h in st.hyperplanes]
        if min(g) < 0 < max(g):
            interior += 1
            assert any(pr.piece.contains_s(s) for pr in st.pieces)
            assert not fc.force_closure(st.edges, mus, s)
            assert fc.paper_force_closure(st.edges, mus, s)
    assert interior > 5


def test_interior_points_of_the_paper_gfpr_are_force_closure():
    rng = random.Random(4)
    for labels in ((1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)):
        c = common.paper_candidate(labels)
        mus = c.mus
        assert len(fc._used_columns(c, range(len(c.rays)))) == len(c.columns)
        hits = 0
        for _ in range(25):
            s = tuple(Fraction(rng.randint(1, 19), 20) for _ in range(3))
            g = [h.g_s(s) for h in c.hyperplanes]
            if min(g) < 0 < max(g):
                hits += 1
                assert fc.force_closure(c.edges, mus, s)
        assert hits > 0


def test_theorem_on_random_points():
    cands = [common.paper_candidate((1, 2, 4)), fc.step_candidate()]
    cands += [c for _, _, c in common.random_instances(12, 2, "nonconvex", 3)]
    cands += [c for _, _, c in common.random_instances(13, 2, "convex", 2)]
    st = fc.check_random(cands, random.Random(6), 12)
    assert st["points"] == 12 * len(cands)
    assert st["interior_fc"] == st["interior"]
    assert st["interior_unused_fc"] == 0
    assert st["gfpr_not_fc"] > 0

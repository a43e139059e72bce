"""Schema exactgrasp.analysis/2: the fields a third-party reader asked for,
checked against what they repeat (edges, names, dimensions, radii), and version 1 still read.

* a graspable candidate whose piece list is empty has "pieces": [] and "stable": null;
* pieces say full_dimensional, equal to dimension == n and to having an inscribed ball;
* candidates repeat L_i in their own coordinate order; box sides name their coordinate;
* stable.ties / best.ties are the near-ties recomputed here from the pieces' exact radii;
* load_analysis reads version 1, and upgrade() gives a version-1 file the version-2 fields: the
  same document as the version-2 file, apart from the ties version 1 never recorded.
"""

from __future__ import annotations

import json
import re
from fractions import Fraction
from pathlib import Path

import jsonschema
import pytest

from exactgrasp.outputs import report, schema
from exactgrasp import load_analysis

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"
DATA = ROOT / "tests" / "data"
V1 = jsonschema.Draft202012Validator(json.loads((ROOT / "schemas" / "analysis-1.json").read_text()))
V2 = jsonschema.Draft202012Validator(json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))


def _graspable(doc):
    return [c for c in doc["candidates"] if c["graspable"]]


def test_single_span_vector_candidates_have_empty_pieces_and_null_stable():
    doc = load_analysis(GOLDEN / "rectangle-mu0-3f.json")
    cands = _graspable(doc)
    assert cands and all(len(c["span_vectors"]) == 1 for c in cands)
    for c in cands:
        assert c["pieces"] == [] and c["stable"] is None
    assert doc["best"] is None


@pytest.mark.parametrize("name", ["paper-3f.json", "frictionless-3f.json", "square-4f.json"])
def test_explicit_fields_agree_with_what_they_repeat(name):
    doc = load_analysis(GOLDEN / name)
    length = {e["label"]: e["length"] for e in doc["edges"]}
    n = doc["input"]["fingers"]
    boxes = 0
    for c in _graspable(doc):
        assert c["lengths"] == [length[e] for e in c["edges"]]
        for p in c["pieces"]:
            full = not p["empty"] and p["dimension"] == n
            assert p["full_dimensional"] is full
            assert ("inscribed_ball" in p) is full
            for h in p.get("inequalities", []) + p.get("equalities", []):
                m = re.fullmatch(r"l([0-9]+)(>=0|<=L\1)", h["name"])
                if m is None:
                    assert re.fullmatch(r"P[0-9]+[+-]", h["name"]) and h["coordinate"] is None
                    continue
                boxes += 1
                k = h["coordinate"]
                assert c["edges"][k - 1] == int(m.group(1))
                # a box side bounds its coordinate only; its normal is +-1/L_k, not unit
                assert [i for i, x in enumerate(h["normal"], 1) if x != 0] == [k]
                assert abs(h["normal"][k - 1]) == 1 / c["lengths"][k - 1]
    assert boxes > 0


def test_paper_candidate_1_2_4_coordinate_3_is_edge_4():
    doc = load_analysis(GOLDEN / "paper-3f.json")
    c = next(c for c in doc["candidates"] if c["edges"] == [1, 2, 4])
    names = {(h["name"], h["coordinate"]) for p in c["pieces"] for h in p.get("inequalities", [])}
    assert ("l4<=L4", 3) in names and ("l4>=0", 3) in names and ("l1>=0", 1) in names


def _recomputed_ties(c):
    s = c["stable"]
    full = [p for p in c["pieces"] if p["full_dimensional"]]
    out = []
    for p in full:
        if (p["q"], p["r"], p["side"]) == (s["q"], s["r"], s["side"]):
            continue
        gap = s["radius"] - p["inscribed_ball"]["radius"]
        assert gap >= 0  # the stable piece has the largest radius
        if gap <= report.NEAR_TIE * s["radius"]:
            out.append(((p["q"], p["r"], p["side"]), gap))
    return sorted(out, key=lambda t: t[0])


@pytest.mark.parametrize("name", ["paper-3f.json", "hexagon-3f.json", "square-3f.json",
                                  "redundant-facets-3f.json"])
def test_recorded_ties_are_the_near_ties_of_the_pieces(name):
    doc = load_analysis(GOLDEN / name)
    for c in _graspable(doc):
        if c["stable"] is None:
            continue
        rec = sorted((((t["q"], t["r"], t["side"]), t["radius_gap"]) for t in c["stable"]["ties"]),
                     key=lambda t: t[0])
        assert rec == _recomputed_ties(c)
    if name == "paper-3f.json":
        c = next(c for c in doc["candidates"] if c["edges"] == [1, 2, 3])
        # four pieces tie exactly at 5/2 (README); the volume decided V^2_26
        assert (c["stable"]["q"], c["stable"]["r"], c["stable"]["side"]) == (2, 6, 2)
        assert {(t["q"], t["r"], t["side"]) for t in c["stable"]["ties"]} == {
            (3, 6, 2), (2, 5, 2), (3, 5, 2)}
        assert all(t["radius_gap"] == 0 for t in c["stable"]["ties"])
        c = next(c for c in doc["candidates"] if c["edges"] == [1, 2, 4])
        assert c["stable"]["ties"] == []  # V^2_13 and V^1_24 tie with each other, not V^2_12
        assert doc["best"]["ties"] == []


def test_best_ties_are_the_candidates_within_near_tie():
    doc = load_analysis(GOLDEN / "square-3f.json")
    b = doc["best"]
    stables = [(c["edges"], c["stable"]["radius"]) for c in _graspable(doc) if c["stable"]]
    expect = sorted(e for e, r in stables
                    if e != b["edges"] and b["radius"] - r <= report.NEAR_TIE * b["radius"])
    assert sorted(t["edges"] for t in b["ties"]) == expect
    assert expect  # the square's four 3-edge candidates are congruent: exact ties
    assert all(t["radius_gap"] == 0 for t in b["ties"])


@pytest.mark.parametrize("stem", ["rectangle-mu0-3f", "paper-2f"])
def test_version_1_still_read_and_upgraded(stem):
    v1_text = (DATA / f"{stem}-schema1.json").read_text()
    assert list(V1.iter_errors(json.loads(v1_text))) == []
    assert list(V2.iter_errors(json.loads(v1_text))) != []  # a breaking change: a new version
    v1 = load_analysis(DATA / f"{stem}-schema1.json")
    assert v1["schema"] == "exactgrasp.analysis/1"
    up = schema.upgrade(v1)
    v2 = load_analysis(GOLDEN / f"{stem}.json")
    # version 1 never recorded ties; the saved version-1 files predate the additive fields of
    # the independent contact regions (icr, best.icr_half_width, best.rank_by) and of epsilon
    # (stable.epsilon, best.epsilon2)
    for c in v2["candidates"]:
        c.pop("icr", None)
        for p in c.get("pieces", []):
            p.pop("icr", None)
        if c.get("stable"):
            del c["stable"]["ties"]
            c["stable"].pop("epsilon", None)
    if v2.get("best"):
        for k in ("ties", "icr_half_width", "rank_by", "epsilon2"):
            v2["best"].pop(k, None)
    assert up == v2


def test_every_golden_file_is_version_2():
    for p in sorted(GOLDEN.glob("*.json")):
        head = p.read_text()[:60]
        assert '"schema": "exactgrasp.analysis/2"' in head, p.name


def test_near_tie_bound_is_exact():
    assert report.NEAR_TIE == Fraction(1, 10 ** 6)

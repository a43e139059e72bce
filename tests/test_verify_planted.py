"""`exactgrasp verify` checks every golden field: planted errors in a file of THEIRS are each
caught and named with nothing else failing; fields THEIRS does not compute pass only when it
declares them (``omitted``); a right epsilon at another optimal centre passes; every field of
schemas/analysis-2.json is compared or listed as ignored with a reason; failures and messages
point at the cause (numbers in full, JSON paths, the files named).

Their files are made from golden ones as in tests/test_verify.py: every number a
{"float": x} object, so rounding to doubles is part of every passing case.
"""

from __future__ import annotations

import copy
import json
import math
import os
from fractions import Fraction
from pathlib import Path

import pytest

from exactgrasp.core import analysis
from exactgrasp.core.epsilon import grasp_epsilon
from exactgrasp.outputs import verify
from exactgrasp.outputs.inputs import load_problem
from test_verify import (EXAMPLES, GOLDEN, ROOT, TOL, cand, check, floats_only, piece, raw,
                         run_cli, whats)

C123, C124 = (1, 2, 3), (1, 2, 4)


def doc3() -> dict:
    return floats_only(raw("paper-3f.json"))


# ------------------------------------------------------------------------------ duplicates


@pytest.mark.parametrize("where", ["before", "after"])
def test_a_duplicated_wrong_candidate_is_named_once(where):
    doc = doc3()
    right = cand(doc, C123)
    wrong = copy.deepcopy(right)
    wrong["stable"]["radius"] = {"float": 999.0}
    i = doc["candidates"].index(right)
    doc["candidates"].insert(i if where == "before" else i + 1, wrong)
    res = check(doc)
    assert whats(res) == {(C123, None, "candidate 1-2-3 listed twice")}
    assert len(res.failures) == 1


def test_a_duplicated_piece_is_named_once_and_v1_qr_is_v2_rq():
    doc = doc3()
    c = cand(doc, C124)
    p = piece(c, 1, 2, 2)
    renamed = {**copy.deepcopy(p), "q": 2, "r": 1, "side": 1}  # V^1_21 is V^2_12
    c["pieces"][c["pieces"].index(p)] = renamed
    assert check(doc).passed
    c["pieces"].append(p)  # and listing it under both names is listing it twice
    res = check(doc)
    assert whats(res) == {(C124, None, "piece V^2_12 listed twice")}
    assert len(res.failures) == 1


# ------------------------------------------------------------------------------ epsilon


def _paper():
    prob = load_problem(str(EXAMPLES / "paper.json"))
    return prob.polygon, prob.mus


def test_epsilon_with_another_torque_scale_is_named_once():
    doc = doc3()
    gdoc = verify.read_golden(GOLDEN / "paper-3f.json")
    poly, mus = _paper()
    centre = cand(gdoc, C123)["stable"]["center"]
    s = [x / poly.edge(i).length for x, i in zip(centre, C123)]
    e = grasp_epsilon(poly, mus, C123, s, scale=1)  # Dex-Net's torque scale 1
    eps = cand(doc, C123)["stable"]["epsilon"]
    assert not math.isclose(float(e.epsilon2), eps["epsilon2"]["float"], rel_tol=1e-6)
    eps.update(torque_scale={"float": 1.0}, epsilon2={"float": float(e.epsilon2)})
    res = check(doc)
    assert whats(res) == {(C123, None, "stable epsilon torque scale")}
    assert res.failures[0]["got"].strip("[]") == "1"


def test_epsilon2_times_10_outside_is_named():
    doc = doc3()
    eps = cand(doc, C124)["stable"]["epsilon"]
    eps.update(status="outside", epsilon2={"float": eps["epsilon2"]["float"] * 10})
    res = check(doc)
    assert whats(res) == {(C124, None, "stable epsilon status")}
    assert (res.failures[0]["expected"], res.failures[0]["got"]) == ("force closure", "outside")
    eps["status"] = "force closure"  # the right status and the wrong value
    res = check(doc)
    assert whats(res) == {(C124, None, "stable epsilon epsilon2")}


def test_a_missing_epsilon_fails_unless_omitted():
    doc = doc3()
    del cand(doc, C124)["stable"]["epsilon"]
    assert whats(check(doc)) == {(C124, None, "stable epsilon")}
    doc["omitted"] = ["epsilon"]
    res = check(doc)
    assert res.passed and "omitted by THEIRS: epsilon" in res.notes


def test_a_right_epsilon_at_another_optimal_centre_passes():
    """V^2_12 of the paper's 1-2-4 is a slab (tests/test_verify.py): (5/2, 7/2, 5/2) is another
    optimal centre. THEIRS takes it, with the exact epsilon there (computed by the core's exact
    epsilon code, not taken from the golden file): that passes; the golden value at the
    canonical centre, claimed at the other centre, is also accepted (it is right there), and a
    value right nowhere fails."""
    poly, mus = _paper()
    other = [Fraction(5, 2), Fraction(7, 2), Fraction(5, 2)]
    edges = [poly.edge(i) for i in C124]
    e = grasp_epsilon(poly, mus, C124, [x / ed.length for x, ed in zip(other, edges)])
    gold = verify.read_golden(GOLDEN / "paper-3f.json")
    g2 = cand(gold, C124)["stable"]["epsilon"]["epsilon2"]
    assert e.status == "force closure" and not TOL.close(e.epsilon2, g2)  # another value
    doc = doc3()
    c = cand(doc, C124)
    st = c["stable"]
    st["center"] = [{"float": float(x)} for x in other]
    st["contact_points"] = [[{"float": float(ed.start[k] + x / ed.length * ed.d[k])}
                             for k in (0, 1)] for ed, x in zip(edges, other)]
    st["epsilon"]["epsilon2"] = {"float": float(e.epsilon2)}
    st["epsilon"].pop("epsilon", None)
    res = check(doc)
    assert res.passed, res.failures
    assert res.errors["epsilon"].count > 0
    st["epsilon"]["epsilon2"] = {"float": float(e.epsilon2) * (1 + 1e-6)}
    assert whats(check(doc)) == {(C124, None, "stable epsilon epsilon2")}


# ------------------------------------------------------------------------------ geometry


def test_a_flipped_facet_normal_is_named():
    doc = doc3()
    p = piece(cand(doc, C124), 1, 2, 2)
    h = p["inequalities"][0]
    h["normal"] = [{"float": -x["float"]} for x in h["normal"]]
    res = check(doc)
    assert whats(res) == {(C124, "V^2_12", "facet")}
    assert res.failures[0]["expected"].startswith(h["name"] + ": normal (")


def test_facets_at_another_positive_scale_pass_and_a_missing_one_fails():
    doc = doc3()
    p = piece(cand(doc, C124), 1, 2, 2)
    for h in p["inequalities"]:  # any positive factor
        h["normal"] = [{"float": 3 * x["float"]} for x in h["normal"]]
        h["offset"] = {"float": 3 * h["offset"]["float"]}
    assert check(doc).passed
    p["inequalities"].pop()
    assert whats(check(doc)) == {(C124, "V^2_12", "inequalities")}


def test_cone_edges_in_degrees_are_named():
    doc = doc3()
    c = cand(doc, C124)
    for k in c["cone_edges"]:
        x, y = (v["float"] for v in k["e"])
        k["e"] = [{"float": math.degrees(math.atan2(y, x))}]
    assert whats(check(doc)) == {(C124, None, "cone edge")}


def test_span_vectors_up_to_a_positive_factor():
    doc = doc3()
    sv = cand(doc, C124)["span_vectors"][0]
    sv["k"] = [{"float": 7 * x["float"]} for x in sv["k"]]
    assert check(doc).passed
    sv["k"] = [{"float": -x["float"]} for x in sv["k"]]
    assert whats(check(doc)) == {(C124, None, "span vector")}


def test_a_shifted_edges_table_is_named():
    doc = doc3()
    n = len(doc["edges"])
    for e in doc["edges"]:
        e["label"] = e["label"] % n + 1
    res = check(doc)
    assert whats(res) == {(None, None, "edge")}
    assert res.failures[0]["expected"].startswith("1: (2, 7) to (2, 2), length 5")


def test_wrong_lengths_and_best_piece_are_named():
    doc = doc3()
    cand(doc, C124)["lengths"][0]["float"] = 9.0
    doc["best"]["q"], doc["best"]["r"] = 9, 10
    assert whats(check(doc)) == {(C124, None, "lengths"), (None, None, "best piece")}


# ------------------------------------------------------------------------------ missing, types


def test_a_missing_icr_fails_without_omitted_and_passes_with_it(tmp_path):
    doc = doc3()
    del cand(doc, C124)["icr"]
    assert whats(check(doc)) == {(C124, None, "icr best half-width"),
                                 (C124, None, "icr stable-ball half-width")}
    doc["omitted"] = ["icr"]
    assert check(doc).passed
    (tmp_path / "paper-3f.json").write_text(json.dumps(doc))
    rc, out, err = run_cli("verify", GOLDEN / "paper-3f.json", tmp_path / "paper-3f.json")
    assert rc == 0 and "paper-3f.json: omitted by THEIRS: icr" in out


def test_an_unknown_omitted_word_is_one_line_exit_2(tmp_path):
    doc = doc3()
    doc["omitted"] = ["icr", "radius"]
    (tmp_path / "t.json").write_text(json.dumps(doc))
    rc, out, err = run_cli("verify", GOLDEN / "paper-3f.json", tmp_path / "t.json")
    assert rc == 2 and out == "" and len(err.splitlines()) == 1
    assert "omitted[1]: \"radius\" is not one of lengths, cone_edges" in err


def test_graspable_must_be_a_boolean():
    doc = doc3()
    cand(doc, C124)["graspable"] = "yes"
    res = check(doc)
    assert whats(res) == {(C124, None, "graspable")}
    assert (res.failures[0]["expected"], res.failures[0]["got"]) == (
        "a boolean (true or false)", '"yes"')


# ------------------------------------------------------------------------------ hyperplanes


def test_a_negated_hyperplane_is_reported_once_with_its_consequences_counted():
    doc = doc3()
    c = cand(doc, C124)
    h = c["hyperplanes"][1]  # P2
    h["normal"] = [{"float": -x["float"]} for x in h["normal"]]
    h["offset"] = {"float": -h["offset"]["float"]}
    res = check(doc)
    assert whats(res) == {(C124, None, "hyperplane")} and len(res.failures) == 1
    got = res.failures[0]["got"]
    assert got == "their P2: normal and offset negated; sides swapped: V^1 <-> V^2"
    # pieces bounded by P2 that THEIRS got otherwise are its consequences: counted, not listed
    c["pieces"] = [p for p in c["pieces"] if 2 not in (p["q"], p["r"]) or p["empty"]]
    res = check(doc)
    assert len(res.failures) == 1 and whats(res) == {(C124, None, "hyperplane")}
    assert "differences in the pieces follow from it, not listed" in res.failures[0]["got"]


def test_every_plane_negated_is_one_failure_each():
    doc = doc3()
    c = cand(doc, C124)
    for h in c["hyperplanes"]:
        h["normal"] = [{"float": -x["float"]} for x in h["normal"]]
        h["offset"] = {"float": -h["offset"]["float"]}
    res = check(doc)
    assert len(res.failures) == len(c["hyperplanes"])
    assert whats(res) == {(C124, None, "hyperplane")}


# ------------------------------------------------------------------------------ every field


def schema_fields(schema: dict) -> set[str]:
    """Every property of the schema, dotted, [] for list items, through $ref, if/then/else and
    the combinators (a number's "exact" and "float" are the number itself)."""
    defs, out = schema.get("$defs", {}), set()

    def walk(node, path, seen):
        if not isinstance(node, dict):
            return
        ref = node.get("$ref")
        if ref == "#/$defs/number":
            return
        if ref and (ref, path) not in seen:
            walk(defs[ref.rsplit("/", 1)[-1]], path, seen | {(ref, path)})
        for k, v in (node.get("properties") or {}).items():
            p = f"{path}.{k}" if path else k
            out.add(p)
            walk(v, p, seen)
        if "items" in node:
            walk(node["items"], path + "[]", seen)
        for key in ("allOf", "anyOf", "oneOf"):
            for sub in node.get(key, []):
                walk(sub, path, seen)
        for key in ("if", "then", "else"):
            walk(node.get(key), path, seen)

    walk(schema, "", frozenset())
    return out


def _ignored(path: str) -> bool:
    parts = path.replace("[]", "").split(".")
    return any(".".join(parts[:i]) in {k.replace("[]", "") for k in verify.IGNORED}
               for i in range(1, len(parts) + 1))


def test_every_schema_field_is_checked_or_ignored_with_a_reason():
    fields = schema_fields(json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))
    assert len(fields) > 150 and "candidates[].stable.epsilon.torque_scale" in fields
    missing = sorted(f for f in fields if f not in verify.CHECKED and not _ignored(f))
    assert missing == []
    # nothing listed that the schema does not have, nor both checked and ignored
    assert set(verify.CHECKED) <= fields and set(verify.IGNORED) <= fields
    assert not set(verify.CHECKED) & set(verify.IGNORED)
    assert all(len(reason) > 20 for reason in verify.IGNORED.values())


def test_a_new_schema_field_would_fail_the_walk():
    schema = json.loads((ROOT / "schemas" / "analysis-2.json").read_text())
    schema["$defs"]["stable"]["oneOf"][1]["properties"]["grip"] = {"type": "number"}
    fields = schema_fields(schema)
    assert "candidates[].stable.grip" in fields
    assert [f for f in fields if f not in verify.CHECKED and not _ignored(f)] == [
        "candidates[].stable.grip"]


# ------------------------------------------------------------------------------ messages


def _write(tmp_path, doc, name="paper-3f.json") -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(doc))
    return path


def test_numbers_in_full_with_the_differing_digits_marked_and_no_repr(tmp_path):
    doc = doc3()
    h = cand(doc, C124)["hyperplanes"][0]
    h["offset"]["float"] *= 1 + 1e-8
    cand(doc, C124)["lengths"][1]["float"] += 1e-3
    path = _write(tmp_path, doc)
    for fmt in ("table", "json", "junit"):
        rc, out, err = run_cli("verify", GOLDEN / "paper-3f.json", path, "--format", fmt)
        assert rc == 1 and "Fraction(" not in out and "Radical(" not in out
    rc, out, _ = run_cli("verify", GOLDEN / "paper-3f.json", path, "--format", "json")
    fails = {d["what"]: d for d in json.loads(out)["files"][0]["failures"]}
    hp = fails["hyperplane"]
    g = verify.read_golden(GOLDEN / "paper-3f.json")
    off = cand(g, C124)["hyperplanes"][0]["offset"]
    digits = f"{float(off):.17g}"
    assert f"offset {off} ~ " in hp["expected"]
    # the first 8 significant digits agree, the rest is marked
    assert "[" in hp["expected"] and hp["expected"].replace("[", "").replace("]", "").endswith(
        digits)
    assert hp["got"].startswith("their P1: normal (") and "]" in hp["got"]
    assert fails["lengths"]["got"].startswith("(5, 11[.000")
    rc, out, _ = run_cli("verify", GOLDEN / "paper-3f.json", path)
    assert hp["expected"] in out  # the table shows them in full


@pytest.mark.parametrize("value,needle", [
    ({}, 'candidates[1].stable.radius: not a number ({} has neither "exact" nor "float")'),
    ("5/2", "candidates[1].stable.radius: not a number (the string \"5/2\""),
    ([1, 2], "candidates[1].stable.radius: not a number (a list where a number belongs)"),
])
def test_a_malformed_number_is_one_line_naming_its_json_path(tmp_path, value, needle):
    doc = doc3()
    cand(doc, C124)["stable"]["radius"] = value
    rc, out, err = run_cli("verify", GOLDEN / "paper-3f.json", _write(tmp_path, doc))
    assert rc == 2 and out == "" and len(err.splitlines()) == 1
    assert needle in err


def test_an_exact_number_alone_is_read():
    doc = doc3()
    c = cand(doc, C123)
    assert c["stable"]["radius"]["float"] == 2.5
    c["stable"]["radius"] = {"exact": "5/2"}
    assert check(doc).passed
    c["stable"]["radius"] = {"exact": "5/2 + 1/1000"}
    assert whats(check(doc)) == {(C123, None, "stable radius")}


def test_a_short_centre_says_how_many_coordinates():
    doc = doc3()
    ball = piece(cand(doc, C124), 1, 4, 2)["inscribed_ball"]
    ball["center"] = ball["center"][:2]
    res = check(doc)
    assert whats(res) == {(C124, "V^2_14", "centre")}
    assert (res.failures[0]["expected"], res.failures[0]["got"]) == (
        "3 coordinates", "2 coordinates")


def test_file_arguments_say_what_is_wrong(tmp_path):
    rc, out, err = run_cli("verify", GOLDEN, tmp_path / "nonexistent")
    assert rc == 2 and err.strip().endswith(
        "nonexistent: no such file or directory (THEIRS does not exist)")
    rc, out, err = run_cli("verify", "-", "-")
    assert rc == 2 and len(err.splitlines()) == 1 and "standard input can be read only once" in err


def test_an_unreadable_golden_file_is_exit_2_naming_it(tmp_path):
    gdir, tdir = tmp_path / "g", tmp_path / "t"
    gdir.mkdir()
    tdir.mkdir()
    (gdir / "paper-2f.json").write_text((GOLDEN / "paper-2f.json").read_text())
    os.symlink(gdir / "loop.json", gdir / "loop.json")  # a symlink loop
    rc, out, err = run_cli("verify", gdir, tdir)
    assert rc == 2 and out == "" and len(err.splitlines()) == 1
    assert "loop.json" in err and "cannot read" in err
    rc, out, err = run_cli("verify", gdir / "loop.json", tdir)
    assert rc == 2 and "loop.json" in err and "cannot read" in err


def test_their_ties_are_compared_as_a_set():
    doc = doc3()
    ties = cand(doc, C123)["stable"]["ties"]
    assert len(ties) == 3 and all(t["radius_gap"]["float"] == 0 for t in ties)
    ties.reverse()  # the order is not compared
    assert check(doc).passed
    dropped = ties.pop()
    assert whats(check(doc)) == {(C123, None, "stable ties")}
    ties.append({**dropped, "radius_gap": {"float": 1e-3}})
    assert whats(check(doc)) == {(C123, None, "stable ties gap")}
    del cand(doc, C123)["stable"]["ties"]
    assert whats(check(doc)) == {(C123, None, "stable ties")}
    doc["omitted"] = ["ties"]
    assert check(doc).passed


def test_the_implementation_schema_name_is_read():
    doc = doc3()
    doc["schema"] = "exactgrasp.implementation/2"
    assert check_file(doc).passed


def check_file(doc) -> verify.FileResult:
    """As verify_paths reads THEIRS (read_theirs: the schema name, ``omitted``)."""
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "paper-3f.json"
        path.write_text(json.dumps(doc))
        return verify.verify_paths(GOLDEN / "paper-3f.json", path, TOL).files[0]


def test_the_gfpr_ball_range_must_meet_the_golden_one():
    """analyze --true-ball's largest ball of the whole GFPR: THEIR [radius_lower, radius_upper]
    meets the golden range (widened by the tolerance); a ball outside it, or none, fails."""
    from exactgrasp.outputs import report, schema

    poly, mus = _paper()
    res = analysis.analyze(poly, mus, 2, (1, 3), true_ball=True)
    gdoc = schema.upgrade(schema.parse_analysis(report.analysis_json(res)))
    ball = cand(gdoc, (1, 3))["gfpr_ball"]
    assert ball is not None and ball["radius_lower"] <= ball["radius_upper"]
    theirs = floats_only(json.loads(report.analysis_json(res)))

    def run(doc):
        text = json.dumps(doc)
        tdoc = schema.upgrade(verify._exactify(verify._loads(text.encode(), "t"), "t"))
        return verify.verify_documents(gdoc, tdoc, TOL)

    assert run(theirs).passed
    tb = cand(theirs, (1, 3))["gfpr_ball"]
    hi = float(ball["radius_upper"])
    tb["radius_lower"] = tb["radius_upper"] = {"float": hi * 1.01}
    assert whats(run(theirs)) == {((1, 3), None, "gfpr ball radius")}
    cand(theirs, (1, 3))["gfpr_ball"] = None
    assert whats(run(theirs)) == {((1, 3), None, "gfpr ball")}
    theirs["omitted"] = ["gfpr_ball"]
    assert run(theirs).passed


def test_omitted_hyperplanes_take_the_golden_labels():
    doc = doc3()
    for c in doc["candidates"]:
        c.pop("hyperplanes", None)
    assert whats(check(doc)) == {(c, None, "hyperplanes") for c in [C123, C124, (1, 3, 4),
                                                                   (2, 3, 4)]}
    doc["omitted"] = ["hyperplanes"]
    assert check(doc).passed

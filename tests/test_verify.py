"""`exactgrasp verify`: the golden corpus against itself, planted errors named,
ties, other optimal centres, hyperplanes in another order, the output formats and exit codes.

Their files are made from golden ones the way another implementation would write them: every
number a {"float": x} object (the exact text dropped), so rounding to doubles is part of every
passing case. The facade's own runs against the corpus are in tests/test_verify_facade.py.
"""

from __future__ import annotations

import contextlib
import copy
import io
import json
import xml.etree.ElementTree as ET
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactgrasp.core import analysis
from exactgrasp import cli
from exactgrasp.outputs import report, schema, verify, verify_report
from exactgrasp.outputs.inputs import load_problem
from exactgrasp.core.numbers import sqrt
from exactgrasp.core.polygon import make_polygon
from strategies import candidates, mus, vertex_lists

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"
EXAMPLES = ROOT / "examples"
DATA = ROOT / "tests" / "data"
TOL = verify.parse_tolerance(None, None)


def run_cli(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


def floats_only(o):
    """A golden document as a float implementation writes it: {"float": x} numbers only."""
    if isinstance(o, dict):
        if set(o) == {"exact", "float"}:
            return {"float": o["float"]}
        return {k: floats_only(v) for k, v in o.items()}
    if isinstance(o, list):
        return [floats_only(v) for v in o]
    return o


def raw(name: str) -> dict:
    return json.loads((GOLDEN / name).read_text())


def check(theirs: dict, name: str = "paper-3f.json", tol=TOL) -> verify.FileResult:
    """Their document (JSON-like, {"float": x} numbers) against the golden file ``name``."""
    gdoc = verify.read_golden(GOLDEN / name)
    text = json.dumps(theirs)
    tdoc = schema.upgrade(verify._exactify(verify._loads(text.encode(), "theirs"), "theirs"))
    return verify.verify_documents(gdoc, tdoc, tol)


def cand(doc, edges):
    return next(c for c in doc["candidates"] if c["edges"] == list(edges))


def piece(c, q, r, side):
    return next(p for p in c["pieces"] if (p["q"], p["r"], p["side"]) == (q, r, side))


def set_stable(doc, c, p) -> None:
    """Candidate ``c`` of ``doc`` chooses piece ``p`` as its stable piece: its ball, volume and
    the contact points r_0i + l_i t_i of its centre (eq. 9), and the ties seen from it (the
    golden choice among them, each gap to the radius of ``p``)."""
    ball = p["inscribed_ball"]
    s = c["stable"]
    group = [{"q": s["q"], "r": s["r"], "side": s["side"], "radius_gap": {"float": 0.0}}]
    group += s.get("ties", [])
    key = (p["q"], p["r"], p["side"])
    gap = next((t["radius_gap"]["float"] for t in group
                if (t["q"], t["r"], t["side"]) == key), None)
    if gap is not None:
        s["ties"] = [{**t, "radius_gap": {"float": t["radius_gap"]["float"] - gap}}
                     for t in group if (t["q"], t["r"], t["side"]) != key]
    c["stable"].update(q=p["q"], r=p["r"], side=p["side"], radius=ball["radius"],
                       volume=p["volume"], center=ball["center"])
    pts = []
    for e, x in zip(c["edges"], ball["center"]):
        edge = doc["edges"][e - 1]
        (x0, y0), (x1, y1) = [[v["float"] for v in edge[k]] for k in ("start", "end")]
        t = x["float"] / edge["length"]["float"]
        pts.append([{"float": x0 + t * (x1 - x0)}, {"float": y0 + t * (y1 - y0)}])
    c["stable"]["contact_points"] = pts


def whats(res) -> set:
    return {(tuple(d["candidate"]) if d["candidate"] else None, d.get("piece"), d["what"])
            for d in res.failures}


# ------------------------------------------------------------------------------ the corpus


def test_golden_corpus_passes_against_itself_exact_and_as_floats(tmp_path):
    v = verify.verify_paths(GOLDEN, GOLDEN, TOL)
    assert len(v.files) == len(list(GOLDEN.glob("*.json"))) >= 30
    assert v.passed and all(f.checks > 0 for f in v.files if "mu0-2f" not in f.golden)
    # every exact value compared with itself: no error at all
    assert all(f.errors[k].max_abs in (None, 0.0) for f in v.files
               for k in verify.KINDS if k != "centres")
    # the same files with every number a float, as another implementation would write them
    for name in ("square-4f.json", "rectangle-mu0-3f.json", "sliver-3f.json"):
        (tmp_path / name).write_text(json.dumps(floats_only(raw(name))))
        res = verify.verify_paths(GOLDEN / name, tmp_path / name, TOL).files[0]
        assert res.passed, res.failures[:3]
        assert res.errors["radii"].max_abs is None or res.errors["radii"].max_abs < 1e-14


def test_plain_json_numbers_are_accepted():
    def plain(o):
        if isinstance(o, dict):
            if set(o) == {"exact", "float"}:
                return o["float"]
            return {k: plain(v) for k, v in o.items()}
        if isinstance(o, list):
            return [plain(v) for v in o]
        return o
    assert check(plain(raw("paper-3f.json"))).passed


def test_a_version_1_file_of_theirs_is_read():
    doc = json.loads((DATA / "rectangle-mu0-3f-schema1.json").read_text())
    assert doc["schema"] == "exactgrasp.analysis/1"
    res = check(floats_only(doc), "rectangle-mu0-3f.json")
    assert res.passed and res.candidates == 4


# ------------------------------------------------------------------------------ planted errors


def test_radius_off_by_1e_minus_6_is_named():
    doc = floats_only(raw("paper-3f.json"))
    p = piece(cand(doc, (1, 2, 4)), 1, 4, 2)
    p["inscribed_ball"]["radius"]["float"] += 1e-6
    res = check(doc)
    assert whats(res) == {((1, 2, 4), "V^2_14", "inscribed radius")}
    d = res.failures[0]
    assert d["expected"].startswith("-48/41 + 80*sqrt(2)/41 ~ 1.5887")
    assert d["expected"].startswith("-48/41 + 80*sqrt(2)/41 ~ 1.5887[")  # the digits differ
    got = d["got"].replace("[", "").replace("]", "")
    assert abs(float(got) - (float(sqrt(2) * 80 / 41 - Fraction(48, 41)) + 1e-6)) < 1e-12
    assert res.errors["radii"].max_abs == pytest.approx(1e-6, rel=1e-6)
    assert "1-2-4 V^2_14" in res.errors["radii"].worst
    # 1e-6 is inside a looser tolerance
    assert check(doc, tol=verify.parse_tolerance("1e-5", None)).passed


def test_a_dropped_vertex_is_named():
    doc = floats_only(raw("paper-3f.json"))
    p = piece(cand(doc, (1, 2, 4)), 1, 2, 2)
    n = len(p["vertices"])
    del p["vertices"][3]
    res = check(doc)
    assert whats(res) == {((1, 2, 4), "V^2_12", "vertex count")}
    assert (res.failures[0]["expected"], res.failures[0]["got"]) == (str(n), str(n - 1))


def test_a_moved_vertex_is_named():
    doc = floats_only(raw("paper-3f.json"))
    p = piece(cand(doc, (1, 2, 4)), 1, 2, 2)
    p["vertices"][0][1]["float"] += 1e-3
    assert whats(check(doc)) == {((1, 2, 4), "V^2_12", "vertex")}


def test_a_piece_wrongly_empty_is_named():
    doc = floats_only(raw("paper-3f.json"))
    c = cand(doc, (1, 2, 4))
    i = c["pieces"].index(piece(c, 2, 3, 1))
    c["pieces"][i] = {"q": 2, "r": 3, "side": 1, "empty": True, "full_dimensional": False}
    res = check(doc)
    assert whats(res) == {((1, 2, 4), "V^1_23", "piece")}
    assert (res.failures[0]["expected"], res.failures[0]["got"]) == ("full-dimensional", "empty")


def test_a_wrong_stable_piece_is_named():
    doc = floats_only(raw("paper-3f.json"))
    c = cand(doc, (1, 2, 4))
    set_stable(doc, c, piece(c, 1, 4, 2))  # the second largest radius: no tie with V^2_12
    res = check(doc)
    assert whats(res) == {((1, 2, 4), None, "stable piece")}
    assert (res.failures[0]["expected"], res.failures[0]["got"]) == ("V^2_12", "V^2_14")


def test_a_missing_candidate_is_named_and_an_extra_one_too():
    doc = floats_only(raw("paper-3f.json"))
    doc["candidates"] = [c for c in doc["candidates"] if c["edges"] != [1, 3, 4]]
    assert whats(check(doc)) == {((1, 3, 4), None, "missing candidate")}
    doc = floats_only(raw("paper-3f.json"))
    doc["candidates"].append({"edges": [1, 2, 5], "graspable": False})
    assert whats(check(doc)) == {((1, 2, 5), None, "unexpected candidate")}


def test_a_centre_moved_out_of_the_optimal_set_is_named():
    doc = floats_only(raw("paper-3f.json"))
    p = piece(cand(doc, (1, 2, 4)), 1, 4, 2)
    p["inscribed_ball"]["center"][0]["float"] += 1e-4  # V^2_14's centre is unique
    res = check(doc)
    assert whats(res) == {((1, 2, 4), "V^2_14", "centre")}
    assert "canonical" in res.failures[0]["expected"]
    assert res.errors["centres"].max_abs > 1e-5


def test_every_planted_error_at_once_is_each_named():
    doc = floats_only(raw("paper-3f.json"))
    c = cand(doc, (1, 2, 4))
    piece(c, 1, 4, 2)["inscribed_ball"]["radius"]["float"] += 1e-6
    del piece(c, 1, 2, 2)["vertices"][0]
    c["pieces"][c["pieces"].index(piece(c, 2, 3, 1))] = {
        "q": 2, "r": 3, "side": 1, "empty": True, "full_dimensional": False}
    c2 = cand(doc, (2, 3, 4))
    c2["stable"].update(q=1, r=2, side=2)
    doc["candidates"] = [x for x in doc["candidates"] if x["edges"] != [1, 3, 4]]
    res = check(doc)
    assert whats(res) == {((1, 2, 4), "V^2_14", "inscribed radius"),
                          ((1, 2, 4), "V^2_12", "vertex count"),
                          ((1, 2, 4), "V^1_23", "piece"),
                          ((2, 3, 4), None, "stable piece"),
                          ((1, 3, 4), None, "missing candidate")}


# ------------------------------------------------------------------------------ ties and centres


def test_either_side_of_a_recorded_tie_passes_and_is_reported():
    # paper 1-2-3: V^2_26, V^2_36, V^2_25 and V^2_35 tie exactly at 5/2; the volume picks V^2_26
    for q, r, side in [(2, 6, 2), (3, 6, 2), (2, 5, 2), (3, 5, 2)]:
        doc = floats_only(raw("paper-3f.json"))
        c = cand(doc, (1, 2, 3))
        set_stable(doc, c, piece(c, q, r, side))
        res = check(doc)
        assert res.passed, res.failures
        t = next(t for t in res.ties if t["candidate"] == [1, 2, 3])
        assert t["golden"] == "V^2_26" and t["theirs"] == f"V^{side}_{q}{r}"
        assert set(t["tied"]) == {"V^2_36", "V^2_25", "V^2_35"} and t["gap"] == 0.0
    # a piece of the same candidate that is not in the tie still fails
    c["stable"].update(q=1, r=2, side=1)
    assert ((1, 2, 3), None, "stable piece") in whats(check(doc))


def test_either_best_candidate_of_a_recorded_tie_passes():
    doc = floats_only(raw("square-3f.json"))
    gold = doc["best"]["edges"]
    tied = [t["edges"] for t in raw("square-3f.json")["best"]["ties"]]
    assert tied  # congruent candidates of the square: exact ties
    doc["best"]["edges"] = tied[-1]
    # the ties as seen from that choice (all exact ties: gap 0)
    doc["best"]["ties"] = [{**t, "edges": gold} if t["edges"] == tied[-1] else t
                           for t in doc["best"]["ties"]]
    res = check(doc, "square-3f.json")
    assert res.passed
    assert any(t["what"] == "best candidate" and t["golden"] == "-".join(map(str, gold))
               for t in res.ties)


def _exact_slab():
    prob = load_problem(str(EXAMPLES / "paper.json"))
    c = analysis.analyze(prob.polygon, prob.mus, 3, (1, 2, 4)).candidates[0]
    return c, next(p for p in c.pieces if p.piece.key == (1, 2, 2))


def test_another_optimal_centre_of_the_slab_passes():
    """V^2_12 of the paper's 1-2-4 is a slab between P1 and P2: moving the canonical centre
    (5/2, 3, 3) along (0, 1, -1) keeps its distance to both planes and to the box."""
    c, slab = _exact_slab()
    r = slab.radius
    assert r == 5 * sqrt(2) / 4
    other = [Fraction(5, 2), Fraction(7, 2), Fraction(5, 2)]
    moved_out = [Fraction(5, 2), Fraction(16, 5), Fraction(16, 5)]  # along the normal of P1, P2
    # the independent check: distances from the exact constraints (eq. 46)
    L = [e.length for e in c.edges]
    for point, optimal in ((other, True), (moved_out, False)):
        s = [x / Li for x, Li in zip(point, L)]
        dist = min(con.slack(s) / con.nu for con in slab.piece.constraints)
        assert (dist >= r) is optimal
    for point, optimal in ((other, True), (moved_out, False)):
        doc = floats_only(raw("paper-3f.json"))
        jc = cand(doc, (1, 2, 4))
        ball = piece(jc, 1, 2, 2)["inscribed_ball"]
        ball["center"] = [{"float": float(x)} for x in point]
        jc["stable"]["center"] = [{"float": float(x)} for x in point]
        jc["stable"]["contact_points"] = [
            [{"float": float(e.start[0] + x / e.length * e.d[0])},
             {"float": float(e.start[1] + x / e.length * e.d[1])}]
            for e, x in zip(c.edges, point)]
        res = check(doc)
        if optimal:
            assert res.passed, res.failures
            assert res.errors["canonical centres"].max_abs == pytest.approx(0.5)
        else:
            assert whats(res) == {((1, 2, 4), "V^2_12", "centre"),
                                  ((1, 2, 4), "stable V^2_12", "centre")}


def test_contact_points_must_follow_the_centre():
    doc = floats_only(raw("paper-3f.json"))
    cand(doc, (1, 2, 4))["stable"]["contact_points"][1][0]["float"] += 1e-3
    assert whats(check(doc)) == {((1, 2, 4), None, "contact point")}


def test_hyperplanes_in_another_order_relabel_the_pieces():
    """THEIR P_j in reverse order: pieces V^s_qr become V^s'_q'r' by the matching (V^1_qr =
    V^2_rq); everything still passes, and a wrong offset names the golden label."""
    doc = floats_only(raw("paper-3f.json"))
    c = cand(doc, (1, 2, 4))
    m = len(c["hyperplanes"])
    new = {j: m + 1 - j for j in range(1, m + 1)}
    c["hyperplanes"] = sorted(({**h, "label": new[h["label"]]} for h in c["hyperplanes"]),
                              key=lambda h: h["label"])
    for p in c["pieces"]:
        q, r = new[p["q"]], new[p["r"]]
        p["q"], p["r"], p["side"] = (q, r, p["side"]) if q < r else (r, q, 3 - p["side"])
    for s in [c["stable"], c["icr"]["best_piece"], *c["stable"]["ties"]]:
        q, r = new[s["q"]], new[s["r"]]
        s["q"], s["r"], s["side"] = (q, r, s["side"]) if q < r else (r, q, 3 - s["side"])
    s = c["stable"]
    assert (s["q"], s["r"], s["side"]) == (3, 4, 1)  # V^2_12 in their labels
    assert check(doc).passed
    c["hyperplanes"][0]["offset"]["float"] += 1e-3  # their P1 is the golden P4
    res = check(doc)
    assert whats(res) == {((1, 2, 4), None, "hyperplane")}
    assert res.failures[0]["expected"].startswith("P4:")


def test_unknown_additive_fields_are_ignored():
    doc = floats_only(raw("paper-3f.json"))
    for c in doc["candidates"]:
        c["grasp_quality"] = {"radius": {"float": 0.5}}
        for p in c.get("pieces", []):
            p["epsilon"] = [{"edge": 1, "interval": [0, 1]}]
    doc["epsilon"] = 3
    assert check(doc).passed


def test_the_check_tables_name_the_compared_fields():
    # a new metric is one row: (name in reports, kind, path in the piece, omittable word)
    assert ("inscribed radius", "radii", ("inscribed_ball", "radius"), None) in verify.PIECE_CHECKS
    assert ("volume", "volumes", ("volume",), None) in verify.PIECE_CHECKS
    rows = verify.PIECE_CHECKS + verify.CANDIDATE_CHECKS + verify.STABLE_CHECKS
    assert {row[1] for row in rows} <= set(verify.KINDS)
    assert {row[3] for row in rows} - {None} <= set(verify.OMITTABLE)
    # the independent contact regions: compared unless THEIRS declares them omitted
    assert ("icr half-width", "icr", ("icr", "half_width"), "icr") in verify.PIECE_CHECKS


# ------------------------------------------------------------------------------ command line


@pytest.fixture
def planted(tmp_path):
    good = tmp_path / "theirs"
    good.mkdir()
    for name in ("paper-2f.json", "paper-3f.json"):
        (good / name).write_text(json.dumps(floats_only(raw(name))))
    gold = tmp_path / "golden"
    gold.mkdir()
    for name in ("paper-2f.json", "paper-3f.json"):
        (gold / name).write_bytes((GOLDEN / name).read_bytes())
    doc = floats_only(raw("paper-3f.json"))
    piece(cand(doc, (1, 2, 4)), 1, 4, 2)["inscribed_ball"]["radius"]["float"] += 1e-6
    (good / "paper-3f.json").write_text(json.dumps(doc))
    return gold, good


def test_cli_table_exit_1_and_deterministic(planted):
    gold, theirs = planted
    rc, out, err = run_cli("verify", gold, theirs)
    assert rc == 1 and err == ""
    assert "1 passed, 1 failed" in out and "Failures: 1" in out
    assert "inscribed radius" in out and "V^2_14" in out and "tie" in out.lower()
    assert run_cli("verify", gold, theirs)[1] == out
    rc, out, _ = run_cli("verify", gold / "paper-2f.json", theirs / "paper-2f.json")
    assert rc == 0 and "all passed" in out
    rc, out, _ = run_cli("verify", gold / "paper-2f.json", theirs)  # a file against a directory
    assert rc == 0


def test_cli_json_and_junit(planted):
    gold, theirs = planted
    rc, out, _ = run_cli("verify", gold, theirs, "--format", "json")
    assert rc == 1
    d = json.loads(out)
    import jsonschema
    jsonschema.validate(d, json.loads((ROOT / "schemas" / "verify-1.json").read_text()))
    assert d["schema"] == "exactgrasp.verify/1" and d["passed"] is False
    assert (d["rtol"], d["atol"]) == ("1/1000000000", "1/1000000000000")
    f = d["files"][1]
    assert f["passed"] is False and f["failures"][0]["what"] == "inscribed radius"
    assert f["failures"][0]["piece"] == "V^2_14" and f["failures"][0]["candidate"] == [1, 2, 4]
    assert d["errors"]["radii"]["max_abs"] == pytest.approx(1e-6, rel=1e-6)
    assert any(t["candidate"] == [1, 2, 3] for t in f["ties"])
    rc, out, _ = run_cli("verify", gold, theirs, "--format", "junit")
    assert rc == 1
    root = ET.fromstring(out.split("\n", 1)[1])
    assert root.tag == "testsuites" and root.get("failures") == "1"
    suites = {s.get("name"): s for s in root}
    assert suites["paper-2f.json"].get("failures") == "0"
    s3 = suites["paper-3f.json"]
    assert s3.get("tests") == "5"  # the whole file and its 4 candidates
    failed = [c for c in s3 if c.find("failure") is not None]
    assert [c.get("name") for c in failed] == ["candidate 1-2-4"]
    assert "inscribed radius V^2_14" in failed[0].find("failure").get("message")
    tie = next(c for c in s3 if c.get("name") == "candidate 1-2-3").find("system-out").text
    assert tie.startswith("tie (stable piece): golden V^2_26")


def test_cli_bad_input_is_one_line_exit_2(tmp_path, planted):
    gold, theirs = planted
    (tmp_path / "bad.json").write_text("{")
    (tmp_path / "input.json").write_text((EXAMPLES / "paper.json").read_text())
    (tmp_path / "nan.json").write_text('{"schema": "exactgrasp.analysis/2", "candidates": [], '
                                       '"input": {"fingers": NaN}}')
    (tmp_path / "floaty.json").write_text(json.dumps(floats_only(raw("paper-2f.json"))))
    for argv, needle in [
        (["verify", tmp_path / "floaty.json", theirs / "paper-2f.json"], "not a golden file"),
        (["verify", gold / "paper-3f.json", tmp_path / "bad.json"], "invalid JSON"),
        (["verify", gold / "paper-3f.json", tmp_path / "input.json"], "not an analysis"),
        (["verify", gold / "paper-3f.json", tmp_path / "nan.json"], "NaN"),
        (["verify", gold / "paper-3f.json", tmp_path / "missing.json"], "no such file"),
        (["verify", tmp_path / "missing.json", theirs], "no such file"),
        (["verify", gold, tmp_path / "bad.json"], "must be one too"),
        (["verify", gold, theirs, "--rtol", "x"], "--rtol"),
        (["verify", gold, theirs, "--atol", "-1e-9"], "--atol"),
        (["verify", gold, theirs, "--format", "xml"], "usage"),
        (["verify", gold, theirs, "--max-file-bytes", "100"], "more than 100"),
        (["verify", tmp_path / "input.json", theirs / "paper-2f.json"], "input.json"),
    ]:
        rc, out, err = run_cli(*argv)
        assert rc == 2 and out == "", argv
        assert err.startswith("exactgrasp: ") and err.count("\n") == 1, (argv, err)
        assert needle in err, (argv, err)


def test_a_missing_file_of_theirs_fails_that_file(planted, tmp_path):
    gold, theirs = planted
    (theirs / "paper-2f.json").unlink()
    v = verify.verify_paths(gold, theirs, TOL)
    assert [f.passed for f in v.files] == [False, False]
    assert v.files[0].failures[0]["what"] == "missing file"
    text = verify_report.verification_table(v)
    assert "missing file" in text


def test_a_missing_centre_fails_and_a_wide_tolerance_is_noted():
    doc = floats_only(raw("paper-3f.json"))
    del piece(cand(doc, (1, 2, 4)), 1, 4, 2)["inscribed_ball"]["center"]
    res = check(doc)
    assert whats(res) == {((1, 2, 4), "V^2_14", "centre")}
    assert res.failures[0]["got"] == "none given"
    loose = check(floats_only(raw("paper-3f.json")), tol=verify.parse_tolerance("1e-3", None))
    assert loose.passed and any("wider than the ties" in n for n in loose.notes)
    assert not any("wider" in n for n in check(floats_only(raw("paper-3f.json"))).notes)


# ------------------------------------------------------------------------------ properties


def _pair(res_analysis):
    """(golden document, their document as floats) of an exact analysis."""
    text = report.analysis_json(res_analysis)
    gdoc = schema.upgrade(schema.parse_analysis(text))
    return gdoc, floats_only(json.loads(text))


def _verify(gdoc, theirs, tol=TOL):
    tdoc = schema.upgrade(verify._exactify(verify._loads(json.dumps(theirs).encode(), "t"), "t"))
    return verify.verify_documents(gdoc, tdoc, tol)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(verts=vertex_lists(None, 3, 6), data=st.data())
def test_random_exact_analyses_pass_as_floats_and_fail_when_a_radius_moves(verts, data):
    poly = make_polygon(verts)
    ms = data.draw(mus(len(poly.edges)))
    res = analysis.analyze(poly, ms, 2)
    gdoc, theirs = _pair(res)
    out = _verify(gdoc, theirs)
    assert out.passed, out.failures[:3]
    balls = [(c, p) for c in theirs["candidates"] for p in c.get("pieces", [])
             if "inscribed_ball" in p]
    if not balls:
        return
    c, p = data.draw(st.sampled_from(balls))
    r = p["inscribed_ball"]["radius"]
    r["float"] = r["float"] * (1 + 1e-6)
    got = whats(_verify(gdoc, theirs))
    name = f"V^{p['side']}_{p['q']}{p['r']}"
    assert (tuple(c["edges"]), name, "inscribed radius") in got


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cand=candidates(2, pieces=True), data=st.data())
def test_optimal_centre_check_agrees_with_the_exact_distances(cand, data):
    """verify's test (facets of the golden file, exact square roots) against the distances to
    every defining constraint of the exact piece (eq. 46), at zero tolerance."""
    _, _, c = cand
    full = [p for p in c.pieces if p.ball is not None]
    if not full:
        return
    pr = data.draw(st.sampled_from(full))
    L = [e.length for e in c.edges]
    offsets = data.draw(st.lists(st.fractions(-1, 1, max_denominator=8), min_size=len(L),
                                 max_size=len(L)))
    scale = data.draw(st.sampled_from([Fraction(0), Fraction(1, 1000), Fraction(1, 10)]))
    point = [Fraction(round(float(x) * 64), 64) + scale * o
             for x, o in zip(pr.ball.center_l, offsets)]
    s = [x / Li for x, Li in zip(point, L)]
    exact_ok = min(con.slack(s) / con.nu for con in pr.piece.constraints) >= pr.radius
    doc = schema.parse_analysis(json.dumps({"schema": report.SCHEMA, "candidates": [
        json.loads(report.candidate_json(c))]}))
    gp = next(p for p in doc["candidates"][0]["pieces"]
              if (p["q"], p["r"], p["side"]) == pr.piece.key)
    res = verify.FileResult("g", "t")
    zero = verify.parse_tolerance("0", "0")
    radius = gp["inscribed_ball"]["radius"]
    assert verify._optimal_centre(res, zero, point, gp, radius, "here") == exact_ok
    # the canonical centre itself, exact, is optimal at zero tolerance
    assert verify._optimal_centre(res, zero, list(pr.ball.center_l), gp, radius, "here")


def test_a_version_1_golden_file_has_no_ties_to_accept(tmp_path):
    v1 = DATA / "paper-2f-schema1.json"
    theirs = floats_only(raw("paper-2f.json"))
    (tmp_path / "paper-2f-schema1.json").write_text(json.dumps(theirs))
    res = verify.verify_paths(v1, tmp_path / "paper-2f-schema1.json", TOL).files[0]
    assert res.passed and res.ties == []
    assert any("records no ties" in n for n in res.notes)


def test_icr_half_widths_are_compared_and_may_be_declared_omitted():
    doc = floats_only(raw("paper-3f.json"))
    c = cand(doc, (1, 2, 4))
    assert c["icr"]["best_piece"]["half_width"]["float"] == 1.25  # w = 5/4
    piece(c, 1, 4, 2)["icr"]["half_width"]["float"] += 1e-6
    c["icr"]["stable_ball"]["half_width"]["float"] -= 1e-3
    res = check(doc)
    assert whats(res) == {((1, 2, 4), "V^2_14", "icr half-width"),
                          ((1, 2, 4), None, "icr stable-ball half-width")}
    assert res.errors["icr"].max_abs == pytest.approx(1e-3, rel=1e-6)
    for x in doc["candidates"]:  # a planner without independent contact regions
        x.pop("icr", None)
        for p in x.get("pieces", []):
            p.pop("icr", None)
    doc["best"].pop("icr_half_width")
    missing = check(doc)  # fails where it says nothing
    assert {w for _, _, w in whats(missing)} == {
        "icr half-width", "icr best half-width", "icr stable-ball half-width",
        "best icr half-width"}
    assert all(d["got"] == "none given" for d in missing.failures)
    doc["omitted"] = ["icr"]  # and passes where it declares them omitted
    res = check(doc)
    assert res.passed and "omitted by THEIRS: icr" in res.notes


def _malformed(kind: str) -> dict:
    doc = floats_only(raw("paper-3f.json"))
    if kind == "number with other keys":
        doc["input"]["vertices"][0][0] = {"float": 2.0, "x": 1}
    elif kind == "best not an object":
        doc["best"] = 5
    elif kind == "edges of lists":
        doc["candidates"][0]["edges"] = [[1], 2, 3]
    elif kind == "normal of words":
        doc["candidates"][0]["hyperplanes"][0]["normal"] = ["abc", 1, 2]
    elif kind == "short normal":
        doc["candidates"][0]["hyperplanes"][0]["normal"] = [1, 2]
    return doc


@pytest.mark.parametrize("kind", ["number with other keys", "best not an object",
                                  "edges of lists", "normal of words", "short normal"])
def test_malformed_theirs_is_one_line_exit_2(tmp_path, kind):
    """Parts that are not what the schema says: each is one line and exit 2, not a traceback."""
    bad = tmp_path / "paper-3f.json"
    bad.write_text(json.dumps(_malformed(kind)))
    rc, out, err = run_cli("verify", GOLDEN / "paper-3f.json", bad)
    assert rc == 2 and out == "", err
    assert err.startswith(f"exactgrasp: {bad}") and err.count("\n") == 1, err
    assert "malformed" in err


def test_an_unreadable_file_of_theirs_in_a_directory_fails_alone(planted):
    """The conformance guide's recipe: a planner that fails on one input leaves an empty file; verify over the
    directory reports that file as failed and still verifies the others (exit 1, not 2)."""
    gold, theirs = planted
    (theirs / "paper-2f.json").write_text("")
    rc, out, err = run_cli("verify", gold, theirs, "--format", "json")
    assert rc == 1 and err == ""
    files = {Path(f["golden"]).name: f for f in json.loads(out)["files"]}
    # the other file is still compared: the fixture's planted radius error is found in it
    assert [f["what"] for f in files["paper-3f.json"]["failures"]] == ["inscribed radius"]
    (fail,) = files["paper-2f.json"]["failures"]
    assert fail["what"] == "unreadable file" and "paper-2f.json" in fail["got"]
    # one file given: its error is the answer
    rc, out, err = run_cli("verify", gold / "paper-2f.json", theirs / "paper-2f.json")
    assert rc == 2 and out == "" and err.count("\n") == 1


def test_every_double_of_theirs_is_readable(tmp_path):
    """THEIRS are another program's floats, not input files: mu = 1e-150 gives an epsilon^2
    near 1e-301 (its exact value has a 317-digit denominator), beyond the input limits of 200
    digits and exponents; it is read and verified (not refused with exit 2). The extremes
    of the double range read exactly too."""
    from exactgrasp.core.numbers import exact

    gold = tmp_path / "g.json"
    rc, out, err = run_cli("analyze", EXAMPLES / "mu-1e-150.json", "--fingers", "2",
                           "--format", "json")
    assert rc == 0
    gold.write_text(out)
    theirs = tmp_path / "t.json"
    text = json.dumps(floats_only(json.loads(out)))
    assert "e-301" in text
    theirs.write_text(text)
    rc, out, err = run_cli("verify", gold, theirs)
    assert rc == 0 and "all passed" in out, err
    for s in ("5e-324", "1.7976931348623157e+308", "2.2250738585072014e-308"):
        assert verify._number(verify._Decimal(s), "t", "/") == exact(s, limits=verify.THEIR_NUMBERS)
    assert verify._number(verify._Decimal("5e-324"), "t", "/") == Fraction(5, 10 ** 324)


def test_a_long_integer_of_theirs_is_refused_before_it_is_converted(tmp_path):
    bad = tmp_path / "paper-3f.json"
    doc = floats_only(raw("paper-3f.json"))
    text = json.dumps(doc).replace('"fingers": 3', '"fingers": ' + "9" * 250, 1)
    bad.write_text(text)
    rc, out, err = run_cli("verify", GOLDEN / "paper-3f.json", bad)
    assert rc == 2 and out == "" and err.count("\n") == 1
    assert "an integer of more than 200 digits" in err

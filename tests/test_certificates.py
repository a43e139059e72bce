"""Certificates (docs/certificates.md, core/certify.py): ``analyze --format json --certificates``
and ``golden --certificates``.

* every certificate of tests/golden_certified/ proves its claim (tests/certificate_oracle.py,
  in exactgrasp's exact arithmetic), and the files regenerate byte for byte;
* without the certificates a certified file is the golden file byte for byte;
* the oracle fails on planted errors in values and in certificates (so it can fail);
* the bytes are the same for every --jobs; bad option combinations exit 2 with one line.
"""

from __future__ import annotations

import contextlib
import copy
import io
import json
from fractions import Fraction
from pathlib import Path

import jsonschema
import pytest

import certificate_oracle as oracle
import certified_golden
from exactgrasp import cli
from exactgrasp.core import certify
from exactgrasp.core.epsilon import grasp_epsilon
from exactgrasp.outputs import report
from exactgrasp.outputs.inputs import load_problem
from exactgrasp.outputs.schema import parse_analysis

ROOT = Path(__file__).resolve().parent.parent
CERTIFIED = ROOT / "tests" / "golden_certified"
GOLDEN = ROOT / "tests" / "golden"
FILES = sorted(p.name for p in CERTIFIED.glob("*.json"))
VALIDATOR = jsonschema.Draft202012Validator(
    json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))


def run_cli(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


_DOCS: dict = {}


def doc(name: str) -> dict:
    """A certified file read exactly (numbers as Fraction / Radical), parsed once."""
    if name not in _DOCS:
        _DOCS[name] = parse_analysis((CERTIFIED / name).read_text())
    return copy.deepcopy(_DOCS[name])


def strip(obj):
    """The document without its certificates (every "certificate" key, the top-level
    "certificates")."""
    if isinstance(obj, dict):
        return {k: strip(v) for k, v in obj.items() if k not in ("certificate", "certificates")}
    if isinstance(obj, list):
        return [strip(v) for v in obj]
    return obj


# ------------------------------------------------------------------------------ the files

def test_certified_files_are_the_expected_ones():
    names = {"paper.json"} | {f"{s}-{n}f.json" for s, fs in certified_golden.CERTIFIED
                              for n in fs}
    assert set(FILES) == names


@pytest.mark.parametrize("name", FILES)
def test_every_certificate_proves_its_claim(name):
    assert oracle.check_document(doc(name)) == []


@pytest.mark.parametrize("name", FILES)
def test_certified_file_validates(name):
    d = json.loads((CERTIFIED / name).read_text())
    assert [e.message for e in VALIDATOR.iter_errors(d)] == []
    assert d["certificates"]["format"] == certify.FORMAT


def test_certified_files_regenerate_byte_for_byte():
    for name, text in certified_golden.texts():
        assert text == (CERTIFIED / name).read_text(), name


@pytest.mark.parametrize("name", [f for f in FILES if f != "paper.json"])
def test_without_certificates_the_golden_bytes(name):
    text = json.loads((CERTIFIED / name).read_text())
    assert report.dumps(strip(text)) + "\n" == (GOLDEN / name).read_text()


def test_paper_json_is_analyze_with_certificates():
    rc, out, err = run_cli("analyze", ROOT / "examples" / "paper.json", "--format", "json",
                           "--certificates")
    assert (rc, err) == (0, "")
    assert out == (CERTIFIED / "paper.json").read_text()


# ------------------------------------------------------------------------------ determinism

def test_same_bytes_for_every_jobs(tmp_path):
    base = (CERTIFIED / "paper.json").read_text()
    rc, out, err = run_cli("analyze", ROOT / "examples" / "paper.json", "--format", "json",
                           "--certificates", "--jobs", "2")
    assert (rc, err, out == base) == (0, "", True)
    rc, out, err = run_cli("golden", ROOT / "examples" / "paper.json", "--out", tmp_path,
                           "--fingers", "2", "--certificates", "--jobs", "2")
    assert rc == 0, err
    assert (tmp_path / "paper-2f.json").read_text() == (CERTIFIED / "paper-2f.json").read_text()


# ------------------------------------------------------------------------------ options

@pytest.mark.parametrize("extra", [[], ["--format", "json", "--detail", "pieces"],
                                   ["--format", "json", "--engine", "float"]])
def test_certificates_need_full_exact_json(extra, tmp_path):
    rc, out, err = run_cli("analyze", ROOT / "examples" / "paper.json", "--certificates",
                           *extra)
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and "--certificates" in err


# ------------------------------------------------------------------------------ planted errors

def _first(d, pred):
    for c in d["candidates"]:
        for p in c.get("pieces", []):
            if pred(p):
                return c, p
    raise AssertionError("no such piece")


def _full(p):
    return p["full_dimensional"] and len(p["certificate"]["inscribed_ball"]["stages"]) > 1


def _planted():
    """(what, change): each change makes one claim or certificate wrong."""
    def radius(d):
        _, p = _first(d, _full)
        p["inscribed_ball"]["radius"] += Fraction(1, 10 ** 9)

    def stage_value(d):
        _, p = _first(d, _full)
        p["certificate"]["inscribed_ball"]["stages"][1]["value"] += Fraction(1, 10 ** 9)

    def multiplier(d):
        _, p = _first(d, _full)
        m = p["certificate"]["inscribed_ball"]["stages"][0]["multipliers"][0]
        m["y"] = -m["y"]

    def cube_multiplier_scaled(d):
        _, p = _first(d, lambda p: p["full_dimensional"])
        p["certificate"]["icr"]["stages"][0]["multipliers"][0]["y"] *= 2

    def vertex_dropped(d):
        _, p = _first(d, lambda p: p["full_dimensional"])
        del p["vertices"][-1]

    def vertex_moved(d):
        _, p = _first(d, lambda p: p["full_dimensional"])
        p["vertices"][0][0] += Fraction(1, 7)

    def hole(d):
        _, p = _first(d, lambda p: p["full_dimensional"])
        del p["certificate"]["boundary"]["facets"][0]["simplices"][0]

    def farkas(d):
        _, p = _first(d, lambda p: p["empty"])
        y = p["certificate"]["farkas"]
        k = next(i for i, x in enumerate(y) if x)
        y[k] = 0

    def volume(d):
        _, p = _first(d, lambda p: p["full_dimensional"])
        p["volume"] *= 2

    def facet_index(d):
        _, p = _first(d, lambda p: p["full_dimensional"])
        f = p["certificate"]["facets"]
        f[0], f[1] = f[1], f[0]

    def epsilon_nearest(d):
        c = next(c for c in d["candidates"] if c["graspable"] and c["stable"])
        e = c["stable"]["epsilon"]
        cert = e["certificate"]
        cert["nearest"] = (cert["nearest"] + 1) % len(cert["triangles"])

    def epsilon2(d):
        c = next(c for c in d["candidates"] if c["graspable"] and c["stable"])
        c["stable"]["epsilon"]["epsilon2"] *= Fraction(11, 10)

    def span_hyperplane(d):
        c = next(c for c in d["candidates"] if c["graspable"])
        c["certificate"]["hyperplanes_s"][0]["c0"] += 1

    return [(f.__name__, f) for f in (radius, stage_value, multiplier, cube_multiplier_scaled,
                                      vertex_dropped, vertex_moved, hole, farkas, volume,
                                      facet_index, epsilon_nearest, epsilon2, span_hyperplane)]


@pytest.mark.parametrize("what,change", _planted(), ids=[w for w, _ in _planted()])
def test_planted_errors_fail(what, change):
    d = doc("paper.json")
    change(d)
    assert oracle.check_document(d) != [], what


def test_gordan_vector_that_fails():
    d = doc("paper-2f.json")
    c = next(c for c in d["candidates"] if not c["graspable"])
    c["certificate"]["no_internal_force"]["y"] = [-x for x in
                                                   c["certificate"]["no_internal_force"]["y"]]
    assert any("Gordan" in f for f in oracle.check_document(d))


def test_flat_piece_certificates():
    """Pieces of dimension 0 and 1 in a 3-finger file: implicit equalities and the segment's
    two ends are certified (and a wrong end fails)."""
    d = doc("paper.json")
    dims = {p["dimension"] for c in d["candidates"] for p in c.get("pieces", [])
            if not p["empty"]}
    assert {0, 1, 3} <= dims
    _, p = _first(d, lambda p: not p["empty"] and p["dimension"] == 1)
    ends = p["certificate"]["boundary"]["facets"]
    assert [len(g["simplices"]) for g in ends] == [1, 1]
    ends[1]["simplices"] = ends[0]["simplices"]
    assert oracle.check_document(d) != []


# ------------------------------------------------------------------------------ epsilon = 0

@pytest.mark.parametrize("stem,labels,s,status", [
    ("paper", (1, 2), (Fraction(1, 2), Fraction(1, 2)), "outside"),
    ("rectangle-mu0", (1, 3), (Fraction(1, 2), Fraction(1, 2)), "flat")])
def test_epsilon_zero_by_a_normal(stem, labels, s, status):
    prob = load_problem(str(ROOT / "examples" / f"{stem}.json"))
    e = grasp_epsilon(prob.polygon, prob.mus, labels, s)
    assert e.status == status
    d = parse_analysis(json.dumps({"schema": report.SCHEMA,
                                   "e": report.epsilon_dict(e, certificates=True)}))["e"]
    edges = [prob.polygon.edge(i) for i in labels]
    contact = {str(ed.label): list(ed.point(x)) for ed, x in zip(edges, s)}
    names = [w.name for w in e.wrenches]
    cone_edges = [{"name": nm, "e": [w.w[0], w.w[1]]} for nm, w in zip(names, e.wrenches)]
    assert oracle.check_epsilon(d, contact, cone_edges) == []
    d["certificate"]["normal"] = list(d["certificate"]["wrenches"][0])  # N . w_0 > 0
    assert oracle.check_epsilon(d, contact, cone_edges) != []


def test_flat_pieces_listing_an_implicit_equality_as_an_inequality():
    """coords-1e-9 at 3 fingers, candidate 1-2-4: cddlib's H-representation of some flat pieces
    keeps an implicit equality among the inequalities; the certificate then proves the listed
    rows irredundant by implication multipliers and witness points, and a wrong witness
    fails."""
    rc, out, err = run_cli("analyze", ROOT / "examples" / "coords-1e-9.json", "--edges",
                           "1,2,4", "--format", "json", "--certificates")
    assert (rc, err) == (0, "")
    d = parse_analysis(out)
    assert oracle.check_document(d) == []
    odd = [p for p in d["candidates"][0]["pieces"] if not p["empty"]
           and set(p["certificate"]["facets"]) & set(p["certificate"]["implicit"])]
    assert odd, "no flat piece lists an implicit equality as an inequality"
    cert = odd[0]["certificate"]
    assert "facet_vertices" not in cert and len(cert["witnesses"]) == (
        len(cert["facets"]) + len(cert["equalities"]))
    cert["witnesses"][0] = cert["point_s"]  # satisfies every row: proves nothing
    assert any("witness" in f for f in oracle.check_document(d))


def test_centre_stages_read_from_the_centre_agree_with_the_lp_stages():
    """Without the LP stages' record (a centre the enumeration found) the stages are read from
    the centre itself: the same values and fixed facets (the last stage's may hold more facets
    at the same distance), for the ball and the cube of every full-dimensional piece."""
    from exactgrasp.core import analysis
    from exactgrasp.core.icr import l1_column
    from exactgrasp.core.numbers import sqrt

    prob = load_problem(str(ROOT / "examples" / "paper.json"))
    res = analysis.analyze(prob.polygon, prob.mus, 3, None)
    checked = 0
    for c in res.candidates:
        for pr in c.pieces:
            if pr.ball is None:
                continue
            p = pr.piece
            for centre, col, trace in (
                    (pr.ball.center_s, [sqrt(k.nu2) for k in p.constraints], pr.ball.trace),
                    (pr.cube.center_s, l1_column(p.constraints, p.lengths2), pr.cube.trace)):
                assert trace, "the LP stages recorded nothing"
                a = certify.stage_certificate(p, centre, col, trace)["stages"]
                b = certify.stage_certificate(p, centre, col)["stages"]
                assert [s["value"] for s in a] == [s["value"] for s in b]
                assert [s["tight"] for s in a[:-1]] == [s["tight"] for s in b[:-1]]
                assert set(a[-1]["tight"]) <= set(b[-1]["tight"])
                checked += 1
    assert checked == 2 * 71

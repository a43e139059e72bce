"""Tests of the ``exactgrasp analyze`` command for the exact core: JSON output, options,
``python -m exactgrasp``, and one test per kind of bad input (exit status 2, exactly one line on
stderr naming the file or the field, no traceback). Run as real subprocesses.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
import sympy

ROOT = Path(__file__).resolve().parent.parent
PAPER = str(ROOT / "examples" / "paper.json")
BIN = Path(sys.executable).parent / "exactgrasp"
CMD = [str(BIN)] if BIN.exists() else [sys.executable, "-m", "exactgrasp"]
TRI = '"vertices": [[0, 0], [4, 0], [0, 3]]'


def run(*args, cmd=None, cwd=None):
    return subprocess.run((cmd or CMD) + [str(a) for a in args], capture_output=True, text=True,
                          cwd=cwd or ROOT, timeout=300)


def analyze_json(*args):
    r = run("analyze", PAPER, "--format", "json", *args)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    return json.loads(r.stdout)


def number_objects(obj):
    if isinstance(obj, dict):
        if set(obj) == {"exact", "float"}:
            yield obj
            return
        for v in obj.values():
            yield from number_objects(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from number_objects(v)


def check_numbers(doc) -> int:
    """Every {"exact", "float"} parses in sympy and its value is the float (to 1e-12)."""
    seen = {}
    count = 0
    for o in number_objects(doc):
        count += 1
        assert isinstance(o["exact"], str) and isinstance(o["float"], (int, float))
        if o["exact"] not in seen:
            e = sympy.sympify(o["exact"])
            assert e.is_real and e.free_symbols == set(), o
            seen[o["exact"]] = float(sympy.N(e, 40))
        v = seen[o["exact"]]
        assert math.isclose(v, o["float"], rel_tol=1e-12, abs_tol=1e-300), o
    return count


# ------------------------------------------------------------------------------ output

@pytest.fixture(scope="module")
def paper_run():
    r = run("analyze", PAPER, "--format", "json")
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_json_byte_identical(paper_run):
    again = run("analyze", PAPER, "--format", "json")
    assert again.returncode == 0
    assert again.stdout.encode() == paper_run.encode()


def test_json_schema_and_values(paper_run):
    doc = json.loads(paper_run)
    assert doc["schema"] == "exactgrasp.analysis/2"
    assert doc["input"]["fingers"] == 3
    assert [[v["exact"] for v in p] for p in doc["input"]["vertices"]] == [
        ["2", "7"], ["2", "2"], ["13", "2"], ["8", "7"]]
    assert [m["exact"] for m in doc["input"]["mu"]] == ["1/2"] * 4
    assert [e["label"] for e in doc["edges"]] == [1, 2, 3, 4]
    assert [e["length"]["exact"] for e in doc["edges"]] == ["5", "11", "5*sqrt(2)", "6"]
    assert [[x["exact"] for x in e["start"]] for e in doc["edges"]] == [
        ["2", "7"], ["2", "2"], ["13", "2"], ["8", "7"]]
    cands = doc["candidates"]
    assert [c["edges"] for c in cands] == [[1, 2, 3], [1, 2, 4], [1, 3, 4], [2, 3, 4]]
    assert all(c["graspable"] for c in cands)
    c124 = cands[1]
    assert [s["label"] for s in c124["span_vectors"]] == [1, 2, 3, 4]
    assert [s["support"] for s in c124["span_vectors"]] == [
        ["k21", "k41"], ["k22", "k42"], ["k11", "k21", "k42"], ["k12", "k21", "k42"]]
    assert [x["exact"] for x in c124["span_vectors"][3]["k"]] == [
        "0", "2*sqrt(2)/5", "sqrt(2)/2", "0", "0", "3*sqrt(2)/10"]
    hyps = c124["hyperplanes"]
    assert [h["label"] for h in hyps] == [1, 2, 3, 4]
    assert [[x["exact"] for x in h["normal"]] for h in hyps] == [
        ["0", "sqrt(2)/2", "sqrt(2)/2"], ["0", "sqrt(2)/2", "sqrt(2)/2"],
        ["2*sqrt(2)/5", "3*sqrt(2)/10", "sqrt(2)/2"], ["2*sqrt(2)/5", "sqrt(2)/2", "3*sqrt(2)/10"]]
    assert [h["offset"]["exact"] for h in hyps] == [
        "-17*sqrt(2)/4", "-7*sqrt(2)/4", "-15*sqrt(2)/4", "-61*sqrt(2)/20"]
    for c in cands:
        assert c["span_vectors"] and len(c["hyperplanes"]) == len(c["span_vectors"])
    assert check_numbers(doc) > 1000


def test_edges_option():
    doc = analyze_json("--edges", "1,2,4")
    assert [c["edges"] for c in doc["candidates"]] == [[1, 2, 4]]
    assert doc["input"]["fingers"] == 3
    check_numbers(doc)


def test_fingers_option():
    doc = analyze_json("--fingers", "2")
    assert doc["input"]["fingers"] == 2
    assert [(c["edges"], c["graspable"]) for c in doc["candidates"]] == [
        ([1, 2], False), ([1, 3], True), ([1, 4], False), ([2, 3], True), ([2, 4], True),
        ([3, 4], False)]
    # a non-graspable candidate has no further fields
    assert set(doc["candidates"][0]) == {"edges", "graspable"}


def test_mu_option_frictionless():
    # mu = 0: 1-3-4 has normals (1,0), -(1,1)/sqrt2, (0,-1) and no balance (see test_cone)
    doc = analyze_json("--mu", "0")
    assert [m["exact"] for m in doc["input"]["mu"]] == ["0"] * 4
    assert [(c["edges"], c["graspable"]) for c in doc["candidates"]] == [
        ([1, 2, 3], True), ([1, 2, 4], True), ([1, 3, 4], False), ([2, 3, 4], True)]
    c123 = doc["candidates"][0]
    # one column per frictionless edge: k11 (1,0) + k21 (0,1) + k31 (-1,-1)/sqrt2 = 0 gives
    # k ∝ (1, 1, sqrt 2), unit length (1/2, 1/2, sqrt(2)/2)
    assert [s["support"] for s in c123["span_vectors"]] == [["k11", "k21", "k31"]]
    assert [x["exact"] for x in c123["span_vectors"][0]["k"]] == ["1/2", "1/2", "sqrt(2)/2"]
    # 1-2-4: only the opposite normals of edges 2 and 4 balance; one hyperplane, so no piece
    c124 = doc["candidates"][1]
    assert [s["support"] for s in c124["span_vectors"]] == [["k21", "k41"]]
    check_numbers(doc)


def test_mu_option_decimal_text_is_exact():
    doc = analyze_json("--mu", "0.5", "--edges", "1,2,4")
    assert [m["exact"] for m in doc["input"]["mu"]] == ["1/2"] * 4
    assert doc["candidates"] == analyze_json("--edges", "1,2,4")["candidates"]


def test_python_m_exactgrasp(paper_run):
    r = run("analyze", PAPER, "--format", "json", cmd=[sys.executable, "-m", "exactgrasp"])
    assert r.returncode == 0 and r.stdout == paper_run


def test_table_format():
    r = run("analyze", PAPER, "--edges", "1,2,4")
    assert r.returncode == 0 and r.stderr == ""
    lines = r.stdout.splitlines()
    edge3 = next(line for line in lines if line.split()[:1] == ["3"])
    assert "5*sqrt(2)" in edge3 and "7.071" in edge3
    p4 = next(line for line in lines if line.strip().startswith("P4"))
    assert "-61*sqrt(2)/20" in p4 and "-4.313" in p4 and "0.566" in p4
    # the columns are aligned, decimals first: "length ~" is above 7.071, the exact "length"
    # (the last column) above "5*sqrt(2)"
    header = next(line for line in lines if line.strip().startswith("edge"))
    assert header.index("length ~") == edge3.index("7.071")
    assert header.rindex("length") == edge3.index("5*sqrt(2)")


# ------------------------------------------------------------------------------ errors

def check_error(r, *needles):
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    assert r.stdout == ""
    assert "Traceback" not in r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and r.stderr.endswith("\n"), r.stderr
    assert lines[0].startswith("exactgrasp: ")
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


# (id, file content as text or bytes, extra arguments, substrings of the message)
FILE_CASES = [
    ("invalid-json", '{"vertices": [[0, 0]', [], ["bad.json", "invalid JSON"]),
    ("empty", "", [], ["bad.json", "empty"]),
    ("non-utf8", b'{"name": "caf\xe9"}', [], ["bad.json", "not UTF-8"]),
    ("top-level-list", "[[0, 0], [1, 0], [0, 1]]", [], ["bad.json", "top level"]),
    ("missing-vertices", '{"mu": 1, "fingers": 2}', [], ["bad.json", "'vertices'"]),
    ("missing-mu", '{%s, "fingers": 2}' % TRI, [], ["bad.json", "'mu'"]),
    ("unknown-field", '{%s, "mu": 1, "fingrs": 2}' % TRI, [], ["bad.json", "'fingrs'"]),
    ("duplicate-key", '{%s, "mu": 1, "fingers": 2, "fingers": 3}' % TRI, [], ["bad.json", "'fingers' appears twice"]),
    ("nan", '{%s, "mu": NaN, "fingers": 2}' % TRI, [], ["bad.json", "NaN"]),
    ("infinity", '{"vertices": [[0, 0], [Infinity, 0], [0, 3]], "mu": 1, "fingers": 2}', [], ["bad.json", "Infinity"]),
    ("huge-exponent", '{"vertices": [[0, 0], [1e999999, 0], [0, 3]], "mu": 1, "fingers": 2}', [], ["bad.json", "vertex 2, x", "exponent"]),
    ("huge-integer", '{"vertices": [[0, 0], [%s, 0], [0, 3]], "mu": 1, "fingers": 2}' % ("7" * 300), [], ["bad.json", "200 digits"]),
    ("non-numeric", '{"vertices": [[0, 0], [4, "abc"], [0, 3]], "mu": 1, "fingers": 2}', [], ["bad.json", "vertex 2, y", "'abc'"]),
    ("boolean", '{"vertices": [[0, 0], [4, 0], [true, 3]], "mu": 1, "fingers": 2}', [], ["bad.json", "vertex 3, x", "boolean"]),
    ("vertex-not-pair", '{"vertices": [[0, 0], [4], [0, 3]], "mu": 1, "fingers": 2}', [], ["bad.json", "vertex 2", "pair"]),
    ("too-few-vertices", '{"vertices": [[0, 0], [4, 0]], "mu": 1, "fingers": 2}', [], ["bad.json", "at least 3 vertices"]),
    ("zero-length-edge", '{"vertices": [[0, 0], [4, 0], [4, 0], [0, 3]], "mu": 1, "fingers": 2}', [], ["bad.json", "edge 2", "zero length"]),
    ("self-intersection", '{"vertices": [[0, 0], [2, 2], [2, 0], [0, 2]], "mu": 1, "fingers": 2}', [], ["bad.json", "edges 1 and 3 intersect"]),
    ("zero-area", '{"vertices": [[0, 0], [1, 1], [2, 2]], "mu": 1, "fingers": 2}', [], ["bad.json", "zero area"]),
    ("negative-mu", '{%s, "mu": [1, 1, "-1/3"], "fingers": 2}' % TRI, [], ["bad.json", "edge 3", "negative"]),
    ("mu-wrong-length", '{%s, "mu": [1, 1], "fingers": 2}' % TRI, [], ["bad.json", "mu", "one value per edge (3), got 2"]),
    ("fingers-too-few", '{%s, "mu": 1, "fingers": 1}' % TRI, [], ["fingers", "too few"]),
    ("fingers-too-many", '{%s, "mu": 1, "fingers": 4}' % TRI, [], ["fingers", "more than the 3 edges"]),
    ("fingers-not-integer", '{%s, "mu": 1, "fingers": 2.5}' % TRI, [], ["bad.json", "fingers", "whole number"]),
    ("fingers-edges-disagree", '{%s, "mu": 1, "fingers": 2, "edges": [1, 2, 3]}' % TRI, [], ["bad.json", "'edges' names 3 edges but 'fingers' is 2"]),
    ("edges-bad-label", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--edges", "1,7"], ["edges", "7 is not an edge label (1..3)"]),
    ("edges-duplicate", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--edges", "2,2"], ["edges", "names edge 2 twice"]),
    ("edges-not-numbers", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--edges", "1,x"], ["--edges", "'1,x'"]),
    ("mu-option-junk", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--mu", "abc"], ["--mu", "'abc'"]),
    ("mu-option-negative", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--mu=-1"], ["--mu", "negative"]),
    ("fingers-option-junk", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--fingers", "two"], ["--fingers", "'two'"]),
    ("fingers-option-fraction", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--fingers", "3/2"], ["--fingers", "whole number"]),
    ("unknown-option", '{%s, "mu": 1, "fingers": 2}' % TRI, ["--colour", "red"], ["usage", "--colour"]),
]


@pytest.mark.parametrize("content, extra, needles", [c[1:] for c in FILE_CASES],
                         ids=[c[0] for c in FILE_CASES])
def test_bad_input(tmp_path, content, extra, needles):
    f = tmp_path / "bad.json"
    if isinstance(content, bytes):
        f.write_bytes(content)
    else:
        f.write_text(content)
    check_error(run("analyze", f, *extra), *needles)


def test_missing_file(tmp_path):
    check_error(run("analyze", tmp_path / "missing.json"), "missing.json", "no such file")


def test_directory(tmp_path):
    check_error(run("analyze", tmp_path), str(tmp_path), "directory")


def test_unreadable_file(tmp_path):
    f = tmp_path / "secret.json"
    f.write_text('{%s, "mu": 1, "fingers": 2}' % TRI)
    f.chmod(0)
    try:
        try:
            with open(f):
                readable = True
        except PermissionError:
            readable = False
        if readable:
            pytest.skip("running as root: chmod 000 does not stop reading")
        check_error(run("analyze", f), "secret.json", "permission denied")
    finally:
        f.chmod(0o644)


def test_valid_mu_and_fingers_text_accepted(tmp_path):
    f = tmp_path / "tri.json"
    f.write_text('{%s, "mu": "0.5", "fingers": "3"}' % TRI)
    r = run("analyze", f, "--format", "json", "--mu", "1/3")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert [m["exact"] for m in doc["input"]["mu"]] == ["1/3"] * 3
    assert doc["input"]["fingers"] == 3


def test_no_command_is_usage_error():
    r = run()
    assert r.returncode == 2 and "Traceback" not in r.stderr


def test_edges_option_sets_the_number_of_fingers():
    # paper.json says 3 fingers; --edges 1,3 on the command line means 2 fingers (as in plot);
    # --fingers on the command line as well must agree
    d = analyze_json("--edges", "1,3")
    assert d["input"]["fingers"] == 2
    assert [c["edges"] for c in d["candidates"]] == [[1, 3]]
    assert d["best"]["edges"] == [1, 3]
    r = run("analyze", PAPER, "--edges", "1,3", "--fingers", "3")
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert "paper.json: --edges 1,3 names 2 edges but --fingers is 3" in r.stderr


def test_finger_errors_name_the_file():
    r = run("analyze", PAPER, "--fingers", "7")
    assert r.returncode == 2
    assert r.stderr == f"exactgrasp: {PAPER}: fingers: 7 is more than the 4 edges (one finger per edge)\n"

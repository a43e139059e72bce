"""Hardened input: the command line against malformed and adversarial files.

Property 1: every malformed file -- random JSON, wrong types, NaN and Infinity literals,
1e999999, huge integers (up to 6000 digits, beyond Python's int-str limit of 4300), deep nesting
(up to 100000), empty files, non-UTF-8 bytes, missing, extra and duplicate fields, truncated
JSON, degenerate polygons, limits exceeded -- ends with exit status 2, nothing on stdout and
exactly one line on stderr ("exactgrasp: ..."), never a traceback. Each generated file is
invalid by construction (not by asking the code under test).

Property 2: valid random convex rational polygons (3-6 vertices, 2-3 fingers) exit 0 and their
JSON validates against the schema.

The properties call ``exactgrasp.cli.main`` in-process for speed; a few subprocess runs confirm
that no traceback reaches a real stderr. Then the limit options and regression tests for the
bugs found here.
"""

from __future__ import annotations

import contextlib
import io
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import jsonschema
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import paper_data

from exactgrasp import cli
from exactgrasp.outputs import inputs
from exactgrasp.core import numbers
from strategies import convex_polygons

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent / "exactgrasp"
CMD = [str(BIN)] if BIN.exists() else [sys.executable, "-m", "exactgrasp"]
VALIDATOR = jsonschema.Draft202012Validator(
    json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))

BASE = {"vertices": [[0, 0], [4, 0], [0, 3]], "mu": "1/2", "fingers": 2}
INT_STR_LIMIT = sys.get_int_max_str_digits()
SQUARE = {"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/2", "fingers": 2}


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("hardened")


def run_main(path, content: bytes, *extra):
    path.write_bytes(content)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(["analyze", str(path), "--format", "json", *extra])
    return rc, out.getvalue(), err.getvalue()


def assert_refused(rc, out, err):
    assert rc == 2, (rc, err[:300])
    assert out == ""
    assert err.startswith("exactgrasp: ") and err.endswith("\n"), err[:300]
    assert len(err.splitlines()) == 1, err[:300]
    assert "Traceback" not in err
    assert len(err) < 1200


# ------------------------------------------------------------------------------ strategies

def dump(obj) -> bytes:
    return json.dumps(obj).encode()


json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.text(max_size=10)
    | st.floats(allow_nan=False, allow_infinity=False),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner,
                                                                max_size=4),
    max_leaves=15)

# strings that are no exact number: no digits at all, or broken syntax
_junk_alphabet = "abcdfghijklmnopqrstuvwxyz!#%&*()[]{}<>?~ ,;:'\u00bd\u221e\u2028\n\t"
junk_strings = (st.text(alphabet=_junk_alphabet, max_size=12)
                | st.sampled_from(["", " ", "1/", "/2", "--1", "+-1", "0x10", "1,5", "1_000",
                                   "1/0", "-3/0", ".", "1e", "e5", "1e+", "1.2.3", "nan", "inf",
                                   "-Infinity", "NaN", "1/2/3", "sqrt(2)", "1 2", "true"]))
not_scalar = (st.none() | st.booleans() | junk_strings | st.just({})
              | st.dictionaries(st.text(max_size=3), st.integers(), min_size=1, max_size=2))
not_number = not_scalar | st.just([]) | st.lists(st.integers(), min_size=1, max_size=3)
not_pair = (not_scalar | st.lists(st.integers(), max_size=1)
            | st.lists(st.integers(), min_size=3, max_size=4)
            | st.lists(not_scalar, min_size=2, max_size=2))


@st.composite
def random_json(draw):
    v = draw(json_values)
    if isinstance(v, dict):
        v.pop("vertices", None)  # a problem needs vertices: this one is missing or malformed
    return dump(v)


@st.composite
def wrong_type(draw):
    d = json.loads(json.dumps(draw(st.sampled_from([BASE, SQUARE]))))
    n = len(d["vertices"])
    field = draw(st.sampled_from(["vertices", "vertex", "coordinate", "mu", "mu list", "fingers",
                                  "edges", "name"]))
    if field == "vertices":
        d["vertices"] = draw(st.none() | st.booleans() | st.integers() | junk_strings
                             | st.just({}) | st.lists(st.integers(), max_size=2)
                             | st.lists(st.lists(st.integers(), min_size=2, max_size=2),
                                        max_size=2))
    elif field == "vertex":
        i = draw(st.integers(0, n - 1))
        d["vertices"][i] = draw(not_pair)
    elif field == "coordinate":
        i, j = draw(st.integers(0, n - 1)), draw(st.integers(0, 1))
        d["vertices"][i][j] = draw(not_number)
    elif field == "mu":
        d["mu"] = draw(not_number.filter(lambda v: not (isinstance(v, list) and len(v) == n))
                       | st.sampled_from(["-1/2", -1, "-0.001"]))
    elif field == "mu list":
        good = [draw(st.sampled_from([0, 1, "1/3", "0.25"])) for _ in range(n)]
        how = draw(st.sampled_from(["short", "long", "bad element", "negative"]))
        if how == "short":
            good = good[:draw(st.integers(0, n - 1))]
        elif how == "long":
            good += [1] * draw(st.integers(1, 3))
        else:
            good[draw(st.integers(0, n - 1))] = draw(not_number) if how == "bad element" else -1
        d["mu"] = good
    elif field == "fingers":
        d["fingers"] = draw(st.booleans() | junk_strings | st.just([]) | st.just({})
                            | st.lists(st.integers(2, 3), min_size=1, max_size=2)
                            | st.sampled_from([2.5, "2.5", "5/2", 1e-3])
                            | st.integers(max_value=1) | st.integers(min_value=n + 1))
    elif field == "edges":
        d.pop("fingers")
        d["edges"] = draw(st.booleans() | st.integers() | junk_strings | st.just({})
                          | st.lists(not_number, min_size=1, max_size=3)
                          | st.just([])  # no edges and no fingers
                          | st.lists(st.integers(2, n), min_size=2, max_size=2).filter(
                              lambda e: e[0] == e[1])  # an edge twice
                          | st.lists(st.integers(-3, 0) | st.integers(n + 1, 10 ** 30),
                                     min_size=2, max_size=3))
    else:
        d["name"] = draw(st.integers() | st.booleans() | st.just([]) | st.just({"a": 1}))
    return dump(d)


_TEXT = json.dumps({"vertices": [[0, 0], [4, 0], ["@X@", 3]], "mu": "1/2", "fingers": 2})
_SLOTS = [_TEXT,
          _TEXT.replace('"@X@"', "0").replace('"1/2"', '"@X@"'),
          _TEXT.replace('"@X@"', "0").replace('"fingers": 2', '"fingers": "@X@"'),
          _TEXT.replace('"@X@"', "0").replace('"fingers": 2', '"edges": [1, "@X@"]')]


def _place(draw, token: str) -> bytes:
    """token (raw JSON text) in a number position; quoted or bare."""
    slot = draw(st.sampled_from(_SLOTS))
    if draw(st.booleans()):
        return slot.replace('"@X@"', token).encode()
    return slot.replace("@X@", token.replace('"', "'")).encode()


@st.composite
def nan_infinity(draw):
    return _place(draw, draw(st.sampled_from(["NaN", "Infinity", "-Infinity", "-NaN",
                                              "infinity", "nan"])))


@st.composite
def huge_exponent(draw):
    mant = draw(st.sampled_from(["1", "-1", "0", "2.5", "0.0", "-7.25"]))
    e = draw(st.sampled_from(["e", "E"])) + draw(st.sampled_from(["", "+", "-"]))
    digits = draw(st.sampled_from(["999999", "201", "1000", "99999999999", "0999999"]))
    return _place(draw, mant + e + digits)


@st.composite
def huge_integer(draw):
    k = draw(st.sampled_from([201, 202, 500, 4300, 4301, 5001, 6000]))
    big = "1" + "0" * (k - 1) if draw(st.booleans()) else "9" * k
    form = draw(st.sampled_from(["int", "neg", "num", "den", "dec", "frac"]))
    token = {"int": big, "neg": "-" + big, "num": f'"{big}/3"', "den": f'"1/{big}"',
             "dec": f"0.{big}", "frac": f'"{big}.5"'}[form]
    return _place(draw, token)


@st.composite
def deep_nesting(draw):
    depth = draw(st.sampled_from([1000, 3000, 100000]) | st.integers(990, 20000))
    kind = draw(st.sampled_from(["list", "object", "mixed"]))
    if kind == "list":
        deep = "[" * depth + "]" * depth
    elif kind == "object":
        deep = '{"a": ' * depth + "1" + "}" * depth
    else:
        deep = '[{"a": ' * (depth // 2) + "0" + "}]" * (depth // 2)
    where = draw(st.sampled_from(["top", "mu", "vertex", "extra"]))
    if where == "top":
        return deep.encode()
    if where == "mu":
        return f'{{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": {deep}, "fingers": 2}}'.encode()
    if where == "vertex":
        return f'{{"vertices": [[0, 0], [4, 0], [0, {deep}]], "mu": 1, "fingers": 2}}'.encode()
    return f'{{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": 1, "x": {deep}}}'.encode()


empty_files = st.sampled_from([b"", b" ", b"\n", b"\t\r\n  \n", b"\xef\xbb\xbf"])


@st.composite
def non_utf8(draw):
    text = dump(draw(st.sampled_from([BASE, SQUARE])))
    bad = draw(st.sampled_from([b"\xff", b"\xfe", b"\x80", b"\xc0\xaf", b"\xed\xa0\x80",
                                b"\xc3", b"\xf8\x88\x80\x80\x80", b"\xe2\x82"]))
    if draw(st.booleans()):
        return text.decode().encode(draw(st.sampled_from(["utf-16", "utf-32", "cp1252"]))) + bad
    i = draw(st.integers(0, len(text)))
    return text[:i] + bad + text[i:]


@st.composite
def missing_field(draw):
    d = dict(draw(st.sampled_from([BASE, SQUARE])))
    for k in draw(st.lists(st.sampled_from(["vertices", "mu"]), min_size=1, unique=True)):
        d.pop(k)
    return dump(d)


@st.composite
def extra_field(draw):
    d = dict(draw(st.sampled_from([BASE, SQUARE])))
    k = draw(st.text(max_size=10).filter(
        lambda k: k not in {"vertices", "mu", "fingers", "edges", "name"}))
    d[k] = draw(json_values)
    return dump(d)


@st.composite
def duplicate_key(draw):
    d = draw(st.sampled_from([BASE, SQUARE]))
    key = draw(st.sampled_from(sorted(d)))
    value = draw(st.sampled_from([json.dumps(d[key]), '"1/3"', "[]"]))
    text = dump(d).decode()
    return ("{" + json.dumps(key) + ": " + value + ", " + text[1:]).encode()


@st.composite
def truncated(draw):
    text = dump(draw(st.sampled_from([BASE, SQUARE]))).rstrip()
    return text[:draw(st.integers(0, len(text) - 1))]


@st.composite
def bad_geometry(draw):
    vs = draw(st.sampled_from([
        [[0, 0], [1, 1], [2, 2]],                      # collinear: zero area
        [[0, 0], [1, 0]],                              # two vertices
        [[0, 0], [2, 0], [0, 2], [2, 2]],              # bow-tie: edges cross
        [[0, 0], [2, 0], [2, 0], [0, 2]],              # zero-length edge
        [[0, 0], [2, 0], [1, 1], [2, 2], [1, 1], [0, 2]],  # repeated vertex
        [[0, 0], [2, 0], [1, 0], [1, 1]],              # edge folds back
        [[x, x * x] for x in range(65)],               # more than 64 vertices
    ]))
    return dump({"vertices": vs, "mu": "1/2", "fingers": 2})


@st.composite
def over_limit(draw):
    if draw(st.booleans()):
        # a square of side 10^155..10^199: piece volumes have no float copy (beyond 1.8e308)
        k = f"1e{draw(st.sampled_from([155, 170, 199]))}"
        return dump({"vertices": [[0, 0], [k, 0], [k, k], [0, k]], "mu": "1/2", "fingers": 2})
    # a valid 30-gon (points on a parabola): 3 fingers give 4060 combinations > 500
    vs = [[x, x * x] for x in range(30)]
    return dump({"vertices": vs, "mu": "1/2", "fingers": draw(st.sampled_from([3, 6, 7]))})


malformed = st.one_of(random_json(), wrong_type(), nan_infinity(), huge_exponent(),
                      huge_integer(), deep_nesting(), empty_files, non_utf8(), missing_field(),
                      extra_field(), duplicate_key(), truncated(), bad_geometry(), over_limit(),
                      st.binary(max_size=64))


# ------------------------------------------------------------------------------ properties

@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                  HealthCheck.data_too_large])
@given(content=malformed)
def test_malformed_input_is_one_clean_line(work, content):
    assert_refused(*run_main(work / "bad.json", content))


_mu = st.one_of(
    st.fractions(min_value=0, max_value=2, max_denominator=8).map(str),
    st.sampled_from(["0.3", "1/2", "0", "1", "2/5"]))


@st.composite
def valid_problem(draw):
    poly = draw(convex_polygons(max_points=6))
    vs = list(poly.vertices)
    assume(len(vs) <= 6)
    if draw(st.booleans()):
        vs.reverse()  # clockwise
    n = len(vs)
    fingers = draw(st.integers(2, min(3, n)))
    edges = draw(st.lists(st.integers(1, n), min_size=fingers, max_size=fingers, unique=True))
    mu = draw(_mu | st.lists(_mu, min_size=n, max_size=n))
    as_text = draw(st.booleans())
    verts = [[str(c) if as_text or c.denominator != 1 else int(c) for c in v] for v in vs]
    return {"vertices": verts, "mu": mu, "fingers": fingers, "edges": edges}


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.filter_too_much])
@given(problem=valid_problem())
def test_valid_random_polygons_exit_0(work, problem):
    rc, out, err = run_main(work / "good.json", dump(problem))
    assert rc == 0, err
    assert err == ""
    doc = json.loads(out)
    assert VALIDATOR.is_valid(doc)
    # the file's edges in label order (a candidate is a set of edges)
    assert [c["edges"] for c in doc["candidates"]] == [sorted(problem["edges"])]


# ------------------------------------------------------------------------------ real processes

SUBPROCESS_CASES = {
    "deep nesting": b"[" * 100000 + b"]" * 100000,
    "10^5000": b'{"vertices": [[0, 0], [1' + b"0" * 5000 + b', 0], [0, 3]], "mu": 1}',
    "NaN": b'{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": NaN, "fingers": 2}',
    "1e999999": b'{"vertices": [[0, 0], [4, 0], [0, 1e999999]], "mu": 1, "fingers": 2}',
    "non-UTF-8": b'{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": "\xff", "fingers": 2}',
    "empty": b"",
    "newline in a quoted value": b'{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": "1e9999\\n"}',
}


@pytest.mark.parametrize("name", list(SUBPROCESS_CASES))
def test_subprocess_no_traceback(name, tmp_path):
    p = tmp_path / "in.json"
    p.write_bytes(SUBPROCESS_CASES[name])
    r = subprocess.run(CMD + ["analyze", str(p)], capture_output=True, timeout=120)
    assert r.returncode == 2
    assert r.stdout == b""
    assert b"Traceback" not in r.stderr and r.stderr.count(b"\n") == 1, r.stderr[:300]
    assert r.stderr.startswith(b"exactgrasp: ")


def test_subprocess_golden_bad_input(tmp_path):
    p = tmp_path / "in.json"
    p.write_bytes(b'{"vertices": [[0, 0], [4, 0]], "mu": 1}')
    r = subprocess.run(CMD + ["golden", str(p), "--out", str(tmp_path / "g")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1
    assert "at least 3 vertices" in r.stderr and "Traceback" not in r.stderr


# ------------------------------------------------------------------------------ limits

def test_limit_options(tmp_path):
    tri = tmp_path / "tri.json"
    for argv, content, needle in [
        (["--max-vertices", "3"], dump(SQUARE), "--max-vertices"),
        (["--max-fingers", "2", "--fingers", "3"], dump(BASE), "--max-fingers"),
        (["--max-combinations", "2"], dump(BASE), "--max-combinations"),
        (["--max-digits", "3"], b'{"vertices": [[0, 0], [1234, 0], [0, 3]], "mu": 1}',
         "more than 3 digits"),
        (["--max-digits", "3"], b'{"vertices": [[0, 0], [1234, 0], [0, 3]], "mu": 1,'
                                b' "fingers": 2}', "more than 3 digits"),
        (["--max-exponent", "2"], b'{"vertices": [[0, 0], ["1e-3", 0], [0, 3]], "mu": 1,'
                                  b' "fingers": 2}', "exponent beyond +-2"),
        (["--max-file-bytes", "10"], dump(BASE), "more than 10"),
        (["--max-digits", "-1"], dump(BASE), "not a positive limit"),
        (["--max-combinations", "0"], dump(BASE), "not a positive limit"),
    ]:
        rc, out, err = run_main(tri, content, *argv)
        assert_refused(rc, out, err)
        assert needle in err, (argv, err)
    # raised limits let the same inputs through
    for argv, content in [
        (["--max-vertices", "4"], dump(SQUARE)),
        (["--max-combinations", "3"], dump(BASE)),
        (["--max-digits", "4"], b'{"vertices": [[0, 0], [1234, 0], [0, 3]], "mu": 1,'
                                b' "fingers": 2}'),
        (["--max-exponent", "3"], b'{"vertices": [[0, 0], ["1e-3", 0], [0, 3]], "mu": 1,'
                                  b' "fingers": 2}'),
        (["--max-file-bytes", "1000"], dump(BASE)),
    ]:
        rc, out, err = run_main(tri, content, *argv)
        assert rc == 0 and err == "", (argv, err)
    # and are restored afterwards
    assert numbers.MAX_DIGITS == 200 and numbers.MAX_EXPONENT == 200
    assert inputs.MAX_FILE_BYTES == 1_000_000


def test_default_limits_are_documented_in_help(capsys):
    with pytest.raises(SystemExit):
        cli.main(["analyze", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for opt, default in [("--max-vertices", 64), ("--max-fingers", 6),
                         ("--max-combinations", 500), ("--max-digits", 200),
                         ("--max-exponent", 200),
                         ("--max-file-bytes", 1000000)]:
        assert opt in text and f"(default {default}" in text, opt


# ------------------------------------------------------------------------------ regressions

def test_regression_newline_in_quoted_value_stays_one_line(tmp_path):
    # numbers.py quotes the raw text ("mu: <text> has more than 200 digits"); a newline in it
    # used to give two lines on stderr
    rc, out, err = run_main(tmp_path / "x.json",
                            dump({**BASE, "mu": "\n" + "1" * 250}))
    assert_refused(rc, out, err)
    assert "\\n111" in err
    rc, out, err = run_main(tmp_path / "x.json", dump({**BASE, "mu": "x\u2028y\x85"}))
    assert_refused(rc, out, err)


def test_regression_float_copy_overflow_is_a_limit(tmp_path):
    # a 2-finger piece of a square of side 10^160 has volume about 10^320: the float LP guess in
    # balls.lp_ball, then the float copy in report.num / report.dec, used to raise OverflowError
    k = "1e160"
    big = {"vertices": [[0, 0], [k, 0], [k, k], [0, k]], "mu": "1/2", "fingers": 2}
    for fmt in ("json", "table"):
        rc, out, err = run_main(tmp_path / "big.json", dump(big), "--format", fmt)
        assert_refused(rc, out, err)
        assert "beyond the range of a double" in err


def test_regression_ball_beyond_double_range_is_exact():
    # balls.lp_ball: no float guess beyond the double range, the exact enumeration decides;
    # scaling the square by 10^160 scales its Stable GFPR radius by exactly 10^160
    from exactgrasp import analyze, friction_coefficients, make_polygon
    from exactgrasp.core.numbers import sqrt

    k = 10 ** 160
    mus = friction_coefficients("1/2", 4)
    big = analyze(make_polygon([[0, 0], [k, 0], [k, k], [0, k]]), mus, 2).best
    unit = analyze(make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]]), mus, 2).best
    assert big.labels == unit.labels == (1, 3)
    assert unit.stable.radius == sqrt(2) / 4
    assert big.stable.radius == k * unit.stable.radius
    assert big.stable.volume == k * k * unit.stable.volume


def test_regression_raised_digit_limit_beyond_python_int_str_limit(tmp_path):
    # with --max-digits 5000, a 4400-digit number used to hit Python's int-str limit (4300)
    # inside exact(): an uncaught ValueError
    big = "7" * 4400
    rc, out, err = run_main(tmp_path / "x.json", dump({**BASE, "fingers": 2, "mu": f"1/{big}"}),
                            "--max-digits", "5000")
    assert rc == 0 and err == ""  # (the triangle's 2-finger candidates are not graspable)
    assert json.loads(out)["input"]["mu"][0]["exact"] == f"1/{big}"
    rc, out, err = run_main(tmp_path / "x.json",
                            f'{{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": 1, "fingers": {big}}}'
                            .encode(), "--max-digits", "5000")
    assert_refused(rc, out, err)  # read as an integer, then refused; the count is cut short
    assert err == (f"exactgrasp: {tmp_path / 'x.json'}: fingers: {'7' * 57}... is more than "
                   f"the 3 edges (one finger per edge)\n")
    assert sys.get_int_max_str_digits() == INT_STR_LIMIT  # restored


# ------------------------------------------------------------------ one Limits value

def test_limits_are_a_value_passed_in_not_module_globals(tmp_path, monkeypatch):
    """The raised limits reach the parsers as a Limits value: a 250-digit number passes with
    Limits(max_digits=300) and is refused with the defaults, and no module global changes
    while a command runs (the CLI used to setattr numbers.MAX_DIGITS for the command)."""
    from exactgrasp import Limits, exact
    from exactgrasp.core import analysis
    from exactgrasp.errors import InputError

    big = "4." + "0" * 248 + "1"  # 250 digits, about 4
    assert exact(big, limits=Limits(max_digits=300)) == 4 + Fraction(1, 10 ** 249)
    with pytest.raises(InputError, match="has more than 200 digits"):
        exact(big)
    text = '{"vertices": [[0, 0], ["%s", 0], [0, 3]], "mu": 1, "fingers": 2}' % big
    poly = inputs.parse_problem(text, limits=Limits(max_digits=300)).polygon
    assert poly.vertices[1][0] == exact(big, limits=Limits(max_digits=300))
    seen, real = [], analysis.analyze

    def probe(*a, **kw):  # the globals as the analysis sees them, mid-command
        seen.append((numbers.MAX_DIGITS, numbers.MAX_EXPONENT, inputs.MAX_FILE_BYTES,
                     kw["limits"]))
        return real(*a, **kw)

    monkeypatch.setattr(analysis, "analyze", probe)
    small = b'{"vertices": [[0, 0], [4, 0], [0, 3]], "mu": 1, "fingers": 2}'
    rc, out, err = run_main(tmp_path / "tri.json", small, "--max-digits", "300",
                            "--max-file-bytes", "2000")
    assert rc == 0 and err == "", err
    assert seen == [(200, 200, 1_000_000, Limits(max_digits=300, max_file_bytes=2000))]


def test_limits_refuse_a_limit_that_is_not_positive():
    from exactgrasp import Limits
    from exactgrasp.errors import InputError

    for name in ("max_digits", "max_exponent", "max_file_bytes", "max_vertices", "max_fingers",
                 "max_combinations"):
        with pytest.raises(InputError, match=f"--{name.replace('_', '-')}: 0 is not a positive"):
            Limits(**{name: 0})
    assert Limits().max_combinations is None  # the default: MAX_COMBINATIONS and the estimate


def test_torque_scale_is_read_within_the_given_limits():
    """--torque-scale is parsed with the command's limits (once, in analyze), not the
    defaults: the workers receive the exact value."""
    from exactgrasp import Limits, analyze
    from exactgrasp.errors import InputError

    poly, mus = paper_data.polygon(), paper_data.mus()
    rho = "1" + "0" * 210 + "/" + "3" + "0" * 210  # 1/3 with 211-digit terms
    with pytest.raises(InputError, match="torque scale: .* more than 200 digits"):
        analyze(poly, mus, 3, (1, 2, 4), torque_scale=rho)
    a = analyze(poly, mus, 3, (1, 2, 4), torque_scale=rho, limits=Limits(max_digits=300))
    assert a.candidates[0].epsilon.rho == Fraction(1, 3)

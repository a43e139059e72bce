"""Edge labels in label order, whatever order they were typed in; --edges all; integer options
and input numbers as the user writes them (ASCII digits, leading zeros, the digit and exponent
limits). Through cli.main, as a user meets them.

A candidate is a set of edges: its name, the order of its fingers and so the choice between
exactly tied pieces (the square's mirrored contacts) must not follow the typed order.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from exactgrasp import analyze, analyze_candidate, cli, exact, friction_coefficients, \
    make_polygon

ROOT = Path(__file__).resolve().parent.parent
EX = ROOT / "examples"
SQUARE = str(EX / "square.json")
PAPER = str(EX / "paper.json")


def main(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def ok(capsys, *argv) -> str:
    rc, out, err = main(capsys, *argv)
    assert (rc, err) == (0, ""), err
    return out


def refused(capsys, *argv) -> str:
    rc, out, err = main(capsys, *argv)
    assert rc == 2 and out == "", (rc, err)
    assert err.count("\n") == 1 and err.startswith("exactgrasp: ") and "Traceback" not in err
    return err.rstrip("\n")


# ------------------------------------------------------------------ label order

@pytest.mark.parametrize("path, typed, ordered", [
    (SQUARE, "4,3,2,1", "1,2,3,4"), (SQUARE, "3,1,4,2", "1,2,3,4"), (PAPER, "4,2,1", "1,2,4")])
@pytest.mark.parametrize("fmt", ["table", "json"])
def test_typed_order_does_not_change_the_output(capsys, path, typed, ordered, fmt):
    want = ok(capsys, "analyze", path, "--edges", ordered, "--format", fmt)
    assert ok(capsys, "analyze", path, "--edges", typed, "--format", fmt) == want
    name = ordered.replace(",", "-")
    assert (f"Candidate {name}:" in want) if fmt == "table" else (
        [c["edges"] for c in json.loads(want)["candidates"]] == [
            [int(x) for x in ordered.split(",")]])


def test_square_recommends_one_contact_whatever_the_order(capsys):
    # the square's 4-finger pieces tie exactly in mirrored pairs: the tie-break (stable.py) is
    # by labels, so it must see the same labels for 4,3,2,1 as for 1,2,3,4
    docs = [json.loads(ok(capsys, "analyze", SQUARE, "--edges", e, "--format", "json"))
            for e in ("1,2,3,4", "4,3,2,1", "2,4,1,3")]
    centres = [d["candidates"][0]["stable"] for d in docs]
    assert centres[0] == centres[1] == centres[2]


def test_file_edges_are_taken_in_label_order(capsys, tmp_path):
    f = tmp_path / "p.json"
    doc = json.loads(Path(PAPER).read_text())
    f.write_text(json.dumps({**doc, "edges": [4, 2, 1]}))
    got = ok(capsys, "analyze", f, "--format", "json")
    want = ok(capsys, "analyze", PAPER, "--edges", "1,2,4", "--format", "json")
    assert json.loads(got)["candidates"] == json.loads(want)["candidates"]


def test_library_edges_are_taken_in_label_order():
    poly = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
    mus = friction_coefficients("1/2", 4)
    a = analyze(poly, mus, 4, (4, 3, 2, 1))
    b = analyze(poly, mus, 4, (1, 2, 3, 4))
    assert a.candidates == b.candidates and a.best.labels == (1, 2, 3, 4)
    assert analyze_candidate(poly, mus, [3, 1]) == analyze_candidate(poly, mus, (1, 3))


@pytest.mark.parametrize("edges, label", [("2,1,2", 2), ("3,3", 3), ("1,4,4,1", 1)])
def test_a_repeated_label_is_named(capsys, edges, label):
    err = refused(capsys, "analyze", SQUARE, "--edges", edges)
    assert err.endswith(f"names edge {label} twice (one finger per edge)"), err


# ------------------------------------------------------------------ --edges all

def test_edges_all_analyses_every_combination_despite_the_file(capsys, tmp_path):
    doc = json.loads(Path(PAPER).read_text())
    with_edges, without = tmp_path / "with.json", tmp_path / "without.json"
    with_edges.write_text(json.dumps({**doc, "edges": [1, 2, 4]}))
    without.write_text(json.dumps({k: v for k, v in doc.items() if k != "edges"}))
    one = json.loads(ok(capsys, "analyze", with_edges, "--format", "json"))
    assert [c["edges"] for c in one["candidates"]] == [[1, 2, 4]]
    every = ok(capsys, "analyze", with_edges, "--edges", "all", "--format", "json")
    assert every == ok(capsys, "analyze", without, "--fingers", "3", "--format", "json")
    assert [c["edges"] for c in json.loads(every)["candidates"]] == [
        [1, 2, 3], [1, 2, 4], [1, 3, 4], [2, 3, 4]]
    two = json.loads(ok(capsys, "analyze", with_edges, "--edges", "all", "--fingers", "2",
                        "--format", "json"))
    assert len(two["candidates"]) == 6


def test_edges_all_is_in_the_help(capsys):
    with pytest.raises(SystemExit):
        cli.main(["analyze", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "--edges all analyses every combination again" in text
    assert "'all': every combination, whatever the file's 'edges'" in text


# ------------------------------------------------------------------ ASCII digits only

@pytest.mark.parametrize("edges", ["1,2,\u0664", "\u0661,2,4", "1,2,\uff14", "1_0,2", "1,2,4\u00b2"])
def test_edges_take_ascii_digits_only(capsys, edges):
    err = refused(capsys, "analyze", PAPER, "--edges", edges)
    assert "--edges:" in err and "is not a comma-separated list of edge labels" in err


@pytest.mark.parametrize("argv", [
    ["analyze", PAPER, "--jobs", "1_0"], ["analyze", PAPER, "--jobs", "\u0662"],
    ["analyze", PAPER, "--max-digits", "\u0663\u0660\u0660"],
    ["analyze", PAPER, "--max-fingers", "\uff14"],
    ["golden", PAPER, "--fingers", "1_0", "--out", "never-written"],
    ["golden", PAPER, "--fingers", "\u0662", "--out", "never-written"],
    ["corpus", "--count", "1_0", "--seed", "1", "--out", "never-written"],
    ["corpus", "--count", "1", "--seed", "1", "--fingers", "\u0662", "--out", "never-written"],
    ["analyze", PAPER, "--fingers", "1_0"],
])
def test_integer_options_take_ascii_digits_only(capsys, tmp_path, monkeypatch, argv):
    monkeypatch.chdir(tmp_path)
    err = refused(capsys, *argv)
    assert "int value" in err or "finger counts" in err or "number" in err, err
    assert not (tmp_path / "never-written").exists()


def test_ascii_integer_options_still_work(capsys):
    assert ok(capsys, "analyze", PAPER, "--edges", " 1, 2 ,4", "--jobs", "+1",
              "--max-digits", "0300") == ok(capsys, "analyze", PAPER, "--edges", "1,2,4")


# ------------------------------------------------------------------ the number limits

def test_leading_zeros_of_an_exponent_are_not_its_size(capsys):
    want = ok(capsys, "analyze", PAPER, "--edges", "1,2,4", "--mu", "20")
    for mu in ("2e0000000000000000000001", "2E+0001", "200e-0000000001", "0002e1"):
        assert ok(capsys, "analyze", PAPER, "--edges", "1,2,4", "--mu", mu) == want, mu
    err = refused(capsys, "analyze", PAPER, "--edges", "1,2,4", "--mu", "1e0000201")
    assert err.endswith("--mu: 1e0000201 has an exponent beyond +-200")


def _tri(tmp_path, mu: str) -> Path:
    f = tmp_path / "tri.json"
    f.write_text(json.dumps({"vertices": [[0, 0], [4, 0], [0, 3]], "mu": mu, "fingers": 2}))
    return f


def test_each_number_limit_is_reachable_at_the_defaults(capsys, tmp_path):
    # --max-exponent 200: 1e200 is read (its expansion has 201 digits, its mantissa one)
    # (the table: JSON's float copies of mu^2 = 10^400 are beyond a double)
    for mu in ("1e200", "1e-200", "1.5e200", "-0e200"):
        assert "Candidate 1-2:" in ok(
            capsys, "analyze", _tri(tmp_path, mu)), mu
        assert exact(mu) == inputs_exact(mu)
    assert "exponent beyond +-200" in refused(capsys, "analyze", _tri(tmp_path, "1e201"))
    # --max-digits 200: 200 written digits are read, 201 are not (with or without exponent)
    ok(capsys, "analyze", _tri(tmp_path, "9" * 200))
    ok(capsys, "analyze", _tri(tmp_path, "9" * 100 + "." + "9" * 100 + "e-100"))
    ok(capsys, "analyze", _tri(tmp_path, "0" * 50 + "9" * 200))  # leading zeros: no digits
    for x in ("9" * 201, "9" * 200 + ".5", "1" + "0" * 200 + "e-5"):
        assert "more than 200 digits" in refused(capsys, "analyze", _tri(tmp_path, x)), x
    # both raised together, as documented (Limits): the value has at most digits + exponent
    ok(capsys, "analyze", _tri(tmp_path, "9" * 300 + "e-300"), "--max-digits", "300",
       "--max-exponent", "300")


def inputs_exact(text: str):
    from fractions import Fraction

    mantissa, _, e = text.partition("e")
    return Fraction(mantissa) * Fraction(10) ** int(e)

"""The golden corpus: examples/, tests/golden/ (written by
exactgrasp.outputs.golden) and schemas/analysis-2.json. The exact reader is tested in
test_schema.py, the parser of exact strings in test_expression.py.

* the corpus has the required kinds of polygon, each checked from its vertices;
* every golden file is regenerated and compared byte for byte, and every number in it is
  compared exactly with the recomputed analysis (the file read back by load_analysis, against
  the Analysis objects);
* every golden file, and ``exactgrasp analyze --format json`` output, validates against the JSON
  Schema; documents that break the format do not;
"""

from __future__ import annotations

import contextlib
import io
import json
from fractions import Fraction
from pathlib import Path

import jsonschema
import pytest

from exactgrasp.core import analysis
from exactgrasp import cli, load_analysis
from exactgrasp.outputs import golden, report
from exactgrasp.errors import InputError
from exactgrasp.outputs.inputs import load_problem

F = Fraction
ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
GOLDEN = ROOT / "tests" / "golden"
SCHEMA = json.loads((ROOT / "schemas" / "analysis-2.json").read_text())
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)

FILES = [(stem, n) for stem, fs in golden.CORPUS for n in fs]


def run_cli(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main([str(a) for a in argv])
    return rc, out.getvalue(), err.getvalue()


def errors(doc) -> list[str]:
    return [f"{'/'.join(map(str, e.absolute_path))}: {e.message[:200]}"
            for e in VALIDATOR.iter_errors(doc)]


# ------------------------------------------------------------------------------ the corpus

def _vertices(stem):
    return load_problem(str(EXAMPLES / f"{stem}.json")).polygon.vertices


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def test_corpus_has_the_required_polygons():
    stems = {s for s, _ in golden.CORPUS}
    assert len(stems) >= 10
    assert len(_vertices("triangle")) == 3
    sq = _vertices("square")
    assert len(sq) == 4 and len({(a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2
                                 for a, b in zip(sq, sq[1:] + sq[:1])}) == 1
    assert load_problem(str(EXAMPLES / "paper.json")).polygon.vertices == (
        (2, 7), (2, 2), (13, 2), (8, 7))
    hexa = _vertices("hexagon")
    assert len(hexa) == 6 and any(c.denominator > 1 for v in hexa for c in v)
    turns = [_cross(hexa[i - 1], hexa[i], hexa[(i + 1) % 6]) for i in range(6)]
    assert all(t > 0 for t in turns) or all(t < 0 for t in turns)  # convex
    ell = _vertices("l-shape")
    turns = [_cross(ell[i - 1], ell[i], ell[(i + 1) % len(ell)]) for i in range(len(ell))]
    assert any(t > 0 for t in turns) and any(t < 0 for t in turns)  # non-convex
    sliver = load_problem(str(EXAMPLES / "sliver.json")).polygon
    longest2 = max(e.length2 for e in sliver.edges)
    assert sliver.area / longest2 < F(1, 1000)  # thin
    par = load_problem(str(EXAMPLES / "parallelogram.json")).polygon.edges
    assert any(a.d[0] * b.d[1] == a.d[1] * b.d[0] for i, a in enumerate(par) for b in par[i + 1:])
    assert 0 in load_problem(str(EXAMPLES / "frictionless.json")).mus
    big = _vertices("coords-1e9")
    assert min(abs(c) for v in big for c in v) >= 10 ** 9
    assert any(c.denominator > 1 for v in big for c in v)
    tiny = _vertices("coords-1e-9")
    assert max(abs(c) for v in tiny for c in v) <= F(3, 10 ** 9)
    assert any(c != 0 for v in tiny for c in v)
    text = (EXAMPLES / "coords-1e-9.json").read_text()
    assert "e-9" in text and "/1000000000" in text  # given as exact strings both ways


def test_golden_directory_is_the_corpus():
    on_disk = sorted(p.name for p in GOLDEN.glob("*.json"))
    assert on_disk == sorted(golden.golden_name(s, n) for s, n in FILES)
    for stem, n in FILES:
        assert 2 <= n <= len(_vertices(stem))


def _exact_tree(res, monkeypatch):
    """analysis_dict with every number object replaced by the exact value it is made from."""
    with monkeypatch.context() as m:
        m.setattr(report, "num", lambda v: v)
        return report.analysis_dict(res)


@pytest.mark.parametrize("stem,n", FILES, ids=[f"{s}-{n}f" for s, n in FILES])
def test_regenerate_byte_identical_and_exact(stem, n, monkeypatch):
    path = GOLDEN / golden.golden_name(stem, n)
    prob = load_problem(str(EXAMPLES / f"{stem}.json"))
    res = analysis.analyze(prob.polygon, prob.mus, n)
    assert report.analysis_json(res).encode() == path.read_bytes()
    # every number of the file, read back exactly, equals the recomputed exact value
    assert load_analysis(path) == _exact_tree(res, monkeypatch)


@pytest.mark.parametrize("stem", ["triangle", "rectangle-mu0"])
def test_golden_command_writes_the_corpus_files(stem, tmp_path):
    rc, out, err = run_cli("golden", EXAMPLES / f"{stem}.json", "--out", tmp_path / "g")
    assert rc == 0 and err == ""  # default --fingers 2,3,4
    written = sorted(p.name for p in (tmp_path / "g").iterdir())
    expected = [golden.golden_name(stem, n) for n in (2, 3, 4) if n <= len(_vertices(stem))]
    assert written == sorted(expected)
    for name in written:
        assert (tmp_path / "g" / name).read_bytes() == (GOLDEN / name).read_bytes()
    if stem == "triangle":
        assert "skipped" in out and "4 fingers > 3 edges" in out
    # the same bytes as `analyze --fingers n --format json`
    rc, out, _ = run_cli("analyze", EXAMPLES / f"{stem}.json", "--fingers", "2", "--format", "json")
    assert rc == 0 and out.encode() == (GOLDEN / expected[0]).read_bytes()


def test_golden_command_errors(tmp_path):
    tri = EXAMPLES / "triangle.json"
    (tmp_path / "file").write_text("x")
    for argv, needle in [
        (["golden", tri, "--out", tmp_path / "file"], "not a directory"),
        (["golden", tri, "--out", tmp_path, "--fingers", "2,x"], "--fingers"),
        (["golden", tri, "--out", tmp_path, "--fingers", ","], "no finger count"),
        (["golden", tmp_path / "missing.json", "--out", tmp_path], "no such file"),
        (["golden", tri, tmp_path / "sub" / "triangle.json", "--out", tmp_path], "stem"),
        (["golden", EXAMPLES / "square.json", "--out", tmp_path, "--max-fingers", "3"],
         "--max-fingers"),
        (["golden", tri, "--out", tmp_path, "--max-digits", "0"], "positive"),
    ]:
        rc, out, err = run_cli(*argv)
        assert rc == 2 and needle in err and err.count("\n") == 1, (argv, err)


def test_golden_command_writes_a_repeated_request_once(tmp_path, monkeypatch):
    """The same file twice (by the same or another path, or a link to it) or the same finger
    count twice asks for the same files: each is computed and written once."""
    src = tmp_path / "a" / "obj.json"
    src.parent.mkdir()
    src.write_bytes((EXAMPLES / "triangle.json").read_bytes())
    (tmp_path / "link.json").symlink_to(src)
    monkeypatch.chdir(tmp_path)
    expected = (GOLDEN / "triangle-2f.json").read_bytes()
    for i, argv in enumerate([["a/obj.json", "a/obj.json", "--fingers", "2"],
                              ["a/obj.json", "--fingers", "2,2"],
                              ["a/obj.json", "./a/obj.json", "--fingers", "2,2"]]):
        out_dir = tmp_path / f"g{i}"
        rc, out, err = run_cli("golden", *argv, "--out", out_dir)
        assert (rc, err) == (0, ""), (argv, err)
        assert out.count("\n") == 1 and out.startswith(f"wrote {out_dir / 'obj-2f.json'} (")
        assert [p.name for p in out_dir.iterdir()] == ["obj-2f.json"]
        assert (out_dir / "obj-2f.json").read_bytes() == expected
    # a link and its target are one file, whatever their names: its stem is the first name's
    rc, out, err = run_cli("golden", "a/obj.json", "link.json", "--fingers", "2,3",
                           "--out", tmp_path / "g9")
    assert (rc, err) == (0, "") and out.count("wrote") == 2 and "link" not in out
    assert sorted(p.name for p in (tmp_path / "g9").iterdir()) == ["obj-2f.json", "obj-3f.json"]
    # golden --scheduler plans its tasks the same way
    from exactgrasp.outputs import cluster

    sq = str(EXAMPLES / "square.json")
    tasks, skipped = cluster.golden_tasks(["a/obj.json", sq, "./a/obj.json"], [4, 2, 4])
    assert [(t.output, t.fingers) for t in tasks] == [
        ("obj-2f.json", 2), ("square-4f.json", 4), ("square-2f.json", 2)]
    assert skipped == [("a/obj.json", 4, "4 fingers > 3 edges")]


def test_golden_command_refuses_two_files_of_one_name_before_writing(tmp_path, monkeypatch):
    for d, example in (("a", "triangle"), ("b", "square")):
        (tmp_path / d).mkdir()
        (tmp_path / d / "obj.json").write_bytes((EXAMPLES / f"{example}.json").read_bytes())
    monkeypatch.chdir(tmp_path)
    rc, out, err = run_cli("golden", "a/obj.json", "b/obj.json", "--fingers", "2",
                           "--out", tmp_path / "g")
    assert (rc, out) == (2, "")
    assert err == ("exactgrasp: b/obj.json and a/obj.json are different files with the same "
                   "name stem: both would write obj-<n>f.json (rename one, or write them to "
                   "different --out directories)\n")
    assert not (tmp_path / "g").exists()


# ------------------------------------------------------------------------------ the schema

def test_schema_is_valid_draft_2020_12():
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    assert SCHEMA["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_every_golden_file_validates():
    for stem, n in FILES:
        doc = json.loads((GOLDEN / golden.golden_name(stem, n)).read_text())
        assert errors(doc) == [], (stem, n)


def test_analyze_output_validates():
    rc, out, _ = run_cli("analyze", EXAMPLES / "paper.json", "--format", "json")
    assert rc == 0 and errors(json.loads(out)) == []
    # the paper's enumeration adds counts to each piece
    rc, out, _ = run_cli("analyze", EXAMPLES / "paper.json", "--format", "json",
                         "--method", "paper", "--edges", "1,2,4")
    doc = json.loads(out)
    assert rc == 0 and errors(doc) == []
    assert any("enumeration" in p for p in doc["candidates"][0]["pieces"])
    rc, out, _ = run_cli("analyze", EXAMPLES / "frictionless.json", "--format", "json",
                         "--fingers", "2")
    assert rc == 0 and errors(json.loads(out)) == []


def _paper3():
    return json.loads((GOLDEN / "paper-3f.json").read_text())


def _paper2():  # small: the schema checks below stay fast
    return json.loads((GOLDEN / "paper-2f.json").read_text())


def _graspable(doc):
    return next(c for c in doc["candidates"] if c["graspable"])


def _nonempty_piece(doc):
    return next(p for c in doc["candidates"] if c["graspable"] for p in c["pieces"]
                if not p["empty"])


def _set(path, value):
    def f(doc):
        *head, last = path
        o = doc
        for k in head:
            o = o[k]
        o[last] = value
    return f


BREAKAGES = {
    "float as string": _set(["edges", 0, "length", "float"], "5.0"),
    "decimal exact": _set(["edges", 0, "length", "exact"], "5.0"),
    "exact with spaces": _set(["edges", 0, "length", "exact"], "5*sqrt(2) +1"),
    "exact float text": _set(["edges", 0, "length", "exact"], "1e-9"),
    "number as bare float": _set(["edges", 0, "length"], 5.0),
    "extra top-level field": _set(["extra"], 1),
    "wrong schema name": _set(["schema"], "exactgrasp.analysis/1"),
    "fingers 1": _set(["input", "fingers"], 1),
    "side 3": lambda d: _set(["side"], 3)(_nonempty_piece(d)),
    "empty piece with vertices": lambda d: next(
        p for c in d["candidates"] if c["graspable"] for p in c["pieces"] if p["empty"]
    ).update(vertices=[]),
    "nonempty piece without volume": lambda d: _nonempty_piece(d).pop("volume"),
    "not graspable with span vectors": lambda d: _graspable(d).update(graspable=False),
    "stable without pieces": lambda d: _graspable(d).pop("pieces"),
    "best without radius": lambda d: d["best"].pop("radius"),
    "cone edge name": lambda d: _set(["name"], "e11")(_graspable(d)["cone_edges"][0]),
    "point with 3 coordinates": lambda d: d["edges"][0]["start"].append(d["edges"][0]["start"][0]),
    # schema 2: explicit fields a third-party reader asked for
    "graspable without stable": lambda d: _graspable(d).pop("stable"),
    "graspable without lengths": lambda d: _graspable(d).pop("lengths"),
    "piece without full_dimensional": lambda d: _nonempty_piece(d).pop("full_dimensional"),
    "empty piece full-dimensional": lambda d: next(
        p for c in d["candidates"] if c["graspable"] for p in c["pieces"] if p["empty"]
    ).update(full_dimensional=True),
    "half-space without coordinate": lambda d: _nonempty_piece(d)["inequalities"][0].pop(
        "coordinate"),
    "stable without ties": lambda d: next(
        c for c in d["candidates"] if c.get("stable"))["stable"].pop("ties"),
    "best without ties": lambda d: d["best"].pop("ties"),
}


@pytest.mark.parametrize("name", list(BREAKAGES))
def test_schema_refuses_broken_documents(name):
    doc = _paper2()
    assert errors(doc) == []
    BREAKAGES[name](doc)
    assert errors(doc) != []


def test_schema_allows_null_stable_and_best():
    doc = _paper2()
    _graspable(doc)["stable"] = None
    doc["best"] = None
    assert errors(doc) == []
    del doc["best"]  # analyses without pieces have no 'best'
    assert errors(doc) == []
    mu0 = json.loads((GOLDEN / "rectangle-mu0-2f.json").read_text())
    assert mu0["best"] is None and errors(mu0) == []

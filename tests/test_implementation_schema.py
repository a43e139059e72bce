"""schemas/implementation-2.json, the format of another implementation's file, and `exactgrasp
verify --schema-only THEIRS`.

* the schema is a valid JSON Schema; every field of analysis-2 is in it, described; a golden
  file renamed to exactgrasp.implementation/2 is valid (exact numbers are numbers too);
* `analyze --engine float` writes exactgrasp.implementation/2 and is valid at every detail
  level; the exact `analyze --format json` still claims and validates against analysis-2;
* `verify --schema-only` names each error in one line with its JSON path; exit 0 / 1 / 2.
"""

from __future__ import annotations

import contextlib
import copy
import io
import json
import sys
from pathlib import Path

import jsonschema
import pytest

from exactgrasp import cli
from exactgrasp.outputs import facade_json, implementation_schema, report, verify

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden"
EXAMPLES = ROOT / "examples"
IMPL = json.loads((ROOT / "schemas" / "implementation-2.json").read_text())
V_IMPL = jsonschema.Draft202012Validator(IMPL)
V_ANALYSIS = jsonschema.Draft202012Validator(
    json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))
#: The words of "omitted" (the shared vocabulary of verify and the schema).
WORDS = ["lengths", "cone_edges", "span_vectors", "hyperplanes", "inequalities", "vertices",
         "centres", "contact_points", "icr", "epsilon", "gfpr_ball", "ties"]


def run_cli(*argv, stdin: bytes | None = None) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    old = sys.stdin
    if stdin is not None:
        sys.stdin = io.TextIOWrapper(io.BytesIO(stdin), encoding="utf-8")
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            rc = cli.main(list(argv))
    finally:
        sys.stdin = old
    return rc, out.getvalue(), err.getvalue()


def float_file(stem: str, fingers: int, *extra: str) -> str:
    rc, out, err = run_cli("analyze", str(EXAMPLES / f"{stem}.json"), "--fingers",
                           str(fingers), "--engine", "float", "--format", "json", *extra)
    assert rc == 0 and err == ""
    return out


def write(tmp_path, name: str, doc) -> Path:
    p = tmp_path / name
    p.write_text(doc if isinstance(doc, str) else json.dumps(doc))
    return p


# ------------------------------------------------------------------------------ the schema


def test_the_schema_is_a_json_schema_with_the_shared_words():
    jsonschema.Draft202012Validator.check_schema(IMPL)
    assert IMPL["title"] == IMPL["properties"]["schema"]["const"] == report.IMPLEMENTATION_SCHEMA
    assert implementation_schema.omittable_words() == WORDS
    assert set(facade_json.OMITTED) <= set(WORDS)
    assert IMPL["required"] == ["schema", "input", "edges", "candidates", "best"]


def test_the_words_agree_with_verify():
    if not hasattr(verify, "OMITTABLE"):
        pytest.skip("verify.py does not define OMITTABLE")
    assert list(verify.OMITTABLE) == WORDS


def _fields(schema: dict, defs: dict, path: str, seen: set) -> dict:
    """JSON path -> the property schema, for every property reachable from ``schema``."""
    out = {}
    if "$ref" in schema:
        name = schema["$ref"].rsplit("/", 1)[1]
        if (name, path) in seen:
            return out
        seen.add((name, path))
        return _fields(defs[name], defs, path, seen) | (
            {} if "description" not in schema else {})
    for key in ("oneOf", "anyOf", "allOf"):
        for sub in schema.get(key, []):
            out |= _fields(sub, defs, path, seen)
    for key in ("then", "else", "items"):
        if isinstance(schema.get(key), dict):
            out |= _fields(schema[key], defs, path + ("[]" if key == "items" else ""), seen)
    for name, sub in schema.get("properties", {}).items():
        if sub is True or sub == {}:
            continue
        out[f"{path}.{name}"] = sub
        out |= _fields(sub, defs, f"{path}.{name}", seen)
    return out


def _described(sub: dict, defs: dict) -> bool:
    if "description" in sub:
        return True
    if "$ref" in sub:
        return _described(defs[sub["$ref"].rsplit("/", 1)[1]], defs)
    return "const" in sub or sub.get("type") in ("integer",) and "minimum" in sub


def test_every_field_of_analysis_2_is_a_field_of_implementation_2():
    analysis = json.loads((ROOT / "schemas" / "analysis-2.json").read_text())
    ours = _fields(IMPL, IMPL["$defs"], "", set())
    theirs = _fields(analysis, analysis["$defs"], "", set())
    assert len(theirs) > 80
    # a number's "exact" and "float" are the number; a field inside one that verify does not
    # compare as a whole (a tie record, the --true-icr certificate) needs no schema of its own
    missing = sorted(p for p in set(theirs) - set(ours)
                     if not p.endswith((".exact", ".float")) and not _ignored(p, ours))
    assert missing == [], missing


def _description(sub: dict) -> str:
    while "description" not in sub and "$ref" in sub:
        sub = IMPL["$defs"][sub["$ref"].rsplit("/", 1)[1]]
    return sub.get("description", "")


def _ignored(path: str, ours: dict) -> bool:
    """Some field above ``path`` is one verify does not compare."""
    parts = path.split(".")
    for i in range(len(parts) - 1, 1, -1):
        above = ".".join(parts[:i])
        for p in (above, above.removesuffix("[]")):
            if p in ours and "not compared" in _description(ours[p]):
                return True
    return False


def test_every_field_says_what_it_is_or_how_verify_treats_it():
    ours = _fields(IMPL, IMPL["$defs"], "", set())
    labels = {".q", ".r", ".label", ".side", ".edges", ".start", ".end", ".schema"}
    undescribed = sorted(p for p, sub in ours.items() if not _described(sub, IMPL["$defs"])
                         and not any(p.endswith(x) for x in labels)
                         and not p.endswith((".exact", ".float")) and not _ignored(p, ours))
    assert undescribed == [], undescribed
    # the definitions a reader needs
    d = IMPL["$defs"]
    assert "{k >= 0 : E1 k = 0} has a nonzero point" in \
        d["candidate"]["properties"]["graspable"]["description"]
    assert "k101 is edge 10, c = 1" in d["cone_name"]["description"]
    assert "best" in IMPL["required"] and "ties" not in d["best"]["oneOf"][1]["required"]


#: Golden files of every kind of candidate (frictionless edges, single span vectors, flat
#: pieces, 2 to 4 fingers); the larger files take minutes of jsonschema each.
SMALL = ["paper-2f.json", "square-3f.json", "rectangle-mu0-4f.json", "frictionless-3f.json",
         "redundant-facets-2f.json", "coords-1e9-2f.json"]


@pytest.mark.parametrize("name", SMALL)
def test_golden_files_are_valid_implementation_files_too(name):
    doc = json.loads((GOLDEN / name).read_text())
    assert V_ANALYSIS.is_valid(doc)
    doc["schema"] = report.IMPLEMENTATION_SCHEMA
    assert [e.message for e in V_IMPL.iter_errors(doc)] == []


# ------------------------------------------------------------------------------ analyze


@pytest.mark.parametrize("stem,n", [("paper", 2), ("paper", 3), ("frictionless", 2),
                                    ("rectangle-mu0", 3), ("redundant-facets", 2)])
def test_engine_float_writes_a_valid_implementation_file(stem, n):
    for detail in ("full", "pieces", "summary"):
        doc = json.loads(float_file(stem, n, "--detail", detail))
        assert doc["schema"] == "exactgrasp.implementation/2"
        assert doc["omitted"] == list(facade_json.OMITTED)
        assert [e.message for e in V_IMPL.iter_errors(doc)] == []
        # the facade's numbers are {"float": x}: not a valid exact (analysis-2) file
        assert not V_ANALYSIS.is_valid({**doc, "schema": report.SCHEMA})


def test_exact_analyze_still_claims_analysis_2():
    rc, out, _ = run_cli("analyze", str(EXAMPLES / "paper.json"), "--fingers", "2",
                         "--format", "json")
    doc = json.loads(out)
    assert rc == 0 and doc["schema"] == "exactgrasp.analysis/2" and V_ANALYSIS.is_valid(doc)
    assert json.loads(out) == json.loads((GOLDEN / "paper-2f.json").read_text())


def test_verify_reads_the_new_name(tmp_path):
    p = write(tmp_path, "paper-2f.json", float_file("paper", 2))
    rc, out, err = run_cli("verify", str(GOLDEN / "paper-2f.json"), str(p))
    assert (rc, err) == (0, "") and "all passed" in out
    doc = json.loads(p.read_text())
    doc["schema"] = "exactgrasp.implementation/3"
    q = write(tmp_path, "other.json", doc)
    rc, _, err = run_cli("verify", str(GOLDEN / "paper-2f.json"), str(q))
    assert rc == 2 and "exactgrasp.implementation/2" in err and err.count("\n") == 1


# ------------------------------------------------------------------------------ --schema-only


@pytest.fixture(scope="module")
def paper2():
    return json.loads(float_file("paper", 2))


def test_schema_only_valid_file_and_directory(tmp_path, paper2):
    p = write(tmp_path, "paper-2f.json", paper2)
    assert run_cli("verify", "--schema-only", str(p)) == (
        0, f"{p}: valid (exactgrasp.implementation/2)\n", "")
    d = tmp_path / "mine"
    d.mkdir()
    for name in ("paper-2f.json", "square-3f.json", "manifest.json"):
        write(d, name, (GOLDEN / name).read_text() if name != "manifest.json" else "[")
    rc, out, err = run_cli("verify", "--schema-only", str(d))
    # the manifest of a corpus directory is not an analysis: skipped, as verify skips it
    assert (rc, err) == (0, "") and out.splitlines() == [
        f"{d / 'paper-2f.json'}: valid (exactgrasp.analysis/2)",
        f"{d / 'square-3f.json'}: valid (exactgrasp.analysis/2)", "2 of 2 files valid"]
    rc, out, err = run_cli("verify", "--schema-only", "-", stdin=json.dumps(paper2).encode())
    assert (rc, out, err) == (0, "<stdin>: valid (exactgrasp.implementation/2)\n", "")


def _planted(paper2, change):
    doc = copy.deepcopy(paper2)
    change(doc)
    return doc


PLANTED = [
    (lambda d: d["candidates"][1].__setitem__("graspable", "yes"),
     'candidates[1].graspable: "yes" is not a boolean'),
    (lambda d: d["candidates"][3]["stable"].__setitem__("radius", {}),
     'candidates[3].stable.radius: not a number ({} has neither "exact" nor "float")'),
    (lambda d: d["candidates"][3]["stable"].__setitem__("radius", "1.7"),
     'candidates[3].stable.radius: not a number ("1.7" is a string)'),
    (lambda d: d["candidates"][3]["stable"].__setitem__("radius", {"exact": "5*sqrt(2"}),
     "candidates[3].stable.radius: not a number (\"exact\": "),
    (lambda d: d["candidates"][1].pop("lengths"),
     'candidates[1]: "lengths" is missing (or list "lengths" in "omitted")'),
    (lambda d: d["candidates"][1]["stable"].pop("center"),
     'candidates[1].stable: "center" is missing (or list "centres" in "omitted")'),
    (lambda d: d["omitted"].append("icrs"),
     'omitted[5]: "icrs" is not one of "lengths", "cone_edges"'),
    (lambda d: d["candidates"][1]["cone_edges"][0].__setitem__("name", "k1_1"),
     'candidates[1].cone_edges[0].name: "k1_1" is not a cone-edge name'),
    (lambda d: d.__setitem__("best", 3), "best: 3 is not null or an object"),
    (lambda d: d["candidates"][0].__setitem__("lengths", [5, 11]),
     'candidates[0]: a candidate that is not graspable has only "edges" and "graspable" '
     '(here also "lengths")'),
    (lambda d: d["candidates"][1]["hyperplanes"][0].__setitem__("offest", 1),
     "candidates[1].hyperplanes[0].offest: unknown field (a field of your own is named "
     "x-...)"),
    (lambda d: d.pop("edges"), '"edges" is missing'),
]


@pytest.mark.parametrize("change,line", PLANTED, ids=[p[1][:30] for p in PLANTED])
def test_schema_only_names_each_planted_error_in_one_line(tmp_path, paper2, change, line):
    p = write(tmp_path, "theirs.json", _planted(paper2, change))
    rc, out, err = run_cli("verify", "--schema-only", str(p))
    assert (rc, err) == (1, "")
    assert out.count("\n") == 1 and out.startswith(f"{p}: {line}"), out
    assert "Fraction(" not in out and "Radical(" not in out


def test_schema_only_fields_of_your_own_are_named_x(tmp_path, paper2):
    doc = copy.deepcopy(paper2)
    doc["x-timing"] = {"seconds": 1.5}
    doc["candidates"][1]["stable"]["x-solver"] = "highs"
    p = write(tmp_path, "t.json", doc)
    assert run_cli("verify", "--schema-only", str(p))[:2] == (
        0, f"{p}: valid (exactgrasp.implementation/2)\n")
    rc, out, err = run_cli("verify", str(GOLDEN / "paper-2f.json"), str(p))
    assert (rc, err) == (0, "") and "all passed" in out


def test_schema_only_every_number_form_is_a_number(tmp_path, paper2):
    doc = copy.deepcopy(paper2)
    s = doc["candidates"][3]["stable"]
    s["radius"] = {"exact": "5*sqrt(2)/4"}
    s["volume"] = 2.5
    s["center"] = [{"exact": "5/2", "float": 2.5}, {"float": 2.5}]
    del doc["omitted"]  # ... then everything omittable must be there
    rc, out, _ = run_cli("verify", "--schema-only", str(write(tmp_path, "t.json", doc)))
    assert rc == 1 and "radius" not in out and "volume" not in out and "center" not in out
    assert f'{tmp_path / "t.json"}: candidates[3].stable: "epsilon" is missing (or list ' \
           f'"epsilon" in "omitted")' in out.splitlines()


def test_schema_only_a_float_file_claiming_analysis_2_is_told_the_name(tmp_path, paper2):
    p = write(tmp_path, "t.json", {**paper2, "schema": "exactgrasp.analysis/2"})
    rc, out, _ = run_cli("verify", "--schema-only", str(p))
    lines = out.splitlines()
    assert rc == 1 and f'{p}: best.radius: "exact" is missing' in lines
    assert lines[-1] == (f'{p}: exactgrasp.analysis/2 is the exact files\' schema (every number '
                         f'{{"exact", "float"}}); as "schema": "exactgrasp.implementation/2" '
                         f"this file is valid")
    assert len(lines) == implementation_schema.MAX_LINES + 2
    assert lines[-2].startswith(f"{p}: ... and ") and lines[-2].endswith(" more errors")


def test_schema_only_unreadable_files(tmp_path, paper2):
    rc, out, err = run_cli("verify", "--schema-only", str(tmp_path / "none.json"))
    assert (rc, out, err) == (2, "", f"exactgrasp: {tmp_path / 'none.json'}: no such file\n")
    bad = write(tmp_path, "bad.json", "{\"schema\": ")
    rc, out, err = run_cli("verify", "--schema-only", str(bad))
    assert rc == 2 and out == "" and err.startswith(f"exactgrasp: {bad}: invalid JSON (") \
        and err.count("\n") == 1
    nan = write(tmp_path, "nan.json", '{"schema": NaN}')
    rc, out, err = run_cli("verify", "--schema-only", str(nan))
    assert rc == 2 and "NaN is not a number" in err
    # a directory: every file has its lines, and the unreadable ones make exit status 2
    d = tmp_path / "mine"
    d.mkdir()
    write(d, "a.json", paper2)
    write(d, "b.json", _planted(paper2, PLANTED[0][0]))
    rc, out, err = run_cli("verify", "--schema-only", str(d))
    assert (rc, err) == (1, "")
    assert out.splitlines() == [f"{d / 'a.json'}: valid (exactgrasp.implementation/2)",
                                f"{d / 'b.json'}: {PLANTED[0][1]}", "1 of 2 files valid"]
    write(d, "c.json", "[")
    rc, out, _ = run_cli("verify", "--schema-only", str(d))
    assert rc == 2 and out.splitlines()[-1] == "1 of 3 files valid, 1 unreadable"
    assert out.splitlines()[-2].startswith(f"unreadable: {d / 'c.json'}: invalid JSON")


@pytest.mark.parametrize("argv,needle", [
    (["--schema-only", "a.json", "b.json"], "--schema-only takes one file or directory"),
    (["--schema-only", "a.json", "--rtol", "1e-3"], "--rtol, --atol and --format"),
    (["a.json"], "the following arguments are required: THEIRS"),
    (["--schema-only"], "--schema-only takes one file or directory"),
    ([], "the following arguments are required: GOLDEN, THEIRS"),
])
def test_schema_only_usage(argv, needle):
    rc, out, err = run_cli("verify", *argv)
    assert rc == 2 and out == "" and needle in err and err.count("\n") == 1


def test_help_names_schema_only():
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit):
        cli.main(["verify", "--help"])
    text = " ".join(out.getvalue().split())
    assert "exactgrasp verify --schema-only THEIRS" in text
    assert "With --schema-only: 0 every file valid; 1 some file invalid; 2 a file cannot be " \
           "read" in text

"""The command line's options and exit statuses: one rule for fingers and edges shared
by analyze, compare and plot; every shipped example runs with no flags; compare reports a failing
float side and keeps the exact one; the limit options on every command that reads an input;
golden validates before writing; non-graspable plots and empty or negative --edges are errors;
--help, --version; the README and docs/ stand alone.

Run in process through ``cli.main`` (fast); tests/test_cli_io.py runs real processes.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from exactgrasp import __version__, cli
from exactgrasp.outputs import inputs
from exactgrasp.outputs.compare import compare_file
from exactgrasp.errors import InputError

ROOT = Path(__file__).resolve().parent.parent
EX = ROOT / "examples"
PAPER = str(EX / "paper.json")
NEAR_TIE = str(EX / "float-near-tie.json")  # "fingers": 3, "edges": [1, 2, 3]
TRI = '"vertices": [[0, 0], [4, 0], [0, 3]]'
SQUARE = '"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]]'


def main(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def analyze_json(capsys, *argv):
    rc, out, err = main(capsys, "analyze", *argv, "--format", "json")
    assert (rc, err) == (0, ""), err
    return json.loads(out)


def refused(capsys, *argv) -> str:
    rc, out, err = main(capsys, *argv)
    assert rc == 2 and out == "", (rc, err)
    assert err.count("\n") == 1 and err.startswith("exactgrasp: ") and "Traceback" not in err
    return err.rstrip("\n")


def combos(doc):
    return [c["edges"] for c in doc["candidates"]]


def write(tmp_path, body, name="in.json"):
    f = tmp_path / name
    f.write_text("{%s}" % body)
    return str(f)


# ------------------------------------------------------------------ fingers and edges: one rule

@pytest.mark.parametrize("name", sorted(p.name for p in EX.glob("*.json")))
def test_every_shipped_example_runs_with_no_flags(capsys, name):
    rc, out, err = main(capsys, "analyze", EX / name)
    assert (rc, err) == (0, "")
    assert out


def test_default_is_three_fingers(capsys, tmp_path):
    doc = analyze_json(capsys, write(tmp_path, f'{SQUARE}, "mu": "1/2"'))
    assert doc["input"]["fingers"] == inputs.DEFAULT_FINGERS == 3
    assert combos(doc) == [[1, 2, 3], [1, 2, 4], [1, 3, 4], [2, 3, 4]]


def test_file_edges_alone_set_the_fingers(capsys, tmp_path):
    doc = analyze_json(capsys, write(tmp_path, f'{SQUARE}, "mu": "1/2", "edges": [1, 3]'))
    assert doc["input"]["fingers"] == 2 and combos(doc) == [[1, 3]]


def test_command_line_edges_override_the_file_fingers(capsys):
    doc = analyze_json(capsys, PAPER, "--edges", "1,3")  # the file says 3 fingers
    assert doc["input"]["fingers"] == 2 and combos(doc) == [[1, 3]]


def test_command_line_fingers_drop_file_edges_that_disagree(capsys):
    doc = analyze_json(capsys, NEAR_TIE, "--fingers", "2")
    assert doc["input"]["fingers"] == 2
    assert combos(doc) == [[1, 2], [1, 3], [1, 4], [2, 3], [2, 4], [3, 4]]
    # ... and keep them when they agree
    assert combos(analyze_json(capsys, NEAR_TIE, "--fingers", "3")) == [[1, 2, 3]]
    # --edges still chooses
    assert combos(analyze_json(capsys, NEAR_TIE, "--edges", "2,4")) == [[2, 4]]


def test_command_line_fingers_and_edges_must_agree(capsys):
    assert refused(capsys, "analyze", PAPER, "--edges", "1,3", "--fingers", "3") == (
        f"exactgrasp: {PAPER}: --edges 1,3 names 2 edges but --fingers is 3")


def test_file_fingers_and_edges_must_agree(capsys, tmp_path):
    f = write(tmp_path, f'{SQUARE}, "mu": 1, "fingers": 2, "edges": [1, 2, 3]')
    assert refused(capsys, "analyze", f) == (
        f"exactgrasp: {f}: 'edges' names 3 edges but 'fingers' is 2")
    # the command line resolves it
    assert combos(analyze_json(capsys, f, "--fingers", "2")) == [
        [1, 2], [1, 3], [1, 4], [2, 3], [2, 4], [3, 4]]
    assert combos(analyze_json(capsys, f, "--edges", "1,3")) == [[1, 3]]


def test_file_edges_empty_is_refused(tmp_path):
    f = write(tmp_path, f'{SQUARE}, "mu": 1, "edges": []')
    with pytest.raises(InputError, match=re.escape(f"{f}: edges: the list names no edge")):
        inputs.load_problem(f)


@pytest.mark.parametrize("argv, message", [
    (["--edges", ""], "--edges: '' names no edge (e.g. --edges 1,2,4)"),
    (["--edges", ","], "--edges: ',' names no edge (e.g. --edges 1,2,4)"),
    (["--edges", "1,,2"], "--edges: '1,,2' is not a comma-separated list of edge labels"),
    (["--edges", "-1,2,3"], "edges: -1 is not an edge label (1..4)"),
    (["--edges=-1,2,3"], "edges: -1 is not an edge label (1..4)"),
    (["--edges", "0,2"], "edges: 0 is not an edge label (1..4)"),
    (["--edges", "1,5"], "edges: 5 is not an edge label (1..4)"),
    (["--edges", "2,2"], "edges: 2,2 names edge 2 twice (one finger per edge)"),
    (["--edges", "1"], "fingers: 1 is too few; force closure needs at least 2"),
    (["--fingers", "7"], "fingers: 7 is more than the 4 edges (one finger per edge)"),
    (["--fingers", "-2"], "fingers: -2 is too few; force closure needs at least 2"),
    (["--mu", "-1/3"], "--mu: "),
])
def test_fingers_and_edges_errors_name_the_file(capsys, argv, message):
    line = refused(capsys, "analyze", PAPER, *argv)
    assert line.startswith(f"exactgrasp: {PAPER}: ") and message in line, line


def test_one_resolver_for_analyze_compare_and_plot(capsys, tmp_path):
    # compare resolves the file exactly like analyze
    c = compare_file(NEAR_TIE, fingers="2")
    assert [list(x.labels) for x in c.exact.candidates] == combos(
        analyze_json(capsys, NEAR_TIE, "--fingers", "2"))
    assert c.exact.fingers == 2
    c = compare_file(write(tmp_path, f'{SQUARE}, "mu": "1/2"'))
    assert c.exact.fingers == 3
    with pytest.raises(InputError, match="--edges 1,3 names 2 edges but --fingers is 3"):
        compare_file(PAPER, fingers="3", edges="1,3")
    r = refused(capsys, "plot", PAPER, "--edges", "1,3", "--fingers", "3", "--out", tmp_path)
    assert r.endswith("--edges 1,3 names 2 edges but --fingers is 3")


def test_resolve_unit():
    prob = inputs.load_problem(NEAR_TIE)
    r = inputs.resolve(prob, NEAR_TIE)
    assert (r.fingers, r.edges) == (3, (1, 2, 3))
    r = inputs.resolve(prob, NEAR_TIE, fingers="2")
    assert (r.fingers, r.edges) == (2, None)
    r = inputs.resolve(prob, NEAR_TIE, edges="4,1", mu="1/3")
    assert (r.fingers, r.edges) == (2, (1, 4))  # label order, whatever the typed order
    assert r.mus == (inputs.exact("1/3"),) * 4
    r = inputs.resolve(prob, NEAR_TIE, edges="all")  # the file's 3 edges: every combination
    assert (r.fingers, r.edges) == (3, None)
    r = inputs.resolve(prob, NEAR_TIE, edges=" all ", fingers="2")
    assert (r.fingers, r.edges) == (2, None)


# ------------------------------------------------------------------ compare: a failing float side

@pytest.mark.float_rounding
def test_compare_float_failure_is_a_disagreement(capsys):
    f = str(EX / "coords-1e9.json")
    rc, out, err = main(capsys, "compare", f, "--fingers", "2")
    assert (rc, err) == (1, "")  # a disagreement: exit 1, as verify
    assert "float pipeline failed" in out and "polygon: zero area" in out
    best = next(line for line in out.splitlines() if line.startswith("Best: exact"))
    assert "radius" in best  # the exact side is still there
    rc, out, err = main(capsys, "compare", f, "--fingers", "2", "--format", "json")
    assert (rc, err) == (1, "")
    doc = json.loads(out)
    assert doc["disagreements"] == [{"candidate": None, "what": "float pipeline failed",
                                     "exact": "analysed", "float": "polygon: zero area"}]
    assert all(e == {"max_abs": None, "max_rel": None} for e in doc["errors"].values())


# ------------------------------------------------------------------ limit options everywhere

@pytest.mark.parametrize("command", [["analyze"], ["compare"], ["plot", "--out", "OUT"],
                                     ["html", "--out", "OUT"]])
def test_limit_options_on_every_reading_command(capsys, tmp_path, command):
    argv = [a if a != "OUT" else tmp_path for a in command]
    line = refused(capsys, argv[0], PAPER, *argv[1:], "--max-vertices", "3")
    assert "raise it with --max-vertices" in line
    line = refused(capsys, argv[0], PAPER, *argv[1:], "--max-file-bytes", "10")
    assert "more than 10 (raise the limit with --max-file-bytes)" in line
    line = refused(capsys, argv[0], PAPER, *argv[1:], "--max-fingers", "2")
    assert "--max-fingers" in line
    line = refused(capsys, argv[0], PAPER, *argv[1:], "--fingers", "2", "--max-combinations", "5")
    assert "--max-combinations" in line
    rc, out, err = main(capsys, *argv[:1], PAPER, *argv[1:], "--max-vertices", "4",
                        "--edges", "1,3")
    assert (rc, err) == (0, "")


# ------------------------------------------------------------------ golden: the exit status

def test_golden_finger_count_above_every_input_is_an_error(capsys, tmp_path):
    line = refused(capsys, "golden", PAPER, EX / "triangle.json", "--fingers", "9",
                   "--out", tmp_path / "g")
    assert line == "exactgrasp: --fingers: 9 is more than the edges of every input (at most 4)"
    assert not (tmp_path / "g").exists()


def test_golden_validates_every_input_before_writing(capsys, tmp_path):
    bad = write(tmp_path, f'{TRI}, "mu": -1', "bad.json")
    line = refused(capsys, "golden", PAPER, bad, "--fingers", "2", "--out", tmp_path / "g")
    assert bad in line and "negative" in line
    assert not (tmp_path / "g").exists() or list((tmp_path / "g").iterdir()) == []
    # a limit met by a later finger count: nothing written either
    line = refused(capsys, "golden", EX / "square.json", "--fingers", "2,3,4",
                   "--max-fingers", "3", "--out", tmp_path / "h")
    assert "--max-fingers" in line
    assert not (tmp_path / "h").exists() or list((tmp_path / "h").iterdir()) == []


def test_golden_failure_while_computing_leaves_no_file(capsys, tmp_path, monkeypatch):
    from exactgrasp.outputs import golden
    from exactgrasp.errors import LimitError

    real, calls = golden.golden_text, []

    def failing_second(problem, n, **kw):
        calls.append(n)
        if len(calls) == 2:
            raise LimitError("a limit met while computing")
        return real(problem, n, **kw)

    monkeypatch.setattr(golden, "golden_text", failing_second)
    line = refused(capsys, "golden", PAPER, "--fingers", "2,3", "--out", tmp_path / "g")
    assert line == f"exactgrasp: {PAPER}: a limit met while computing"
    assert calls == [2, 3] and list((tmp_path / "g").iterdir()) == []  # no file, no .partial
    monkeypatch.setattr(golden, "golden_text", real)
    rc, out, err = main(capsys, "golden", PAPER, "--fingers", "2", "--out", tmp_path / "g")
    assert (rc, err) == (0, "")
    assert [f.name for f in (tmp_path / "g").iterdir()] == ["paper-2f.json"]


# ------------------------------------------------------------------ plot: not graspable

def test_plot_non_graspable_edges_is_an_error(capsys, tmp_path):
    assert refused(capsys, "plot", PAPER, "--edges", "1,2", "--out", tmp_path) == (
        f"exactgrasp: {PAPER}: candidate 1-2 is not graspable (no internal force holds the "
        f"object); nothing to draw")
    assert list(tmp_path.iterdir()) == []


def test_plot_nothing_graspable_is_an_error(capsys, tmp_path):
    f = write(tmp_path, f'{TRI}, "mu": 0, "fingers": 2')
    assert refused(capsys, "plot", f, "--out", tmp_path / "o") == (
        f"exactgrasp: {f}: no combination of 2 edges is graspable; nothing to draw")


def test_plot_graspable_without_full_dimensional_piece_still_draws(capsys, tmp_path):
    rc, out, err = main(capsys, "plot", EX / "rectangle-mu0.json", "--fingers", "2",
                        "--out", tmp_path)
    assert (rc, err) == (0, "")
    assert out.splitlines()[0] == (
        "candidate 1-3 (the first graspable candidate; no candidate has a full-dimensional piece)")


# ------------------------------------------------------------------ help and version

def test_version(capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["--version"])
    assert e.value.code == 0
    assert capsys.readouterr().out == f"exactgrasp {__version__}\n"


def _help(capsys, *argv) -> str:
    with pytest.raises(SystemExit) as e:
        cli.main([*argv, "--help"])
    assert e.value.code == 0
    return " ".join(capsys.readouterr().out.split())


def test_help_describes_the_input_and_the_defaults(capsys):
    text = _help(capsys, "analyze")
    for needle in ['{"vertices": [[2, 7], [2, 2], [13, 2], [8, 7]], "mu": "1/2", "fingers": 3}',
                   "'-' reads standard input", "(default: table)", "overrides the file",
                   "the default: 3 fingers", "the command line overrides the file"]:
        assert needle in text, needle
    assert "--max-vertices" in _help(capsys, "compare") and "--max-vertices" in _help(capsys, "plot")
    assert "overrides the file" in _help(capsys, "plot")


def test_every_command_has_a_description(capsys):
    for command in ("analyze", "paper", "compare", "plot", "html", "golden", "verify"):
        text = _help(capsys, command)
        usage_end = text.index("options:")
        assert len(text[:usage_end].split("]")[-1].strip()) > 20, command
    assert "section 5" in _help(capsys, "paper")


# ------------------------------------------------------------------ the README stands alone

def test_readme_and_docs_stand_alone():
    files = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
    assert ROOT / "docs" / "design.md" in files
    for f in files:
        text = f.read_text(encoding="utf-8")
        assert "../shared" not in text and "shared/" not in text, f
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "docs/design.md" in readme
    assert "An Analytical Grasp Planning on Given Object with Multifingered Hand" in " ".join(
        readme.split())
    # every relative link of the README resolves inside the repository
    for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", readme):
        if not target.startswith("http"):
            assert (ROOT / target).exists(), target

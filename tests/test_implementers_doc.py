"""docs/implementers.md says what the code does: its worked minimal file is valid and passes
verify against the paper's golden file with every field it leaves out declared, its three
commands leave no empty file, and its words and tolerances are the schema's and verify's."""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import subprocess
import sys
from pathlib import Path

from exactgrasp import cli
from exactgrasp.outputs import implementation_schema, verify

ROOT = Path(__file__).resolve().parent.parent
DOC = (ROOT / "docs" / "implementers.md").read_text()
GOLDEN = ROOT / "tests" / "golden"


def _section(title: str) -> str:
    start = DOC.index(f"\n## {title}\n")
    end = DOC.find("\n## ", start + 1)
    return DOC[start:end if end >= 0 else None]


def _block(title: str, lang: str) -> str:
    m = re.search(rf"```{lang}\n(.*?)```", _section(title), re.S)
    assert m, title
    return m.group(1)


def run_cli(*argv) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(list(argv))
    return rc, out.getvalue(), err.getvalue()


#: Where each golden field the worked file leaves out is declared: a word of "omitted", or
#: the detail level; None: informative, not required.
DECLARED = {"lengths": "lengths", "cone_edges": "cone_edges", "icr": "icr", "pieces": "summary",
            "stable.ties": "ties", "stable.epsilon": "epsilon", "best.ties": "ties",
            "best.icr_half_width": "icr", "best.epsilon2": "epsilon", "best.rank_by": None,
            "span_vectors[].support": None}


def _left_out(gold: dict, mine: dict, where: str = "") -> set[str]:
    """The fields of the golden document absent from mine (lists matched by position)."""
    out = set()
    if isinstance(gold, dict) and isinstance(mine, dict):
        for k, v in gold.items():
            path = f"{where}.{k}" if where else k
            if k not in mine:
                out.add(path)
            else:
                out |= _left_out(v, mine[k], path)
    elif isinstance(gold, list) and isinstance(mine, list) and len(gold) == len(mine):
        for g, m in zip(gold, mine):
            out |= _left_out(g, m, f"{where}[]")
    return out


def test_the_worked_file_is_valid_and_passes_with_what_it_leaves_out_declared(tmp_path):
    text = _block("A worked minimal file", "json")
    mine = json.loads(text)
    p = tmp_path / "paper-2f.json"
    p.write_text(text)
    assert run_cli("verify", "--schema-only", str(p)) == (
        0, f"{p}: valid (exactgrasp.implementation/2)\n", "")
    gold = json.loads((GOLDEN / "paper-2f.json").read_text())
    left = {re.sub(r"^candidates\[\]\.", "", f) for f in _left_out(gold, mine)}
    assert set(DECLARED) == left
    words = {w for w in DECLARED.values() if w and w != "summary"}
    assert set(mine["omitted"]) == words and mine["detail"] == "summary"
    rc, out, err = run_cli("verify", str(GOLDEN / "paper-2f.json"), str(p), "--format", "json")
    res = json.loads(out)
    assert (rc, err, res["passed"]) == (0, "", True)
    errors = res["files"][0]["errors"]
    # the centre of 2-4 is another optimal centre than the canonical (3, 3): by 0.5
    assert errors["canonical centres"]["max_abs"] == 0.5
    assert errors["centres"]["compared"] == 3 and errors["contact points"]["compared"] == 6
    assert errors["canonical centres"]["at"] == "2-4 stable"


def test_the_three_commands_leave_no_empty_file(tmp_path):
    block = _block("In three commands", "console")
    commands, shown = [], []
    for line in block.splitlines():
        if line.startswith("$ "):
            commands.append(line[2:])
        elif line.startswith(" ") and commands:
            commands[-1] += "\n" + line
        else:
            shown.append(line)
    assert len(commands) == 3 and commands[0].startswith("exactgrasp golden")
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
               PYTHONPATH=str(ROOT))
    runs = [subprocess.run(["bash", "-c", c], cwd=tmp_path, env=env, capture_output=True,
                           text=True, timeout=600) for c in commands]
    assert [r.returncode for r in runs[:2]] == [0, 0]
    assert runs[1].stderr.splitlines() == shown  # the one line the doc shows
    assert sorted(f.name for f in (tmp_path / "golden").iterdir()) == [
        "coords-1e9-2f.json", "paper-2f.json"]
    files = list((tmp_path / "mine").iterdir())
    assert [f.name for f in files] == ["paper-2f.json"] and files[0].stat().st_size > 0
    v = runs[2]
    assert v.returncode == 1 and v.stderr == ""
    assert "2 files" in v.stdout.splitlines()[0] and "1 passed, 1 failed" in v.stdout
    assert re.search(r"coords-1e9-2f\.json +\S* +missing file", v.stdout)


def test_the_words_and_tolerances_are_the_code_s():
    table = _section("The file, field by field").split("### The words of `omitted`")[1]
    words = re.findall(r"^\| `([a-z_]+)` \|", table.split("### A candidate")[0], re.M)
    assert words == implementation_schema.omittable_words()
    tol = _section("Tolerances")
    assert f"`--rtol` (default `{verify.DEFAULT_RTOL}`)" in tol
    assert f"`--atol` (default `{verify.DEFAULT_ATOL}`)" in tol
    assert f"`--rtol {verify.DEFAULT_RTOL} --atol {verify.DEFAULT_ATOL}`" in DOC

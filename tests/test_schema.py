"""The exact reader of analysis files (exactgrasp.outputs.schema; ``exactgrasp.load_analysis``).

* load_analysis gives exact Fractions and Radicals (the paper's 5*sqrt(2)/4, V^2_12 of
  section 5.2), the best candidate equal to the recomputed one;
* with check_floats every float copy of the corpus agrees with its exact value, and a wrong
  copy is named by its path in the document;
* it refuses what is not an analysis (a missing file, an input file, bad JSON, a cube root);
* the conformance guide's load_analysis example runs as written.

Version 1 and upgrade() are tested in test_schema2.py.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest

from exactgrasp import load_analysis
from exactgrasp.core import analysis
from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.errors import InputError
from exactgrasp.outputs import golden
from exactgrasp.outputs.inputs import load_problem

F = Fraction
ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
GOLDEN = ROOT / "tests" / "golden"
FILES = [(stem, n) for stem, fs in golden.CORPUS for n in fs]


def _paper3():
    return json.loads((GOLDEN / "paper-3f.json").read_text())


def test_load_paper_exact_values():
    doc = load_analysis(GOLDEN / "paper-3f.json")
    assert doc["schema"] == "exactgrasp.analysis/2" and doc["input"]["fingers"] == 3
    assert doc["input"]["mu"] == [F(1, 2)] * 4 and type(doc["input"]["mu"][0]) is Fraction
    assert doc["input"]["vertices"] == [[2, 7], [2, 2], [13, 2], [8, 7]]
    assert [e["length"] for e in doc["edges"]] == [5, 11, 5 * sqrt(2), 6]
    assert isinstance(doc["edges"][2]["length"], Radical)
    c124 = next(c for c in doc["candidates"] if c["edges"] == [1, 2, 4])
    st_ = c124["stable"]
    assert (st_["q"], st_["r"], st_["side"]) == (1, 2, 2)  # V^2_12, section 5.2
    assert isinstance(st_["radius"], Radical) and st_["radius"] == 5 * sqrt(2) / 4
    assert st_["volume"] == F(1075, 8)
    assert str(st_["radius"]) == "5*sqrt(2)/4"
    # the best candidate is the recomputed one, exactly
    prob = load_problem(str(EXAMPLES / "paper.json"))
    best = analysis.analyze(prob.polygon, prob.mus, 3, (2, 3, 4)).best
    assert doc["best"]["edges"] == [2, 3, 4] and doc["best"]["radius"] == best.stable.radius
    assert doc["best"]["radius"] > st_["radius"]


def test_every_float_copy_matches_its_exact_value():
    for stem, n in FILES:
        load_analysis(GOLDEN / golden.golden_name(stem, n), check_floats=True)


def test_check_floats_catches_a_wrong_copy(tmp_path):
    doc = _paper3()
    doc["edges"][2]["length"]["float"] = 7.0711
    (tmp_path / "bad.json").write_text(json.dumps(doc))
    load_analysis(tmp_path / "bad.json")  # not checked by default
    with pytest.raises(InputError, match="edges/2/length"):
        load_analysis(tmp_path / "bad.json", check_floats=True)


def test_load_refusals(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        load_analysis(tmp_path / "missing.json")
    (tmp_path / "input.json").write_text((EXAMPLES / "paper.json").read_text())
    with pytest.raises(InputError, match="not an exactgrasp.analysis/1"):
        load_analysis(tmp_path / "input.json")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(InputError, match="invalid JSON"):
        load_analysis(tmp_path / "bad.json")
    doc = _paper3()
    doc["candidates"][0]["cone_edges"][0]["e"][1]["exact"] = "2**(1/3)"
    (tmp_path / "cube.json").write_text(json.dumps(doc))
    with pytest.raises(InputError, match="candidates/0/cone_edges/0/e/1"):
        load_analysis(tmp_path / "cube.json")


def test_docs_load_analysis_example():
    """The load_analysis block of the conformance guide (a doctest; tests/test_readme.py runs it
    too), its statements run from the guide's text itself: the values it names are the exact
    ones."""
    import doctest
    import os

    readme = (ROOT / "docs" / "guides" / "conformance.md").read_text(encoding="utf-8")
    at = readme.index("`exactgrasp.load_analysis` reads a golden file with every number exact")
    block = readme[readme.index("```python\n", at) + 10:]
    block = block[:block.index("```")]
    ns: dict = {}
    cwd = Path.cwd()
    try:
        os.chdir(ROOT)
        for ex in doctest.DocTestParser().get_examples(block):
            exec(compile(ex.source, "conformance.md", "single"), ns)
    finally:
        os.chdir(cwd)
    c = ns["c"]
    assert c["stable"]["radius"] == 5 * sqrt(2) / 4
    assert c["lengths"] == [5, 11, 6]
    assert "5*sqrt(2)/4" in block and "[5, 11, 6]" in block
